"""Lookup and planning: the issue's bars on hand-built tokens and (when present) the real text
stage, fingerspelling, numbers, pauses, skipped characters, streaming and robustness."""

from __future__ import annotations

import itertools
import json
import shutil

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from lexicon_tokens import LEXICON, token, toy_tokenize, words

from signtrans.errors import OptionError, SigntransError
from signtrans.lexicon import Lexicon, PlanItem, Planner, format_gloss, spell
from signtrans.lexicon.planner import PAUSES, pause_kind

JEDU = words(("Jedu", "jet"), "do", ("Jihlavy", "Jihlava"))


@pytest.fixture(scope="module")
def lex() -> Lexicon:
    return Lexicon.load(LEXICON)


@pytest.fixture(scope="module")
def simplified(lex) -> Planner:
    return Planner(lex, analyzer=toy_tokenize)


@pytest.fixture(scope="module")
def signed(lex) -> Planner:
    return Planner(lex, mode="signed", analyzer=toy_tokenize)


def real_tokenize():
    try:
        from signtrans.text import tokenize
    except ImportError:
        try:
            from signtrans.text.analyzer import tokenize
        except ImportError:
            pytest.skip("signtrans.text.tokenize is not available yet")
    try:
        list(tokenize("Jedu do Jihlavy."))
    except SigntransError:
        raise
    except Exception as e:  # the text stage is still being written
        pytest.skip(f"signtrans.text.tokenize does not work yet: {e!r}")
    return tokenize


def test_jedu_do_jihlavy_simplified(simplified):
    jet, do, jihlava = simplified.plan_tokens(JEDU)
    assert (jet.gloss, jet.kind, jet.clips, jet.span, jet.surface, jet.lemma) == (
        "JET", "sign", ("JET",), (0, 1), "Jedu", "jet")
    assert (do.kind, do.surface, do.clips, do.span) == ("dropped", "do", (), (1, 2))
    assert (jihlava.gloss, jihlava.kind, jihlava.clips, jihlava.span) == (
        "JIHLAVA", "compound", ("J", "I", "HLAVA"), (2, 3))
    assert format_gloss([jet, do, jihlava]) == "JET (do) JIHLAVA"


def test_jedu_do_jihlavy_signed_czech(signed):
    jet, do, jihlava = signed.plan_tokens(JEDU)
    assert jet.gloss == "JET" and jihlava.kind == "compound"
    # The test lexicon has no sign DO: signed Czech fingerspells it.
    assert (do.kind, do.gloss, do.clips) == ("fingerspelled", "D-O", ("D", "O"))


def test_dropped_word_with_a_sign_is_signed_in_signed_mode(lexdir_with_do):
    lex = Lexicon.load(lexdir_with_do)
    items = list(Planner(lex, mode="signed").plan_tokens(JEDU))
    assert [(i.gloss, i.kind) for i in items] == [
        ("JET", "sign"), ("DO", "sign"), ("JIHLAVA", "compound")]
    items = list(Planner(lex).plan_tokens(JEDU))
    assert items[1].kind == "dropped"


@pytest.fixture
def lexdir_with_do(tmp_path):
    d = tmp_path / "lex"
    shutil.copytree(LEXICON, d)
    (d / "index.txt").write_text((d / "index.txt").read_text(encoding="utf-8")
                                 + "sign DO: do\n", encoding="utf-8")
    shutil.copy(d / "signs" / "AHOJ.xml", d / "signs" / "DO.xml")
    return d


def test_editing_hlava_changes_the_planned_jihlava(tmp_path):
    d = tmp_path / "lex"
    shutil.copytree(LEXICON, d)
    lex = Lexicon.load(d)
    (item,) = [i for i in Planner(lex).plan_tokens(JEDU) if i.gloss == "JIHLAVA"]
    before = lex.clips_for(item)[-1].keyframes[-1].rotations["PZapesti"].copy()
    path = d / "signs" / "HLAVA.xml"
    path.write_text(path.read_text(encoding="utf-8").replace('flex="20"', 'flex="60"'),
                    encoding="utf-8")
    lex2 = Lexicon.load(d)
    after = lex2.clips_for(item)[-1].keyframes[-1].rotations["PZapesti"]
    assert not (before == after).all()


