"""Pairwise algorithm comparisons per cell: the paper's t-test, Mann-Whitney U, paired Wilcoxon.

A "cell" here is one combination of the non-algorithm axes. Runs of two algorithms in the same
cell with the same replicate share a seed and therefore a resource layout, so the Wilcoxon test
pairs them by replicate (and the table says whether their seeds really match).
"""

import itertools

import pandas as pd

from swarmforage_analysis import stats
from swarmforage_analysis.model import facets


def t_test_name(welch):
    return ("Welch's t-test (scipy.stats.ttest_ind, equal_var=False)" if welch
            else "Student's t-test (scipy.stats.ttest_ind, equal_var=True)")


def compare_two(a, b, welch, value="measure_s"):
    """Statistics of two algorithms' runs in one cell (frames with replicate/seed/value)."""
    t_stat, t_p = stats.t_test(a[value], b[value], welch=welch)
    u_stat, u_p = stats.mann_whitney(a[value], b[value])
    pairs = pd.merge(a.drop_duplicates("replicate")[["replicate", "seed", value]],
                     b.drop_duplicates("replicate")[["replicate", "seed", value]],
                     on="replicate", suffixes=("_a", "_b"))
    _, w_p = stats.wilcoxon_paired(pairs[value + "_a"], pairs[value + "_b"])
    return {
        "n_a": len(a), "n_b": len(b),
        "censored_a": int(a["censored"].sum()), "censored_b": int(b["censored"].sum()),
        "median_a_s": a[value].median(), "median_b_s": b[value].median(),
        "mean_a_s": a[value].mean(), "mean_b_s": b[value].mean(),
        "t_stat": t_stat, "t_test_p": t_p, "stars": stats.significance_stars(t_p),
        "mann_whitney_u": u_stat, "mann_whitney_p": u_p,
        "wilcoxon_pairs": len(pairs), "wilcoxon_p": w_p,
        "pair_seeds_match": bool(len(pairs)) and bool((pairs["seed_a"] == pairs["seed_b"]).all()),
    }


def pairwise_table(done, design, welch, value="measure_s"):
    """One row per (cell, algorithm pair) in plot order; empty if fewer than 2 algorithms."""
    rows = []
    for facet, group in facets(done, design.cell_columns):
        present = [a for a in design.algorithms if (group["algorithm"] == a).any()]
        for first, second in itertools.combinations(present, 2):
            row = dict(facet)
            row.update({"algorithm_a": first, "algorithm_b": second})
            row.update(compare_two(group[group["algorithm"] == first],
                                   group[group["algorithm"] == second], welch, value))
            rows.append(row)
    return pd.DataFrame(rows)


def comparisons_caption(welch, measure):
    return (f"Pairwise comparisons per cell of the {measure} (censored runs at sim_time_s): "
            f"t_test_p from {t_test_name(welch)}, the paper's test; stars from that p "
            "(*** p<0.001, ** p<0.01, * p<0.05, - n.s.); mann_whitney_p from "
            "scipy.stats.mannwhitneyu (two-sided); wilcoxon_p from scipy.stats.wilcoxon on runs "
            "paired by replicate (same seed, same layout), over wilcoxon_pairs pairs.")
