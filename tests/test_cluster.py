"""`signtrans batch --cluster`: the batch's items as Dask tasks, and outputs at fsspec URLs."""

from __future__ import annotations

import hashlib
import json
import logging
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

SMALL = ["--size", "32x18", "--fps", "4", "--samples", "0", "--no-shadows", "-q"]


def _manifest(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]


# -- options ----------------------------------------------------------------------------------
@pytest.mark.parametrize("spec, parsed", [
    ("local:3", ("local", 3)), ("local", ("local", 2)), ("tcp://10.0.0.5:8786", ("tcp://10.0.0.5:8786", None)),
    ("sched.example.org:8786", ("tcp://sched.example.org:8786", None)),
    ("tls://sched:8786", ("tls://sched:8786", None)),
])
def test_cluster_addresses(spec, parsed):
    from signtrans.cluster import parse_cluster

    assert parse_cluster(spec) == parsed


@pytest.mark.parametrize("spec", ["local:0", "local:65", "local:x", "http://sched:8786/",
                                  "sched", ""])
def test_a_malformed_cluster_is_one_usage_error_and_writes_nothing(spec, tmp_path, capsys):
    from signtrans import cli

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n", encoding="utf-8")
    code = cli.main(["batch", str(texts), "-o", str(tmp_path / "out"), "--cluster", spec, *SMALL])
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.count("Error:") == 1 and "Traceback" not in err
    assert f"--cluster {spec!r}: give local:N" in err or "local:N needs N between 1 and 64" in err
    assert not (tmp_path / "out").exists()


def test_without_dask_cluster_says_what_to_install(tmp_path, capsys, monkeypatch):
    from signtrans import cli

    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed → ImportError
    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n", encoding="utf-8")
    code = cli.main(["batch", str(texts), "-o", str(tmp_path / "out"), "--cluster", "local:2",
                     *SMALL])
    err = capsys.readouterr().err
    assert code == 1
    assert err.strip().splitlines() == [
        "Error: --cluster needs Dask's distributed scheduler, which is not installed: "
        "pip install 'signtrans[cluster]'"]
    assert not (tmp_path / "out").exists()


def test_jobs_and_cluster_together_are_refused(tmp_path, capsys):
    from signtrans import cli

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n", encoding="utf-8")
    code = cli.main(["batch", str(texts), "-o", str(tmp_path / "o"), "-j", "2", "--cluster",
                     "local:2", *SMALL])
    assert code == 2 and "-j 2 with --cluster" in capsys.readouterr().err


def test_memory_urls_are_refused_for_worker_processes(tmp_path):
    pytest.importorskip("fsspec")
    from signtrans.batch import collect_jobs, run_batch
    from signtrans.errors import OptionError
    from signtrans.pipeline import RenderSettings, TranslateOptions

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\nPraha\n", encoding="utf-8")
    jobs = collect_jobs([str(texts)], "memory://refused/out")
    for kw in ({"workers": 2}, {"cluster": "local:2"}):
        with pytest.raises(OptionError, match="memory:// lives inside one process"):
            run_batch(jobs, manifest="memory://refused/out/manifest.jsonl",
                      settings=RenderSettings(), options=TranslateOptions(), **kw)


def test_file_urls_name_the_local_folder(tmp_path):
    from signtrans.batch import collect_jobs

    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n", encoding="utf-8")
    (job,) = collect_jobs([str(texts)], f"file://{tmp_path}/out")
    (same,) = collect_jobs([str(texts)], str(tmp_path / "out"))
    assert job == same and (tmp_path / "out").is_dir()


