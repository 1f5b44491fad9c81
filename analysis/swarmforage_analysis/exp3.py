"""Experiment III style: time to 100 % vs arena size, OLS slope per 2x2 m step with 95 % CI."""

import math

import pandas as pd

from swarmforage_analysis import paper_values, stats
from swarmforage_analysis.document import Figure, Section, Table
from swarmforage_analysis.exp1 import boxplot_caption, boxplot_figure, measure_label
from swarmforage_analysis.model import (ARENA, COUNT, DISTRIBUTION, cap_facets, constant_value,
                                        facet_slug, facet_title, facets)
from swarmforage_analysis.plots import new_figure, scaling_points
from swarmforage_analysis.render import save_figure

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
    fig, ax = new_figure(7.0, 4.5)
    scaling_points(ax, group, design.algorithms, fits, STEP_M)
    ax.set_ylabel(measure_label(design))
    ax.set_title(f"{facet_title(facet)} (n = {len(group)} runs)", fontsize=10)
    save_figure(fig, out_dir, stem)
    n_censored = int(group["censored"].sum())
    censored = (f" {n_censored} run(s) did not reach 100 % and enter at their sim_time_s "
                "(censored)." if n_censored else "")
    return Figure(stem, f"Experiment III, {facet_title(facet)}: {design.measure} vs arena side; "
                  "points = median, bars = interquartile range per algorithm and size; lines = "
                  "OLS fit over all runs, legend = slope per 2×2 m step (see exp3_slopes.csv for "
                  "the 95 % CI)." + censored)


SLOPES_CAPTION = (
    "OLS fit of the {measure} on the arena side over all runs of each algorithm: slope per metre "
    "and per 2×2 m step (= 2 × slope per metre), 95 % CI from the t distribution with n−2 degrees "
    "of freedom on the slope's standard error; paper_slope_per_2m_step_s: the paper's §6.3 "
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
    section = Section("Experiment III: time to 100 % vs arena size")
    notes, rows = [], []
    facet_columns = [c for c in design.cell_columns if c != ARENA]
    for facet, group in cap_facets(facets(done, facet_columns), notes, "Experiment III"):
        fits = fit_slopes(group, design)
        section.add(_scaling_figure(group, facet, design, fits, out_dir))
        stem = f"exp3_boxplot_{facet_slug(facet)}"
        boxplot_figure(group, facet, design, comparisons, ARENA, "arena side (m)", out_dir, stem)
        section.add(Figure(stem, boxplot_caption(f"Experiment III, {facet_title(facet)}", group,
                                                 design, welch, "arena size")))
        rows += slope_rows(group, facet, fits)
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
