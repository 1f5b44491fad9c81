"""Statistics against values computed by hand from their formulas."""

import itertools
import math
import os
import unittest

import support  # noqa: F401  (import path)
import numpy as np
from matplotlib import cbook
from scipy import stats as sps

from swarmforage_analysis import stats

A = [12.0, 15.0, 11.0, 19.0, 14.0]
B = [22.0, 18.0, 25.0, 17.0, 29.0, 21.0]


def mean(values):
    return sum(values) / len(values)


def sample_variance(values):
    m = mean(values)
    return sum((v - m) ** 2 for v in values) / (len(values) - 1)


class TTestTest(unittest.TestCase):
    def test_welch_matches_the_formula(self):
        va, vb, na, nb = sample_variance(A), sample_variance(B), len(A), len(B)
        se_sq = va / na + vb / nb
        t = (mean(A) - mean(B)) / math.sqrt(se_sq)
        df = se_sq ** 2 / ((va / na) ** 2 / (na - 1) + (vb / nb) ** 2 / (nb - 1))
        p = 2.0 * sps.t.sf(abs(t), df)
        got_t, got_p = stats.t_test(A, B)  # Welch is the default
        self.assertAlmostEqual(got_t, t, places=10)
        self.assertAlmostEqual(got_p, p, places=12)

    def test_student_matches_the_pooled_formula(self):
        na, nb = len(A), len(B)
        pooled = ((na - 1) * sample_variance(A) + (nb - 1) * sample_variance(B)) / (na + nb - 2)
        t = (mean(A) - mean(B)) / math.sqrt(pooled * (1 / na + 1 / nb))
        p = 2.0 * sps.t.sf(abs(t), na + nb - 2)
        got_t, got_p = stats.t_test(A, B, welch=False)
        self.assertAlmostEqual(got_t, t, places=10)
        self.assertAlmostEqual(got_p, p, places=12)

    def test_welch_and_student_differ_for_unequal_variances(self):
        self.assertNotAlmostEqual(stats.t_test(A, B)[1], stats.t_test(A, B, welch=False)[1], 4)

    def test_undefined_cases_are_nan(self):
        self.assertTrue(math.isnan(stats.t_test([1.0], B)[1]))
        self.assertTrue(math.isnan(stats.t_test([3.0, 3.0], [3.0, 3.0])[1]))


class RankTestsTest(unittest.TestCase):
    def test_mann_whitney_u_and_exact_p_by_enumeration(self):
        a, b = [1.5, 4.0, 7.0], [2.0, 3.0, 5.0, 6.0]  # U at the centre: p = 1, exact or not
        u = sum(1.0 if x > y else 0.5 if x == y else 0.0 for x in a for y in b)
        pooled = sorted(a + b)
        rank = {v: i + 1 for i, v in enumerate(pooled)}
        all_u = []
        for chosen in itertools.combinations(range(1, len(pooled) + 1), len(a)):
            all_u.append(sum(chosen) - len(a) * (len(a) + 1) / 2)
        self.assertEqual(sum(rank[x] for x in a) - 6, u)
        centre = len(a) * len(b) / 2
        p = sum(abs(x - centre) >= abs(u - centre) for x in all_u) / len(all_u)
        got_u, got_p = stats.mann_whitney(a, b)
        self.assertEqual(got_u, u)
        self.assertAlmostEqual(got_p, p, places=12)

    def test_mann_whitney_agrees_with_scipy_and_the_cpp_test(self):
        """The cases C++'s sf::mann_whitney_u is held to (mann_whitney_scipy_test.cpp)."""
        with open(os.path.join(support.REPO, "tests", "data", "mann_whitney_cases.txt"),
                  encoding="utf-8") as handle:
            lines = [line.split() for line in handle if line.strip() and line[0] != "#"]
        self.assertGreaterEqual(len(lines), 24)
        for a, b, up in zip(lines[0::3], lines[1::3], lines[2::3]):
            self.assertEqual((a[0], b[0], up[0]), ("a", "b", "u"))
            a, b = [float(x) for x in a[1:]], [float(x) for x in b[1:]]
            u, p = stats.mann_whitney(a, b)
            self.assertEqual(u, float(up[1]))
            self.assertAlmostEqual(p, float(up[2]), delta=1e-12 + 1e-9 * float(up[2]))
            self.assertEqual(p, sps.mannwhitneyu(a, b, method="asymptotic").pvalue
                             if np.ptp(a + b) else 1.0)

    def test_wilcoxon_exact_p_by_enumerating_signs(self):
        x = [10.0, 12.5, 9.0, 14.0, 11.0, 13.0]
        y = [9.0, 10.0, 9.5, 10.0, 8.0, 7.0]
        d = [a - b for a, b in zip(x, y)]  # 1, 2.5, -0.5, 4, 3, 6: no ties, no zeros
        ranks = {v: i + 1 for i, v in enumerate(sorted(abs(v) for v in d))}
        w_plus = sum(ranks[abs(v)] for v in d if v > 0)
        w_minus = sum(ranks[abs(v)] for v in d if v < 0)
        w = min(w_plus, w_minus)
        sums = [sum(r for r, s in zip(range(1, 7), signs) if s)
                for signs in itertools.product([0, 1], repeat=6)]
        p = sum(min(s, 21 - s) <= w for s in sums) / len(sums)
        got_w, got_p = stats.wilcoxon_paired(x, y)
        self.assertEqual(got_w, w)
        self.assertAlmostEqual(got_p, p, places=12)

    def test_wilcoxon_all_zero_differences_is_nan(self):
        self.assertTrue(math.isnan(stats.wilcoxon_paired([1.0, 2.0], [1.0, 2.0])[1]))


