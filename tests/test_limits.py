"""Soft end ranges of the arm joints between keys (signtrans.motion.limits)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from signtrans.motion import posture
from signtrans.motion.limits import (
    ELBOW_BELOW,
    TARGET_MARGIN,
    SoftLimits,
    below_shoulder,
    into_flexion_onset,
    onto_hinge,
    soft_limit,
)

ROOT = Path(__file__).resolve().parents[1]
FPS = 25


def test_soft_limit_leaves_the_range_inside_its_onsets_alone():
    x = np.linspace(-75.0 + posture.SOLVE_MARGIN, 80.0 - posture.SOLVE_MARGIN, 101)
    assert np.array_equal(soft_limit(x, -75.0, 80.0), x)


def test_soft_limit_never_comes_nearer_than_its_margin_and_is_monotone():
    x = np.linspace(-400.0, 400.0, 8001)
    y = soft_limit(x, -30.0, 20.0)
    assert y.max() < 20.0 - TARGET_MARGIN + 1e-9 and y.min() > -30.0 + TARGET_MARGIN - 1e-9
    assert np.all(np.diff(y) >= 0.0)


@pytest.mark.parametrize("onset", [80.0 - posture.SOLVE_MARGIN, -80.0 + posture.SOLVE_MARGIN])
def test_soft_limit_is_smooth_through_its_onset(onset):
    # slope 1 and no curvature at the onset: a curve that crosses it keeps its angular
    # velocity and acceleration continuous
    h = 1e-3
    x = onset + np.array([-2 * h, -h, 0.0, h, 2 * h])
    y = soft_limit(x, -80.0, 80.0)
    slope_in = (y[2] - y[0]) / (2 * h)
    slope_out = (y[4] - y[2]) / (2 * h)
    assert slope_in == pytest.approx(1.0, abs=1e-6) and slope_out == pytest.approx(1.0, abs=1e-4)
    curvature = (y[3] - 2 * y[2] + y[1]) / h**2
    assert abs(curvature) < 1e-2


@pytest.fixture(scope="module")
def pipeline():
    if not (ROOT / "models" / "anna" / "anna.cfg").exists():
        pytest.skip("the bundled avatar models/anna is not there")
    from signtrans.pipeline import Pipeline

    return Pipeline()


def _timeline(pipeline, gloss):
    from signtrans.lexicon.plan import PlanItem

    item = PlanItem(gloss=gloss, kind="sign", span=(0, 1), surface=gloss.lower(),
                    lemma=gloss.lower(), clips=(gloss,))
    return pipeline.timeline([item])


def test_a_wrist_flexing_between_two_pronated_keys_stays_within_pronation(pipeline):
    # UŽ: both keys pronate 76° (within 80° less the IK's margin) while the wrist flexes 86°
    # between them; the shortest arc took the pronation to 86.8° on the way
    tl = _timeline(pipeline, "UŽ")
    sk = pipeline.model.skeleton
    poses = tl.sample(FPS)
    for hand in "PL":
        a = posture.arm_angles(sk, poses, hand)
        assert np.abs(a.pronation).max() <= posture.PRONATION - TARGET_MARGIN + 1e-6
        assert posture.violations(a) == []
        raw = posture.arm_angles(sk, tl.spline.evaluate(tl.frame_times(FPS)), hand)
        assert np.abs(raw.pronation).max() > posture.PRONATION + 5.0  # what it corrects


def test_the_keys_stay_exactly_as_solved(pipeline):
    tl = _timeline(pipeline, "UŽ")
    assert tl.limits is not None
    assert np.array_equal(tl.limits.apply(tl.times, tl.key_poses), tl.key_poses)
    at_keys = tl.spline.evaluate(tl.times)
    assert np.array_equal(tl.limits.apply(tl.times, at_keys), at_keys)


def test_onto_hinge_brings_an_elbow_back_to_the_onset_and_keeps_its_flexion_and_twist(pipeline):
    # the clearance's lift key into two-handed D held the right elbow 18.4° off its hinge
    # (the other arm's slerp), a key the soft ranges leave alone: 18.2° between keys (limit 10)
    sk = pipeline.model.skeleton
    pose = np.tile(np.array([1.0, 0.0, 0.0, 0.0]), (len(sk), 1))
    p, left = sk.index("PPredlokti"), sk.index("LPredlokti")
    pose[p] = posture._from_angles("PPredlokti", 134.3, 18.4, 12.5)
    pose[left] = posture._from_angles("LPredlokti", 120.0, -3.0, 30.0)  # within the onset
    out = onto_hinge(sk, pose)
    onset = posture.ELBOW_OFF_HINGE - posture.SOLVE_MARGIN
    flex, spread, twist = (float(a) for a in posture.anatomical_angles("PPredlokti", out[p]))
    assert (flex, spread, twist) == pytest.approx((134.3, onset, 12.5), abs=1e-9)
    assert np.array_equal(out[left], pose[left])
    others = np.ones(len(sk), bool)
    others[p] = False
    assert np.array_equal(out[others], pose[others])
    assert onto_hinge(sk, out) is out  # nothing beyond the onset left: the same array


def test_into_flexion_onset_bends_an_elbow_held_at_the_limit_back_and_keeps_its_spread_and_twist(
        pipeline):
    # the two-handed letters are recordings whose elbows the importer clamped at 145°: a key
    # there left the soft range no room, and R's left elbow reached 150.5° between two of them
    sk = pipeline.model.skeleton
    pose = np.tile(np.array([1.0, 0.0, 0.0, 0.0]), (len(sk), 1))
    p, left = sk.index("PPredlokti"), sk.index("LPredlokti")
    onset = posture.ELBOW_FLEX - posture.SOLVE_MARGIN
    pose[p] = posture._from_angles("PPredlokti", posture.ELBOW_FLEX, 3.0, 25.0)
    pose[left] = posture._from_angles("LPredlokti", onset - 10.0, -2.0, 40.0)  # within it
    out = into_flexion_onset(sk, pose)
    flex, spread, twist = (float(a) for a in posture.anatomical_angles("PPredlokti", out[p]))
    assert (flex, spread, twist) == pytest.approx((onset, 3.0, 25.0), abs=1e-9)
    others = np.ones(len(sk), bool)
    others[p] = False
    assert np.array_equal(out[others], pose[others])
    assert into_flexion_onset(sk, out) is out  # nothing past the onset left: the same array
    # only the sides asked for: the timeline's keyframe writes the left forearm, not the right
    assert into_flexion_onset(sk, pose, "L") is pose
    # an elbow authored beyond the limit (and its tolerance) is an authored pose: left alone
    pose[p] = posture._from_angles("PPredlokti", posture.ELBOW_FLEX + 2.0, 0.0, 0.0)
    assert into_flexion_onset(sk, pose) is pose


def _two_handed_timeline(pipeline, gloss):
    from signtrans.lexicon import Lexicon
    from signtrans.lexicon.plan import PlanItem

    two = Lexicon.load(pipeline.lexicon_dir).with_alphabet("two-handed")
    original = pipeline._lexicon
    pipeline._lexicon = two
    try:
        item = PlanItem(gloss=gloss, kind="fingerspelled", span=(0, 1), surface=gloss.lower(),
                        lemma=gloss.lower(), clips=(gloss,))
        return pipeline.timeline([item])
    finally:
        pipeline._lexicon = original


# The two-handed letters' recorded keys held the elbow at its 145° limit, where the soft end
# range (onset 141°) has no room, and the spline between two such keys overshot it: R 150.5°,
# E 147.9°, CH 146.5°. Back at the onset, the soft range keeps the curve within.
@pytest.mark.parametrize("letter", ["R", "E", "CH"])
def test_a_two_handed_letter_keeps_the_elbow_within_its_limit_between_keys(pipeline, letter):
    tl = _two_handed_timeline(pipeline, letter)
    sk = pipeline.model.skeleton
    poses = tl.sample(FPS)
    for hand in "PL":
        a = posture.arm_angles(sk, poses, hand)
        assert a.elbow_flex.max() <= posture.ELBOW_FLEX


def test_the_ik_bends_the_elbow_to_its_limit_only_for_a_touch(pipeline):
    # a key without contact bends the elbow no further than the soft range's onset (141°),
    # so that the spline between it and its neighbours has a soft range to stay in; a touch
    # keeps the reach of the full 145° (within 141°, HLEDAT's fist stayed 2.31 cm off its
    # touch). The free key keeps the upper arm of the full solve: solved within 141° instead,
    # the elbow rose with the wrist past a close target (AHOJ 1.4 cm above the shoulder)
    from signtrans.motion.ik import ELBOW_FREE_FLEX, ELBOW_MAX_FLEX, solve_arm, solve_arms

    sk = pipeline.model.skeleton
    pose = np.tile(np.array([1.0, 0.0, 0.0, 0.0]), (len(sk), 1))
    from signtrans.character.kinematics import joint_positions

    shoulder = joint_positions(sk, pose)[sk.index("PPaze")]
    target = shoulder + np.array([0.02, -0.06, -0.02])  # nearer than the bent elbow allows
    flex, sols = {}, {}
    for contact in (True, False):
        sol = sols[contact] = solve_arm(sk, pose, "P", target, contact=contact)
        flex[contact] = float(posture.anatomical_angles("PPredlokti", sol.rotations["PPredlokti"])[0])
        assert not sol.reachable
    assert flex[True] == pytest.approx(np.degrees(ELBOW_MAX_FLEX), abs=1e-6)
    assert flex[False] == pytest.approx(np.degrees(ELBOW_FREE_FLEX), abs=1e-6)
    for bone in ("PRameno", "PPaze", "PZapesti"):
        np.testing.assert_allclose(sols[False].rotations[bone], sols[True].rotations[bone])
    # the wrist moves by the forearm's 4° of arc, no more
    moved = np.linalg.norm(sols[False].wrist - sols[True].wrist)
    assert 0.005 < moved < np.radians(4.0) * 0.3
    # per row in one call, as the rows alone
    both = solve_arms(sk, pose, ("P", "P"), np.stack([target, target]),
                      contact=np.array([True, False]))
    for row, contact in enumerate((True, False)):
        q = both.solution(row, sk).rotations["PPredlokti"]
        assert float(posture.anatomical_angles("PPredlokti", q)[0]) == pytest.approx(
            flex[contact], abs=1e-6)


# Signs whose keys without contact the IK held between the onset (141°) and the limit (145°),
# the neutral keyframes or the lift keys off a touch: no soft range there, and the spline
# between them went past the limit. Before: PROFESOR 147.9°, SCHVALOVAT 147.4 (its left
# elbow 146.9), HODINY 146.4, MANŽELKA 146.1, DÍVKA 146.0, ZKUSIT 145.7, JÍST 145.5 and
# EVROPSKÝ 145.5 (the bar's tolerance is 0.5°, these are the bar's items).
@pytest.mark.parametrize("gloss", ["PROFESOR", "SCHVALOVAT", "HODINY", "MANŽELKA", "DÍVKA",
                                   "ZKUSIT", "JÍST", "EVROPSKÝ"])
def test_a_sign_without_a_touch_at_the_limit_keeps_the_elbow_within_it(pipeline, gloss):
    tl = _timeline(pipeline, gloss)
    sk = pipeline.model.skeleton
    poses = tl.sample(FPS)
    for hand in "PL":
        assert posture.arm_angles(sk, poses, hand).elbow_flex.max() <= posture.ELBOW_FLEX + 0.01


def test_the_two_handed_y_keeps_the_elbow_within_its_limit_past_its_lift_key(pipeline):
    # the lift key after Y's last keyframe held the right elbow at 144.4°: 146.2° between
    tl = _two_handed_timeline(pipeline, "Y")
    poses = tl.sample(FPS)
    assert posture.arm_angles(pipeline.model.skeleton, poses, "P").elbow_flex.max() <= (
        posture.ELBOW_FLEX + 0.01)


def test_a_skeleton_without_arms_has_no_limits():
    from types import SimpleNamespace

    spline = SimpleNamespace(times=np.array([0.0, 1.0]), keys=np.zeros((2, 2, 4)))
    assert SoftLimits.fit(SimpleNamespace(names=("Panev", "Hlava")), spline) is None


def test_a_segment_from_an_authored_key_beyond_the_limit_is_left_alone(pipeline):
    # a wrist turned 180° by hand (no IK) must come out as written, not be reinterpreted
    from signtrans.motion.interpolate import QuaternionSpline

    sk = pipeline.model.skeleton
    keys = np.tile(np.array([1.0, 0.0, 0.0, 0.0]), (3, len(sk), 1))
    keys[1, sk.index("PZapesti")] = [0.0, 0.0, 0.0, -1.0]
    spline = QuaternionSpline.fit(np.array([0.0, 0.5, 1.0]), keys)
    limits = SoftLimits.fit(sk, spline)
    t = np.linspace(0.0, 1.0, 21)
    poses = spline.evaluate(t)
    assert np.array_equal(limits.apply(t, poses), poses)


def test_soft_limits_never_make_an_arm_bone_turn_faster_than_the_policy_allows(monkeypatch):
    # found by test_timeline's property test: the wrist's twist swung past pronation's onset
    # in a fast move, and its 30 % share of the correction turned the wrist at 26.2 rad/s
    # (the spline itself peaks at 23.9; the limit is 24): the build lengthens that move
    import signtrans.motion.timeline as timeline
    from signtrans.motion import Timeline
    from signtrans.motion.interpolate import angular_speed
    from signtrans.motion.policy import DEFAULT_POLICY

    sk, items = _too_fast_items()

    def peak(tl, fps=2000.0):
        return angular_speed(tl.sample(fps), 1 / fps).max()

    tl = Timeline.build(items, sk)
    assert tl.limits is not None
    assert peak(tl) <= DEFAULT_POLICY.max_speed * 1.001

    class Unchecked:  # the soft limits without the speed check: the case exercises it
        @staticmethod
        def fit(skeleton, spline, *args, **kwargs):
            return SoftLimits.fit(skeleton, spline)

    monkeypatch.setattr(timeline, "SoftLimits", Unchecked)
    fast = Timeline.build(items, sk)
    assert fast.duration < tl.duration and peak(fast) > DEFAULT_POLICY.max_speed * 1.04



def _too_fast_items():
    """The property test's minimised case: a move whose soft-limit correction turns the
    wrist faster than the limit (skeleton, items)."""
    from motion_support import clip, keyframe, place, sign, synthetic_skeleton

    return synthetic_skeleton(), [
        (sign("G0", "w0", 0, "sign", ["C00"]), [clip("C00", keyframe(
            0, PZapesti=np.array([0.0, 0.721596, -0.002726, 0.692309]),
            placements=[place("P", [0.384867, -0.25, 1.577147])]))]),
        (sign("G1", "w1", 1, "sign", ["C10", "C11"]), [
            clip("C10", keyframe(0), keyframe(0, PZapesti=np.array(
                [0.108908, -0.67279, 0.633738, 0.365879]))),
            clip("C11", keyframe(0))]),
    ]


def test_the_build_caps_its_last_check_instead_of_probing_the_spline_again(monkeypatch):
    # with no rounds of lengthening the first check's too fast segment is left to the cap:
    # the build caps that check's answer (SoftLimits.capped), the same as a capped fit of
    # the same spline, instead of probing the whole spline once more (a fit per build)
    import signtrans.motion.timeline as timeline
    from signtrans.motion import Timeline
    from signtrans.motion.policy import DEFAULT_POLICY

    sk, items = _too_fast_items()
    monkeypatch.setattr(timeline, "_LIMIT_ROUNDS", 0)
    fits = []
    real = SoftLimits.fit.__func__

    class Counted(SoftLimits):
        @classmethod
        def fit(cls, *args, **kwargs):
            fits.append(kwargs.get("cap", True))
            return real(SoftLimits, *args, **kwargs)

    monkeypatch.setattr(timeline, "SoftLimits", Counted)
    tl = Timeline.build(items, sk)
    assert fits == [False]
    loose = SoftLimits.fit(sk, tl.spline, DEFAULT_POLICY.max_speed, cap=False)
    capped = SoftLimits.fit(sk, tl.spline, DEFAULT_POLICY.max_speed)
    assert (loose.over > 1.0).any() and loose.eligible.sum() > capped.eligible.sum()
    for limits in (tl.limits, loose.capped()):
        for name in ("names", "bones", "times", "eligible", "overspeed", "over"):
            np.testing.assert_array_equal(getattr(limits, name), getattr(capped, name))
    # nothing too fast: capping changes nothing
    fine = SoftLimits.fit(sk, tl.spline, 1e6, cap=False)
    np.testing.assert_array_equal(fine.capped().eligible, fine.eligible)


def _hand_frame(sk, pose, hand="P"):
    """The palm centre and the hand's absolute rotation of ``pose``."""
    from signtrans import rotation
    from signtrans.character.kinematics import absolute_transforms, local_rotations
    from signtrans.motion.ik import palm_centre

    abs_t, abs_q, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, pose))
    w = sk.index(f"{hand}Zapesti")
    return abs_t[w] + rotation.rotate(abs_q[w], palm_centre(sk, hand)), abs_q[w]


