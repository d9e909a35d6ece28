"""Tokenisation, sentences, normalisation and numbers of the text stage (signtrans.text)."""

from __future__ import annotations

import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from signtrans.errors import SigntransError, TextError
from signtrans.text import Analyzer, read_conllu, sentences, tokenize
from signtrans.text import normalize as nz
from signtrans.text.normalize import ABBREVIATIONS, SYMBOL_WORDS


class TableLemmatizer:
    """A fake lemmatiser: a fixed table, and a record of what it was asked."""

    def __init__(self, table: dict[str, str]) -> None:
        self.table = table
        self.asked: list[str] = []

    def lemma(self, word: str) -> str | None:
        self.asked.append(word)
        return self.table.get(word)


def toks(text: str, **kwargs):
    return list(Analyzer(**kwargs).tokens(text)) if kwargs else list(tokenize(text))


def norms(text: str) -> list[str]:
    return [t.norm for t in tokenize(text)]


def test_jedu_do_jihlavy():
    tokens = toks("Jedu do Jihlavy.")
    assert [(t.norm, t.lemma, t.kind) for t in tokens] == [
        ("jedu", "jet", "word"),
        ("do", "do", "word"),
        ("Jihlavy", "Jihlava", "word"),
        (".", ".", "punct"),
    ]
    assert [t.is_proper for t in tokens] == [False, False, True, False]
    assert tokens[-1].subkind == "end"


def test_offsets_cover_the_surface_exactly():
    text = "„Ahoj,“ řekl   Petr\u00a0Novák — 1 250 Kč (tj. hodně)… Konec!\n\nDalší 😀."
    for token in tokenize(text):
        assert text[token.start : token.end] == token.surface
    # nothing but whitespace lies outside the tokens
    covered = set()
    for token in tokenize(text):
        covered.update(range(token.start, token.end))
    assert all(text[i].isspace() for i in range(len(text)) if i not in covered)


def test_abbreviations_do_not_end_sentences_and_expand():
    text = "Přišel MUDr. Novák, tj. lékař, např. v ul. Dlouhá č. 5 a mj. i p. Dvořák. Pak odešli."
    assert list(sentences(text)) == [
        "Přišel MUDr. Novák, tj. lékař, např. v ul. Dlouhá č. 5 a mj. i p. Dvořák.",
        "Pak odešli.",
    ]
    by_surface = {}
    for t in tokenize(text):
        by_surface.setdefault(t.surface, []).append(t.norm)
    assert by_surface["tj."] == ["to", "jest"]
    assert by_surface["č."] == ["číslo"]
    assert by_surface["např."] == ["například"]
    assert by_surface["mj."] == ["mimo", "jiné"]


def test_sentence_final_abbreviation_gives_its_dot_back():
    tokens = toks("Koupil chleba, mléko atd. Pak šel domů.")
    atd = [t for t in tokens if t.subkind == "abbreviation"]
    assert [t.norm for t in atd] == ["a", "tak", "dále"]
    assert all(t.surface == "atd" for t in atd)
    dot = tokens[tokens.index(atd[-1]) + 1]
    assert (dot.surface, dot.kind, dot.subkind, dot.sentence) == (".", "punct", "end", 0)
    assert tokens[-2].sentence == 1
    # before a lower-case word the abbreviation keeps its dot and the sentence goes on
    tokens = toks("Koupil chleba atd. a pak šel.")
    assert {t.sentence for t in tokens} == {0}
    assert any(t.surface == "atd." for t in tokens)


def test_multi_part_abbreviations():
    for text in ("Firma Novák s. r. o. vyrábí.", "Firma Novák s.r.o. vyrábí."):
        words = [t for t in tokenize(text) if t.subkind == "abbreviation"]
        assert [t.norm for t in words] == ["společnost", "s", "ručením", "omezeným"]
        assert {t.sentence for t in tokenize(text)} == {0}


def test_expansions_have_one_lemma_per_word():
    for key, entry in {**ABBREVIATIONS, **SYMBOL_WORDS}.items():
        if entry is not None:
            norm, lemma = entry
            assert len(norm.split(" ")) == len(lemma.split(" ")), key


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Ahoj. Jak se máš?", ["Ahoj.", "Jak se máš?"]),
        ("„Kam jdeš?“ zeptal se.", ["„Kam jdeš?“ zeptal se."]),
        ("„Jdu domů.“ Pak odešel.", ["„Jdu domů.“", "Pak odešel."]),
        ("Prodali 5. Pak 3.", ["Prodali 5.", "Pak 3."]),
        ("Je 21. století.", ["Je 21. století."]),
        ("Přijel J. Novák.", ["Přijel J. Novák."]),
        ("Nadpis\n\nText odstavce", ["Nadpis", "Text odstavce"]),
        ("Řekl, 'Ahoj?', a šel.", ["Řekl, 'Ahoj?', a šel."]),
        ("Cože?! To ne! (Opravdu.) Ano.", ["Cože?!", "To ne!", "(Opravdu.)", "Ano."]),
        ("", []),
    ],
)
def test_sentences(text, expected):
    assert list(sentences(text)) == expected


