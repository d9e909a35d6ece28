"""Stage 1: text → tokens (sentence split, tokenise, normalise, numbers, lemmas).

Public API (see ``docs/text.md``)::

    from signtrans.text import tokenize, sentences, Analyzer, read_conllu
    for token in tokenize("Jedu do Jihlavy."):
        print(token.norm, token.lemma, token.kind)

Importing this package is cheap: simplemma and the lemma index load on the first lemma asked.
"""

from __future__ import annotations

from .analyzer import Analyzer, sentences, tokenize
from .conllu import gold_lemma, lemma_accuracy, read_conllu, sentence_split_accuracy
from .lemmatize import Lemmatizer, OverridingLemmatizer, SimplemmaLemmatizer, default_lemmatizer
from .tokens import TOKEN_KINDS, Token

__all__ = [
    "Analyzer",
    "Lemmatizer",
    "OverridingLemmatizer",
    "SimplemmaLemmatizer",
    "TOKEN_KINDS",
    "Token",
    "default_lemmatizer",
    "gold_lemma",
    "lemma_accuracy",
    "read_conllu",
    "sentence_split_accuracy",
    "sentences",
    "tokenize",
]
