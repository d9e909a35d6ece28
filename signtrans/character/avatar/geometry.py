"""Mesh building blocks for the generated character: skinned parts made of rings.

A :class:`Part` is a small triangle mesh with up to four bone influences per vertex and a
material name. Every surface is a *tube*: rings of points around a centre line (limbs,
fingers, torso, lips) or around an axis (head, eyes, as a sphere is a tube whose end rings
shrink to points). Faces wind counter-clockwise seen from outside, so normals point out.

Skin weights come from :func:`chain_weights`: along a chain of bones each joint hands the
vertices over from the proximal bone to the distal one inside a band about the joint. The
hand-over is deliberately steep at the joint itself (weights jump from ``JUMP`` to ``1 −
JUMP`` between the two rings that straddle it): linear blend skinning collapses the inside
of a joint in proportion to the mixed weight, and with at most ``JUMP`` of the other bone a
vertex keeps at least 60 % of its distance to its bone's axis up to a 130° bend (the
skinning bars of issue 3). Outside the steep step the weights change smoothly.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["Part", "tube", "chain_weights", "smoothstep", "JUMP", "Joint", "rigid"]

#: Largest share of the other bone that a vertex on either side of a joint gets.
JUMP = 0.2


def smoothstep(x: np.ndarray) -> np.ndarray:
    """``3x² − 2x³`` on ``[0, 1]``, clamped outside."""
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


@dataclass
class Part:
    """A piece of mesh before it is merged into the material's submesh.

    Attributes:
        material: material name (``skin``, ``top``, …).
        positions: ``(v, 3) float64`` rest positions, metres.
        faces: ``(f, 3) int64`` counter-clockwise seen from outside.
        bones: ``(v, 4)`` bone names per influence slot, ``""`` where unused.
        weights: ``(v, 4) float64``, zero where unused.
        normals: ``(v, 3) float64`` or ``None`` to compute from the faces.
    """

    material: str
    positions: np.ndarray
    faces: np.ndarray
    bones: np.ndarray = field(default=None)  # type: ignore[assignment]
    weights: np.ndarray = field(default=None)  # type: ignore[assignment]
    normals: np.ndarray | None = None

    def __post_init__(self) -> None:
        v = len(self.positions)
        if self.bones is None:
            self.bones = np.full((v, 4), "", dtype=object)
            self.weights = np.zeros((v, 4))

    def compute_normals(self) -> np.ndarray:
        """Area-weighted vertex normals of the faces (unit; unit Z for isolated vertices)."""
        p = self.positions
        f = self.faces
        fn = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
        n = np.zeros_like(p)
        for k in range(3):
            np.add.at(n, f[:, k], fn)
        length = np.linalg.norm(n, axis=1, keepdims=True)
        n = np.where(length > 1e-20, n / np.maximum(length, 1e-300), np.array([0.0, 0.0, 1.0]))
        self.normals = n
        return n


def rigid(part: Part, bone: str) -> Part:
    """Weight every vertex of ``part`` fully to ``bone``."""
    part.bones[:, :] = ""
    part.bones[:, 0] = bone
    part.weights[:, :] = 0.0
    part.weights[:, 0] = 1.0
    return part


def tube(
    material: str,
    centres: np.ndarray,
    frames: np.ndarray,
    radii: np.ndarray,
    n_around: int,
    exponent: float | np.ndarray = 2.0,
) -> Part:
    """A surface swept through rings.

    Args:
        centres: ``(m, 3)`` ring centres.
        frames: ``(m, 3, 3)`` per ring, columns A, B, T: the ring lies in the A–B plane and
            the tube runs along T (A × B = T, so the faces point outward).
        radii: ``(m, 2)`` half-extents along A and B, or ``(m, n_around, 2)`` for rings that
            are not symmetric (a palmar pad, a knuckle bulge). A ring of zero radius closes
            the tube there (all its points coincide).
        exponent: superellipse exponent per ring (2 = ellipse, larger = boxier).
    """
    centres = np.asarray(centres, float)
    frames = np.asarray(frames, float)
    m = len(centres)
    phi = 2.0 * np.pi * np.arange(n_around) / n_around
    c, s = np.cos(phi), np.sin(phi)
    e = np.broadcast_to(np.asarray(exponent, float), (m,))[:, None]
    cx = np.sign(c) * np.abs(c) ** (2.0 / e)
    sy = np.sign(s) * np.abs(s) ** (2.0 / e)
    radii = np.asarray(radii, float)
    if radii.ndim == 2:
        radii = np.broadcast_to(radii[:, None, :], (m, n_around, 2))
    a = radii[..., 0] * cx
    b = radii[..., 1] * sy
    pos = (centres[:, None, :] + a[..., None] * frames[:, None, :, 0]
           + b[..., None] * frames[:, None, :, 1])
    idx = np.arange(m * n_around).reshape(m, n_around)
    i0 = idx[:-1]
    i1 = np.roll(idx, -1, axis=1)[:-1]
    j0 = idx[1:]
    j1 = np.roll(idx, -1, axis=1)[1:]
    faces = np.concatenate([
        np.stack([i0, i1, j1], axis=-1).reshape(-1, 3),
        np.stack([i0, j1, j0], axis=-1).reshape(-1, 3),
    ])
    positions = pos.reshape(-1, 3)
    # Faces that collapsed to a line (closing rings) carry no area: drop them.
    p = positions
    area = np.linalg.norm(np.cross(p[faces[:, 1]] - p[faces[:, 0]],
                                   p[faces[:, 2]] - p[faces[:, 0]]), axis=1)
    faces = faces[area > 1e-14]
    return Part(material, positions, faces)


@dataclass(frozen=True)
class Joint:
    """A joint of a weight chain: where the proximal bone hands over to the distal one.

    Attributes:
        position: ``(3,)`` the joint (the distal bone's origin).
        axis: ``(3,)`` unit direction of the chain through the joint (proximal → distal).
        band: half-width of the hand-over band, metres.
        proximal, distal: bone names.
    """

    position: np.ndarray
    axis: np.ndarray
    band: float
    proximal: str
    distal: str


def chain_weights(part: Part, first: str, joints: list[Joint],
                  rows: np.ndarray | None = None) -> Part:
    """Weight (rows of) ``part`` along a chain: ``first`` up to ``joints[0]``, and so on.

    Each vertex is given to the chain segment it lies in (by its coordinate along the joint
    axes) and, within a joint's band, shared between the two bones of that joint: 0 →
    ``JUMP`` smoothly over the proximal half, a step to ``1 − JUMP`` at the joint, → 1 over
    the distal half. At most two influences per vertex.
    """
    idx = np.arange(len(part.positions)) if rows is None else np.asarray(rows)
    p = part.positions[idx]
    v = len(p)
    bone = np.full(v, first, dtype=object)
    # u[k]: signed distance past joint k along its axis, in band units
    for jt in joints:
        u = (p - jt.position) @ jt.axis
        bone = np.where(u >= 0.0, jt.distal, bone)
    main = bone.copy()
    other = np.full(v, "", dtype=object)
    w_other = np.zeros(v)
    for jt in joints:
        u = ((p - jt.position) @ jt.axis) / jt.band
        before = (u < 0.0) & (u > -1.0) & (main == jt.proximal)
        after = (u >= 0.0) & (u < 1.0) & (main == jt.distal)
        w_b = JUMP * smoothstep(u[before] + 1.0)
        w_a = JUMP * smoothstep(1.0 - u[after])
        other[before] = jt.distal
        w_other[before] = w_b
        other[after] = jt.proximal
        w_other[after] = w_a
    part.bones[idx, :] = ""
    part.weights[idx, :] = 0.0
    part.bones[idx, 0] = main
    part.weights[idx, 0] = 1.0 - w_other
    has = w_other > 1e-4
    part.bones[idx[has], 1] = other[has]
    part.weights[idx[has], 1] = w_other[has]
    part.weights[idx[~has], 0] = 1.0
    return part
