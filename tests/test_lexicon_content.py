"""The bundled lexicon's content: letters against the reference table by forward kinematics,
fingers that stay apart and out of the palm, the index, coverage of the corpus, and that the
committed files are what the generator writes."""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from signtrans import paths
from signtrans.authoring import DIGITS, finger_states, hand_geometry

ROOT = Path(__file__).resolve().parent.parent
LEXICON = ROOT / "lexicon"

#: The reference table (reference/czech-signing.md §1.1), transcribed independently of the
#: generator: thumb, index, middle, ring, little. E extended, C curled (fist), H hooked, B bent
#: at the knuckle only, c curved or rounded, f thumb folded (across, holding, opposed); a set
#: in brackets allows either (a reading the chart leaves open), ``.`` means the description
#: says nothing about that digit.
EXPECTED = {
    "A": "ECCCC",  # fist, thumb straight up
    "B": "fEEEE",
    "C": ".cccc",
    "D": "fEccc",  # middle, ring, little round onto the thumb
    "E": "fHHHH",  # fingers strongly flexed at PIP and DIP onto the thumb
    "F": "fcEEE",  # thumb and index ring, the others extended
    "G": ".[cE][cE]CC",
    "H": "fEECC",
    "CH": "f[Ec][Ec]CC",
    "I": "fCCCE",
    "J": "ECCCC",  # Czech chart: fist, thumb out sideways
    "K": ".E[Ec]CC",
    "L": "EECCC",
    "M": "fEEEC",
    "N": "fEECC",
    "O": "fcccc",
    "P": ".EBCC",
    "Q": "EECCC",
    "R": "fEECC",
    "S": "fCCCC",
    "T": "fBEEE",
    "U": "fEECC",
    "V": "fEECC",
    "W": "fEEEC",
    "X": "fE[cC][cC][cC]",  # Czech X: index up, the others loosely curled
    "Y": "ECCCE",
    "Z": "fECCC",
}

#: Fingertip pairs the reference joins (touching), by letter; every other pair must stay
#: at least MIN_TIP_GAP apart.
JOINED = {
    "D": {(0, 2), (0, 3), (0, 4), (2, 3), (3, 4)},
    "E": {(0, 1), (0, 2), (0, 3)},
    "F": {(0, 1)},
    "O": {(0, 1), (0, 2), (0, 3), (1, 2), (2, 3), (3, 4)},
    "T": {(0, 1)},
    "K": {(0, 1), (0, 2)},
    "P": {(0, 2)},
    "R": {(1, 2)},
    "X": {(0, 4)},
}
MIN_TIP_GAP = 0.008
#: Closest approach of two fingers' bone axes (radius ≈ 9 mm each, anatomy.md): under this
#: they would pass through each other; soft tissue allows some squeeze.
MIN_AXIS_GAP = 0.011
#: Joints and tips of a finger lying over the palm must be at least this far out of the palm
#: plane (the palm is ~25 mm thick, its skin ~12 mm in front of the bones' plane).
MIN_PALM_CLEARANCE = 0.010


def _state_matches(expected: str, actual: str) -> bool:
    return re.fullmatch(expected, actual) is not None


@pytest.fixture(scope="module")
def skeleton():
    cfg = paths.default_model_cfg() if (ROOT / "models").is_dir() else None
    if cfg is not None and Path(cfg).exists():
        from signtrans.character.cal3d import load_model

        return load_model(cfg).skeleton
    try:  # the avatar generator builds the same skeleton before models/anna is written
        from signtrans.character.avatar.skeleton import build_skeleton
    except ImportError:
        pytest.skip("no avatar: neither models/anna/anna.cfg nor its generator")
    return build_skeleton()


@pytest.fixture(scope="module")
def lexicon():
    from signtrans.lexicon import Lexicon

    return Lexicon.load(LEXICON)


def _letter_pose(lexicon, letter: str) -> dict:
    clip = lexicon.clip(letter)
    pose: dict = {}
    for k in clip.keyframes:
        pose.update(k.rotations)
    return pose


def _segment_distance(p1, q1, p2, q2) -> float:
    """Closest distance between two line segments (dense sampling is exact enough here)."""
    t = np.linspace(0.0, 1.0, 21)[:, None]
    a = p1 + (q1 - p1) * t
    b = p2 + (q2 - p2) * t
    return float(np.min(np.linalg.norm(a[:, None] - b[None], axis=-1)))


@pytest.mark.parametrize("letter", sorted(EXPECTED))
def test_letter_finger_states_match_reference(skeleton, lexicon, letter):
    geometry = hand_geometry(skeleton, _letter_pose(lexicon, letter))
    actual = finger_states(geometry)
    assert _state_matches(EXPECTED[letter], actual), (
        f"{letter}: reference {EXPECTED[letter]}, forward kinematics {actual}"
    )


