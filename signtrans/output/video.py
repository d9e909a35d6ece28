"""Video files through PyAV (FFmpeg): mp4, webm, mkv and mov.

Defaults (design §4): H.264 in yuv420p with ``+faststart`` (the index at the front, so a web
page can play while downloading) for mp4, mkv and mov; VP9 for webm, in yuva420p (with alpha)
when the background is transparent. A transparent mov gets ProRes 4444, a transparent mkv
lossless FFV1 with alpha; mp4 has no alpha-capable codec that players agree on, so it refuses.
Colours are converted to BT.709 limited range and tagged so.

Encoding runs in a background thread: the RGB → YUV conversion and the encoder (which releases
Python's GIL) overlap the rendering of the next frames.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import OutputError
from ..fileio import TempFile
from .sink import BackgroundWorker, BaseSink, check_file_target, frame_rate

__all__ = ["VIDEO_FORMATS", "VideoSink", "VideoFormat", "EncoderSettings"]


@dataclass(frozen=True)
class VideoFormat:
    """How one container extension is written: FFmpeg muxer, codec and pixel format for
    opaque and for transparent video (``None``: transparency unsupported)."""

    muxer: str
    codec: str
    pix_fmt: str
    alpha_codec: str | None
    alpha_pix_fmt: str | None
    muxer_options: dict[str, str] = field(default_factory=dict)


VIDEO_FORMATS: dict[str, VideoFormat] = {
    ".mp4": VideoFormat("mp4", "libx264", "yuv420p", None, None, {"movflags": "+faststart"}),
    ".mov": VideoFormat(
        "mov", "libx264", "yuv420p", "prores_ks", "yuva444p10le", {"movflags": "+faststart"}
    ),
    ".mkv": VideoFormat("matroska", "libx264", "yuv420p", "ffv1", "yuva420p"),
    ".webm": VideoFormat("webm", "libvpx-vp9", "yuv420p", "libvpx-vp9", "yuva420p"),
}

# Codecs whose chroma is subsampled in both directions need even sides.
_SUBSAMPLED = ("yuv420p", "yuva420p")


@dataclass(frozen=True)
class EncoderSettings:
    """Encoder knobs; None = the default for the codec.

    Attributes:
        codec: an FFmpeg encoder name overriding the format's default (e.g. ``libx265``).
        crf: constant-rate quality (x264: 0..51, lower is better, default 20; VP9: 0..63,
            default 32).
        preset: x264 speed preset (default ``veryfast``: real-time on two cores).
        bitrate: target bits per second instead of constant quality.
        threads: encoder threads (0 = FFmpeg's choice, the default).
        options: further FFmpeg codec options, passed as they are.
    """

    codec: str | None = None
    crf: int | None = None
    preset: str | None = None
    bitrate: int | None = None
    threads: int | None = None
    options: dict[str, str] = field(default_factory=dict)


def _codec_options(codec: str, s: EncoderSettings) -> dict[str, str]:
    opts: dict[str, str] = {}
    if codec in ("libx264", "libx265"):
        opts["preset"] = s.preset or "veryfast"
        if s.bitrate is None:
            opts["crf"] = str(20 if s.crf is None else s.crf)
    elif codec == "libvpx-vp9":
        # Real-time mode with row threading: libvpx's "good" mode is ~10× slower.
        opts.update({"deadline": "realtime", "cpu-used": "8", "row-mt": "1"})
        if s.bitrate is None:
            opts.update({"crf": str(32 if s.crf is None else s.crf), "b": "0"})
    elif codec == "prores_ks":
        opts["profile"] = "4"  # 4444, the ProRes profile with alpha
    elif codec == "ffv1":
        opts["level"] = "3"
    opts.update({k: str(v) for k, v in s.options.items()})
    return opts


def _av():
    try:
        import av
    except ImportError as exc:
        raise OutputError(f"PyAV is not installed ({exc}); pip install av") from None
    return av


class VideoSink(BaseSink):
    """A video file; the container is chosen by the extension (see :data:`VIDEO_FORMATS`).

    Raises (at construction):
        OutputError: unknown extension, alpha where the format has none, odd sides for a
            4:2:0 codec, an unwritable directory, or an encoder FFmpeg does not have.
    """

    def __init__(
        self,
        target: str,
        *,
        fps: float,
        width: int,
        height: int,
        alpha: bool = False,
        settings: EncoderSettings | None = None,
    ) -> None:
        self.path = Path(target)
        ext = self.path.suffix.lower()
        if ext not in VIDEO_FORMATS:
            raise OutputError(
                f"{target}: unknown video extension {ext!r}; use " + ", ".join(VIDEO_FORMATS)
            )
        fmt = VIDEO_FORMATS[ext]
        settings = settings or EncoderSettings()
        if alpha and fmt.alpha_codec is None:
            raise OutputError(
                f"{target}: {ext} cannot carry a transparent background; use .webm or .mov "
                "(or a .png sequence)"
            )
        codec = settings.codec or (fmt.alpha_codec if alpha else fmt.codec)
        pix_fmt = fmt.alpha_pix_fmt if alpha else fmt.pix_fmt
        super().__init__(target, width, height, 4 if alpha else 3)
        if pix_fmt in _SUBSAMPLED and (width % 2 or height % 2):
            raise OutputError(
                f"{target}: {codec} in {pix_fmt} needs even width and height, not "
                f"{width}x{height} (try {width + width % 2}x{height + height % 2})"
            )
        check_file_target(self.path, target)
        self.rate = frame_rate(fps, target)
        av = _av()
        try:
            # Our locked temporary file; FFmpeg opens it again by name and writes into it.
            self._tmp = TempFile(self.path)
        except OSError as exc:
            raise _write_error(target, exc) from None
        self._container = None
        try:
            self._container = av.open(
                os.fspath(self._tmp.path), "w", format=fmt.muxer, options=dict(fmt.muxer_options)
            )
            try:
                stream = self._container.add_stream(codec, rate=self.rate)
            except Exception as exc:  # unknown encoder
                raise OutputError(f"{target}: FFmpeg cannot encode {codec!r} ({exc})") from None
            stream.width, stream.height = self.width, self.height
            stream.pix_fmt = pix_fmt
            cc = stream.codec_context
            cc.time_base = 1 / self.rate
            if settings.bitrate is not None:
                cc.bit_rate = int(settings.bitrate)
            cc.thread_count = int(settings.threads or 0)
            cc.thread_type = "AUTO"
            cc.options = _codec_options(codec, settings)
            if not pix_fmt.startswith("gbr"):
                cc.colorspace = 1  # BT.709 matrix, primaries and transfer; limited range
                cc.color_primaries = 1
                cc.color_trc = 1
                cc.color_range = 1
            self._stream = stream
            self._pix_fmt = pix_fmt
            self._src_fmt = "rgba" if alpha else "rgb24"
            self._av = av
        except (av.FFmpegError, OSError) as exc:  # FFmpeg refused the file or an option
            self._close_container()
            self._tmp.discard()
            if _errno_of(exc) is not None:
                raise _write_error(target, exc) from None
            raise OutputError(f"{target}: cannot open the video for writing ({exc})") from None
        except BaseException:
            self._close_container()
            self._tmp.discard()
            raise
        self._worker = BackgroundWorker(self._encode, name="signtrans-video", depth=6)

    def _encode(self, item) -> None:
        frame, index = item
        av = self._av
        vf = av.VideoFrame.from_ndarray(frame, format=self._src_fmt)
        if self._pix_fmt.startswith("yuv"):
            vf = vf.reformat(format=self._pix_fmt, dst_colorspace="ITU709")
            vf.colorspace = 1
            vf.color_range = 1
        vf.pts = index
        try:
            for packet in self._stream.encode(vf):
                self._container.mux(packet)
        except (av.FFmpegError, OSError) as exc:
            if _errno_of(exc) is not None:  # the disk: full, gone, read-only
                raise _write_error(self.target, exc) from None
            raise OutputError(f"{self.target}: encoding failed ({exc})") from None

    def _write(self, frame: np.ndarray) -> None:
        self._worker.put((frame, self.frames))

    def _finish(self) -> None:
        self._worker.finish()
        if self.frames == 0:
            raise OutputError(f"{self.target}: no frames were written; a video needs at least one")
        av = self._av
        try:
            for packet in self._stream.encode(None):
                self._container.mux(packet)
            self._container.close()
        except (av.FFmpegError, OSError) as exc:
            if _errno_of(exc) is not None:
                raise _write_error(self.target, exc) from None
            raise OutputError(f"{self.target}: finishing the video failed ({exc})") from None
        self._container = None
        try:
            self._tmp.commit()  # fsync (FFmpeg does not), then rename over the target
        except OSError as exc:
            raise _write_error(self.target, exc) from None

    def _close_container(self) -> None:
        if self._container is not None:
            try:
                self._container.close()
            except Exception:
                pass  # being discarded anyway
            self._container = None

    def _discard(self) -> None:
        self._worker.cancel()
        self._close_container()
        self._tmp.discard()


def _errno_of(exc: BaseException) -> int | None:
    """The system error number behind an exception (PyAV's errors that come from the file
    system are OSErrors too), or None for an encoder's own complaint."""
    return getattr(exc, "errno", None) if isinstance(exc, OSError) else None


def _write_error(target: str, exc: BaseException) -> OutputError:
    reason = getattr(exc, "strerror", None) or str(exc)
    return OutputError(f"{target}: cannot write ({reason})")
