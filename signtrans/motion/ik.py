"""Hand placement: two-bone inverse kinematics for the arm, then the hand's orientation.

The chain of one side ``s`` (``P`` right, ``L`` left) is ``sPaze`` (shoulder joint, upper arm),
``sPredlokti`` (elbow, forearm) and ``sZapesti`` (wrist, hand). Given a target point for the
wrist joint in model space (or for a point of the hand, ``hand_point``: the timeline places the
centre of the palm, :func:`palm_centre`), :func:`solve_arm` returns the three bones'
keyframe-relative rotations (design §2: a bone's local rotation is ``rest_local ⊗ q``):

* **elbow** (``Predlokti``): a pure flexion about the joint's X axis (anatomical rule,
  ``signtrans.character.anatomy``), within 0…145°, chosen in closed form so that the
  shoulder–wrist distance is the target's; a target out of reach gets the nearest distance the
  elbow allows (straight arm, or fully bent), so the wrist lands on the shoulder–target line as
  close as the arm allows;
* **shoulder** (``Paze``): the rotation that points the shoulder–wrist line at the target with
  the elbow at a natural **swivel**: the elbow hangs below the shoulder–wrist line (swivel 0 is
  straight down, in the plane through that line and the vertical), turned ``swivel`` radians
  outward (away from the body; 20° by default);
* **hand** (``Zapesti``): if a palm and/or finger direction is asked for, the hand is turned to
  it (by the hand's rest frame: fingers along +Y, palm normal along +Z). The part of that turn
  about the forearm's own axis is pronation/supination and goes to the forearm (a twist of
  ``Predlokti`` about the elbow–wrist line, which leaves the wrist where it is), up to ±90°; the
  rest stays in the wrist.

Nothing here looks at joint limits beyond the elbow's; the lexicon's authors place hands where
hands can go.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from .. import rotation
from ..character.model import Skeleton
from ..errors import ModelError

__all__ = [
    "ArmSolution",
    "solve_arm",
    "palm_centre",
    "DEFAULT_SWIVEL",
    "ELBOW_MAX_FLEX",
    "FOREARM_MAX_TWIST",
    "SiteResolver",
    "resolve_site",
]

#: Outward turn of the elbow from straight below the shoulder–wrist line (radians).
DEFAULT_SWIVEL = math.radians(20.0)
#: Elbow flexion range (reference/anatomy.md: 0–145°).
ELBOW_MAX_FLEX = math.radians(145.0)
#: Forearm pronation/supination taken over from the wrist, each way.
FOREARM_MAX_TWIST = math.radians(90.0)

_X = np.array([1.0, 0.0, 0.0])
_Y = np.array([0.0, 1.0, 0.0])
_Z = np.array([0.0, 0.0, 1.0])
_DOWN = np.array([0.0, 0.0, -1.0])

#: ``(location, hand, joint_positions (n, 3), absolute_rotations (n, 4)) -> (3,)`` model-space
#: point of a named body site for that hand in the current pose.
SiteResolver = Callable[[str, str, np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True, eq=False)
class ArmSolution:
    """The result of :func:`solve_arm`.

    Attributes:
        rotations: ``{"sPaze", "sPredlokti", "sZapesti"} -> (4,) float64`` keyframe-relative
            rotations, ``w x y z``.
        wrist: ``(3,) float64`` where the wrist joint ends up (model space).
        target: ``(3,) float64`` the point asked for.
        reachable: whether the target is within the arm's reach (then ``wrist == target``).
    """

    rotations: dict[str, np.ndarray]
    wrist: np.ndarray
    target: np.ndarray
    reachable: bool
    placed: np.ndarray | None = None

    @property
    def point(self) -> np.ndarray:
        """Where the placed point ended up: ``placed``, or the wrist when that was the point."""
        return self.wrist if self.placed is None else self.placed

    @property
    def error(self) -> float:
        """Distance in model units between the placed point and the target."""
        return float(np.linalg.norm(self.point - self.target))


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _perp(v: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """The part of ``v`` perpendicular to the unit ``axis``."""
    return v - np.dot(v, axis) * axis


def _min_rotation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The smallest rotation taking unit vector a to unit vector b (``w x y z``)."""
    c = float(np.dot(a, b))
    if c < -1.0 + 1e-12:
        # opposite vectors: half a turn about any axis perpendicular to a
        other = _X if abs(a[0]) < 0.9 else _Y
        return np.concatenate([[0.0], _unit(np.cross(a, other))])
    q = np.concatenate([[1.0 + c], np.cross(a, b)])
    return q / np.linalg.norm(q)


