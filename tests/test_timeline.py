"""The sequencer: timing policy, holds, pauses, speed, cues, and the timeline's invariants."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from motion_support import (
    TEST_PAUSES,
    clip,
    flex,
    keyframe,
    pause,
    place,
    sign,
    synthetic_skeleton,
)

from signtrans import rotation
from signtrans.errors import KeyframeError, OptionError
from signtrans.lexicon.plan import PlanItem
from signtrans.motion import DEFAULT_POLICY, Timeline, TransitionPolicy, frame_count
from signtrans.motion.interpolate import angular_speed, quat_log
from signtrans.motion.timeline import ready_pose

SK = synthetic_skeleton()
N = len(SK)
IDX = {name: i for i, name in enumerate(SK.names)}
P = DEFAULT_POLICY
#: the pose a timeline starts and ends in, and that unused bones relax to
READY = ready_pose(SK)
#: a keyframe's own time (ms) as the sequencer plays it at speed 1
MS = P.movement_scale / 1000.0


def _small(name="A", bone="PUKazovacekA", deg=20.0, time_ms=300, hold_ms=0):
    return clip(name, keyframe(0, **{bone: flex(bone, deg)}),
                keyframe(time_ms, hold_ms, **{bone: flex(bone, deg + 10)}))


def _same(a, b, atol=1e-12):
    return np.allclose(np.abs(np.sum(a * b, axis=-1)), 1.0, rtol=0, atol=atol)


def test_rest_at_both_ends_and_the_policy_durations():
    tl = Timeline.build([(sign("A", "a"), [_small()])], SK)
    expected = P.lead_in + P.from_rest + 300 * MS + P.sign_hold + P.to_rest + P.lead_out
    assert tl.duration == pytest.approx(expected)
    assert _same(tl.pose_at(0.0), READY)
    assert _same(tl.pose_at(tl.duration), READY)
    assert _same(tl.pose_at(P.lead_in), READY)
    first = P.lead_in + P.from_rest
    assert _same(tl.pose_at(first)[IDX["PUKazovacekA"]], flex("PUKazovacekA", 20))
    assert _same(tl.pose_at(first + 300 * MS)[IDX["PUKazovacekA"]], flex("PUKazovacekA", 30))


def test_transitions_between_signs_letters_and_after_pauses():
    word = PlanItem("J-A", "fingerspelled", (0, 1), "ja", "ja", ("J", "A"))
    items = [(sign("A", "a"), [_small()]), (word, [_small("J"), _small("A")]),
             (pause(","), []), (sign("B", "b", 2), [_small("B")])]
    tl = Timeline.build(items, SK)
    one = 300 * MS + P.sign_hold
    letter = 300 * MS + P.letter_hold
    expected = (P.lead_in + P.from_rest + one + P.between_signs + letter + P.between_letters
                + letter + TEST_PAUSES[","] + P.after_pause + one + P.to_rest + P.lead_out)
    assert tl.duration == pytest.approx(expected)
    assert [c.text for c in tl.glosses] == ["A", "J-A", ",", "B"]
    assert [c.text for c in tl.clip_cues] == ["A", "J", "A", "B"]


def test_speed_scales_everything():
    items = [(sign("A", "a"), [_small()]), (pause("."), []), (sign("B", "b"), [_small("B")])]
    slow = Timeline.build(items, SK)
    fast = Timeline.build(items, SK, speed=2.0)
    assert fast.duration == pytest.approx(slow.duration / 2)
    assert np.allclose(fast.times, slow.times / 2)


def test_dropped_and_skipped_take_no_time_and_their_words_join_the_next_cue():
    items = [(sign("JET", "Jedu"), [_small()]),
             (PlanItem("do", "dropped", (1, 2), "do", "do"), []),
             (sign("JIHLAVA", "Jihlavy", 2), [_small("J")]),
             (pause(".", 3), [])]
    with_drop = Timeline.build(items, SK)
    without = Timeline.build([items[0], items[2], items[3]], SK)
    assert with_drop.duration == pytest.approx(without.duration)
    assert [c.text for c in with_drop.words] == ["Jedu", "do Jihlavy."]
    w = with_drop.words
    assert 0 < w[0].start < w[0].end <= w[1].start < w[1].end < with_drop.duration
    assert w[1].end == pytest.approx(with_drop.glosses[-1].end)  # up through the full stop
    assert w[1].kind == "sign"
    assert with_drop.glosses[-1].kind == "pause"


def test_omitted_bones_hold_their_value():
    c = clip("X", keyframe(0, PUKazovacekA=flex("PUKazovacekA", 40)),
             keyframe(300, PMalicekA=flex("PMalicekA", 50)),
             keyframe(300, PUKazovacekA=flex("PUKazovacekA", 10)))
    tl = Timeline.build([(sign("X", "x"), [c])], SK)
    keys = [k for k in tl.keys if k.role == "keyframe"]
    at = tl.pose_at(tl.times[keys[1].key])
    assert _same(at[IDX["PUKazovacekA"]], flex("PUKazovacekA", 40))
    at = tl.pose_at(tl.times[keys[2].key])
    assert _same(at[IDX["PMalicekA"]], flex("PMalicekA", 50))
    assert _same(at[IDX["PUKazovacekA"]], flex("PUKazovacekA", 10))


def test_the_other_hand_drops_when_the_next_sign_does_not_use_it():
    both = clip("OBA", keyframe(0, PPaze=flex("PPaze", 50), LPaze=flex("LPaze", 50),
                                Hlava=flex("Hlava", 15)))
    one = clip("JEDNA", keyframe(0, PPaze=flex("PPaze", 30)), keyframe(300, PPaze=flex("PPaze", 40)))
    items = [(sign("OBA", "oba"), [both]), (sign("JEDNA", "jedna", 1), [one])]
    tl = Timeline.build(items, SK)
    k = [r.key for r in tl.keys if r.role == "keyframe" and r.item == 1][0]
    at = tl.pose_at(tl.times[k])
    # back to the ready pose, not hanging
    assert _same(at[IDX["LPaze"]], READY[IDX["LPaze"]]) and _same(at[IDX["Hlava"]], READY[IDX["Hlava"]])
    assert _same(at[IDX["PPaze"]], flex("PPaze", 30))
    held = Timeline.build(items, SK, policy=TransitionPolicy(relax_unused=False))
    at = held.pose_at(held.times[k])
    assert _same(at[IDX["LPaze"]], flex("LPaze", 50))  # the seed's rule across signs too


def test_holds_and_zero_time_keyframes():
    c = clip("H", keyframe(0, PUKazovacekA=flex("PUKazovacekA", 40)),
             keyframe(0, 250, PUKazovacekA=flex("PUKazovacekA", 40)),
             keyframe(0, PUKazovacekA=flex("PUKazovacekA", 45)))
    tl = Timeline.build([(sign("H", "h"), [c])], SK)
    refs = [k for k in tl.keys if k.item == 0]
    # keyframes 0 and 1 are the same pose at the same time: one key; then its 250 ms hold;
    # keyframe 2 changes the pose at "time 0": it gets the policy's minimum segment, or more
    assert refs[0].key == refs[1].key
    hold = [k for k in refs if k.role == "hold" and k.keyframe == 1][0]
    assert tl.times[hold.key] - tl.times[refs[0].key] == pytest.approx(0.25 * P.hold_scale)
    step = tl.times[refs[-2].key] - tl.times[hold.key]
    assert step >= P.min_segment - 1e-12
    speed = angular_speed(tl.sample(500), 1 / 500).max()
    assert speed <= P.max_speed * 1.001


def test_frame_count_and_sample_grid():
    tl = Timeline.build([(sign("A", "a"), [_small()])], SK)
    for fps in (25, 30, 24.5):
        poses = tl.sample(fps)
        assert poses.shape == (math.floor(tl.duration * fps + 1e-9) + 1, N, 4)
        assert tl.frame_count(fps) == len(poses)
        for i in (0, 7, len(poses) - 1):
            assert np.array_equal(poses[i], tl.pose_at(i / fps))
    assert frame_count(2.0, 25) == 51
    with pytest.raises(OptionError):
        tl.sample(0)


def test_empty_plan_is_rest():
    tl = Timeline.build([], SK)
    assert tl.duration == pytest.approx(P.lead_in + P.lead_out)
    assert _same(tl.sample(25), READY[None])
    assert tl.words == [] and tl.glosses == []
    only_pause = Timeline.build([(pause("."), [])], SK)
    assert only_pause.duration == pytest.approx(P.lead_in + TEST_PAUSES["."] + P.lead_out)


def test_errors_name_the_file_line_and_item():
    bad = clip("Z", keyframe(0, NeniKost=rotation.IDENTITY))
    with pytest.raises(KeyframeError, match=r"signs/Z.xml.*NeniKost"):
        Timeline.build([(sign("Z", "z"), [bad])], SK)
    for q in ([np.nan, 0, 0, 0], [0, 0, 0, 0], [1, 0, 0]):
        with pytest.raises(KeyframeError, match="PUKazovacekA.*quaternion"):
            Timeline.build([(sign("Q", "q"), [clip("Q", keyframe(0, PUKazovacekA=q))])], SK)
    for bad_place in (place("P", [np.nan, 0, 1]), place("P", [0, -0.3, 1.2], palm=(0, 0, 0)),
                      place("X", [0, -0.3, 1.2])):
        with pytest.raises(KeyframeError, match="signs/B.xml"):
            Timeline.build([(sign("B", "b"), [clip("B", keyframe(0, placements=[bad_place]))])],
                           SK)
    odd = clip("E", keyframe(0, ease="bouncy", PUKazovacekA=rotation.IDENTITY))
    with pytest.raises(KeyframeError, match="easing"):
        Timeline.build([(sign("E", "e"), [odd])], SK)
    for speed in (0, -1, float("nan"), "fast"):
        with pytest.raises(OptionError):
            Timeline.build([], SK, speed=speed)
    with pytest.raises(OptionError):
        TransitionPolicy(between_signs=-0.1)
    site = clip("S", keyframe(0, placements=[
        __import__("signtrans.lexicon.keyframes", fromlist=["HandPlacement"]).HandPlacement(
            "P", "chin", np.zeros(3))]))
    with pytest.raises(KeyframeError, match="chin"):
        Timeline.build([(sign("S", "s"), [site])], SK)
    with pytest.raises(KeyframeError, match="no body site 'chin'"):
        Timeline.build([(sign("S", "s"), [site])], SK, sites={"nose": np.zeros(3)})


def test_easing_shapes_the_way_into_a_key():
    bone = "PPredlokti"

    def build(ease):
        c = clip("E", keyframe(0, **{bone: flex(bone, 10)}),
                 keyframe(400, ease=ease, **{bone: flex(bone, 90)}),
                 keyframe(400, **{bone: flex(bone, 100)}))
        return Timeline.build([(sign("E", "e"), [c])], SK)

    def speed_at(tl, key, side):
        t = tl.times[key] + side * 1e-4
        return angular_speed(tl.poses_at(np.array([t, t + 1e-5]))[:, IDX[bone]], 1e-5)[0]

    smooth, linear, ease_out = build(None), build("linear"), build("out")
    k = [r.key for r in smooth.keys if r.role == "keyframe"][1]
    assert speed_at(smooth, k, -1) > 0.5
    assert speed_at(ease_out, k, -1) < 0.05  # comes to rest at the key
    seg = linear.times[k - 1], linear.times[k]
    mids = np.linspace(seg[0] + 0.05, seg[1] - 0.05, 5)
    sp = angular_speed(linear.poses_at(np.stack([mids, mids + 1e-5]))[..., IDX[bone], :], 1e-5)[0]
    assert np.allclose(sp, sp[0], rtol=1e-3)  # constant angular speed


# ----------------------------------------------------------------------------- properties
ARM_AND_FINGERS = ["Zada", "Hlava", "PPaze", "PPredlokti", "PZapesti", "PUKazovacekA",
                   "PUKazovacekB", "LPaze", "PPalecA"]
unit_q = st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4).filter(
    lambda v: np.linalg.norm(v) > 0.3).map(lambda v: np.array(v) / np.linalg.norm(v))


@st.composite
def plans(draw):
    items = []
    for i in range(draw(st.integers(1, 3))):
        if draw(st.integers(0, 4)) == 0:
            items.append((pause(draw(st.sampled_from([".", ",", "?"])), i), []))
            continue
        clips = []
        for j in range(draw(st.integers(1, 2))):
            kfs = []
            for _ in range(draw(st.integers(1, 4))):
                bones = draw(st.lists(st.sampled_from(ARM_AND_FINGERS), min_size=1, max_size=3,
                                      unique=True))
                placements = []
                if draw(st.integers(0, 3)) == 0:
                    point = [draw(st.floats(-0.4, 0.4)), draw(st.floats(-0.6, -0.05)),
                             draw(st.floats(0.9, 1.7))]
                    placements.append(place(draw(st.sampled_from("PL")), point,
                                            palm=draw(st.sampled_from([None, (0, -1, 0)])),
                                            fingers=draw(st.sampled_from([None, (0, 0, 1)]))))
                kfs.append(keyframe(draw(st.sampled_from([0, 50, 150, 400])),
                                    draw(st.sampled_from([0, 0, 100])), placements=placements,
                                    **{b: draw(unit_q) for b in bones}))
            clips.append(clip(f"C{i}{j}", *kfs))
        kind = draw(st.sampled_from(["sign", "fingerspelled"]))
        items.append((sign(f"G{i}", f"w{i}", i, kind, [c.name for c in clips]), clips))
    return items


def _expected_keyframe_poses(items):
    """Every keyframe's full pose, walked independently: omitted bones hold within an item,
    bones an item never sets go back to rest when it starts, and in a pause after a sign
    the pose settles part of the way toward the ready pose."""
    pose = READY.copy()
    out = {}
    after_sign = False
    for ii, (item, clips) in enumerate(items):
        if item.kind == "pause":
            if after_sign:
                known = ~np.isnan(pose[:, 0])
                pose[known] = rotation.slerp(pose[known], READY[known], P.pause_settle)
            after_sign = False
            continue
        if any(c.keyframes for c in clips) and item.kind not in ("dropped", "skipped"):
            after_sign = True
        used = {b for c in clips for kf in c.keyframes for b in kf.rotations}
        used |= {f"{p.hand}{b}" for c in clips for kf in c.keyframes for p in kf.placements
                 for b in ("Paze", "Predlokti", "Zapesti")}
        if clips:
            for b in SK.names:
                if b not in used:
                    pose[IDX[b]] = READY[IDX[b]]
        for ci, c in enumerate(clips):
            for ki, kf in enumerate(c.keyframes):
                for b, q in kf.rotations.items():
                    pose[IDX[b]] = q
                for p in kf.placements:  # solved by IK: unknown here, compared elsewhere
                    for b in ("Rameno", "Paze", "Predlokti", "Zapesti"):  # the girdle too
                        pose[IDX[f"{p.hand}{b}"]] = np.nan
                out[(ii, ci, ki)] = pose.copy()
    return out


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(plans(), st.sampled_from([1.0, 1.5]), st.booleans())
def test_timeline_properties(items, speed, left_handed):
    tl = Timeline.build(items, SK, speed=speed, left_handed=left_handed)
    # 1. unit quaternions everywhere
    fine = np.linspace(0, tl.duration, 1500)
    poses = tl.poses_at(fine)
    assert np.allclose(np.linalg.norm(poses, axis=-1), 1.0, atol=1e-12)
    # 2. exactly through every keyframe pose at its time
    expected = _expected_keyframe_poses(items)
    for ref in tl.keys:
        if ref.role == "keyframe":
            got = tl.pose_at(tl.times[ref.key])
            want = expected[(ref.item, ref.clip, ref.keyframe)]
            if left_handed:
                from signtrans.motion.mirror import mirror_poses

                want = mirror_poses(want, SK)
            known = ~np.isnan(want[:, 0])
            assert _same(got[known], want[known], atol=1e-12)
    # 3. no joint faster than the policy's maximum (times the speed factor)
    fps = 400.0
    sampled = tl.sample(fps)
    assert angular_speed(sampled, 1 / fps).max() <= P.max_speed * speed * 1.001
    # 4. angular velocity continuous at every key
    h = 1e-5

    def velocity(a, b):
        return 2 * quat_log(rotation.multiply(rotation.conjugate(a), b)) / h

    for t in tl.times[1:-1]:
        q = tl.poses_at(t + h * np.array([-3.0, -2.0, -1.0, 1.0, 2.0, 3.0]))
        # centred differences at t ∓ 1.5h and t ∓ 2.5h, extrapolated linearly to t: O(h²)
        l1, l2 = velocity(q[1], q[2]), velocity(q[0], q[1])
        r1, r2 = velocity(q[3], q[4]), velocity(q[4], q[5])
        left, right = l1 + 1.5 * (l1 - l2), r1 - 1.5 * (r2 - r1)
        assert np.allclose(left, right, atol=0.01 + 0.01 * np.abs(left).max())
    # 5. rest at both ends
    assert _same(poses[0], READY) and _same(poses[-1], READY)


def test_a_bone_resting_across_a_lengthened_segment_does_not_spin():
    # found by the property test above: the speed limit lengthened a segment to 11.4 s over
    # which the forearm rests at both ends, its side tangent (5 rad/s across a slow chord)
    # grew into three whole turns of the bone, and the soft limits flipped it at 980 rad/s
    # (QuaternionSpline.fit now bounds a resting side across its chord)
    items = [(sign("G0", "w0", 0, "sign", ["C00", "C01"]), [
        clip("C00",
             keyframe(0, Zada=[0.0, 0.0, 0.523902, 0.851779], Hlava=[-0.4765, 0.0, 0.0, 0.879175],
                      PPaze=[0.0, -0.237102, -0.512085, -0.825561]),
             keyframe(0, Zada=[0.906213, -0.376652, 0.192124, 0.0],
                      Hlava=[0.953122, 0.210743, 0.0, 0.217131],
                      placements=[place("P", [-0.035599, -0.33027, 1.681461])]),
             keyframe(0, Zada=[-0.020894, -0.78536, 0.0, -0.618686],
                      Hlava=[-0.158408, 0.779817, 0.486165, -0.361159],
                      PPaze=[0.0, 0.0, -0.832731, -0.553677]),
             keyframe(0, Zada=[-1.0, 0.0, 0.0, 0.0],
                      placements=[place("P", [0.265278, -0.175037, 1.124384])])),
        clip("C01",
             keyframe(0, Zada=[-1.0, 0.0, 0.0, 0.0], PUKazovacekB=[0.0, 0.0, 1.0, 0.0],
                      placements=[place("P", [0.0, -0.6, 0.9])]),
             keyframe(0, Zada=[0.0, 0.0, -1.0, 0.0], Hlava=[0.0, -1.0, 0.0, 0.0],
                      PPaze=[0.0, 1.0, 0.0, 0.0]),
             keyframe(400, PPredlokti=[-0.689677, -0.520054, 0.093737, -0.49508]),
             keyframe(0, PUKazovacekA=[0.0, 0.0, -1.0, 0.0],
                      PPredlokti=[0.38337, 0.616991, 0.279555, -0.627852],
                      PZapesti=[0.0, -1.0, 0.0, 0.0]))])]
    tl = Timeline.build(items, SK)
    fps = 400.0
    assert angular_speed(tl.sample(fps), 1 / fps).max() <= P.max_speed * 1.001


def test_the_speed_limit_holds_for_the_spline_the_fit_returns(monkeypatch):
    # found by the property test above: the limiter checked the quick fit it times with, and
    # the final fit's multi-axis corrections turned the index finger at 29.5 rad/s (limit 24)
    import signtrans.motion.timeline as timeline

    items = [(sign("G0", "w0", 0, "sign", ["C00", "C01"]), [
        clip("C00", keyframe(0)),
        clip("C01", keyframe(0, PUKazovacekA=[0.104175, 0.868122, -0.217031, 0.434061]),
             keyframe(0, PUKazovacekA=[0.0, -0.707107, -0.707107, 0.0]),
             keyframe(0, placements=[place("P", [0.0, -0.5, 1.0])]))])]
    final = []
    fit = timeline._fit_c2

    def recorded(*args, **kwargs):
        out = fit(*args, **kwargs)
        if "first" in kwargs:
            final.append(out)
        return out

    monkeypatch.setattr(timeline, "_fit_c2", recorded)
    tl = Timeline.build(items, SK)
    fps = 2000.0
    assert angular_speed(tl.sample(fps), 1 / fps).max() <= P.max_speed * 1.001
    # the first final fit, the one returned before, is too fast: the case exercises the check
    assert final[0].peak_speeds(400).max() > P.max_speed * 1.02


def test_left_handed_mirrors_every_pose():
    from signtrans.motion.mirror import mirror_poses

    c = clip("M", keyframe(0, PPaze=flex("PPaze", 60, 20, 10), Zada=flex("Zada", 10, 5, 5)),
             keyframe(300, PPredlokti=flex("PPredlokti", 80)))
    right = Timeline.build([(sign("M", "m"), [c])], SK)
    left = Timeline.build([(sign("M", "m"), [c])], SK, left_handed=True)
    assert np.allclose(left.times, right.times)
    t = np.linspace(0, right.duration, 50)
    assert _same(left.poses_at(t), mirror_poses(right.poses_at(t), SK))
    assert left.left_handed and not right.left_handed


def _palm_centres(poses, hand="P"):
    """The placed point of a hand (the palm centre) in each pose."""
    from signtrans.character.kinematics import absolute_transforms, local_rotations
    from signtrans.motion.ik import palm_centre

    abs_t, abs_q, _ = absolute_transforms(SK, SK.translation, local_rotations(SK, poses))
    w = IDX[f"{hand}Zapesti"]
    return abs_t[..., w, :] + rotation.rotate(abs_q[..., w, :], palm_centre(SK, hand))


def test_hand_placement_puts_the_palm_centre_on_the_target():
    target = np.array([-0.1, -0.3, 1.2])
    for palm in ((0, -1, 0), None):
        c = clip("P", keyframe(0, placements=[place("P", target, palm=palm)]))
        tl = Timeline.build([(sign("P", "p"), [c])], SK)
        k = [r.key for r in tl.keys if r.role == "keyframe"][0]
        assert np.linalg.norm(_palm_centres(tl.pose_at(tl.times[k])) - target) < 1e-9
    # with sites given by name
    tl2 = Timeline.build([(sign("P", "p"), [c])], SK, sites={"chest": target})
    assert tl2.duration == pytest.approx(tl.duration)


def _circle_timeline():
    centre = np.array([-0.12, -0.35, 1.15])
    radius = 0.08
    pts = [centre + radius * np.array([np.cos(a), 0.0, np.sin(a)]) for a in np.arange(5) * np.pi / 2]
    c = clip("KRUH", *[keyframe(250, placements=[place("P", p)]) for p in pts])
    return Timeline.build([(sign("KRUH", "kruh"), [c])], SK), centre, radius


def test_four_keyframe_circle_of_the_hand_is_round():
    from signtrans.character.kinematics import joint_positions

    tl, centre, radius = _circle_timeline()
    keys = [r.key for r in tl.keys if r.role == "keyframe"]
    t = np.linspace(tl.times[keys[0]], tl.times[keys[-1]], 400)
    poses = tl.poses_at(t)
    hand = _palm_centres(poses)
    d = hand - centre
    r = np.linalg.norm(d[:, [0, 2]], axis=1)
    assert r.min() > 0.9 * radius and r.max() < 1.1 * radius
    assert np.abs(d[:, 1]).max() < 0.1 * radius  # and in its plane
    # the wrist, a hand's breadth behind, draws a circle too (its own centre and radius)
    wrist = joint_positions(SK, poses)[:, IDX["PZapesti"]]
    dw = wrist - wrist.mean(axis=0)
    normal = np.linalg.svd(dw)[2][2]
    dw -= np.outer(dw @ normal, normal)
    rw = np.linalg.norm(dw, axis=1)
    assert rw.min() > 0.9 * rw.mean() and rw.max() < 1.1 * rw.mean()


def test_via_keys_keep_the_hand_from_sweeping_out_on_long_transitions():
    from signtrans.character.kinematics import joint_positions

    # the fingerspelling place beside the shoulder, fingers up, then back to rest
    c = clip("F", keyframe(0, placements=[place("P", [-0.21, -0.33, 1.48], palm=(0, -1, 0),
                                                 fingers=(0, 0, 1))]))

    def sideways(via):
        # from the hanging rest pose, the longest transition there is
        tl = Timeline.build([(sign("F", "f"), [c])], SK,
                            policy=TransitionPolicy(via_keys=via, ready_pose=False))
        t = np.linspace(0, tl.duration, 800)
        wrist = joint_positions(SK, tl.poses_at(t))[:, IDX["PZapesti"]]
        return -wrist[:, 0].min(), tl  # how far to the avatar's right the wrist gets

    rest_x = -joint_positions(SK, rotation.identity(N))[IDX["PZapesti"], 0]
    with_via, tl = sideways(True)
    without, _ = sideways(False)
    assert [k.role for k in tl.keys].count("via") == 2  # out of rest and back
    assert with_via < without
    assert with_via < max(rest_x, 0.21) + 0.06


def test_repeated_letters_in_a_compound_count_as_letters():
    from signtrans.motion.timeline import _is_letter

    item = PlanItem("ANNA", "compound", (0, 1), "Anna", "Anna", ("A", "N", "N+", "CH+", "HLAVA"))
    assert [_is_letter(item, i, None) for i in range(5)] == [True, True, True, True, False]


def _repeated_placements():
    """A X A X A: the placed sign A three times, each time from the same pose (X uses the
    other hand, and each sign relaxes the bones it does not use)."""
    # far enough from the ready pose (0.3 m) that the transitions into A get via keys
    a = clip("A", keyframe(0, placements=[place("P", (-0.25, -0.35, 1.35), palm=(0, -1, 0))],
                           PUKazovacekA=flex("PUKazovacekA", 30)),
             keyframe(300, placements=[place("P", (-0.2, -0.35, 1.4))]))
    x = clip("X", keyframe(0, LUKazovacekA=flex("LUKazovacekA", 40)),
             keyframe(300, LUKazovacekA=flex("LUKazovacekA", 10)))
    return [(sign("A", "a", 0), [a]), (sign("X", "x", 1), [x]), (sign("A", "a", 2), [a]),
            (sign("X", "x", 3), [x]), (sign("A", "a", 4), [a])]


def test_a_repeated_placement_from_the_same_pose_is_solved_once(monkeypatch):
    # the placement solve (IK, clearance, contact) was most of a long sentence's build and
    # was repeated for every occurrence of a sign; the same inputs give the same pose
    import signtrans.motion.timeline as timeline

    items = _repeated_placements()
    calls = []
    real = timeline._place
    monkeypatch.setattr(timeline, "_place", lambda *a: calls.append(a[2]) or real(*a))
    cached = Timeline.build(items, SK)
    assert len(calls) == 2  # A's two placements, once each
    # the same timeline as solving every occurrence anew
    monkeypatch.setattr(timeline, "_place_once", lambda placed, *a: real(*a))
    fresh = Timeline.build(items, SK)
    assert np.array_equal(cached.key_poses, fresh.key_poses)
    assert np.array_equal(cached.times, fresh.times)


def test_a_repeated_transition_gets_its_via_key_worked_out_once(monkeypatch):
    # the via key of a long transition (IK, routing round the body) was worked out anew for
    # each repeat of the same transition; the same start, end and time give the same key
    import signtrans.motion.timeline as timeline

    items = _repeated_placements()
    calls = []
    real = timeline._add_via
    monkeypatch.setattr(timeline, "_add_via", lambda *a, **k: calls.append(1) or real(*a, **k))
    cached = Timeline.build(items, SK)
    # rest→A, A→X, X→A, A→rest; the second A→X and X→A are repeats
    assert len(calls) == 4
    assert any(r.role == "via" for r in cached.keys)
    monkeypatch.setattr(timeline, "_via_once", lambda routed, b, *a, **k: real(b, *a, **k))
    fresh = Timeline.build(items, SK)
    assert cached.keys == fresh.keys
    assert np.array_equal(cached.key_poses, fresh.key_poses)
    assert np.array_equal(cached.times, fresh.times)


def test_a_memo_carries_solved_placements_and_vias_to_the_next_build(monkeypatch):
    # the pipeline keeps one memo for all its timelines: the next sentence's repeated letters
    # and signs are not solved again, and the timeline is the one a fresh build gives
    import signtrans.motion.timeline as timeline

    items = _repeated_placements()
    fresh = Timeline.build(items, SK)
    memo: dict = {}
    Timeline.build(items, SK, memo=memo)
    places, vias = [], []
    real_place, real_via = timeline._place, timeline._add_via
    monkeypatch.setattr(timeline, "_place", lambda *a: places.append(1) or real_place(*a))
    monkeypatch.setattr(timeline, "_add_via",
                        lambda *a, **k: vias.append(1) or real_via(*a, **k))
    again = Timeline.build(items, SK, memo=memo)
    assert places == [] and vias == []
    assert again.keys == fresh.keys
    assert np.array_equal(again.key_poses, fresh.key_poses)
    assert np.array_equal(again.times, fresh.times)
    # other sites: nothing remembered for the old ones is used
    Timeline.build(items, SK, memo=memo, sites={"chest": np.zeros(3)})
    assert len(places) == 2


def test_a_memo_stays_bounded(monkeypatch):
    import signtrans.motion.timeline as timeline

    monkeypatch.setattr(timeline, "_MEMO_SIZE", 1)
    memo: dict = {}
    items = _repeated_placements()
    Timeline.build(items, SK, memo=memo)
    assert len(memo["placed"]) == 2  # one build's entries
    Timeline.build(items, SK, memo=memo)
    assert len(memo["placed"]) <= 2
