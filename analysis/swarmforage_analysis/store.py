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
    timeseries: pd.DataFrame = None  # run_id, time_s, picked_up, collected (None: no table)
    pickups: pd.DataFrame = None     # run_id, idx, time_s
    builds: list = field(default_factory=list)  # (build described, runs it wrote), see _builds

    def __post_init__(self):
        self.n_stored_runs = len(self.runs)  # before any de-duplication


INTEGER_RUN_COLUMNS = ("run_id", "sweep_id", "cell_index", "replicate", "seed")
REAL_RUN_COLUMNS = ("sim_time_s",)
OPTIONAL_REAL_RUN_COLUMNS = ("last_pickup_s", "completion_s")
NUMERIC_AXIS_COLUMNS = ("resources.count", "arena.size_m", "swarm.robots")
TEXT_RUN_COLUMNS = ("status", "swarm.algorithm")


def open_store(path):
    """Opens the store read-only; ReportError if it is missing, not SQLite, or has no runs.

    Reads happen in one transaction (one snapshot of a store a sweep is still writing)."""
    shown = quote(path)
    if not os.path.lexists(path) or (os.path.islink(path) and not os.path.exists(path)):
        raise ReportError(f"{shown}: no such store file")
    if not os.path.isfile(path):
        raise ReportError(f"{shown}: not a regular file; a store is an SQLite file")
    with open(path, "rb") as handle:
        if handle.read(len(SQLITE_MAGIC)) != SQLITE_MAGIC:
            raise ReportError(f"{shown}: not an SQLite database")
    # Read-write but query-only when the file allows: closing the last connection then removes
    # the -wal/-shm files, as it does for a writer (a read-only connection leaves them behind).
    writable = os.access(path, os.W_OK)
    uri = "file:" + urllib.parse.quote(os.path.abspath(path)) + ("?mode=rw" if writable else "?mode=ro")
    # SQLite may create -wal/-shm files while reading a WAL store; a bad file keeps none.
    # SQLite follows a symbolic link and keeps its side files beside the target; only files that
    # did not exist (not even as a dangling link) are removed again.
    target = os.path.realpath(path)
    new_side_files = [target + suffix for suffix in ("-wal", "-shm")
                      if not os.path.lexists(target + suffix)]
    connection = None
    try:
        connection = sqlite3.connect(uri, uri=True, isolation_level=None)
        connection.execute("PRAGMA query_only = 1")
        connection.execute("BEGIN")
        tables = {row[0] for row in connection.execute(
            "SELECT name FROM sqlite_master WHERE type='table'")}
    except sqlite3.Error as error:
        if connection is not None:
            connection.close()
        for side_file in new_side_files:
            if os.path.lexists(side_file):
                os.remove(side_file)
        raise ReportError(f"{shown}: cannot read the store: {error}") from None
    if "evolutions" in tables:
        connection.close()
        raise ReportError(f"{shown}: an evolve checkpoint store (written by swarmforage evolve), "
                          "not a sweep result store")
    for table in ("runs", "sweeps"):
        if table not in tables:
            connection.close()
            raise ReportError(f"{shown}: not a swarmforage store (no {table} table)")
    return connection


def quote(text, limit=200):
    """User input as errors quote it: control characters spelled out, at most `limit` chars."""
    out = []
    for char in str(text):
        code = ord(char)
        if char == "\n":
            out.append("\\n")
        elif char == "\r":
            out.append("\\r")
        elif char != "\t" and (code < 0x20 or code == 0x7f):
            out.append(f"\\x{code:02x}")
        else:
            out.append(char)
    line = "".join(out)
    return line if len(line) <= limit else line[:limit - 3] + "..."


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
    for column in ("sweep_id", "replicates", "seed", "total_runs"):
        if not isinstance(values[column], int) or isinstance(values[column], bool):
            raise ReportError(f"damaged store: sweeps.{column} of sweep "
                              f"{quote(values['sweep_id'])} is {quote(repr(values[column]))}, "
                              "not an integer")
    for column in ("name", "sweep_hash"):
        if not isinstance(values[column], str):
            raise ReportError(f"damaged store: sweeps.{column} of sweep {values['sweep_id']} is "
                              f"{quote(repr(values[column]))}, not text")
    for column in ("file_path", "base_config"):
        values[column] = "" if values[column] is None else str(values[column])
    try:
        axes = json.loads(values["axes"]) if isinstance(values["axes"], str) else {}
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
        raise ReportError(f"no sweep '{quote(selector)}' in the store (it holds {quote(listing, 400)})")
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
    _check_runs(runs)
    milestones = _load_milestones(connection, info.sweep_id)
    _check_milestones(milestones)
    data = SweepData(info, runs, milestones, _schema_version(connection),
                     builds=_builds(connection, info.sweep_id))
    data.timeseries = _load_timeseries(connection, info.sweep_id)
    data.pickups = _load_pickups(connection, info.sweep_id)
    if data.milestones.empty:
        data.notes.append("The store holds no milestones for this sweep.")
    if len(data.builds) > 1:
        listing = "; ".join(f"{n} run(s) from {build}" for build, n in data.builds)
        data.notes.append(f"Warning: the runs of this sweep come from {len(data.builds)} builds of "
                          f"swarmforage ({listing}); results of different builds may differ.")
    return data


