"""A timeline as a Cal3D animation (``.xaf``), for use in other Cal3D tools.

Cal3D interpolates a track by pairwise shortest-arc slerp between neighbouring keyframes
(reference/cal3d.md §7), which cannot follow the timeline's cubic spline between keys: with a
key only at every frame of a 25 fps video, the chord departs from the spline by up to 17 mm at
the skin during the fastest movements (measured with libcal3d on "Jedu do Jihlavy"). The
export therefore places keys **adaptively**:

1. a key at every frame time ``i / fps`` and one at the very end, so that a Cal3D player
   sampling at those times reproduces the timeline exactly;
2. then, interval by interval, the skin error of Cal3D's slerp against the timeline is probed
   inside the interval, and an interval whose error exceeds the tolerance (2 mm by default)
   is split at its middle, until every interval passes with a margin (the probes' error is
   under 0.8 of the tolerance) or is shorter than 0.5 ms.

The error is a bound on every skinned vertex, not an estimate: for each bone it is measured at
the corners of the bind-space box of the vertices that bone influences. The difference of two
rigid transforms is affine in the point, so its length is convex and peaks at a corner of the
box; a skinned vertex is a weighted mean of its bones' transforms, so its error is at most the
largest of theirs. Without a mesh the boxes are those of the bones' own segments (joint to
child joints), a looser stand-in for the skin.

Each keyframe holds the bone's full relative transform, as Cal3D expects: rotation
``rest_local ⊗ q`` and the skeleton's rest translation. Bones that never leave their rest
rotation get no track (Cal3D then keeps the skeleton's transform, which is the same), except
that the root always has one, so the animation is never empty.
"""

from __future__ import annotations

import os

import numpy as np

from .. import rotation
from ..character.kinematics import (
    absolute_transforms,
    pose_transforms,
    sample_animation,
    skinning_transforms,
)
from ..character.model import Animation, CoreModel, Skeleton, Track
from ..errors import ModelError

__all__ = ["timeline_animation", "export_xaf", "skin_bounds", "SKIN_TOLERANCE"]

#: Largest distance (metres) between a skinned vertex of the exported animation, as Cal3D
#: interpolates it, and the same vertex of the timeline, at any time.
SKIN_TOLERANCE = 0.002

#: Where inside an interval the error is probed (fractions of the interval). The chord error of
#: a slerp against a smooth curve is a single bump, largest near the middle.
_PROBES = np.array([0.25, 0.5, 0.75])

#: An interval shorter than this is not split further (a safety net: the error of a chord
#: shrinks with the square of its length, so real motion never gets here).
_MIN_INTERVAL = 0.0005

_MAX_ROUNDS = 24

#: Intervals are split until their probed error is under this share of the tolerance: the
#: probes sample the error bump, and the margin covers its peak falling between them.
_MARGIN = 0.8


def skin_bounds(skeleton: Skeleton, model: CoreModel | None = None) -> np.ndarray:
    """Per bone, the 8 corners of a bind-space box that holds the skin the bone moves.

    Returns:
        ``(n_bones, 8, 3) float64``; ``NaN`` for a bone that moves no vertex. With a ``model``,
        the box of the vertices each bone influences (weight > 0); without one, the box of the
        bone's segment from its joint to its children's joints (a leaf bone: its joint and a
        point as far beyond it as its parent's joint is behind it).
    """
    n = len(skeleton)
    lo = np.full((n, 3), np.inf)
    hi = np.full((n, 3), -np.inf)
    if model is not None:
        for mesh in model.meshes:
            for sub in mesh.submeshes:
                bones = np.asarray(sub.influence_bones)
                used = (bones >= 0) & (np.asarray(sub.influence_weights) > 0)
                for b in np.unique(bones[used]):
                    if b >= n:
                        continue
                    pts = sub.positions[np.any((bones == b) & used, axis=1)]
                    lo[b] = np.minimum(lo[b], pts.min(axis=0))
                    hi[b] = np.maximum(hi[b], pts.max(axis=0))
    else:
        joints = _bind_joints(skeleton)
        for b in range(n):
            kids = list(skeleton.children[b])
            if kids:
                pts = np.vstack([joints[b], joints[kids]])
            else:
                p = skeleton.parents[b]
                tip = 2 * joints[b] - joints[p] if p >= 0 else joints[b]
                pts = np.vstack([joints[b], tip])
            lo[b], hi[b] = pts.min(axis=0), pts.max(axis=0)
    corners = np.array([[i & 1, (i >> 1) & 1, (i >> 2) & 1] for i in range(8)], float)
    out = lo[:, None, :] + corners[None, :, :] * (hi - lo)[:, None, :]
    out[~np.isfinite(lo).all(axis=1)] = np.nan
    return out


def _bind_joints(skeleton: Skeleton) -> np.ndarray:
    abs_t, _, _ = absolute_transforms(skeleton, skeleton.translation, skeleton.rotation)
    return abs_t


