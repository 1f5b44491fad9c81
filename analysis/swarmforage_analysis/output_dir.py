"""The report folder: checked before the store is read, written under a temporary name beside
it and renamed into place once complete, so that a report folder is always one whole report
(the previous one until the new one is done), whatever interrupts the command.

A folder that exists already is replaced only if it is empty or holds a previous report and
nothing else (the files its manifest, .swarmforage-report, lists): the command never removes
what swarmforage did not write. A symbolic link to a folder is followed (the link stays).
"""

import ctypes
import os
import shutil

from swarmforage_analysis.errors import ReportError
from swarmforage_analysis.store import quote

MANIFEST = ".swarmforage-report"
_RENAME_EXCHANGE = 2  # linux/fs.h


def check(out_dir, store_path):
    """The folder the report goes to (a link followed); ReportError if it cannot be used."""
    if not out_dir:
        raise ReportError("--out: expected a directory name, got an empty string")
    shown = quote(out_dir)
    target = os.path.realpath(out_dir) if os.path.islink(out_dir) else os.path.abspath(out_dir)
    store = os.path.realpath(store_path)
    for suffix in ("", "-wal", "-shm", "-journal"):
        if target == store + suffix:
            what = "the store" if not suffix else f"the {suffix} file of the store"
            raise ReportError(f"--out {shown}: is {what}; choose another folder")
    if os.path.lexists(target):
        if not os.path.isdir(target):
            raise ReportError(f"{shown}: exists and is not a directory")
        foreign = foreign_entries(target)
        if foreign:
            raise ReportError(
                f"--out {shown}: exists and holds files that are not part of a swarmforage report "
                f"(e.g. {quote(foreign[0])}); choose a new or empty folder")
        _require_writable(target, shown)
    ancestor = os.path.dirname(target)
    while not os.path.lexists(ancestor):
        ancestor = os.path.dirname(ancestor)
    if not os.path.isdir(ancestor):
        raise ReportError(f"--out {shown}: cannot be created: {quote(ancestor)} is not a directory")
    _require_writable(ancestor, shown)
    return target


def _require_writable(directory, shown):
    if not os.access(directory, os.W_OK | os.X_OK):
        raise ReportError(f"--out {shown}: the directory {quote(directory)} is not writable")


def manifest_of(directory):
    """The names a previous report wrote into `directory` (empty if it has no manifest)."""
    try:
        with open(os.path.join(directory, MANIFEST), encoding="utf-8") as handle:
            return {line.rstrip("\n") for line in handle if line.strip()}
    except OSError:
        return set()


def foreign_entries(directory):
    """Entries of `directory` that no previous report wrote, sorted (a report of several
    sweeps lists the files of its subfolders as 'folder/name')."""
    listed = manifest_of(directory)
    allowed = listed | {MANIFEST} | {name.split("/")[0] + "/" for name in listed if "/" in name}
    foreign = []
    for name in sorted(os.listdir(directory)):
        if name in allowed:
            continue
        if name + "/" in allowed and os.path.isdir(os.path.join(directory, name)):
            foreign += [f"{name}/{inner}" for inner in sorted(os.listdir(os.path.join(directory, name)))
                        if f"{name}/{inner}" not in listed]
            continue
        foreign.append(name)
    return foreign


def _written_files(directory):
    """Every file below `directory` as a relative path with '/' (subfolders one level deep)."""
    names = []
    for name in sorted(os.listdir(directory)):
        path = os.path.join(directory, name)
        if os.path.isdir(path) and not os.path.islink(path):
            names += [f"{name}/{inner}" for inner in sorted(os.listdir(path))]
        elif name != MANIFEST:
            names.append(name)
    return names


def _exchange(a, b):
    """Atomically swaps two directories (renameat2 RENAME_EXCHANGE); False if unsupported."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd = -100
    renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                          ctypes.c_uint]
    if renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    error = ctypes.get_errno()
    if error in (38, 22, 95):  # ENOSYS, EINVAL, EOPNOTSUPP: this file system cannot swap
        return False
    raise OSError(error, os.strerror(error), b)


class Staging:
    """A temporary folder beside `target` (removed unless commit() put it in place)."""

    def __init__(self, target):
        self.target = target
        self.path = None
        self._created_parents = []
        self._committed = False

    def __enter__(self):
        parent = os.path.dirname(self.target)
        missing = []
        probe = parent
        while not os.path.lexists(probe):
            missing.append(probe)
            probe = os.path.dirname(probe)
        try:
            os.makedirs(parent, exist_ok=True)
            self._created_parents = missing
            for attempt in range(100):
                name = os.path.join(
                    parent, f".{os.path.basename(self.target)}.report-{os.getpid()}-{attempt}")
                try:
                    os.mkdir(name)
                except FileExistsError:
                    continue
                self.path = name
                break
        except OSError as error:
            self._remove_created_parents()
            raise ReportError(f"{quote(self.target)}: cannot create the output directory: "
                              f"{error}") from None
        if self.path is None:
            raise ReportError(f"{quote(self.target)}: cannot create a temporary folder")
        return self

    def commit(self):
        """Lists what was written in the manifest, then puts the folder in place."""
        names = _written_files(self.path)
        with open(os.path.join(self.path, MANIFEST), "w", encoding="utf-8") as handle:
            handle.write("".join(name + "\n" for name in names))
        if not os.path.lexists(self.target) or not os.listdir(self.target):
            os.rename(self.path, self.target)  # also replaces an empty folder
            self.path = None
        else:
            self._swap_with_previous()
        self._committed = True

    def _swap_with_previous(self):
        if not _exchange(self.path, self.target):
            old = self.path + ".old"
            os.rename(self.target, old)
            os.rename(self.path, self.target)
            os.rename(old, self.path)
        # self.path now holds the previous report: remove what its manifest lists, and the
        # folder if nothing else appeared in it meanwhile.
        previous = self.path
        listed = manifest_of(previous)
        for name in listed | {MANIFEST}:
            entry = os.path.join(previous, name)
            if os.path.isfile(entry) or os.path.islink(entry):
                os.remove(entry)
        for folder in sorted({name.split("/")[0] for name in listed if "/" in name}):
            try:
                os.rmdir(os.path.join(previous, folder))
            except OSError:
                pass
        try:
            os.rmdir(previous)
        except OSError:
            pass
        self.path = None

    def _remove_created_parents(self):
        for directory in self._created_parents:  # innermost first
            try:
                os.rmdir(directory)
            except OSError:
                break

    def __exit__(self, exc_type, exc, traceback):
        if not self._committed:
            if self.path is not None:
                shutil.rmtree(self.path, ignore_errors=True)
            self._remove_created_parents()
        return False
