"""CPU linear blend skinning with Cal3D's physique semantics (reference/cal3d.md §8).

This is the reference the GPU path is tested against::

    v' = Σ_i w_i (R[b_i] v + T[b_i])          n' = normalize(Σ_i w_i R[b_i] n)

with the ``[R | T]`` of :func:`signtrans.character.kinematics.skinning_transforms`. As in
``CalPhysique``: weights are used as stored (never normalised, so 0.5 + 0.7 scales a vertex by
1.2 at rest); a vertex without influences is copied unchanged (its normal is only
renormalised); normals use the rotation part only (no inverse transpose) and are then
renormalised. Springs are not simulated: with Cal3D's internal data disabled every vertex
follows the formula above, which is what this computes.
"""

from __future__ import annotations

import numpy as np

from ..errors import ModelError
from .model import CoreModel, Submesh

__all__ = ["skin", "skin_model", "blend_matrices"]


def blend_matrices(submesh: Submesh, transforms: np.ndarray) -> np.ndarray:
    """``(..., v, 3, 4)`` per-vertex ``Σ_i w_i [R | T][b_i]`` (zero for unweighted vertices).

    Raises:
        ModelError: an influence names a bone that ``transforms`` does not have.
    """
    m = np.asarray(transforms, dtype=np.float64)
    bones = np.asarray(submesh.influence_bones)
    weights = np.asarray(submesh.influence_weights, dtype=np.float64)
    used = bones >= 0
    if bones.size and int(bones.max(initial=-1)) >= m.shape[-3]:
        v = int(np.argwhere(bones >= m.shape[-3])[0, 0])
        raise ModelError(f"influence bone id {int(bones.max())} is out of range (the skeleton "
                         f"has {m.shape[-3]} bones)", item=f"vertex {v}")
    safe = np.where(used, bones, 0)
    w = np.where(used, weights, 0.0)
    out = np.zeros(m.shape[:-3] + (len(bones), 3, 4))
    # Few slots (1-4) and many vertices: a loop over slots keeps every step a flat gather.
    for j in range(bones.shape[1]):
        out += w[:, j, None, None] * m[..., safe[:, j], :, :]
    return out


def skin(submesh: Submesh, transforms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Skinned positions and normals of one submesh.

    Args:
        submesh: v vertices with their influences.
        transforms: ``(..., n_bones, 3, 4)`` skinning transforms (leading frame dims allowed).

    Returns:
        ``positions (..., v, 3)`` and ``normals (..., v, 3)`` float64; a zero-length normal
        stays zero instead of becoming NaN.
    """
    transforms = np.asarray(transforms, dtype=np.float64)
    if transforms.ndim > 3:
        # Frame by frame keeps each frame's (v, 3, 4) blend in cache: 4x faster than one
        # (frames, v, 3, 4) pass on the avatar.
        flat = transforms.reshape((-1,) + transforms.shape[-3:])
        shape = transforms.shape[:-3] + (len(submesh.positions), 3)
        if len(flat) == 0:
            return np.zeros(shape), np.zeros(shape)
        frames = [skin(submesh, m) for m in flat]
        return (np.stack([f[0] for f in frames]).reshape(shape),
                np.stack([f[1] for f in frames]).reshape(shape))
    m = blend_matrices(submesh, transforms)
    p = np.asarray(submesh.positions, dtype=np.float64)
    n = np.asarray(submesh.normals, dtype=np.float64)
    r = m[..., :3]
    pos = (r[..., 0] * p[:, None, 0] + r[..., 1] * p[:, None, 1] + r[..., 2] * p[:, None, 2]
           + m[..., 3])
    nrm = r[..., 0] * n[:, None, 0] + r[..., 1] * n[:, None, 1] + r[..., 2] * n[:, None, 2]
    bare = ~np.any(np.asarray(submesh.influence_bones) >= 0, axis=1)
    if bare.any():
        pos[..., bare, :] = p[bare]
        nrm[..., bare, :] = n[bare]
    length = np.linalg.norm(nrm, axis=-1, keepdims=True)
    nrm = nrm / np.where(length > 0.0, length, 1.0)
    return pos, nrm


def skin_model(model: CoreModel, transforms: np.ndarray) -> list[list[tuple[np.ndarray, np.ndarray]]]:
    """:func:`skin` for every submesh: ``result[mesh][submesh] = (positions, normals)``."""
    return [[skin(sub, transforms) for sub in mesh.submeshes] for mesh in model.meshes]
