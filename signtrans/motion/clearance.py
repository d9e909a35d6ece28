"""Clearance: keeping the hands outside the body and outside each other.

The body is the avatar's skin (:class:`signtrans.character.sites.BodySurface`: head, jaw,
neck, torso and shoulders, each region riding on its bone), and a hand is a handful of
points on its skin, the contact parts of the sites file (fingertips, pads, thumb, palm,
back, edge, fist) in the current pose, plus the finger joints with the finger's radius.
Two uses, both from the timeline:

* :func:`clear_placement`: a hand placed near the body without a contact is moved out along
  the surface normal until it is :data:`CLEARANCE` clear; a contact's touching part stays on
  the surface while the rest of the hand is lifted out of the body (by at most
  :data:`CONTACT_LIFT`);
* :func:`route_point`: where a transition's via key puts the hand, moved out of the body and
  away from the other hand, so that the motion goes round instead of through.

Pure numpy; the IK is :func:`signtrans.motion.ik.solve_arm`.
"""

from __future__ import annotations

import math

import numpy as np

from .. import rotation

__all__ = ["CLEARANCE", "CONTACT_LIFT", "CONTACT_PRESS", "CONTACT_TILT", "separate_hands", "unpress_hands", "HANDS_TOUCH", "turned", "HANDS_GAP", "FINGER_RADIUS", "hand_points",
           "body_gap", "body_gaps", "clear_placement", "surface_via", "near_via", "route_point", "hands_gap",
           "TOUCHING", "lift_via", "lift_fraction", "hands_via", "settled",
           "segment_via"]

#: A hand without a contact keeps at least this far from the body (metres).
CLEARANCE = 0.015
#: A contact's touching part may be lifted this far off the surface to get the rest of the
#: hand out of the body.
CONTACT_LIFT = 0.008
#: How far the skin of a touching hand may press into the body's skin (metres).
CONTACT_PRESS = 0.002
#: ... and then the hand turned this far about the touching part (radians).
CONTACT_TILT = math.radians(40.0)
#: Two hands on their way somewhere keep this far apart (metres).
HANDS_GAP = 0.02
#: The skin this close to a contact's touching point (metres) touches with it.
TOUCH_RADIUS = 0.015
#: Radius of a finger around its joints (metres; the avatar's fingers are 16–19 mm thick).
FINGER_RADIUS = 0.008

_FINGER_BONES = tuple(f"{f}{j}" for f in ("Palec", "UKazovacek", "Prostrednicek",
                                          "Prstenicek", "Malicek") for j in "ABC")


def hand_points(sites, skeleton, abs_t: np.ndarray, abs_q: np.ndarray,
                hand: str, sample: np.ndarray | None = None
                ) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """``(points (p, 3), radii (p,), names)``: points of ``hand`` in the pose of absolute
    joint positions ``(n, 3)`` and rotations ``(n, 4)``: the sites file's hand parts on the
    skin (radius 0) and the finger joints (radius :data:`FINGER_RADIUS`). ``sample``: the
    hand's skin sample in this pose when the caller has skinned it already."""
    pts, radii, names = [], [], []
    skin = getattr(sites, "hands", {}).get(hand)
    if skin is not None:
        # the hand's own skin (a sample of it), as the measurement sees it
        if sample is None:
            sample = skin.skinned(skeleton, abs_t, abs_q)
        pts.append(sample)
        radii += [0.0] * len(sample)
        names += [""] * len(sample)
    parts = getattr(sites, "parts", {})
    if parts:
        # all parts in one rotation (this runs for every placement, via and check)
        bones = [skeleton.index(part.bone_for(hand)) for part in parts.values()]
        offsets = np.array([part.offset_for(hand) for part in parts.values()])
        pts.append(abs_t[bones] + rotation.rotate(abs_q[bones], offsets))
        radii += [0.0] * len(parts)
        names += list(parts)
    for bone in () if skin is not None else _FINGER_BONES:
        try:
            b = skeleton.index(f"{hand}{bone}")
        except KeyError:
            continue
        pts.append(abs_t[b][None])
        radii.append(FINGER_RADIUS)
        names.append(bone)
    if not pts:
        return np.zeros((0, 3)), np.array(radii), names
    return np.concatenate(pts).reshape(-1, 3), np.array(radii), names


def body_gap(sites, skeleton, abs_t, abs_q, hand: str, skip=(), spare=None):
    """``(gap, normal, point)``: the smallest signed distance (metres) of ``hand``'s points
    (:func:`hand_points`, less the names in ``skip``) from the body, the surface normal
    there (``(3,)``) and that hand point; ``(inf, None, None)`` without a body surface or
    hand points, or with the hand beyond the surface's reach (:func:`_far_from_body`)."""
    surface = getattr(sites, "surface", None)
    if surface is None or _far_from_body(sites, skeleton, abs_t, abs_q, hand):
        return np.inf, None, None
    pts, radii, names = hand_points(sites, skeleton, abs_t, abs_q, hand)
    keep = np.array([n not in skip for n in names], dtype=bool)
    if spare is not None and len(pts):
        # the skin around a touching point is on the surface, not in the body
        keep &= np.linalg.norm(pts - spare, axis=1) > TOUCH_RADIUS
    if not keep.any():
        return np.inf, None, None
    from ..character.sites import INSIDE_SLACK

    d, side, _, normal = surface.nearest(pts[keep], skeleton, abs_t, abs_q)
    inside = (side < 0.0) & (d < -side + INSIDE_SLACK)
    gap = np.where(inside, side, d) - radii[keep]
    i = int(np.argmin(gap))
    return float(gap[i]), normal[i], pts[keep][i]


def body_gaps(sites, skeleton, poses: np.ndarray, hand: str, skip=(), posed=None) -> np.ndarray:
    """``(N,)``: :func:`body_gap`'s gap for each of ``N`` poses ``(N, n, 4)`` at once (one
    forward pass, one skinning of the hand sample per pose, one surface query per region);
    ``inf`` without a body surface. ``posed``: the poses' ``(abs_t (N, n, 3), abs_q (N, n,
    4))`` where the caller has them already (the forward pass is then skipped)."""
    from ..character.kinematics import absolute_transforms, local_rotations
    from ..character.sites import INSIDE_SLACK

    surface = getattr(sites, "surface", None)
    poses = np.asarray(poses, dtype=np.float64)
    if surface is None or not len(poses):
        return np.full(len(poses), np.inf)
    if posed is None:
        abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation,
                                              local_rotations(skeleton, poses))
    else:
        abs_t, abs_q = posed
    groups = []
    skin = getattr(sites, "hands", {}).get(hand)
    if skin is not None:
        # all poses in one batched skinning (each pose's the same to the bit as alone)
        groups.append((skin.skinned(skeleton, np.asarray(abs_t), np.asarray(abs_q)), 0.0))
    parts = [p for name, p in getattr(sites, "parts", {}).items() if name not in skip]
    if parts:
        bones = np.array([skeleton.index(p.bone_for(hand)) for p in parts])
        offsets = np.stack([p.offset_for(hand) for p in parts])
        groups.append((abs_t[:, bones] + rotation.rotate(abs_q[:, bones], offsets), 0.0))
    if skin is None:
        joints = [skeleton.index(f"{hand}{b}") for b in _FINGER_BONES
                  if f"{hand}{b}" in skeleton.names and b not in skip]
        if joints:
            groups.append((abs_t[:, joints], FINGER_RADIUS))
    if not groups:
        return np.full(len(poses), np.inf)
    gaps = np.full(len(poses), np.inf)
    # the groups' points in one query (each point's answer is its own), each group's
    # minimum then taken as before
    ends = np.cumsum([0] + [len(pts[0]) for pts, _ in groups])
    d, side, _, _ = surface.nearest(np.concatenate([pts for pts, _ in groups], axis=1),
                                    skeleton, abs_t, abs_q)
    for (_, radius), lo, hi in zip(groups, ends[:-1], ends[1:], strict=True):
        dg, sg = d[:, lo:hi], side[:, lo:hi]
        inside = (sg < 0.0) & (dg < -sg + INSIDE_SLACK)
        gaps = np.minimum(gaps, (np.where(inside, sg, dg) - radius).min(axis=1))
    return gaps


