"""The joint-frame contract, proved by forward kinematics on the bundled avatar.

Each test poses one joint by anatomical angles (``anatomical_rotation``) and checks where the
joints end up (``kinematics.joint_positions``): positive flexion flexes, positive spread
abducts, positive twist rotates inward, and the same angles on L and P give mirror images.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signtrans import rotation
from signtrans.character.anatomy import (
    AXIS_SIGNS,
    anatomical_rotation,
    axis_signs,
    mirror_rotation,
    to_angles,
)
from signtrans.character.bones import FINGERS, HELPER_BONES, POSE_BONES, mirror_name, side_of
from signtrans.character.kinematics import absolute_transforms, joint_positions, local_rotations
from signtrans.paths import default_model_cfg

MIRROR = np.array([-1.0, 1.0, 1.0])


@cache
def skeleton():
    from signtrans.character.cal3d import read_cfg, read_skeleton

    return read_skeleton(read_cfg(default_model_cfg()).skeleton)


def joints(pose):
    sk = skeleton()
    j = joint_positions(sk, pose)
    return {n: j[i] for i, n in enumerate(sk.names)}


def frames(pose):
    """Bone name → (3, 3) absolute frame, columns X, Y, Z."""
    sk = skeleton()
    _, q, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, pose))
    m = rotation.to_matrix(q)
    return {n: m[i] for i, n in enumerate(sk.names)}


def tip(bone, pose, length):
    """The point ``length`` metres along a bone's Y from its joint."""
    return joints(pose)[bone] + frames(pose)[bone][:, 1] * length


def unit(v):
    return np.asarray(v, float) / np.linalg.norm(v)


# --------------------------------------------------------------------------- the rest frames


def test_every_bone_is_signed_and_every_bone_exists():
    base = {b[1:] if side_of(b) else b for b in POSE_BONES + HELPER_BONES}
    for b in base:
        signed = b in AXIS_SIGNS or (b[-1] in "ABC" and b[:-1] in AXIS_SIGNS)
        assert signed, b
    assert set(skeleton().names) == set(POSE_BONES + HELPER_BONES)


def test_rest_frames_follow_the_rule():
    """Y runs to the child joint, frames are right-handed, the left is the mirrored right."""
    sk = skeleton()
    f = frames({})
    j = joints({})
    for i, name in enumerate(sk.names):
        m = f[name]
        assert np.allclose(m.T @ m, np.eye(3), atol=1e-8)
        assert np.linalg.det(m) == pytest.approx(1.0, abs=1e-8)
        for c in sk.children[i]:
            child = sk.names[c]
            if child[-1:] in "ABC" and child[:-1].endswith(tuple(FINGERS)) and name.endswith(
                    "Zapesti"):
                continue  # fingers start beside the wrist's axis, not on it
            if name in ("Hlava", "Zada") and child != {"Hlava": "Celist", "Zada": "Krk"}[name]:
                continue  # side branches (face, shoulders) leave the trunk sideways
            if name == "Hlava":
                continue
            d = j[child] - j[name]
            assert np.allclose(unit(d), m[:, 1], atol=1e-7), (name, child)
        if side_of(name) == "L":
            r = f[mirror_name(name)]
            expect = np.diag(MIRROR) @ r @ np.diag([-1.0, 1.0, 1.0])
            assert np.allclose(m, expect, atol=1e-8), name
            assert np.allclose(j[name], MIRROR * j[mirror_name(name)], atol=1e-9)
        elif side_of(name) is None:
            assert np.allclose(m[:, 0], [1.0, 0.0, 0.0], atol=1e-8), name  # self-mirror


def test_rest_pose_palms_face_the_thighs_and_thumbs_point_forward():
    f = frames({})
    j = joints({})
    for s, medial in (("P", 1.0), ("L", -1.0)):
        palm = f[f"{s}Zapesti"][:, 2]
        assert np.allclose(palm, [medial, 0.0, 0.0], atol=1e-9)
        assert np.allclose(f[f"{s}Zapesti"][:, 1], [0.0, 0.0, -1.0], atol=1e-9)  # hanging
        thumb_tip = tip(f"{s}PalecC", {}, 0.02)
        assert thumb_tip[1] < j[f"{s}UKazovacekA"][1] - 0.01  # in front of the index
        for finger in ("UKazovacek", "Prostrednicek", "Prstenicek", "Malicek"):
            for k in "ABC":  # straight and together: parallel to the hand
                assert np.allclose(f[f"{s}{finger}{k}"], f[f"{s}Zapesti"], atol=1e-9)


def test_identity_pose_is_the_rest_pose():
    sk = skeleton()
    j = joint_positions(sk, {})
    j2 = joint_positions(sk, {n: rotation.IDENTITY for n in sk.names})
    assert np.allclose(j, j2, atol=1e-12)
    # arms hang: elbow and wrist straight below the shoulder
    r = joints({})
    for s in "LP":
        assert np.allclose(r[f"{s}Predlokti"][:2], r[f"{s}Paze"][:2], atol=1e-9)
        assert np.allclose(r[f"{s}Zapesti"][:2], r[f"{s}Paze"][:2], atol=1e-9)


