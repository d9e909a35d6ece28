"""Authoring tools: hand geometry by forward kinematics, the pose tool, sign preview and the
contact sheet. The library never prints; the CLI (``signtrans pose``, ``signtrans preview``,
``signtrans lexicon sheet``) is built on these functions.

* :func:`hand_geometry` and :func:`finger_states` read a pose the way a reviewer reads a photo:
  where each fingertip is and whether each finger is extended, curled, hooked or bent, from
  the joint positions that forward kinematics gives (the lexicon tests use them too).
* :func:`pose_keyframe` turns command-line style settings (a handshape, joint angles, a hand
  placement) into a one-keyframe :class:`~signtrans.lexicon.keyframes.Clip`;
  :func:`keyframe_xml` writes it as the XML to paste into a sign file.
* :func:`render_pose_still`, :func:`preview_clip` and :func:`contact_sheet` render.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from .errors import OptionError

if TYPE_CHECKING:
    from .character.model import Skeleton
    from .lexicon.keyframes import Clip
    from .lexicon.lexicon import Lexicon

__all__ = [
    "DIGITS",
    "HandGeometry",
    "hand_geometry",
    "finger_states",
    "joint_bends",
    "pose_keyframe",
    "keyframe_xml",
    "clip_pose",
    "render_pose_still",
    "shown_at_fingerspelling_place",
    "posed_hand",
    "preview_clip",
    "contact_sheet",
    "resolve_handshapes",
    "sheet_entries",
    "SHEET_GROUPS",
    "imported_entries",
    "signwriting_tile",
    "signwriting_sheet",
    "key_poses",
    "sentence_sheet",
    "vocabulary",
    "VocabularyEntry",
    "VOCABULARY_KINDS",
]

#: The digits in the order of the hand tables: thumb, index, middle, ring, little.
DIGITS = ("Palec", "UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")
#: The distal segment has no child joint to end at; its length is taken as this fraction of
#: the middle segment (anatomy.md: distal ≈ 0.6–0.9 × middle, thumb ≈ 0.7 × proximal).
DISTAL_RATIO = 0.8


@dataclass(frozen=True)
class HandGeometry:
    """One hand's joints in its own frame, from forward kinematics.

    Coordinates are metres in the wrist's frame: ``x`` toward the thumb side (radial), ``y``
    from the wrist toward the fingers, ``z`` out of the palm (palmar) for the right hand; the
    left hand is mirrored (x negated) so that both read the same.

    Attributes:
        points: ``(5, 4, 3) float64``: per digit (thumb, index, middle, ring, little) the
            joints A, B, C and the tip.
        wrist: ``(3,)`` the wrist joint (the origin, kept for clarity).
    """

    points: np.ndarray
    wrist: np.ndarray

    @property
    def tips(self) -> np.ndarray:
        """``(5, 3)`` fingertip positions."""
        return self.points[:, 3, :]

    def segments(self) -> np.ndarray:
        """``(5, 3, 2, 3)`` the three segments of each digit as point pairs."""
        return np.stack([self.points[:, :-1, :], self.points[:, 1:, :]], axis=2)


def hand_geometry(skeleton: Skeleton, pose, hand: str = "P") -> HandGeometry:
    """The joints and fingertips of ``hand`` for a keyframe-relative ``pose``.

    ``pose`` is a mapping bone → ``(4,)`` ``w x y z`` (missing bones at rest) or a ``(n, 4)``
    array, as :func:`signtrans.character.kinematics.local_rotations` takes it.
    """
    from . import rotation
    from .character.kinematics import absolute_transforms, local_rotations

    q = local_rotations(skeleton, pose)
    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation, q)
    wrist_i = skeleton.index(f"{hand}Zapesti")
    inv = rotation.conjugate(abs_q[wrist_i])
    origin = abs_t[wrist_i]

    def local(p: np.ndarray) -> np.ndarray:
        v = rotation.rotate(inv, p - origin)
        return v * np.array([-1.0, 1.0, 1.0]) if hand == "L" else v

    points = np.zeros((5, 4, 3))
    for d, digit in enumerate(DIGITS):
        ids = [skeleton.index(f"{hand}{digit}{j}") for j in "ABC"]
        joints = abs_t[ids]
        distal = DISTAL_RATIO * np.linalg.norm(joints[2] - joints[1])
        # A bone's local Y runs along it (anatomy.py), so the tip lies along C's Y axis.
        tip = joints[2] + rotation.rotate(abs_q[ids[2]], np.array([0.0, distal, 0.0]))
        points[d, :3] = [local(p) for p in joints]
        points[d, 3] = local(tip)
    return HandGeometry(points, np.zeros(3))


def joint_bends(geometry: HandGeometry) -> np.ndarray:
    """``(5, 3)`` degrees each digit bends at its joints A, B, C, from the joint positions.

    For a finger, A's bend is measured from the hand's long axis (``y``), the others between
    successive segments; for the thumb, A is left 0 (its base joint moves the whole ray) and
    B, C are the bends between its segments. Unsigned: a bend is a bend.
    """
    out = np.zeros((5, 3))
    for d in range(5):
        p = geometry.points[d]
        segs = np.diff(p, axis=0)
        segs /= np.linalg.norm(segs, axis=1, keepdims=True)
        before = [np.array([0.0, 1.0, 0.0]), segs[0], segs[1]]
        for j in range(3):
            if d == 0 and j == 0:
                continue
            c = float(np.clip(np.dot(before[j], segs[j]), -1.0, 1.0))
            out[d, j] = np.degrees(np.arccos(c))
    return out


def finger_states(geometry: HandGeometry) -> str:
    """One letter per digit (thumb first): ``E`` extended, ``C`` curled, ``H`` hooked, ``B``
    bent at the knuckle only, ``c`` anything between (curved, rounded); the thumb is ``E``
    when straight and away from the palm, else ``f`` (folded: across, holding, opposed)."""
    bends = joint_bends(geometry)
    out = []
    tb = bends[0]
    tip = geometry.tips[0]
    # A straight thumb beside the index (Czech A) or stretched out (L, Y) counts as extended;
    # one bent over the palm, or standing out in front of it toward the fingertips (O, F),
    # does not.
    straight = tb[1] < 30 and tb[2] < 30
    in_front = tip[2] > 0.035
    out.append("E" if straight and not in_front else "f")
    for d in range(1, 5):
        mcp, pip, dip = bends[d]
        if mcp < 25 and pip < 25 and dip < 30:
            out.append("E")
        elif mcp >= 55 and pip >= 70:
            out.append("C")
        elif mcp < 35 and pip >= 60:
            out.append("H")
        elif mcp >= 55 and pip < 30:
            out.append("B")
        else:
            out.append("c")
    return "".join(out)


# --------------------------------------------------------------------------- the pose tool


def _angles_rotation(bone: str, flex: float, spread: float, twist: float) -> np.ndarray:
    from .character.anatomy import anatomical_rotation
    from .lexicon.keyframes import KNOWN_BONES

    if bone not in KNOWN_BONES:
        raise OptionError(f"unknown bone {bone!r} (bones are named like PUKazovacekA, LPaze)")
    return anatomical_rotation(bone, flex, spread, twist)


def pose_keyframe(
    *,
    handshapes: dict[str, str] | None = None,
    angles: list[tuple[str, float, float, float]] | tuple = (),
    places: list[dict] | tuple = (),
    base: Clip | None = None,
    time_ms: float = 300.0,
    hold_ms: float = 0.0,
    gloss: str = "POSE",
) -> Clip:
    """A one-keyframe clip from pose-tool settings (what ``signtrans pose`` builds).

    Args:
        handshapes: hand (``"P"``/``"L"``) → handshape name.
        angles: ``(bone, flex, spread, twist)`` in degrees, applied after the handshapes.
        places: dicts with ``hand`` and any of ``location``, ``offset`` (3 numbers, metres),
            ``palm``, ``fingers`` (a direction name or 3 numbers), as in ``<place>``.
        base: a clip to start from: its keyframes are merged (later keys override earlier
            ones) into the starting pose.
        time_ms, hold_ms: the keyframe's ``time`` and ``hold``.

    Raises:
        OptionError: an unknown bone, hand, site or direction.
    """
    from .lexicon.keyframes import DIRECTIONS, HANDS, SITES, Clip, HandPlacement, Keyframe

    rotations: dict[str, np.ndarray] = {}
    shapes: dict[str, str] = {}
    placements: dict[str, HandPlacement] = {}
    if base is not None:
        for k in base.keyframes:
            shapes.update(k.handshapes)
            rotations.update({b: np.asarray(q, float) for b, q in k.rotations.items()})
            placements.update({p.hand: p for p in k.placements})
    for hand, name in (handshapes or {}).items():
        if hand not in HANDS:
            raise OptionError(f"unknown hand {hand!r}: P (right) or L (left)")
        shapes[hand] = name
        for b in [b for b in rotations if b.startswith(hand) and b[1:].startswith(DIGITS)]:
            del rotations[b]  # the named shape replaces the fingers, as in a keyframe file
    for bone, flex, spread, twist in angles:
        rotations[bone] = _angles_rotation(bone, float(flex), float(spread), float(twist))

    def direction(value, what: str):
        if value is None:
            return None
        if isinstance(value, str) and value in DIRECTIONS:
            return np.array(DIRECTIONS[value], float)
        try:
            v = np.array([float(c) for c in (value.split() if isinstance(value, str) else value)])
        except ValueError:
            v = np.zeros(0)
        if v.shape != (3,) or not np.all(np.isfinite(v)) or not np.linalg.norm(v) > 0:
            raise OptionError(f"{what} {value!r}: a direction ({', '.join(DIRECTIONS)}) or "
                              "three numbers")
        return v / np.linalg.norm(v)

    for spec in places:
        hand = spec.get("hand", "P")
        if hand not in HANDS:
            raise OptionError(f"unknown hand {hand!r}: P (right) or L (left)")
        location = spec.get("location")
        if location is not None and location not in SITES:
            raise OptionError(f"unknown body site {location!r}; one of {', '.join(SITES)}")
        offset = spec.get("offset")
        try:
            off = (np.zeros(3) if offset is None else
                   np.array([float(c) for c in (offset.split() if isinstance(offset, str)
                                                 else offset)]))
        except ValueError:
            off = np.zeros(0)
        if off.shape != (3,) or not np.all(np.isfinite(off)):
            raise OptionError(f"offset {offset!r}: three numbers in metres")
        if location is None and offset is None:
            raise OptionError("a hand placement needs a location, an offset, or both")
        placements[hand] = HandPlacement(hand, location, off,
                                         direction(spec.get("palm"), "palm"),
                                         direction(spec.get("fingers"), "fingers"))
    key = Keyframe(time=time_ms / 1000.0, rotations=rotations, hold=hold_ms / 1000.0,
                   handshapes=shapes, placements=tuple(placements.values()))
    return Clip(gloss, (key,), None, {"gloss": gloss})


def _number_text(x: float) -> str:
    x = round(float(x), 3)
    return f"{x:.3f}".rstrip("0").rstrip(".") if x else "0"


def keyframe_xml(clip: Clip, *, indent: str = "  ") -> str:
    """The keyframes of ``clip`` as XML to paste into a sign file: handshapes by name, joint
    rotations as ``<angles>`` in degrees (rounded to 0.001°), placements as ``<place>``."""
    from xml.sax.saxutils import quoteattr

    from .character.anatomy import to_angles
    from .lexicon.keyframes import DIRECTIONS

    def dirname(v) -> str:
        t = tuple(float(c) for c in v)
        for name, d in DIRECTIONS.items():
            if np.allclose(t, d):
                return name
        return " ".join(_number_text(c) for c in t)

    lines = []
    for k in clip.keyframes:
        attrs = f' time="{_number_text(k.time * 1000)}"'
        if k.hold:
            attrs += f' hold="{_number_text(k.hold * 1000)}"'
        if k.ease:
            attrs += f" ease={quoteattr(k.ease)}"
        lines.append(f"{indent}<keyframe{attrs}>")
        for hand, name in k.handshapes.items():
            lines.append(f"{indent * 2}<handshape hand={quoteattr(hand)} name={quoteattr(name)}/>")
        for bone, q in k.rotations.items():
            flex, spread, twist = to_angles(bone, np.asarray(q, float))
            extra = "".join(f' {n}="{_number_text(v)}"' for n, v in
                            (("spread", spread), ("twist", twist)) if round(v, 3))
            lines.append(f'{indent * 2}<angles boneName="{bone}" flex="{_number_text(flex)}"'
                         f"{extra}/>")
        for p in k.placements:
            attrs = f' hand="{p.hand}"'
            if p.location is not None:
                attrs += f' location="{p.location}"'
            if p.location is None or np.any(np.asarray(p.offset) != 0):
                attrs += f' offset="{" ".join(_number_text(c) for c in p.offset)}"'
            if p.palm is not None:
                attrs += f' palm="{dirname(p.palm)}"'
            if p.fingers is not None:
                attrs += f' fingers="{dirname(p.fingers)}"'
            lines.append(f"{indent * 2}<place{attrs}/>")
        lines.append(f"{indent}</keyframe>")
    return "\n".join(lines) + "\n"


def resolve_handshapes(clip: Clip, lexicon: Lexicon) -> Clip:
    """``clip`` with its named handshapes expanded into finger rotations from ``lexicon``
    (for a file being authored outside it): :meth:`Lexicon.resolve`, the lexicon's own path."""
    return lexicon.resolve(clip)