def hands_gap(sites, skeleton, abs_t, abs_q) -> tuple[float, np.ndarray | None]:
    """``(gap, direction)``: the signed distance between the two hands (skin to skin,
    metres; negative when one hand's skin is inside the other: minus the depth of its
    deepest point) and the unit direction in which the right hand would move to get away
    from the left (from the left hand's nearest point to the right's when apart, along the
    outward normal of the hand that is entered when they are in each other)."""
    if not getattr(sites, "parts", None):
        return np.inf, None
    skins = getattr(sites, "hands", {})
    # positions only: the normals are needed only for hands near enough to be in each other
    posed = {h: skins[h].skinned(skeleton, abs_t, abs_q) for h in ("P", "L") if h in skins}
    a, ra, _ = hand_points(sites, skeleton, abs_t, abs_q, "P", posed.get("P"))
    b, rb, _ = hand_points(sites, skeleton, abs_t, abs_q, "L", posed.get("L"))
    if not (ra.any() or rb.any()):
        # points on the skin, no radii: the nearest pair from a k-d tree of one hand (the
        # all-pairs distances of two 800-point skin samples cost 0.2 s a call)
        from ..spatial import NearestTree

        dist, idx = NearestTree(b).query(a)
        i = int(np.argmin(dist))
        j = int(idx[i])
        if dist[i] < _HANDS_NEAR and len(posed) == 2:
            # skin samples closer than their spacing can as well be in each other: the
            # nearest-pair distance of two samples never goes below 0 (the hands passed
            # 0.7 cm into each other after ZIMA while it read 0), so look for a point of
            # either hand under the other hand's skin
            depth, direction = _hands_depth(skins["P"].posed(skeleton, abs_t, abs_q),
                                            skins["L"].posed(skeleton, abs_t, abs_q))
            if depth > 0.0:
                return -depth, direction
        diff = a[i] - b[j]
        return float(dist[i]), diff / max(float(np.linalg.norm(diff)), 1e-9)
    diff = a[:, None, :] - b[None, :, :]
    dist = np.linalg.norm(diff, axis=-1) - ra[:, None] - rb[None, :]
    i, j = np.unravel_index(int(np.argmin(dist)), dist.shape)
    direction = diff[i, j] / max(float(np.linalg.norm(diff[i, j])), 1e-9)
    return float(dist[i, j]), direction


#: Hands whose bounding spheres (:func:`_hand_bound`) are farther apart than this (metres)
#: are certainly apart for every check of the hands' gap: beyond :data:`HANDS_GAP` (what
#: separating and routing aim for) and beyond :data:`_HANDS_NEAR` (where :func:`hands_gap`
#: looks for one hand inside the other, so the gap is then the plain nearest-pair distance,
#: at least the spheres' distance, and not negative).
_HANDS_APART = 0.02
#: Slack (metres) on the bounds of :func:`_hand_bound` for rounding in the skinning.
_BOUND_SLACK = 1e-6
_hand_bounds: dict = {}


def _hand_bound(sites, skeleton, hand: str) -> tuple[np.ndarray, float] | None:
    """``(centre (3,), radius)``: a sphere about ``hand``'s palm centre, in the wrist's
    frame, that holds every point of :func:`hand_points` in every pose of the skeleton
    (the broad phase of the hands' checks); ``None`` where no such bound is known (no
    palm centre, finger joints with radii, a skin vertex without influences or with a
    negative weight).

    Not fitted to one pose but bounded through the skeleton, so that no pose can break it
    (a margin fitted at bind pose could be broken by a curled finger and change a
    decision): a bone's joint is at most the lengths of the bones between it and the
    wrist from the palm centre (the wrist's children exactly as far as at rest: they ride
    on the wrist's frame); a skinned vertex, ``Σ w_j M_j v``, at most
    ``Σ w_j (that + |v in bone j's frame|)`` (for the forearm, the wrist's parent: the
    vertex's offset from the wrist joint in its frame plus the palm centre's from the
    wrist) plus ``|Σ w_j - 1|`` times the farthest the palm centre gets from the origin
    (Cal3D's weights are not normalised); a site part, its bone's bound plus its offset."""
    key = (id(sites), id(skeleton), hand)
    hit = _hand_bounds.get(key)
    if hit is not None and hit[0] is sites and hit[1] is skeleton:
        return hit[2]
    bound = _fit_hand_bound(sites, skeleton, hand)
    _hand_bounds[key] = (sites, skeleton, bound)
    return bound


def _fit_hand_bound(sites, skeleton, hand: str):
    from ..character.kinematics import skinning_transforms
    from .ik import palm_centre

    centre = palm_centre(skeleton, hand)
    skin = getattr(sites, "hands", {}).get(hand)
    if centre is None or skin is None:
        return None
    parents = np.asarray(skeleton.parents)
    length = np.linalg.norm(np.asarray(skeleton.translation, dtype=np.float64), axis=1)
    w = skeleton.index(f"{hand}Zapesti")
    n = len(parents)

    def up(b):
        path = [b]
        while parents[path[-1]] >= 0:
            path.append(int(parents[path[-1]]))
        return path

    to_root = up(w)
    reach = np.full(n, np.inf)
    for b in range(n):
        path = up(b)
        if w in path:  # in the hand: from the palm centre down to the bone
            below = path[:path.index(w)]
            if not below:
                reach[b] = float(np.linalg.norm(centre))
            else:
                first = below[-1]
                reach[b] = (float(np.linalg.norm(skeleton.translation[first] - centre))
                            + float(length[below[:-1]].sum()))
        else:  # up to the common ancestor and down again
            common = next(a for a in to_root if a in path)
            reach[b] = (float(np.linalg.norm(centre))
                        + float(length[to_root[:to_root.index(common)]].sum())
                        + float(length[path[:path.index(common)]].sum()))
    # the palm centre's distance from the origin: the root's translation and the bones'
    far = float(np.linalg.norm(centre)) + float(length[to_root].sum())
    bones = np.asarray(skin.influence_bones)
    weights = np.asarray(skin.influence_weights, dtype=np.float64)
    used = bones >= 0
    if not used.any(axis=1).all() or np.any(weights[used] < 0.0):
        # a bare vertex stays where it is at rest; a negative weight leaves the blend
        return None
    # |v| in each influencing bone's frame: its skinning transform at the identity pose
    m = skinning_transforms(skeleton, np.zeros((n, 3)), np.tile([1.0, 0.0, 0.0, 0.0], (n, 1)))
    safe = np.where(used, bones, 0)
    p = np.asarray(skin.positions, dtype=np.float64)
    local = np.einsum("vkij,vj->vki", m[safe][..., :3], p) + m[safe][..., 3]
    dist = reach[safe] + np.linalg.norm(local, axis=-1)
    if parents[w] >= 0:
        # the forearm's vertices by the wrist ride on it as the wrist does: from the palm
        # centre, the vertex's offset from the wrist joint in the forearm's frame and then
        # the palm centre's from the wrist
        fore = safe == parents[w]
        dist[fore] = (np.linalg.norm(local[fore] - skeleton.translation[w], axis=-1)
                      + float(np.linalg.norm(centre)))
    term = np.where(used, weights * dist, 0.0)
    total = np.where(used, weights, 0.0).sum(axis=1)
    radius = float((term.sum(axis=1) + np.abs(total - 1.0) * far).max())
    for part in getattr(sites, "parts", {}).values():
        b = skeleton.index(part.bone_for(hand))
        radius = max(radius, float(reach[b] + np.linalg.norm(part.offset_for(hand))))
    if not np.isfinite(radius):
        return None
    return centre, radius + _BOUND_SLACK