# --------------------------------------------------------------------------- arm


def test_shoulder_spread_raises_the_arm_sideways_to_horizontal():
    for s, outward in (("P", -1.0), ("L", 1.0)):
        pose = {f"{s}Paze": anatomical_rotation(f"{s}Paze", spread=90)}
        j = joints(pose)
        arm = j[f"{s}Predlokti"] - j[f"{s}Paze"]
        assert np.allclose(unit(arm), [outward, 0.0, 0.0], atol=1e-9)


def test_shoulder_flexion_swings_the_arm_forward():
    pose = {"PPaze": anatomical_rotation("PPaze", flex=90)}
    j = joints(pose)
    assert np.allclose(unit(j["PPredlokti"] - j["PPaze"]), [0.0, -1.0, 0.0], atol=1e-9)


def test_elbow_flexion_brings_the_forearm_forward():
    for s in "LP":
        pose = {f"{s}Predlokti": anatomical_rotation(f"{s}Predlokti", flex=90)}
        j = joints(pose)
        assert np.allclose(unit(j[f"{s}Zapesti"] - j[f"{s}Predlokti"]), [0.0, -1.0, 0.0],
                           atol=1e-9)


def test_upper_arm_twist_is_internal_rotation():
    """With the elbow bent 90°, internal rotation swings the forearm across the belly."""
    for s, medial in (("P", 1.0), ("L", -1.0)):
        base = {f"{s}Predlokti": anatomical_rotation(f"{s}Predlokti", flex=90)}
        pose = dict(base, **{f"{s}Paze": anatomical_rotation(f"{s}Paze", twist=45)})
        move = joints(pose)[f"{s}Zapesti"] - joints(base)[f"{s}Zapesti"]
        assert medial * move[0] > 0.1


def test_forearm_twist_is_pronation():
    """Arm hanging, palm toward the thigh: pronation turns the palm backward."""
    for s in "LP":
        pose = {f"{s}Predlokti": anatomical_rotation(f"{s}Predlokti", twist=90)}
        palm = frames(pose)[f"{s}Zapesti"][:, 2]  # Z = out of the palm
        assert np.allclose(palm, [0.0, 1.0, 0.0], atol=1e-9)
        pose = {f"{s}Zapesti": anatomical_rotation(f"{s}Zapesti", twist=90)}
        assert np.allclose(frames(pose)[f"{s}Zapesti"][:, 2], [0.0, 1.0, 0.0], atol=1e-9)


def test_wrist_flexion_and_radial_deviation():
    for s, palmward in (("P", 1.0), ("L", -1.0)):
        rest = tip(f"{s}Zapesti", {}, 0.1)
        flexed = tip(f"{s}Zapesti", {f"{s}Zapesti": anatomical_rotation(f"{s}Zapesti", flex=60)},
                     0.1)
        assert palmward * (flexed - rest)[0] > 0.05  # toward the palm (the thigh)
        radial = tip(f"{s}Zapesti",
                     {f"{s}Zapesti": anatomical_rotation(f"{s}Zapesti", spread=20)}, 0.1)
        assert (radial - rest)[1] < -0.03  # toward the thumb, which points forward


def test_shoulder_girdle_spread_is_a_shrug_and_flexion_protraction():
    rest = joints({})["PPaze"]
    up = joints({"PRameno": anatomical_rotation("PRameno", spread=15)})["PPaze"]
    assert up[2] - rest[2] > 0.03
    fwd = joints({"PRameno": anatomical_rotation("PRameno", flex=15)})["PPaze"]
    assert fwd[1] - rest[1] < -0.03


# --------------------------------------------------------------------------- hand


FOUR = ("UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")


def test_finger_flexion_curls_toward_the_palm():
    for s, palmward in (("P", 1.0), ("L", -1.0)):
        for f in FOUR:
            bones = [f"{s}{f}{j}" for j in "ABC"]
            pose = {b: anatomical_rotation(b, flex=90) for b in bones}
            rest_tip = tip(bones[2], {}, 0.018)
            bent = tip(bones[2], pose, 0.018)
            knuckle = joints({})[bones[0]]
            # three right angles bring the tip back over the palm, toward the wrist
            assert palmward * (bent - knuckle)[0] > 0.01, (s, f)
            assert bent[2] > knuckle[2] - 0.01 > rest_tip[2]
            # each joint alone already moves the tip palmward
            for b in bones:
                one = tip(bones[2], {b: anatomical_rotation(b, flex=30)}, 0.018)
                assert palmward * (one - rest_tip)[0] > 0.003, b


