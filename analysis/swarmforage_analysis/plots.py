"""Matplotlib drawings shared by the report sections (Agg backend, no seaborn), in the paper's
names and colours; sizes are the printed sizes (render.PRINT_WIDTH_IN)."""

import math

import numpy as np
from matplotlib.patches import Patch

from swarmforage_analysis.labels import algorithm_name, format_number, value_name
from swarmforage_analysis.model import colour_of
from swarmforage_analysis.render import PRINT_WIDTH_IN, plt

GROUP_WIDTH = 0.8          # share of one x group taken by its boxes
BRACKET_STEP = 0.065       # vertical spacing of significance brackets, share of the data range
BRACKET_TICK = 0.015       # length of a bracket's end ticks, share of the data range
CENSORED_MARKER = dict(marker="x", color="black", s=12, linewidths=0.7, zorder=4)
LINE_STYLES = ("-", "--", ":", "-.")
# Lines that are not algorithms (values of another axis): a colour-blind-safe sequence.
FALLBACK_LINE_COLOURS = ("#0072b2", "#e69f00", "#009e73", "#cc79a7", "#56b4e9", "#d55e00",
                         "#f0e442", "#000000")
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")


def new_figure(width_in=PRINT_WIDTH_IN, height_in=2.9):
    return plt.subplots(figsize=(width_in, height_in))


# Fixed margins of panel grids (inches): a computed layout (tight_layout, bbox "tight") costs
# an extra drawing per file, most of a report's time.
GRID_LEFT_IN, GRID_RIGHT_IN, GRID_BOTTOM_IN = 0.5, 0.12, 0.38
GRID_TOP_IN = 0.55        # room for a figure legend above the panels
GRID_COLUMN_GAP_IN, GRID_ROW_GAP_IN = 0.48, 0.5


def panel_grid(n_panels, columns=3, panel_height_in=1.75, width_in=PRINT_WIDTH_IN * 1.45,
               top_in=GRID_TOP_IN, left_in=GRID_LEFT_IN, column_gap_in=GRID_COLUMN_GAP_IN,
               row_gap_in=GRID_ROW_GAP_IN):
    """A figure with n_panels small axes in rows of `columns` (unused axes removed), laid out
    with fixed margins: save it with save_figure(..., tight=False)."""
    columns = max(1, min(columns, n_panels))
    rows = math.ceil(n_panels / columns)
    height_in = GRID_BOTTOM_IN + top_in + rows * panel_height_in + (rows - 1) * row_gap_in
    fig, axes = plt.subplots(rows, columns, figsize=(width_in, height_in), squeeze=False)
    panel_width = (width_in - left_in - GRID_RIGHT_IN - (columns - 1) * column_gap_in) / columns
    fig.subplots_adjust(left=left_in / width_in, right=1 - GRID_RIGHT_IN / width_in,
                        bottom=GRID_BOTTOM_IN / height_in, top=1 - top_in / height_in,
                        wspace=column_gap_in / panel_width, hspace=row_gap_in / panel_height_in)
    flat = axes.ravel()
    for ax in flat[n_panels:]:
        ax.remove()
    return fig, list(flat[:n_panels])


def grid_legend(fig, handles, labels, title=None):
    """One legend above a panel grid's panels (in the top margin)."""
    if handles:
        fig.legend(handles, labels, loc="upper center", ncols=min(len(labels), 6),
                   bbox_to_anchor=(0.5, 1.0), title=title)


def algorithm_legend(ax, algorithms, loc="upper left", names=algorithm_name, **kwargs):
    ax.legend(handles=[Patch(facecolor=colour_of(a, algorithms), alpha=0.75, label=names(a))
                       for a in algorithms], loc=loc, **kwargs)


def _positions(n_groups, n_hues):
    width = GROUP_WIDTH / n_hues
    offsets = (np.arange(n_hues) - (n_hues - 1) / 2.0) * width
    return width, [[g + offset for g in range(n_groups)] for offset in offsets]


