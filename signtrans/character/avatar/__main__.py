"""``python -m signtrans.character.avatar [--out models]``: regenerate the bundled avatar."""

from __future__ import annotations

import argparse
import sys

from ...errors import SigntransError
from . import generate


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m signtrans.character.avatar",
        description="Regenerate models/anna/ (Cal3D XML files, body sites, README) from code.")
    parser.add_argument("--out", default="models",
                        help="folder that receives anna/ (default: models)")
    args = parser.parse_args(argv)
    try:
        generate(args.out)
    except SigntransError as e:
        # a command-line entry point of its own, so it reports like cli.py does
        sys.stderr.write(f"Error: {e}\n")
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
