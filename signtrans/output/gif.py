"""Animated GIF through PyAV (FFmpeg): one palette for the whole clip.

FFmpeg's ``palettegen`` collects the colours of every frame while the clip is rendered; when
the clip is closed, ``paletteuse`` maps each frame onto that one palette and FFmpeg's GIF
encoder stores only the rectangle that changed since the previous frame (with transparency for
unchanged pixels). Measured on the 100 frames of "Jedu do Jihlavy" at 640×360, encoding
alone: OpenImageIO's writer, which quantised every frame to its own palette, took 239 ms of CPU
a frame for 38 dB PSNR; this path takes about 16 ms (11 ms of it FFmpeg, the rest the
buffering) for 51 dB and a file half the size. Error-diffusion dithering (``sierra2_4a``) cost
2.5× as much for a lower PSNR (50 dB) on these flat-shaded frames, so colours map to the
nearest palette entry. End to end see ``benchmarks/bench_gif.py``.

The palette needs every frame before the first one can be written, so the frames wait in an
unnamed temporary file beside the target (zlib level 1: a rendered frame shrinks to about a
tenth; the file has no name, so nothing is left behind if the process is killed). Memory stays
bounded by a few frames whatever the clip's length.
"""

from __future__ import annotations

import os
import tempfile
import zlib
from fractions import Fraction
from pathlib import Path

import numpy as np

from ..errors import OutputError
from ..fileio import TempFile, write_all
from .sink import BackgroundWorker, BaseSink, check_file_target, frame_rate

__all__ = ["GifSink", "PALETTE_DITHER"]

#: ``paletteuse`` dithering: ``none`` maps each pixel to the nearest palette colour (see the
#: module docstring for the measurement behind the choice).
PALETTE_DITHER = "none"

# GIF stores delays in hundredths of a second.
_GIF_TIME_BASE = Fraction(1, 100)


def _av():
    try:
        import av
    except ImportError as exc:
        raise OutputError(f"PyAV is not installed ({exc}); pip install av") from None
    return av


def _cannot_write(where: str, exc: OSError) -> OutputError:
    return OutputError(f"{where}: cannot write ({exc.strerror or exc})")