# -- progress --------------------------------------------------------------------------------
def test_progress_reports_seconds_of_video_and_time_left(tmp_path, monkeypatch):
    from signtrans import batch
    from signtrans.batch import BatchSummary, Job, Manifest, _record, _Runner

    clock = iter([100.0, 110.0, 120.0, 130.0])
    monkeypatch.setattr(batch.time, "monotonic", lambda: next(clock))
    seen = []
    mf = Manifest(tmp_path / "manifest.jsonl")
    try:
        runner = _Runner(mf, BatchSummary(), 4, lambda *a: seen.append(a))
        job = Job("t.txt:1", "Ahoj", str(tmp_path / "a.mp4"), key="k")
        runner.record(_record(job, "skipped", duration=2.0))  # costs nothing: no estimate
        runner.record(_record(job, "finished", duration=3.5))  # 10 s after the start
        runner.record(_record(job, "failed"))
    finally:
        mf.close()
    # 10 s per item so far (the skipped one is free) times the items left
    assert seen == [(1, 4, 2.0, None), (2, 4, 5.5, 10.0 * 2), (3, 4, 5.5, 10.0 * 1)]


def test_the_progress_line_shows_video_and_time_left():
    from signtrans.cli import _progress_extra

    assert _progress_extra(12.4, 75.2).startswith(", 12 s of video, about 1 min 15 s left")
    assert _progress_extra(3.0, None).startswith(", 3 s of video")
    assert "left" not in _progress_extra(3.0, None)


# -- a cluster in this process ------------------------------------------------------------------
@pytest.fixture(scope="module")
def scheduler():
    """The address of a Dask cluster whose one worker is a thread of this process: starts in
    about a second, and its tasks run the same code as a remote worker's."""
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                       protocol="tcp",
                                       dashboard_address=None, silence_logs=logging.CRITICAL)
    try:
        yield cluster.scheduler_address
    finally:
        cluster.close()


def _fake_render(job, config) -> dict:
    """A stand-in for the worker's render (no GL): writes a small file, says when it ran."""
    Path(job.output).write_bytes(b"x" * len(job.text))
    time.sleep(0.02)
    return {"status": "finished", "error": None, "duration": float(len(job.text)),
            "frames": 1, "bytes": len(job.text), "ran_at": time.monotonic()}


def test_items_start_longest_text_first_one_per_worker_thread(scheduler, tmp_path, monkeypatch):
    from signtrans import cluster
    from signtrans.batch import collect_jobs, run_batch
    from signtrans.pipeline import RenderSettings, TranslateOptions

    # The worker is a thread of this process: the task unpickles to the patched function.
    monkeypatch.setattr(cluster, "render_item", _fake_render)
    lines = ["Ahoj", "Jedu do Jihlavy a pak domů", "Praha", "Dobrý den, jak se máš?", "Brno je",
             "Na shledanou"]
    texts = tmp_path / "t.txt"
    texts.write_text("".join(f"{line}\n" for line in lines), encoding="utf-8")
    jobs = collect_jobs([str(texts)], str(tmp_path / "out"))
    summary = run_batch(jobs, manifest=str(tmp_path / "out" / "manifest.jsonl"),
                        settings=RenderSettings(), options=TranslateOptions(), cluster=scheduler)
    assert summary.finished == 6 and summary.video_seconds == sum(map(len, lines))
    recs = _manifest(tmp_path / "out" / "manifest.jsonl")
    ran = [r["input"] for r in sorted(recs, key=lambda r: r["ran_at"])]
    by_length = sorted(jobs, key=lambda j: len(j.text), reverse=True)
    assert ran == [j.input for j in by_length]


