"""The sweep's design (which axes vary, algorithm labels) and the per-run measures.

`prepare()` returns the finished runs with three added columns:
  algorithm   label: swarm.algorithm, or 'arpc (paper)' / 'arpc (authors-code)' when
              arpc.variant varies or is not the default 'paper'
  time_100_s  time of the 100 % pickup milestone (the paper's measure), or completion_s when the
              store has no pickup milestones; NaN when not reached
  measure_s   time_100_s, or sim_time_s for runs that did not reach it (censored)
"""

import re
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

ALGORITHM = "swarm.algorithm"
VARIANT = "arpc.variant"
DISTRIBUTION = "resources.distribution"
COUNT = "resources.count"
ARENA = "arena.size_m"
ROBOTS = "swarm.robots"
KNOWN_AXES = (ALGORITHM, VARIANT, DISTRIBUTION, COUNT, ARENA, ROBOTS)
ALGORITHM_AXES = (ALGORITHM, VARIANT)
DEFAULT_VARIANT = "paper"
ALGORITHM_ORDER = ("cpfa", "gpfa", "arpc", "ddsa")
MILESTONE_STEPS = tuple(range(1, 11))  # milestone k = k * 10 %
MAX_FACETS = 24

# The paper's colours: CPFA blue, GPFA red, ARPC green; DDSA purple; ARPC variants two greens.
COLOURS = {"cpfa": "#1f77b4", "gpfa": "#d62728", "arpc": "#2ca02c", "arpc (paper)": "#2ca02c",
           "arpc (authors-code)": "#006d2c", "ddsa": "#9467bd"}
FALLBACK_COLOURS = ("#7f7f7f", "#8c564b", "#e377c2", "#bcbd22", "#17becf", "#ff7f0e")

MEASURE_PICKUP = "time of the 100 % pickup milestone"
MEASURE_COMPLETION = "completion_s (time of the last delivery)"


@dataclass
class Design:
    """What the sweep varies and how runs are labelled."""

    axes: list            # varying axis columns, sweep-file order first, then detected ones
    cell_columns: list    # varying axes other than the algorithm ones
    algorithms: list      # algorithm labels in plot order
    measure: str          # MEASURE_PICKUP or MEASURE_COMPLETION
    milestone_kind: str   # 'pickup', 'delivery' or '' (none stored)
    n_failed: int
    notes: list = field(default_factory=list)

    def varies(self, column):
        return column in self.axes


def colour_of(label, labels):
    if label in COLOURS:
        return COLOURS[label]
    others = [x for x in labels if x not in COLOURS]
    return FALLBACK_COLOURS[others.index(label) % len(FALLBACK_COLOURS)]


def algorithm_labels(runs):
    labels = runs[ALGORITHM].astype(str)
    if VARIANT not in runs.columns:
        return labels
    is_arpc = labels == "arpc"
    variants = runs.loc[is_arpc, VARIANT].astype(str)
    if variants.nunique() > 1 or (len(variants) and (variants != DEFAULT_VARIANT).any()):
        labels = labels.where(~is_arpc, "arpc (" + runs[VARIANT].astype(str) + ")")
    return labels


def _algorithm_sort_key(label):
    base = label.split(" ")[0]
    rank = ALGORITHM_ORDER.index(base) if base in ALGORITHM_ORDER else len(ALGORITHM_ORDER)
    return rank, not label.endswith(f"({DEFAULT_VARIANT})"), label


def _varying_axes(runs, sweep_axes):
    candidates = list(sweep_axes) + [c for c in KNOWN_AXES if c not in sweep_axes]
    return [c for c in candidates if c in runs.columns and runs[c].nunique(dropna=False) > 1]


def milestone_table(milestones, kind):
    """run_id x k (1..10) table of milestone times (NaN: not reached or not stored)."""
    rows = milestones[milestones["kind"] == kind].copy()
    if rows.empty:
        return pd.DataFrame(columns=list(MILESTONE_STEPS), dtype=float)
    rows["k"] = np.rint(rows["fraction"].astype(float) * 10).astype(int)
    table = rows.pivot_table(index="run_id", columns="k", values="time_s", aggfunc="first",
                             dropna=False)
    return table.reindex(columns=list(MILESTONE_STEPS)).astype(float)


def _milestone_kind(milestones):
    kinds = set(milestones["kind"].unique()) if not milestones.empty else set()
    return "pickup" if "pickup" in kinds else ("delivery" if "delivery" in kinds else "")


def _drop_variant_duplicates(runs, axes):
    """Runs of non-ARPC algorithms repeated for each arpc.variant value (which they ignore):
    keeps the first per (other axes, algorithm, replicate). Returns (runs, number dropped)."""
    if VARIANT not in axes:
        return runs, 0
    keys = [a for a in axes if a not in ALGORITHM_AXES] + ["algorithm", "replicate"]
    duplicate = (runs[ALGORITHM] != "arpc") & runs.duplicated(subset=keys, keep="first")
    return runs[~duplicate], int(duplicate.sum())


