"""What every frame sink shares: the protocol, frame checks, atomic temporary files, and the
background worker that lets encoding overlap rendering.

A sink writes into a locked temporary file *beside* its target (same directory, so the final
rename is atomic on POSIX; :class:`signtrans.fileio.TempFile`), syncs it and renames it only in
:meth:`FrameSink.close`. An exception inside a ``with`` block, a full disk, a crash or a kill
therefore never leaves an empty or truncated file under the target's name, and a previous
file there stays untouched until the new one is complete; what a killed run leaves behind is
removed by the next writer in that folder (:func:`signtrans.fileio.remove_stale_temporaries`).
"""

from __future__ import annotations

import os
import queue
import stat
import threading
from collections.abc import Callable
from fractions import Fraction
from pathlib import Path
from typing import Protocol, runtime_checkable

import numpy as np

from ..errors import OutputError
from ..fileio import TEMP_MARK, check_name_length

__all__ = [
    "FrameSink",
    "BaseSink",
    "check_frame",
    "check_writable_dir",
    "check_file_target",
    "is_directory",
    "frame_rate",
    "BackgroundWorker",
    "TEMP_MARK",
]


@runtime_checkable
class FrameSink(Protocol):
    """Consumes frames in order and produces one output (a file, a sequence, a stream)."""

    def write(self, frame: np.ndarray) -> None:
        """Append one ``(height, width, 3 | 4) uint8`` frame (top row first)."""

    def close(self) -> None:
        """Finish the output and move it into place (idempotent)."""

    def abort(self) -> None:
        """Discard everything written; the target keeps its previous content (idempotent)."""

    def __enter__(self) -> FrameSink: ...

    def __exit__(self, exc_type, exc, tb) -> None: ...


def check_frame(frame, width: int, height: int, where: str) -> np.ndarray:
    """``frame`` as a C-contiguous ``(height, width, 3|4) uint8`` array, or OutputError."""
    a = np.asarray(frame)
    if a.dtype != np.uint8 or a.ndim != 3 or a.shape[2] not in (3, 4):
        raise OutputError(
            f"{where}: a frame must be a (height, width, 3 or 4) uint8 array, "
            f"not {a.dtype} {a.shape}"
        )
    if a.shape[:2] != (height, width):
        raise OutputError(
            f"{where}: frame is {a.shape[1]}x{a.shape[0]}, the output was opened for "
            f"{width}x{height}"
        )
    return np.ascontiguousarray(a)


def with_channels(frame: np.ndarray, channels: int) -> np.ndarray:
    """RGB ↔ RGBA: drop alpha, or add an opaque one."""
    if frame.shape[2] == channels:
        return frame
    if channels == 3:
        return np.ascontiguousarray(frame[..., :3])
    out = np.empty(frame.shape[:2] + (4,), np.uint8)
    out[..., :3] = frame
    out[..., 3] = 255
    return out


def frame_rate(fps, where: str) -> Fraction:
    """``fps`` as an exact fraction (29.97 → 30000/1001), or OutputError."""
    try:
        value = float(fps)
    except (TypeError, ValueError):
        raise OutputError(f"{where}: frame rate {fps!r} is not a number") from None
    if not (0.01 <= value <= 1000.0):
        raise OutputError(f"{where}: frame rate {value:g} must be between 0.01 and 1000")
    if isinstance(fps, Fraction):
        return fps
    rate = Fraction(value).limit_denominator(1001)
    # NTSC-style rates are what 29.97, 23.976 and 59.94 mean.
    for base in (24, 30, 60, 120):
        ntsc = Fraction(base * 1000, 1001)
        if abs(float(ntsc) - value) < 5e-4:
            return ntsc
    return rate


def is_directory(path: Path) -> bool:
    """``path.is_dir()``, but False rather than an OSError for a name the system refuses to
    look up (too long): the name checks that follow say what is wrong with it."""
    try:
        return path.is_dir()
    except OSError:
        return False


def check_writable_dir(directory: Path, target: str) -> None:
    """OutputError naming ``target`` unless ``directory`` exists and is writable."""
    try:
        st = os.stat(directory)
    except (FileNotFoundError, NotADirectoryError):
        raise OutputError(f"{target}: directory {os.fspath(directory)!r} does not exist") from None
    except OSError as e:  # a folder name too long, a loop of links, no permission to look
        raise OutputError(f"{target}: directory {os.fspath(directory)!r}: "
                          f"{e.strerror or e}") from None
    if not stat.S_ISDIR(st.st_mode):
        raise OutputError(f"{target}: {os.fspath(directory)!r} is not a directory")
    if not os.access(directory, os.W_OK | os.X_OK):
        raise OutputError(f"{target}: directory {os.fspath(directory)!r} is not writable")


