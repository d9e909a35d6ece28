"""Recorded arm poses played within the elbow's height rule (issue 15, the joint-limit bar).

The two-handed letters are recordings retargeted by :mod:`signtrans.importers.pose`, which
places each hand where the recording has it and lets the IK choose the elbow: the recording's
elbow is not used. At the two-handed T and K the recorded hands are close before the right
shoulder (the wrist 17–19 cm from the shoulder joint, the elbow at its 145° limit), where the
IK's swivel turned the elbow out to the side at the shoulder's height; played with the girdle
the transition into the letter leaves raised (5.8° elevated, 5.5° protracted), it stood above
the shoulder, T 2.0 cm, K 0.27 cm. The recording holds that elbow 20–22 cm below the shoulder
through the hold (its body landmarks at the avatar's scale; docs/motion.md): the height is the
retarget's, not the signer's. The swivel cannot take it that low with the hand kept (the
wrist's ulnar deviation would pass its limit); the hands' depth, which the importer cannot read
from the recording, is what puts the arm so folded.

:func:`lower_elbows` turns such an arm about its own shoulder–wrist line (the swivel) until
the elbow is :data:`ELBOW_CLEARANCE` below the shoulder joint, and turns the wrist back so that
the hand keeps its place and its orientation in space: the hands' contact, the fingers and the
elbow's flexion are the recording's as before, only the elbow's place on its circle moves. It
turns no further than keeps the wrist, the pronation and the upper arm's twist within the soft
range's onset where they were within it.
"""

from __future__ import annotations

import numpy as np

from .. import rotation
from . import posture
from .ik import ELBOW_CLEARANCE  # how far below the shoulder a lowered elbow is put (m)

__all__ = ["ELBOW_CLEARANCE", "lower_elbows"]

#: Bisection steps for the share of the swivel that keeps the arm's other limits.
_STEPS = 20


def _forward(skeleton, pose: np.ndarray):
    from ..character.kinematics import absolute_transforms, local_rotations

    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation,
                                          local_rotations(skeleton, pose[None]))
    return abs_t[0], abs_q[0]


def _swivelled(pose: np.ndarray, abs_q: np.ndarray, i_s: int, i_w: int, world: np.ndarray):
    """``pose`` with the upper arm (bone ``i_s``) turned by the model-space rotation ``world``
    and the wrist (bone ``i_w``) turned back by it, so that the hand keeps its orientation."""
    out = np.array(pose, copy=True)
    # the key's rotation is in the bone's rest frame: its model-space orientation is the
    # bone's absolute rotation without the key's own
    frame_s = rotation.multiply(abs_q[i_s], rotation.conjugate(pose[i_s]))
    turn_s = rotation.multiply(rotation.multiply(rotation.conjugate(frame_s), world), frame_s)
    out[i_s] = rotation.normalize(rotation.multiply(turn_s, pose[i_s]))
    frame_w = rotation.multiply(abs_q[i_w], rotation.conjugate(pose[i_w]))
    back = rotation.multiply(rotation.multiply(rotation.conjugate(frame_w),
                                               rotation.conjugate(world)), frame_w)
    out[i_w] = rotation.normalize(rotation.multiply(back, pose[i_w]))
    return out


def _excess(skeleton, pose: np.ndarray, hand: str) -> np.ndarray:
    """``(7,)`` how far (degrees) ``hand``'s wrist, pronation and upper-arm twist in ``pose``
    are past the soft range's onset (limit less ``SOLVE_MARGIN``), where the IK keeps the
    keys it solves: an authored key left between the onset and the limit gives the spline
    no soft range, and it overshoots (docs/motion.md, the recorded elbows at the limit)."""
    a = posture.arm_angles(skeleton, pose[None], hand)
    m = posture.SOLVE_MARGIN
    return np.array([
        a.wrist_flex[0] - (posture.WRIST_FLEX - m),
        -a.wrist_flex[0] - (posture.WRIST_EXTEND - m),
        a.wrist_deviation[0] - (posture.WRIST_RADIAL - m),
        -a.wrist_deviation[0] - (posture.WRIST_ULNAR - m),
        abs(a.pronation[0]) - (posture.PRONATION - m),
        a.shoulder_rotation[0] - (posture.SHOULDER_INTERNAL - m),
        -a.shoulder_rotation[0] - (posture.SHOULDER_EXTERNAL - m),
    ])