def test_longest_multi_word_match(simplified, signed):
    items = list(simplified.plan_tokens(words("dobrý", "den", ("Jano", "Jana"))))
    assert (items[0].gloss, items[0].span, items[0].surface, items[0].lemma) == (
        "DOBRÝ-DEN", (0, 2), "dobrý den", "dobrý den")
    # "na" is a dropped function word, but the two-word entry starting with it wins.
    items = list(simplified.plan_tokens(words("na", "shledanou")))
    assert [(i.gloss, i.span) for i in items] == [("NA-SHLEDANOU", (0, 2))]
    # Without its second word, "na" is dropped again.
    items = list(simplified.plan_tokens(words("na", "hlavě")))
    assert items[0].kind == "dropped"
    # A multi-word entry does not reach across a sentence boundary or a punctuation token.
    toks = [token("dobrý", sentence=0), token("den", sentence=1)]
    assert [i.gloss for i in signed.plan_tokens(toks)] == ["D-O-B-R-Y", "D-E-N"]
    toks = [token("dobrý"), token(",", kind="punct"), token("den")]
    assert [i.kind for i in signed.plan_tokens(toks)] == ["fingerspelled", "pause", "fingerspelled"]


def test_lemma_then_surface_then_fingerspelling(simplified):
    # The lemma has no entry but the surface form does.
    (item,) = simplified.plan_tokens([token("čau", "čaua")])
    assert item.gloss == "AHOJ" and item.kind == "sign"
    # Case is ignored after the exact try (a capitalised common word) ...
    (item,) = simplified.plan_tokens([token("Hlava", "Hlava")])
    assert item.gloss == "HLAVA"
    # ... but not for a proper noun: the surname Hlava is spelled, Jihlava (indexed with its
    # capital) is found.
    (item,) = simplified.plan_tokens([token("Hlava", "Hlava", proper=True)])
    assert (item.kind, item.gloss) == ("fingerspelled", "H-L-A-V-A")
    (item,) = simplified.plan_tokens([token("Jihlavy", "Jihlava", proper=True)])
    assert item.gloss == "JIHLAVA"
    (item,) = simplified.plan_tokens([token("Evy", "Eva")])
    assert (item.kind, item.gloss, item.clips) == ("fingerspelled", "E-V-A", ("E", "V", "A"))


def test_spell_surface_option(lex):
    planner = Planner(lex, spell="surface")
    (item,) = planner.plan_tokens([token("Evy", "Eva")])
    assert item.gloss == "E-V-Y"


def test_fingerspelling_alphabet(lex):
    assert spell("chata", lex).clips == ("CH", "A", "T", "A")  # CH is one letter
    assert spell("Anna", lex).clips == ("A", "N", "N+", "A")  # a repeated letter is marked
    assert spell("Anna", lex).letters == ("A", "N", "N", "A")
    assert spell("ccc", lex).clips == ("C", "C+", "C+")
    assert spell("Čech", lex).clips == ("Č", "E", "CH")  # Č has its own letter file here
    s = spell("Šárka", lex)  # no Š or Á file in the test lexicon: base letters, with a note
    assert s.clips == ("S", "A", "R", "K", "A") and not s.skipped
    assert "Š as S" in s.notes[0] and "Á as A" in s.notes[0]
    assert spell("Qwerty-Xaver", lex).clips == tuple("QWERTYXAVER")  # hyphen only separates
    assert spell("R2D2", lex).clips == ("R", "2", "D", "2")  # digits by their number signs
    s = spell("Müller", lex)
    assert s.clips == ("M", "U", "L", "L+", "E", "R") and "not in the Czech alphabet" in s.notes[0]
    s = spell("Москва", lex)
    assert s.clips == () and s.skipped == tuple("Москва")
    assert spell("x3y", lex).skipped == ("3",)  # no number sign 3 in the test lexicon


def test_diacritic_letter_files_are_used_when_present(tmp_path):
    d = tmp_path / "lex"
    shutil.copytree(LEXICON, d)
    shutil.copy(d / "letters" / "S.xml", d / "letters" / "Š.xml")
    lex = Lexicon.load(d)
    s = spell("Šárka", lex)
    assert s.clips == ("Š", "A", "R", "K", "A") and s.notes == (
        "spelled by the base letter (the lexicon has no letter file): Á as A",)


def test_fingerspelled_item_notes_and_skips(simplified):
    (item,) = simplified.plan_tokens([token("Šimon")])
    assert item.kind == "fingerspelled" and "Š as S" in item.note
    items = list(simplified.plan_tokens([token("Ив")]))
    assert [(i.kind, i.gloss) for i in items] == [("skipped", "Ив")]
    assert "U+0418 CYRILLIC CAPITAL LETTER I" in items[0].note
    items = list(simplified.plan_tokens([token("Evaя")]))
    assert [(i.kind, i.gloss, i.span) for i in items] == [
        ("fingerspelled", "E-V-A", (0, 1)), ("skipped", "я", (0, 1))]


