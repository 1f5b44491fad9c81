"""``python3 -m swarmforage_analysis report STORE --out DIR [--sweep NAME|ID]``.

Exit status: 0 report written; 2 bad input (missing Python package, bad store, unknown sweep,
bad arguments) with a one-line message on stderr and nothing written; 128 + the signal number
when SIGINT, SIGTERM or SIGHUP stopped it (the output folder as it was); 1 internal error.
"""

import os
import signal
import sys

from swarmforage_analysis.deps import first_missing_package, missing_package_message


def _stop_before_any_work(number, _frame):
    print(f"swarmforage report: interrupted by {signal.Signals(number).name}; nothing written",
          file=sys.stderr)
    sys.stderr.flush()
    os._exit(128 + number)


def main(argv=None):
    for number in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):  # until cli.run takes over
        signal.signal(number, _stop_before_any_work)
    missing = first_missing_package()
    if missing is not None:
        print(missing_package_message(*missing), file=sys.stderr)
        return 2
    from swarmforage_analysis.cli import run  # imports numpy & co. only after the check

    return run(sys.argv[1:] if argv is None else argv)


if __name__ == "__main__":
    sys.exit(main())