def test_sentence_index_counts_over_the_whole_input():
    tokens = toks("Jedna věta. Druhá věta! Třetí?")
    assert [t.sentence for t in tokens if t.kind == "punct"] == [0, 1, 2]


def test_quotes_brackets_dashes_unified():
    tokens = toks("„A“ “B” «C» ‚D‘ \"E\" (F) [G] x – y — z - w")
    puncts = [t.norm for t in tokens if t.kind == "punct"]
    assert puncts == ['"'] * 6 + ["'"] * 2 + ['"'] * 2 + ["(", ")", "(", ")", "–", "–", "–"]
    subkinds = {t.norm: t.subkind for t in tokens if t.kind == "punct"}
    assert subkinds == {'"': "quote", "'": "quote", "(": "bracket", ")": "bracket", "–": "pause"}


def test_inner_hyphens_and_apostrophes_stay_in_words():
    tokens = toks("Česko-slovenská rock’n’roll O'Brien Praha–Brno")
    assert [t.norm for t in tokens] == ["česko-slovenská", "rock'n'roll", "O'Brien", "Praha", "–", "Brno"]


def test_case_rules():
    lemmatizer = TableLemmatizer({"jedu": "jet", "nový": "nový", "Nový": "Nový", "Jihlavy": "Jihlava"})
    tokens = toks("Nový Jedu. Jedu Nový NATO jihlavy Jihlavy.", lemmatizer=lemmatizer)
    table = [(t.norm, t.lemma, t.is_proper) for t in tokens if t.kind == "word"]
    assert table == [
        ("nový", "nový", False),  # sentence start: the common word wins
        ("Jedu", "Jedu", True),  # capitalised inside a sentence: looks like a name
        ("jedu", "jet", False),
        ("Nový", "Nový", True),
        ("NATO", "NATO", True),
        ("jihlavy", "jihlavy", False),
        ("Jihlavy", "Jihlava", True),
    ]
    unknown = toks("Schulman napsal.", lemmatizer=lemmatizer)[0]
    assert (unknown.norm, unknown.lemma, unknown.is_proper) == ("Schulman", "Schulman", True)


def test_lemmatizer_is_injected_and_cached():
    lemmatizer = TableLemmatizer({"psi": "pes"})
    tokens = toks("psi psi psi", lemmatizer=lemmatizer)
    assert [t.lemma for t in tokens] == ["pes"] * 3
    assert lemmatizer.asked == ["psi"]


@pytest.mark.parametrize(
    ("text", "norm", "value", "subkind"),
    [
        ("1 250", "1250", "1250", "cardinal"),
        ("1\u00a0250\u00a0000", "1250000", "1250000", "cardinal"),
        ("1.250.000", "1250000", "1250000", "cardinal"),
        ("3,5", "3,5", "3.5", "decimal"),
        ("3.25", "3,25", "3.25", "decimal"),
        ("1 250,5", "1250,5", "1250.5", "decimal"),
        ("007", "007", "7", "cardinal"),
        ("-5", "-5", "-5", "cardinal"),
        ("−2,5", "-2,5", "-2.5", "decimal"),
        ("1. 5. 2024", "1. 5. 2024", "2024-05-01", "date"),
        ("1.5.2024", "1. 5. 2024", "2024-05-01", "date"),
        ("24. 12.", "24. 12.", "--12-24", "date"),
        ("14:30", "14:30", "14:30", "time"),
        ("9:05:30", "9:05:30", "09:05:30", "time"),
        ("3:2", "3:2", "3:2", "ratio"),
        ("dvacet jedna", "21", "21", "cardinal"),
        ("jedenadvacet", "21", "21", "cardinal"),
        ("tři sta dvacet pět", "325", "325", "cardinal"),
        ("dva tisíce dvacet čtyři", "2024", "2024", "cardinal"),
        ("Dvě stě", "200", "200", "cardinal"),
        ("5 tisíc", "5000", "5000", "cardinal"),
        ("2,5 milionu", "2500000", "2500000", "cardinal"),
        ("1,25 tisíce", "1250", "1250", "cardinal"),
        ("1 250 miliard", "1250000000000", "1250000000000", "cardinal"),
    ],
)
def test_numbers(text, norm, value, subkind):
    tokens = toks(text)
    assert len(tokens) == 1, tokens
    token = tokens[0]
    assert (token.kind, token.norm, token.lemma, token.value, token.subkind) == (
        "number", norm, norm, value, subkind)
    assert token.surface == text


