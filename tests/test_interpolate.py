"""The rotation spline: unit, exact at keys, C¹, shortest arc, no overshoot into stops, round circles."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signtrans import rotation
from signtrans.motion.interpolate import QuaternionSpline, key_velocities, quat_exp, quat_log

quats = st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4).filter(
    lambda v: np.linalg.norm(v) > 0.2).map(lambda v: np.array(v) / np.linalg.norm(v))


@st.composite
def keyed(draw):
    k = draw(st.integers(2, 6))
    b = draw(st.integers(1, 3))
    keys = np.array([[draw(quats) for _ in range(b)] for _ in range(k)])
    steps = np.array([draw(st.floats(0.05, 1.0)) for _ in range(k - 1)])
    times = np.concatenate([[0.0], np.cumsum(steps)])
    stops = np.array([draw(st.booleans()) for _ in range(k)])
    return times, keys, stops


def _body_velocity(spline, t, h=1e-6):
    q0 = spline.evaluate(np.float64(t))
    q1 = spline.evaluate(np.float64(t + h))
    return 2.0 * quat_log(rotation.multiply(rotation.conjugate(q0), q1)) / h


@settings(max_examples=60, deadline=None)
@given(keyed(), st.lists(st.floats(-0.5, 7.0), min_size=1, max_size=20))
def test_unit_and_exact_at_keys(data, ts):
    times, keys, stops = data
    spline = QuaternionSpline.fit(times, keys, stops=stops)
    q = spline.evaluate(np.array(ts))
    assert np.allclose(np.linalg.norm(q, axis=-1), 1.0, atol=1e-12)
    at = spline.evaluate(times)
    assert np.allclose(np.abs(np.sum(at * keys, axis=-1)), 1.0, atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(keyed())
def test_angular_velocity_continuous_at_keys(data):
    times, keys, stops = data
    spline = QuaternionSpline.fit(times, keys, stops=stops)
    h = 1e-5
    for k in range(1, len(times) - 1):
        t = times[k]
        # centred differences at t ∓ 1.5h and t ∓ 2.5h, extrapolated linearly to t: O(h²)
        l1, l2 = _body_velocity(spline, t - 2 * h, h), _body_velocity(spline, t - 3 * h, h)
        r1, r2 = _body_velocity(spline, t + h, h), _body_velocity(spline, t + 2 * h, h)
        left = l1 + 1.5 * (l1 - l2)
        right = r1 - 1.5 * (r2 - r1)
        scale = 1.0 + np.abs(spline.velocities[k]).max()
        assert np.allclose(left, right, atol=1e-3 * scale), k
        if stops[k]:
            assert np.allclose(right, 0.0, atol=1e-3 * scale)


@settings(max_examples=40, deadline=None)
@given(keyed())
def test_each_segment_takes_the_shortest_arc(data):
    times, keys, _ = data
    # linear segments between stops: each segment is the slerp, eased in time
    lin = QuaternionSpline.fit(times, keys, linear=np.ones(len(times) - 1, bool),
                               stops=np.ones(len(times), bool))
    chord = rotation.angle_between(keys[:-1], keys[1:])
    assert np.all(chord <= np.pi + 1e-12)
    for frac in (0.25, 0.5, 0.8):
        q = lin.evaluate(times[:-1] + frac * np.diff(times))
        a = rotation.angle_between(keys[:-1], q)
        b = rotation.angle_between(q, keys[1:])
        assert np.allclose(a + b, chord, atol=1e-7)  # on the geodesic, not the long way round


def test_log_exp_roundtrip():
    rng = np.random.default_rng(1)
    q = rotation.canonical(rotation.normalize(rng.normal(size=(100, 4))))
    assert np.allclose(rotation.canonical(quat_exp(quat_log(q))), q, atol=1e-12)
    assert np.allclose(quat_exp(np.zeros(3)), rotation.IDENTITY)


def _angle_x(q):
    axis, angle = rotation.to_axis_angle(q)
    return np.degrees(np.where(axis[..., 0] < 0, -angle, angle))


@pytest.mark.parametrize("values", [(0, 90, 90, 0), (0, 40, 90, 10, 0), (0, 100, 60, 110, 0)])
def test_no_overshoot_into_stops_one_axis(values):
    """A joint turning about one axis never passes a pose it comes to rest at."""
    keys = rotation.from_axis_angle(np.array([1.0, 0, 0]), np.radians(values))
    times = np.cumsum([0.0] + [0.3] * (len(values) - 1))
    stops = np.ones(len(values), bool)
    stops[1:-1] = False
    stops[np.nonzero(np.diff(values) == 0)[0]] = True
    stops[np.nonzero(np.diff(values) == 0)[0] + 1] = True
    spline = QuaternionSpline.fit(times, keys, stops=stops)
    t = np.linspace(0, times[-1], 2001)
    ang = _angle_x(spline.evaluate(t)[:, 0])
    assert ang.min() >= min(values) - 1e-9
    assert ang.max() <= max(values) + 1e-9
    # into the last (rest) key it is monotone: never bends back past rest
    last = t >= times[-2]
    assert np.all(np.diff(ang[last]) <= 1e-9) or np.all(np.diff(ang[last]) >= -1e-9)


def test_fritsch_carlson_monotone_between_monotone_keys():
    values = np.array([0.0, 5.0, 80.0, 85.0, 86.0])
    keys = rotation.from_axis_angle(np.array([1.0, 0, 0]), np.radians(values))
    times = np.array([0.0, 0.1, 0.2, 0.6, 0.7])
    spline = QuaternionSpline.fit(times, keys)
    ang = _angle_x(spline.evaluate(np.linspace(0, 0.7, 3001))[:, 0])
    assert np.all(np.diff(ang) >= -1e-9)
    unlimited = QuaternionSpline.fit(times, keys, limit=False)
    ang_u = _angle_x(unlimited.evaluate(np.linspace(0, 0.7, 3001))[:, 0])
    assert np.any(np.diff(ang_u) < -1e-6)  # the limiter is what keeps it monotone


def _aim(d):
    a = np.array([0, 0, -1.0])
    d = d / np.linalg.norm(d)
    ax = np.cross(a, d)
    return rotation.from_axis_angle(ax / np.linalg.norm(ax), np.arctan2(np.linalg.norm(ax), a @ d))


@pytest.mark.parametrize("spread", [0.2, 0.4])
def test_four_key_circle_is_round(spread):
    """An arm swept through four points of a circle (and back to the first) traces a circle."""
    centre = np.array([0, -1.0, -0.3]) / np.linalg.norm([0, -1.0, -0.3])
    e1 = np.array([1.0, 0, 0])
    e2 = np.cross(centre, e1)
    pts = [centre + spread * (np.cos(a) * e1 + np.sin(a) * e2) for a in np.arange(5) * np.pi / 2]
    keys = np.array([_aim(p) for p in pts])[:, None]
    times = 0.25 * np.arange(5)
    spline = QuaternionSpline.fit(times, keys, velocities=key_velocities(times, keys, periodic=True))
    tip = rotation.rotate(spline.evaluate(np.linspace(0, 1, 400))[:, 0], np.array([0, 0, -1.0]))
    c = np.mean(tip, axis=0)
    normal = np.linalg.svd(tip - c)[2][2]
    d = tip - c
    d -= np.outer(d @ normal, normal)
    r = np.linalg.norm(d, axis=1)
    assert r.min() > 0.9 * r.mean() and r.max() < 1.1 * r.mean()
    # the seed's pairwise slerp is what cannot do this: its path is a square
    lin = QuaternionSpline.fit(times, keys, linear=np.ones(4, bool), stops=np.zeros(5, bool))
    tip_l = rotation.rotate(lin.evaluate(np.linspace(0, 1, 400))[:, 0], np.array([0, 0, -1.0]))
    dl = tip_l - c
    dl -= np.outer(dl @ normal, normal)
    rl = np.linalg.norm(dl, axis=1)
    assert rl.min() < 0.8 * rl.max()


def test_bad_input():
    with pytest.raises(ValueError):
        QuaternionSpline.fit(np.array([0.0, 0.0]), rotation.identity((2, 1)))
    with pytest.raises(ValueError):
        QuaternionSpline.fit(np.array([0.0, 1.0]), rotation.identity((3, 1)))
    one = QuaternionSpline.fit(np.array([0.0]), rotation.identity((1, 2)))
    assert one.evaluate(np.array([0.0, 5.0])).shape == (2, 2, 4)


def test_the_tangent_solve_leaves_out_bones_that_never_move(monkeypatch):
    # a sentence's timeline has ~50 bones of which a few move; solving the still ones was most
    # of the tangent solve's time. Their tangents are zero, and the moving bones' are the
    # ones a solve of every bone gives.
    from signtrans import banded
    from signtrans.motion.interpolate import run_tangents

    rng = np.random.default_rng(3)
    k, n_bones = 7, 5
    keys = np.tile(rotation.identity(n_bones), (k, 1, 1))
    moving = [1, 3]
    for b in moving:
        v = rng.normal(size=(k, 4))
        keys[:, b] = v / np.linalg.norm(v, axis=1, keepdims=True)
    times = np.cumsum(rng.uniform(0.1, 0.5, k)) - 0.1
    stops = np.zeros(k, bool)
    stops[3] = True
    solved = []
    real = banded.solve_tridiagonal_batch
    monkeypatch.setattr(banded, "solve_tridiagonal_batch",
                        lambda ab, b: solved.append(ab.shape[1]) or real(ab, b))
    start, end = run_tangents(times, keys, stops)
    assert solved == [len(moving)]
    still = [b for b in range(n_bones) if b not in moving]
    assert not start[:, still].any() and not end[:, still].any()
    monkeypatch.undo()
    for b in moving:
        s1, e1 = run_tangents(times, keys[:, [b]], stops)
        assert np.allclose(s1[:, 0], start[:, b], rtol=0, atol=1e-12)
        assert np.allclose(e1[:, 0], end[:, b], rtol=0, atol=1e-12)


def test_a_resting_side_cannot_wind_the_bone_across_its_chord():
    # found by test_timeline_properties: a forearm resting at both ends of an 11.4 s segment
    # (lengthened by the speed limit) kept a side tangent of 5 rad/s across a chord of 0.14
    # rad/s; the increment (tangent × time / 6) turned it through three whole turns, which the
    # soft limits then flipped at 980 rad/s
    q0 = rotation.identity(1)[0]
    q1 = quat_exp(np.array([0.0, 0.0, 0.8]))  # the chord: 0.8 rad of half-angle about z
    times = np.array([0.0, 11.4])
    keys = np.stack([q0, q1])[:, None]
    across = np.array([[[5.3, -4.5, 0.0]]])  # rad/s, across the chord
    for pace in (np.zeros(2), np.array([1.0, 0.0])):
        spline = QuaternionSpline.fit(times, keys, stops=np.array([False, False]),
                                      tangents=(across, across),
                                      pace=np.where(pace > 0, 1.0, 0.0)[:, None], limit=False)
        ends = [spline.c[0, 0]] if pace[0] else [spline.a[0, 0], spline.c[0, 0]]
        for inc in ends:
            side = inc - inc @ np.array([0, 0, 1.0]) * np.array([0, 0, 1.0])
            assert np.linalg.norm(side) <= 0.8 + 1e-12
        if pace[0]:  # a side the bone moves through keeps its tangent (velocity continuity)
            assert np.array_equal(spline.a[0, 0], across[0, 0] * (11.4 / 6.0))
            continue
        t = np.linspace(0, 11.4, 20001)
        q = spline.evaluate(t)[:, 0]
        # 25.3 rad of path before (four turns), 5.8 now: a bulge beside the 1.6 rad chord
        assert rotation.angle_between(q[:-1], q[1:]).sum() < 2 * np.pi


def test_a_resting_side_within_its_bound_keeps_its_tangent():
    # the bound changes nothing where a side turns less than its chord or _ACROSS_FLOOR
    # across it: the timelines of ordinary signing stay the same to the bit
    from signtrans.motion.interpolate import _ACROSS_FLOOR

    q1 = quat_exp(np.array([0.0, 0.0, 0.1]))
    keys = np.stack([rotation.identity(1)[0], q1])[:, None]
    dt = 0.5
    side = np.array([[[6 * _ACROSS_FLOOR / dt * 0.99, 0.0, 0.0]]])
    spline = QuaternionSpline.fit(np.array([0.0, dt]), keys, tangents=(side, side),
                                  limit=False)
    assert np.array_equal(spline.a[0, 0], side[0, 0] * dt / 6.0)
    assert np.array_equal(spline.c[0, 0], side[0, 0] * dt / 6.0)
