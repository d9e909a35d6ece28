"""Atomic file writes shared by every writer of whole files (Cal3D files, the avatar,
subtitles, the caches): the data go to a temporary file beside the target, which is renamed
over it only when complete, so an interrupted or failed write never leaves half a file under
the name. Streaming writers (video, image sequences) follow the same rule in
``signtrans.output.sink``.
"""

from __future__ import annotations

import itertools
import os
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import BinaryIO

from .errors import OutputError

__all__ = ["atomic_file", "write_atomic"]

_counter = itertools.count()


@contextmanager
def atomic_file(path: str | os.PathLike[str], *, fsync: bool = False) -> Iterator[BinaryIO]:
    """A binary file to write that appears at ``path`` only when the block ends normally.

    The temporary file is created with the usual ``0o666 & ~umask`` permissions (unlike
    ``mkstemp``'s private 0o600) and a name unique to this process and thread. ``fsync``
    makes the data durable before the rename (for caches that other processes trust). On any
    exception, Ctrl-C included, the temporary file is removed and the exception propagates
    unchanged (``OSError`` for I/O failures).
    """
    target = Path(path)
    tmp = target.with_name(
        f".{target.name}.{os.getpid()}.{threading.get_ident()}.{next(_counter)}.tmp"
    )
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        with os.fdopen(fd, "wb") as out:
            yield out
            if fsync:
                out.flush()
                os.fsync(out.fileno())
        os.replace(tmp, target)
    except BaseException:
        try:
            tmp.unlink()
        except OSError:
            pass
        raise


def write_atomic(path: str | os.PathLike[str], data: bytes | str) -> Path:
    """Write ``data`` (text is UTF-8 with ``\\n`` line ends as given) to ``path`` atomically.

    Raises:
        OutputError: the file cannot be written (the message names it); nothing is left behind.
    """
    target = Path(path)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    try:
        with atomic_file(target) as out:
            out.write(raw)
    except OSError as e:
        raise OutputError(f"{target}: cannot write: {e.strerror or e}") from None
    return target