def _builds(connection, sweep_id):
    """[(build described, runs it wrote)] of the sweep's runs (tables builds and run_builds);
    runs without a mark (a store older than them) count as "a build not recorded"."""
    query = ("SELECT b.version, b.git, b.compiler, b.build_type, COUNT(*) FROM runs r "
             "LEFT JOIN run_builds m ON m.run_id = r.run_id "
             "LEFT JOIN builds b ON b.build_id = m.build_id "
             "WHERE r.sweep_id = ? GROUP BY b.build_id ORDER BY MIN(r.run_index)")
    try:
        rows = connection.execute(query, (sweep_id,)).fetchall()
    except sqlite3.Error:  # a store written before builds were recorded
        rows = connection.execute("SELECT NULL, NULL, NULL, NULL, COUNT(*) FROM runs "
                                  "WHERE sweep_id = ?", (sweep_id,)).fetchall()
    return [(f"swarmforage {v} (git {g}, {c}, {t})" if v is not None else "a build not recorded",
             n) for v, g, c, t, n in rows if n]


def _bad_value(table, column, frame, mask, expected):
    row = frame[mask].iloc[0]
    where = f"run {row['run_id']}" if "run_id" in frame.columns else "a row"
    return ReportError(f"damaged store: {table}.{column} of {quote(where)} is "
                       f"{quote(repr(row[column]))}, {expected}")


def _numeric(frame, column, table, nullable, integer=False):
    """Coerces `column` to numbers in place; ReportError naming the first bad value."""
    values = pd.to_numeric(frame[column], errors="coerce")
    bad = values.isna() & (frame[column].notna() | (not nullable))
    if integer:
        bad |= values.notna() & (values != values.round())
    if bad.any():
        raise _bad_value(table, column, frame, bad,
                         "not an integer" if integer else "not a number")
    frame[column] = values


def _check_runs(runs):
    """Every value the report computes with has its type (a hand-edited store may not)."""
    for column in INTEGER_RUN_COLUMNS:
        _numeric(runs, column, "runs", nullable=False, integer=True)
    for column in REAL_RUN_COLUMNS:
        _numeric(runs, column, "runs", nullable=False)
    for column in OPTIONAL_REAL_RUN_COLUMNS + tuple(c for c in NUMERIC_AXIS_COLUMNS
                                                    if c in runs.columns):
        _numeric(runs, column, "runs", nullable=True)
    for column in TEXT_RUN_COLUMNS:
        bad = ~runs[column].map(lambda v: isinstance(v, str))
        if bad.any():
            raise _bad_value("runs", column, runs, bad, "not text")
    duplicate = runs.duplicated(subset=["run_index"]) if "run_index" in runs.columns else None
    if duplicate is not None and duplicate.any():
        raise _bad_value("runs", "run_index", runs, duplicate, "stored twice")


def _check_milestones(milestones):
    if milestones.empty:
        return
    _numeric(milestones, "run_id", "milestones", nullable=False, integer=True)
    _numeric(milestones, "fraction", "milestones", nullable=False)
    _numeric(milestones, "time_s", "milestones", nullable=True)
    bad = ~milestones["kind"].map(lambda v: isinstance(v, str))
    if bad.any():
        raise _bad_value("milestones", "kind", milestones, bad, "not text")


def _load_milestones(connection, sweep_id):
    query = ("SELECT m.run_id, m.kind, m.fraction, m.time_s FROM milestones m "
             "JOIN runs r ON r.run_id = m.run_id WHERE r.sweep_id = ?")
    try:
        return pd.read_sql_query(query, connection, params=(sweep_id,))
    except (sqlite3.Error, pd.errors.DatabaseError):
        return pd.DataFrame(columns=["run_id", "kind", "fraction", "time_s"])


TIMESERIES_COLUMNS = ("run_id", "time_s", "picked_up", "collected")


