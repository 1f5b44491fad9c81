"""Any sweep: every measure against every axis the sweep varies.

Measures (per finished run): the completion time (last delivery), the paper's time to collect
100 %, the last pickup, the 10 %, ..., 90 % pickup milestones, and every numeric telemetry value
in the runs' `extras` JSON. Times a run did not reach are censored at the time limit,
run.max_time_s (or its sim_time_s if later), counted in the tables: a run that ended early
because every robot had failed (failures.*) would never have reached them.

- Numeric axis (swarm.robots, arena.size_m, resources.count, any numeric cpfa.* key...): the
  mean (or median, --center) of each measure per axis value with its 95 % confidence band, one
  line per algorithm (or, for one algorithm, per value of another axis); one set of figures per
  combination of the remaining axes.
- Categorical axis (resources.distribution, arpc.variant, any choice key): notched box plots of
  the time to collect 100 % per value, with t-test stars between the algorithms (or, for one
  algorithm, between the values).
"""

import itertools
import json
import math
import re

import numpy as np
import pandas as pd

from swarmforage_analysis import stats
from swarmforage_analysis.comparisons import t_test_name
from swarmforage_analysis.document import Figure, Section, Table
from swarmforage_analysis.exp1 import BOX_NOTE, STAR_KEY, measure_label
from swarmforage_analysis.labels import algorithm_name, axis_name, humanize, value_name
from swarmforage_analysis.model import (ALGORITHM_AXES, MAX_FACETS, MILESTONE_STEPS, colour_of,
                                        facet_slug, facet_title, facets, milestone_table, title_of)
from swarmforage_analysis.plots import (FALLBACK_LINE_COLOURS, band_lines, grid_legend,
                                        grouped_boxplot, numeric_ticks, panel_grid)
from swarmforage_analysis.render import PRINT_WIDTH_IN, save_figure, plt

CENTERS = ("mean", "median")
TELEMETRY_PANELS_PER_FIGURE = 20
MAX_CATEGORY_PANELS = 12


class Measure:
    """One measure: its column in the measures frame, its label, whether it is a time that
    runs may not reach (censored) and which figure group it belongs to."""

    def __init__(self, column, label, group, censored=None):
        self.column, self.label, self.group, self.censored = column, label, group, censored


def _slug(text):
    return re.sub(r"[^A-Za-z0-9._-]+", "_", str(text).split(".")[-1]).strip("_") or "axis"


def telemetry_keys(done):
    """Numeric keys of the runs' extras JSON, in order of first appearance; and the values."""
    keys, values = [], []
    for text in done["extras"]:
        try:
            extras = json.loads(text) if isinstance(text, str) else {}
        except json.JSONDecodeError:
            extras = {}
        row = {}
        if isinstance(extras, dict):
            for key, value in extras.items():
                if isinstance(value, (int, float)) and not isinstance(value, bool):
                    row[key] = float(value)
                    if key not in keys:
                        keys.append(key)
        values.append(row)
    return keys, pd.DataFrame(values, index=done.index, columns=keys, dtype=float)


def run_measures(data, done, design):
    """(frame of measures, index = done.index; list of Measure). Censored times are at the
    time limit; a column '<measure>__censored' marks them."""
    frame = pd.DataFrame(index=done.index)
    measures = []
    sim_time = done["sim_time_s"].astype(float)
    if "run.max_time_s" in done.columns:  # a run whose robots all failed ends before the limit
        sim_time = np.maximum(sim_time, done["run.max_time_s"].astype(float))

    def add_time(column, label, group, reached):
        frame[column] = reached.fillna(sim_time)
        frame[column + "__censored"] = reached.isna()
        measures.append(Measure(column, label, group, column + "__censored"))

    add_time("completion_s", "Completion time, last delivery (s)", "main",
             done["completion_s"].astype(float))
    add_time("time_100_s", measure_label(design), "main", done["time_100_s"].astype(float))
    frame["last_pickup_s"] = done["last_pickup_s"].astype(float)
    measures.append(Measure("last_pickup_s", "Last pickup (s)", "milestones"))
    if design.milestone_kind:
        table = milestone_table(data.milestones, design.milestone_kind)
        times = table.reindex(done["run_id"]).set_axis(done.index, axis=0)
        verb = "collect" if design.milestone_kind == "pickup" else "deliver"
        for k in MILESTONE_STEPS[:-1]:
            add_time(f"{design.milestone_kind}_{10 * k}pct_s", f"Time to {verb} {10 * k} % (s)",
                     "milestones", times[k].astype(float))
    keys, telemetry = telemetry_keys(done)
    for key in keys:
        column = "extras." + key
        frame[column] = telemetry[key]
        measures.append(Measure(column, humanize(key), "telemetry"))
    return frame, measures


