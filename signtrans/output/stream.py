"""Raw streams to a pipe (``-o -``): YUV4MPEG2 (y4m, the default) or Matroska.

y4m is uncompressed 4:2:0 video with a one-line header, understood by ffmpeg, mpv, VLC and
x264 from a pipe; every frame is flushed as soon as it is converted, so a player starts showing
the avatar after the first frame. Matroska carries H.264 (ultrafast, zero latency) or, with a
transparent background, lossless FFV1 with alpha (y4m has no alpha channel).

A stream cannot be taken back: :meth:`StreamSink.abort` stops writing but what has been sent
stays sent. If the reader goes away, ``BrokenPipeError`` propagates (the CLI reports it).
"""

from __future__ import annotations

import os
import stat
from collections.abc import Iterator
from contextlib import contextmanager
from typing import BinaryIO

import numpy as np

from ..errors import OutputError
from .sink import BackgroundWorker, BaseSink, frame_rate

__all__ = ["STREAM_FORMATS", "StreamSink", "y4m_header"]

STREAM_FORMATS = ("y4m", "matroska")


def y4m_header(width: int, height: int, rate) -> bytes:
    """The YUV4MPEG2 stream header for 4:2:0 limited-range video."""
    return (
        f"YUV4MPEG2 W{width} H{height} F{rate.numerator}:{rate.denominator} Ip A1:1 "
        "C420jpeg XYSCSS=420JPEG XCOLORRANGE=LIMITED\n"
    ).encode("ascii")


