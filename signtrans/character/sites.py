"""Named body sites: where on (or in front of) the body a hand is placed.

A site is a bone plus an offset in that bone's rest frame, so it follows the body when the
trunk or head moves. Each avatar ships its own sites in ``sites.txt`` beside its ``.cfg``
(the bundled one is written by ``python -m signtrans.character.avatar``), one site a line::

    # name          side    bone      x       y       z       [palm=x,y,z]
    chin            mid     Celist    0.0     0.052   -0.038
    cheek           same    Hlava     ...

``side`` says where the site is for each hand: ``mid`` (on the midline, the same for both
hands), ``same`` (on the hand's own side: the file gives the right-side site, and the left
hand uses its mirror image: the mirrored bone, ``P…`` → ``L…``, and the mirrored offset; a
midline bone such as ``Hlava`` stays, only its offset is mirrored), ``other`` (on the
opposite side, e.g. ``shoulder-other``). Offsets are
metres in the bone's rest frame (``signtrans.character.anatomy``); a left-side offset is the
right one with x negated, which is the mirror image because left frames are mirrored with X
negated. ``palm`` (optional) is the direction the palm faces at that site for the right hand,
in avatar space at rest (mirrored for the left).

A site that the hands touch is a point **on the skinned surface** at rest, with the surface's
outward ``normal`` (optional ``normal=x,y,z``, in the bone's rest frame like the offset): a
contact puts the touching part of the hand there (``<place contact=…>``,
:mod:`signtrans.motion.contact`). ``neutral`` and ``fingerspelling`` are places in the air in
front of the body and have none.

Lines with side ``hand`` are the **parts of the hand** that touch (the right hand's, on its
own bones; the left mirrors them), points on the hand's skin with their normal::

    fingertip-UKazovacek  hand  PUKazovacekC  0.0  0.021  0.0  normal=0,1,0
    palm                  hand  PZapesti      0.0  0.05   0.012 normal=0,0,1

``fingertip-FINGER`` and ``pad-FINGER`` exist for the index, middle, ring and little finger
(:data:`signtrans.motion.contact.FINGER_TIPS`); ``thumb``, ``palm``, ``back``, ``edge`` and
``fist`` once. They are kept apart from the body sites (:attr:`SiteTable.parts`), so a
``location`` can never name one. :func:`fit_to_surface` computes both from an avatar's mesh:
:func:`load_sites` does so for a file that gives neither normals nor hand parts (the
bundled avatar's, whose generator places the sites by hand), so every avatar's sites lie
on its own skin.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ModelError
from ..xmlsafe import parse_float, read_bytes
from .bones import mirror_name, side_of

__all__ = ["BodySite", "SiteTable", "BodySurface", "HandSkin", "SITE_NAMES", "SURFACE_SITES", "HAND_PARTS", "SITES_FILE",
           "load_sites", "read_sites", "site_position", "site_palm", "site_normal",
           "format_sites", "fit_to_surface"]

SITES_FILE = "sites.txt"
#: A sites file is a few dozen lines; anything bigger is not one.
MAX_SITES_BYTES = 1024 * 1024

#: The sites every avatar must define (docs/lexicon-format.md).
SITE_NAMES = ("forehead", "eyes", "nose", "mouth", "chin", "cheek", "ear", "neck", "chest",
              "stomach", "shoulder", "shoulder-other", "neutral", "fingerspelling")

#: The sites on the body's surface (the rest are places in the air in front of it).
SURFACE_SITES = tuple(s for s in SITE_NAMES if s not in ("neutral", "fingerspelling"))
#: The hand-part lines every sites file with parts defines (``signtrans.motion.contact``).
HAND_PARTS = tuple(f"{kind}-{finger}" for kind in ("fingertip", "pad")
                   for finger in ("UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")) + (
    "thumb", "palm", "back", "edge", "fist")

_SIDES = ("mid", "same", "other", "hand")
_MIRROR = np.array([-1.0, 1.0, 1.0])


@dataclass(frozen=True, eq=False)
class BodySite:
    """One named site.

    Attributes:
        name: the site's name (``chin``).
        side: ``"mid"``, ``"same"`` or ``"other"`` (which hand's side the bone is on).
        bone: the bone as written in the file (the right-side bone for sided sites).
        offset: ``(3,) float64`` metres in the bone's rest frame (right side).
        palm: ``(3,) float64`` unit palm direction for the right hand at rest, or ``None``.
        normal: ``(3,) float64`` unit outward normal of the surface at the site, in the
            bone's rest frame (right side), or ``None`` for a site in the air.
    """

    name: str
    side: str
    bone: str
    offset: np.ndarray
    palm: np.ndarray | None = None
    normal: np.ndarray | None = None

    def bone_for(self, hand: str) -> str:
        """The bone that carries this site for ``hand`` (``"P"`` or ``"L"``)."""
        if self.side == "mid" or side_of(self.bone) is None:
            # a midline bone carries both sides; only the offset is mirrored
            return self.bone
        own = self.bone if hand == "P" else mirror_name(self.bone)
        return own if self.side in ("same", "hand") else mirror_name(own)

    def _mirrored(self, hand: str) -> bool:
        return self.side != "mid" and (hand == "L") != (self.side == "other")

    def offset_for(self, hand: str) -> np.ndarray:
        """``(3,)`` offset in the rest frame of :meth:`bone_for` ``(hand)``."""
        return self.offset * _MIRROR if self._mirrored(hand) else self.offset.copy()

    def normal_for(self, hand: str) -> np.ndarray | None:
        """``(3,)`` outward normal in the rest frame of :meth:`bone_for` ``(hand)``, or
        ``None``."""
        if self.normal is None:
            return None
        return self.normal * _MIRROR if self._mirrored(hand) else self.normal.copy()


class SiteTable(dict):
    """The body sites of an avatar, ``name -> BodySite`` (what :func:`read_sites` returns),
    with the parts of the hand that touch in :attr:`parts` (``name -> BodySite``, side
    ``hand``; empty for a file without them) and, once fitted to a mesh
    (:func:`fit_to_surface`), the body's skin in :attr:`surface` (:class:`BodySurface`).
    """

    def __init__(self, sites=(), parts=None, surface=None) -> None:
        super().__init__(sites)
        self.parts: dict[str, BodySite] = dict(parts or {})
        self.surface: BodySurface | None = surface
        #: ``"P"``/``"L"`` -> :class:`HandSkin`, once fitted: a sample of each hand's skin
        #: that the clearance checks skin in the current pose.
        self.hands: dict[str, HandSkin] = {}
        #: The same with every skin vertex of each hand: what the few checks that must not
        #: let a hand sink deeper measure (a sample's deepest point missed 2 mm of MODŘINA's).
        self.hands_dense: dict[str, HandSkin] = {}


@dataclass(frozen=True, eq=False)
class HandSkin:
    """A sample of one hand's skin vertices at rest, with their influences (the
    ``Submesh`` fields that :func:`signtrans.character.skinning.skin` reads).

    Attributes:
        positions, normals: ``(v, 3) float64`` at rest, model space.
        influence_bones: ``(v, k) int32`` bone ids (``-1`` unused).
        influence_weights: ``(v, k) float64``.
    """

    positions: np.ndarray
    normals: np.ndarray
    influence_bones: np.ndarray
    influence_weights: np.ndarray

    def skinned(self, skeleton, abs_t: np.ndarray, abs_q: np.ndarray) -> np.ndarray:
        """``(v, 3)`` the sample's positions in the pose of absolute joint positions
        ``(n, 3)`` and rotations ``(n, 4)``; batched, ``(N, v, 3)`` in ``N`` poses ``(N, n,
        3)``, ``(N, n, 4)``. The same to the bit as ``skinning.skin``'s, without the normals."""
        return self._skin(skeleton, abs_t, abs_q, normals=False)[0]

    def posed(self, skeleton, abs_t: np.ndarray, abs_q: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:
        """``((v, 3) positions, (v, 3) unit normals)`` of the sample in the pose of absolute
        joint positions ``(n, 3)`` and rotations ``(n, 4)`` (batched as :meth:`skinned`)."""
        return self._skin(skeleton, abs_t, abs_q, normals=True)

    def _influences(self):
        """``(bones (u,), slots)``: the bones that move the sample, and per influence slot
        ``(vertices, their ids in bones, their weights)`` of the vertices that slot weights
        (the others add nothing to ``skinning.blend_matrices``' sum); kept on the sample."""
        hit = self.__dict__.get("_kept_influences")
        if hit is not None:
            return hit
        ids = np.asarray(self.influence_bones)
        weights = np.asarray(self.influence_weights, dtype=np.float64)
        used = ids >= 0
        bones, compact = np.unique(np.where(used, ids, ids[used].min(initial=0)),
                                   return_inverse=True)
        compact = compact.reshape(ids.shape)
        slots = []
        for j in range(ids.shape[1]):
            at = np.flatnonzero(used[:, j] & (weights[:, j] != 0.0))
            slots.append((at, compact[at, j], weights[at, j]))
        bare = ~np.any(used, axis=1)
        hit = (bones, tuple(slots), bare)
        object.__setattr__(self, "_kept_influences", hit)
        return hit

    def _skin(self, skeleton, abs_t, abs_q, normals: bool):
        """``(positions, normals or None)``: :meth:`_skin_all`, each pose's positions kept
        (read-only) for the next :data:`SKIN_KEEP` poses asked, keyed on the transforms of
        the bones that move the sample: the clearance checks skin a pose again (a probe's
        pose routed, a placement's last check the next one's first; the longest PUD
        sentence skinned 2,763 hand poses, 1,972 different)."""
        abs_t = np.asarray(abs_t, dtype=np.float64)
        abs_q = np.asarray(abs_q, dtype=np.float64)
        if normals:
            return self._skin_all(skeleton, abs_t, abs_q, True)
        bones = self._influences()[0]
        if len(bones) and int(bones.max()) >= len(skeleton):
            return self._skin_all(skeleton, abs_t, abs_q, False)  # raises the error
        single = abs_t.ndim == 2
        t, q = (abs_t[None], abs_q[None]) if single else (abs_t, abs_q)
        kept = self.__dict__.get("_kept_skins")
        if kept is None:
            kept = {}
            object.__setattr__(self, "_kept_skins", kept)
        keys = [(id(skeleton), t[i][bones].tobytes(), q[i][bones].tobytes())
                for i in range(len(t))]
        out = [None] * len(t)
        missing = []
        for i, key in enumerate(keys):
            hit = kept.get(key)
            if hit is not None and hit[0] is skeleton:
                out[i] = hit[1]
            else:
                missing.append(i)
        if missing:
            pos = self._skin_all(skeleton, t[missing], q[missing], False)[0]
            pos.flags.writeable = False
            for row, i in enumerate(missing):
                out[i] = pos[row]
                if len(kept) >= SKIN_KEEP:
                    del kept[next(iter(kept))]
                kept[keys[i]] = (skeleton, out[i])
        if single:
            return out[0], None
        return (np.stack(out) if out else np.zeros((0,) + self.positions.shape)), None

    def _skin_all(self, skeleton, abs_t, abs_q, normals: bool):
        """``skinning.skin`` of the sample with the transforms of only the bones that move
        it (a hand's 18 of the avatar's 53): the same sums in the same order, less the
        slots whose weight is 0 (adding their ``0 · M`` changes no sum)."""
        from .kinematics import skinning_transforms

        bones, slots, bare = self._influences()
        if len(bones) and int(bones.max()) >= len(skeleton):
            raise ModelError(f"influence bone id {int(bones.max())} is out of range (the "
                             f"skeleton has {len(skeleton)} bones)", item="the hand's skin")
        m = skinning_transforms(skeleton, abs_t, abs_q, bones=bones)
        v = len(self.positions)
        blend = None
        for at, ids, w in slots:
            term = w[:, None, None] * m[..., ids, :, :]
            if blend is None and len(at) == v:
                # a slot that weights every vertex (the first): 0 + term, as the sum
                # starts from zeros (which also makes a -0 term +0)
                blend = term + 0.0
                continue
            if blend is None:
                blend = np.zeros(m.shape[:-3] + (v, 3, 4))
            blend[..., at, :, :] += term
        if blend is None:
            blend = np.zeros(m.shape[:-3] + (v, 3, 4))
        p = np.asarray(self.positions, dtype=np.float64)
        r = blend[..., :3]
        pos = (r[..., 0] * p[:, None, 0] + r[..., 1] * p[:, None, 1]
               + r[..., 2] * p[:, None, 2] + blend[..., 3])
        if bare.any():
            pos[..., bare, :] = p[bare]
        if not normals:
            return pos, None
        n = np.asarray(self.normals, dtype=np.float64)
        nrm = r[..., 0] * n[:, None, 0] + r[..., 1] * n[:, None, 1] + r[..., 2] * n[:, None, 2]
        if bare.any():
            nrm[..., bare, :] = n[bare]
        length = np.linalg.norm(nrm, axis=-1, keepdims=True)
        return pos, nrm / np.where(length > 0.0, length, 1.0)


#: How many poses' skinned positions a :class:`HandSkin` keeps (the last ones asked for).
SKIN_KEEP = 64

#: Every how many of a hand's skin vertices the clearance sample keeps (the avatar's hand
#: has 3,300; a quarter of them are 5 mm apart).
HAND_SAMPLE_STEP = 4


#: Rigid regions of the body's surface: the region's frame bone and the bones whose
#: vertices it holds (by each vertex's strongest influence). The hair is soft and not a
#: surface a hand keeps out of; the eyes sit behind the lids.
SURFACE_REGIONS = (
    ("head", "Hlava", ("Hlava", "PVicko", "LVicko", "PKoutek", "LKoutek", "HorniRet",
                       "POboci", "LOboci")),
    ("jaw", "Celist", ("Celist", "DolniRet")),
    ("neck", "Krk", ("Krk",)),
    ("torso", "Zada", ("Zada", "Panev")),
    ("shoulderP", "PRameno", ("PRameno",)),
    ("shoulderL", "LRameno", ("LRameno",)),
)
SURFACE_MATERIALS = ("skin", "top", "lips")
#: Nearest vertices whose tangent planes decide a point's side: the most outside of them
#: counts, so that a crease (under the chin) does not read as inside.
_SIDE_K = 3
#: How much farther than its depth a point's nearest vertex may be for the point to be
#: inside (metres; about twice the mesh's spacing).
INSIDE_SLACK = 0.015
#: Distances are measured up to this far from the body (metres); beyond, a point is far.
REACH = 0.08


def inside_surface(points: np.ndarray, surface: np.ndarray, normals: np.ndarray, k: int,
                   reach: float):
    """Which of ``points (m, 3)`` are inside a sampled surface (``surface (v, 3)`` with
    unit outward ``normals (v, 3)``), by the test of ``BodySurface.signed_distance``:
    under the tangent planes of all of its ``k`` nearest samples within ``reach`` and about
    as near the nearest as that depth (within :data:`INSIDE_SLACK`).

    Returns ``(distance (m, k), index (m, k), side (m,), inside (m,))``: the nearest
    samples' distances (``inf`` past ``reach``) and indices (0 there), the height over the
    highest of their planes (``inf`` with none in reach), and the test."""
    from ..spatial import NearestTree

    d, idx = NearestTree(surface).query(points, k=k, distance_upper_bound=reach)
    found = np.isfinite(d)
    idx = np.where(found, idx, 0)
    side = np.einsum("vkc,vkc->vk", points[:, None, :] - surface[idx], normals[idx])
    side = np.where(found, side, np.inf).max(axis=1)
    return d, idx, side, (side < 0.0) & (d[:, 0] < -side + INSIDE_SLACK)


def _spheres(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(centre (N, 3), radius (N,))``: a sphere that holds each pose's points ``(N, v,
    3)``, ``v >= 1`` (radius ``inf`` for a pose with a point that is not finite)."""
    centre = 0.5 * (points.min(axis=1) + points.max(axis=1))
    radius = np.linalg.norm(points - centre[:, None], axis=-1).max(axis=1)
    # the slack is far above the rounding of a rotation (|q| = 1 to 1e-15)
    radius = radius * (1.0 + 1e-9) + 1e-9
    return centre, np.where(np.isfinite(radius), radius, np.inf)


def _poses_near(spheres, q_b: np.ndarray, t_b: np.ndarray, lo: np.ndarray,
                hi: np.ndarray) -> np.ndarray:
    """``(N, R)`` bool: whether each pose's sphere (:func:`_spheres`) may hold a point
    inside the box ``lo``..``hi`` ``(R, 3)`` of each region's frame (``q_b (N, R, 4)``,
    ``t_b (N, R, 3)``): every point of the others is out of the box on some axis, so
    ``BodySurface.nearest`` need not turn them into the frame to find that (most poses are
    far from most regions). All regions in one rotation."""
    from .. import rotation

    centre, radius = spheres
    c = rotation.rotate(rotation.conjugate(q_b), centre[:, None] - t_b)
    grow = radius[:, None, None]
    return np.all((c > lo - grow) & (c < hi + grow), axis=-1) | np.isinf(radius)[:, None]


class BodySurface:
    """The skin (and clothing) of the head, jaw, neck, torso and shoulders, each region in
    its frame bone's rest frame, so that it follows the pose without skinning: signed
    distances of points from the body and their nearest surface points.

    Attributes:
        regions: ``(name, bone, points (v, 3), normals (v, 3))`` per region, points and
            unit normals in the bone's rest frame (metres).
    """

    def __init__(self, regions) -> None:
        from ..spatial import NearestTree

        self.regions = tuple(regions)
        self._trees = [NearestTree(r[2]) for r in self.regions]
        # each region's bounding box in its frame: points beyond it by more than the reach
        # need no tree query (a hand by the chest is nowhere near the head's 5,000 vertices)
        self._boxes = [(r[2].min(axis=0), r[2].max(axis=0)) for r in self.regions]

    @classmethod
    def from_model(cls, model) -> BodySurface:
        """The surface of an avatar's rest mesh (CPU-skinned at rest)."""
        from .. import rotation

        sk = model.skeleton
        pos, nrm, dom, mat = _rest_vertices(model)
        rest_t, rest_q, _ = _rest_state(sk)
        regions = []
        for name, bone, members in SURFACE_REGIONS:
            if bone not in sk.names:
                continue
            sel = np.isin(mat, SURFACE_MATERIALS) & np.isin(dom, members)
            if not sel.any():
                continue
            b = sk.index(bone)
            inv = rotation.conjugate(rest_q[b])
            regions.append((name, bone, rotation.rotate(inv, pos[sel] - rest_t[b]),
                            rotation.rotate(inv, nrm[sel])))
        return cls(regions)

    def nearest(self, points: np.ndarray, skeleton, abs_t: np.ndarray, abs_q: np.ndarray,
                reach: float | None = None):
        """``(distance (v,), side (v,), point (v, 3), normal (v, 3))`` for model-space
        points ``(v, 3)`` in the pose of absolute joint positions ``(n, 3)`` and rotations
        ``(n, 4)``: the nearest surface vertex's distance, the side test (negative: under
        the tangent planes of all the nearest vertices), and the nearest vertex's point and
        normal in model space.

        Batched: points ``(N, v, 3)`` in ``N`` poses ``(N, n, 3)``, ``(N, n, 4)`` give
        ``(N, v)`` and ``(N, v, 3)`` results, with one tree query per region for all.
        """
        from .. import rotation

        points = np.asarray(points, dtype=np.float64)
        abs_t = np.asarray(abs_t, dtype=np.float64)
        batched = abs_t.ndim == 3
        if not batched:
            points = np.atleast_2d(points)[None]
            abs_t, abs_q = abs_t[None], np.asarray(abs_q)[None]
        n_poses, v = points.shape[:2]
        # Flat over poses × points; each point keeps the region and vertex that are nearest
        # so far, and only points that a region brings closer are worked on there (most
        # points are far from most regions), the model-space point and normal once at the end.
        best = np.full(n_poses * v, np.inf)
        side = np.full(n_poses * v, np.inf)
        region = np.full(n_poses * v, -1)
        vertex = np.zeros(n_poses * v, dtype=np.intp)
        bound = REACH if reach is None else reach
        # A sphere about each pose's points: a pose whose sphere is out of a region's box
        # (grown by the reach) has every point out of it, and its points need not be
        # turned into the region's frame to find that (most poses are far from most regions)
        bones = [skeleton.index(r[1]) for r in self.regions]
        if v and bones:
            lo = np.array([box[0] for box in self._boxes])
            hi = np.array([box[1] for box in self._boxes])
            near_poses = _poses_near(_spheres(points), abs_q[:, bones], abs_t[:, bones],
                                     lo - bound, hi + bound)
        for r, ((_name, _bone, rpos, rnrm), tree, (lo, hi)) in enumerate(
                zip(self.regions, self._trees, self._boxes, strict=True)):
            if not v:
                break
            b = bones[r]
            q_b, t_b = abs_q[:, b][:, None], abs_t[:, b][:, None]
            poses = np.flatnonzero(near_poses[:, r])
            if not poses.size:
                continue
            local = rotation.rotate(rotation.conjugate(q_b[poses]),
                                    points[poses] - t_b[poses]).reshape(-1, 3)
            # points farther than the reach from a region are nowhere near it: their
            # distance stays infinite (the box test, then the bounded query, skip them)
            in_local = np.flatnonzero(np.all((local > lo - bound) & (local < hi + bound),
                                             axis=1))
            if not in_local.size:
                continue
            # the same points' flat indices over all poses
            near = (poses[in_local // v] * v + in_local % v)
            d, idx = tree.query(local[in_local], k=_SIDE_K, distance_upper_bound=bound)
            hit = d[:, 0] < best[near]
            closer = near[hit]
            if not closer.size:
                continue
            d, idx = d[hit], idx[hit]
            found = np.isfinite(d)
            idx = np.where(found, idx, 0)
            s = np.einsum("vkc,vkc->vk", local[in_local[hit]][:, None, :] - rpos[idx],
                          rnrm[idx])
            best[closer] = d[:, 0]
            side[closer] = np.where(found, s, -np.inf).max(axis=-1)
            region[closer] = r
            vertex[closer] = idx[:, 0]
        near_p = np.zeros((n_poses * v, 3))
        near_n = np.zeros((n_poses * v, 3))
        for r in np.unique(region[region >= 0]):
            _name, bone, rpos, rnrm = self.regions[r]
            b = skeleton.index(bone)
            at = np.flatnonzero(region == r)
            q_b, t_b = abs_q[at // v, b], abs_t[at // v, b]
            near_p[at] = t_b + rotation.rotate(q_b, rpos[vertex[at]])
            near_n[at] = rotation.rotate(q_b, rnrm[vertex[at]])
        best, side = best.reshape(n_poses, v), side.reshape(n_poses, v)
        near_p, near_n = near_p.reshape(n_poses, v, 3), near_n.reshape(n_poses, v, 3)
        if not batched:
            return best[0], side[0], near_p[0], near_n[0]
        return best, side, near_p, near_n

    def signed_distance(self, points: np.ndarray, skeleton, abs_t: np.ndarray,
                        abs_q: np.ndarray, reach: float | None = None) -> np.ndarray:
        """``(v,)`` signed distance of points from the body (metres; negative inside): the
        nearest vertex's distance outside, minus the depth under its tangent planes inside.

        A point counts as inside only where the nearest vertex is about as far as the depth
        (within :data:`INSIDE_SLACK`): under an open edge of the surface, such as the hem
        of the top beside a hanging hand, the planes say "behind" but the vertex is far.
        """
        d, side, _, _ = self.nearest(points, skeleton, abs_t, abs_q, reach)
        inside = (side < 0.0) & (d < -side + INSIDE_SLACK)
        return np.where(inside, side, d)

    def project(self, point: np.ndarray, skeleton, abs_t, abs_q) -> np.ndarray:
        """``(3,)`` the point moved onto the body's surface (the tangent plane of its
        nearest vertex)."""
        _, _, p, n = self.nearest(point, skeleton, abs_t, abs_q)
        point = np.asarray(point, dtype=np.float64)
        return point - np.dot(point - p[0], n[0]) * n[0]


def read_sites(path: str | os.PathLike[str]) -> SiteTable:
    """Parse a sites file. Raises :class:`ModelError` naming the file and line."""
    path = Path(path)
    if not path.exists() and not path.is_symlink():
        raise ModelError("body-sites file not found", path)
    data = read_bytes(path, MAX_SITES_BYTES, error=ModelError, too_large=ModelError)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ModelError(f"not UTF-8 text (byte {e.start})", path) from None
    sites: dict[str, BodySite] = {}
    parts: dict[str, BodySite] = {}
    for n, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        words = line.split()
        extra: dict[str, np.ndarray] = {}
        while words and words[-1].split("=", 1)[0] in ("palm", "normal") and "=" in words[-1]:
            key, value = words.pop().split("=", 1)
            item = words[0] if words else None
            if key in extra:
                raise ModelError(f"{key}= given twice", path, n, item)
            v = _numbers(value.split(","), 3, path, n, item)
            length = float(np.linalg.norm(v))
            if length == 0.0:
                raise ModelError(f"{key} direction must not be zero", path, n, item)
            extra[key] = v / length
        palm, normal = extra.get("palm"), extra.get("normal")
        if len(words) != 6:
            raise ModelError("expected: name side bone x y z [palm=x,y,z] [normal=x,y,z]",
                             path, n, words[0] if words else None)
        name, side, bone = words[:3]
        if side not in _SIDES:
            raise ModelError(f"side must be one of {', '.join(_SIDES)}, not {side!r}", path, n,
                             name)
        if side == "mid" and side_of(bone) is not None:
            raise ModelError(f"a midline site needs a midline bone, not {bone!r}", path, n, name)
        if side != "mid" and side_of(bone) == "L":
            raise ModelError(f"a sided site names the right-side bone (P…), not {bone!r}", path,
                             n, name)
        if name in sites or name in parts:
            raise ModelError("site defined twice", path, n, name)
        if side == "hand" and name not in HAND_PARTS:
            raise ModelError(f"a hand part is one of {', '.join(HAND_PARTS)}", path, n, name)
        if side != "hand" and name in HAND_PARTS:
            raise ModelError("a hand part needs side 'hand'", path, n, name)
        site = BodySite(name, side, bone, _numbers(words[3:], 3, path, n, name), palm, normal)
        (parts if side == "hand" else sites)[name] = site
    missing = [s for s in SITE_NAMES if s not in sites]
    if missing:
        raise ModelError(f"missing sites: {', '.join(missing)}", path)
    if parts and len(parts) != len(HAND_PARTS):
        lacking = [p for p in HAND_PARTS if p not in parts]
        raise ModelError(f"missing hand parts: {', '.join(lacking)}", path)
    return SiteTable(sites, parts)


def _numbers(words, count, path, line, item) -> np.ndarray:
    try:
        values = np.array([parse_float(w) for w in words])
    except ValueError:
        raise ModelError(f"expected {count} numbers, not {' '.join(words)!r}", path, line,
                         item) from None
    if len(values) != count or not np.all(np.isfinite(values)):
        raise ModelError(f"expected {count} finite numbers, not {' '.join(words)!r}", path,
                         line, item)
    return values


def format_sites(sites: dict[str, BodySite], header: str = "") -> str:
    """The text of a sites file (what :func:`read_sites` reads back)."""
    lines = [f"# {h}" if h else "#" for h in header.splitlines()]
    every = list(sites.values()) + list(getattr(sites, "parts", {}).values())
    lines.append("# name           side   bone        x          y          z   [palm=x,y,z]"
                 + (" [normal=x,y,z]" if any(s.normal is not None for s in every) else ""))
    for s in every:
        nums = " ".join(f"{v:10.4f}" for v in s.offset)
        extra = "" if s.palm is None else "  palm=" + ",".join(f"{v:g}" for v in s.palm)
        if s.normal is not None:
            extra += "  normal=" + ",".join(f"{v:.3f}" for v in s.normal)
        lines.append(f"{s.name:<16} {s.side:<6} {s.bone:<10} {nums}{extra}")
    return "\n".join(lines) + "\n"


def load_sites(model_or_cfg) -> SiteTable:
    """The sites of an avatar: a :class:`CoreModel` (loaded from a cfg) or a ``.cfg`` path.

    The file is ``sites.txt`` in the cfg's folder. Sites whose bone the model's skeleton lacks
    are refused.
    """
    from .model import CoreModel

    skeleton = None
    if isinstance(model_or_cfg, CoreModel):
        if model_or_cfg.source is None:
            raise ModelError("the model was not loaded from a file, so it has no sites file",
                             item=model_or_cfg.name)
        cfg = Path(model_or_cfg.source)
        skeleton = model_or_cfg.skeleton
    else:
        cfg = Path(model_or_cfg)
    path = cfg.parent / SITES_FILE
    sites = read_sites(path)
    if skeleton is not None:
        _check_bones(sites, skeleton, path)
    if not sites.parts and all(s.normal is None for s in sites.values()):
        # a file of points only (as the avatar generator writes them): put them on the
        # avatar's skinned surface, and find the hand's parts, from its mesh
        sites = _fitted(path, sites, model_or_cfg if skeleton is not None else None, cfg)
    return sites


def _check_bones(sites: SiteTable, skeleton, path) -> None:
    names = set(skeleton.names)
    for s in list(sites.values()) + list(sites.parts.values()):
        for hand in ("P", "L"):
            if s.bone_for(hand) not in names:
                raise ModelError(f"bone {s.bone_for(hand)!r} is not in the skeleton", path,
                                 item=s.name)


def _bone_state(skeleton, pose, bone: str):
    from .. import rotation
    from .kinematics import absolute_transforms, local_rotations

    q = local_rotations(skeleton, {} if pose is None else pose)
    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation, q)
    try:
        i = skeleton.index(bone)
    except KeyError:
        raise ModelError("the site's bone is not in the skeleton", item=bone) from None
    return abs_t[..., i, :], abs_q[..., i, :], rotation


def site_position(site: BodySite, side: str, skeleton, pose=None) -> np.ndarray:
    """``(3,)`` avatar-space position of ``site`` for the hand on ``side`` (``"P"``/``"L"``).

    ``pose``: bone → keyframe rotation (``w x y z``), or a ``(n, 4)`` array, as
    :func:`signtrans.character.kinematics.local_rotations` takes; ``None`` is the rest pose.
    """
    if side not in ("P", "L"):
        raise ValueError(f"side must be 'P' or 'L', not {side!r}")
    t, q, rotation = _bone_state(skeleton, pose, site.bone_for(side))
    return t + rotation.rotate(q, site.offset_for(side))


def site_palm(site: BodySite, side: str) -> np.ndarray | None:
    """``(3,)`` palm direction at ``site`` for the hand on ``side`` (rest pose), or ``None``."""
    if site.palm is None:
        return None
    return site.palm * _MIRROR if side == "L" else site.palm.copy()


_FITTED: dict[tuple, SiteTable] = {}


def _fitted(path: Path, sites: SiteTable, model, cfg: Path) -> SiteTable:
    """:func:`fit_to_surface` of a sites file, cached per file, model and their change
    times (a fit skins the rest mesh once: a tenth of a second)."""
    try:
        key = (os.fspath(path.resolve()), path.stat().st_mtime_ns, os.fspath(cfg.resolve()),
               cfg.stat().st_mtime_ns if cfg.exists() else 0)
    except OSError:
        key = None
    if key is not None and key in _FITTED:
        return _FITTED[key]
    if model is None:
        from .cal3d import load_model

        model = load_model(cfg)
        _check_bones(sites, model.skeleton, path)
    fitted = fit_to_surface(model, sites)
    if key is not None:
        if len(_FITTED) > 8:
            _FITTED.clear()
        _FITTED[key] = fitted
    return fitted


def site_normal(site: BodySite, side: str, skeleton, pose=None) -> np.ndarray | None:
    """``(3,)`` avatar-space outward surface normal at ``site`` for the hand on ``side`` in
    ``pose`` (as :func:`site_position`), or ``None`` for a site in the air."""
    normal = site.normal_for(side)
    if normal is None:
        return None
    _, q, rotation = _bone_state(skeleton, pose, site.bone_for(side))
    return rotation.rotate(q, normal)


#: How each surface site is found on the mesh: the materials whose skin it lies on.
_SITE_MATERIALS = {"chest": ("top",), "stomach": ("top",), "shoulder": ("top",),
                   "shoulder-other": ("top",), "neck": ("skin",)}
_FACE_MATERIALS = ("skin", "lips")
#: Vertices whose normals and positions make a site's local surface.
_SURFACE_K = 8
#: The farthest (metres) a midline site's plane point may lie from its surface's nearest
#: vertex before it goes onto one (the face's mesh is denser: the nose's is 3.5 mm off).
_SITE_SPACING = 0.005


def fit_to_surface(model, sites: dict[str, BodySite]) -> SiteTable:
    """The sites moved onto the avatar's skinned rest surface, with normals, and the parts
    of the right hand that touch (side ``hand``), computed from the mesh.

    A surface site (:data:`SURFACE_SITES`) goes to the nearest point of the surface of its
    materials (the top for the chest, stomach and shoulders, the skin elsewhere) that is not
    on an arm or a hand: the plane through the mean of its :data:`_SURFACE_K` nearest
    vertices, along their mean normal. Sites in the air keep their place.

    The hand parts are read from the right hand's vertices in their bones' rest frames
    (``Y`` along the bone, ``+Z`` out of the palm, ``+X`` toward the thumb): a fingertip is
    the finger's farthest vertex along its last bone, a pad the most palmar vertex of the
    last bone's outer half, ``thumb`` the thumb's tip; ``palm`` and ``back`` the palm and
    back surfaces over the palm centre, ``edge`` the little-finger side there, and ``fist``
    the back of the middle finger's middle bone (what a closed fist presents).
    """
    from .. import rotation

    sk = model.skeleton
    rest_t, rest_q, _ = _rest_state(sk)
    pos, nrm, dom, mat = _rest_vertices(model)
    limb = np.array([n[1:].startswith(("Paze", "Predlokti", "Zapesti", "Palec", "UKazovacek",
                                       "Prostrednicek", "Prstenicek", "Malicek"))
                     for n in dom], dtype=bool)
    out = SiteTable()
    for s in sites.values():
        if s.name not in SURFACE_SITES:
            out[s.name] = s
            continue
        b = sk.index(s.bone)
        point = rest_t[b] + rotation.rotate(rest_q[b], s.offset)
        pick = np.isin(mat, _SITE_MATERIALS.get(s.name, _FACE_MATERIALS)) & ~limb
        cand, cn = pos[pick], nrm[pick]
        if len(cand) < _SURFACE_K:  # no such surface on this avatar: the site stays
            out[s.name] = s
            continue
        near = np.argsort(np.linalg.norm(cand - point, axis=1))[:_SURFACE_K]
        normal = cn[near].mean(axis=0)
        normal /= np.linalg.norm(normal)
        centre = cand[near].mean(axis=0)
        if s.side == "mid":  # a midline site stays on the midline (x = 0)
            normal[0] = 0.0
            normal /= np.linalg.norm(normal)
        # the site's projection onto the local tangent plane of the surface
        on = point - np.dot(point - centre, normal) * normal
        if s.side == "mid":
            on[0] = 0.0
            # the skin is measured at its vertices (BodySurface): on the top's sparse mesh
            # the stomach's plane point lay 7.4 mm from the nearest one, and a hand touching
            # it read 1.1 cm off the skin (DOPORUČIT, SPOLEHLIVOST); such a site goes to the
            # nearest vertex on the midline (the shoulders, off it, keep their plane point)
            mid = np.flatnonzero(np.abs(cand[:, 0]) < 1e-4)
            if mid.size and np.linalg.norm(cand - on, axis=1).min() > _SITE_SPACING:
                on = cand[mid[np.argmin(np.linalg.norm(cand[mid] - on, axis=1))]].copy()
                on[0] = 0.0
        inv = rotation.conjugate(rest_q[b])
        out[s.name] = BodySite(s.name, s.side, s.bone,
                               np.round(rotation.rotate(inv, on - rest_t[b]), 4) + 0.0, s.palm,
                               np.round(rotation.rotate(inv, normal), 3) + 0.0)
    hand_mats = np.isin(mat, ("skin", "nail"))

    def part(name, bone, choose):
        if bone not in sk.names:
            return
        b = sk.index(bone)
        sel = np.nonzero(hand_mats & (dom == bone))[0]
        if len(sel) == 0:
            return
        inv = rotation.conjugate(rest_q[b])
        local = rotation.rotate(inv, pos[sel] - rest_t[b])
        local_n = rotation.rotate(inv, nrm[sel])
        i = choose(local)
        n = local_n[i] / np.linalg.norm(local_n[i])
        out.parts[name] = BodySite(name, "hand", bone, np.round(local[i], 4) + 0.0, None,
                                   np.round(n, 3) + 0.0)

    for finger in ("UKazovacek", "Prostrednicek", "Prstenicek", "Malicek"):
        bone = f"P{finger}C"
        part(f"fingertip-{finger}", bone, lambda v: int(np.argmax(v[:, 1])))

        def pad(v):
            outer = v[:, 1] > 0.5 * v[:, 1].max()
            idx = np.nonzero(outer)[0]
            return int(idx[np.argmax(v[idx, 2])])
        part(f"pad-{finger}", bone, pad)
    part("thumb", "PPalecC", lambda v: int(np.argmax(v[:, 1])))
    if "PProstrednicekA" not in sk.names:
        out.parts = {}
        out.surface = BodySurface.from_model(model)
        return out
    centre_y = 0.5 * float(np.linalg.norm(sk.translation[sk.index("PProstrednicekA")]))

    def over_centre(v, key):
        near = np.abs(v[:, 1] - centre_y) < 0.012
        idx = np.nonzero(near & (np.abs(v[:, 0]) < 0.006))[0] if key != "edge" else \
            np.nonzero(near)[0]
        values = {"palm": v[idx, 2], "back": -v[idx, 2], "edge": -v[idx, 0]}[key]
        return int(idx[np.argmax(values)])
    for key in ("palm", "back", "edge"):
        part(key, "PZapesti", lambda v, key=key: over_centre(v, key))

    def fist(v):
        mid = np.abs(v[:, 1] - 0.5 * v[:, 1].max()) < 0.006
        idx = np.nonzero(mid)[0]
        return int(idx[np.argmin(v[idx, 2])])
    part("fist", "PProstrednicekB", fist)
    if len(out.parts) != len(HAND_PARTS):  # a hand without all its parts has none
        out.parts = {}
    out.surface = BodySurface.from_model(model)
    out.hands = _hand_skins(model)
    out.hands_dense = _hand_skins(model, step=1)
    return out


def _hand_skins(model, step: int = HAND_SAMPLE_STEP) -> dict[str, HandSkin]:
    """Every ``step``-th skin and nail vertex of each hand (by its strongest bone: the
    wrist or a finger of that side)."""
    pos, nrm, dom, mat = _rest_vertices(model)
    influences = _rest_influences(model)
    if influences is None:
        return {}
    bones, weights = influences
    out = {}
    fingers = ("Zapesti", "Palec", "UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")
    for hand in ("P", "L"):
        own = np.array([d[:1] == hand and d[1:].startswith(fingers) for d in dom], dtype=bool)
        sel = np.nonzero(own & np.isin(mat, ("skin", "nail")))[0][::step]
        if len(sel):
            out[hand] = HandSkin(pos[sel], nrm[sel], bones[sel], weights[sel])
    return out


def _rest_vertices(model):
    """Every vertex of the model skinned at rest: positions ``(v, 3)``, normals ``(v, 3)``,
    its strongest bone's name ``(v,)`` and its material's name ``(v,)``."""
    from .. import rotation
    from .kinematics import pose_transforms
    from .skinning import skin

    sk = model.skeleton
    rest = pose_transforms(sk, rotation.identity(len(sk)))
    pos, nrm, dom, mat = [], [], [], []
    for mesh in model.meshes:
        for sub in mesh.submeshes:
            name = model.materials[sub.material].name if sub.material < len(
                model.materials) else ""
            p, n = skin(sub, rest)
            if len(p) == 0:  # an empty submesh (valid Cal3D) has no surface to offer
                continue
            b = np.asarray(sub.influence_bones)
            w = np.where(b >= 0, np.asarray(sub.influence_weights), -1.0)
            d = b[np.arange(len(b)), np.argmax(w, axis=1)]
            pos.append(p)
            nrm.append(n)
            dom += [sk.names[i] if i >= 0 else "" for i in d]
            mat += [name] * len(p)
    if not pos:
        return np.zeros((0, 3)), np.zeros((0, 3)), np.array([], dtype=str), np.array([], dtype=str)
    return np.concatenate(pos), np.concatenate(nrm), np.array(dom), np.array(mat)


def _rest_influences(model):
    """``(bones (v, k) int, weights (v, k) float64)``: every vertex's influences, in the
    order of :func:`_rest_vertices`, padded to the widest submesh's ``k`` (bone ``-1``,
    weight 0); ``None`` for a model without influences."""
    bones, weights = [], []
    for mesh in model.meshes:
        for sub in mesh.submeshes:
            bones.append(np.asarray(sub.influence_bones))
            weights.append(np.asarray(sub.influence_weights, dtype=np.float64))
    width = max((b.shape[1] for b in bones), default=0)
    if width == 0:
        return None
    bones = np.concatenate([np.pad(b, ((0, 0), (0, width - b.shape[1])), constant_values=-1)
                            for b in bones])
    weights = np.concatenate([np.pad(w, ((0, 0), (0, width - w.shape[1]))) for w in weights])
    return bones, weights


def _rest_state(skeleton):
    from .. import rotation
    from .kinematics import absolute_transforms, local_rotations

    q = local_rotations(skeleton, rotation.identity(len(skeleton)))
    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation, q)
    return abs_t, abs_q, None
