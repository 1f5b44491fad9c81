"""Matplotlib drawings shared by the experiment sections (Agg backend, no seaborn)."""

import numpy as np
from matplotlib.patches import Patch

from swarmforage_analysis.model import colour_of, format_value
from swarmforage_analysis.render import plt

GROUP_WIDTH = 0.8          # share of one x group taken by its boxes
BRACKET_STEP = 0.065       # vertical spacing of significance brackets, share of the data range
BRACKET_TICK = 0.015       # length of a bracket's end ticks, share of the data range
CENSORED_MARKER = dict(marker="x", color="black", s=18, linewidths=0.9, zorder=4)


def new_figure(width_in=8.0, height_in=4.5):
    return plt.subplots(figsize=(width_in, height_in))


def _positions(n_groups, n_algorithms):
    width = GROUP_WIDTH / n_algorithms
    offsets = (np.arange(n_algorithms) - (n_algorithms - 1) / 2.0) * width
    return width, [[g + offset for g in range(n_groups)] for offset in offsets]


def grouped_boxplot(ax, frame, x_column, algorithms, stars):
    """Notched boxes (notch = median +/- 1.57 IQR/sqrt(n)) of measure_s per x value and algorithm.

    stars: {(x value, algorithm a, algorithm b): label} drawn as brackets above each group.
    Censored runs (did not reach 100 %) are marked with a black x at their sim_time_s.
    """
    x_values = sorted(frame[x_column].unique())
    width, positions = _positions(len(x_values), len(algorithms))
    for algorithm, algorithm_positions in zip(algorithms, positions):
        colour = colour_of(algorithm, algorithms)
        for x_value, position in zip(x_values, algorithm_positions):
            runs = frame[(frame[x_column] == x_value) & (frame["algorithm"] == algorithm)]
            if runs.empty:
                continue
            _one_box(ax, runs["measure_s"].to_numpy(), position, width, colour)
            censored = runs.loc[runs["censored"], "measure_s"]
            ax.scatter(np.full(len(censored), position), censored, **CENSORED_MARKER)
    _draw_brackets(ax, frame, x_column, x_values, algorithms, positions, stars)
    ax.set_xticks(range(len(x_values)))
    ax.set_xticklabels([format_value(v) for v in x_values])
    ax.set_xlim(-0.6, len(x_values) - 0.4)
    ax.legend(handles=[Patch(facecolor=colour_of(a, algorithms), alpha=0.7, label=a)
                       for a in algorithms], loc="upper left", fontsize=8)


def _one_box(ax, values, position, width, colour):
    parts = ax.boxplot([values], positions=[position], widths=width * 0.85, notch=True,
                       bootstrap=None, patch_artist=True, manage_ticks=False,
                       flierprops=dict(marker="o", markersize=2.5, alpha=0.6))
    for box in parts["boxes"]:
        box.set(facecolor=colour, alpha=0.7, edgecolor="black", linewidth=0.8)
    for median in parts["medians"]:
        median.set(color="black", linewidth=1.2)


def _draw_brackets(ax, frame, x_column, x_values, algorithms, positions, stars):
    if not stars:
        return
    low, high = frame["measure_s"].min(), frame["measure_s"].max()
    span = max(high - low, 1e-9)
    top_all = high
    for g, x_value in enumerate(x_values):
        group_top = frame.loc[frame[x_column] == x_value, "measure_s"].max()
        level = 0
        pairs = [(i, j) for gap in range(1, len(algorithms)) for i in range(len(algorithms) - gap)
                 for j in [i + gap]]
        for i, j in pairs:
            label = stars.get((x_value, algorithms[i], algorithms[j]))
            if label is None:
                continue
            level += 1
            y = group_top + level * BRACKET_STEP * span
            x1, x2 = positions[i][g], positions[j][g]
            ax.plot([x1, x1, x2, x2], [y - BRACKET_TICK * span, y, y, y - BRACKET_TICK * span],
                    color="black", linewidth=0.7)
            ax.text((x1 + x2) / 2, y, label, ha="center", va="bottom", fontsize=7)
            top_all = max(top_all, y)
    ax.set_ylim(top=top_all + 2.5 * BRACKET_STEP * span)


def milestone_curves(ax, curves, algorithms):
    """curves: {algorithm: runs x 10 array of milestone times}; median line + IQR band."""
    percent = np.arange(10, 101, 10)
    for algorithm in algorithms:
        if algorithm not in curves:
            continue
        times = curves[algorithm]
        q25, median, q75 = np.percentile(times, [25, 50, 75], axis=0)
        colour = colour_of(algorithm, algorithms)
        ax.plot(percent, median, marker="o", markersize=3, color=colour,
                label=f"{algorithm} (n={len(times)})")
        ax.fill_between(percent, q25, q75, color=colour, alpha=0.2, linewidth=0)
    ax.set_xticks(percent)
    ax.set_xlabel("resources picked up (%)")
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(alpha=0.3)


def scaling_points(ax, frame, algorithms, fits, step_m):
    """Median and IQR of measure_s per arena size and algorithm, with each algorithm's OLS line."""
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
        ax.errorbar(x + shift, median, yerr=[median - q25, q75 - median], fmt="o", capsize=3,
                    color=colour, markersize=4)
        fit = fits.get(algorithm)
        label = algorithm
        if fit is not None and np.isfinite(fit.slope):
            ax.plot(sizes, fit.intercept + fit.slope * sizes, color=colour, linewidth=1.2)
            label += f": {fit.slope * step_m:.0f} s per {step_m:g} m step"
        ax.plot([], [], color=colour, marker="o", label=label)
    ax.set_xticks(sizes)
    ax.set_xticklabels([f"{format_value(s)}×{format_value(s)}" for s in sizes])
    ax.set_xlabel("arena size (m)")
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(alpha=0.3)
