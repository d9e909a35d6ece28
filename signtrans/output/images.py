"""Image sequences (PNG, JPEG, TIFF, OpenEXR) and single stills, through OpenImageIO
(animated GIF is :mod:`signtrans.output.gif`).

A sequence target is either a ``printf`` pattern (``frames/%04d.png``: frame i goes to
``frames/0000.png`` …) or a directory (``frames/``: ``frames/frame_0000.png`` …); frame numbers
start at 0 so that frame i shows time i / fps. Every image is written to a hidden temporary
file first and all of them are renamed into place when the sequence is closed; numbered files
left by a longer previous run of the same pattern are removed then, so the folder holds exactly
the new sequence.

8-bit frames are sRGB with straight alpha (PNG, TIFF); OpenEXR files are scene-linear half floats
with premultiplied alpha, as that format expects.
"""

from __future__ import annotations

import errno
import os
import re
from pathlib import Path

import numpy as np

from ..errors import OutputError
from ..fileio import TempDir, TempFile, check_name_length, remove_stale_temporaries, write_all
from .sink import (
    BackgroundWorker,
    BaseSink,
    check_file_target,
    check_frame,
    check_writable_dir,
    is_directory,
    remove_quietly,
    with_channels,
)

__all__ = [
    "IMAGE_EXTENSIONS",
    "ImageSequenceSink",
    "write_still",
    "write_image",
    "sequence_paths",
    "srgb_to_linear",
]

#: Extensions of the image formats, with whether each can hold an alpha channel.
IMAGE_EXTENSIONS: dict[str, bool] = {
    ".png": True,
    ".jpg": False,
    ".jpeg": False,
    ".tif": True,
    ".tiff": True,
    ".exr": True,
}

_PATTERN = re.compile(r"%(0?\d*)d")


def _oiio():
    try:
        import OpenImageIO as oiio
    except ImportError as exc:
        raise OutputError(f"OpenImageIO is not installed ({exc}); pip install openimageio") from None
    return oiio


def _linear_table() -> np.ndarray:
    c = np.arange(256, dtype=np.float64) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).astype(np.float32)


_SRGB_TO_LINEAR = _linear_table()


def srgb_to_linear(frame: np.ndarray) -> np.ndarray:
    """``(h, w, c) float32`` linear values of an 8-bit sRGB frame (alpha, if any, stays
    linear as it is). A 256-entry table: per-pixel ``pow`` would dominate EXR writing."""
    f = _SRGB_TO_LINEAR[frame]
    if frame.shape[-1] == 4:
        f[..., 3] = frame[..., 3] * np.float32(1.0 / 255.0)
    return f


def _spec(oiio, width: int, height: int, channels: int, ext: str):
    if ext == ".exr":
        spec = oiio.ImageSpec(width, height, channels, "half")
        spec.attribute("compression", "zip")
        spec.attribute("oiio:ColorSpace", "lin_rec709")
    else:
        spec = oiio.ImageSpec(width, height, channels, "uint8")
        spec.attribute("oiio:ColorSpace", "sRGB")
        if ext in (".jpg", ".jpeg"):
            spec.attribute("Compression", "jpeg:92")
        elif ext in (".tif", ".tiff"):
            spec.attribute("compression", "zip")
            # There are no Exif data to write; trying anyway leaves OpenImageIO's error state
            # set ("failed TIFFWriteCustomDirectory() of the Exif data"), which would hide a
            # real error from the check after every write.
            spec.attribute("tiff:write_exif", 0)
        elif ext == ".png":
            # Level 3 compresses nearly as well as the default 6 at a fraction of the time.
            spec.attribute("png:compressionLevel", 3)
    if channels == 4:
        spec.channelnames = ("R", "G", "B", "A")
        spec.alpha_channel = 3
        if ext != ".exr":
            # Our frames carry straight alpha, as PNG and TIFF store it; without this OIIO
            # assumes premultiplied data and divides the colours by alpha once more.
            spec.attribute("oiio:UnassociatedAlpha", 1)
    spec.attribute("Software", "signtrans")
    return spec


