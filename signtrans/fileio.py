"""Atomic file writes shared by every writer (Cal3D files, the avatar, subtitles, the caches,
the frame sinks of ``signtrans.output``).

The data go to a hidden temporary file beside the target, ``.<name>.<8 hex>.partial<ext>``,
which is written by our own code (so that a full disk is an ``OSError`` here, never a short
write that a C library forgets to report), flushed to the disk with ``fsync`` and only then
renamed over the target. A failed or interrupted write therefore never leaves half a file
under the name, and the previous file stays as it was.

Each temporary file is ``flock``-ed by the process that writes it for as long as it exists
under its temporary name. A run that was killed (SIGKILL, a power cut) leaves its temporary
behind unlocked; :func:`remove_stale_temporaries` deletes such leftovers, and only those: a
file that another live process still holds is left alone, however old it is.
"""

from __future__ import annotations

import errno
import os
import re
import secrets
import stat
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import BinaryIO

from .errors import OutputError

try:  # POSIX; elsewhere temporaries are not locked and leftovers are not cleaned
    import fcntl
except ImportError:  # pragma: no cover - Windows
    fcntl = None  # type: ignore[assignment]

__all__ = [
    "atomic_file",
    "write_atomic",
    "TempFile",
    "TempDir",
    "TEMP_MARK",
    "temp_name",
    "name_max",
    "check_name_length",
    "write_all",
    "lock_exclusive",
    "remove_stale_temporaries",
    "remove_temporaries_of",
    "discard_live_temporaries",
    "STALE_AFTER_SECONDS",
]

#: Part of every temporary file's name; a killed run's leftovers are recognised by it.
TEMP_MARK = ".partial"

#: A temporary this many seconds unmodified and not locked by any process is a leftover.
#: (The lock alone decides for our own writers; the delay only covers the microseconds
#: between creating a file and locking it, and writers that do not lock.)
STALE_AFTER_SECONDS = 5.0

_TOKEN_HEX = 8
# ".<stem>.<token>.partial" + an optional extension of a few letters.
_TEMP_RE = re.compile(
    rf"\..*\.[0-9a-f]{{{_TOKEN_HEX}}}{re.escape(TEMP_MARK)}(\.[A-Za-z0-9]{{1,10}})?", re.DOTALL
)

# This process's temporaries that are not committed or discarded yet: an interrupt (Ctrl-C,
# SIGTERM) may arrive between a temporary's creation and the ``with`` block that would abort
# it, so the command line discards whatever is still here when it stops on one.
_live: set = set()


def discard_live_temporaries() -> int:
    """Delete every temporary file and folder of this process that is still open (for a
    process that is stopping on an interrupt). Never raises; returns how many."""
    count = 0
    for temp in list(_live):
        temp.discard()
        count += 1
    return count


# When this process last searched each directory for leftovers: a batch that writes
# thousands of files into one folder, or a cache filling up, must not list it every time.
_searched: dict[tuple[int, int], float] = {}


def name_max(directory: str | os.PathLike[str]) -> int:
    """The longest file name (in bytes) that ``directory``'s file system takes (255 if unknown)."""
    try:
        return int(os.pathconf(os.fspath(directory) or ".", "PC_NAME_MAX"))
    except (OSError, ValueError, AttributeError):
        return 255


def check_name_length(path: str | os.PathLike[str], target: str | None = None) -> None:
    """OutputError, before any work is done, if ``path``'s file name is longer than its file
    system allows (the final rename would fail after the whole render)."""
    p = Path(os.fspath(path))
    size = len(os.fsencode(p.name))
    limit = name_max(p.parent if str(p.parent) else ".")
    if size > limit:
        raise OutputError(f"{target or os.fspath(path)}: the file name is too long ({size} bytes; "
                          f"the file system allows {limit})")


def _fit_bytes(text: str, budget: int) -> str:
    """``text`` cut to at most ``budget`` bytes of its file-system encoding, on a whole
    character."""
    raw = os.fsencode(text)
    if len(raw) <= budget:
        return text
    cut = raw[:max(budget, 0)]
    while cut:
        try:
            cut.decode("utf-8")
            break
        except UnicodeDecodeError as e:
            if e.start < len(cut) - 3:  # not a character cut in two: keep the bytes as given
                break
            cut = cut[:e.start]
    return os.fsdecode(cut)


def _temp_parts(t: Path, suffix: str | None) -> tuple[str, str]:
    """The name part (shortened to fit) and the extension of ``t``'s temporary names."""
    ext = t.suffix if suffix is None else suffix
    stem = t.name[: len(t.name) - len(t.suffix)] if t.suffix else t.name
    fixed = 1 + 1 + _TOKEN_HEX + len(TEMP_MARK) + len(os.fsencode(ext))
    return _fit_bytes(stem, name_max(t.parent if str(t.parent) else ".") - fixed), ext


