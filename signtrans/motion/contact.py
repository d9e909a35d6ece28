"""Contact: the parts of the hand that touch, and how far the skinned hands are from the body.

Two halves:

* **Placing a contact** (used by the timeline's hand placement): a ``<place contact="…">``
  brings a named part of the hand (:data:`CONTACT_PARTS`) onto the surface of a body site.
  The parts are points on the hand's skin with a normal, bone + offset in the avatar's sites
  file (:mod:`signtrans.character.sites`, the ``hand`` lines), so they follow the fingers of
  the current handshape: :func:`part_in_hand` gives the part in the wrist's frame (what
  :func:`signtrans.motion.ik.solve_arm` takes as ``hand_point``), :func:`contact_target`
  the point on the site's surface it goes to.
* **Measuring** (:class:`SkinProbe`): the CPU-skinned mesh of the avatar
  (:mod:`signtrans.character.skinning`) split into the hands and the rigid regions of the
  body (head, jaw, neck, torso, shoulders), each region kept in its own bone's frame so that a
  frame costs only the skinning of the hands; distances are signed (negative inside) against
  the nearest surface vertices and their normals. Tests and ``benchmarks/bench_contact.py``
  read the contact and penetration bars from it.

Everything is numpy (scipy's KD-tree for the nearest vertices); no GL.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import rotation

__all__ = ["CONTACT_PARTS", "FINGER_TIPS", "part_in_hand", "contact_target", "SkinProbe",
           "HandDepths"]

#: The parts of a hand that can touch (the ``contact`` attribute of ``<place>``):
#: ``fingertip`` the tip of the leading finger (the one reaching farthest from the palm in
#: the current handshape), ``pad`` its pad (palm side of the last joint), ``thumb`` the thumb
#: tip, ``palm`` the middle of the palm, ``back`` the back of the hand, ``edge`` the
#: little-finger edge of the hand, ``fist`` the front of a closed fist (the middle joints of
#: the curled fingers).
CONTACT_PARTS = ("fingertip", "pad", "thumb", "palm", "back", "edge", "fist")

#: The hand-part lines of a sites file that ``fingertip`` and ``pad`` choose from.
FINGER_TIPS = ("UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")


def _finger_part(parts, part: str, skeleton, abs_t, abs_q, hand: str):
    """The sites-file part line of ``part`` that touches: for ``fingertip``/``pad`` the one
    of the finger that reaches farthest out from the palm centre in this pose."""
    if part not in ("fingertip", "pad"):
        return parts[part]
    wrist = skeleton.index(f"{hand}Zapesti")
    knuckle = skeleton.index(f"{hand}ProstrednicekA")
    centre = 0.5 * (abs_t[wrist] + abs_t[knuckle])
    best, best_d = None, -1.0
    for finger in FINGER_TIPS:
        p = parts.get(f"{part}-{finger}")
        if p is None:
            continue
        b = skeleton.index(p.bone_for(hand))
        point = abs_t[b] + rotation.rotate(abs_q[b], p.offset_for(hand))
        d = float(np.linalg.norm(point - centre))
        if d > best_d + 1e-4:  # ties (a flat hand): the first finger listed, the index
            best, best_d = p, d
    if best is None:
        raise KeyError(part)
    return best


def part_in_hand(parts, part: str, skeleton, abs_t: np.ndarray, abs_q: np.ndarray,
                 hand: str) -> tuple[np.ndarray, np.ndarray]:
    """``((3,) point, (3,) normal)`` of a contacting part in the frame of ``hand``'s wrist
    bone (``sZapesti``), for the pose whose absolute joint positions ``(n, 3)`` and rotations
    ``(n, 4)`` are given (its finger bones decide where a fingertip is).

    ``parts``: the hand-part lines of the avatar's sites (``SiteTable.parts``). Raises
    ``KeyError`` for a part the avatar does not define.
    """
    p = _finger_part(parts, part, skeleton, abs_t, abs_q, hand)
    b = skeleton.index(p.bone_for(hand))
    w = skeleton.index(f"{hand}Zapesti")
    inv = rotation.conjugate(abs_q[w])
    point = rotation.rotate(inv, abs_t[b] + rotation.rotate(abs_q[b], p.offset_for(hand))
                            - abs_t[w])
    normal = p.normal_for(hand)
    normal = rotation.rotate(inv, rotation.rotate(abs_q[b], normal)) if normal is not None \
        else np.zeros(3)
    return point, normal


def contact_target(site_point: np.ndarray, site_normal: np.ndarray | None,
                   offset: np.ndarray, height=None) -> np.ndarray:
    """``(3,)`` where a contacting part goes: the site moved by ``offset`` over its surface.

    The part of ``offset`` along the site's normal is dropped (a contact is *on* the
    surface); what is left slides the point along the surface. ``height(point) -> float``,
    if given, is a signed distance to a smooth model of the body (the capsules of
    :mod:`signtrans.motion.clearance`): the moved point is put back at the site's own height
    over it, so that a brush across a curved forehead follows the curve instead of the
    tangent plane.
    """
    site_point = np.asarray(site_point, dtype=np.float64)
    offset = np.asarray(offset, dtype=np.float64)
    if site_normal is None:
        return site_point + offset
    n = np.asarray(site_normal, dtype=np.float64)
    n = n / np.linalg.norm(n)
    slide = offset - np.dot(offset, n) * n
    point = site_point + slide
    if height is not None and np.dot(slide, slide) > 1e-10:
        point = point - n * (height(point) - height(site_point))
    return point


# ------------------------------------------------------------------------------ measuring

#: Rigid regions of the body: the group's frame bone and the bones whose vertices it holds
#: (by each vertex's strongest influence). Sided ``{s}`` groups exist for ``P`` and ``L``.
_REGIONS = (
    ("head", "Hlava", ("Hlava", "PVicko", "LVicko", "PKoutek", "LKoutek", "HorniRet",
                       "POboci", "LOboci")),
    ("jaw", "Celist", ("Celist", "DolniRet")),
    ("neck", "Krk", ("Krk",)),
    ("torso", "Zada", ("Zada", "Panev")),
    ("shoulderP", "PRameno", ("PRameno",)),
    ("shoulderL", "LRameno", ("LRameno",)),
)
#: Materials whose vertices are the body's surface (the hair is soft and not a surface a
#: hand keeps out of; the eyes sit behind the lids).
_SURFACE_MATERIALS = ("skin", "top", "lips")
_HAND_MATERIALS = ("skin", "nail")
#: Nearest vertices whose normals decide a point's side: the most outside of them counts,
#: so that a crease (under the chin) does not read as inside.
_K = 3


class _Verts:
    """A subset of a submesh's vertices (duck-typed for ``blend_matrices``)."""

    def __init__(self, positions, normals, bones, weights):
        self.positions = positions
        self.normals = normals
        self.influence_bones = bones
        self.influence_weights = weights


