"""Command line: ``report STORE --out DIR [--sweep NAME|ID] [--t-test welch|student]``."""

import argparse
import sys

from swarmforage_analysis.errors import ReportError
from swarmforage_analysis.report import build_report


def _parser():
    parser = argparse.ArgumentParser(prog="swarmforage", description="swarmforage analysis")
    commands = parser.add_subparsers(dest="command", required=True)
    report = commands.add_parser("report", help="figures and tables of one sweep of a store")
    report.add_argument("store", help="result store (SQLite) written by swarmforage sweep")
    report.add_argument("--out", required=True, help="output directory (created if needed)")
    report.add_argument("--sweep", default=None,
                        help="sweep name or id (required when the store holds several)")
    report.add_argument("--t-test", choices=("welch", "student"), default="welch",
                        help="t-test variant for the stars: welch (default, equal_var=False, as "
                             "the authors' scripts) or student (equal_var=True)")
    return parser


def run(argv):
    """Runs the command; returns the exit status (0 ok, 2 bad input)."""
    args = _parser().parse_args(argv)
    try:
        report = build_report(args.store, args.out, args.sweep, welch=args.t_test == "welch")
    except ReportError as error:
        print(f"swarmforage report: {error}", file=sys.stderr)
        return 2
    print(f"swarmforage report: wrote {len(report.figures())} figures and "
          f"{len(report.tables())} tables to {args.out}")
    return 0
