"""Builds small result stores that follow docs/store-schema.md, with synthetic numbers.

`build_fixture_store(path, specs)` writes one store holding one sweep per SweepSpec. A spec's
`model(config, replicate, seed)` returns the run's pickup times (s, one per resource, any
order); times after run.max_time_s are not reached. Once `swarmforage sweep` exists, a real
small store can be tested too: SF_FIXTURE_STORE=/path/to/store.sqlite (test_report.RealStoreTest).
"""

import hashlib
import itertools
import json
import math
import os
import sqlite3
from dataclasses import dataclass, field

import numpy as np

SCHEMA_VERSION = "2"
CONFIG_COLUMNS = {  # the configuration keys the fixture stores, with their SQL types
    "swarm.algorithm": "TEXT", "arpc.variant": "TEXT", "swarm.robots": "INTEGER",
    "arena.size_m": "REAL", "resources.count": "INTEGER", "resources.distribution": "TEXT",
    "run.seed": "INTEGER", "run.max_time_s": "REAL", "run.ticks_per_second": "INTEGER",
}
BASE_CONFIG = {"swarm.algorithm": "cpfa", "arpc.variant": "paper", "swarm.robots": 16,
               "arena.size_m": 14.0, "resources.count": 48, "resources.distribution": "random",
               "run.seed": 1, "run.max_time_s": 3600.0, "run.ticks_per_second": 16}
DELIVERY_DELAY_S = (5.0, 30.0)  # synthetic travel time from pickup to nest, uniform range

SCHEMA_SQL = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE sweeps (sweep_id INTEGER PRIMARY KEY, name TEXT NOT NULL, file_path TEXT NOT NULL,
  file_text TEXT NOT NULL, sweep_hash TEXT NOT NULL, base_config TEXT NOT NULL,
  axes TEXT NOT NULL, replicates INTEGER NOT NULL, seed INTEGER NOT NULL,
  total_runs INTEGER NOT NULL);
CREATE TABLE runs (run_id INTEGER PRIMARY KEY,
  sweep_id INTEGER NOT NULL REFERENCES sweeps(sweep_id), run_index INTEGER NOT NULL,
  cell_index INTEGER NOT NULL, replicate INTEGER NOT NULL, seed INTEGER NOT NULL,
  config_hash TEXT NOT NULL, status TEXT NOT NULL, sim_time_s REAL NOT NULL,
  collected INTEGER NOT NULL, picked_up INTEGER NOT NULL, last_pickup_s REAL,
  completion_s REAL, wall_s REAL NOT NULL, extras TEXT NOT NULL, {config_columns},
  UNIQUE (sweep_id, run_index));
CREATE TABLE milestones (run_id INTEGER NOT NULL REFERENCES runs(run_id), kind TEXT NOT NULL,
  fraction REAL NOT NULL, time_s REAL, PRIMARY KEY (run_id, kind, fraction));
CREATE TABLE pickups (run_id INTEGER NOT NULL, idx INTEGER NOT NULL, time_s REAL NOT NULL,
  PRIMARY KEY (run_id, idx));
CREATE TABLE deliveries (run_id INTEGER NOT NULL, idx INTEGER NOT NULL, time_s REAL NOT NULL,
  PRIMARY KEY (run_id, idx));
CREATE TABLE timeseries (run_id INTEGER NOT NULL, time_s REAL NOT NULL,
  picked_up INTEGER NOT NULL, collected INTEGER NOT NULL, carrying INTEGER NOT NULL,
  pheromones INTEGER NOT NULL, clusters INTEGER NOT NULL, repulsive_points INTEGER NOT NULL,
  cells_visited INTEGER NOT NULL, robots_searching INTEGER, robots_returning INTEGER,
  PRIMARY KEY (run_id, time_s)) WITHOUT ROWID;
