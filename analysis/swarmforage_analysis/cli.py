"""Command line: ``report STORE --out DIR [--sweep NAME|ID]... [--t-test welch|student]
[--style FILE] [--center mean|median]``.

Every failure is one line on stderr starting ``swarmforage report:``: exit status 2 for bad input
(nothing written), 130 / 143 / 129 when SIGINT / SIGTERM / SIGHUP stopped it (the output folder
as it was), 1 for an internal error.
"""

import argparse
import signal
import sys

from swarmforage_analysis.errors import ReportError
from swarmforage_analysis.report import build_report
from swarmforage_analysis.store import quote

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


class Interrupted(BaseException):
    """A stop signal arrived (a BaseException, so no `except Exception` swallows it)."""

    def __init__(self, number):
        super().__init__(number)
        self.number = number


def _on_signal(number, _frame):
    for other in STOP_SIGNALS:  # a second signal (e.g. the terminal's and the forwarded one)
        signal.signal(other, signal.SIG_IGN)  # must not interrupt the clean-up
    raise Interrupted(number)


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        print(f"swarmforage report: {quote(message, 400)} (see --help)", file=sys.stderr)
        sys.exit(2)


def _parser():
    parser = _Parser(prog="swarmforage", description="swarmforage analysis")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    report = commands.add_parser("report", help="figures and tables of one sweep of a store")
    report.add_argument("store", help="result store (SQLite) written by swarmforage sweep")
    report.add_argument("--out", required=True, help="output directory (created if needed)")
    report.add_argument("--sweep", action="append", default=None,
                        help="sweep name or id (required when the store holds several); repeat "
                             "it for one report of several sweeps")
    report.add_argument("--t-test", choices=("welch", "student"), default="welch",
                        help="t-test variant for the stars: welch (default, equal_var=False, as "
                             "the authors' scripts) or student (equal_var=True)")
    report.add_argument("--style", default=None,
                        help="matplotlib style file applied over the built-in paper style")
    report.add_argument("--center", choices=("mean", "median"), default="mean",
                        help="line centre of the any-axis figures: mean (default, 95 %% t "
                             "band) or median (95 %% order-statistic band)")
    return parser


def run(argv):
    """Runs the command; returns the exit status (0 ok, 2 bad input, 128 + signal, 1 bug)."""
    for number in STOP_SIGNALS:
        signal.signal(number, _on_signal)
    try:
        args = _parser().parse_args(argv)
        report = build_report(args.store, args.out, args.sweep, welch=args.t_test == "welch",
                              style=args.style, center=args.center)
        for number in STOP_SIGNALS:  # the report is in place: a late signal changes nothing
            signal.signal(number, signal.SIG_IGN)
    except ReportError as error:
        print(f"swarmforage report: {quote(error, 1000)}", file=sys.stderr)
        return 2
    except Interrupted as stop:
        name = signal.Signals(stop.number).name
        print(f"swarmforage report: interrupted by {name}; the output folder is as it was",
              file=sys.stderr)
        return 128 + stop.number
    except Exception as error:  # noqa: BLE001  (one line, never a traceback)
        print(f"swarmforage report: internal error: {type(error).__name__}: "
              f"{quote(error, 600)} (please report it)", file=sys.stderr)
        return 1
    print(f"swarmforage report: wrote {len(report.figures())} figures and "
          f"{len(report.tables())} tables to {quote(args.out)}")
    return 0
