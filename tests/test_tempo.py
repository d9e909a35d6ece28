"""Human tempo and movement profiles (issue 15 item 5), measured on the bundled avatar.

The figures come from the timeline itself (``tempo_support``): the wrist joints in model
space, the letter and sign cues, the key times. The three sentences the issue measured run
in the fast suite; 50 PUD sentences in the slow one.
"""

from __future__ import annotations

import numpy as np
import pytest
from motion_support import clip, keyframe, place, sign, synthetic_skeleton
from tempo_support import (
    SENTENCES,
    acceleration_jumps,
    end_still,
    peak_wrist_speed,
    tempo,
    wrist_positions,
)

from signtrans.motion import Timeline, TransitionPolicy
from signtrans.pipeline import Pipeline, TranslateOptions


@pytest.fixture(scope="module")
def pipe():
    return Pipeline()


@pytest.fixture(scope="module")
def built(pipe):
    out = {}
    for text in SENTENCES:
        plan = pipe.plan(text)
        out[text] = (plan, pipe.timeline(plan))
    return out


def test_jedu_do_jihlavy_lasts_at_most_three_seconds(built):
    _, tl = built["Jedu do Jihlavy."]
    assert tl.duration <= 3.0  # 4.58 s before


def test_fingerspelling_runs_at_a_fluent_rate(built):
    plan, tl = built["Dobrý den, jmenuji se Kateřina."]
    rate = tempo(tl, plan).letters_per_s
    assert 3.5 <= rate <= 5.0  # 1.8 letters/s before


def test_signs_come_at_about_two_a_second(built):
    for text, (plan, tl) in built.items():
        assert 1.5 <= tempo(tl, plan).signs_per_s <= 3.0, text


def test_the_end_is_not_a_long_frozen_hold(pipe, built):
    for text, (_, tl) in built.items():
        assert end_still(tl, pipe.model.skeleton) <= 0.3, text


def test_peak_wrist_speed_is_human(pipe, built):
    for text, (_, tl) in built.items():
        assert peak_wrist_speed(tl, pipe.model.skeleton) <= 3.0, text


def test_acceleration_does_not_jump_at_keys(pipe, built):
    for text, (_, tl) in built.items():
        jumps = acceleration_jumps(tl, pipe.model.skeleton)
        assert jumps.max() <= 10.0, (text, int(np.argmax(jumps)), float(jumps.max()))


def test_a_sentence_starts_and_ends_in_the_ready_pose_hands_in_front(pipe, built):
    sk = pipe.model.skeleton
    from signtrans.character.kinematics import joint_positions

    rest = joint_positions(sk, np.tile([1.0, 0, 0, 0], (len(sk), 1)))
    hips = rest[sk.index("Panev"), 2]
    shoulder = rest[sk.index("PPaze")]
    for text, (_, tl) in built.items():
        ends = wrist_positions(tl, sk, np.array([0.0, tl.duration]))
        assert np.all(ends[..., 1] < shoulder[1] - 0.15), text  # in front of the body
        assert np.all(ends[..., 2] > hips), text  # not hanging by the thighs


def test_learner_speed_is_slower_everywhere():
    slow = Pipeline(options=TranslateOptions(speed=0.6))
    fast = Pipeline()
    text = "Jedu do Jihlavy."
    a, b = slow.timeline(slow.plan(text)), fast.timeline(fast.plan(text))
    assert a.duration == pytest.approx(b.duration / 0.6, rel=0.15)
    assert a.duration > 1.5 * b.duration


def test_a_via_key_does_not_add_a_second_speed_peak():
    """A long transition from a hold to a hold through a via key is one stroke: one peak."""
    sk = synthetic_skeleton()
    far = clip("F", keyframe(0, placements=[place("P", [-0.21, -0.33, 1.48], palm=(0, -1, 0),
                                                     fingers=(0, 0, 1))]))
    near = clip("N", keyframe(0, placements=[place("P", [-0.02, -0.30, 1.05], palm=(1, 0, 0),
                                                      fingers=(0, -1, 0))]))
    tl = Timeline.build([(sign("F", "f"), [far]), (sign("N", "n", 1), [near])], sk)
    vias = [r.key for r in tl.keys if r.role == "via"]
    inner = [k for k in vias if 0 < k < len(tl.times) - 1 and tl.keys[0].role == "rest"]
    k = inner[1]  # the F → N transition (the first via is out of the ready pose)
    t = np.linspace(tl.times[k - 1], tl.times[k + 1], 401)
    p = wrist_positions(tl, sk, t)[:, 0]
    speed = np.linalg.norm(np.diff(p, axis=0), axis=-1)
    peaks = np.nonzero((speed[1:-1] > speed[:-2]) & (speed[1:-1] >= speed[2:])
                       & (speed[1:-1] > 0.05 * speed.max()))[0]
    assert len(peaks) == 1


