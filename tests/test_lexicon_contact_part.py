"""Which part of the hand a generated sign touches with (signtrans.authoring_data.contact_part):
a hand that points with some fingers and curls the others touches with the pointing fingers'
pads, not with the palm behind its curled fingers (issue 15, contact at keys)."""

from __future__ import annotations

from pathlib import Path

import pytest

from signtrans.authoring_data import contact_part

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("shape", ["K", "H", "V", "1"])
def test_a_half_closed_hand_touches_the_body_with_its_pads(shape):
    assert contact_part(shape, "back", "up", "shoulder-other") == "pad"
    assert contact_part(shape, "back", "up", "chest") == "pad"


@pytest.mark.parametrize("shape", ["B", "5"])
def test_an_open_hand_still_touches_with_its_palm(shape):
    assert contact_part(shape, "back", "up", "shoulder-other") == "palm"
    assert contact_part(shape, "back", "in", "chest") == "palm"


def test_a_fist_still_touches_with_its_front():
    assert contact_part("S", "back", "up", "chest") == "fist"


@pytest.mark.parametrize("gloss", ["KRÁL", "NEMOCNICE"])
def test_the_generated_shoulder_signs_touch_with_the_pads(gloss):
    # the lexicon's files are what authoring_data wrote from lexicon/tools/signs.txt
    text = (ROOT / "lexicon" / "signs" / f"{gloss}.xml").read_text(encoding="utf-8")
    assert text.count('contact="pad"') == 2 and 'contact="palm"' not in text