def grouped_boxplot(ax, frame, x_column, algorithms, stars, value="measure_s",
                    censored="censored", hue_column="algorithm", x_labels=None, legend=True,
                    names=algorithm_name):
    """Notched boxes (notch = median +/- 1.57 IQR/sqrt(n)) of `value` per x value and hue
    (algorithm by default).

    stars: {(x value, hue a, hue b): label} drawn as brackets above each group.
    Censored runs (did not reach the measure) are marked with a black x.
    """
    x_values = sorted(frame[x_column].unique())
    width, positions = _positions(len(x_values), len(algorithms))
    for algorithm, algorithm_positions in zip(algorithms, positions):
        colour = colour_of(algorithm, algorithms)
        for x_value, position in zip(x_values, algorithm_positions):
            runs = frame[(frame[x_column] == x_value) & (frame[hue_column] == algorithm)]
            values = runs[value].to_numpy(dtype=float)
            values = values[np.isfinite(values)]
            if len(values) == 0:
                continue
            _one_box(ax, values, position, width, colour)
            if censored in runs.columns:
                marked = runs.loc[runs[censored].astype(bool), value]
                ax.scatter(np.full(len(marked), position), marked, **CENSORED_MARKER)
    _draw_brackets(ax, frame, x_column, x_values, algorithms, positions, stars, value)
    ax.set_xticks(range(len(x_values)))
    ax.set_xticklabels(x_labels(x_values) if x_labels else
                       [value_name(x_column, v) for v in x_values])
    ax.set_xlim(-0.6, len(x_values) - 0.4)
    ax.grid(axis="x", visible=False)
    if legend:
        algorithm_legend(ax, algorithms, names=names, ncols=min(len(algorithms), 4))


def _one_box(ax, values, position, width, colour):
    parts = ax.boxplot([values], positions=[position], widths=width * 0.85, notch=True,
                       bootstrap=None, patch_artist=True, manage_ticks=False,
                       flierprops=dict(marker="o", markersize=1.8, alpha=0.6,
                                       markeredgewidth=0.4),
                       whiskerprops=dict(linewidth=0.6), capprops=dict(linewidth=0.6))
    for box in parts["boxes"]:
        box.set(facecolor=colour, alpha=0.75, edgecolor="black", linewidth=0.6)
    for median in parts["medians"]:
        median.set(color="black", linewidth=1.0)


def _draw_brackets(ax, frame, x_column, x_values, algorithms, positions, stars, value):
    if not stars:
        return
    finite = frame[value][np.isfinite(frame[value].astype(float))]
    if finite.empty:
        return
    low, high = finite.min(), finite.max()
    span = max(high - low, 1e-9)
    top_all = high
    pairs = [(i, i + gap) for gap in range(1, len(algorithms)) for i in range(len(algorithms) - gap)]
    for g, x_value in enumerate(x_values):
        group = frame.loc[frame[x_column] == x_value, value].astype(float)
        group_top = group[np.isfinite(group)].max() if np.isfinite(group).any() else high
        level = 0
        for i, j in pairs:
            label = stars.get((x_value, algorithms[i], algorithms[j]))
            if label is None:
                continue
            level += 1
            y = group_top + level * BRACKET_STEP * span
            x1, x2 = positions[i][g], positions[j][g]
            ax.plot([x1, x1, x2, x2], [y - BRACKET_TICK * span, y, y, y - BRACKET_TICK * span],
                    color="black", linewidth=0.5)
            ax.text((x1 + x2) / 2, y, label, ha="center", va="bottom", fontsize=6)
            top_all = max(top_all, y)
    ax.set_ylim(top=top_all + 3.0 * BRACKET_STEP * span)


