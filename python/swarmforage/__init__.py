"""swarmforage: run, sweep and analyse central-place foraging robot swarms from Python.

The functions call the simulator's C++ core directly (the extension ``swarmforage._core``):
the same configuration and seed give the same result, bit for bit, as ``swarmforage run``.

    import swarmforage as sf
    result = sf.run({"swarm.algorithm": "arpc"}, seed=7)   # a Result: run --json's fields
    result.completion_s, result.pickups_s                  # a float, a numpy array
    runs = sf.sweep("experiments/paper/exp2.toml", db="exp2.sqlite", jobs=2)  # a DataFrame
    store = sf.load("exp2.sqlite")                         # .runs, .milestones, .pickups

Bad input raises ConfigError (a ValueError) with the command line's one-line message.
Guide: docs/python.md.
"""

from swarmforage._core import ConfigError, StoreError
from swarmforage._run import Result, config, describe, run
from swarmforage._store import Store, load
from swarmforage._sweep import sweep

__version__ = "0.1.0"
__all__ = ["ConfigError", "Result", "Store", "StoreError", "config", "describe", "load", "run",
           "sweep"]

for _error in (ConfigError, StoreError):
    _error.__module__ = __name__
ConfigError.__doc__ = ("Bad input (a key, a value out of range, a file): str() is the one-line "
                       "message the command line prints.")
StoreError.__doc__ = "A result store that cannot be read or written: str() is the whole message."
del _error
