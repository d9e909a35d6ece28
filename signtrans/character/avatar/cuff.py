"""How the sleeve cuff and the wrist skin behave on the CPU-skinned mesh (issue 15, item 2).

Two figures per frame and side, computed from :func:`signtrans.character.skinning.skin`:

* **depth**: how far the deepest hand vertex lies inside the sleeve. The sleeve is the part of
  the ``top`` material carried by the forearm (every vertex of a triangle has the forearm as
  its main bone), skinned for the frame, its cut toward the elbow closed by a fan so that it is
  a closed surface. A hand vertex (skin or nail whose main bone is the wrist or a finger) is
  inside when the generalised winding number of that surface about it exceeds one half, which
  holds for any shape of sleeve, not only a round tube; its depth is its distance to the
  nearest sleeve triangle. A hand vertex inside the sleeve is either hidden by the cuff's end
  or shows the cloth cutting into the hand.
* **compression**: the smallest ratio, over the skin vertices of the wrist (main bone the
  forearm or the wrist, within :data:`WRIST_REACH` of the wrist joint along the forearm), of a
  vertex's distance to its main bone's axis in the pose to that distance at rest. Linear blend
  skinning collapses the inside of a bend; a ratio below one half is a visibly pinched wrist.

Both are bars of issue 15 (no hand vertex more than 0.5 cm inside the sleeve, no wrist vertex
below 50 %), checked by ``tests/test_cuff.py`` and printed by ``benchmarks/bench_cuff.py``.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..bones import FINGERS
from ..model import CoreModel, Submesh

__all__ = ["CuffFigures", "CuffGauge", "WRIST_REACH", "wrist_limit_poses"]

#: How far from the wrist joint, along the forearm, a skin vertex counts as the wrist's (m).
WRIST_REACH = 0.05

# A vertex closer than this to its bone's axis at rest has no distance to keep (m).
_ON_AXIS = 0.002


@dataclass(frozen=True)
class CuffFigures:
    """Figures of a run of frames; columns are the sides in :attr:`CuffGauge.sides`.

    Attributes:
        depth: ``(n_frames, n_sides) float64`` metres the deepest hand vertex lies inside the
            sleeve (0 where none is inside).
        compression: ``(n_frames, n_sides) float64`` the smallest ratio of a wrist skin
            vertex's distance to its bone's axis, posed over rest.
    """

    depth: np.ndarray
    compression: np.ndarray


def _subset(sub: Submesh, rows: np.ndarray) -> Submesh:
    """The vertices ``rows`` of a submesh alone (no faces), for skinning just them."""
    return dataclasses.replace(
        sub, positions=sub.positions[rows], normals=sub.normals[rows],
        texcoords=sub.texcoords[rows], influence_bones=sub.influence_bones[rows],
        influence_weights=sub.influence_weights[rows], faces=np.zeros((0, 3), np.int32),
        collapse_ids=sub.collapse_ids[rows], collapse_counts=sub.collapse_counts[rows])


def _main_bone(sub: Submesh) -> np.ndarray:
    w = np.where(sub.influence_bones >= 0, sub.influence_weights, -1.0)
    return np.take_along_axis(sub.influence_bones, np.argmax(w, axis=1)[:, None], 1)[:, 0]


def _closing_fan(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The boundary edges of an open patch, reversed: ``(e, 2)`` vertex pairs that, joined
    to one extra point, close the patch consistently (each (a, b) of a triangle's boundary
    edge becomes the fan triangle (b, a, extra))."""
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    key = np.sort(edges, axis=1)
    _, inverse, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    boundary = edges[counts[inverse.ravel()] == 1]
    return boundary[:, ::-1].copy()


def _winding(points: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """``(p,)`` generalised winding numbers of ``(t, 3, 3)`` triangles about ``(p, 3)``
    points (Van Oosterom and Strackee's solid angle, summed over the triangles)."""
    out = np.zeros(len(points))
    for start in range(0, len(points), 256):
        p = points[start:start + 256, None, None, :]
        d = tri[None] - p  # (p, t, 3, 3)
        a, b, c = d[:, :, 0], d[:, :, 1], d[:, :, 2]
        la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
        num = np.einsum("ptk,ptk->pt", a, np.cross(b, c))
        den = (la * lb * lc + np.einsum("ptk,ptk->pt", a, b) * lc
               + np.einsum("ptk,ptk->pt", a, c) * lb + np.einsum("ptk,ptk->pt", b, c) * la)
        out[start:start + 256] = np.arctan2(num, den).sum(axis=1) / (2.0 * np.pi)
    return out


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    t = np.einsum("...k,...k->...", p - a, ab) / np.maximum(
        np.einsum("...k,...k->...", ab, ab), 1e-30)
    t = np.clip(t, 0.0, 1.0)
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1)