"""
TIMESERIES_EVERY_S = 50.0  # the fixture's sampling interval (the simulator's default is 10 s)

# Synthetic model: seconds per resource scale by algorithm and distribution.
ALGORITHM_SCALE = {"cpfa": 1.5, "gpfa": 1.0, "arpc": 0.85, "ddsa": 1.1}
DISTRIBUTION_SCALE = {"random": 1.0, "clustered": 0.75, "powerlaw": 0.9}
VARIANT_SCALE = {"paper": 1.0, "authors-code": 1.1}
BASE_SECONDS_PER_RESOURCE = 4.0
ROBOTS_REFERENCE = 16  # more robots, proportionally faster pickups


def synthetic_pickup_times(config, replicate, seed):
    """Pickups as a depletion process: the gap before pickup i grows as resources run out.

    The layout factor depends only on the seed (shared by all algorithms of a replicate), the
    rest on the seed and the algorithm, so paired tests see a layout effect.
    """
    n = int(config["resources.count"])
    layout = math.exp(0.15 * np.random.default_rng(seed).standard_normal())
    scale = (BASE_SECONDS_PER_RESOURCE * (config["arena.size_m"] / 14.0) ** 2 * layout
             * ALGORITHM_SCALE.get(config["swarm.algorithm"], 1.0)
             * DISTRIBUTION_SCALE.get(config["resources.distribution"], 1.0)
             * ROBOTS_REFERENCE / float(config["swarm.robots"]))
    if config["swarm.algorithm"] == "arpc":
        scale *= VARIANT_SCALE.get(config["arpc.variant"], 1.0)
    variant = config["arpc.variant"] if config["swarm.algorithm"] == "arpc" else ""
    key = int(hashlib.sha256(f"{seed}/{config['swarm.algorithm']}/{variant}".encode())
              .hexdigest()[:12], 16)
    rng = np.random.default_rng(key)
    remaining = np.arange(n, 0, -1)
    return np.cumsum(rng.exponential(scale * n / remaining))


@dataclass
class SweepSpec:
    """One sweep of the fixture: axes in file order, replicates, overrides of BASE_CONFIG."""

    name: str
    axes: dict
    replicates: int
    seed: int = 7
    base: dict = field(default_factory=dict)
    model: object = synthetic_pickup_times


def default_specs():
    """Small sweeps, one per report style, plus a one-algorithm and a variant sweep."""
    algorithms = ["cpfa", "gpfa", "arpc"]
    return [
        SweepSpec("exp1", {"swarm.algorithm": algorithms,
                           "resources.distribution": ["clustered", "powerlaw", "random"],
                           "resources.count": [16, 32, 80]}, 6,
                  base={"run.max_time_s": 1800.0}),
        SweepSpec("exp2", {"swarm.algorithm": algorithms,
                           "resources.distribution": ["clustered", "powerlaw", "random"]}, 8),
        SweepSpec("exp3", {"swarm.algorithm": algorithms,
                           "arena.size_m": [8.0, 10.0, 12.0, 14.0, 16.0]}, 6,
                  base={"run.max_time_s": 1400.0}),
        SweepSpec("variants", {"swarm.algorithm": ["gpfa", "arpc"],
                               "arpc.variant": ["paper", "authors-code"]}, 6),
        SweepSpec("single", {"resources.distribution": ["clustered", "random"]}, 5,
                  base={"swarm.algorithm": "arpc"}),
        SweepSpec("robots", {"swarm.robots": [4, 8, 16, 32], "swarm.algorithm": ["cpfa", "arpc"]},
                  5, base={"run.max_time_s": 8000.0}),
    ]


def _seed_of(sweep_seed, replicate):
    return int(hashlib.sha256(f"{sweep_seed}:{replicate}".encode()).hexdigest()[:8], 16)


def _milestones(times, n):
    """[(fraction, time or None)] with milestone k = first time 10 * count >= k * n."""
    rows = []
    for k in range(1, 11):
        needed = math.ceil(k * n / 10)
        rows.append((k / 10, float(times[needed - 1]) if needed <= len(times) else None))
    return rows


def _run_row(config, times, seed):
    """(runs columns dict, pickup times, delivery times) for one synthetic run."""
    n, max_time = int(config["resources.count"]), float(config["run.max_time_s"])
    picked = np.sort(np.asarray(times, dtype=float))
    picked = picked[picked <= max_time]
    delay = np.random.default_rng(seed + 1).uniform(*DELIVERY_DELAY_S, len(picked))
    delivered = np.sort(picked + delay)
    delivered = delivered[delivered <= max_time]
    complete = len(delivered) == n
    row = {"status": "done", "sim_time_s": float(delivered[-1]) if complete else max_time,
           "collected": len(delivered), "picked_up": len(picked),
           "last_pickup_s": float(picked[-1]) if len(picked) else None,
           "completion_s": float(delivered[-1]) if complete else None}
    return row, picked, delivered


def _insert_sweep(db, sweep_id, spec, first_run_id):
    keys = list(spec.axes)
    cells = list(itertools.product(*(spec.axes[k] for k in keys)))
    base = dict(BASE_CONFIG, **spec.base)
    base_toml = "\n".join(f"{k} = {json.dumps(v)}" for k, v in base.items())
    db.execute("INSERT INTO sweeps VALUES (?,?,?,?,?,?,?,?,?,?)",
               (sweep_id, spec.name, f"experiments/{spec.name}.toml", base_toml,
                hashlib.sha256(spec.name.encode()).hexdigest()[:16], base_toml,
                json.dumps(spec.axes), spec.replicates, spec.seed,
                len(cells) * spec.replicates))
    run_id = first_run_id
    for cell_index, values in enumerate(cells):
        for replicate in range(spec.replicates):
            seed = _seed_of(spec.seed, replicate)
            config = dict(base, **dict(zip(keys, values)), **{"run.seed": seed})
            _insert_run(db, run_id, sweep_id, cell_index, replicate, config, spec.model)
            run_id += 1
    return run_id


def synthetic_extras(config, replicate, picked):
    """Telemetry as the simulator stores it in runs.extras: shared keys and per-algorithm ones."""
    extras = {"pheromones_laid": float(len(picked) // 2), "give_ups": float(replicate % 3),
              "carry_mean_s": 20.0 + replicate}
    if config["swarm.algorithm"] == "arpc":
        extras["arpc_clusters"] = float(5 + replicate)
    return extras


def _insert_run(db, run_id, sweep_id, cell_index, replicate, config, model):
    seed = config["run.seed"]
    row, picked, delivered = _run_row(config, model(config, replicate, seed), seed)
    run_index = cell_index * 1000 + replicate
    columns = ["run_id", "sweep_id", "run_index", "cell_index", "replicate", "seed",
               "config_hash", "wall_s", "extras"] + list(row) + list(CONFIG_COLUMNS)
    values = [run_id, sweep_id, run_index, cell_index, replicate, seed,
              hashlib.sha256(json.dumps(config, sort_keys=True).encode()).hexdigest()[:16],
              0.01, json.dumps(synthetic_extras(config, replicate, picked))] + list(row.values()) \
        + [config[k] for k in CONFIG_COLUMNS]
    quoted = ", ".join(f'"{c}"' for c in columns)
    db.execute(f"INSERT INTO runs ({quoted}) VALUES ({', '.join('?' * len(values))})", values)
    n = int(config["resources.count"])
    for kind, times in (("pickup", picked), ("delivery", delivered)):
        db.executemany("INSERT INTO milestones VALUES (?,?,?,?)",
                       [(run_id, kind, f, t) for f, t in _milestones(times, n)])
    db.executemany("INSERT INTO pickups VALUES (?,?,?)",
                   [(run_id, i, float(t)) for i, t in enumerate(picked)])
    db.executemany("INSERT INTO deliveries VALUES (?,?,?)",
                   [(run_id, i, float(t)) for i, t in enumerate(delivered)])
    end = float(row["sim_time_s"])
    times = list(np.arange(0.0, end, TIMESERIES_EVERY_S)) + [end]
    robots = int(config["swarm.robots"])
    samples = []
    for t in times:
        got, found = int(np.sum(delivered <= t)), int(np.sum(picked <= t))
        samples.append((run_id, float(t), found, got, found - got, 0, 0, 0, 0,
                        robots - (found - got), found - got))
    db.executemany("INSERT OR IGNORE INTO timeseries VALUES (?,?,?,?,?,?,?,?,?,?,?)", samples)


def build_fixture_store(path, specs=None):
    """Writes a store with one sweep per spec (default_specs() if None) to `path`."""
    if os.path.exists(path):
        os.remove(path)
    db = sqlite3.connect(path)
    db.execute("PRAGMA journal_mode=WAL")
    columns = ", ".join(f'"{k}" {t}' for k, t in CONFIG_COLUMNS.items())
    db.executescript(SCHEMA_SQL.format(config_columns=columns))
    db.executemany("INSERT INTO meta VALUES (?,?)",
                   [("schema_version", SCHEMA_VERSION), ("created_by", "fixture_store.py")])
    run_id = 1
    for sweep_id, spec in enumerate(specs or default_specs(), start=1):
        run_id = _insert_sweep(db, sweep_id, spec, run_id)
    db.commit()
    db.close()
    return path

