"""Coverage: how much of a text a lexicon signs, and what a lexicographer should add next.

``coverage(path)`` plans a plain-text or CoNLL-U file and counts its *words* (word and number
tokens; punctuation and symbols are not words) by what the plan does with them: signed (a sign
or a compound), number, fingerspelled, dropped (simplified mode) or skipped. The most
frequent fingerspelled lemmas are the list to author next.

For CoNLL-U the file's own words and gold lemmas are used (UPOS ``PUNCT`` → punctuation,
``NUM`` written in digits → a number, ``SYM`` → a symbol, ``PROPN`` → a proper noun), so the
figures measure the lexicon, not the lemmatiser. Plain text goes through the planner's
analyzer (tokeniser and lemmatiser), paragraph by paragraph, so any size streams.
"""

from __future__ import annotations

import os
import re
from collections import Counter
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import InputFileError

if TYPE_CHECKING:
    from ..text.tokens import Token
    from .lexicon import Lexicon

__all__ = ["CoverageReport", "coverage", "COVERAGE_CLASSES", "conllu_tokens"]

#: What a word can become, in report order.
COVERAGE_CLASSES = ("signed", "number", "fingerspelled", "dropped", "skipped")
_CLASS_OF_KIND = {
    "sign": "signed",
    "compound": "signed",
    "number": "number",
    "fingerspelled": "fingerspelled",
    "dropped": "dropped",
    "skipped": "skipped",
}
#: Plain text is planned in pieces of about this many characters, cut at paragraph or line
#: breaks, so that memory stays flat for any file size.
_CHUNK = 1 << 16
_CONLLU_LINE = re.compile(r"^\d+(?:[-.]\d+)?\t(?:[^\t\n]*\t){8}[^\t\n]*$", re.MULTILINE)


@dataclass
class CoverageReport:
    """Counts of a coverage run.

    Attributes:
        source: the file measured.
        mode: the planner mode (``"simplified"`` or ``"signed"``).
        sentences: sentences read (those with at least one token).
        words: words counted (word and number tokens).
        counts: :data:`COVERAGE_CLASSES` → words.
        fingerspelled: lemma → how often it was fingerspelled.
        skipped_chars: character → how often it could not be signed.
        forms: of the signed and number words, how many have a ``sourced`` sign (from a
            dictionary) and how many a ``provisional`` one (design §3.1).
        provisional: lemma → how often it was signed with a provisional sign (the list of
            placeholders to replace next).
    """

    source: str
    mode: str
    sentences: int = 0
    words: int = 0
    counts: dict[str, int] = field(default_factory=lambda: dict.fromkeys(COVERAGE_CLASSES, 0))
    fingerspelled: Counter = field(default_factory=Counter)
    skipped_chars: Counter = field(default_factory=Counter)
    forms: dict[str, int] = field(default_factory=lambda: {"sourced": 0, "provisional": 0})
    provisional: Counter = field(default_factory=Counter)

    def share(self, cls: str) -> float:
        """The share (0–1) of words in class ``cls``."""
        return self.counts.get(cls, 0) / self.words if self.words else 0.0

    def form_share(self, form: str) -> float:
        """The share (0–1) of the signed and number words whose sign is ``form``
        (``"sourced"`` or ``"provisional"``)."""
        total = sum(self.forms.values())
        return self.forms.get(form, 0) / total if total else 0.0

    def top(self, n: int = 20) -> list[tuple[str, int]]:
        """The ``n`` most frequently fingerspelled lemmas with their counts."""
        return self.fingerspelled.most_common(n)

    def to_json(self, top: int = 20) -> dict:
        return {
            "source": self.source,
            "mode": self.mode,
            "sentences": self.sentences,
            "words": self.words,
            "counts": dict(self.counts),
            "shares": {c: self.share(c) for c in COVERAGE_CLASSES},
            "distinct_fingerspelled": len(self.fingerspelled),
            "top_fingerspelled": [{"lemma": lemma, "count": n} for lemma, n in self.top(top)],
            "skipped_characters": dict(self.skipped_chars.most_common()),
            "forms": dict(self.forms),
            "form_shares": {f: self.form_share(f) for f in self.forms},
            "top_provisional": [{"lemma": lemma, "count": n}
                                for lemma, n in self.provisional.most_common(top)],
        }

    def format(self, top: int = 20) -> str:
        """A human-readable report."""
        lines = [
            f"{self.source}: {self.words} words in {self.sentences} "
            f"{'sentences' if self.sentences != 1 else 'sentence'} ({self.mode} mode)"
        ]
        for c in COVERAGE_CLASSES:
            lines.append(f"  {c:<14} {self.counts[c]:>8}  {100 * self.share(c):5.1f} %")
        if sum(self.forms.values()):
            lines.append("signed and number words by the form of their sign:")
            for f in ("sourced", "provisional"):
                lines.append(f"  {f:<14} {self.forms[f]:>8}  {100 * self.form_share(f):5.1f} %")
        if self.fingerspelled and top > 0:
            lines.append(
                f"most frequent fingerspelled lemmas ({len(self.fingerspelled)} distinct):"
            )
            width = max(len(lemma) for lemma, _ in self.top(top))
            for lemma, n in self.top(top):
                lines.append(f"  {lemma:<{width}} {n:>6}")
        if self.provisional and top > 0:
            common = ", ".join(f"{lemma} ×{n}" for lemma, n in self.provisional.most_common(
                min(top, 10)))
            lines.append(f"most frequent lemmas with a provisional sign: {common}")
        if self.skipped_chars:
            # Every unsignable character is listed: nothing the text holds is silently lost.
            chars = ", ".join(f"{c!r} ×{n}" for c, n in self.skipped_chars.most_common())
            lines.append(f"characters that cannot be signed: {chars}")
        return "\n".join(lines)


