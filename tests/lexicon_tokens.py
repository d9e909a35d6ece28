"""Hand-built tokens for the lexicon tests, so that they do not depend on the text stage.

``toy_tokenize`` is a deliberately simple analyzer: words, digit runs, punctuation and other
characters, with lemmas from a small table. The real one is ``signtrans.text.tokenize``.
"""

from __future__ import annotations

import re
import unicodedata
from pathlib import Path

from signtrans.text.tokens import Token

LEXICON = Path(__file__).resolve().parent / "data" / "lexicon"

LEMMAS = {
    "jedu": "jet",
    "jedeme": "jet",
    "jihlavy": "Jihlava",
    "jihlavě": "Jihlava",
    "dobrý": "dobrý",
    "hlavy": "hlava",
    "jsem": "být",
    "je": "být",
}

_TOKEN_RE = re.compile(r"\w+(?:[-'’]\w+)*|[.,!?;:…–—\"„“()]+|\S", re.UNICODE)


def token(surface: str, lemma: str | None = None, kind: str = "word", *, sentence: int = 0,
          value: str | None = None, proper: bool = False) -> Token:
    lemma = surface if lemma is None else lemma
    return Token(surface, surface if proper else surface.lower(), lemma, kind, 0,
                 len(surface), sentence, proper, value)


def words(*pairs, sentence: int = 0) -> list[Token]:
    """``words(("Jedu", "jet"), "do", ("Jihlavy", "Jihlava"))``: word tokens."""
    out = []
    for p in pairs:
        surface, lemma = (p, p) if isinstance(p, str) else p
        out.append(token(surface, lemma, sentence=sentence))
    return out


def toy_tokenize(text: str):
    sentence = 0
    for m in _TOKEN_RE.finditer(text):
        s = m.group(0)
        if s[0].isdigit() and s.isdigit():
            yield Token(s, s, s, "number", m.start(), m.end(), sentence, False, s)
        elif s[0].isalnum() or s[0] == "_":
            lower = s.lower()
            lemma = LEMMAS.get(lower, lower if not s[0].isupper() or m.start() == 0 else s)
            yield Token(s, lower, lemma, "word", m.start(), m.end(), sentence, s[0].isupper())
        elif all(unicodedata.category(c).startswith("P") for c in s):
            yield Token(s, s, s, "punct", m.start(), m.end(), sentence)
            if any(c in ".!?" for c in s):
                sentence += 1
        else:
            yield Token(s, s, s, "symbol", m.start(), m.end(), sentence)