def _frame_rotation(src: tuple[np.ndarray, np.ndarray], dst: tuple[np.ndarray, np.ndarray]):
    """The rotation taking the orthonormal frame built from ``src`` (primary, secondary) onto
    the one built from ``dst``."""

    def frame(primary, secondary):
        x = _unit(primary)
        y = _unit(_perp(secondary, x))
        return np.stack([x, y, np.cross(x, y)], axis=1)

    return _matrix_quat(frame(*dst) @ frame(*src).T)


def _matrix_quat(m: np.ndarray) -> np.ndarray:
    """The unit quaternion (``w x y z``) of one 3×3 rotation matrix (Shepperd's method; scipy's
    batch converter costs more than the whole IK step for a single matrix)."""
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0.0:
        r = math.sqrt(1.0 + tr) * 2.0
        q = [0.25 * r, (m[2, 1] - m[1, 2]) / r, (m[0, 2] - m[2, 0]) / r, (m[1, 0] - m[0, 1]) / r]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        r = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2.0
        q = [(m[2, 1] - m[1, 2]) / r, 0.25 * r, (m[0, 1] + m[1, 0]) / r, (m[0, 2] + m[2, 0]) / r]
    elif m[1, 1] > m[2, 2]:
        r = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2.0
        q = [(m[0, 2] - m[2, 0]) / r, (m[0, 1] + m[1, 0]) / r, 0.25 * r, (m[1, 2] + m[2, 1]) / r]
    else:
        r = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2.0
        q = [(m[1, 0] - m[0, 1]) / r, (m[0, 2] + m[2, 0]) / r, (m[1, 2] + m[2, 1]) / r, 0.25 * r]
    q = np.array(q)
    return rotation.canonical(q / np.linalg.norm(q))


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
) -> ArmSolution:
    """Place the wrist joint of ``hand`` (or a point of the hand) at ``target``.

    Args:
        skeleton: the avatar's skeleton.
        pose: ``(n, 4)`` keyframe-relative rotations of the current pose (its trunk, head and
            shoulder-girdle bones decide where the shoulder is; the arm's own three bones are
            replaced, except that the wrist keeps its rotation when neither ``palm`` nor
            ``fingers`` is given).
        hand: ``"P"`` or ``"L"``.
        target: ``(3,)`` model-space point.
        palm: ``(3,)`` direction the palm should face, or ``None``.
        fingers: ``(3,)`` direction the fingers should point, or ``None``.
        swivel: outward turn of the elbow (radians) from straight below the shoulder–wrist line.
        hand_point: ``(3,)`` a point in the hand's bone frame (``Zapesti``, e.g.
            :func:`palm_centre`) to place at ``target`` instead of the wrist joint. The wrist's
            target is then ``target`` minus that point turned by the hand's orientation, which
            depends on the arm unless both ``palm`` and ``fingers`` fix it: a few fixed-point
            steps settle it (to 1e-9 m within reach).

    Raises:
        ModelError: the skeleton lacks the arm chain.
    """
    target = np.asarray(target, dtype=np.float64).reshape(3)
    base = _arm_base(skeleton, pose, hand)
    if hand_point is None:
        return _solve_wrist(skeleton, pose, base, target, palm, fingers, swivel)[0]
    offset = np.asarray(hand_point, dtype=np.float64).reshape(3)
    wrist_target = target
    placed = None
    for _ in range(25):
        sol, hand_q = _solve_wrist(skeleton, pose, base, wrist_target, palm, fingers, swivel)
        reach = rotation.rotate(hand_q, offset)
        placed = sol.wrist + reach
        # the hand's orientation depends (mildly) on where the wrist goes: fixed-point steps,
        # until the wrist's target stays put (out of reach the placed point never gets there)
        step = target - reach
        if np.linalg.norm(placed - target) < 1e-11 or np.linalg.norm(step - wrist_target) < 1e-12:
            break
        wrist_target = step
    reachable = bool(sol.reachable and np.linalg.norm(placed - target) < 1e-6)
    return ArmSolution(sol.rotations, sol.wrist, target, reachable, placed)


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