def test_ordinals():
    tokens = toks("Narodil se 21. května a 3. den odjel.")
    ordinals = [t for t in tokens if t.subkind == "ordinal"]
    assert [(t.surface, t.value) for t in ordinals] == [("21.", "21."), ("3.", "3.")]
    assert {t.sentence for t in tokens} == {0}
    listing = toks("1. Úvod\n2. Metody")
    assert [t.value for t in listing if t.kind == "number"] == ["1.", "2."]
    assert [(t.norm, t.is_proper) for t in listing if t.kind == "word"] == [
        ("úvod", False), ("metody", False)]
    assert [t.sentence for t in listing] == [0, 0, 1, 1]


def test_regnal_numbers():
    tokens = toks("Karel IV. založil univerzitu, Edwarda IV. a Richarda III., V. Novák.")
    assert [(t.surface, t.value) for t in tokens if t.kind == "number"] == [
        ("IV.", "4."), ("IV.", "4."), ("III.", "3.")]
    assert {t.sentence for t in tokens} == {0}
    assert [t.kind for t in toks("Viz CD. Pak")][:2] == ["word", "word"]  # not after a name


def test_times_written_with_a_dot():
    assert [(t.norm, t.value) for t in toks("ve 14.30") if t.kind == "number"] == [("14:30", "14:30")]
    assert [t.value for t in toks("8.15 hod.") if t.kind == "number"] == ["08:15"]
    assert [t.subkind for t in toks("cena 14.30 eur") if t.kind == "number"] == ["decimal"]
    assert [t.subkind for t in toks("ve 25.30") if t.kind == "number"] == ["decimal"]


def test_not_numbers():
    assert [t.kind for t in toks("1990-2000")] == ["number", "punct", "number"]
    assert [t.value for t in toks("Bylo 32. 13. 2024")][1:2] == ["32"]  # no such date
    assert [t.kind for t in toks("vyhrál set")] == ["word", "word"]
    assert [t.value for t in toks("dva tři")] == ["2", "3"]
    assert [t.kind for t in toks("25:99")] == ["number"]  # a ratio, not a time
    assert toks("25:99")[0].subkind == "ratio"


def test_number_words_can_be_switched_off():
    tokens = toks("dvacet jedna", number_words=False, lemmatizer=TableLemmatizer({}))
    assert [t.kind for t in tokens] == ["word", "word"]


def test_abbreviations_can_be_kept():
    tokens = toks("tj. s. r. o. atd.", expand_abbreviations=False, lemmatizer=TableLemmatizer({}))
    assert [(t.norm, t.subkind) for t in tokens] == [
        ("tj.", "abbreviation"), ("s. r. o.", "abbreviation"), ("atd", "abbreviation"),
        (".", "end")]


def test_symbols_urls_emails_other_scripts():
    text = "Viz https://example.cz/a?b=1, piš na jan.novak@example.cz 😀👍🏽🇨🇿 Привет 日本 ∑ % §"
    tokens = toks(text)
    kinds = [(t.surface, t.kind, t.subkind) for t in tokens]
    assert ("https://example.cz/a?b=1", "symbol", "url") in kinds
    assert ("jan.novak@example.cz", "symbol", "email") in kinds
    assert [t.surface for t in tokens if t.subkind == "emoji"] == ["😀", "👍🏽", "🇨🇿"]
    assert ("Привет", "symbol", "foreign") in kinds
    assert ("日本", "symbol", "foreign") in kinds
    assert [t.kind for t in toks("Nguyễn naïve")] == ["word", "word"]  # Latin with diacritics
    assert ("∑", "symbol", "other") in kinds
    assert [t.norm for t in tokens if t.subkind == "symbol"] == ["procento", "paragraf"]


def test_invisible_characters_are_dropped_from_words():
    tokens = toks("Jih\u00adlavy\u200b")
    assert [(t.norm, t.lemma) for t in tokens] == [("Jihlavy", "Jihlava")]
    assert tokens[0].surface == "Jih\u00adlavy\u200b"


def test_decomposed_letters_are_composed():
    tokens = toks("Jihlave\u030c")  # e + combining caron
    assert [t.norm for t in tokens] == ["Jihlavě"]