def _hands_apart(sites, skeleton, abs_t, abs_q) -> bool:
    """Whether the two hands' bounding spheres (:func:`_hand_bound`) are more than
    :data:`_HANDS_APART` apart in the pose: then :func:`hands_gap` is at least that (its
    exact test is not needed for any decision that compares it with 0 or
    :data:`HANDS_GAP`)."""
    ends = []
    for hand in ("P", "L"):
        bound = _hand_bound(sites, skeleton, hand)
        if bound is None:
            return False
        w = skeleton.index(f"{hand}Zapesti")
        ends.append((abs_t[w] + rotation.rotate(abs_q[w], bound[0]), bound[1]))
    (a, ra), (b, rb) = ends
    return float(np.linalg.norm(a - b)) - ra - rb > _HANDS_APART


_region_boxes: dict = {}


def _far_from_body(sites, skeleton, abs_t, abs_q, hand: str) -> bool:
    """Whether every point of ``hand`` (:func:`hand_points`) is certainly farther than the
    surface's reach from every region of the body in the pose, by the same per-axis box
    test that ``BodySurface.nearest`` applies to each point (the hand's bounding sphere,
    :func:`_hand_bound`, out of each region's box grown by the reach on some axis of the
    region's frame): then no point finds a surface vertex and :func:`body_gap` is
    ``inf`` without skinning the hand or querying a tree."""
    from ..character.sites import REACH

    surface = sites.surface
    bound = _hand_bound(sites, skeleton, hand)
    if bound is None:
        return False
    boxes = _region_boxes.get(id(surface))
    if boxes is None or boxes[0] is not surface or boxes[1] is not skeleton:
        regions = surface.regions
        boxes = (surface, skeleton,
                 np.array([skeleton.index(r[1]) for r in regions], dtype=np.intp),
                 np.array([r[2].min(axis=0) for r in regions]).reshape(-1, 3),
                 np.array([r[2].max(axis=0) for r in regions]).reshape(-1, 3))
        _region_boxes[id(surface)] = boxes
    _, _, bones, lo, hi = boxes
    w = skeleton.index(f"{hand}Zapesti")
    centre = abs_t[w] + rotation.rotate(abs_q[w], bound[0])
    grow = REACH + bound[1]
    # every region in one rotation (elementwise: each the same as alone)
    local = rotation.rotate(rotation.conjugate(abs_q[bones]), centre - abs_t[bones])
    return not np.any(np.all((local > lo - grow) & (local < hi + grow), axis=1))


#: Hands whose skin samples are nearer than this (metres) are tested for one inside the
#: other (:func:`_hands_depth`): the sample's spacing, with margin.
_HANDS_NEAR = 0.02
#: Nearest vertices of the other hand whose tangent planes decide a point's side (the most
#: outside of them counts, as for the body and in ``contact.SkinProbe``).
_HAND_SIDE_K = 3


def _hands_depth(right, left) -> tuple[float, np.ndarray | None]:
    """``(depth, direction)``: how deep (metres, ``> 0``) the deepest point of either
    hand's skin sample is inside the other hand, and the right hand's way out (unit
    ``(3,)``); ``(0.0, None)`` when neither is inside. ``right``, ``left``: ``((v, 3)
    positions, (v, 3) unit normals)`` of the two samples.

    A point is inside the other hand when it is under the tangent planes of the other's
    nearest vertices and about as near the nearest of them as it is deep (within
    ``INSIDE_SLACK``): the test of ``BodySurface.signed_distance`` and of the probe that
    measures the bar."""
    from ..character.sites import inside_surface

    best, direction = 0.0, None
    for (pa, _), (pb, nb), sign in ((right, left, 1.0), (left, right, -1.0)):
        _, idx, side, inside = inside_surface(pa, pb, nb, _HAND_SIDE_K, _HANDS_NEAR)
        if not inside.any():
            continue
        i = int(np.argmin(np.where(inside, side, np.inf)))
        if -side[i] > best:
            # out of the entered hand along its normal there: the right hand moves along
            # it when it is the one inside, the left hand when it is
            best, direction = float(-side[i]), sign * nb[idx[i, 0]]
    return best, direction


def _touching(contact: str) -> set[str]:
    """The hand points that touch the surface with a ``contact`` part: the part itself and,
    for a finger's tip or pad (whichever finger leads) or the thumb, the last joints."""
    from .contact import FINGER_TIPS

    if contact in ("fingertip", "pad"):
        return ({f"{k}-{f}" for k in ("fingertip", "pad") for f in FINGER_TIPS}
                | {f"{f}C" for f in FINGER_TIPS})
    if contact == "thumb":
        return {"thumb", "PalecC"}
    return {contact}


#: How many poses' forward kinematics :func:`_forward` keeps (the last ones asked for).
_FORWARD_KEEP = 64
_forwarded: dict = {}


def _forward(skeleton, pose):
    """``(abs_t (n, 3), abs_q (n, 4))`` of ``pose`` ``(n, 4)``, read-only.

    The checks ask again for poses they have just posed: a transition's halfway pose is
    checked, then routed from the same pose; a placement's last check is the next one's
    first (the longest PUD sentence asked 974 times for 565 poses). The last
    :data:`_FORWARD_KEEP` are kept, keyed on the pose's bytes: the same pose gives the same
    arrays, which are made read-only so that no caller can change them for the next."""
    from ..character.kinematics import absolute_transforms, local_rotations

    pose = np.asarray(pose, dtype=np.float64)
    key = (id(skeleton), pose.shape, pose.tobytes())
    hit = _forwarded.get(key)
    if hit is not None and hit[0] is skeleton:
        return hit[1], hit[2]
    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation,
                                          local_rotations(skeleton, pose))
    abs_t.flags.writeable = False
    abs_q.flags.writeable = False
    _keep_forward(key, skeleton, abs_t, abs_q)
    return abs_t, abs_q


def _keep_forward(key, skeleton, abs_t, abs_q) -> None:
    if len(_forwarded) >= _FORWARD_KEEP:
        del _forwarded[next(iter(_forwarded))]
    _forwarded[key] = (skeleton, abs_t, abs_q)


def _forward_all(skeleton, poses) -> list:
    """:func:`_forward` of each of ``poses`` (``(n, 4)`` each), those not kept computed in
    one batched forward pass (each pose's the same to the bit as alone: the pass is
    elementwise over poses)."""
    from ..character.kinematics import absolute_transforms, local_rotations

    poses = [np.asarray(p, dtype=np.float64) for p in poses]
    keys = [(id(skeleton), p.shape, p.tobytes()) for p in poses]
    out = [None] * len(poses)
    missing = []
    for i, key in enumerate(keys):
        hit = _forwarded.get(key)
        if hit is not None and hit[0] is skeleton:
            out[i] = (hit[1], hit[2])
        else:
            missing.append(i)
    if missing:
        abs_t, abs_q, _ = absolute_transforms(
            skeleton, skeleton.translation,
            local_rotations(skeleton, np.stack([poses[i] for i in missing])))
        abs_t.flags.writeable = False
        abs_q.flags.writeable = False
        for row, i in enumerate(missing):
            out[i] = (abs_t[row], abs_q[row])
            _keep_forward(keys[i], skeleton, abs_t[row], abs_q[row])
    return out


