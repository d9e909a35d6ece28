"""Real contact (issue 15 item 3): sites on the skin, <place contact=…>, the bar on the
CPU-skinned avatar."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest
from motion_support import bundled_pipeline, skin_probe

from signtrans.errors import KeyframeError, LexiconError
from signtrans.lexicon.keyframes import format_keyframes, parse_keyframes
from signtrans.lexicon.plan import PlanItem

SURFACE = ("forehead", "eyes", "nose", "mouth", "chin", "cheek", "ear", "neck", "chest",
           "stomach")


pipeline, probe = bundled_pipeline, skin_probe


def _timeline(gloss):
    from signtrans.motion import Timeline

    p = pipeline()
    item = PlanItem(gloss=gloss, kind="sign", span=(0, 1), surface=gloss, lemma=gloss,
                    clips=(gloss,))
    clips = p.lexicon.clips_for(item)
    return Timeline.build([(item, clips)], p.model.skeleton, sites=p.sites), clips


def _contact_keys(gloss):
    tl, clips = _timeline(gloss)
    out = []
    for ref in tl.keys:
        if ref.role != "keyframe":
            continue
        for pl in clips[ref.clip].keyframes[ref.keyframe].placements:
            out.append((pl, tl.key_poses[ref.key]))
    return out


def test_surface_sites_lie_on_the_skin():
    from signtrans.character.sites import site_position

    p = pipeline()
    rest = np.tile([1.0, 0.0, 0.0, 0.0], (len(p.model.skeleton), 1))
    for name in SURFACE:
        site = p.sites[name]
        assert site.normal is not None, name
        point = site_position(site, "P", p.model.skeleton)
        gap = probe().body_distance(point[None], rest)[0]
        assert abs(gap) < 0.008, (name, gap)  # the nearest vertex: within the mesh spacing


# The skin is measured at its vertices, and the top's mesh is sparse on the stomach: its
# site's plane point lay 7.4 mm from the nearest vertex, and DOPORUČIT's palm and
# SPOLEHLIVOST's back of the hand touching it read 1.10 and 1.11 cm off the skin; a midline
# site goes onto its nearest midline vertex when farther than 5 mm (character/sites.py)
def test_midline_sites_lie_on_a_vertex_of_the_skin():
    from signtrans.character.sites import site_position

    p = pipeline()
    rest = np.tile([1.0, 0.0, 0.0, 0.0], (len(p.model.skeleton), 1))
    for name in SURFACE:
        site = p.sites[name]
        if site.side != "mid":
            continue
        point = site_position(site, "P", p.model.skeleton)
        assert probe().body_distance(point[None], rest)[0] <= 0.005, name


# DOBRÝ-DEN: the written palm-back, fingers-up hand cannot put its pad on the chin (the
# wrist would be in the chest, the wrist clamp kept the IK 3.6 cm short): the hand tilts.
# ČLEN's flat hand brushed the chest with the fingers up, 1.08 cm off at the first key; with
# the fingers across the chest 0.87 and 0.69 cm (lexicon/NOTES.md)
@pytest.mark.parametrize("gloss", ["HLAVA", "JÁ", "BABIČKA", "DOBRÝ-DEN", "PRAHA", "ČLEN"])
def test_contact_key_brings_the_part_to_the_surface(gloss):
    keys = [(pl, pose) for pl, pose in _contact_keys(gloss) if pl.contact]
    assert keys, f"{gloss} has no contact key"
    for pl, pose in keys:
        gap = probe().part_gap(pl.hand, pl.contact, pose)
        assert abs(gap) <= 0.01, (gloss, pl.contact, gap)


def test_the_touching_part_follows_the_handshape():
    # an index handshape touches with the index, a flat hand's pad is the middle finger's
    from signtrans.character.kinematics import absolute_transforms, local_rotations
    from signtrans.motion.contact import part_in_hand

    p = pipeline()
    sk = p.model.skeleton
    (pl, pose), = [(a, b) for a, b in _contact_keys("HLAVA") if a.contact]
    abs_t, abs_q, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, pose))
    point, normal = part_in_hand(p.sites.parts, "pad", sk, abs_t, abs_q, "P")
    wrist = sk.index("PZapesti")
    from signtrans import rotation

    world = abs_t[wrist] + rotation.rotate(abs_q[wrist], point)
    index_tip = abs_t[sk.index("PUKazovacekC")]
    middle_tip = abs_t[sk.index("PProstrednicekC")]
    assert np.linalg.norm(world - index_tip) < np.linalg.norm(world - middle_tip)
    assert np.linalg.norm(normal) == pytest.approx(1.0, abs=1e-3)


def test_non_contact_keys_at_a_site_stay_clear():
    for pl, pose in _contact_keys("HLAVA"):
        if pl.contact is None:
            assert probe().hand_distance(pose, pl.hand).min() >= 0.01


# ÚŘAD's brush along the other shoulder ends 4 cm out, over the upper arm, which is not part of
# the body's surface: on its nearest vertex's tangent plane the target hung 1.96 cm (2.17 cm
# at the key) from the skin, and the fist 1.88 cm off it
@pytest.mark.parametrize("offset", [(0.04, -0.03, 0.0), (0.06, 0.0, 0.0), (-0.04, -0.03, 0.0)])
def test_a_contact_slid_past_the_body_surface_stops_at_its_edge(offset):
    from signtrans import rotation
    from signtrans.character.kinematics import absolute_transforms, local_rotations
    from signtrans.motion.contact import SURFACE_SPACING, contact_touch

    p = pipeline()
    sk = p.model.skeleton
    abs_t, abs_q, _ = absolute_transforms(sk, sk.translation,
                                          local_rotations(sk, rotation.identity(len(sk))))
    target, _, _ = contact_touch(p.sites, "shoulder-other", "P", "fist", np.array(offset), sk,
                                 abs_t, abs_q)
    near = p.sites.surface.nearest(target[None], sk, abs_t, abs_q)[0][0]
    assert near <= SURFACE_SPACING + 1e-9


def _touching_keys(gloss):
    """``[(placement, pose)]`` of the entry's keys whose placement names a contact."""
    return [(pl, pose) for pl, pose in _contact_keys(gloss) if pl.contact]


