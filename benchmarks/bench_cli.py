"""End-to-end figures of the command line (issue 8).

* cold wall and CPU time of ``signtrans "Jedu do Jihlavy" -o out.mp4`` at 1280×720 (issue 16:
  at most 2.5 s wall and 60 % of the first wave's 7.1–7.5 s of CPU, i.e. 4.4 s);
* throughput of a 100-sentence batch with ``-j 2``, in seconds of video per second of wall time
  (target ≥ 1.5);
* cold ``signtrans --gloss "Jedu do Jihlavy"`` (target < 0.5 s).

Sentences come from the PUD corpus (``../shared/corpus``, else ``tests/data/corpus``).
"""

from __future__ import annotations

import json
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: The PUD corpus: the workspace's shared copy where there is one, else the copy shipped with
#: the tests (tests/data/corpus/README.md: source and CC BY-SA 4.0 licence).
CORPUS = ROOT.parent / "shared" / "corpus" / "cs_pud-ud-test.conllu"
if not CORPUS.exists():
    CORPUS = ROOT / "tests" / "data" / "corpus" / "cs_pud-ud-test.conllu"


def _signtrans() -> list[str]:
    exe = shutil.which("signtrans")
    return [exe] if exe else [sys.executable, "-m", "signtrans"]


def _children_cpu() -> float:
    """CPU seconds (user + system) of this process's finished children so far."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _time(cmd: list[str], runs: int = 3, **kw) -> float:
    return _time_cpu(cmd, runs, **kw)[0]


def _time_cpu(cmd: list[str], runs: int = 3, **kw) -> tuple[float, float]:
    """Median wall and median CPU seconds (user + system, all threads) of ``runs`` runs: on a
    shared machine the CPU time is the steadier of the two."""
    times, cpus = [], []
    for _ in range(runs):
        t0, c0 = time.perf_counter(), _children_cpu()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, **kw)
        times.append(time.perf_counter() - t0)
        cpus.append(_children_cpu() - c0)
    return statistics.median(times), statistics.median(cpus)


def _sentences(n: int) -> list[str]:
    """The n shortest corpus sentences of three or more words.

    A whole PUD sentence is mostly fingerspelled names and runs 20–60 s of signing, so 100 of
    them would be an hour of video; short ones keep the benchmark to minutes and weigh the
    per-item overhead (plan, IK, encoder set-up) more, so the ratio errs on the low side.
    """
    out = []
    if CORPUS.exists():
        texts = [line[9:] for line in CORPUS.read_text(encoding="utf-8").splitlines()
                 if line.startswith("# text = ")]
        out = sorted((t for t in texts if len(t.split()) >= 3), key=len)[:n]
    while len(out) < n:
        out.append("Jedu do Jihlavy.")
    return out


def main() -> None:
    st = _signtrans()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        _time(st + ["--gloss", "Jedu do Jihlavy"], runs=1)  # builds caches once
        gloss = _time(st + ["--gloss", "Jedu do Jihlavy"], runs=5)
        print(f"cold --gloss 'Jedu do Jihlavy': {gloss:.3f} s wall (target < 0.5 s)")
        out = tmp / "out.mp4"
        video, cpu = _time_cpu(st + ["Jedu do Jihlavy", "-o", str(out), "-q"], runs=3)
        print(f"cold 'Jedu do Jihlavy' -o out.mp4 (1280x720): {video:.2f} s wall, {cpu:.2f} s CPU "
              "(targets, issue 16: <= 2.5 s wall and <= 4.4 s CPU on a quiet 2-core machine)")
        texts = tmp / "texts.txt"
        texts.write_text("\n".join(_sentences(100)) + "\n", encoding="utf-8")
        t0 = time.perf_counter()
        subprocess.run(st + ["batch", str(texts), "-o", str(tmp / "videos"), "-j", "2", "-q"],
                       check=False)
        wall = time.perf_counter() - t0
        recs = [json.loads(x) for x in (tmp / "videos" / "manifest.jsonl").read_text().splitlines()]
        seconds = sum(r["duration"] or 0 for r in recs if r["status"] == "finished")
        failed = sum(r["status"] == "failed" for r in recs)
        print(f"batch of the 100 shortest PUD sentences at 1280x720, -j 2: {seconds:.1f} s of video in {wall:.1f} s wall "
              f"= {seconds / wall:.2f} s video per s (target >= 1.5); {failed} failed")


if __name__ == "__main__":
    main()
