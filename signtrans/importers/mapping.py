"""From the symbols of one SignWriting sign to keyframes (``docs/signwriting.md``).

The reading, in order:

1. **Hands.** Every hand symbol is one hand at one moment: rotations 0–7 are the right hand,
   8–15 the left. A sign written with only one hand's symbols is signed by the dominant hand
   (``P``; a left-hand-only sign is mirrored). Of two hands, the right is dominant (``P``) and
   the left non-dominant (``L``). Several symbols of one hand are its start and end (FSW
   order). The base gives the handshape (:func:`.iswa.handshape_of`), fill and rotation the
   palm and finger directions (:func:`.iswa.hand_directions`).
2. **Location.** With a head symbol, each hand's place is read from its position relative to
   the head (head radii, :data:`FACE_UNITS`); a contact symbol puts the hand's touching part
   on the body site nearest to the contact. With no head, the hands are placed in neutral
   signing space, their layout scaled by :data:`METRES_PER_PIXEL`.
3. **Movement.** Arrows (straight, curved, circles, zigzags, wrist movements) add waypoints
   to their hand's path: direction from the rotation, plane from the arrow's group, size,
   repetition and alternation from its name, and which hand from the arrowhead's fill.
   Finger movements (squeeze, flick) change the handshape; dynamics change the timing.
4. **Timing.** :data:`REACH_MS` to reach the start, then each path step in proportion to its
   length, :data:`HOLD_MS` at the end.

What SignWriting leaves open (depth, exact angles, speed) gets the defaults named here.
Everything is pure Python; nothing here reads files.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .iswa import (
    CONTACTS,
    DYNAMICS,
    Symbol,
    arrow_of,
    hand_directions,
    handshape_of,
)

__all__ = ["SignForm", "HandTrack", "Contact", "map_sign", "MappingError", "SITE_POINTS",
           "FACE_UNITS", "METRES_PER_PIXEL", "REACH_MS", "HOLD_MS", "CONTACT_TOLERANCE"]

#: A head symbol's radius is 18 px (the Sutton font's head circle is 36 px); the avatar's
#: head, forehead to chin, is 0.171 m, 1.4 head radii: 0.122 m per 18 px.
METRES_PER_PIXEL = 0.122 / 18.0
REACH_MS = 350
HOLD_MS = 200
#: Milliseconds per metre of path, and the bounds of one step.
MS_PER_METRE = 1800.0
STEP_MS = (140, 420)
#: A contact farther than this from every site (head radii) is not on the body.
CONTACT_TOLERANCE = 1.4
#: Sites this much farther (head radii) than the nearest are the alternatives when the arm
#: cannot reach the nearest one with the hand as written.
SITE_SLACK = 0.5
#: Two hands whose symbols are this close (head radii) touch each other, when a contact is
#: written by them outside the head.
HANDS_TOUCH = 1.6
#: Palm centres of two hands in neutral space stay at least this far apart (metres).
MIN_HANDS_GAP = 0.07
#: How far from a site a hand that does not touch it stays in front of the face (metres).
FACE_CLEARANCE = 0.1

#: Rest-pose positions (metres, avatar space; the right hand's side for sided sites) of the
#: bundled avatar's body sites, from ``models/anna/sites.txt`` (a test keeps them in step).
SITE_POINTS: dict[str, tuple[float, float, float]] = {
    "forehead": (0.0, -0.108, 1.648), "eyes": (0.0, -0.104, 1.583),
    "nose": (0.0, -0.128, 1.543), "mouth": (0.0, -0.11, 1.515), "chin": (0.0, -0.1, 1.477),
    "cheek": (-0.052, -0.09, 1.545), "ear": (-0.09, 0.01, 1.577), "neck": (0.0, -0.068, 1.47),
    "chest": (0.0, -0.128, 1.28), "stomach": (0.0, -0.108, 1.11),
    "shoulder": (-0.165, -0.07, 1.395), "neutral": (-0.06, -0.33, 1.22),
}
#: A face symbol at least this large (pixels) is a whole head drawn with its feature.
HEAD_GLYPH = 30
#: The head symbol's centre in avatar space: halfway between forehead and chin.
HEAD_CENTRE = (0.0, -0.11, 1.5625)

#: Body sites in head-symbol units: ``(u, v)`` = (toward the signer's right, down) from the
#: head's centre, in head radii, for the right hand's side (the left mirrors ``u``). Face
#: sites are the avatar's own proportions (forehead and chin at ∓0.7); the neck is drawn
#: below the head circle and the trunk further down, as SignWriting lays a sign out.
FACE_UNITS: dict[str, tuple[float, float]] = {
    "forehead": (0.0, -0.7), "eyes": (0.0, -0.17), "nose": (0.0, 0.16), "mouth": (0.0, 0.39),
    "chin": (0.0, 0.7), "cheek": (0.45, 0.14), "ear": (0.85, -0.12), "neck": (0.0, 1.25),
    "shoulder": (1.6, 1.7), "chest": (0.0, 2.3), "stomach": (0.0, 3.7),
}
_FACE = ("forehead", "eyes", "nose", "mouth", "chin", "cheek", "ear")
_SIDED = ("cheek", "ear", "shoulder")


class MappingError(Exception):
    """A sign cannot be turned into keyframes (the message says why)."""


@dataclass
class Contact:
    """A contact symbol, read.

    Attributes:
        kind: touch, grasp, strike, brush, rub or surface.
        hand: the hand that makes it (``P``/``L``).
        site: the body site touched, or ``None`` (the other hand, or no head to tell).
        repeated: made twice (the "Multiple" contacts).
        key: index of the keyframe at which the hand touches.
    """

    kind: str
    hand: str
    site: str | None
    repeated: bool
    key: int = 0
    candidates: list[str] = field(default_factory=list)


@dataclass
class HandTrack:
    """One hand through the sign: a list of poses, each with the time to reach it.

    Each pose is ``(ms, shape, fingers, palm, location, offset)``; ``shape`` is ``None``
    where it does not change, ``location`` a site name, ``offset`` metres in avatar space
    from the site to the palm centre.

    ``touching`` maps the index of a pose at which the hand touches its site to the part of
    the hand that touches (:data:`signtrans.lexicon.keyframes.CONTACT_PARTS`); ``touch_offset``
    is the palm-centre offset that puts that part on the site (the contact key's offset), so
    the writer can give the motion stage the part and the slide over the surface instead.
    """

    hand: str
    poses: list[tuple[float, str | None, tuple, tuple, str, tuple]] = field(default_factory=list)
    touching: dict[int, str] = field(default_factory=dict)
    touch_offset: tuple | None = None


@dataclass
class SignForm:
    """A sign's keyframes as the importer writes them.

    Attributes:
        tracks: the hands' tracks (``P`` first).
        hands: ``"one"`` or ``"both"``.
        contacts: the contacts read, with the key at which each touches.
        confidence: ``M`` (every manual symbol read as written) or ``L`` (something was
            approximated: a handshape, a contact without a site, an ignored symbol).
        notes: what was approximated or left out, for the file's ``note``.
        relation: for two hands, ``mirrored``, ``parallel``, ``base`` (the non-dominant hand
            stays) or ``independent``.
        has_head: the sign has a head symbol.
    """

    tracks: list[HandTrack]
    hands: str
    contacts: list[Contact]
    confidence: str
    notes: list[str]
    relation: str = ""
    has_head: bool = False


def _add(a, b):
    return tuple(x + y for x, y in zip(a, b, strict=True))


def _scale(a, k):
    return tuple(x * k for x in a)


def _norm(a) -> float:
    return math.sqrt(sum(x * x for x in a))


def _unit(a):
    n = _norm(a)
    return tuple(x / n for x in a) if n > 1e-12 else a


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _round(v, digits: int = 4):
    return tuple(0.0 if abs(round(c, digits)) == 0 else round(c, digits) for c in v)


def _mirror_symbol(s: Symbol, axis: float) -> Symbol:
    """The symbol as its mirror image (a left hand read as the right one)."""
    from dataclasses import replace

    rotation = (s.rotation + 8) % 16 if s.kind == "hand" else s.rotation
    if s.kind == "arrow":
        rotation = ((8 - s.rotation) % 8) + (s.rotation & 8)
        fill = {0: 1, 1: 0}.get(s.fill, s.fill)
    else:
        fill = s.fill
    x = int(round(2 * axis - s.x - s.width))
    return replace(s, rotation=rotation, fill=fill, x=x)


def _site_point(site: str, hand: str) -> tuple[float, float, float]:
    if site == "shoulder-other":
        site, hand = "shoulder", "L" if hand == "P" else "P"
    x, y, z = SITE_POINTS[site]
    return (-x if hand == "L" and site in _SIDED + ("neutral",) else x, y, z)


def _sites_by_distance(u: float, v: float, hand: str) -> list[tuple[str, float]]:
    """The sites by their distance from ``(u, v)`` head units, for ``hand``, nearest first.

    A sided site (cheek, ear, shoulder) is on the hand's own side; across the body only the
    other shoulder is a site of its own (``shoulder-other``), a cheek or ear across the face
    counts as the hand's own.
    """
    best: dict[str, float] = {}
    for name, (su, sv) in FACE_UNITS.items():
        own = su if hand == "P" else -su  # u grows toward the signer's right
        candidates = [(name, own)]
        if name in _SIDED:
            candidates.append(("shoulder-other" if name == "shoulder" else name, -own))
        for site, cu in candidates:
            d = math.hypot(u - cu, v - sv)
            best[site] = min(d, best.get(site, math.inf))
    return sorted(best.items(), key=lambda kv: (kv[1], kv[0]))


#: Parts of the hand that can touch, in the hand's frame (metres: x toward the thumb, y from
#: the wrist toward the fingers, z out of the palm); the fingertip and palm points are the
#: handshape's (``authoring_data.CONTACT_POINTS``) where it has its own.
_BACK_OF_HAND = (0.0, 0.06, -0.015)
_FIST_END = (0.0, 0.105, 0.01)
_THUMB_EDGE = (0.045, 0.05, 0.0)
_LITTLE_EDGE = (-0.045, 0.05, 0.0)
#: The direction in which a hand moves onto each site (avatar space, right hand; the left
#: mirrors x): the front of the body and face, the side of the head for cheek and ear, from
#: above for the shoulders.
_APPROACH = {"cheek": (0.7, 0.7, 0.0), "ear": (1.0, 0.0, 0.0), "shoulder": (0.0, 0.6, -0.8),
             "shoulder-other": (0.0, 0.6, -0.8)}


def _contact_offset(shape: str, fingers, palm, site: str, hand: str):
    """Avatar-space offset from a site to the palm centre that puts the part of the hand
    that touches (palm, back, fingertips, thumb or little-finger edge) on the site, and the
    name of that part as the motion stage knows it (a ``<place contact=…>`` value).

    Which part depends on how the hand, as oriented, faces the direction in which it moves
    onto the site (:data:`_APPROACH`; from the front for the sites not listed).
    """
    from ..authoring_data import (
        CONTACT_POINTS,
        FACE_SITES,
        FINGERTIP_CONTACT,
        PALM_CONTACT,
        PLACED_POINT,
    )

    y = _unit(fingers)
    z = tuple(p - y[i] * sum(a * b for a, b in zip(palm, y, strict=True))
              for i, p in enumerate(palm))
    closed = shape in CONTACT_POINTS and CONTACT_POINTS[shape][2] > 0.0
    if _norm(z) < 1e-9:  # palm along the fingers: no roll, the fingertips lead
        tip = CONTACT_POINTS.get(shape, FINGERTIP_CONTACT)
        return (_round(_scale(y, -(tip[1] - PLACED_POINT[1]))),
                "fist" if closed else "fingertip")
    z = _unit(z)
    # The hand frame: y toward the fingers, z out of the palm, x toward the thumb; the
    # right hand's is right-handed (x = y × z), the left hand's is its mirror image.
    x = _cross(y, z)
    if hand == "L":
        x = _scale(x, -1.0)
    approach = _APPROACH.get(site, (0.0, 1.0, 0.0))
    if hand == "L":
        approach = (-approach[0], approach[1], approach[2])
    # a closed hand's CONTACT_POINTS entry is the front of the fist; its far end is the
    # curled fingers' knuckles
    tip = _FIST_END if closed else CONTACT_POINTS.get(shape, FINGERTIP_CONTACT)

    def dot(a, b):
        return sum(p * q for p, q in zip(a, b, strict=True))

    # The hand touches with the side of it that faces the site: the palm (or the front of a
    # fist) or the back when the palm faces the site or away from it, else the fingertips
    # when they point at it, else the leading edge of the hand. (The motion stage has no
    # thumb-side edge: the thumb tip, which lies along that edge, stands for it.)
    if dot(z, approach) >= 0.5:
        point, part = (CONTACT_POINTS[shape], "fist") if closed else (PALM_CONTACT, "palm")
    elif dot(z, approach) <= -0.5:
        point, part = _BACK_OF_HAND, "back"
    elif dot(y, approach) >= 0.3 or (not closed and site in FACE_SITES):
        point, part = tip, "fist" if closed else "fingertip"
    elif dot(x, approach) > 0:
        point, part = _THUMB_EDGE, "thumb"
    else:
        point, part = _LITTLE_EDGE, "edge"
    hx, hy, hz = (a - b for a, b in zip(point, PLACED_POINT, strict=True))
    best = _add(_add(_scale(x, hx), _scale(y, hy)), _scale(z, hz))
    return _round(_scale(best, -1.0)), part


def _step_ms(distance: float, factor: float) -> float:
    lo, hi = STEP_MS
    return round(min(hi, max(lo, lo + MS_PER_METRE * distance)) * factor)


def _path(arrow, fingers, palm):
    """Waypoints (displacements from the start, metres) and wrist turns of one arrow."""
    d = arrow.direction
    size = arrow.size
    normal = (0.0, 1.0, 0.0) if arrow.plane != "floor" else (0.0, 0.0, 1.0)
    side = _unit(_cross(normal, d))  # a quarter turn from d within the plane
    if arrow.shape == "straight":
        one = [_scale(d, size)]
    elif arrow.shape in ("curve", "hump"):
        bulge = 0.2 if arrow.extent <= 0.25 else 0.35
        one = [_add(_scale(d, size / 2), _scale(side, bulge * size)), _scale(d, size)]
    elif arrow.shape == "circle":
        r = size / 2
        centre = _scale(side, r)
        one = []
        for k in (1, 2, 3, 4):
            t = k * math.pi / 2
            # start on the circle at -centre, turning toward d first
            p = _add(centre, _add(_scale(side, -r * math.cos(t)), _scale(d, r * math.sin(t))))
            one.append(p)
    elif arrow.shape == "zigzag":
        a = 0.25 * size
        one = [_add(_scale(d, size * f), _scale(side, a * s))
               for f, s in ((0.25, 1), (0.5, -1), (0.75, 1), (1.0, 0))]
    else:  # wrist: the hand turns, the wrist stays
        one = [(0.0, 0.0, 0.0)]
    steps = list(one)
    for _ in range(1, arrow.repeat):
        # a circle goes round again; anything else comes back to the start first
        steps += one if arrow.shape == "circle" else [(0.0, 0.0, 0.0)] + one
    turns = None
    if arrow.shape == "wrist":
        bent = _unit(_add(fingers, _scale(d, 0.8)))
        turns = (bent, palm)
    return steps, turns


#: Orientations (fingers, palm; right hand, the left mirrors x) tried, after the one written,
#: for a contact the arm cannot reach as written: fingers up or toward the midline, the palm
#: toward the body.
_FALLBACK_ORIENTATIONS = (((0.0, 0.0, 1.0), (0.0, 1.0, 0.0)),
                          ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
                          ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0)))


def _reachable_contact(contact: Contact, shape, fingers, palm, hand, reach):
    """``(site, offset, part, fingers, palm)``: the first candidate site that the arm
    reaches with the hand as written, else with a :data:`_FALLBACK_ORIENTATIONS` one; the
    nearest site as written when none is reachable (or when there is no ``reach`` test).
    ``offset`` and ``part`` are :func:`_contact_offset`'s."""
    options = [(fingers, palm)]
    for f, p in _FALLBACK_ORIENTATIONS:
        if hand == "L":
            f, p = (-f[0], f[1], f[2]), (-p[0], p[1], p[2])
        options.append((f, p))
    if reach is not None:
        for f, p in options:
            for site in contact.candidates:
                offset, part = _contact_offset(shape, f, p, site, hand)
                if reach(hand, site, offset, p, f):
                    contact.site = site
                    return site, offset, part, f, p
    site = contact.candidates[0]
    contact.site = site
    offset, part = _contact_offset(shape, fingers, palm, site, hand)
    return site, offset, part, fingers, palm


def map_sign(symbols: list[Symbol], reach=None) -> SignForm:
    """The keyframe form of a sign's symbols (see the module docstring).

    ``reach(hand, site, offset, palm, fingers) -> bool`` says whether the avatar's arm can
    put the palm centre at ``site + offset`` with that orientation; contacts go to the
    nearest site it can (``None``: the nearest site).

    Raises:
        MappingError: the sign has no hand symbol.
    """
    hands = [s for s in symbols if s.kind == "hand"]
    if not hands:
        raise MappingError("no hand symbol (nothing for the hands to do)")
    notes: list[str] = []
    approximate = False

    right = [s for s in hands if not s.mirrored]
    left = [s for s in hands if s.mirrored]
    if not right:
        # One hand, written as the left: the dominant hand signs it, mirrored.
        xs = [s.centre[0] for s in symbols]
        axis = (min(xs) + max(xs)) / 2
        symbols = [_mirror_symbol(s, axis) for s in symbols]
        hands = [s for s in symbols if s.kind == "hand"]
        right, left = hands, []
        notes.append("written with the left hand; signed with the dominant hand, mirrored")
    by_hand = {"P": right, "L": left} if left else {"P": right}

    # The head: a head symbol, else a face symbol drawn as a whole head (the eyes, mouth,
    # cheeks and ears symbols are head circles with the feature, 36 px across).
    heads = [s for s in symbols if s.kind == "head"] or [
        s for s in symbols if s.kind == "face" and min(s.width, s.height) >= HEAD_GLYPH]
    head = heads[0] if heads else None
    contacts = [s for s in symbols if s.kind == "contact"]
    arrows = [s for s in symbols if s.kind == "arrow"]
    fingers_moves = [s for s in symbols if s.kind == "finger"]
    dynamics = [DYNAMICS.get(s.base) for s in symbols if s.kind == "dynamics"]
    ignored = sorted({s.kind for s in symbols if s.kind in ("face", "body", "location",
                                                            "punctuation")})
    if ignored:
        notes.append("not played: " + ", ".join(f"{k} symbols" for k in ignored))

    factor = 1.0
    for d in dynamics:
        factor *= {"fast": 0.7, "slow": 1.4, "tense": 1.25, "relaxed": 1.15}.get(d, 1.0)
    alternating = "alternating" in dynamics

    # -- where each hand starts (and, without arrows, ends) ------------------------------
    all_centres = [s.centre for s in hands]
    mid_x = sum(c[0] for c in all_centres) / len(all_centres)
    mid_y = sum(c[1] for c in all_centres) / len(all_centres)

    def absolute(hand: str, s: Symbol) -> tuple[float, float, float]:
        cx, cy = s.centre
        if head is not None:
            hx, hy = head.centre
            x = HEAD_CENTRE[0] - (cx - hx) * METRES_PER_PIXEL
            z = HEAD_CENTRE[2] - (cy - hy) * METRES_PER_PIXEL
            y = SITE_POINTS["neutral"][1]
            if z > 1.40 and abs(x) < 0.2:
                y = SITE_POINTS["nose"][1] - FACE_CLEARANCE
            return x, y, z
        nx, ny, nz = _site_point("neutral", hand)
        x = -(cx - mid_x) * METRES_PER_PIXEL + (0.0 if len(by_hand) == 2 else nx)
        z = nz - (cy - mid_y) * METRES_PER_PIXEL
        return x, ny, z

    # -- contacts: which hand, which site -------------------------------------------------
    read_contacts: list[Contact] = []
    for c in contacts:
        kind, repeated, between = CONTACTS[c.base]
        cx, cy = c.centre
        hand = min(by_hand, key=lambda h: min(math.hypot(s.centre[0] - cx, s.centre[1] - cy)
                                              for s in by_hand[h]))
        if any(rc.hand == hand for rc in read_contacts):
            continue  # one contact per hand is played
        site = None
        candidates: list[str] = []
        if head is not None and not between and not _between_hands(c, by_hand, head):
            # The contact star is drawn beside the part that touches: the place touched is
            # between it and the hand.
            near = min(by_hand[hand], key=lambda s: math.hypot(s.centre[0] - cx,
                                                                 s.centre[1] - cy))
            px, py = (cx + near.centre[0]) / 2, (cy + near.centre[1]) / 2
            hx, hy = head.centre
            radius = head.height / 2 or 18.0
            ranked = _sites_by_distance((px - hx) / radius, (py - hy) / radius, hand)
            limit = ranked[0][1] + SITE_SLACK
            candidates = [name for name, d in ranked if d <= CONTACT_TOLERANCE and d <= limit]
            site = candidates[0] if candidates else None
        if site is None and len(by_hand) == 1:
            approximate = True
            notes.append(f"{kind}: no head symbol to tell where; held in neutral space"
                         if head is None else f"{kind}: not near the body; not placed")
        contact = Contact(kind, hand, site, repeated)
        contact.candidates = candidates
        read_contacts.append(contact)

    # -- each hand's track ----------------------------------------------------------------
    tracks: list[HandTrack] = []
    relation = ""
    for hand, syms in by_hand.items():
        first, last = syms[0], syms[-1]
        shape0, approx0 = handshape_of(first.base)
        shape1, approx1 = handshape_of(last.base)
        approximate |= approx0 or approx1
        f0, p0 = hand_directions(first.fill, first.rotation)
        f1, p1 = hand_directions(last.fill, last.rotation)
        start = absolute(hand, first)
        end = absolute(hand, last)
        contact = next((c for c in read_contacts if c.hand == hand), None)
        track = HandTrack(hand)
        part = None
        if contact is not None and contact.site is not None:
            location, offset, part, f, p = _reachable_contact(contact, shape0, f0, p0, hand,
                                                              reach)
            if (f, p) != (f0, p0):
                approximate = True
                notes.append(f"{contact.kind}: the hand turned to reach the {location}")
                f0, p0 = f, p
            if location != contact.candidates[0]:
                notes.append(f"{contact.kind} at the {location} (the arm cannot reach the "
                             f"{contact.candidates[0]} with the hand as written)")
        else:
            location = "neutral"
            offset = _round(_add(start, _scale(_site_point("neutral", hand), -1.0)))
        track.poses.append((REACH_MS * factor, shape0, f0, p0, location, offset))
        if part is not None:
            track.touching[0] = part
            track.touch_offset = offset
        # a brush or rub moves over the surface: the path's poses touch it too
        sliding = part is not None and contact.kind in ("brush", "rub")
        # the path: the arrows of this hand, in FSW order
        mine = [a for a in (arrow_of(s) for s in arrows)
                if a.hands == hand or a.hands == "both" or a.hands not in by_hand]
        position = offset
        fingers, palm = f0, p0
        for a in mine:
            steps, turns = _path(a, fingers, palm)
            base = position
            previous = position
            if hand == "L" and len(by_hand) == 2 and (a.alternating or alternating) \
                    and a.hands == "both":
                steps = [_scale(s, -1.0) for s in steps]
            for i, s in enumerate(steps):
                point = _round(_add(base, s))
                ms = _step_ms(_norm(_add(point, _scale(previous, -1.0))), factor)
                shape = None
                f, p = fingers, palm
                if turns is not None and i % 2 == 0:
                    f, p = turns
                track.poses.append((ms, shape, f, p, location, point))
                if sliding:
                    track.touching[len(track.poses) - 1] = part
                previous = point
            position = previous
        if not mine and last is not first:
            # a second symbol of the hand without an arrow: move there
            delta = _add(end, _scale(start, -1.0))
            point = _round(_add(position, delta))
            track.poses.append((_step_ms(_norm(delta), factor), None, f1, p1, location, point))
        elif last is not first:
            ms, _, _, _, loc, point = track.poses[-1]
            track.poses[-1] = (ms, None, f1, p1, loc, point)
        if shape1 != shape0:
            ms, _, f, p, loc, point = track.poses[-1]
            if len(track.poses) == 1:
                track.poses.append((_step_ms(0.0, factor), shape1, f, p, loc, point))
            else:
                track.poses[-1] = (ms, shape1, f, p, loc, point)
        # finger movements: squeeze closes the hand, flick opens it
        for s in fingers_moves:
            name = s.name
            target = "S" if "Squeeze" in name else "5" if "Flick" in name else None
            if target is None or target == shape0:
                continue
            ms, _, f, p, loc, point = track.poses[-1]
            track.poses.append((_step_ms(0.0, factor), target, f, p, loc, point))
            if "Multiple" in name or "Sequential" in name or "Alternating" in name:
                track.poses.append((_step_ms(0.0, factor), shape0, f, p, loc, point))
                track.poses.append((_step_ms(0.0, factor), target, f, p, loc, point))
            break
        # a repeated contact taps: away a little and back
        if contact is not None and contact.repeated and contact.site is not None:
            ms, shape, f, p, loc, point = track.poses[0]
            away = _round(_add(point, _scale(p, 0.03)))
            track.poses[1:1] = [(_step_ms(0.03, factor), None, f, p, loc, away),
                                (_step_ms(0.03, factor), None, f, p, loc, point)]
            # the poses after the tap moved two on; the tap comes back to touch
            track.touching = {0: track.touching[0], 2: track.touching[0],
                              **{i + 2: t for i, t in track.touching.items() if i > 0}}
        if contact is not None:
            contact.key = 0
        tracks.append(track)

    if reach is not None:
        for t in tracks:
            _within_reach(t, reach)
    if len(tracks) == 2:
        relation = _relation(tracks, by_hand, arrows)
        if any(c.site is None for c in read_contacts):
            # the hands touch each other: bring the palms together (as near as MIN_HANDS_GAP)
            _bring_together(tracks)
        _keep_apart(tracks)
        notes.append(f"two hands, {relation}")
    confidence = "L" if approximate else "M"
    return SignForm(tracks, "both" if len(tracks) == 2 else "one", read_contacts, confidence,
                    notes, relation, head is not None)


def _between_hands(contact: Symbol, by_hand, head: Symbol) -> bool:
    """Two hands written close together (within :data:`HANDS_TOUCH` head radii) with the
    contact by them below the chin: the hands touch each other, not the body (beside the
    face, two hands close together touch the face)."""
    if len(by_hand) != 2:
        return False
    radius = head.height / 2 or 18.0
    p, q = by_hand["P"][0].centre, by_hand["L"][0].centre
    if math.hypot(p[0] - q[0], p[1] - q[1]) > HANDS_TOUCH * radius:
        return False
    return (contact.centre[1] - head.centre[1]) / radius > 1.0


def _relation(tracks, by_hand, arrows) -> str:
    p, q = by_hand["P"][0], by_hand["L"][0]
    moving = {arrow_of(a).hands for a in arrows}
    if moving and moving <= {"P"}:
        return "base"  # the non-dominant hand holds while the dominant moves
    same = p.base == q.base and p.fill == q.fill and (p.rotation + 8) % 16 == q.rotation
    if same:
        return "mirrored"
    if p.base == q.base and p.fill == q.fill and p.rotation == q.rotation % 8:
        return "parallel"
    return "independent"


def _within_reach(track: HandTrack, reach) -> None:
    """A pose that touches nothing but lies beyond the arm's reach (as the layout put it)
    is drawn toward its site, in quarter steps, until the arm reaches it."""
    for i, (ms, shape, f, p, loc, offset) in enumerate(track.poses):
        if loc != "neutral" or reach(track.hand, loc, offset, p, f, exact=False):
            continue
        for k in (0.75, 0.5, 0.25, 0.0):
            nearer = _round(_scale(offset, k))
            if reach(track.hand, loc, nearer, p, f, exact=False):
                track.poses[i] = (ms, shape, f, p, loc, nearer)
                break


def _keep_apart(tracks) -> None:
    """Two hands in neutral space keep their palm centres :data:`MIN_HANDS_GAP` apart, also
    where one hand holds its last pose while the other goes on."""
    pt, lt = tracks
    for i in range(max(len(pt.poses), len(lt.poses))):
        a = pt.poses[min(i, len(pt.poses) - 1)]
        b = lt.poses[min(i, len(lt.poses) - 1)]
        if a[4] != "neutral" or b[4] != "neutral":
            continue
        gap = (-SITE_POINTS["neutral"][0] + b[5][0]) - (SITE_POINTS["neutral"][0] + a[5][0])
        if gap >= MIN_HANDS_GAP:
            continue
        # round the shift up: the files keep 0.1 mm
        need = math.ceil((MIN_HANDS_GAP - gap) * 1e4 - 1e-6) / 1e4
        movers = [t for t in (pt, lt) if i < len(t.poses)]
        share = math.ceil(need / len(movers) * 1e4 - 1e-6) / 1e4
        for t in movers:
            ms, shape, f, p, loc, o = t.poses[i]
            sign = -1.0 if t is pt else 1.0
            t.poses[i] = (ms, shape, f, p, loc, _round((o[0] + sign * share, o[1], o[2])))


def _bring_together(tracks) -> None:
    pt, lt = tracks
    a, b = pt.poses[0], lt.poses[0]
    if a[4] != "neutral" or b[4] != "neutral":
        return
    xa = SITE_POINTS["neutral"][0] + a[5][0]
    xb = -SITE_POINTS["neutral"][0] + b[5][0]
    shift = max(0.0, (xb - xa - MIN_HANDS_GAP) / 2)
    z = (a[5][2] + b[5][2]) / 2
    pt.poses[0] = a[:5] + (_round((a[5][0] + shift, a[5][1], z)),)
    lt.poses[0] = b[:5] + (_round((b[5][0] - shift, b[5][1], z)),)
