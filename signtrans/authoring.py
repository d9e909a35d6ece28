"""Authoring tools: hand geometry by forward kinematics, the pose tool, sign preview and the
contact sheet. The library never prints; the CLI (``signtrans pose``, ``signtrans preview``,
``signtrans lexicon sheet``) is built on these functions.

* :func:`hand_geometry` and :func:`finger_states` read a pose the way a reviewer reads a photo:
  where each fingertip is and whether each finger is extended, curled, hooked or bent, from
  the joint positions that forward kinematics gives (the lexicon tests use them too).
* :func:`pose_keyframe` turns command-line style settings (a handshape, joint angles, a hand
  placement) into a one-keyframe :class:`~signtrans.lexicon.keyframes.Clip`;
  :func:`keyframe_xml` writes it as the XML to paste into a sign file.
* :func:`render_pose_still`, :func:`preview_clip` and :func:`contact_sheet` render.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .errors import OptionError

if TYPE_CHECKING:
    from .character.model import Skeleton
    from .lexicon.keyframes import Clip
    from .lexicon.lexicon import Lexicon

__all__ = [
    "DIGITS",
    "HandGeometry",
    "hand_geometry",
    "finger_states",
    "joint_bends",
    "pose_keyframe",
    "keyframe_xml",
    "clip_pose",
    "render_pose_still",
    "preview_clip",
    "contact_sheet",
    "pose_command",
    "preview_command",
]

#: The digits in the order of the hand tables: thumb, index, middle, ring, little.
DIGITS = ("Palec", "UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")
#: The distal segment has no child joint to end at; its length is taken as this fraction of
#: the middle segment (anatomy.md: distal ≈ 0.6–0.9 × middle, thumb ≈ 0.7 × proximal).
DISTAL_RATIO = 0.8


@dataclass(frozen=True)
class HandGeometry:
    """One hand's joints in its own frame, from forward kinematics.

    Coordinates are metres in the wrist's frame: ``x`` toward the thumb side (radial), ``y``
    from the wrist toward the fingers, ``z`` out of the palm (palmar) for the right hand; the
    left hand is mirrored (x negated) so that both read the same.

    Attributes:
        points: ``(5, 4, 3) float64``: per digit (thumb, index, middle, ring, little) the
            joints A, B, C and the tip.
        wrist: ``(3,)`` the wrist joint (the origin, kept for clarity).
    """

    points: np.ndarray
    wrist: np.ndarray

    @property
    def tips(self) -> np.ndarray:
        """``(5, 3)`` fingertip positions."""
        return self.points[:, 3, :]

    def segments(self) -> np.ndarray:
        """``(5, 3, 2, 3)`` the three segments of each digit as point pairs."""
        return np.stack([self.points[:, :-1, :], self.points[:, 1:, :]], axis=2)


def hand_geometry(skeleton: Skeleton, pose, hand: str = "P") -> HandGeometry:
    """The joints and fingertips of ``hand`` for a keyframe-relative ``pose``.

    ``pose`` is a mapping bone → ``(4,)`` ``w x y z`` (missing bones at rest) or a ``(n, 4)``
    array, as :func:`signtrans.character.kinematics.local_rotations` takes it.
    """
    from . import rotation
    from .character.kinematics import absolute_transforms, local_rotations

    q = local_rotations(skeleton, pose)
    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation, q)
    wrist_i = skeleton.index(f"{hand}Zapesti")
    inv = rotation.conjugate(abs_q[wrist_i])
    origin = abs_t[wrist_i]

    def local(p: np.ndarray) -> np.ndarray:
        v = rotation.rotate(inv, p - origin)
        return v * np.array([-1.0, 1.0, 1.0]) if hand == "L" else v

    points = np.zeros((5, 4, 3))
    for d, digit in enumerate(DIGITS):
        ids = [skeleton.index(f"{hand}{digit}{j}") for j in "ABC"]
        joints = abs_t[ids]
        distal = DISTAL_RATIO * np.linalg.norm(joints[2] - joints[1])
        # A bone's local Y runs along it (anatomy.py), so the tip lies along C's Y axis.
        tip = joints[2] + rotation.rotate(abs_q[ids[2]], np.array([0.0, distal, 0.0]))
        points[d, :3] = [local(p) for p in joints]
        points[d, 3] = local(tip)
    return HandGeometry(points, np.zeros(3))


def joint_bends(geometry: HandGeometry) -> np.ndarray:
    """``(5, 3)`` degrees each digit bends at its joints A, B, C, from the joint positions.

    For a finger, A's bend is measured from the hand's long axis (``y``), the others between
    successive segments; for the thumb, A is left 0 (its base joint moves the whole ray) and
    B, C are the bends between its segments. Unsigned: a bend is a bend.
    """
    out = np.zeros((5, 3))
    for d in range(5):
        p = geometry.points[d]
        segs = np.diff(p, axis=0)
        segs /= np.linalg.norm(segs, axis=1, keepdims=True)
        before = [np.array([0.0, 1.0, 0.0]), segs[0], segs[1]]
        for j in range(3):
            if d == 0 and j == 0:
                continue
            c = float(np.clip(np.dot(before[j], segs[j]), -1.0, 1.0))
            out[d, j] = np.degrees(np.arccos(c))
    return out


def finger_states(geometry: HandGeometry) -> str:
    """One letter per digit (thumb first): ``E`` extended, ``C`` curled, ``H`` hooked, ``B``
    bent at the knuckle only, ``c`` anything between (curved, rounded); the thumb is ``E``
    when straight and away from the palm, else ``f`` (folded: across, holding, opposed)."""
    bends = joint_bends(geometry)
    out = []
    tb = bends[0]
    tip = geometry.tips[0]
    # A straight thumb beside the index (Czech A) or stretched out (L, Y) counts as extended;
    # one bent over the palm, or standing out in front of it toward the fingertips (O, F),
    # does not.
    straight = tb[1] < 30 and tb[2] < 30
    in_front = tip[2] > 0.035
    out.append("E" if straight and not in_front else "f")
    for d in range(1, 5):
        mcp, pip, dip = bends[d]
        if mcp < 25 and pip < 25 and dip < 30:
            out.append("E")
        elif mcp >= 55 and pip >= 70:
            out.append("C")
        elif mcp < 35 and pip >= 60:
            out.append("H")
        elif mcp >= 55 and pip < 30:
            out.append("B")
        else:
            out.append("c")
    return "".join(out)