def _assert_touch(keys, *about):
    """Each contacting hand part within 1 cm of its site's surface (the bar)."""
    for pl, pose in keys:
        assert abs(probe().part_gap(pl.hand, pl.contact, pose)) <= 0.01, (*about, pl)


# NÁŠ's flat hand brushing the chest likewise: 1.14 cm -> 0.97 and 0.74 cm
@pytest.mark.slow
@pytest.mark.parametrize("gloss", ["ÚŘAD", "NÁŠ"])
def test_a_brush_to_the_edge_of_the_surface_touches_at_both_keys(gloss):
    keys = _touching_keys(gloss)
    assert len(keys) == 2
    _assert_touch(keys)


# MANŽELKA's C touched the cheek with the front of a fist, the inside of its curve: 2.7 cm off
# with the elbow at 145°; with the fingertips -0.11 and -0.14 cm (lexicon/NOTES.md)
@pytest.mark.slow
def test_the_c_hand_down_the_cheek_touches_with_its_fingertips():
    keys = _touching_keys("MANŽELKA")
    assert [pl.contact for pl, _ in keys] == ["fingertip", "fingertip"]
    _assert_touch(keys)


# KRÁL's K and NEMOCNICE's H on the other shoulder touched with the palm: every tilt left the
# curled ring and little fingers 0.7-4 cm in the body, the touch was lifted 8 mm and stayed
# 1.24 cm off; with the pointing fingers' pads 0.19-0.73 cm (authoring_data.contact_part)
@pytest.mark.slow
@pytest.mark.parametrize("gloss", ["KRÁL", "NEMOCNICE"])
def test_a_half_closed_hand_touches_the_other_shoulder(gloss):
    keys = _touching_keys(gloss)
    assert len(keys) == 2
    _assert_touch(keys, gloss)


# A thumb or thenar 1 cm in the neck had the touch lifted its whole 8 mm, and MENSTRUACE's
# thumb hung 1.005 cm off it; the stomach site 7.4 mm from its nearest vertex left
# DOPORUČIT's palm 1.10 cm off (clearance._lower, the site onto a vertex). A lowering that
# let the rest of the hand sink took MENSTRUACE's K 0.1 -> 1.4 cm into the neck: the rest
# of these hands stays under the 0.5 cm bar (0.28 and 0.27 cm in)
@pytest.mark.slow
@pytest.mark.parametrize("gloss", ["MENSTRUACE", "DOPORUČIT"])
def test_a_lowered_touch_keeps_the_rest_of_the_hand_out(gloss):
    keys = _touching_keys(gloss)
    _assert_touch(keys, gloss)
    d = probe().depths(np.stack([pose for _, pose in keys]))
    assert d.body.max() <= 0.005, (gloss, d.body.max())


