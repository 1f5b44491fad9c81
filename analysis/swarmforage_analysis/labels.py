"""Names as the paper writes them: algorithms (ARPC, CPFA, GPFA, DDSA), axes, values, facets
and measures. Figures and tables for readers use these; CSV columns keep the store's keys."""

import re

import numpy as np

ALGORITHM_NAMES = {"cpfa": "CPFA", "gpfa": "GPFA", "arpc": "ARPC", "ddsa": "DDSA"}
VARIANT_NAMES = {"paper": "paper", "authors-code": "authors' code"}

AXIS_NAMES = {
    "swarm.algorithm": "Algorithm",
    "arpc.variant": "ARPC variant",
    "resources.distribution": "Distribution",
    "resources.count": "Number of resources",
    "arena.size_m": "Arena side (m)",
    "swarm.robots": "Number of robots",
    "run.max_time_s": "Time limit (s)",
}
# The paper's figure captions: "Clustered distribution", "Powerlaw distribution", ...
DISTRIBUTION_NAMES = {"clustered": "Clustered", "powerlaw": "Powerlaw", "random": "Random"}
ACRONYMS = {"cpfa": "CPFA", "gpfa": "GPFA", "arpc": "ARPC", "ddsa": "DDSA", "rng": "RNG",
            "id": "ID"}
UNITS = {"s": "s", "m": "m", "mps": "m/s", "deg": "°", "rad": "rad", "pct": "%", "n": "N",
         "kg": "kg"}


def algorithm_name(label):
    """'arpc' -> 'ARPC', 'arpc (authors-code)' -> "ARPC (authors' code)", other labels as is."""
    label = str(label)
    match = re.fullmatch(r"(\w+) \((.+)\)", label)
    if match:
        base, variant = match.groups()
        return f"{ALGORITHM_NAMES.get(base, base)} ({VARIANT_NAMES.get(variant, variant)})"
    return ALGORITHM_NAMES.get(label, label)


def humanize(key):
    """'prob_switch_to_search' -> 'Prob switch to search', 'cell_size_m' -> 'Cell size (m)',
    'arpc_clusters' -> 'ARPC clusters'."""
    words = str(key).replace("-", "_").split("_")
    unit = None
    if len(words) > 1 and words[-1] in UNITS:
        unit = UNITS[words.pop()]
    words = [ACRONYMS.get(w, w) for w in words if w]
    text = " ".join(words)
    text = text[:1].upper() + text[1:]
    return f"{text} ({unit})" if unit else text


def axis_name(column):
    """Human name of a configuration key: 'swarm.robots' -> 'Number of robots'."""
    if column in AXIS_NAMES:
        return AXIS_NAMES[column]
    if column == "algorithm":
        return "Algorithm"
    section, _, key = str(column).partition(".")
    if not key:
        return humanize(section)
    prefix = ACRONYMS.get(section)
    name = humanize(key)
    return f"{prefix} {name[:1].lower() + name[1:]}" if prefix else name


def format_number(value):
    """14.0 -> '14', 0.5 -> '0.5', 'random' -> 'random'."""
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (float, np.floating)):
        value = float(value)
        return str(int(value)) if value.is_integer() else f"{value:g}"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    return str(value)


def value_name(column, value):
    """A value as a reader sees it: 'clustered' -> 'Clustered', 14.0 -> '14', 'cpfa' -> 'CPFA'."""
    if column == "resources.distribution":
        return DISTRIBUTION_NAMES.get(str(value), str(value))
    if column in ("swarm.algorithm", "algorithm"):
        return algorithm_name(value)
    if column == "arpc.variant":
        return VARIANT_NAMES.get(str(value), str(value))
    return format_number(value)


def facet_part(column, value):
    """One axis of a facet as a phrase: 'Clustered distribution', '48 resources',
    '14 × 14 m arena', '16 robots', otherwise 'Name = value'."""
    shown = value_name(column, value)
    if column == "resources.distribution":
        return f"{shown} distribution"
    if column == "resources.count":
        return f"{shown} resources"
    if column == "arena.size_m":
        return f"{shown} × {shown} m arena"
    if column == "swarm.robots":
        return f"{shown} robots"
    if column == "arpc.variant":
        return f"ARPC {shown}"
    if column in ("swarm.algorithm", "algorithm"):
        return shown
    return f"{axis_name(column)} = {shown}"


def facet_title(facet):
    """{'resources.distribution': 'clustered'} -> 'Clustered distribution'; {} -> 'All runs'."""
    return ", ".join(facet_part(k, v) for k, v in facet.items()) or "All runs"