def check_file_target(path: Path, target: str) -> None:
    """OutputError naming ``target`` unless a file can be created at ``path``: its folder
    exists and is writable, and its name is not longer than the file system allows."""
    check_writable_dir(path.parent if str(path.parent) else Path("."), target)
    check_name_length(path, target)


def remove_quietly(path: Path | None) -> None:
    if path is None:
        return
    try:
        os.unlink(path)
    except FileNotFoundError:
        pass
    except OSError:
        pass  # a leftover temp file is harmless; the target was never touched


class BaseSink:
    """Context-manager plumbing for sinks: ``close`` on success, ``abort`` on an exception
    (including KeyboardInterrupt), both idempotent. Subclasses implement ``_write``,
    ``_finish`` and ``_discard``."""

    target: str
    width: int
    height: int
    channels: int

    def __init__(self, target: str, width: int, height: int, channels: int) -> None:
        if not (isinstance(width, int | np.integer) and isinstance(height, int | np.integer)):
            raise OutputError(f"{target}: size {width!r}x{height!r} must be whole pixels")
        if not (1 <= width <= 16384 and 1 <= height <= 16384):
            raise OutputError(f"{target}: size {width}x{height} must be 1..16384 pixels a side")
        self.target = target
        self.width, self.height = int(width), int(height)
        self.channels = channels
        self.frames = 0
        self._state = "open"

    # -- public protocol --------------------------------------------------------------------
    def write(self, frame: np.ndarray) -> None:
        if self._state != "open":
            raise OutputError(f"{self.target}: the output is already {self._state}")
        a = with_channels(check_frame(frame, self.width, self.height, self.target), self.channels)
        try:
            self._write(a)
        except BaseException:
            self.abort()
            raise
        self.frames += 1

    def close(self) -> None:
        if self._state != "open":
            return
        self._state = "closing"
        try:
            self._finish()
        except BrokenPipeError:  # the reader went away: the CLI says so in its own words
            self._state = "aborted"
            self._discard()
            raise
        except OSError as e:  # the final rename or flush: one clear error, nothing left behind
            self._state = "aborted"
            self._discard()
            raise OutputError(f"{self.target}: cannot finish writing ({e.strerror or e})") from None
        except BaseException:
            self._state = "aborted"
            self._discard()
            raise
        self._state = "closed"

    def abort(self) -> None:
        if self._state in ("closed", "aborted"):
            return
        self._state = "aborted"
        self._discard()

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close()
        else:
            self.abort()

    # -- for subclasses ---------------------------------------------------------------------
    def _write(self, frame: np.ndarray) -> None:
        raise NotImplementedError

    def _finish(self) -> None:
        raise NotImplementedError

    def _discard(self) -> None:
        raise NotImplementedError


_STOP = object()


class BackgroundWorker:
    """One thread that consumes items in order, so that encoding (which releases the GIL in
    FFmpeg / OpenImageIO) overlaps the rendering of the next frames.

    ``put`` blocks when ``depth`` items are waiting (bounded memory). An exception in the
    consumer is re-raised in the producer by the next ``put`` or by ``finish``.
    """

    def __init__(self, consume: Callable[[object], None], name: str, depth: int = 4) -> None:
        self._consume = consume
        self._queue: queue.Queue = queue.Queue(maxsize=depth)
        self._error: BaseException | None = None
        self._cancelled = False
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while True:
            item = self._queue.get()
            if item is _STOP:
                return
            if self._error is not None or self._cancelled:
                continue  # drain without work so that put() never blocks forever
            try:
                self._consume(item)
            except BaseException as exc:  # handed to the producer thread
                self._error = exc

    def _raise(self) -> None:
        if self._error is not None:
            err, self._error = self._error, None
            self._cancelled = True
            raise err

    def put(self, item) -> None:
        self._raise()
        self._queue.put(item)

    def finish(self) -> None:
        """Wait until every item is consumed; re-raise a consumer error."""
        self._queue.put(_STOP)
        self._thread.join()
        self._raise()

    def cancel(self) -> None:
        """Drop what is still queued and stop (no error is raised)."""
        self._cancelled = True
        self._queue.put(_STOP)
        self._thread.join()
        self._error = None
