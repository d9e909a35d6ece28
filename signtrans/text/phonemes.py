"""Czech words as phonemes and visemes (the mouth shapes that mouthing shows).

Czech spelling is nearly phonemic, so a handful of rules cover it (no package needed):

* ``ch`` is one phoneme /x/; ``x`` is /ks/, ``q`` /kv/, ``w`` /v/;
* ``ě`` softens the consonant before it: ``dě tě ně`` are /ďe ťe ňe/, ``mě`` is /mňe/, and
  after ``b p v f`` it is /je/; ``di ti ni`` (and ``dí tí ní``) are /ďi ťi ňi/ (native
  words; loanwords such as *diktát* are read the native way too, which changes no viseme);
* ``ou``, ``au``, ``eu`` are diphthongs: two vowels, the second glides (both are shown);
* ``á é í ó ú ů ý`` are long vowels, ``y`` is /i/.

:func:`visemes` groups the phonemes into the classes of :data:`VISEMES`, each with a
relative length (a long vowel counts double, a consonant less than a vowel), which the
timeline spreads over the sign.
"""

from __future__ import annotations

import unicodedata
from typing import NamedTuple

__all__ = ["Phoneme", "VISEMES", "phonemes", "visemes"]

#: The viseme classes, in the order the docs list them.
VISEMES = ("closed", "labiodental", "open", "spread", "rounded", "protruded", "postalveolar",
           "neutral")

_VOWELS = {"a": ("a", False), "á": ("a", True), "e": ("e", False), "é": ("e", True),
           "i": ("i", False), "í": ("i", True), "y": ("i", False), "ý": ("i", True),
           "o": ("o", False), "ó": ("o", True), "u": ("u", False), "ú": ("u", True),
           "ů": ("u", True)}
_VISEME_OF = {
    "p": "closed", "b": "closed", "m": "closed",
    "f": "labiodental", "v": "labiodental",
    "a": "open",
    "e": "spread", "i": "spread",
    "o": "rounded",
    "u": "protruded",
    "š": "postalveolar", "ž": "postalveolar", "č": "postalveolar", "ř": "postalveolar",
}
_SOFT = {"d": "ď", "t": "ť", "n": "ň"}
_MULTI = {"x": ("k", "s"), "q": ("k", "v"), "w": ("v",)}


class Phoneme(NamedTuple):
    """One phoneme: its symbol (``"a"``, ``"x"`` for ch, ``"ň"``), whether it is a long
    vowel, and its viseme class (:data:`VISEMES`)."""

    symbol: str
    long: bool
    viseme: str

    @property
    def is_vowel(self) -> bool:
        return self.symbol in "aeiou"


def phonemes(word: str) -> list[Phoneme]:
    """The phonemes of a Czech word (letters only; anything else is left out)."""
    w = unicodedata.normalize("NFC", word.lower())
    out: list[Phoneme] = []

    def add(symbol: str, long: bool = False) -> None:
        out.append(Phoneme(symbol, long, _VISEME_OF.get(symbol, "neutral")))

    i = 0
    while i < len(w):
        c = w[i]
        nxt = w[i + 1] if i + 1 < len(w) else ""
        if c == "c" and nxt == "h":
            add("x")
            i += 2
            continue
        if c in _SOFT and nxt in ("ě", "i", "í"):
            add(_SOFT[c])
            i += 1
            continue
        if c == "ě":
            prev = out[-1].symbol if out else ""
            if prev == "m":
                add("ň")
            elif prev in ("b", "p", "v", "f"):
                add("j")
            add("e")
            i += 1
            continue
        if c in _VOWELS:
            symbol, long = _VOWELS[c]
            add(symbol, long)
            i += 1
            continue
        if c in _MULTI:
            for s in _MULTI[c]:
                add(s)
            i += 1
            continue
        if c.isalpha():
            add(c)
        i += 1
    return out


def visemes(word: str) -> list[tuple[str, float]]:
    """The word's visemes with relative lengths: ``[("neutral", 0.6), ("open", 1.0), …]``.

    A vowel counts 1 (a long one 2), a consonant 0.6; a diphthong's two vowels are both
    kept (``ou``: rounded, then protruded). Consecutive phonemes of the same class merge
    into one longer viseme (``mb`` is one closure).
    """
    out: list[tuple[str, float]] = []
    for p in phonemes(word):
        length = (2.0 if p.long else 1.0) if p.is_vowel else 0.6
        if out and out[-1][0] == p.viseme:
            out[-1] = (p.viseme, out[-1][1] + length)
        else:
            out.append((p.viseme, length))
    return out
