"""Left-handed signing: every pose mirrored through the body's midline (world x → −x).

A pose is mirrored by moving each sided bone's rotation to the bone of the other side
(``LPaze`` ↔ ``PPaze``, :func:`signtrans.character.bones.mirror_name`) and turning it into the
same-looking rotation there (:func:`signtrans.character.anatomy.mirror_rotation`); midline
bones keep their place and get the same map. On an avatar whose left and right rest frames
follow the anatomical rule (mirror images, X negated), the joint positions of the mirrored
pose are exactly the mirror images of the original's.
"""

from __future__ import annotations

import numpy as np

from ..character.anatomy import mirror_rotation
from ..character.bones import mirror_name
from ..character.model import Skeleton
from ..errors import ModelError

__all__ = ["mirror_permutation", "mirror_poses"]


def mirror_permutation(skeleton: Skeleton) -> np.ndarray:
    """``(n,) int``: for each bone, the index of its mirror bone (itself on the midline).

    Raises:
        ModelError: a sided bone whose other-side counterpart the skeleton lacks.
    """
    index = {name: i for i, name in enumerate(skeleton.names)}
    perm = np.empty(len(skeleton), dtype=np.intp)
    for i, name in enumerate(skeleton.names):
        other = mirror_name(name)
        if other not in index:
            raise ModelError(
                f"cannot mirror the pose for left-handed signing: no bone {other!r}", item=name
            )
        perm[i] = index[other]
    return perm


def mirror_poses(poses: np.ndarray, skeleton: Skeleton) -> np.ndarray:
    """Mirror ``(..., n, 4)`` keyframe-relative poses (``w x y z``, skeleton bone order).

    Exact and an involution: mirroring twice gives the poses back bit for bit.
    """
    poses = np.asarray(poses, dtype=np.float64)
    perm = mirror_permutation(skeleton)
    out = np.empty_like(poses)
    out[..., perm, :] = mirror_rotation(poses)
    return out