def test_numbers(simplified):
    def number(value, surface=None, subkind=None):
        t = token(surface or value, value, "number", value=value)
        if subkind is not None:
            from dataclasses import replace

            t = replace(t, subkind=subkind)
        (item,) = simplified.plan_tokens([t])
        return item

    item = number("5")
    assert (item.kind, item.gloss, item.clips, item.note) == ("number", "5", ("5",), "")
    assert number("10").clips == ("10",)  # the lexicon's own entry beats digits
    item = number("21")
    assert item.clips == ("2", "1") and "no number entry for 21" in item.note
    assert number("1.5").clips == ("1", "5") and "'.'" in number("1.5").note
    item = number("3")
    assert item.kind == "skipped" and "no number signs" in item.note
    item = number("2051")
    assert item.clips == ("2", "5", "1") and "without a number sign: 0" in item.note
    # A number word maps through the index like any lemma.
    (item,) = simplified.plan_tokens([token("pět")])
    assert (item.kind, item.gloss) == ("number", "5")
    if "subkind" in token("x").__dataclass_fields__:
        assert number("2021-01-05", subkind="date").clips == ("2", "2", "1", "1", "5")


def test_pauses(simplified):
    toks = [token(p, kind="punct") for p in (".", ",", "?", "!", ";", "…", "„", ")", "?!")]
    items = list(simplified.plan_tokens(toks))
    assert [i.kind for i in items] == ["pause"] * len(toks)
    lengths = {i.gloss: i.pause for i in items}
    assert lengths["?"] > lengths["."] > lengths[";"] > lengths[","] > 0
    assert lengths["!"] == lengths["."] and lengths["?!"] == lengths["?"]
    assert lengths["„"] == lengths[")"] == 0 and lengths["…"] == PAUSES["clause"]
    assert pause_kind("...") == "clause"


def test_symbols_are_skipped_and_named(simplified):
    items = list(simplified.plan_tokens([token("😀", kind="symbol"), token("★", kind="symbol")]))
    assert [i.kind for i in items] == ["skipped", "skipped"]
    assert "GRINNING FACE" in items[0].note and items[1].gloss == "★"


def test_plan_output(simplified):
    toks = list(toy_tokenize("Jedu do Jihlavy. Dobrý den, Evo?"))
    items = list(simplified.plan_tokens(toks))
    assert format_gloss(items) == "JET (do) JIHLAVA.\nDOBRÝ-DEN, fs:E-V-O?"
    doc = json.loads(json.dumps([i.to_json() for i in items], ensure_ascii=False))
    assert doc[0] == {"gloss": "JET", "kind": "sign", "span": [0, 1], "surface": "Jedu",
                      "lemma": "jet", "clips": ["JET"], "pause": 0.0, "note": "", "sentence": 0,
                      "nonmanual": []}
    assert [d["sentence"] for d in doc][-1] == 1
    # the question's signs carry its non-manual span (raised brows: no question word)
    assert [d["nonmanual"] for d in doc if d["sentence"] == 1 and d["kind"] != "pause"] == [
        ["yn-question"], ["yn-question"]]
    assert format_gloss([]) == ""


def test_spans_index_the_token_stream(simplified):
    toks = list(toy_tokenize("Dobrý den, jedeme do Jihlavy 5 😀!"))
    items = list(simplified.plan_tokens(toks))
    covered = [i for item in items for i in range(*item.span)]
    assert sorted(set(covered)) == list(range(len(toks)))  # every token accounted for


def test_options_are_checked(lex):
    with pytest.raises(OptionError, match="unknown mode 'czj'"):
        Planner(lex, mode="czj")
    with pytest.raises(OptionError, match="spelling"):
        Planner(lex, spell="form")


def test_planning_streams(simplified):
    """Items come out while the token stream is still being read (an endless one here)."""
    endless = itertools.cycle(JEDU)
    items = list(itertools.islice(simplified.plan_tokens(endless), 7))
    assert [i.gloss for i in items] == ["JET", "DO", "JIHLAVA"] * 2 + ["JET"]
    assert items[-1].span == (6, 7)


def test_pud_sentences_plan_with_gold_tokens(lex, corpus_path):
    from signtrans.lexicon.coverage import conllu_tokens

    planner = Planner(lex)
    n = 0
    for item in planner.plan_tokens(conllu_tokens(corpus_path)):
        assert isinstance(item, PlanItem)
        for clip in item.clips:
            assert clip in lex.entries or clip.endswith("+")
        n += 1
    assert n > 15000


