"""Stage 6: frame sinks (image sequences, GIF, video, raw streams) and subtitles.

``open_sink(target, fps=…, width=…, height=…)`` picks the sink by the target's extension:

==========================  ============================================================
``-``                       a raw stream on stdout: y4m (default) or Matroska
``.mp4 .mov .mkv .webm``    video through PyAV (H.264 yuv420p +faststart; VP9 for webm)
``.gif``                    animated GIF through PyAV, one palette per clip
``%04d.png`` / ``dir/``     image sequences (``.png .jpg/.jpeg .tif/.tiff .exr``)
==========================  ============================================================

Every sink is a :class:`~signtrans.output.sink.FrameSink`: ``write(frame)``, ``close()``,
``abort()`` and a context manager that aborts on an exception. Files appear at the target
only when complete. OpenImageIO and PyAV are imported when a sink is opened.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import BinaryIO

from ..errors import OutputError
from .sink import FrameSink

__all__ = ["FrameSink", "open_sink", "write_still", "output_kind", "EXTENSIONS"]

_VIDEO = (".mp4", ".mov", ".mkv", ".webm")
_IMAGES = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".exr")

#: Every extension a target may end in.
EXTENSIONS = _VIDEO + (".gif",) + _IMAGES


def output_kind(target: str | os.PathLike[str]) -> str:
    """``"stream"``, ``"video"``, ``"gif"`` or ``"images"`` for a target, or OutputError."""
    text = os.fspath(target)
    if text == "-":
        return "stream"
    if text.endswith(("/", os.sep)):
        return "images"
    from .sink import is_directory

    if is_directory(Path(text)):
        # Only an explicit trailing "/" turns a folder into an image sequence: `-o .` or a
        # folder that happens to be called x.mp4 must not fill (and renumber) it with frames.
        raise OutputError(
            f"{text}: is an existing directory; end the path with '/' to write an image "
            "sequence into it, or name a file"
        )
    ext = Path(text).suffix.lower()
    if ext in _VIDEO:
        return "video"
    if ext == ".gif":
        return "gif"
    if ext in _IMAGES:
        name = Path(text).name
        if "%" not in name:
            raise OutputError(
                f"{text}: an image sequence needs a frame number pattern such as "
                f"frames/%04d{ext} (or a directory ending in '/'); for a single picture "
                "render a still"
            )
        try:  # exactly one integer conversion; a literal percent sign is written %%
            numbered = {name % 0, name % 1}
        except (TypeError, ValueError):
            numbered = set()
        if len(numbered) != 2:
            raise OutputError(
                f"{text}: the file name must hold one frame number conversion such as %04d "
                "(write a literal percent sign as %%)"
            )
        return "images"
    raise OutputError(
        f"{text}: unknown output extension {ext or '(none)'!r}; use one of "
        + " ".join(EXTENSIONS)
        + ", a directory ending in '/', or '-' for stdout"
    )


def open_sink(
    target: str | os.PathLike[str],
    *,
    fps: float = 25.0,
    width: int,
    height: int,
    alpha: bool = False,
    stream_format: str = "y4m",
    stdout: BinaryIO | None = None,
    codec: str | None = None,
    crf: int | None = None,
    preset: str | None = None,
    bitrate: int | None = None,
    threads: int | None = None,
    codec_options: dict[str, str] | None = None,
    start_number: int = 0,
) -> FrameSink:
    """A sink for ``target``, chosen by its extension (see the module docstring).

    Args:
        target: a path, a ``%04d`` pattern, a directory ending in ``/``, or ``"-"``.
        fps: frames per second (29.97 and friends become 30000/1001 etc.).
        width, height: frame size in pixels.
        alpha: frames carry a transparent background to keep (PNG/TIFF/EXR sequences, GIF,
            WebM, MOV, MKV, the Matroska stream); formats without alpha refuse it.
        stream_format: for ``"-"``: ``"y4m"`` (default) or ``"matroska"``.
        stdout: for ``"-"``: the binary stream to write (default ``sys.stdout.buffer``).
        codec, crf, preset, bitrate, threads, codec_options: video encoder settings (see
            :class:`~signtrans.output.video.EncoderSettings`).
        start_number: number of the first image of a sequence.

    Raises:
        OutputError: unknown extension, unwritable directory, unsupported alpha, odd size
            for 4:2:0 video, or an encoder that FFmpeg lacks; the message names the target.
    """
    text = os.fspath(target)
    kind = output_kind(text)
    if kind == "stream":
        from .stream import StreamSink

        out = stdout if stdout is not None else sys.stdout.buffer
        return StreamSink(out, fps=fps, width=width, height=height, alpha=alpha,
                          stream_format=stream_format)
    if kind == "video":
        from .video import EncoderSettings, VideoSink

        settings = EncoderSettings(codec=codec, crf=crf, preset=preset, bitrate=bitrate,
                                   threads=threads, options=dict(codec_options or {}))
        return VideoSink(text, fps=fps, width=width, height=height, alpha=alpha,
                         settings=settings)
    if kind == "gif":
        from .gif import GifSink

        return GifSink(text, fps=fps, width=width, height=height, alpha=alpha)
    from .images import ImageSequenceSink

    return ImageSequenceSink(text, width=width, height=height, alpha=alpha,
                             start_number=start_number)


def write_still(frame, path: str | os.PathLike[str]) -> Path:
    """One preview picture (``.png``, ``.jpg``, ``.tif``, ``.exr``), written atomically.

    ``frame``: ``(h, w, 3|4) uint8``. Returns the path. Raises OutputError for an unknown
    extension or an unwritable place.
    """
    from .images import write_still as _write_still

    return _write_still(frame, path)