class _Scratch:
    """An in-memory file that OpenImageIO encodes into, by its ``/proc/self/fd`` path (Linux
    ``memfd``; elsewhere a file in the system's temporary folder).

    OpenImageIO never writes to the target's disk itself: several of its formats do not report
    a failed write (PNG, GIF: a full disk gave empty files and exit 0) and libjpeg even ends
    the process on one. Our own code writes the encoded bytes (:func:`signtrans.fileio.
    write_all`), so every failure is an ``OSError`` that names the file.
    """

    def __init__(self) -> None:
        self._file: str | None = None
        fd = -1
        if hasattr(os, "memfd_create") and os.path.isdir("/proc/self/fd"):
            try:
                fd = os.memfd_create("signtrans-image", os.MFD_CLOEXEC)
            except OSError:
                fd = -1
        if fd >= 0:
            self.path = f"/proc/self/fd/{fd}"
        else:  # pragma: no cover - not Linux
            import tempfile

            fd, self._file = tempfile.mkstemp(prefix="signtrans-", suffix=".img")
            self.path = self._file
        self.fd = fd
        self._taken = 0

    def encode(self, oiio, frame: np.ndarray, ext: str, where: str) -> bytes:
        """The bytes of ``frame`` as one ``ext`` image; OutputError if OpenImageIO fails."""
        h, w, c = frame.shape
        out = oiio.ImageOutput.create(ext.lstrip("."))
        if out is None:
            raise OutputError(f"{where}: cannot write this image format ({oiio.geterror()})")
        if not out.open(self.path, _spec(oiio, w, h, c, ext)):
            raise OutputError(f"{where}: {out.geterror() or 'cannot encode the image'}")
        try:
            data = frame
            if ext == ".exr":
                data = srgb_to_linear(frame)
                if c == 4:
                    data[..., :3] *= data[..., 3:4]  # OpenEXR stores premultiplied colour
            # Some formats return True and only record the error: check both.
            if not out.write_image(data) or out.has_error:
                raise OutputError(f"{where}: {out.geterror() or 'encoding the image failed'}")
        finally:
            closed = out.close()
        if not closed or out.has_error:
            raise OutputError(f"{where}: {out.geterror() or 'encoding the image failed'}")
        self._taken = 0
        return self.take()

    def take(self) -> bytes:
        """What was written since the last call, freeing its memory."""
        size = os.fstat(self.fd).st_size  # after a take: 0 until the encoder writes again
        if size <= self._taken:
            return b""
        data = os.pread(self.fd, size - self._taken, self._taken)
        if len(data) != size - self._taken:
            raise OSError(errno.EIO, "short read of the encoded image")
        self._taken = size
        os.ftruncate(self.fd, 0)
        return data

    def close(self) -> None:
        if self.fd >= 0:
            os.close(self.fd)
            self.fd = -1
        if self._file is not None:
            remove_quietly(Path(self._file))
            self._file = None


def _cannot_write(where: str, exc: OSError) -> OutputError:
    return OutputError(f"{where}: cannot write ({exc.strerror or exc})")


def write_image(frame: np.ndarray, path: str | os.PathLike[str], *, target: str | None = None) -> None:
    """Write one frame to ``path`` exactly (no temporary file, no rename; for atomic writes use
    :func:`write_still`); the format is the extension's. The data are synced to the disk.

    Raises:
        OutputError: the image cannot be encoded or written (a full disk included).
    """
    oiio = _oiio()
    path = os.fspath(path)
    where = target or path
    scratch = _Scratch()
    try:
        data = scratch.encode(oiio, frame, _ext_of(path), where)
    finally:
        scratch.close()
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC | _CLOEXEC, 0o666)
        try:
            write_all(fd, data)
            os.fsync(fd)
        finally:
            os.close(fd)
    except OSError as e:
        raise _cannot_write(where, e) from None


_CLOEXEC = getattr(os, "O_CLOEXEC", 0)


def _ext_of(path: str) -> str:
    return Path(path).suffix.lower()


def write_still(frame: np.ndarray, path: str | os.PathLike[str]) -> Path:
    """A single preview image (``.png``, ``.jpg``, ``.tif`` or ``.exr``), written atomically
    (temporary file, ``fsync``, rename): a failure leaves the previous file as it was.

    Args:
        frame: ``(h, w, 3|4) uint8`` (top row first).

    Returns:
        the path written.

    Raises:
        OutputError: an unknown extension, an unwritable place, a full disk.
    """
    target = Path(os.fspath(path))
    where = os.fspath(path)
    ext = target.suffix.lower()
    if ext not in IMAGE_EXTENSIONS:
        raise OutputError(
            f"{where}: unknown still image extension {ext or '(none)'!r}; use "
            + ", ".join(IMAGE_EXTENSIONS)
        )
    a = np.asarray(frame)
    a = check_frame(a, a.shape[1] if a.ndim == 3 else 0, a.shape[0] if a.ndim == 3 else 0, where)
    if a.shape[2] == 4 and not IMAGE_EXTENSIONS[ext]:
        a = with_channels(a, 3)  # JPEG keeps the picture, drops transparency
    check_file_target(target, where)
    oiio = _oiio()
    scratch = _Scratch()
    try:
        data = scratch.encode(oiio, a, ext, where)
    finally:
        scratch.close()
    try:
        tmp = TempFile(target)
    except OSError as e:
        raise _cannot_write(where, e) from None
    try:
        tmp.write(data)
        tmp.commit()
    except OSError as e:
        tmp.discard()
        raise _cannot_write(where, e) from None
    except BaseException:
        tmp.discard()
        raise
    return target


