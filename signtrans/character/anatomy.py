"""Anatomical joint angles ↔ keyframe quaternions, and the left/right mirror map.

The rule (design §2, pose semantics). Every bone's *rest frame* is its absolute orientation in
the canonical rest pose (standing, arms hanging at the sides, palms toward the thighs, thumbs
forward, fingers straight and together):

* local **Y** runs along the bone, from its joint toward the next joint (distal);
* local **X** is the joint's flexion axis, oriented so that a positive rotation about X is
  anatomical flexion (a finger curls toward the palm, the elbow brings the forearm forward,
  the spine and head bend forward);
* local **Z** = X × Y completes a right-handed frame.

Left-side frames are the mirror images of the right-side ones through the body's midline
(world x → −x) with X negated, so that they stay right-handed: ``X_L = −M X_P``, ``Y_L = M Y_P``,
``Z_L = M Z_P``. A rotation ``(w, x, y, z)`` on one side therefore looks, on the other side,
like ``(w, x, −y, −z)``: :func:`mirror_rotation`. Midline bones are their own mirror and obey the
same map.

A keyframe quaternion q is relative to that rest frame (the bone's local rotation is
``rest_local ⊗ q``). :func:`anatomical_rotation` builds q from degrees:
``q = Rz(s_z·spread) ⊗ Rx(flex) ⊗ Ry(s_y·twist)`` on the right side, mirrored on the left, where
the per-bone signs ``s_z``, ``s_y`` (in :data:`AXIS_SIGNS`) make positive ``spread`` mean
abduction (away from the body's midline for the trunk-to-wrist chain; for fingers, away from the
hand's middle finger, with the middle finger itself spreading toward the thumb) and positive
``twist`` mean inward rotation (internal rotation of the upper arm, pronation of the forearm).
The same numbers on L and P bones give mirror-image poses.
"""

from __future__ import annotations

import numpy as np

from .. import rotation
from .bones import side_of

__all__ = ["AXIS_SIGNS", "axis_signs", "anatomical_rotation", "mirror_rotation", "to_angles"]

#: (spread sign, twist sign) for right-side and midline bones, by bone name without its side
#: prefix. The avatar's rest frames fix Z = X × Y, so whether +Z is abduction depends on the
#: limb; these signs are checked against forward kinematics in tests/test_anatomy.py.
#:
#: Derivation (right side, rest frames of ``models/anna/README.md``): the trunk and head have
#: X to the avatar's left, Y up, Z forward, so +Z tilts them to the avatar's right and +Y turns
#: the face to its left; the arm has X to the right, Y down, Z forward, so +Z swings it toward
#: the midline (adduction) and +Y turns its front outward (external rotation, supination); the
#: hand and fingers have X radial, Y distal, Z out of the palm, so +Z moves them ulnarly; the
#: thumb's +Z moves it toward the back of the hand. Each sign below turns that into the
#: anatomical sense.
AXIS_SIGNS: dict[str, tuple[float, float]] = {
    # Midline: positive spread bends to the avatar's left, positive twist turns to its left.
    "Panev": (-1.0, 1.0),
    "Zada": (-1.0, 1.0),
    "Krk": (-1.0, 1.0),
    "Hlava": (-1.0, 1.0),
    # Face: flexion opens the jaw, closes a lid, raises a brow; spread moves the chin toward
    # the avatar's right (the jaw) and is unused for lids and brows.
    "Celist": (1.0, 1.0),
    "Vicko": (1.0, 1.0),
    "Oboci": (1.0, 1.0),
    # Eyes: flexion looks down, positive spread looks toward the avatar's own side (out).
    "Oko": (1.0, 1.0),
    # Lips and mouth corners (see the avatar's skeleton): flexion of a corner rounds the mouth.
    "HorniRet": (1.0, 1.0),
    "DolniRet": (1.0, 1.0),
    "Koutek": (1.0, 1.0),
    # Shoulder girdle: flexion = protraction, spread = elevation (a shrug), twist rolls the
    # front of the shoulder down.
    "Rameno": (-1.0, -1.0),
    # Arm: spread = abduction (sideways away from the body), twist = internal rotation of the
    # upper arm and pronation of the forearm.
    "Paze": (-1.0, -1.0),
    "Predlokti": (-1.0, -1.0),
    # Wrist: spread = radial deviation (anatomical abduction), twist = pronation.
    "Zapesti": (-1.0, -1.0),
    # Fingers: spread away from the middle finger (the middle finger itself toward the
    # thumb); twist in the sense of pronation. Thumb: spread = palmar abduction.
    "Palec": (-1.0, -1.0),
    "UKazovacek": (-1.0, -1.0),
    "Prostrednicek": (-1.0, -1.0),
    "Prstenicek": (1.0, -1.0),
    "Malicek": (1.0, -1.0),
}


def axis_signs(bone: str) -> tuple[float, float]:
    """``(spread sign, twist sign)`` of a bone (the right-side value for either side)."""
    base = bone[1:] if side_of(bone) else bone
    if base in AXIS_SIGNS:
        return AXIS_SIGNS[base]
    # Finger joints share their finger's signs: "UKazovacekB" -> "UKazovacek".
    if base[-1:] in ("A", "B", "C") and base[:-1] in AXIS_SIGNS:
        return AXIS_SIGNS[base[:-1]]
    return (1.0, 1.0)


def mirror_rotation(q: np.ndarray) -> np.ndarray:
    """The same-looking rotation on the other side: ``(w, x, y, z) → (w, x, −y, −z)``.

    ``q``: ``(..., 4)`` ``w x y z``. An involution; exact.
    """
    q = np.asarray(q, dtype=np.float64)
    return q * np.array([1.0, 1.0, -1.0, -1.0])


def anatomical_rotation(
    bone: str, flex: float = 0.0, spread: float = 0.0, twist: float = 0.0
) -> np.ndarray:
    """``(4,)`` keyframe quaternion (``w x y z``) of a joint posed by anatomical angles in degrees."""
    s_spread, s_twist = axis_signs(bone)
    q = rotation.from_euler("ZXY", np.array([s_spread * spread, flex, s_twist * twist]))
    if side_of(bone) == "L":
        q = mirror_rotation(q)
    return q


def to_angles(bone: str, q: np.ndarray) -> tuple[float, float, float]:
    """Inverse of :func:`anatomical_rotation`: ``(flex, spread, twist)`` in degrees.

    Unique away from the gimbal singularity (flex = ±90°), like any Euler decomposition.
    """
    from scipy.spatial.transform import Rotation

    q = np.asarray(q, dtype=np.float64)
    if side_of(bone) == "L":
        q = mirror_rotation(q)
    z, x, y = Rotation.from_quat(rotation.to_scipy(q)).as_euler("ZXY", degrees=True)
    s_spread, s_twist = axis_signs(bone)
    return float(x), float(s_spread * z), float(s_twist * y)