def test_below_shoulder_turns_the_elbow_down_on_its_swivel_and_keeps_the_hand(pipeline):
    # CHLAPEC's edge on the forehead: the IK holds the elbow 0.6 cm below the shoulder there.
    # Turned on its swivel, the elbow comes ELBOW_BELOW under it (or as far as the wrist's
    # onsets let it), the hand where it was and turned as it was
    sk = pipeline.model.skeleton
    tl = _timeline(pipeline, "CHLAPEC")
    pose = tl.key_poses[[r.key for r in tl.keys if r.role == "keyframe"][1]]
    before = posture.arm_angles(sk, pose, "P")
    assert not before.hand_above_head[0] and before.elbow_height[0] > -ELBOW_BELOW
    out = below_shoulder(sk, pose)
    after = posture.arm_angles(sk, out, "P")
    assert after.elbow_height[0] < before.elbow_height[0] - 0.01
    at, turn = _hand_frame(sk, pose)
    at2, turn2 = _hand_frame(sk, out)
    assert np.linalg.norm(at2 - at) <= 0.002
    assert abs(float(np.dot(turn, turn2))) > np.cos(np.radians(1.0) / 2)
    assert posture.violations(after) == []
    moved = np.any(out != pose, axis=1)
    assert set(np.nonzero(moved)[0]) <= {sk.index("PPaze"), sk.index("PZapesti")}
    # the left arm hangs: left alone, and an elbow already that far below is not turned
    assert below_shoulder(sk, pose, sides="L") is pose
    assert below_shoulder(sk, pose, ceiling=-0.05) is pose