@dataclass(frozen=True)
class HandDepths:
    """Per-frame penetration of the skinned hands.

    Attributes:
        body: ``(frames, 2) float64`` for hands ``P``, ``L``: the deepest hand vertex inside
            the head, jaw, neck, torso or shoulders (metres; ``<= 0`` when outside: then
            minus the clearance).
        hands: ``(frames,) float64`` the deepest vertex of either hand inside the other.
    """

    body: np.ndarray
    hands: np.ndarray


class SkinProbe:
    """Distances between the CPU-skinned hands and the body of an avatar (see the module
    docstring). ``model``: a :class:`~signtrans.character.model.CoreModel`."""

    def __init__(self, model) -> None:
        from scipy.spatial import cKDTree

        from ..character.kinematics import pose_transforms

        self.model = model
        sk = self.skeleton = model.skeleton
        names = sk.names
        rest = pose_transforms(sk, rotation.identity(len(sk)))
        pos_all, nrm_all, dom_all, bones_all, weights_all, mats = [], [], [], [], [], []
        for mesh in model.meshes:
            for sub in mesh.submeshes:
                mat = model.materials[sub.material].name if sub.material < len(
                    model.materials) else ""
                if mat not in _SURFACE_MATERIALS + _HAND_MATERIALS:
                    continue
                from ..character.skinning import skin

                p, n = skin(sub, rest)
                w = np.asarray(sub.influence_weights)
                b = np.asarray(sub.influence_bones)
                dom = b[np.arange(len(b)), np.argmax(np.where(b >= 0, w, -1.0), axis=1)]
                pos_all.append(p)
                nrm_all.append(n)
                dom_all.append(dom)
                bones_all.append(b)
                weights_all.append(w)
                mats += [mat] * len(p)
        width = max(b.shape[1] for b in bones_all)

        def pad(a, fill):
            return np.concatenate([np.pad(x, ((0, 0), (0, width - x.shape[1])),
                                          constant_values=fill) for x in a])

        pos, nrm, dom = np.concatenate(pos_all), np.concatenate(nrm_all), np.concatenate(dom_all)
        bones, weights = pad(bones_all, -1), pad(weights_all, 0.0)
        mats = np.array(mats)
        dom_names = np.array([names[d] if d >= 0 else "" for d in dom])
        self.rest_positions = pos
        self.rest_normals = nrm
        self.dominant = dom_names
        # hands: the wrist and finger bones of each side
        self.hand_index: dict[str, np.ndarray] = {}
        self._hands: dict[str, _Verts] = {}
        for hand in ("P", "L"):
            own = np.array([n.startswith(hand) and (n[1:] == "Zapesti" or any(
                n[1:].startswith(f) for f in ("Palec",) + FINGER_TIPS)) for n in dom_names])
            sel = np.nonzero(own & np.isin(mats, _HAND_MATERIALS))[0]
            self.hand_index[hand] = sel
            self._hands[hand] = _Verts(pos[sel], nrm[sel], bones[sel], weights[sel])
        # rigid body regions, each in its frame bone's rest frame
        self._regions = []
        surface = np.isin(mats, _SURFACE_MATERIALS)
        for name, frame_bone, members in _REGIONS:
            if frame_bone not in names:
                continue
            sel = np.nonzero(surface & np.isin(dom_names, members))[0]
            if len(sel) == 0:
                continue
            # at rest every skinning transform is the identity: the region's vertices stay
            # in rest model space, and each frame maps the hands back by the inverse of
            # the frame bone's transform
            fb = sk.index(frame_bone)
            self._regions.append((name, fb, pos[sel], nrm[sel], cKDTree(pos[sel]), sel))

    # -- skinning -------------------------------------------------------------------------
    def _transforms(self, poses: np.ndarray) -> np.ndarray:
        from ..character.kinematics import pose_transforms

        return pose_transforms(self.skeleton, poses)

    def hand_vertices(self, transforms: np.ndarray, hand: str) -> tuple[np.ndarray, np.ndarray]:
        """``(..., v, 3)`` skinned positions and normals of ``hand``'s vertices for skinning
        transforms ``(..., n_bones, 3, 4)``."""
        from ..character.skinning import skin

        return skin(self._hands[hand], transforms)

    # -- measuring ------------------------------------------------------------------------
    def _region_nearest(self, points: np.ndarray, transforms: np.ndarray, region):
        """Nearest-vertex distance ``(v,)`` of model-space points from one region and the
        side test ``(v,)`` against its nearest vertices' tangent planes (the most outside of
        :data:`_K`; negative: under every one of them)."""
        _, fb, rpos, rnrm, tree, _ = region
        m = transforms[fb]
        r, t = m[:, :3], m[:, 3]
        local = (points - t) @ r  # the inverse of a rotation + translation
        d, idx = tree.query(local, k=_K)
        side = np.einsum("vkc,vkc->vk", local[:, None, :] - rpos[idx], rnrm[idx]).max(axis=1)
        return d[:, 0], side

    def body_distance(self, points: np.ndarray, transforms: np.ndarray,
                      regions: tuple[str, ...] | None = None) -> np.ndarray:
        """``(v,)`` signed distance of points ``(v, 3)`` from the body's surface (the
        regions named, or all; skinning ``transforms`` ``(n_bones, 3, 4)``): outside, the
        distance to the nearest surface vertex; inside (under the tangent planes of the
        nearest vertices of the union of the regions), minus the depth under them."""
        best = np.full(len(points), np.inf)
        side = np.zeros(len(points))
        for region in self._regions:
            if regions is not None and region[0] not in regions:
                continue
            d, s = self._region_nearest(points, transforms, region)
            closer = d < best
            best = np.where(closer, d, best)
            side = np.where(closer, s, side)
        return np.where(side >= 0.0, best, side)

    def depths(self, poses: np.ndarray) -> HandDepths:
        """:class:`HandDepths` of a ``(frames, n_bones, 4)`` pose sequence."""
        from scipy.spatial import cKDTree

        poses = np.asarray(poses, dtype=np.float64)
        body = np.zeros((len(poses), 2))
        hands = np.zeros(len(poses))
        for f, pose in enumerate(poses):
            m = self._transforms(pose)
            pts = {}
            for j, hand in enumerate(("P", "L")):
                p, n = self.hand_vertices(m, hand)
                pts[hand] = (p, n)
                body[f, j] = -float(self.body_distance(p, m).min())
            (pa, _), (pb, nb) = pts["P"], pts["L"]
            d, idx = cKDTree(pb).query(pa, k=_K)
            side = np.einsum("vkc,vkc->vk", pa[:, None, :] - pb[idx], nb[idx]).max(axis=1)
            inside = side < 0.0
            hands[f] = float(-side[inside].min()) if inside.any() else -float(d[:, 0].min())
        return HandDepths(body, hands)

    def part_vertices(self, hand: str, part: str, pose: np.ndarray) -> np.ndarray:
        """``(v, 3)`` skinned vertices of a hand part in a pose: the skin around the sites
        file's point of that part (within 1 cm of it at rest, on its bone)."""
        m = self._transforms(pose)
        p, _ = self.hand_vertices(m, hand)
        return p[self._part_mask(hand, part, pose)]

    def _part_mask(self, hand, part, pose):
        from ..character.kinematics import absolute_transforms, local_rotations
        from ..character.sites import load_sites

        parts = load_sites(self.model).parts
        sk = self.skeleton
        abs_t, abs_q, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, pose))
        p = _finger_part(parts, part, sk, abs_t, abs_q, hand)
        rest_t, rest_q, _ = absolute_transforms(
            sk, sk.translation, local_rotations(sk, rotation.identity(len(sk))))
        b = sk.index(p.bone_for(hand))
        point = rest_t[b] + rotation.rotate(rest_q[b], p.offset_for(hand))
        verts = self._hands[hand].positions
        near = np.linalg.norm(verts - point, axis=1) < 0.01
        return near


