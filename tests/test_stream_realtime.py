"""Live streams (``-o -``): real-time pacing repeats the last frame instead of stalling a
player, every frame otherwise; the stream's default size."""

from __future__ import annotations

import io
import os

import numpy as np
import pytest

from signtrans.pipeline import RealTimePacer, RenderSettings, _wants_realtime

W, H = 32, 24


def test_pacer_says_a_frame_is_late_once_its_time_has_passed():
    now = [10.0]
    pacer = RealTimePacer(25.0, clock=lambda: now[0])
    assert not pacer.late(0) and not pacer.late(5)  # nothing sent yet: nothing is late
    pacer.start()
    now[0] = 10.1  # 0.1 s after the first frame: frames 0..2 are due, 3 (0.12 s) is not
    assert pacer.late(2)
    assert not pacer.late(3)


def test_realtime_by_default_only_for_pipes(tmp_path):
    r, w = os.pipe()
    try:
        with os.fdopen(w, "wb", closefd=False) as pipe:
            assert _wants_realtime(None, pipe)
            assert not _wants_realtime(False, pipe)
    finally:
        os.close(r)
        os.close(w)
    with open(tmp_path / "x.y4m", "wb") as f:  # -o - > x.y4m: every frame
        assert not _wants_realtime(None, f)
        assert _wants_realtime(True, f)
    assert not _wants_realtime(None, io.BytesIO())


def _y4m_frames(data: bytes, w: int, h: int) -> np.ndarray:
    header, rest = data.split(b"\n", 1)
    assert header.startswith(b"YUV4MPEG2")
    size = len(b"FRAME\n") + w * h * 3 // 2
    assert len(rest) % size == 0
    return np.frombuffer(rest, np.uint8).reshape(-1, size)[:, 6:]


@pytest.fixture(scope="module")
def pipe_and_timeline():
    from signtrans.pipeline import Pipeline

    p = Pipeline()
    tl = p.timeline(p.plan("ahoj"))
    yield p, tl
    p.close()


@pytest.mark.gl
def test_a_slow_render_repeats_frames_and_keeps_the_frame_count(pipe_and_timeline):
    p, tl = pipe_and_timeline
    settings = RenderSettings(width=W, height=H, samples=0, shadows=False, realtime=True)
    now = [0.0]

    def slow_clock():  # every look at the clock finds 0.1 s gone: 2.5 frames per frame
        now[0] += 0.1
        return now[0]

    p.clock = slow_clock
    out = io.BytesIO()
    result = p.render_timeline(tl, "-", settings, stdout=out)
    frames = _y4m_frames(out.getvalue(), W, H)
    n = tl.frame_count(settings.fps)
    assert len(frames) == result.frames == n
    assert 0 < result.repeated < n
    rendered = 1 + np.count_nonzero(np.any(frames[1:] != frames[:-1], axis=1))
    assert rendered <= n - result.repeated  # repeated frames are byte-for-byte the last one

    p.clock = lambda: 0.0  # a fast machine: nothing is late, every frame is rendered
    fast = io.BytesIO()
    assert p.render_timeline(tl, "-", settings, stdout=fast).repeated == 0
    every = _y4m_frames(fast.getvalue(), W, H)
    assert len(every) == n
    assert np.count_nonzero(np.any(every[1:] != every[:-1], axis=1)) > rendered


@pytest.mark.gl
def test_every_frame_is_rendered_without_realtime(pipe_and_timeline):
    p, tl = pipe_and_timeline
    settings = RenderSettings(width=W, height=H, samples=0, shadows=False, realtime=False)
    now = [0.0]

    def slow_clock():
        now[0] += 1.0
        return now[0]

    p.clock = slow_clock
    out = io.BytesIO()
    assert p.render_timeline(tl, "-", settings, stdout=out).repeated == 0


def test_the_stream_default_size_is_smaller_and_said_in_help(capsys):
    from signtrans import cli

    args = cli._main_parser().parse_args(["ahoj", "-o", "-"])
    s = cli._settings(args, "-")
    assert (s.width, s.height) == (640, 360)
    assert s.realtime is None
    s = cli._settings(args, "out.mp4")
    assert (s.width, s.height) == (1280, 720)
    args = cli._main_parser().parse_args(["ahoj", "-o", "-", "--size", "320x180", "--every-frame"])
    s = cli._settings(args, "-")
    assert (s.width, s.height) == (320, 180) and s.realtime is False
    help_text = cli._main_parser().format_help()
    assert "640x360" in help_text and "--every-frame" in help_text


def test_every_frame_is_refused_for_a_file():
    from signtrans import cli
    from signtrans.errors import OptionError

    args = cli._main_parser().parse_args(["ahoj", "-o", "a.mp4", "--every-frame"])
    with pytest.raises(OptionError, match="--every-frame"):
        cli._settings(args, "a.mp4")


@pytest.mark.gl
@pytest.mark.slow  # two processes, a render at the stream's default size
def test_a_piped_stream_has_the_default_size_and_every_frame_time(signtrans_exe):
    import json
    import shutil
    import subprocess

    ffprobe = shutil.which("ffprobe")
    if ffprobe is None:
        pytest.skip("ffprobe not installed (apt-get install ffmpeg)")
    doc = json.loads(subprocess.run(signtrans_exe + ["--json", "Ahoj"], check=True,
                                    capture_output=True, text=True).stdout)
    expected = int(doc["duration"] * 25 + 1e-9) + 1
    p1 = subprocess.Popen(signtrans_exe + ["-q", "Ahoj", "-o", "-"], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE)
    p2 = subprocess.run([ffprobe, "-v", "error", "-count_frames", "-show_entries",
                         "stream=width,height,nb_read_frames", "-of", "json", "-"],
                        stdin=p1.stdout, capture_output=True, text=True)
    p1.stdout.close()
    assert p1.wait() == 0, p1.stderr.read().decode()
    info = json.loads(p2.stdout)["streams"][0]
    assert (info["width"], info["height"]) == (640, 360)
    # Late frames are repeated, never dropped: the stream keeps the timeline's length.
    assert int(info["nb_read_frames"]) == expected