def test_bad_input_types_raise_text_error():
    for bad in (b"bytes", None, 5):
        with pytest.raises(TextError):
            list(tokenize(bad))
    with pytest.raises(TextError):
        list(tokenize(["ok", b"bytes"]))


def test_iterable_input_streams_with_whole_text_offsets():
    text = "Jedu do Jihlavy, tj. na 1. 5. 2024.\n\nPak 1 250 lidí dvacet jedna.\n" * 3
    lines = text.splitlines(keepends=True)
    assert list(tokenize(lines)) == list(tokenize(text))


def test_tokens_stream_lazily_from_an_endless_source():
    import itertools

    endless = itertools.repeat("Jedu do Jihlavy, tj. 1 250 lidí. ")
    first = list(itertools.islice(tokenize(endless), 40))
    assert [t.norm for t in first[:4]] == ["jedu", "do", "Jihlavy", ","]
    assert first[-1].sentence >= 3
    piece = len("Jedu do Jihlavy, tj. 1 250 lidí. ")
    assert (first[9].surface, first[9].start) == ("Jedu", piece)  # offsets run on across pieces


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.text(alphabet="ab 1.,\n\u00a0„“-:tjč", max_size=60), st.randoms(use_true_random=False))
def test_chunking_never_changes_tokens(text, rnd):
    cuts = sorted(rnd.sample(range(len(text) + 1), min(len(text) + 1, 4)))
    pieces = [text[i:j] for i, j in zip([0, *cuts], [*cuts, len(text)], strict=True)]
    assert list(tokenize(pieces)) == list(tokenize(text))


_PLAIN = Analyzer(TableLemmatizer({}), expand_abbreviations=False, number_words=False)


def _check_anything(text: str, analyzer: Analyzer | None = None) -> None:
    try:
        tokens = list(analyzer.tokens(text) if analyzer else tokenize(text))
    except SigntransError:
        return
    last_sentence = 0
    for token in tokens:
        assert text[token.start : token.end] == token.surface
        assert token.kind in ("word", "number", "punct", "symbol")
        assert token.sentence >= last_sentence
        last_sentence = token.sentence
    covered = set()
    for token in tokens:
        covered.update(range(token.start, token.end))
    # What no token covers is white space, a glyphless format character or a control
    # character (which never reaches a token: it would garble a terminal printing the gloss).
    skippable = re.compile(f"[\\s{nz.INVISIBLE}{nz.CONTROLS}]")
    assert all(skippable.fullmatch(text[i]) for i in range(len(text)) if i not in covered)


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=80))
def test_random_unicode_never_crashes_and_loses_nothing(text):
    _check_anything(text)


_CZECHISH = st.lists(
    st.one_of(
        st.sampled_from(list("aáčdeěijlnoprsštuvyzžAČJNPS 0123456789.,:;-–„“'()%°\n\u00a0")),
        st.sampled_from(["tj.", "s. r. o.", "dvacet", "jedna", "tisíc", "1. 5. ", "14:30",
                         " IV.", "😀", "https://a.cz", "př. n. l.", "Karel"]),
    ),
    max_size=30,
).map("".join)


@settings(max_examples=300, deadline=None)
@given(_CZECHISH)
def test_czech_like_text_never_crashes_with_either_analyzer(text):
    _check_anything(text)
    _check_anything(text, _PLAIN)


@pytest.mark.slow
@settings(max_examples=10_000, deadline=None)
@given(st.text(max_size=200))
def test_random_unicode_ten_thousand(text):
    _check_anything(text)


def test_every_pud_sentence_tokenizes(corpus_path):
    analyzer = Analyzer()
    count = 0
    for text, _words in read_conllu(corpus_path):
        tokens = list(analyzer.tokens(text))
        covered = {i for t in tokens for i in range(t.start, t.end)}
        assert all(text[i].isspace() for i in range(len(text)) if i not in covered), text
        assert all(text[t.start : t.end] == t.surface and t.lemma for t in tokens), text
        count += 1
    assert count == 1000


def test_sentence_boundaries_of_joined_pud_sentences(corpus_path):
    from signtrans.text import sentence_split_accuracy

    split = sentence_split_accuracy(corpus_path, tokenize)
    assert split.gold == 999
    assert split.precision >= 0.995
    assert split.recall >= 0.99


def test_pud_sentences_stay_mostly_single(corpus_path):
    # Each PUD entry is one sentence; the splitter may only rarely cut one (ellipsis cases).
    split = sum(len(list(sentences(text))) > 1 for text, _ in read_conllu(corpus_path))
    assert split <= 5