def _timeline_of(clip: Clip, skeleton, sites, speed: float = 1.0):
    from .lexicon.plan import PlanItem
    from .motion import Timeline

    item = PlanItem(clip.name, "sign", (0, 1), surface=clip.name, clips=(clip.name,))
    return Timeline.build([(item, [clip])], skeleton, sites=sites, speed=speed)


def clip_pose(clip: Clip, skeleton, sites, key: int = 0) -> np.ndarray:
    """``(n_bones, 4)`` the pose of the resolved ``clip`` at its keyframe ``key`` (after the
    motion stage's IK), played from the rest pose: the sign's *key pose* for a thumbnail."""
    timeline = _timeline_of(clip, skeleton, sites)
    for ref in timeline.keys:
        if ref.role == "keyframe" and ref.keyframe == min(key, len(clip.keyframes) - 1):
            return np.asarray(timeline.key_poses[ref.key])
    return np.asarray(timeline.pose_at(timeline.duration / 2))


def _write_image(frame: np.ndarray, path: str | os.PathLike[str]) -> None:
    """Write an ``(h, w, 3|4) uint8`` image atomically; the output stage's still writer, so
    the extension, the folder and a directory in the way are checked as for ``--still``."""
    from .output import write_still

    write_still(frame, path)


class _Scene:
    """The avatar, its sites and a renderer, created once for many stills."""

    def __init__(self, model_cfg=None, size=(640, 480), camera="front", framing=None,
                 azimuth=None, elevation=None, distance=None, background="#d9dde3",
                 samples: int = 4) -> None:
        from . import paths
        from .character.cal3d import load_model
        from .character.sites import load_sites
        from .render import Renderer
        from .render.camera import Camera

        cfg = model_cfg or paths.default_model_cfg()
        self.model = load_model(cfg)
        self.sites = load_sites(self.model) if model_cfg is None else load_sites(cfg)
        w, h = size
        if framing == HAND_CLOSE_UP:
            # Letters and handshapes are read from the hand alone: orbit the place where the
            # dominant hand fingerspells, close enough that the fingers fill the tile.
            from .character.sites import site_position

            target = site_position(self.sites["fingerspelling"], "P", self.model.skeleton)
            az = 0.0 if azimuth is None else azimuth
            cam = Camera.orbit(target, distance or 0.55, az, elevation or 0.0)
        else:
            cam = Camera.preset(camera, self.model, aspect=w / h, azimuth=azimuth,
                                elevation=elevation, distance=distance, framing=framing)
        self.renderer = Renderer(self.model, w, h, camera=cam, samples=samples,
                                 background=background)
        self._orbit = (azimuth, elevation, distance)

    def look_at_hand(self, pose: np.ndarray, hand: str) -> None:
        """Aim the close-up at ``hand`` (``"P"``/``"L"``) where ``pose`` puts it: the middle
        of its wrist and finger joints."""
        from .character.kinematics import joint_positions
        from .render.camera import Camera

        names = self.model.skeleton.names
        bones = [i for i, n in enumerate(names)
                 if n == hand + "Zapesti" or (n[:1] == hand and n[1:].startswith(DIGITS))]
        if not bones:
            return  # an avatar without that hand's bones: keep the fingerspelling place
        target = joint_positions(self.model.skeleton, pose)[bones].mean(axis=0)
        azimuth, elevation, distance = self._orbit
        self.renderer.camera = Camera.orbit(target, distance or 0.55, azimuth or 0.0,
                                            elevation or 0.0)

    def render(self, pose: np.ndarray) -> np.ndarray:
        from .character.kinematics import pose_transforms

        return self.renderer.render(pose_transforms(self.model.skeleton, pose))

    def close(self) -> None:
        self.renderer.release()


