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

Everything is numpy (a k-d tree for the nearest vertices, signtrans.spatial); no GL.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import rotation

__all__ = ["CONTACT_PARTS", "FINGER_TIPS", "part_in_hand", "contact_target", "contact_touch",
           "needs_tilt", "tilt_to_touch", "elbow_raised", "SkinProbe", "HandDepths"]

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
                   offset: np.ndarray, project=None) -> np.ndarray:
    """``(3,)`` where a contacting part goes: the site moved by ``offset`` over its surface.

    The part of ``offset`` along the site's normal is dropped (a contact is *on* the
    surface); what is left slides the point along the surface. ``project(point) -> (3,)``,
    if given, puts the slid point back onto the body's surface
    (:meth:`signtrans.character.sites.BodySurface.project`), so that a brush across a curved
    forehead follows the curve instead of the tangent plane (5 cm across the forehead
    leaves the plane 1.8 cm away from the skin).
    """
    site_point = np.asarray(site_point, dtype=np.float64)
    offset = np.asarray(offset, dtype=np.float64)
    if site_normal is None:
        return site_point + offset
    n = np.asarray(site_normal, dtype=np.float64)
    n = n / np.linalg.norm(n)
    slide = offset - np.dot(offset, n) * n
    point = site_point + slide
    if project is not None and np.dot(slide, slide) > 1e-10:
        point = project(point)
    return point


# ------------------------------------------------------------------------------ measuring

_HAND_MATERIALS = ("skin", "nail")
#: Nearest vertices of the other hand whose normals decide a point's side.
_K = 3
#: Hands farther apart than this (metres) are simply apart.
_HANDS_REACH = 0.05
#: No vertex of a hand is farther than this from its wrist joint (metres; the avatar's
#: hand is 19 cm from the wrist to the middle fingertip).
_HAND_SPAN = 0.22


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
            minus the clearance, ``-inf`` or ``-REACH`` when far).
        hands: ``(frames,) float64`` the deepest vertex of either hand inside the other.
    """

    body: np.ndarray
    hands: np.ndarray


class SkinProbe:
    """Distances between the CPU-skinned hands and the body of an avatar (see the module
    docstring). ``model``: a :class:`~signtrans.character.model.CoreModel`."""

    def __init__(self, model) -> None:
        from ..character.sites import BodySurface, _rest_influences, _rest_vertices

        self.model = model
        sk = self.skeleton = model.skeleton
        self.surface = BodySurface.from_model(model)
        pos, nrm, dom, mat = _rest_vertices(model)
        bones, weights = _rest_influences(model)
        self.hand_index: dict[str, np.ndarray] = {}
        self._hands: dict[str, _Verts] = {}
        for hand in ("P", "L"):
            own = np.array([n.startswith(hand) and (n[1:] == "Zapesti" or n[1:].startswith(
                ("Palec",) + FINGER_TIPS)) for n in dom])
            sel = np.nonzero(own & np.isin(mat, _HAND_MATERIALS))[0]
            self.hand_index[hand] = sel
            self._hands[hand] = _Verts(pos[sel], nrm[sel], bones[sel], weights[sel])
        del sk

    def _state(self, pose: np.ndarray):
        from ..character.kinematics import (
            absolute_transforms,
            local_rotations,
            skinning_transforms,
        )

        sk = self.skeleton
        abs_t, abs_q, reached = absolute_transforms(sk, sk.translation,
                                                    local_rotations(sk, pose))
        return abs_t, abs_q, skinning_transforms(sk, abs_t, abs_q, reached)

    def _transforms(self, pose: np.ndarray) -> np.ndarray:
        return self._state(pose)[2]

    def hand_vertices(self, transforms: np.ndarray, hand: str) -> tuple[np.ndarray, np.ndarray]:
        """``(..., v, 3)`` skinned positions and normals of ``hand``'s vertices for skinning
        transforms ``(..., n_bones, 3, 4)``."""
        from ..character.skinning import skin

        return skin(self._hands[hand], transforms)

    def body_distance(self, points: np.ndarray, pose: np.ndarray) -> np.ndarray:
        """``(v,)`` signed distance (metres, negative inside) of model-space points from
        the body's surface (:class:`~signtrans.character.sites.BodySurface`) in ``pose``."""
        abs_t, abs_q, _ = self._state(pose)
        return self.surface.signed_distance(points, self.skeleton, abs_t, abs_q)

    def hand_distance(self, pose: np.ndarray, hand: str) -> np.ndarray:
        """``(v,)`` signed distance of each of ``hand``'s skinned vertices from the body."""
        abs_t, abs_q, m = self._state(pose)
        p, _ = self.hand_vertices(m, hand)
        return self.surface.signed_distance(p, self.skeleton, abs_t, abs_q)

    def depths(self, poses: np.ndarray) -> HandDepths:
        """:class:`HandDepths` of a ``(frames, n_bones, 4)`` pose sequence."""
        from ..character.sites import REACH, inside_surface

        poses = np.asarray(poses, dtype=np.float64)
        body = np.zeros((len(poses), 2))
        hands = np.zeros(len(poses))
        sk = self.skeleton
        wrists = [sk.index(f"{h}Zapesti") for h in ("P", "L")]
        for f, pose in enumerate(poses):
            abs_t, abs_q, m = self._state(pose)
            # a hand whose wrist is farther from the body than the hand is long cannot be
            # in it: most frames of a sentence skip the per-vertex work
            far = self.surface.signed_distance(abs_t[wrists], sk, abs_t, abs_q,
                                               reach=_HAND_SPAN) > _HAND_SPAN
            pts = {}
            for j, hand in enumerate(("P", "L")):
                p, n = self.hand_vertices(m, hand)
                pts[hand] = (p, n)
                body[f, j] = -REACH if far[j] else -float(
                    self.surface.signed_distance(p, sk, abs_t, abs_q).min())
            if np.linalg.norm(abs_t[wrists[0]] - abs_t[wrists[1]]) > 2 * _HAND_SPAN + \
                    _HANDS_REACH:
                hands[f] = -_HANDS_REACH
                continue
            (pa, _), (pb, nb) = pts["P"], pts["L"]
            # inside the other hand: under its nearest vertices' planes, and about as far
            # from its nearest vertex as that depth (as BodySurface.signed_distance)
            d, _, side, inside = inside_surface(pa, pb, nb, _K, _HANDS_REACH)
            if inside.any():
                hands[f] = float(-side[inside].min())
            else:
                hands[f] = -min(float(d[:, 0].min()), _HANDS_REACH)
        return HandDepths(body, hands)

    def part_gap(self, hand: str, part: str, pose: np.ndarray) -> float:
        """Signed distance (metres) of a hand part's skin (:meth:`part_vertices`) from the
        body in ``pose``: its nearest vertex's; negative when it is inside."""
        return float(self.body_distance(self.part_vertices(hand, part, pose), pose).min())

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


