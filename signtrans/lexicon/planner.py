"""Lookup and planning: tokens → plan items.

For each word, in order (design §1, stage 2):

1. the longest multi-word entry on the lemma sequence starting here ("dobrý den");
2. in the simplified mode, a listed function word is *dropped* (kept in the plan as such);
3. the entry of the lemma (``Token.lexeme``: for pronouns the one that keeps person and
   number, ``nás`` → ``my``), then of the surface form (exact, then ignoring case; a proper
   noun only exactly, so that the surname Hlava is not the sign HLAVA);
4. fingerspelling of the base form (the lemma; ``spell="surface"`` spells the word as written).

Numbers become ``number`` items: the lexicon's number entry for the value if it has one
(``numbers/21.xml``), otherwise the value's digits, each by its number entry (``2 1``);
separators in the value (decimal comma, the colon of a time, the dashes of a date) only
separate digit groups and are named in the note. Punctuation becomes ``pause`` items with
lengths :data:`PAUSES`; symbols and characters that cannot be fingerspelled become ``skipped``
items that name them. Nothing in the input is silently lost.

Planning is streaming: tokens are consumed lazily with a look-ahead of the longest
multi-word entry, so a text of any length plans in constant memory.
"""

from __future__ import annotations

import re
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from typing import TYPE_CHECKING

from ..errors import OptionError
from .fingerspell import Spelling, describe_chars, spell
from .plan import PlanItem

if TYPE_CHECKING:
    from ..text.tokens import Token
    from .lexicon import Entry, Lexicon

__all__ = ["Planner", "PAUSES", "MODES", "SPELL_FORMS", "pause_kind", "format_gloss"]

MODES = ("simplified", "signed")
SPELL_FORMS = ("lemma", "surface")

#: Seconds of stillness per kind of punctuation (the sequencer may scale them with the speed).
#: A question is held longest (the face and the last sign carry it), a sentence end less, a
#: clause break (; : – …) less again, a comma least; quotes and brackets do not pause.
PAUSES = {
    "question": 0.8,
    "sentence": 0.6,
    "clause": 0.4,
    "comma": 0.25,
    "other": 0.0,
}


def pause_kind(punct: str) -> str:
    """The :data:`PAUSES` key of a punctuation token (``"?!"`` counts as a question)."""
    if "?" in punct or "¿" in punct:
        return "question"
    if "…" in punct or punct.startswith(".."):
        return "clause"
    if any(c in punct for c in ".!¡"):
        return "sentence"
    if any(c in punct for c in ":;–—"):
        return "clause"
    if "," in punct:
        return "comma"
    return "other"


#: Fingerspelled forms remembered per planner (names recur in a text); cleared when full.
_SPELL_CACHE = 1 << 14
_DIGITS_RE = re.compile(r"[0-9]+|[^0-9]+")


