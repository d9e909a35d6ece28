"""The lexicon loader: index, lazy clips, handshape expansion, compounds, check()."""

from __future__ import annotations

import os
import shutil

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from lexicon_tokens import LEXICON

from signtrans.character.anatomy import mirror_rotation
from signtrans.character.bones import mirror_name
from signtrans.errors import KeyframeError, LexiconError
from signtrans.lexicon import Lexicon, PlanItem, check_lexicon
from signtrans.lexicon.keyframes import finger_bones
from signtrans.lexicon.lexicon import PART_TRANSITION


@pytest.fixture(scope="module")
def lex() -> Lexicon:
    return Lexicon.load(LEXICON)


@pytest.fixture
def lexdir(tmp_path):
    """A private copy of the test lexicon, to edit."""
    d = tmp_path / "lex"
    shutil.copytree(LEXICON, d)
    return d


def test_the_test_lexicon_is_sound(lex):
    assert lex.check() == []
    assert lex.entries["HLAVA"].kind == "sign"
    assert lex.entries["JIHLAVA"].kind == "compound"
    assert lex.entries["JIHLAVA"].parts == ("J", "I", "HLAVA")
    assert lex.entries["5"].kind == "number"
    assert {"A", "CH", "Č", "+"} <= set(lex.letters) and "Š" not in lex.letters
    assert set(lex.handshapes) == {"B", "S", "I", "L"}
    assert lex.max_words == 2
    assert lex.is_dropped("do") and lex.is_dropped("být") and not lex.is_dropped("hlava")


def test_lookup(lex):
    assert lex.lookup("hlava").gloss == "HLAVA"
    assert lex.lookup("čau").gloss == "AHOJ"  # a synonym
    assert lex.lookup(("dobrý", "den")).gloss == "DOBRÝ-DEN"
    assert lex.lookup("dobrý  den").gloss == "DOBRÝ-DEN"
    assert lex.lookup("Jihlava").gloss == "JIHLAVA"
    assert lex.lookup("jihlava").gloss == "JIHLAVA"  # case-insensitive second
    assert lex.lookup("HLAVA").gloss == "HLAVA"
    assert lex.lookup("pět").gloss == "5"
    assert lex.lookup("noha") is None
    # Lemmas are compared after NFC: a decomposed "čau" is the same lemma.
    assert lex.lookup("c\u030cau").gloss == "AHOJ"


def test_clips_are_lazy_and_cached(lexdir):
    lex = Lexicon.load(lexdir)
    assert lex._clips == {}  # nothing read at load time
    a = lex.clip("HLAVA")
    assert lex.clip("HLAVA").keyframes[1] is a.keyframes[1]  # cached parse
    assert len(lex._clips) == 2  # HLAVA and its handshape B


def test_handshapes_are_expanded(lex):
    clip = lex.clip("HLAVA")
    assert clip.resolved and clip.name == "HLAVA"
    k0, k1 = clip.keyframes
    shape = lex.handshape("B")
    assert set(shape) == set(finger_bones("P"))
    for bone in finger_bones("P"):
        np.testing.assert_array_equal(k0.rotations[bone], shape[bone])
    # The second keyframe sets only the wrist: the fingers hold (motion stage's job).
    assert set(k1.rotations) == {"PZapesti"}
    assert k0.handshapes == {"P": "B"} and len(k0.placements) == 1


def test_left_hand_gets_the_mirror_image(lex):
    k = lex.clip("JET").keyframes[0]
    right = lex.handshape("B", "P")
    for bone, q in right.items():
        np.testing.assert_array_equal(k.rotations[mirror_name(bone)], mirror_rotation(q))
    # JET sets the same anatomical angles on both arms: mirror images.
    np.testing.assert_allclose(k.rotations["LPaze"], mirror_rotation(k.rotations["PPaze"]), atol=1e-15)


def test_explicit_rotation_tweaks_the_handshape(lex):
    k = lex.clip("5").keyframes[0]
    np.testing.assert_array_equal(k.rotations["PPalecA"], [1, 0, 0, 0])
    assert not np.array_equal(lex.handshape("S")["PPalecA"], [1, 0, 0, 0])
    np.testing.assert_array_equal(k.rotations["PMalicekA"], lex.handshape("S")["PMalicekA"])


