"""Corrections to simplemma's Czech lemmas (context-free: one word form → one lemma).

Filled from measurements on the UD Czech PUD treebank; see ``docs/text.md``.
"""

from __future__ import annotations

__all__ = ["LEMMA_OVERRIDES"]

LEMMA_OVERRIDES: dict[str, str] = {}
