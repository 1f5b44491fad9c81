"""swarmforage_analysis: turns a swarmforage result store (SQLite) into the ARPC paper's
figures and tables.

Entry point: ``python3 -m swarmforage_analysis report STORE.sqlite --out DIR [--sweep NAME|ID]``.
This file imports nothing beyond the standard library so that ``__main__`` can check the
third-party imports first and print a one-line hint when one is missing.
"""

__version__ = "0.1.0"
