"""Smooth rotation curves through keyed poses, vectorised over bones.

The curve through the keys of every bone is a piecewise **cumulative cubic Bézier on the unit
quaternions** (Kim, Kim & Shin 1995): on the segment from key ``q0`` (time ``t0``) to key ``q3``
(time ``t1``, ``Δ = t1 - t0``, ``u = (t - t0) / Δ``)::

    q(u) = q0 ⊗ exp(β1(u) a) ⊗ exp(β2(u) b) ⊗ exp(β3(u) c)
    β1 = 1 - (1 - u)³,  β2 = 3u² - 2u³,  β3 = u³
    a = ω0 Δ / 6,  c = ω1 Δ / 6,  b = log(exp(-a) ⊗ q0⁻¹ ⊗ q3 ⊗ exp(-c))

where ``exp``/``log`` map half-angle rotation vectors to unit quaternions and back, and ``ω0``,
``ω1`` are the bone's angular velocities at the two keys (rad/s, in the bone's own frame). So
the curve

* is a product of unit quaternions: it never leaves the unit sphere;
* passes exactly through every key (``β = 0`` at ``u = 0``; the product telescopes to ``q3`` at
  ``u = 1``);
* has angular velocity ``ω_k`` on both sides of key ``k`` (``β1'(0) = β3'(1) = 3``, the other
  derivatives vanish): continuous angular velocity at every key;
* reduces to the ordinary cubic Hermite spline of the angle when a joint turns about one axis.

The key velocities come from a C² cubic-spline condition (solved as one banded linear system
shared by all bones; exact in the one-axis case, a close approximation otherwise), which makes a
few keys on a circle come out round (:func:`key_velocities`, also periodic for closed loops).
Keys marked as *stops* (the rest pose, both ends of a hold) come to rest without changing the
path's shape: the segment's time is warped by a monotone quintic ``u(τ)`` with ``u' = 0`` and
``u'' = 0`` at the stop (minimum jerk between two stops; :func:`_warp`, and a key's *pace* for
the middle of a stroke). :func:`run_tangents` solves the C² condition over the runs between
stops, every bone at once, for the sequencer. Then a monotonicity limiter in the style of Fritsch & Carlson removes overshoot: next to
a hold the velocity is zero; at a key where the motion reverses, the velocity component that
would carry the joint past the key is removed; and velocities are scaled down where the
segment would otherwise bulge beyond its keys along its own direction (``α² + β² ≤ 9``). A joint
therefore never swings past the range of its keyframes along the direction it is moving in.

Each segment takes the shortest arc between its two keys.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import rotation

__all__ = [
    "quat_exp",
    "quat_log",
    "chord_velocities",
    "key_velocities",
    "run_tangents",
    "acceleration_residuals",
    "stroke_pace",
    "QuaternionSpline",
    "angular_speed",
]

_EPS = 1e-12


def quat_log(q: np.ndarray) -> np.ndarray:
    """``(..., 3)`` half-angle rotation vectors of ``(..., 4)`` unit quaternions (``w x y z``).

    The shortest-arc representative is used (``q`` and ``-q`` give the same vector), so the
    vector's length is at most ``π / 2``.
    """
    q = rotation.canonical(q)
    v = q[..., 1:]
    s = np.linalg.norm(v, axis=-1, keepdims=True)
    half = np.arctan2(s, q[..., :1])
    # atan2(s, w) / s → 1 / w → 1 as s → 0 (w → 1 for canonical quaternions)
    factor = np.where(s > _EPS, half / np.maximum(s, _EPS), 1.0)
    return v * factor


def quat_exp(v: np.ndarray) -> np.ndarray:
    """``(..., 4)`` unit quaternions of ``(..., 3)`` half-angle rotation vectors."""
    v = np.asarray(v, dtype=np.float64)
    a = np.linalg.norm(v, axis=-1, keepdims=True)
    sinc = np.where(a > 1e-8, np.sin(a) / np.maximum(a, 1e-8), 1.0 - a * a / 6.0)
    return np.concatenate([np.cos(a), sinc * v], axis=-1)


def angular_speed(poses: np.ndarray, dt: float) -> np.ndarray:
    """``(n - 1, ...)`` rad/s between consecutive ``(n, ..., 4)`` poses sampled ``dt`` apart."""
    return rotation.angle_between(poses[:-1], poses[1:]) / dt


def _solve_tangents(dt: np.ndarray, v: np.ndarray, fixed: np.ndarray, fixed_values: np.ndarray):
    """Key velocities ``(K, B, 3)`` from the C² cubic-spline condition.

    ``dt``: ``(K - 1,)`` segment durations; ``v``: ``(K - 1, B, 3)`` chord velocities;
    ``fixed``: ``(K,)`` bool keys whose velocity is given by ``fixed_values`` ``(K, B, 3)``.
    A free end key gets the natural condition (zero second derivative).
    """
    from ..banded import solve_tridiagonal

    k = len(dt) + 1
    shape = v.shape[1:]
    rhs = np.zeros((k,) + shape)
    # banded storage: row 0 super-diagonal, row 1 diagonal, row 2 sub-diagonal
    ab = np.zeros((3, k))
    ab[1] = 1.0
    free = ~fixed
    interior = np.arange(1, k - 1)
    fi = interior[free[interior]]
    d0, d1 = dt[fi - 1], dt[fi]
    ab[1, fi] = 2.0 * (d0 + d1)
    ab[0, fi + 1] = d0  # coefficient of m[k+1] in row k
    ab[2, fi - 1] = d1  # coefficient of m[k-1] in row k
    rhs[fi] = 3.0 * (d1[:, None, None] * v[fi - 1] + d0[:, None, None] * v[fi])
    if free[0]:
        ab[1, 0] = 2.0
        ab[0, 1] = 1.0
        rhs[0] = 3.0 * v[0]
    if free[-1]:
        ab[1, -1] = 2.0
        ab[2, -2] = 1.0
        rhs[-1] = 3.0 * v[-1]
    rhs[fixed] = fixed_values[fixed]
    sol = solve_tridiagonal(ab, rhs.reshape(k, -1))
    return sol.reshape((k,) + shape)


#: The half-angle (rad) a resting side's increment may always turn across its chord (about
#: 57°): below it the bound on resting sides in :meth:`QuaternionSpline.fit` changes nothing.
_ACROSS_FLOOR = 0.5


def _across_bounded(m: np.ndarray, unit: np.ndarray, cap: np.ndarray) -> np.ndarray:
    """``m`` with its component across the chord direction ``unit`` at most ``cap`` long
    (``m``, ``unit``: ``(..., 3)``; ``cap``: ``(..., 1)``)."""
    along = np.sum(m * unit, axis=-1, keepdims=True) * unit
    across = m - along
    size = np.linalg.norm(across, axis=-1, keepdims=True)
    return np.where(size > cap, along + across * (cap / np.maximum(size, 1e-300)), m)


def _backward_free(m: np.ndarray, unit: np.ndarray) -> np.ndarray:
    """``m`` without its component against the chord direction ``unit`` (where negative)."""
    p = np.sum(m * unit, axis=-1, keepdims=True)
    return m - np.minimum(p, 0.0) * unit


def _limit_tangents(g: np.ndarray, v: np.ndarray, moving: np.ndarray,
                    sides: tuple[np.ndarray, np.ndarray] | None = None):
    """Overshoot-free segment-end tangents from key tangents.

    Args:
        g: ``(K, B, 3)`` key tangents (rad/s); v: ``(K - 1, B, 3)`` chord velocities;
        moving: ``(K,)`` bool, keys passed through at speed (the others are stops).
        sides: ``(start, end)`` tangents ``(K - 1, B, 3)`` of each segment's two ends where
            they differ at stops (:func:`run_tangents`); ``g`` is then used at moving keys.

    Returns:
        ``(start, end)``, each ``(K - 1, B, 3)``: the tangent at the start and at the end of
        each segment. At a moving key both sides get the same tangent, limited against both
        chords (so the angular velocity stays continuous); at a stop each side is limited
        against its own chord only.
    """
    speed = np.linalg.norm(v, axis=-1, keepdims=True)  # (K-1, B, 1)
    # a chord this slow is a hold: no movement worth keeping through it
    flat = speed < 1e-9
    unit = np.where(flat, 0.0, v / np.maximum(speed, 1e-300))
    pad_b = np.zeros((1,) + flat.shape[1:], dtype=bool)
    pad_u = np.zeros((1,) + unit.shape[1:])
    flat_prev = np.concatenate([pad_b, flat])  # the segment ending at key k
    flat_next = np.concatenate([flat, pad_b])  # the segment starting at key k
    u_prev = np.concatenate([pad_u, unit])
    u_next = np.concatenate([unit, pad_u])

    # Moving keys: both chords. Removing one backward component can re-create the other when
    # the chords are not orthogonal; such a key is a turning point, where stopping is right.
    both = np.where(flat_prev | flat_next, 0.0, g)
    both = _backward_free(_backward_free(both, u_prev), u_next)
    bad = (np.sum(both * u_prev, axis=-1, keepdims=True) < -1e-12) | (
        np.sum(both * u_next, axis=-1, keepdims=True) < -1e-12
    )
    both = np.where(bad, 0.0, both)
    # Stops: each side by itself.
    g_start, g_end = (g[:-1], g[1:]) if sides is None else sides
    own_start = _backward_free(np.where(flat, 0.0, g_start), unit)
    own_end = _backward_free(np.where(flat, 0.0, g_end), unit)
    mv = moving[:, None, None]
    start = np.where(mv[:-1], both[:-1], own_start)
    end = np.where(mv[1:], both[1:], own_end)

    # Fritsch–Carlson: along each chord, α² + β² ≤ 9 keeps the segment within its keys.
    safe = np.maximum(speed, 1e-300)
    alpha = np.sum(start * unit, axis=-1, keepdims=True) / safe
    beta = np.sum(end * unit, axis=-1, keepdims=True) / safe
    r2 = alpha * alpha + beta * beta
    tau = np.where(r2 > 9.0, 3.0 / np.sqrt(np.maximum(r2, 9.0)), 1.0)  # (K-1, B, 1)
    # a moving key takes the smaller scale of its two segments, so both sides stay equal
    key_scale = np.ones(g.shape[:2] + (1,))
    key_scale[:-1] = np.minimum(key_scale[:-1], tau)
    key_scale[1:] = np.minimum(key_scale[1:], tau)
    start = start * np.where(mv[:-1], key_scale[:-1], tau)
    end = end * np.where(mv[1:], key_scale[1:], tau)
    return start, end


def chord_velocities(times: np.ndarray, keys: np.ndarray) -> np.ndarray:
    """``(K - 1, B, 3)`` constant angular velocity (rad/s, bone frame) of each segment's
    shortest arc, for ``(K,)`` times and ``(K, B, 4)`` keys."""
    keys = np.asarray(keys, dtype=np.float64)
    rel = rotation.multiply(rotation.conjugate(keys[:-1]), keys[1:])
    return 2.0 * quat_log(rel) / np.diff(times)[:, None, None]


def key_velocities(
    times: np.ndarray,
    keys: np.ndarray,
    *,
    periodic: bool = False,
    clamped: tuple[bool, bool] = (False, False),
) -> np.ndarray:
    """``(K, B, 3)`` angular velocities at keys from the C² cubic-spline condition.

    ``times``: ``(K,)`` strictly increasing; ``keys``: ``(K, B, 4)`` unit quaternions. The ends
    get the natural condition (no angular acceleration), or zero velocity where ``clamped``
    (first, last), or, with ``periodic`` (the last key repeats the first: a closed loop such as
    a circle), the condition of the loop continued both ways.
    """
    times = np.asarray(times, dtype=np.float64)
    keys = np.asarray(keys, dtype=np.float64)
    n = len(times)
    if n < 2:
        return np.zeros(keys.shape[:-1] + (3,))
    if periodic and n >= 3:
        # The cyclic system is solved as the loop repeated on both sides: the middle lap's
        # velocities are the periodic solution up to the spline's decay, about 0.27 per key,
        # so ten keys of padding each way leave an error of ~1e-6 of the velocities.
        period = times[-1] - times[0]
        laps = -(-10 // (n - 1))
        offsets = np.arange(-laps, laps + 1) * period
        laps_t = np.concatenate([times[:-1] + o for o in offsets] + [times[-1:] + offsets[-1]])
        laps_q = np.concatenate([keys[:-1]] * len(offsets) + [keys[-1:]])
        m = key_velocities(laps_t, laps_q)
        start = laps * (n - 1)
        return m[start : start + n]
    v = chord_velocities(times, keys)
    fixed = np.zeros(n, bool)
    fixed[0], fixed[-1] = clamped
    return _solve_tangents(np.diff(times), v, fixed, np.zeros((n,) + v.shape[1:]))


def _warp(tau: np.ndarray, s0: np.ndarray, s1: np.ndarray) -> np.ndarray:
    """Time warp of a segment: the quintic Hermite with ``u(0) = 0``, ``u(1) = 1``,
    ``u'(0) = s0``, ``u'(1) = s1`` and ``u'' = 0`` at both ends.

    ``s`` is a key's *pace*: 0 at a stop, 1 at a key passed at the spline's own speed, more at
    the middle of a stroke (:func:`stroke_pace`). With ``u'' = 0`` at the ends the acceleration
    is continuous across every key, a stop included (it is 0 there on both sides): a stop to
    stop segment is the minimum-jerk profile ``10τ³ − 15τ⁴ + 6τ⁵``. Monotone for paces in
    ``[0, 1.875]``."""
    t2 = tau * tau
    t3 = t2 * tau
    t4 = t3 * tau
    t5 = t4 * tau
    return ((10.0 * t3 - 15.0 * t4 + 6.0 * t5)
            + s0 * (tau - 6.0 * t3 + 8.0 * t4 - 3.0 * t5)
            + s1 * (-4.0 * t3 + 7.0 * t4 - 3.0 * t5))


#: The pace at the middle of a minimum-jerk stroke from stop to stop: ``2 · 15/16``.
STROKE_MIDDLE_PACE = 1.875


def stroke_pace(before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """The pace of a key halfway through a stroke (a via key) between keys of pace ``before``
    and ``after``: the speed of the one quintic warp over the whole stroke at its middle,
    ``1.875 − 0.4375 (before + after)``. So a stop → via → stop transition is a single
    minimum-jerk stroke with one speed peak, not two strokes with a dip at the via."""
    return STROKE_MIDDLE_PACE - 0.4375 * (np.asarray(before, float) + np.asarray(after, float))


def run_tangents(times: np.ndarray, keys: np.ndarray, stops: np.ndarray,
                 fixed: np.ndarray | None = None, fixed_values: np.ndarray | None = None,
                 correction: np.ndarray | None = None):
    """Segment-end tangents ``(start, end)``, each ``(K - 1, B, 3)``, from the C² condition
    over each run of keys between stops, every run of every bone in one banded solve.

    A stop ends the run before it and starts the one after it, each with the natural
    condition, so the path's shape on one side of a hold does not depend on the other (the
    warp brings the speed to zero there anyway). ``fixed`` ``(K,)`` or ``(K, B)`` bool: keys
    (of all bones, or of single bones) whose tangent is ``fixed_values`` ``(K, B, 3)`` on
    both sides (e.g. the periodic condition of a closed loop, or a tangent the overshoot
    limiter had to change); the other tangents are solved around them. ``correction``
    ``(K, B, 3)`` is added to the right-hand side of the moving keys' rows: the residual of
    the C² condition measured on a fitted curve (:func:`acceleration_residuals`), which
    corrects for the rotations being about several axes (the condition is exact for one).
    """
    from ..banded import solve_tridiagonal_batch

    times = np.asarray(times, dtype=np.float64)
    keys = np.asarray(keys, dtype=np.float64)
    k = len(times)
    n_bones = keys.shape[1]
    if k < 2:
        z = np.zeros((0, n_bones, 3))
        return z, z
    stops = np.asarray(stops, bool).copy()
    stops[[0, -1]] = True
    dt = np.diff(times)
    v = chord_velocities(times, keys)  # (K-1, B, 3)
    # Unknowns: one per moving key, two per inner stop (its left and right tangent), one at
    # each end. Slot of the tangent at the end of segment i and at the start of segment i:
    dup = stops.copy()
    dup[[0, -1]] = False
    width = 1 + dup.astype(int)
    first_slot = np.concatenate([[0], np.cumsum(width)[:-1]])
    end_slot = first_slot[1:]  # the key's first (left) slot
    start_slot = first_slot[:-1] + (width[:-1] - 1)  # the key's last (right) slot
    n = int(width.sum())
    # banded storage, per bone: row 0 super-diagonal, row 1 diagonal, row 2 sub-diagonal
    ab = np.zeros((3, n))
    ab[1] = 1.0
    rhs = np.zeros((n, n_bones, 3))
    # a moving inner key: d1 m[k-1] + 2 (d0 + d1) m[k] + d0 m[k+1] = 3 (d1 v0 + d0 v1)
    inner = np.arange(1, k - 1)
    mv = inner[~stops[inner]]
    d0, d1 = dt[mv - 1], dt[mv]
    row = first_slot[mv]
    ab[1, row] = 2.0 * (d0 + d1)
    ab[0, row + 1] = d0
    ab[2, row - 1] = d1
    rhs[row] = 3.0 * (d1[:, None, None] * v[mv - 1] + d0[:, None, None] * v[mv])
    if correction is not None:
        rhs[row] += np.asarray(correction, dtype=np.float64)[mv]
    # natural end of the segment before a stop (the stop's left slot): m[k-1] + 2 m[k] = 3 v
    st = np.nonzero(stops)[0]
    left = st[st > 0]
    row = end_slot[left - 1]
    ab[1, row] = 2.0
    ab[2, row - 1] = 1.0
    rhs[row] = 3.0 * v[left - 1]
    # natural start of the segment after a stop (its right slot): 2 m[k] + m[k+1] = 3 v
    right = st[st < k - 1]
    row = start_slot[right]
    ab[1, row] = 2.0
    ab[0, row + 1] = 1.0
    rhs[row] = 3.0 * v[right]
    ab = np.repeat(ab[:, None, :], n_bones, axis=1)  # (3, B, n)
    if fixed is not None:
        fixed = np.asarray(fixed, bool)
        if fixed.ndim == 1:
            fixed = np.repeat(fixed[:, None], n_bones, axis=1)
        values = np.asarray(fixed_values, dtype=np.float64)
        # a fixed key takes its value on both sides (a fixed stop too: a closed loop that
        # ends in a hold keeps its periodic tangent into the hold)
        fk, fb = np.nonzero(fixed)
        on_right = fk < k - 1
        for rows, kk, bb in ((first_slot[fk], fk, fb),
                             (start_slot[fk[on_right]], fk[on_right], fb[on_right])):
            ab[1, bb, rows] = 1.0
            inside = rows > 0
            ab[2, bb[inside], rows[inside] - 1] = 0.0
            inside = rows < n - 1
            ab[0, bb[inside], rows[inside] + 1] = 0.0
            rhs[rows, bb] = values[kk, bb]
    # one system per bone, all of them stepped together row by row; a bone whose right-hand
    # side is zero throughout (it never moves, nothing fixed or corrected) has zero tangents,
    # and most of a sentence's bones (the face, the idle hand's fingers) are such bones
    sol = np.zeros((n_bones, n, 3))
    live = np.nonzero(np.abs(rhs).max(axis=(0, 2)) > 0.0)[0] if n else np.arange(0)
    if len(live):
        sol[live] = solve_tridiagonal_batch(ab[:, live], rhs[:, live].transpose(1, 0, 2))
    sol = sol.transpose(1, 0, 2)
    return sol[start_slot], sol[end_slot]


def acceleration_residuals(spline: QuaternionSpline) -> np.ndarray:
    """``(K, B, 3)`` at each moving key, the C² condition's residual on the fitted curve:
    ``Δ0 Δ1 / 2`` times the jump of the angular acceleration (in the spline's own time,
    i.e. divided by the key's pace squared), measured by one-sided second differences on
    each side in the key's frame; 0 at stops and ends. Added to :func:`run_tangents`'s
    right-hand side it removes most of the jump that rotations about several axes leave."""
    times = spline.times
    k = len(times)
    n_bones = spline.keys.shape[1]
    out = np.zeros((k, n_bones, 3))
    if k < 3:
        return out
    inner = np.arange(1, k - 1)
    d0, d1 = np.diff(times)[:-1], np.diff(times)[1:]
    h = np.minimum(d0, d1) / 64.0
    steps = np.arange(4)[None, :] * h[:, None]  # (I, 4)
    seg_l = np.repeat(inner - 1, 4)
    tau_l = (1.0 - steps / d0[:, None]).reshape(-1)
    seg_r = np.repeat(inner, 4)
    tau_r = (steps / d1[:, None]).reshape(-1)
    ql = spline.evaluate_segments(seg_l, tau_l).reshape(len(inner), 4, n_bones, 4)
    qr = spline.evaluate_segments(seg_r, tau_r).reshape(len(inner), 4, n_bones, 4)
    ql[:, 0] = spline.keys[inner]
    qr[:, 0] = spline.keys[inner]
    ref = rotation.conjugate(spline.keys[inner])[:, None]
    coef = np.array([2.0, -5.0, 4.0, -1.0])[None, :, None, None]
    hh = (h * h)[:, None, None]
    acc_l = np.sum(coef * 2.0 * quat_log(rotation.multiply(ref, ql)), axis=1) / hh
    acc_r = np.sum(coef * 2.0 * quat_log(rotation.multiply(ref, qr)), axis=1) / hh
    pace = spline.pace[inner]  # (I, B)
    ok = pace > 1e-9
    jump = np.where(ok[..., None], (acc_r - acc_l) / np.where(ok, pace * pace, 1.0)[..., None],
                    0.0)
    out[inner] = 0.5 * (d0 * d1)[:, None, None] * jump
    return out


@dataclass(frozen=True, eq=False)
class QuaternionSpline:
    """A C¹ rotation curve per bone through keyed poses (see the module docstring).

    Stops (keys the curve comes to rest at) keep the shape of the path that would pass
    through them and slow down along it: a segment's time is warped by a monotone cubic
    ``u(τ)`` with ``u' = 0`` at a stop and ``u' = 1`` at a moving key. So a circle that ends
    in a hold is still round, and the angular velocity is zero at every stop.

    Attributes:
        times: ``(K,) float64`` strictly increasing key times (s).
        keys: ``(K, B, 4) float64`` unit key rotations ``w x y z``, sign-aligned along time.
        moving: ``(K,) bool`` keys passed through at speed (the others are stops).
        velocities: ``(K, B, 3) float64`` angular velocity at each key (rad/s, bone frame).
        pace: ``(K, B) float64`` the time warp's speed factor at each key and bone (0 at
            stops, 1 at a key passed at the spline's own speed, up to 1.875 halfway through
            a stroke; 0 for a single bone that turns back at a key while the others go on).
        a, b, c: ``(K - 1, B, 3) float64`` the segments' half-angle Bézier increments.
    """

    times: np.ndarray
    keys: np.ndarray
    moving: np.ndarray
    velocities: np.ndarray
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    pace: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.pace is None:
            object.__setattr__(self, "pace", np.repeat(
                np.asarray(self.moving, np.float64)[:, None], self.keys.shape[1], axis=1))

    @classmethod
    def fit(
        cls,
        times: np.ndarray,
        keys: np.ndarray,
        *,
        stops: np.ndarray | None = None,
        linear: np.ndarray | None = None,
        velocities: np.ndarray | None = None,
        tangents: tuple[np.ndarray, np.ndarray] | None = None,
        pace: np.ndarray | None = None,
        limit: bool = True,
    ) -> QuaternionSpline:
        """Fit the curve.

        Args:
            times: ``(K,)`` strictly increasing key times in seconds.
            keys: ``(K, B, 4)`` unit quaternions ``w x y z`` (or ``(K, 4)`` for one bone).
            stops: ``(K,)`` bool, keys the motion comes to rest at (zero velocity; the path
                keeps its shape). Default: the first and last key, or none when ``velocities``
                are given.
            linear: ``(K - 1,)`` bool, segments travelled at constant angular speed along the
                shortest arc (their end tangents are the chord's; a key between two linear
                segments gets the mean).
            velocities: ``(K, B, 3)`` key tangents (rad/s, bone frame) to use instead of the C²
                solution over all keys (e.g. from :func:`key_velocities` per clip).
            tangents: ``(start, end)``, each ``(K - 1, B, 3)``: the tangents at each
                segment's two ends (:func:`run_tangents`), where a stop's two sides differ;
                at moving keys the two sides must agree. Overrides ``velocities``.
            pace: ``(K,)`` or ``(K, B)`` the time warp's speed factor at each key (or key
                and bone; default 1 at moving keys); stops are 0 whatever it says. A key's
                angular velocity is its tangent times its pace, on both sides.
            limit: apply the overshoot limiter (on by default).

        Raises:
            ValueError: for times that are not strictly increasing or keys of the wrong shape.
        """
        times = np.asarray(times, dtype=np.float64)
        keys = np.asarray(keys, dtype=np.float64)
        if keys.ndim == 2:
            keys = keys[:, None, :]
        if times.ndim != 1 or times.shape[0] < 1:
            raise ValueError("need at least one key time")
        if keys.ndim != 3 or keys.shape[-1] != 4 or keys.shape[0] != times.shape[0]:
            raise ValueError(f"keys must be (K, B, 4) with K = {times.shape[0]}, got {keys.shape}")
        dt = np.diff(times)
        if np.any(~(dt > 0.0)):
            raise ValueError("key times must be strictly increasing")
        keys = rotation.normalize(keys).copy()
        # Align signs along time so that the curve is continuous as quaternions, not only as
        # rotations (q and -q are the same rotation).
        for i in range(1, keys.shape[0]):
            flip = np.sum(keys[i - 1] * keys[i], axis=-1) < 0.0
            keys[i, flip] = -keys[i, flip]
        n_keys, n_bones = keys.shape[:2]
        if stops is None:
            stops = np.zeros(n_keys, bool)
            if velocities is None:
                stops[[0, -1]] = True
        else:
            stops = np.asarray(stops, bool).copy()
        if stops.shape != (n_keys,):
            raise ValueError(f"stops must have shape ({n_keys},)")
        moving = ~stops
        pace = moving.astype(np.float64) if pace is None else np.asarray(pace, np.float64)
        if pace.ndim == 1:
            pace = np.repeat(pace[:, None], n_bones, axis=1)
        if pace.shape != (n_keys, n_bones):
            raise ValueError(f"pace must have shape ({n_keys},) or ({n_keys}, {n_bones})")
        pace = np.where(moving[:, None], pace, 0.0)
        if n_keys == 1:
            empty = np.zeros((0, n_bones, 3))
            return cls(times, keys, moving, np.zeros((1, n_bones, 3)), empty, empty, empty,
                       pace)

        rel = rotation.multiply(rotation.conjugate(keys[:-1]), keys[1:])
        v = 2.0 * quat_log(rel) / dt[:, None, None]
        sides = None
        if tangents is not None:
            sides = tuple(np.asarray(x, dtype=np.float64).reshape(n_keys - 1, n_bones, 3)
                          for x in tangents)
            g = np.concatenate([sides[0], sides[1][-1:]])
        elif velocities is None:
            g = _solve_tangents(dt, v, np.zeros(n_keys, bool), np.zeros((n_keys, n_bones, 3)))
        else:
            g = np.asarray(velocities, dtype=np.float64).reshape(n_keys, n_bones, 3).copy()
        lin = np.zeros(n_keys - 1, bool) if linear is None else np.asarray(linear, bool)
        if lin.shape != (n_keys - 1,):
            raise ValueError(f"linear must have shape ({n_keys - 1},)")
        if limit:
            start, end = _limit_tangents(g, v, moving, sides)
        elif sides is not None:
            start, end = sides[0].copy(), sides[1].copy()
        else:
            start, end = g[:-1].copy(), g[1:].copy()
        if lin.any():
            # Constant speed: chord tangents at both ends (exactly the slerp); a moving key
            # shared with a smooth neighbour gets the chord too, so its velocity stays
            # continuous, and one between two linear segments gets their mean.
            count = np.zeros(n_keys)
            acc = np.zeros((n_keys, n_bones, 3))
            seg = np.nonzero(lin)[0]
            np.add.at(acc, seg, v[seg])
            np.add.at(acc, seg + 1, v[seg])
            np.add.at(count, seg, 1)
            np.add.at(count, seg + 1, 1)
            shared = np.where(count[:, None, None] > 0, acc / np.maximum(count, 1)[:, None, None],
                              0.0)
            touched = count > 0
            start = np.where((touched[:-1] & moving[:-1])[:, None, None], shared[:-1], start)
            end = np.where((touched[1:] & moving[1:])[:, None, None], shared[1:], end)
            start[seg] = np.where(moving[seg, None, None], start[seg], v[seg])
            end[seg] = np.where(moving[seg + 1, None, None], end[seg], v[seg])

        # Where a bone comes to rest (a stop, or a key it turns back at: pace 0), its side's
        # tangent is the path's shape only, and nothing above bounds its part across the
        # chord: from a lengthened segment (the increment grows with its time) it wound the
        # bone through whole turns between two slow keys, and the soft limits flipped it
        # (980 rad/s, found by test_timeline_properties). Across the chord, a resting
        # side's increment may not exceed the chord's own half-angle or _ACROSS_FLOOR,
        # whichever is larger (so ordinary curved strokes keep their shape).
        speed = np.linalg.norm(v, axis=-1, keepdims=True)
        unit = np.where(speed > 1e-9, v / np.maximum(speed, 1e-300), 0.0)
        cap = np.maximum(3.0 * speed, 6.0 * _ACROSS_FLOOR / dt[:, None, None])
        start = np.where((pace[:-1] == 0.0)[..., None], _across_bounded(start, unit, cap),
                         start)
        end = np.where((pace[1:] == 0.0)[..., None], _across_bounded(end, unit, cap), end)
        a = start * (dt[:, None, None] / 6.0)
        c = end * (dt[:, None, None] / 6.0)
        # b = log(exp(-a) ⊗ q0⁻¹ ⊗ q3 ⊗ exp(-c))
        mid = rotation.multiply(rotation.multiply(quat_exp(-a), rel), quat_exp(-c))
        b = quat_log(mid)
        vel = np.zeros((n_keys, n_bones, 3))
        vel[:-1] = start
        vel[-1] = end[-1]
        vel *= pace[:, :, None]
        return cls(times, keys, moving, vel, a, b, c, pace)

    @property
    def duration(self) -> float:
        """Seconds from the first key to the last."""
        return float(self.times[-1] - self.times[0])

    def segment_at(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(segment index, τ in [0, 1])`` for times ``t`` (clamped to the key range)."""
        t = np.asarray(t, dtype=np.float64)
        n_seg = len(self.times) - 1
        seg = np.clip(np.searchsorted(self.times, t, side="right") - 1, 0, max(n_seg - 1, 0))
        if n_seg == 0:
            return seg, np.zeros_like(t)
        t0 = self.times[seg]
        tau = np.clip((t - t0) / (self.times[seg + 1] - t0), 0.0, 1.0)
        return seg, tau

    def evaluate(self, t: np.ndarray) -> np.ndarray:
        """``(..., B, 4)`` unit rotations at times ``t`` (``(...)``, clamped to the keys).

        Exactly the key at a key's time; before the first key the first, after the last the
        last.
        """
        t = np.asarray(t, dtype=np.float64)
        if len(self.times) == 1:
            return np.broadcast_to(self.keys[0], t.shape + self.keys.shape[1:]).copy()
        flat = t.reshape(-1)
        out = np.empty(flat.shape + self.keys.shape[1:])
        # in chunks, so that the temporaries stay small for a long timeline sampled at once
        step = max(1, 65536 // max(1, self.keys.shape[1]))
        for lo in range(0, len(flat), step):
            seg, tau = self.segment_at(flat[lo : lo + step])
            out[lo : lo + step] = self.evaluate_segments(seg, tau)
        return out.reshape(t.shape + self.keys.shape[1:])

    def peak_speeds(self, probes: int = 17, chunk: int = 16384,
                    segments: np.ndarray | None = None) -> np.ndarray:
        """``(K - 1,)`` the fastest any bone turns on each segment (rad/s), from ``probes``
        evenly spaced samples per segment (a slight underestimate of the true peak); of the
        ``segments`` listed only, when given: ``(len(segments),)``.

        Only the (segment, bone) pairs that move are evaluated, ``chunk`` at a time, so this
        stays cheap and bounded in memory for long timelines. A segment's peak depends on
        its own key, coefficients, paces and duration only, the same to the bit whichever
        segments are evaluated with it (the speed-limited fit samples only the segments a
        round changed).
        """
        n_seg = len(self.times) - 1
        if segments is None:
            segments = np.arange(max(n_seg, 0))
        segments = np.asarray(segments, dtype=np.intp)
        peak = np.zeros(len(segments))
        if n_seg <= 0 or len(segments) == 0:
            return peak
        a, b, c = self.a[segments], self.b[segments], self.c[segments]
        moves = (
            (np.abs(a).max(axis=-1) > 0)
            | (np.abs(b).max(axis=-1) > 0)
            | (np.abs(c).max(axis=-1) > 0)
        )
        row, bone = np.nonzero(moves)
        seg = segments[row]
        tau = np.linspace(0.0, 1.0, probes)
        dt = np.diff(self.times)
        for lo in range(0, len(seg), chunk):
            s_, b_ = seg[lo : lo + chunk], bone[lo : lo + chunk]
            u = _warp(tau[None, :], self.pace[s_, b_, None],
                      self.pace[s_ + 1, b_, None])[..., None]
            om = 1.0 - u
            q = rotation.multiply(
                self.keys[s_, b_][:, None], quat_exp((1.0 - om * om * om) * self.a[s_, b_][:, None])
            )
            q = rotation.multiply(q, quat_exp(u * u * (3.0 - 2.0 * u) * self.b[s_, b_][:, None]))
            q = rotation.multiply(q, quat_exp(u * u * u * self.c[s_, b_][:, None]))
            q /= np.linalg.norm(q, axis=-1, keepdims=True)
            step = rotation.angle_between(q[:, :-1], q[:, 1:]).max(axis=1)
            speed = step / (dt[s_] * (tau[1] - tau[0]))
            np.maximum.at(peak, row[lo : lo + chunk], speed)
        return peak

    def evaluate_segments(self, seg: np.ndarray, tau: np.ndarray,
                          bones: np.ndarray | None = None) -> np.ndarray:
        """``(..., B, 4)`` rotations at time fraction ``tau`` ``(...)`` of segments ``seg``
        (of the ``bones`` listed only, when given: ``(..., len(bones), 4)``)."""
        seg = np.asarray(seg)
        tau = np.asarray(tau, dtype=np.float64)
        sel = slice(None) if bones is None else np.asarray(bones)
        u = _warp(tau[..., None], self.pace[seg][..., sel], self.pace[seg + 1][..., sel])[
            ..., None]
        om = 1.0 - u
        b1 = 1.0 - om * om * om
        b2 = u * u * (3.0 - 2.0 * u)
        b3 = u * u * u
        keys = self.keys[seg][..., sel, :]
        q = rotation.multiply(keys, quat_exp(b1 * self.a[seg][..., sel, :]))
        q = rotation.multiply(q, quat_exp(b2 * self.b[seg][..., sel, :]))
        q = rotation.multiply(q, quat_exp(b3 * self.c[seg][..., sel, :]))
        q /= np.linalg.norm(q, axis=-1, keepdims=True)
        # at τ = 0 give the key itself, bit for bit (the product may be an ulp off)
        at_key = tau == 0.0
        if np.any(at_key):
            q[at_key] = keys[at_key]
        return q
