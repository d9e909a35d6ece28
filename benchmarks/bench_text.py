"""Text-stage figures: index build, cold look-up, PUD throughput, lemma accuracy, 10 MB stream.

Run directly (``python3 benchmarks/bench_text.py``) or through ``benchmarks/run.py``. Cold
figures are separate processes, each the median of several runs; the index is built into a
temporary cache directory so that the user's cache is neither used nor disturbed.
"""

from __future__ import annotations

import os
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

_COLD = """
import time
t = time.perf_counter()
from signtrans.text import tokenize
tokens = list(tokenize("Jedu do Jihlavy"))
assert [x.lemma for x in tokens] == ["jet", "do", "Jihlava"], tokens
print(time.perf_counter() - t)
"""

_COLD_MEMORY = """
import time
t = time.perf_counter()
from signtrans.text import Analyzer, OverridingLemmatizer, SimplemmaLemmatizer
analyzer = Analyzer(OverridingLemmatizer(SimplemmaLemmatizer(False)))
tokens = list(analyzer.tokens("Jedu do Jihlavy"))
assert [x.lemma for x in tokens] == ["jet", "do", "Jihlava"], tokens
print(time.perf_counter() - t)
"""

_STREAM = """
import random, resource, sys, time
from signtrans.text import read_conllu, tokenize
texts = [t for t, _ in read_conllu(sys.argv[1])]
rnd = random.Random(1)
def lines():
    size = 0
    while size < 10_000_000:
        line = rnd.choice(texts) + "\\n"
        size += len(line.encode())
        yield line
def peak_mib():
    # VmHWM starts afresh at exec; ru_maxrss would include the parent's peak before the fork.
    try:
        with open("/proc/self/status") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
before = peak_mib()
t = time.perf_counter()
count = sum(1 for _ in tokenize(lines()))
print(count, time.perf_counter() - t, before, peak_mib())
"""


def _run(code: str, env: dict[str, str], *args: str) -> str:
    out = subprocess.run([sys.executable, "-c", code, *args], env=env, cwd=ROOT, check=True,
                         capture_output=True, text=True)
    return out.stdout.strip()


def _wall(code: str, env: dict[str, str], runs: int = 7) -> tuple[float, float]:
    """Median whole-process wall time and median in-process time of ``code``."""
    walls, inner = [], []
    for _ in range(runs):
        t = time.perf_counter()
        inner.append(float(_run(code, env)))
        walls.append(time.perf_counter() - t)
    return statistics.median(walls), statistics.median(inner)