def _load_timeseries(connection, sweep_id):
    """The sweep's time series (the columns the report draws), or None when the store has no
    timeseries table (schema version 1)."""
    exists = connection.execute("SELECT 1 FROM sqlite_master WHERE type='table' AND "
                                "name='timeseries'").fetchone()
    if not exists:
        return None
    query = ("SELECT t.run_id, t.time_s, t.picked_up, t.collected FROM timeseries t "
             "JOIN runs r ON r.run_id = t.run_id WHERE r.sweep_id = ? ORDER BY t.run_id, t.time_s")
    try:
        frame = pd.read_sql_query(query, connection, params=(sweep_id,))
    except (sqlite3.Error, pd.errors.DatabaseError) as error:
        raise ReportError(f"timeseries table unreadable: {error}") from None
    for column in TIMESERIES_COLUMNS:
        _numeric(frame, column, "timeseries", nullable=False, integer=column != "time_s")
    return frame


def _load_pickups(connection, sweep_id):
    query = ("SELECT p.run_id, p.idx, p.time_s FROM pickups p JOIN runs r ON r.run_id = p.run_id "
             "WHERE r.sweep_id = ? ORDER BY p.run_id, p.idx")
    try:
        frame = pd.read_sql_query(query, connection, params=(sweep_id,))
    except (sqlite3.Error, pd.errors.DatabaseError):
        return pd.DataFrame(columns=["run_id", "idx", "time_s"])
    for column in ("run_id", "idx", "time_s"):
        _numeric(frame, column, "pickups", nullable=False, integer=column != "time_s")
    return frame


def _schema_version(connection):
    try:
        row = connection.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
    except sqlite3.Error:
        return "unknown"
    return row[0] if row else "unknown"


EVENT_TABLES = ("pickups", "deliveries")


def load_event_times(connection, sweep_id, table):
    """The pickup or delivery times of one sweep's runs: run_id, idx (0-based, time order),
    time_s, ordered by run and idx. ReportError if the table is unreadable."""
    if table not in EVENT_TABLES:
        raise ValueError(f"table: expected one of {', '.join(EVENT_TABLES)}, got {table!r}")
    query = (f"SELECT e.run_id, e.idx, e.time_s FROM {table} e JOIN runs r ON r.run_id = e.run_id "
             "WHERE r.sweep_id = ? ORDER BY e.run_id, e.idx")
    try:
        return pd.read_sql_query(query, connection, params=(sweep_id,))
    except (sqlite3.Error, pd.errors.DatabaseError) as error:
        raise ReportError(f"{table} table unreadable: {error}") from None


@dataclass
class Store:
    """A result store as pandas frames: every sweep (or the one asked for) with its runs (every
    column of the runs table: one per configuration key, docs/store-schema.md), milestones
    (run_id, kind, fraction, time_s) and pickup and delivery times (run_id, idx, time_s)."""

    path: str
    sweeps: list
    runs: pd.DataFrame
    milestones: pd.DataFrame
    pickups: pd.DataFrame
    deliveries: pd.DataFrame
    schema_version: str


def load(path, sweep=None):
    """Reads the store at `path` in one read transaction: every sweep, or only `sweep` (a name
    or an id, as `report --sweep`). ReportError, its message starting with the store's name,
    on any bad input (missing file, not a store, unknown sweep, damaged values)."""
    connection = open_store(path)
    try:
        sweeps = list_sweeps(connection)
        if sweep is not None:
            sweeps = [select_sweep(sweeps, str(sweep))]
        parts = [load_sweep(connection, info) for info in sweeps]
        events = {table: [load_event_times(connection, info.sweep_id, table) for info in sweeps]
                  for table in EVENT_TABLES}
        version = _schema_version(connection)
    except ReportError as error:
        raise ReportError(f"{quote(path)}: {error}") from None
    finally:
        connection.close()
    return Store(path=path, sweeps=sweeps,
                 runs=_concat([p.runs for p in parts], ["run_id", "sweep_id", "run_index"]),
                 milestones=_concat([p.milestones for p in parts],
                                    ["run_id", "kind", "fraction", "time_s"]),
                 pickups=_concat(events["pickups"], ["run_id", "idx", "time_s"]),
                 deliveries=_concat(events["deliveries"], ["run_id", "idx", "time_s"]),
                 schema_version=version)


def _concat(frames, empty_columns):
    frames = [f for f in frames if not f.empty]
    if not frames:
        return pd.DataFrame(columns=empty_columns)
    return frames[0] if len(frames) == 1 else pd.concat(frames, ignore_index=True)