@pytest.mark.gl
def test_a_batch_on_a_scheduler_writes_a_file_url_resumes_there_and_records_failures(
        scheduler, tmp_path, capsys):
    from signtrans import cli

    texts = tmp_path / "t.txt"
    # the emoji line cannot be signed: a deterministic failure, recorded, and the rest go on
    texts.write_text("Ahoj\n😀\nPraha\n", encoding="utf-8")
    out = tmp_path / "out"
    url = f"file://{out}"
    small = SMALL[:-1]
    assert cli.main(["batch", str(texts), "-o", url, "--cluster", scheduler, *small]) == 1
    err = capsys.readouterr().err
    recs = _manifest(out / "manifest.jsonl")
    by_line = {r["input"].rsplit(":", 1)[1]: r for r in recs}
    assert {n: r["status"] for n, r in by_line.items()} == {
        "1": "finished", "2": "failed", "3": "finished"}
    assert by_line["2"]["error"] and f"{texts}:2" in err
    assert "2 finished, 0 skipped, 1 failed, 0 interrupted" in err
    for rec in (by_line["1"], by_line["3"]):
        assert rec["worker"].startswith("tcp://") and rec["attempts"] == 1
        assert os.path.getsize(rec["output"]) == rec["bytes"] > 0
    assert sorted(p.name for p in out.iterdir()) == sorted(
        ["manifest.jsonl", Path(by_line["1"]["output"]).name, Path(by_line["3"]["output"]).name])
    # Resume there: what is done is skipped; a deleted output and the failure are redone.
    os.unlink(by_line["3"]["output"])
    assert cli.main(["batch", str(texts), "-o", url, "--cluster", scheduler, *small]) == 1
    again = {r["input"].rsplit(":", 1)[1]: r["status"] for r in _manifest(out / "manifest.jsonl")[3:]}
    assert again == {"1": "skipped", "2": "failed", "3": "finished"}
    assert "1 finished, 1 skipped, 1 failed" in capsys.readouterr().err


@pytest.mark.gl
def test_a_batch_writes_a_memory_url_atomically_and_resumes_there(tmp_path):
    fsspec = pytest.importorskip("fsspec")

    from signtrans.batch import BatchSummary, collect_jobs, run_batch
    from signtrans.pipeline import RenderSettings, TranslateOptions

    fs = fsspec.filesystem("memory")
    base = f"memory://signtrans-test-{os.getpid()}/videos"
    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\nPraha\n", encoding="utf-8")
    settings = RenderSettings(width=32, height=18, fps=4, samples=0, shadows=False)
    options = TranslateOptions()

    def run() -> BatchSummary:
        jobs = collect_jobs([str(texts)], base, settings=settings, options=options,
                            subtitles="srt")
        assert all(j.output.startswith(base + "/t-") for j in jobs)
        return run_batch(jobs, manifest=base + "/manifest.jsonl", settings=settings,
                         options=options)

    try:
        first = run()
        assert (first.finished, first.skipped) == (2, 0)
        recs = [json.loads(line) for line in fs.cat_file(base + "/manifest.jsonl").splitlines()]
        assert [r["status"] for r in recs] == ["finished", "finished"]
        for rec in recs:
            assert fs.info(rec["output"])["size"] == rec["bytes"] > 0
            assert fs.cat_file(rec["output"])[4:8] == b"ftyp"  # a whole mp4, not a fragment
            assert b"-->" in fs.cat_file(rec["subtitles"])
        # nothing but the outputs and the manifest: the upload's temporaries were moved
        names = sorted(p.rsplit("/", 1)[1] for p in fs.ls(base, detail=False))
        assert not [n for n in names if n.startswith(".")], names
        fs.rm(recs[1]["output"])
        second = run()
        assert (second.finished, second.skipped) == (1, 1)
        tail = [json.loads(line) for line in fs.cat_file(base + "/manifest.jsonl").splitlines()][2:]
        assert {r["input"]: r["status"] for r in tail} == {
            recs[0]["input"]: "skipped", recs[1]["input"]: "finished"}
    finally:
        if fs.exists(base):
            fs.rm(base.split("/videos")[0], recursive=True)


# -- a local cluster of worker processes ---------------------------------------------------
def _worker_settings() -> tuple:
    import dask

    return (dask.config.get("distributed.worker.profile.enabled"),
            dask.config.get("distributed.admin.system-monitor.interval"))


