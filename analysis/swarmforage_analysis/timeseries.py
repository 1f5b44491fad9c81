"""'Collected over time' from the runs' time series (the store's timeseries table): the mean
number of resources delivered at each sample time, with its 95 % band, per algorithm; one panel
per combination of the other axes. A run that ended keeps its final count."""

import math

import numpy as np
import pandas as pd
from scipy import stats as sps

from swarmforage_analysis.document import Figure, Section, Table
from swarmforage_analysis.labels import algorithm_name
from swarmforage_analysis.model import colour_of, facets, title_of
from swarmforage_analysis.render import PRINT_WIDTH_IN, save_figure
from swarmforage_analysis.plots import grid_legend, panel_grid

ROW_BYTES = 40.0            # measured store bytes per timeseries row (docs/store-schema.md)
MAX_POINTS_PER_LINE = 400   # grid points kept per line in the CSV and the figure
PANELS_PER_FIGURE = 15


def sampling_interval(series):
    """The interval the runs were sampled at: the most common step between samples (s)."""
    steps = series.groupby("run_id")["time_s"].diff().dropna()
    steps = steps[steps > 0].round(6)
    return float(steps.mode().iloc[0]) if len(steps) else math.nan


def collected_matrix(series, run_ids, every_s, end_s):
    """runs x grid matrix of resources delivered at t = 0, every_s, ..., end_s; a run's value
    after its last sample is its final count."""
    steps = int(math.floor(end_s / every_s + 1e-9)) + 1
    matrix = np.full((len(run_ids), steps), np.nan)
    position = {run_id: i for i, run_id in enumerate(run_ids)}
    rows = series[series["run_id"].isin(position)]
    row = rows["run_id"].map(position).to_numpy()
    t = rows["time_s"].to_numpy(dtype=float)
    value = rows["collected"].to_numpy(dtype=float)
    index = t / every_s
    regular = np.abs(index - np.rint(index)) < 1e-6
    # the end-of-run sample counts from the next grid time on
    column = np.where(regular, np.rint(index), np.ceil(index - 1e-9)).astype(int)
    keep = column < steps
    matrix[row[keep], column[keep]] = value[keep]
    # forward fill along time (a run's count holds between samples and after its end)
    frame = pd.DataFrame(matrix.T).ffill()
    return frame.to_numpy().T


def _band(matrix):
    n = np.sum(np.isfinite(matrix), axis=0)
    mean = np.nanmean(matrix, axis=0)
    sd = np.nanstd(matrix, axis=0, ddof=1) if matrix.shape[0] > 1 else np.full(matrix.shape[1],
                                                                             np.nan)
    half = np.where(n > 1, sps.t.ppf(0.975, np.maximum(n - 1, 1)) * sd / np.sqrt(n), np.nan)
    return n, mean, mean - half, mean + half


def timeseries_section(data, done, design, out_dir):
    section = Section("Collected over time")
    series = data.timeseries
    if series is None:
        section.text("The store has no timeseries table (a store written before schema "
                     "version 2): no time series to draw.")
        return section
    series = series[series["run_id"].isin(done["run_id"])]
    if series.empty:
        section.text("No run of this sweep stored a time series ([sweep] timeseries_every_s = 0,"
                     " or a sweep run before time series existed).")
        return section
    every_s = sampling_interval(series)
    n_runs = series["run_id"].nunique()
    rows_per_run = len(series) / n_runs
    section.text(
        f"Store cost: {len(series)} timeseries rows for {n_runs} of the {len(done)} finished "
        f"runs, one every {every_s:g} s of simulated time: {rows_per_run:.0f} rows, about "
        f"{rows_per_run * ROW_BYTES / 1000:.1f} kB per run ({ROW_BYTES:.0f} B per row). "
        "[sweep] timeseries_every_s sets the interval; 0 turns the table off (docs/sweeps.md).")
    groups = facets(done, design.cell_columns)
    sampled = set(series["run_id"])
    records = []
    for part, start in enumerate(range(0, len(groups), PANELS_PER_FIGURE)):
        chosen = groups[start:start + PANELS_PER_FIGURE]
        fig, axes = panel_grid(len(chosen), 1 if len(chosen) == 1 else 3, 1.8,
                               PRINT_WIDTH_IN * (1.0 if len(chosen) == 1 else 1.45),
                               top_in=0.3 if len(chosen) == 1 else 0.55)
        for ax, (facet, group) in zip(axes, chosen):
            end_s = float(group["sim_time_s"].max())
            for algorithm in design.algorithms:
                runs = group.loc[group["algorithm"] == algorithm, "run_id"].tolist()
                runs = [r for r in runs if r in sampled]
                if not runs:
                    continue
                matrix = collected_matrix(series, runs, every_s, end_s)
                n, mean, low, high = _band(matrix)
                grid = np.arange(matrix.shape[1]) * every_s
                keep = np.unique(np.linspace(0, len(grid) - 1,
                                             min(len(grid), MAX_POINTS_PER_LINE)).astype(int))
                colour = colour_of(algorithm, design.algorithms)
                ax.plot(grid[keep], mean[keep], color=colour, label=algorithm_name(algorithm))
                ax.fill_between(grid[keep], low[keep], high[keep], color=colour, alpha=0.2,
                                linewidth=0)
                for j in keep:
                    records.append(dict(facet, algorithm=algorithm, time_s=grid[j], n_runs=int(n[j]),
                                        mean_collected=mean[j], ci95_low=low[j],
                                        ci95_high=high[j]))
            ax.set_title(title_of(facet, group), fontsize=7.5)
            ax.set_xlabel("Simulated time (s)", fontsize=7)
            ax.set_ylabel("Resources collected", fontsize=7)
            ax.tick_params(labelsize=6.5)
        handles, labels = axes[0].get_legend_handles_labels()
        if len(chosen) == 1:
            axes[0].legend(loc="lower right")
        else:
            grid_legend(fig, handles, labels)
        stem = "timeseries_collected" + (f"_{part + 1}" if len(groups) > PANELS_PER_FIGURE else "")
        save_figure(fig, out_dir, stem, tight=False)
        section.add(Figure(stem, "Resources delivered to the nest over simulated time: mean over "
                           "runs per algorithm, band = 95 % t interval of the mean; a run that "
                           "ended counts with its final number; one panel per combination of "
                           "the other axes."))
    section.add(Table("timeseries_collected", "Collected over time per algorithm (and "
                      f"combination of the other axes), at most {MAX_POINTS_PER_LINE} times per "
                      "line: runs, mean resources delivered, 95 % t interval.",
                      pd.DataFrame(records), max_rows=0))
    return section
