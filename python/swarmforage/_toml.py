"""A sweep given as a dict, written as the TOML of a sweep file (docs/sweeps.md)."""

import json
from collections.abc import Mapping

from swarmforage._source import value_text


def _key(name):
    return json.dumps(name)  # a TOML basic string is a valid quoted key


def _value(key, value):
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_value(key, v) for v in value) + "]"
    if isinstance(value, str):
        return json.dumps(value)
    return value_text(key, value)  # TOML spells nan and inf as Python does


def _table(path, table, lines):
    scalars = [(k, v) for k, v in table.items() if not isinstance(v, Mapping)]
    tables = [(k, v) for k, v in table.items() if isinstance(v, Mapping)]
    if path:
        lines.append("[" + ".".join(_key(p) for p in path) + "]")
    for k, v in scalars:
        lines.append(f"{_key(k)} = {_value('.'.join(path + [k]), v)}")
    for k, v in tables:
        _table(path + [k], v, lines)


def nested(spec):
    """Top-level dotted keys ("swarm.robots": 16) moved into their section."""
    out = {}
    for key, value in spec.items():
        section, dot, rest = key.partition(".") if isinstance(key, str) else (key, "", "")
        if dot and not isinstance(value, Mapping):
            out.setdefault(section, {})[rest] = value
        elif isinstance(value, Mapping):
            out.setdefault(key, {}).update(value)
        else:
            out[key] = value
    return out


def dumps(spec):
    """The TOML text of a sweep dict: {"swarm": {...}, "sweep": {"replicates": 30, "axes":
    {"swarm.algorithm": ["cpfa", "gpfa"]}}}."""
    lines = []
    _table([], nested(spec), lines)
    return "\n".join(lines) + "\n"