@pytest.mark.parametrize("letter", sorted(EXPECTED))
def test_letter_fingertips_not_joined_stay_apart(skeleton, lexicon, letter):
    tips = hand_geometry(skeleton, _letter_pose(lexicon, letter)).tips
    joined = JOINED.get(letter, set())
    for a in range(5):
        for b in range(a + 1, 5):
            if (a, b) in joined:
                continue
            gap = float(np.linalg.norm(tips[a] - tips[b]))
            assert gap >= MIN_TIP_GAP, f"{letter}: {DIGITS[a]}–{DIGITS[b]} tips {gap * 1000:.1f} mm"


@pytest.mark.parametrize("letter", sorted(EXPECTED))
def test_letter_fingers_do_not_pass_through_each_other(skeleton, lexicon, letter):
    segs = hand_geometry(skeleton, _letter_pose(lexicon, letter)).segments()
    pairs = [(a, b) for a in range(1, 5) for b in range(a + 1, 5)]  # thumb: its own test
    for a, b in pairs:
        for i in range(1, 3):  # middle and distal segments: the proximal ones share a base
            for j in range(1, 3):
                d = _segment_distance(*segs[a, i], *segs[b, j])
                assert d >= MIN_AXIS_GAP, (
                    f"{letter}: {DIGITS[a]} segment {i} and {DIGITS[b]} segment {j} are "
                    f"{d * 1000:.1f} mm apart"
                )


@pytest.mark.parametrize("letter", sorted(EXPECTED))
def test_letter_thumb_does_not_pass_through_a_finger(skeleton, lexicon, letter):
    """The thumb's two outer segments keep clear of every finger's bones, also where the
    description joins them (touching pads are still a finger's thickness apart)."""
    segs = hand_geometry(skeleton, _letter_pose(lexicon, letter)).segments()
    for d in range(1, 5):
        for i in (1, 2):
            for j in range(3):
                gap = _segment_distance(*segs[0, i], *segs[d, j])
                assert gap >= MIN_AXIS_GAP, (
                    f"{letter}: thumb segment {i} and {DIGITS[d]} segment {j} are "
                    f"{gap * 1000:.1f} mm apart"
                )


@pytest.mark.parametrize("letter", sorted(EXPECTED))
def test_letter_fingers_stay_out_of_the_palm(skeleton, lexicon, letter):
    geometry = hand_geometry(skeleton, _letter_pose(lexicon, letter))
    knuckle_y = float(np.min(geometry.points[1:, 0, 1]))
    for d in range(5):
        # Joints B, C and the tip; the thumb's B (its MCP) sits on the thenar edge of the
        # palm by anatomy, so only its IP joint and tip are checked.
        for j in range(2 if d == 0 else 1, 4):
            x, y, z = geometry.points[d, j]
            over_palm = 0.01 < y < knuckle_y - 0.01 and abs(x) < 0.035
            if over_palm:
                assert z >= MIN_PALM_CLEARANCE, (
                    f"{letter}: {DIGITS[d]} joint {'ABCT'[j]} is {z * 1000:.1f} mm from the "
                    "palm plane"
                )


def test_every_handshape_leaves_the_fingertips_apart_or_joined(skeleton, lexicon):
    """No handshape collapses two fingertips into one point (a typo in an angle does)."""
    for name in lexicon.handshapes:
        tips = hand_geometry(skeleton, lexicon.handshape(name)).tips
        d = np.linalg.norm(tips[:, None] - tips[None], axis=-1)
        d[np.diag_indices(5)] = np.inf
        assert d.min() > 0.003, f"handshape {name}: two fingertips {d.min() * 1000:.1f} mm apart"


def test_no_handshape_passes_a_finger_through_another(skeleton, lexicon):
    """Every named handshape, not only the letters' (numbers and signs use B, 3, claw, …)."""
    for name in sorted(lexicon.handshapes):
        segs = hand_geometry(skeleton, lexicon.handshape(name)).segments()
        pairs = [(0, d, i, j) for d in range(1, 5) for i in (1, 2) for j in range(3)]
        pairs += [(a, b, i, j) for a in range(1, 5) for b in range(a + 1, 5)
                  for i in (1, 2) for j in (1, 2)]
        for a, b, i, j in pairs:
            gap = _segment_distance(*segs[a, i], *segs[b, j])
            assert gap >= MIN_AXIS_GAP, (
                f"handshape {name}: {DIGITS[a]} segment {i} and {DIGITS[b]} segment {j} are "
                f"{gap * 1000:.1f} mm apart"
            )


