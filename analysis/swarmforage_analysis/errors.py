"""Errors that end the command with a one-line message and exit status 2."""


class ReportError(Exception):
    """Bad input (store, sweep selector, output directory). str() is the whole message."""
