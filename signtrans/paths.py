"""Where the bundled data live: ``lexicon/`` and ``models/``.

In a source checkout (or an editable install) they are the repository's top-level folders; a
built wheel carries them inside the package as ``signtrans/_data/``. Both are tried, in that
order of preference: the package copy first, so that an installed signtrans never reads a
stray folder from the current directory.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

__all__ = ["data_dir", "default_lexicon_dir", "default_model_cfg", "DEFAULT_AVATAR"]

_PACKAGE = Path(__file__).resolve().parent
DEFAULT_AVATAR = "anna"


@cache
def data_dir(name: str) -> Path:
    """The bundled data folder ``name`` (``"lexicon"`` or ``"models"``)."""
    for candidate in (_PACKAGE / "_data" / name, _PACKAGE.parent / name):
        if candidate.is_dir():
            return candidate
    from .errors import InputFileError

    raise InputFileError(
        "bundled data folder not found; reinstall signtrans", path=_PACKAGE / "_data" / name
    )


def default_lexicon_dir() -> Path:
    """The bundled lexicon."""
    return data_dir("lexicon")


def default_model_cfg() -> Path:
    """The bundled avatar's ``.cfg`` file."""
    return data_dir("models") / DEFAULT_AVATAR / f"{DEFAULT_AVATAR}.cfg"