def clear_placement(sites, skeleton, pose: np.ndarray, hand: str, target: np.ndarray, solve,
                    contact: str | None = None, steps: int = 6,
                    lower: bool = True) -> np.ndarray:
    """Move a placed hand out of the body (``pose`` is updated in place, ``target`` moved).

    ``solve(target, turn=None) -> rotations`` re-solves the arm (``{bone: q}``) for a new
    target, with the asked palm and finger directions turned by the rotation ``turn``
    (``w x y z``) when given.

    Without a ``contact`` the hand ends at least :data:`CLEARANCE` from the body. With one,
    the touching part stays on the surface and the rest of the hand comes out of the body:
    first lifted along the normal (by at most :data:`CONTACT_LIFT`), then tilted about the
    touching part, away from the body, by at most :data:`CONTACT_TILT`: the way a signer's
    hand meets a chin or a cheek at an angle rather than through it; then, with ``lower``,
    the lift is lowered where it left the part too far off the skin (:func:`_lower`).
    Returns the final target.
    """
    if getattr(sites, "surface", None) is None or not getattr(sites, "parts", None):
        return target
    target = np.asarray(target, dtype=np.float64)
    start = target.copy()
    skip = ()
    want = CLEARANCE
    if contact is not None:
        # the touching part itself is the point on the surface; the skin around it must
        # not sink into the body either (a thumb lying on the chest), so it is not spared
        skip = _touching(contact)
        want = -CONTACT_PRESS
    turn = None
    tilted = 0.0
    for _ in range(steps):
        abs_t, abs_q = _forward(skeleton, pose)
        gap, normal, point = body_gap(sites, skeleton, abs_t, abs_q, hand, skip)
        if normal is None or gap >= want - 1e-4:
            break
        step = target + (want - gap + 0.001) * normal
        if contact is not None:
            lift = step - start
            size = float(np.linalg.norm(lift))
            if size > CONTACT_LIFT:
                step = start + lift * (CONTACT_LIFT / size)
            if np.allclose(step, target, atol=1e-6):
                # lifted as far as a contact may be: turn the hand about the touching part
                arm = point - target
                axis = np.cross(arm, normal)
                length = float(np.linalg.norm(arm))
                if np.linalg.norm(axis) < 1e-9 or tilted >= CONTACT_TILT - 1e-6:
                    break
                angle = min(math.atan2(-gap + 0.002, length), CONTACT_TILT - tilted)
                tilted += angle
                q = rotation.from_axis_angle(axis / np.linalg.norm(axis), np.float64(angle))
                turn = q if turn is None else rotation.multiply(q, turn)
        target = step
        for bone, q in solve(target, turn).items():
            pose[skeleton.index(bone)] = q
    if contact is not None:
        # a turn the arm cannot follow moves the touching part off its target rather than
        # the hand about it: with the girdle drawn back, HLEDAT's fist at the eye took a
        # turn whose solve missed by 5 cm and ended 3.65 cm off. Where the search (and the
        # lowering after it) leaves the part more than _PART_SLIDE from where it was, the
        # hand without the search is tried too, and the search is kept only where it ends
        # nearer the two bars, their excesses summed (_bar_excess): undone outright, MENSTRUACE's K (the thumb 1.26 cm
        # off the neck after the search, the rest of the hand 0.28 cm in) kept its thumb
        # 0.78 cm off with the rest 1.40 cm in the neck (test_contact's bar 0.5 cm). The
        # whole search is judged, not each turn (BRITSKÝ's first turn moves the thumb
        # 1.1 cm, the second brings it back with the heel out of the chin).
        unsearched, unturned = pose.copy(), turn
        was = _part_point(sites, skeleton, pose, hand, contact)
        turn = _search_turn(sites, skeleton, pose, hand, target, solve, skip, want, turn)
        searched = not np.array_equal(pose, unsearched)
        other_target = target
        if lower:
            target = _lower(sites, skeleton, pose, hand, start, target, solve, contact, skip,
                            want, turn)
        if searched and np.linalg.norm(
                _part_point(sites, skeleton, pose, hand, contact) - was) > _PART_SLIDE:
            if lower:
                other_target = _lower(sites, skeleton, unsearched, hand, start, other_target,
                                      solve, contact, skip, want, unturned)
            if _bar_excess(sites, skeleton, unsearched, hand, contact) <= \
                    _bar_excess(sites, skeleton, pose, hand, contact) + 1e-4:
                pose[...] = unsearched
                target = other_target
    return target


#: A touching part farther than this (metres, the bar's 1 cm) off the skin after the lift
#: and the turns has its lift lowered (:func:`_lower`): a hand whose thumb or thenar sat 1 cm
#: in was lifted the whole :data:`CONTACT_LIFT` and its thumb hung 1.0-1.1 cm off the neck
#: (MODŘINA, MENSTRUACE). Not nearer: a lowered key changes the way to the next, and
#: ÚŘAD's fist on the other shoulder, 0.98 and 0.92 cm off, lowered, went 1.68 cm in the
#: body between its keys in PUD sentence 17 (0.41 cm with the whole lift).
LOWER_ABOVE = 0.01
#: How near (metres) :func:`_lower` brings the part, where the rest of the hand lets it.
LOWER_TO = 0.007
#: How far (metres) :func:`_lower` lets the rest of a touching hand sink that was less deep
#: with the whole lift: the skin beside a thumb on the neck meets the neck too (MENSTRUACE's
#: K, 0.09 cm in with the whole lift, went in a little at every lowering), and the bar on
#: the sentences is 0.5 cm.
REST_SINK = 0.003
#: How far (metres) beyond the lift :func:`_lower` lets a touching part move.
_PART_SLIDE = 0.005
#: The fractions of the lift :func:`_lower` tries, the least lowered first.
_LOWER_FRACTIONS = (0.75, 0.5, 0.25, 0.0)


def _part_point(sites, skeleton, pose, hand, contact) -> np.ndarray:
    """``(3,)`` the ``contact`` part of ``hand`` in ``pose`` (model space)."""
    from .contact import part_in_hand

    abs_t, abs_q = _forward(skeleton, pose)
    point, _ = part_in_hand(sites.parts, contact, skeleton, abs_t, abs_q, hand)
    w = skeleton.index(f"{hand}Zapesti")
    return abs_t[w] + rotation.rotate(abs_q[w], point)


def _skin_side(sites, skeleton, pose, hand, contact) -> float:
    """Signed distance (metres, negative inside) of the ``contact`` part of ``hand`` from
    the body's surface in ``pose``."""
    point = _part_point(sites, skeleton, pose, hand, contact)
    return float(sites.surface.signed_distance(point[None], skeleton,
                                               *_forward(skeleton, pose))[0])


#: The skin within this of the touching part (metres) is the part's, not the rest of the
#: hand's (the measurement's part: within 1 cm of its point).
_PART_RADIUS = 0.01


def _rest_gap(sites, skeleton, pose, hand, contact) -> float:
    """The smallest signed distance (metres, negative inside) from the body of ``hand``'s
    skin, every vertex of it (:attr:`~signtrans.character.sites.SiteTable.hands_dense`, the
    sample where there is none), less the skin within :data:`_PART_RADIUS` of the
    ``contact`` part: how deep the rest of a touching hand is."""
    skin = getattr(sites, "hands_dense", {}).get(hand) or sites.hands.get(hand)
    if skin is None:
        return np.inf
    abs_t, abs_q = _forward(skeleton, pose)
    pts = skin.skinned(skeleton, abs_t, abs_q)
    point = _part_point(sites, skeleton, pose, hand, contact)
    pts = pts[np.linalg.norm(pts - point, axis=1) > _PART_RADIUS]
    if not len(pts):
        return np.inf
    return float(sites.surface.signed_distance(pts, skeleton, abs_t, abs_q).min())


def _bar_excess(sites, skeleton, pose, hand, contact) -> float:
    """How far (metres) a touching ``hand`` in ``pose`` is beyond the two bars a touch is held
    to, summed: its ``contact`` part more than :data:`LOWER_ABOVE` off the skin, and the rest
    of the hand (:func:`_rest_gap`) more than the penetration bar's 5 mm in the body."""
    off = _skin_side(sites, skeleton, pose, hand, contact)
    rest = _rest_gap(sites, skeleton, pose, hand, contact)
    return max(off - LOWER_ABOVE, 0.0) + max(-rest - _REST_BAR, 0.0)


#: How deep (metres) the rest of a touching hand may be in the body: the penetration bar.
_REST_BAR = 0.005


