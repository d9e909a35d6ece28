"""Timeline build figures (issue 16): the longest PUD sentence, and ``--json`` on 5,000 words.

* CPU time (``time.process_time``) of building the timeline of the longest PUD sentence (by
  characters), the best and the median of ``--runs`` builds after a warm-up build, and the
  share of it spent in the clearance and contact stages (motion/clearance.py, contact.py;
  with the arm IK solves those stages ask for), and how many of the clearance checks the
  broad phase answered (``clearance._hands_apart``, ``_far_from_body``) or left to the exact
  test. Target: at most 0.2 s.
* ``signtrans --json`` on a 5,000-word text (PUD sentences in corpus order until the words
  add up), in a child process: its CPU time (user + system) and peak RSS from ``wait4``, and
  its wall time. Target: at most 10 s and 300 MB. ``--json`` times the text sentence by
  sentence (``Pipeline.timelines``), so its peak RSS should not grow with the text; a run cut
  at the wall limit still gives the peak RSS it reached.
* The build memo on disk (``signtrans/motion/memofile.py``), each figure in a new process
  with its own cache folder: the longest sentence's build cold (no memo file) and warm (the
  file the cold process left), a new sentence of its words in another order warm and cold,
  and whole ``signtrans "Jedu do Jihlavy" -o out.mp4`` and ``--json`` (``--memo-words``, 500
  by default) commands cold and warm. The warm figures are not cold builds: they show what a
  later process saves. ``--no-memo`` skips them.

CPU time is given because the 2 cores are shared and wall time is unreliable there. Nothing is
asserted. ``--words N`` measures a shorter text (the long one can take very long while the
timeline is slow), ``--words 0`` skips it.
"""

from __future__ import annotations

import argparse
import os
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


def _texts() -> list[str]:
    return [line[9:].strip() for line in CORPUS.read_text(encoding="utf-8").splitlines()
            if line.startswith("# text = ")]


def long_text(words: int) -> str:
    """PUD sentences in corpus order, one a line, until they hold ``words`` words."""
    out, count = [], 0
    texts = _texts()
    i = 0
    while count < words:
        text = texts[i % len(texts)]
        out.append(text)
        count += len(text.split())
        i += 1
    return "\n".join(out) + "\n"


def _staged(stages: dict[str, float]):
    """Wrap the clearance and contact entry points so that their CPU time adds up in
    ``stages``; returns a function that undoes it."""
    from signtrans.motion import clearance, contact

    # the entry points call each other (route_point → clear_placement): only the outermost
    # call of a stage is counted
    depth = {"clearance": 0, "contact": 0}
    undo = []
    for module, names, stage in ((clearance, ("clear_placement", "separate_hands",
                                              "route_point", "needs_via"), "clearance"),
                                 (contact, ("contact_touch",), "contact")):
        for name in names:
            real = getattr(module, name, None)
            if real is None:
                continue

            def timed(*a, _real=real, _stage=stage, **k):
                depth[_stage] += 1
                t0 = time.process_time()
                try:
                    return _real(*a, **k)
                finally:
                    depth[_stage] -= 1
                    if depth[_stage] == 0:
                        stages[_stage] = stages.get(_stage, 0.0) + time.process_time() - t0

            setattr(module, name, timed)
            undo.append((module, name, real))

    # how often the broad phase (clearance._hands_apart, _far_from_body) answered a check
    for name in ("_hands_apart", "_far_from_body"):
        real = getattr(clearance, name, None)
        if real is None:
            continue

        def counted(*a, _real=real, _name=name, **k):
            answer = _real(*a, **k)
            key = f"{_name} {'answered' if answer else 'left to the exact test'}"
            stages[key] = stages.get(key, 0) + 1
            return answer

        setattr(clearance, name, counted)
        undo.append((clearance, name, real))

    def restore() -> None:
        for module, name, real in undo:
            setattr(module, name, real)
    return restore


