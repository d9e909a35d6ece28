"""Output sinks: every format read back by an independent decoder (ffprobe/ffmpeg when
installed, PyAV's demuxer otherwise), atomic writes, and the errors a user can cause."""

from __future__ import annotations

import io
import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from signtrans.errors import OutputError
from signtrans.output import open_sink, output_kind, write_still
from signtrans.output.sink import TEMP_MARK, FrameSink

W, H = 64, 48
FFPROBE = shutil.which("ffprobe")
FFMPEG = shutil.which("ffmpeg")


def frames(n: int, alpha: bool = False) -> list[np.ndarray]:
    """Distinct, smooth frames (a moving gradient), so lossy codecs keep them recognisable."""
    y, x = np.mgrid[0:H, 0:W]
    out = []
    for i in range(n):
        f = np.empty((H, W, 4 if alpha else 3), np.uint8)
        f[..., 0] = (x * 4 + i * 8) % 256
        f[..., 1] = y * 5
        f[..., 2] = 128
        if alpha:
            f[..., 3] = np.where(x < W // 2, 255, 0)
        out.append(f)
    return out


def probe(path: Path) -> dict:
    """Frame count, rate, size and duration of the first video stream, decoded independently."""
    if FFPROBE:
        r = subprocess.run(
            [FFPROBE, "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
             "stream=codec_name,pix_fmt,width,height,r_frame_rate,nb_read_frames:"
             "stream_tags=alpha_mode:format=duration", "-of", "json", str(path)],
            capture_output=True, text=True, check=True,
        )
        info = json.loads(r.stdout)
        s = info["streams"][0]
        return {
            "codec": s["codec_name"],
            "pix_fmt": s.get("pix_fmt"),
            "frames": int(s["nb_read_frames"]),
            "fps": Fraction(s["r_frame_rate"]),
            "size": (int(s["width"]), int(s["height"])),
            "duration": float(info["format"].get("duration", "nan")),
            "alpha_mode": s.get("tags", {}).get("alpha_mode"),
        }
    import av

    with av.open(str(path)) as c:
        s = c.streams.video[0]
        n = sum(1 for _ in c.decode(s))
        return {
            "codec": s.codec_context.name,
            "pix_fmt": s.codec_context.pix_fmt,
            "frames": n,
            "fps": Fraction(s.average_rate),
            "size": (s.codec_context.width, s.codec_context.height),
            "duration": float(c.duration / 1e6) if c.duration else float("nan"),
            "alpha_mode": s.metadata.get("alpha_mode"),
        }


def decode_rgb(path: Path, fmt: str = "rgb24") -> list[np.ndarray]:
    import av

    with av.open(str(path)) as c:
        return [f.to_ndarray(format=fmt) for f in c.decode(video=0)]


def write_all(target, items, **kw):
    alpha = items[0].shape[2] == 4
    with open_sink(target, fps=kw.pop("fps", 25), width=W, height=H, alpha=alpha, **kw) as s:
        assert isinstance(s, FrameSink)
        for f in items:
            s.write(f)
    return s


# -- video ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "ext, codec, pix_fmt",
    [(".mp4", "h264", "yuv420p"), (".mkv", "h264", "yuv420p"), (".mov", "h264", "yuv420p"),
     (".webm", "vp9", "yuv420p")],
)
def test_video_formats_read_back(tmp_path, ext, codec, pix_fmt):
    target = tmp_path / f"out{ext}"
    src = frames(30)
    write_all(target, src)
    info = probe(target)
    assert info["codec"] == codec and info["pix_fmt"] == pix_fmt
    assert info["frames"] == 30
    assert info["fps"] == 25
    assert info["size"] == (W, H)
    assert info["duration"] == pytest.approx(30 / 25, abs=0.04)
    assert sorted(os.listdir(tmp_path)) == [f"out{ext}"]  # no temporary file left
    # Colours survive the BT.709 conversion (within codec loss).
    first = decode_rgb(target)[0].astype(int)
    assert np.mean(np.abs(first - src[0].astype(int))) < 6


def test_mp4_has_faststart(tmp_path):
    target = tmp_path / "web.mp4"
    write_all(target, frames(10))
    data = target.read_bytes()
    assert 0 < data.find(b"moov") < data.find(b"mdat")