#: Where a handshape shown on its own is held: the fingerspelling place, palm to the viewer,
#: fingers up (as on the contact sheet).
SHOW_PLACE = {"location": "fingerspelling", "palm": "forward", "fingers": "up"}
_ARM = ("Rameno", "Paze", "Predlokti", "Zapesti")


def shown_at_fingerspelling_place(clip: Clip) -> Clip:
    """``clip`` with each hand that has a handshape but neither a placement nor arm angles
    held up at :data:`SHOW_PLACE`: a handshape alone is shown where a reader looks for one.

    In a sign file such a keyframe only changes the fingers and leaves the arm where the sign
    put it; a still of it from the rest pose would show the hand hanging below the frame.
    """
    from dataclasses import replace

    from .lexicon.keyframes import DIRECTIONS, HandPlacement

    keys = []
    for k in clip.keyframes:
        placed = {p.hand for p in k.placements}
        extra = tuple(
            HandPlacement(hand, SHOW_PLACE["location"], np.zeros(3),
                          np.array(DIRECTIONS[SHOW_PLACE["palm"]], float),
                          np.array(DIRECTIONS[SHOW_PLACE["fingers"]], float))
            for hand in sorted(k.handshapes)
            if hand not in placed and not any(b.startswith(hand) and b[1:] in _ARM
                                              for b in k.rotations))
        keys.append(replace(k, placements=k.placements + extra) if extra else k)
    return replace(clip, keyframes=tuple(keys))