def longest_sentence(runs: int) -> None:
    from signtrans.pipeline import Pipeline

    text = max(_texts(), key=len)
    pipe = Pipeline()
    plan = pipe.plan(text)
    tl = pipe.timeline(plan)  # the lexicon, avatar and sites load here, not in the figure
    builds, shares = [], []
    for _ in range(runs):
        stages: dict[str, float] = {}
        restore = _staged(stages)
        # a cold build: nothing remembered from the warm-up build of the same sentence
        getattr(pipe, "_motion_memo", {}).clear()
        try:
            t0 = time.process_time()
            tl = pipe.timeline(plan)
            builds.append(time.process_time() - t0)
        finally:
            restore()
        shares.append(stages)
    best = min(range(runs), key=lambda i: builds[i])
    split = ", ".join(f"{name} {sec:.2f} s ({sec / builds[best]:.0%})"
                      for name, sec in sorted(shares[best].items()) if isinstance(sec, float))
    counts = ", ".join(f"{name}: {n}" for name, n in sorted(shares[best].items())
                       if isinstance(n, int))
    print(f"longest PUD sentence ({len(text)} characters, {len(tl.times)} keys, "
          f"{tl.duration:.1f} s of signing): timeline built in {builds[best]:.2f} s CPU best, "
          f"{statistics.median(builds):.2f} s median of {runs} (target <= 0.2 s); "
          f"of the best: {split or 'no clearance/contact stage'}"
          + (f"; broad phase checks: {counts}" if counts else ""))


#: Wall seconds the ``--json`` run may take (``SIGNTRANS_BENCH_JSON_LIMIT``).
LIMIT_S = float(os.environ.get("SIGNTRANS_BENCH_JSON_LIMIT", "600"))


def json_text(words: int) -> None:
    exe = shutil.which("signtrans")
    cmd = [exe] if exe else [sys.executable, "-m", "signtrans"]
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "text.txt"
        path.write_text(long_text(words), encoding="utf-8")
        with open(path, "rb") as stdin:
            t0 = time.perf_counter()
            child = subprocess.Popen(cmd + ["--json"], stdin=stdin, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.PIPE)
            # While the timeline is slow the 5,000 words take about an hour: give up after
            # LIMIT_S of wall time (the figure is then only a lower bound), so make bench ends
            while True:
                pid, status, usage = os.wait4(child.pid, os.WNOHANG)
                if pid or time.perf_counter() - t0 > LIMIT_S:
                    break
                time.sleep(0.2)
            if not pid:
                child.kill()
                _, status, usage = os.wait4(child.pid, 0)
                print(f"--json on {words} words: not finished after {LIMIT_S:.0f} s wall "
                      f"({usage.ru_utime + usage.ru_stime:.1f} s CPU, peak RSS so far "
                      f"{usage.ru_maxrss / 1024:.0f} MB; targets <= 10 s, <= 300 MB); "
                      "SIGNTRANS_BENCH_JSON_LIMIT sets the limit")
                child.stderr.close()
                return
            wall = time.perf_counter() - t0
            err = child.stderr.read().decode("utf-8", "replace").strip()
            child.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    cpu = usage.ru_utime + usage.ru_stime
    print(f"--json on {words} words: {cpu:.1f} s CPU, {wall:.1f} s wall, peak RSS "
          f"{usage.ru_maxrss / 1024:.0f} MB (targets <= 10 s, <= 300 MB), exit {code}"
          + (f": {err.splitlines()[-1]}" if code and err else ""))


#: The child process of :func:`disk_memo`'s builds: the lexicon, avatar and sites load
#: before the clock starts; the clock covers ``Pipeline.timeline``, which loads the disk
#: memo at its first call and saves it at the end of the text (both in the figure).
_BUILD = """
import sys, time
from signtrans.pipeline import Pipeline
pipe = Pipeline()
plan = pipe.plan(sys.argv[1])
pipe.lexicon, pipe.model, pipe.sites
t0 = time.process_time()
tl = pipe.timeline(plan)
print(f"{time.process_time() - t0:.3f} {len(tl.times)} {pipe._disk_memo.loaded}")
"""


