"""Batch runner behaviour that the end-to-end tests do not reach."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import pytest

SMALL = ["--size", "32x18", "--fps", "4", "--samples", "0", "--no-shadows", "-q"]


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
    texts.write_text("".join(f"Dobrý den, jak se máš? {i}\n" for i in range(40)), encoding="utf-8")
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
    assert re.fullmatch(r"t-brno-praha-[0-9a-f]{10}\.mp4", Path(jobs[1].output).name)


def _names(tmp_path, text: str, **kw) -> dict[str, str]:
    from signtrans.batch import collect_jobs

    texts = tmp_path / "texts.txt"
    texts.write_text(text, encoding="utf-8")
    return {j.text: Path(j.output).name for j in collect_jobs([str(texts)], str(tmp_path / "o"),
                                                               **kw)}


def test_output_names_follow_the_text_not_the_line_number(tmp_path):
    before = _names(tmp_path, "Dobrý den, jak se máš?\nPraha\nBrno\n")
    after = _names(tmp_path, "Nový řádek\nDobrý den, jak se máš?\nPraha je krásná\nBrno\n")
    assert re.fullmatch(r"texts-dobry-den-jak-se-mas-[0-9a-f]{10}\.mp4",
                        before["Dobrý den, jak se máš?"])
    # an inserted line leaves the names of the others alone ...
    assert after["Dobrý den, jak se máš?"] == before["Dobrý den, jak se máš?"]
    assert after["Brno"] == before["Brno"]
    # ... and a changed line gets a name of its own, so its old video is never served for it
    assert after["Praha je krásná"] not in before.values()


def test_output_names_and_keys_follow_the_settings(tmp_path):
    from signtrans.batch import collect_jobs
    from signtrans.pipeline import RenderSettings, TranslateOptions

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n", encoding="utf-8")

    def job(**kw):
        return collect_jobs([str(texts)], str(tmp_path / "o"), **kw)[0]

    base = job()
    assert job(settings=RenderSettings(background="#D9DDE3", camera="FRONT")) == base
    for other in (job(settings=RenderSettings(width=640, height=360)),
                  job(options=TranslateOptions(speed=1.5)), job(ext="webm"),
                  job(options=TranslateOptions(mouthing=False))):
        assert other.output != base.output and other.key != base.key
    # Per file, the name is the file's; a changed setting changes the key, not the name.
    per_file = job(per_file=True)
    slower = job(per_file=True, options=TranslateOptions(speed=0.5))
    assert Path(per_file.output).name == Path(slower.output).name == "t.mp4"
    assert per_file.key != slower.key


def test_a_lexicon_edit_changes_the_key_but_not_the_name(tmp_path):
    import shutil

    from signtrans import paths
    from signtrans.batch import collect_jobs

    lexicon = tmp_path / "lexicon"
    shutil.copytree(paths.default_lexicon_dir(), lexicon)
    texts = tmp_path / "t.txt"
    texts.write_text("Hlava\n", encoding="utf-8")
    before = collect_jobs([str(texts)], str(tmp_path / "o"), lexicon_dir=lexicon)[0]
    sign = lexicon / "signs" / "HLAVA.xml"
    xml = sign.read_text(encoding="utf-8")
    assert 'time="300"' in xml
    sign.write_text(xml.replace('time="300"', 'time="320"', 1), encoding="utf-8")
    after = collect_jobs([str(texts)], str(tmp_path / "o"), lexicon_dir=lexicon)[0]
    assert after.output == before.output and after.key != before.key


def test_identical_lines_share_one_output(tmp_path):
    from signtrans.batch import collect_jobs

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\nPraha\nAhoj\n", encoding="utf-8")
    jobs = collect_jobs([str(texts)], str(tmp_path / "o"))
    assert [(j.input, j.duplicates) for j in jobs] == [(f"{texts}:1", (f"{texts}:3",)),
                                                       (f"{texts}:2", ())]


def test_line_without_letters_is_named_by_its_hash(tmp_path):
    names = _names(tmp_path, "😀 🎉\n")
    assert re.fullmatch(r"texts-[0-9a-f]{10}\.mp4", names["😀 🎉"])


def test_batch_help_has_no_stream_format(capsys):
    from signtrans import cli

    assert cli.main(["batch", "--help"]) == 0
    out = capsys.readouterr().out
    assert "--stream-format" not in out and "--subtitles" in out


def test_manifest_that_is_a_symlink_is_refused_and_its_target_untouched(tmp_path, capsys):
    from signtrans import cli

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n", encoding="utf-8")
    out = tmp_path / "out"
    out.mkdir()
    victim = tmp_path / "victim.txt"
    victim.write_text("someone else's file\n", encoding="utf-8")
    (out / "manifest.jsonl").symlink_to(victim)
    code = cli.main(["batch", str(texts), "-o", str(out), *SMALL])
    err = capsys.readouterr().err
    assert code == 1
    assert err.count("Error:") == 1 and "symbolic link" in err and "Traceback" not in err
    assert victim.read_text(encoding="utf-8") == "someone else's file\n"
    assert (out / "manifest.jsonl").is_symlink()
    assert sorted(p.name for p in out.iterdir()) == ["manifest.jsonl"]  # nothing rendered


def test_manifest_cut_short_by_a_kill_is_read_and_continued_on_a_new_line(tmp_path):
    from signtrans.batch import Manifest

    path = tmp_path / "manifest.jsonl"
    whole = {"key": "k1", "status": "finished", "output": "a.mp4", "bytes": 3}
    path.write_text(json.dumps(whole) + "\n"
                    + '{"input": "t.txt:1", "output": "t-0001.mp4", "status": "done"}\n'  # old
                    + '{"key": "k2", "status": "fini', encoding="utf-8")  # cut short
    m = Manifest(path)
    try:
        assert m.latest == {"k1": whole}
        m.append({"key": "k3", "status": "failed"})
    finally:
        m.close()
    lines = path.read_text(encoding="utf-8").splitlines()
    assert json.loads(lines[-1]) == {"key": "k3", "status": "failed"}
    assert lines[-2] == '{"key": "k2", "status": "fini'


def test_two_batches_on_one_manifest_are_refused(tmp_path):
    from signtrans.batch import Manifest
    from signtrans.errors import OutputError

    first = Manifest(tmp_path / "manifest.jsonl")
    try:
        with pytest.raises(OutputError, match="another batch is using this manifest"):
            Manifest(tmp_path / "manifest.jsonl")
    finally:
        first.close()
    Manifest(tmp_path / "manifest.jsonl").close()  # free again once the first ended


def _manifest(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "manifest.jsonl").read_text().splitlines()]


@pytest.mark.gl
def test_rerun_redoes_a_changed_line_and_skips_the_others_when_a_line_is_inserted(
        tmp_path, capsys):
    from signtrans import cli

    texts = tmp_path / "t.txt"
    out = tmp_path / "out"
    texts.write_text("Ahoj\nPraha\n", encoding="utf-8")
    small = SMALL[:-1]  # with the summary line
    assert cli.main(["batch", str(texts), "-o", str(out), *small]) == 0
    first = {r["input"].rsplit(":", 1)[1]: r for r in _manifest(out)}
    kept = first["1"]["output"]
    mtime = os.stat(kept).st_mtime_ns
    capsys.readouterr()
    # a line inserted above, and "Praha" changed
    texts.write_text("Brno\nAhoj\nPrahy\n", encoding="utf-8")
    assert cli.main(["batch", str(texts), "-o", str(out), *small]) == 0
    err = capsys.readouterr().err
    second = {r["input"].rsplit(":", 1)[1]: r for r in _manifest(out)[2:]}
    assert {n: r["status"] for n, r in second.items()} == {
        "1": "finished", "2": "skipped", "3": "finished"}
    assert second["2"]["output"] == kept and os.stat(kept).st_mtime_ns == mtime
    assert second["3"]["output"] != first["2"]["output"]
    assert second["3"]["text_hash"] != first["2"]["text_hash"]
    # the summary counts in the manifest's words
    assert "2 finished, 1 skipped, 0 failed, 0 interrupted" in err
    # the removed line's video stays (documented): nothing is deleted behind the user's back
    assert os.path.exists(first["2"]["output"])


@pytest.mark.gl
def test_a_symlink_at_an_output_name_is_not_done(tmp_path, capsys):
    from signtrans import cli

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n", encoding="utf-8")
    out = tmp_path / "out"
    assert cli.main(["batch", str(texts), "-o", str(out), *SMALL]) == 0
    video = Path(_manifest(out)[0]["output"])
    # A link to a file of the very size the manifest recorded: only lstat tells it apart.
    elsewhere = tmp_path / "elsewhere.mp4"
    elsewhere.write_bytes(video.read_bytes())
    before = elsewhere.read_bytes()
    video.unlink()
    video.symlink_to(elsewhere)
    capsys.readouterr()
    assert cli.main(["batch", str(texts), "-o", str(out), *SMALL]) == 0
    assert _manifest(out)[-1]["status"] != "skipped"
    assert not video.is_symlink() and video.stat().st_size > 0
    assert elsewhere.read_bytes() == before  # the link was replaced, not written through
    capsys.readouterr()


@pytest.mark.gl
def test_rerun_with_subtitles_writes_them_and_subtitles_follow_the_video(tmp_path, capsys):
    from signtrans import cli

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n", encoding="utf-8")
    out = tmp_path / "out"
    assert cli.main(["batch", str(texts), "-o", str(out), *SMALL]) == 0
    video = Path(_manifest(out)[0]["output"])
    assert not video.with_suffix(".srt").exists()
    assert cli.main(["batch", str(texts), "-o", str(out), "--subtitles", "srt", *SMALL]) == 0
    assert "Ahoj" in video.with_suffix(".srt").read_text(encoding="utf-8")
    capsys.readouterr()


def _workers_of(pid: int) -> list[int]:
    return [c for c in _children(pid)
            if "spawn_main" in Path(f"/proc/{c}/cmdline").read_bytes().decode(errors="replace")]


@pytest.mark.slow
@pytest.mark.gl
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")
def test_ctrl_c_starts_no_new_item_and_ends_the_batch_at_once(signtrans_exe, tmp_path):
    texts = tmp_path / "t.txt"
    # Items of a few seconds each, so that two are in flight when Ctrl-C comes.
    texts.write_text("".join(f"Jedu do Jihlavy a pak domů {i}.\n" for i in range(12)),
                     encoding="utf-8")
    out = tmp_path / "out"
    manifest = out / "manifest.jsonl"
    cmd = signtrans_exe + ["batch", str(texts), "-o", str(out), "-j", "2", "--size", "160x96",
                           "--fps", "25", "--samples", "0", "--no-shadows"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while not (manifest.exists() and manifest.stat().st_size > 0):
            if p.poll() is not None or time.monotonic() > deadline:
                pytest.fail(f"no item finished: {p.communicate()[1]}")
            time.sleep(0.02)
        workers = _workers_of(p.pid)
        finished_before = manifest.read_text().count('"finished"')
        signalled = time.time()
        os.killpg(p.pid, signal.SIGINT)  # what Ctrl-C at a terminal does
        # The bar is 2 s; a generous limit for a loaded machine, still well below the 8-21 s
        # that a queued item used to take.
        err = p.communicate(timeout=5)[1]
    finally:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert p.returncode == 130, err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].startswith("Error: interrupted: ") and "in flight discarded" in lines[0]
    recs = _manifest(out)
    interrupted = [r for r in recs if r["status"] == "interrupted"]
    finished = [r for r in recs if r["status"] == "finished"]
    assert 1 <= len(interrupted) <= 2
    assert all(r["input"] in lines[0] for r in interrupted)
    # Only the items in flight at the signal were recorded after it; none was started.
    assert len(finished) + len(interrupted) <= finished_before + 2
    time.sleep(1.5)
    assert not any(_alive(w) for w in workers), "workers outlived the batch"
    videos = {str(v) for v in out.glob("*.mp4")}
    assert videos == {r["output"] for r in finished}
    # An item started after the signal would have been written seconds after it; one that was
    # finishing just as the signal came may be kept.
    late = [v for v in videos if os.stat(v).st_mtime > signalled + 0.5]
    assert not late, "an item was rendered after Ctrl-C"
    assert not [v for v in out.iterdir() if v.name.startswith(".")], "temporary files left"


@pytest.mark.slow
@pytest.mark.gl
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")
def test_a_killed_worker_costs_only_its_item_which_is_retried_in_a_fresh_worker(
        signtrans_exe, tmp_path):
    texts = tmp_path / "t.txt"
    texts.write_text("".join(f"Jedu do Jihlavy {i}.\n" for i in range(6)), encoding="utf-8")
    out = tmp_path / "out"
    cmd = signtrans_exe + ["batch", str(texts), "-o", str(out), "-j", "2", "--size", "64x36",
                           "--fps", "5", "--samples", "0", "--no-shadows"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        workers: list[int] = []
        while len(workers) < 2 and time.monotonic() < deadline and p.poll() is None:
            workers = _workers_of(p.pid)
            time.sleep(0.02)
        assert len(workers) == 2, p.communicate()[1]
        # Each worker is given its item as it starts, so the victim has one in hand.
        os.kill(workers[0], signal.SIGKILL)
        err = p.communicate(timeout=120)[1]
    finally:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert p.returncode == 0, err
    recs = _manifest(out)
    assert len(recs) == 6 and all(r["status"] == "finished" for r in recs), recs
    retried = [r for r in recs if r["attempts"] != 1]
    assert len(retried) == 1, recs
    assert retried[0]["attempts"] == 2
    assert retried[0]["retried_after"] == f"worker {workers[0]} killed by SIGKILL"
    assert retried[0]["worker"] not in workers  # a fresh worker, not the survivor
    assert "1 retried" in err
    assert len(list(out.glob("*.mp4"))) == 6
    assert not [v for v in out.iterdir() if v.name.startswith(".")], "temporary files left"


@pytest.mark.slow
@pytest.mark.gl
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")
def test_ctrl_c_while_workers_start_prints_one_line_and_no_traceback(signtrans_exe, tmp_path):
    texts = tmp_path / "t.txt"
    texts.write_text("".join(f"Ahoj {i}\n" for i in range(6)), encoding="utf-8")
    cmd = signtrans_exe + ["batch", str(texts), "-o", str(tmp_path / "out"), "-j", "2", *SMALL]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while len(_workers_of(p.pid)) < 2 and time.monotonic() < deadline and p.poll() is None:
            time.sleep(0.005)
        # 0.1 s on: the workers are past the interpreter's own start-up and still importing,
        # where a signal used to print their tracebacks.
        time.sleep(0.1)
        os.killpg(p.pid, signal.SIGINT)
        err = p.communicate(timeout=10)[1]
    finally:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert p.returncode == 130, err
    assert "Traceback" not in err and "Fatal" not in err, err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("Error: interrupted"), err


def test_a_line_repeated_many_times_is_one_job_and_one_readable_record(tmp_path):
    from signtrans.batch import MAX_LISTED_DUPLICATES, MAX_MANIFEST_LINE, _record, collect_jobs

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n" * 100_000, encoding="utf-8")
    (job,) = collect_jobs([str(texts)], str(tmp_path / "o"))
    assert len(job.duplicates) == 99_999
    rec = _record(job, "finished")
    assert len(rec["duplicates"]) == MAX_LISTED_DUPLICATES
    assert rec["more_duplicates"] == 99_999 - MAX_LISTED_DUPLICATES
    assert len(json.dumps(rec)) < MAX_MANIFEST_LINE


def _job(tmp_path, subtitles=True):
    from signtrans.batch import Job

    return Job(input="t.txt:1", text="Ahoj", output=str(tmp_path / "a.mp4"),
               subtitles=str(tmp_path / "a.vtt") if subtitles else None, key="k")


def test_an_item_that_ended_without_a_record_takes_away_only_the_files_it_put_in_place(tmp_path):
    """A stop between the rename that commits an item's video and its result reaching the
    batch left a video the manifest did not list (CI, stop 22): what that attempt put in
    place goes; what was there before it, and other files, stay."""
    from signtrans.batch import _outputs_identity, _remove_partials

    job = _job(tmp_path)
    Path(job.subtitles).write_text("old subtitles")  # there before the item was given out
    before = _outputs_identity(job)
    Path(job.output).write_bytes(b"new video")  # committed by the attempt
    (tmp_path / "other.mp4").write_bytes(b"another item")
    _remove_partials(job, before)
    assert not Path(job.output).exists()
    assert Path(job.subtitles).read_text() == "old subtitles"
    assert (tmp_path / "other.mp4").exists()

    # A file replaced by the attempt (a rename onto it) is a new file too.
    old = tmp_path / "old.vtt"
    old.write_text("x")
    before = _outputs_identity(job)
    os.replace(old, job.subtitles)
    _remove_partials(job, before)
    assert not Path(job.subtitles).exists()

    # Without ``before`` (a caller that cannot know) only temporaries are removed.
    Path(job.output).write_bytes(b"v")
    _remove_partials(job)
    assert Path(job.output).exists()


def test_an_interrupt_just_after_the_commit_leaves_no_unlisted_output(tmp_path, monkeypatch):
    from signtrans import batch
    from signtrans.pipeline import RenderSettings, TranslateOptions

    job = _job(tmp_path, subtitles=False)

    def committed_then_interrupted(j):
        Path(j.output).write_bytes(b"a finished video")
        raise KeyboardInterrupt

    monkeypatch.setattr(batch, "_init_worker", lambda *a: None)
    monkeypatch.setattr(batch, "_run_job", committed_then_interrupted)
    summary = batch.BatchSummary()
    manifest = tmp_path / "manifest.jsonl"
    with pytest.raises(KeyboardInterrupt):
        batch.run_batch([job], manifest=str(manifest), settings=RenderSettings(),
                        options=TranslateOptions(), summary=summary)
    recs = [json.loads(line) for line in manifest.read_text().splitlines()]
    assert [r["status"] for r in recs] == ["interrupted"]
    assert not Path(job.output).exists()