# The imported U hands at the neck and flat hands on the stomach touched with a part the rest
# of the hand could not follow: MODŘINA's thumb under the jaw with the fingers up (second key
# 1.13 cm off, the rest of the hand 1.50 cm in the chin), ZODPOVĚDNÝ's palms with the U's
# thumb folded on them (the left hand's rest 2.07 cm in the stomach), SPOLEHLIVOST's back of
# a palm-forward hand, which no arm turns flat onto the stomach (the rest 3.4 cm in). They now
# touch with the U's fingertips and pads and the flat hand's edge (lexicon/NOTES.md): every
# touch within 1 cm and no hand more than 0.5 cm in at any key
@pytest.mark.slow
@pytest.mark.parametrize("gloss", ["MODŘINA", "ZODPOVĚDNÝ", "SPOLEHLIVOST"])
def test_the_hand_rests_on_the_skin_at_the_touch(gloss):
    assert _touching_keys(gloss), gloss
    _assert_touch(_touching_keys(gloss), gloss)
    d = probe().depths(np.stack([pose for _, pose in _contact_keys(gloss)]))
    assert d.body.max() <= 0.005, (gloss, d.body.max())


# ČÍNSKÝ's provisional thumb beside the eyes never came near them, and the slanted-eye sign is
# avoided by Deaf communities as offensive; it now plays SignPuddle's 'Čína': the index across
# the chest, rubbing it, then to the right and down (lexicon/NOTES.md)
@pytest.mark.slow
def test_the_chinese_index_traces_the_chest():
    keys = _touching_keys("ČÍNSKÝ")
    assert [(pl.location, pl.contact) for pl, _ in keys] == [("chest", "pad")] * 3
    _assert_touch(keys)


# ROZHOVOR's provisional index hands touched the mouth with their edges 6-10 cm beside it
# (1.8 cm off, the other hand 1.25 cm in the cheek, the forearms crossed before the eyes); it
# is now made in front of the chin, without contact, and stays clear (lexicon/NOTES.md)
@pytest.mark.slow
def test_the_conversation_is_made_in_front_of_the_chin():
    keys = _contact_keys("ROZHOVOR")
    assert keys and not any(pl.contact for pl, _ in keys)
    for pl, pose in keys:
        assert probe().hand_distance(pose, pl.hand).min() >= 0.01, pl


# The fist, the back and the palm of the provisional forms on the signing hand's own shoulder
# never reached it (ENERGIE 1.3-4.2 cm, PŘEDTÍM 7.5, PŮVODNĚ 4.8, BÝVALÝ 3.5, SÍLA 1.8, each
# with the elbow at its 145° limit: the wrist cannot come nearer the shoulder joint than
# 17.4 cm, a fist's front is at most 9.2 cm from the wrist and the site 5.2 cm from the joint).
# ENERGIE now takes ENERGETICKÝ's SignWriting form (the fist at the other shoulder); the past
# signs are made beside the shoulder like SignWriting's MINULOST, and SÍLA in front of it
# (lexicon/NOTES.md): every key that touches touches, every other stays clear.
@pytest.mark.parametrize("gloss", ["ENERGIE", "PŘEDTÍM", "PŮVODNĚ", "BÝVALÝ", "SÍLA"])
def test_the_shoulder_signs_touch_within_a_centimetre_or_stay_clear(gloss):
    for pl, pose in _contact_keys(gloss):
        if pl.contact:
            assert abs(probe().part_gap(pl.hand, pl.contact, pose)) <= 0.01, (gloss, pl)
        elif pl.location in ("shoulder", "shoulder-other"):
            assert probe().hand_distance(pose, pl.hand).min() >= 0.01, (gloss, pl)


@cache
def _lexicon_keys():
    """``[(gloss, [(placement, pose)])]`` of every sign entry of the lexicon: the builds are
    most of the lexicon-wide tests' cost (10+ minutes on 2 cores), so they share them."""
    p = pipeline()
    return [(gloss, _contact_keys(gloss)) for gloss, entry in p.lexicon.entries.items()
            if entry.kind == "sign"]


# The bar over the whole lexicon: 12 keys failed at first, the last MODŘINA's thumb at
# the neck 1.13 cm off (docs/motion.md). 10+ minutes on 2 cores.
@pytest.mark.slow
def test_every_contact_key_of_the_lexicon_touches():
    bad = []
    for gloss, keys in _lexicon_keys():
        for pl, pose in keys:
            if pl.contact:
                gap = probe().part_gap(pl.hand, pl.contact, pose)
                if abs(gap) > 0.01:
                    bad.append((gloss, pl.contact, round(gap, 4)))
    assert not bad


