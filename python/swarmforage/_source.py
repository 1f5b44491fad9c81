"""Turns the Python forms of a configuration (None, a dict, a file path) into what the
command line takes: an experiment file and --set assignments."""

import operator
import os
from collections.abc import Mapping

from swarmforage._core import ConfigError

MAX_SEED = 2**63 - 1


def value_text(key, value):
    """`value` as --set spells it: true/false, integers, shortest round-trip reals, names."""
    if hasattr(value, "dtype") and getattr(value, "shape", None) == ():
        value = value.item()  # numpy scalars: np.bool_ a bool, np.float32 a float
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return float.__repr__(value)
    if isinstance(value, str):
        return value
    try:
        return str(operator.index(value))  # int and other integer types
    except TypeError:
        pass
    raise TypeError(f"configuration key {key!r}: expected a bool, int, float or str, "
                    f"got {type(value).__name__}")


def assignments(mapping, prefix=""):
    """["section.key=value", ...] from a flat ({"swarm.robots": 16}) or nested
    ({"swarm": {"robots": 16}}) mapping, in its order."""
    out = []
    for key, value in mapping.items():
        if not isinstance(key, str):
            raise TypeError(f"configuration keys are strings, got {key!r}")
        if isinstance(value, Mapping):
            out += assignments(value, f"{prefix}{key}.")
        else:
            out.append(f"{prefix}{key}={value_text(prefix + key, value)}")
    return out


def file_argument(path, what="file"):
    """A path as the command line's file argument takes it: ConfigError, with the command
    line's message, if it is empty, missing or a directory."""
    path = os.fspath(path)
    if not path:
        raise ConfigError(f"{what}: expected a file name, got an empty string")
    if not os.path.exists(path):
        raise ConfigError(f"{what}: File does not exist: {path}")
    if os.path.isdir(path):
        raise ConfigError(f"{what}: File is actually a directory: {path}")
    return path


def config_source(config, overrides):
    """(experiment file or "", --set assignments) of run()'s and config()'s arguments."""
    file, sets = "", []
    if config is None:
        pass
    elif isinstance(config, Mapping):
        sets += assignments(config)
    elif isinstance(config, (str, os.PathLike)):
        file = file_argument(config)
    else:
        raise TypeError("config: expected None, a dict of keys or an experiment file path, got "
                        f"{type(config).__name__}")
    if overrides:
        sets += assignments(overrides)
    return file, sets


def seed_argument(seed):
    """None, or the seed as an int in [0, 2^63 - 1] (ConfigError as --seed's otherwise)."""
    if seed is None:
        return None
    if isinstance(seed, bool):
        raise TypeError("seed: expected an int, got bool")
    seed = operator.index(seed)
    if not 0 <= seed <= MAX_SEED:
        raise ConfigError(f"--seed: expected an integer in [0, {MAX_SEED}], got '{seed}'")
    return seed
