"""Corrections to simplemma's Czech lemmas: one lower-case word form → one lemma, no context.

A dictionary lemmatiser cannot resolve homographs (``je`` is "is" and "him"), so an entry is
only here where the fixed answer is right more often than simplemma's. Each entry (or family of
forms of one word) was measured on the UD Czech PUD treebank (gold LEMMA column, case-folded):
the number after ``+`` is how many more words it gets right there (`benchmarks/bench_text.py`
prints the total). Candidates that lost were left out and are listed in ``docs/text.md``
(``je`` → on −164, ``se`` → s −288, ``to`` → to −84, ``více`` → více −8, ``dříve`` → dříve −3).
"""

from __future__ import annotations

__all__ = ["LEMMA_OVERRIDES"]

_BETTER_FORMS = ("lepší", "lepšího", "lepšímu", "lepším", "lepších", "lepšími")

LEMMA_OVERRIDES: dict[str, str] = {
    # The pieces of "př. n. l." (před naším letopočtem) when it is written as separate tokens,
    # as treebanks do; simplemma keeps the letters. +11, +13, +13.
    "př": "před",
    "n": "můj",
    "l": "letopočet",
    # Adverbs that simplemma reads as a case of a noun or numeral ("a bit", "mostly", "once",
    # "here", "by means of"). trochu +3, většinou +4, jednou +1, tu +3 (simplemma answers the
    # synonym "tady"), pomocí +1.
    "trochu": "trochu",
    "většinou": "většinou",
    "jednou": "jednou",
    "tu": "tu",
    "pomocí": "pomocí",
    # simplemma answers the non-word "moce"; the noun "moc" (power) is far commoner than the
    # infinitive "moci". +4.
    "moci": "moc",
    # The noun is commoner than the plural of the participle ("zdraví lidé"). +3, +3, +3.
    "zdraví": "zdraví",
    "oblečení": "oblečení",
    "zranění": "zranění",
    # Plural "data" (data) is commoner than the plural of "datum" (date). +2.
    "data": "data",
    # "studia" is far more often the genitive of "studium" than the plural of "studio". +2.
    "studia": "studium",
    # Outright dictionary errors: "celebrit", "kytaristka", "semínek", "já" for "my" (we),
    # "jíst" for the pronoun "jím" (the verb's "jím", I eat, is rarer), "hodiny" kept as
    # written, "téci" not found. +2 each.
    "celebrity": "celebrita",
    "kytarista": "kytarista",
    "semínek": "semínko",
    "my": "my",
    "jím": "on",
    "hodiny": "hodina",
    "tečou": "téci",
    # Found among the 100 most frequent wrongly lemmatised forms of PUD. "von" (in names,
    # "von Braun") is not a form of "on" (simplemma; it was signed ON, "he"). "léta" is far
    # more often the plural of "rok" (years) than of "léto" (summer): +2 −1. "odhadem" and
    # "blogu" are missing from the dictionary. +2, +1, +2, +1.
    "von": "von",
    "léta": "rok",
    "odhadem": "odhad",
    "blogu": "blog",
    # Comparative and superlative of "dobrý": gold lemmas are the positive; simplemma answers
    # "lepšit" (to improve) or leaves the form. Family +6.
    **{form: "dobrý" for form in _BETTER_FORMS},
    **{"nej" + form: "dobrý" for form in _BETTER_FORMS},
}
