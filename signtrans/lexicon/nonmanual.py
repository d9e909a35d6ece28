"""Sentence-level non-manual marks: questions, negation, affirmation (design §3.2).

The planner marks each plan item with the non-manual spans it belongs to
(:attr:`PlanItem.nonmanual`); the timeline turns the marks into brows and head movement:

* ``yn-question``: a sentence that ends in ``?`` and has no question word: raised brows and a
  slight forward head tilt over its signs;
* ``wh-question``: a question with a question word (:data:`QUESTION_WORDS`): lowered, drawn
  brows over its signs (whether or not it ends in ``?``: "Kde bydlíš." is still asked);
* ``negation``: NE, the negative pronouns and adverbs (:data:`NEGATIVE_WORDS`) and negated
  verbs (``nejedu``, ``nemám``, ``nevím``): a head shake over the negated sign. A negated
  verb that the simplified mode drops (``nejsem``) passes its shake to the next sign of the
  sentence (the previous one at the sentence end);
* ``affirmation``: ANO: a nod.

Marks are decided per sentence, so the planner buffers one sentence of items (at most
:data:`MAX_SENTENCE_ITEMS`; a longer run is passed on unmarked as questions, which is what a
run-on text without punctuation is not).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Iterator
from functools import lru_cache

from .plan import PlanItem

__all__ = ["NONMANUAL_MARKS", "QUESTION_WORDS", "NEGATIVE_WORDS", "mark_nonmanual",
           "is_negated"]

NONMANUAL_MARKS = ("yn-question", "wh-question", "negation", "affirmation")

#: Lemmas of the Czech question words (interrogative pronouns and adverbs).
QUESTION_WORDS = frozenset({
    "kdo", "co", "kde", "kdy", "jak", "proč", "kolik", "který", "čí", "jaký", "kam",
    "odkud", "kudy", "dokdy", "odkdy", "nač", "zač", "oč", "pročpak", "kolikátý",
})

#: Lemmas that negate by themselves (NE and the negative pronouns and adverbs).
NEGATIVE_WORDS = frozenset({
    "ne", "nikdo", "nic", "nikde", "nikdy", "nikam", "odnikud", "nijak", "žádný", "ničí",
    "ani",
})

AFFIRMATIVE_WORDS = frozenset({"ano", "jo", "jistě"})

#: Items buffered per sentence before the buffer is passed on unmarked as a question.
MAX_SENTENCE_ITEMS = 4096

_WORD_KINDS = ("sign", "compound", "fingerspelled", "number", "dropped")
_SIGNED = ("sign", "compound", "fingerspelled", "number")


@lru_cache(maxsize=4096)
def _rest_lemma(rest: str) -> str | None:
    from ..text import default_lemmatizer

    return default_lemmatizer().lemma(rest)


def is_negated(surface: str, lemma: str) -> bool:
    """Whether a word is a negated verb (or a negative word): ``nejedu``, ``nemám``, ``nikdo``.

    Czech negates a verb with the prefix ``ne-``, and the lemma is then the positive verb
    (``nemám`` → ``mít``): the word is negated when its lemma does not start with ``ne`` but
    the rest of the word after ``ne`` starts as the lemma does (the superlative ``nejlepší`` →
    ``dobrý`` does not), or the lemma is ``být`` (``nejsem``). Where the lemmatiser did not
    know the negated form (its lemma is the word itself), the rest of the word is looked up
    instead: ``nejedu`` → ``jedu`` → ``jet``.
    """
    s, lem = surface.lower(), lemma.lower()
    if lem in NEGATIVE_WORDS or s in NEGATIVE_WORDS:
        return True
    if not s.startswith("ne") or len(s) < 4:
        return False
    rest = s[2:]
    if not lem.startswith("ne"):
        return lem == "být" or lem[:1] == rest[:1]
    if lem != s:
        return False  # a word of its own that starts with ne (nemocnice, neděle)
    found = _rest_lemma(rest)
    # the rest must be a verb form the lemmatiser knows (an infinitive lemma), not itself
    return bool(found) and found != rest and found.endswith(("t", "ci"))


def _sentence_marks(items: list[PlanItem]) -> list[tuple[str, ...]]:
    words = [i for i in items if i.kind in _WORD_KINDS]
    lemmas = {w for i in words for w in (i.lemma.lower().split() + i.surface.lower().split())}
    question = any(i.kind == "pause" and "?" in i.gloss for i in items)
    wh = bool(lemmas & QUESTION_WORDS)
    sentence_mark = ("wh-question",) if wh else ("yn-question",) if question else ()
    marks: list[list[str]] = [[] for _ in items]
    signed = [k for k, i in enumerate(items) if i.kind in _SIGNED]
    pending_negation = False
    for k, item in enumerate(items):
        if item.kind not in _WORD_KINDS:
            continue
        if sentence_mark and item.kind in _SIGNED:
            marks[k].extend(sentence_mark)
        neg = any(is_negated(s, lem) for s, lem in zip(
            item.surface.split() or [item.surface], item.lemma.split() or [item.lemma],
            strict=False))
        if item.kind == "dropped":
            pending_negation = pending_negation or neg
            continue
        if neg or pending_negation:
            marks[k].append("negation")
            pending_negation = False
        if item.lemma.lower() in AFFIRMATIVE_WORDS or item.gloss == "ANO":
            marks[k].append("affirmation")
    if pending_negation and signed:  # a dropped negated verb at the sentence end
        last = signed[-1]
        if "negation" not in marks[last]:
            marks[last].append("negation")
    return [tuple(m) for m in marks]


def mark_nonmanual(items: Iterable[PlanItem]) -> Iterator[PlanItem]:
    """The items with their :attr:`~PlanItem.nonmanual` marks, sentence by sentence."""
    buf: list[PlanItem] = []

    def flush() -> Iterator[PlanItem]:
        for item, marks in zip(buf, _sentence_marks(buf), strict=True):
            yield dataclasses.replace(item, nonmanual=marks) if marks else item
        buf.clear()

    for item in items:
        if buf and item.sentence != buf[-1].sentence:
            yield from flush()
        buf.append(item)
        if len(buf) >= MAX_SENTENCE_ITEMS:
            yield from buf
            buf.clear()
    yield from flush()
