"""Planning speed: the 1,000 PUD sentences after start-up, and a cold plan in a fresh process.

Targets (issue 5): all PUD sentences planned in under 1 s once the lexicon and the
lemmatiser are loaded; a cold ``signtrans --gloss "Jedu do Jihlavy"`` under 0.5 s wall — here
measured as a fresh ``python3 -c`` that loads the bundled lexicon and prints the glosses (the
CLI's own figure is in ``bench_cli.py``). Also: the lexicon's load and full check, and the
plan of the PUD tokens with gold lemmas (the lexicon stage alone, no text stage).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: The PUD corpus: the workspace's shared copy where there is one, else the copy shipped with
#: the tests (tests/data/corpus/README.md: source and CC BY-SA 4.0 licence).
CORPUS = ROOT.parent / "shared" / "corpus" / "cs_pud-ud-test.conllu"
if not CORPUS.exists():
    CORPUS = ROOT / "tests" / "data" / "corpus" / "cs_pud-ud-test.conllu"

COLD = (
    "from signtrans.lexicon import Lexicon, Planner, format_gloss\n"
    "from signtrans.paths import default_lexicon_dir\n"
    "print(format_gloss(Planner(Lexicon.load(default_lexicon_dir())).plan('Jedu do Jihlavy')))\n"
)


def _best(f, repeat: int = 5) -> tuple[float, float]:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def main() -> None:
    sys.path.insert(0, str(ROOT))
    from signtrans.lexicon import Lexicon, Planner
    from signtrans.lexicon.coverage import conllu_tokens
    from signtrans.paths import default_lexicon_dir
    from signtrans.text.conllu import read_conllu

    directory = default_lexicon_dir()
    best, median = _best(lambda: Lexicon.load(directory))
    print(f"lexicon load (index.txt only):     {1000 * best:7.1f} ms best, {1000 * median:.1f} ms median")
    lex = Lexicon.load(directory)
    t0 = time.perf_counter()
    problems = lex.check()
    print(f"lexicon check (every file):        {1000 * (time.perf_counter() - t0):7.1f} ms, "
          f"{len(lex.entries)} entries, {len(problems)} problems")

    if not CORPUS.exists():
        print(f"corpus not found at {CORPUS}; skipping the PUD figures")
    else:
        texts = [text for text, _ in read_conllu(CORPUS)]
        gold = list(conllu_tokens(CORPUS))
        planner = Planner(lex)
        best, median = _best(lambda: sum(1 for _ in planner.plan_tokens(gold)))
        print(f"plan PUD, gold tokens ({len(gold)}): {best:7.3f} s best, {median:.3f} s median "
              "(lexicon stage only)")
        t0 = time.perf_counter()
        list(planner.plan("Jedu do Jihlavy."))  # start-up: the lemmatiser's data
        print(f"start-up (first plan, lemmatiser): {time.perf_counter() - t0:7.3f} s")

        def plan_all():
            n = 0
            for text in texts:
                for _ in planner.plan(text):
                    n += 1
            return n

        best, median = _best(plan_all, repeat=3)
        print(f"plan 1,000 PUD sentences:          {best:7.3f} s best, {median:.3f} s median "
              f"(target < 1 s; text + lexicon stages)")

    walls = []
    out = ""
    for _ in range(5):
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-c", COLD], cwd=ROOT, capture_output=True,
                              text=True, check=False)
        walls.append(time.perf_counter() - t0)
        out = proc.stdout.strip() or proc.stderr.strip().splitlines()[-1:]
    print(f"cold plan in a fresh process:      {min(walls):7.3f} s best, "
          f"{statistics.median(walls):.3f} s median (target < 0.5 s) -> {out}")
    walls = []
    for _ in range(5):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", "pass"], check=False)
        walls.append(time.perf_counter() - t0)
    print(f"  (bare python3 -c pass:           {min(walls):7.3f} s best)")


if __name__ == "__main__":
    main()