# The bar's other half: a hand placed at a body site without a contact stays at least 1 cm
# clear of the body at that key, every vertex of its skin. Six signs failed: the hands moved
# apart after their placement came back toward the chest (OBYVATEL's right thumb 0.05 cm
# inside it, ŽIVOT 0.29, BYDLET 0.58, ARMÁDA 0.67, ZIMA 0.76, MILOVAT 0.77 cm); the move
# apart now keeps each hand as clear as it was (clearance.separate_hands). Shares the
# builds of the test above (alone it costs as much).
@pytest.mark.slow
def test_every_key_placed_at_the_body_without_contact_stays_a_centimetre_clear():
    bad = []
    for gloss, keys in _lexicon_keys():
        for pl, pose in keys:
            if pl.contact or pl.location is None:
                continue
            gap = float(probe().hand_distance(pose, pl.hand).min())
            if gap < 0.01:
                bad.append((gloss, pl.hand, pl.location, round(gap, 4)))
    assert not bad


def _place(attrs):
    return (f'<keyframes><keyframe time="300"><place hand="P" {attrs}/></keyframe>'
            "</keyframes>").encode()


def test_place_contact_reads_and_writes_back():
    clip = parse_keyframes(_place('location="chin" contact="pad" offset="0.01 0 0"'),
                           "signs/X.xml")
    assert clip.keyframes[0].placements[0].contact == "pad"
    again = parse_keyframes(format_keyframes(clip), "signs/X.xml")
    assert again.keyframes[0].placements[0].contact == "pad"


@pytest.mark.parametrize("attrs, message", [
    ('location="chin" contact="elbow"', "contact='elbow' is not one of"),
    ('location="neutral" contact="palm"', "needs a location on the body"),
    ('offset="0 -0.3 1.2" contact="palm"', "needs a location on the body"),
])
def test_place_contact_refuses_what_cannot_touch(attrs, message):
    with pytest.raises((KeyframeError, LexiconError), match=message):
        parse_keyframes(_place(attrs), "signs/X.xml")


# the lift and the tilt toward the normal left these hands in the body: ÚŘAD's fist at the
# other shoulder 2.7 cm, ŽENA's fingers beside the ear 1.5 cm, the heel of BRITSKÝ's hand
# under the chin at the end of its brush 2.1 cm (the arm cannot follow a tilt the wrist's
# limits forbid); another turn about the touching part takes them out
@pytest.mark.parametrize("gloss", ["ÚŘAD", "ŽENA", "BRITSKÝ"])
def test_the_rest_of_a_touching_hand_stays_out_of_the_body(gloss):
    tl, clips = _timeline(gloss)
    keys = [r for r in tl.keys if r.role == "keyframe"]
    first = clips[keys[0].clip].keyframes[0].placements[0]
    assert first.contact
    assert abs(probe().part_gap(first.hand, first.contact, tl.key_poses[keys[0].key])) <= 0.01
    d = probe().depths(np.stack([tl.key_poses[r.key] for r in keys]))
    assert d.body[:, 0].max() <= 0.005


# The elbow above the shoulder with the hand below the head (the joint-limit bar, 25 fps), at
# or beside a key the touches' solves placed: SYN 1.64 cm (the turn search took a turn that
# pointed the flat hand's fingers back at the face, the elbow 1.95 cm above at the key),
# INFORMACE 0.30 (the settle raised the fist's elbow under the held swivel, 0.59 at the key),
# AGREGACE's left hand 0.55 (moved apart from the right one, 0.79 at the key). Held at the
# shoulder (ik._within_shoulder, clearance._search_turn's bound), and every touch within 1 cm
@pytest.mark.parametrize("gloss", ["SYN", "INFORMACE", "AGREGACE"])
def test_the_touches_keep_the_elbow_at_the_shoulder(gloss):
    from signtrans.motion import posture

    p = pipeline()
    item = PlanItem(gloss=gloss, kind="sign", span=(0, 1), surface=gloss.lower(),
                    lemma=gloss.lower(), clips=(gloss,))
    poses = p.timeline([item]).sample(25)
    sk = p.model.skeleton
    assert [str(v) for hand in "PL" for v in posture.violations(posture.arm_angles(
        sk, poses, hand))] == [], gloss
    _assert_touch(_touching_keys(gloss), gloss)