class NotchAndStarsTest(unittest.TestCase):
    def test_notch_is_matplotlibs_and_the_formula(self):
        values = np.array([3.0, 7.0, 8.0, 5.0, 12.0, 14.0, 21.0, 13.0, 18.0])
        q1, med, q3 = np.percentile(values, [25, 50, 75])
        half = 1.57 * (q3 - q1) / math.sqrt(len(values))
        low, high = stats.notch_interval(values)
        self.assertAlmostEqual(low, med - half, places=12)
        self.assertAlmostEqual(high, med + half, places=12)
        mpl = cbook.boxplot_stats(values, bootstrap=None)[0]
        self.assertAlmostEqual(low, mpl["cilo"], places=12)
        self.assertAlmostEqual(high, mpl["cihi"], places=12)

    def test_stars_follow_the_papers_levels(self):
        cases = [(0.0009, "***"), (0.001, "**"), (0.0099, "**"), (0.01, "*"), (0.049, "*"),
                 (0.05, "-"), (0.7, "-"), (math.nan, "n/a")]
        for p, expected in cases:
            self.assertEqual(stats.significance_stars(p), expected, p)


class OlsTest(unittest.TestCase):
    def test_slope_and_ci_by_hand(self):
        x = [8.0, 8.0, 10.0, 12.0, 12.0, 14.0, 16.0, 16.0]
        y = [900.0, 1010.0, 1300.0, 1550.0, 1700.0, 2100.0, 2300.0, 2500.0]
        n, mx, my = len(x), mean(x), mean(y)
        sxx = sum((a - mx) ** 2 for a in x)
        slope = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sxx
        intercept = my - slope * mx
        rss = sum((b - intercept - slope * a) ** 2 for a, b in zip(x, y))
        se = math.sqrt(rss / (n - 2) / sxx)
        t_crit = sps.t.ppf(0.975, n - 2)
        fit = stats.ols_fit(x, y)
        self.assertAlmostEqual(fit.slope, slope, places=9)
        self.assertAlmostEqual(fit.intercept, intercept, places=7)
        self.assertAlmostEqual(fit.slope_se, se, places=9)
        self.assertAlmostEqual(fit.ci_low, slope - t_crit * se, places=9)
        self.assertAlmostEqual(fit.ci_high, slope + t_crit * se, places=9)
        tss = sum((b - my) ** 2 for b in y)
        self.assertAlmostEqual(fit.r_squared, 1 - rss / tss, places=12)

    def test_one_size_gives_no_slope(self):
        self.assertTrue(math.isnan(stats.ols_fit([14.0, 14.0, 14.0], [1.0, 2.0, 3.0]).slope))

    def test_two_points_give_a_slope_but_no_ci(self):
        fit = stats.ols_fit([8.0, 10.0], [100.0, 150.0])
        self.assertAlmostEqual(fit.slope, 25.0)
        self.assertTrue(math.isnan(fit.ci_low))


if __name__ == "__main__":
    unittest.main()
