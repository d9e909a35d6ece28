"""A timeline as a Cal3D animation (``.xaf``), for use in other Cal3D tools.

Cal3D interpolates a track by pairwise shortest-arc slerp between neighbouring keyframes
(reference/cal3d.md §7), which cannot follow the timeline's cubic spline between keys. The
export therefore writes a key at **every frame time** ``i / fps`` (``i = 0 … floor(duration ·
fps)``, the frames a video of the timeline shows) plus one at the very end, so that a Cal3D
player sampling at those frame times reproduces the timeline exactly; between frames it plays
the slerp of neighbouring frames, a chord of the spline (on the bundled avatar at 25 fps up to
about 6 mm at the skin during the fastest movements).

Each keyframe holds the bone's full relative transform, as Cal3D expects: rotation
``rest_local ⊗ q`` and the skeleton's rest translation. Bones that never leave their rest
rotation get no track (Cal3D then keeps the skeleton's transform, which is the same), except
that the root always has one, so the animation is never empty.
"""

from __future__ import annotations

import os

import numpy as np

from .. import rotation
from ..character.model import Animation, Skeleton, Track
from ..errors import ModelError

__all__ = ["timeline_animation", "export_xaf"]


def timeline_animation(
    timeline, skeleton: Skeleton, fps: float = 25, name: str = "timeline"
) -> Animation:
    """The timeline as an :class:`~signtrans.character.model.Animation` (see the module)."""
    if tuple(skeleton.names) != tuple(timeline.bones):
        raise ModelError("the skeleton is not the one the timeline was built for")
    times = timeline.frame_times(fps)
    if times[-1] < timeline.duration:
        times = np.append(times, timeline.duration)
    poses = timeline.poses_at(times)  # (T, n, 4)
    local = rotation.multiply(skeleton.rotation, poses)
    moves = np.any(
        rotation.angle_between(poses, rotation.identity(poses.shape[:2])) > 1e-12, axis=0
    )
    roots = np.nonzero(np.asarray(skeleton.parents) < 0)[0]
    moves[roots[:1]] = True
    tracks = []
    for b in np.nonzero(moves)[0]:
        tracks.append(
            Track(
                bone=int(b),
                times=times.copy(),
                translations=np.broadcast_to(skeleton.translation[b], (len(times), 3)).copy(),
                rotations=rotation.canonical(local[:, b]),
            )
        )
    duration = max(float(timeline.duration), 1.0 / float(fps))
    return Animation(name=name, duration=duration, tracks=tuple(tracks))


def export_xaf(
    timeline, skeleton: Skeleton, path: str | os.PathLike[str], fps: float = 25
) -> Animation:
    """Write the whole timeline as a Cal3D XML animation at ``path`` (atomically, by the
    Cal3D writer, which converts to Cal3D's quaternion convention). Returns the animation."""
    from ..character.cal3d import write_animation

    animation = timeline_animation(
        timeline, skeleton, fps, name=os.path.splitext(os.path.basename(os.fspath(path)))[0]
    )
    write_animation(animation, path)
    return animation