def band_lines(ax, stats, x_column, line_column, lines, colours, labels, center="mean"):
    """One line per value of `line_column` through the centre (mean or median) of each x,
    with a band between its 95 % confidence limits. stats: rows of x, line, centre, low, high."""
    low, high = f"{center}_ci_low", f"{center}_ci_high"
    for k, line in enumerate(lines):
        rows = stats[stats[line_column] == line].sort_values(x_column)
        rows = rows[np.isfinite(rows[center].astype(float))]
        if rows.empty:
            continue
        x = rows[x_column].to_numpy(dtype=float)
        colour = colours[k]
        ax.plot(x, rows[center], color=colour, marker=MARKERS[k % len(MARKERS)],
                linestyle=LINE_STYLES[(k // 8) % len(LINE_STYLES)], label=labels[k])
        band = np.isfinite(rows[low].astype(float)) & np.isfinite(rows[high].astype(float))
        if band.any():
            ax.fill_between(x[band], rows[low][band], rows[high][band], color=colour, alpha=0.2,
                            linewidth=0)


def numeric_ticks(ax, values, column):
    values = sorted(set(float(v) for v in values))
    if len(values) <= 8:
        ax.set_xticks(values)
        ax.set_xticklabels([value_name(column, v) for v in values])
    if len(values) > 2 and min(values) > 0 and max(values) / min(values) >= 8:
        ax.set_xscale("log", base=2)
        ax.set_xticks(values)
        ax.set_xticklabels([value_name(column, v) for v in values])
        ax.minorticks_off()


def scaling_points(ax, frame, algorithms, fits, step_m, paper_slopes):
    """Median and IQR of measure_s per arena size and algorithm, each algorithm's OLS line, and
    the paper's slope (dashed) through our line's centre, where the paper gives one."""
    sizes = np.array(sorted(frame["arena.size_m"].unique()), dtype=float)
    dodge = 0.12 * (np.min(np.diff(sizes)) if len(sizes) > 1 else 1.0)
    for k, algorithm in enumerate(algorithms):
        runs = frame[frame["algorithm"] == algorithm]
        if runs.empty:
            continue
        colour = colour_of(algorithm, algorithms)
        grouped = runs.groupby("arena.size_m")["measure_s"]
        q25, median, q75 = grouped.quantile(0.25), grouped.median(), grouped.quantile(0.75)
        x = median.index.to_numpy(dtype=float)
        shift = (k - (len(algorithms) - 1) / 2.0) * dodge
        ax.errorbar(x + shift, median, yerr=[median - q25, q75 - median], fmt="o", capsize=2,
                    color=colour, markersize=3, elinewidth=0.8)
        fit = fits.get(algorithm)
        label = algorithm_name(algorithm)
        if fit is not None and np.isfinite(fit.slope):
            ax.plot(sizes, fit.intercept + fit.slope * sizes, color=colour, linewidth=1.1)
            label += f": {fit.slope * step_m:.0f} s per step"
            paper = paper_slopes.get(algorithm.split(" ")[0])
            if paper is not None:
                centre = float(np.mean(sizes))
                at_centre = fit.intercept + fit.slope * centre
                ax.plot(sizes, at_centre + paper / step_m * (sizes - centre), color=colour,
                        linewidth=1.0, linestyle=(0, (3, 2)))
                label += f" (paper {paper:.0f} s, dashed)"
        ax.plot([], [], color=colour, marker="o", label=label)
    ax.set_xticks(sizes)
    ax.set_xticklabels([f"{format_number(s)}×{format_number(s)}" for s in sizes])
    ax.set_xlabel("Arena size (m)")
    ax.legend(loc="upper left")


def slope_comparison(ax, rows, algorithms):
    """Slope per 2x2 m step with its 95 % CI per algorithm (ours) beside the paper's value."""
    for k, row in enumerate(rows):
        colour = colour_of(row["algorithm"], algorithms)
        ax.errorbar([k - 0.12], [row["slope_per_2m_step_s"]],
                    yerr=[[row["slope_per_2m_step_s"] - row["ci95_low_per_2m_step_s"]],
                          [row["ci95_high_per_2m_step_s"] - row["slope_per_2m_step_s"]]],
                    fmt="o", color=colour, capsize=3, markersize=4,
                    label="ours (95 % CI)" if k == 0 else None)
        if np.isfinite(row["paper_slope_per_2m_step_s"]):
            ax.plot([k + 0.12], [row["paper_slope_per_2m_step_s"]], marker="D", color="black",
                    markerfacecolor="white", markersize=4, linestyle="none",
                    label="paper" if not any(np.isfinite(r["paper_slope_per_2m_step_s"])
                                             for r in rows[:k]) else None)
    ax.set_xticks(range(len(rows)))
    ax.set_xticklabels([algorithm_name(r["algorithm"]) for r in rows])
    ax.set_xlim(-0.6, len(rows) - 0.4)
    ax.set_ylabel("Extra time per 2×2 m step (s)")
    ax.grid(axis="x", visible=False)
    ax.legend(loc="upper left")
