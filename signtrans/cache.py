"""Where signtrans keeps the files it prepares once and reuses (lemma index, parsed models).

Only the location, the switch and the reporting of a skipped cache live here, so that every
stage agrees on them without importing one another (importing :mod:`signtrans.text` just for a
folder name would cost a cold start 20 ms or more).

A cache is an optimisation, never a requirement: one that cannot be written (a read-only or
full disk, no home directory) is skipped, and :func:`report_skipped` says so on the
``signtrans.cache`` logger, which the command line shows under ``--verbose``.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

__all__ = ["cache_dir", "cache_disabled", "free_bytes", "report_skipped", "source_digest", "trim",
           "LOGGER"]

#: The logger that skipped caches are reported on (WARNING level).
LOGGER = "signtrans.cache"

_reported: set[str] = set()

#: Temporary files older than this are left over from a killed writer and may be removed.
_STALE_TEMP_SECONDS = 3600


def cache_dir() -> Path:
    """``$XDG_CACHE_HOME/signtrans`` (default ``~/.cache/signtrans``).

    A relative ``XDG_CACHE_HOME`` is ignored, as the XDG specification asks.

    Raises:
        RuntimeError: when there is no ``XDG_CACHE_HOME`` and no home directory.
    """
    base = os.environ.get("XDG_CACHE_HOME") or ""
    root = Path(base) if os.path.isabs(base) else Path.home() / ".cache"
    return root / "signtrans"


def source_digest(header: str, root: Path, patterns) -> bytes:
    """SHA-256 of ``header`` and of the source files a cached result depends on.

    ``patterns`` are glob patterns relative to ``root`` (a plain file name is a pattern that
    matches itself), taken in sorted order; each file's path relative to ``root`` is hashed with
    its bytes, so that a renamed or moved module changes the digest too.

    Raises:
        OSError: when a source cannot be read (then there is no key, and no cache: safe).
        FileNotFoundError: when a pattern matches nothing (a source went missing).
    """
    import hashlib

    h = hashlib.sha256(header.encode() + b"\n")
    root = root.resolve()
    for pattern in patterns:
        paths = sorted(root.glob(pattern))
        if not paths:
            raise FileNotFoundError(f"{root / pattern}: no cache source")
        for path in paths:
            h.update(os.path.relpath(path.resolve(), root).replace(os.sep, "/").encode() + b"\0")
            h.update(path.read_bytes())
    return h.digest()


def cache_disabled() -> bool:
    """True when ``SIGNTRANS_NO_CACHE`` is set to anything but empty or ``0``."""
    return os.environ.get("SIGNTRANS_NO_CACHE", "").strip() not in ("", "0")


def free_bytes(directory: str | os.PathLike[str]) -> int | None:
    """Bytes an ordinary process may still write under ``directory``, or ``None`` when it
    cannot write there at all.

    ``directory`` need not exist yet: its nearest existing ancestor is asked, since that is
    where it would be created (and must be writable for that).
    """
    path = Path(directory)
    while not path.exists():
        if path.parent == path:
            return None
        path = path.parent
    if not path.is_dir() or not os.access(path, os.W_OK | os.X_OK):
        return None
    try:
        st = os.statvfs(path)
    except OSError:
        return None
    return st.f_bavail * st.f_frsize


def report_skipped(message: str) -> None:
    """Report a cache that is skipped for this process (once per message).

    The library never prints: this is a WARNING on the :data:`LOGGER` logger. A
    ``NullHandler`` on the ``signtrans`` logger keeps :mod:`logging`'s last-resort handler
    from printing it where nobody asked for it; the CLI adds a handler under ``--verbose``.
    """
    if message in _reported:
        return
    _reported.add(message)
    import logging  # only on this rare path: importing logging costs a cold start ~10 ms

    root = logging.getLogger("signtrans")
    if not any(isinstance(h, logging.NullHandler) for h in root.handlers):
        root.addHandler(logging.NullHandler())
    logging.getLogger(LOGGER).warning(message)


def trim(directory: Path, keep: Path, max_bytes: int, suffix: str = ".npz") -> None:
    """Delete the least recently used ``suffix`` files in ``directory`` beyond ``max_bytes``
    in all (never ``keep``, the entry just written), and temporary files left over from a
    killed writer. A file another process removes meanwhile is skipped."""
    now = time.time()
    found = []
    for p in directory.iterdir():
        try:
            st = p.stat()
        except OSError:
            continue
        if p.name.endswith((".tmp", ".partial")) and now - st.st_mtime > _STALE_TEMP_SECONDS:
            p.unlink(missing_ok=True)
        elif p.suffix == suffix and p != keep:
            found.append((st.st_mtime, st.st_size, p))
    try:
        total = keep.stat().st_size
    except OSError:
        total = 0
    total += sum(size for _, size, _ in found)
    for _, size, p in sorted(found):
        if total <= max_bytes:
            break
        p.unlink(missing_ok=True)
        total -= size
