"""Algorithm labels, axis detection and the 100 % measure."""

import unittest

import support  # noqa: F401  (import path)
import numpy as np
import pandas as pd

from swarmforage_analysis import model
from swarmforage_analysis.store import SweepData, SweepInfo


def _data(runs, axes, milestones=None):
    info = SweepInfo(1, "t", "t.toml", "0" * 16, "", axes, 1, 1, len(runs))
    if milestones is None:
        milestones = pd.DataFrame(columns=["run_id", "kind", "fraction", "time_s"])
    return SweepData(info, pd.DataFrame(runs), milestones, "1")


def _run(run_id, algorithm, variant="paper", **extra):
    row = {"run_id": run_id, "status": "done", "replicate": 0, "seed": 1, "sim_time_s": 900.0,
           "completion_s": 500.0 + run_id, "last_pickup_s": 490.0, "swarm.algorithm": algorithm,
           "arpc.variant": variant, "resources.count": 48}
    row.update(extra)
    return row


class LabelTest(unittest.TestCase):
    def test_default_variant_keeps_plain_names(self):
        done, design = model.prepare(_data([_run(1, "cpfa"), _run(2, "arpc")],
                                           {"swarm.algorithm": ["cpfa", "arpc"]}))
        self.assertEqual(design.algorithms, ["cpfa", "arpc"])

    def test_non_default_variant_is_named_even_if_constant(self):
        done, design = model.prepare(_data([_run(1, "gpfa"), _run(2, "arpc", "authors-code")],
                                           {"swarm.algorithm": ["gpfa", "arpc"]}))
        self.assertEqual(design.algorithms, ["gpfa", "arpc (authors-code)"])

    def test_varying_variant_paper_first(self):
        runs = [_run(1, "arpc", "authors-code"), _run(2, "arpc", "paper"), _run(3, "ddsa")]
        _, design = model.prepare(_data(runs, {"arpc.variant": ["paper", "authors-code"]}))
        self.assertEqual(design.algorithms, ["arpc (paper)", "arpc (authors-code)", "ddsa"])
        self.assertEqual(design.cell_columns, [])


class AxesAndMeasureTest(unittest.TestCase):
    def test_varying_columns_are_detected_beyond_the_sweep_axes(self):
        runs = [_run(1, "gpfa", **{"arena.size_m": 8.0}), _run(2, "gpfa", **{"arena.size_m": 10.0})]
        _, design = model.prepare(_data(runs, {}))
        self.assertTrue(design.varies("arena.size_m"))
        self.assertFalse(design.varies("resources.count"))

    def test_pickup_milestone_is_the_measure_and_null_is_censored(self):
        runs = [_run(1, "gpfa"), _run(2, "gpfa", completion_s=None)]
        milestones = pd.DataFrame({"run_id": [1, 2], "kind": ["pickup", "pickup"],
                                   "fraction": [1.0, 1.0], "time_s": [321.0, np.nan]})
        done, design = model.prepare(_data(runs, {}, milestones))
        self.assertEqual(design.measure, model.MEASURE_PICKUP)
        self.assertEqual(list(done["measure_s"]), [321.0, 900.0])
        self.assertEqual(list(done["censored"]), [False, True])

    def test_facet_names(self):
        facet = {"resources.distribution": "random", "arena.size_m": 14.0}
        self.assertEqual(model.facet_slug(facet), "distribution-random_size_m-14")
        self.assertEqual(model.facet_title({}), "All runs")
        self.assertEqual(model.facet_title(facet), "Random distribution, 14 × 14 m arena")


if __name__ == "__main__":
    unittest.main()
