"""Image sequences (PNG, JPEG, TIFF, OpenEXR), animated GIF and single stills, through
OpenImageIO.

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

import os
import re
from pathlib import Path

import numpy as np

from ..errors import OutputError
from .sink import (
    BackgroundWorker,
    BaseSink,
    check_frame,
    check_writable_dir,
    frame_rate,
    remove_quietly,
    temp_path_beside,
    with_channels,
)

__all__ = [
    "IMAGE_EXTENSIONS",
    "ImageSequenceSink",
    "GifSink",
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


def write_image(frame: np.ndarray, path: str | os.PathLike[str], *, target: str | None = None) -> None:
    """Write one frame to ``path`` exactly (no temporary file); the format is the extension's.

    Raises:
        OutputError: OpenImageIO cannot write it.
    """
    oiio = _oiio()
    path = os.fspath(path)
    where = target or path
    ext = _ext_of(path)
    h, w, c = frame.shape
    out = oiio.ImageOutput.create(path)
    if out is None:
        raise OutputError(f"{where}: cannot write this image format ({oiio.geterror()})")
    try:
        if not out.open(path, _spec(oiio, w, h, c, ext)):
            raise OutputError(f"{where}: {out.geterror() or 'cannot open for writing'}")
        data = frame
        if ext == ".exr":
            data = srgb_to_linear(frame)
            if c == 4:
                data[..., :3] *= data[..., 3:4]  # OpenEXR stores premultiplied colour
        if not out.write_image(data):
            raise OutputError(f"{where}: {out.geterror() or 'write failed'}")
        if not out.close():
            raise OutputError(f"{where}: {out.geterror() or 'close failed'}")
    finally:
        out.close()


def _ext_of(path: str) -> str:
    return Path(path).suffix.lower()


def write_still(frame: np.ndarray, path: str | os.PathLike[str]) -> Path:
    """A single preview image (``.png``, ``.jpg``, ``.tif`` or ``.exr``), written atomically.

    Args:
        frame: ``(h, w, 3|4) uint8`` (top row first).

    Returns:
        the path written.

    Raises:
        OutputError: an unknown extension, alpha for JPEG, or an unwritable place.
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
    check_writable_dir(target.parent if target.parent != Path("") else Path("."), where)
    tmp = temp_path_beside(target)
    try:
        write_image(a, tmp, target=where)
        os.replace(tmp, target)
    except BaseException:
        remove_quietly(tmp)
        raise
    return target


def sequence_paths(target: str) -> tuple[Path, str, str]:
    """``(directory, printf pattern for the file name, extension)`` of a sequence target.

    ``frames/%04d.png`` → ``(frames, "%04d.png", ".png")``; ``frames/`` or an existing
    directory → ``(frames, "frame_%04d.png", ".png")``.
    """
    p = Path(target)
    if target.endswith(("/", os.sep)) or p.is_dir():
        return p, "frame_%04d.png", ".png"
    if len(_PATTERN.findall(p.name)) != 1 or _PATTERN.search(str(p.parent)):
        raise OutputError(
            f"{target}: an image sequence needs one %d-style number in the file name "
            "(e.g. frames/%04d.png) or a directory ending in '/'"
        )
    return p.parent if str(p.parent) else Path("."), p.name, p.suffix.lower()


class ImageSequenceSink(BaseSink):
    """Frames as numbered image files (see the module docstring for naming).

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
        if target.endswith(("/", os.sep)) and not directory.exists():
            parent = directory.parent if str(directory.parent) else Path(".")
            check_writable_dir(parent, target)
            try:
                directory.mkdir()
            except OSError as exc:
                raise OutputError(f"{target}: cannot create the directory ({exc.strerror})") from None
        check_writable_dir(directory, target)
        _oiio()
        self.directory = directory
        self.pattern = pattern
        self.ext = ext
        self.start_number = int(start_number)
        self._pending: list[tuple[Path, Path]] = []
        self._worker = BackgroundWorker(self._encode, name="signtrans-images", depth=4)

    def path_of(self, index: int) -> Path:
        """The final path of frame ``index`` (0 = the first frame written)."""
        return self.directory / (self.pattern % (self.start_number + index))

    def _encode(self, item) -> None:
        frame, tmp = item
        write_image(frame, tmp, target=self.target)

    def _write(self, frame: np.ndarray) -> None:
        final = self.path_of(self.frames)
        tmp = temp_path_beside(final)
        self._pending.append((tmp, final))
        self._worker.put((frame, tmp))

    def _finish(self) -> None:
        self._worker.finish()
        # Every name is checked before the first rename, so a failure cannot leave a mix of
        # this run's frames and the previous run's.
        for _, final in self._pending:
            if final.is_dir():
                raise OutputError(f"{final}: is a directory, cannot write a frame there")
        for tmp, final in self._pending:
            os.replace(tmp, final)
        self._remove_stale(len(self._pending))
        self._pending = []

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
        for tmp, _ in self._pending:
            remove_quietly(tmp)
        self._pending = []


class GifSink(BaseSink):
    """An animated GIF (looping forever), one subimage per frame.

    GIF stores frame delays in hundredths of a second, so a rate that does not divide 100
    (e.g. 30 fps) plays at the nearest one; 25 and 50 fps are exact. Transparency is one bit
    (pixels with alpha < 50 % are clear).
    """

    def __init__(self, target: str, *, fps: float, width: int, height: int, alpha: bool = False):
        super().__init__(target, width, height, 4 if alpha else 3)
        self.path = Path(target)
        parent = self.path.parent if str(self.path.parent) else Path(".")
        check_writable_dir(parent, target)
        self.rate = frame_rate(fps, target)
        oiio = _oiio()
        self._oiio = oiio
        self._tmp = temp_path_beside(self.path)
        self._out = None
        self._spec = oiio.ImageSpec(width, height, self.channels, "uint8")
        self._spec.attribute(
            "FramesPerSecond",
            oiio.TypeDesc("rational"),
            np.array([self.rate.numerator, self.rate.denominator], dtype=np.int32),
        )
        self._spec.attribute("oiio:Movie", 1)
        self._spec.attribute("gif:LoopCount", 0)
        self._worker = BackgroundWorker(self._encode, name="signtrans-gif", depth=4)

    def _encode(self, frame: np.ndarray) -> None:
        if self._out is None:
            self._out = self._oiio.ImageOutput.create(os.fspath(self._tmp))
            if self._out is None:
                raise OutputError(f"{self.target}: cannot write GIF ({self._oiio.geterror()})")
            mode = "create"
        else:
            mode = "appendsubimage"
        if not self._out.open(os.fspath(self._tmp), self._spec, mode):
            raise OutputError(f"{self.target}: {self._out.geterror() or 'cannot open'}")
        if not self._out.write_image(frame):
            raise OutputError(f"{self.target}: {self._out.geterror() or 'write failed'}")

    def _write(self, frame: np.ndarray) -> None:
        self._worker.put(frame)

    def _finish(self) -> None:
        self._worker.finish()
        if self._out is None:
            raise OutputError(f"{self.target}: no frames were written; a GIF needs at least one")
        ok = self._out.close()
        err = self._out.geterror()
        self._out = None
        if not ok:
            raise OutputError(f"{self.target}: {err or 'closing the GIF failed'}")
        os.replace(self._tmp, self.path)

    def _discard(self) -> None:
        self._worker.cancel()
        if self._out is not None:
            try:
                self._out.close()
            except Exception:
                pass
            self._out = None
        remove_quietly(self._tmp)
