"""Bad input raises ConfigError (a ValueError) with the command line's one-line message."""

import pytest

import swarmforage as sf
from conftest import cli_error


def test_config_error_is_a_value_error():
    assert issubclass(sf.ConfigError, ValueError)
    assert sf.ConfigError.__module__ == "swarmforage"


# (keys given to run(), the --set arguments of the same input)
BAD_SETS = [
    ({"swarm.robots": "abc"}, ["swarm.robots=abc"]),
    ({"swarm.robotz": 3}, ["swarm.robotz=3"]),
    ({"swarm.robots": 0}, ["swarm.robots=0"]),
    ({"arena.size_m": -1.5}, ["arena.size_m=-1.5"]),
    ({"swarm.algorithm": "antcolony"}, ["swarm.algorithm=antcolony"]),
    ({"resources.count": 100000, "arena.size_m": 2.0},
     ["resources.count=100000", "arena.size_m=2.0"]),
    ({"run.ticks_per_second": 15}, ["run.ticks_per_second=15"]),
    ({"run.max_time_s": float("nan")}, ["run.max_time_s=nan"]),
    ({"run.end_condition": True}, ["run.end_condition=true"]),
    ({"swarm": {"robots": 2.5}}, ["swarm.robots=2.5"]),
]


@pytest.mark.parametrize("keys,sets", BAD_SETS)
def test_bad_keys_as_the_cli(cli, keys, sets):
    message = cli_error(cli("run", *[w for s in sets for w in ("--set", s)]))
    for call in (lambda: sf.run(keys), lambda: sf.config(keys)):
        with pytest.raises(sf.ConfigError) as error:
            call()
        assert str(error.value) == message


@pytest.mark.parametrize("seed", [-1, 2**63])
def test_bad_seed_as_the_cli(cli, seed):
    message = cli_error(cli("run", "--seed", seed))
    with pytest.raises(sf.ConfigError) as error:
        sf.run(seed=seed)
    assert str(error.value) == message


def test_every_bad_experiment_file_as_the_cli(cli, source_dir, monkeypatch):
    folder = source_dir / "tests" / "bad_inputs"
    monkeypatch.chdir(folder)
    compared = 0
    for path in sorted((folder / "exp").glob("*.toml")):
        if path.stem == "good":
            continue
        name = f"exp/{path.name}"
        completed = cli("run", name, cwd=folder)
        with pytest.raises(sf.ConfigError) as error:
            sf.run(name)
        assert str(error.value) == cli_error(completed), name
        compared += 1
    assert compared >= 30


@pytest.mark.parametrize("name", ["missing.toml", "exp", ""])
def test_missing_file_as_the_cli(cli, source_dir, monkeypatch, name):
    folder = source_dir / "tests" / "bad_inputs"
    monkeypatch.chdir(folder)
    message = cli_error(cli("run", name, cwd=folder))
    with pytest.raises(sf.ConfigError) as error:
        sf.run(name)
    assert str(error.value) == message


def test_recording_limits():
    with pytest.raises(sf.ConfigError, match=r"^every_ticks 0: expected an integer in \[1, "):
        sf.run(record=True, every_ticks=0)
    with pytest.raises(sf.ConfigError, match="^record: recording .* raise every_ticks or"):
        sf.run({"swarm.robots": 20000, "arena.size_m": 1000.0, "run.max_time_s": 100000.0},
               record=True, every_ticks=1)


def test_numpy_scalars_as_python_numbers():
    import numpy as np

    keys = {"swarm.robots": np.int64(8), "arena.size_m": np.float64(10.5),
            "gpfa.fit_spiral_gap": np.bool_(not sf.config()["gpfa.fit_spiral_gap"])}
    resolved = sf.config(keys)
    assert resolved == sf.config({k: v.item() for k, v in keys.items()})
    assert resolved["swarm.robots"] == 8 and resolved["arena.size_m"] == 10.5


def test_wrong_python_types():
    with pytest.raises(TypeError, match="swarm.robots"):
        sf.run({"swarm.robots": [1, 2]})
    with pytest.raises(TypeError):
        sf.run(42)
    with pytest.raises(TypeError):
        sf.run(seed=True)
