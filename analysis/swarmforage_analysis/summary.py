"""The always-present parts: sweep metadata and the per-cell summary table."""

import json

import pandas as pd

from swarmforage_analysis.comparisons import t_test_name
from swarmforage_analysis.document import Code, Section, Table
from swarmforage_analysis.model import iter_groups


def metadata_section(data, design, welch):
    info, runs = data.info, data.runs
    rows = [
        ("name", info.name), ("sweep_id", info.sweep_id), ("sweep_hash", info.sweep_hash),
        ("file_path", info.file_path), ("replicates", info.replicates), ("seed", info.seed),
        ("axes", json.dumps(info.axes)), ("varying axes", ", ".join(design.axes) or "none"),
        ("algorithms", ", ".join(design.algorithms)), ("total_runs (planned)", info.total_runs),
        ("runs in store", data.n_stored_runs),
        ("runs analysed", len(runs)), ("runs done", int((runs["status"] == "done").sum())),
        ("runs not done", design.n_failed), ("time to 100 %", design.measure),
        ("t-test", t_test_name(welch)), ("store schema_version", data.schema_version),
        ("built by", "; ".join(f"{build}: {n} run(s)" for build, n in data.builds) or "no runs"),
    ]
    frame = pd.DataFrame(rows, columns=["key", "value"]).astype(str)
    section = Section("Sweep metadata")
    section.add(Table("sweep_metadata", "Sweep metadata.", frame))
    if data.n_stored_runs < info.total_runs:
        section.text(f"The store holds {data.n_stored_runs} of the sweep's {info.total_runs} planned runs "
                     "(an unfinished or resumed sweep): every number below uses the runs present.")
    for note in data.notes + design.notes:
        section.text(note)
    section.add(Code("Resolved base configuration (TOML)", info.base_config))
    return section


def _quantiles(values, prefix):
    values = values.dropna()
    q25, q75 = values.quantile(0.25), values.quantile(0.75)
    return {f"{prefix}_median_s": values.median(), f"{prefix}_mean_s": values.mean(),
            f"{prefix}_q25_s": q25, f"{prefix}_q75_s": q75, f"{prefix}_iqr_s": q75 - q25}


def summary_table(data, done, design):
    """One row per cell (varying axes incl. algorithm): counts and completion/last-pickup stats."""
    runs = data.runs
    keys = [c for c in design.cell_columns] + ["algorithm"]
    rows = []
    for cell, group in iter_groups(runs, keys, sort=False):
        finished = group[group["status"] == "done"]
        measured = done[done["run_id"].isin(finished["run_id"])]
        row = dict(cell)
        row.update({"n_runs": len(group), "n_done": len(finished),
                    "n_complete": int(finished["completion_s"].notna().sum()),
                    "n_reached_100": int((~measured["censored"]).sum())})
        row.update(_quantiles(finished["completion_s"], "completion"))
        row.update(_quantiles(finished["last_pickup_s"], "last_pickup"))
        rows.append(row)
    if not rows:  # no run stored yet (the first minutes of a sweep)
        columns = keys + ["n_runs", "n_done", "n_complete", "n_reached_100"]
        return pd.DataFrame(columns=columns)
    frame = pd.DataFrame(rows)
    order = {a: i for i, a in enumerate(design.algorithms)}
    frame["_order"] = frame["algorithm"].map(order).fillna(len(order))
    return frame.sort_values(design.cell_columns + ["_order"]).drop(columns="_order")


def summary_section(data, done, design):
    section = Section("Summary per cell")
    section.add(Table(
        "summary", "Per cell: runs in the store (n_runs), finished (n_done), all resources "
        "delivered (n_complete: completion_s not NULL), reached the 100 % measure "
        "(n_reached_100), and median/mean/quartiles/IQR of completion_s and last_pickup_s over "
        "the runs where they are not NULL.", summary_table(data, done, design)))
    return section
