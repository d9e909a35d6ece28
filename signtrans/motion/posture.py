"""Natural arm posture: the joint limits, the shoulder girdle's rhythm, and how arm poses measure.

The arm IK (:mod:`signtrans.motion.ik`) uses this module to choose and bound a pose, and the
bar tests and ``benchmarks/bench_arms.py`` use it to measure any pose of the timeline. Angles
follow :mod:`signtrans.character.anatomy` (flexion about a joint's X, spread about Z, twist
about Y, ``q = Rz ⊗ Rx ⊗ Ry`` on the right side, mirrored on the left), computed here in
numpy over any number of poses (scipy's Euler conversion costs more than the whole IK step).

Limits (degrees, ``reference/anatomy.md``, the stricter where the issue's bar is stricter):

* wrist: flexion 75 / extension 70, radial deviation 20 / ulnar deviation 30;
* elbow: flexion 0–145;
* pronation/supination 80 each way, shared by the forearm and the wrist: the radius turns
  about the ulna along the whole forearm, so the forearm bone carries
  :data:`FOREARM_TWIST_SHARE` of it and the wrist the rest (the skin near the wrist is then not
  sheared by the whole turn at the elbow);
* shoulder: extension 60 (the upper arm behind the trunk's frontal plane), internal rotation
  70 / external rotation 90 (the twist of the upper arm about its own axis);
* the elbow stays at or below the shoulder unless the hand is above the head.

The **shoulder girdle** (the ``Rameno`` bones) follows the scapulohumeral rhythm: after the
first :data:`GIRDLE_ONSET` of arm elevation, about one degree of girdle for every two of the
arm (Inman et al. 1944), as elevation, and as protraction when the arm goes forward, up to
:data:`GIRDLE_MAX`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import rotation

__all__ = [
    "WRIST_FLEX", "WRIST_EXTEND", "WRIST_RADIAL", "WRIST_ULNAR", "ELBOW_FLEX", "PRONATION",
    "SHOULDER_EXTEND", "SHOULDER_INTERNAL", "SHOULDER_EXTERNAL", "FOREARM_TWIST_SHARE",
    "GIRDLE_RATIO", "GIRDLE_ONSET", "GIRDLE_MAX", "HEAD_HEIGHT", "SOLVE_MARGIN",
    "ELBOW_OFF_HINGE",
    "euler_zxy", "compose_zxy", "swing_twist", "from_swing_twist", "anatomical_angles", "girdle_rotation", "limit_wrist",
    "ArmAngles", "arm_angles", "Violation", "violations",
]

#: Wrist flexion (toward the palm) and extension, degrees.
WRIST_FLEX, WRIST_EXTEND = 75.0, 70.0
#: Wrist radial (thumb side, positive spread) and ulnar deviation, degrees.
WRIST_RADIAL, WRIST_ULNAR = 20.0, 30.0
#: Elbow flexion range, degrees.
ELBOW_FLEX = 145.0
#: Pronation and supination each way (forearm and wrist together), degrees.
PRONATION = 80.0
#: Shoulder extension, internal and external rotation, degrees.
SHOULDER_EXTEND, SHOULDER_INTERNAL, SHOULDER_EXTERNAL = 60.0, 70.0, 90.0
#: The forearm bone's part of pronation/supination; the wrist bone has the rest.
FOREARM_TWIST_SHARE = 0.7
#: Degrees of girdle per degree of arm elevation beyond the onset, and the onset and cap.
GIRDLE_RATIO, GIRDLE_ONSET, GIRDLE_MAX = 0.5, 30.0, 25.0
#: The head's top above its joint (m; reference/anatomy.md: chin to crown 0.22).
HEAD_HEIGHT = 0.20
#: Tolerance of the limit checks (degrees; metres for the elbow's height).
_TOL_DEG, _TOL_M = 0.5, 1e-3
#: How far inside its limits the IK keeps a joint at a key (degrees): the spline through the
#: keys overshoots them a little between keys.
SOLVE_MARGIN = 4.0
#: The elbow is a hinge at every key; between keys the interpolation of a flexion and a twist
#: that change together leaves it off its hinge by a few degrees (measured up to 8°), which
#: the check allows (a swing–twist interpolation of the forearm would remove it).
ELBOW_OFF_HINGE = 10.0

_SIGNS = {"Rameno": (-1.0, -1.0), "Paze": (-1.0, -1.0), "Predlokti": (-1.0, -1.0),
          "Zapesti": (-1.0, -1.0)}


def euler_zxy(q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(a, b, c)`` radians with ``q = Rz(a) ⊗ Rx(b) ⊗ Ry(c)`` for ``(..., 4)`` unit ``q``."""
    q = np.asarray(q, dtype=np.float64)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    # the matrix entries the decomposition needs (R = Rz Rx Ry: R21 = sin b, R20 = -cos b sin c,
    # R22 = cos b cos c, R01 = -sin a cos b, R11 = cos a cos b)
    r21 = 2.0 * (y * z + w * x)
    r20 = 2.0 * (x * z - w * y)
    r22 = 1.0 - 2.0 * (x * x + y * y)
    r01 = 2.0 * (x * y - w * z)
    r11 = 1.0 - 2.0 * (x * x + z * z)
    b = np.arcsin(np.clip(r21, -1.0, 1.0))
    return np.arctan2(-r01, r11), b, np.arctan2(-r20, r22)


