"""Hand placement: closed-form arm IK with a natural posture, vectorised over many targets.

The chain of one side ``s`` (``P`` right, ``L`` left) is ``sRameno`` (shoulder girdle, if the
skeleton has it), ``sPaze`` (shoulder joint, upper arm), ``sPredlokti`` (elbow, forearm) and
``sZapesti`` (wrist, hand). Given a target point for the wrist joint in model space (or for a
point of the hand, ``hand_point``: the timeline places the centre of the palm,
:func:`palm_centre`), :func:`solve_arms` (arrays of targets, either arm) and :func:`solve_arm`
(one target) return the bones' keyframe-relative rotations (design §2: a bone's local rotation
is ``rest_local ⊗ q``). The solve is analytic (Tolani, Goswami & Badler 2000: the elbow's
flexion from the shoulder–wrist distance, then one free *swivel angle* of the elbow about the
shoulder–wrist line), with the posture rules of :mod:`signtrans.motion.posture`:

* **girdle** (``Rameno``): elevates and protracts with the arm's elevation toward the target
  (:func:`~signtrans.motion.posture.girdle_rotation`, about 1° per 2°), which moves the
  shoulder joint before the arm is solved;
* **elbow** (``Predlokti``): a pure flexion about the joint's X axis within 0…145°, in closed
  form, so that the shoulder–wrist distance is the target's; out of reach, the nearest
  distance the elbow allows (straight arm, or fully bent), on the shoulder–target line. A
  key without contact (``contact=False``) bends it no further than 141°
  (:data:`ELBOW_FREE_FLEX`, the soft end range's onset): solved further, the forearm is
  straightened to it with the upper arm kept;
* **swivel**: 0 is the elbow straight below the shoulder–wrist line (in the plane through that
  line and the trunk's vertical), positive turns it outward. People hold the elbow low and a
  little out (Soechting & Flanders 1989; Kondo 1991), and turn it further only where the hand's
  orientation would otherwise bend the wrist past its range. Each target's swivel minimises a
  posture cost over a fixed grid of angles (vectorised, no iterative search) refined by a
  parabola through the best three: distance from the preferred swivel (``swivel``, 20° out by
  default), the wrist's distance from neutral, and large penalties for any joint beyond its
  limit and for an elbow above the shoulder (unless the target is above the head);
* **hand** (``Zapesti``): if a palm and/or finger direction is asked for, the hand is turned to
  it (the hand's rest frame: fingers along +Y, palm normal along +Z). Pronation/supination,
  the part of that turn about the forearm's own axis, is shared by the forearm and the wrist as
  the radius and ulna share it (:data:`~signtrans.motion.posture.FOREARM_TWIST_SHARE`), within
  ±80° together; what would still bend the wrist past its limits is clamped
  (:func:`~signtrans.motion.posture.limit_wrist`), so the hand faces as near as it can
  (:attr:`ArmSolution.limited`). A wrist rotation kept from the pose is clamped the same way.

A placed point of the hand (``hand_point``) depends on the hand's orientation, which depends on
the arm unless both ``palm`` and ``fingers`` fix it (and no limit clamps it): a few fixed-point
passes with the swivel fixed settle it (to 1e-9 m within reach).
"""

from __future__ import annotations

import math
import weakref
from collections import OrderedDict
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from .. import rotation
from ..character.model import Skeleton
from ..errors import ModelError
from . import posture

__all__ = [
    "ArmSolution",
    "ArmSolutions",
    "solve_arm",
    "solve_arms",
    "palm_centre",
    "DEFAULT_SWIVEL",
    "ELBOW_CLEARANCE",
    "ELBOW_FREE_FLEX",
    "ELBOW_MAX_FLEX",
    "FOREARM_MAX_TWIST",
    "SiteResolver",
    "resolve_site",
]

#: Preferred outward turn of the elbow from straight below the shoulder–wrist line (radians).
DEFAULT_SWIVEL = math.radians(20.0)
#: Elbow flexion range (reference/anatomy.md: 0–145°).
ELBOW_MAX_FLEX = math.radians(posture.ELBOW_FLEX)
#: The most a key without contact (``contact=False``) bends the elbow: the soft end range's
#: onset, ``ELBOW_FLEX − SOLVE_MARGIN`` (141°). A key held between the onset and the limit
#: leaves the timeline's soft range no room, and the spline between two such keys went past
#: the limit (PROFESOR 147.9°); only a touch needs the last degrees of the reach (solved
#: within the onset, HLEDAT's fist stayed 2.31 cm off its touch). docs/motion.md.
ELBOW_FREE_FLEX = math.radians(posture.ELBOW_FLEX - posture.SOLVE_MARGIN)
#: The forearm bone's pronation/supination, each way (its share of the ±80° of the forearm
#: and wrist together).
FOREARM_MAX_TWIST = math.radians(posture.FOREARM_TWIST_SHARE
                                  * (posture.PRONATION - posture.SOLVE_MARGIN))

#: The swivel angles tried for each target (radians): from straight below to nearly
#: horizontal-out; past 85° the elbow would rise above the shoulder–wrist line.
_SWIVELS = np.radians(np.arange(0.0, 80.1, 10.0))
_SWIVEL_STEP = math.radians(10.0)
#: Posture cost weights: per (30°)² of swivel away from the preferred one; per degree² beyond
#: a limit; per (1 cm)² of elbow above the shoulder (the elbow rule outweighs the wrist by far: a
#: clamped wrist is the lesser fault). Where the preferred swivel breaks nothing its cost is
#: 0, the least there is: most targets need no search.
_W_SWIVEL, _W_LIMIT, _W_ELBOW = 1.0, 1.0, 1.0e5
#: How far below the shoulder (m) the elbow must come, at the swivel chosen anew, for the
#: girdle's protraction to be drawn back where it stood above it (:func:`_drawn_back`): the
#: spline between keys rises a little above them.
ELBOW_CLEARANCE = 0.01
#: The shares of the girdle's protraction tried there (1: the rhythm's own).
_PROTRACTIONS = np.linspace(1.0, 0.0, 11)
#: ... and the least kept where the elbow is already below the shoulder at the rhythm's own
_HALF_BACK = 0.5

_X = np.array([1.0, 0.0, 0.0])
_Y = np.array([0.0, 1.0, 0.0])
_Z = np.array([0.0, 0.0, 1.0])

#: ``(location, hand, joint_positions (n, 3), absolute_rotations (n, 4)) -> (3,)`` model-space
#: point of a named body site for that hand in the current pose.
SiteResolver = Callable[[str, str, np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True, eq=False)
class ArmSolution:
    """The result of :func:`solve_arm`.

    Attributes:
        rotations: ``{"sRameno", "sPaze", "sPredlokti", "sZapesti"} -> (4,) float64``
            keyframe-relative rotations, ``w x y z`` (no girdle bone if the skeleton has none).
        wrist: ``(3,) float64`` where the wrist joint ends up (model space).
        target: ``(3,) float64`` the point asked for.
        reachable: whether the target is within the arm's reach (then the placed point is
            on it).
        placed: ``(3,) float64`` where ``hand_point`` ended up, or ``None``.
        limited: whether a joint limit kept the hand from the asked orientation.
    """

    rotations: dict[str, np.ndarray]
    wrist: np.ndarray
    target: np.ndarray
    reachable: bool
    placed: np.ndarray | None = None
    limited: bool = False

    @property
    def point(self) -> np.ndarray:
        """Where the placed point ended up: ``placed``, or the wrist when that was the point."""
        return self.wrist if self.placed is None else self.placed

    @property
    def error(self) -> float:
        """Distance in model units between the placed point and the target."""
        return float(np.linalg.norm(self.point - self.target))


@dataclass(frozen=True, eq=False)
class ArmSolutions:
    """The result of :func:`solve_arms` for ``N`` targets.

    Attributes:
        hands: ``N`` ``"P"``/``"L"``.
        bones: ``(N, 4) intp`` skeleton indices of the girdle (``-1`` if none), upper arm,
            forearm and hand bone of each row.
        rotations: ``(N, 4, 4) float64`` their keyframe-relative rotations, ``w x y z``.
        wrist: ``(N, 3)`` where each wrist joint ends up.
        point: ``(N, 3)`` where each placed point ends up (the wrist without a hand point).
        target: ``(N, 3)`` the points asked for.
        reachable: ``(N,) bool``.
        limited: ``(N,) bool`` a joint limit kept the hand from the asked orientation.
        swivel: ``(N,)`` the chosen swivel angles (radians).
    """

    hands: tuple[str, ...]
    bones: np.ndarray
    rotations: np.ndarray
    wrist: np.ndarray
    point: np.ndarray
    target: np.ndarray
    reachable: np.ndarray
    limited: np.ndarray
    swivel: np.ndarray

    def __len__(self) -> int:
        return len(self.hands)

    def apply(self, poses: np.ndarray) -> np.ndarray:
        """``(N, n_bones, 4)``: a copy of ``poses`` (``(n_bones, 4)`` or ``(N, n_bones, 4)``)
        with each row's arm bones set."""
        out = np.array(np.broadcast_to(poses, (len(self),) + np.shape(poses)[-2:]))
        rows = np.arange(len(self))
        for j in range(4):
            ok = self.bones[:, j] >= 0
            out[rows[ok], self.bones[ok, j]] = self.rotations[ok, j]
        return out

    def solution(self, i: int, skeleton: Skeleton, with_point: bool = True) -> ArmSolution:
        """Row ``i`` as an :class:`ArmSolution`."""
        rot = {skeleton.names[b]: self.rotations[i, j].copy()
               for j, b in enumerate(self.bones[i]) if b >= 0}
        return ArmSolution(rot, self.wrist[i].copy(), self.target[i].copy(),
                           bool(self.reachable[i]), self.point[i].copy() if with_point else None,
                           bool(self.limited[i]))


# ---------------------------------------------------------------------------------- vectors

def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.sum(a * b, axis=-1)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-300)


