"""The command line: the only module that parses arguments, prints and picks exit codes."""

from __future__ import annotations

import sys

from . import __version__
from .errors import SigntransError

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 2


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``signtrans`` console script."""
    argv = sys.argv[1:] if argv is None else argv
    if argv in (["--version"],):
        print(f"signtrans {__version__}")
        return EXIT_OK
    try:
        raise SigntransError("the command line is not built yet")
    except SigntransError as e:
        print(f"Error: {e}", file=sys.stderr)
        return EXIT_FAILED