def sequence_paths(target: str) -> tuple[Path, str, str]:
    """``(directory, printf pattern for the file name, extension)`` of a sequence target.

    ``frames/%04d.png`` → ``(frames, "%04d.png", ".png")``; ``frames/`` or an existing
    directory → ``(frames, "frame_%04d.png", ".png")``.
    """
    p = Path(target)
    if target.endswith(("/", os.sep)) or is_directory(p):
        return p, "frame_%04d.png", ".png"
    if len(_PATTERN.findall(p.name)) != 1 or _PATTERN.search(str(p.parent)):
        raise OutputError(
            f"{target}: an image sequence needs one %d-style number in the file name "
            "(e.g. frames/%04d.png) or a directory ending in '/'"
        )
    return p.parent if str(p.parent) else Path("."), p.name, p.suffix.lower()


class ImageSequenceSink(BaseSink):
    """Frames as numbered image files (see the module docstring for naming).

    A missing folder of the sequence is created (its parent must exist), ``frames/%04d.png``
    as ``frames/``; it is removed again if the sequence is aborted and it is still empty.
    The frames are written into a hidden locked folder beside them
    (``.0000.1a2b3c4d.partial/``), each one synced to the disk, and moved into place together
    when the sequence is closed.

    Args:
        target: ``dir/%04d.ext`` or ``dir/``.
        alpha: keep an alpha channel (PNG, TIFF, EXR); JPEG refuses it.
        start_number: the number of the first frame.
    """

    def __init__(
        self,
        target: str,
        *,
        width: int,
        height: int,
        alpha: bool = False,
        start_number: int = 0,
    ) -> None:
        directory, pattern, ext = sequence_paths(target)
        if ext not in IMAGE_EXTENSIONS:
            raise OutputError(
                f"{target}: unknown image extension {ext or '(none)'!r}; use "
                + ", ".join(IMAGE_EXTENSIONS)
            )
        if alpha and not IMAGE_EXTENSIONS[ext]:
            raise OutputError(
                f"{target}: JPEG has no alpha channel; use .png, .tif or .exr for a "
                "transparent background"
            )
        super().__init__(target, width, height, 4 if alpha else 3)
        _oiio()
        self.directory = directory
        self.pattern = pattern
        self.ext = ext
        self.start_number = int(start_number)
        check_name_length(self.path_of(0), target)
        self._made_dir = False
        if not os.path.exists(directory):  # (False, not an error, for too long a name)
            parent = directory.parent if str(directory.parent) else Path(".")
            check_writable_dir(parent, target)
            try:
                directory.mkdir()
            except FileExistsError:
                pass  # made by someone else meanwhile: checked below like any folder
            except OSError as exc:
                raise OutputError(f"{target}: cannot create the directory ({exc.strerror})") from None
            else:
                self._made_dir = True
        try:
            check_writable_dir(directory, target)
            self._stage = TempDir(self.path_of(0))
        except OSError as exc:
            self._remove_made_dir()
            raise OutputError(f"{target}: cannot write in {os.fspath(directory)!r} "
                              f"({exc.strerror or exc})") from None
        except BaseException:
            self._remove_made_dir()
            raise
        self._scratch = _Scratch()
        self._oiio = _oiio()
        self._names: list[str] = []
        self._worker = BackgroundWorker(self._encode, name="signtrans-images", depth=4)

    def path_of(self, index: int) -> Path:
        """The final path of frame ``index`` (0 = the first frame written)."""
        return self.directory / (self.pattern % (self.start_number + index))

    def _encode(self, item) -> None:
        frame, name = item
        where = os.fspath(self.directory / name)
        data = self._scratch.encode(self._oiio, frame, self.ext, where)
        try:
            self._stage.write_file(name, data)
        except OSError as e:
            raise _cannot_write(where, e) from None

    def _write(self, frame: np.ndarray) -> None:
        final = self.path_of(self.frames)
        if final.parent != self.directory:  # a pattern that formats to a slash
            raise OutputError(f"{self.target}: frame name {final.name!r} is not a file name")
        check_name_length(final, os.fspath(final))
        self._names.append(final.name)
        self._worker.put((frame, final.name))

    def _finish(self) -> None:
        self._worker.finish()
        # Every name is checked before the first rename, so a failure cannot leave a mix of
        # this run's frames and the previous run's.
        for name in self._names:
            if (self.directory / name).is_dir():
                raise OutputError(f"{self.directory / name}: is a directory, cannot write a "
                                  "frame there")
        for name in self._names:
            os.replace(self._stage.path / name, self.directory / name)
        self._stage.remove()
        self._scratch.close()
        self._remove_stale(len(self._names))
        self._names = []
        remove_stale_temporaries(self.directory)

    def _remove_stale(self, count: int) -> None:
        # A previous, longer run of the same pattern would leave its tail behind.
        index = count
        while True:
            old = self.path_of(index)
            if not old.is_file():
                return
            remove_quietly(old)
            index += 1

    def _discard(self) -> None:
        self._worker.cancel()
        self._stage.remove()
        self._scratch.close()
        self._names = []
        self._remove_made_dir()

    def _remove_made_dir(self) -> None:
        if self._made_dir:
            try:
                self.directory.rmdir()  # only if still empty: never anyone's files
            except OSError:
                pass
            self._made_dir = False