class GifSink(BaseSink):
    """An animated GIF (looping forever) with one palette for all its frames.

    GIF stores frame delays in hundredths of a second, so a rate that does not divide 100
    (e.g. 30 fps) plays at the nearest one; 25 and 50 fps are exact. Transparency is one bit
    (pixels with alpha < 50 % are clear).

    ``write`` feeds the palette statistics and stores the frame compressed in an unnamed
    temporary file (in a background thread, overlapping the rendering); ``close`` quantises
    and encodes every frame into the locked temporary file beside the target and renames it
    into place.
    """

    def __init__(self, target: str, *, fps: float, width: int, height: int, alpha: bool = False):
        super().__init__(target, width, height, 4 if alpha else 3)
        self.path = Path(target)
        check_file_target(self.path, target)
        self.rate = frame_rate(fps, target)
        self._av = _av()
        self._fmt = "rgba" if alpha else "rgb24"
        self._sizes: list[int] = []  # compressed size of each spilled frame, in order
        self._spill = None
        self._tmp = None
        self._graph = self._src = self._sink = None
        try:
            directory = self.path.parent if str(self.path.parent) else Path(".")
            self._spill = tempfile.TemporaryFile(dir=directory, prefix=".signtrans-gif-")
            self._tmp = TempFile(self.path)
        except OSError as e:
            self._close_spill()
            raise _cannot_write(target, e) from None
        self._graph, self._src, self._sink = self._palette_graph()
        self._worker = BackgroundWorker(self._collect, name="signtrans-gif", depth=4)

    # -- pass 1, while rendering -------------------------------------------------------------
    def _palette_graph(self):
        av = self._av
        graph = av.filter.Graph()
        src = graph.add_buffer(width=self.width, height=self.height, format=self._fmt,
                               time_base=1 / self.rate)
        # stats_mode=full: the palette serves the whole clip, weighted by every frame.
        gen = graph.add("palettegen", "stats_mode=full")
        sink = graph.add("buffersink")
        src.link_to(gen)
        gen.link_to(sink)
        graph.configure()
        return graph, src, sink

    def _frame(self, pixels: np.ndarray, index: int):
        vf = self._av.VideoFrame.from_ndarray(pixels, format=self._fmt)
        vf.pts = index
        vf.time_base = 1 / self.rate
        return vf

    def _collect(self, item) -> None:
        frame, index = item
        self._src.push(self._frame(frame, index))
        data = zlib.compress(np.ascontiguousarray(frame).data, 1)
        try:
            write_all(self._spill.fileno(), data)
        except OSError as e:
            raise _cannot_write(self.target, e) from None
        self._sizes.append(len(data))

    def _write(self, frame: np.ndarray) -> None:
        self._worker.put((frame, self.frames))

    # -- pass 2, at close --------------------------------------------------------------------
    def _finish(self) -> None:
        self._worker.finish()
        if not self._sizes:
            raise OutputError(f"{self.target}: no frames were written; a GIF needs at least one")
        av = self._av
        self._src.push(None)
        palette = self._sink.pull()
        self._graph = self._src = self._sink = None

        graph = av.filter.Graph()
        frames_in = graph.add_buffer(width=self.width, height=self.height, format=self._fmt,
                                     time_base=1 / self.rate)
        palette_in = graph.add_buffer(width=palette.width, height=palette.height,
                                      format=palette.format.name, time_base=1 / self.rate)
        use = graph.add("paletteuse", f"dither={PALETTE_DITHER}")
        out = graph.add("buffersink")
        frames_in.link_to(use, 0, 0)
        palette_in.link_to(use, 0, 1)
        use.link_to(out)
        graph.configure()
        palette.pts = 0
        palette_in.push(palette)
        palette_in.push(None)  # the one palette then serves every frame

        container = None
        try:
            container = av.open(os.fspath(self._tmp.path), "w", format="gif",
                                options={"loop": "0"})
            stream = container.add_stream("gif", rate=self.rate)
            stream.width, stream.height = self.width, self.height
            stream.pix_fmt = "pal8"
            stream.codec_context.time_base = 1 / self.rate

            def drain() -> None:
                while True:
                    try:
                        quantised = out.pull()
                    except (av.BlockingIOError, av.EOFError):
                        return
                    for packet in stream.encode(quantised):
                        container.mux(packet)

            self._spill.seek(0)
            shape = (self.height, self.width, self.channels)
            for index, size in enumerate(self._sizes):
                data = self._spill.read(size)
                if len(data) != size:
                    raise OSError(5, "short read of the buffered frames")
                pixels = np.frombuffer(zlib.decompress(data), np.uint8).reshape(shape)
                frames_in.push(self._frame(pixels, index))
                drain()
            frames_in.push(None)
            drain()
            for packet in stream.encode(None):
                container.mux(packet)
            container.close()
            container = None
        except (av.FFmpegError, OSError) as exc:
            if isinstance(exc, OSError) and getattr(exc, "errno", None) is not None:
                raise _cannot_write(self.target, exc) from None
            raise OutputError(f"{self.target}: encoding the GIF failed ({exc})") from None
        finally:
            if container is not None:
                try:
                    container.close()
                except Exception:
                    pass  # being discarded anyway
        self._close_spill()
        try:
            self._tmp.commit()  # fsync (FFmpeg does not), then rename over the target
        except OSError as e:
            raise _cannot_write(self.target, e) from None

    def _close_spill(self) -> None:
        if self._spill is not None:
            self._spill.close()
            self._spill = None

    def _discard(self) -> None:
        self._worker.cancel()
        self._graph = self._src = self._sink = None
        self._close_spill()
        if self._tmp is not None:
            self._tmp.discard()