def test_pauses_between_sentences_settle_instead_of_freezing():
    sk = synthetic_skeleton()
    a = clip("A", keyframe(0, placements=[place("P", [-0.1, -0.35, 1.2])]))
    b = clip("B", keyframe(0, placements=[place("P", [-0.05, -0.3, 1.3])]))
    from motion_support import pause

    items = [(sign("A", "a"), [a]), (pause("."), []), (sign("B", "b", 2), [b])]
    tl = Timeline.build(items, sk)
    still = Timeline.build(items, sk, policy=TransitionPolicy(pause_settle=0.0))
    ref = [r for r in tl.keys if r.role == "pause"][0]
    t0 = tl.times[ref.key - 1]
    t1 = tl.times[ref.key]
    mid = 0.5 * (t0 + t1)
    moving = np.linalg.norm(np.diff(wrist_positions(tl, sk, np.array([mid, mid + 0.01])), axis=0))
    frozen = np.linalg.norm(np.diff(wrist_positions(still, sk, np.array([mid, mid + 0.01])),
                                    axis=0))
    assert frozen < 1e-9 < moving


# ------------------------------------------------------------------------------- framing
def test_no_fingertip_leaves_the_default_frame(pipe, built):
    """Issue 15 item 6: in "Ahoj" the fingertips left the top in 17 of 53 frames."""
    from tempo_support import fingertips_outside

    from signtrans.render.camera import Camera

    cam = Camera.preset("front", pipe.model, aspect=16 / 9)
    texts = dict(built)
    texts["Ahoj"] = (None, pipe.timeline(pipe.plan("Ahoj")))
    for text, (_, tl) in texts.items():
        out, frames, worst = fingertips_outside(tl, pipe.model, cam, 1280, 720, fps=25)
        assert out == 0, (text, out, frames, worst)


def test_framing_fitted_to_the_hands_reach_shows_a_larger_signer(pipe, built):
    from tempo_support import figure_width, fingertips_outside

    from signtrans.render.camera import Camera, hand_reach

    _, tl = built["Jedu do Jihlavy."]
    default = Camera.preset("front", pipe.model, aspect=16 / 9)
    fitted = Camera.preset("front", pipe.model, aspect=16 / 9,
                           hand_reach=hand_reach(pipe.model, tl.sample(25)))
    assert fitted.distance < default.distance
    assert fingertips_outside(tl, pipe.model, fitted)[0] == 0
    assert figure_width(tl, pipe.model, fitted) > figure_width(tl, pipe.model, default) + 0.02


# ------------------------------------------------------------------------- 50 PUD sentences
@pytest.fixture(scope="module")
def pud(pipe):
    from tempo_support import pud_sentences

    return [(text, pipe.timeline(pipe.plan(text))) for text in pud_sentences(50)]


@pytest.mark.slow
def test_pud_sentences_meet_the_speed_tempo_and_framing_bars(pipe, pud):
    from tempo_support import fingertips_outside

    from signtrans.render.camera import Camera

    sk = pipe.model.skeleton
    cam = Camera.preset("front", pipe.model, aspect=16 / 9)
    for text, tl in pud:
        assert peak_wrist_speed(tl, sk) <= 3.0, text
        assert end_still(tl, sk) <= 0.3, text
        assert fingertips_outside(tl, pipe.model, cam)[0] == 0, text


@pytest.mark.slow
def test_pud_sentences_have_no_acceleration_jump_at_keys(pipe, pud):
    sk = pipe.model.skeleton
    worst = max((float(acceleration_jumps(tl, sk).max()), text) for text, tl in pud)
    assert worst[0] <= 10.0, worst