def test_left_hand_mirrors_the_right(skeleton, lexicon):
    for name in ("B", "V", "O", "thumb"):
        right = hand_geometry(skeleton, lexicon.handshape(name, "P"), "P")
        left = hand_geometry(skeleton, lexicon.handshape(name, "L"), "L")
        np.testing.assert_allclose(left.points, right.points, atol=1e-9)


# ------------------------------------------------------------------------- the lexicon


def test_lexicon_check_finds_nothing():
    from signtrans.lexicon import check_lexicon

    problems = check_lexicon(LEXICON)
    assert problems == [], "\n".join(str(p) for p in problems[:10])


def test_every_entry_resolves(lexicon):
    for gloss in list(lexicon.entries):
        clip = lexicon.clip(gloss)
        assert clip.keyframes, gloss
        for k in clip.keyframes:
            for q in k.rotations.values():
                assert np.isclose(np.linalg.norm(q), 1.0)


def test_alphabet_is_complete(lexicon):
    letters = set(lexicon.letters)
    base = set("ABCDEFGHIJKLMNOPQRSTUVWXYZ") | {"CH"}
    marks = set("ÁÉĚÍÓÚŮÝČĎŇŘŠŤŽ")
    assert base | marks <= letters
    assert {f"{b}+" for b in base} <= letters  # every letter has its repeat movement


def test_movement_letters_move_and_static_ones_hold(lexicon):
    for letter in "JXZ" + "ÁÉĚÍÓÚŮÝČĎŇŘŠŤŽ":
        clip = lexicon.clip(letter)
        offsets = {tuple(p.offset) for k in clip.keyframes for p in k.placements}
        assert len(offsets) >= 3 if letter in "JXZŮ" else len(offsets) >= 2, letter
    for letter in "ABCDLOY":
        assert len(lexicon.clip(letter).keyframes) == 1


def test_fingerspelling_is_beside_the_shoulder_palm_to_the_viewer(lexicon):
    for letter in "ABDEFIKLRUVWY":
        place = lexicon.clip(letter).keyframes[0].placements[0]
        assert place.hand == "P" and place.location == "fingerspelling"
        np.testing.assert_allclose(place.palm, [0.0, -1.0, 0.0])


def test_letter_pace_is_readable(lexicon):
    """Deaf readers follow about 2–3 letters a second at --speed 1 (NOTES.md)."""
    durations = [lexicon.clip(letter).duration for letter in "ABCDEILNORSTUV"]
    rate = 1.0 / float(np.mean(durations))
    assert 2.0 <= rate <= 3.0


def test_diacritic_starts_with_its_base_letter(lexicon):
    from signtrans.authoring_data import DIACRITICS

    for letter, (base, _) in DIACRITICS.items():
        first = lexicon.clip(letter).keyframes[0]
        base_first = lexicon.clip(base).keyframes[0]
        assert first.handshapes == base_first.handshapes, letter


def test_required_vocabulary(lexicon):
    for lemmas in ("dobrý den", "ahoj", "děkovat", "prosit", "na shledanou", "prominout",
                   "já", "ty", "on", "my", "vy", "co", "kdo", "kde", "kdy", "jak", "proč",
                   "pondělí", "neděle", "matka", "otec", "den", "rok", "Praha", "Brno",
                   "hlava", "jet", "jíst", "Jihlava"):
        assert lexicon.lookup(lemmas) is not None, lemmas
    jihlava = lexicon.entries["JIHLAVA"]
    assert jihlava.kind == "compound" and jihlava.parts == ("J", "I", "HLAVA")
    signs = [e for e in lexicon.entries.values() if e.kind == "sign"]
    assert len(signs) >= 200


def test_numbers_zero_to_ten(lexicon):
    for n in range(11):
        assert lexicon.clip(str(n)).keyframes


def test_signs_record_source_and_confidence():
    from signtrans.lexicon.keyframes import read_keyframes

    for path in sorted((LEXICON / "signs").glob("*.xml")) + sorted(
        (LEXICON / "numbers").glob("*.xml")
    ):
        meta = read_keyframes(path).metadata
        assert meta.get("source") and meta.get("confidence") in ("H", "M", "L"), path.name
        if meta["source"].startswith("provisional") or "guess" in meta["source"]:
            assert meta.get("note") == "provisional", path.name


def test_signs_are_distinct(lexicon):
    """No two placeholders have the same handshapes, places and movement (they would be
    homonyms). Sourced signs are as their dictionary writes them: two may share a manual form
    (CO and PREDMET differ only in the face)."""
    seen: dict = {}
    for gloss, entry in lexicon.entries.items():
        if entry.kind != "sign" or lexicon.provenance(gloss) == "sourced":
            continue
        clip = lexicon.clip(gloss)
        form = tuple(
            (tuple(sorted(k.handshapes.items())),
             tuple((p.hand, p.location, tuple(np.round(p.offset, 4)),
                    tuple(p.palm) if p.palm is not None else None,
                    tuple(p.fingers) if p.fingers is not None else None)
                   for p in k.placements))
            for k in clip.keyframes
        )
        assert form not in seen, f"{gloss} looks like {seen.get(form)}"
        seen[form] = gloss