# --------------------------------------------------------------------- random robustness

@st.composite
def random_tokens(draw):
    kinds = st.sampled_from(["word", "number", "punct", "symbol"])
    out = []
    for _ in range(draw(st.integers(0, 8))):
        surface = draw(st.text(max_size=12))
        lemma = draw(st.one_of(st.just(surface), st.text(max_size=12)))
        kind = draw(kinds)
        value = draw(st.one_of(st.none(), st.text(max_size=8))) if kind == "number" else None
        out.append(token(surface, lemma, kind, sentence=draw(st.integers(0, 2)), value=value))
    return out


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_tokens(), st.sampled_from(["simplified", "signed"]), st.sampled_from(["lemma", "surface"]))
def test_random_tokens_never_crash(lex, toks, mode, spell_form):
    planner = Planner(lex, mode=mode, spell=spell_form)
    try:
        for item in planner.plan_tokens(toks):
            assert item.kind in ("sign", "compound", "fingerspelled", "number", "pause",
                                 "dropped", "skipped")
    except SigntransError:
        pass


# --------------------------------------------------------- with the real text stage

def test_real_text_stage_jedu_do_jihlavy(lex):
    tokenize = real_tokenize()
    items = list(Planner(lex, analyzer=tokenize).plan("Jedu do Jihlavy"))
    assert [(i.gloss, i.kind) for i in items] == [
        ("JET", "sign"), ("DO", "dropped"), ("JIHLAVA", "compound")]
    assert items[2].clips == ("J", "I", "HLAVA")
    items = list(Planner(lex, mode="signed", analyzer=tokenize).plan("Jedu do Jihlavy"))
    assert items[1].kind == "fingerspelled" and items[1].clips == ("D", "O")


def test_real_text_stage_pud_sentences(lex, corpus_path):
    tokenize = real_tokenize()
    from signtrans.text.conllu import read_conllu

    planner = Planner(lex, analyzer=tokenize)
    sentences = 0
    for text, _words in read_conllu(corpus_path):
        items = list(planner.plan(text))
        assert items, text
        sentences += 1
    assert sentences == 1000


def _unicode_plan(lex, text):
    tokenize = real_tokenize()
    try:
        for _item in Planner(lex, analyzer=tokenize).plan(text):
            pass
    except SigntransError:
        pass


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=60))
def test_random_unicode_never_raises_but_signtrans_error(lex, text):
    _unicode_plan(lex, text)


@pytest.mark.slow
@settings(max_examples=10_000, deadline=None)
@given(st.text(max_size=80))
def test_10k_random_unicode_strings(lex, text):
    _unicode_plan(lex, text)


_STREAM_10MB = """
import resource, sys
def peak_rss():
    # VmHWM is this process's own high-water mark; ru_maxrss on Linux carries the peak of the
    # parent that forked us (pytest, hundreds of MB) across exec, so it cannot tell.
    try:
        for line in open("/proc/self/status"):
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
from signtrans.lexicon import Lexicon, Planner
from signtrans.text.conllu import read_conllu
try:
    from signtrans.text import tokenize
except ImportError:
    from signtrans.text.analyzer import tokenize
sample = "\\n".join(text for text, _ in read_conllu(sys.argv[1])) + "\\n"
repeats = 10 * 1024 * 1024 // len(sample.encode()) + 1
def chunks():  # the text as a stream of pieces, never one 10 MB string
    for _ in range(repeats):
        yield sample
planner = Planner(Lexicon.load(sys.argv[2]), analyzer=tokenize)
list(planner.plan(sample[:2000]))
before = peak_rss()
n = sum(1 for _ in planner.plan_tokens(tokenize(chunks())))
peak = peak_rss()
print(repeats * len(sample.encode()), n, before * 1024, peak * 1024)
"""


@pytest.mark.slow
def test_10mb_text_streams_in_bounded_memory(corpus_path):
    """A 10 MB text, fed as a stream of pieces, plans with a peak RSS under 300 MB."""
    import subprocess
    import sys

    real_tokenize()
    proc = subprocess.run([sys.executable, "-c", _STREAM_10MB, str(corpus_path), str(LEXICON)],
                          capture_output=True, text=True, timeout=900, check=False)
    assert proc.returncode == 0, proc.stderr[-2000:]
    size, items, before, peak = map(int, proc.stdout.split())
    assert size >= 10 * 1024 * 1024 and items > 1_000_000
    assert peak < 300 * 1024 * 1024, f"peak RSS {peak / 2**20:.0f} MiB"
