"""Forward kinematics of a Cal3D skeleton and Cal3D track sampling, vectorised over frames.

Every function takes optional leading batch dimensions (``...``, e.g. 250 frames) in front of
the per-bone axis. Rotations are ``w x y z`` Hamilton quaternions (:mod:`signtrans.rotation`).

The formulas are Cal3D's (reference/cal3d.md §5), written in our convention, where Cal3D's
``q_cal`` is our ``conj``: for a bone with parent p, ``abs_rotation = abs_rotation[p] ⊗ q`` and
``abs_translation = abs_rotation[p] t abs_rotation[p]* + abs_translation[p]``; the skinning
transform is the absolute current transform after the inverse bind (LOCALTRANSLATION /
LOCALROTATION). As in Cal3D:

* state propagates from PARENTID = -1 bones down the CHILDID lists only; bones that are not
  reached that way keep identity/zero absolute transforms and get **zero** skinning matrices;
* nothing is normalised: a non-unit quaternion scales rotated vectors by ``|q|²`` (the
  sandwich ``q v q*``) while its matrix uses the ``1 − 2(y² + z²)`` form, exactly as Cal3D's
  ``CalVector *= CalQuaternion`` and ``CalMatrix(q)``.
"""

from __future__ import annotations

import weakref
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from .. import rotation
from ..errors import ModelError
from .model import Animation, Skeleton

__all__ = [
    "local_rotations",
    "absolute_transforms",
    "skinning_transforms",
    "pose_transforms",
    "joint_positions",
    "sample_animation",
    "sample_cycle",
    "loop_closed",
    "animation_transforms",
    "mix_animations",
    "reachable",
]


@dataclass(frozen=True)
class _Topology:
    """The propagation order: roots, then each depth's bones with their parents."""

    roots: np.ndarray  # (r,) int
    levels: tuple[tuple[np.ndarray, np.ndarray], ...]  # (bones, their parents) per depth >= 1
    reached: np.ndarray  # (n,) bool
    index: dict[str, int]  # bone name -> id, the last duplicate winning (as Cal3D)


_TOPOLOGY: weakref.WeakKeyDictionary[Skeleton, _Topology] = weakref.WeakKeyDictionary()


def _topology(skeleton: Skeleton) -> _Topology:
    topo = _TOPOLOGY.get(skeleton)
    if topo is not None:
        return topo
    n = len(skeleton)
    parents = np.asarray(skeleton.parents)
    roots = np.nonzero(parents == -1)[0]
    reached = np.zeros(n, bool)
    reached[roots] = True
    levels = []
    frontier = list(roots)
    while frontier:
        bones, pars = [], []
        for p in frontier:
            for c in skeleton.children[p]:
                # The readers guarantee parents[c] == p and no repeats; a hand-built skeleton
                # that breaks this would loop, so it is refused here too.
                if reached[c] or parents[c] != p:
                    raise ModelError(
                        f"CHILDID {c} of bone {p} ({skeleton.names[p]!r}) does not point back "
                        "by PARENTID or is listed twice", item=skeleton.names[c])
                reached[c] = True
                bones.append(c)
                pars.append(p)
        if bones:
            levels.append((np.array(bones, np.intp), np.array(pars, np.intp)))
        frontier = bones
    topo = _Topology(roots=roots, levels=tuple(levels), reached=reached,
                     index={name: i for i, name in enumerate(skeleton.names)})
    _TOPOLOGY[skeleton] = topo
    return topo


def reachable(skeleton: Skeleton) -> np.ndarray:
    """``(n,) bool``: bones that Cal3D poses (reached from a root through CHILDID lists)."""
    return _topology(skeleton).reached.copy()


