"""Arm posture: joint angles, the shoulder girdle, the batch IK, and the anatomical bars.

The bars (issue 15, item 1): at every frame of every lexicon entry, letter and sentence no arm
joint is outside its limit in reference/anatomy.md (wrist flexion/extension 75/70, deviation
+20/-30, pronation 80 each way, elbow 0-145), and the elbow is never above the shoulder unless
the hand is above the head (:func:`signtrans.motion.posture.violations`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from motion_support import synthetic_skeleton

from signtrans import rotation
from signtrans.character.anatomy import anatomical_rotation, to_angles
from signtrans.character.kinematics import joint_positions
from signtrans.motion import posture
from signtrans.motion.ik import palm_centre, solve_arm, solve_arms

ROOT = Path(__file__).resolve().parents[1]
SK = synthetic_skeleton()
N = len(SK)
IDX = {name: i for i, name in enumerate(SK.names)}
FPS = 25


def _apply(solution, pose=None):
    pose = rotation.identity(N) if pose is None else pose.copy()
    for bone, q in solution.rotations.items():
        pose[IDX[bone]] = q
    return pose


@pytest.mark.parametrize("bone", ["PZapesti", "LZapesti", "PPredlokti", "LPaze"])
def test_angles_round_trip_and_agree_with_the_euler_angles_for_moderate_bends(bone):
    rng = np.random.default_rng(1)
    for flex, spread, twist in rng.uniform([-60, -25, -40], [60, 25, 40], (40, 3)):
        q = posture._from_angles(bone, flex, spread, twist)
        got = posture.anatomical_angles(bone, q)
        assert np.allclose(got, (flex, spread, twist), atol=1e-9)
        # the anatomical senses are those of character.anatomy (scipy's Euler angles): a pure
        # flexion, a pure spread and a pure twist agree exactly
    for angles in ((40.0, 0, 0), (0, 15.0, 0), (0, 0, 50.0), (130.0, 0, 0)):
        q = anatomical_rotation(bone, *angles)
        assert np.allclose(posture.anatomical_angles(bone, q), angles, atol=1e-9)
        if angles[0] < 90:
            assert np.allclose(to_angles(bone, q), angles, atol=1e-9)


def test_a_wrist_bent_past_90_degrees_measures_as_bent_not_wrapped():
    q = anatomical_rotation("PZapesti", 156.0)
    flex, spread, _ = posture.anatomical_angles("PZapesti", q)
    assert flex == pytest.approx(156.0) and abs(spread) < 1e-9
    clamped, changed = posture.limit_wrist("P", q)
    assert changed
    assert posture.anatomical_angles("PZapesti", clamped)[0] == pytest.approx(posture.WRIST_FLEX)


def test_the_girdle_rises_about_one_degree_for_two_of_the_arm(anna):
    sk = anna
    rest = rotation.identity(len(sk))
    shoulder = joint_positions(sk, rest)[sk.index("PPaze")]
    low = solve_arm(sk, rest, "P", shoulder + [0.0, -0.15, -0.4])
    _, elevation_low, _ = posture.anatomical_angles("PRameno", low.rotations["PRameno"])
    assert abs(elevation_low) < 1e-6  # below 30° of arm elevation the girdle stays
    mid = solve_arm(sk, rest, "P", shoulder + [-0.2, 0.0, -0.2])  # 45° up, sideways
    _, elevation_mid, _ = posture.anatomical_angles("PRameno", mid.rotations["PRameno"])
    assert elevation_mid == pytest.approx(0.5 * (45.0 - posture.GIRDLE_ONSET), abs=1.5)
    high = solve_arm(sk, rest, "P", shoulder + [0.0, -0.3, 0.3])
    protraction, elevation, _ = posture.anatomical_angles("PRameno", high.rotations["PRameno"])
    # the wrist's target is 135° up from hanging: 0.5 × (135 − 30), capped at 25°
    assert elevation == pytest.approx(posture.GIRDLE_MAX, abs=0.5)
    assert protraction > 10.0  # forward: it protracts too
    pose = rest.copy()
    for bone, q in high.rotations.items():
        pose[sk.index(bone)] = q
    raised = joint_positions(sk, pose)[sk.index("PPaze")]
    assert raised[2] > shoulder[2] + 0.03 and raised[1] < shoulder[1] - 0.03  # up, forward


def test_a_hand_above_the_forehead_draws_the_girdle_back_fully_without_a_contact(anna):
    # KRÁLÍK's hands before the top of the head (palm forward, fingers up): at the rhythm's
    # protraction the elbow stood 2.8 cm above the shoulder, and no share of it cleared the
    # elbow by ik.ELBOW_CLEARANCE, so the girdle kept it all (the full count: KRÁLÍK 2.5 cm
    # between keys). full_draw_back (hands placed without a contact) draws it back as far as
    # brings the elbow to the shoulder or below
    sk = anna
    rest = rotation.identity(len(sk))
    shoulder = joint_positions(sk, rest)[sk.index("PPaze")]
    target = shoulder + [0.043, -0.228, 0.361]
    heights = {}
    for full in (False, True):
        sol = solve_arm(sk, rest, "P", target, palm=np.array([0.0, -1.0, 0.0]),
                        fingers=np.array([0.0, 0.0, 1.0]), hand_point=palm_centre(sk, "P"),
                        full_draw_back=full)
        assert sol.reachable
        pose = rest.copy()
        for bone, q in sol.rotations.items():
            pose[sk.index(bone)] = q
        heights[full] = posture.arm_angles(sk, pose[None], "P").elbow_height[0]
        heights[full, "protraction"] = posture.anatomical_angles(
            "PRameno", sol.rotations["PRameno"])[0]
    assert heights[False] > 0.02  # main's girdle: the rhythm's own protraction
    assert heights[True] <= 0.0 and heights[True, "protraction"] < heights[False, "protraction"]


def test_solve_arms_is_solve_arm_for_each_row_and_both_arms():
    rng = np.random.default_rng(3)
    n = 24
    hands = ["P", "L"] * (n // 2)
    targets = rng.uniform([-0.3, -0.45, 1.0], [0.3, -0.2, 1.5], (n, 3))
    palm = np.tile([0.0, -1.0, 0.0], (n, 1))
    palm[::3] = np.nan  # rows without a palm direction
    fingers = np.tile([0.0, 0.0, 1.0], (n, 1))
    fingers[1::3] = np.nan
    centre = palm_centre(SK, "P")
    batch = solve_arms(SK, rotation.identity(N), hands, targets, palm=palm, fingers=fingers,
                       hand_point=centre)
    poses = batch.apply(rotation.identity(N))
    for i in range(n):
        one = solve_arm(SK, rotation.identity(N), hands[i], targets[i],
                        palm=None if np.isnan(palm[i, 0]) else palm[i],
                        fingers=None if np.isnan(fingers[i, 0]) else fingers[i],
                        hand_point=centre)
        assert one.reachable == batch.reachable[i]
        assert np.allclose(_apply(one), poses[i], atol=1e-9)
        assert np.allclose(one.point, batch.point[i], atol=1e-9)


def test_a_wrist_kept_from_the_pose_is_brought_within_its_limits():
    pose = rotation.identity(N)
    pose[IDX["PZapesti"]] = posture._from_angles("PZapesti", -150.0, 40.0, 0.0)
    sol = solve_arm(SK, pose, "P", np.array([-0.15, -0.3, 1.2]))
    flex, spread, _ = posture.anatomical_angles("PZapesti", sol.rotations["PZapesti"])
    limit = posture.WRIST_EXTEND - posture.SOLVE_MARGIN
    assert flex == pytest.approx(-limit) and spread == pytest.approx(20.0 - posture.SOLVE_MARGIN)


# ------------------------------------------------------------------ the bundled lexicon


@pytest.fixture(scope="module")
def anna():
    cfg = ROOT / "models" / "anna" / "anna.cfg"
    if not cfg.exists():
        pytest.skip("the bundled avatar models/anna is not there")
    from signtrans.character.cal3d import load_model

    return load_model(cfg).skeleton


@pytest.fixture(scope="module")
def pipeline():
    if not (ROOT / "models" / "anna" / "anna.cfg").exists():
        pytest.skip("the bundled avatar models/anna is not there")
    from signtrans.pipeline import Pipeline

    return Pipeline()


def _violations(pipeline, items) -> list[str]:
    tl = pipeline.timeline(items)
    poses = tl.sample(FPS)
    sk = pipeline.model.skeleton
    return [str(v) for hand in "PL" for v in posture.violations(posture.arm_angles(sk, poses,
                                                                                   hand))]


def _entry_items(pipeline, gloss: str):
    from signtrans.lexicon.plan import PlanItem

    entry = pipeline.lexicon.entries[gloss]
    kind = {"letter": "fingerspelled", "compound": "compound"}.get(entry.kind, "sign")
    return [PlanItem(gloss=gloss, kind=kind, span=(0, 1), surface=gloss.lower(),
                     lemma=gloss.lower(), clips=(gloss,))]


@pytest.mark.parametrize("gloss", ["Ř", "Č", "Š", "Ž", "DOBRÝ-DEN", "ZIMA", "DOKÁZAT"])
def test_the_issues_signs_and_letters_stay_within_the_joint_limits(pipeline, gloss):
    # before: Ř bent the hand ~156° against the forearm (117° ulnar in "Kateřina"); DOKÁZAT's
    # clearance vias held the left elbow 11.5° off its hinge (the slerp), 11.4° between keys
    assert _violations(pipeline, _entry_items(pipeline, gloss)) == []


def test_a_pause_settles_with_the_elbow_on_its_hinge(pipeline):
    # the comma's settle toward the ready pose is a joint-space slerp: after POKOJ (PUD
    # sentence 22) it held the right elbow 15.7° off its hinge (limit 10), keys both sides on it
    text = ("Policie uvedla, že zabila Andre Price III tím, že mu přitiskla obličej do matrace "
            "v obývacím pokoji, načež se pokusila udělat totéž své dceři Angel.")
    tl = pipeline.timeline(pipeline.plan(text))
    kp = tl.key_poses
    sk = pipeline.model.skeleton
    pauses = [r.key for r in tl.keys if r.role == "pause"]
    assert pauses
    for hand in "PL":
        spread = posture.arm_angles(sk, kp[pauses], hand).elbow_spread
        assert np.abs(spread).max() <= posture.ELBOW_OFF_HINGE - posture.SOLVE_MARGIN + 1e-6
    assert _violations(pipeline, pipeline.plan(text)) == []


@pytest.mark.parametrize("gloss", ["D", "P", "G", "M", "N", "Ď", "Ň", "X"])
def test_the_two_handed_letters_keep_the_elbow_on_its_hinge(pipeline, gloss):
    # the clearance's lift keys into and out of these letters routed the hand that touches
    # the body and left the other arm on the joint-space slerp, its flexion and twist both
    # changing: off its hinge at the key, 18.2° (D), 15.0 (P), 14.0 (G) ... 11.4 (X) against
    # 10° between keys; the keys now go back onto the hinge (limits.onto_hinge)
    from signtrans.lexicon import Lexicon

    two = Lexicon.load(pipeline.lexicon_dir).with_alphabet("two-handed")
    original = pipeline._lexicon
    pipeline._lexicon = two
    try:
        item = _entry_items(pipeline, gloss)
        assert [v for v in _violations(pipeline, item) if "off its hinge" in v] == []
    finally:
        pipeline._lexicon = original


def test_a_recorded_elbow_swivels_below_the_shoulder_with_the_hand_kept(anna):
    # recorded.lower_elbows: the arm turned about its shoulder-wrist line, so the wrist stays
    # put, and the wrist turned back, so the hand keeps its orientation; only the elbow's
    # place on its circle moves (the two-handed T's elbow stood 2.0 cm above the shoulder)
    from signtrans.character.kinematics import absolute_transforms, local_rotations
    from signtrans.motion import recorded

    sk = anna
    rest = rotation.identity(len(sk))
    shoulder = joint_positions(sk, rest)[sk.index("PPaze")]
    sol = solve_arm(sk, rest, "P", shoulder + [0.03, -0.17, 0.05], girdle=False)
    low = _apply_to(sk, sol, rest)
    assert recorded.lower_elbows(sk, low) is low  # 18.5 cm below: left as it is

    def forward(pose):
        t, q, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, pose[None]))
        return t[0], q[0]

    s, w = sk.index("PPaze"), sk.index("PZapesti")
    t0, q0 = forward(low)
    axis = (t0[w] - t0[s]) / np.linalg.norm(t0[w] - t0[s])
    # the same hand with the elbow swung up and out: 4.5 cm above the shoulder
    high = recorded._swivelled(low, q0, s, w, rotation.from_axis_angle(axis, np.radians(-70)))
    assert posture.arm_angles(sk, high[None], "P").elbow_height[0] > 0.04
    out = recorded.lower_elbows(sk, high)
    after = posture.arm_angles(sk, out[None], "P")
    assert after.elbow_height[0] == pytest.approx(-recorded.ELBOW_CLEARANCE, abs=1e-9)
    th, qh = forward(high)
    t1, q1 = forward(out)
    assert np.allclose(t1[w], th[w], atol=1e-9)  # the wrist where it was
    assert abs(float(np.dot(q1[w], qh[w]))) == pytest.approx(1.0, abs=1e-8)  # the hand too
    assert np.allclose(out[sk.index("PPredlokti")], high[sk.index("PPredlokti")])


def _apply_to(sk, solution, pose):
    out = pose.copy()
    for bone, q in solution.rotations.items():
        out[sk.index(bone)] = q
    return out


@pytest.mark.parametrize("gloss", ["T", "K", "A"])
def test_the_two_handed_letters_keep_the_elbow_below_the_shoulder(pipeline, gloss):
    # the recordings hold the right elbow 20-22 cm below the shoulder (T, K at the hold); the
    # importer's IK, with the hands 17-19 cm before the shoulder and the elbow at 145°, turned
    # it out at the shoulder's height, and the girdle the transition leaves raised took it
    # above: T 2.00 cm, K 0.27 cm (A's key 0.2 cm below). recorded.lower_elbows swivels such
    # keys 1 cm below, the hands kept: T 0.13 cm below at most, K 0.33, A 0.80
    from signtrans.lexicon import Lexicon

    two = Lexicon.load(pipeline.lexicon_dir).with_alphabet("two-handed")
    original = pipeline._lexicon
    pipeline._lexicon = two
    try:
        assert _violations(pipeline, _entry_items(pipeline, gloss)) == []
    finally:
        pipeline._lexicon = original


@pytest.mark.parametrize("gloss", ["HLAVA", "JIHLAVA"])
def test_hlava_keeps_its_elbow_below_the_shoulder(pipeline, gloss):
    # HLAVA's index pointed straight across the forehead (fingers in), which only a forearm
    # held level reaches: the elbow stood 2.0 cm above the shoulder (8.2 cm before the
    # posture work, a salute for 1.2 s). Tilted 30° up, the index still touches (pad -0.1 cm)
    # and the elbow stays below the shoulder, the face uncovered (lexicon/NOTES.md). HLAVA's
    # vias by the forehead once re-solved the forearm's twist (60° from the keys' and back in
    # 0.17 s): the elbow went 21.6° off its hinge and to 145.7° between the keys; they keep
    # the hand's turn.
    assert _violations(pipeline, _entry_items(pipeline, gloss)) == []
    if gloss == "HLAVA":
        item = _entry_items(pipeline, gloss)[0]
        touch = pipeline.lexicon.clips_for(item)[0].keyframes[1].placements[0]
        assert touch.contact == "pad" and touch.fingers[2] > 0.4  # the index tilted up


@pytest.mark.parametrize("gloss", ["MY"])
def test_pointing_at_the_own_chest_keeps_the_upper_arm_within_its_rotation(pipeline, gloss):
    # MY's index pointed straight back at the chest, which turned the upper arm 75.6° inward
    # at the touching key, past 70°; pointing back from the signing side (fingers -0.4 0.9 0)
    # the fingertip still touches and the arm stays within every limit (JÁ, written the same
    # way, held its index upright before the touch: it keeps its form, lexicon/NOTES.md)
    assert _violations(pipeline, _entry_items(pipeline, gloss)) == []


@pytest.mark.parametrize("gloss", ["JÁ", "BRNO", "NÁŠ"])
def test_a_hand_turned_across_the_chest_keeps_the_upper_arm_within_its_rotation(pipeline,
                                                                                 gloss):
    # the swivel's cost weighs the upper arm's twist like the wrist's, so the hand turned
    # across the body chose it at the balance (JÁ 70.2° at the choice), and the passes that
    # settle the hand point took it past the limit: JÁ 73.3°, BRNO 73.0, NÁŠ 71.4 (limit 70).
    # The IK now holds the twist 2° inside by the swivel once the hand point has settled
    # (ik._within_twist): 68.0, 69.96, 68.2; the touches stay within 1 cm (test_contact)
    found = _violations(pipeline, _entry_items(pipeline, gloss))
    assert found == []
    poses = pipeline.timeline(_entry_items(pipeline, gloss)).sample(FPS)
    rot = posture.arm_angles(pipeline.model.skeleton, poses, "P").shoulder_rotation
    assert rot.max() <= posture.SHOULDER_INTERNAL  # within, not only within the bar's 0.5°


def test_pud_sentence_16_keeps_the_upper_arm_within_its_rotation(pipeline):
    # the 17th sentence of the PUD corpus (index 16) turned the right upper arm 70.9° inward
    # at pose 112 (limit 70); 68.8° with the twist's bound (ik._within_twist)
    corpus = ROOT / "tests" / "data" / "corpus" / "cs_pud-ud-test.conllu"
    texts = [line[len("# text = "):] for line in corpus.read_text(encoding="utf-8").splitlines()
             if line.startswith("# text = ")]
    assert _violations(pipeline, pipeline.plan(texts[16])) == []


@pytest.mark.parametrize("gloss", ["AHOJ", "UČIT", "HLEDAT", "POLITIKA", "MUŽ", "CÍSAŘ"])
def test_a_hand_before_the_face_keeps_the_elbow_below_the_shoulder(pipeline, gloss):
    # the girdle's protraction brought the shoulder under the hand, and the elbow rose above
    # the shoulder: AHOJ 1.4 cm, UČIT 1.3, HLEDAT 1.2. The IK draws the shoulder back where
    # the elbow at its chosen swivel is less than 1 cm below it (ik.ELBOW_CLEARANCE), as far
    # as brings it there, and keeps that girdle while the passes settle the hand point.
    # POLITIKA, MUŽ, CÍSAŘ: drawn back by the elbow's lowest point instead (posture5), their
    # elbows rose 4.8, 2.3 and 0.5 cm above the shoulder after the forehead touch
    assert _violations(pipeline, _entry_items(pipeline, gloss)) == []


@pytest.mark.parametrize("gloss", ["KRÁLÍK", "DĚDEČEK"])
def test_hands_by_the_head_without_a_contact_keep_the_elbow_below_the_shoulder(pipeline,
                                                                              gloss):
    # no share of the girdle's protraction cleared the elbow by 1 cm, so the girdle kept the
    # rhythm's own and the elbow stood above the shoulder: KRÁLÍK 2.5 cm (both hands before the
    # top of the head), DĚDEČEK 0.4 (the hand moving off the forehead); such hands, placed
    # without a contact, now draw the girdle back as far as brings the elbow down
    # (ik.solve_arms' full_draw_back). DĚDEČEK's elbow then bends to 145.9° between keys (the
    # spline's overshoot, the soft ranges' part), so its elbow alone is asserted here
    found = _violations(pipeline, _entry_items(pipeline, gloss))
    assert [v for v in found if "above the shoulder" in v] == []
    if gloss == "KRÁLÍK":
        assert found == []


def test_hledat_keeps_its_fist_on_the_eye_with_the_girdle_drawn_back(pipeline):
    # with the girdle drawn back at HLEDAT's last key, the clearance's turn search took a turn
    # whose solve the arm could not follow (it missed by 5 cm) and the fist ended 3.65 cm off
    # the skin (contact bar: 1 cm); a search that moves the touching part is now undone
    # where the hand without it is no farther beyond the bars (clearance.clear_placement)
    from test_contact import _contact_keys, probe

    gaps = [probe().part_gap(pl.hand, pl.contact, pose)
            for pl, pose in _contact_keys("HLEDAT") if pl.contact]
    assert len(gaps) == 4 and max(abs(g) for g in gaps) <= 0.01, gaps


@pytest.mark.parametrize("gloss, alphabet", [("Ň", None), ("A", "two-handed")])
def test_the_shoulders_rise_leaves_the_elbow_below_the_shoulder(pipeline, gloss, alphabet):
    # the non-manual rise of the shoulders (hands working high) turns the clavicle, and an
    # elbow out to the side rises faster than the shoulder joint: Ň's elbow came 0.2 cm above
    # the shoulder, the two-handed A's 0.3, though without the rise both stay below; the
    # rise is now capped by the room the elbow has (nonmanual._HandSampler._rise_room)
    from signtrans.lexicon import Lexicon

    original = pipeline._lexicon
    if alphabet is not None:
        pipeline._lexicon = Lexicon.load(pipeline.lexicon_dir).with_alphabet(alphabet)
    try:
        assert _violations(pipeline, _entry_items(pipeline, gloss)) == []
    finally:
        pipeline._lexicon = original


def test_zena_grasps_the_earlobe_with_the_arm_within_its_limits(pipeline):
    # the import read ŽENA as the palm flat on the ear with the fingers forward: the wrist
    # then lay behind the ear, the elbow crossed in front of the chest (the upper arm twisted
    # 107° inward, the elbow 4.8 cm above the shoulder), and no swivel of the arm reaches the
    # ear with the elbow below the shoulder. The SignWriting's contact is a grasp (S208): the
    # thumb and index hold the earlobe, the hand below it, the elbow low
    assert _violations(pipeline, _entry_items(pipeline, "ŽENA")) == []
    item = _entry_items(pipeline, "ŽENA")[0]
    place = pipeline.lexicon.clips_for(item)[0].keyframes[0].placements[0]
    assert place.contact == "thumb" and place.location == "ear"


def test_registr_at_the_ear_keeps_the_arm_within_its_limits(pipeline):
    # as imported, REGISTR put the bent hand's palm on the ear with the fingers pointing up and
    # out, then the G hand pointing straight out below it: the upper arm twisted 126° inward,
    # the elbow rose 2.9 cm above the shoulder and the arm went 70° behind the trunk, the hand
    # crossing the face. The bent fingers now touch the ear, and the G hand points 45° up
    assert _violations(pipeline, _entry_items(pipeline, "REGISTR")) == []


@pytest.mark.parametrize("gloss", ["PREZIDENT", "MANŽEL", "ŠTERNBERK", "CÍSAŘ", "ZNÁT",
                                   "VĚDĚT", "MYSLET", "VLÁDA", "NESLYŠET"])
def test_hands_by_the_head_keep_the_arm_within_its_limits_and_touch(pipeline, gloss):
    # a C or flat hand lying across the forehead, or an upright index touching it with the
    # thumb, needed a level forearm: the elbow stood above the shoulder by 17.2 (PREZIDENT,
    # which also twisted the upper arm 110.8° outward, limit 90°), 15.0 (MANŽEL), 15.7
    # (CÍSAŘ), 3.8 (ZNÁT), 3.3 (VĚDĚT), 5.6 (MYSLET) and 5.1 cm (VLÁDA); ŠTERNBERK's C on the
    # ear with the palm back swung the arm 89.1° behind the trunk (limit 60°) and twisted it
    # 171.9° inward. Fingers tilted up on the side of the forehead, and ŠTERNBERK's C beside
    # the temple with the palm toward the head, keep the elbow low and still touch within the
    # 1 cm bar. NESLYŠET's imported circle went 7.8 cm behind the cheek toward the ear: the
    # upper arm twisted 107.4° inward (limit 70°), the forearm across the face, the elbow
    # 4.6 cm above the shoulder; drawn in front of the touch it stays within (lexicon/NOTES.md)
    from motion_support import skin_probe

    items = _entry_items(pipeline, gloss)
    assert _violations(pipeline, items) == []
    tl = pipeline.timeline(items)
    clips = pipeline.lexicon.clips_for(items[0])
    touching = [(pl, tl.key_poses[ref.key]) for ref in tl.keys if ref.role == "keyframe"
                for pl in clips[ref.clip].keyframes[ref.keyframe].placements if pl.contact]
    assert touching
    for pl, pose in touching:
        assert abs(skin_probe().part_gap(pl.hand, pl.contact, pose)) <= 0.01, (gloss, pl)


# Issue 15's joint-limit bar, on the full count: each of the 717 entries alone, the 34
# two-handed letters, the first 50 PUD sentences (837 items, 25 fps). It broke on 75 items at
# the start of wave 2's ninth session, 49 at the tenth, 24 at the eleventh, 8 at the twelfth
# (the elbow above the shoulder: SYN 1.6 cm, DĚLITELNOST 1.2, AGREGACE, CHLAPEC 0.5,
# INFORMACE 0.3, VYPADAT 0.2, the two-handed T 2.0 and K 0.3), none since (docs/motion.md,
# Arm posture). About 20 minutes of one core: a bars test, beside the rest in `make check`.
@pytest.mark.slow
@pytest.mark.bars
def test_every_entry_letter_and_50_sentences_stay_within_the_joint_limits(pipeline):
    from signtrans.lexicon import Lexicon
    from signtrans.lexicon.lexicon import ALPHABETS

    bad = {}
    for gloss in pipeline.lexicon.entries:
        found = _violations(pipeline, _entry_items(pipeline, gloss))
        if found:
            bad[gloss] = found
    two = Lexicon.load(pipeline.lexicon_dir).with_alphabet("two-handed")
    assert "two-handed" in ALPHABETS
    original = pipeline._lexicon
    pipeline._lexicon = two
    try:
        for gloss, entry in two.entries.items():
            if entry.kind == "letter":
                found = _violations(pipeline, _entry_items(pipeline, gloss))
                if found:
                    bad[f"two-handed {gloss}"] = found
    finally:
        pipeline._lexicon = original
    corpus = ROOT / "tests" / "data" / "corpus" / "cs_pud-ud-test.conllu"
    texts = [line[len("# text = "):] for line in corpus.read_text(encoding="utf-8").splitlines()
             if line.startswith("# text = ")][:50]
    for text in texts:
        found = _violations(pipeline, pipeline.plan(text))
        if found:
            bad[text[:40]] = found
    assert not bad, "\n".join(f"{k}: {v}" for k, v in list(bad.items())[:20])
