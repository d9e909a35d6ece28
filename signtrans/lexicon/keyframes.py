"""Keyframe files (sign clips): the data model, the reader, the writer and their validation.

The file format is the seed program's, unchanged (design §2)::

    <keyframes>
      <keyframe time="400">
        <quat boneName="PUKazovacekA" w="0.94" x="0.34" y="0" z="0"/>
      </keyframe>
    </keyframes>

``time`` is the milliseconds the avatar takes to reach the keyframe's pose from the previous
one; a bone that a keyframe omits keeps its previous rotation. Extensions are optional
attributes and elements (``docs/lexicon-format.md``); old files keep their meaning.

Who fills in what. The reader keeps each keyframe *sparse*: :attr:`Keyframe.rotations` holds
only the bones that keyframe sets (``<quat>``, ``<angles>``), ``<handshape>`` names stay names in
:attr:`Keyframe.handshapes` and ``<place>`` stays a :class:`HandPlacement`. The lexicon expands
the handshapes when it resolves a clip (:meth:`signtrans.lexicon.Lexicon.clip`); the motion
stage carries omitted bones forward from the previous pose and solves the placements by IK.

:func:`write_keyframes` writes what :func:`read_keyframes` reads, exactly: floats are written
with ``repr`` (times as the shortest millisecond string that reads back to the same seconds),
so write → read gives bit-identical arrays.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING

from ..errors import InputFileError, KeyframeError, XMLSecurityError

if TYPE_CHECKING:
    import numpy as np
    from lxml import etree

__all__ = [
    "HandPlacement",
    "Keyframe",
    "Clip",
    "HANDS",
    "EASINGS",
    "SITES",
    "DIRECTIONS",
    "CONFIDENCES",
    "KNOWN_BONES",
    "MAX_KEYFRAMES",
    "MAX_KEY_MS",
    "MAX_CLIP_SECONDS",
    "MAX_KEYFRAME_BYTES",
    "finger_bones",
    "parse_keyframes",
    "read_keyframes",
    "validate_keyframes",
    "format_keyframes",
    "write_keyframes",
]

#: The avatar's own hands: ``P`` = pravá (right), ``L`` = levá (left).
HANDS = ("P", "L")
#: Shapes of the way into a key; ``None`` in a :class:`Keyframe` means the default, smooth.
EASINGS = ("linear", "smooth", "in", "out")
#: Named body sites a ``<place location=…>`` may use (solved by the motion stage).
SITES = (
    "forehead", "eyes", "nose", "mouth", "chin", "cheek", "ear", "neck", "chest", "stomach",
    "shoulder", "shoulder-other", "neutral", "fingerspelling",
)
#: Parts of the hand a ``<place contact=…>`` touches the site's surface with (the motion
#: stage's :data:`signtrans.motion.contact.CONTACT_PARTS`).
CONTACT_PARTS = ("fingertip", "pad", "thumb", "palm", "back", "edge", "fist")
#: Sites in the air in front of the body: nothing there to touch.
AIR_SITES = ("neutral", "fingerspelling")
#: Named directions for ``palm``/``fingers``, in avatar space (+x the avatar's left, +y behind
#: it, +z up; the avatar faces −y).
DIRECTIONS: dict[str, tuple[float, float, float]] = {
    "forward": (0.0, -1.0, 0.0),
    "back": (0.0, 1.0, 0.0),
    "left": (1.0, 0.0, 0.0),
    "right": (-1.0, 0.0, 0.0),
    "up": (0.0, 0.0, 1.0),
    "down": (0.0, 0.0, -1.0),
}
#: Values of the ``confidence`` metadata attribute (high, medium, low).
CONFIDENCES = ("H", "M", "L")

#: Metadata attributes of ``<keyframes>``, kept verbatim in :attr:`Clip.metadata`.
_META_ATTRS = ("gloss", "source", "confidence", "note", "hands", "license", "fsw", "variants",
               # the sign's own non-manual parts (signtrans.motion.nonmanual.NONMANUAL_ATTRS)
               "mouthing", "mouth", "brows", "head", "gaze")
_HANDS_VALUES = ("one", "both")
#: Bounds on one keyframe file, checked by the loader that every command (and ``lexicon
#: check``) uses, so that no file can ask for an hour of motion or gigabytes of poses. A sign
#: of the bundled lexicon has at most 8 keyframes and lasts under 2 s, in files under 2 KB; a
#: sign imported from a recording at 50 fps stays well inside these.
MAX_KEYFRAMES = 1000
#: Longest ``time`` or ``hold`` of one keyframe, and longest sign (every time and hold summed).
MAX_KEY_MS = 60_000
MAX_CLIP_SECONDS = MAX_KEY_MS / 1000
#: Largest keyframe file: 1,000 keyframes setting every bone fit; parsing it stays well
#: under a second.
MAX_KEYFRAME_BYTES = 4 * 1024 * 1024
#: Largest ``flex``/``spread``/``twist`` in degrees: a joint angle beyond a full turn is a typo.
MAX_ANGLE_DEGREES = 360.0
#: Largest ``offset`` component of a ``<place>``, in metres (the avatar is under 2 m tall).
MAX_OFFSET_METRES = 10.0

#: Seed files were typed by hand: a quaternion this close to unit length is normalised, one
#: further off is a typo. Below the exactness threshold it is kept bit for bit (round trips).
_QUAT_TOLERANCE = 0.01
_EXACT_UNIT = 1e-12
_EXPONENT_RE = re.compile(r"[eE]([+-]?[0-9]+)")


def _known_bones() -> frozenset[str]:
    from ..character.bones import HELPER_BONES, POSE_BONES

    return frozenset(POSE_BONES) | frozenset(HELPER_BONES)


#: Every bone name a keyframe may address: the pose bones and the avatar's helper bones.
KNOWN_BONES: frozenset[str] = _known_bones()
#: Elements one keyframe can meaningfully hold: every bone once, two handshapes, two places.
_MAX_KEY_ELEMENTS = len(KNOWN_BONES) + 4


def finger_bones(hand: str) -> tuple[str, ...]:
    """The 15 finger bones of ``hand`` (``"P"``/``"L"``), thumb first, A/B/C outwards."""
    from ..character.bones import FINGERS

    return tuple(f"{hand}{f}{j}" for f in FINGERS for j in "ABC")


@dataclass(frozen=True, eq=False)
class HandPlacement:
    """Where a hand goes, solved by the arm IK of the motion stage (an extension element).

    Attributes:
        hand: ``"P"`` (right) or ``"L"`` (left), the avatar's own sides.
        location: a named place on the body (``"chin"``, ``"chest"``, ``"neutral"``, …, see
            :data:`SITES`) or ``None`` when ``offset`` is the point itself.
        offset: ``(3,) float64`` metres added to the location (avatar space: x to the avatar's
            left, y backwards, z up), or the point itself when ``location`` is ``None``.
        palm: ``(3,) float64`` unit direction the palm faces, or ``None`` to keep the wrist.
        fingers: ``(3,) float64`` unit direction the fingers point, or ``None``.
        line: source line, for error messages.
        contact: the part of the hand that touches the site's surface at this key
            (:data:`CONTACT_PARTS`), or ``None``: then the palm centre goes to the site plus
            the offset and the hand keeps clear of the body. With a contact, ``offset``
            slides the touching point over the surface (its part along the surface normal
            is dropped).
    """

    hand: str
    location: str | None
    offset: np.ndarray
    palm: np.ndarray | None = None
    fingers: np.ndarray | None = None
    line: int | None = None
    contact: str | None = None


@dataclass(frozen=True, eq=False)
class Keyframe:
    """One key pose of a clip.

    Attributes:
        time: seconds to reach this pose from the previous one (the file's ``time`` in ms).
        rotations: bone name → ``(4,) float64`` rotation ``w x y z`` relative to the bone's
            rest frame. Only the bones this keyframe sets; the others hold. In a clip the
            lexicon has resolved (:attr:`Clip.resolved`) it also holds the finger bones of
            the keyframe's handshapes.
        hold: seconds the pose is held after it is reached (extension, default 0).
        ease: easing name for the way into this key (extension, :data:`EASINGS`), ``None``
            for the default (smooth).
        handshapes: hand (``"P"``/``"L"``) → named handshape applied at this key (extension).
            Applied before ``rotations`` (an explicit bone rotation tweaks the shape). In a
            resolved clip they are already expanded into ``rotations`` and kept for information.
        placements: hand placements solved by IK at this key (extension).
        line: source line of the ``<keyframe>`` element.
        lines: bone name → source line of the element that set it (for messages).
    """

    time: float
    rotations: dict[str, np.ndarray]
    hold: float = 0.0
    ease: str | None = None
    handshapes: dict[str, str] = field(default_factory=dict)
    placements: tuple[HandPlacement, ...] = ()
    line: int | None = None
    lines: dict[str, int] = field(default_factory=dict)


@dataclass(frozen=True, eq=False)
class Clip:
    """A sign, letter or handshape as a sequence of keyframes.

    ``source`` is the file it came from (for messages); ``name`` is its gloss or file stem.
    ``metadata`` holds the ``<keyframes>`` attributes as written (``gloss``, ``source``,
    ``confidence``, ``note``, ``hands``). ``resolved`` is true once the lexicon has expanded
    the handshapes (and, for compounds, joined the parts).
    """

    name: str
    keyframes: tuple[Keyframe, ...]
    source: str | None = None
    metadata: dict[str, str] = field(default_factory=dict)
    resolved: bool = False

    @property
    def duration(self) -> float:
        """Seconds from the start of the first transition to the end of the last hold."""
        return float(sum(k.time + k.hold for k in self.keyframes))

    def bones(self) -> set[str]:
        """Every bone that some keyframe of the clip sets."""
        out: set[str] = set()
        for k in self.keyframes:
            out.update(k.rotations)
        return out


# --------------------------------------------------------------------------------- reading


class _Collector:
    """Gathers every problem of one file, so that a lexicon check can list them all."""

    def __init__(self, source: str, item: str | None) -> None:
        self.source = source
        self.item = item
        self.errors: list[InputFileError] = []

    def add(self, message: str, line: int | None) -> None:
        self.errors.append(KeyframeError(message, path=self.source, line=line, item=self.item))


def _number(text: str | None, what: str, line: int | None, out: _Collector) -> float | None:
    if text is None:
        out.add(f"missing attribute {what}", line)
        return None
    from ..xmlsafe import parse_float

    try:
        value = parse_float(text)
    except ValueError:
        hint = " (digits must be ASCII 0-9)" if any(c.isdigit() for c in text) else ""
        out.add(f"{what}={text!r} is not a number{hint}", line)
        return None
    if not math.isfinite(value):
        out.add(f"{what}={text!r} is not finite", line)
        return None
    return value


def _bounded(text: str | None, what: str, limit: float, unit: str, line: int | None,
             out: _Collector) -> float | None:
    """:func:`_number` between ``-limit`` and ``limit``: checked before any arithmetic, so a
    ``1e308`` is refused here and never overflows into a warning later."""
    value = _number(text, what, line, out)
    if value is not None and abs(value) > limit:
        out.add(f"{what}={text!r} is out of range (-{limit:g}..{limit:g}{unit})", line)
        return None
    return value


def _milliseconds(text: str, what: str, line: int | None, out: _Collector) -> float | None:
    """Seconds from a millisecond attribute, correctly rounded from the decimal text."""
    ms = _number(text, what, line, out)
    if ms is None:
        return None
    if ms < 0:
        out.add(f"{what}={text!r} is negative", line)
        return None
    if ms > MAX_KEY_MS:
        out.add(f"{what}={text!r} is more than {MAX_KEY_MS} ms ({MAX_KEY_MS // 1000} s)", line)
        return None
    # float(text) / 1000 would round twice; the exact decimal rounded once is what the writer
    # inverts, which makes write -> read exact.
    text = text.strip()
    exponent = _EXPONENT_RE.search(text)
    if len(text) > 1100 or (exponent and abs(int(exponent.group(1))) > 400):
        return ms / 1000.0  # not worth an exact bignum ("1e-99999" would be a huge one)
    try:
        return float(Fraction(text) / 1000)
    except (ValueError, ZeroDivisionError):  # forms float() takes but Fraction() does not
        return ms / 1000.0


def _check_attrs(el: etree._Element, allowed: tuple[str, ...], out: _Collector) -> None:
    for name in el.attrib:
        if name not in allowed:
            out.add(f"<{el.tag}>: unknown attribute {name!r}", el.sourceline)


def _check_text(el: etree._Element, out: _Collector) -> None:
    if el.text and el.text.strip():
        out.add(f"<{el.tag}>: unexpected text {el.text.strip()[:20]!r}", el.sourceline)
    for child in el:
        if child.tail and child.tail.strip():
            out.add(f"unexpected text {child.tail.strip()[:20]!r}", child.sourceline)


def _vector(text: str, what: str, line: int | None, out: _Collector,
            limit: float | None = None) -> np.ndarray | None:
    import numpy as np
    parts = text.split()
    if len(parts) != 3:
        out.add(f"{what}={text!r} needs three numbers", line)
        return None
    if limit is None:
        values = [_number(p, what, line, out) for p in parts]
    else:
        values = [_bounded(p, what, limit, " m", line, out) for p in parts]
    if any(v is None for v in values):
        return None
    return np.array(values, dtype=np.float64)


def _direction(text: str, what: str, line: int | None, out: _Collector) -> np.ndarray | None:
    import numpy as np
    name = text.strip()
    if name in DIRECTIONS:
        return np.array(DIRECTIONS[name], dtype=np.float64)
    if len(name.split()) != 3:
        out.add(
            f"{what}={text!r} is neither a direction ({', '.join(DIRECTIONS)}) nor three numbers",
            line,
        )
        return None
    v = _vector(name, what, line, out)
    if v is None:
        return None
    biggest = float(np.max(np.abs(v)))
    if biggest == 0.0:
        out.add(f"{what}={text!r} is the zero vector", line)
        return None
    if not 1e-100 < biggest < 1e100:
        v = v / biggest  # only the direction counts; the norm of "1e308 0 0" would overflow
    n = float(np.linalg.norm(v))
    return v if abs(n - 1.0) <= _EXACT_UNIT else v / n


def _bone(el: etree._Element, out: _Collector) -> str | None:
    bone = el.get("boneName")
    if bone is None:
        out.add(f"<{el.tag}>: missing attribute boneName", el.sourceline)
        return None
    if bone not in KNOWN_BONES:
        out.add(f"<{el.tag}>: unknown bone {bone!r}", el.sourceline)
        return None
    return bone


def _quat(el: etree._Element, out: _Collector) -> np.ndarray | None:
    import numpy as np
    line = el.sourceline
    # A part beyond 1 + the tolerance cannot belong to a unit quaternion: refused before the
    # norm, which would overflow for 1e308.
    limit = 1.0 + _QUAT_TOLERANCE
    values = [_bounded(el.get(c), c, limit, "", line, out) if el.get(c) is not None
              else _number(None, c, line, out) for c in "wxyz"]
    if any(v is None for v in values):
        return None
    q = np.array(values, dtype=np.float64)
    n = float(np.linalg.norm(q))
    if n == 0.0:
        out.add("<quat>: zero quaternion", line)
        return None
    if abs(n - 1.0) > _QUAT_TOLERANCE:
        out.add(f"<quat>: not a unit quaternion (length {n:.4g})", line)
        return None
    return q if abs(n - 1.0) <= _EXACT_UNIT else q / n


def _angles(el: etree._Element, bone: str, out: _Collector) -> np.ndarray | None:
    import numpy as np

    from ..character.anatomy import anatomical_rotation

    line = el.sourceline
    values = []
    for axis in ("flex", "spread", "twist"):
        text = el.get(axis)
        values.append(0.0 if text is None else
                      _bounded(text, axis, MAX_ANGLE_DEGREES, " degrees", line, out))
    if any(v is None for v in values):
        return None
    return np.asarray(anatomical_rotation(bone, *values), dtype=np.float64)


def _handshape(el: etree._Element, out: _Collector) -> tuple[str, str] | None:
    line = el.sourceline
    hand, name = el.get("hand"), el.get("name")
    ok = True
    if hand not in HANDS:
        out.add(f"<handshape>: hand={hand!r} is not one of P, L", line)
        ok = False
    if name is None or not name.strip() or name != name.strip() or "/" in name:
        out.add(f"<handshape>: name={name!r} is not a handshape name", line)
        ok = False
    return (hand, name) if ok else None


def _place(el: etree._Element, out: _Collector) -> HandPlacement | None:
    import numpy as np
    line = el.sourceline
    before = len(out.errors)
    hand = el.get("hand")
    if hand not in HANDS:
        out.add(f"<place>: hand={hand!r} is not one of P, L", line)
    location = el.get("location")
    if location is not None and location not in SITES:
        out.add(f"<place>: unknown site location={location!r}", line)
    offset_text = el.get("offset")
    if offset_text is None:
        if location is None:
            out.add("<place>: needs a location, an offset, or both", line)
        offset = np.zeros(3)
    else:
        offset = _vector(offset_text, "offset", line, out, MAX_OFFSET_METRES)
    palm = _direction(el.get("palm"), "palm", line, out) if el.get("palm") is not None else None
    fingers = (
        _direction(el.get("fingers"), "fingers", line, out)
        if el.get("fingers") is not None
        else None
    )
    contact = el.get("contact")
    if contact is not None:
        if contact not in CONTACT_PARTS:
            out.add(f"<place>: contact={contact!r} is not one of {', '.join(CONTACT_PARTS)}",
                    line)
        elif location is None or location in AIR_SITES:
            out.add(f"<place>: contact={contact!r} needs a location on the body, not "
                    f"{location or 'an absolute point'}", line)
    if len(out.errors) > before:
        return None
    return HandPlacement(hand, location, offset, palm, fingers, line, contact)


def _keyframe(el: etree._Element, out: _Collector) -> Keyframe | None:
    line = el.sourceline
    before = len(out.errors)
    _check_attrs(el, ("time", "hold", "ease"), out)
    _check_text(el, out)
    time_text = el.get("time")
    if time_text is None:
        out.add("<keyframe>: missing attribute time", line)
        time = None
    else:
        time = _milliseconds(time_text, "time", line, out)
    hold = 0.0
    if el.get("hold") is not None:
        hold = _milliseconds(el.get("hold"), "hold", line, out)
    ease = el.get("ease")
    if ease is not None and ease not in EASINGS:
        out.add(f"<keyframe>: unknown ease={ease!r} (one of {', '.join(EASINGS)})", line)

    if len(el) > _MAX_KEY_ELEMENTS:
        # Each bone once, two handshapes, two places: more can only be repeats. One problem,
        # not one per element of a file made of them.
        out.add(f"<keyframe> has {len(el)} elements, more than one keyframe can hold "
                f"({_MAX_KEY_ELEMENTS})", line)
        return None
    rotations: dict[str, np.ndarray] = {}
    lines: dict[str, int] = {}
    named: dict[str, int] = {}  # bones named by <quat>/<angles>, for the duplicate check
    handshapes: dict[str, str] = {}
    placements: list[HandPlacement] = []
    for child in el:
        tag = child.tag
        if tag == "quat":
            _check_attrs(child, ("boneName", "w", "x", "y", "z"), out)
        elif tag == "angles":
            _check_attrs(child, ("boneName", "flex", "spread", "twist"), out)
        elif tag == "handshape":
            _check_attrs(child, ("hand", "name"), out)
        elif tag == "place":
            _check_attrs(child, ("hand", "location", "offset", "palm", "fingers", "contact"),
                         out)
        else:
            out.add(f"unknown element <{tag}> in <keyframe>", child.sourceline)
            continue
        _check_text(child, out)
        if len(child):
            out.add(f"<{tag}> must be empty", child.sourceline)

        if tag in ("quat", "angles"):
            bone = _bone(child, out)
            if bone is None:
                continue
            if bone in named:
                out.add(
                    f"<{tag}>: bone {bone!r} set twice in one keyframe (first on line "
                    f"{named[bone]})",
                    child.sourceline,
                )
                continue
            named[bone] = child.sourceline
            q = _quat(child, out) if tag == "quat" else _angles(child, bone, out)
            if q is not None:
                rotations[bone] = q
                lines[bone] = child.sourceline
        elif tag == "handshape":
            hs = _handshape(child, out)
            if hs is None:
                continue
            hand, name = hs
            if hand in handshapes:
                out.add(f"<handshape>: hand {hand} given two handshapes", child.sourceline)
                continue
            handshapes[hand] = name
            # Later elements override earlier ones: the shape replaces finger rotations set
            # before it, and rotations set after it tweak the shape.
            for bone in finger_bones(hand):
                rotations.pop(bone, None)
                lines.pop(bone, None)
        else:
            p = _place(child, out)
            if p is not None:
                placements.append(p)
    if len(out.errors) > before or time is None or hold is None:
        return None
    return Keyframe(
        time=time,
        rotations=rotations,
        hold=hold,
        ease=ease,
        handshapes=handshapes,
        placements=tuple(placements),
        line=line,
        lines=lines,
    )


def validate_keyframes(
    data: bytes, source: str | os.PathLike[str], *, name: str | None = None
) -> tuple[Clip | None, list[InputFileError]]:
    """Parse ``data`` and collect **every** problem instead of stopping at the first.

    Returns ``(clip, [])`` for a valid file and ``(None, errors)`` otherwise; each error names
    ``source``, the line and the clip (``name``, else the file stem).
    """
    from ..xmlsafe import parse_xml

    source = os.fspath(source)
    stem = name if name is not None else os.path.splitext(os.path.basename(source))[0]
    out = _Collector(source, stem or None)
    try:
        root = parse_xml(data, source, max_bytes=MAX_KEYFRAME_BYTES, max_children=MAX_KEYFRAMES)
    except InputFileError as e:
        # A refused construct stays an XMLSecurityError; malformed XML is a keyframe problem.
        cls = type(e) if isinstance(e, XMLSecurityError) else KeyframeError
        return None, [cls(e.message, path=e.path, line=e.line, item=out.item)]
    if root.tag != "keyframes":
        out.add(f"the root element is <{root.tag}>, not <keyframes>", root.sourceline)
        return None, out.errors
    _check_attrs(root, _META_ATTRS, out)
    _check_text(root, out)
    metadata = {k: root.get(k) for k in _META_ATTRS if root.get(k) is not None}
    if "confidence" in metadata and metadata["confidence"] not in CONFIDENCES:
        out.add(f"confidence={metadata['confidence']!r} is not one of H, M, L", root.sourceline)
    if "hands" in metadata and metadata["hands"] not in _HANDS_VALUES:
        out.add(f"hands={metadata['hands']!r} is not one of one, both", root.sourceline)
    from ..motion.nonmanual import check_nonmanual_attrs

    for problem in check_nonmanual_attrs(metadata):
        out.add(problem, root.sourceline)
    keyframes = []
    total = 0.0
    for child in root:
        if child.tag != "keyframe":
            out.add(f"unknown element <{child.tag}> in <keyframes>", child.sourceline)
            continue
        k = _keyframe(child, out)
        if k is not None:
            keyframes.append(k)
            before, total = total, total + k.time + k.hold
            if before <= MAX_CLIP_SECONDS < total:
                out.add(f"the sign lasts {total:g} s by this keyframe, more than the limit of "
                        f"{MAX_CLIP_SECONDS:g} s", k.line)
    if not len(root):
        out.add("no keyframes", root.sourceline)
    if out.errors:
        return None, out.errors
    clip_name = metadata.get("gloss") or stem
    return Clip(clip_name, tuple(keyframes), source, metadata), []


def parse_keyframes(
    data: bytes, source: str | os.PathLike[str], *, name: str | None = None
) -> Clip:
    """Parse a keyframe file's bytes (``source`` names it in messages).

    Raises:
        KeyframeError: the first problem, naming file and line (with a count of the others).
        XMLSecurityError: the document declares a DTD or entities, or is too large.
    """
    clip, errors = validate_keyframes(data, source, name=name)
    if errors:
        first = errors[0]
        if len(errors) > 1:
            raise type(first)(
                f"{first.message} (and {len(errors) - 1} more problems)",
                path=first.path,
                line=first.line,
                item=first.item,
            )
        raise first
    return clip


def read_keyframes(path: str | os.PathLike[str], *, name: str | None = None) -> Clip:
    """Read a keyframe file; see :func:`parse_keyframes`."""
    from ..xmlsafe import read_bytes

    try:
        data = read_bytes(path, MAX_KEYFRAME_BYTES)
    except InputFileError as e:
        if type(e) is InputFileError:  # keep XMLSecurityError as it is
            raise KeyframeError(e.message, path=e.path, line=e.line, item=name) from None
        raise
    return parse_keyframes(data, path, name=name)


# --------------------------------------------------------------------------------- writing


def _ms_text(seconds: float) -> str:
    """The shortest millisecond string that :func:`_milliseconds` reads back as ``seconds``.

    Any decimal in the interval that rounds to ``seconds`` after the division will do, so the
    search is over decimals of growing precision around the exact ``seconds * 1000``, not over
    doubles (some values are no double divided by 1000).
    """
    from decimal import Decimal, localcontext

    seconds = float(seconds)
    if not math.isfinite(seconds) or seconds < 0:
        raise KeyframeError(f"cannot write a time of {seconds!r} s")
    with localcontext() as ctx:
        ctx.prec = 1100  # enough for the exact product of any double and 1000
        exact = Decimal(seconds) * 1000
        if exact == exact.to_integral_value() and exact < 10**15:
            return str(int(exact))
        for digits in range(1, 30):
            candidate = Decimal(format(exact, f".{digits - 1}e"))
            text = _plain(candidate)
            if float(Fraction(text) / 1000) == seconds:
                return text
        return format(exact, "e")  # unreachable in practice; exact, so it reads back


def _plain(d) -> str:
    """A decimal without exponent where that stays short (``"100.5"``, ``"0.0025"``)."""
    if d == 0:
        return "0"
    if 1e-6 <= abs(d) < 1e15:
        text = format(d, "f")
        if "." in text:
            text = text.rstrip("0").rstrip(".")
        return text
    return format(d, "e").replace("e+", "e")


def _num(x: float) -> str:
    x = float(x)
    if not math.isfinite(x):
        raise KeyframeError(f"cannot write the non-finite number {x!r}")
    return repr(x)


def _direction_text(v: np.ndarray) -> str:
    t = tuple(float(c) for c in v)
    for name, d in DIRECTIONS.items():
        # A name only for the very same vector: (0, 1, -0) is not "back" bit for bit, and
        # a write → read round trip is exact.
        if t == d and all(math.copysign(1, a) == math.copysign(1, b) for a, b in zip(t, d, strict=True)):
            return name
    return " ".join(_num(c) for c in t)


def format_keyframes(clip: Clip) -> bytes:
    """The keyframe XML of ``clip`` (UTF-8), as :func:`write_keyframes` writes it.

    Rotations are written as ``<quat>`` (an ``<angles>`` element was resolved on reading),
    handshapes before them so that a rotation still tweaks its shape.
    """
    from xml.sax.saxutils import quoteattr

    import numpy as np

    def attrs(pairs) -> str:
        return "".join(f" {k}={quoteattr(v)}" for k, v in pairs)

    meta = dict(clip.metadata)
    if clip.name and "gloss" not in meta:
        meta["gloss"] = clip.name
    lines = ['<?xml version="1.0" encoding="UTF-8"?>']
    lines.append(f"<keyframes{attrs((k, meta[k]) for k in _META_ATTRS if k in meta)}>")
    for k in clip.keyframes:
        pairs = [("time", _ms_text(k.time))]
        if k.hold:
            pairs.append(("hold", _ms_text(k.hold)))
        if k.ease is not None:
            if k.ease not in EASINGS:
                raise KeyframeError(f"unknown ease {k.ease!r}", item=clip.name)
            pairs.append(("ease", k.ease))
        lines.append(f"  <keyframe{attrs(pairs)}>")
        for hand, name in k.handshapes.items():
            lines.append(f"    <handshape{attrs([('hand', hand), ('name', name)])}/>")
        for bone, q in k.rotations.items():
            if bone not in KNOWN_BONES:
                raise KeyframeError(f"unknown bone {bone!r}", item=clip.name)
            q = np.asarray(q, dtype=np.float64)
            if q.shape != (4,):
                raise KeyframeError(f"rotation of {bone!r} has shape {q.shape}, not (4,)",
                                    item=clip.name)
            pairs = [("boneName", bone)] + [(c, _num(v)) for c, v in zip("wxyz", q, strict=True)]
            lines.append(f"    <quat{attrs(pairs)}/>")
        for p in k.placements:
            pairs = [("hand", p.hand)]
            if p.location is not None:
                pairs.append(("location", p.location))
            if p.location is None or np.any(np.asarray(p.offset) != 0):
                pairs.append(("offset", " ".join(_num(c) for c in p.offset)))
            if p.palm is not None:
                pairs.append(("palm", _direction_text(p.palm)))
            if p.fingers is not None:
                pairs.append(("fingers", _direction_text(p.fingers)))
            if p.contact is not None:
                pairs.append(("contact", p.contact))
            lines.append(f"    <place{attrs(pairs)}/>")
        lines.append("  </keyframe>")
    lines.append("</keyframes>")
    return ("\n".join(lines) + "\n").encode("utf-8")


def write_keyframes(clip: Clip, path: str | os.PathLike[str]) -> None:
    """Write ``clip`` to ``path`` atomically (a temporary file beside it, then a rename).

    Raises:
        KeyframeError: the clip cannot be written (unknown bone, non-finite number).
        InputFileError: the file cannot be written.
    """
    import tempfile

    data = format_keyframes(clip)
    path = os.fspath(path)
    # Never write a file the reader would refuse (a zero quaternion, a bad metadata value).
    _, errors = validate_keyframes(data, path, name=clip.name)
    if errors:
        e = errors[0]
        raise KeyframeError(f"not written: {e.message}", path=path, item=clip.name)
    directory = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".xml", dir=directory)
    except OSError as e:
        raise InputFileError(f"cannot write: {e.strerror or e}", path=path) from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        # mkstemp creates the file private; a lexicon file should be as readable as before.
        try:
            mode = os.stat(path).st_mode & 0o777
        except OSError:
            mode = 0o644
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException as e:  # Ctrl-C too: no temporary file is left in the lexicon
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(e, OSError):
            raise InputFileError(f"cannot write: {e.strerror or e}", path=path) from None
        raise
