"""Normalisation tables and helpers: quotes, dashes, invisible characters, abbreviations, symbols.

Everything here is data or a pure function of one string; :mod:`.analyzer` decides where each
applies (it knows the context: sentence starts, what follows a dot).
"""

from __future__ import annotations

import unicodedata

__all__ = [
    "DOUBLE_QUOTES",
    "SINGLE_QUOTES",
    "OPENING_PUNCT",
    "CLOSING_PUNCT",
    "DASHES",
    "SENTENCE_END",
    "PAUSE_PUNCT",
    "INVISIBLE",
    "CONTROLS",
    "ABBREVIATIONS",
    "SENTENCE_FINAL_ABBREVIATIONS",
    "WORD_ABBREVIATIONS",
    "SYMBOL_WORDS",
    "normalize_punct",
    "clean_word",
    "punct_subkind",
]

#: Every double quotation mark, Czech („…“), English (“…”), straight and guillemets; all become
#: ``"`` in ``norm``.
DOUBLE_QUOTES = frozenset('"„“”‟«»〝〞＂')
#: Single quotation marks; all become ``'``. (An apostrophe inside a word is not a quote.)
SINGLE_QUOTES = frozenset("'‚‘’‛‹›")
OPENING_PUNCT = frozenset("„‚«‹([{⟨〈“‘")  # “ opens in English text, closes in Czech: see below
CLOSING_PUNCT = frozenset("“”»›)]}⟩〉’‘")
#: Hyphen-minus and the Unicode hyphens and dashes; a free-standing one is a dash (a pause).
DASHES = frozenset("-‐‑‒–—―⸺⸻−")
#: Marks that end a sentence when what follows starts a new one.
SENTENCE_END = frozenset(".!?…‼⁇⁈⁉")
#: Punctuation that the planner turns into pauses (``norm`` values).
PAUSE_PUNCT = frozenset(".!?…,;:–")
#: Characters without a glyph that may sit inside words (soft hyphen, zero-width space and
#: joiners, word joiner, BOM, and the bidirectional marks, embeddings and isolates that
#: copy-pasted right-to-left text brings along); dropped from ``norm`` and skipped between
#: tokens.
INVISIBLE = (
    "\u00ad\u200b\u200c\u200d\u2060\ufeff"
    "\u200e\u200f\u061c\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069"
)
#: C0 and C1 control characters that are not white space (NUL, ESC, …), as a regex class
#: body: never part of a token, so they separate words and never reach a gloss printed to a
#: terminal.
CONTROLS = "\x00-\x08\x0e-\x1b\x7f-\x84\x86-\x9f"
_INVISIBLE_TABLE = {ord(c): None for c in INVISIBLE}
_WORD_TABLE = {
    **_INVISIBLE_TABLE,
    ord("’"): "'",
    ord("ʼ"): "'",
    ord("‐"): "-",
    ord("‑"): "-",
}
_DASH_NORM = {c: "–" for c in DASHES}
_DASH_NORM["-"] = "-"

# Abbreviations (as written, with their dots) → (expansion, lemma). The expansion is the text a
# signer would sign (``norm``); the lemma is what the lexicon looks up (space-separated for a
# multi-word expansion), as the lemmatiser would give it for each word where that is right
# ("to jest" → "ten být", like any other "to" and "jest"), and the reading in context where it
# is not ("rovná se" → "rovnat se", not the adjective "rovný"). A title or ambiguous abbreviation maps to ``None``: it is kept as
# written but still never ends a sentence.
ABBREVIATIONS: dict[str, tuple[str, str] | None] = {
    "tj.": ("to jest", "ten být"),
    "t.j.": ("to jest", "ten být"),
    "tzn.": ("to znamená", "ten znamenat"),
    "tzv.": ("takzvaný", "takzvaný"),
    "atd.": ("a tak dále", "a tak dále"),
    "apod.": ("a podobně", "a podobně"),
    "atp.": ("a tak podobně", "a tak podobně"),
    "aj.": ("a jiné", "a jiný"),
    "mj.": ("mimo jiné", "mimo jiný"),
    "např.": ("například", "například"),
    "resp.": ("respektive", "respektive"),
    "popř.": ("popřípadě", "popřípadě"),
    "event.": ("eventuálně", "eventuálně"),
    "č.": ("číslo", "číslo"),
    "čís.": ("číslo", "číslo"),
    "str.": ("strana", "strana"),
    "s.": None,  # strana or the preposition "s" spelled with a dot: ambiguous
    "r.": ("rok", "rok"),
    "stol.": ("století", "století"),
    "kap.": ("kapitola", "kapitola"),
    "obr.": ("obrázek", "obrázek"),
    "tab.": ("tabulka", "tabulka"),
    "pozn.": ("poznámka", "poznámka"),
    "tel.": ("telefon", "telefon"),
    "ul.": ("ulice", "ulice"),
    "nám.": ("náměstí", "náměstí"),
    "hod.": ("hodina", "hodina"),
    "min.": None,  # minuta or minimálně
    "max.": ("maximálně", "maximálně"),
    "cca.": ("cirka", "cirka"),
    "sv.": ("svatý", "svatý"),
    "p.": ("pan", "pan"),
    "pí.": ("paní", "paní"),
    "sl.": ("slečna", "slečna"),
    "př.": ("příklad", "příklad"),
    "př.n.l.": ("před naším letopočtem", "před náš letopočet"),
    "n.l.": ("našeho letopočtu", "náš letopočet"),
    "s.r.o.": ("společnost s ručením omezeným", "společnost s ručení omezený"),
    "a.s.": ("akciová společnost", "akciový společnost"),
    "odd.": ("oddělení", "oddělení"),
    "odst.": ("odstavec", "odstavec"),
    "písm.": ("písmeno", "písmeno"),
    "zák.": ("zákon", "zákon"),
    "Sb.": ("sbírka", "sbírka"),
    "vč.": ("včetně", "včetně"),
    "zejm.": ("zejména", "zejména"),
    "tr.": None,
    "vyd.": None,
    "roč.": ("ročník", "ročník"),
    "ing.": ("inženýr", "inženýr"),
    "Ing.": ("inženýr", "inženýr"),
    "Mgr.": ("magistr", "magistr"),
    "Bc.": ("bakalář", "bakalář"),
    "MUDr.": ("doktor", "doktor"),
    "MVDr.": ("doktor", "doktor"),
    "JUDr.": ("doktor", "doktor"),
    "PhDr.": ("doktor", "doktor"),
    "RNDr.": ("doktor", "doktor"),
    "PaedDr.": ("doktor", "doktor"),
    "ThDr.": ("doktor", "doktor"),
    "Dr.": ("doktor", "doktor"),
    "dr.": ("doktor", "doktor"),
    "Ph.D.": ("doktor", "doktor"),
    "PhD.": ("doktor", "doktor"),
    "CSc.": ("kandidát věd", "kandidát věda"),
    "DrSc.": ("doktor věd", "doktor věda"),
    "prof.": ("profesor", "profesor"),
    "doc.": ("docent", "docent"),
    "gen.": ("generál", "generál"),
    "plk.": ("plukovník", "plukovník"),
    "kpt.": ("kapitán", "kapitán"),
    "mjr.": ("major", "major"),
    "npor.": ("nadporučík", "nadporučík"),
    "por.": ("poručík", "poručík"),
    "sr.": ("starší", "starý"),
    "ml.": ("mladší", "mladý"),
    "St.": None,
    "Jr.": None,
    "Mr.": None,
    "Mrs.": None,
    "Ms.": None,
    "vs.": ("versus", "versus"),
    "etc.": ("a tak dále", "a tak dále"),
    "e.g.": ("například", "například"),
    "i.e.": ("to jest", "ten být"),
}

