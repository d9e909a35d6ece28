"""Atomic file writes shared by every writer of whole files (Cal3D files, the avatar,
subtitles): the data go to a temporary file beside the target, which is renamed over it only
when complete, so an interrupted or failed write never leaves half a file under the name.
Streaming writers (video, image sequences) follow the same rule in ``signtrans.output.sink``.
"""

from __future__ import annotations

import itertools
import os
import threading
from pathlib import Path

from .errors import OutputError

__all__ = ["write_atomic"]

_counter = itertools.count()


def write_atomic(path: str | os.PathLike[str], data: bytes | str) -> Path:
    """Write ``data`` (text is UTF-8 with ``\\n`` line ends as given) to ``path`` atomically.

    The temporary file is created with the usual ``0o666 & ~umask`` permissions (unlike
    ``mkstemp``'s private 0o600) and a name unique to this process and thread.

    Raises:
        OutputError: the file cannot be written (the message names it); nothing is left behind.
    """
    target = Path(path)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    tmp = target.with_name(
        f".{target.name}.{os.getpid()}.{threading.get_ident()}.{next(_counter)}.tmp"
    )
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        with os.fdopen(fd, "wb") as out:
            out.write(raw)
        os.replace(tmp, target)
    except BaseException as e:
        # Also on Ctrl-C or the CLI's SIGTERM exception: never leave the temporary file.
        try:
            tmp.unlink()
        except OSError:
            pass
        if isinstance(e, OSError):
            raise OutputError(f"{target}: cannot write: {e.strerror or e}") from None
        raise
    return target