def _lower(sites, skeleton, pose, hand, start, target, solve, contact, skip, want, turn):
    """The lift of a touch (from ``start`` to ``target``) lowered where its part hangs more
    than :data:`LOWER_ABOVE` off the skin: to the least lowered of :data:`_LOWER_FRACTIONS`
    that brings the part within :data:`LOWER_TO`, each at the turn (of :func:`_turns_about`) that has the
    rest of the hand farthest out,
    kept only where the part comes nearer the skin, no more than :data:`CONTACT_PRESS` into
    it and no farther from where it was than the lift and :data:`_PART_SLIDE`, and the rest
    of the hand (every vertex, :func:`_rest_gap`) is no deeper in the body than with the
    whole lift, or than :data:`REST_SINK`. ``pose`` is updated in place; the final target is
    returned.

    An earlier lowering, judged by the hand's skin sample at one turn after keeping the
    states whose part stayed on the skin, left the rest deeper on the skinned mesh
    (MENSTRUACE's K at the neck 0.1 -> 1.4 cm in, MODŘINA's 1.5 -> 2.0 cm): here the hand
    as the lift and the turns left it is the one to beat, on every vertex of its skin (the
    sample missed 2 mm of MODŘINA's), and each lowered hand is turned again about the part
    (MENSTRUACE's thumb 1.005 -> 0.55 cm off, the rest 0.09 -> 0.28 cm in)."""
    lift = target - start
    if not np.linalg.norm(lift) > 1e-6:
        return target
    off = _skin_side(sites, skeleton, pose, hand, contact)
    if off <= LOWER_ABOVE:
        return target
    rest = _rest_gap(sites, skeleton, pose, hand, contact)
    floor = min(off, -CONTACT_PRESS)
    was = _part_point(sites, skeleton, pose, hand, contact)
    best = None
    for fraction in _LOWER_FRACTIONS:
        step = start + fraction * lift
        found = None
        for q in _turns_about(turn):
            trial = pose.copy()
            for bone, r in solve(step, q).items():
                trial[skeleton.index(bone)] = r
            # a turn the arm cannot follow moves the part rather than the hand about it
            # (re-turned by _search_turn at a quarter of the lift, MODŘINA's thumb went 9 cm
            # from where it was; ENERGIE's fist 15 cm off the other shoulder): the part may
            # come down by the lift, not slide away
            if np.linalg.norm(_part_point(sites, skeleton, trial, hand, contact) - was) > \
                    _PART_SLIDE + np.linalg.norm(lift):
                continue
            part = _skin_side(sites, skeleton, trial, hand, contact)
            if part < floor - 1e-6 or part >= off:
                continue
            gap = _rest_gap(sites, skeleton, trial, hand, contact)
            if found is None or gap > found[0]:
                found = (gap, part, step, trial)
        if found is None or found[0] < min(rest, -REST_SINK) - 1e-4:
            continue
        best = found[2:]
        if found[1] <= LOWER_TO:
            break
    if best is None:
        return target
    pose[...] = best[1]
    return best[0]


def _turns_about(turn):
    """``turn`` and each of :data:`_SEARCH_ANGLES`' turns about the model's axes after it."""
    yield turn
    for axis in np.eye(3):
        for angle in _SEARCH_ANGLES:
            q = rotation.from_axis_angle(axis, np.float64(angle))
            yield q if turn is None else rotation.multiply(q, turn)


#: The turns :func:`_search_turn` tries about each axis (radians).
_SEARCH_ANGLES = tuple(math.radians(a) for a in (-70.0, -35.0, 35.0, 70.0))


def _search_turn(sites, skeleton, pose, hand, target, solve, skip, want, turn):
    """The turn a touching hand ends with (``turn`` where it is out of the body or nothing
    is better). A touching hand still in the body after the lift and the tilt: ``pose`` (in place)
    re-solved with the hand turned about its touching point by the one of a few turns (about
    the model's axes, :data:`_SEARCH_ANGLES`) that has the rest of the hand deepest out of
    the body, twice over, where that is better than what it has.

    The tilt turns the hand toward the normal at its deepest point; where the wrist's limits
    do not let the arm follow that turn the hand stays in (BRITSKÝ's thumb on the chin, the
    heel of the hand 2.2 cm under it after a 40° tilt), while another turn, toward a side
    the arm can follow, takes it out.

    A search that moves the touching part is undone by the caller (:func:`clear_placement`)
    where the hand without it, after the lowering, is no farther beyond the bars."""
    from .contact import elbow_raised

    gap = body_gap(sites, skeleton, *_forward(skeleton, pose), hand, skip)[0]
    for _ in range(2):
        if gap >= want - 1e-4:
            return turn
        best = None
        # a turn that raises the elbow above the shoulder (the hand below the head) is not
        # taken where the hand had it down: SYN's edge on the forehead took a turn that
        # pointed the fingers back at the face, the elbow 1.95 cm above the shoulder
        low = not elbow_raised(skeleton, pose[None], hand)[0]
        for axis in np.eye(3):
            for angle in _SEARCH_ANGLES:
                q = rotation.from_axis_angle(axis, np.float64(angle))
                q = q if turn is None else rotation.multiply(q, turn)
                trial = pose.copy()
                for bone, r in solve(target, q).items():
                    trial[skeleton.index(bone)] = r
                if low and elbow_raised(skeleton, trial[None], hand)[0]:
                    continue
                g = body_gap(sites, skeleton, *_forward(skeleton, trial), hand, skip)[0]
                if best is None or g > best[0]:
                    best = (g, q, trial)
        if best is None or best[0] <= gap + 1e-4:
            return turn
        gap, turn, trial = best
        pose[...] = trial
    return turn


def turned(direction, turn):
    """``direction`` ``(3,)`` (or ``None``) turned by the rotation ``turn`` (or not)."""
    if direction is None or turn is None:
        return direction
    return rotation.rotate(turn, np.asarray(direction, dtype=np.float64))


def separate_hands(sites, skeleton, pose: np.ndarray, solve_hand) -> None:
    """Move the two hands of ``pose`` apart (in place) until they are :data:`HANDS_GAP`
    apart, each by half: for a sign whose hands are placed near each other without
    touching (they may only meet where a sign puts them together, with a contact).
    ``solve_hand(hand, target) -> rotations`` places a hand's palm centre at ``target``."""
    if not getattr(sites, "parts", None):
        return
    # how clear of the body each hand is before it is moved: a move apart along a curved
    # chest (and the wrist's own rotation kept by the solve, which turns the hand as the
    # forearm moves) brought the thumbs of hands placed 1.5 cm clear back to 0.3-0.8 cm from
    # it, OBYVATEL's inside it (issue 15: non-contact keys stay 1 cm clear); each hand is
    # then taken back out to where it was, or to CLEARANCE, whichever is nearer the body,
    # so that a touching hand the move took along is not lifted off its touch
    keep = None
    for _ in range(4):
        abs_t, abs_q = _forward(skeleton, pose)
        if _hands_apart(sites, skeleton, abs_t, abs_q):
            return
        gap, direction = hands_gap(sites, skeleton, abs_t, abs_q)
        if direction is None or gap >= HANDS_GAP - 1e-4:
            return
        if keep is None:  # measured only for hands that are moved (most are apart)
            keep = {h: min(CLEARANCE, body_gap(sites, skeleton, abs_t, abs_q, h)[0])
                    for h in ("P", "L")}
        # apart along the line between the palms (the nearest points of two interlocked
        # fists point any way), side to side and up and down, not toward the body or away
        # from it (the placement has just cleared the body)
        direction = _between_palms(skeleton, abs_t, abs_q, direction)
        flat = np.array([direction[0], 0.0, direction[2]])
        if np.linalg.norm(flat) < 1e-6:
            flat = np.array([-1.0, 0.0, 0.0])
        flat /= np.linalg.norm(flat)
        for hand, away in (("P", flat), ("L", -flat)):
            here = _palm_point(skeleton, abs_t, abs_q, hand)
            for bone, q in solve_hand(hand, here + 0.5 * (HANDS_GAP - gap + 0.002) * away
                                      ).items():
                pose[skeleton.index(bone)] = q
        for hand in ("P", "L"):
            _keep_clear(sites, skeleton, pose, hand, keep[hand], solve_hand)


#: Two hands a recorded pose puts into each other are moved out until their skin samples
#: are this far apart (metres): the samples lie a few millimetres apart on the skin, so
#: hands whose samples just touch can still be 0.3-0.6 cm in each other on the skinned
#: mesh (the two-handed H and D, measured by ``contact.SkinProbe``). At 6 mm the letters' keys
#: are 0.1-0.8 cm apart on the mesh (they still touch, within 1 cm) and the way between them
#: stays within 0.5 cm of each other (at 2 mm E went 0.71 cm in, at 4 mm Ř 0.55).
HANDS_TOUCH = 0.006