#: The farthest (metres) a contact's target may lie from the body surface's nearest vertex
#: (the surface's sampling: the shoulder site itself is 0.96 cm from its nearest vertex).
SURFACE_SPACING = 0.005


def _onto_surface(surface, point, skeleton, abs_t, abs_q) -> np.ndarray:
    """``(3,)`` ``point`` moved onto the body's surface: into the tangent plane of its nearest
    vertex (``BodySurface.project``), and no farther from that vertex than
    :data:`SURFACE_SPACING`. A brush that slides past the edge of the body's surface (ÚŘAD's
    fist 4 cm out along the other shoulder, over the upper arm, which moves with the arm and
    is not part of it) stops at that edge; on the tangent plane alone the target hung in the
    air 2.2 cm from the nearest skin, and the touch with it."""
    _, _, near, normal = surface.nearest(point, skeleton, abs_t, abs_q)
    near, normal = near[0], normal[0]
    point = np.asarray(point, dtype=np.float64)
    on = point - np.dot(point - near, normal) * normal
    off = float(np.linalg.norm(on - near))
    if off > SURFACE_SPACING:
        on = near + (on - near) * (SURFACE_SPACING / off)
    return on


def contact_touch(sites, location: str, hand: str, part: str, offset: np.ndarray, skeleton,
                  abs_t: np.ndarray, abs_q: np.ndarray):
    """``(target (3,), hand_point (3,), normal (3,))`` for a contact: the point on the
    site's surface, the touching part in the wrist's frame
    (:func:`signtrans.motion.ik.solve_arm`'s ``target`` and ``hand_point``) and the site's
    outward unit normal, in the pose given by absolute joint positions ``(n, 3)`` and
    rotations ``(n, 4)``.

    ``None`` when the avatar's sites carry no surface for it (sites given as plain points,
    a file without hand parts): the placement then falls back to the palm centre at the
    site. Raises ``KeyError`` for a location the sites lack.
    """
    parts = getattr(sites, "parts", None)
    surface = getattr(sites, "surface", None)
    site = sites.get(f"{location}:{hand}", sites.get(location)) if hasattr(sites, "get") \
        else None
    if site is None:
        raise KeyError(location)
    if not parts or not hasattr(site, "normal_for") or site.normal_for(hand) is None:
        return None
    b = skeleton.index(site.bone_for(hand))
    point = abs_t[b] + rotation.rotate(abs_q[b], site.offset_for(hand))
    normal = rotation.rotate(abs_q[b], site.normal_for(hand))
    project = None
    if surface is not None:
        def project(p):
            return _onto_surface(surface, p, skeleton, abs_t, abs_q)
    target = contact_target(point, normal, offset, project)
    hand_point, _ = part_in_hand(parts, part, skeleton, abs_t, abs_q, hand)
    return target, hand_point, normal / np.linalg.norm(normal)