def prepare(data):
    """(finished runs with algorithm / time_100_s / measure_s / censored, Design).

    Also labels data.runs (column 'algorithm') and drops from it non-ARPC runs repeated only
    because arpc.variant varies, so every table counts them once.
    """
    runs = data.runs.copy()
    runs["algorithm"] = algorithm_labels(runs)
    runs, n_duplicates = _drop_variant_duplicates(runs, _varying_axes(runs, data.info.axes))
    data.runs = runs
    if n_duplicates:
        data.notes.append(f"{n_duplicates} non-ARPC run(s) repeat another run except for "
                          "arpc.variant, which they ignore; each is counted once.")
    failed = runs["status"] != "done"
    done = runs[~failed].copy()
    kind = _milestone_kind(data.milestones)
    if kind == "pickup":
        table = milestone_table(data.milestones, "pickup")
        done["time_100_s"] = done["run_id"].map(table[10]).astype(float)
        measure = MEASURE_PICKUP
    else:
        done["time_100_s"] = done["completion_s"].astype(float)
        measure = MEASURE_COMPLETION
    done["censored"] = done["time_100_s"].isna()
    done["measure_s"] = done["time_100_s"].fillna(done["sim_time_s"].astype(float))
    axes = _varying_axes(done, data.info.axes)
    design = Design(axes=axes, cell_columns=[a for a in axes if a not in ALGORITHM_AXES],
                    algorithms=sorted(done["algorithm"].unique(), key=_algorithm_sort_key),
                    measure=measure, milestone_kind=kind, n_failed=int(failed.sum()))
    _add_design_notes(data, done, design)
    return done, design


def _add_design_notes(data, done, design):
    absent = [a for a in data.info.axes if a not in data.runs.columns]
    if absent:
        design.notes.append(f"Sweep axes without a runs column (ignored): {', '.join(absent)}.")
    if design.n_failed:
        design.notes.append(f"{design.n_failed} run(s) have status other than 'done' and are "
                            "left out of every figure and table except the summary counts.")
    if design.measure == MEASURE_COMPLETION:
        design.notes.append("No pickup milestones are stored: times to 100 % use completion_s "
                            "(last delivery) instead of the paper's 100 % pickup milestone.")
    n_censored = int(done["censored"].sum())
    if n_censored:
        design.notes.append(
            f"{n_censored} of {len(done)} finished run(s) did not reach 100 %; figures and tests "
            "treat them as censored at their sim_time_s (the time the run stopped), which "
            "understates their true time.")


def format_value(value):
    """14.0 -> '14', 0.5 -> '0.5', 'random' -> 'random'."""
    if isinstance(value, (float, np.floating)) and float(value).is_integer():
        return str(int(value))
    return str(value)


def facet_title(facet):
    """Human title of a facet: 'Clustered distribution', '48 resources, 16 robots'."""
    from swarmforage_analysis.labels import facet_title as human  # noqa: PLC0415
    return human(facet)


def title_of(facet, frame):
    """facet_title, or for the empty facet (no other axis varies) the sweep's setting, e.g.
    'Random distribution, 48 resources, 16 robots'."""
    if facet:
        return facet_title(facet)
    constants = {c: constant_value(frame, c) for c in (DISTRIBUTION, COUNT, ARENA, ROBOTS)}
    constants = {c: v for c, v in constants.items() if v is not None}
    return facet_title(constants) if constants else "All runs"


def facet_slug(facet):
    parts = [f"{k.split('.')[-1]}-{format_value(v)}" for k, v in facet.items()]
    return re.sub(r"[^A-Za-z0-9._-]+", "_", "_".join(parts)) or "all"


def facets(frame, columns):
    """[(facet dict, sub-frame)] over every combination of `columns`, sorted."""
    if not columns:
        return [({}, frame)]
    return list(iter_groups(frame, columns, sort=True))


def iter_groups(frame, columns, sort=True):
    """Yields ({column: value}, sub-frame) for each combination of `columns` (a list)."""
    columns = list(columns)
    by = columns[0] if len(columns) == 1 else columns
    for key, group in frame.groupby(by, sort=sort):
        key = key if isinstance(key, tuple) else (key,)
        yield dict(zip(columns, key)), group


def cap_facets(groups, notes, what):
    """The first MAX_FACETS groups; adds a note when some are left out."""
    if len(groups) > MAX_FACETS:
        notes.append(f"{what}: only the first {MAX_FACETS} of {len(groups)} combinations are "
                     "drawn.")
    return groups[:MAX_FACETS]


def constant_value(frame, column):
    """The single value of `column` in `frame`, or None if absent or not constant."""
    if column not in frame.columns or frame[column].nunique(dropna=False) != 1:
        return None
    return frame[column].iloc[0]