def unpress_hands(sites, skeleton, pose: np.ndarray, steps: int = 12) -> None:
    """Move the two hands of ``pose`` (in place) out of each other until they are
    :data:`HANDS_TOUCH` apart (to within a millimetre), so that they touch where the pose
    puts them together: for a recorded pose (the two-handed letters), whose hands may meet
    but not pass into each other (issue 15). Hands not in each other are left as they are.

    Each arm is turned as a whole about its shoulder joint, by half the way each, apart
    along the line between the palms: the recording's elbow, forearm, wrist and fingers are
    kept (an IK solve would choose its own elbow), and a centimetre at the hand is about a
    degree at the shoulder. The way is searched for (``steps`` looks at most), not taken
    from the depth: the depth is measured along the entered hand's normal, and moved by it
    along the palms' line the two-handed N's hands ended 2.1 cm apart, M's 1.1 cm, no
    longer touching."""
    if not getattr(sites, "parts", None):
        return
    abs_t, abs_q = _forward(skeleton, pose)
    if _hands_apart(sites, skeleton, abs_t, abs_q):
        return
    gap, direction = _hands_gap_dense(sites, skeleton, abs_t, abs_q)
    if direction is None or gap >= 0.0:
        return
    # the normals of fingers in the other hand point any way (W's turned at every look and
    # the hands stayed 0.7 cm in each other), and a way out that differs from key to key
    # made the spline between the letter's keys swing back in (E 0.63 cm)
    direction = _between_palms(skeleton, abs_t, abs_q, direction)
    start = np.array(pose, copy=True)

    def apart_by(way: float) -> float:
        pose[:] = start
        for hand, away in (("P", direction), ("L", -direction)):
            _turn_arm_by(skeleton, pose, abs_t, abs_q, hand, 0.5 * way * away)
        return _hands_gap_dense(sites, skeleton, *_forward(skeleton, pose))[0]

    # the least way that gets the hands HANDS_TOUCH apart: widened until it does, then halved
    low, high = 0.0, HANDS_TOUCH - gap + 0.0005
    found = apart_by(high)
    looks = 1
    while found < HANDS_TOUCH - 1e-4 and looks < steps:
        low, high = high, 1.5 * high
        found = apart_by(high)
        looks += 1
    while found > HANDS_TOUCH + 0.001 and looks < steps:
        middle = 0.5 * (low + high)
        found_middle = apart_by(middle)
        looks += 1
        if found_middle >= HANDS_TOUCH - 1e-4:
            high, found = middle, found_middle
        else:
            low = middle
    apart_by(high)


def _hands_gap_dense(sites, skeleton, abs_t, abs_q) -> tuple[float, np.ndarray | None]:
    """:func:`hands_gap`, with the depth of hands in each other measured on every skin
    vertex of the hands (``sites.hands_dense``) where the sites have them: the sample's
    points lie 5 mm apart, and between them the two-handed N's fingers were 1.37 cm in the
    other hand while the sample read the hands 1.09 cm apart."""
    dense = getattr(sites, "hands_dense", None) or {}
    if "P" in dense and "L" in dense:
        depth, direction = _hands_depth(dense["P"].posed(skeleton, abs_t, abs_q),
                                        dense["L"].posed(skeleton, abs_t, abs_q))
        if depth > 0.0:
            return -depth, direction
    return hands_gap(sites, skeleton, abs_t, abs_q)


def _turn_arm_by(skeleton, pose: np.ndarray, abs_t, abs_q, hand: str,
                 move: np.ndarray) -> None:
    """Turn ``hand``'s upper arm (``pose`` in place) about its shoulder joint so that the
    palm centre moves by ``move`` ``(3,)`` (metres; its part across the arm: a turn cannot
    lengthen the arm), every joint below it as it was."""
    bone = f"{hand}Paze"
    if bone not in skeleton.names:
        return
    i = skeleton.index(bone)
    arm = _palm_point(skeleton, abs_t, abs_q, hand) - abs_t[i]
    reach = float(np.linalg.norm(arm))
    axis = np.cross(arm, move)
    size = float(np.linalg.norm(axis))
    if reach < 1e-6 or size < 1e-12:
        return
    world = rotation.from_axis_angle(axis / size, size / (reach * reach))
    # the turn is in model space; the key's rotation is in the bone's rest frame, whose
    # model-space orientation is the bone's absolute rotation without the key's own
    frame = rotation.multiply(abs_q[i], rotation.conjugate(pose[i]))
    local = rotation.multiply(rotation.multiply(rotation.conjugate(frame), world), frame)
    pose[i] = rotation.normalize(rotation.multiply(local, pose[i]))


def _keep_clear(sites, skeleton, pose: np.ndarray, hand: str, want: float, solve_hand,
                steps: int = 6) -> None:
    """Move ``hand``'s palm centre out along the body's normal (``pose`` in place) until its
    points (:func:`body_gap`) are ``want`` (metres) clear of the body, as
    :func:`clear_placement` does for a placement without a contact."""
    for _ in range(steps):
        abs_t, abs_q = _forward(skeleton, pose)
        gap, normal, _ = body_gap(sites, skeleton, abs_t, abs_q, hand)
        if normal is None or gap >= want - 1e-4:
            return
        target = _palm_point(skeleton, abs_t, abs_q, hand) + (want - gap + 0.001) * normal
        for bone, q in solve_hand(hand, target).items():
            pose[skeleton.index(bone)] = q


def _palm_point(skeleton, abs_t, abs_q, hand: str) -> np.ndarray:
    """``(3,)`` the palm centre of ``hand`` (its wrist without one) in the posed
    skeleton."""
    from .ik import palm_centre

    w = skeleton.index(f"{hand}Zapesti")
    c = palm_centre(skeleton, hand)
    return abs_t[w] + (rotation.rotate(abs_q[w], c) if c is not None else 0.0)


def _between_palms(skeleton, abs_t, abs_q, fallback: np.ndarray) -> np.ndarray:
    """The unit direction from the left palm's centre to the right's (``fallback`` where
    they coincide): the way apart for two hands in each other, where the nearest points of
    two interlocked fists, and the normals there, point any way."""
    between = _palm_point(skeleton, abs_t, abs_q, "P") - _palm_point(skeleton, abs_t, abs_q,
                                                                      "L")
    size = float(np.linalg.norm(between))
    return between / size if size > 1e-6 else fallback


def route_point(sites, skeleton, pose: np.ndarray, hand: str, target: np.ndarray, solve,
                steps: int = 4) -> np.ndarray:
    """A via key's target for ``hand`` moved out of the body (to :data:`CLEARANCE`) and out
    of the other hand (to :data:`HANDS_GAP`); ``pose`` is updated in place, as in
    :func:`clear_placement`. Returns the final target."""
    target = clear_placement(sites, skeleton, pose, hand, target, solve, steps=steps)
    if not getattr(sites, "parts", None):
        return target
    for _ in range(steps):
        abs_t, abs_q = _forward(skeleton, pose)
        if _hands_apart(sites, skeleton, abs_t, abs_q):
            break
        gap, direction = hands_gap(sites, skeleton, abs_t, abs_q)
        if direction is None or gap >= HANDS_GAP - 1e-4:
            break
        if gap < 0.0:
            direction = _between_palms(skeleton, abs_t, abs_q, direction)
        away = direction if hand == "P" else -direction
        target = target + 0.5 * (HANDS_GAP - gap + 0.002) * away
        for bone, q in solve(target, None).items():
            pose[skeleton.index(bone)] = q
    return target


def _hands_in(sites, skeleton, abs_t, abs_q) -> tuple[list[str], bool]:
    """``(hands in the body, whether the hands are in each other)`` in the pose."""
    hit = []
    for hand in ("P", "L"):
        try:
            gap, _, _ = body_gap(sites, skeleton, abs_t, abs_q, hand)
        except KeyError:
            continue
        if gap < 0.0:
            hit.append(hand)
    return hit, _hands_gap_or_apart(sites, skeleton, abs_t, abs_q) < 0.0