_STREAM_10MB = """
import random, sys
from signtrans.text import read_conllu, tokenize
texts = [t for t, _ in read_conllu(sys.argv[1])]
rnd = random.Random(5)
def lines():
    size = 0
    while size < 10_000_000:
        line = rnd.choice(texts) + "\\n"
        size += len(line.encode())
        yield line
count = sum(1 for _ in tokenize(lines()))
peak = next(int(l.split()[1]) for l in open("/proc/self/status") if l.startswith("VmHWM:"))
print(count, peak * 1024)
"""


@pytest.mark.slow
def test_ten_megabytes_stream_in_bounded_memory(corpus_path):
    import subprocess
    import sys
    from pathlib import Path

    if not Path("/proc/self/status").exists():
        pytest.skip("peak memory is read from /proc (Linux)")
    # A fresh process: its high-water mark is the tokenizer's, not the test runner's.
    root = Path(__file__).resolve().parent.parent
    out = subprocess.run([sys.executable, "-c", _STREAM_10MB, str(corpus_path)], cwd=root,
                         capture_output=True, text=True, check=True, timeout=600)
    count, peak = map(int, out.stdout.split())
    assert count > 1_000_000
    assert peak < 300 * 2**20


@pytest.mark.parametrize("text", ["ahoj\x1b[31m dům", "ahoj\x00dům", "ahoj\x07\x7f\x9bdům",
                                  "\u200fahoj\u200e \u2067x\u2069 \u202edům\u202c"])
def test_control_and_bidi_characters_never_reach_a_token(text):
    # A gloss printed to a terminal must not carry ESC sequences or invisible direction marks.
    tokens = list(tokenize(text))
    words = [t.norm for t in tokens if t.kind == "word"]
    assert words[0] == "ahoj" and words[-1] == "dům"
    for t in tokens:
        assert not re.search(f"[{nz.CONTROLS}\u200e\u200f\u202a-\u202e\u2066-\u2069]",
                             t.norm or t.surface), t


# -- pronouns (issue 11, item 16) -------------------------------------------------------------


@pytest.mark.parametrize("text, lemma", [
    ("Ty jsi můj přítel.", "ty"),
    ("Ty se máš!", "ty"),
    ("Ty už víš všechno.", "ty"),
    ("A ty?", "ty"),
    ("Kdo jsi ty", "ty"),
    ("Ty knihy jsou moje.", "ten"),
    ("Ty, které přišly, odešly.", "ten"),
    ("To jsou ty nejlepší.", "ten"),
])
def test_ty_is_the_pronoun_before_its_verb_or_at_the_end(text, lemma):
    ty = [t for t in tokenize(text) if t.norm == "ty"]
    assert [t.lemma for t in ty] == [lemma], text


def test_ty_keeps_every_token_and_its_order():
    text = "Ty se už máš, ty ty knihy? A ty"
    tokens = list(tokenize(text))
    assert "".join(t.surface for t in tokens) == text.replace(" ", "")
    assert [t.lemma for t in tokens if t.norm == "ty"] == ["ty", "ten", "ten", "ty"]


def test_pronoun_lexemes_keep_person_and_number():
    # The UD lemma of a pronoun keeps its person, not its number: "nás" is "já", "naše" is
    # "můj". The lexicon is searched by the pronoun that is signed (MY, NÁŠ), the lemma stays.
    text = "Vy jste naši přátelé, oni jsou jejich a vás i nás to těší. Dej to nám."
    got = {t.norm: (t.lemma, t.lexeme) for t in tokenize(text) if t.kind == "word"}
    assert got["nás"] == ("já", "my") and got["nám"] == ("já", "my")
    assert got["vy"][1] == "vy" and got["vás"][1] == "vy"
    assert got["naši"] == ("můj", "náš")
    assert got["oni"] == ("on", "oni") and got["jejich"] == ("jeho", "jejich")
    assert got["přátelé"][0] == got["přátelé"][1] == "přítel"  # other words: lexeme = lemma


def test_nam_with_a_dot_is_the_square_only_before_its_name():
    assert [t.norm for t in tokenize("Dej to nám.")] == ["dej", "to", "nám", "."]
    assert [t.norm for t in tokenize("Sraz je na nám. Míru.")][3] == "náměstí"


def test_the_ty_rule_never_fires_on_the_demonstratives_of_pud(corpus_path):
    # PUD's 9 "ty" are all the plural of "ten" (gold lemma ten): none may become the pronoun.
    seen = 0
    for text, words in read_conllu(corpus_path):
        if not any(form.lower() == "ty" for form, _, _ in words):
            continue
        for t in tokenize(text):
            if t.norm == "ty":
                seen += 1
                assert t.lemma == "ten", text
    assert seen == 9