def _sandwich(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``q v q*`` for any (also non-unit) ``(..., 4)`` q and ``(..., 3)`` v: Cal3D's rotation.

    Expanded: ``(w² − u·u) v + 2 (u·v) u + 2 w (u × v)``, which scales by ``|q|²``.
    """
    w = q[..., :1]
    u = q[..., 1:]
    # rotation._cross, not np.cross: its axis handling cost most of the forward kinematics that
    # the sequencer runs for every hand placement
    return ((w * w - np.sum(u * u, axis=-1, keepdims=True)) * v
            + 2.0 * np.sum(u * v, axis=-1, keepdims=True) * u
            + 2.0 * w * rotation._cross(u, v))


def local_rotations(skeleton: Skeleton, pose) -> np.ndarray:
    """Bones' rotations relative to their parents from keyframe-relative rotations.

    Args:
        skeleton: n bones.
        pose: ``(..., n, 4)`` ``w x y z`` in skeleton bone order, or a mapping
            ``name -> (..., 4)`` where missing bones are the identity (design §2).

    Returns:
        ``(..., n, 4)`` float64: ``rest_local ⊗ q`` per bone.

    Raises:
        ModelError: a pose bone the skeleton does not have, or a wrong array shape.
    """
    n = len(skeleton)
    if isinstance(pose, Mapping):
        index = _topology(skeleton).index
        values = {}
        for name, q in pose.items():
            if name not in index:
                raise ModelError("the pose names a bone that the skeleton does not have",
                                 item=name)
            values[index[name]] = np.asarray(q, dtype=np.float64)
        batch = np.broadcast_shapes(*(v.shape[:-1] for v in values.values())) if values else ()
        q = rotation.identity(batch + (n,))
        for i, v in values.items():
            q[..., i, :] = v
    else:
        q = np.asarray(pose, dtype=np.float64)
        if q.ndim < 2 or q.shape[-2:] != (n, 4):
            raise ModelError(f"a pose array must have shape (..., {n}, 4), not {q.shape}")
    return rotation.multiply(skeleton.rotation, q)


def absolute_transforms(
    skeleton: Skeleton, rel_translation: np.ndarray, rel_rotation: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cal3D's state propagation: model-space transforms of every bone.

    Args:
        rel_translation: ``(..., n, 3)`` relative to the parent (TRANSLATION, or a track's).
        rel_rotation: ``(..., n, 4)`` relative to the parent, ``w x y z``.

    Returns:
        ``abs_translation (..., n, 3)``, ``abs_rotation (..., n, 4)``, and ``reached (n,)
        bool``; bones not reached from a root by CHILDID keep ``0`` / identity.
    """
    t = np.asarray(rel_translation, dtype=np.float64)
    q = np.asarray(rel_rotation, dtype=np.float64)
    n = len(skeleton)
    if t.shape[-2:] != (n, 3) or q.shape[-2:] != (n, 4):
        raise ModelError(f"relative transforms must be (..., {n}, 3) and (..., {n}, 4), not "
                         f"{t.shape} and {q.shape}")
    batch = np.broadcast_shapes(t.shape[:-2], q.shape[:-2])
    t = np.broadcast_to(t, batch + (n, 3))
    q = np.broadcast_to(q, batch + (n, 4))
    topo = _topology(skeleton)
    abs_t = np.zeros(batch + (n, 3))
    abs_q = rotation.identity(batch + (n,))
    abs_t[..., topo.roots, :] = t[..., topo.roots, :]
    abs_q[..., topo.roots, :] = q[..., topo.roots, :]
    # One vectorised step per depth: every bone of a depth has its parent already done.
    for bones, parents in topo.levels:
        pq = abs_q[..., parents, :]
        abs_t[..., bones, :] = _sandwich(pq, t[..., bones, :]) + abs_t[..., parents, :]
        abs_q[..., bones, :] = rotation.multiply(pq, q[..., bones, :])
    return abs_t, abs_q, topo.reached.copy()


def skinning_transforms(
    skeleton: Skeleton,
    abs_translation: np.ndarray,
    abs_rotation: np.ndarray,
    reached: np.ndarray | None = None,
    bones: np.ndarray | None = None,
) -> np.ndarray:
    """Per-bone skinning transforms ``[R | T]`` with ``v' = R v + T``.

    ``R`` is the matrix of ``abs_rotation ⊗ inv_bind_rotation`` (Cal3D's
    ``getTransformMatrix``), ``T = abs_rotation inv_bind_translation abs_rotation* +
    abs_translation`` (``getTranslationBoneSpace``). Bones not ``reached`` get all zeros, as
    in Cal3D (their vertices collapse toward the origin).

    ``bones``: ``(u,)`` bone ids to compute only those (a hand's skin needs about a third of
    the avatar's bones); each is the same to the bit as in the full result, whose ``n``
    axis is then ``u``.

    Returns:
        ``(..., n, 3, 4)`` float64.
    """
    abs_t = np.asarray(abs_translation, dtype=np.float64)
    abs_q = np.asarray(abs_rotation, dtype=np.float64)
    inv_q, inv_t = skeleton.inv_bind_rotation, skeleton.inv_bind_translation
    if reached is None:
        reached = _topology(skeleton).reached
    reached = np.asarray(reached, bool)
    if bones is not None:
        # elementwise over bones: the subset's transforms equal the full ones
        bones = np.asarray(bones, dtype=np.intp)
        abs_t, abs_q = abs_t[..., bones, :], abs_q[..., bones, :]
        inv_q, inv_t, reached = inv_q[bones], inv_t[bones], reached[bones]
    r = rotation.to_matrix(rotation.multiply(abs_q, inv_q))
    tr = _sandwich(abs_q, np.broadcast_to(inv_t, abs_q.shape[:-1] + (3,)))
    out = np.concatenate([r, (tr + abs_t)[..., None]], axis=-1)
    if not np.all(reached):
        out[..., ~reached, :, :] = 0.0
    return out


def pose_transforms(skeleton: Skeleton, pose) -> np.ndarray:
    """Skinning transforms ``(..., n, 3, 4)`` of a keyframe-relative pose (see
    :func:`local_rotations`), with the skeleton's rest translations: what rendering calls
    per frame. Vectorised over any leading (frame) dimensions."""
    q = local_rotations(skeleton, pose)
    abs_t, abs_q, reached = absolute_transforms(skeleton, skeleton.translation, q)
    return skinning_transforms(skeleton, abs_t, abs_q, reached)


def joint_positions(skeleton: Skeleton, pose) -> np.ndarray:
    """``(..., n, 3)`` model-space joint positions (each bone's origin) of a pose; bones that
    Cal3D does not reach are at the origin."""
    q = local_rotations(skeleton, pose)
    abs_t, _, _ = absolute_transforms(skeleton, skeleton.translation, q)
    return abs_t


def _blend(a: np.ndarray, b: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Cal3D's ``CalQuaternion::blend``: shortest-arc slerp with unclamped ``d``, falling back
    to lerp when ``1 − |a·b| < 1e-6``, and no normalisation of the result.

    Conjugation is linear and keeps dot products, so the same formula holds in our convention.
    """
    dot = np.sum(a * b, axis=-1)
    flip = dot < 0.0
    dot = np.abs(dot)
    near = (1.0 - dot) < 1e-6
    theta = np.arccos(np.clip(dot, -1.0, 1.0))
    s = np.sin(np.where(near, 1.0, theta))
    inv_d = np.where(near, 1.0 - d, np.sin((1.0 - d) * theta) / s)
    dd = np.where(near, d, np.sin(d * theta) / s)
    dd = np.where(flip, -dd, dd)
    return inv_d[..., None] * a + dd[..., None] * b


def _track_state(times, translations, rotations, t):
    if len(times) == 1:
        shape = t.shape
        return (np.broadcast_to(translations[0], shape + (3,)),
                np.broadcast_to(rotations[0], shape + (4,)))
    # The first k >= 1 with t < times[k], or the last key when t is at or past it; f is not
    # clamped, so times outside the keys extrapolate from the nearest pair (Cal3D 0.11).
    k = np.clip(np.searchsorted(times, t, side="right"), 1, len(times) - 1)
    t0 = times[k - 1]
    f = (t - t0) / (times[k] - t0)
    tr0 = translations[k - 1]
    tr = tr0 + f[..., None] * (translations[k] - tr0)
    return tr, _blend(rotations[k - 1], rotations[k], f)


def sample_animation(
    animation: Animation, skeleton: Skeleton, t
) -> tuple[np.ndarray, np.ndarray]:
    """Evaluate every track at time ``t`` (seconds) as ``CalCoreTrack::getState`` does.

    Pairwise shortest-arc slerp of the neighbouring keys, extrapolated (unclamped) before the
    first and after the last; a one-key track returns its key; bones without a track keep the
    skeleton's relative transform. No time wrapping (that is the mixer's: :func:`sample_cycle`).

    Args:
        t: seconds, a scalar or an array of shape ``(...)``.

    Returns:
        ``rel_translation (..., n, 3)`` and ``rel_rotation (..., n, 4)`` ``w x y z``.
    """
    t = np.asarray(t, dtype=np.float64)
    n = len(skeleton)
    rel_t = np.array(np.broadcast_to(skeleton.translation, t.shape + (n, 3)))
    rel_q = np.array(np.broadcast_to(skeleton.rotation, t.shape + (n, 4)))
    for k, track in enumerate(animation.tracks):
        if not 0 <= track.bone < n:
            raise ModelError(f"BONEID {track.bone} is out of range (the skeleton has {n} bones)",
                             animation.name, None, f"TRACK {k}")
        tr, q = _track_state(np.asarray(track.times), np.asarray(track.translations),
                             np.asarray(track.rotations), t)
        rel_t[..., track.bone, :] = tr
        rel_q[..., track.bone, :] = q
    return rel_t, rel_q


def loop_closed(animation: Animation) -> Animation:
    """The animation as ``CalMixer::blendCycle`` changes it when a cycle first starts.

    If the *first* track's last key is earlier than the duration, every track gets a copy of
    its first key at ``time = duration``, so the loop closes smoothly (reference §7).
    """
    if not animation.tracks or animation.tracks[0].times[-1] >= animation.duration:
        return animation
    from .model import Track

    tracks = tuple(
        Track(bone=tr.bone,
              times=np.append(tr.times, animation.duration),
              translations=np.vstack([tr.translations, tr.translations[:1]]),
              rotations=np.vstack([tr.rotations, tr.rotations[:1]]))
        for tr in animation.tracks
    )
    return Animation(name=animation.name, duration=animation.duration, tracks=tracks)


def sample_cycle(animation: Animation, skeleton: Skeleton, t) -> tuple[np.ndarray, np.ndarray]:
    """Evaluate the animation played as a Cal3D cycle (a looping ``blendCycle``) at ``t``.

    The mixer's clock wraps: ``t`` is taken modulo the duration (so ``t == duration`` shows
    time 0), and the loop key of :func:`loop_closed` is added first. Returns the same arrays
    as :func:`sample_animation`.
    """
    t = np.asarray(t, dtype=np.float64)
    # np.mod, not fmod: a negative clock wraps into [0, duration) too (Cal3D's never is).
    return sample_animation(loop_closed(animation), skeleton, np.mod(t, animation.duration))


def animation_transforms(animation: Animation, skeleton: Skeleton, t) -> np.ndarray:
    """Skinning transforms ``(..., n, 3, 4)`` of the animation at ``t`` (no wrapping)."""
    rel_t, rel_q = sample_animation(animation, skeleton, t)
    return skinning_transforms(skeleton, *absolute_transforms(skeleton, rel_t, rel_q))


def mix_animations(
    skeleton: Skeleton,
    cycles=(),
    actions=(),
) -> tuple[np.ndarray, np.ndarray]:
    """Blend several animations per bone as ``CalMixer::updateSkeleton`` does (reference §7).

    Args:
        cycles, actions: ``(animation, weight, t)`` triples: the effective weight (after any
            fade in/out) and the time at which each animation's tracks are evaluated (for a
            cycle, the caller's wrapped clock; see :func:`sample_cycle`).

    Weights are relative to each other, not to the bind pose: per bone the first contribution
    is taken as is and each later one blended in with factor ``w / (accumulated + w)`` (lerp
    for translations, Cal3D's slerp for rotations), so one animation at any weight > 0 gives
    its full pose and three or more are order-dependent, as in Cal3D. Actions are blended and
    locked first; cycles then fill only the remaining ``1 − w_actions``. Bones no track
    touches keep the skeleton's relative transform.

    Returns:
        ``rel_translation (n, 3)`` and ``rel_rotation (n, 4)``, for :func:`absolute_transforms`.
    """
    n = len(skeleton)
    locked = np.zeros(n)
    out_t = np.array(skeleton.translation, dtype=np.float64)
    out_q = np.array(skeleton.rotation, dtype=np.float64)
    for group in (actions, cycles):
        acc = np.zeros(n)
        grp_t = np.zeros((n, 3))
        grp_q = rotation.identity(n)
        for animation, weight, t in group:
            t = np.asarray(float(t))
            for k, track in enumerate(animation.tracks):
                b = track.bone
                if not 0 <= b < n:
                    raise ModelError(f"BONEID {b} is out of range (the skeleton has {n} "
                                     "bones)", animation.name, None, f"TRACK {k}")
                tr, q = _track_state(np.asarray(track.times), np.asarray(track.translations),
                                     np.asarray(track.rotations), t)
                if acc[b] == 0.0:  # CalBone::blendState: the first state is copied
                    grp_t[b], grp_q[b], acc[b] = tr, q, weight
                else:
                    f = weight / (acc[b] + weight)
                    grp_t[b] = grp_t[b] + f * (tr - grp_t[b])
                    grp_q[b] = _blend(grp_q[b], q, np.asarray(f))
                    acc[b] += weight
        # CalBone::lockState: clamp to what earlier groups left, then blend into the result
        acc = np.minimum(acc, 1.0 - locked)
        for b in np.nonzero(acc > 0.0)[0]:
            if locked[b] == 0.0:
                out_t[b], out_q[b], locked[b] = grp_t[b], grp_q[b], acc[b]
            else:
                f = acc[b] / (locked[b] + acc[b])
                out_t[b] = out_t[b] + f * (grp_t[b] - out_t[b])
                out_q[b] = _blend(out_q[b], grp_q[b], np.asarray(f))
                locked[b] += acc[b]
    return out_t, out_q