def needs_via(sites, skeleton, start: np.ndarray, end: np.ndarray):
    """The halfway pose ``(n, 4)`` of a transition from ``start`` to ``end`` (joint-space
    slerp) with any hand that is in the body or in the other hand routed out of it
    (:func:`route_point`), or ``None`` when no hand is."""
    if getattr(sites, "surface", None) is None or not getattr(sites, "parts", None):
        return None
    via = rotation.slerp(start, end, 0.5)
    hit, in_each_other = _hands_in(sites, skeleton, *_forward(skeleton, via))
    if in_each_other:
        hit = sorted(set(hit) | {"P", "L"})
    if not hit:
        return None
    return _routed(sites, skeleton, via, hit)


def settled(sites, skeleton, pose: np.ndarray) -> np.ndarray | None:
    """``pose`` ``(n, 4)`` (a copy) with each hand that is in the body or in the other hand
    routed out of it (:func:`route_point`, the hand turned as in ``pose``), or ``None`` when
    neither is (or without a body surface).

    For a pause's settle key: the hands drift part of the way toward the ready pose in joint
    space, and from a touch that drift can go straight into the body (ŽENA's palm on the
    ear drifted 2.4 cm into the head by the pause's key, and 4 cm on the way there)."""
    if getattr(sites, "surface", None) is None or not getattr(sites, "parts", None):
        return None
    hit, in_each_other = _hands_in(sites, skeleton, *_forward(skeleton, pose))
    if in_each_other:
        hit = ["P", "L"]
    if not hit:
        return None
    return _routed(sites, skeleton, np.array(pose, dtype=np.float64), hit, turned_as_via=True)


#: Where along the way between two keys (fractions) :func:`segment_via` looks for a hand
#: in the body or in the other hand.
_SEGMENT_PROBES = (0.2, 0.35, 0.5, 0.65, 0.8)
#: Wrists farther apart than this (metres) have hands that cannot be in each other.
_WRISTS_APART = 0.45


def segment_via(sites, skeleton, start: np.ndarray, end: np.ndarray,
                within: tuple[float, float] = (0.0, 1.0)
                ) -> tuple[float, np.ndarray] | None:
    """``(fraction, pose (n, 4))``: where on the joint-space way from ``start`` to ``end``
    (two keys, ``(n, 4)``) a hand is deepest in the body or in the other hand (of
    :data:`_SEGMENT_PROBES` within the fractions ``within``), with the hands that are in
    routed out (:func:`route_point`, turned as there); ``None`` where the way is clear there
    (or without a body surface).

    ``within``: where a key may go (the timeline keeps keys apart): the deepest probe can be
    too near a key while the hand is in the body at the next one too (leaving ŽENA's ear
    after a pause, 2.3 cm through the cheek a tenth of the way on, 1.6 cm a fifth).

    The keys of a move are each checked, but the way between two of them is not: from
    ŽENA's ear to the transition's halfway key the hand swept 2 cm through the cheek, both
    keys clear of the head."""
    if getattr(sites, "surface", None) is None or not getattr(sites, "parts", None):
        return None
    probes = [f for f in _SEGMENT_PROBES if within[0] <= f <= within[1]]
    if not probes:
        return None
    poses = np.stack([rotation.slerp(start, end, f) for f in probes])
    posed = _forward_all(skeleton, list(poses))
    gaps = {}
    for hand in ("P", "L"):
        if f"{hand}Zapesti" in skeleton.names:
            # a hand beyond the surface's reach has no surface point: its gap is inf
            # (body_gaps would find the same), so only the probes near the body are skinned
            near = np.array([not _far_from_body(sites, skeleton, abs_t, abs_q, hand)
                             for abs_t, abs_q in posed])
            gaps[hand] = np.full(len(poses), np.inf)
            if near.any():
                at = np.nonzero(near)[0]
                gaps[hand][near] = body_gaps(
                    sites, skeleton, poses[near], hand,
                    posed=(np.stack([posed[i][0] for i in at]), np.stack([posed[i][1] for i in at])))
    worst = np.min(np.stack(list(gaps.values())), axis=0) if gaps else np.full(len(poses),
                                                                               np.inf)
    between = np.full(len(poses), np.inf)
    if len(gaps) == 2:
        wp, wl = skeleton.index("PZapesti"), skeleton.index("LZapesti")
        for i, (abs_t, abs_q) in enumerate(posed):
            if np.linalg.norm(abs_t[wp] - abs_t[wl]) < _WRISTS_APART:
                # only compared with 0: hands certainly apart count as clear
                between[i] = _hands_gap_or_apart(sites, skeleton, abs_t, abs_q)
    depth = np.minimum(worst, between)
    i = int(np.argmin(depth))
    if depth[i] >= 0.0:
        return None
    hit = [h for h, g in gaps.items() if g[i] < 0.0]
    if between[i] < 0.0:
        hit = ["P", "L"]
    return probes[i], _routed(sites, skeleton, poses[i].copy(), hit, turned_as_via=True)


#: Where along a movement (fractions) :func:`hands_via` looks for the hands in each other.
_HANDS_PROBES = (0.25, 0.375, 0.5, 0.625, 0.75)


def hands_via(sites, skeleton, start: np.ndarray, end: np.ndarray
              ) -> tuple[float, np.ndarray] | None:
    """``(fraction, pose (n, 4))``: for a sign's movement between two keys at which the
    hands are apart, the joint-space pose where the hands are deepest in each other (of
    :data:`_HANDS_PROBES`), with both hands routed out of each other (:func:`route_point`);
    ``None`` where the hands stay apart.

    Keys at which the hands touch or hold each other (in each other, or less than
    :data:`HANDS_TOUCH` and a millimetre apart) are left alone: the sign means that,
    and the way between such keys is the sign's own. Between keys that have the hands apart
    they pass through each other only by accident of the joint-space path (REPUBLIKA's
    hands, 3.5 and 8.3 cm apart at its keys, passed 0.7 cm into each other between them)."""
    if getattr(sites, "surface", None) is None or not getattr(sites, "parts", None):
        return None
    # the two keys and the probes between them posed in one batched forward pass
    posed = _forward_all(skeleton, [start, end] + [rotation.slerp(start, end, f)
                                                   for f in _HANDS_PROBES])
    for abs_t, abs_q in posed[:2]:
        # touching: in each other, or as near as :func:`unpress_hands` leaves recorded
        # hands that were (a via 2 cm apart between two touching keys of the two-handed R
        # swung its hands back into each other, 0.7 cm, on the way to the next)
        if _hands_gap_or_apart(sites, skeleton, abs_t, abs_q) < HANDS_TOUCH + 0.001:
            return None
    gaps = [(_hands_gap_or_apart(sites, skeleton, abs_t, abs_q), f)
            for (abs_t, abs_q), f in zip(posed[2:], _HANDS_PROBES, strict=True)]
    gap, fraction = min(gaps)
    if gap >= 0.0:
        return None
    via = rotation.slerp(start, end, fraction)
    return fraction, _routed(sites, skeleton, via, ["P", "L"], turned_as_via=True)


def _hands_gap_or_apart(sites, skeleton, abs_t, abs_q) -> float:
    """:func:`hands_gap`'s gap, or ``inf`` where the hands are certainly apart
    (:func:`_hands_apart`): a gap that is only compared with 0."""
    if _hands_apart(sites, skeleton, abs_t, abs_q):
        return np.inf
    return hands_gap(sites, skeleton, abs_t, abs_q)[0]


def near_via(sites, skeleton, start: np.ndarray, end: np.ndarray,
             hands) -> np.ndarray | None:
    """The halfway pose ``(n, 4)`` of a sign's movement between two keys that place
    ``hands`` near the body without touching it (ZIMA's fists shaking in front of the chest),
    each hand routed out of the body and the other hand (:func:`route_point`), or ``None``
    without a body surface.

    The keys are clear of the body, and so is the joint-space path between them; the spline
    through them is not: arriving with the transition's speed toward the chest it overshoots
    the first key 1.5 cm into it. A key in the middle, clear of the body, holds it out.
    """
    if getattr(sites, "surface", None) is None or not getattr(sites, "parts", None) \
            or not hands:
        return None
    return _routed(sites, skeleton, rotation.slerp(start, end, 0.5), sorted(set(hands)),
                   turned_as_via=True)


