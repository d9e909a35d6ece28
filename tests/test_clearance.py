"""No passing through (issue 15 item 4): hands outside the head, neck, torso and each other,
measured on the CPU-skinned avatar."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest
from motion_support import bundled_pipeline, skin_probe

FPS = 25.0
CORPUS = Path(__file__).parent / "data" / "corpus" / "cs_pud-ud-test.conllu"


pipeline, probe = bundled_pipeline, skin_probe


def _depths(text):
    p = pipeline()
    poses = p.timeline(p.plan(text)).sample(FPS)
    d = probe().depths(poses)
    return np.maximum(d.body.max(axis=1), d.hands)


def test_rising_from_rest_into_a_chin_sign_stays_out_of_the_body():
    # was 3.0 cm into the chin and chest at 0.6 s, then 1.6 cm while DOBRÝ-DEN's pad could
    # not reach the chin (the hand hung 3.6 cm short, its fingers in the chin)
    worst = _depths("Dobrý den, jmenuji se Kateřina.")
    assert worst.max() <= 0.01


def test_two_fists_of_zima_do_not_pass_into_each_other():
    # ZIMA's fists were placed 1.3 cm into each other at their keys
    from signtrans.lexicon.plan import PlanItem
    from signtrans.motion import Timeline

    p = pipeline()
    item = PlanItem(gloss="ZIMA", kind="sign", span=(0, 1), surface="zima", lemma="zima",
                    clips=("ZIMA",))
    tl = Timeline.build([(item, p.lexicon.clips_for(item))], p.model.skeleton, sites=p.sites)
    keys = [tl.key_poses[r.key] for r in tl.keys if r.role == "keyframe"]
    d = probe().depths(np.stack(keys))
    assert d.hands.max() < 0.0  # apart at every key
    assert d.body.max() < -0.005  # and clear of the chest


def test_hand_points_come_from_the_skin_in_the_pose():
    from signtrans import rotation
    from signtrans.character.kinematics import absolute_transforms, local_rotations
    from signtrans.motion.clearance import body_gap

    p = pipeline()
    sk = p.model.skeleton
    rest = rotation.identity(len(sk))
    abs_t, abs_q, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, rest))
    gap, normal, point = body_gap(p.sites, sk, abs_t, abs_q, "P")
    # the hanging hand is beside the thigh, below the torso: clear, and the probe agrees
    assert gap > 0.0
    assert probe().hand_distance(rest, "P").min() > 0.0
    assert normal is not None and point is not None


def _pud(n):
    out = []
    for line in CORPUS.read_text(encoding="utf-8").splitlines():
        if line.startswith("# text = "):
            out.append(line[9:])
            if len(out) == n:
                break
    return out


# The bar is met (measured over all 50 with the hand at rest over a touch before it lands:
# 25 of 21,439 frames, 0.12 %, more than 0.5 cm in; deepest 0.91 cm, in sentences 16, 19 and
# 22; with the contact changes of the same session, 31 of 21,446, 0.14 %, deepest 0.91 cm; with
# the lowered lift and the stomach site on a vertex, 28 of 21,439, 0.13 %, deepest 0.912 cm). The 50 timelines and their skinning take about 10 minutes of CPU: marked `bars`, which
# `make check` runs in a second pytest beside the rest (on the other core) and `make test-bars`
# alone.
@pytest.mark.slow
@pytest.mark.bars
def test_penetration_bar_over_fifty_pud_sentences():
    frames = over = 0
    deepest = 0.0
    for text in _pud(50):
        worst = _depths(text)
        frames += len(worst)
        over += int((worst > 0.005).sum())
        deepest = max(deepest, float(worst.max()))
    assert over <= 0.005 * frames, (over, frames)
    assert deepest <= 0.01, deepest


# A touch's lowered lift changes the way to the next key, which the check at the key does
# not see: lowered wherever the part was 7 mm off, ÚŘAD's fist on the other shoulder went
# 1.68 cm into the body between its keys (PUD sentence 17, 0-based) and PREZIDENT's brush
# across the forehead, its via lowered, 1.06 cm (13): only a part more than 1 cm off is
# lowered, never a brush's via (clearance._lower; now 0.41 and 0.85 cm)
@pytest.mark.slow
@pytest.mark.parametrize("sentence", [13, 17])
def test_a_lowered_touch_keeps_the_way_between_keys_out(sentence):
    assert _depths(_pud(sentence + 1)[sentence]).max() <= 0.01


def _key_poses(gloss):
    from signtrans.lexicon.plan import PlanItem
    from signtrans.motion import Timeline

    p = pipeline()
    item = PlanItem(gloss=gloss, kind="sign", span=(0, 1), surface=gloss, lemma=gloss,
                    clips=(gloss,))
    tl = Timeline.build([(item, p.lexicon.clips_for(item))], p.model.skeleton, sites=p.sites)
    return [tl.key_poses[r.key] for r in tl.keys if r.role == "keyframe"]


def test_via_keys_route_with_the_sites_the_build_was_given():
    # the via keys once took the sites from a context variable that the hand placements
    # set: a build without sites (and so without placements) routed its via keys round the
    # body surface of an earlier build on the same avatar
    import contextvars

    from signtrans.lexicon.keyframes import Clip, Keyframe
    from signtrans.lexicon.plan import PlanItem
    from signtrans.motion import Timeline

    p = pipeline()
    sk = p.model.skeleton
    # two solved key poses as plain rotations, no placements
    poses = [_key_poses(g)[0] for g in ("AUTO", "BRIGÁDA")]
    clip = Clip("X", tuple(Keyframe(0.4, dict(zip(sk.names, pose, strict=True))) for pose in poses),
                resolved=True)
    item = PlanItem(gloss="X", kind="sign", span=(0, 1), surface="x", lemma="x", clips=("X",))

    def build(sites):
        return Timeline.build([(item, [clip])], sk, sites=sites).key_poses

    fresh = contextvars.Context().run(build, None)
    routed = build(p.sites)
    after = build(None)
    assert routed.shape != fresh.shape or not np.allclose(routed, fresh)
    assert after.shape == fresh.shape and np.allclose(after, fresh)


def _sign_timeline(gloss):
    from signtrans.lexicon.plan import PlanItem
    from signtrans.motion import Timeline

    p = pipeline()
    item = PlanItem(gloss=gloss, kind="sign", span=(0, 1), surface=gloss, lemma=gloss,
                    clips=(gloss,))
    return Timeline.build([(item, p.lexicon.clips_for(item))], p.model.skeleton,
                          sites=p.sites)


def test_a_thumb_on_the_chest_keeps_the_rest_of_the_hand_out():
    # PRAHA's C hand touched the chest with its thumb tip while the thumb's base sank
    # 1.7 cm into it: the hand now tilts about the tip until the rest is out
    tl = _sign_timeline("PRAHA")
    keys = np.stack([tl.key_poses[r.key] for r in tl.keys if r.role == "keyframe"])
    assert probe().depths(keys).body[:, 0].max() <= 0.005


def test_a_brush_between_two_contact_keys_stays_on_the_skin():
    # PRAHA brushes the thumb 9 cm down the chest: the spline through the two keys alone
    # cut 3.1 cm under the skin; via keys on the skin keep it there
    tl = _sign_timeline("PRAHA")
    first, last = (float(tl.times[r.key]) for r in tl.keys if r.role == "keyframe")
    roles = [r.role for r in tl.keys if first < tl.times[r.key] < last]
    assert roles and set(roles) == {"via"}
    d = probe().depths(tl.poses_at(np.linspace(first, last, 30)))
    assert d.body[:, 0].max() <= 0.006


def test_batched_body_gaps_agree_with_one_pose_at_a_time():
    from signtrans.motion.clearance import _forward, body_gap, body_gaps

    p = pipeline()
    sk = p.model.skeleton
    poses = np.stack(_key_poses("PRAHA") + _key_poses("DOBRÝ-DEN"))
    skip = {"thumb", "PalecC"}
    batched = body_gaps(p.sites, sk, poses, "P", skip=skip)
    one = [body_gap(p.sites, sk, *_forward(sk, pose), "P", skip)[0] for pose in poses]
    assert np.allclose(batched, one, atol=1e-9)


# Two hands placed near each other without a contact are moved apart after their placement:
# along a curved chest, the wrist's rotation kept, that brought hands placed 1.5 cm clear back
# into it (OBYVATEL's thumbs 0.05 cm inside the chest, MILOVAT's 0.77 cm from it, against the
# issue's 1 cm for keys without contact); the move apart keeps each hand as clear as it was
@pytest.mark.parametrize("gloss", ["OBYVATEL", "MILOVAT"])
def test_hands_moved_apart_stay_clear_of_the_chest(gloss):
    tl = _sign_timeline(gloss)
    keys = [tl.key_poses[r.key] for r in tl.keys if r.role == "keyframe"]
    for pose in keys:
        for hand in "PL":
            assert probe().hand_distance(pose, hand).min() >= 0.01, (gloss, hand)


@pytest.mark.slow
def test_fists_shaking_in_front_of_the_chest_stay_out_of_it():
    # ZIMA after PRAHA: the keys are clear of the chest and so is the joint-space path, but
    # the spline arriving with the transition's speed went 1.4 cm into it before a via key
    # in the middle of each movement held it out
    worst = _depths("Zítra bude pršet a v Praze bude zima.")
    assert worst.max() <= 0.01


def test_policie_then_rici_stays_out_of_the_face():
    # the swivel's sensitivity: POLICIE's C hand at the other shoulder (palm back) is a
    # touch whose tilt and turn searches start from an arm twisted 90°; a weight on the
    # upper arm's twist, or a bound on it inside those searches, changed POLICIE's key and
    # the move into ŘÍCI's thumb at the mouth went 2.23-2.34 cm into the face (0.69 before;
    # ik._within_twist, motion/contact.py's tilt search)
    assert _depths("Policie řekla.").max() <= 0.01


def test_the_approach_to_a_touch_does_not_overshoot_into_the_head():
    # HLAVA's index comes to the forehead from in front of it: the spline arriving at the
    # contact key went 0.8 cm into the forehead (1.6 cm in "Jedu do Jihlavy.") before a via
    # key halfway, clear of the head, held the approach out
    tl = _sign_timeline("HLAVA")
    times = [float(tl.times[r.key]) for r in tl.keys if r.role == "keyframe"]
    d = probe().depths(tl.poses_at(np.linspace(times[0], times[-1], 40)))
    assert d.body[:, 0].max() <= 0.005


def test_hands_in_each_other_read_as_a_negative_gap():
    # the nearest-pair distance of the two hands' skin samples never went below 0, so a
    # transition whose halfway pose had the hands 0.7 cm in each other got no via key
    from signtrans.motion.clearance import _forward, hands_gap
    from signtrans.motion.ik import palm_centre, solve_arm

    p = pipeline()
    sk = p.model.skeleton
    pose = _key_poses("ZIMA")[0].copy()
    # both fists' palm centres 2 cm apart, side by side: the knuckles overlap
    abs_t, _ = _forward(sk, pose)
    centre = 0.5 * (abs_t[sk.index("PZapesti")] + abs_t[sk.index("LZapesti")])
    for hand, dx in (("P", -0.01), ("L", 0.01)):
        solution = solve_arm(sk, pose, hand, centre + [dx, -0.05, 0.0],
                             hand_point=palm_centre(sk, hand))
        for bone, q in solution.rotations.items():
            pose[sk.index(bone)] = q
    depth = float(probe().depths(pose[None]).hands[0])
    assert depth > 0.005  # the probe that measures the bar sees them in each other
    gap, direction = hands_gap(p.sites, sk, *_forward(sk, pose))
    assert gap < -0.5 * depth
    assert direction is not None and abs(np.linalg.norm(direction) - 1.0) < 1e-9


def test_hands_do_not_pass_into_each_other_on_the_way_back_to_rest():
    # from ZIMA's last key back to the ready pose the fists passed 0.7 cm into each other:
    # the move is short (no via for its length) and its halfway pose was not seen as hands
    # in each other
    tl = _sign_timeline("ZIMA")
    last = max(float(tl.times[r.key]) for r in tl.keys if r.role == "keyframe")
    d = probe().depths(tl.poses_at(np.linspace(last, float(tl.times[-1]), 25)))
    assert d.hands.max() <= 0.0


def test_a_hand_moving_across_does_not_pass_through_the_resting_hand():
    # REPUBLIKA's G hand moves 20 cm across in front of the body past the other hand, resting
    # in the ready pose: the hands are 3.5 and 8.3 cm apart at its keys, but the joint-space
    # path between them took the moving hand 0.7 cm into the resting one (PUD sentence 4)
    p = pipeline()
    plan = p.plan("Osud republiky.")
    tl = p.timeline(plan)
    k = next(i for i, item in enumerate(plan) if item.gloss == "REPUBLIKA")
    first, last = (float(tl.times[r.key]) for r in tl.keys
                   if r.role == "keyframe" and r.item == k)
    d = probe().depths(tl.poses_at(np.linspace(first, last, 25)))
    assert d.hands.max() <= 0.0


def test_a_pause_after_a_touch_lifts_off_the_body_instead_of_drifting_into_it():
    # ŽENA's palm is on the ear when the comma's pause starts; the pause settled a quarter of
    # the way to the ready pose in joint space with no clearance check: the hand drifted 4 cm
    # into the head on the way and was 2.4 cm in at the pause's key (PUD sentence 24)
    p = pipeline()
    plan = p.plan("Žena, poté.")
    tl = p.timeline(plan)
    comma = next(i for i, item in enumerate(plan) if item.gloss == ",")
    hold = max(r.key for r in tl.keys if r.role == "hold" and plan[r.item].gloss == "ŽENA")
    pause = next(r.key for r in tl.keys if r.role == "pause" and r.item == comma)
    d = probe().depths(tl.poses_at(np.linspace(tl.times[hold], tl.times[pause], 20)))
    depth = d.body[:, 0]
    # no deeper than the touch it leaves (whatever that is), and clear of the head at the key
    assert depth.max() <= max(depth[0], 0.005) + 0.003
    assert depth[-1] < 0.0


def test_the_way_between_two_clear_keys_stays_out_of_the_head():
    # from ŽENA's pause beside the ear to the next sign's halfway key, both keys clear of the
    # head, the joint-space way between them swept the hand 2.3 cm through the cheek: the
    # way between the keys of a move is checked as the keys are
    p = pipeline()
    plan = p.plan("Žena, poté.")
    tl = p.timeline(plan)
    comma = next(i for i, item in enumerate(plan) if item.gloss == ",")
    pause = next(r.key for r in tl.keys if r.role == "pause" and r.item == comma)
    nxt = next(r.key for r in tl.keys if r.role == "keyframe" and r.item > comma)
    d = probe().depths(tl.poses_at(np.linspace(tl.times[pause], tl.times[nxt], 30)))
    assert d.body[:, 0].max() <= 0.005


def _depths_per_move(text, step=0.01):
    """``[(from role, to role, deepest (m))]`` for each move between two keyframe, pause or
    rest keys of ``text``'s timeline, sampled every ``step`` seconds."""
    p = pipeline()
    tl = p.timeline(p.plan(text))
    t = np.arange(0.0, float(tl.times[-1]), step)
    d = probe().depths(tl.poses_at(t))
    worst = np.maximum(d.body.max(axis=1), d.hands)
    ends = [(float(tl.times[r.key]), r.role) for r in tl.keys
            if r.role in ("keyframe", "pause", "rest")]
    out = []
    for (a, ra), (z, rz) in zip(ends, ends[1:], strict=False):
        inside = (t >= a) & (t <= z)
        if inside.any():
            out.append((ra, rz, float(worst[inside].max())))
    return out