def _arm_base(skeleton: Skeleton, pose: np.ndarray, hand: str):
    """What the arm IK needs from the rest of the pose: the chain's bone ids, the shoulder
    joint, the upper arm's rest orientation in the current pose, the wrist's current place."""
    s, e, w = _chain(skeleton, hand)
    abs_t, abs_q = _path_forward(skeleton, np.asarray(pose, dtype=np.float64), w)
    parent = skeleton.parents[s]
    parent_q = abs_q[parent] if parent >= 0 else rotation.IDENTITY
    w_s = rotation.multiply(parent_q, skeleton.rotation[s])  # Paze's rest orientation, now
    return s, e, w, abs_t[s], w_s, abs_t[w], hand


def _path_forward(skeleton: Skeleton, pose: np.ndarray, bone: int):
    """Absolute positions and rotations of ``bone`` and its ancestors only (a dict each):
    the arm needs the path from the root to the wrist, not the fingers or the other side."""
    path = []
    b = bone
    while b >= 0:
        if len(path) == len(skeleton.parents):  # a hand-built skeleton with a parent loop
            raise ModelError("the bone's parents form a loop: it has no root",
                             item=skeleton.names[bone])
        path.append(b)
        b = int(skeleton.parents[b])
    abs_t: dict[int, np.ndarray] = {}
    abs_q: dict[int, np.ndarray] = {}
    for b in reversed(path):
        local = rotation.multiply(skeleton.rotation[b], pose[b])
        p = int(skeleton.parents[b])
        if p < 0:
            abs_t[b], abs_q[b] = np.array(skeleton.translation[b], dtype=np.float64), local
        else:
            abs_t[b] = abs_t[p] + rotation.rotate(abs_q[p], skeleton.translation[b])
            abs_q[b] = rotation.multiply(abs_q[p], local)
    return abs_t, abs_q


