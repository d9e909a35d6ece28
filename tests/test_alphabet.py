"""The second fingerspelling alphabet: ``--alphabet two-handed`` and ``letters-two-handed/``."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from signtrans import paths
from signtrans.errors import LexiconError, OptionError
from signtrans.lexicon import Lexicon
from signtrans.pipeline import Pipeline, TranslateOptions

TWO_HANDED = ("A B C Č CH D Ď E F G H I J K L M N Ň O P Q R Ř S Š T Ť U V W X Y Z Ž").split()


def _cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "signtrans", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def lexicon():
    return Lexicon.load(paths.default_lexicon_dir())


def test_two_handed_letters_replace_the_ones_it_has(lexicon):
    two = lexicon.with_alphabet("two-handed")
    assert two.alphabet == "two-handed" and lexicon.alphabet == "one-handed"
    for letter in TWO_HANDED:
        assert two.letters[letter].path.parent.name == "letters-two-handed", letter
        assert lexicon.letters[letter].path.parent.name == "letters", letter
    # a letter the two-handed alphabet lacks is the one-handed one
    assert two.letters["Á"].path == lexicon.letters["Á"].path
    assert lexicon.with_alphabet("one-handed") is lexicon


def test_two_handed_letters_use_both_hands_and_name_their_clip(lexicon):
    two = lexicon.with_alphabet("two-handed")
    clip = two.clip("B")
    assert clip.metadata["hands"] == "both" and "MIT" in clip.metadata["license"]
    assert ".pose frames" in clip.metadata["source"]
    assert any(b.startswith("L") for b in clip.bones())
    assert not any(b.startswith("L") for b in lexicon.clip("B").bones())


def test_unknown_or_missing_alphabet_is_an_error(tmp_path, lexicon):
    with pytest.raises(OptionError, match="--alphabet 'three-handed'"):
        TranslateOptions(alphabet="three-handed").validate()
    (tmp_path / "index.txt").write_text("", encoding="utf-8")
    with pytest.raises(LexiconError, match="no two-handed alphabet"):
        Lexicon.load(tmp_path).with_alphabet("two-handed")


def test_library_api_plays_the_two_handed_letters():
    pipe = Pipeline(options=TranslateOptions(alphabet="two-handed"))
    items = pipe.plan("Žďár")
    clips = pipe.lexicon.clips_for(items[0])
    assert [c.name for c in clips][:2] == ["Ž", "Ď"]
    assert all(c.metadata.get("hands") == "both" for c in clips[:2])


def test_gloss_and_json_say_which_alphabet(tmp_path):
    r = _cli("Jmenuji se Žďár", "--alphabet", "two-handed", "--gloss", cwd=tmp_path)
    assert r.returncode == 0 and "fs2:Ž-Ď-Á-R" in r.stdout, r.stderr
    r = _cli("Jmenuji se Žďár", "--gloss", cwd=tmp_path)
    assert r.returncode == 0 and "fs:Ž-Ď-Á-R" in r.stdout
    r = _cli("Žďár", "--alphabet", "two-handed", "--json", cwd=tmp_path)
    assert json.loads(r.stdout)["alphabet"] == "two-handed"


def test_batch_settings_name_the_alphabet_only_when_not_the_default():
    from signtrans.batch import _settings_document
    from signtrans.pipeline import RenderSettings

    plain = _settings_document(RenderSettings(), TranslateOptions(), ".mp4")
    two = _settings_document(RenderSettings(), TranslateOptions(alphabet="two-handed"), ".mp4")
    assert "alphabet" not in plain and two["alphabet"] == "two-handed"


@pytest.mark.slow
def test_praha_renders_with_the_two_handed_alphabet(tmp_path):
    import av

    out = tmp_path / "praha.mp4"
    r = _cli("Praha Žďár", "--alphabet", "two-handed", "-o", str(out), "--size", "64x36",
             "--fps", "8", "--samples", "0", "--no-shadows", "-q", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    with av.open(str(out)) as f:
        assert sum(1 for _ in f.decode(video=0)) > 8


@pytest.mark.slow
def test_bundled_letters_are_what_the_recordings_give(tmp_path):
    """The files in lexicon/letters-two-handed/ are re-derived from the clips unchanged."""
    pytest.importorskip("pose_format")
    from signtrans.importers.alphabet import build

    report = build(out=tmp_path)
    assert not report.problems
    bundled = paths.default_lexicon_dir() / "letters-two-handed"
    for letter in TWO_HANDED:
        _assert_same_keyframes(tmp_path / f"{letter}.xml", bundled / f"{letter}.xml")


def _assert_same_keyframes(made, bundled):
    """The same XML, element by element and attribute by attribute, with numbers equal to
    1e-12: the retargeting's linear algebra rounds differently in the last bit on another CPU
    (on an AMD EPYC every letter differed from the bundled files by 1 ulp here and there)."""
    from lxml import etree

    a, b = etree.parse(str(made)).getroot(), etree.parse(str(bundled)).getroot()
    ea, eb = list(a.iter()), list(b.iter())
    assert [e.tag for e in ea] == [e.tag for e in eb], made.name
    for x, y in zip(ea, eb, strict=True):
        assert sorted(x.attrib) == sorted(y.attrib), (made.name, x.tag)
        for key, value in x.attrib.items():
            try:
                got, want = float(value), float(y.attrib[key])
            except ValueError:
                assert value == y.attrib[key], (made.name, x.tag, key)
            else:
                assert got == pytest.approx(want, rel=1e-12, abs=1e-12), (made.name, x.tag, key)
    assert a.text == b.text or (a.text or "").strip() == (b.text or "").strip()
    assert made.read_text(encoding="utf-8").splitlines()[:2] == \
        bundled.read_text(encoding="utf-8").splitlines()[:2], made.name  # the header, as is


def test_contact_sheet_shows_both_alphabets(lexicon):
    from signtrans.authoring import sheet_entries

    groups = [g for g, _ in sheet_entries(lexicon)]
    assert groups.count("letters-two-handed") == len(TWO_HANDED)
    assert groups.count("letters") > len(TWO_HANDED)  # the one-handed ones, with accents
    assert [n for g, n in sheet_entries(lexicon, "letters-two-handed")] == sorted(TWO_HANDED)


@pytest.mark.gl
def test_sheet_of_two_handed_letters_renders(tmp_path, lexicon):
    from signtrans.authoring import contact_sheet

    out = tmp_path / "sheet.png"
    small = Lexicon.load(paths.default_lexicon_dir())
    n = contact_sheet(small, out, only="letters-two-handed", tile=(32, 32))
    assert n == len(TWO_HANDED) and out.stat().st_size > 0
