"""run() and config() give what `swarmforage run --json` gives, bit for bit."""

import json

import numpy as np
import pytest

import swarmforage as sf
from conftest import without_wall_time

# (dict of keys, the same as --set arguments, seed)
CASES = [
    ({}, [], 7),
    ({"swarm.algorithm": "gpfa"}, ["swarm.algorithm=gpfa"], 1),
    ({"swarm": {"algorithm": "arpc"}, "arena": {"size_m": 10.0}},
     ["swarm.algorithm=arpc", "arena.size_m=10.0"], 3),
    ({"swarm.algorithm": "arpc", "arpc.variant": "authors-code", "resources.distribution":
      "clustered"}, ["swarm.algorithm=arpc", "arpc.variant=authors-code",
                     "resources.distribution=clustered"], 11),
    ({"swarm.algorithm": "ddsa", "swarm.robots": 6, "run.end_condition": "last-pickup"},
     ["swarm.algorithm=ddsa", "swarm.robots=6", "run.end_condition=last-pickup"], 5),
]


def set_args(sets):
    return [word for s in sets for word in ("--set", s)]


@pytest.mark.parametrize("keys,sets,seed", CASES)
def test_run_equals_cli(cli, keys, sets, seed):
    expected = cli("run", "--json", "--seed", seed, *set_args(sets))
    assert expected.returncode == 0, expected.stderr
    result = sf.run(keys, seed=seed)
    assert without_wall_time(result.json) == without_wall_time(expected.stdout)
    cli_dict, py_dict = json.loads(expected.stdout), result.to_dict()
    del cli_dict["wall_s"], py_dict["wall_s"]
    assert py_dict == cli_dict
    assert result.pickups_s.dtype == np.float64
    assert result.pickups_s.tolist() == cli_dict["pickups_s"]
    assert result.deliveries_s.tolist() == cli_dict["deliveries_s"]
    assert result.completion_s == cli_dict["completion_s"]
    assert result.telemetry == cli_dict["extras"]
    assert result.config == cli_dict["config"]


def test_experiment_file_and_overrides_equal_cli(cli, source_dir):
    exp = source_dir / "tests" / "bad_inputs" / "exp" / "good.toml"
    expected = cli("run", exp, "--json", "--seed", 2, "--set", "swarm.algorithm=gpfa")
    assert expected.returncode == 0, expected.stderr
    for config in (str(exp), exp):  # a str or a path-like
        result = sf.run(config, seed=2, overrides={"swarm.algorithm": "gpfa"})
        assert without_wall_time(result.json) == without_wall_time(expected.stdout)


def test_same_seed_same_result_and_seed_from_config():
    a, b = sf.run(seed=9), sf.run({"run.seed": 9})
    assert without_wall_time(a.json) == without_wall_time(b.json)
    assert sf.run(seed=10).pickups_s.tolist() != a.pickups_s.tolist()


def test_record_samples_without_changing_the_result():
    plain = sf.run({"swarm.algorithm": "arpc", "run.max_time_s": 300.0}, seed=4)
    recorded = sf.run({"swarm.algorithm": "arpc", "run.max_time_s": 300.0}, seed=4, record=True,
                      every_ticks=16)
    assert without_wall_time(recorded.json) == without_wall_time(plain.json)
    assert plain.positions_m is None and plain.states is None
    robots, samples = plain.robots, recorded.sample_times_s.shape[0]
    assert samples == 300 + 1  # one a second at 16 ticks per second, from tick 0
    assert recorded.positions_m.shape == (robots, samples, 2)
    assert recorded.headings_rad.shape == (robots, samples)
    assert recorded.states.shape == (robots, samples) and recorded.states.dtype == np.uint8
    assert recorded.carrying.dtype == bool and recorded.carrying.any()
    assert recorded.states.max() < len(recorded.state_names)
    assert "searching" in recorded.state_names
    half = plain.arena_m / 2
    assert np.all(np.abs(recorded.positions_m) <= half)
    assert recorded.sample_times_s[0] == 0.0 and recorded.sample_times_s[-1] == plain.sim_time_s


def test_milestones_are_arrays_with_nan_when_not_reached():
    result = sf.run({"run.max_time_s": 200.0}, seed=1)
    assert result.completion_s is None
    assert result.milestones_s.shape == (10,)
    assert np.isnan(result.milestones_s[-1])
    assert result.to_dict()["milestones_s"][-1] is None
    assert "completion -" in repr(result)


def test_config_equals_cli_config(cli):
    expected = json.loads(cli("run", "--json", "--set", "swarm.robots=8", "--set",
                              "run.max_time_s=10").stdout)["config"]
    assert sf.config({"swarm.robots": 8, "run.max_time_s": 10}) == expected
    defaults = sf.config()
    assert defaults["swarm.algorithm"] == "cpfa" and defaults["run.max_time_s"] == 8000.0
    assert sf.config(seed=5)["run.seed"] == 5
    assert set(sf.describe()["key"]) == set(defaults)


def test_threads_get_the_same_results():
    import concurrent.futures

    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        texts = list(pool.map(lambda s: without_wall_time(sf.run(seed=s).json), [1, 2, 1, 2]))
    assert texts[0] == texts[2] and texts[1] == texts[3] and texts[0] != texts[1]
