"""The check that warns about text that is probably not Czech (signtrans.text.language)."""

from __future__ import annotations

import pytest

from signtrans import cli
from signtrans.text.language import czech_share, probably_not_czech


def _pud(corpus_path, key: str) -> list[str]:
    prefix = f"# {key} = "
    with open(corpus_path, encoding="utf-8") as f:
        return [line[len(prefix):].strip() for line in f if line.startswith(prefix)]


@pytest.mark.slow  # 8 s: every unknown English word goes through simplemma's rules
def test_pud_czech_passes_and_its_english_translation_is_flagged(corpus_path):
    czech, english = _pud(corpus_path, "text"), _pud(corpus_path, "text_en")
    assert len(czech) == len(english) == 1000
    assert [t for t in czech if probably_not_czech(t)] == []
    flagged = sum(probably_not_czech(t) is not None for t in english)
    assert flagged >= 990, flagged


@pytest.mark.parametrize("text, foreign", [
    ("Hello world, how are you?", True),
    ("Guten Morgen, wie geht es dir?", True),
    ("Bonjour, comment allez-vous?", True),
    ("Jedu do Jihlavy", False),
    ("Nechci nic, nevím.", False),  # negated verbs are not in the dictionary as such
    ("Kori Schulman napsala blog.", False),  # names are not sampled
    ("OK", False),  # too little to say
])
def test_short_texts(text, foreign):
    assert (probably_not_czech(text) is not None) == foreign, czech_share(text)


def test_a_long_text_is_sampled_from_its_start():
    share = czech_share("Jedu do Jihlavy a pak domů. " * 100_000)
    assert share.known == share.sampled > 0


def test_cli_warns_but_still_translates(capsys):
    assert cli.main(["--gloss", "Hello world, how are you?"]) == 0
    out, err = capsys.readouterr()
    assert "fs:H-E-L-L-O" in out
    warnings = err.splitlines()
    assert len(warnings) == 1 and warnings[0].startswith("Warning: the text does not look "
                                                         "like Czech")
    assert cli.main(["--gloss", "Dobrý den, jak se máš?"]) == 0
    assert capsys.readouterr().err == ""
