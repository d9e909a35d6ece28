"""Batch runner behaviour that the end-to-end tests do not reach."""

from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

import pytest


def _children(pid: int) -> list[int]:
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            # the ppid is the 2nd field after the parenthesised command name
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(entry.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.slow
@pytest.mark.gl
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")
def test_workers_exit_when_the_batch_process_is_killed(signtrans_exe, tmp_path):
    texts = tmp_path / "texts.txt"
    texts.write_text("\n".join(["Dobrý den, jak se máš?"] * 40) + "\n", encoding="utf-8")
    cmd = signtrans_exe + ["batch", str(texts), "-o", str(tmp_path / "out"), "-j", "2",
                           "--size", "64x36", "--fps", "5", "--samples", "0", "--no-shadows"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        workers: list[int] = []
        while time.monotonic() < deadline and len(workers) < 2:
            workers = [c for c in _children(p.pid) if "spawn_main" in
                       Path(f"/proc/{c}/cmdline").read_bytes().decode(errors="replace")]
            time.sleep(0.1)
        assert workers, "the batch started no worker processes"
        os.kill(p.pid, signal.SIGKILL)  # only the parent: the workers are orphaned
        p.wait()
        deadline = time.monotonic() + 15
        while time.monotonic() < deadline and any(_alive(w) for w in workers):
            time.sleep(0.1)
        assert not any(_alive(w) for w in workers), "orphaned workers kept running"
    finally:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def test_lines_are_numbered_as_an_editor_counts_them(tmp_path):
    from signtrans.batch import collect_jobs

    texts = tmp_path / "t.txt"
    texts.write_bytes("Ahoj\x0cPraha\r\n\nBrno\u2028Praha\n".encode())
    jobs = collect_jobs([str(texts)], str(tmp_path / "out"))
    assert [(j.input.rsplit(":", 1)[1], j.text) for j in jobs] == [
        ("1", "Ahoj\x0cPraha"), ("3", "Brno\u2028Praha")]
    assert jobs[1].output.endswith("t-0003.mp4")


@pytest.mark.gl
def test_rerun_with_subtitles_writes_them_and_subtitles_follow_the_video(tmp_path, capsys):
    from signtrans import cli

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n", encoding="utf-8")
    out = tmp_path / "out"
    small = ["--size", "32x18", "--fps", "4", "--samples", "0", "--no-shadows", "-q"]
    assert cli.main(["batch", str(texts), "-o", str(out), *small]) == 0
    assert not (out / "t-0001.srt").exists()
    assert cli.main(["batch", str(texts), "-o", str(out), "--subtitles", "srt", *small]) == 0
    assert "Ahoj" in (out / "t-0001.srt").read_text(encoding="utf-8")
    capsys.readouterr()
