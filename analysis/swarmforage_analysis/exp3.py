"""Experiment III style: time to 100 % vs arena size, OLS slope per 2x2 m step with 95 % CI."""

import math

import pandas as pd

from swarmforage_analysis import paper_values, stats
from swarmforage_analysis.document import Figure, Section, Table
from swarmforage_analysis.exp1 import boxplot_caption, boxplot_figure, measure_label
from swarmforage_analysis.model import (ARENA, COUNT, DISTRIBUTION, cap_facets, constant_value,
                                        facet_slug, facet_title, facets, format_value, title_of)
from swarmforage_analysis.plots import new_figure, scaling_points, slope_comparison
from swarmforage_analysis.render import PRINT_WIDTH_IN, save_figure

STEP_M = paper_values.EXP3_STEP_M


def fit_slopes(group, design):
    """{algorithm: OlsFit of measure_s on arena.size_m} over every run (censored at sim_time)."""
    fits = {}
    for algorithm in design.algorithms:
        runs = group[group["algorithm"] == algorithm]
        if not runs.empty:
            fits[algorithm] = stats.ols_fit(runs[ARENA], runs["measure_s"])
    return fits


def slope_rows(group, facet, fits):
    rows = []
    for algorithm, fit in fits.items():
        runs = group[group["algorithm"] == algorithm]
        published = paper_values.EXP3_SLOPE_PER_2M_STEP_S.get(algorithm.split(" ")[0], math.nan)
        rows.append(dict(
            facet, algorithm=algorithm, n_runs=fit.n, n_sizes=runs[ARENA].nunique(),
            n_censored=int(runs["censored"].sum()), slope_per_m_s=fit.slope,
            slope_per_2m_step_s=fit.slope * STEP_M, ci95_low_per_2m_step_s=fit.ci_low * STEP_M,
            ci95_high_per_2m_step_s=fit.ci_high * STEP_M, intercept_s=fit.intercept,
            r_squared=fit.r_squared, paper_slope_per_2m_step_s=published))
    return rows


def _scaling_figure(group, facet, design, fits, out_dir):
    stem = f"exp3_scaling_{facet_slug(facet)}"
    fig, ax = new_figure(PRINT_WIDTH_IN, 3.0)
    scaling_points(ax, group, design.algorithms, fits, STEP_M,
                   paper_values.EXP3_SLOPE_PER_2M_STEP_S)
    ax.set_ylabel(measure_label(design))
    ax.set_title(title_of(facet, group))
    save_figure(fig, out_dir, stem)
    n_censored = int(group["censored"].sum())
    censored = (f" {n_censored} run(s) did not reach 100 % and enter at their sim_time_s "
                "(censored)." if n_censored else "")
    return Figure(stem, f"Experiment III (the paper's Fig. 5), {facet_title(facet)}: "
                  f"{design.measure} vs arena side; points = median, bars = interquartile range "
                  "per algorithm and size; solid lines = our least-squares fit over all runs "
                  "(scipy.stats.linregress), dashed = the paper's slope (ARPC 404 s, GPFA 519 s "
                  "per 2×2 m step) drawn through our line's centre; legend = slopes per 2×2 m "
                  "step (95 % CIs in exp3_slopes.csv)." + censored)


def _slope_figure(rows, facet, design, out_dir, group):
    stem = f"exp3_slopes_{facet_slug(facet)}"
    fig, ax = new_figure(PRINT_WIDTH_IN * 0.62, 2.6)
    slope_comparison(ax, rows, design.algorithms)
    ax.set_title(title_of(facet, group))
    save_figure(fig, out_dir, stem)
    return Figure(stem, f"Experiment III, {facet_title(facet)}: extra time to collect 100 % per "
                  "2×2 m step of the arena, ours (slope of scipy.stats.linregress over all runs, "
                  "95 % CI = slope ± t(0.975, n−2)·stderr) beside the paper's (§6.3; CPFA not "
                  "published).")


SLOPES_CAPTION = (
    "Least-squares fit (scipy.stats.linregress) of the {measure} on the arena side over all runs "
    "of each algorithm: slope per metre and per 2×2 m step (= 2 × slope per metre), 95 % CI = "
    "slope ± t(0.975, n−2) × linregress's stderr; paper_slope_per_2m_step_s: the paper's §6.3 "
    "(ARPC 404 s, GPFA 519 s; CPFA not published). With the same number of runs per size the "
    "slope equals the slope through the per-size means.")


def _paper_setting_note(done):
    distribution = constant_value(done, DISTRIBUTION)
    count = constant_value(done, COUNT)
    if distribution == paper_values.EXP3_DISTRIBUTION and count == paper_values.EXP3_RESOURCE_COUNT:
        return None
    return (f"The paper's Experiment III uses {paper_values.EXP3_RESOURCE_COUNT} "
            f"{paper_values.EXP3_DISTRIBUTION} resources; this sweep has {DISTRIBUTION} = "
            f"{distribution if distribution is not None else 'varying'}, {COUNT} = "
            f"{count if count is not None else 'varying'}: the published slopes are for "
            "reference only.")


def exp3_section(done, design, comparisons, out_dir, welch):
    section = Section("Experiment III: time to collect 100 % vs arena size")
    notes, rows = [], []
    facet_columns = [c for c in design.cell_columns if c != ARENA]
    for facet, group in cap_facets(facets(done, facet_columns), notes, "Experiment III"):
        fits = fit_slopes(group, design)
        section.add(_scaling_figure(group, facet, design, fits, out_dir))
        stem = f"exp3_boxplot_{facet_slug(facet)}"
        boxplot_figure(group, facet, design, comparisons, ARENA, "Arena size (m)", out_dir, stem,
                       x_labels=lambda sizes: [f"{format_value(x)}×{format_value(x)}"
                                               for x in sizes])
        section.add(Figure(stem, boxplot_caption(f"Experiment III, {facet_title(facet)}", group,
                                                 design, welch, "arena size")))
        facet_rows = slope_rows(group, facet, fits)
        if any(math.isfinite(r["slope_per_2m_step_s"]) for r in facet_rows):
            section.add(_slope_figure([r for r in facet_rows
                                       if math.isfinite(r["slope_per_2m_step_s"])], facet,
                                      design, out_dir, group))
        rows += facet_rows
        short = [a for a in fits if group.loc[group["algorithm"] == a, ARENA].nunique() < 2]
        if short:
            notes.append(f"{facet_title(facet)}: {', '.join(short)} ran at fewer than 2 arena "
                         "sizes, so no slope is fitted.")
    section.add(Table("exp3_slopes", SLOPES_CAPTION.format(measure=design.measure),
                      pd.DataFrame(rows)))
    note = _paper_setting_note(done)
    for text in notes + ([note] if note else []):
        section.text(text)
    return section
