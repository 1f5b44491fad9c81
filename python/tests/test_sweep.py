"""sweep() writes the store `swarmforage sweep` writes; load() reads it; Ctrl-C keeps runs."""

import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time

import pytest

import swarmforage as sf
from conftest import cli_error

GOOD = "tests/bad_inputs/sweep/good.toml"  # 4 tiny runs


def table(db, query):
    with sqlite3.connect(db) as connection:
        return connection.execute(query).fetchall()


def runs_without_wall_time(db):
    with sqlite3.connect(db) as connection:
        cursor = connection.execute("SELECT * FROM runs ORDER BY run_id")
        names = [d[0] for d in cursor.description]
        return [{k: v for k, v in zip(names, row) if k != "wall_s"} for row in cursor]


def test_sweep_equals_cli(cli, source_dir, tmp_path):
    expected_db, db = tmp_path / "cli.sqlite", tmp_path / "py.sqlite"
    assert cli("sweep", source_dir / GOOD, "--db", expected_db, "--jobs", 2, "--quiet").returncode == 0
    runs = sf.sweep(source_dir / GOOD, db=db, jobs=2)
    assert len(runs) == 4 and set(runs["status"]) == {"done"}
    assert list(runs["resources.distribution"]) == ["random", "random", "clustered", "clustered"]
    assert runs_without_wall_time(db) == runs_without_wall_time(expected_db)
    for name in ("milestones", "pickups", "deliveries"):
        query = f"SELECT * FROM {name} ORDER BY 1, 2, 3"
        assert table(db, query) == table(expected_db, query), name
    # Each run is the run() of its configuration and seed.
    run = sf.run({"swarm.robots": 4, "arena.size_m": 4, "resources.count": 4,
                  "run.max_time_s": 20, "resources.distribution": "clustered"},
                 seed=int(runs["seed"][2]))
    assert run.config_hash == runs["config_hash"][2]
    assert run.picked_up == runs["picked_up"][2]


def test_dict_sweep_resume_and_load(tmp_path):
    db = tmp_path / "dict.sqlite"
    spec = {"swarm": {"robots": 4}, "arena.size_m": 4, "resources": {"count": 4},
            "run": {"max_time_s": 20.0},
            "sweep": {"seed": 3, "replicates": 3, "axes": {"swarm.algorithm": ["cpfa", "ddsa"]}}}
    first = sf.sweep(spec, db=db, jobs=1)
    assert len(first) == 6 and list(first["swarm.algorithm"]).count("ddsa") == 3
    again = sf.sweep(spec, db=db)  # already done: nothing runs, the same runs come back
    assert again.drop(columns="wall_s").equals(first.drop(columns="wall_s"))
    assert table(db, "SELECT name, file_path FROM sweeps") == [("python", "<dict>")]
    store = sf.load(db)
    assert len(store.runs) == 6 and len(store.sweeps) == 1
    assert len(store.milestones) == 6 * 2 * 10
    picked = store.runs.set_index("run_id")["picked_up"]
    assert store.pickups.groupby("run_id").size().reindex(picked.index, fill_value=0).equals(picked)
    assert list(store.pickups.columns) == ["run_id", "idx", "time_s"]
    assert len(sf.load(db, sweep="python").runs) == 6


def test_bad_sweeps_as_the_cli(cli, source_dir, tmp_path, monkeypatch):
    folder = source_dir / "tests" / "bad_inputs"
    monkeypatch.chdir(folder)
    compared = 0
    for path in sorted((folder / "sweep").glob("*.toml")):
        if path.stem in ("good", "other"):
            continue
        name, db = f"sweep/{path.name}", tmp_path / f"{path.stem}.sqlite"
        completed = cli("sweep", name, "--db", db, "--quiet", cwd=folder)
        if completed.returncode != 2:
            continue
        with pytest.raises(sf.ConfigError) as error:
            sf.sweep(name, db=db)
        assert str(error.value) == cli_error(completed), name
        assert not db.exists()
        compared += 1
    assert compared >= 20


def test_store_errors(tmp_path):
    with pytest.raises(sf.StoreError, match="no such store file"):
        sf.load(tmp_path / "missing.sqlite")
    bad = tmp_path / "text.sqlite"
    bad.write_text("not a database\n")
    with pytest.raises(sf.ConfigError, match="not an SQLite database"):
        sf.sweep({"sweep": {"replicates": 1}}, db=bad)
    with pytest.raises(sf.StoreError, match="not an SQLite database"):
        sf.load(bad)


INTERRUPTED_SWEEP = textwrap.dedent("""
    import sys
    import swarmforage as sf
    spec = {"run": {"max_time_s": 2000.0}, "sweep": {"replicates": 40}}
    try:
        sf.sweep(spec, db=sys.argv[1], jobs=1)
    except KeyboardInterrupt as error:
        print("interrupted:", error, flush=True)
        sys.exit(3)
    print("finished")
""")


def done_runs(db):
    try:
        return table(db, "SELECT COUNT(*) FROM runs WHERE status = 'done'")[0][0]
    except sqlite3.Error:
        return 0


def test_ctrl_c_stops_cleanly_and_keeps_finished_runs(tmp_path):
    db = tmp_path / "interrupted.sqlite"
    child = subprocess.Popen([sys.executable, "-c", INTERRUPTED_SWEEP, str(db)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             env=os.environ.copy())
    deadline = time.monotonic() + 120
    while done_runs(db) < 2 and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=120)
    assert child.returncode == 3, (out, err)
    assert out.startswith("interrupted: sweep interrupted; finished runs are kept")
    kept = done_runs(db)
    assert 2 <= kept < 40
    assert table(db, "SELECT COUNT(*) FROM claims") == [(0,)]
    runs = sf.sweep({"run": {"max_time_s": 2000.0}, "sweep": {"replicates": 40}}, db=db, jobs=2)
    assert len(runs) == 40 and set(runs["status"]) == {"done"}