def _perp(v: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """The part of ``v`` perpendicular to the unit ``axis`` (broadcasting)."""
    return v - _dot(v, axis)[..., None] * axis


#: ``a × b`` over the last axis (broadcasting), without np.cross's overhead; the inverse of
#: a unit quaternion.
_cross = rotation._cross
_conj = rotation.conjugate


def _axis_angle(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """``(..., 4)`` rotations by ``angle`` about unit ``axis`` (broadcasting)."""
    half = 0.5 * np.asarray(angle, dtype=np.float64)[..., None]
    axis, half = np.broadcast_arrays(axis, half)
    return np.concatenate([np.cos(half[..., :1]), np.sin(half) * axis], axis=-1)


def _min_rotation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(..., 4)`` the smallest rotations taking unit vectors a to unit vectors b."""
    a, b = np.broadcast_arrays(a, b)
    c = _dot(a, b)
    q = np.concatenate([(1.0 + c)[..., None], _cross(a, b)], axis=-1)
    opposite = c < -1.0 + 1e-12
    if np.any(opposite):
        # opposite vectors: half a turn about any axis perpendicular to a
        other = np.where((np.abs(a[..., 0]) < 0.9)[..., None], _X, _Y)
        half = np.concatenate([np.zeros(c.shape + (1,)), _unit(_cross(a, other))], axis=-1)
        q = np.where(opposite[..., None], half, q)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def _frame_rotation(src_p, src_s, dst_p, dst_s) -> np.ndarray:
    """``(..., 4)`` the rotation taking ``src_p`` onto the direction of ``dst_p`` and the
    plane of (``src_p``, ``src_s``) onto that of (``dst_p``, ``dst_s``)."""
    p = _unit(dst_p)
    q1 = _min_rotation(_unit(src_p), p)
    s1 = _perp(rotation.rotate(q1, src_s), p)
    ds = _perp(dst_s, p)
    theta = np.arctan2(_dot(p, _cross(s1, ds)), _dot(s1, ds))
    return rotation.multiply(_axis_angle(p, theta), q1)


def _hand_frame(palm: np.ndarray, fingers: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """``(..., 4)`` absolute hand rotations with +Y along ``fingers`` and +Z toward ``palm``
    (``fallback`` palm directions where the palm is along the fingers)."""
    f = _unit(fingers)
    pm = _perp(palm, f)
    bad = np.linalg.norm(pm, axis=-1) < 1e-9
    if np.any(bad):
        pm = np.where(bad[..., None], _perp(fallback, f), pm)
    return _frame_rotation(_Y, _Z, f, pm)


# ---------------------------------------------------------------------------------- chains

def _chain(skeleton: Skeleton, hand: str) -> tuple[int, int, int]:
    if hand not in ("P", "L"):
        raise ModelError(f"hand must be 'P' or 'L', not {hand!r}")
    names = (f"{hand}Paze", f"{hand}Predlokti", f"{hand}Zapesti")
    try:
        s, e, w = (skeleton.index(n) for n in names)
    except KeyError as exc:
        raise ModelError(
            "the skeleton has no such arm bone (needed for hand placement)", item=exc.args[0]
        ) from None
    if skeleton.parents[e] != s or skeleton.parents[w] != e:
        raise ModelError(
            f"{names[0]} → {names[1]} → {names[2]} is not a parent chain", item=names[1]
        )
    return s, e, w


@dataclass(frozen=True, eq=False)
class _Arm:
    """One arm's constant geometry (see :func:`_arm`)."""

    hand: str
    girdle: int  # the Rameno bone, or -1
    s: int
    e: int
    w: int
    path: tuple[int, ...]  # root … the trunk bone (the girdle's parent, or the arm's)
    trunk_rest: np.ndarray  # (4,) the trunk bone's absolute rotation at rest
    t_e: np.ndarray
    t_w: np.ndarray
    m_e: np.ndarray
    m_w: np.ndarray
    l1: float
    l2: float
    coef: tuple[float, float, float]  # |shoulder→wrist|² = c + a cos φ + b sin φ
    fore_axis: np.ndarray  # the forearm's axis in its frame
    a_w: np.ndarray  # the same axis in the hand's rest frame
    outward: float  # −1 for P (the avatar's right is −x), +1 for L
    min_reach: float  # the shoulder–wrist distance with the elbow fully bent


_ARMS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _arm(skeleton: Skeleton, hand: str, girdle: bool = True) -> _Arm:
    cache = _ARMS.setdefault(skeleton, {})
    key = (hand, girdle)
    if key in cache:
        return cache[key]
    s, e, w = _chain(skeleton, hand)
    parents = skeleton.parents
    g = int(parents[s])
    if not (g >= 0 and skeleton.names[g] == f"{hand}Rameno" and girdle):
        g = -1
    top = int(parents[g]) if g >= 0 else int(parents[s])
    path: list[int] = []
    b = top
    while b >= 0:
        if len(path) == len(parents):  # a hand-built skeleton with a parent loop
            raise ModelError("the bone's parents form a loop: it has no root",
                             item=skeleton.names[w])
        path.append(b)
        b = int(parents[b])
    path.reverse()
    trunk_rest = rotation.IDENTITY
    for b in path:
        trunk_rest = rotation.multiply(trunk_rest, skeleton.rotation[b])
    t_e = np.asarray(skeleton.translation[e], dtype=np.float64)
    t_w = np.asarray(skeleton.translation[w], dtype=np.float64)
    m_e = np.asarray(skeleton.rotation[e], dtype=np.float64)
    m_w = np.asarray(skeleton.rotation[w], dtype=np.float64)
    l1, l2 = float(np.linalg.norm(t_e)), float(np.linalg.norm(t_w))
    if l1 < 1e-9 or l2 < 1e-9:
        raise ModelError("the upper arm or forearm has zero length", item=skeleton.names[e])
    p = rotation.rotate(_conj(m_e), t_e)
    r = t_w
    coef = (l1 * l1 + l2 * l2 + 2.0 * p[0] * r[0], 2.0 * (p[1] * r[1] + p[2] * r[2]),
            2.0 * (p[2] * r[1] - p[1] * r[2]))
    fore_axis = t_w / l2
    min_reach = math.sqrt(max(coef[0] + coef[1] * math.cos(ELBOW_MAX_FLEX)
                              + coef[2] * math.sin(ELBOW_MAX_FLEX), 0.0))
    arm = _Arm(hand, g, s, e, w, tuple(path), trunk_rest, t_e, t_w, m_e, m_w, l1, l2, coef,
               fore_axis, rotation.rotate(_conj(m_w), fore_axis),
               -1.0 if hand == "P" else 1.0, min_reach)
    cache[key] = arm
    return arm


# ---------------------------------------------------------------------------------- solving

@dataclass
class _Base:
    """Per-row state of one arm before the swivel is chosen (all ``(N, …)``)."""

    shoulder: np.ndarray
    w_s: np.ndarray  # the upper arm's rest orientation in the current pose
    q_r: np.ndarray | None
    q_e: np.ndarray
    wia: np.ndarray  # the wrist in the upper arm's (posed) frame
    axis: np.ndarray
    down: np.ndarray
    side: np.ndarray
    up: np.ndarray
    along: np.ndarray
    radius: np.ndarray
    reach_ok: np.ndarray
    above_head: np.ndarray
    pref: np.ndarray  # the preferred swivel
    outward: np.ndarray  # +1 where a positive turn about ``axis`` takes the elbow outward
    back: np.ndarray  # the share of the girdle's protraction kept (ELBOW_CLEARANCE)
    upper0: np.ndarray | None = None  # the upper arm's absolute rotation at swivel 0
    hand0: np.ndarray | None = None  # the hand's rest frame then


def _trunk(arm: _Arm, poses: np.ndarray, skeleton: Skeleton):
    """``(t, q)`` the trunk bone's absolute translation ``(N, 3)`` and rotation ``(N, 4)``."""
    n = len(poses)
    t = np.zeros((n, 3))
    q = rotation.identity(n)
    for b in arm.path:
        local = rotation.multiply(skeleton.rotation[b], poses[:, b])
        t = t + rotation.rotate(q, np.broadcast_to(skeleton.translation[b], (n, 3)))
        q = rotation.multiply(q, local)
    return t, q


def _base(arm: _Arm, skeleton: Skeleton, wt, t_top, q_top, head_top, pref,
          back: np.ndarray) -> _Base:
    """The rows' arms before the swivel is chosen; ``back`` ``(N,)`` the shares of the
    girdle's protraction kept (1: the rhythm's own; :func:`_drawn_back`)."""
    n = len(wt)
    delta = rotation.multiply(q_top, _conj(arm.trunk_rest))
    down_t = rotation.rotate(delta, np.broadcast_to([0.0, 0.0, -1.0], (n, 3)))
    fwd_t = rotation.rotate(delta, np.broadcast_to([0.0, -1.0, 0.0], (n, 3)))
    out_t = rotation.rotate(delta, np.broadcast_to([arm.outward, 0.0, 0.0], (n, 3)))
    q_r = None
    if arm.girdle >= 0:
        g = arm.girdle
        p_r = t_top + rotation.rotate(q_top, np.broadcast_to(skeleton.translation[g], (n, 3)))
        w_r = rotation.multiply(q_top, skeleton.rotation[g])
        t_s = np.broadcast_to(skeleton.translation[arm.s], (n, 3))
        shoulder0 = p_r + rotation.rotate(w_r, t_s)
        # the girdle follows the arm's elevation toward the wrist's target
        d = _unit(wt - shoulder0)
        elevation = np.degrees(np.arccos(np.clip(_dot(d, down_t), -1.0, 1.0)))
        horizontal = _perp(d, down_t)
        forward = np.maximum(_dot(horizontal, fwd_t), 0.0) / np.maximum(
            np.linalg.norm(horizontal, axis=-1), 1e-9)
        # ... but never so far that the hand's target comes nearer than the bent elbow allows
        # (the cheek, the chin): then as much of the rhythm as leaves it within reach
        q_r = posture.girdle_rotation(arm.hand, elevation, forward)
        posed_r = rotation.multiply(w_r, q_r)
        shoulder = p_r + rotation.rotate(posed_r, t_s)
        near = np.linalg.norm(wt - shoulder, axis=-1) < arm.min_reach - 1e-12
        scale = np.ones(n)
        rows = np.arange(n)
        if np.any(near):
            fractions = np.array([1.0, 0.75, 0.5, 0.25, 0.0])
            q_f = posture.girdle_rotation(arm.hand, elevation[:, None], forward[:, None],
                                          fractions)
            posed_f = rotation.multiply(w_r[:, None], q_f)
            shoulder_f = p_r[:, None] + rotation.rotate(posed_f, t_s[:, None])
            far = np.linalg.norm(wt[:, None] - shoulder_f, axis=-1) >= arm.min_reach - 1e-12
            far[:, -1] = True
            pick = np.argmax(far, axis=1)
            q_r = np.where(near[:, None], q_f[rows, pick], q_r)
            shoulder = np.where(near[:, None], shoulder_f[rows, pick], shoulder)
            posed_r = np.where(near[:, None], posed_f[rows, pick], posed_r)
            scale = np.where(near, fractions[pick], 1.0)
        # the girdle's protraction drawn back where _drawn_back chose it (a hand close in
        # front of the face); the passes that settle the hand point keep the first pass's
        # share: choosing it again for each nudged target moves the shoulder under the held
        # swivel
        chosen = np.asarray(back, dtype=np.float64)
        lift = chosen < 1.0
        if np.any(lift):
            sub = np.nonzero(lift)[0]
            q_r[sub] = posture.girdle_rotation(arm.hand, elevation[sub], forward[sub],
                                               scale[sub], chosen[sub])
            posed_r[sub] = rotation.multiply(w_r[sub], q_r[sub])
            shoulder[sub] = p_r[sub] + rotation.rotate(posed_r[sub], t_s[sub])
        w_s = rotation.multiply(posed_r, skeleton.rotation[arm.s])
    else:
        chosen = np.ones(n)
        shoulder = t_top + rotation.rotate(q_top, np.broadcast_to(skeleton.translation[arm.s],
                                                                 (n, 3)))
        w_s = rotation.multiply(q_top, skeleton.rotation[arm.s])

    # elbow flexion in closed form: the φ in [0, max] whose reach is nearest the distance
    c0, a0, b0 = arm.coef
    to_target = wt - shoulder
    dist = np.linalg.norm(to_target, axis=-1)
    amp = math.hypot(a0, b0)
    cands = [np.zeros(n), np.full(n, ELBOW_MAX_FLEX)]
    if amp > 1e-15:
        acos = np.arccos(np.clip((dist * dist - c0) / amp, -1.0, 1.0))
        phase = math.atan2(b0, a0)
        for sign in (1.0, -1.0):
            cands.append(np.remainder(phase + sign * acos + math.pi, 2.0 * math.pi) - math.pi)
    phis = np.stack(cands, axis=-1)  # (N, 4)
    valid = (phis >= 0.0) & (phis <= ELBOW_MAX_FLEX)
    reach = np.sqrt(np.maximum(c0 + a0 * np.cos(phis) + b0 * np.sin(phis), 0.0))
    err = np.where(valid, np.round(np.abs(reach - dist[:, None]), 12), np.inf)
    best = err.min(axis=-1, keepdims=True)
    # ties: the least bent
    phi = np.min(np.where(err == best, phis, np.inf), axis=-1)
    q_e = _axis_angle(_X, phi)
    wia = arm.t_e + rotation.rotate(rotation.multiply(arm.m_e, q_e), arm.t_w)
    d = np.linalg.norm(wia, axis=-1)
    reach_ok = np.abs(d - dist) <= 1e-9 * np.maximum(1.0, dist)

    # the shoulder–wrist line; at the shoulder itself, straight down
    near = dist <= 1e-9
    axis = np.where(near[:, None], down_t, to_target / np.maximum(dist, 1e-300)[:, None])
    down = _perp(down_t, axis)
    flat = np.linalg.norm(down, axis=-1) < 1e-6
    down = _unit(np.where(flat[:, None], _perp(out_t, axis), down))
    side = _cross(axis, down)
    flip = _dot(side, out_t) < 0.0
    side = np.where(flip[:, None], -side, side)
    along = _dot(wia, arm.t_e) / d
    radius = np.sqrt(np.maximum(arm.l1 * arm.l1 - along * along, 0.0))
    above = wt[:, 2] > head_top if head_top is not None else np.zeros(n, bool)
    return _Base(shoulder, w_s, q_r, q_e, wia, axis, down, side, -down_t, along, radius,
                 reach_ok, above, pref, np.where(flip, -1.0, 1.0), chosen)


def _evaluate(arm: _Arm, skeleton: Skeleton, base: _Base, psi: np.ndarray, mode: np.ndarray,
              want: np.ndarray, pose_w: np.ndarray):
    """Every row at the swivels ``psi`` ``(N, K)``: ``(cost (N, K), q_s, q_e, q_w, hand
    (N, K, 4))``, before the wrist's clamp. ``mode`` ``(N,)``: 0 keep the wrist, 1 palm only,
    2 fingers only, 3 both (``want`` ``(N, 4)`` the hand's absolute rotation), with ``want``
    ``(N, 3)`` the palm or finger direction for 1 and 2 in its first three columns."""
    b = base
    if b.upper0 is None:
        # the arm at swivel 0 (elbow straight below the shoulder–wrist line), once per base
        inv_ws = _conj(b.w_s)
        axis_local = rotation.rotate(inv_ws, b.axis)
        elbow_local = rotation.rotate(inv_ws, b.along[:, None] * b.axis + b.radius[:, None] * b.down)
        straight = (b.radius <= 1e-6 * arm.l1)[:, None]
        # A straight arm is oriented by the way the elbow would go when it starts to bend
        # (behind the shoulder–wrist line, opposite to the forearm's flexion direction, its
        # rest +Z).
        src_sec = np.where(straight, -rotation.rotate(arm.m_e, _Z), arm.t_e)
        dst_sec = np.where(straight, rotation.rotate(inv_ws, b.down), elbow_local)
        b.upper0 = rotation.multiply(b.w_s, _frame_rotation(b.wia, src_sec, axis_local, dst_sec))
        b.hand0 = rotation.multiply(rotation.multiply(b.upper0, rotation.multiply(arm.m_e, b.q_e)), arm.m_w)
    # Tolani's swivel: turning the elbow by ψ about the shoulder–wrist line turns the whole
    # arm about that line, so every candidate is the swivel-0 arm behind one rotation
    turn = _axis_angle(b.axis[:, None], b.outward[:, None] * psi)  # (N, K, 4)
    upper = rotation.multiply(turn, b.upper0[:, None])
    q_s = rotation.multiply(_conj(b.w_s)[:, None], upper)
    hand_rest = rotation.multiply(turn, b.hand0[:, None])

    current = rotation.multiply(hand_rest, pose_w[:, None])
    hand = current
    m = mode[:, None, None]
    if np.any(mode == 3):
        hand = np.where(m == 3, want[:, None], hand)
    if np.any(mode == 1):
        # a palm alone: the fingers continue the forearm as far as the palm lets them (a
        # straight wrist; the forearm's twist turns the palm)
        along = rotation.rotate(hand_rest, np.broadcast_to(_Y, hand_rest.shape[:-1] + (3,)))
        palm_dir = np.broadcast_to(want[:, None, :3], along.shape)
        current_palm = rotation.rotate(current, np.broadcast_to(_Z, along.shape))
        hand = np.where(m == 1, _hand_frame(palm_dir, _perp(along, _unit(palm_dir)) + 1e-9
                                            * current_palm, current_palm), hand)
    if np.any(mode == 2):
        # fingers alone: the least turn of the hand that points them
        cur = rotation.rotate(current, np.broadcast_to(_Y, current.shape[:-1] + (3,)))
        turn = _min_rotation(cur, np.broadcast_to(_unit(want[:, None, :3]), cur.shape))
        hand = np.where(m == 2, rotation.multiply(turn, current), hand)
    q_w = rotation.canonical(rotation.multiply(_conj(hand_rest), hand))
    # pronation/supination: the twist about the forearm's axis, shared with the forearm
    tau = 2.0 * np.arctan2(_dot(q_w[..., 1:], arm.a_w), q_w[..., 0])
    tau = np.remainder(tau + math.pi, 2.0 * math.pi) - math.pi
    tau_f = np.clip(posture.FOREARM_TWIST_SHARE * tau, -FOREARM_MAX_TWIST, FOREARM_MAX_TWIST)
    tau_f = np.where(mode[:, None] == 0, 0.0, tau_f)
    q_e = rotation.multiply(np.broadcast_to(b.q_e[:, None], q_s.shape),
                            _axis_angle(arm.fore_axis, tau_f))
    q_w = rotation.multiply(_axis_angle(arm.a_w, -tau_f), q_w)

    flex, dev, twist = posture.anatomical_angles(f"{arm.hand}Zapesti", q_w)
    m = posture.SOLVE_MARGIN
    twist_max = (1.0 - posture.FOREARM_TWIST_SHARE) * (posture.PRONATION - m)
    excess = (np.maximum(flex - (posture.WRIST_FLEX - m), 0.0)
              + np.maximum(-flex - (posture.WRIST_EXTEND - m), 0.0)
              + np.maximum(dev - (posture.WRIST_RADIAL - m), 0.0)
              + np.maximum(-dev - (posture.WRIST_ULNAR - m), 0.0)
              + np.maximum(np.abs(twist) - twist_max, 0.0))
    rot = _upper_twist(arm, q_s)
    excess = excess + np.maximum(rot - posture.SHOULDER_INTERNAL, 0.0) + np.maximum(
        -rot - posture.SHOULDER_EXTERNAL, 0.0)
    # the elbow's height above the shoulder, on its circle about the shoulder–wrist line
    rise = (b.along * _dot(b.axis, b.up))[:, None] + b.radius[:, None] * (
        np.cos(psi) * _dot(b.down, b.up)[:, None] + np.sin(psi) * _dot(b.side, b.up)[:, None])
    height = np.where(b.above_head[:, None], 0.0, np.maximum(rise, 0.0))
    cost = (_W_SWIVEL * ((psi - b.pref[:, None]) / math.radians(30.0)) ** 2
            + _W_LIMIT * excess ** 2 + _W_ELBOW * (height / 0.01) ** 2)
    return cost, q_s, q_e, q_w


def _upper_twist(arm: _Arm, q_s: np.ndarray) -> np.ndarray:
    """The upper arm's twist about its own axis (degrees, internal + / external −) of the
    shoulder's rotations ``q_s`` ``(…, 4)``."""
    q_sm = q_s if arm.hand == "P" else q_s * np.array([1.0, 1.0, -1.0, -1.0])
    q_sm = rotation.canonical(q_sm)
    return -np.degrees(2.0 * np.arctan2(q_sm[..., 2], q_sm[..., 0]))


#: The upper arm's twist every solved arm is kept within (degrees, internal, external): 2°
#: inside the limit. The spline between two keys held there rises up to 2° above them (BRNO
#: 69.96° between keys at 68°); held 1° inside, NÁŠ went to 70.18° between keys. Held at the
#: soft range's onset (4° inside, where limits.SoftLimits would take over), POLICIE's key
#: (67.8° on main, within) turned as well and the move into ŘÍCI went 2.26 cm into the face
#: ("Policie řekla.", 0.69 on main; held 1.5° inside, 2.34).
_TWIST_IN = posture.SHOULDER_INTERNAL - 2.0
_TWIST_OUT = posture.SHOULDER_EXTERNAL - 2.0
#: The swivel's step (radians) for the twist's slope, and the Newton steps per pass.
_TWIST_PROBE, _TWIST_STEPS = math.radians(1.0), 3


def _within_twist(arm, skeleton, base, psi, mode, want, pose_w, q_s, q_e, q_w, settled):
    """``(psi, q_s, q_e, q_w)`` with every ``settled`` row whose upper arm twists past
    :data:`_TWIST_IN` (or :data:`_TWIST_OUT`) turned to the swivel that holds it there.

    The posture cost weighs the twist's excess like the wrist's, past the limit itself, so a
    hand turned far across the body (JÁ's index at the chest, palm left, fingers back) chose
    the swivel at which the two balance, 70.2° at the choice, and the passes that settle the
    hand point moved the wrist's target under the held swivel to 73.3° (limit 70). A bound,
    not a weight: only the rows past it move, by as much swivel as it takes (Newton steps on
    the twist's slope over the swivel, within the grid's range; the wrist clamps what the
    hand then misses of its orientation), so every other arm keeps its swivel (a weight on
    the twist moved the choice of arms within the limit too, and "Policie řekla." went 2.31
    cm into the face)."""
    for _ in range(_TWIST_STEPS):
        rot = _upper_twist(arm, q_s)
        over = np.maximum(rot - _TWIST_IN, 0.0) - np.maximum(-rot - _TWIST_OUT, 0.0)
        rows = np.nonzero((np.abs(over) > 1e-6) & settled)[0]
        if len(rows) == 0:
            break
        sub = _subset(base, rows)
        m_r, w_r, p_r = mode[rows], want[rows], pose_w[rows]
        probe = _evaluate(arm, skeleton, sub, (psi[rows] - _TWIST_PROBE)[:, None], m_r, w_r,
                          p_r)[1][:, 0]
        slope = (rot[rows] - _upper_twist(arm, probe)) / _TWIST_PROBE
        # a twist the swivel barely turns is left as it is (no swivel holds it)
        ok = np.abs(slope) > 1e-3
        step = np.where(ok, over[rows] / np.where(ok, slope, 1.0), 0.0)
        psi = psi.copy()
        psi[rows] = np.clip(psi[rows] - step, _SWIVELS[0], _SWIVELS[-1] + _SWIVEL_STEP)
        _, s, e, w = (a[:, 0] for a in _evaluate(arm, skeleton, sub, psi[rows, None], m_r, w_r,
                                                 p_r))
        q_s, q_e, q_w = q_s.copy(), q_e.copy(), q_w.copy()
        q_s[rows], q_e[rows], q_w[rows] = s, e, w
    return psi, q_s, q_e, q_w


#: How far below the shoulder (m) :func:`_within_shoulder` holds an elbow that the settle
#: raised: the bar's own tolerance is 1 mm, and the spline between keys follows them.
_ELBOW_HOLD = 0.001
#: How often :func:`_within_shoulder` may turn one row's swivel: each turn moves the hand
#: point, and the passes settle it again under the new swivel.
_ELBOW_TURNS = 3


def _within_shoulder(arm, skeleton, base, psi, mode, want, pose_w, q_s, q_e, q_w, rows_ok):
    """``(psi, q_s, q_e, q_w)`` with every row of ``rows_ok`` whose elbow stands above the
    shoulder at the held swivel (the hand below the head) turned to the swivel nearest it at
    which the elbow is :data:`_ELBOW_HOLD` below the shoulder.

    The swivel is chosen at the first pass, with the elbow below the shoulder; the passes
    that settle the hand point (a wrist the limits clamp moves the wrist's target) then
    raise it under the held swivel: INFORMACE's fist on the forehead chose 40° with the elbow
    0.09 cm below the shoulder and settled 0.59 cm above. A bound, as :func:`_within_twist`:
    only those rows move, by the least swivel that brings the elbow down (in closed form, on
    its circle about the shoulder–wrist line), and the wrist clamps what the hand then misses
    of its orientation."""
    rise = _elbow_rise(base, psi)
    rows = np.nonzero(rows_ok & (rise > 0.0) & ~base.above_head & base.reach_ok)[0]
    if len(rows) == 0:
        return psi, q_s, q_e, q_w
    b = _subset(base, rows)
    # rise(ψ) = a + c cos ψ + s sin ψ = a + m cos(ψ − φ)
    a = b.along * _dot(b.axis, b.up)
    c = b.radius * _dot(b.down, b.up)
    sn = b.radius * _dot(b.side, b.up)
    m = np.hypot(c, sn)
    phase = np.arctan2(sn, c)
    ratio = (-_ELBOW_HOLD - a) / np.maximum(m, 1e-12)
    ok = np.abs(ratio) <= 1.0
    if not np.any(ok):
        return psi, q_s, q_e, q_w
    spread = np.arccos(np.clip(ratio, -1.0, 1.0))
    cands = np.stack([phase + spread, phase - spread], axis=-1)
    # the root nearest the held swivel (angles wrapped about it), within the grid's range
    here = psi[rows, None]
    cands = here + np.remainder(cands - here + math.pi, 2.0 * math.pi) - math.pi
    cands = np.clip(cands, _SWIVELS[0], _SWIVELS[-1] + _SWIVEL_STEP)
    near = cands[np.arange(len(rows)), np.argmin(np.abs(cands - here), axis=1)]
    lowered = _elbow_rise(b, near) < rise[rows] - 1e-6
    take = ok & lowered
    if not np.any(take):
        return psi, q_s, q_e, q_w
    rows, near = rows[take], near[take]
    sub = _subset(base, rows)
    _, s, e, w = (x[:, 0] for x in _evaluate(arm, skeleton, sub, near[:, None], mode[rows],
                                             want[rows], pose_w[rows]))
    psi, q_s, q_e, q_w = psi.copy(), q_s.copy(), q_e.copy(), q_w.copy()
    psi[rows], q_s[rows], q_e[rows], q_w[rows] = near, s, e, w
    return psi, q_s, q_e, q_w


def _choose(arm, skeleton, base, mode, want, pose_w):
    """``(psi (N,), q_s, q_e, q_w (N, 4))``: the swivel of least posture cost and the arm's
    rotations there. The preferred swivel where it breaks no limit (its cost is 0); elsewhere
    the best of the grid, refined by the parabola through it and its neighbours where that is
    better still."""
    psi = base.pref.copy()
    cost, q_s, q_e, q_w = (a[:, 0] for a in _evaluate(arm, skeleton, base, psi[:, None], mode,
                                                      want, pose_w))
    need = np.nonzero(cost > 1e-9)[0]
    if len(need) == 0:
        return psi, q_s, q_e, q_w
    sub = _subset(base, need)
    m_need, w_need, p_need = mode[need], want[need], pose_w[need]
    n = len(need)
    last = len(_SWIVELS) - 1
    grid = np.broadcast_to(_SWIVELS, (n, len(_SWIVELS)))
    g_cost, g_s, g_e, g_w = _evaluate(arm, skeleton, sub, grid, m_need, w_need, p_need)
    k = np.argmin(g_cost, axis=1)
    rows = np.arange(n)
    km, kp = np.maximum(k - 1, 0), np.minimum(k + 1, last)
    c0, cm, cp = g_cost[rows, k], g_cost[rows, km], g_cost[rows, kp]
    curv = cm - 2.0 * c0 + cp
    inner = (k > 0) & (k < last) & (curv > 1e-12)
    shift = np.where(inner, 0.5 * (cm - cp) / np.where(inner, curv, 1.0), 0.0)
    fine = _SWIVELS[k] + np.clip(shift, -1.0, 1.0) * _SWIVEL_STEP
    r_cost, r_s, r_e, r_w = (a[:, 0] for a in _evaluate(arm, skeleton, sub, fine[:, None],
                                                        m_need, w_need, p_need))
    better = r_cost <= c0
    best_cost = np.where(better, r_cost, c0)
    # the grid only where it beats the preferred swivel
    take = best_cost < cost[need]
    rows_t = need[take]
    b1 = better[take][:, None]
    kt = k[take]
    psi[rows_t] = np.where(better[take], fine[take], _SWIVELS[kt])
    q_s[rows_t] = np.where(b1, r_s[take], g_s[rows[take], kt])
    q_e[rows_t] = np.where(b1, r_e[take], g_e[rows[take], kt])
    q_w[rows_t] = np.where(b1, r_w[take], g_w[rows[take], kt])
    return psi, q_s, q_e, q_w


def _elbow_rise(base: _Base, psi: np.ndarray) -> np.ndarray:
    """``(N,)`` the elbow's height above the shoulder at the swivels ``psi`` ``(N,)``."""
    return base.along * _dot(base.axis, base.up) + base.radius * (
        np.cos(psi) * _dot(base.down, base.up) + np.sin(psi) * _dot(base.side, base.up))


def _drawn_back(arm, skeleton, base, psi, mode, want, pose_w, wt, t_top, q_top,
                head_top, full: bool = False) -> np.ndarray | None:
    """``(N,)`` the girdle's protraction shares, where the swivel chosen for ``base`` (the
    rhythm's protraction) leaves the elbow less than :data:`ELBOW_CLEARANCE` below the
    shoulder: the largest share of :data:`_PROTRACTIONS` at which the swivel chosen anew
    leaves that clearance and the posture cost (:func:`_evaluate`) is lower; the rhythm's
    own (1) where none does. ``None``: no row drawn back.

    A hand close in front of the face (AHOJ, ZNÁT, UČIT) with the shoulder protracted has
    its wrist's target nearly straight above the shoulder, and the elbow rises above it.
    Drawn back by the elbow's lowest point on its circle alone (posture5), the shoulder went
    back also where the swivel that turns the hand as asked sits well above that point: the
    arm came out worse, and the contact's tilt search then picked a tilt only that girdle
    reached (POLITIKA's fist on the forehead 4.8 cm above the shoulder, MUŽ 2.3, CÍSAŘ; main
    within). Drawn back only where it clears the elbow, the other keys keep main's girdle.
    Where the elbow is already below the shoulder (the spline between keys rises a little
    above them: UČIT 1.3 cm, CHLAPEC 0.6) the girdle keeps at least :data:`_HALF_BACK` of
    its protraction: drawn back to 0.2–0.3 there, MENSTRUACE's thumb at the neck turned 2.7 cm
    off the skin (tests/test_contact.py, bar 1 cm); leaving those rows alone instead let
    HLAVA's elbow 2 mm above the shoulder between keys drawn back and keys not."""
    if arm.girdle < 0:
        return None
    rise = _elbow_rise(base, psi)
    redo = (rise > -ELBOW_CLEARANCE) & ~base.above_head & base.reach_ok
    # already below the shoulder: drawn back no further than half the protraction
    floor = np.where(rise > 0.0, 0.0, _HALF_BACK)
    if not np.any(redo):
        return None
    rows = np.nonzero(redo)[0]
    m_r, w_r, p_r = mode[rows], want[rows], pose_w[rows]
    sub0 = _subset(base, rows)
    best = np.ones(len(rows))
    best_cost = _evaluate(arm, skeleton, sub0, psi[rows, None], m_r, w_r, p_r)[0][:, 0]
    # ``full``: where no share clears the elbow by ELBOW_CLEARANCE but the elbow stands above
    # the shoulder at the rhythm's own, the largest share that brings it to the shoulder or
    # below (and lowers the posture cost)
    low, low_cost = np.ones(len(rows)), best_cost.copy()
    for share in _PROTRACTIONS[1:]:
        trial = np.ones(len(wt))
        trial[rows] = share
        sub = _subset(_base(arm, skeleton, wt, t_top, q_top, head_top, base.pref, trial), rows)
        p = _choose(arm, skeleton, sub, m_r, w_r, p_r)[0]
        cost = np.where(sub.reach_ok,
                        _evaluate(arm, skeleton, sub, p[:, None], m_r, w_r, p_r)[0][:, 0],
                        np.inf)
        # only where drawn back this far the elbow clears the shoulder, and the arm is the
        # better for it: the largest such share
        rise_p = _elbow_rise(sub, p)
        clear = (rise_p <= -ELBOW_CLEARANCE) & (best >= 1.0) & (share >= floor[rows] - 1e-9)
        take = clear & (cost < best_cost - 1e-9)
        best[take], best_cost[take] = share, cost[take]
        if full:
            lower = (rise_p <= 0.0) & (low >= 1.0) & (cost < low_cost - 1e-9)
            low[lower], low_cost[lower] = share, cost[lower]
    if full:
        above = (best >= 1.0) & (rise[rows] > 0.0)
        best[above] = low[above]
    if np.all(best >= 1.0):
        return None
    out = np.ones(len(wt))
    out[rows] = best
    return out


def _subset(base: _Base, rows: np.ndarray) -> _Base:
    """The rows ``rows`` of ``base`` (its swivel-0 arm computed first)."""
    from dataclasses import fields

    return _Base(**{f.name: (None if getattr(base, f.name) is None
                             else getattr(base, f.name)[rows]) for f in fields(_Base)})


def _solve_group(arm: _Arm, skeleton: Skeleton, poses: np.ndarray, targets: np.ndarray,
                 palm: np.ndarray, fingers: np.ndarray, pref: np.ndarray,
                 hand_point: np.ndarray | None, free: np.ndarray,
                 full_draw_back: bool = False, twist_bound: bool = True,
                 elbow_bound: bool = True):
    out = _solve_rows(arm, skeleton, poses, targets, palm, fingers, pref, hand_point, free,
                      full_draw_back, twist_bound, elbow_bound)
    # a row whose swivel the elbow's bound turned and whose hand point then no longer
    # settles on its target (the passes with a clamped wrist swing about the new swivel: 1.1
    # and 9.5 mm off in a sample of random hands before the face) is solved again without
    # the bound, and keeps whichever lands nearer: a touch must reach its target
    rots, wrist, point, reachable, limited, psi, lowered = out
    miss = np.linalg.norm(point - targets, axis=-1)
    again = np.nonzero(lowered & (miss > _BOUND_MISS))[0]
    if len(again):
        alt = _solve_rows(arm, skeleton, poses[again], targets[again], palm[again],
                          fingers[again], pref[again], hand_point, free[again], full_draw_back,
                          twist_bound, False)
        better = np.linalg.norm(alt[2] - targets[again], axis=-1) < miss[again]
        rows = again[better]
        for whole, part in zip((rots, wrist, point, reachable, limited, psi), alt[:6],
                               strict=True):
            whole[rows] = part[better]
    return rots, wrist, point, reachable, limited, psi


#: How far (m) a hand point may settle from its target under the elbow's bound before the row
#: is solved again without it (:func:`_solve_group`): the reach the touches' searches ask for
#: (contact.REACH_TOLERANCE is 1 mm) with room to spare.
_BOUND_MISS = 1e-6


def _solve_rows(arm: _Arm, skeleton: Skeleton, poses: np.ndarray, targets: np.ndarray,
                palm: np.ndarray, fingers: np.ndarray, pref: np.ndarray,
                hand_point: np.ndarray | None, free: np.ndarray, full_draw_back: bool,
                twist_bound: bool, elbow_bound: bool):
    """:func:`_solve_group`'s solve, with ``elbow_bound`` (:func:`_within_shoulder`) or
    without; also returns ``(N,) bool`` the rows the bound turned."""
    n = len(targets)
    t_top, q_top = _trunk(arm, poses, skeleton)
    head_top = None
    # the head's top only matters for a target above the shoulders (a quick bound: above the
    # trunk bone's joint by its distance to the shoulder plus a head)
    if "Hlava" in skeleton.names and np.any(targets[:, 2] > t_top[:, 2] + 0.25):
        head_top = _head_top(skeleton, poses, skeleton.index("Hlava"))
    has_palm = np.all(np.isfinite(palm), axis=-1)
    has_fingers = np.all(np.isfinite(fingers), axis=-1)
    mode = np.where(has_palm & has_fingers, 3, np.where(has_palm, 1, np.where(has_fingers, 2, 0)))
    want = np.zeros((n, 4))
    pose_w = poses[:, arm.w]
    if np.any(mode == 3):
        fallback = np.broadcast_to(_Z, (n, 3))
        both = _hand_frame(np.nan_to_num(palm), np.where(has_fingers[:, None], fingers, _Y),
                           fallback)
        want = np.where((mode == 3)[:, None], both, want)
    want[mode == 1, :3] = palm[mode == 1]
    want[mode == 2, :3] = fingers[mode == 2]

    offset = None if hand_point is None else np.asarray(hand_point, dtype=np.float64)
    wt = targets.copy()
    if offset is not None and np.any(mode == 3):
        wt = np.where((mode == 3)[:, None], targets - rotation.rotate(want, offset), wt)
    psi = None
    passes = 0
    lowered = np.zeros(n, int)  # how often _within_shoulder turned each row's swivel
    last_miss = np.full(n, np.inf)
    back = None
    while True:
        base = _base(arm, skeleton, wt, t_top, q_top, head_top, pref,
                     np.ones(n) if psi is None else back)
        back = base.back
        # the swivel is chosen at the first pass, and once more where the first wrist target
        # ignored the hand point (the hand's orientation was not known yet); the later passes
        # hold it, so that they settle smoothly
        if psi is None:
            psi, q_s, q_e, q_w = _choose(arm, skeleton, base, mode, want, pose_w)
            redrawn = _drawn_back(arm, skeleton, base, psi, mode, want, pose_w, wt, t_top,
                                  q_top, head_top, full_draw_back)
            if redrawn is not None:
                base = _base(arm, skeleton, wt, t_top, q_top, head_top, pref, redrawn)
                back = base.back
                psi, q_s, q_e, q_w = _choose(arm, skeleton, base, mode, want, pose_w)
        else:
            rechosen = passes == 1 and offset is not None and np.any(mode != 3)
            if rechosen:
                psi = np.where(mode == 3, psi, _choose(arm, skeleton, base, mode, want, pose_w)[0])
            _, q_s, q_e, q_w = _evaluate(arm, skeleton, base, psi[:, None], mode, want, pose_w)
            q_s, q_e, q_w = q_s[:, 0], q_e[:, 0], q_w[:, 0]
        # the settle moves the twist under a held swivel: bound once a row's hand point has
        # settled (within 1 mm), not at the first passes, whose twist the settle takes back
        # (bound from the first pass, JÁ's key went to 61.3°, its hand further from the
        # written turn than it needs; POLICIE's first passes reach 68.5° before settling)
        settled = np.ones(n, bool) if offset is None else last_miss < 1e-3
        if twist_bound:
            psi, q_s, q_e, q_w = _within_twist(arm, skeleton, base, psi, mode, want, pose_w,
                                               q_s, q_e, q_w, settled)
        if passes == 0:
            # the rows whose choice kept the elbow at or below the shoulder: the settle must
            # not raise it (_within_shoulder)
            chose_low = _elbow_rise(base, psi) <= 0.0
        elif rechosen:
            chose_low = np.where(mode == 3, chose_low, _elbow_rise(base, psi) <= 0.0)
        psi_held = psi
        psi, q_s, q_e, q_w = _within_shoulder(arm, skeleton, base, psi, mode, want, pose_w,
                                              q_s, q_e, q_w, settled & chose_low
                                              & (lowered < _ELBOW_TURNS) & elbow_bound)
        lowered = lowered + (psi != psi_held)
        q_w, limited = posture.limit_wrist(arm.hand, q_w, posture.SOLVE_MARGIN)
        upper = rotation.multiply(base.w_s, q_s)
        fore = rotation.multiply(upper, rotation.multiply(arm.m_e, q_e))
        wrist = base.shoulder + rotation.rotate(upper, base.wia)
        hand = rotation.multiply(fore, rotation.multiply(arm.m_w, q_w))
        passes += 1
        if offset is None:
            point = wrist
            break
        point = wrist + rotation.rotate(hand, offset)
        step = targets - rotation.rotate(hand, offset)
        miss = np.linalg.norm(point - targets, axis=-1)
        # done: on the target; or the wrist's target stays put (out of reach); or the passes
        # stopped gaining (they shrink the miss about tenfold each, down to rounding)
        done = (miss < 1e-9) | (np.linalg.norm(step - wt, axis=-1) < 1e-12) | (
            (miss > 0.5 * last_miss) & (miss < 1e-6))
        if np.all(done) or passes >= 25:
            break
        # the hand's orientation depends (mildly) on where the wrist goes: fixed-point passes
        # with the swivel held, until the wrist's target stays put (each shrinks the miss
        # about fivefold); where a clamped wrist makes them swing back and forth, half steps
        gain = np.where(miss < last_miss, 1.0, 0.5)[:, None]
        last_miss = miss
        wt = np.where(done[:, None], wt, wt + gain * (step - wt))
    # a key without contact (``free``) bent past ELBOW_FREE_FLEX: the forearm straightened to
    # it, the upper arm (so the girdle, the swivel and the elbow's height) and the wrist's own
    # turn as solved; the hand moves by those degrees of the forearm's arc (2.3 cm at most at
    # the palm). Solved within 141° instead, the wrist went on along the shoulder's line past
    # a target that close and the elbow rose with it, above the shoulder before the face
    # (AHOJ 1.4 cm, main within); given the 141° reach, the girdle drew back by its coarse
    # shares (JÍST's elbow 0.3 cm above the shoulder between keys)
    phi = 2.0 * np.arctan2(q_e[:, 1], q_e[:, 0])
    bent = np.nonzero(free & (phi > ELBOW_FREE_FLEX + 1e-12))[0]
    if len(bent):
        q_e = q_e.copy()
        q_e[bent] = _axis_angle(_X, np.full(len(bent), ELBOW_FREE_FLEX))
        upper = rotation.multiply(base.w_s[bent], q_s[bent])
        elbow = rotation.multiply(arm.m_e, q_e[bent])
        wrist = wrist.copy()
        wrist[bent] = base.shoulder[bent] + rotation.rotate(
            upper, arm.t_e + rotation.rotate(elbow, arm.t_w))
        if offset is None:
            point = wrist
        else:
            hand = rotation.multiply(rotation.multiply(upper, elbow),
                                     rotation.multiply(arm.m_w, q_w[bent]))
            point = point.copy()
            point[bent] = wrist[bent] + rotation.rotate(hand, offset)
    reachable = base.reach_ok & (np.linalg.norm(point - targets, axis=-1) < 1e-6)
    rots = np.stack([base.q_r if base.q_r is not None else rotation.identity(n),
                     q_s, q_e, q_w], axis=1)
    return (rotation.canonical(rots), wrist, point, reachable, limited & (mode > 0), psi,
            lowered > 0)


def _head_top(skeleton: Skeleton, poses: np.ndarray, h: int) -> np.ndarray:
    """``(N,)`` the height of the top of the head in each pose."""
    path = []
    b = h
    while b >= 0 and len(path) <= len(skeleton.parents):
        path.append(b)
        b = int(skeleton.parents[b])
    n = len(poses)
    t = np.zeros((n, 3))
    q = rotation.identity(n)
    for b in reversed(path):
        t = t + rotation.rotate(q, np.broadcast_to(skeleton.translation[b], (n, 3)))
        q = rotation.multiply(q, rotation.multiply(skeleton.rotation[b], poses[:, b]))
    top = t + rotation.rotate(q, np.broadcast_to([0.0, posture.HEAD_HEIGHT, 0.0], (n, 3)))
    return top[:, 2]


def _rows(v, n: int, what: str) -> np.ndarray:
    """``(n, 3)`` directions with NaN rows for "not given"."""
    if v is None:
        return np.full((n, 3), np.nan)
    a = np.array(v, dtype=np.float64)
    if a.shape == (3,):
        a = np.broadcast_to(a, (n, 3)).copy()
    if a.shape != (n, 3):
        raise ModelError(f"{what} must be (3,) or ({n}, 3), not {a.shape}")
    return a


def solve_arms(
    skeleton: Skeleton,
    poses: np.ndarray,
    hands: str | Sequence[str],
    targets: np.ndarray,
    *,
    palm: np.ndarray | None = None,
    fingers: np.ndarray | None = None,
    swivel: float | np.ndarray = DEFAULT_SWIVEL,
    hand_point: np.ndarray | None = None,
    girdle: bool = True,
    contact: bool | np.ndarray = True,
    full_draw_back: bool = False,
    twist_bound: bool = True,
    elbow_bound: bool = True,
) -> ArmSolutions:
    """Place the wrist joints (or a point of each hand) at ``N`` targets at once.

    Args:
        skeleton: the avatar's skeleton.
        poses: ``(n_bones, 4)`` or ``(N, n_bones, 4)`` keyframe-relative rotations: the trunk
            decides where each shoulder is; the wrist keeps its rotation where neither palm
            nor fingers is given (clamped to its limits).
        hands: ``"P"``, ``"L"``, or ``N`` of them (both arms in one call).
        targets: ``(N, 3)`` model-space points.
        palm, fingers: ``(3,)`` or ``(N, 3)`` directions for the palm and the fingers; rows of
            NaN (or ``None``) ask for none.
        swivel: the preferred outward turn of the elbow (radians), scalar or ``(N,)``.
        hand_point: ``(3,)`` a point in the hand's bone frame (e.g. :func:`palm_centre`) to
            place at each target instead of the wrist joint (both hands' frames agree by
            mirror symmetry for the bundled avatar; pass the side's own point).
        girdle: move the shoulder girdle with the arm (``Rameno``, when the skeleton has it).
        contact: scalar or ``(N,)``: whether the key touches, so that the elbow may bend to
            its limit (:data:`ELBOW_MAX_FLEX`, 145°) for the reach. ``False``: no further
            than the soft end range's onset (:data:`ELBOW_FREE_FLEX`, 141°): an arm solved
            past it keeps its upper arm and straightens the forearm to it, the hand short of
            the target by those degrees of the forearm's arc (``reachable`` is then false).
        full_draw_back: where no share of the girdle's protraction leaves the elbow
            :data:`ELBOW_CLEARANCE` below the shoulder and the elbow stands above it, draw
            the girdle back as far as brings the elbow to the shoulder or below (the largest
            such share). For hands placed without a contact: a touch's tilt and turn
            searches start from the arm as written, and that girdle there changed the tilt
            they took (HLEDAT's fist then held the elbow 1.0 cm above the shoulder).
        twist_bound: hold the upper arm's twist within :data:`_TWIST_IN` /
            :data:`_TWIST_OUT` by the swivel (:func:`_within_twist`). ``False`` for a
            touch's tilt search (motion/contact.py): its candidates are judged by their
            reach and the hand's depth, and the tilt it picks is solved again, bound
            (bound in the search too, POLICIE's took another tilt and "Policie řekla."
            went 2.23 cm into the face; 0.69 on main and so).
        elbow_bound: hold an elbow that the settle of the hand point raised above the
            shoulder at it (:func:`_within_shoulder`). ``False`` for the touch's tilt search,
            as ``twist_bound``: bound there, the candidates the settle had raised came down,
            HLEDAT's first fist took another tilt, and the router's vias after it held the
            elbow 1.3 cm above the shoulder between keys (main: within).

    Raises:
        ModelError: the skeleton lacks an arm chain, or an array has the wrong shape.
    """
    targets = np.asarray(targets, dtype=np.float64)
    if targets.ndim != 2 or targets.shape[1] != 3:
        raise ModelError(f"targets must be (N, 3), not {targets.shape}")
    n = len(targets)
    hand_list = (hands,) * n if isinstance(hands, str) else tuple(hands)
    if len(hand_list) != n:
        raise ModelError(f"{len(hand_list)} hands for {n} targets")
    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim == 2:
        poses = np.broadcast_to(poses, (n,) + poses.shape)
    if poses.shape != (n, len(skeleton), 4):
        raise ModelError(f"poses must be ({len(skeleton)}, 4) or ({n}, {len(skeleton)}, 4), "
                         f"not {poses.shape}")
    palm_a, fingers_a = _rows(palm, n, "palm"), _rows(fingers, n, "fingers")
    pref = np.broadcast_to(np.asarray(swivel, dtype=np.float64), (n,))
    bones = np.full((n, 4), -1, np.intp)
    rots = np.zeros((n, 4, 4))
    wrist, point = np.zeros((n, 3)), np.zeros((n, 3))
    reachable, limited, psi = np.zeros(n, bool), np.zeros(n, bool), np.zeros(n)
    hand_arr = np.array(hand_list, dtype=object)
    free = ~np.broadcast_to(np.asarray(contact, dtype=bool), (n,))
    for hand in dict.fromkeys(hand_list):
        arm = _arm(skeleton, hand, girdle)
        rows = np.nonzero(hand_arr == hand)[0]
        r, wr, pt, ok, lim, sw = _solve_group(arm, skeleton, poses[rows], targets[rows],
                                              palm_a[rows], fingers_a[rows], pref[rows],
                                              hand_point, free[rows], full_draw_back,
                                              twist_bound, elbow_bound)
        bones[rows] = (arm.girdle, arm.s, arm.e, arm.w)
        rots[rows], wrist[rows], point[rows] = r, wr, pt
        reachable[rows], limited[rows], psi[rows] = ok, lim, sw
    return ArmSolutions(hand_list, bones, rots, wrist, point, targets.copy(), reachable,
                        limited, psi)


#: Recent :func:`solve_arm` results by their inputs: a sign's placements solve to the same
#: arm every time the sign occurs from the same trunk pose.
_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
_CACHE_SIZE = 4096


def solve_arm(
    skeleton: Skeleton,
    pose: np.ndarray,
    hand: str,
    target: np.ndarray,
    *,
    palm: np.ndarray | None = None,
    fingers: np.ndarray | None = None,
    swivel: float = DEFAULT_SWIVEL,
    hand_point: np.ndarray | None = None,
    girdle: bool = True,
    contact: bool = True,
    full_draw_back: bool = False,
) -> ArmSolution:
    """Place the wrist joint of ``hand`` (or a point of the hand) at ``target``.

    :func:`solve_arms` for one target (see there and the module docstring).

    Args:
        skeleton: the avatar's skeleton.
        pose: ``(n, 4)`` keyframe-relative rotations of the current pose (its trunk and head
            decide where the shoulder is; the arm's own bones, and its girdle, are replaced,
            except that the wrist keeps its rotation, within its limits, when neither
            ``palm`` nor ``fingers`` is given).
        hand: ``"P"`` or ``"L"``.
        target: ``(3,)`` model-space point.
        palm: ``(3,)`` direction the palm should face, or ``None``.
        fingers: ``(3,)`` direction the fingers should point, or ``None``.
        swivel: preferred outward turn of the elbow (radians) from straight below the
            shoulder–wrist line.
        hand_point: ``(3,)`` a point in the hand's bone frame (``Zapesti``, e.g.
            :func:`palm_centre`) to place at ``target`` instead of the wrist joint.
        girdle: move the shoulder girdle with the arm.
        contact: whether the key touches: the elbow then bends up to its limit, else up to
            the soft range's onset (see :func:`solve_arms`).
        full_draw_back: see :func:`solve_arms`.

    Raises:
        ModelError: the skeleton lacks the arm chain.
    """
    contact = bool(contact)
    arm = _arm(skeleton, hand, girdle)
    pose = np.asarray(pose, dtype=np.float64)
    target = np.asarray(target, dtype=np.float64).reshape(3)
    parts = [pose[list(arm.path)], target, np.float64(swivel)]
    for v in (palm, fingers, hand_point):
        parts.append(np.full(3, np.nan) if v is None else np.asarray(v, np.float64).reshape(3))
    if palm is None and fingers is None:
        parts.append(pose[arm.w])
    if "Hlava" in skeleton.names:
        parts.append(pose[skeleton.index("Hlava")])
    key = (hand, girdle, contact, full_draw_back,
           b"".join(np.ascontiguousarray(p, np.float64).tobytes() for p in parts))
    cache = _CACHE.setdefault(skeleton, OrderedDict())
    hit = cache.get(key)
    if hit is None:
        sols = solve_arms(skeleton, pose[None], hand, target[None], palm=palm, fingers=fingers,
                          swivel=swivel, hand_point=hand_point, girdle=girdle, contact=contact,
                          full_draw_back=full_draw_back)
        hit = sols.solution(0, skeleton, with_point=hand_point is not None)
        cache[key] = hit
        if len(cache) > _CACHE_SIZE:
            cache.popitem(last=False)
    else:
        cache.move_to_end(key)
    # a fresh result each call: callers may keep and change the rotations they get
    return ArmSolution({k: v.copy() for k, v in hit.rotations.items()}, hit.wrist.copy(),
                       target, hit.reachable, None if hit.placed is None else hit.placed.copy(),
                       hit.limited)


def palm_centre(skeleton: Skeleton, hand: str) -> np.ndarray | None:
    """``(3,)`` the centre of the palm in the hand's bone frame: halfway from the wrist joint
    to the middle finger's knuckle (``None`` if the skeleton has no such finger bone)."""
    try:
        knuckle = skeleton.index(f"{hand}ProstrednicekA")
    except KeyError:
        return None
    if skeleton.names[skeleton.parents[knuckle]] != f"{hand}Zapesti":
        return None
    return 0.5 * np.asarray(skeleton.translation[knuckle], dtype=np.float64)


def resolve_site(
    sites,
    location: str,
    hand: str,
    skeleton: Skeleton,
    positions: np.ndarray,
    rotations: np.ndarray,
) -> tuple[np.ndarray, np.ndarray | None]:
    """``((3,) point, (3,) palm or None)``: a named body site for ``hand`` in the current pose.

    ``positions`` ``(n, 3)`` and ``rotations`` ``(n, 4)`` are the pose's absolute joint
    positions and rotations. ``sites`` may be

    * the avatar's sites, a mapping ``name -> BodySite`` (:func:`signtrans.character.sites.
      load_sites`): the site rides on its bone, so it follows the trunk and head; its palm
      direction (if any) is the default palm there;
    * a mapping ``name -> (3,)`` fixed model-space points (a side-specific entry may be given
      as ``"name:P"``);
    * a :data:`SiteResolver` callable, or an object with such a ``position`` method.

    Raises ``KeyError`` for a site the avatar does not have.
    """
    if isinstance(sites, Mapping):
        for key in (f"{location}:{hand}", location):
            if key not in sites:
                continue
            site = sites[key]
            if hasattr(site, "bone_for") and hasattr(site, "offset_for"):
                from ..character.sites import site_palm

                try:
                    b = skeleton.index(site.bone_for(hand))
                except KeyError:
                    raise ModelError("the site's bone is not in the skeleton",
                                     item=site.bone_for(hand)) from None
                point = positions[b] + rotation.rotate(rotations[b], site.offset_for(hand))
                return point, site_palm(site, hand)
            return np.asarray(site, dtype=np.float64).reshape(3), None
        raise KeyError(location)
    fn = getattr(sites, "position", sites)
    point = fn(location, hand, positions, rotations)
    return np.asarray(point, dtype=np.float64).reshape(3), None