def test_handshape_omitted_fingers_are_straight(lex):
    shape = lex.handshape("L")  # index and thumb straight: not in the file
    np.testing.assert_array_equal(shape["PUKazovacekA"], [1, 0, 0, 0])


def test_compound_is_resolved_by_reference(lex):
    assert lex.leaves("JIHLAVA") == ("J", "I", "HLAVA")
    assert lex.leaves("VELKA-JIHLAVA") == ("J", "I", "HLAVA", "A")
    assert lex.leaves("HLAVA") == ("HLAVA",)
    clip = lex.clip("JIHLAVA")
    parts = [lex.clip(g) for g in ("J", "I", "HLAVA")]
    assert len(clip.keyframes) == sum(len(p.keyframes) for p in parts)
    # A part's "reach from wherever" first transition gets a real duration inside the join.
    assert clip.keyframes[0].time == 0
    assert clip.keyframes[2].time == PART_TRANSITION
    assert clip.duration == pytest.approx(sum(p.duration for p in parts) + 2 * PART_TRANSITION)
    item = PlanItem("JIHLAVA", "compound", (2, 3), "Jihlavy", "Jihlava", ("J", "I", "HLAVA"))
    assert [c.name for c in lex.clips_for(item)] == ["J", "I", "HLAVA"]


def test_editing_a_part_changes_the_compound(lexdir):
    lex = Lexicon.load(lexdir)
    before = lex.clip("JIHLAVA")
    path = lexdir / "signs" / "HLAVA.xml"
    text = path.read_text(encoding="utf-8").replace('flex="20"', 'flex="-45"')
    path.write_text(text, encoding="utf-8")
    os.utime(path, ns=(1, 1))  # a different stamp even on a coarse clock
    for fresh in (lex, Lexicon.load(lexdir)):  # the loaded lexicon sees the edit too
        after = fresh.clip("JIHLAVA")
        assert not np.allclose(after.keyframes[-1].rotations["PZapesti"],
                               before.keyframes[-1].rotations["PZapesti"])
        np.testing.assert_array_equal(after.keyframes[-1].rotations["PZapesti"],
                                      fresh.clip("HLAVA").keyframes[-1].rotations["PZapesti"])
        # ... and every compound that uses it, through another compound as well.
        np.testing.assert_array_equal(fresh.clip("VELKA-JIHLAVA").keyframes[4].rotations["PZapesti"],
                                      after.keyframes[-1].rotations["PZapesti"])


def test_repeated_letter(lexdir):
    lex = Lexicon.load(lexdir)
    rep = lex.clip("N+")
    assert rep.name == "N+"
    # The generic repeat movement moves the arm only; the fingers keep the letter.
    assert not any(set(k.rotations) & set(finger_bones("P")) for k in rep.keyframes)
    assert len(rep.keyframes) == 2
    (lexdir / "letters" / "N+.xml").write_text(
        '<keyframes><keyframe time="80"><handshape hand="P" name="B"/></keyframe></keyframes>',
        encoding="utf-8")
    lex = Lexicon.load(lexdir)
    assert len(lex.clip("N+").keyframes) == 1  # the letter's own repeat wins
    (lexdir / "letters" / "+.xml").unlink()
    lex = Lexicon.load(lexdir)
    assert [len(k.rotations) for k in lex.clip("A+").keyframes] == [
        len(k.rotations) for k in lex.clip("A").keyframes]  # no movement file: the letter again


def test_unknown_gloss(lex):
    with pytest.raises(LexiconError, match="unknown gloss"):
        lex.clip("NOHA")
    with pytest.raises(LexiconError, match="unknown gloss"):
        lex.clip("Š+")
    with pytest.raises(LexiconError, match="unknown handshape"):
        lex.handshape("Y")