def test_zena_comes_onto_the_ear_and_leaves_it_after_a_pause_round_the_cheek():
    # PUD sentence 25's ŽENA after a fingerspelled word: its transition is laid down in 0.15 s
    # and lasts 0.42 s once slowed to the speed limits; judged by the 0.15 s it got no lift
    # key onto the ear nor a key between its halfway key and the ear (3.0 cm through the
    # cheek), and leaving the ear after the comma's pause the key in the cheek was a tenth of
    # the way on, too near the pause key, so none went in (3.3 cm)
    moves = _depths_per_move("Ý žen, poté")
    roles = [(a, z) for a, z, _ in moves]
    onto = moves[roles.index(("keyframe", "pause")) - 1]
    leaving = moves[roles.index(("pause", "keyframe"))]
    assert leaving[2] <= 0.005, leaving
    # the way in still grazes the cheek by 1.1 cm between two clearance keys 0.08 s apart
    # (no room for a third): the bar's 1 cm is not met there yet
    assert onto[2] <= 0.012, onto


@pytest.mark.parametrize("text", ["Svou dceru.", "Dcera."])
def test_coming_down_onto_dceras_cheek_touch_stays_out_of_the_cheek(text):
    # DCERA's pad came onto the cheek from under its skin, 2.4 cm deep 30 ms before the touch
    # (after SVŮJ's hold, and from rest): the spline went through the lift key over the touch
    # at speed and rounded the corner from the way in to the normal beside the touch. At 100
    # fps, as the peak lasts a few frames; the touch itself presses 0.3 cm in
    p = pipeline()
    tl = p.timeline(p.plan(text))
    d = probe().depths(tl.poses_at(np.arange(0.0, tl.duration, 0.01)))
    assert np.maximum(d.body.max(axis=1), d.hands).max() <= 0.005


