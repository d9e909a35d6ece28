"""Anna's skeleton: joint positions and anatomical rest frames, as a Cal3D :class:`Skeleton`.

Every bone is described by its joint (where it rotates, model space, metres) and its rest
frame (three orthonormal world axes): Y along the bone toward its child joint, X the flexion
axis, Z = X × Y (``signtrans.character.anatomy``). Only the right side and the midline are
laid out by hand; the left side is their mirror image through the plane x = 0, with X
negated so that its frames stay right-handed. That construction is what makes the same
anatomical angles give mirror-image poses.

World: Z up, the avatar faces −Y, its left is +X (design §2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ... import rotation
from ..bones import mirror_name, side_of
from ..model import Skeleton

__all__ = ["BoneSpec", "HAND", "bone_specs", "build_skeleton", "MIRROR"]

#: The mirror through the body's midline (world x → −x).
MIRROR = np.diag([-1.0, 1.0, 1.0])

_DOWN = np.array([0.0, 0.0, -1.0])
_UP = np.array([0.0, 0.0, 1.0])
_FORWARD = np.array([0.0, -1.0, 0.0])
_LEFT = np.array([1.0, 0.0, 0.0])


@dataclass(frozen=True)
class BoneSpec:
    """One bone of the layout.

    Attributes:
        name: bone name (``bones.py``).
        parent: parent name, ``None`` for the root.
        joint: ``(3,) float64`` model-space joint position in the rest pose.
        frame: ``(3, 3) float64`` rest frame, columns X, Y, Z (world axes).
        length: metres from the joint to the bone's end along Y (the next joint, or the tip).
    """

    name: str
    parent: str | None
    joint: np.ndarray
    frame: np.ndarray
    length: float


def _frame(y: np.ndarray, x_hint: np.ndarray) -> np.ndarray:
    """Orthonormal frame with Y exactly ``y`` and X as close to ``x_hint`` as possible."""
    y = np.asarray(y, float) / np.linalg.norm(y)
    x = np.asarray(x_hint, float) - np.dot(x_hint, y) * y
    x /= np.linalg.norm(x)
    z = np.cross(x, y)
    return np.stack([x, y, z], axis=1)


class _Hand:
    """The right hand's layout in its own rest frame ("hand coordinates").

    Hand coordinates: ``hx`` toward the thumb side (radial; world −Y at rest), ``hy`` from the
    wrist toward the fingertips (world −Z), ``hz`` out of the palm (palmar; world +X, toward
    the thigh). Finger segment lengths follow reference/anatomy.md; the knuckles lie on an arc
    with the middle one furthest out.
    """

    fingers = ("UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")
    #: knuckle (MCP) positions in hand coordinates
    knuckles = {
        "UKazovacek": (0.0265, 0.0955, 0.0005),
        "Prostrednicek": (0.0085, 0.1000, 0.0010),
        "Prstenicek": (-0.0095, 0.0955, 0.0005),
        "Malicek": (-0.0265, 0.0835, -0.0005),
    }
    #: proximal, middle, distal segment lengths (the distal one to the fingertip)
    segments = {
        "UKazovacek": (0.0400, 0.0225, 0.0190),
        "Prostrednicek": (0.0440, 0.0260, 0.0195),
        "Prstenicek": (0.0410, 0.0255, 0.0190),
        "Malicek": (0.0330, 0.0185, 0.0180),
    }
    #: finger radius at the knuckle (sideways, the wider way)
    radius = {"UKazovacek": 0.0095, "Prostrednicek": 0.0100, "Prstenicek": 0.0093,
              "Malicek": 0.0081}
    thumb_cmc = (0.0215, 0.0215, 0.0080)
    thumb_segments = (0.0440, 0.0320, 0.0265)
    thumb_radius = 0.0108

    #: world axes of the hand frame at rest (right hand): X radial, Y distal, Z palmar
    frame = np.stack([_FORWARD, _DOWN, _LEFT], axis=1)

    @staticmethod
    def thumb_frame() -> np.ndarray:
        """The thumb's rest frame in hand coordinates (columns X, Y, Z).

        At rest the thumb runs down beside the index, angled radially and out of the palm
        plane, its pad turned toward the index and partly toward the palm; its flexion axis
        X is then close to the palm normal, so that flexing it crosses the palm.
        """
        hx, hy, hz = np.eye(3)
        y = hy + 0.40 * hx + 0.32 * hz
        pad = -np.cos(np.radians(40.0)) * hx + np.sin(np.radians(40.0)) * hz
        y = y / np.linalg.norm(y)
        z = pad - np.dot(pad, y) * y
        z /= np.linalg.norm(z)
        x = np.cross(y, z)
        return np.stack([x, y, z], axis=1)


HAND = _Hand


def _right_and_midline() -> list[BoneSpec]:
    specs: list[BoneSpec] = []

    def add(name, parent, joint, frame, length):
        specs.append(BoneSpec(name, parent, np.asarray(joint, float), frame, float(length)))

    up = _frame(_UP, _LEFT)  # spine and head: X to the avatar's left, flexion bends forward
    add("Panev", None, (0.0, 0.0, 1.00), up, 0.10)
    add("Zada", "Panev", (0.0, 0.0, 1.10), up, 0.35)
    add("Krk", "Zada", (0.0, 0.0, 1.45), up, 0.10)
    add("Hlava", "Krk", (0.0, 0.0, 1.55), up, 0.15)
    # The jaw hinges in front of the ears and runs forward and down to the chin; flexion
    # (about +x) opens the mouth.
    jaw_joint = np.array([0.0, -0.005, 1.565])
    chin = np.array([0.0, -0.085, 1.490])
    add("Celist", "Hlava", jaw_joint, _frame(chin - jaw_joint, _LEFT),
        np.linalg.norm(chin - jaw_joint))
    # Upper lids rotate about the eyeball centre; flexion (about +x) lowers them (a blink).
    eye = np.array([-0.0315, -0.071, 1.582])
    add("PVicko", "Hlava", eye, _frame(_FORWARD, _LEFT), 0.013)
    # Brows pivot behind the forehead; their flexion axis is −x so that flexion raises them
    # (the frequent grammatical brow raise).
    brow = np.array([-0.032, -0.040, 1.600])
    add("POboci", "Hlava", brow, _frame(_FORWARD, -_LEFT), 0.055)
    # The eyeball turns about its centre for gaze: flexion (about +x) looks down, spread
    # (about the downward Z) looks sideways.
    add("POko", "Hlava", eye, _frame(_FORWARD, _LEFT), 0.012)
    # Mouthing needs more than the jaw. The upper lip hangs from the base of the nose
    # (flexion about +x draws it back, negative flexion protrudes it); the lower lip stands on
    # the chin at the jaw's end (flexion pouts it forward and out, negative flexion tucks it
    # up to the upper teeth for f/v).
    nose_base = np.array([0.0, -0.084, 1.536])
    upper_lip = np.array([0.0, -0.094, 1.519])
    add("HorniRet", "Hlava", nose_base, _frame(upper_lip - nose_base, _LEFT),
        np.linalg.norm(upper_lip - nose_base))
    lower_lip = np.array([0.0, -0.095, 1.511])
    add("DolniRet", "Celist", chin, _frame(lower_lip - chin, _LEFT),
        np.linalg.norm(lower_lip - chin))
    # A mouth corner swings about a vertical axis through a pivot behind the lips: flexion
    # brings it toward the midline and forward (rounding), negative flexion draws it out and
    # back (spreading, a smile).
    corner = np.array([-0.0255, -0.088, 1.515])
    pivot = np.array([-0.002, -0.030, 1.515])
    add("PKoutek", "Hlava", pivot, _frame(corner - pivot, _UP), np.linalg.norm(corner - pivot))

    # Shoulder girdle from the sternoclavicular joint out to the shoulder joint; flexion about
    # the vertical axis brings the shoulder forward (protraction).
    sc = np.array([-0.025, -0.030, 1.400])
    shoulder = np.array([-0.182, 0.000, 1.388])
    add("PRameno", "Zada", sc, _frame(shoulder - sc, _UP), np.linalg.norm(shoulder - sc))
    # The arm hangs straight down; its flexion axis points to the right so that flexion
    # swings it forward.
    arm = _frame(_DOWN, -_LEFT)
    elbow = shoulder + np.array([0.0, 0.0, -0.303])
    wrist = elbow + np.array([0.0, 0.0, -0.256])
    add("PPaze", "PRameno", shoulder, arm, np.linalg.norm(elbow - shoulder))
    add("PPredlokti", "PPaze", elbow, arm, np.linalg.norm(wrist - elbow))
    hand = HAND.frame
    add("PZapesti", "PPredlokti", wrist, hand, 0.100)

    def hand_point(p):
        return wrist + hand @ np.asarray(p, float)

    tf = hand @ HAND.thumb_frame()
    j = hand_point(HAND.thumb_cmc)
    parent = "PZapesti"
    for seg, length in zip("ABC", HAND.thumb_segments, strict=True):
        add(f"PPalec{seg}", parent, j, tf, length)
        parent = f"PPalec{seg}"
        j = j + tf[:, 1] * length
    for finger in HAND.fingers:
        j = hand_point(HAND.knuckles[finger])
        parent = "PZapesti"
        for seg, length in zip("ABC", HAND.segments[finger], strict=True):
            add(f"P{finger}{seg}", parent, j, hand, length)
            parent = f"P{finger}{seg}"
            j = j + hand[:, 1] * length
    return specs


def _mirror(spec: BoneSpec) -> BoneSpec:
    d = np.diag([-1.0, 1.0, 1.0])
    return BoneSpec(
        name=mirror_name(spec.name),
        parent=None if spec.parent is None else mirror_name(spec.parent),
        joint=MIRROR @ spec.joint,
        frame=MIRROR @ spec.frame @ d,
        length=spec.length,
    )


def bone_specs() -> list[BoneSpec]:
    """Every bone, parents before children: midline, then left, then right (stable order)."""
    base = _right_and_midline()
    midline = [s for s in base if side_of(s.name) is None]
    right = [s for s in base if side_of(s.name) == "P"]
    left = [_mirror(s) for s in right]
    return midline + left + right


def build_skeleton(specs: list[BoneSpec] | None = None) -> Skeleton:
    """The Cal3D skeleton of the layout: relative rest transforms and inverse bind poses.

    Rest rotations are computed from the frames (``rest_local = R_parent⁻¹ R``), so that the
    bind pose reproduces every frame exactly and identity keyframes mean "rest".
    """
    specs = bone_specs() if specs is None else specs
    index = {s.name: i for i, s in enumerate(specs)}
    n = len(specs)
    parents = np.full(n, -1, np.int32)
    children: list[list[int]] = [[] for _ in range(n)]
    abs_q = np.zeros((n, 4))
    translation = np.zeros((n, 3))
    local_q = np.zeros((n, 4))
    for i, s in enumerate(specs):
        abs_q[i] = rotation.from_matrix(s.frame)
        if s.parent is None:
            translation[i] = s.joint
            local_q[i] = abs_q[i]
        else:
            p = index[s.parent]
            parents[i] = p
            children[p].append(i)
            inv_parent = rotation.conjugate(abs_q[p])
            translation[i] = rotation.rotate(inv_parent, s.joint - specs[p].joint)
            local_q[i] = rotation.canonical(rotation.multiply(inv_parent, abs_q[i]))
    joints = np.stack([s.joint for s in specs])
    inv_q = rotation.conjugate(abs_q)
    inv_t = -rotation.rotate(inv_q, joints)
    return Skeleton(
        names=tuple(s.name for s in specs),
        parents=parents,
        children=tuple(tuple(c) for c in children),
        translation=translation,
        rotation=local_q,
        inv_bind_translation=inv_t,
        inv_bind_rotation=inv_q,
    )