def test_load_errors(tmp_path, lexdir):
    with pytest.raises(LexiconError, match="no such lexicon folder"):
        Lexicon.load(tmp_path / "nope")
    (tmp_path / "file").write_text("x")
    with pytest.raises(LexiconError, match="not a folder"):
        Lexicon.load(tmp_path / "file")
    (tmp_path / "empty").mkdir()
    with pytest.raises(LexiconError, match="no index.txt"):
        Lexicon.load(tmp_path / "empty")
    (lexdir / "index.txt").write_bytes(b"sign HLAVA: hlava\nsign X: \xff\n")
    with pytest.raises(LexiconError) as info:
        Lexicon.load(lexdir)
    assert info.value.line == 2 and "UTF-8" in str(info.value)
    assert check_lexicon(tmp_path / "nope")[0].message == "no such lexicon folder"


def test_strict_load_raises_on_index_problems(lexdir):
    index = lexdir / "index.txt"
    index.write_text(index.read_text(encoding="utf-8") + "sing NOHA: noha\nsign HLAVA: hlavička\n",
                     encoding="utf-8")
    with pytest.raises(LexiconError) as info:
        Lexicon.load(lexdir)
    assert "unknown statement 'sing'" in str(info.value) and "and 1 more" in str(info.value)
    lex = Lexicon.load(lexdir, strict=False)
    assert len(lex.index_problems) == 2
    assert lex.clip("HLAVA").name == "HLAVA"  # the rest is usable


def test_bad_keyframe_file_raises_on_use(lexdir):
    (lexdir / "signs" / "AHOJ.xml").write_text(
        '<keyframes>\n<keyframe time="-3"/>\n</keyframes>', encoding="utf-8")
    lex = Lexicon.load(lexdir)  # lazy: loading does not read it
    with pytest.raises(KeyframeError) as info:
        lex.clip("AHOJ")
    assert str(info.value) == f"{lexdir / 'signs' / 'AHOJ.xml'}:2: AHOJ: time='-3' is negative"
    with pytest.raises(KeyframeError):
        lex.clip("POZDRAV")  # a compound using it


BROKEN_INDEX = """\
sign HLAVA: hlava
sign JET: jet
sign JET: jezdit
sign NOHA: noha, hlava
sign RUKA
compound JIHLAVA = J I HLAVA: Jihlava
compound KRUH = KOLO: kruh
compound KOLO = KRUH A: kolo
compound ZLE = HLAVA Q9 Š: zle
number 5: pět
number pět: pět
drop do, na
drop: a,, v
bogus line
compound NIC: nic
sign a b: c
sign AHOJ: ahoj
sign DOBRÝ-DEN: dobrý den
"""


