"""sweep(): a sweep into a result store by the command line's runner."""

import copy
import os
import warnings
from collections.abc import Mapping

from swarmforage import _core, _toml
from swarmforage._source import assignments, file_argument
from swarmforage._store import load

DICT_SWEEP_FILE = "<dict>"  # the store's file_path of a sweep given as a dict
DICT_SWEEP_NAME = "python"  # its name unless [sweep] name says otherwise
INTERRUPTED = (130, 143)    # SIGINT, SIGTERM: finished runs are kept


def _spec_text(spec):
    """(file, text or None) of sweep()'s spec argument."""
    if isinstance(spec, Mapping):
        spec = copy.deepcopy(dict(spec))
        table = spec.setdefault("sweep", {})
        if isinstance(table, Mapping) and "name" not in table:
            table["name"] = DICT_SWEEP_NAME
        return DICT_SWEEP_FILE, _toml.dumps(spec)
    if isinstance(spec, (str, os.PathLike)):
        return file_argument(spec), None
    raise TypeError(f"spec: expected a sweep file path or a dict, got {type(spec).__name__}")


def sweep(spec, db, jobs=0, *, replicates=None, overrides=None, force_new_sweep=False,
          quiet=True):
    """Runs a sweep into the result store `db` (SQLite, created if missing; resumed if it
    holds the same sweep) as ``swarmforage sweep`` does, and returns the sweep's runs as a
    pandas DataFrame (``load(db, sweep).runs``).

    spec: a sweep file path, or a dict of the same tables ({"swarm": {"robots": 16},
    "sweep": {"replicates": 30, "axes": {"swarm.algorithm": ["cpfa", "gpfa"]}}}).
    jobs: worker threads (0 = all cores). replicates, overrides: as --replicates and --set.
    The GIL is released while it runs. Ctrl-C (SIGINT) or SIGTERM stops it cleanly: the runs
    in flight finish, every finished run is kept, and KeyboardInterrupt is raised; call
    sweep() again to resume. Raises ConfigError on bad input (nothing is written) and
    StoreError on a store it cannot use.
    """
    file, text = _spec_text(spec)
    db = os.fspath(db)
    sets = assignments(overrides) if overrides else []
    status, sweep_id = _core.sweep(file, text, db, int(jobs), replicates, sets,
                                   bool(force_new_sweep), bool(quiet))
    if status in INTERRUPTED:
        raise KeyboardInterrupt(f"sweep interrupted; finished runs are kept in {db}: call "
                                "sweep() again to resume")
    if status != 0:
        warnings.warn(f"sweep into {db}: some runs failed or the store failed (the messages "
                      "above, on standard error); call sweep() again to retry them",
                      RuntimeWarning, stacklevel=2)
    return load(db, sweep_id).runs
