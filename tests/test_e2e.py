"""End to end: the installed console script in a subprocess, outputs read back by ffprobe."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

pytestmark = [pytest.mark.gl]


def ffprobe(path) -> dict:
    exe = shutil.which("ffprobe")
    if exe is None:
        pytest.skip("ffprobe not installed (apt-get install ffmpeg)")
    out = subprocess.run(
        [exe, "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
         "stream=width,height,r_frame_rate,nb_read_frames,codec_name,pix_fmt", "-of", "json",
         str(path)],
        check=True, capture_output=True, text=True,
    ).stdout
    return json.loads(out)["streams"][0]


def expected_frames(exe, text, fps=25, extra=()) -> int:
    doc = json.loads(subprocess.run(exe + ["--json", *extra, text], check=True,
                                    capture_output=True, text=True).stdout)
    return int(doc["duration"] * fps + 1e-9) + 1


@pytest.mark.slow
def test_video_has_the_frames_the_timeline_implies(signtrans_exe, tmp_path):
    out = tmp_path / "out.mp4"
    r = subprocess.run(signtrans_exe + ["Jedu do Jihlavy", "-o", str(out)], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    info = ffprobe(out)
    assert (info["width"], info["height"]) == (1280, 720)
    assert info["codec_name"] == "h264" and info["pix_fmt"] == "yuv420p"
    assert info["r_frame_rate"] == "25/1"
    assert int(info["nb_read_frames"]) == expected_frames(signtrans_exe, "Jedu do Jihlavy")
    assert [p.name for p in tmp_path.iterdir()] == ["out.mp4"]  # no temp files left


def test_small_video_and_gloss_on_real_text(signtrans_exe, tmp_path, corpus_path):
    # The shortest real sentence of the corpus keeps this fast (a long one is the slow test's).
    texts = [line[9:] for line in corpus_path.read_text(encoding="utf-8").splitlines()
             if line.startswith("# text = ")]
    text = min((t for t in texts if len(t.split()) >= 3), key=len)
    out = tmp_path / "s.mp4"
    args = ["--size", "160x96", "--fps", "10", "--samples", "0"]
    r = subprocess.run(signtrans_exe + [text, "-o", str(out), *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    info = ffprobe(out)
    assert (info["width"], info["height"]) == (160, 96)
    assert int(info["nb_read_frames"]) == expected_frames(signtrans_exe, text, fps=10)


def test_stdout_stream_plays_through_ffmpeg(signtrans_exe):
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        pytest.skip("ffmpeg not installed")
    p1 = subprocess.Popen(signtrans_exe + ["Ahoj", "-o", "-", "--size", "128x72", "--samples", "0"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p2 = subprocess.run([ffmpeg, "-v", "error", "-i", "-", "-f", "null", "-"], stdin=p1.stdout,
                        capture_output=True, text=True)
    p1.stdout.close()
    assert p1.wait() == 0, p1.stderr.read().decode()
    assert p2.returncode == 0, p2.stderr


def _batch_lines(n: int, bad_at: int | None = None) -> str:
    # Distinct lines: identical ones would share one output.
    words = ["Ahoj", "Dobrý den", "Děkuji", "Jedu do Jihlavy", "Praha", "Brno", "Máma a táta"]
    lines = [f"{words[i % len(words)]} {i}" if i >= len(words) else words[i] for i in range(n)]
    if bad_at is not None:
        lines[bad_at] = "😀 ☃ 🎉"
    return "\n".join(lines) + "\n"


SMALL = ["--size", "64x36", "--fps", "8", "--samples", "0", "--no-shadows", "--format", "mp4"]


@pytest.mark.slow
def test_batch_with_a_bad_line(signtrans_exe, tmp_path):
    texts = tmp_path / "texts.txt"
    texts.write_text(_batch_lines(20, bad_at=6), encoding="utf-8")
    out = tmp_path / "videos"
    r = subprocess.run(signtrans_exe + ["batch", str(texts), "-o", str(out), "-j", "2", *SMALL],
                       capture_output=True, text=True)
    assert r.returncode == 1, r.stderr
    recs = [json.loads(x) for x in (out / "manifest.jsonl").read_text().splitlines()]
    assert len(recs) == 20
    failed = [r for r in recs if r["status"] == "failed"]
    assert [f["input"] for f in failed] == [f"{texts}:7"]
    assert "nothing to sign" in failed[0]["error"]
    done = [r for r in recs if r["status"] == "finished"]
    assert len(done) == 19 and all(os.path.exists(r["output"]) and r["duration"] > 0 for r in done)
    assert not os.path.exists(failed[0]["output"])


@pytest.mark.slow
def test_batch_killed_midway_resumes(signtrans_exe, tmp_path):
    texts = tmp_path / "texts.txt"
    texts.write_text(_batch_lines(8), encoding="utf-8")
    out = tmp_path / "videos"
    cmd = signtrans_exe + ["batch", str(texts), "-o", str(out), "-j", "1", *SMALL]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         start_new_session=True)
    manifest = out / "manifest.jsonl"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if manifest.exists() and manifest.read_text().count('"finished"') >= 2:
            break
        time.sleep(0.05)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    first = {json.loads(x)["output"] for x in manifest.read_text().splitlines()
             if json.loads(x)["status"] == "finished"}
    assert 2 <= len(first) < 8
    mtimes = {f: os.stat(f).st_mtime_ns for f in first}
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    recs = [json.loads(x) for x in manifest.read_text().splitlines()]
    second = recs[-8:]
    assert {r["output"] for r in second if r["status"] == "skipped"} >= first
    assert all(r["status"] in ("finished", "skipped") for r in second)
    assert {os.stat(f).st_mtime_ns for f in first} == set(mtimes.values())
    videos = sorted(p.name for p in out.iterdir() if p.suffix == ".mp4")
    assert len(videos) == 8


def test_python_dash_m(tmp_path):
    r = subprocess.run([sys.executable, "-m", "signtrans", "--version"], capture_output=True,
                       text=True)
    assert r.returncode == 0 and r.stdout.startswith("signtrans")