def _track_animation(skeleton: Skeleton, times: np.ndarray, local: np.ndarray,
                     moves: np.ndarray, name: str, duration: float) -> Animation:
    tracks = tuple(
        Track(
            bone=int(b),
            times=times.copy(),
            translations=np.broadcast_to(skeleton.translation[b], (len(times), 3)).copy(),
            rotations=rotation.canonical(local[:, b]),
        )
        for b in np.nonzero(moves)[0]
    )
    return Animation(name=name, duration=duration, tracks=tracks)


def skin_error(animation: Animation, timeline, skeleton: Skeleton, bounds: np.ndarray,
               times: np.ndarray) -> np.ndarray:
    """``(len(times),)`` bound (metres) on how far any skinned vertex of ``animation``, as Cal3D
    samples it, lies from the timeline's at each time (see the module)."""
    rel_t, rel_q = sample_animation(animation, skeleton, times)
    theirs = skinning_transforms(skeleton, *absolute_transforms(skeleton, rel_t, rel_q))
    ours = pose_transforms(skeleton, timeline.poses_at(times))
    diff = theirs - ours  # (T, n, 3, 4): the affine map v -> (R_a - R_b) v + (T_a - T_b)
    ok = ~np.isnan(bounds[:, 0, 0])
    diff = diff[:, ok]
    d = np.einsum("tnij,nkj->tnki", diff[..., :3], bounds[ok]) + diff[:, :, None, :, 3]
    return np.sqrt(np.max(np.sum(d * d, axis=-1), axis=(1, 2)))


def timeline_animation(
    timeline, skeleton: Skeleton, fps: float = 25, name: str = "timeline", *,
    model: CoreModel | None = None, tolerance: float = SKIN_TOLERANCE,
) -> Animation:
    """The timeline as an :class:`~signtrans.character.model.Animation` whose Cal3D
    interpolation stays within ``tolerance`` metres of the timeline at the skin of ``model``
    (or of the skeleton's segments without one) at every time (see the module)."""
    if tuple(skeleton.names) != tuple(timeline.bones):
        raise ModelError("the skeleton is not the one the timeline was built for")
    if not tolerance > 0:
        raise ModelError(f"the skin tolerance must be positive, not {tolerance!r}")
    duration = max(float(timeline.duration), 1.0 / float(fps))
    times = timeline.frame_times(fps)
    if times[-1] < timeline.duration:
        times = np.append(times, timeline.duration)
    bounds = skin_bounds(skeleton, model)
    roots = np.nonzero(np.asarray(skeleton.parents) < 0)[0]
    pending = np.ones(len(times) - 1, bool)  # intervals still to check
    for _ in range(_MAX_ROUNDS):
        if not pending.any():
            break
        local = rotation.multiply(skeleton.rotation, timeline.poses_at(times))
        # a track for every bone that moves at a key, so the probes see what the file holds
        animation = _track_animation(skeleton, times, local, np.ones(len(skeleton), bool),
                                     name, duration)
        starts = np.nonzero(pending)[0]
        spans = times[starts + 1] - times[starts]
        probes = times[starts, None] + spans[:, None] * _PROBES[None, :]
        error = skin_error(animation, timeline, skeleton, bounds, probes.ravel())
        bad = (error.reshape(probes.shape).max(axis=1) > _MARGIN * tolerance) & (spans > _MIN_INTERVAL)
        if not bad.any():
            break
        mids = times[starts[bad]] + spans[bad] / 2
        # the two halves of a split interval are checked again; every other interval is done
        new_times = np.concatenate([times, mids])
        order = np.argsort(new_times, kind="stable")
        recheck = np.concatenate([np.zeros(len(times), bool), np.ones(len(mids), bool)])[order]
        times = new_times[order]
        # an interval is rechecked when either of its ends is a new key
        pending = recheck[:-1] | recheck[1:]
    poses = timeline.poses_at(times)
    local = rotation.multiply(skeleton.rotation, poses)
    moves = np.any(
        rotation.angle_between(poses, rotation.identity(poses.shape[:2])) > 1e-12, axis=0
    )
    moves[roots[:1]] = True
    return _track_animation(skeleton, times, local, moves, name, duration)


def export_xaf(
    timeline, skeleton: Skeleton, path: str | os.PathLike[str], fps: float = 25, *,
    model: CoreModel | None = None, tolerance: float = SKIN_TOLERANCE,
) -> Animation:
    """Write the whole timeline as a Cal3D XML animation at ``path`` (atomically, by the
    Cal3D writer, which converts to Cal3D's quaternion convention), keyed as
    :func:`timeline_animation` says. Returns the animation."""
    from ..character.cal3d import write_animation

    animation = timeline_animation(
        timeline, skeleton, fps, name=os.path.splitext(os.path.basename(os.fspath(path)))[0],
        model=model, tolerance=tolerance,
    )
    write_animation(animation, path)
    return animation