def lower_elbows(skeleton, pose: np.ndarray, sides: str = "PL") -> np.ndarray:
    """``pose`` ``(n_bones, 4)`` with each arm of ``sides`` whose elbow is less than
    :data:`ELBOW_CLEARANCE` below its shoulder joint (the hand below the top of the head)
    swivelled down to it, the hand kept in place and orientation; the same array where no
    arm is lowered.

    The swivel is the least turn about the shoulder–wrist line that brings the elbow there
    (its lowest point on the circle where none does); where that turn would take the wrist
    or the upper arm's twist past the soft range's onset where the arm was within it (or
    further past it than it was), the largest share of it that does not."""
    out = None
    for hand in sides:
        names = [f"{hand}{b}" for b in ("Paze", "Predlokti", "Zapesti")]
        if not all(n in skeleton.names for n in names):
            continue
        current = pose if out is None else out
        a = posture.arm_angles(skeleton, current[None], hand)
        if a.hand_above_head[0] or a.elbow_height[0] <= -ELBOW_CLEARANCE:
            continue
        i_s, i_e, i_w = (skeleton.index(n) for n in names)
        abs_t, abs_q = _forward(skeleton, current)
        s, e, w = abs_t[i_s], abs_t[i_e], abs_t[i_w]
        axis = w - s
        length = float(np.linalg.norm(axis))
        if length < 1e-6:
            continue
        axis /= length
        # the elbow on its circle about the line: centre c, radius vector r at swivel 0 here;
        # its height at swivel φ is c_z + r_z cos φ + (axis × r)_z sin φ
        c = s + axis * float(np.dot(e - s, axis))
        r = e - c
        side = np.cross(axis, r)
        amp = float(np.hypot(r[2], side[2]))
        if amp < 1e-9:
            continue  # the line is vertical: no swivel moves the elbow up or down
        want = s[2] - ELBOW_CLEARANCE
        phase = float(np.arctan2(side[2], r[2]))  # height = c_z + amp cos(φ − phase)
        lowest = phase + np.pi
        if c[2] - amp >= want:
            phi = float(np.angle(np.exp(1j * lowest)))  # none reaches: the lowest point
        else:
            # the two swivels at the wanted height; the nearer to 0 (the least turn)
            half = float(np.arccos(np.clip((want - c[2]) / amp, -1.0, 1.0)))
            options = [float(np.angle(np.exp(1j * (phase + sgn * half)))) for sgn in (1, -1)]
            phi = min(options, key=abs)
        # no angle further past its onset than it was (an angle within it stays within)
        room = np.maximum(_excess(skeleton, current, hand), 0.0) + 1e-9

        def turned(share: float, current=current, abs_q=abs_q, axis=axis, phi=phi,
                   i_s=i_s, i_w=i_w, hand=hand) -> np.ndarray:
            world = rotation.from_axis_angle(axis, share * phi)
            out = _swivelled(current, abs_q, i_s, i_w, world)
            # what the turn back would bend the wrist past the soft range's onset is
            # clamped, as the IK clamps it: the hand then faces within a degree or two of
            # the recording's (K: 1.2° of ulnar deviation, 0.1° of supination)
            out[i_w] = posture.limit_wrist(hand, out[i_w], posture.SOLVE_MARGIN)[0]
            return out

        best = turned(1.0)
        if (_excess(skeleton, best, hand) > room).any():
            lo, hi = 0.0, 1.0
            for _ in range(_STEPS):
                mid = 0.5 * (lo + hi)
                if (_excess(skeleton, turned(mid), hand) <= room).all():
                    lo = mid
                else:
                    hi = mid
            if lo <= 0.0:
                continue
            best = turned(lo)
        out = best
    return pose if out is None else out
