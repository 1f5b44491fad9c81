"""Fixtures: the command-line binary the module is compared with, and the source tree."""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    """Runs `swarmforage ARGS...` (the binary of this build): CompletedProcess with text."""
    binary = os.path.abspath(os.environ.get("SWARMFORAGE_BIN",
                                            str(SOURCE_DIR / "build" / "swarmforage")))
    if not os.path.exists(binary):
        pytest.skip(f"no swarmforage binary at {binary} (set SWARMFORAGE_BIN)")

    def run(*args, cwd=None):
        return subprocess.run([binary, *map(str, args)], capture_output=True, text=True,
                              cwd=cwd, timeout=300)

    return run


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


def without_wall_time(json_text):
    """run --json text without its one non-deterministic line."""
    return "\n".join(line for line in json_text.splitlines()
                     if not line.startswith('  "wall_s": '))


def cli_error(completed):
    """The one-line message of a refused command, without the "swarmforage: " prefix and the
    " (see --help)" that follows a bad command-line argument."""
    assert completed.returncode == 2, completed
    lines = completed.stderr.splitlines()
    assert len(lines) == 1, completed.stderr
    return lines[0].removeprefix("swarmforage: ").removesuffix(" (see --help)")
