"""Where signtrans keeps the files it prepares once and reuses (lemma index, parsed models).

Only the location and the switch live here, so that every stage agrees on them without
importing one another (importing :mod:`signtrans.text` just for a folder name would cost a
cold start 20 ms or more).
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["cache_dir", "cache_disabled"]


def cache_dir() -> Path:
    """``$XDG_CACHE_HOME/signtrans`` (default ``~/.cache/signtrans``).

    A relative ``XDG_CACHE_HOME`` is ignored, as the XDG specification asks.

    Raises:
        RuntimeError: when there is no ``XDG_CACHE_HOME`` and no home directory.
    """
    base = os.environ.get("XDG_CACHE_HOME") or ""
    root = Path(base) if os.path.isabs(base) else Path.home() / ".cache"
    return root / "signtrans"


def cache_disabled() -> bool:
    """True when ``SIGNTRANS_NO_CACHE`` is set to anything but empty or ``0``."""
    return os.environ.get("SIGNTRANS_NO_CACHE", "").strip() not in ("", "0")