class Planner:
    """Turns text (or tokens) into a plan with one lexicon.

    Args:
        lexicon: the :class:`~signtrans.lexicon.Lexicon` to look words up in.
        mode: ``"simplified"`` (default; drops the lexicon's function words) or ``"signed"``
            (signed Czech: every word).
        spell: what fingerspelling spells: ``"lemma"`` (the base form, default) or
            ``"surface"`` (the word as written).
        analyzer: text → tokens; default :func:`signtrans.text.tokenize`.
    """

    def __init__(
        self,
        lexicon: Lexicon,
        *,
        mode: str = "simplified",
        spell: str = "lemma",
        analyzer: Callable[[str], Iterable[Token]] | None = None,
    ) -> None:
        if mode not in MODES:
            raise OptionError(f"unknown mode {mode!r} (use one of: {', '.join(MODES)})")
        if spell not in SPELL_FORMS:
            raise OptionError(f"unknown spelling form {spell!r} (use one of: {', '.join(SPELL_FORMS)})")
        self.lexicon = lexicon
        self.mode = mode
        self.spell = spell
        self._analyzer = analyzer
        self._spellings: dict[str, Spelling] = {}

    @property
    def analyzer(self) -> Callable[[str], Iterable[Token]]:
        if self._analyzer is None:
            try:
                from ..text import tokenize
            except ImportError:  # the package may not re-export it
                from ..text.analyzer import tokenize

            self._analyzer = tokenize
        return self._analyzer

    def plan(self, text: str | Iterable[str]) -> Iterator[PlanItem]:
        """The plan of ``text``, item by item. The default analyzer also takes an iterable of
        text pieces (lines of a big file), which streams."""
        return self.plan_tokens(self.analyzer(text))

    def plan_tokens(self, tokens: Iterable[Token]) -> Iterator[PlanItem]:
        """The plan of a token stream, item by item (spans index the stream from 0), with
        the sentence-level non-manual marks (:func:`~.nonmanual.mark_nonmanual`)."""
        from .nonmanual import mark_nonmanual

        return mark_nonmanual(self._plan_tokens(tokens))

    def _plan_tokens(self, tokens: Iterable[Token]) -> Iterator[PlanItem]:
        it = iter(tokens)
        window = max(1, self.lexicon.max_words)
        buf: deque[Token] = deque()
        pos = 0
        exhausted = False
        while True:
            while not exhausted and len(buf) < window:
                try:
                    buf.append(next(it))
                except StopIteration:
                    exhausted = True
            if not buf:
                return
            used, items = self._step(buf, pos)
            yield from items
            for _ in range(used):
                buf.popleft()
            pos += used

    # -------------------------------------------------------------------------------- steps

    def _step(self, buf: deque[Token], pos: int) -> tuple[int, list[PlanItem]]:
        tok = buf[0]
        span = (pos, pos + 1)
        if tok.kind == "punct":
            kind = pause_kind(tok.surface)
            return 1, [PlanItem(tok.surface, "pause", span, tok.surface, tok.lemma,
                                pause=PAUSES[kind], note=kind, sentence=tok.sentence)]
        if tok.kind == "number":
            return 1, [self._number(tok, span)]
        if tok.kind != "word":
            if getattr(tok, "subkind", "") in ("url", "email"):
                # Addresses are spelled as written: their letters are the content.
                return 1, self._fingerspelled(tok, span, tok.surface)
            return 1, [self._skipped(tok, span, tok.surface, "cannot be signed")]

        # 1. the longest multi-word entry
        starts = self.lexicon.multiword_starts
        longest = self.lexicon.max_words if (
            tok.lexeme.lower() in starts or tok.norm.lower() in starts) else 1
        for n in range(min(len(buf), longest), 1, -1):
            toks = [buf[i] for i in range(n)]
            if any(t.kind != "word" or t.sentence != tok.sentence for t in toks):
                continue
            entry = self.lexicon.lookup(tuple(t.lexeme for t in toks))
            if entry is None:
                entry = self.lexicon.lookup(tuple(t.norm for t in toks))
            if entry is not None:
                surface = " ".join(t.surface for t in toks)
                lemma = " ".join(t.lexeme for t in toks)
                return n, [self._entry_item(entry, (pos, pos + n), surface, lemma, tok.sentence)]

        # 2. function words
        if self.mode == "simplified" and (
            self.lexicon.is_dropped(tok.lexeme) or self.lexicon.is_dropped(tok.norm)
        ):
            return 1, [PlanItem(tok.lemma.upper(), "dropped", span, tok.surface, tok.lemma,
                                note="function word (simplified mode)", sentence=tok.sentence)]

        # 3. lemma, then surface form. The lemma as the lexicon knows it (``lexeme``): a pronoun's
        # dictionary lemma may be another pronoun's (nás → já), signed differently (MY).
        # A proper noun matches only as written: the surname Hlava is not the sign HLAVA.
        exact = tok.is_proper
        lexeme = tok.lexeme
        for form in (lexeme, tok.surface, tok.norm):
            if form:
                entry = self.lexicon.lookup_word(form, exact=exact)
                if entry is not None:
                    return 1, [self._entry_item(entry, span, tok.surface, lexeme, tok.sentence)]

        # 4. fingerspelling
        return 1, self._fingerspelled(tok, span)

    def _entry_item(self, entry: Entry, span, surface: str, lemma: str, sentence: int) -> PlanItem:
        if entry.kind == "compound":
            clips = self.lexicon.leaves(entry.gloss)
        else:
            clips = (entry.gloss,)
        kind = entry.kind if entry.kind in ("sign", "compound", "number") else "sign"
        return PlanItem(entry.gloss, kind, span, surface, lemma, clips, sentence=sentence)

    def _fingerspelled(self, tok: Token, span, form: str | None = None) -> list[PlanItem]:
        if form is None:
            form = tok.lemma if self.spell == "lemma" and tok.lemma else tok.surface
        s = self._spellings.get(form)
        if s is None:
            if len(self._spellings) >= _SPELL_CACHE:
                self._spellings.clear()
            s = self._spellings[form] = spell(form, self.lexicon)
        items = []
        if s.clips:
            note = "; ".join(s.notes)
            items.append(PlanItem("-".join(s.letters), "fingerspelled", span, tok.surface,
                                  tok.lemma, s.clips, note=note, sentence=tok.sentence))
        if s.skipped and s.clips:
            items.append(self._skipped(tok, span, "".join(s.skipped), "cannot be fingerspelled"))
        elif s.skipped:  # nothing spellable: report the word as written
            items.append(self._skipped(tok, span, tok.surface or form,
                                       "cannot be signed or fingerspelled"))
        if not items:  # only separators (a lone hyphen or apostrophe): still accounted for
            items.append(PlanItem(tok.surface, "skipped", span, tok.surface, tok.lemma,
                                  note="no letters to spell", sentence=tok.sentence))
        return items

    def _skipped(self, tok: Token, span, chars: str, why: str) -> PlanItem:
        return PlanItem(chars, "skipped", span, tok.surface, tok.lemma,
                        note=f"{why}: {describe_chars(chars)}", sentence=tok.sentence)

    def _number(self, tok: Token, span) -> PlanItem:
        value = tok.value or tok.lemma or tok.surface
        if getattr(tok, "subkind", "") == "ordinal":
            # An ordinal ("10.") has a sign of its own where the lexicon indexes it (the
            # imported "10. (pořadí)"); otherwise it is signed as its number.
            entry = self.lexicon.lookup_word(value, exact=True)
            if entry is not None:
                return self._entry_item(entry, span, tok.surface, tok.lemma, tok.sentence)
        numbers = self.lexicon.numbers
        if value in numbers:
            return PlanItem(value, "number", span, tok.surface, tok.lemma, (value,),
                            sentence=tok.sentence)
        clips: list[str] = []
        separators: list[str] = []
        unsigned: list[str] = []
        is_date = getattr(tok, "subkind", "") == "date"
        for group in _DIGITS_RE.findall(value):
            if group[0].isdigit():
                if is_date:  # "2024-05-01": the 5th month, the 1st day
                    group = group.lstrip("0") or "0"
                if group in numbers:
                    clips.append(group)
                    continue
                for d in group:
                    if d in numbers:
                        clips.append(d)
                    else:
                        unsigned.append(d)
            else:
                separators.append(group)
        if not clips:
            return self._skipped(tok, span, value, "no number signs for")
        notes = []
        if len(clips) > 1 or clips[0] != value:
            notes.append(f"signed as {' '.join(clips)} (no number entry for {value})")
        if separators:
            notes.append("separators not signed: " + " ".join(repr(s) for s in separators))
        if unsigned:
            notes.append("digits without a number sign: " + " ".join(unsigned))
        return PlanItem(value, "number", span, tok.surface, tok.lemma, tuple(clips),
                        note="; ".join(notes), sentence=tok.sentence)