def _summaries(values, censored):
    values = np.asarray(values, dtype=float)
    finite = np.isfinite(values)
    mean, mean_low, mean_high = stats.mean_interval(values[finite])
    median, median_low, median_high = stats.median_interval(values[finite])
    return {"n": int(finite.sum()),
            "n_censored": int(np.asarray(censored)[finite].sum()) if censored is not None else 0,
            "mean": mean, "mean_ci_low": mean_low, "mean_ci_high": mean_high,
            "median": median, "median_ci_low": median_low, "median_ci_high": median_high,
            "sd": float(np.std(values[finite], ddof=1)) if finite.sum() > 1 else math.nan}


def axis_stats(done, measures_frame, measures, keys):
    """One row per combination of `keys` and measure: n, censored, mean and median with their
    95 % intervals, sd."""
    rows = []
    for cell, group in done.groupby(keys, sort=True):
        cell = cell if isinstance(cell, tuple) else (cell,)
        for measure in measures:
            values = measures_frame.loc[group.index, measure.column]
            if not np.isfinite(values.to_numpy(dtype=float)).any():
                continue
            censored = (measures_frame.loc[group.index, measure.censored].to_numpy()
                        if measure.censored else None)
            row = dict(zip(keys, cell))
            row["measure"] = measure.column
            row.update(_summaries(values.to_numpy(dtype=float), censored))
            rows.append(row)
    return pd.DataFrame(rows)


def classify_axes(done, design):
    """(numeric axes, categorical axes) among the varying non-algorithm axes."""
    numeric, categorical = [], []
    for column in design.cell_columns:
        values = done[column].dropna()
        if pd.api.types.is_numeric_dtype(values) and not pd.api.types.is_bool_dtype(values):
            numeric.append(column)
        else:
            categorical.append(column)
    return numeric, categorical


def _line_layout(design, others):
    """(line column, facet columns): lines per algorithm when the sweep has several, otherwise
    per value of the first other axis."""
    if len(design.algorithms) > 1 or not others:
        return "algorithm", others
    return others[0], others[1:]


def _line_names(line_column, lines):
    return [algorithm_name(v) if line_column == "algorithm" else value_name(line_column, v)
            for v in lines]


def _line_colours(line_column, lines, design):
    if line_column == "algorithm":
        return [colour_of(a, design.algorithms) for a in lines]
    return [FALLBACK_LINE_COLOURS[k % len(FALLBACK_LINE_COLOURS)] for k in range(len(lines))]


def _panels(fig, axes, stats_rows, measures, x_column, line_column, lines, design, center,
            x_values):
    names = _line_names(line_column, lines)
    colours = _line_colours(line_column, lines, design)
    for ax, measure in zip(axes, measures):
        rows = stats_rows[stats_rows["measure"] == measure.column]
        band_lines(ax, rows, x_column, line_column, lines, colours, names, center)
        ax.set_title(measure.label, fontsize=7.5)
        numeric_ticks(ax, x_values, x_column)
        ax.tick_params(labelsize=6.5)
    for ax in axes[-min(len(axes), 5):]:
        ax.set_xlabel(axis_name(x_column), fontsize=7)
    handles, labels = axes[0].get_legend_handles_labels()
    grid_legend(fig, handles, labels,
                axis_name(line_column) if line_column != "algorithm" else None)


def _varies(rows):
    """True if a measure's centre is not the same at every point (a constant is not drawn; it
    stays in the table)."""
    values = rows["mean"].to_numpy(dtype=float)
    values = values[np.isfinite(values)]
    return len(values) > 0 and np.ptp(values) > 0


def _figure_caption(what, x_column, line_column, center, facet, n_runs, censored_note):
    band = ("mean, band = 95 % t interval of the mean" if center == "mean" else
            "median, band = 95 % distribution-free interval of the median (order statistics)")
    lines = ("one line per algorithm" if line_column == "algorithm" else
             f"one line per {axis_name(line_column).lower()}")
    return (f"{what} against {axis_name(x_column).lower()}, {facet_title(facet)} "
            f"(n = {n_runs} runs): {lines}; point = {band}." + censored_note)