@cache
def _two_handed_pipeline():
    from signtrans.pipeline import Pipeline, TranslateOptions

    return Pipeline(options=TranslateOptions(alphabet="two-handed"))


def _two_handed_letter(gloss):
    """The timeline of the two-handed letter ``gloss`` spelled alone, its keyframe keys'
    poses and the same keys as recorded (the clip's rotations written onto the key, the
    elbow at the soft range's onset as the timeline puts it, before the hands are moved)."""
    from signtrans.lexicon.plan import PlanItem
    from signtrans.motion.limits import into_flexion_onset

    p = _two_handed_pipeline()
    assert p.lexicon.letters[gloss].path.parent.name == "letters-two-handed"
    item = PlanItem(gloss=gloss, kind="fingerspelled", span=(0, 1), surface=gloss.lower(),
                    lemma=gloss.lower(), clips=(gloss,))
    clips = p.lexicon.clips_for(item)
    tl = p.timeline([item])
    sk = p.model.skeleton
    refs = [r for r in tl.keys if r.role == "keyframe"]
    keys = np.stack([tl.key_poses[r.key] for r in refs])
    recorded = keys.copy()
    for j, r in enumerate(refs):
        for bone, q in clips[r.clip].keyframes[r.keyframe].rotations.items():
            recorded[j, sk.index(bone)] = np.asarray(q) / np.linalg.norm(q)
        recorded[j] = into_flexion_onset(sk, recorded[j], "PL")
    return tl, keys, recorded