def test_ntsc_frame_rate_is_exact(tmp_path):
    target = tmp_path / "ntsc.mp4"
    write_all(target, frames(30), fps=29.97)
    info = probe(target)
    assert info["fps"] == Fraction(30000, 1001)
    assert info["frames"] == 30


@pytest.mark.skipif(not FFMPEG, reason="ffmpeg (apt-get install ffmpeg) decodes VP9 alpha")
def test_webm_keeps_alpha(tmp_path):
    target = tmp_path / "clear.webm"
    write_all(target, frames(10, alpha=True))
    info = probe(target)
    assert info["alpha_mode"] == "1"
    raw = subprocess.run(
        [FFMPEG, "-v", "error", "-c:v", "libvpx-vp9", "-i", str(target), "-frames:v", "1",
         "-f", "rawvideo", "-pix_fmt", "rgba", "-"],
        capture_output=True, check=True,
    ).stdout
    a = np.frombuffer(raw, np.uint8).reshape(H, W, 4)[..., 3].astype(int)
    assert a[:, : W // 2 - 4].min() > 240 and a[:, W // 2 + 4 :].max() < 15


@pytest.mark.parametrize("ext, pix_fmt", [(".mov", "yuva444p"), (".mkv", "yuva420p")])
def test_mov_and_mkv_keep_alpha(tmp_path, ext, pix_fmt):
    target = tmp_path / f"clear{ext}"
    write_all(target, frames(5, alpha=True))
    info = probe(target)
    assert info["pix_fmt"].startswith(pix_fmt)
    assert info["frames"] == 5
    rgba = decode_rgb(target, "rgba")[0].astype(int)
    assert rgba[:, : W // 2 - 2, 3].min() > 240 and rgba[:, W // 2 + 2 :, 3].max() < 15


def test_mp4_refuses_alpha_and_odd_sizes(tmp_path):
    with pytest.raises(OutputError, match="transparent"):
        open_sink(tmp_path / "a.mp4", fps=25, width=W, height=H, alpha=True)
    with pytest.raises(OutputError, match="even"):
        open_sink(tmp_path / "b.mp4", fps=25, width=65, height=48)
    assert os.listdir(tmp_path) == []


def test_encoder_options_pass_through(tmp_path):
    target = tmp_path / "small.mp4"
    write_all(target, frames(10), crf=40, preset="ultrafast")
    assert probe(target)["frames"] == 10
    with pytest.raises(OutputError, match="nosuchcodec"):
        open_sink(tmp_path / "x.mkv", fps=25, width=W, height=H, codec="nosuchcodec")
    assert os.listdir(tmp_path) == ["small.mp4"]


# -- atomicity -----------------------------------------------------------------------------


def test_exception_keeps_the_previous_file(tmp_path):
    target = tmp_path / "keep.mp4"
    target.write_bytes(b"previous")
    with pytest.raises(RuntimeError):
        with open_sink(target, fps=25, width=W, height=H) as s:
            for f in frames(5):
                s.write(f)
            raise RuntimeError("interrupted")
    assert target.read_bytes() == b"previous"
    assert os.listdir(tmp_path) == ["keep.mp4"]


def test_abort_and_close_are_idempotent(tmp_path):
    s = open_sink(tmp_path / "a.webm", fps=25, width=W, height=H)
    s.write(frames(1)[0])
    s.abort()
    s.abort()
    s.close()
    assert os.listdir(tmp_path) == []
    with pytest.raises(OutputError, match="aborted"):
        s.write(frames(1)[0])


_KILLED_WRITER = textwrap.dedent(
    """
    import sys, numpy as np
    from signtrans.output import open_sink
    with open_sink(sys.argv[1], fps=25, width=64, height=48) as s:
        f = np.zeros((48, 64, 3), np.uint8)
        for i in range(100000):
            f[..., 0] = i % 256
            s.write(f)
            if i == 20:
                print("writing", flush=True)
    """
)


@pytest.mark.parametrize("name", ["killed.mp4", "killed.gif", "seq/%04d.png"])
def test_killed_process_leaves_previous_file_untouched(tmp_path, name):
    target = tmp_path / name
    target.parent.mkdir(exist_ok=True)
    previous = target.parent / (target.name % 0 if "%" in target.name else target.name)
    previous.write_bytes(b"previous run")
    proc = subprocess.Popen(
        [sys.executable, "-c", _KILLED_WRITER, str(target)], stdout=subprocess.PIPE,
        cwd=Path(__file__).resolve().parents[1],
    )
    assert proc.stdout.readline() == b"writing\n"
    time.sleep(0.2)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert previous.read_bytes() == b"previous run"
    others = [p for p in os.listdir(target.parent) if p != previous.name]
    # Only hidden temporary files may remain, never anything under a target's name.
    assert all(p.startswith(".") and TEMP_MARK in p for p in others), others


# -- image sequences, GIF, stills ------------------------------------------------------------


def _read(path: Path) -> np.ndarray:
    import OpenImageIO as oiio

    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)
    inp = oiio.ImageInput.open(str(path), config)
    assert inp is not None, oiio.geterror()
    spec = inp.spec()
    data = inp.read_image("float" if spec.format == oiio.TypeDesc("half") else "uint8")
    inp.close()
    return data


@pytest.mark.parametrize("ext", [".png", ".tif"])
def test_lossless_sequence_round_trips_exactly(tmp_path, ext):
    src = frames(4, alpha=True)
    write_all(str(tmp_path / f"f_%03d{ext}"), src)
    assert sorted(os.listdir(tmp_path)) == [f"f_{i:03d}{ext}" for i in range(4)]
    for i, f in enumerate(src):
        assert np.array_equal(_read(tmp_path / f"f_{i:03d}{ext}"), f)


def test_directory_sequence_and_stale_frames(tmp_path):
    target = str(tmp_path / "shots") + "/"
    write_all(target, frames(6))
    names = sorted(os.listdir(tmp_path / "shots"))
    assert names == [f"frame_{i:04d}.png" for i in range(6)]
    write_all(target, frames(3))  # a shorter run replaces the whole sequence
    assert sorted(os.listdir(tmp_path / "shots")) == names[:3]


def test_jpeg_sequence_is_close_and_refuses_alpha(tmp_path):
    src = frames(2)
    write_all(str(tmp_path / "%02d.jpg"), src)
    assert np.mean(np.abs(_read(tmp_path / "00.jpg").astype(int) - src[0])) < 4
    with pytest.raises(OutputError, match="JPEG has no alpha"):
        open_sink(str(tmp_path / "%02d.jpeg"), width=W, height=H, alpha=True)


def test_exr_is_linear_half_float_premultiplied(tmp_path):
    src = frames(1, alpha=True)
    write_all(str(tmp_path / "%d.exr"), src)
    got = _read(tmp_path / "0.exr")
    srgb = src[0][..., :3] / 255.0
    linear = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
    alpha = src[0][..., 3:] / 255.0
    assert np.allclose(got[..., :3], linear * alpha, atol=2e-3)
    assert np.allclose(got[..., 3:], alpha)


def test_gif_frames_rate_and_loop(tmp_path):
    target = tmp_path / "anim.gif"
    write_all(target, frames(25))
    info = probe(target)
    assert info["codec"] == "gif"
    assert info["frames"] == 25
    assert info["fps"] == 25
    assert info["size"] == (W, H)
    assert info["duration"] == pytest.approx(1.0, abs=0.02)


def _gif_colour_tables(data: bytes) -> tuple[bool, int, int]:
    """(has a global colour table, number of images, number of local colour tables) of a GIF,
    read by walking its blocks (GIF89a, §18–§23)."""
    assert data[:6] in (b"GIF87a", b"GIF89a")
    flags = data[10]
    pos = 13 + (3 * 2 ** ((flags & 7) + 1) if flags & 0x80 else 0)
    images = local = 0

    def skip_sub_blocks(p: int) -> int:
        while data[p]:
            p += data[p] + 1
        return p + 1

    while data[pos] != 0x3B:  # trailer
        if data[pos] == 0x21:  # extension: label, then sub-blocks
            pos = skip_sub_blocks(pos + 2)
        elif data[pos] == 0x2C:  # image descriptor
            images += 1
            packed = data[pos + 9]
            pos += 10
            if packed & 0x80:
                local += 1
                pos += 3 * 2 ** ((packed & 7) + 1)
            pos = skip_sub_blocks(pos + 1)  # LZW minimum code size, then the data
        else:
            raise AssertionError(f"unexpected GIF block {data[pos]:#x} at {pos}")
    return bool(flags & 0x80), images, local


def _gif_frames(path: Path, fmt: str = "rgb24") -> np.ndarray:
    import av

    with av.open(str(path)) as c:
        return np.stack([f.to_ndarray(format=fmt) for f in c.decode(video=0)])


def test_gif_uses_one_palette_for_the_whole_clip(tmp_path):
    # Colours that only appear late in the clip must be in the one palette: the first frames
    # are red ramps, the last blue ones.
    src = []
    ramp = np.linspace(0, 255, W).astype(np.uint8)
    for i in range(12):
        f = np.zeros((H, W, 3), np.uint8)
        f[..., 0 if i < 6 else 2] = ramp
        f[:, :, 1] = 40
        src.append(f)
    target = tmp_path / "clip.gif"
    write_all(target, src)
    has_global, images, local = _gif_colour_tables(target.read_bytes())
    assert has_global and images == 12
    assert local == 0, f"{local} frames carry a palette of their own"
    got = _gif_frames(target)
    assert got.shape == (12, H, W, 3)
    err = np.abs(got.astype(int) - np.stack(src))
    # 64 + 64 ramp colours (and the green) fit a 256-colour palette: nearly exact.
    assert err.max() <= 4, err.max()


def test_gif_transparency_is_one_bit(tmp_path):
    src = frames(3, alpha=True)  # left half opaque, right half clear
    target = tmp_path / "clear.gif"
    write_all(target, src)
    got = _gif_frames(target, "rgba")
    assert got.shape == (3, H, W, 4)
    assert np.all(got[:, :, : W // 2, 3] == 255)
    assert np.all(got[:, :, W // 2:, 3] == 0)
    opaque = got[:, :, : W // 2, :3].astype(int) - np.stack(src)[:, :, : W // 2, :3]
    # Several thousand colours of the 2-D ramps share 255 entries: a few levels off.
    assert np.abs(opaque).mean() < 6


def test_gif_leaves_no_buffer_file_behind(tmp_path):
    # The frames wait for the palette in an unnamed file beside the target.
    sink = open_sink(tmp_path / "a.gif", fps=25, width=W, height=H)
    for f in frames(5):
        sink.write(f)
    assert [p.name for p in tmp_path.iterdir() if not p.name.startswith(".")] == []
    sink.close()
    assert [p.name for p in tmp_path.iterdir()] == ["a.gif"]
    sink = open_sink(tmp_path / "b.gif", fps=25, width=W, height=H)
    sink.write(frames(1)[0])
    sink.abort()
    assert [p.name for p in tmp_path.iterdir()] == ["a.gif"]


def test_write_still_png_and_jpeg(tmp_path):
    f = frames(1, alpha=True)[0]
    out = write_still(f, tmp_path / "still.png")
    assert np.array_equal(_read(out), f)
    write_still(f, tmp_path / "still.jpg")  # JPEG keeps the picture, drops transparency
    assert _read(tmp_path / "still.jpg").shape == (H, W, 3)
    assert sorted(os.listdir(tmp_path)) == ["still.jpg", "still.png"]
    with pytest.raises(OutputError, match="still.bmp"):
        write_still(f, tmp_path / "still.bmp")


# -- streams -------------------------------------------------------------------------------


def test_y4m_stream_layout(tmp_path):
    buf = io.BytesIO()
    src = frames(7)
    write_all("-", src, stdout=buf)
    data = buf.getvalue()
    header, rest = data.split(b"\n", 1)
    assert header.startswith(b"YUV4MPEG2 W64 H48 F25:1 ")
    frame_bytes = len(b"FRAME\n") + W * H * 3 // 2
    assert len(rest) == 7 * frame_bytes
    assert rest[:6] == b"FRAME\n"
    (tmp_path / "s.y4m").write_bytes(data)
    info = probe(tmp_path / "s.y4m")
    assert (info["frames"], info["fps"], info["size"]) == (7, 25, (W, H))
    assert np.mean(np.abs(decode_rgb(tmp_path / "s.y4m")[0].astype(int) - src[0])) < 6


@pytest.mark.skipif(not FFMPEG, reason="needs ffmpeg (apt-get install ffmpeg)")
def test_y4m_plays_through_ffmpeg_from_a_pipe():
    code = textwrap.dedent(
        """
        import numpy as np
        from signtrans.output import open_sink
        with open_sink("-", fps=25, width=64, height=48) as s:
            for i in range(40):
                s.write(np.full((48, 64, 3), i, np.uint8))
        """
    )
    producer = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                                cwd=Path(__file__).resolve().parents[1])
    consumer = subprocess.run(
        [FFMPEG, "-hide_banner", "-nostats", "-i", "-", "-f", "null", "-"],
        stdin=producer.stdout, capture_output=True, text=True,
    )
    producer.stdout.close()
    assert producer.wait() == 0
    assert consumer.returncode == 0, consumer.stderr
    assert "frame=   40" in consumer.stderr or "frame=40" in consumer.stderr.replace(" ", "")


def test_matroska_stream(tmp_path):
    buf = io.BytesIO()
    write_all("-", frames(12), stdout=buf, stream_format="matroska")
    (tmp_path / "s.mkv").write_bytes(buf.getvalue())
    info = probe(tmp_path / "s.mkv")
    assert (info["codec"], info["frames"], info["size"]) == ("h264", 12, (W, H))


def test_y4m_refuses_alpha():
    with pytest.raises(OutputError, match="matroska"):
        open_sink("-", fps=25, width=W, height=H, alpha=True, stdout=io.BytesIO())


# -- errors --------------------------------------------------------------------------------


def test_unknown_extension_and_bad_places(tmp_path):
    with pytest.raises(OutputError, match=r"out\.avi"):
        open_sink(tmp_path / "out.avi", fps=25, width=W, height=H)
    with pytest.raises(OutputError, match="does not exist"):
        open_sink(tmp_path / "missing" / "out.mp4", fps=25, width=W, height=H)
    (tmp_path / "file").write_text("x")
    with pytest.raises(OutputError, match="not a directory"):
        open_sink(tmp_path / "file" / "out.gif", fps=25, width=W, height=H)
    with pytest.raises(OutputError, match="%04d"):
        output_kind(tmp_path / "single.png")
    with pytest.raises(OutputError, match="frame rate"):
        open_sink(tmp_path / "out.mp4", fps=0, width=W, height=H)


def test_wrong_frames_are_refused_and_the_sink_stays_usable(tmp_path):
    with open_sink(tmp_path / "a.mkv", fps=25, width=W, height=H) as s:
        with pytest.raises(OutputError, match="32x48"):
            s.write(np.zeros((48, 32, 3), np.uint8))
        with pytest.raises(OutputError, match="uint8"):
            s.write(np.zeros((H, W, 3), np.float32))
        s.write(frames(1)[0])
    assert probe(tmp_path / "a.mkv")["frames"] == 1


def test_empty_video_is_an_error_not_a_broken_file(tmp_path):
    with pytest.raises(OutputError, match="no frames"):
        with open_sink(tmp_path / "empty.mp4", fps=25, width=W, height=H):
            pass
    assert os.listdir(tmp_path) == []


@given(st.floats(0.01, 1000.0))
def test_frame_rate_is_an_exact_fraction_near_the_request(fps):
    from signtrans.output.sink import frame_rate

    rate = frame_rate(fps, "x")
    assert isinstance(rate, Fraction) and rate.denominator <= 1001
    assert abs(float(rate) - fps) <= max(1e-3 * fps, 1e-3)


@given(st.text(max_size=30))
def test_output_kind_never_fails_with_anything_but_output_error(name):
    try:
        kind = output_kind(name.replace("\x00", ""))
    except OutputError:
        return
    assert kind in ("stream", "video", "gif", "images")


def test_an_existing_directory_needs_a_trailing_slash(tmp_path):
    from signtrans.output import output_kind

    with pytest.raises(OutputError, match="existing directory; end the path with '/'"):
        output_kind(str(tmp_path))
    assert output_kind(str(tmp_path) + "/") == "images"


@pytest.mark.parametrize("name", ["100%_%04d.png", "%n%04d.png", "%04d_%04d.png"])
def test_a_sequence_pattern_has_exactly_one_number(tmp_path, name):
    from signtrans.output import output_kind

    with pytest.raises(OutputError, match="one frame number conversion"):
        output_kind(str(tmp_path / name))
    assert output_kind(str(tmp_path / "100%%_%04d.png")) == "images"


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
def test_a_full_stdout_is_an_output_error():
    from signtrans.output import open_sink

    full = open("/dev/full", "wb")  # noqa: SIM115 - closed below, whatever its buffer holds
    sink = open_sink("-", fps=25, width=16, height=16, stdout=full)
    with pytest.raises(OutputError, match="cannot write the stream"):
        with sink:
            sink.write(np.zeros((16, 16, 3), np.uint8))
    try:
        full.close()
    except OSError:
        pass  # the unwritable buffer is flushed once more on close


def test_a_sequence_whose_frame_name_is_a_directory_fails_cleanly(tmp_path):
    from signtrans.output import open_sink

    (tmp_path / "f_0001.png").mkdir()
    sink = open_sink(str(tmp_path / "f_%04d.png"), fps=5, width=8, height=8)
    with pytest.raises(OutputError, match="is a directory"):
        with sink:
            for _ in range(3):
                sink.write(np.zeros((8, 8, 3), np.uint8))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f_0001.png"]


def test_a_reader_that_went_away_stays_a_broken_pipe():
    """The CLI reports a closed pipe in its own words; the sink must not turn it into a
    'cannot finish writing' OutputError (which printed two Error lines)."""
    from signtrans.output import open_sink

    class GoneReader(io.RawIOBase):
        def writable(self):
            return True

        def write(self, data):
            raise BrokenPipeError(32, "Broken pipe")

    sink = open_sink("-", fps=5, width=16, height=16, stdout=GoneReader())
    with pytest.raises(BrokenPipeError):
        with sink:
            sink.write(np.zeros((16, 16, 3), np.uint8))


# -- output paths: long names, a sequence's folder ------------------------------------------


@pytest.mark.parametrize("ext", [".mp4", ".gif", ".webm"])
def test_a_244_character_name_is_written(tmp_path, ext):
    # The temporary name added 18 characters: 244 + 18 > 255, "File name too long" at the end.
    name = "a" * (244 - len(ext)) + ext
    write_all(tmp_path / name, frames(3))
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]


def test_a_244_character_still_and_frame_name_are_written(tmp_path):
    still = "s" * 240 + ".png"
    write_still(frames(1)[0], tmp_path / still)
    seq = tmp_path / "seq"
    write_all(str(seq / ("f" * 236 + "%04d.png")), frames(2))
    assert {p.name for p in tmp_path.iterdir()} == {still, "seq"}
    assert sorted(len(p.name) for p in seq.iterdir()) == [244, 244]


def test_a_name_too_long_for_the_file_system_is_refused_when_opening(tmp_path):
    with pytest.raises(OutputError, match="file name is too long"):
        open_sink(tmp_path / ("a" * 256 + ".mp4"), fps=25, width=W, height=H)
    with pytest.raises(OutputError, match="file name is too long"):
        open_sink(str(tmp_path / ("a" * 250 + "%04d.png")), fps=25, width=W, height=H)
    assert list(tmp_path.iterdir()) == []


def test_a_sequence_pattern_creates_its_folder(tmp_path):
    target = tmp_path / "frames" / "%04d.png"
    write_all(str(target), frames(2, alpha=True))
    assert sorted(p.name for p in (tmp_path / "frames").iterdir()) == ["0000.png", "0001.png"]


def test_an_aborted_sequence_removes_the_folder_it_made_and_nothing_else(tmp_path):
    with pytest.raises(RuntimeError):
        with open_sink(str(tmp_path / "new" / "%04d.png"), fps=25, width=W, height=H) as s:
            s.write(frames(1)[0])
            raise RuntimeError("interrupted")
    assert list(tmp_path.iterdir()) == []
    (tmp_path / "old").mkdir()
    (tmp_path / "old" / "keep.txt").write_text("x")
    with pytest.raises(RuntimeError):
        with open_sink(str(tmp_path / "old" / "%04d.png"), fps=25, width=W, height=H) as s:
            s.write(frames(1)[0])
            raise RuntimeError("interrupted")
    assert [p.name for p in (tmp_path / "old").iterdir()] == ["keep.txt"]


def test_a_sequence_folder_is_made_only_one_level_deep(tmp_path):
    with pytest.raises(OutputError, match="does not exist"):
        open_sink(str(tmp_path / "no" / "frames" / "%04d.png"), fps=25, width=W, height=H)
    with pytest.raises(OutputError, match="does not exist"):
        open_sink(tmp_path / "no" / "a.mp4", fps=25, width=W, height=H)  # a single file: never
    assert list(tmp_path.iterdir()) == []