def numeric_axis_section(data, done, design, measures_frame, measures, x_column, out_dir,
                         center, notes):
    others = [c for c in design.cell_columns if c != x_column]
    line_column, facet_columns = _line_layout(design, others)
    section = Section(f"{axis_name(x_column)}: every measure")
    keys = facet_columns + [x_column, line_column]
    table = axis_stats(done, measures_frame, measures, keys)
    groups = facets(done, facet_columns)
    if len(groups) > MAX_FACETS:
        notes.append(f"{axis_name(x_column)}: only the first {MAX_FACETS} of {len(groups)} "
                     "combinations of the other axes are drawn (all are in the table).")
    axis = _slug(x_column)
    x_values = sorted(done[x_column].dropna().unique())
    for facet, group in groups[:MAX_FACETS]:
        rows = table
        for column, value in facet.items():
            rows = rows[rows[column] == value]
        lines = [v for v in (design.algorithms if line_column == "algorithm"
                             else sorted(group[line_column].unique()))
                 if (group[line_column] == v).any()]
        slug = facet_slug(facet)
        for group_name, title, stem_suffix in (("main", "Completion and time to collect 100 %", ""),
                                               ("milestones", "Last pickup and milestones",
                                                "_milestones")):
            chosen = [m for m in measures if m.group == group_name
                      and (rows["measure"] == m.column).any()]
            if not chosen:
                continue
            columns = 2 if group_name == "main" else 4
            fig, axes = panel_grid(len(chosen), columns, 1.9 if group_name == "main" else 1.3,
                                   PRINT_WIDTH_IN * (1.0 if group_name == "main" else 1.45))
            _panels(fig, axes, rows, chosen, x_column, line_column, lines, design, center,
                    x_values)
            stem = f"axis_{axis}_{slug}{stem_suffix}"
            save_figure(fig, out_dir, stem, tight=False)
            censored = int(sum(measures_frame.loc[group.index, m.censored].sum()
                               for m in chosen if m.censored))
            note = (f" {censored} time(s) not reached are counted at the time limit "
                    "(censored; n_censored in the table)." if censored else "")
            section.add(Figure(stem, _figure_caption(title, x_column, line_column, center, facet,
                                                     len(group), note)))
        telemetry = [m for m in measures if m.group == "telemetry"
                     and _varies(rows[rows["measure"] == m.column])]
        for part, start in enumerate(range(0, len(telemetry), TELEMETRY_PANELS_PER_FIGURE)):
            chosen = telemetry[start:start + TELEMETRY_PANELS_PER_FIGURE]
            fig, axes = panel_grid(len(chosen), 5, 1.05, PRINT_WIDTH_IN * 1.45)
            _panels(fig, axes, rows, chosen, x_column, line_column, lines, design, center,
                    x_values)
            stem = f"axis_{axis}_{slug}_telemetry{part + 1}"
            save_figure(fig, out_dir, stem, tight=False)
            section.add(Figure(stem, _figure_caption(
                f"Telemetry ({start + 1}–{start + len(chosen)} of {len(telemetry)} values of the "
                "runs' extras)", x_column, line_column, center, facet, len(group), "")))
    section.add(Table(f"axis_{axis}", STATS_CAPTION.format(axis=x_column), table, max_rows=0))
    return section


STATS_CAPTION = (
    "Every measure per value of {axis} (and of the other axes): n runs with a value, n_censored "
    "(times not reached, counted at sim_time_s), mean with its 95 % t interval, median with its "
    "95 % distribution-free interval (order statistics), sd. measure: completion_s, time_100_s, "
    "last_pickup_s, <kind>_<k>pct_s milestones, extras.<key> telemetry.")


def _category_tests(group, x_column, hue_column, hues, welch):
    """Stars {(x, hue a, hue b): label} and test rows between each pair of hues per x."""
    stars, rows = {}, []
    for x_value, at in group.groupby(x_column, sort=True):
        present = [h for h in hues if (at[hue_column] == h).any()]
        for first, second in itertools.combinations(present, 2):
            a = at.loc[at[hue_column] == first, "measure_s"]
            b = at.loc[at[hue_column] == second, "measure_s"]
            _, t_p = stats.t_test(a, b, welch=welch)
            _, u_p = stats.mann_whitney(a, b)
            stars[(x_value, first, second)] = stats.significance_stars(t_p)
            rows.append({x_column: x_value, "a": first, "b": second, "n_a": len(a),
                         "n_b": len(b), "mean_a_s": a.mean(), "mean_b_s": b.mean(),
                         "t_test_p": t_p, "stars": stars[(x_value, first, second)],
                         "mann_whitney_p": u_p})
    return stars, rows


