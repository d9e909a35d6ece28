"""The output of the lexicon stage: a plan, the ordered list of what the avatar will sign."""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["PlanItem", "PLAN_KINDS"]

PLAN_KINDS = ("sign", "compound", "fingerspelled", "number", "pause", "dropped", "skipped")


@dataclass(frozen=True)
class PlanItem:
    """One thing the avatar signs (or deliberately does not).

    Attributes:
        gloss: the gloss in capitals (``"JET"``, ``"JIHLAVA"``, ``"J-A-N"``, ``"21"``), or the
            pause's punctuation.
        kind: one of :data:`PLAN_KINDS`. ``dropped`` = a function word left out in the
            simplified mode; ``skipped`` = characters that cannot be signed (reported).
        span: ``(first, last + 1)`` indices of the source tokens in the token stream.
        surface: the source words as written (joined by spaces for multi-word entries).
        lemma: the lemma(s) looked up.
        clips: glosses of the clips to play, in order: one for a sign; the resolved leaves of a
            compound (``("J", "I", "HLAVA")``); the letters of a fingerspelled word
            (``("J", "A", "N")``, with ``"CH"`` as one letter and diacritics as their own
            letter entries such as ``"Á"``); empty for pause, dropped and skipped items.
        pause: seconds of stillness for a ``pause`` item (the sequencer's policy may scale it).
        note: a human-readable remark (why dropped or skipped, which characters, …).
        sentence: index of the sentence of the item's first token (for one-line-per-sentence
            output and subtitles).
        nonmanual: the sentence-level non-manual spans the item is part of
            (:data:`~signtrans.lexicon.nonmanual.NONMANUAL_MARKS`: ``yn-question``,
            ``wh-question``, ``negation``, ``affirmation``); the face and head carry them.
    """

    gloss: str
    kind: str
    span: tuple[int, int]
    surface: str = ""
    lemma: str = ""
    clips: tuple[str, ...] = field(default_factory=tuple)
    pause: float = 0.0
    note: str = ""
    sentence: int = 0
    nonmanual: tuple[str, ...] = field(default_factory=tuple)

    def to_json(self) -> dict:
        """A JSON-ready dict (the ``--json`` plan output)."""
        return {
            "gloss": self.gloss,
            "kind": self.kind,
            "span": list(self.span),
            "surface": self.surface,
            "lemma": self.lemma,
            "clips": list(self.clips),
            "pause": self.pause,
            "note": self.note,
            "sentence": self.sentence,
            "nonmanual": list(self.nonmanual),
        }
