"""Checks the third-party imports before anything else touches them (stdlib only)."""

import importlib

# (module to import, name in messages, Debian package providing it), in dependency order.
REQUIRED_MODULES = (
    ("numpy", "numpy", "python3-numpy"),
    ("scipy.stats", "scipy", "python3-scipy"),
    ("pandas", "pandas", "python3-pandas"),
    ("matplotlib", "matplotlib", "python3-matplotlib"),
)


def first_missing_package():
    """Returns (package name, Debian package) of the first import that fails, or None."""
    for module, name, debian in REQUIRED_MODULES:
        try:
            importlib.import_module(module)
        except ImportError:
            return name, debian
    return None


def missing_package_message(name, debian):
    """The one-line message printed when a package is missing."""
    return f"swarmforage report: missing Python package {name}: install Debian package {debian}"
