"""Non-manual channels: mouthing, eyes, brows, head and body (issue 14).

The bars are checked on the timeline sampled at 200 Hz, without rendering; one rendered
close-up test per viseme class measures the mouth in pixels.
"""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest

from signtrans.character.bones import ARM_BONES, FINGERS
from signtrans.lexicon.keyframes import validate_keyframes
from signtrans.lexicon.nonmanual import is_negated
from signtrans.lexicon.plan import PlanItem
from signtrans.motion.nonmanual import (
    MOUTH_BONES,
    VISEME_SHAPES,
    check_nonmanual_attrs,
    mouthed_word,
    viseme_pose,
)
from signtrans.pipeline import Pipeline, TranslateOptions
from signtrans.text.phonemes import phonemes, visemes

BAR_TEXT = "Dobrý den, jmenuji se Kateřina. Kde bydlíš? Nejedu do Prahy."
# the bar's text has one question; a yes/no question is added so that both kinds are checked
TEXT = BAR_TEXT + " Máš psa?"
RATE = 200.0


@pytest.fixture(scope="module")
def pipe():
    return Pipeline()


@pytest.fixture(scope="module")
def timed(pipe):
    items = pipe.plan(TEXT)
    tl = pipe.timeline(items)
    times = np.arange(0.0, tl.duration, 1.0 / RATE)
    return items, tl, times, tl.nonmanual.angles(times)


def _channel(tl, angles, bone, axis=0):
    return angles[:, tl.nonmanual.names.index(bone), axis]


# --------------------------------------------------------------------------- text → visemes

def test_phonemes_follow_czech_spelling():
    sym = lambda w: "".join(p.symbol for p in phonemes(w))  # noqa: E731
    assert sym("chata") == "xata"  # ch is one phoneme
    assert sym("děti") == "ďeťi" and sym("nic") == "ňic"  # ě and di ti ni soften
    assert sym("město") == "mňesto" and sym("pěchota") == "pjexota"
    assert sym("xylofon") == "ksilofon"
    long = [p.long for p in phonemes("dům")]
    assert long == [False, True, False]
    assert [v for v, _ in visemes("pouto")] == ["closed", "rounded", "protruded", "neutral",
                                                "rounded"]  # ou: both vowels
    assert {v for v, _ in visemes("šaty žena čí řeka")} >= {"postalveolar", "open", "spread"}
    assert [v for v, _ in visemes("máma")][:2] == ["closed", "open"]
    assert dict(visemes("fa"))["labiodental"] == pytest.approx(0.6)
    assert dict(visemes("á"))["open"] == 2.0  # a long vowel counts double


def test_which_words_are_mouthed():
    def item(kind, lemma, surface=""):
        return PlanItem(lemma.upper(), kind, (0, 1), surface or lemma, lemma, (lemma.upper(),))

    assert mouthed_word(item("sign", "praha", "Prahy")) == "praha"  # a noun: its base form
    assert mouthed_word(item("fingerspelled", "kateřina", "Kateřina")) == "Kateřina"
    assert mouthed_word(item("sign", "bydlet")) is None  # verbs are not mouthed by default
    assert mouthed_word(item("sign", "já")) is None
    assert mouthed_word(item("sign", "dobrý den", "Dobrý den")) == "Dobrý den"
    # a lexicon entry overrides
    assert mouthed_word(item("sign", "bydlet"), {"mouthing": "yes"}) == "bydlet"
    assert mouthed_word(item("sign", "praha"), {"mouthing": "no"}) is None
    assert mouthed_word(item("sign", "praha"), {"mouthing": "Praha"}) == "Praha"
    assert mouthed_word(item("sign", "praha"), {"mouth": "puffed"}) is None


# --------------------------------------------------------------------------- plan marks

