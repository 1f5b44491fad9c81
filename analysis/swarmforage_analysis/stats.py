"""Statistics used by the report: the paper's t-test and stars, rank tests, notches, OLS slopes.

Every function takes plain sequences and returns floats (NaN when a test is undefined), so the
figure and table code never has to catch scipy's errors.
"""

import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy import stats as sps

from swarmforage_analysis import paper_values

# matplotlib's notch (bootstrap off): median +/- 1.57 * IQR / sqrt(n), the 95 % CI of the median.
NOTCH_FACTOR = 1.57
CONFIDENCE = 0.95


def significance_stars(p_value):
    """'***' p<0.001, '**' p<0.01, '*' p<0.05, '-' otherwise, 'n/a' when p is NaN."""
    if p_value is None or not math.isfinite(p_value):
        return "n/a"
    for threshold, label in paper_values.SIGNIFICANCE_LEVELS:
        if p_value < threshold:
            return label
    return paper_values.NOT_SIGNIFICANT


def _clean(values):
    array = np.asarray(values, dtype=float)
    return array[np.isfinite(array)]


def t_test(a, b, welch=True):
    """scipy.stats.ttest_ind, two-sided; Welch (equal_var=False) unless welch=False.

    Returns (t statistic, p). NaN when a sample has fewer than 2 values or both are constant.
    """
    a, b = _clean(a), _clean(b)
    if len(a) < 2 or len(b) < 2:
        return math.nan, math.nan
    if np.ptp(a) == 0 and np.ptp(b) == 0:
        return math.nan, math.nan
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "precision loss" when one sample is constant
        result = sps.ttest_ind(a, b, equal_var=not welch)
    return float(result.statistic), float(result.pvalue)


def mann_whitney(a, b):
    """scipy.stats.mannwhitneyu, two-sided. Returns (U of the first sample, p)."""
    a, b = _clean(a), _clean(b)
    if len(a) < 1 or len(b) < 1:
        return math.nan, math.nan
    result = sps.mannwhitneyu(a, b, alternative="two-sided")
    return float(result.statistic), float(result.pvalue)


def wilcoxon_paired(x, y):
    """scipy.stats.wilcoxon on paired samples (x[i] with y[i]), two-sided. Returns (W, p).

    NaN when fewer than 2 pairs or every difference is zero.
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    keep = np.isfinite(x) & np.isfinite(y)
    difference = x[keep] - y[keep]
    if len(difference) < 2 or np.all(difference == 0):
        return math.nan, math.nan
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # small-sample / ties warnings: the p is still reported
        result = sps.wilcoxon(difference)
    return float(result.statistic), float(result.pvalue)


def notch_interval(values):
    """(low, high) of the notch matplotlib draws with bootstrap off."""
    values = _clean(values)
    if len(values) == 0:
        return math.nan, math.nan
    q1, median, q3 = np.percentile(values, [25, 50, 75])
    half_width = NOTCH_FACTOR * (q3 - q1) / math.sqrt(len(values))
    return float(median - half_width), float(median + half_width)


@dataclass
class OlsFit:
    """y = intercept + slope * x fitted by least squares, with the slope's t-based CI."""

    n: int
    slope: float
    intercept: float
    slope_se: float
    ci_low: float
    ci_high: float
    r_squared: float


def ols_fit(x, y, confidence=CONFIDENCE):
    """Ordinary least squares of y on x; CI = slope +/- t_{(1+c)/2, n-2} * SE(slope).

    Needs at least 2 distinct x; the CI needs n >= 3 (NaN otherwise).
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    keep = np.isfinite(x) & np.isfinite(y)
    x, y = x[keep], y[keep]
    n = len(x)
    if n < 2 or np.ptp(x) == 0:
        return OlsFit(n, math.nan, math.nan, math.nan, math.nan, math.nan, math.nan)
    x_mean, y_mean = x.mean(), y.mean()
    sxx = float(np.sum((x - x_mean) ** 2))
    slope = float(np.sum((x - x_mean) * (y - y_mean)) / sxx)
    intercept = float(y_mean - slope * x_mean)
    residual_ss = float(np.sum((y - intercept - slope * x) ** 2))
    total_ss = float(np.sum((y - y_mean) ** 2))
    r_squared = 1.0 - residual_ss / total_ss if total_ss > 0 else math.nan
    if n < 3:
        return OlsFit(n, slope, intercept, math.nan, math.nan, math.nan, r_squared)
    slope_se = math.sqrt(residual_ss / (n - 2) / sxx)
    t_crit = float(sps.t.ppf(0.5 + confidence / 2.0, n - 2))
    return OlsFit(n, slope, intercept, slope_se, slope - t_crit * slope_se,
                  slope + t_crit * slope_se, r_squared)


def endgame_improvement_pct(gpfa_90_100_s, arpc_90_100_s):
    """The paper's Table 2 endgame improvement: (GPFA - ARPC) / GPFA * 100 %."""
    if not (math.isfinite(gpfa_90_100_s) and math.isfinite(arpc_90_100_s)) or gpfa_90_100_s == 0:
        return math.nan
    return (gpfa_90_100_s - arpc_90_100_s) / gpfa_90_100_s * 100.0