def contact_touch(sites, location: str, hand: str, part: str, offset: np.ndarray, skeleton,
                  abs_t: np.ndarray, abs_q: np.ndarray):
    """``(target (3,), hand_point (3,))`` for a contact: the point on the site's surface
    and the touching part in the wrist's frame (:func:`signtrans.motion.ik.solve_arm`'s
    ``target`` and ``hand_point``), in the pose given by absolute joint positions ``(n, 3)``
    and rotations ``(n, 4)``.

    ``None`` when the avatar's sites carry no surface for it (sites given as plain points,
    a file without hand parts): the placement then falls back to the palm centre at the
    site. Raises ``KeyError`` for a location the sites lack.
    """
    parts = getattr(sites, "parts", None)
    site = sites.get(f"{location}:{hand}", sites.get(location)) if hasattr(sites, "get") \
        else None
    if site is None:
        raise KeyError(location)
    if not parts or not hasattr(site, "normal_for") or site.normal_for(hand) is None:
        return None
    b = skeleton.index(site.bone_for(hand))
    point = abs_t[b] + rotation.rotate(abs_q[b], site.offset_for(hand))
    normal = rotation.rotate(abs_q[b], site.normal_for(hand))
    target = contact_target(point, normal, offset)
    hand_point, _ = part_in_hand(parts, part, skeleton, abs_t, abs_q, hand)
    return target, hand_point
