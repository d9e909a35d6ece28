"""signtrans.rotation against scipy's Rotation/Slerp, and the Cal3D boundary (reference §4, §6)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from scipy.spatial.transform import Rotation, Slerp

from signtrans import rotation as R

quat = hnp.arrays(np.float64, (4,), elements=st.floats(-1, 1)).filter(
    lambda q: np.linalg.norm(q) > 1e-3).map(lambda q: q / np.linalg.norm(q))
quats = st.integers(1, 5).flatmap(lambda n: hnp.arrays(
    np.float64, (n, 4), elements=st.floats(-1, 1)).filter(
    lambda q: np.all(np.linalg.norm(q, axis=1) > 1e-3)).map(
    lambda q: q / np.linalg.norm(q, axis=1, keepdims=True)))
vec = hnp.arrays(np.float64, (3,), elements=st.floats(-10, 10))
fraction = st.floats(0, 1)


def sp(q):
    return Rotation.from_quat(R.to_scipy(q))


def same_rotation(a, b, atol=1e-9):
    """q and -q are one rotation: compare up to sign, row by row."""
    a, b = np.atleast_2d(a), np.atleast_2d(b)
    d = np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))
    assert np.all(d <= atol), (a, b, d)


@settings(max_examples=80, deadline=None)
@given(quats, quats)
def test_composition_is_scipy_composition(a, b):
    n = min(len(a), len(b))
    a, b = a[:n], b[:n]
    got = R.multiply(a, b)
    want = R.from_scipy((sp(a) * sp(b)).as_quat())
    same_rotation(got, want)
    # parent ⊗ child applies the child first
    v = np.array([0.3, -1.2, 2.0])
    np.testing.assert_allclose(R.rotate(got, v), R.rotate(a, R.rotate(b, v)), atol=1e-9)


@settings(max_examples=80, deadline=None)
@given(quats, vec)
def test_rotate_and_matrix_are_scipy_apply(q, v):
    np.testing.assert_allclose(R.rotate(q, v), sp(q).apply(v), atol=1e-9)
    np.testing.assert_allclose(R.to_matrix(q), sp(q).as_matrix(), atol=1e-12)
    same_rotation(R.from_matrix(R.to_matrix(q)), q)


@settings(max_examples=80, deadline=None)
@given(quats)
def test_inverse_and_conjugate(q):
    same_rotation(R.multiply(q, R.inverse(q)), R.identity(len(q)))
    same_rotation(R.multiply(R.conjugate(q), q), R.identity(len(q)))
    same_rotation(R.inverse(q), R.from_scipy(sp(q).inv().as_quat()))
    scaled = 3.0 * q  # the inverse of a non-unit quaternion is conj / |q|²
    np.testing.assert_allclose(R.multiply(scaled, R.inverse(scaled)), R.identity(len(q)),
                               atol=1e-12)


@settings(max_examples=100, deadline=None)
@given(quat, quat, fraction)
def test_slerp_stays_unit_and_on_the_shortest_arc(a, b, t):
    s = R.slerp(a, b, t)
    assert abs(np.linalg.norm(s) - 1) < 1e-12
    total = R.angle_between(a, b)
    assert total <= np.pi + 1e-12
    # on the great arc: the two pieces add up to the whole, in proportion t
    np.testing.assert_allclose(R.angle_between(a, s) + R.angle_between(s, b), total, atol=1e-6)
    np.testing.assert_allclose(R.angle_between(a, s), t * total, atol=1e-6)


@settings(max_examples=60, deadline=None)
@given(quat, quat, fraction)
def test_slerp_matches_scipy_slerp(a, b, t):
    want = Slerp([0, 1], Rotation.from_quat(np.stack([R.to_scipy(a), R.to_scipy(b)])))(t)
    same_rotation(R.slerp(a, b, t), R.from_scipy(want.as_quat()), atol=1e-7)


def test_slerp_endpoints_sign_flip_and_near_equal():
    qz = R.from_axis_angle([0, 0, 1], np.pi / 2)
    np.testing.assert_allclose(R.slerp(R.IDENTITY, qz, 0.0), R.IDENTITY)
    np.testing.assert_allclose(R.slerp(R.IDENTITY, qz, 1.0), qz, atol=1e-15)
    half = R.from_axis_angle([0, 0, 1], np.pi / 4)
    np.testing.assert_allclose(R.slerp(R.IDENTITY, qz, 0.5), half, atol=1e-15)
    np.testing.assert_allclose(R.slerp(R.IDENTITY, -qz, 0.5), half, atol=1e-15)  # §6
    # unclamped t extrapolates along the arc, like Cal3D's blend (§6: d = 2 gives 180°)
    same_rotation(R.slerp(R.IDENTITY, qz, 2.0), R.from_axis_angle([0, 0, 1], np.pi))
    tiny = R.from_axis_angle([1, 0, 0], 1e-9)
    s = R.slerp(R.IDENTITY, tiny, 0.5)
    assert np.all(np.isfinite(s)) and abs(np.linalg.norm(s) - 1) < 1e-15


def test_slerp_broadcasts_over_bones_and_times():
    a = R.identity(4)
    b = R.from_axis_angle(np.eye(3)[[0, 1, 2, 0]], np.array([0.1, 0.2, 0.3, 0.4]))
    out = R.slerp(a, b, np.linspace(0, 1, 5)[:, None])
    assert out.shape == (5, 4, 4)
    np.testing.assert_allclose(out[-1], b, atol=1e-15)


@settings(max_examples=60, deadline=None)
@given(hnp.arrays(np.float64, (3,), elements=st.floats(-170, 170)))
def test_from_euler_is_scipy_intrinsic(angles):
    same_rotation(R.from_euler("ZXY", angles),
                  R.from_scipy(Rotation.from_euler("ZXY", angles, degrees=True).as_quat()))


@settings(max_examples=60, deadline=None)
@given(quat)
def test_axis_angle_round_trip_and_scipy_rotvec(q):
    axis, angle = R.to_axis_angle(q)
    same_rotation(R.from_axis_angle(axis, angle), q)
    assert 0 <= angle <= np.pi
    if angle < np.pi - 1e-6:  # at 180° the axis sign is a free choice
        np.testing.assert_allclose(axis * angle, sp(q).as_rotvec(), atol=1e-7)


def test_normalize_refuses_zero_and_nan():
    with pytest.raises(ValueError):
        R.normalize(np.zeros(4))
    with pytest.raises(ValueError):
        R.normalize(np.array([np.nan, 0, 0, 1]))
    np.testing.assert_allclose(R.normalize(np.array([2.0, 0, 0, 0])), R.IDENTITY)


# ---- the Cal3D boundary ----------------------------------------------------------------------

def test_cal3d_quaternion_rotates_by_its_conjugate():  # surprise 1
    s = np.sqrt(0.5)
    q_cal = np.array([0, 0, s, s])  # "+90° about z" in the usual convention, x y z w
    np.testing.assert_allclose(R.rotate(R.from_cal3d(q_cal), [1, 0, 0]), [0, -1, 0], atol=1e-15)
    # the same data read as scipy's x y z w (the usual convention) is +90°, not Cal3D's
    np.testing.assert_allclose(Rotation.from_quat(q_cal).apply([1, 0, 0]), [0, 1, 0], atol=1e-15)


def test_cal3d_composition_reference_values():  # §6 and surprise 2
    s = np.sqrt(0.5)
    a = np.array([s, 0, 0, s])  # Cal3D qx, x y z w
    b = np.array([0, 0, s, s])  # Cal3D qz
    xyzw = [1, 2, 3, 0]
    # Cal3D's a *= b is the Hamilton product a ⊗ b of the file quaternions
    a_times_b = R.multiply(a[[3, 0, 1, 2]], b[[3, 0, 1, 2]])[xyzw]
    np.testing.assert_allclose(a_times_b, [0.5, -0.5, 0.5, 0.5], atol=1e-15)
    # ... and in our convention it is conj: ours(a *= b) = ours(b) ⊗ ours(a)
    np.testing.assert_allclose(R.from_cal3d(a_times_b),
                               R.multiply(R.from_cal3d(b), R.from_cal3d(a)), atol=1e-15)
    # rotating (0,1,0) by (a *= b) in Cal3D gives (0, 0, -1)
    np.testing.assert_allclose(R.rotate(R.from_cal3d(a_times_b), [0, 1, 0]), [0, 0, -1],
                               atol=1e-15)
    # Cal3D's free operator*(a, b) is b ⊗ a (0.5, 0.5, 0.5, 0.5); we never use it
    np.testing.assert_allclose(R.multiply(b[[3, 0, 1, 2]], a[[3, 0, 1, 2]])[xyzw], [0.5] * 4,
                               atol=1e-15)


@settings(max_examples=60, deadline=None)
@given(hnp.arrays(np.float64, (3, 4), elements=st.floats(allow_nan=False, allow_infinity=False)))
def test_cal3d_conversion_is_exact_both_ways(q):
    np.testing.assert_array_equal(R.to_cal3d(R.from_cal3d(q)), q)
    np.testing.assert_array_equal(R.from_cal3d(R.to_cal3d(q)), q)
