"""Confidence intervals, names and the time-series grid of the any-axis and claims sections."""

import math
import unittest

import support  # noqa: F401  (import path)
import numpy as np
import pandas as pd
from scipy import stats as sps

from swarmforage_analysis import labels, stats
from swarmforage_analysis.timeseries import collected_matrix, sampling_interval


class IntervalTest(unittest.TestCase):
    def test_mean_interval_is_the_t_interval(self):
        values = [3.0, 5.0, 4.0, 8.0, 6.0]
        mean, low, high = stats.mean_interval(values)
        half = sps.t.ppf(0.975, 4) * np.std(values, ddof=1) / math.sqrt(5)
        self.assertAlmostEqual(mean, 5.2)
        self.assertAlmostEqual(low, 5.2 - half)
        self.assertAlmostEqual(high, 5.2 + half)
        self.assertTrue(math.isnan(stats.mean_interval([1.0])[1]))

    def test_median_interval_covers_at_least_95_percent(self):
        # n = 50: the order-statistic interval is [x_(18), x_(33)], coverage 96.7 %
        values = np.arange(1.0, 51.0)
        median, low, high = stats.median_interval(values[::-1])
        self.assertEqual((median, low, high), (25.5, 18.0, 33.0))
        coverage = sps.binom.cdf(32, 50, 0.5) - sps.binom.cdf(17, 50, 0.5)
        self.assertGreaterEqual(coverage, 0.95)
        self.assertLess(sps.binom.cdf(31, 50, 0.5) - sps.binom.cdf(18, 50, 0.5), 0.95)  # k = 19
        self.assertTrue(math.isnan(stats.median_interval([1.0, 2.0, 3.0])[1]))  # n too small

    def test_bootstrap_is_deterministic_and_brackets_the_estimate(self):
        rng = np.random.default_rng(3)
        a, b = rng.normal(110, 10, 40), rng.normal(100, 10, 40)
        first = stats.bootstrap_interval(stats.relative_difference_pct, [a, b])
        self.assertEqual(first, stats.bootstrap_interval(stats.relative_difference_pct, [a, b]))
        estimate, low, high = first
        self.assertAlmostEqual(estimate, (a.mean() - b.mean()) / b.mean() * 100)
        self.assertLess(low, estimate)
        self.assertLess(estimate, high)

    def test_slope_is_linregress_with_its_interval(self):
        x = np.repeat([8.0, 10.0, 12.0, 14.0, 16.0], 4)
        y = 200.0 * x + np.random.default_rng(5).normal(0, 150, len(x))
        fit = stats.ols_fit(x, y)
        reference = sps.linregress(x, y)
        self.assertAlmostEqual(fit.slope, reference.slope)
        half = sps.t.ppf(0.975, len(x) - 2) * reference.stderr
        self.assertAlmostEqual(fit.ci_low, reference.slope - half)
        self.assertAlmostEqual(fit.ci_high, reference.slope + half)
        difference, low, high = stats.slope_difference(fit, fit)
        self.assertEqual(difference, 0.0)
        self.assertLess(low, 0.0)
        self.assertGreater(high, 0.0)


class LabelTest(unittest.TestCase):
    def test_paper_names(self):
        self.assertEqual(labels.algorithm_name("arpc"), "ARPC")
        self.assertEqual(labels.algorithm_name("arpc (authors-code)"), "ARPC (authors' code)")
        self.assertEqual(labels.axis_name("swarm.robots"), "Number of robots")
        self.assertEqual(labels.axis_name("cpfa.prob_switch_to_search"),
                         "CPFA prob switch to search")
        self.assertEqual(labels.humanize("cell_size_m"), "Cell size (m)")
        self.assertEqual(labels.facet_title({"resources.distribution": "clustered"}),
                         "Clustered distribution")
        self.assertEqual(labels.facet_title({"arena.size_m": 14.0, "swarm.robots": 8}),
                         "14 × 14 m arena, 8 robots")


class TimeSeriesGridTest(unittest.TestCase):
    def test_a_run_keeps_its_final_count_after_it_ends(self):
        series = pd.DataFrame({"run_id": [1, 1, 1, 2, 2, 2, 2],
                               "time_s": [0.0, 10.0, 14.5, 0.0, 10.0, 20.0, 30.0],
                               "collected": [0, 3, 5, 0, 1, 2, 4]})
        self.assertEqual(sampling_interval(series), 10.0)
        matrix = collected_matrix(series, [1, 2], 10.0, 30.0)
        # run 1 ended at 14.5 s with 5: counted from the next grid time (20 s) on
        np.testing.assert_array_equal(matrix, [[0, 3, 5, 5], [0, 1, 2, 4]])


if __name__ == "__main__":
    unittest.main()