def main() -> None:
    sys.path.insert(0, str(ROOT))
    from signtrans.text import (
        Analyzer,
        OverridingLemmatizer,
        SimplemmaLemmatizer,
        lemma_accuracy,
        read_conllu,
    )
    from signtrans.text.lemmatize import build_index, index_path

    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "XDG_CACHE_HOME": cache, "PYTHONPATH": str(ROOT)}
        target = index_path(Path(cache) / "signtrans")
        t = time.perf_counter()
        build_index(target)
        build = time.perf_counter() - t
        print(f"index build (decode simplemma cs, sort, write):  {build:.2f} s, "
              f"{target.stat().st_size / 2**20:.1f} MiB")

        empty = statistics.median(
            _timed([sys.executable, "-c", "pass"], env) for _ in range(7))
        wall, inner = _wall(_COLD, env)
        print(f"cold process, tokenize+lemmatise 'Jedu do Jihlavy' (index): "
              f"{wall * 1000:.0f} ms wall ({inner * 1000:.0f} ms after interpreter start; "
              f"bare interpreter {empty * 1000:.0f} ms)")
        wall_mem, inner_mem = _wall(_COLD_MEMORY, env, runs=3)
        print(f"cold process, same with simplemma's in-memory dictionary: "
              f"{wall_mem * 1000:.0f} ms wall ({inner_mem * 1000:.0f} ms in process)")

        if not CORPUS.exists():
            print(f"corpus not found at {CORPUS}: skipping the PUD figures")
            return
        texts = [text for text, _ in read_conllu(CORPUS)]
        lemmatizer = SimplemmaLemmatizer(Path(cache) / "signtrans")
        analyzer = Analyzer(OverridingLemmatizer(lemmatizer))
        list(analyzer.tokens("Jedu do Jihlavy"))  # start-up: open the index
        t = time.perf_counter()
        count = sum(len(list(analyzer.tokens(text))) for text in texts)
        first = time.perf_counter() - t
        second = float("inf")
        for _ in range(3):  # best of three: the machine is shared
            t = time.perf_counter()
            sum(len(list(analyzer.tokens(text))) for text in texts)
            second = min(second, time.perf_counter() - t)
        print(f"PUD, 1000 sentences, {count} tokens, tokenise+lemmatise after start-up: "
              f"{first * 1000:.0f} ms first pass, {second * 1000:.0f} ms with the word cache warm")

        plain = lemma_accuracy(CORPUS, lemmatizer.lemma)
        fixed = lemma_accuracy(CORPUS, OverridingLemmatizer(lemmatizer).lemma)
        initial = lemma_accuracy(CORPUS, OverridingLemmatizer(lemmatizer).lemma,
                                 initial_lower=True)
        print(f"lemma accuracy on PUD ({plain.total} words, punctuation excluded): "
              f"simplemma {plain.ratio:.2%}, with overrides {fixed.ratio:.2%} "
              f"(+{fixed.correct - plain.correct} words), with overrides and sentence-initial "
              f"lower-casing as the Analyzer does {initial.ratio:.2%}  [bar: >= 93.9 %]")

        right, compared, words = _analyzer_accuracy(analyzer, CORPUS)
        print(f"lemma accuracy of the whole text stage on the PUD sentences as written: "
              f"{right / compared:.2%} of the {compared} gold words that are word tokens "
              f"({words - compared} of {words} are numbers, symbols, abbreviations or contractions)")

        from signtrans.text import sentence_split_accuracy

        split = sentence_split_accuracy(CORPUS, analyzer.tokens)
        print(f"sentence boundaries in the 1000 PUD sentences joined by spaces: precision "
              f"{split.precision:.2%}, recall {split.recall:.2%} ({split.found} of {split.gold})")

        # Hostile input: runs that a careless pattern rescans to their end at every position.
        times = []
        for count in (10_000, 40_000):
            t = time.perf_counter()
            for unit in ("a.", "a.b@", "1. ", "-1"):
                sum(1 for _ in analyzer.tokens(unit * count))
            times.append(time.perf_counter() - t)
        print(f"hostile runs ('a.', 'a.b@', '1. ', '-1') x 10k: {times[0]:.2f} s, x 40k: "
              f"{times[1]:.2f} s (ratio {times[1] / times[0]:.1f}; 4 = linear)")

        tokens, seconds, before, peak = _run(_STREAM, env, str(CORPUS)).split()
        print(f"10 MB text streamed line by line: {int(tokens)} tokens in {float(seconds):.1f} s, "
              f"peak RSS {float(peak):.0f} MiB (before: {float(before):.0f} MiB)  "
              f"[bar: < 300 MB]")


def _analyzer_accuracy(analyzer, path: Path) -> tuple[int, int, int]:
    """Lemma accuracy of the whole text stage on running text: each PUD sentence is tokenised
    as written, and every gold word whose form is one of our plain word tokens is compared.

    Returns ``(correct, compared, gold words)`` (punctuation excluded).
    """
    from signtrans.text import gold_lemma, read_conllu

    correct = compared = total = 0
    for text, words in read_conllu(path):
        # Ordinary words only: "%" → procento is meant to differ from the gold "%".
        by_start = {t.start: t for t in analyzer.tokens(text) if t.kind == "word" and not t.subkind}
        position = 0
        for form, lemma, upos in words:
            if upos == "PUNCT":
                continue
            total += 1
            found = text.find(form, position)
            if found < 0:
                continue  # a syntactic word of a contraction ("abychom" = aby + bychom)
            position = found + len(form)
            token = by_start.get(found)
            if token is None or token.surface != form:
                continue  # merged into a number, an abbreviation, or split differently
            compared += 1
            correct += token.lemma.lower() == gold_lemma(lemma).lower()
    return correct, compared, total


def _timed(command: list[str], env: dict[str, str]) -> float:
    t = time.perf_counter()
    subprocess.run(command, env=env, check=True)
    return time.perf_counter() - t


if __name__ == "__main__":
    main()