#: Abbreviations that often end a sentence; before a capitalised word their dot counts as the
#: full stop as well (the dot then becomes its own ``punct`` token).
SENTENCE_FINAL_ABBREVIATIONS = frozenset(
    {"atd.", "apod.", "atp.", "aj.", "etc.", "př.n.l.", "s.r.o.", "a.s.", "Sb.",
     "Ph.D.", "PhD.", "CSc.", "DrSc.", "sr.", "ml.", "stol.", "r."}
)

#: Abbreviations whose letters are also a common word: read as the abbreviation only before a
#: capitalised word on the same line (a name: "nám. Míru"), else as the word and a full stop
#: ("Dej to nám.", the pronoun).
WORD_ABBREVIATIONS = frozenset({"nám."})

#: Dotless abbreviations and symbols with a signable expansion → (expansion, lemma). Units are
#: only expanded as whole tokens (``"5 km"``), never inside words.
SYMBOL_WORDS: dict[str, tuple[str, str]] = {
    "%": ("procento", "procento"),
    "‰": ("promile", "promile"),
    "&": ("a", "a"),
    "+": ("plus", "plus"),
    "=": ("rovná se", "rovnat se"),
    "§": ("paragraf", "paragraf"),
    "€": ("euro", "euro"),
    "$": ("dolar", "dolar"),
    "£": ("libra", "libra"),
    "°": ("stupeň", "stupeň"),
    "°C": ("stupeň Celsia", "stupeň Celsius"),
    "Kč": ("koruna", "koruna"),
    "km": ("kilometr", "kilometr"),
    "kg": ("kilogram", "kilogram"),
    "cm": ("centimetr", "centimetr"),
    "mm": ("milimetr", "milimetr"),
    "cca": ("cirka", "cirka"),
}


def normalize_punct(surface: str) -> str:
    """The unified form of a punctuation token: ``"`` for double quotes, ``'`` for single ones,
    ``–`` for free-standing dashes, ``…`` for any run of three or more dots."""
    if len(surface) == 1:
        if surface in DOUBLE_QUOTES:
            return '"'
        if surface in SINGLE_QUOTES:
            return "'"
        if surface in DASHES:
            return "–"
        if surface in "([{⟨〈":
            return "("
        if surface in ")]}⟩〉":
            return ")"
        return surface
    if set(surface) <= {"."}:
        return "…"
    if set(surface) <= DASHES:
        return "–"
    return surface


def clean_word(surface: str) -> str:
    """``surface`` in NFC, invisible characters removed, apostrophes and hyphens unified."""
    if surface.isascii():
        return surface
    return unicodedata.normalize("NFC", surface.translate(_WORD_TABLE))


def punct_subkind(norm: str) -> str:
    """``end`` (. ! ? …), ``pause`` (, ; : –), ``quote``, ``bracket`` or ``other``."""
    if norm[:1] in SENTENCE_END or norm in ("?!", "!?"):
        return "end"
    if norm in PAUSE_PUNCT:
        return "pause"
    if norm in ('"', "'"):
        return "quote"
    if norm in "()":
        return "bracket"
    return "other"