@pytest.mark.slow
def test_local_cluster_workers_run_without_the_profiler():
    """The profiler's sampling and the monitors cost local:N workers 14 % more CPU per second
    of video than -j workers (benchmarks/bench_cluster.py): the workers the batch starts run
    without them (a worker process of its own, as the batch's are)."""
    pytest.importorskip("distributed")
    from signtrans.cluster import WORKER_QUIET, open_client

    with open_client("local:1") as (client, info, close):
        (settings,) = client.run(_worker_settings).values()
        close()
    assert info.workers == 1
    assert settings == (False, WORKER_QUIET["distributed.admin.system-monitor.interval"])


def _frame_hashes(path: str) -> list[str]:
    import av

    with av.open(path) as container:
        return [hashlib.sha256(f.to_ndarray(format="rgb24").tobytes()).hexdigest()
                for f in container.decode(video=0)]


@pytest.mark.slow
@pytest.mark.gl
def test_local_cluster_outputs_are_those_of_the_local_batch(signtrans_exe, tmp_path):
    pytest.importorskip("distributed")
    texts = tmp_path / "t.txt"
    lines = ["Ahoj", "Dobrý den", "Jedu do Jihlavy", "Praha", "Brno", "Hlava", "Dům",
             "Na shledanou", "Děkuji", "Voda"]
    texts.write_text("".join(f"{line}\n" for line in lines), encoding="utf-8")
    args = ["--size", "160x90", "--fps", "10", "--samples", "0", "-q"]
    runs = {}
    for name, how in (("local", ["-j", "2"]), ("cluster", ["--cluster", "local:2"])):
        out = tmp_path / name
        p = subprocess.run(signtrans_exe + ["batch", str(texts), "-o", str(out), *how, *args],
                           capture_output=True, text=True, timeout=600)
        assert p.returncode == 0, p.stderr
        assert "Traceback" not in p.stderr and p.stderr == "", p.stderr
        recs = _manifest(out / "manifest.jsonl")
        assert len(recs) == 10 and {r["status"] for r in recs} == {"finished"}
        runs[name] = {Path(r["output"]).name: r for r in recs}
    assert runs["local"].keys() == runs["cluster"].keys()
    for name, rec in runs["local"].items():
        other = runs["cluster"][name]
        assert (rec["frames"], rec["duration"]) == (other["frames"], other["duration"])
        assert _frame_hashes(rec["output"]) == _frame_hashes(other["output"]), name


def _descendants(pid: int) -> list[int]:
    kids = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            kids.setdefault(int(stat.rsplit(")", 1)[1].split()[1]), []).append(int(entry.name))
    out, todo = [], [pid]
    while todo:
        for child in kids.get(todo.pop(), []):
            out.append(child)
            todo.append(child)
    return out


def _dask_workers(pid: int) -> list[int]:
    """The worker processes of a local cluster: its nannies run inside the batch process and
    spawn one process each."""
    return [c for c in _descendants(pid)
            if b"spawn_main" in Path(f"/proc/{c}/cmdline").read_bytes()]


