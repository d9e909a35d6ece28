"""Pose-landmark import: the 34 clips of the Czech two-handed alphabet
(``tests/data/czj-two-handed-alphabet/``) into a fresh lexicon, with one process and with the
default pool, and the figures of the bars (finger flexion, contact).
``python3 benchmarks/bench_pose.py``."""

from __future__ import annotations

import csv
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "czj-two-handed-alphabet"


def main() -> None:
    sys.path.insert(0, str(ROOT))
    try:
        import pose_format  # noqa: F401
    except ImportError:
        print("pose-format is not installed; nothing to measure")
        return
    import numpy as np

    from signtrans.importers.pose import import_pose

    rows = list(csv.DictReader((DATA / "index.csv").open(encoding="utf-8")))
    clips = [DATA / r["path"] for r in rows]
    glosses = [r["words"].upper() for r in rows]
    report = None
    for workers in (1, None):
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            c0 = _cpu()
            report = import_pose(clips, glosses, Path(tmp) / "lex", license="MIT",
                                 workers=workers)
            seconds = time.perf_counter() - t0
            cpu = _cpu() - c0
        label = "1 process" if workers == 1 else f"default pool ({os.cpu_count()} CPUs)"
        # CPU seconds (this process and the pool's, once they have ended) mean something
        # on a shared machine, where the wall time depends on the others' load
        print(f"{len(report.entries)} of {len(clips)} clips imported in {seconds:.1f} s "
              f"({cpu:.1f} s of CPU), {label}; load average {os.getloadavg()[0]:.1f}")
    diffs = []
    for gloss, res in report.results.items():
        d = [np.abs(res.recorded_angles[h].mean(1) - res.avatar_angles[h].mean(1))
             for h in res.hands]
        diffs += list(np.concatenate(d))
        gap = ("" if res.gap is None else
               f"  contact {'yes' if res.contact else 'no '} gap {100 * res.gap[0]:.2f} cm "
               f"into {100 * res.gap[1]:.2f} cm")
        print(f"  {gloss:3s} fingers {np.mean(np.concatenate(d)):5.1f}°  keys "
              f"{len(res.keys)}{gap}")
    touching = [r for r in report.results.values() if r.contact]
    print(f"finger flexion: mean |avatar - recording| {np.mean(diffs):.1f}° over "
          f"{len(diffs)} fingers")
    print(f"contact letters: {len(touching)}; largest gap "
          f"{100 * max(r.gap[0] for r in touching):.2f} cm, deepest "
          f"{100 * max(r.gap[1] for r in touching):.2f} cm")


def _cpu() -> float:
    """CPU seconds of this process and its ended children (the pool's workers)."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


if __name__ == "__main__":
    main()
