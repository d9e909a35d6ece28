"""SignWriting import: the 300 ČZJ signs and, for robustness, the 3,772 DGS signs of the
``signwriting`` package (``hamnosys/parallel.json``): how many import, why the others do not,
and how long it takes. ``python3 benchmarks/bench_fsw.py``."""

from __future__ import annotations

import re
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _run(label: str, source: Path) -> None:
    from signtrans.importers.fsw import import_fsw

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        report = import_fsw([source], Path(tmp) / "lex", license="see the source")
        seconds = time.perf_counter() - t0
    reasons = Counter(re.sub(r"S[0-9a-f]{5}|S[0-9a-f]{3}\b", "S…", p.message).split(" (")[0]
                      for p in report.problems)
    share = report.imported / report.signs if report.signs else 0.0
    print(f"{label}: {report.imported} of {report.signs} signs import ({100 * share:.2f} %) "
          f"as {len(report.entries)} entries, in {seconds:.1f} s "
          f"({1000 * seconds / max(1, report.signs):.1f} ms a sign)")
    for why, n in reasons.most_common():
        print(f"  {n:5d}  {why}")


def main() -> None:
    sys.path.insert(0, str(ROOT))
    try:
        import signwriting
    except ImportError:
        print("signwriting is not installed; nothing to measure")
        return
    _run("ČZJ, lexicon/tools/slovnik-cz-300.tsv", ROOT / "lexicon" / "tools" /
         "slovnik-cz-300.tsv")
    _run("DGS, signwriting/hamnosys/parallel.json",
         Path(signwriting.__file__).parent / "hamnosys" / "parallel.json")


if __name__ == "__main__":
    main()