def posed_hand(clip: Clip, default: str = "P") -> str:
    """The hand a pose is about: the first placed one, else one with a handshape (``default``
    if it has one), else ``default``."""
    k = clip.keyframes[0] if clip.keyframes else None
    if k is not None and k.placements:
        return k.placements[0].hand
    if k is not None and k.handshapes and default not in k.handshapes:
        return sorted(k.handshapes)[0]
    return default


def render_pose_still(
    clip: Clip,
    out_path: str | os.PathLike[str],
    *,
    lexicon: Lexicon | None = None,
    model_cfg=None,
    size: tuple[int, int] = (640, 480),
    camera: str = "front",
    framing: str | None = "signing",
    azimuth: float | None = None,
    elevation: float | None = None,
    distance: float | None = None,
    key: int = 0,
    hand: str | None = None,
) -> None:
    """Render ``clip``'s keyframe ``key`` (handshapes from ``lexicon``, the bundled one by
    default; placements through the IK) to an image file, from any camera.

    A hand with a handshape and nothing that places it is shown at the fingerspelling place
    (:func:`shown_at_fingerspelling_place`). The ``hand`` close-up framing
    (:data:`HAND_CLOSE_UP`) looks at ``hand`` (default :func:`posed_hand`) where the pose
    puts it.
    """
    from . import paths
    from .lexicon import Lexicon

    lexicon = lexicon or Lexicon.load(paths.default_lexicon_dir())
    shown = shown_at_fingerspelling_place(clip)
    scene = _Scene(model_cfg, size, camera, framing, azimuth, elevation, distance)
    try:
        pose = clip_pose(resolve_handshapes(shown, lexicon), scene.model.skeleton, scene.sites,
                         key)
        if framing == HAND_CLOSE_UP:
            scene.look_at_hand(pose, hand or posed_hand(shown))
        _write_image(scene.render(pose), out_path)
    finally:
        scene.close()