def temp_name(target: str | os.PathLike[str], *, suffix: str | None = None) -> Path:
    """A fresh hidden name beside ``target`` that keeps its extension (libraries pick the format
    by it): ``dir/.name.1a2b3c4d.partial.ext``. The name part is shortened where needed, so the
    temporary name is never longer than the file system allows when the target's is not."""
    t = Path(os.fspath(target))
    stem, ext = _temp_parts(t, suffix)
    return t.with_name(f".{stem}.{secrets.token_hex(_TOKEN_HEX // 2)}{TEMP_MARK}{ext}")


def remove_temporaries_of(target: str | os.PathLike[str]) -> int:
    """Delete the temporaries of ``target`` that no process holds locked, however recent: a
    sink's (``.name.<hex>.partial.ext``) and an atomic file's (``.name.<hex>.partial``). For a
    caller that has seen their writer die (a batch worker killed mid-item), which need not
    wait for :data:`STALE_AFTER_SECONDS`. Never raises; returns how many were removed."""
    t = Path(os.fspath(target))
    names = [_temp_parts(t, suffix) for suffix in (None, "")]
    pattern = re.compile("|".join(
        re.escape(f".{stem}.") + f"[0-9a-f]{{{_TOKEN_HEX}}}" + re.escape(TEMP_MARK + ext)
        for stem, ext in names), re.DOTALL)
    removed = 0
    try:
        entries = list(os.scandir(t.parent if str(t.parent) else "."))
    except OSError:
        return 0
    for entry in entries:
        if pattern.fullmatch(entry.name):
            try:
                info = entry.stat(follow_symlinks=False)
            except OSError:
                continue
            if stat.S_ISREG(info.st_mode) or stat.S_ISDIR(info.st_mode):
                removed += _remove_if_unlocked(entry.path, info)
    return removed


def write_all(fd: int, data) -> None:
    """Write every byte of ``data`` to ``fd`` (``os.write`` may write less); OSError on failure,
    a full disk included (a write that makes no progress is ENOSPC)."""
    view = memoryview(data).cast("B")
    while view:
        n = os.write(fd, view)
        if n <= 0:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        view = view[n:]


def lock_exclusive(fd: int) -> None:
    """Hold an exclusive ``flock`` on ``fd``'s file until the descriptor is closed: the mark
    by which cleaners know that a live process owns it."""
    if fcntl is not None:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            pass  # a file system without locks: the file is just not protected from cleaners


class TempFile:
    """A locked hidden temporary file beside ``target``, created empty (permissions
    ``0o666 & ~umask``, as ``open`` would give the target, not ``mkstemp``'s 0o600).

    ``fd`` is open for reading and writing. :meth:`commit` makes the data durable and renames
    the file over the target; :meth:`discard` deletes it. Either one closes ``fd``, which
    releases the lock, and only after the temporary name is gone.

    Raises:
        OSError: the file cannot be created.
    """

    def __init__(self, target: str | os.PathLike[str], *, suffix: str | None = None) -> None:
        self.target = Path(os.fspath(target))
        for _ in range(8):
            self.path = temp_name(self.target, suffix=suffix)
            try:
                self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_EXCL | _CLOEXEC, 0o666)
                break
            except FileExistsError:
                continue
        else:  # pragma: no cover - 8 collisions of 32 random bits
            raise OSError(errno.EEXIST, "cannot pick a temporary name", os.fspath(self.target))
        _live.add(self)
        try:
            lock_exclusive(self.fd)
            remove_stale_temporaries(self.path.parent)
        except BaseException:  # an interrupt during the search: leave nothing behind
            self.discard()
            raise

    def write(self, data) -> None:
        write_all(self.fd, data)

    def commit(self, *, fsync: bool = True) -> Path:
        """``fsync`` (where the file system can) and rename over the target. On an OSError the
        temporary file is deleted and the error propagates; the target is untouched."""
        try:
            if fsync:
                _fsync(self.fd)
            os.replace(self.path, self.target)
        except BaseException:
            self.discard()
            raise
        self._close()
        remove_stale_temporaries(self.path.parent)
        return self.target

    def discard(self) -> None:
        """Delete the temporary file (idempotent; never raises)."""
        if self.fd is None:
            return
        try:
            os.unlink(self.path)
        except OSError:
            pass  # already gone, or a directory we may no longer write: harmless
        self._close()

    def _close(self) -> None:
        if self.fd is not None:
            try:
                os.close(self.fd)
            except OSError:
                pass
            self.fd = None
        _live.discard(self)


_CLOEXEC = getattr(os, "O_CLOEXEC", 0)