# The two-handed letters are recorded poses, and since the elbow's onset change
# (limits.into_flexion_onset) their hands were in each other on the skinned mesh at the keys
# and between them: H 0.82 cm, N 1.36, Y 1.37, W 1.29, Q 1.24, X 0.79 (letters alone,
# 25 fps). clearance.unpress_hands turns each arm about its shoulder until they only touch.
# Not yet met, measured: Q, R and X still pass 1.31, 0.70 and 0.60 cm into each other
# between keys at which they are apart (the spline between the letter's
# close keys, not a key; Q was 1.24 cm before). Y's last key and N's third read 1.36 and
# 1.37 cm in where fingers lie in the other hand's cupped palm: Y's nearest skin of the two
# hands is 2.72 cm apart, and N's hands moved 1 cm apart still read 1.36 cm in, 2 cm apart
# 1.88 cm clear (the inside test, under the other hand's tangent planes within 1.5 cm,
# reads a cup as deep inside).
_HANDS_STILL_IN = {"N": 0.0137, "Q": 0.0131, "R": 0.0070, "X": 0.0060, "Y": 0.0137}


@pytest.mark.slow
@pytest.mark.parametrize("gloss", [
    pytest.param(g, marks=pytest.mark.xfail(strict=True, reason=(
        f"{g}'s hands read {_HANDS_STILL_IN[g] * 100:.2f} cm in each other (above; "
        "docs/motion.md)"))) if g in _HANDS_STILL_IN else g
    for g in ("A B C Č CH D Ď E F G H I J K L M N Ň O P Q R Ř S Š T Ť U V W X Y Z Ž").split()])
def test_two_handed_letters_hands_touch_and_do_not_pass_into_each_other(gloss):
    tl, keys, recorded = _two_handed_letter(gloss)
    d = probe().depths(tl.sample(FPS))
    assert d.hands.max() <= 0.005  # at every frame at most 0.5 cm in each other
    # where the recording puts the hands together (within 1 cm, or in each other), they
    # still touch, within 1 cm, and are at most 0.5 cm in each other at the key
    before = probe().depths(recorded).hands
    after = probe().depths(keys).hands
    together = before >= -0.01
    assert (after[together] >= -0.01).all(), (before, after)
    assert (after <= 0.005).all(), after