def test_below_shoulder_leaves_an_arm_with_the_hand_above_the_head_alone(pipeline):
    # DĚLITELNOST's index above the head: there the elbow is above the shoulder, rightly
    sk = pipeline.model.skeleton
    tl = _timeline(pipeline, "DĚLITELNOST")
    pose = tl.key_poses[[r.key for r in tl.keys if r.role == "keyframe"][0]]
    a = posture.arm_angles(sk, pose, "P")
    assert a.hand_above_head[0] and a.elbow_height[0] > 0.05
    assert below_shoulder(sk, pose) is pose


# The elbow above the shoulder with the hand below the head, at via keys or beside them
# (issue 15's joint-limit bar). Before, at 25 fps (100 fps): DĚLITELNOST's right elbow 1.23
# cm above (3.02; the left 2.56 at 100 fps), coming down from above the head before its
# halfway key; CHLAPEC 0.54 (1.03), the spline overshooting a key 1.4 cm below between two 6
# cm below; VYPADAT 0.18 (0.62) at the keys of its V's back circling on the eyes (its form
# now: in the air before them, lexicon/NOTES.md).
@pytest.mark.parametrize("gloss", ["DĚLITELNOST", "CHLAPEC", "VYPADAT"])
def test_the_elbow_stays_below_the_shoulder_at_and_beside_via_keys(pipeline, gloss):
    tl = _timeline(pipeline, gloss)
    sk = pipeline.model.skeleton
    for fps in (FPS, 100):
        poses = tl.sample(fps)
        for hand in "PL":
            assert posture.violations(posture.arm_angles(sk, poses, hand)) == [], (fps, hand)