class TempDir:
    """A locked hidden folder beside ``target`` (``.name.1a2b3c4d.partial``) for files that
    are moved into place together, such as the frames of an image sequence: one lock for all
    of them, however many there are.

    Raises:
        OSError: the folder cannot be created.
    """

    def __init__(self, target: str | os.PathLike[str]) -> None:
        self.target = Path(os.fspath(target))
        for _ in range(8):
            self.path = temp_name(self.target, suffix="")
            try:
                os.mkdir(self.path, 0o777)
                break
            except FileExistsError:
                continue
        else:  # pragma: no cover - 8 collisions of 32 random bits
            raise OSError(errno.EEXIST, "cannot pick a temporary name", os.fspath(self.target))
        try:
            self.fd: int | None = os.open(self.path, os.O_RDONLY | _CLOEXEC
                                          | getattr(os, "O_DIRECTORY", 0))
        except BaseException:
            os.rmdir(self.path)
            raise
        _live.add(self)
        try:
            lock_exclusive(self.fd)
            remove_stale_temporaries(self.path.parent)
        except BaseException:  # an interrupt during the search: leave nothing behind
            self.remove()
            raise

    def write_file(self, name: str, data) -> Path:
        """Write ``data`` as the new file ``name`` in the folder and sync it to the disk."""
        path = self.path / name
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | _CLOEXEC, 0o666)
        try:
            write_all(fd, data)
            _fsync(fd)
        finally:
            os.close(fd)
        return path

    def remove(self) -> None:
        """Delete the folder with the files still in it, then release the lock (idempotent;
        never raises)."""
        if self.fd is None:
            return
        try:
            for name in os.listdir(self.path):
                try:
                    os.unlink(self.path / name)
                except OSError:
                    pass
            os.rmdir(self.path)
        except OSError:
            pass
        try:
            os.close(self.fd)
        except OSError:
            pass
        self.fd = None
        _live.discard(self)

    discard = remove  # what discard_live_temporaries calls


def _fsync(fd: int) -> None:
    try:
        os.fsync(fd)
    except OSError as e:
        # Pipes, character devices and some file systems cannot sync: nothing to make durable.
        if e.errno not in (errno.EINVAL, errno.ENOTSUP, errno.EOPNOTSUPP, errno.EROFS):
            raise


def remove_stale_temporaries(directory: str | os.PathLike[str], *, force: bool = False) -> int:
    """Delete the temporaries that killed runs left in ``directory``: hidden files (and
    image-sequence folders) named ``.<name>.<8 hex>.partial[.ext]``, unmodified for
    :data:`STALE_AFTER_SECONDS`, that no process holds locked. Every writer calls it when it
    creates its temporary file (freeing space before it needs it) and when it renames it; a
    directory is searched at most once every :data:`STALE_AFTER_SECONDS` (``force`` searches
    now). Never raises; returns how many were removed."""
    if fcntl is None:
        return 0
    try:
        st = os.stat(directory)
    except OSError:
        return 0
    key = (st.st_dev, st.st_ino)
    now = time.time()
    if not force and now - _searched.get(key, -STALE_AFTER_SECONDS) < STALE_AFTER_SECONDS:
        return 0
    _searched[key] = now
    removed = 0
    try:
        entries = list(os.scandir(directory))
    except OSError:
        return 0
    for entry in entries:
        if not _TEMP_RE.fullmatch(entry.name):
            continue
        try:
            info = entry.stat(follow_symlinks=False)
        except OSError:
            continue
        if now - info.st_mtime < STALE_AFTER_SECONDS:
            continue
        if stat.S_ISREG(info.st_mode) or stat.S_ISDIR(info.st_mode):
            removed += _remove_if_unlocked(entry.path, info)
    return removed


def _remove_if_unlocked(path: str, info: os.stat_result) -> int:
    flags = os.O_RDONLY | os.O_NONBLOCK | _CLOEXEC | getattr(os, "O_NOFOLLOW", 0)
    try:
        fd = os.open(path, flags)
    except OSError:
        return 0
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            return 0  # a live writer holds it (or locks are unsupported): not ours to touch
        now = os.fstat(fd)
        if (now.st_dev, now.st_ino) != (info.st_dev, info.st_ino):
            return 0  # replaced under us
        if stat.S_ISDIR(now.st_mode):
            # A sequence's frames: plain files only, nothing deeper (it is not our folder then).
            names = os.listdir(path)
            if not all(os.path.isfile(os.path.join(path, n)) and not os.path.islink(os.path.join(path, n))
                       for n in names):
                return 0
            for n in names:
                os.unlink(os.path.join(path, n))
            os.rmdir(path)
        else:
            os.unlink(path)
        return 1
    except OSError:
        return 0
    finally:
        os.close(fd)


@contextmanager
def atomic_file(path: str | os.PathLike[str], *, fsync: bool = True) -> Iterator[BinaryIO]:
    """A binary file to write that appears at ``path`` only when the block ends normally.

    The data are made durable (``fsync``) before the rename unless ``fsync=False``. On any
    exception, Ctrl-C included, the temporary file is removed and the exception propagates
    unchanged (``OSError`` for I/O failures, a full disk included).

    The temporary name has no extension (``.name.1a2b3c4d.partial``): code that lists a folder
    by extension, such as the model cache's trimming of ``*.npz``, must never take a file
    still being written for a finished one.
    """
    tmp = TempFile(path, suffix="")
    try:
        with os.fdopen(tmp.fd, "wb", closefd=False) as out:
            yield out
        tmp.commit(fsync=fsync)
    except BaseException:
        tmp.discard()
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
