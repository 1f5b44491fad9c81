"""run(), config() and describe(): one simulation and the configuration keys."""

import json
import operator

import numpy as np

from swarmforage import _core
from swarmforage._source import config_source, seed_argument

DEFAULT_EVERY_TICKS = 8  # one sample every 0.5 s at 16 ticks per second, as run --replay


class Result:
    """One run: every field of ``swarmforage run --json`` as an attribute (``to_dict()`` gives
    them all, ``json`` the text the command prints), except that ``pickups_s`` and
    ``deliveries_s`` are numpy arrays and ``milestones_s`` / ``delivery_milestones_s`` numpy
    arrays with NaN for a milestone not reached. ``telemetry`` is ``extras``.

    With ``run(record=True)``: ``sample_times_s`` (samples), ``positions_m`` (robots x samples
    x 2), ``headings_rad``, ``states`` (indices into ``state_names``) and ``carrying``
    (robots x samples). Without, they are None.
    """

    _ARRAYS = ("pickups_s", "deliveries_s", "milestones_s", "delivery_milestones_s")
    _TRAJECTORY = ("sample_ticks", "sample_times_s", "positions_m", "headings_rad", "states",
                   "carrying", "state_names")

    def __init__(self, json_text, trajectory=None):
        self.json = json_text
        self._data = json.loads(json_text)
        for name in self._ARRAYS:
            values = [np.nan if v is None else v for v in self._data[name]]
            setattr(self, name, np.array(values, dtype=np.float64))
        for name in self._TRAJECTORY:
            setattr(self, name, None)
        if trajectory is not None:
            self._set_trajectory(trajectory)

    def _set_trajectory(self, t):
        """Sample-major arrays from the core, as robots x samples."""
        self.sample_ticks = t["ticks"]
        self.sample_times_s = t["times_s"]
        self.positions_m = np.ascontiguousarray(t["positions_m"].transpose(1, 0, 2))
        self.headings_rad = np.ascontiguousarray(t["headings_rad"].T)
        self.states = np.ascontiguousarray(t["states"].T)
        self.carrying = np.ascontiguousarray(t["carrying"].T.astype(bool))
        self.state_names = list(t["state_names"])

    def __getattr__(self, name):
        data = self.__dict__.get("_data")
        if data is not None and name in data:
            return data[name]
        raise AttributeError(f"Result has no attribute {name!r}")

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._data))

    @property
    def telemetry(self):
        """Algorithm telemetry (run --json's "extras"), e.g. ARPC cluster counts."""
        return self._data["extras"]

    def to_dict(self):
        """Every field as ``json.loads`` of ``swarmforage run --json`` gives it."""
        return json.loads(self.json)

    def __repr__(self):
        d = self._data
        completion = "-" if d["completion_s"] is None else f"{d['completion_s']:.1f} s"
        return (f"<swarmforage.Result {d['algorithm']}, {d['robots']} robots, seed {d['seed']}: "
                f"delivered {d['collected']}/{d['resources']}, completion {completion}>")


def run(config=None, seed=None, record=False, *, every_ticks=DEFAULT_EVERY_TICKS,
        overrides=None):
    """Simulates one run and returns its Result, as ``swarmforage run --json`` would.

    config: None (the built-in paper setup), a dict of keys ({"swarm.algorithm": "arpc"} or
    {"swarm": {"algorithm": "arpc"}}: like --set), or an experiment file path (TOML).
    seed: the root seed (like --seed; default run.seed). record: also sample the robots'
    poses and states every `every_ticks` ticks. overrides: a dict of keys applied after the
    file. The GIL is released while it simulates, so threads run runs in parallel.
    Raises ConfigError with the command line's one-line message on bad input.
    """
    file, sets = config_source(config, overrides)
    text, trajectory = _core.run(file, sets, seed_argument(seed), bool(record),
                                 operator.index(every_ticks))
    return Result(text, trajectory)


def config(config=None, seed=None, *, overrides=None):
    """The resolved, validated configuration as a flat dict {"swarm.algorithm": "cpfa", ...}
    (run --json's "config"): the defaults with no argument. Raises ConfigError."""
    file, sets = config_source(config, overrides)
    return json.loads(_core.config_json(file, sets, seed_argument(seed)))


def describe():
    """Every configuration key with its kind, default, unit, range and meaning, as a pandas
    DataFrame (what ``swarmforage run --print-config`` comments)."""
    import pandas as pd

    return pd.DataFrame(_core.describe(),
                        columns=["key", "kind", "default", "unit", "range", "doc"])