def preview_clip(
    path: str | os.PathLike[str],
    out_path: str | os.PathLike[str],
    *,
    lexicon_dir=None,
    model_cfg=None,
    settings=None,
    speed: float = 1.0,
    progress=None,
):
    """Play one keyframe file on its own, from the rest pose and back, into ``out_path``
    (GIF, video or image sequence, by extension). Returns the pipeline's ``RenderResult``."""
    from .lexicon.keyframes import read_keyframes
    from .pipeline import Pipeline, RenderSettings, TranslateOptions

    pipe = Pipeline(lexicon_dir, model_cfg, TranslateOptions(speed=speed))
    try:
        clip = resolve_handshapes(read_keyframes(path), pipe.lexicon)
        timeline = _timeline_of(clip, pipe.model.skeleton, pipe.sites, speed)
        return pipe.render_timeline(timeline, out_path, settings or RenderSettings(),
                                    progress=progress)
    finally:
        pipe.close()


# ------------------------------------------------------------------------- contact sheet

#: The groups of a contact sheet, in order, and the framing their thumbnails use.
#: A close-up of the dominant hand at the fingerspelling place (not a renderer framing).
HAND_CLOSE_UP = "hand"

SHEET_GROUPS = {"handshapes": HAND_CLOSE_UP, "letters": HAND_CLOSE_UP,
                "letters-two-handed": "signing", "numbers": "signing", "signs": "signing"}


_FONTS = ("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
          "/usr/share/fonts/TTF/DejaVuSans.ttf", "/Library/Fonts/Arial Unicode.ttf")


def _label(tile: np.ndarray, text: str, height: int) -> np.ndarray:
    """The tile with ``text`` drawn in a band under it (no label if no font renders)."""
    import OpenImageIO as oiio

    h, w, _ = tile.shape
    buf = oiio.ImageBuf(oiio.ImageSpec(w, height, 3, oiio.FLOAT))
    oiio.ImageBufAlgo.fill(buf, (0.12, 0.13, 0.15))
    size = max(9, int(height * 0.62))
    # DejaVu has the Czech letters; without it OpenImageIO's own font is tried, and with no
    # font at all the band stays empty (the sheet's order still identifies the entries).
    for font in (*_FONTS, ""):
        if font and not os.path.exists(font):
            continue
        if oiio.ImageBufAlgo.render_text(buf, 4, int(height * 0.78), text, size, font,
                                         (1.0, 1.0, 1.0)):
            break
        buf.geterror()  # clear it, or OpenImageIO complains on stderr when buf is freed
    band = (np.clip(buf.get_pixels(oiio.FLOAT), 0, 1) * 255 + 0.5).astype(np.uint8)
    return np.concatenate([tile, band.reshape(height, w, 3)], axis=0)