def test_plan_marks_questions_negation_and_affirmation(pipe):
    marks = {i.surface: i.nonmanual for i in pipe.plan(
        "Kde bydlíš? Máš psa? Nejedu do Prahy. Nikdo nepřišel, nejsem doma. Ano. Nejlepší "
        "neděle v nemocnici.") if i.kind not in ("pause",)}
    assert marks["Kde"] == marks["bydlíš"] == ("wh-question",)
    assert marks["Máš"] == marks["psa"] == ("yn-question",)
    assert marks["Nejedu"] == ("negation",) and marks["Prahy"] == ()
    assert marks["Nikdo"] == marks["nepřišel"] == ("negation",)
    assert marks["doma"] == ("negation",)  # "nejsem" is dropped: its shake goes on
    assert marks["Ano"] == ("affirmation",)
    # superlatives and words that only start with ne- are not negations
    assert marks["Nejlepší"] == marks["neděle"] == marks["nemocnici"] == ()
    assert is_negated("nemám", "mít") and not is_negated("nejlepší", "dobrý")


def test_json_shows_the_nonmanual_spans(tmp_path):
    run = subprocess.run([sys.executable, "-m", "signtrans", TEXT, "--json"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    doc = json.loads(run.stdout)
    spans = [(s["text"], s["start"] < s["end"]) for s in doc["nonmanual"]]
    assert spans == [("wh-question", True), ("negation", True), ("yn-question", True)]
    kde = next(i for i in doc["plan"] if i["surface"] == "Kde")
    assert kde["nonmanual"] == ["wh-question"]
    assert [m["text"] for m in doc["mouthing"]][:2] == ["Dobrý den", "Kateřina"]
    assert doc["blinks"]


# --------------------------------------------------------------------------- the bars

def test_jaw_and_lips_move_during_every_mouthed_word(timed):
    items, tl, times, angles = timed
    words = tl.nonmanual.mouthing
    assert {w.text for w in words} >= {"Dobrý den", "Kateřina", "kde", "Nejedu", "praha"}
    for w in words:
        inside = (times >= w.start) & (times <= w.end)
        for bone in MOUTH_BONES:
            a = _channel(tl, angles, bone)[inside]
            assert np.ptp(a) > (1.5 if bone == "Celist" else 0.5), (w.text, bone)


def test_blinks_are_regular_short_and_at_boundaries(timed):
    items, tl, times, angles = timed
    lid = _channel(tl, angles, "PVicko")
    closed = lid > 0.5 * 58.0
    starts = times[1:][closed[1:] & ~closed[:-1]]
    assert len(starts) >= 2  # the text takes about 10.6 s at the fluent tempo
    gaps = np.diff(np.concatenate([[0.0], starts, [tl.duration]]))
    assert gaps.max() < 6.0  # at least one blink every 6 s
    rate = len(starts) / tl.duration * 60.0
    assert 10.0 <= rate <= 20.0
    for t0 in tl.nonmanual.blinks:  # each 150–250 ms from the lid leaving to it opening again
        moving = (times >= t0 - 0.01) & (times <= t0 + 0.3) & (lid > 0.5)
        assert 0.15 <= moving.sum() / RATE <= 0.25
    # at sign boundaries and pauses, not in the middle of a sign
    signs = [(g.start, g.end) for g in tl.glosses if g.kind in ("sign", "compound")]
    for t0 in tl.nonmanual.blinks:
        mid = t0 + 0.1
        assert not any(a + 0.3 < mid < z - 0.3 for a, z in signs), t0


def test_brows_over_questions_only(timed):
    items, tl, times, angles = timed
    brow = _channel(tl, angles, "LOboci")
    spans = {s.text: s for s in tl.nonmanual.spans}
    wh, yn = spans["wh-question"], spans["yn-question"]
    in_wh = (times >= wh.start + 0.1) & (times <= wh.end)
    in_yn = (times >= yn.start + 0.1) & (times <= yn.end)
    assert brow[in_wh].max() < -6.0  # lowered
    assert _channel(tl, angles, "LOboci", 2)[in_wh].min() > 7.0  # and drawn
    assert brow[in_yn].min() > 6.0  # raised
    assert _channel(tl, angles, "Hlava")[in_yn].min() > 4.0  # the head tilts forward
    elsewhere = np.ones_like(times, dtype=bool)
    for s in (wh, yn):
        elsewhere &= ~((times > s.start - 0.25) & (times < s.end + 0.5))
    assert np.abs(brow[elsewhere]).max() < 1e-9
    assert np.abs(_channel(tl, angles, "LOboci", 2)[elsewhere]).max() < 1e-9


def test_head_shakes_over_the_negated_verb(timed):
    items, tl, times, angles = timed
    neg = next(s for s in tl.nonmanual.spans if s.text == "negation")
    nejedu = next(g for g in tl.glosses if g.text == "N-E-J-E-D-U")
    assert neg.start >= nejedu.start and neg.end <= nejedu.end + 1e-9
    turn = _channel(tl, angles, "Hlava", 2)
    inside = (times >= neg.start) & (times <= neg.end)
    swings = turn[inside]
    big = swings[np.abs(swings) > 5.0]
    changes = np.count_nonzero(np.diff(np.sign(big)) != 0)
    assert changes >= 3  # right, left, right, left: side to side at least twice
    # the head turn of the poses themselves (Hlava's twist), not just the channel
    poses = tl.poses_at(times[inside])
    from signtrans.character.anatomy import to_angles

    h = tl.bones.index("Hlava")
    twist = np.array([to_angles("Hlava", q)[2] for q in poses[:, h]])
    assert twist.max() > 8.0 and twist.min() < -8.0


@pytest.mark.parametrize("bone", ["Celist", "HorniRet", "PKoutek", "PVicko", "POboci", "Hlava",
                                  "Zada", "POko"])
def test_no_pops_the_velocity_is_continuous(timed, bone):
    items, tl, times, _ = timed
    jumps = []
    for rate in (RATE, 2 * RATE):
        t = np.arange(0.0, tl.duration, 1.0 / rate)
        a = tl.nonmanual.angles(t)[:, tl.nonmanual.names.index(bone)]
        v = np.diff(a, axis=0) * rate
        jumps.append(np.abs(np.diff(v, axis=0)).max())
    # a continuous velocity changes by O(dt) per sample: halving the step halves the largest
    # change; a velocity jump (a pop) would stay the same size
    assert jumps[0] > 0.0
    assert jumps[1] < 0.6 * jumps[0]


def test_something_moves_in_every_half_second(timed):
    items, tl, times, _ = timed
    poses = tl.poses_at(times)
    moved = np.abs(np.diff(poses, axis=0)).max(axis=(1, 2)) > 1e-7
    frozen = 0
    longest = 0
    for m in moved:
        frozen = 0 if m else frozen + 1
        longest = max(longest, frozen)
    assert longest / RATE < 0.5


def test_no_mouthing_keeps_the_mouth_neutral_and_the_rest_identical(pipe):
    items = pipe.plan(BAR_TEXT)
    with_mouth = pipe.timeline(items)
    quiet = Pipeline(options=TranslateOptions(mouthing=False))
    quiet._lexicon, quiet._model, quiet._sites = pipe.lexicon, pipe.model, pipe.sites
    without = quiet.timeline(items)
    t = np.arange(0.0, with_mouth.duration, 1.0 / RATE)
    a, b = with_mouth.poses_at(t), without.poses_at(t)
    names = with_mouth.bones
    mouth = [names.index(n) for n in MOUTH_BONES]
    assert np.abs(np.abs(b[:, mouth, 0]) - 1.0).max() < 1e-12  # identity: the rest shape
    assert np.abs(a[:, mouth] - b[:, mouth]).max() > 0.05  # (which mouthing does move)
    limbs = [i for i, n in enumerate(names) if n[1:] in ARM_BONES or n[1:-1] in FINGERS]
    assert len(limbs) == 2 * (len(ARM_BONES) + 3 * len(FINGERS))
    assert np.array_equal(a[:, limbs], b[:, limbs])
    # the eyes, brows and head still move
    others = [i for i, n in enumerate(names) if i not in mouth and i not in limbs]
    assert np.array_equal(a[:, others], b[:, others])
    for bone in ("PVicko", "Hlava", "POko"):
        assert np.ptp(b[:, names.index(bone)], axis=0).max() > 0.02


def test_cli_no_mouthing(tmp_path):
    run = subprocess.run([sys.executable, "-m", "signtrans", "Praha", "--no-mouthing", "--json"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["mouthing"]  # the word is still listed, not played


# --------------------------------------------------------------------------- lexicon format

_CLIP = b"""<keyframes gloss="X" %s><keyframe time="300">
<quat boneName="PPaze" w="1" x="0" y="0" z="0"/></keyframe></keyframes>"""


def test_lexicon_nonmanual_attributes_are_validated(tmp_path):
    clip, errors = validate_keyframes(
        _CLIP % b'mouth="puffed" brows="raised" head="nod" gaze="hands"', "x.xml")
    assert not errors and clip.metadata["mouth"] == "puffed"
    clip, errors = validate_keyframes(_CLIP % b'mouthing="Praha"', "x.xml")
    assert not errors and clip.metadata["mouthing"] == "Praha"
    _, errors = validate_keyframes(_CLIP % b'brows="up" head="wobble"', "x.xml")
    messages = [e.message for e in errors]
    assert any("brows='up'" in m and "raised" in m for m in messages)
    assert any("head='wobble'" in m for m in messages)
    assert all(e.path == "x.xml" and e.line == 1 for e in errors)
    assert check_nonmanual_attrs({"mouth": "puffed", "mouthing": "yes"})
    assert check_nonmanual_attrs({"mouthing": "  "})


def test_entry_nonmanual_parts_play(pipe):
    from signtrans.lexicon.keyframes import parse_keyframes
    from signtrans.motion import Timeline

    clip = parse_keyframes(_CLIP % b'mouth="puffed" brows="raised" head="shake"', "x.xml")
    item = PlanItem("PRAHA", "sign", (0, 1), "Praha", "praha", ("PRAHA",))
    tl = Timeline.build([(item, [clip])], pipe.model.skeleton, sites=pipe.sites,
                        nonmanual=True)
    nm = tl.nonmanual
    assert [c.kind for c in nm.mouthing] == ["gesture"]
    g = nm.mouthing[0]
    t = np.linspace(g.start, g.end, 50)
    a = nm.angles(t)
    assert np.allclose(a[:, nm.names.index("PKoutek"), 0], 2.0)  # puffed: held over the sign
    assert a[:, nm.names.index("POboci"), 0].max() > 6.0
    turn = nm.angles(np.linspace(0, tl.duration, 400))[:, nm.names.index("Hlava"), 2]
    assert turn.max() > 8 and turn.min() < -8


# --------------------------------------------------------------------------- rendered faces

@pytest.fixture(scope="module")
def mouth_renders(pipe):
    """Each viseme at rest on a 1280×720 face close-up, with the mouth cavity drawn flat green
    and the lips flat blue so that they can be counted."""
    from signtrans.character.kinematics import pose_transforms
    from signtrans.render import Renderer
    from signtrans.render.camera import Camera

    def flat(material, rgb):
        c = np.array([*rgb, 255], np.uint8)
        return dataclasses.replace(material, diffuse=c, ambient=c,
                                   specular=np.array([0, 0, 0, 255], np.uint8))

    model = pipe.model
    colours = {"mouth": (0, 255, 0), "lips": (0, 0, 255)}
    marked = dataclasses.replace(model, materials=tuple(
        flat(m, colours[m.name]) if m.name in colours else m for m in model.materials))
    camera = Camera.preset("front", marked, aspect=16 / 9, framing="face")
    renderer = Renderer(marked, 1280, 720, camera=camera, shadows=False)
    out = {}
    try:
        for v in (None, *VISEME_SHAPES):
            frame = np.asarray(renderer.render(pose_transforms(
                model.skeleton, viseme_pose(model.skeleton, v))))[..., :3].astype(int)
            r, g, b = frame[..., 0], frame[..., 1], frame[..., 2]
            cavity = (g > r + 40) & (g > b + 40)
            lips = (b > r + 40) & (b > g + 40)
            cols = np.nonzero((cavity | lips).any(axis=0))[0]
            mid = (cols.min() + cols.max()) // 2
            # the opening: the tallest run of cavity pixels in the middle of the mouth
            opening = int(cavity[:, mid - 10:mid + 10].sum(axis=0).max())
            out[v] = (opening, int(cols.max() - cols.min() + 1))
    finally:
        renderer.release() if hasattr(renderer, "release") else None
    return out


@pytest.mark.parametrize("viseme", list(VISEME_SHAPES))
def test_rendered_mouth_of_each_viseme(mouth_renders, viseme):
    opening, width = mouth_renders[viseme]
    rest_opening, rest_width = mouth_renders[None]
    others = {v: o for v, (o, _) in mouth_renders.items() if v not in (None, viseme)}
    if viseme == "open":
        assert opening > max(others.values())  # a: the widest open
    elif viseme == "closed":
        assert opening < min(others.values())  # p b m: the least open
        assert opening <= rest_opening
    else:
        assert mouth_renders["closed"][0] < opening < mouth_renders["open"][0]
    if viseme in ("protruded", "rounded", "postalveolar"):
        assert width < 0.9 * rest_width  # rounded lips: narrower than at rest
    if viseme == "spread":
        assert width > rest_width  # spread lips: wider
    assert 0 < width < 1280


def test_a_hand_at_the_head_does_not_darken_the_eyes(pipe):
    """CHLAPEC is signed with the hand at the forehead, between the key light and the right
    eye: the eyes keep at least 90 % of their unshadowed brightness (the arm's full shadow
    left the right eye at 69 %)."""
    from signtrans.character.kinematics import absolute_transforms, local_rotations, pose_transforms
    from signtrans.pipeline import RenderSettings

    sk = pipe.model.skeleton
    tl = pipe.timeline(pipe.plan("chlapec"))
    g = tl.glosses[0]
    pose = tl.pose_at(0.5 * (g.start + g.end))
    joints = absolute_transforms(sk, sk.translation, local_rotations(sk, pose))[0]
    brightness = {}
    for shadows in (True, False):
        renderer = pipe.renderer(RenderSettings(width=1280, height=720, shadows=shadows))
        frame = np.asarray(renderer.render(pose_transforms(sk, pose)))[..., :3].astype(float)
        px, _ = renderer.camera.project(joints[[sk.index("LOko"), sk.index("POko")]], 1280, 720)
        brightness[shadows] = np.array([frame[y - 6:y + 7, x - 8:x + 9].mean()
                                        for x, y in px.astype(int)])
    pipe.close()
    assert (brightness[True] / brightness[False]).min() > 0.9



def test_lexicon_check_reports_a_bad_nonmanual_value(tmp_path):
    import shutil
    from pathlib import Path

    lex = tmp_path / "lexicon"
    shutil.copytree(Path(__file__).parent / "data" / "lexicon", lex)
    sign = lex / "signs" / "AHOJ.xml"
    text = sign.read_text(encoding="utf-8")
    sign.write_text(text.replace("<keyframes", '<keyframes brows="wiggly"', 1), encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "signtrans", "lexicon", "check", str(lex)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 1
    assert "AHOJ.xml" in run.stdout + run.stderr and "brows='wiggly'" in run.stdout + run.stderr
    sign.write_text(text.replace("<keyframes", '<keyframes brows="raised" mouth="puffed"', 1),
                    encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "signtrans", "lexicon", "check", str(lex)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