def compose_zxy(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """``(..., 4)`` the rotation ``Rz(a) ⊗ Rx(b) ⊗ Ry(c)`` (radians)."""
    a, b, c = (np.asarray(v, dtype=np.float64) for v in (a, b, c))
    zero = np.zeros(np.broadcast_shapes(a.shape, b.shape, c.shape))
    qz = np.stack([np.cos(0.5 * a) + zero, zero, zero, np.sin(0.5 * a) + zero], axis=-1)
    qx = np.stack([np.cos(0.5 * b) + zero, np.sin(0.5 * b) + zero, zero, zero], axis=-1)
    qy = np.stack([np.cos(0.5 * c) + zero, zero, np.sin(0.5 * c) + zero, zero], axis=-1)
    return rotation.multiply(qz, rotation.multiply(qx, qy))


def _signs(bone: str) -> tuple[float, float]:
    return _SIGNS[bone[1:]] if bone[1:] in _SIGNS else _SIGNS.get(bone, (1.0, 1.0))


def swing_twist(q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(bend_x, bend_z, twist)`` radians of ``(..., 4)`` unit rotations ``q = swing ⊗
    twist``: the twist about the bone's own Y, then a swing about an axis in its X–Z plane,
    given as its rotation vector's X and Z parts. Unlike an Euler decomposition it does not
    wrap for bends past 90° (a wrist bent 150°, an elbow flexed 145°)."""
    q = rotation.canonical(np.asarray(q, dtype=np.float64))
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    twist = 2.0 * np.arctan2(y, w)
    # swing = q ⊗ conj(twist), twist = (cos t/2, 0, sin t/2, 0)
    n = np.maximum(np.hypot(w, y), 1e-300)
    c, s = w / n, y / n
    sw, sx, sz = w * c + y * s, x * c + z * s, z * c - x * s
    half = np.hypot(sx, sz)
    angle = 2.0 * np.arctan2(half, np.abs(sw))
    scale = np.where(half > 1e-12, angle / np.maximum(half, 1e-300), 2.0) * np.sign(sw + 1e-300)
    return sx * scale, sz * scale, twist


def from_swing_twist(bend_x, bend_z, twist) -> np.ndarray:
    """``(..., 4)`` the rotation of :func:`swing_twist`'s angles (radians)."""
    bx, bz, t = (np.asarray(v, dtype=np.float64) for v in (bend_x, bend_z, twist))
    bx, bz, t = np.broadcast_arrays(bx, bz, t)
    angle = np.hypot(bx, bz)
    k = np.where(angle > 1e-12, np.sin(0.5 * angle) / np.maximum(angle, 1e-300), 0.5)
    zero = np.zeros_like(angle)
    swing = np.stack([np.cos(0.5 * angle), bx * k, zero, bz * k], axis=-1)
    tw = np.stack([np.cos(0.5 * t), zero, np.sin(0.5 * t), zero], axis=-1)
    return rotation.multiply(swing, tw)


def anatomical_angles(bone: str, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(flex, spread, twist)`` degrees of ``(..., 4)`` keyframe rotations of an arm bone
    (``sRameno``, ``sPaze``, ``sPredlokti``, ``sZapesti``), in the anatomical senses of
    :mod:`signtrans.character.anatomy` (mirrored for the left side), measured as
    :func:`swing_twist`: the twist about the bone, and the bend's flexion and spread parts.
    For bends within about 60° they agree with :func:`signtrans.character.anatomy.to_angles`
    to a few degrees; past 90° they do not wrap."""
    q = np.asarray(q, dtype=np.float64)
    if bone[:1] == "L":
        q = q * np.array([1.0, 1.0, -1.0, -1.0])
    bx, bz, t = swing_twist(q)
    s_spread, s_twist = _signs(bone)
    return np.degrees(bx), s_spread * np.degrees(bz), s_twist * np.degrees(t)


def _from_angles(bone: str, flex, spread, twist) -> np.ndarray:
    s_spread, s_twist = _signs(bone)
    q = from_swing_twist(np.radians(flex), np.radians(s_spread * np.asarray(spread)),
                         np.radians(s_twist * np.asarray(twist)))
    if bone[:1] == "L":
        q = q * np.array([1.0, 1.0, -1.0, -1.0])
    return q


def girdle_rotation(hand: str, elevation: np.ndarray, forward: np.ndarray,
                    scale: np.ndarray | float = 1.0,
                    protraction: np.ndarray | float = 1.0) -> np.ndarray:
    """``(..., 4)`` keyframe rotation of ``{hand}Rameno`` for an arm raised ``elevation``
    degrees from hanging (``(...)``), ``forward`` ``(...)`` in ``[0, 1]`` the share of that
    elevation that is forward (flexion) rather than sideways; ``scale`` ``(...)`` scales the
    girdle's angles (the IK lowers it where it would bring the shoulder too near the hand),
    ``protraction`` ``(...)`` its protraction alone (the IK draws the shoulder back where a
    hand close in front of the face would otherwise lift the elbow above it)."""
    elevation = np.asarray(elevation, dtype=np.float64)
    g = np.clip(GIRDLE_RATIO * (elevation - GIRDLE_ONSET), 0.0, GIRDLE_MAX) * scale
    f = np.clip(np.asarray(forward, dtype=np.float64), 0.0, 1.0) * protraction
    # Rameno: flexion = protraction, spread = elevation (anatomy.AXIS_SIGNS)
    return _from_angles(f"{hand}Rameno", g * f, g, np.zeros_like(g))


def limit_wrist(hand: str, q: np.ndarray, margin: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """``((..., 4) rotations, (...) bool)``: wrist rotations with flexion/extension, deviation
    and the wrist's share of pronation clamped to their limits (less ``margin`` degrees), and
    whether each was."""
    bone = f"{hand}Zapesti"
    flex, spread, twist = anatomical_angles(bone, q)
    twist_max = (1.0 - FOREARM_TWIST_SHARE) * (PRONATION - margin)
    f = np.clip(flex, -(WRIST_EXTEND - margin), WRIST_FLEX - margin)
    s = np.clip(spread, -(WRIST_ULNAR - margin), WRIST_RADIAL - margin)
    t = np.clip(twist, -twist_max, twist_max)
    changed = (f != flex) | (s != spread) | (t != twist)
    if not np.any(changed):
        return rotation.canonical(q), changed
    out = np.where(changed[..., None], _from_angles(bone, f, s, t), q)
    return rotation.canonical(out), changed


@dataclass(frozen=True, eq=False)
class ArmAngles:
    """The anatomical angles of one arm over ``F`` poses (degrees; metres for heights).

    Attributes:
        hand: ``"P"`` or ``"L"``.
        wrist_flex, wrist_deviation, wrist_twist: ``(F,)`` flexion (+) / extension (−), radial
            (+) / ulnar (−) deviation, the wrist's part of pronation (+).
        elbow_flex, elbow_spread: ``(F,)`` elbow flexion, and its off-hinge angle (0 for a
            pure hinge).
        pronation: ``(F,)`` forearm plus wrist twist (pronation +).
        shoulder_elevation: ``(F,)`` the upper arm's angle from hanging, in the trunk's frame.
        shoulder_extension: ``(F,)`` how far the upper arm points behind the trunk's frontal
            plane (0 in front of it).
        shoulder_rotation: ``(F,)`` internal (+) / external (−) rotation: the upper arm's twist
            about its own axis.
        girdle_elevation, girdle_protraction: ``(F,)`` the ``Rameno`` bone's angles.
        elbow_height: ``(F,)`` the elbow above the shoulder joint (m; negative below).
        hand_above_head: ``(F,)`` bool, the palm centre above the top of the head.
    """

    hand: str
    wrist_flex: np.ndarray
    wrist_deviation: np.ndarray
    wrist_twist: np.ndarray
    elbow_flex: np.ndarray
    elbow_spread: np.ndarray
    pronation: np.ndarray
    shoulder_elevation: np.ndarray
    shoulder_extension: np.ndarray
    shoulder_rotation: np.ndarray
    girdle_elevation: np.ndarray
    girdle_protraction: np.ndarray
    elbow_height: np.ndarray
    hand_above_head: np.ndarray


def _twist_about_y(q: np.ndarray) -> np.ndarray:
    """``(...)`` radians: the twist part of ``q`` about its frame's Y (swing-twist)."""
    q = rotation.canonical(q)
    return 2.0 * np.arctan2(q[..., 2], q[..., 0])


def arm_angles(skeleton, poses: np.ndarray, hand: str) -> ArmAngles:
    """Measure one arm in ``(F, n_bones, 4)`` keyframe-relative poses (skeleton order).

    Raises ``KeyError`` if the skeleton lacks the arm's bones.
    """
    from ..character.kinematics import absolute_transforms, local_rotations

    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim == 2:
        poses = poses[None]
    idx = {b: skeleton.index(f"{hand}{b}") for b in ("Paze", "Predlokti", "Zapesti")}
    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation,
                                          local_rotations(skeleton, poses))
    _, rest_q, _ = absolute_transforms(skeleton, skeleton.translation,
                                       local_rotations(skeleton, rotation.identity((1, len(skeleton)))))
    s, e, w = idx["Paze"], idx["Predlokti"], idx["Zapesti"]
    wf, wd, wt = anatomical_angles(f"{hand}Zapesti", poses[:, w])
    ef, es, et = anatomical_angles(f"{hand}Predlokti", poses[:, e])
    # the upper arm's direction in the trunk's frame (the girdle's parent, or the arm's)
    trunk = skeleton.parents[s]
    if trunk >= 0 and skeleton.names[trunk] == f"{hand}Rameno":
        trunk = skeleton.parents[trunk]
        girdle = anatomical_angles(f"{hand}Rameno", poses[:, skeleton.parents[s]])
        g_elev, g_prot = girdle[1], girdle[0]
    else:
        g_elev = g_prot = np.zeros(len(poses))
    if trunk >= 0:
        delta = rotation.multiply(abs_q[:, trunk], rotation.conjugate(rest_q[:, trunk]))
    else:
        delta = rotation.identity(len(poses))
    upper = abs_t[:, e] - abs_t[:, s]
    local = rotation.rotate(rotation.conjugate(delta), upper)
    local /= np.linalg.norm(local, axis=-1, keepdims=True)
    elevation = np.degrees(np.arccos(np.clip(-local[:, 2], -1.0, 1.0)))
    backward = np.maximum(local[:, 1], 0.0)  # the avatar faces −Y
    # extension is measured below the shoulder (an arm raised behind the head is flexion past
    # 180°, which no target in the signing space asks for)
    extension = np.where(local[:, 2] < 0.0,
                         np.degrees(np.arctan2(backward, np.maximum(-local[:, 2], 1e-12))), 0.0)
    _, s_twist = _signs(f"{hand}Paze")
    q_s = poses[:, s]
    if hand == "L":
        q_s = q_s * np.array([1.0, 1.0, -1.0, -1.0])
    rot = s_twist * np.degrees(_twist_about_y(q_s))
    head = skeleton.index("Hlava") if "Hlava" in skeleton.names else -1
    palm = None
    try:
        from .ik import palm_centre

        palm = palm_centre(skeleton, hand)
    except Exception:  # noqa: BLE001 - a skeleton without fingers measures the wrist
        palm = None
    hand_pt = abs_t[:, w] + (rotation.rotate(abs_q[:, w], palm) if palm is not None else 0.0)
    if head >= 0:
        top = abs_t[:, head] + rotation.rotate(abs_q[:, head], np.array([0.0, HEAD_HEIGHT, 0.0]))
        above = hand_pt[:, 2] > top[:, 2]
    else:
        above = np.zeros(len(poses), bool)
    return ArmAngles(hand, wf, wd, wt, ef, es, et + wt, elevation, extension, rot, g_elev,
                     g_prot, abs_t[:, e, 2] - abs_t[:, s, 2], above)


@dataclass(frozen=True)
class Violation:
    """One limit broken at one pose: which, by how much, where."""

    hand: str
    what: str
    frame: int
    value: float
    limit: float

    def __str__(self) -> str:
        digits = 3 if "(m)" in self.what else 1
        return (f"{self.hand} {self.what} {self.value:.{digits}f} beyond {self.limit:.{digits}f} "
                f"at pose {self.frame}")


def violations(angles: ArmAngles) -> list[Violation]:
    """Every pose of ``angles`` outside a limit of the module docstring (the worst of each
    kind first)."""
    a = angles
    checks = [
        ("wrist flexion", a.wrist_flex, WRIST_FLEX, 1.0),
        ("wrist extension", -a.wrist_flex, WRIST_EXTEND, 1.0),
        ("wrist radial deviation", a.wrist_deviation, WRIST_RADIAL, 1.0),
        ("wrist ulnar deviation", -a.wrist_deviation, WRIST_ULNAR, 1.0),
        ("pronation", a.pronation, PRONATION, 1.0),
        ("supination", -a.pronation, PRONATION, 1.0),
        ("elbow flexion", a.elbow_flex, ELBOW_FLEX, 1.0),
        ("elbow hyperextension", -a.elbow_flex, 0.0, 1.0),
        ("elbow off its hinge", np.abs(a.elbow_spread), ELBOW_OFF_HINGE, 1.0),
        ("shoulder extension", a.shoulder_extension, SHOULDER_EXTEND, 1.0),
        ("shoulder internal rotation", a.shoulder_rotation, SHOULDER_INTERNAL, 1.0),
        ("shoulder external rotation", -a.shoulder_rotation, SHOULDER_EXTERNAL, 1.0),
    ]
    out: list[Violation] = []
    for what, values, limit, _ in checks:
        bad = np.nonzero(values > limit + _TOL_DEG)[0]
        if len(bad):
            worst = bad[np.argmax(values[bad])]
            out.append(Violation(a.hand, what, int(worst), float(values[worst]), limit))
    salute = np.nonzero((a.elbow_height > _TOL_M) & ~a.hand_above_head)[0]
    if len(salute):
        worst = salute[np.argmax(a.elbow_height[salute])]
        out.append(Violation(a.hand, "elbow above the shoulder (m)", int(worst),
                             float(a.elbow_height[worst]), 0.0))
    return out


def worst_angles(angles: ArmAngles) -> dict[str, float]:
    """The extremes a report prints: the wrist's flexion, extension, radial and ulnar
    deviation, pronation either way (degrees), the highest elbow above the shoulder (m)
    without the hand above the head, and how many poses had it above."""
    a = angles
    salute = (a.elbow_height > _TOL_M) & ~a.hand_above_head
    return {
        "wrist_flex": float(a.wrist_flex.max(initial=0.0)),
        "wrist_extend": float((-a.wrist_flex).max(initial=0.0)),
        "wrist_radial": float(a.wrist_deviation.max(initial=0.0)),
        "wrist_ulnar": float((-a.wrist_deviation).max(initial=0.0)),
        "pronation": float(np.abs(a.pronation).max(initial=0.0)),
        "elbow_above": float(np.where(~a.hand_above_head, a.elbow_height, -np.inf).max(
            initial=-np.inf)),
        "salute_poses": int(salute.sum()),
    }