def categorical_axis_section(done, design, measures_frame, measures, c_column, out_dir, welch,
                             notes):
    """Box plots of the time to collect 100 % per value of c_column, one panel per combination
    of the other axes; stars between algorithms (between values for one algorithm)."""
    others = [c for c in design.cell_columns if c != c_column]
    section = Section(f"{axis_name(c_column)}: time to collect 100 % by value")
    groups = facets(done, others)
    if len(groups) > MAX_CATEGORY_PANELS:
        notes.append(f"{axis_name(c_column)}: only the first {MAX_CATEGORY_PANELS} of "
                     f"{len(groups)} combinations of the other axes are drawn.")
        groups = groups[:MAX_CATEGORY_PANELS]
    one_algorithm = len(design.algorithms) < 2
    columns = min(3, len(groups))
    fig, axes = panel_grid(len(groups), columns, 2.0,
                           PRINT_WIDTH_IN * (1.0 if len(groups) == 1 else 1.45), top_in=0.5,
                           left_in=0.62, column_gap_in=0.45, row_gap_in=0.62)
    test_rows = []
    for ax, (facet, group) in zip(axes, groups):
        if one_algorithm:  # the values become the boxes, all in one group
            frame = group.assign(_all="all")
            hues = sorted(group[c_column].unique())
            stars, rows = _category_tests(frame, "_all", c_column, hues, welch)
            grouped_boxplot(ax, frame, "_all", hues, stars, hue_column=c_column,
                            x_labels=lambda _v: [algorithm_name(design.algorithms[0])],
                            legend=False)
            legend = ([plt.Rectangle((0, 0), 1, 1, color=colour_of(h, hues), alpha=0.75)
                       for h in hues], [value_name(c_column, h) for h in hues])
        else:
            stars, rows = _category_tests(group, c_column, "algorithm", design.algorithms, welch)
            grouped_boxplot(ax, group, c_column, design.algorithms, stars, legend=False)
            legend = ([plt.Rectangle((0, 0), 1, 1, color=colour_of(a, design.algorithms),
                                     alpha=0.75) for a in design.algorithms],
                      [algorithm_name(a) for a in design.algorithms])
            if ax in axes[-columns:]:
                ax.set_xlabel(axis_name(c_column), fontsize=7)
        for row in rows:
            row.update(facet)
        test_rows += rows
        ax.set_title(title_of(facet, group), fontsize=7.5)
        ax.tick_params(labelsize=6.5)
        if axes.index(ax) % columns == 0:
            ax.set_ylabel(measure_label(design), fontsize=7)
    grid_legend(fig, *legend)
    stem = f"axis_{_slug(c_column)}_boxplot"
    save_figure(fig, out_dir, stem, tight=False)
    between = "the values" if one_algorithm else "each pair of algorithms at each value"
    section.add(Figure(stem, f"{measure_label(design)[:-4]} by {axis_name(c_column).lower()}"
                       f", one panel per combination of the other axes: notched box plots "
                       f"({BOX_NOTE}); brackets: {t_test_name(welch)} between {between} "
                       f"{STAR_KEY}; censored runs (black ×) at their sim_time_s."))
    section.add(Table(f"axis_{_slug(c_column)}_tests", "Tests behind the stars of the figure "
                      "above: t-test (the stars) and Mann–Whitney U, on the time to collect "
                      "100 % (censored at sim_time_s).", pd.DataFrame(test_rows), max_rows=30))
    keys = others + [c_column, "algorithm"]
    section.add(Table(f"axis_{_slug(c_column)}", STATS_CAPTION.format(axis=c_column),
                      axis_stats(done, measures_frame, measures, keys), max_rows=0))
    return section


def any_axis_sections(data, done, design, out_dir, welch, center="mean"):
    """The 'every measure against every axis' sections of any sweep."""
    if done.empty:
        return []
    measures_frame, measures = run_measures(data, done, design)
    numeric, categorical = classify_axes(done, design)
    notes, sections = [], []
    for column in numeric:
        sections.append(numeric_axis_section(data, done, design, measures_frame, measures,
                                             column, out_dir, center, notes))
    for column in categorical:
        sections.append(categorical_axis_section(done, design, measures_frame, measures, column,
                                                 out_dir, welch, notes))
    if not numeric and not categorical and len(design.algorithms) > 1:
        sections.append(categorical_axis_section(done.assign(_algorithms="all"),
                                                 _with_axis(design, "_algorithms"),
                                                 measures_frame, measures, "_algorithms",
                                                 out_dir, welch, notes))
    if sections and notes:
        for note in notes:
            sections[-1].text(note)
    return sections


def _with_axis(design, column):
    from dataclasses import replace  # noqa: PLC0415
    return replace(design, cell_columns=[column])


def is_algorithm_axis(column):
    return column in ALGORITHM_AXES