def sheet_entries(lexicon: Lexicon, only: str | None = None) -> list[tuple[str, str]]:
    """``(group, gloss)`` of every handshape, letter, number and sign, in sheet order."""
    if only is not None and only not in SHEET_GROUPS:
        raise OptionError(f"unknown sheet group {only!r}; one of {', '.join(SHEET_GROUPS)}")
    out: list[tuple[str, str]] = []
    groups = [only] if only else list(SHEET_GROUPS)
    for group in groups:
        if group == "handshapes":
            names = sorted(lexicon.handshapes)
        elif group == "letters":
            # the generic repeat movement "+" has no shape of its own to show
            names = sorted(g for g in lexicon.letters if g != "+")
        elif group == "letters-two-handed":
            # the second alphabet, where the lexicon has one (both hands: the signing framing)
            from .lexicon.lexicon import ALPHABETS

            folder = lexicon.directory / ALPHABETS["two-handed"]
            names = sorted(p.stem for p in folder.glob("*.xml")) if folder.is_dir() else []
        elif group == "numbers":
            names = sorted(lexicon.numbers, key=lambda g: (len(g), g))
        else:
            names = sorted(g for g, e in lexicon.entries.items() if e.kind == "sign")
        out += [(group, n) for n in names]
    return out


#: The entry kinds :func:`vocabulary` lists, in its order.
VOCABULARY_KINDS = ("sign", "compound", "number", "letter")


@dataclass(frozen=True)
class VocabularyEntry:
    """One lexicon entry as ``signtrans lexicon list`` shows it.

    Attributes:
        gloss, kind: the entry's gloss and kind (:data:`VOCABULARY_KINDS`).
        lemmas: the lemmas (multi-word ones joined by spaces) that the index maps to it.
        source: where the form comes from (the file's ``source``; for a compound, its parts).
        confidence: ``H``, ``M`` or ``L`` (a compound: its least sure part), or ``""``.
        note: the file's ``note`` (``"provisional"`` for a placeholder), or ``""``.
        parts: a compound's parts, in order.
        path: the keyframe file, relative to the lexicon folder (``""`` for a compound).
    """

    gloss: str
    kind: str
    lemmas: tuple[str, ...]
    source: str
    confidence: str
    note: str = ""
    parts: tuple[str, ...] = ()
    path: str = ""

    def to_json(self) -> dict:
        return {"gloss": self.gloss, "kind": self.kind, "lemmas": list(self.lemmas),
                "source": self.source, "confidence": self.confidence, "note": self.note,
                "parts": list(self.parts), "file": self.path}


def vocabulary(lexicon: Lexicon, kinds: tuple[str, ...] = VOCABULARY_KINDS
               ) -> list[VocabularyEntry]:
    """Every entry of ``kinds``, kind by kind in :data:`VOCABULARY_KINDS` order, each kind by
    gloss, with the source and confidence its file records.

    Raises:
        OptionError: an unknown kind.
        LexiconError, KeyframeError: an entry's file is missing or invalid (naming it).
    """
    from .lexicon.keyframes import CONFIDENCES

    unknown = [k for k in kinds if k not in VOCABULARY_KINDS]
    if unknown:
        raise OptionError(f"unknown entry kind {unknown[0]!r}; one of "
                          f"{', '.join(VOCABULARY_KINDS)}")
    by_kind: dict[str, list] = {k: [] for k in VOCABULARY_KINDS}
    for entry in lexicon.entries.values():
        if entry.kind in kinds and entry.gloss != "+":  # "+": the repeat movement, no letter
            by_kind[entry.kind].append(entry)
    sure = {c: i for i, c in enumerate(CONFIDENCES)}
    out = []
    for kind in VOCABULARY_KINDS:
        order = (lambda e: (len(e.gloss), e.gloss)) if kind == "number" else (lambda e: e.gloss)
        for entry in sorted(by_kind[kind], key=order):
            lemmas = tuple(" ".join(key) for key in entry.lemmas)
            if entry.kind == "compound":
                leaves = lexicon.leaves(entry.gloss)
                levels = [lexicon.clip(g).metadata.get("confidence", "") for g in set(leaves)]
                known = [c for c in levels if c in sure]
                confidence = max(known, key=sure.get) if known else ""
                out.append(VocabularyEntry(entry.gloss, kind, lemmas,
                                           "compound of " + " ".join(entry.parts), confidence,
                                           parts=entry.parts))
                continue
            meta = lexicon.clip(entry.gloss).metadata
            path = os.path.relpath(entry.path, lexicon.directory) if entry.path else ""
            out.append(VocabularyEntry(entry.gloss, kind, lemmas, meta.get("source", ""),
                                       meta.get("confidence", ""), meta.get("note", ""),
                                       path=path.replace(os.sep, "/")))
    return out


