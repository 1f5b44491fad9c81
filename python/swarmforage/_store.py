"""load(): a result store as pandas frames, through the analysis package's loader."""

import os

from swarmforage._core import StoreError

try:
    from swarmforage_analysis import store as _analysis_store
except ImportError as _error:  # the package is installed and copied beside this one
    raise ImportError(f"swarmforage needs its analysis package beside it: {_error}") from None

Store = _analysis_store.Store
Store.__module__ = "swarmforage"


def load(db, sweep=None):
    """Reads a result store (SQLite, written by ``sweep()`` or ``swarmforage sweep``) into a
    Store: ``.runs`` (one row per run, one column per configuration key), ``.milestones``,
    ``.pickups`` and ``.deliveries`` (pandas DataFrames) and ``.sweeps``. Every sweep in the
    store, or only `sweep` (its name or id). Raises StoreError on a missing or bad store."""
    try:
        return _analysis_store.load(os.fspath(db), sweep)
    except _analysis_store.ReportError as error:
        raise StoreError(str(error)) from None
