"""Forward kinematics and track sampling (reference/cal3d.md §5, §7; design §2 pose semantics)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from scipy.spatial.transform import Rotation
from test_cal3d_common import DATA, SKELETON_XSF

from signtrans import rotation
from signtrans.character import cal3d, kinematics
from signtrans.character.model import Animation, Track
from signtrans.errors import ModelError

CHAIN = cal3d.load_model(DATA / "chain.cfg")
SK = CHAIN.skeleton
N = len(SK)


def skeleton(tmp_path, text=SKELETON_XSF):
    p = tmp_path / "s.xsf"
    p.write_text(text)
    return cal3d.read_skeleton(p)


unit_quats = hnp.arrays(np.float64, (N, 4), elements=st.floats(-1, 1)).filter(
    lambda a: np.all(np.linalg.norm(a, axis=1) > 0.1)).map(
    lambda a: a / np.linalg.norm(a, axis=1, keepdims=True))


# ---- pose → local rotations ------------------------------------------------------------------

def test_identity_pose_is_the_rest_pose():
    np.testing.assert_array_equal(kinematics.local_rotations(SK, {}), SK.rotation)
    np.testing.assert_array_equal(kinematics.local_rotations(SK, rotation.identity(N)),
                                  SK.rotation)


def test_pose_dict_and_array_agree_and_missing_bones_are_identity():
    q = rotation.from_axis_angle([1, 0, 0], 0.7)
    arr = rotation.identity(N)
    arr[2] = q
    a = kinematics.local_rotations(SK, {"tip": q})
    np.testing.assert_allclose(a, kinematics.local_rotations(SK, arr))
    # local = rest_local ⊗ q: q is applied in the bone's own rest frame
    np.testing.assert_allclose(a[2], rotation.multiply(SK.rotation[2], q))
    np.testing.assert_array_equal(a[[0, 1, 3]], SK.rotation[[0, 1, 3]])


def test_pose_dict_values_may_carry_frame_dimensions():
    qs = rotation.from_axis_angle([0, 0, 1], np.linspace(0, 1, 5))
    out = kinematics.local_rotations(SK, {"mid": qs, "root": rotation.IDENTITY})
    assert out.shape == (5, N, 4)
    np.testing.assert_allclose(out[:, 1], rotation.multiply(SK.rotation[1], qs))


def test_pose_errors():
    with pytest.raises(ModelError, match="does not have"):
        kinematics.local_rotations(SK, {"Hlava": rotation.IDENTITY})
    with pytest.raises(ModelError, match="shape"):
        kinematics.local_rotations(SK, rotation.identity(N + 1))


# ---- forward kinematics ----------------------------------------------------------------------

def test_fk_against_scipy_composition():
    rng = np.random.default_rng(5)
    q = rotation.from_scipy(Rotation.random(N, random_state=rng).as_quat())
    t = rng.normal(size=(N, 3))
    abs_t, abs_q, reached = kinematics.absolute_transforms(SK, t, q)
    assert reached.all()
    for i in range(N):
        chain = []
        j = i
        while j != -1:
            chain.append(j)
            j = int(SK.parents[j])
        r = Rotation.identity()
        pos = np.zeros(3)
        for j in reversed(chain):  # root first: p_j = p_parent + R_parent t_j; R_j = R_parent R_j
            pos = pos + r.apply(t[j])
            r = r * Rotation.from_quat(rotation.to_scipy(q[j]))
        np.testing.assert_allclose(abs_t[i], pos, atol=1e-12)
        np.testing.assert_allclose(rotation.to_matrix(abs_q[i]), r.as_matrix(), atol=1e-12)


@settings(max_examples=50, deadline=None)
@given(unit_quats)
def test_fk_of_random_poses_keeps_bone_lengths(pose):
    # The file's rest rotations are float32, |q|² = 1 ± 1e-7, which Cal3D does not normalise;
    # with exactly unit rotations lengths are kept to rounding.
    sk = dataclasses.replace(SK, rotation=rotation.normalize(SK.rotation))
    p = kinematics.joint_positions(sk, pose)
    for i in range(N):
        parent = int(SK.parents[i])
        if parent >= 0:
            np.testing.assert_allclose(np.linalg.norm(p[i] - p[parent]),
                                       np.linalg.norm(SK.translation[i]), rtol=1e-9)
    np.testing.assert_allclose(p[0], SK.translation[0])


@settings(max_examples=30, deadline=None)
@given(unit_quats)
def test_skinning_transforms_are_rigid_for_unit_poses(pose):
    m = kinematics.pose_transforms(SK, pose)
    r = m[..., :3]
    np.testing.assert_allclose(r @ np.swapaxes(r, -1, -2), np.broadcast_to(np.eye(3), r.shape),
                               atol=1e-6)  # the file's float32 LOCALROTATION is unit to 1e-7
    np.testing.assert_allclose(np.linalg.det(r), 1.0, atol=1e-6)


def test_frames_are_vectorised_and_agree_with_single_frames():
    rng = np.random.default_rng(3)
    poses = rotation.from_scipy(Rotation.random(250 * N, random_state=rng).as_quat())
    poses = poses.reshape(250, N, 4)
    batch = kinematics.pose_transforms(SK, poses)
    assert batch.shape == (250, N, 3, 4) and batch.dtype == np.float64
    for i in (0, 17, 249):
        np.testing.assert_array_equal(batch[i], kinematics.pose_transforms(SK, poses[i]))
    assert kinematics.joint_positions(SK, poses).shape == (250, N, 3)


def test_joint_positions_are_the_skinned_bone_origins():
    rng = np.random.default_rng(8)
    pose = rotation.from_scipy(Rotation.random(N, random_state=rng).as_quat())
    m = kinematics.pose_transforms(SK, pose)
    j = kinematics.joint_positions(SK, pose)
    rest = kinematics.joint_positions(SK, {})
    for i in range(N):  # a point at bone i's rest origin moves to its posed origin
        np.testing.assert_allclose(m[i, :, :3] @ rest[i] + m[i, :, 3], j[i], atol=1e-6)


def test_state_propagates_only_through_childid(tmp_path):  # surprise 8
    sk = skeleton(tmp_path, SKELETON_XSF.replace("<CHILDID>1</CHILDID>", ""))
    abs_t, abs_q, reached = kinematics.absolute_transforms(sk, sk.translation, sk.rotation)
    assert reached.tolist() == [True, False, False]
    np.testing.assert_array_equal(abs_t[1:], 0)
    np.testing.assert_array_equal(abs_q[1:], rotation.identity(2))
    m = kinematics.pose_transforms(sk, {})
    np.testing.assert_array_equal(m[1:], 0)  # zero skinning matrices
    assert np.abs(m[0]).sum() > 0


def test_nothing_is_normalised_a_non_unit_rotation_scales_translations(tmp_path):  # §5, 9
    # mid's ROTATION 0 1 0 1 has |q|² = 2: Cal3D puts the tip at (0,3,0), not (0,2,0)
    sk = skeleton(tmp_path, SKELETON_XSF.replace("<ROTATION>0 0 0 1</ROTATION>",
                                                 "<ROTATION>0 1 0 1</ROTATION>", 2).replace(
        "<ROTATION>0 1 0 1</ROTATION>", "<ROTATION>0 0 0 1</ROTATION>", 1))
    np.testing.assert_array_equal(sk.rotation[1], [1, 0, -1, 0])  # read as written
    p = kinematics.joint_positions(sk, {})
    np.testing.assert_allclose(p[2], [0, 3, 0])


# ---- track sampling --------------------------------------------------------------------------

def two_key_animation(duration=2.0, times=(0.0, 1.0), angles=(0.0, 90.0), bone=1):
    q = rotation.from_axis_angle([0, 0, 1], np.radians(angles))
    return Animation(name="a", duration=duration, tracks=(Track(
        bone=bone, times=np.array(times), translations=np.array([[0, 1, 0], [0, 2, 0.0]]),
        rotations=q),))


def angle_z(q):
    return np.degrees(2 * np.arctan2(q[..., 3], q[..., 0]))


def test_sampling_interpolates_pairwise_and_extrapolates_outside(tmp_path):  # surprise 10
    sk = skeleton(tmp_path)
    anim = two_key_animation()
    t, q = kinematics.sample_animation(anim, sk, np.array([-0.5, 0.0, 0.5, 1.0, 1.25]))
    np.testing.assert_allclose(angle_z(q[:, 1]), [-45, 0, 45, 90, 112.5], atol=1e-9)
    np.testing.assert_allclose(t[:, 1, 1], [0.5, 1, 1.5, 2, 2.25])
    # bones without a track keep the skeleton's relative transform
    np.testing.assert_array_equal(t[:, 0], np.broadcast_to(sk.translation[0], (5, 3)))
    np.testing.assert_array_equal(q[:, 2], np.broadcast_to(sk.rotation[2], (5, 4)))


def test_one_key_track_returns_its_key(tmp_path):
    sk = skeleton(tmp_path)
    anim = Animation("a", 1.0, (Track(2, np.array([0.4]), np.array([[1.0, 2, 3]]),
                                      rotation.from_axis_angle([1, 0, 0], np.array([0.3]))),))
    for t in (-3.0, 0.4, 9.0):
        rt, rq = kinematics.sample_animation(anim, sk, t)
        np.testing.assert_array_equal(rt[2], [1, 2, 3])
        np.testing.assert_allclose(rq[2], rotation.from_axis_angle([1, 0, 0], 0.3))


def test_three_keys_use_the_pair_around_t(tmp_path):
    sk = skeleton(tmp_path)
    q = rotation.from_axis_angle([0, 0, 1], np.radians([0.0, 90.0, 0.0]))
    anim = Animation("a", 2.0, (Track(1, np.array([0.0, 1.0, 2.0]), np.zeros((3, 3)), q),))
    _, rq = kinematics.sample_animation(anim, sk, np.array([0.5, 1.0, 1.5, 2.0, 2.5]))
    np.testing.assert_allclose(angle_z(rq[:, 1]), [45, 90, 45, 0, -45], atol=1e-9)


def test_slerp_takes_the_shortest_arc_between_keys(tmp_path):
    sk = skeleton(tmp_path)
    q = rotation.from_axis_angle([0, 0, 1], np.radians([0.0, 90.0]))
    q[1] *= -1  # the same rotation, opposite sign
    anim = Animation("a", 1.0, (Track(1, np.array([0.0, 1.0]), np.zeros((2, 3)), q),))
    _, rq = kinematics.sample_animation(anim, sk, 0.5)
    assert rotation.angle_between(rq[1], rotation.from_axis_angle([0, 0, 1], np.pi / 4)) < 1e-9


def test_cycle_wraps_and_closes_the_loop(tmp_path):  # surprise 11
    sk = skeleton(tmp_path)
    anim = two_key_animation(duration=2.0)
    _, at_dur = kinematics.sample_cycle(anim, sk, 2.0)
    _, at_zero = kinematics.sample_cycle(anim, sk, 0.0)
    np.testing.assert_allclose(at_dur, at_zero)
    _, c = kinematics.sample_cycle(anim, sk, np.array([0.5, 1.5]))
    np.testing.assert_allclose(c[0], c[1], atol=1e-12)  # the appended key at t=2 is key 0
    _, a = kinematics.sample_animation(anim, sk, 1.5)  # an action extrapolates instead
    np.testing.assert_allclose(angle_z(a[1]), 135, atol=1e-9)
    closed = kinematics.loop_closed(anim)
    assert closed.tracks[0].times.tolist() == [0, 1, 2] and anim.tracks[0].times.tolist() == [0, 1]
    _, neg = kinematics.sample_cycle(anim, sk, -1.5)
    np.testing.assert_allclose(neg, c[0], atol=1e-12)
    full = two_key_animation(duration=1.0)
    assert kinematics.loop_closed(full) is full


def test_track_for_a_missing_bone_is_an_error(tmp_path):
    sk = skeleton(tmp_path)
    with pytest.raises(ModelError, match="BONEID 7 is out of range"):
        kinematics.sample_animation(two_key_animation(bone=7), sk, 0.0)


def test_chain_animation_frames_vectorised():
    anim = CHAIN.animation("wave")
    ts = np.linspace(-0.5, 2.5, 31)
    batch = kinematics.animation_transforms(anim, SK, ts)
    for i in (0, 13, 30):
        np.testing.assert_allclose(batch[i], kinematics.animation_transforms(anim, SK, ts[i]),
                                   atol=1e-15)


def test_mixer_weights_are_relative(tmp_path):  # surprise 12
    sk = skeleton(tmp_path)
    anim = two_key_animation()
    _, full = kinematics.sample_animation(anim, sk, 1.0)
    for w in (0.1, 1.0, 5.0):
        _, q = kinematics.mix_animations(sk, cycles=[(anim, w, 1.0)])
        np.testing.assert_allclose(q, full, atol=1e-12)  # the full pose, not w of it
    _, q = kinematics.mix_animations(sk, cycles=[(anim, 0.3, 0.0), (anim, 0.3, 1.0)])
    np.testing.assert_allclose(angle_z(q[1]), 45, atol=1e-9)  # equal weights: halfway
    np.testing.assert_array_equal(q[0], sk.rotation[0])  # untouched bones keep the skeleton


def test_mixer_actions_have_priority_over_cycles(tmp_path):
    sk = skeleton(tmp_path)
    anim = two_key_animation()
    # action w=0.5 (90°) plus cycle w=1 (0°) gives a 50/50 slerp
    _, q = kinematics.mix_animations(sk, cycles=[(anim, 1.0, 0.0)], actions=[(anim, 0.5, 1.0)])
    np.testing.assert_allclose(angle_z(q[1]), 45, atol=1e-9)
    # a full-weight action leaves nothing for the cycles
    _, q = kinematics.mix_animations(sk, cycles=[(anim, 1.0, 0.0)], actions=[(anim, 1.0, 1.0)])
    np.testing.assert_allclose(angle_z(q[1]), 90, atol=1e-9)


def test_mixer_with_three_animations_is_order_dependent_like_cal3d(tmp_path):
    sk = skeleton(tmp_path)
    def one_key(axis):
        q = rotation.from_axis_angle(np.array([axis]), np.array([np.pi / 2]))
        return Animation("k", 1.0, (Track(1, np.zeros(1), np.zeros((1, 3)), q),))

    parts = [(one_key([1, 0, 0]), 1.0, 0.0), (one_key([0, 1, 0]), 1.0, 0.0),
             (one_key([0, 0, 1]), 1.0, 0.0)]
    _, a = kinematics.mix_animations(sk, cycles=parts)
    _, b = kinematics.mix_animations(sk, cycles=parts[::-1])
    assert np.isfinite(a).all() and np.isfinite(b).all()
    assert rotation.angle_between(a[1], b[1]) > 1e-6