@pytest.mark.slow
@pytest.mark.gl
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")
def test_a_killed_cluster_worker_costs_one_retry_and_the_batch_completes(
        signtrans_exe, tmp_path):
    pytest.importorskip("distributed")
    texts = tmp_path / "t.txt"
    # Items of a second or two each, so that the victim is caught with one in hand.
    texts.write_text("".join(f"Jedu do Jihlavy a pak domů {i}.\n" for i in range(6)),
                     encoding="utf-8")
    out = tmp_path / "out"
    manifest = out / "manifest.jsonl"
    cmd = signtrans_exe + ["batch", str(texts), "-o", str(out), "--cluster", "local:2",
                           "--size", "96x54", "--fps", "25", "--samples", "0", "--no-shadows"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)
    try:
        deadline = time.monotonic() + 300  # two workers loading their pipelines, on a busy machine
        # Once an item is recorded, both workers are up and each has an item in hand.
        while not (manifest.exists() and manifest.stat().st_size > 0):
            if p.poll() is not None or time.monotonic() > deadline:
                pytest.fail(f"no item finished: {p.communicate()[1]}")
            time.sleep(0.02)
        workers = _dask_workers(p.pid)
        assert len(workers) == 2, workers
        # the workers render with the batch's environment, not Dask's malloc settings
        if "MALLOC_TRIM_THRESHOLD_" not in os.environ:
            assert b"MALLOC_TRIM_THRESHOLD_" not in Path(f"/proc/{workers[1]}/environ").read_bytes()
        os.kill(workers[0], signal.SIGKILL)
        err = p.communicate(timeout=300)[1]
    finally:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert p.returncode == 0, err
    recs = _manifest(manifest)
    # every line once, all finished, none twice
    assert sorted(r["input"] for r in recs) == sorted(f"{texts}:{i}" for i in range(1, 7))
    assert all(r["status"] == "finished" for r in recs), recs
    retried = [r for r in recs if r["attempts"] != 1]
    # The victim had an item in hand (one slot per worker, and items take seconds here).
    assert len(retried) == 1, recs
    assert retried[0]["attempts"] == 2 and "died" in retried[0]["retried_after"]
    for r in recs:
        probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                "v:0", "-show_entries", "stream=nb_read_frames", "-of",
                                "csv=p=0", r["output"]], capture_output=True, text=True)
        assert probe.returncode == 0 and int(probe.stdout) == r["frames"], (r, probe.stderr)
    assert sorted(str(v) for v in out.glob("*.mp4")) == sorted(r["output"] for r in recs)
    assert not [v for v in out.iterdir() if v.name.startswith(".")], "temporary files left"


@pytest.mark.slow
@pytest.mark.gl
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")
def test_ctrl_c_cancels_the_cluster_batch_and_leaves_no_partial_output(signtrans_exe, tmp_path):
    pytest.importorskip("distributed")
    texts = tmp_path / "t.txt"
    texts.write_text("".join(f"Jedu do Jihlavy a pak domů {i}.\n" for i in range(12)),
                     encoding="utf-8")
    out = tmp_path / "out"
    manifest = out / "manifest.jsonl"
    cmd = signtrans_exe + ["batch", str(texts), "-o", str(out), "--cluster", "local:2",
                           "--size", "96x54", "--fps", "25", "--samples", "0", "--no-shadows",
                           "-q"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)
    try:
        deadline = time.monotonic() + 300
        while not (manifest.exists() and manifest.stat().st_size > 0):
            if p.poll() is not None or time.monotonic() > deadline:
                pytest.fail(f"no item finished: {p.communicate()[1]}")
            time.sleep(0.02)
        workers = _dask_workers(p.pid)
        os.killpg(p.pid, signal.SIGINT)  # what Ctrl-C at a terminal does
        err = p.communicate(timeout=60)[1]
    finally:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert p.returncode == 130, err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].startswith("Error: interrupted: ") and "not started" in lines[0]
    recs = _manifest(manifest)
    finished = [r for r in recs if r["status"] == "finished"]
    assert len(recs) < 12 and all(r["status"] in ("finished", "interrupted") for r in recs)
    assert all(r["input"] in lines[0] for r in recs if r["status"] == "interrupted")
    # No partial file, and no item started after the stop. (An item whose last frame was
    # written as the signal came may be whole on disk and still recorded interrupted.)
    assert {r["output"] for r in finished} <= {str(v) for v in out.glob("*.mp4")} \
        <= {r["output"] for r in recs}
    assert not [v for v in out.iterdir() if v.name.startswith(".")], "temporary files left"
    time.sleep(1)
    assert not [w for w in workers if Path(f"/proc/{w}").exists()
                and Path(f"/proc/{w}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"]