class StreamSink(BaseSink):
    """Frames as a y4m or Matroska stream on a binary file object (stdout by default).

    Args:
        stream: where the bytes go; it is flushed, never closed.
        stream_format: ``"y4m"`` or ``"matroska"``.
        alpha: keep transparency (Matroska only).
    """

    def __init__(
        self,
        stream: BinaryIO,
        *,
        fps: float,
        width: int,
        height: int,
        alpha: bool = False,
        stream_format: str = "y4m",
        target: str = "-",
    ) -> None:
        if stream_format not in STREAM_FORMATS:
            raise OutputError(
                f"{target}: unknown stream format {stream_format!r}; use y4m or matroska"
            )
        if alpha and stream_format == "y4m":
            raise OutputError(
                f"{target}: y4m has no alpha channel; use the matroska stream format for a "
                "transparent background"
            )
        super().__init__(target, width, height, 4 if alpha else 3)
        if width % 2 or height % 2:
            raise OutputError(f"{target}: a 4:2:0 stream needs even width and height, not "
                              f"{width}x{height}")
        self.rate = frame_rate(fps, target)
        self.stream_format = stream_format
        self._out = stream
        try:
            import av
        except ImportError as exc:
            raise OutputError(f"PyAV is not installed ({exc}); pip install av") from None
        self._av = av
        self._container = None
        if stream_format == "matroska":
            self._open_matroska(alpha)
        else:
            self._header_sent = False
        self._worker = BackgroundWorker(self._encode, name="signtrans-stream", depth=3)

    def _open_matroska(self, alpha: bool) -> None:
        av = self._av
        try:
            self._open_matroska_stream(av, alpha)
        except av.FFmpegError as exc:
            raise OutputError(f"-: cannot start the Matroska stream ({exc})") from None

    def _open_matroska_stream(self, av, alpha: bool) -> None:
        # flush_packets: every packet reaches the pipe at once, so the player starts early.
        self._container = av.open(
            self._out, "w", format="matroska", options={"flush_packets": "1", "live": "1"}
        )
        codec, pix_fmt = ("ffv1", "yuva420p") if alpha else ("libx264", "yuv420p")
        s = self._container.add_stream(codec, rate=self.rate)
        s.width, s.height, s.pix_fmt = self.width, self.height, pix_fmt
        s.codec_context.time_base = 1 / self.rate
        if codec == "libx264":
            s.codec_context.options = {"preset": "ultrafast", "tune": "zerolatency", "crf": "18"}
        s.codec_context.colorspace = 1
        s.codec_context.color_primaries = 1
        s.codec_context.color_trc = 1
        s.codec_context.color_range = 1
        self._stream = s
        self._pix_fmt = pix_fmt

    def _yuv(self, frame: np.ndarray, pix_fmt: str, matrix: str = "ITU709"):
        vf = self._av.VideoFrame.from_ndarray(frame, format="rgba" if frame.shape[2] == 4 else "rgb24")
        vf = vf.reformat(format=pix_fmt, dst_colorspace=matrix)
        vf.colorspace = 1 if matrix == "ITU709" else 6
        vf.color_range = 1
        return vf

    def _encode(self, item) -> None:
        frame, index = item
        if self._container is None:
            # y4m cannot name its matrix; players guess BT.709 for HD and BT.601 below it.
            matrix = "ITU709" if self.height >= 720 else "ITU601"
            vf = self._yuv(frame, "yuv420p", matrix)
            w, h = self.width, self.height
            # Planes without the row padding that FFmpeg may add.
            planes = [
                np.frombuffer(p, np.uint8).reshape(-1, p.line_size)[:ph, :pw]
                for p, (pw, ph) in zip(vf.planes, ((w, h), (w // 2, h // 2), (w // 2, h // 2)), strict=True)
            ]
            parts = [] if self._header_sent else [y4m_header(w, h, self.rate)]
            self._header_sent = True
            parts.append(b"FRAME\n")
            parts.extend(p.tobytes() for p in planes)
            self._send(b"".join(parts))
            return
        vf = self._yuv(frame, self._pix_fmt)
        vf.pts = index
        with _stream_errors():
            for packet in self._stream.encode(vf):
                self._container.mux(packet)

    def _send(self, data: bytes) -> None:
        """Write and flush; a failing stdout (a full disk, a closed descriptor) is an
        OutputError, while a reader that went away stays a BrokenPipeError for the CLI."""
        try:
            if data:
                self._out.write(data)
            self._out.flush()
        except BrokenPipeError:
            raise
        except (OSError, ValueError) as e:  # ValueError: write to a closed file object
            reason = getattr(e, "strerror", None) or str(e)
            raise OutputError(f"-: cannot write the stream ({reason})") from None

    def _write(self, frame: np.ndarray) -> None:
        self._worker.put((frame, self.frames))

    def _finish(self) -> None:
        self._worker.finish()
        if self._container is not None:
            with _stream_errors():
                for packet in self._stream.encode(None):
                    self._container.mux(packet)
                self._container.close()
            self._container = None
        elif not self._header_sent:
            # An empty but valid stream rather than nothing at all.
            self._send(y4m_header(self.width, self.height, self.rate))
        self._send(b"")
        self._sync()

    def _sync(self) -> None:
        """``-o - > file``: make the data durable, as the file writers do before their rename
        (a pipe or a terminal has nothing to sync)."""
        try:
            fd = self._out.fileno()
            regular = stat.S_ISREG(os.fstat(fd).st_mode)
        except (AttributeError, OSError, ValueError):  # not a real file (io.BytesIO, a socket)
            return
        if regular:
            try:
                os.fsync(fd)
            except OSError as e:
                raise OutputError(f"-: cannot write the stream ({e.strerror or e})") from None

    def _discard(self) -> None:
        self._worker.cancel()
        if self._container is not None:
            try:
                self._container.close()
            except Exception:
                pass  # the reader may be gone; nothing more can be sent
            self._container = None


@contextmanager
def _stream_errors() -> Iterator[None]:
    """FFmpeg's failures to write stdout (a full disk under ``-o - > file``) as OutputErrors;
    a reader that went away stays a BrokenPipeError, which the CLI reports in its own words."""
    try:
        yield
    except BrokenPipeError:
        raise
    except OSError as e:
        raise OutputError(f"-: cannot write the stream ({e.strerror or e})") from None
