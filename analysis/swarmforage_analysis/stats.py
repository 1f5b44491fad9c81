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
    """scipy.stats.mannwhitneyu, two-sided, method="asymptotic" (normal approximation with the
    tie and continuity corrections): the same test as the C++ sf::mann_whitney_u behind
    bench-fidelity, so both give the same p for the same data (tests/data/mann_whitney.json).
    Returns (U of the first sample, p)."""
    a, b = _clean(a), _clean(b)
    if len(a) < 1 or len(b) < 1:
        return math.nan, math.nan
    if np.ptp(np.concatenate([a, b])) == 0:  # every value tied: no evidence either way
        return float(len(a) * len(b) / 2.0), 1.0
    result = sps.mannwhitneyu(a, b, alternative="two-sided", method="asymptotic")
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
    """Least-squares line of y on x by scipy.stats.linregress; the slope's CI is
    slope +/- t_{(1+c)/2, n-2} * stderr (linregress's standard error of the slope).

    Needs at least 2 distinct x; the CI needs n >= 3 (NaN otherwise).
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    keep = np.isfinite(x) & np.isfinite(y)
    x, y = x[keep], y[keep]
    n = len(x)
    if n < 2 or np.ptp(x) == 0:
        return OlsFit(n, math.nan, math.nan, math.nan, math.nan, math.nan, math.nan)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # constant y: r is undefined, the slope is 0
        result = sps.linregress(x, y)
    slope, intercept = float(result.slope), float(result.intercept)
    r_squared = float(result.rvalue) ** 2 if np.ptp(y) > 0 else math.nan
    if n < 3:
        return OlsFit(n, slope, intercept, math.nan, math.nan, math.nan, r_squared)
    slope_se = float(result.stderr)
    t_crit = float(sps.t.ppf(0.5 + confidence / 2.0, n - 2))
    return OlsFit(n, slope, intercept, slope_se, slope - t_crit * slope_se,
                  slope + t_crit * slope_se, r_squared)


def slope_difference(fit_a, fit_b, confidence=CONFIDENCE):
    """(difference a - b, CI low, CI high) of two independent fits' slopes: SE = sqrt(se_a^2 +
    se_b^2), t with n_a + n_b - 4 degrees of freedom."""
    if not (math.isfinite(fit_a.slope_se) and math.isfinite(fit_b.slope_se)):
        return math.nan, math.nan, math.nan
    difference = fit_a.slope - fit_b.slope
    se = math.hypot(fit_a.slope_se, fit_b.slope_se)
    t_crit = float(sps.t.ppf(0.5 + confidence / 2.0, fit_a.n + fit_b.n - 4))
    return difference, difference - t_crit * se, difference + t_crit * se


def mean_interval(values, confidence=CONFIDENCE):
    """(mean, low, high): the t interval of the mean; NaN limits with fewer than 2 values."""
    values = _clean(values)
    if len(values) == 0:
        return math.nan, math.nan, math.nan
    mean = float(values.mean())
    if len(values) < 2:
        return mean, math.nan, math.nan
    half = float(sps.t.ppf(0.5 + confidence / 2.0, len(values) - 1)) * float(
        values.std(ddof=1)) / math.sqrt(len(values))
    return mean, mean - half, mean + half


def median_interval(values, confidence=CONFIDENCE):
    """(median, low, high): the distribution-free interval of the median from order
    statistics (binomial, at least `confidence` coverage); NaN limits when n is too small."""
    values = np.sort(_clean(values))
    n = len(values)
    if n == 0:
        return math.nan, math.nan, math.nan
    median = float(np.median(values))
    alpha = 1.0 - confidence
    # largest k with P(Binomial(n, 1/2) < k) <= alpha / 2: the interval is [x_(k), x_(n+1-k)]
    k = int(sps.binom.ppf(alpha / 2.0, n, 0.5))
    while k > 0 and sps.binom.cdf(k - 1, n, 0.5) > alpha / 2.0:
        k -= 1
    if k < 1:
        return median, math.nan, math.nan
    return median, float(values[k - 1]), float(values[n - k])


BOOTSTRAP_RESAMPLES = 2000
BOOTSTRAP_SEED = 20251


def bootstrap_interval(statistic, samples, confidence=CONFIDENCE,
                       resamples=BOOTSTRAP_RESAMPLES, seed=BOOTSTRAP_SEED):
    """(estimate, low, high): `statistic(*samples)` and its percentile bootstrap interval, each
    sample resampled with replacement on its own (independent groups). Deterministic (fixed
    seed), so the same store gives the same report."""
    samples = [_clean(sample) for sample in samples]
    if any(len(sample) == 0 for sample in samples):
        return math.nan, math.nan, math.nan
    estimate = float(statistic(*samples))
    if any(len(sample) < 2 for sample in samples):
        return estimate, math.nan, math.nan
    rng = np.random.default_rng(seed)
    draws = [sample[rng.integers(0, len(sample), size=(resamples, len(sample)))]
             for sample in samples]
    with np.errstate(divide="ignore", invalid="ignore"):
        values = np.asarray(statistic(*draws, axis=1), dtype=float)
    values = values[np.isfinite(values)]
    if len(values) == 0:
        return estimate, math.nan, math.nan
    tail = (1.0 - confidence) / 2.0 * 100.0
    low, high = np.percentile(values, [tail, 100.0 - tail])
    return estimate, float(low), float(high)


def relative_difference_pct(a, b, axis=None):
    """(mean(a) - mean(b)) / mean(b) * 100 %, vectorised over resamples with axis=1."""
    mean_a, mean_b = np.mean(a, axis=axis), np.mean(b, axis=axis)
    return (mean_a - mean_b) / mean_b * 100.0


def endgame_improvement_pct(gpfa_90_100_s, arpc_90_100_s):
    """The paper's Table 2 endgame improvement: (GPFA - ARPC) / GPFA * 100 %."""
    if not (math.isfinite(gpfa_90_100_s) and math.isfinite(arpc_90_100_s)) or gpfa_90_100_s == 0:
        return math.nan
    return (gpfa_90_100_s - arpc_90_100_s) / gpfa_90_100_s * 100.0