def test_check_reports_every_problem_at_once(lexdir):
    (lexdir / "index.txt").write_text(BROKEN_INDEX, encoding="utf-8")
    (lexdir / "signs" / "JET.xml").write_text(
        '<keyframes>\n<keyframe time="0">\n<quat boneName="Ucho" w="1" x="0" y="0" z="0"/>\n'
        '<quat boneName="PPaze" w="0" x="0" y="0" z="0"/>\n</keyframe>\n</keyframes>\n',
        encoding="utf-8")
    (lexdir / "signs" / "AHOJ.xml").write_text(
        '<keyframes>\n<keyframe time="0">\n<handshape hand="P" name="Y"/>\n</keyframe>\n</keyframes>',
        encoding="utf-8")
    (lexdir / "handshapes" / "X.xml").write_text(
        '<keyframes>\n<keyframe time="0">\n<quat boneName="PPaze" w="1" x="0" y="0" z="0"/>\n'
        '</keyframe>\n<keyframe time="0"/>\n</keyframes>', encoding="utf-8")
    (lexdir / "letters" / "Ž.xml").write_text("<keyframes><keyframe", encoding="utf-8")
    (lexdir / "numbers" / "7.xml").write_text("<keyframes/>", encoding="utf-8")
    problems = Lexicon.load(lexdir, strict=False).check()
    text = [str(p) for p in problems]
    index = str(lexdir / "index.txt")
    signs = lexdir / "signs"

    def has(fragment, path=None, line=None):
        hits = [p for p in problems if fragment in p.message
                and (path is None or p.path == str(path)) and (line is None or p.line == line)]
        assert hits, f"{fragment!r} at {path}:{line} not in:\n" + "\n".join(text)

    has("duplicate gloss (first defined by line 2)", index, 3)
    has("lemma 'hlava' already belongs to HLAVA (line 1)", index, 4)
    has("file missing: signs/NOHA.xml", index, 4)
    has("file missing: signs/RUKA.xml", index, 5)
    has("compound cycle KRUH → KOLO → KRUH", index)
    has("unknown part 'Q9'", index, 9)
    has("unknown part 'Š'", index, 9)
    has("a number gloss is its value in digits", index, 11)
    has("expected 'drop: lemma, …'", index, 12)
    has("empty lemma in the drop list", index, 13)
    has("unknown statement 'bogus'", index, 14)
    has("expected 'compound GLOSS = PART PART …: lemma, …'", index, 15)
    has("'a b' is not a valid gloss", index, 16)
    has("unknown bone 'Ucho'", signs / "JET.xml", 3)
    has("zero quaternion", signs / "JET.xml", 4)
    has("unknown handshape 'Y'", signs / "AHOJ.xml", 2)
    has("a handshape has one keyframe, not 2", lexdir / "handshapes" / "X.xml", 5)
    has("sets only the right hand's fingers, not 'PPaze'", lexdir / "handshapes" / "X.xml", 3)
    has("malformed XML", lexdir / "letters" / "Ž.xml", 1)
    has("no 'number 7' line in index.txt names this file", lexdir / "numbers" / "7.xml")
    has("no keyframes", lexdir / "numbers" / "7.xml")
    # One line each, `path:line: item: message`.
    assert all("\n" not in t for t in text)
    assert f"{index}:3: JET: duplicate gloss (first defined by line 2)" in text
    # Letters and entries that are fine are not reported.
    assert not any(p.item in ("HLAVA", "DOBRÝ-DEN", "J") for p in problems)


def test_compound_cycle_at_run_time(lexdir):
    (lexdir / "index.txt").write_text(
        "compound A1 = B1: a\ncompound B1 = A1: b\n", encoding="utf-8")
    lex = Lexicon.load(lexdir)
    with pytest.raises(LexiconError, match="compound cycle A1 → B1 → A1"):
        lex.leaves("A1")


def test_nfd_file_names_are_found(lexdir):
    import unicodedata

    src = lexdir / "letters" / "Č.xml"
    src.rename(lexdir / "letters" / (unicodedata.normalize("NFD", "Č") + ".xml"))
    lex = Lexicon.load(lexdir)
    assert "Č" in lex.letters and lex.clip("Č").name == "Č"


def test_planning_needs_no_numpy():
    """A --gloss run loads the index and plans without importing numpy (cold start-up)."""
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from signtrans.lexicon import Lexicon, Planner\n"
        "from lexicon_tokens import LEXICON, words\n"
        "items = list(Planner(Lexicon.load(LEXICON)).plan_tokens(words(('Jedu', 'jet'), 'Anna')))\n"
        "assert [i.gloss for i in items] == ['JET', 'A-N-N-A'], items\n"
        "print('numpy' in sys.modules)\n"
    )
    here = os.path.dirname(__file__)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([here, os.path.dirname(here)])}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                         check=True).stdout
    assert out.strip() == "False"


_INDEX_ALPHABET = list("signcompoudrbe:=,# \nJIHLAVAhlava5ŠšXx+.-/")


@pytest.fixture(scope="module")
def fuzz_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("fuzz") / "lex"
    shutil.copytree(LEXICON, d)
    return d


@settings(max_examples=150, deadline=None)
@given(st.one_of(st.text(max_size=200), st.text(alphabet=_INDEX_ALPHABET, max_size=200)))
def test_random_index_never_crashes(fuzz_dir, text):
    (fuzz_dir / "index.txt").write_text(text, encoding="utf-8")
    try:
        lex = Lexicon.load(fuzz_dir, strict=False)
    except LexiconError:
        return
    for problem in lex.check():
        assert "\n" not in str(problem)
    for gloss in list(lex.entries)[:5]:
        try:
            lex.clip(gloss)
        except (LexiconError, KeyframeError):
            pass
