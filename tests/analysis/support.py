"""Shared test helpers: import path of the analysis package and running the CLI."""

import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ANALYSIS_DIR = os.path.join(REPO, "analysis")
if ANALYSIS_DIR not in sys.path:
    sys.path.insert(0, ANALYSIS_DIR)


def run_cli(*args, python_code=None):
    """Runs `python3 -m swarmforage_analysis ARGS` as the C++ side does; returns CompletedProcess.

    python_code: run this instead of -m (e.g. to hide a package before the module starts).
    """
    env = dict(os.environ, PYTHONPATH=ANALYSIS_DIR, MPLBACKEND="Agg")
    command = [sys.executable] + (["-c", python_code] if python_code else
                                  ["-m", "swarmforage_analysis"]) + list(args)
    return subprocess.run(command, env=env, capture_output=True, text=True, timeout=300)
