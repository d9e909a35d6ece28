"""Fingerspelling: a word → the letter glosses of the Czech one-handed alphabet.

Rules (``docs/lexicon.md``):

* letters are upper-cased; **CH** is one letter (when the lexicon has ``letters/CH.xml``);
* a Czech letter with a diacritic (Á É Ě Í Ó Ú Ů Ý Č Ď Ň Ř Š Ť Ž) is its own letter entry
  (``letters/Š.xml``) when the lexicon has it, else its base letter, with a note saying so;
* other accented Latin letters (ä, ö, ł, …) are spelled by their base letter, with a note;
* digits inside words are signed by the number entries of the digits (``numbers/2.xml``);
* a letter repeated immediately ("ANNA") is marked by the repeat gloss ``N+``
  (:data:`signtrans.lexicon.lexicon.REPEAT`);
* hyphens, apostrophes and other punctuation inside a word only separate letters;
* anything else (other scripts, symbols, emoji) cannot be spelled and is returned as skipped.
"""

from __future__ import annotations

import unicodedata
from dataclasses import dataclass
from typing import TYPE_CHECKING

from .lexicon import REPEAT

if TYPE_CHECKING:
    from .lexicon import Lexicon

__all__ = ["Spelling", "spell", "CZECH_DIACRITIC_LETTERS", "describe_chars"]

#: The Czech alphabet's letters with diacritics (upper case), each a letter of its own.
CZECH_DIACRITIC_LETTERS = frozenset("ÁÉĚÍÓÚŮÝČĎŇŘŠŤŽ")


@dataclass(frozen=True)
class Spelling:
    """The result of :func:`spell`.

    Attributes:
        letters: the letter names as spelled (``("CH", "A", "T", "A")``), for the gloss.
        clips: the glosses to play: ``letters`` with a repeated letter as ``"N+"``, and digits
            as number glosses.
        skipped: the characters that cannot be spelled, in order (may repeat).
        notes: remarks (substitutions made), one per kind of substitution.
    """

    letters: tuple[str, ...]
    clips: tuple[str, ...]
    skipped: tuple[str, ...]
    notes: tuple[str, ...]


def _base_letter(ch: str) -> str:
    """``"Š"`` → ``"S"``, ``"ä"`` → ``"A"``: the letters left after removing combining marks."""
    decomposed = unicodedata.normalize("NFKD", ch)
    return "".join(c for c in decomposed if not unicodedata.combining(c)).upper()


def describe_chars(chars) -> str:
    """``'😀' (U+1F600 GRINNING FACE)``, for notes about skipped characters."""
    seen: list[str] = []
    for c in chars:
        if c not in seen:
            seen.append(c)
    parts = []
    for c in seen[:8]:
        label = f"U+{ord(c):04X} {unicodedata.name(c, '')}".rstrip()
        parts.append(f"{c!r} ({label})" if c.isprintable() and not c.isspace() else label)
    if len(seen) > 8:
        parts.append(f"… {len(seen) - 8} more")
    return ", ".join(parts)


def spell(word: str, lexicon: Lexicon) -> Spelling:
    """Spell ``word`` with the letters (and digits) ``lexicon`` has."""
    letters_available = lexicon.letters
    numbers = lexicon.numbers
    has_ch = "CH" in letters_available
    text = unicodedata.normalize("NFC", word)
    letters: list[str] = []
    clips: list[str] = []
    skipped: list[str] = []
    substituted: dict[str, str] = {}
    previous: str | None = None  # the last clip's letter, for the repeat mark

    def emit(letter: str, clip: str) -> None:
        nonlocal previous
        letters.append(letter)
        if clip == previous and clip in letters_available:
            clips.append(clip + REPEAT)
        else:
            clips.append(clip)
        previous = clip

    i = 0
    n = len(text)
    while i < n:
        ch = text[i]
        up = ch.upper()
        if has_ch and up == "C" and i + 1 < n and text[i + 1].upper() == "H":
            emit("CH", "CH")
            i += 2
            continue
        i += 1
        if len(up) == 1 and up in letters_available and up.isalpha():
            emit(up, up)
            continue
        if ch.isdecimal():
            digit = str(unicodedata.decimal(ch))
            if digit in numbers:
                emit(digit, digit)
            elif digit in letters_available:
                emit(digit, digit)
            else:
                skipped.append(ch)
                previous = None
            continue
        cat = unicodedata.category(ch)
        if cat.startswith("P") or ch.isspace() or cat in ("Mn", "Me", "Cf"):
            previous = None  # a separator: "Rolls-Royce", "O'Neill", a soft hyphen
            continue
        if ch.isalpha():
            base = _base_letter(ch)
            if base and all(b in letters_available and b.isalpha() for b in base):
                for b in base:
                    emit(b, b)
                substituted[up] = base
                continue
        skipped.append(ch)
        previous = None
    notes = []
    if substituted:
        czech = [c for c in substituted if c in CZECH_DIACRITIC_LETTERS]
        other = [c for c in substituted if c not in CZECH_DIACRITIC_LETTERS]
        if czech:
            notes.append(
                "spelled by the base letter (the lexicon has no letter file): "
                + ", ".join(f"{c} as {substituted[c]}" for c in czech)
            )
        if other:
            notes.append(
                "not in the Czech alphabet, spelled by the base letter: "
                + ", ".join(f"{c} as {substituted[c]}" for c in other)
            )
    return Spelling(tuple(letters), tuple(clips), tuple(skipped), tuple(notes))