def _routed(sites, skeleton, via: np.ndarray, hands, turned_as_via: bool = False
            ) -> np.ndarray:
    """``via`` (updated in place) with each of ``hands`` routed out (:func:`route_point`);
    with ``turned_as_via`` each hand keeps the turn it has in ``via``, else the arm's
    natural one."""
    from .ik import palm_centre

    abs_t, abs_q = _forward(skeleton, via)
    for hand in hands:
        w = skeleton.index(f"{hand}Zapesti")
        point = palm_centre(skeleton, hand)
        target = abs_t[w] + (rotation.rotate(abs_q[w], point) if point is not None else 0.0)
        # in a sign's movement, the hand turned as halfway between the keys: re-solved with
        # the IK's own forearm twist, HLAVA's via swung the forearm 60° out of the keys'
        # pronation and back in 0.17 s (and the elbow past its limit and off its hinge
        # between the keys). A transition's via keeps the natural turn: its two ends are
        # different signs, and the halfway turn of two fists crossed them after ZIMA
        palm = rotation.rotate(abs_q[w], np.array([0.0, 0.0, 1.0])) if turned_as_via else None
        fingers = rotation.rotate(abs_q[w], np.array([0.0, 1.0, 0.0])) if turned_as_via \
            else None

        _place_routed(sites, skeleton, via, hand, target, palm, fingers, point)
    return via


def _place_routed(sites, skeleton, via: np.ndarray, hand: str, target: np.ndarray,
                  palm, fingers, point) -> bool:
    """Put ``hand``'s ``point`` (the palm centre) of ``via`` (updated in place) at
    ``target`` with the hand turned to ``palm``/``fingers`` (``None``: the arm's natural
    turn), routed out of the body and the other hand (:func:`route_point`); ``False`` where
    the arm cannot be solved (``via`` then keeps what it had)."""
    from ..errors import ModelError
    from .ik import solve_arm

    def solve(t, turn=None):
        return solve_arm(skeleton, via, hand, t, palm=turned(palm, turn),
                         fingers=turned(fingers, turn), hand_point=point).rotations
    try:
        for bone, q in solve(target).items():
            via[skeleton.index(bone)] = q
        route_point(sites, skeleton, via, hand, target, solve)
    except ModelError:
        return False
    return True


def surface_via(sites, skeleton, start: np.ndarray, end: np.ndarray,
                contacts, fraction: float = 0.5) -> np.ndarray | None:
    """The halfway pose ``(n, 4)`` of a sign's movement between two keys that touch the
    body, with each touching part kept on the skin, or ``None`` (no body surface).

    ``contacts``: ``(hand, part)`` pairs, the hands whose part touches at both keys
    (``start`` and ``end``, ``(n, 4)``). Between two points of a convex surface (a brush
    down the chest) the spline through the keys alone cuts a chord under the skin; this via
    puts the part where the joint-space halfway pose has it, moved onto the surface (its
    nearest vertex's tangent plane), with the hand turned as halfway, and then keeps the rest
    of the hand out (:func:`clear_placement`, as at the keys).
    """
    from .contact import needs_tilt, part_in_hand, tilt_to_touch
    from .ik import solve_arm

    surface = getattr(sites, "surface", None)
    parts = getattr(sites, "parts", None)
    if surface is None or not parts or not contacts:
        return None
    via = rotation.slerp(start, end, fraction)
    for hand, part in contacts:
        abs_t, abs_q = _forward(skeleton, via)
        w = skeleton.index(f"{hand}Zapesti")
        hand_point, _ = part_in_hand(parts, part, skeleton, abs_t, abs_q, hand)
        point = abs_t[w] + rotation.rotate(abs_q[w], hand_point)
        _, _, near, normal = surface.nearest(point, skeleton, abs_t, abs_q)
        target = point - np.dot(point - near[0], normal[0]) * normal[0]
        palm = rotation.rotate(abs_q[w], np.array([0.0, 0.0, 1.0]))
        fingers = rotation.rotate(abs_q[w], np.array([0.0, 1.0, 0.0]))
        solution = solve_arm(skeleton, via, hand, target, palm=palm, fingers=fingers,
                             hand_point=hand_point)
        if needs_tilt(sites, skeleton, via, hand, target, part, solution):
            palm, fingers = tilt_to_touch(skeleton, via, hand, target, hand_point, normal[0],
                                          palm, fingers, solution, sites, part)
            solution = solve_arm(skeleton, via, hand, target, palm=palm, fingers=fingers,
                                 hand_point=hand_point)
        for bone, q in solution.rotations.items():
            via[skeleton.index(bone)] = q

        def solve(t, turn=None, hand=hand, palm=palm, fingers=fingers, hand_point=hand_point):
            return solve_arm(skeleton, via, hand, t, palm=turned(palm, turn),
                             fingers=turned(fingers, turn), hand_point=hand_point).rotations
        # a brush's via keeps the whole lift: lowered, PREZIDENT's fist brushing across the
        # forehead went 1.06 cm in between its keys (PUD sentence 13; 0.85 cm with the lift)
        clear_placement(sites, skeleton, via, hand, target, solve, contact=part, lower=False)
    return via



#: A hand nearer the body than this (metres) at one end of a transition touches it there:
#: the transition leaves (or arrives) along the surface's normal (:func:`lift_via`).
TOUCHING = 0.005
#: The earliest and latest fraction of a transition at which the hand is off the surface.
_LIFT_FRACTIONS = (0.15, 0.4)


def lift_fraction(lift: float, travel: float) -> float | None:
    """When, as a fraction of a transition in which the hand travels ``travel`` (metres), a
    minimum-jerk stroke has covered ``lift`` of it: where a via key that has the hand
    ``lift`` off the surface belongs (bounded by :data:`_LIFT_FRACTIONS`); ``None`` for a
    move hardly longer than the lift (it stays near the body anyway: no via)."""
    if not travel > 2.5 * lift:
        return None
    grid = np.linspace(0.0, 1.0, 201)
    covered = grid ** 3 * (10.0 - 15.0 * grid + 6.0 * grid * grid)
    tau = float(np.interp(lift / travel, covered, grid))
    return min(max(tau, _LIFT_FRACTIONS[0]), _LIFT_FRACTIONS[1])


def lift_via(sites, skeleton, start: np.ndarray, end: np.ndarray, fraction: float,
             at: np.ndarray, hands) -> np.ndarray | None:
    """The pose ``(n, 4)`` at ``fraction`` of a transition from ``start`` to ``end``
    (joint-space slerp) with each of ``hands`` that touches the body in the pose ``at`` (one
    of the two ends; within :data:`TOUCHING`) where it is in ``at``, turned as there, and
    lifted out along the body's normal to :data:`CLEARANCE` (then routed clear,
    :func:`route_point`); ``None`` when none of them touches.

    A transition into a touch (or out of one) moves the arm in joint space and carries the
    spline's speed into the key: the hand comes in at a slant and cuts under the skin just
    before the key (0.45 cm arriving at ZÍTRA's cheek, 0.9 cm leaving PRAHA's chest). A
    signer's hand comes onto the body and leaves it along the normal: this key, a little
    off the surface, holds the spline to that line."""
    from .ik import palm_centre

    if getattr(sites, "surface", None) is None or not getattr(sites, "parts", None):
        return None
    via = rotation.slerp(start, end, fraction)
    abs_t, abs_q = _forward(skeleton, at)
    lifted = False
    for hand in hands:
        try:
            gap, normal, _ = body_gap(sites, skeleton, abs_t, abs_q, hand)
        except KeyError:
            continue
        if normal is None or gap >= TOUCHING:
            continue
        w = skeleton.index(f"{hand}Zapesti")
        palm = rotation.rotate(abs_q[w], np.array([0.0, 0.0, 1.0]))
        fingers = rotation.rotate(abs_q[w], np.array([0.0, 1.0, 0.0]))
        point = palm_centre(skeleton, hand)
        target = _palm_point(skeleton, abs_t, abs_q, hand) + (CLEARANCE - gap) * normal

        if _place_routed(sites, skeleton, via, hand, target, palm, fingers, point):
            lifted = True
    return via if lifted else None