#: How close (metres) a solved touching part must come to its target to count as touching.
REACH_TOLERANCE = 1e-3
#: The tilts of the hand about its touching point that :func:`tilt_to_touch` tries, smallest
#: first (radians), ...
TILT_ANGLES = np.radians(np.arange(10.0, 61.0, 10.0))
#: ... about these axes: the one that swings the wrist straight out along the site's normal,
#: and that one turned about the normal (radians).
TILT_SPREAD = np.radians((0.0, 45.0, -45.0, 90.0, -90.0, 135.0, -135.0, 180.0))


def needs_tilt(sites, skeleton, pose: np.ndarray, hand: str, target: np.ndarray,
               contact: str, solution) -> bool:
    """Whether a contact's arm ``solution`` (for the directions as written) misses the
    target by more than :data:`REACH_TOLERANCE`, or sinks the rest of the hand deeper than
    :data:`~signtrans.motion.clearance.CONTACT_PRESS` into the body by more than the
    tolerance: then :func:`tilt_to_touch` tilts the hand. ``pose``: ``(n, 4)``."""
    from .clearance import CONTACT_PRESS, _touching, body_gaps

    if np.linalg.norm(np.asarray(solution.point) - target) > REACH_TOLERANCE:
        return True
    if getattr(sites, "surface", None) is None:
        return False
    placed = pose.copy()
    for bone, q in solution.rotations.items():
        placed[skeleton.index(bone)] = q
    gap = body_gaps(sites, skeleton, placed[None], hand, skip=_touching(contact))[0]
    return bool(gap < -CONTACT_PRESS - REACH_TOLERANCE)


def elbow_raised(skeleton, poses: np.ndarray, hand: str) -> np.ndarray:
    """``(N,) bool``: ``hand``'s elbow above its shoulder joint in each of ``poses``
    ``(N, n_bones, 4)`` while the hand is below the top of the head: the posture rule the
    joint-limit bar holds (:func:`signtrans.motion.posture.violations`), without the bar's
    1 mm tolerance, for the searches that turn a touching hand
    (:func:`signtrans.motion.clearance._search_turn`)."""
    from .posture import arm_angles

    a = arm_angles(skeleton, poses, hand)
    return (a.elbow_height > 0.0) & ~a.hand_above_head