def _triangle_distance(points: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """``(p,)`` distance from each point to the nearest of ``(t, 3, 3)`` triangles."""
    out = np.full(len(points), np.inf)
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    n = np.cross(b - a, c - a)
    n /= np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-30)
    for start in range(0, len(points), 256):
        p = points[start:start + 256, None, :]  # (p, 1, 3)
        h = np.einsum("ptk,tk->pt", p - a, n)
        q = p - h[..., None] * n
        # the projection is inside when it lies on the inner side of all three edges
        inside = np.ones(h.shape, bool)
        for u, v in ((a, b), (b, c), (c, a)):
            inside &= np.einsum("ptk,tk->pt", np.cross(v - u, q - u), n) >= 0.0
        d = np.minimum.reduce([_segment_distance(p, a, b), _segment_distance(p, b, c),
                               _segment_distance(p, c, a)])
        d = np.where(inside, np.abs(h), d)
        out[start:start + 256] = d.min(axis=1)
    return out


def _concat(parts: list[Submesh]) -> Submesh:
    """The vertices of several submeshes as one (no faces), influence slots padded."""
    width = max(p.influence_bones.shape[1] for p in parts)

    def pad(a, fill):
        return np.pad(a, ((0, 0), (0, width - a.shape[1])), constant_values=fill)

    return dataclasses.replace(
        parts[0], positions=np.concatenate([p.positions for p in parts]),
        normals=np.concatenate([p.normals for p in parts]),
        texcoords=np.concatenate([p.texcoords for p in parts]),
        influence_bones=np.concatenate([pad(p.influence_bones, -1) for p in parts]),
        influence_weights=np.concatenate([pad(p.influence_weights, 0.0) for p in parts]),
        collapse_ids=np.concatenate([p.collapse_ids for p in parts]),
        collapse_counts=np.concatenate([p.collapse_counts for p in parts]))


class _HandPieces:
    """The hand's vertices in small pieces (same influences, one 2 cm cell at rest), each with
    a bound that holds in any pose: a piece of rest radius r about its centre c, skinned by
    bones M_i with weights summing to one, lies within r of the convex hull of the points
    M_i c. Only the pieces whose bound meets the sleeve's box are skinned."""

    def __init__(self, sub: Submesh) -> None:
        self.sub = sub
        bones = np.where(sub.influence_bones >= 0, sub.influence_bones, -1)
        cell = np.floor(sub.positions / 0.02).astype(np.int64)
        key = np.concatenate([np.sort(bones, axis=1), cell], axis=1)
        _, label = np.unique(key, axis=0, return_inverse=True)
        label = label.ravel()
        n = int(label.max()) + 1
        self.rows = [np.nonzero(label == g)[0] for g in range(n)]
        self.centre = np.stack([sub.positions[r].mean(axis=0) for r in self.rows])
        self.radius = np.array([np.linalg.norm(sub.positions[r] - c, axis=1).max()
                                for r, c in zip(self.rows, self.centre, strict=True)])
        first = np.array([r[0] for r in self.rows])
        self.bones = bones[first]  # (g, k) the piece's influences, −1 where unused

    def near(self, m, rot, trans, lo, hi) -> np.ndarray:
        """``(p, 3)`` the skinned vertices of the pieces that may lie in the box ``lo``–``hi``
        of the frame ``(rot, trans)`` (a rigid transform of the forearm)."""
        from ..skinning import skin

        used = self.bones >= 0
        c = (np.einsum("gkij,gj->gki", m[np.maximum(self.bones, 0), :, :3], self.centre)
             + m[np.maximum(self.bones, 0), :, 3])  # (g, k, 3) M_i c
        c0 = c[:, 0]
        spread = np.where(used, np.linalg.norm(c - c0[:, None], axis=2), 0.0).max(axis=1)
        local = (c0 - trans) @ rot
        gap = np.linalg.norm(local - np.clip(local, lo, hi), axis=1)
        pick = np.nonzero(gap <= self.radius + spread)[0]
        if len(pick) == 0:
            return np.zeros((0, 3))
        rows = np.concatenate([self.rows[g] for g in pick])
        return skin(_subset(self.sub, rows), m)[0]


