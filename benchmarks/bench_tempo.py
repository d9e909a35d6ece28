"""Tempo, speed-profile and framing figures (issue 15 items 5–6) and the timeline build time.

Prints, for the three sentences of issue 15 and for PUD sentences (``--pud N``, default 50):
duration, letters and signs per second, the frozen end, the peak wrist speed, the largest
acceleration jump at a key, frames with a fingertip vertex outside a 1280×720 picture of the
default camera, the widest the figure is on screen, and the CPU time of each timeline build
(``time.process_time``: the shared cores make wall time unreliable). Nothing is asserted;
``tests/test_tempo.py`` holds the bars. ``--before REV`` runs the same measurement on a
``git archive`` export of another revision for comparison.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def measure(texts, framing: bool) -> list[dict]:
    sys.path.insert(0, str(ROOT / "tests"))
    from tempo_support import (
        acceleration_jumps,
        end_still,
        figure_width,
        fingertips_outside,
        peak_wrist_speed,
        tempo,
    )

    from signtrans.pipeline import Pipeline
    from signtrans.render.camera import Camera

    pipe = Pipeline()
    sk = pipe.model.skeleton
    cam = Camera.preset("front", pipe.model, aspect=16 / 9)
    rows = []
    for text in texts:
        plan = pipe.plan(text)
        t0 = time.process_time()
        tl = pipe.timeline(plan)
        build = time.process_time() - t0
        tp = tempo(tl, plan)
        row = dict(text=text, duration=tl.duration, letters=tp.letters_per_s,
                   signs=tp.signs_per_s, end=end_still(tl, sk), vmax=peak_wrist_speed(tl, sk),
                   jump=float(acceleration_jumps(tl, sk).max()), build=build, keys=len(tl.times))
        if framing:
            out, n, _ = fingertips_outside(tl, pipe.model, cam)
            row.update(out=out, frames=n, width=figure_width(tl, pipe.model, cam))
        rows.append(row)
    return rows


def report(rows, label: str) -> None:
    print(f"== {label}")
    for r in rows:
        frame = (f" tips-out {r['out']}/{r['frames']} width {r['width']:.0%}"
                 if "out" in r else "")
        print(f"{r['duration']:6.2f} s  letters/s {r['letters']:4.2f}  signs/s {r['signs']:4.2f}"
              f"  end {r['end']:.2f} s  vmax {r['vmax']:.2f} m/s  jump {r['jump']:6.1f} m/s²"
              f"  build {r['build'] * 1000:5.0f} ms ({r['keys']} keys){frame}  {r['text'][:40]!r}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pud", type=int, default=50, help="PUD sentences to measure (0: none)")
    ap.add_argument("--no-framing", action="store_true", help="skip the skinned framing check")
    ap.add_argument("--before", help="also measure this git revision (e.g. HEAD~3)")
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT / "tests"))
    from tempo_support import SENTENCES, pud_sentences

    texts = list(SENTENCES) + pud_sentences(args.pud)
    if args.before:
        with tempfile.TemporaryDirectory() as old:
            archive = subprocess.run(["git", "-C", str(ROOT), "archive", args.before],
                                     check=True, capture_output=True).stdout
            subprocess.run(["tar", "-x", "-C", old], input=archive, check=True)
            for name in ("tempo_support.py",):
                (Path(old) / "tests" / name).write_bytes((ROOT / "tests" / name).read_bytes())
            env = dict(os.environ, PYTHONPATH=old)
            cmd = [sys.executable, str(Path(old) / "benchmarks" / "bench_tempo.py"),
                   "--pud", str(args.pud)] + (["--no-framing"] if args.no_framing else [])
            (Path(old) / "benchmarks" / "bench_tempo.py").write_bytes(Path(__file__).read_bytes())
            print(f"(before: {args.before})", flush=True)
            subprocess.run(cmd, env=env, check=False)
    rows = measure(texts, not args.no_framing)
    report(rows[:len(SENTENCES)], "the three sentences")
    if args.pud:
        pud = rows[len(SENTENCES):]
        report(pud, f"{len(pud)} PUD sentences")
        longest = max(pud, key=lambda r: r["duration"])
        print(f"PUD: peak wrist {max(r['vmax'] for r in pud):.2f} m/s, worst jump "
              f"{max(r['jump'] for r in pud):.1f} m/s², longest end {max(r['end'] for r in pud):.2f} s,"
              f" longest sentence {longest['duration']:.1f} s built in "
              f"{longest['build'] * 1000:.0f} ms CPU"
              + (f", frames with a fingertip out {sum(r['out'] for r in pud)}/"
                 f"{sum(r['frames'] for r in pud)}" if "out" in pud[0] else ""))


if __name__ == "__main__":
    main()