def _child_cpu(cmd: list[str], env: dict, **kw) -> tuple[float, float, int]:
    """(CPU s, peak RSS MB, exit code) of a child process, from ``wait4``."""
    child = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, **kw)
    _, status, usage = os.wait4(child.pid, 0)
    return (usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024,
            os.waitstatus_to_exitcode(status))


def disk_memo(words: int) -> None:
    """The disk memo (motion/memofile.py), each figure in a new process: cold (no memo file)
    and warm (the file an earlier process left). The lemma index and model caches are
    prepared first, so that only the memo differs between cold and warm."""
    text = max(_texts(), key=len)
    # a new sentence of signs the longest one has already used, in another order
    shuffled = " ".join(sorted(text.rstrip(".").split(), key=lambda w: (len(w) % 3, w))) + "."
    exe = shutil.which("signtrans")
    cli = [exe] if exe else [sys.executable, "-m", "signtrans"]
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "XDG_CACHE_HOME": tmp}
        env.pop("SIGNTRANS_NO_CACHE", None)
        memo_dir = Path(tmp) / "signtrans" / "motion"
        subprocess.run(cli + ["--gloss", "Jedu do Jihlavy"], env=env, check=True,
                       capture_output=True)

        def build(sentence: str) -> tuple[float, int, int]:
            out = subprocess.run([sys.executable, "-c", _BUILD, sentence], env=env, check=True,
                                 capture_output=True, text=True).stdout.split()
            return float(out[0]), int(out[1]), int(out[2])

        cold, keys, _ = build(text)
        warm, _, loaded = build(text)
        seen, seen_keys, _ = build(shuffled)
        shutil.rmtree(memo_dir, ignore_errors=True)
        fresh, _, _ = build(shuffled)
        print(f"disk memo, longest PUD sentence ({keys} keys): timeline built in {cold:.2f} s "
              f"CPU cold (no memo file), {warm:.2f} s warm in a new process ({loaded} "
              f"entries loaded; target <= 0.2 s); its signs in another order ({seen_keys} "
              f"keys): {seen:.2f} s warm from the longest sentence's memo, {fresh:.2f} s cold")
        shutil.rmtree(memo_dir, ignore_errors=True)
        with tempfile.TemporaryDirectory() as work:
            out = Path(work) / "out.mp4"
            figures = [_child_cpu(cli + ["Jedu do Jihlavy", "-o", str(out)], env)
                       for _ in range(2)]
        print("disk memo, signtrans 'Jedu do Jihlavy' -o out.mp4: "
              f"{figures[0][0]:.2f} s CPU cold memo, {figures[1][0]:.2f} s warm (lemma, model "
              "and shader caches warm in both)")
        if words > 0:
            shutil.rmtree(memo_dir, ignore_errors=True)
            path = Path(tmp) / "text.txt"
            path.write_text(long_text(words), encoding="utf-8")
            runs = []
            for _ in range(2):
                with open(path, "rb") as stdin:
                    runs.append(_child_cpu(cli + ["--json"], env, stdin=stdin))
            size = sum(p.stat().st_size for p in memo_dir.glob("*.npz")) / 1e6
            print(f"disk memo, --json on {words} words: {runs[0][0]:.1f} s CPU cold "
                  f"({runs[0][1]:.0f} MB peak RSS), {runs[1][0]:.1f} s warm ({runs[1][1]:.0f} "
                  f"MB; targets <= 10 s, <= 300 MB for 5,000 words); memo file {size:.1f} MB")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3, help="timeline builds to time (default 3)")
    ap.add_argument("--words", type=int, default=5000,
                    help="words of the --json text (default 5000; 0: skip)")
    ap.add_argument("--memo-words", type=int, default=500,
                    help="words of the --json text of the disk memo figures (default 500; "
                         "0: skip it; the memo figures take minutes cold)")
    ap.add_argument("--no-memo", action="store_true", help="skip the disk memo figures")
    args = ap.parse_args(argv if argv is not None else [])
    longest_sentence(max(args.runs, 1))
    if args.words > 0:
        json_text(args.words)
    if not args.no_memo:
        disk_memo(args.memo_words)


if __name__ == "__main__":
    main(sys.argv[1:])