def test_two_handed_signs_keep_the_hands_apart(lexicon):
    """The generator's two-handed placeholders (an imported sign keeps its hands as written,
    at least 7 cm apart: tests/test_importers_fsw.py)."""
    for gloss, entry in lexicon.entries.items():
        if entry.kind != "sign" or lexicon.provenance(gloss) == "sourced":
            continue
        for k in lexicon.clip(gloss).keyframes:
            hands = {p.hand: p for p in k.placements}
            if set(hands) == {"P", "L"} and hands["P"].location in ("neutral", "chest",
                                                                     "stomach"):
                # the right hand is at −x and the left at +x, with room between the palms
                assert hands["L"].offset[0] - hands["P"].offset[0] >= 0.0699, gloss


def test_generated_files_are_up_to_date(tmp_path):
    """The committed files are exactly what the generator writes from its tables."""
    import shutil

    from signtrans.authoring_data import generate

    copy = tmp_path / "lexicon"
    shutil.copytree(LEXICON, copy)
    generate(copy)
    for path in sorted(copy.rglob("*")):
        if path.is_file():
            rel = path.relative_to(copy)
            assert (LEXICON / rel).exists(), f"{rel} is generated but not committed"
            assert path.read_bytes() == (LEXICON / rel).read_bytes(), f"{rel} is stale"


def test_sign_table_errors_name_the_line(tmp_path):
    from signtrans.authoring_data import read_sign_table
    from signtrans.errors import LexiconError

    table = tmp_path / "signs.txt"
    table.write_text("# ok\nHLAVA | hlava | 1 | NOPE | forehead | - | in | up | tap\n",
                     encoding="utf-8")
    with pytest.raises(LexiconError, match=r"signs.txt:2: HLAVA: unknown handshape 'NOPE'"):
        read_sign_table(table)


def test_top_150_content_lemmas_of_pud_are_covered(lexicon, corpus_path):
    content = {"NOUN", "VERB", "ADJ", "ADV", "PRON", "NUM", "PROPN"}
    counts: Counter = Counter()
    for line in corpus_path.read_text(encoding="utf-8").splitlines():
        if not line or line.startswith("#"):
            continue
        cols = line.split("\t")
        if "-" in cols[0] or "." in cols[0] or cols[3] not in content:
            continue
        if lexicon.is_dropped(cols[2]):
            continue
        counts[cols[2]] += 1
    top = [lemma for lemma, _ in counts.most_common(150)]
    missing = [w for w in top if lexicon.lookup(w) is None and not w.isdigit()]
    assert not missing, f"top-150 content lemmas without an entry: {missing}"


def _glosses(lexicon, text: str) -> list[str]:
    from signtrans.lexicon import Planner

    return [i.gloss for i in Planner(lexicon).plan(text) if i.kind not in ("pause", "dropped")]


def test_pronouns_get_their_own_signs(lexicon):
    assert _glosses(lexicon, "Ty jsi můj přítel.") == ["TY", "MŮJ", "PŘÍTEL"]
    assert _glosses(lexicon, "Vy jste naši přátelé, oni jsou jejich.") == [
        "VY", "NÁŠ", "PŘÍTEL", "ONI", "JEJICH"]
    assert _glosses(lexicon, "Pomozte nám i vám.")[1:] == ["MY", "VY"]


def test_no_synonym_is_signed_as_another_word(lexicon):
    # Each pair: a word and the sign it was once listed under, which means something else.
    for word, other in [("vlak", "NÁDRAŽÍ"), ("léto", "ROK"), ("ředitel", "ÚŘAD"),
                        ("investice", "OBCHODNÍ"), ("skupina", "ŘADA"),
                        ("mezinárodní", "SVĚTOVÝ"), ("zatím", "ZATÍMCO"),
                        ("univerzita", "ŠKOLA"), ("číslo", "POČET"), ("zhruba", "TÉMĚŘ"),
                        ("přibližně", "TÉMĚŘ"), ("volební", "HLAS"), ("obchod", "TRH")]:
        entry = lexicon.lookup(word)
        assert entry is None or entry.gloss != other, (word, other)
    assert lexicon.lookup("vlak").gloss == "VLAK"
    assert lexicon.leaves("NÁDRAŽÍ") == ("VLAK", "MÍSTO")