def test_thumb_flexion_crosses_toward_the_palm_and_little_finger():
    for s, palmward in (("P", 1.0), ("L", -1.0)):
        bones = [f"{s}Palec{j}" for j in "ABC"]
        pose = {bones[0]: anatomical_rotation(bones[0], flex=20),
                bones[1]: anatomical_rotation(bones[1], flex=45),
                bones[2]: anatomical_rotation(bones[2], flex=45)}
        rest = tip(bones[2], {}, 0.02)
        bent = tip(bones[2], pose, 0.02)
        assert (bent - rest)[1] > 0.02  # toward the little finger (back, +y)
        assert palmward * (bent - rest)[0] > 0.0  # and in front of the palm
        # palmar abduction lifts the thumb out of the palm plane
        abducted = tip(bones[2], {bones[0]: anatomical_rotation(bones[0], spread=40)}, 0.02)
        assert palmward * (abducted - rest)[0] > 0.02


def test_finger_spread_moves_away_from_the_middle_finger():
    for s in "LP":
        for f, toward_thumb in (("UKazovacek", True), ("Prostrednicek", True),
                                ("Prstenicek", False), ("Malicek", False)):
            a = f"{s}{f}A"
            rest = tip(f"{s}{f}C", {}, 0.018)
            spread = tip(f"{s}{f}C", {a: anatomical_rotation(a, spread=15)}, 0.018)
            # the thumb side of the hanging hand is forward (−y)
            assert ((spread - rest)[1] < -0.01) == toward_thumb, (s, f)
            assert abs((spread - rest)[1]) > 0.01


# --------------------------------------------------------------------------- trunk and face


def test_trunk_and_head_flex_forward_bend_and_turn_left():
    for bone in ("Panev", "Zada", "Krk", "Hlava"):
        # the crown: 15 cm up the head bone
        rest = tip("Hlava", {}, 0.15)
        f = tip("Hlava", {bone: anatomical_rotation(bone, flex=20)}, 0.15)
        assert f[1] - rest[1] < -0.04, bone  # forward
        side = tip("Hlava", {bone: anatomical_rotation(bone, spread=20)}, 0.15)
        assert side[0] - rest[0] > 0.04, bone  # toward the avatar's left
    nose = frames({"Hlava": anatomical_rotation("Hlava", twist=30)})["Celist"][:, 1]
    assert nose[0] > 0.3  # the face turns to the avatar's left


def test_face_bones_open_close_and_raise():
    chin = joints({})["Celist"] + frames({})["Celist"][:, 1] * 0.1
    opened = joints({})["Celist"] + frames(
        {"Celist": anatomical_rotation("Celist", flex=15)})["Celist"][:, 1] * 0.1
    assert opened[2] < chin[2] - 0.01
    for s in "LP":
        lid = tip(f"{s}Vicko", {f"{s}Vicko": anatomical_rotation(f"{s}Vicko", flex=40)}, 0.012)
        assert lid[2] < tip(f"{s}Vicko", {}, 0.012)[2] - 0.005  # the lid comes down
        brow = tip(f"{s}Oboci", {f"{s}Oboci": anatomical_rotation(f"{s}Oboci", flex=10)}, 0.05)
        assert brow[2] > tip(f"{s}Oboci", {}, 0.05)[2] + 0.005  # the brow rises


# --------------------------------------------------------------------------- mirror symmetry

SIDED = [b for b in POSE_BONES + HELPER_BONES if side_of(b) == "P"]
angle = st.floats(-120.0, 120.0, allow_nan=False)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(SIDED), angle, angle, angle), min_size=1, max_size=8),
       st.tuples(angle, angle, angle))
def test_same_angles_on_both_sides_give_mirror_images(items, trunk):
    pose = {"Zada": anatomical_rotation("Zada", 0.0, 0.0, 0.0)}
    for bone, f, s, t in items:
        pose[bone] = anatomical_rotation(bone, f, s, t)
        pose[mirror_name(bone)] = anatomical_rotation(mirror_name(bone), f, s, t)
    j = joints(pose)
    for name, p in j.items():
        assert np.allclose(MIRROR * p, j[mirror_name(name)], atol=1e-9), name
    # and the mirror map turns a one-sided pose into its mirror image, midline included
    one = {b: anatomical_rotation(b, f, s, t) for b, f, s, t in items}
    one["Zada"] = anatomical_rotation("Zada", *trunk)
    mirrored = {mirror_name(b): mirror_rotation(q) for b, q in one.items()}
    a, b = joints(one), joints(mirrored)
    for name, p in a.items():
        assert np.allclose(MIRROR * p, b[mirror_name(name)], atol=1e-9), name


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(POSE_BONES + HELPER_BONES), st.floats(-85, 85), st.floats(-85, 85),
       st.floats(-170, 170))
def test_to_angles_inverts_anatomical_rotation(bone, flex, spread, twist):
    q = anatomical_rotation(bone, flex, spread, twist)
    assert rotation.norm(q) == pytest.approx(1.0)
    f, s, t = to_angles(bone, q)
    assert (f, s, t) == pytest.approx((flex, spread, twist), abs=1e-6)


def test_axis_signs_lookup():
    assert axis_signs("PUKazovacekB") == AXIS_SIGNS["UKazovacek"]
    assert axis_signs("LPaze") == AXIS_SIGNS["Paze"]
    assert axis_signs("Panev") == AXIS_SIGNS["Panev"]
    assert axis_signs("Unknown") == (1.0, 1.0)
