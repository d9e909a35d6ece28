"""Lexicon data and authoring tools: how long the generator, a full check, and thumbnails take.

Figures only (never asserted in tests). Run: ``python3 benchmarks/run.py lexdata``.
"""

from __future__ import annotations

import shutil
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _timed(fn, repeat: int = 1) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    from signtrans.authoring_data import generate
    from signtrans.lexicon import Lexicon, check_lexicon

    lexicon = ROOT / "lexicon"
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "lexicon"
        shutil.copytree(lexicon, copy)
        t = _timed(lambda: generate(copy), repeat=3)
    files = sum(1 for _ in lexicon.rglob("*.xml"))
    print(f"generator (python -m signtrans.authoring_data): {t * 1000:.0f} ms for {files} files")
    t = _timed(lambda: check_lexicon(lexicon), repeat=3)
    print(f"lexicon check, every file read and validated: {t * 1000:.0f} ms")
    lex = Lexicon.load(lexicon)
    signs = [g for g, e in lex.entries.items() if e.kind == "sign"]
    t = _timed(lambda: [lex.clip(g) for g in signs])
    print(f"resolve all {len(signs)} sign clips (first read, cached after): {t * 1000:.0f} ms")

    try:
        from signtrans.authoring import contact_sheet

        with tempfile.TemporaryDirectory() as tmp:
            t = _timed(lambda: contact_sheet(lex, Path(tmp) / "n.png", only="letters",
                                             tile=(128, 128)))
        n = len(lex.letters)
        print(f"contact sheet, {n} letters at 128x128 (IK + render + label): {t:.1f} s, "
              f"{t / n * 1000:.0f} ms a thumbnail (incl. renderer set-up)")
    except Exception as e:  # noqa: BLE001 - no GL here: say so, keep the other figures
        print(f"contact sheet: skipped ({type(e).__name__}: {e})")


if __name__ == "__main__":
    main()
