"""Reading CoNLL-U treebanks (Universal Dependencies) as a stream, and lemma accuracy on them.

Only what the text stage needs is read: each sentence's text and its syntactic words' FORM,
LEMMA and UPOS. Multi-word token lines (``3-4 aby``) and empty nodes (``8.1``) are skipped, so
that the words are the syntactic words the gold lemmas belong to.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputFileError

__all__ = [
    "read_conllu",
    "gold_lemma",
    "LemmaAccuracy",
    "lemma_accuracy",
    "SentenceSplit",
    "sentence_split_accuracy",
]

Word = tuple[str, str, str]


def read_conllu(path: str | os.PathLike[str]) -> Iterator[tuple[str, list[Word]]]:
    """Yield ``(text, [(form, lemma, upos), …])`` for each sentence of a CoNLL-U file.

    ``text`` is the sentence's ``# text =`` comment, or its forms joined by spaces (as the
    ``SpaceAfter=No`` flags say) where the comment is missing. The file is read line by line, so
    any size streams in constant memory.

    Raises:
        InputFileError: the file cannot be opened or decoded, or a word line does not have the
            ten tab-separated columns (the message names the file and line).
    """
    path = Path(path)
    try:
        handle = open(path, encoding="utf-8", newline="")
    except OSError as err:
        raise InputFileError(f"cannot read: {err.strerror or err}", path) from None
    with handle:
        text: str | None = None
        words: list[Word] = []
        glued: list[str] = []
        range_end = 0
        line_no = 0
        try:
            for line_no, line in enumerate(handle, start=1):
                line = line.rstrip("\r\n")
                if not line.strip():
                    if words:
                        yield (text if text is not None else "".join(glued).rstrip(), words)
                    text, words, glued, range_end = None, [], [], 0
                    continue
                if line.startswith("#"):
                    key, sep, value = line[1:].partition("=")
                    if sep and key.strip() == "text":
                        text = value.strip()
                    continue
                columns = line.split("\t")
                if len(columns) != 10:
                    raise InputFileError(
                        f"expected 10 tab-separated columns, found {len(columns)}",
                        path,
                        line_no,
                    )
                ident = columns[0]
                if "-" in ident:
                    # A multi-word token ("aby" = "aby" + "by") is written once in the text.
                    glued.append(columns[1] + _space_after(columns[9]))
                    last = ident.partition("-")[2]
                    range_end = int(last) if last.isdigit() else range_end
                    continue
                if "." in ident:
                    continue
                if not ident.isdigit():
                    raise InputFileError(f"bad word id {ident!r}", path, line_no)
                words.append((columns[1], columns[2], columns[3]))
                if int(ident) > range_end:
                    glued.append(columns[1] + _space_after(columns[9]))
        except UnicodeDecodeError as err:
            raise InputFileError(f"not UTF-8 text ({err.reason})", path, line_no + 1) from None
        if words:
            yield (text if text is not None else "".join(glued).rstrip(), words)


def _space_after(misc: str) -> str:
    return "" if "SpaceAfter=No" in misc.split("|") else " "


_TECHNICAL_SUFFIX = re.compile(r"(?:_.*|`.*|(?<=[^\W\d_]{2})-\d+|[;:][A-Za-z].*)$")


def gold_lemma(lemma: str) -> str:
    """A gold LEMMA without PDT-style technical suffixes (``km`kilometr`` → ``km``,
    ``Curie;S_`` → ``Curie``, ``stát-1`` → ``stát``), as the lemma accuracy compares it."""
    if len(lemma) > 1:
        stripped = _TECHNICAL_SUFFIX.sub("", lemma)
        if stripped:
            return stripped
    return lemma


@dataclass(frozen=True)
class LemmaAccuracy:
    """Lemma accuracy over the words of a treebank (punctuation excluded).

    Attributes:
        correct: words whose predicted lemma equals the gold one (case-insensitively).
        total: words compared.
    """

    correct: int
    total: int

    @property
    def ratio(self) -> float:
        """``correct / total`` (0 for an empty file)."""
        return self.correct / self.total if self.total else 0.0


def lemma_accuracy(
    path: str | os.PathLike[str],
    lemma: Callable[[str], str | None],
    *,
    initial_lower: bool = False,
) -> LemmaAccuracy:
    """Compare ``lemma(form)`` (the form itself where it returns ``None``) with the gold LEMMA
    of every non-punctuation word of the CoNLL-U file at ``path``.

    With ``initial_lower``, a capitalised first word of a sentence is looked up in lower case
    first, as :class:`~signtrans.text.Analyzer` does.
    """
    correct = total = 0
    for _text, words in read_conllu(path):
        first = True
        for form, gold, upos in words:
            if upos == "PUNCT":
                continue
            total += 1
            predicted = None
            if initial_lower and first and form[:1].isupper():
                predicted = lemma(form.lower())
            first = False
            predicted = predicted or lemma(form) or form
            if predicted.lower() == gold_lemma(gold).lower():
                correct += 1
    return LemmaAccuracy(correct, total)


@dataclass(frozen=True)
class SentenceSplit:
    """How well sentence boundaries are found in a treebank's sentences joined by spaces.

    Attributes:
        found: boundaries found where the treebank has one.
        predicted: boundaries found in all.
        gold: boundaries the treebank has (sentences − 1).
    """

    found: int
    predicted: int
    gold: int

    @property
    def precision(self) -> float:
        return self.found / self.predicted if self.predicted else 1.0

    @property
    def recall(self) -> float:
        return self.found / self.gold if self.gold else 1.0


def sentence_split_accuracy(path: str | os.PathLike[str], tokens: Callable) -> SentenceSplit:
    """Join the sentences of a CoNLL-U file with spaces, tokenise the result with ``tokens``
    (text → tokens with ``sentence`` and ``end``) and compare the sentence boundaries found
    with the treebank's."""
    texts = [text for text, _ in read_conllu(path)]
    joined = " ".join(texts)
    gold: set[int] = set()
    position = 0
    for text in texts[:-1]:
        position += len(text)
        gold.add(position)
        position += 1
    predicted: set[int] = set()
    sentence = last_end = None
    for token in tokens(joined):
        if sentence is not None and token.sentence != sentence:
            predicted.add(last_end)
        sentence, last_end = token.sentence, token.end
    return SentenceSplit(len(gold & predicted), len(predicted), len(gold))