def tilt_to_touch(skeleton, pose: np.ndarray, hand: str, target: np.ndarray,
                  hand_point: np.ndarray, normal: np.ndarray, palm, fingers, solution,
                  sites=None, contact: str | None = None
                  ) -> tuple[np.ndarray | None, np.ndarray | None]:
    """``(palm, fingers)``: the hand's asked directions (``(3,)`` or ``None``) turned about
    the touching point just far enough that the arm brings that point onto ``target`` with
    the rest of the hand out of the body.

    A keyframe's palm and finger directions are written for the sign, not for this avatar's
    body: with the fingers straight up and the palm flat toward the signer, a flat hand's
    pad on the chin puts the wrist inside the chest, and the wrist's limits then keep the
    IK's hand point from settling (it ends centimetres short); a C hand's thumb on the chest
    with the palm sideways sinks the thumb's base into it. A signer keeps the touch and
    gives up a little of the orientation, tilting the hand: the smallest of
    :data:`TILT_ANGLES` (about the axes of :data:`TILT_SPREAD`, all solved in one vectorised
    IK call, then two angles at a time measured in one batched surface query) whose solve reaches the
    target within :data:`REACH_TOLERANCE` and, with ``sites`` that have a body surface,
    keeps the hand's skin (less the ``contact`` part, :func:`clearance._touching`) within
    :data:`~signtrans.motion.clearance.CONTACT_PRESS` of it; a hand within its wrist limits
    wins a tie. Where no tilt keeps the hand out, the touching tilt with the hand least deep;
    where none touches, the directions unchanged (the nearest the arm gets).

    ``solution``: the arm's solve for the directions as asked
    (:class:`~signtrans.motion.ik.ArmSolution`); ``normal``: ``(3,)`` the site's outward
    normal at ``target``; ``pose``: ``(n, 4)`` with the hand's finger bones in place.
    """
    from ..character.kinematics import absolute_transforms, local_rotations
    from .clearance import CONTACT_PRESS, _touching, body_gaps
    from .ik import solve_arms

    target = np.asarray(target, dtype=np.float64)
    normal = np.asarray(normal, dtype=np.float64)
    placed = pose.copy()
    for bone, q in solution.rotations.items():
        placed[skeleton.index(bone)] = q
    _, abs_q, _ = absolute_transforms(skeleton, skeleton.translation,
                                      local_rotations(skeleton, placed))
    held = abs_q[skeleton.index(f"{hand}Zapesti")]
    # the directions not asked for are the ones the solve gave (the IK's hand frame: fingers
    # along +Y, palm toward +Z)
    base_palm = rotation.rotate(held, np.array([0.0, 0.0, 1.0])) if palm is None \
        else np.asarray(palm, dtype=np.float64)
    base_fingers = rotation.rotate(held, np.array([0.0, 1.0, 0.0])) if fingers is None \
        else np.asarray(fingers, dtype=np.float64)
    # turning about (wrist - target) x normal swings the wrist toward the normal, out of the body
    axis = np.cross(np.asarray(solution.wrist) - target, normal)
    if np.linalg.norm(axis) < 1e-9:
        axis = np.cross(normal, [1.0, 0.0, 0.0] if abs(normal[0]) < 0.9 else [0.0, 1.0, 0.0])
    axes = rotation.rotate(rotation.from_axis_angle(
        np.broadcast_to(normal, (len(TILT_SPREAD), 3)), TILT_SPREAD), axis / np.linalg.norm(axis))
    touching = _touching(contact) if contact is not None else ()
    measure = getattr(sites, "surface", None) is not None and contact is not None
    best = None  # (gap, palm, fingers) of the touching tilt with the hand least deep
    # Every tilt solved in one vectorised IK call: its passes cost the same for 16 rows as
    # for all 48 (0.17 s of CPU either way on the shared machine), and each row's solve is
    # its own (the same to the bit in any batch). The tilts are then judged two angles at a
    # time, smallest first, the body measured only for the angles judged: most contacts need
    # the first or second.
    rows_axis = np.tile(axes, (len(TILT_ANGLES), 1))
    rows_angle_all = np.repeat(TILT_ANGLES, len(TILT_SPREAD))
    turns = rotation.from_axis_angle(rows_axis, rows_angle_all)
    palms_all = rotation.rotate(turns, np.broadcast_to(base_palm, (len(turns), 3)))
    fingers_all = rotation.rotate(turns, np.broadcast_to(base_fingers, (len(turns), 3)))
    # the candidates unbound in the upper arm's twist and the elbow's height: the tilt
    # chosen is solved again by the caller, bound (ik.solve_arms' twist_bound, elbow_bound)
    sols_all = solve_arms(skeleton, pose, hand, np.broadcast_to(target, (len(turns), 3)),
                          palm=palms_all, fingers=fingers_all, hand_point=hand_point,
                          twist_bound=False, elbow_bound=False)
    placed_all = sols_all.apply(pose)
    for angles in np.split(TILT_ANGLES, np.arange(2, len(TILT_ANGLES), 2)):
        at = np.isin(rows_angle_all, angles)
        rows_angle, palms, fingers_t = rows_angle_all[at], palms_all[at], fingers_all[at]
        point, limited, placed = sols_all.point[at], sols_all.limited[at], placed_all[at]
        n = len(rows_angle)
        touches = np.linalg.norm(point - target, axis=-1) < REACH_TOLERANCE
        if not touches.any():
            continue
        gaps = np.zeros(n)
        if measure:
            rows = np.nonzero(touches)[0]
            gaps[rows] = body_gaps(sites, skeleton, placed[rows], hand, skip=touching)
        good = touches & (gaps >= -CONTACT_PRESS - REACH_TOLERANCE)
        if good.any():
            # the smallest angle that does; within it, a hand within its limits, then the
            # axis order
            first = rows_angle[good].min()
            chosen = np.nonzero(good & (rows_angle == first))[0]
            free = chosen[~limited[chosen]]
            i = int(free[0] if len(free) else chosen[0])
            return palms[i], fingers_t[i]
        i = int(np.argmax(np.where(touches, gaps, -np.inf)))
        if best is None or gaps[i] > best[0]:
            best = (gaps[i], palms[i], fingers_t[i])
    if best is None:
        return palm, fingers
    return best[1], best[2]
