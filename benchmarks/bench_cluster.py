"""``batch --cluster local:2`` against ``batch -j 2`` on the same machine (issue 18).

40 PUD sentences at 640×360, each run into a fresh folder; the figure is seconds of video
(the manifest's durations) per second of wall time, target: the Dask run reaches at least
90 % of the local one. CPU time (the batch and all its workers) and the load average are
printed beside it: on a shared machine the wall-time ratio is only as good as the load was
steady, and the CPU time per second of video says whether Dask itself cost anything.

The 40 shortest PUD sentences of three or more words (as ``bench_cli``): a whole PUD
sentence runs 20–60 s of signing, which would make the two runs an hour. Needs the
``cluster`` extra; without it the benchmark says so and measures nothing.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from bench_cli import _sentences, _signtrans  # noqa: E402

#: Sentences per run; ``SIGNTRANS_BENCH_CLUSTER_N`` makes it smaller on a machine too busy
#: for two runs of 40 (each item is a few seconds of 640×360 video).
N = int(os.environ.get("SIGNTRANS_BENCH_CLUSTER_N", "40"))
SIZE = "640x360"
TARGET = 0.90


def _run(st: list[str], texts: Path, out: Path, how: list[str]) -> dict:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    load = os.getloadavg()[0]
    t0 = time.perf_counter()
    subprocess.run(st + ["batch", str(texts), "-o", str(out), "--size", SIZE, "-q", *how],
                   check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    recs = [json.loads(line) for line in (out / "manifest.jsonl").read_text().splitlines()]
    video = sum(r["duration"] for r in recs if r["status"] == "finished")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall": wall, "video": video, "cpu": cpu, "load": (load, os.getloadavg()[0]),
            "finished": sum(r["status"] == "finished" for r in recs)}


def main() -> None:
    try:
        import distributed  # noqa: F401
    except ImportError:
        print("cluster: skipped (pip install 'signtrans[cluster]')")
        return
    st = _signtrans()
    subprocess.run(st + ["--gloss", "Ahoj"], check=True, stdout=subprocess.DEVNULL)  # caches
    with tempfile.TemporaryDirectory(prefix="signtrans-bench-cluster-") as tmp:
        tmp = Path(tmp)
        texts = tmp / "pud40.txt"
        texts.write_text("".join(f"{t}\n" for t in _sentences(N)), encoding="utf-8")
        runs = {}
        for name, how in (("-j 2", ["-j", "2"]), ("--cluster local:2", ["--cluster", "local:2"])):
            r = runs[name] = _run(st, texts, tmp / name.strip("-").replace(" ", "_"), how)
            print(f"batch {name}, {N} PUD sentences at {SIZE}: {r['finished']} finished, "
                  f"{r['video']:.1f} s of video in {r['wall']:.1f} s wall = "
                  f"{r['video'] / r['wall']:.2f} s of video per second; CPU {r['cpu']:.1f} s "
                  f"({r['cpu'] / r['video']:.2f} CPU s per s of video); load average "
                  f"{r['load'][0]:.1f} → {r['load'][1]:.1f} on {os.cpu_count()} cores",
                  flush=True)
        local, dask = runs["-j 2"], runs["--cluster local:2"]
        ratio = (dask["video"] / dask["wall"]) / (local["video"] / local["wall"])
        print(f"cluster/local throughput: {ratio:.2f} (target ≥ {TARGET:.2f}: "
              f"{'met' if ratio >= TARGET else 'NOT met'}); CPU per s of video "
              f"{dask['cpu'] / dask['video'] / (local['cpu'] / local['video']):.2f}× the local "
              "run's")


if __name__ == "__main__":
    main()
