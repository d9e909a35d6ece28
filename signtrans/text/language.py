"""Is a text Czech? A cheap check for a warning, not a language identifier.

The measure is simplemma's ``in_target_language``: sample the text's most common words (three
letters or more; capitalised ones, mostly names, left out unless nearly all are capitalised)
and count how many the Czech lemmatiser knows (``lemma(word) is not None``). Here the Czech
dictionary is the prepared index, so the check costs a few look-ups; simplemma's own detector
would decode its dictionary (or, to name the language, every candidate's: 40 s for six).
"""

from __future__ import annotations

import re
import unicodedata
from collections import Counter
from typing import NamedTuple

__all__ = ["CzechShare", "czech_share", "probably_not_czech", "MIN_SHARE", "MIN_WORDS"]

#: Below this share of known words a text is probably not Czech. On the 1000 sentences of PUD
#: (news and Wikipedia, many names) every Czech sentence scores 0.55 or more, and 997 of their
#: English translations score less (tests/test_text_language.py measures both).
MIN_SHARE = 0.5
#: Fewer sampled words than this say too little (a name, "OK", one English word in a Czech
#: message): no verdict.
MIN_WORDS = 2
#: Only the start of a long text is sampled.
SAMPLE_CHARS = 64 * 1024
SAMPLE_WORDS = 100
_CAPITALISED_SHARE = 0.8
_WORD = re.compile(r"[^\W\d_]{3,}")


class CzechShare(NamedTuple):
    """``known`` of the ``sampled`` words are in the Czech dictionary."""

    known: int
    sampled: int

    @property
    def ratio(self) -> float:
        return self.known / self.sampled if self.sampled else 1.0


def _sample(text: str) -> list[str]:
    counts = Counter(unicodedata.normalize("NFC", w) for w in _WORD.findall(text[:SAMPLE_CHARS]))
    capitalised = [w for w in counts if w[:1].isupper()]
    if len(capitalised) < _CAPITALISED_SHARE * len(counts):
        for w in capitalised:
            del counts[w]
    return [w for w, _ in counts.most_common(SAMPLE_WORDS)]


def czech_share(text: str, lemmatizer=None) -> CzechShare:
    """How many of the text's sampled words the Czech lemmatiser knows.

    Args:
        text: the text.
        lemmatizer: anything with ``lemma(word) -> str | None`` that answers ``None`` for a
            word it does not know (default: simplemma over the index, without overrides).
    """
    if lemmatizer is None:
        from .lemmatize import default_lemmatizer

        lemmatizer = default_lemmatizer().base
    sample = _sample(text)
    return CzechShare(sum(_known(lemmatizer, w) for w in sample), len(sample))


def _known(lemmatizer, word: str) -> bool:
    if lemmatizer.lemma(word) is not None:
        return True
    # The dictionary lacks most negated verbs ("nepořádá"): Czech negation is a prefix.
    return word[:2].lower() == "ne" and len(word) > 4 and lemmatizer.lemma(word[2:]) is not None


def probably_not_czech(text: str, lemmatizer=None) -> CzechShare | None:
    """The share, when it says the text is probably not Czech; else ``None``."""
    share = czech_share(text, lemmatizer)
    if share.sampled >= MIN_WORDS and share.ratio < MIN_SHARE:
        return share
    return None