def format_gloss(items: Iterable[PlanItem], alphabet: str = "one-handed") -> str:
    """The plan as readable glosses, one sentence per line.

    Signs and compounds as their gloss, fingerspelling as ``fs:J-A-N`` (``fs2:J-A-N`` in
    the two-handed alphabet), numbers as digits,
    dropped words in parentheses ``(do)``, skipped characters in brackets ``[😀]``, pauses as
    their punctuation (quotes and brackets, which do not pause, are left out).
    """
    lines: list[str] = []
    words: list[str] = []
    sentence = None
    for item in items:
        if sentence is not None and item.sentence != sentence and words:
            lines.append(" ".join(words))
            words = []
        sentence = item.sentence
        if item.kind == "pause":
            if item.pause <= 0:
                continue
            if words:
                words[-1] += item.gloss
            else:
                words.append(item.gloss)
        elif item.kind == "fingerspelled":
            words.append(f"{'fs2' if alphabet == 'two-handed' else 'fs'}:{item.gloss}")
        elif item.kind == "dropped":
            words.append(f"({item.surface or item.lemma})")
        elif item.kind == "skipped":
            words.append(f"[{item.gloss}]")
        else:
            words.append(item.gloss)
    if words:
        lines.append(" ".join(words))
    return "\n".join(lines)
