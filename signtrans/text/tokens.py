"""The output of the text stage: tokens."""

from __future__ import annotations

from dataclasses import dataclass

from .pronouns import PRONOUN_LEXEMES

__all__ = ["Token", "TOKEN_KINDS"]

#: ``word``: letters (possibly with digits or inner hyphens/apostrophes); ``number``: a numeric
#: value (digits, number words, decimals, dates, times); ``punct``: punctuation that may become a
#: pause; ``symbol``: anything else (emoji, other scripts' symbols, …) that cannot be signed.
TOKEN_KINDS = ("word", "number", "punct", "symbol")


@dataclass(frozen=True, slots=True)
class Token:
    """One token of the input text.

    Attributes:
        surface: the text exactly as written.
        norm: the normalised form used for lookup (lower case unless a proper noun; unified
            quotes and hyphens; an abbreviation expanded, e.g. ``"č."`` → ``"číslo"``; an
            expansion of several words, ``"tj."`` → ``"to jest"``, is one token per word, each
            with the abbreviation's surface and span and ``subkind="abbreviation"``).
        lemma: the base form (simplemma plus the project's overrides, in the UD convention);
            for punctuation the punctuation itself; for numbers the canonical digits
            (``"1250"``, ``"3,5"``).
        lexeme: (a property) what the lexicon is searched by: the lemma, except for the
            personal and possessive pronouns whose lemma merges them with another pronoun
            that is signed differently (``nás`` → ``my``, lemma ``já``; ``naše`` → ``náš``,
            lemma ``můj``); see :mod:`signtrans.text.pronouns`.
        kind: one of :data:`TOKEN_KINDS`.
        start, end: character offsets of ``surface`` in the input text (``text[start:end]``).
        sentence: index of the sentence the token belongs to (0-based, over the whole input).
        is_proper: looks like a proper noun (capitalised, not sentence-initial, or known name).
        value: for numbers, a short canonical string of the value (``"21"``, ``"3.5"``,
            ``"2024-05-01"``, ``"14:30"``); ``None`` otherwise.
        subkind: a finer class within ``kind`` (``""`` when there is none):
            word: ``abbreviation`` (expanded or kept), ``initial`` (``"J."``), ``symbol`` (a sign
            with a word for it, ``"%"`` → ``"procento"``);
            number: ``cardinal``, ``decimal``, ``ordinal``, ``date``, ``time``, ``ratio``;
            punct: ``end`` (. ! ? …), ``pause`` (, ; : –), ``quote``, ``bracket``, ``other``;
            symbol: ``url``, ``email``, ``emoji``, ``foreign`` (a word in another script than
            Latin), ``other``.
    """

    surface: str
    norm: str
    lemma: str
    kind: str
    start: int
    end: int
    sentence: int = 0
    is_proper: bool = False
    value: str | None = None
    subkind: str = ""

    @property
    def lexeme(self) -> str:
        """The word the lexicon is searched by (see the class docstring)."""
        if self.kind == "word":
            return PRONOUN_LEXEMES.get(self.norm.lower(), self.lemma)
        return self.lemma