class CuffGauge:
    """Measures depth into the sleeve and wrist compression on one model (see the module).

    Args:
        model: the character (a ``skin`` and a ``top`` material, the project's bone names).
        sides: the sides to measure, ``"L"`` and/or ``"P"``.
    """

    def __init__(self, model: CoreModel, sides: tuple[str, ...] = ("L", "P")) -> None:
        from ...errors import ModelError
        from ..kinematics import absolute_transforms

        self.sides = tuple(sides)
        sk = model.skeleton
        subs = {model.materials[s.material].name: s for s in model.meshes[0].submeshes}
        for need in ("skin", "top"):
            if need not in subs:
                raise ModelError(f"model {model.name}: no '{need}' material to measure the "
                                 "cuff on")
        rest_t, rest_q, _ = absolute_transforms(sk, sk.translation, sk.rotation)
        from ... import rotation

        axis = rotation.rotate(rest_q, np.array([0.0, 1.0, 0.0]))
        self._sides = []
        for side in self.sides:
            fore, wrist = sk.index(f"{side}Predlokti"), sk.index(f"{side}Zapesti")
            hand = {wrist} | {sk.index(f"{side}{f}{j}") for f in FINGERS for j in "ABC"}
            top = subs["top"]
            main = _main_bone(top)
            tri = top.faces[np.all(main[top.faces] == fore, axis=1)]
            if len(tri) == 0:
                raise ModelError(f"model {model.name}: no sleeve on {side}Predlokti")
            used, faces = np.unique(tri, return_inverse=True)
            faces = faces.reshape(-1, 3)
            fan = _closing_fan(faces)
            sleeve = _subset(top, used)
            hand_parts = []
            for name in ("skin", "nail"):
                if name in subs:
                    rows = np.nonzero(np.isin(_main_bone(subs[name]), list(hand)))[0]
                    hand_parts.append(_subset(subs[name], rows))
            hand_parts = _HandPieces(_concat(hand_parts))
            skin = subs["skin"]
            sm = _main_bone(skin)
            along = np.einsum("vk,k->v", skin.positions - rest_t[wrist], axis[fore])
            rows = np.nonzero(np.isin(sm, [fore, wrist]) & (np.abs(along) <= WRIST_REACH))[0]
            wrist_sub = _subset(skin, rows)
            mb = sm[rows]
            d0 = np.linalg.norm(np.cross(wrist_sub.positions - rest_t[mb], axis[mb]), axis=1)
            keep = d0 > _ON_AXIS
            wrist_sub = _subset(wrist_sub, np.nonzero(keep)[0])
            mb = mb[keep]
            self._sides.append((fore, sleeve, faces, fan, hand_parts, wrist_sub,
                                (mb, rest_t[mb], axis[mb], d0[keep])))

    def measure(self, transforms: np.ndarray) -> CuffFigures:
        """Figures of ``(n_frames, n_bones, 3, 4)`` skinning transforms (or one frame's
        ``(n_bones, 3, 4)``, giving one row)."""
        from ..skinning import skin

        m = np.asarray(transforms, dtype=np.float64)
        if m.ndim == 3:
            m = m[None]
        n = len(m)
        depth = np.zeros((n, len(self._sides)))
        squeeze = np.ones((n, len(self._sides)))
        for k, (fore, sleeve, faces, fan, hand_parts, wrist_sub, bone) in enumerate(
                self._sides):
            mb, joint0, axis0, d0 = bone
            for i in range(n):
                sp = skin(sleeve, m[i])[0]
                tri = sp[faces]
                closed = np.concatenate(
                    [tri, np.concatenate([sp[fan], np.broadcast_to(
                        sp[np.unique(fan)].mean(axis=0), (len(fan), 1, 3))], axis=1)])
                # only hand vertices in the sleeve's box can be inside it; the box is taken
                # after undoing the forearm's motion (back in the rest pose's space), where
                # it fits the sleeve tightly
                rot, trans = m[i, fore, :, :3], m[i, fore, :, 3]
                local = (sp - trans) @ rot
                lo, hi = local.min(axis=0), local.max(axis=0)
                pts = hand_parts.near(m[i], rot, trans, lo, hi)
                near = pts[np.all((((pts - trans) @ rot) >= lo) & (((pts - trans) @ rot) <= hi),
                                  axis=1)]
                if len(near):
                    inside = near[_winding(near, closed) > 0.5]
                    if len(inside):
                        depth[i, k] = _triangle_distance(inside, tri).max()
                wp = skin(wrist_sub, m[i])[0]
                # the bone's rest joint and axis, carried by the bone's own transform
                rot, trans = m[i, mb, :, :3], m[i, mb, :, 3]
                joint = np.einsum("vij,vj->vi", rot, joint0) + trans
                axis = np.einsum("vij,vj->vi", rot, axis0)
                d1 = np.linalg.norm(np.cross(wp - joint, axis), axis=1)
                squeeze[i, k] = float(np.min(d1 / d0))
        return CuffFigures(depth=depth, compression=squeeze)


def wrist_limit_poses(side: str = "P") -> dict[str, dict[str, np.ndarray]]:
    """Poses at the anatomical limits of the wrist, alone and combined: flexion/extension
    ±75°, radial/ulnar deviation +20°/−30° (reference/anatomy.md, as the arm's IK keeps
    them) and pronation/supination 80° carried by the wrist (however the IK splits the
    forearm's twist between forearm and wrist, the wrist's share is at most this), with the
    elbow bent 90° as in signing; and the forearm's own twist at its limits."""
    from ..anatomy import anatomical_rotation

    fore, wrist = f"{side}Predlokti", f"{side}Zapesti"
    poses = {}
    for flex in (-75.0, -40.0, 0.0, 40.0, 75.0):
        for spread in (-30.0, 0.0, 20.0):
            for twist in (-80.0, 0.0, 80.0):
                poses[f"wrist flex {flex:+.0f} dev {spread:+.0f} twist {twist:+.0f}"] = {
                    fore: anatomical_rotation(fore, flex=90),
                    wrist: anatomical_rotation(wrist, flex=flex, spread=spread, twist=twist)}
    for twist in (-80.0, 80.0):
        poses[f"forearm twist {twist:+.0f}, wrist flex 75 dev +20"] = {
            fore: anatomical_rotation(fore, flex=90, twist=twist),
            wrist: anatomical_rotation(wrist, flex=75, spread=20)}
    return poses
