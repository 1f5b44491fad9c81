"""Reads one sweep of a result store (docs/store-schema.md) into pandas frames. Read-only."""

import json
import os
import sqlite3
import urllib.parse
from dataclasses import dataclass, field

import pandas as pd

from swarmforage_analysis.errors import ReportError

SQLITE_MAGIC = b"SQLite format 3\x00"
REQUIRED_RUN_COLUMNS = ("run_id", "sweep_id", "cell_index", "replicate", "seed", "status",
                        "sim_time_s", "last_pickup_s", "completion_s", "swarm.algorithm")
SWEEP_COLUMNS = ("sweep_id", "name", "file_path", "sweep_hash", "base_config", "axes",
                 "replicates", "seed", "total_runs")


@dataclass
class SweepInfo:
    """One row of the sweeps table; `axes` is the decoded JSON object (key -> list of values)."""

    sweep_id: int
    name: str
    file_path: str
    sweep_hash: str
    base_config: str
    axes: dict
    replicates: int
    seed: int
    total_runs: int


@dataclass
class SweepData:
    """A sweep with its runs (every column of the runs table) and its milestones."""

    info: SweepInfo
    runs: pd.DataFrame
    milestones: pd.DataFrame
    schema_version: str
    notes: list = field(default_factory=list)

    def __post_init__(self):
        self.n_stored_runs = len(self.runs)  # before any de-duplication


def open_store(path):
    """Opens the store read-only; ReportError if it is missing, not SQLite, or has no runs."""
    if not os.path.isfile(path):
        raise ReportError(f"{path}: no such store file")
    with open(path, "rb") as handle:
        if handle.read(len(SQLITE_MAGIC)) != SQLITE_MAGIC:
            raise ReportError(f"{path}: not an SQLite database")
    # Read-write but query-only when the file allows: closing the last connection then removes
    # the -wal/-shm files, as it does for a writer (a read-only connection leaves them behind).
    writable = os.access(path, os.W_OK)
    uri = "file:" + urllib.parse.quote(os.path.abspath(path)) + ("?mode=rw" if writable else "?mode=ro")
    # SQLite may create -wal/-shm files while reading a WAL store; a bad file keeps none.
    new_side_files = [path + suffix for suffix in ("-wal", "-shm") if not os.path.exists(path + suffix)]
    connection = None
    try:
        connection = sqlite3.connect(uri, uri=True)
        connection.execute("PRAGMA query_only = 1")
        tables = {row[0] for row in connection.execute(
            "SELECT name FROM sqlite_master WHERE type='table'")}
    except sqlite3.Error as error:
        if connection is not None:
            connection.close()
        for side_file in new_side_files:
            if os.path.exists(side_file):
                os.remove(side_file)
        raise ReportError(f"{path}: cannot read the store: {error}") from None
    for table in ("runs", "sweeps"):
        if table not in tables:
            connection.close()
            raise ReportError(f"{path}: not a swarmforage store (no {table} table)")
    return connection


def list_sweeps(connection):
    """All sweeps in the store, by sweep_id."""
    try:
        rows = connection.execute(
            f"SELECT {', '.join(SWEEP_COLUMNS)} FROM sweeps ORDER BY sweep_id").fetchall()
    except sqlite3.Error as error:
        raise ReportError(f"sweeps table unreadable: {error}") from None
    return [_sweep_from_row(row) for row in rows]


def _sweep_from_row(row):
    values = dict(zip(SWEEP_COLUMNS, row))
    try:
        axes = json.loads(values["axes"]) if values["axes"] else {}
    except json.JSONDecodeError:
        axes = {}
    values["axes"] = axes if isinstance(axes, dict) else {}
    return SweepInfo(**values)


def select_sweep(sweeps, selector):
    """The sweep named or numbered by `selector` (None: the only sweep). ReportError otherwise."""
    if not sweeps:
        raise ReportError("the store holds no sweeps")
    listing = ", ".join(f"{s.name} (id {s.sweep_id})" for s in sweeps)
    if selector is None:
        if len(sweeps) == 1:
            return sweeps[0]
        raise ReportError(f"the store holds {len(sweeps)} sweeps ({listing}); choose one with "
                          "--sweep NAME|ID")
    if selector.isdigit():
        matches = [s for s in sweeps if s.sweep_id == int(selector)]
    else:
        matches = [s for s in sweeps if s.name == selector]
    if not matches:
        raise ReportError(f"no sweep '{selector}' in the store (it holds {listing})")
    return matches[-1]  # a name used twice: the newest sweep


def load_sweep(connection, info):
    """Loads the runs and milestones of one sweep; ReportError if the runs table is unusable."""
    try:
        runs = pd.read_sql_query("SELECT * FROM runs WHERE sweep_id = ? ORDER BY run_index",
                                 connection, params=(info.sweep_id,))
    except (sqlite3.Error, pd.errors.DatabaseError) as error:
        raise ReportError(f"runs table unreadable: {error}") from None
    missing = [c for c in REQUIRED_RUN_COLUMNS if c not in runs.columns]
    if missing:
        raise ReportError(f"runs table lacks column(s) {', '.join(missing)}")
    data = SweepData(info, runs, _load_milestones(connection, info.sweep_id),
                     _schema_version(connection))
    if data.milestones.empty:
        data.notes.append("The store holds no milestones for this sweep.")
    return data


def _load_milestones(connection, sweep_id):
    query = ("SELECT m.run_id, m.kind, m.fraction, m.time_s FROM milestones m "
             "JOIN runs r ON r.run_id = m.run_id WHERE r.sweep_id = ?")
    try:
        return pd.read_sql_query(query, connection, params=(sweep_id,))
    except (sqlite3.Error, pd.errors.DatabaseError):
        return pd.DataFrame(columns=["run_id", "kind", "fraction", "time_s"])


def _schema_version(connection):
    try:
        row = connection.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
    except sqlite3.Error:
        return "unknown"
    return row[0] if row else "unknown"