def _is_conllu(path: Path) -> bool:
    if path.suffix.lower() in (".conllu", ".conll"):
        return True
    try:
        with open(path, "rb") as f:
            head = f.read(8192).decode("utf-8", errors="replace")
    except OSError:
        return False
    return bool(_CONLLU_LINE.search(head))


def conllu_tokens(path: str | os.PathLike[str]) -> Iterator[Token]:
    """The words of a CoNLL-U file as tokens with the gold lemmas (see the module docstring)."""
    from ..text.conllu import gold_lemma, read_conllu
    from ..text.tokens import Token

    offset = 0
    for sentence, (_text, words) in enumerate(read_conllu(path)):
        for form, lemma, upos in words:
            lemma = gold_lemma(lemma) if lemma and lemma != "_" else form
            end = offset + len(form)
            if upos == "PUNCT":
                yield Token(form, form, form, "punct", offset, end, sentence)
            elif upos == "SYM" and not any(c.isalnum() for c in form):
                yield Token(form, form, form, "symbol", offset, end, sentence)
            elif upos == "NUM" and form[:1].isdigit():
                value = form.replace("\u00a0", "").replace(" ", "")
                yield Token(form, form, value, "number", offset, end, sentence, value=value)
            else:
                proper = upos == "PROPN"
                norm = form if proper else form.lower()
                yield Token(form, norm, lemma, "word", offset, end, sentence, proper)
            offset = end + 1


def _chunks(path: Path) -> Iterator[str]:
    """Plain text in paragraph-aligned pieces of about :data:`_CHUNK` characters."""
    try:
        handle = open(path, encoding="utf-8-sig", newline=None)
    except OSError as e:
        raise InputFileError(f"cannot read: {e.strerror or e}", path=path) from None
    with handle:
        buf: list[str] = []
        size = 0
        line_no = 0
        try:
            for line_no, line in enumerate(handle, start=1):  # noqa: B007 (used in the error)
                buf.append(line)
                size += len(line)
                if (not line.strip() and size > 0) or size >= _CHUNK:
                    text = "".join(buf)
                    buf, size = [], 0
                    if text.strip():
                        yield text
        except UnicodeDecodeError as e:
            raise InputFileError(f"not UTF-8 text ({e.reason})", path=path, line=line_no + 1) from None
        text = "".join(buf)
        if text.strip():
            yield text


def coverage(
    path: str | os.PathLike[str],
    *,
    lexicon: Lexicon | None = None,
    mode: str = "simplified",
    spell: str = "lemma",
    analyzer=None,
) -> CoverageReport:
    """Measure how ``lexicon`` (default: the bundled one) covers the text in ``path``.

    Raises:
        InputFileError: the file is missing, unreadable or malformed.
        LexiconError: the lexicon cannot be loaded.
    """
    from .lexicon import Lexicon
    from .planner import Planner

    path = Path(path)
    if not path.is_file():
        raise InputFileError("no such file" if not path.exists() else "not a file", path=path)
    if lexicon is None:
        from ..paths import default_lexicon_dir

        lexicon = Lexicon.load(default_lexicon_dir())
    planner = Planner(lexicon, mode=mode, spell=spell, analyzer=analyzer)
    report = CoverageReport(os.fspath(path), mode)
    if _is_conllu(path):
        _count(report, planner, conllu_tokens(path))
    else:
        for chunk in _chunks(path):
            _count(report, planner, planner.analyzer(chunk))
    return report


def _count(report: CoverageReport, planner, tokens: Iterable[Token]) -> None:
    kinds: dict[int, str] = {}
    sentences: set[int] = set()

    def recorded() -> Iterator[Token]:
        for i, tok in enumerate(tokens):
            kinds[i] = tok.kind
            yield tok

    forms: dict[str, str] = {}  # gloss → its form, read once per gloss

    def form(item) -> str:
        if item.gloss not in forms:
            lex = planner.lexicon
            glosses = (item.gloss,) if item.gloss in lex.entries else item.clips
            kinds = {lex.provenance(g) for g in glosses}
            forms[item.gloss] = "sourced" if kinds == {"sourced"} else "provisional"
        return forms[item.gloss]

    done = 0  # tokens before this index are counted
    for item in planner.plan_tokens(recorded()):
        first, last = item.span
        cls = _CLASS_OF_KIND.get(item.kind)
        if item.kind == "skipped":
            report.skipped_chars.update(item.gloss)
        for i in range(max(first, done), last):
            kind = kinds.pop(i, None)
            if kind in ("word", "number") and cls is not None:
                report.words += 1
                report.counts[cls] += 1
                if cls == "fingerspelled":
                    report.fingerspelled[item.lemma or item.surface] += 1
                elif cls in ("signed", "number"):
                    f = form(item)
                    report.forms[f] += 1
                    if f == "provisional":
                        report.provisional[item.lemma or item.surface] += 1
        done = max(done, last)
        sentences.add(item.sentence)
    report.sentences += len(sentences)