def _tile_grid(tiles: list[np.ndarray], columns: int) -> np.ndarray:
    """Equal ``(h, w, 3) uint8`` tiles laid out row by row on a dark ground."""
    columns = max(1, min(columns, len(tiles)))
    rows = -(-len(tiles) // columns)
    th, tw, _ = tiles[0].shape
    sheet = np.full((rows * th, columns * tw, 3), 40, np.uint8)
    for i, t in enumerate(tiles):
        r, c = divmod(i, columns)
        sheet[r * th:(r + 1) * th, c * tw:(c + 1) * tw] = t
    return sheet


def contact_sheet(
    lexicon: Lexicon,
    out_path: str | os.PathLike[str],
    *,
    model_cfg=None,
    only: str | None = None,
    tile: tuple[int, int] = (160, 160),
    columns: int = 12,
    progress=None,
) -> int:
    """Render a thumbnail per handshape, letter, number and sign at its key pose, labelled
    with its gloss, into one image; returns the number of thumbnails.

    A handshape is shown on the right hand at the fingerspelling place, palm to the viewer;
    the others play their first keyframe through the motion stage (handshapes, IK). With
    ``only`` one group (``handshapes``, ``letters``, ``letters-two-handed``, ``numbers``,
    ``signs``); the two-handed letters show their hold, labelled ``A (2h)``.
    """
    entries = sheet_entries(lexicon, only)
    if not entries:
        raise OptionError("the lexicon has nothing to show")
    w, h = tile
    label_h = max(12, h // 8)
    scenes: dict[str, _Scene] = {}
    tiles = []
    two_handed = None
    try:
        for i, (group, gloss) in enumerate(entries):
            framing = SHEET_GROUPS[group]
            if framing not in scenes:
                scenes[framing] = _Scene(model_cfg, (w, h), "front", framing, samples=0)
            scene = scenes[framing]
            if group == "handshapes":
                clip = pose_keyframe(handshapes={"P": gloss}, gloss=gloss, places=[
                    {"hand": "P", "location": "fingerspelling", "palm": "forward",
                     "fingers": "up"}])
                clip = resolve_handshapes(clip, lexicon)
            elif group == "letters-two-handed":
                if two_handed is None:
                    two_handed = lexicon.with_alphabet("two-handed")
                clip = two_handed.clip(gloss)
                # a recorded letter's first key is where the hands arrive; show its hold
                held = max(clip.keyframes, key=lambda k: k.hold)
                clip = replace(clip, keyframes=(held,))
            else:
                clip = lexicon.clip(gloss)
            pose = clip_pose(clip, scene.model.skeleton, scene.sites)
            label = f"{gloss} (2h)" if group == "letters-two-handed" else gloss
            tiles.append(_label(scene.render(pose)[..., :3], label, label_h))
            if progress:
                progress(i + 1, len(entries))
    finally:
        for scene in scenes.values():
            scene.close()
    _write_image(_tile_grid(tiles, columns), out_path)
    return len(tiles)


def sentence_sheet(
    text: str,
    out_path: str | os.PathLike[str],
    *,
    lexicon_dir=None,
    model_cfg=None,
    tile: tuple[int, int] = (200, 200),
    columns: int = 8,
    framing: str = "signing",
) -> int:
    """A contact sheet of a translation: one frame at every keyframe of every sign and
    letter, labelled with its clip's gloss, in signing order (to check that each sign and
    letter reads distinctly). Returns the number of frames."""
    from .pipeline import Pipeline

    pipe = Pipeline(lexicon_dir, model_cfg)
    try:
        items = pipe.plan(text)
        timeline = pipe.timeline(items)
        names = [[c.name for c in pipe.lexicon.clips_for(item)] for item in items]
        scene = _Scene(model_cfg, tile, "front", framing, samples=0)
        try:
            tiles = []
            times = timeline.times
            for ref in timeline.keys:
                if ref.role != "keyframe":
                    continue
                label = f"{names[ref.item][ref.clip]} {ref.keyframe + 1}"
                pose = np.asarray(timeline.pose_at(float(times[ref.key])))
                tiles.append(_label(scene.render(pose)[..., :3], label, max(12, tile[1] // 10)))
        finally:
            scene.close()
    finally:
        pipe.close()
    if not tiles:
        raise OptionError(f"{text!r}: nothing is signed")
    _write_image(_tile_grid(tiles, columns), out_path)
    return len(tiles)


# ---------------------------------------------------------------- SignWriting beside the avatar


def imported_entries(lexicon: Lexicon, glosses=None) -> list[tuple[str, str]]:
    """``(gloss, fsw)`` of every entry imported from SignWriting (its file keeps ``fsw=``),
    by gloss, or of ``glosses`` in that order.

    Raises:
        OptionError: a gloss given is not an imported entry.
    """
    out = []
    names = list(glosses) if glosses else sorted(
        g for g, e in lexicon.entries.items() if e.kind in ("sign", "number"))
    for gloss in names:
        entry = lexicon.entries.get(gloss)
        fsw = None
        if entry is not None and entry.path is not None and entry.kind in ("sign", "number"):
            fsw = lexicon._read(entry.path, gloss).metadata.get("fsw")
        if fsw:
            out.append((gloss, fsw))
        elif glosses:
            raise OptionError(f"{gloss}: not an entry imported from SignWriting (no fsw=)")
    return out


def signwriting_tile(fsw: str, size: tuple[int, int]) -> np.ndarray:
    """``(h, w, 3) uint8``: the sign drawn by the ``signwriting`` package's visualizer (its
    Sutton SignWriting fonts ship in the wheel), scaled to fit ``size`` on white."""
    try:
        from PIL import Image
    except ImportError as e:
        raise OptionError(f"the SignWriting picture needs the 'signwriting' package: pip "
                          f"install signwriting ({e})") from None
    from .importers.fsw import signwriting_visualizer

    w, h = size
    sign = signwriting_visualizer().signwriting_to_image(fsw.split())
    scale = min((w - 8) / max(1, sign.width), (h - 8) / max(1, sign.height), 3.0)
    sign = sign.resize((max(1, int(sign.width * scale)), max(1, int(sign.height * scale))),
                       Image.LANCZOS)
    ground = Image.new("RGB", (w, h), (255, 255, 255))
    ground.paste(sign, ((w - sign.width) // 2, (h - sign.height) // 2), sign)
    return np.asarray(ground, dtype=np.uint8)


def key_poses(clip: Clip, skeleton, sites) -> list[np.ndarray]:
    """``(n_bones, 4)`` pose at each keyframe of the resolved ``clip``, played from rest."""
    timeline = _timeline_of(clip, skeleton, sites)
    poses = {ref.keyframe: np.asarray(timeline.key_poses[ref.key])
             for ref in timeline.keys if ref.role == "keyframe"}
    return [poses[i] for i in sorted(poses)]


def signwriting_sheet(
    lexicon: Lexicon,
    out_path: str | os.PathLike[str],
    *,
    glosses=None,
    model_cfg=None,
    tile: tuple[int, int] = (160, 160),
    frames: int = 4,
    progress=None,
) -> int:
    """One row per entry imported from SignWriting: the SignWriting picture, then the avatar
    at up to ``frames`` of its keyframes (the first, the last and evenly between), each
    labelled, so anyone can compare the two. Returns the number of rows."""
    entries = imported_entries(lexicon, glosses)
    if not entries:
        raise OptionError("the lexicon has no entries imported from SignWriting")
    w, h = tile
    label_h = max(12, h // 8)
    scene = _Scene(model_cfg, (w, h), "front", "signing", samples=0)
    rows = []
    try:
        for n, (gloss, fsw) in enumerate(entries):
            clip = lexicon.clip(gloss)
            poses = key_poses(clip, scene.model.skeleton, scene.sites)
            count = min(frames, len(poses))
            picks = sorted({round(i * (len(poses) - 1) / max(1, count - 1))
                            for i in range(count)})
            row = [_label(signwriting_tile(fsw, tile), gloss, label_h)]
            for i in picks:
                row.append(_label(scene.render(poses[i])[..., :3], f"{gloss} {i + 1}/"
                                  f"{len(poses)}", label_h))
            while len(row) < frames + 1:
                row.append(np.full_like(row[0], 40))
            rows.append(np.concatenate(row, axis=1))
            if progress:
                progress(n + 1, len(entries))
    finally:
        scene.close()
    _write_image(np.concatenate(rows, axis=0), out_path)
    return len(rows)
