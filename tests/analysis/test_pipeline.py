"""Known inputs through the whole report: the numbers in the CSVs are the ones put in."""

import os
import shutil
import sqlite3
import tempfile
import unittest

import support  # noqa: F401  (import path)
import numpy as np
import pandas as pd

import fixture_store
from fixture_store import SweepSpec
from swarmforage_analysis import paper_values
from swarmforage_analysis.report import build_report
from swarmforage_analysis.stats import endgame_improvement_pct

NOISE_S = 20.0  # alternating +/- per replicate: cancels in means and in the OLS slope


def _alternating(replicate):
    return NOISE_S if replicate % 2 == 0 else -NOISE_S


def linear_arena_model(config, replicate, seed):
    """All pickups evenly spread up to T = 100 s + 50 s/m * side (+/- noise)."""
    total = 100.0 + 50.0 * config["arena.size_m"] + _alternating(replicate)
    n = int(config["resources.count"])
    return total * np.arange(1, n + 1) / n


def table2_model(config, replicate, seed):
    """50 resources: 40 picked by 400 s, then the paper's 80->90 and 90->100 durations."""
    published = paper_values.TABLE2[config["resources.distribution"]]
    algorithm = config["swarm.algorithm"]
    d1 = published[f"{algorithm}_80_90"] + _alternating(replicate)
    d2 = published[f"{algorithm}_90_100"] - _alternating(replicate)
    return np.concatenate([np.linspace(10.0, 400.0, 40), np.linspace(400.0, 400.0 + d1, 6)[1:],
                           np.linspace(400.0 + d1, 400.0 + d1 + d2, 6)[1:]])


def paired_model(config, replicate, seed):
    """Layouts differ a lot between replicates; ARPC is (10 + replicate) s faster on each."""
    total = 500.0 + 300.0 * replicate - (10.0 + replicate) * (config["swarm.algorithm"] == "arpc")
    n = int(config["resources.count"])
    return total * np.arange(1, n + 1) / n


class PipelineTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="sf_analysis_pipe_")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def _build(self, spec, edit_sql=()):
        store = fixture_store.build_fixture_store(os.path.join(self.tmp, "s.sqlite"), [spec])
        db = sqlite3.connect(store)
        for statement in edit_sql:
            db.execute(statement)
        db.commit()
        db.close()
        out = os.path.join(self.tmp, "out")
        build_report(store, out)
        return out

    def _csv(self, out, stem):
        return pd.read_csv(os.path.join(out, stem + ".csv"))

    def test_exp3_slope_per_2m_step(self):
        spec = SweepSpec("lin", {"swarm.algorithm": ["gpfa", "arpc"],
                                 "arena.size_m": [8.0, 10.0, 12.0, 14.0, 16.0]}, 4,
                         base={"run.max_time_s": 5000.0}, model=linear_arena_model)
        slopes = self._csv(self._build(spec), "exp3_slopes").set_index("algorithm")
        for algorithm in ("gpfa", "arpc"):
            row = slopes.loc[algorithm]
            self.assertAlmostEqual(row["slope_per_m_s"], 50.0, places=9)
            self.assertAlmostEqual(row["slope_per_2m_step_s"], 100.0, places=9)
            self.assertLess(row["ci95_low_per_2m_step_s"], 100.0)
            self.assertAlmostEqual(100.0 - row["ci95_low_per_2m_step_s"],
                                   row["ci95_high_per_2m_step_s"] - 100.0, places=6)
            self.assertEqual(row["n_runs"], 20)
        self.assertEqual(slopes.loc["arpc", "paper_slope_per_2m_step_s"], 404.0)
        self.assertEqual(slopes.loc["gpfa", "paper_slope_per_2m_step_s"], 519.0)

    def test_table2_reproduces_the_papers_durations(self):
        spec = SweepSpec("t2", {"swarm.algorithm": ["gpfa", "arpc"],
                                "resources.distribution": ["clustered", "powerlaw", "random"]}, 4,
                         base={"resources.count": 50}, model=table2_model)
        table = self._csv(self._build(spec), "exp2_table2").set_index("resources.distribution")
        for distribution, published in paper_values.TABLE2.items():
            row = table.loc[distribution]
            for name in ("gpfa_80_90", "arpc_80_90", "gpfa_90_100", "arpc_90_100"):
                self.assertAlmostEqual(row[name + "_mean_s"], published[name], places=6)
                self.assertEqual(row[f"paper_{name}_s"], published[name])
            self.assertAlmostEqual(row["endgame_improvement_pct"], endgame_improvement_pct(
                published["gpfa_90_100"], published["arpc_90_100"]), places=6)
            self.assertAlmostEqual(row["endgame_improvement_pct"], published["endgame_pct"],
                                   delta=0.015)

    def test_table2_counts_the_runs_its_means_leave_out(self):
        def model(config, replicate, seed):
            times = table2_model(config, replicate, seed)
            if config["swarm.algorithm"] == "gpfa" and replicate < 2:
                times[-1] = 1e9  # the last resource is never found: unfinished at the limit
            return times
        spec = SweepSpec("t2u", {"swarm.algorithm": ["gpfa", "arpc"]}, 4,
                         base={"resources.count": 50}, model=model)
        out = self._build(spec)
        row = self._csv(out, "exp2_table2").iloc[0]
        self.assertEqual(row["gpfa_n_runs"], 4)
        self.assertEqual(row["gpfa_n_80_90"], 4)
        self.assertEqual(row["gpfa_n_90_100"], 2)
        self.assertEqual(row["arpc_n_90_100"], 4)
        # The mean is over the two finished runs only (replicates 2 and 3: -20 s and +20 s).
        published = paper_values.TABLE2["random"]
        self.assertAlmostEqual(row["gpfa_90_100_mean_s"], published["gpfa_90_100"], places=6)
        with open(os.path.join(out, "report.md"), encoding="utf-8") as handle:
            text = handle.read()
        self.assertIn("Table 2 leaves out 2 GPFA run(s) from the 90→100 mean", text)

    def test_wilcoxon_pairs_runs_by_replicate(self):
        spec = SweepSpec("pair", {"swarm.algorithm": ["gpfa", "arpc"]}, 6, model=paired_model)
        row = self._csv(self._build(spec), "comparisons").iloc[0]
        self.assertGreater(row["t_test_p"], 0.5)            # layouts swamp the difference
        self.assertAlmostEqual(row["wilcoxon_p"], 2 / 2 ** 6)  # every pair: arpc faster
        self.assertEqual(row["wilcoxon_pairs"], 6)
        self.assertTrue(row["pair_seeds_match"])

    def test_without_milestones_completion_s_is_used(self):
        spec = SweepSpec("nomil", {"swarm.algorithm": ["gpfa", "arpc"]}, 4, model=paired_model)
        out = self._build(spec, ["DELETE FROM milestones"])
        with open(os.path.join(out, "report.md"), encoding="utf-8") as handle:
            text = handle.read()
        self.assertIn("No pickup milestones are stored", text)
        self.assertIn("no milestone curves", text)
        db = sqlite3.connect(os.path.join(self.tmp, "s.sqlite"))
        gpfa = [r[0] for r in db.execute(
            'SELECT completion_s FROM runs WHERE "swarm.algorithm" = \'gpfa\'')]
        last_pickup = [r[0] for r in db.execute(
            'SELECT last_pickup_s FROM runs WHERE "swarm.algorithm" = \'gpfa\'')]
        db.close()
        row = self._csv(out, "comparisons").iloc[0]
        self.assertEqual(row["algorithm_a"], "gpfa")
        self.assertAlmostEqual(row["median_a_s"], float(np.median(gpfa)), places=9)
        self.assertNotAlmostEqual(row["median_a_s"], float(np.median(last_pickup)), places=3)

    def test_failed_runs_are_counted_but_not_analysed(self):
        spec = SweepSpec("fail", {"swarm.algorithm": ["gpfa", "arpc"]}, 4, model=paired_model)
        out = self._build(spec, ["UPDATE runs SET status = 'failed' WHERE replicate = 0"])
        summary = self._csv(out, "summary").set_index("algorithm")
        self.assertEqual(list(summary["n_runs"]), [4, 4])
        self.assertEqual(list(summary["n_done"]), [3, 3])
        self.assertEqual(self._csv(out, "comparisons").iloc[0]["n_a"], 3)


if __name__ == "__main__":
    unittest.main()