def _solve_wrist(skeleton, pose, base, target, palm, fingers, swivel):
    """The wrist joint at ``target``: ``(ArmSolution, absolute hand rotation)``."""
    s, e, w, shoulder, w_s, wrist_now, hand = base
    pose = np.asarray(pose, dtype=np.float64)
    target = np.asarray(target, dtype=np.float64).reshape(3)

    t_e = skeleton.translation[e]  # elbow in the upper arm's frame
    t_w = skeleton.translation[w]  # wrist in the forearm's frame
    m_e = skeleton.rotation[e]
    l1, l2 = float(np.linalg.norm(t_e)), float(np.linalg.norm(t_w))
    if l1 < 1e-9 or l2 < 1e-9:
        raise ModelError("the upper arm or forearm has zero length", item=skeleton.names[e])

    # |shoulder→wrist|² = c + a cos φ + b sin φ for an elbow flexion φ about the joint's X.
    p = rotation.rotate(rotation.conjugate(m_e), t_e)
    r = t_w
    c0 = l1 * l1 + l2 * l2 + 2.0 * p[0] * r[0]
    a0 = 2.0 * (p[1] * r[1] + p[2] * r[2])
    b0 = 2.0 * (p[2] * r[1] - p[1] * r[2])

    def reach(phi: float) -> float:
        return math.sqrt(max(c0 + a0 * math.cos(phi) + b0 * math.sin(phi), 0.0))

    to_target = target - shoulder
    dist = float(np.linalg.norm(to_target))
    amp = math.hypot(a0, b0)
    phase = math.atan2(b0, a0)
    candidates = [0.0, ELBOW_MAX_FLEX]
    if amp > 1e-15:
        cos_val = max(-1.0, min(1.0, (dist * dist - c0) / amp))
        for sign in (1.0, -1.0):
            phi = phase + sign * math.acos(cos_val)
            phi = math.remainder(phi, 2.0 * math.pi)
            if 0.0 <= phi <= ELBOW_MAX_FLEX:
                candidates.append(phi)
    # the flexion whose reach is closest to the target distance (ties: the least bent)
    phi = min(candidates, key=lambda f: (round(abs(reach(f) - dist), 12), f))
    q_e = rotation.from_axis_angle(_X, np.float64(phi))
    wrist_in_arm = t_e + rotation.rotate(rotation.multiply(m_e, q_e), t_w)
    d = float(np.linalg.norm(wrist_in_arm))
    reachable = abs(d - dist) <= 1e-9 * max(1.0, dist)

    # Direction to the target; at the shoulder itself, keep the arm where it points now.
    if dist > 1e-9:
        axis = to_target / dist
    else:
        axis = _unit(wrist_now - shoulder)
    outward = np.array([-1.0, 0.0, 0.0]) if hand == "P" else np.array([1.0, 0.0, 0.0])
    down = _perp(_DOWN, axis)
    if np.linalg.norm(down) < 1e-6:
        down = _perp(outward, axis)
    down = _unit(down)
    side = np.cross(axis, down)
    if np.dot(side, outward) < 0.0:
        side = -side
    elbow_dir = math.cos(swivel) * down + math.sin(swivel) * side

    along = float(np.dot(t_e, wrist_in_arm)) / d
    radius = math.sqrt(max(l1 * l1 - along * along, 0.0))
    inv_ws = rotation.conjugate(w_s)
    axis_local = rotation.rotate(inv_ws, axis)
    elbow_local = rotation.rotate(inv_ws, along * axis + radius * elbow_dir)
    if radius > 1e-6 * l1:
        src_secondary = t_e
        dst_secondary = elbow_local
    else:
        # Straight arm: orient by the way the elbow would go when it starts to bend (behind the
        # shoulder–wrist line, opposite to the forearm's flexion direction, its rest +Z).
        src_secondary = -rotation.rotate(m_e, _Z)
        dst_secondary = rotation.rotate(inv_ws, elbow_dir)
    q_s = _frame_rotation((wrist_in_arm, src_secondary), (axis_local, dst_secondary))

    q_w = pose[w]
    if palm is not None or fingers is not None:
        forearm = rotation.multiply(rotation.multiply(w_s, q_s), rotation.multiply(m_e, q_e))
        hand_rest = rotation.multiply(forearm, skeleton.rotation[w])
        want = _hand_orientation(rotation.multiply(hand_rest, q_w), palm, fingers)
        q_w = rotation.multiply(rotation.conjugate(hand_rest), want)
        # Split off the twist about the forearm's axis (elbow → wrist), pronation/supination,
        # and give it to the forearm, where it leaves the wrist joint in place.
        fore_axis = _unit(t_w)
        a_w = rotation.rotate(rotation.conjugate(skeleton.rotation[w]), fore_axis)
        q_w = rotation.canonical(q_w)
        proj = float(np.dot(q_w[1:], a_w))
        tau = 2.0 * math.atan2(proj, q_w[0])
        tau = math.remainder(tau, 2.0 * math.pi)
        tau = max(-FOREARM_MAX_TWIST, min(FOREARM_MAX_TWIST, tau))
        q_e = rotation.multiply(q_e, rotation.from_axis_angle(fore_axis, np.float64(tau)))
        q_w = rotation.multiply(rotation.from_axis_angle(a_w, np.float64(-tau)), q_w)

    q_w = rotation.canonical(rotation.normalize(q_w))
    rotations = {
        skeleton.names[s]: rotation.canonical(q_s),
        skeleton.names[e]: rotation.canonical(q_e),
        skeleton.names[w]: q_w,
    }
    # forward kinematics of the three bones, from the shoulder's state computed once
    upper = rotation.multiply(w_s, q_s)
    fore = rotation.multiply(upper, rotation.multiply(m_e, q_e))
    wrist = shoulder + rotation.rotate(upper, t_e + rotation.rotate(rotation.multiply(m_e, q_e), t_w))
    hand_q = rotation.multiply(fore, rotation.multiply(skeleton.rotation[w], q_w))
    return ArmSolution(rotations, wrist, target, bool(reachable)), hand_q


def _hand_orientation(current: np.ndarray, palm, fingers) -> np.ndarray:
    """Absolute hand rotation with its +Z (palm) and/or +Y (fingers) turned as asked, changing
    ``current`` as little as possible for what is not asked."""
    if fingers is not None and palm is not None:
        f = _unit(np.asarray(fingers, dtype=np.float64))
        pm = _perp(np.asarray(palm, dtype=np.float64), f)
        if np.linalg.norm(pm) < 1e-9:
            # palm along the fingers is impossible: keep the current palm as close as possible
            pm = _perp(rotation.rotate(current, _Z), f)
        z = _unit(pm)
        m = np.stack([np.cross(f, z), f, z], axis=1)
        return _matrix_quat(m)
    if fingers is not None:
        cur, want = rotation.rotate(current, _Y), _unit(np.asarray(fingers, dtype=np.float64))
    else:
        cur, want = rotation.rotate(current, _Z), _unit(np.asarray(palm, dtype=np.float64))
    return rotation.multiply(_min_rotation(cur, want), current)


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
