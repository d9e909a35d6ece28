"""The International SignWriting Alphabet (ISWA 2010) as the FSW importer needs it.

An FSW symbol key ``S14c20`` is a *base* (``S14c``, one of 652), a *fill* (``2``, 0–5) and a
*rotation* (``0``, 0–f). What a base means comes from its ISWA 2010 symbol id
(``01-05-001-01``: category 01 hands, group 05 "five fingers", …) and name ("Five Fingers
Spread"), read from ``iswa2010.tsv`` beside this module (sources in its header and in
``docs/signwriting.md``). This module turns a key into a :class:`Symbol` that says which class
of ISWA symbol it is (hand, contact, finger movement, arrow, dynamics, head, face, body,
location, punctuation) and, for hands, arrows and contacts, what the importer reads from it.

The tables here are the ones ``docs/signwriting.md`` documents; a test compares the two.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

__all__ = [
    "Symbol",
    "SymbolTable",
    "symbol_table",
    "HAND_SHAPES",
    "GROUP_SHAPES",
    "APPROXIMATE_SHAPES",
    "handshape_of",
    "hand_group",
    "hand_directions",
    "ARROW_SIZES",
    "Arrow",
    "arrow_of",
    "CONTACTS",
    "DYNAMICS",
]

_TABLE = Path(__file__).with_name("iswa2010.tsv")

#: ISWA 2010 category (first field of the symbol id) → symbol class of this importer.
_CATEGORY_KIND = {"01": "hand", "02": "movement", "03": "dynamics", "04": "head",
                  "05": "body", "06": "location", "07": "punctuation"}


@dataclass(frozen=True)
class Symbol:
    """One symbol of a sign.

    Attributes:
        key: the FSW key (``"S14c20"``).
        base: its base (``"S14c"``).
        fill: 0–5. Hands: 0–2 wall plane, 3–5 floor plane; 0/3 palm toward the signer (or up),
            1/4 palm sideways, 2/5 the back of the hand toward the signer (or palm down).
            Arrows: 0 the right hand's, 1 the left hand's, 2 both hands'.
        rotation: 0–15: 0–7 counter-clockwise in 45° steps from "up" on the page, 8–15 the
            mirror images (clockwise); for hands 0–7 is the right hand and 8–15 the left.
        kind: ``hand``, ``contact``, ``finger``, ``arrow``, ``dynamics``, ``head``, ``face``,
            ``body``, ``location`` or ``punctuation``.
        symid: the ISWA 2010 symbol id of the base (``"01-05-001-01"``).
        name: the base's ISWA name (``"Five Fingers Spread"``).
        x, y: the top-left corner in the sign box (FSW coordinates, pixels, y down).
        width, height: the glyph's size in pixels (from the Sutton SignWriting font).
    """

    key: str
    base: str
    fill: int
    rotation: int
    kind: str
    symid: str
    name: str
    x: int
    y: int
    width: int
    height: int

    @property
    def centre(self) -> tuple[float, float]:
        """``(x, y)`` of the glyph's centre, in FSW pixels."""
        return self.x + self.width / 2.0, self.y + self.height / 2.0

    @property
    def mirrored(self) -> bool:
        """Rotations 8–15: a hand symbol is the left hand, an arrow turns clockwise."""
        return self.rotation >= 8


class SymbolTable:
    """The 652 ISWA 2010 bases: FSW base → ``(symbol id, name)``."""

    def __init__(self, rows: dict[str, tuple[str, str]]) -> None:
        self.rows = rows

    def describe(self, base: str) -> tuple[str, str] | None:
        """``(symid, name)`` of a base, or ``None`` for a base ISWA 2010 does not have."""
        return self.rows.get(base)

    def kind(self, base: str) -> str | None:
        row = self.rows.get(base)
        if row is None:
            return None
        symid, name = row
        kind = _CATEGORY_KIND.get(symid[:2])
        if kind == "movement":
            # 02-01 contact (touch, grasp, strike, brush, rub, surface), 02-02 finger
            # movements (squeeze, flick, hinge), the rest arrows.
            return {"01": "contact", "02": "finger"}.get(symid[3:5], "arrow")
        if kind == "head" and symid[3:5] != "01":
            return "face"
        if kind == "head" and base not in ("S2ff", "S300"):
            return "face"  # head movements and face directions, not the head itself
        return kind


@cache
def symbol_table() -> SymbolTable:
    """The ISWA 2010 base table (read once)."""
    rows: dict[str, tuple[str, str]] = {}
    for line in _TABLE.read_text(encoding="utf-8").splitlines():
        if not line or line.startswith("#"):
            continue
        key, symid, name = line.split("\t")
        rows[key] = (symid, name)
    return SymbolTable(rows)


# ------------------------------------------------------------------------------- hands

#: ISWA hand base → the lexicon handshape (``lexicon/handshapes/``) that plays it. Bases not
#: listed take their group's default (:data:`GROUP_SHAPES`). ``docs/signwriting.md`` has the
#: same table with the ISWA names.
HAND_SHAPES: dict[str, str] = {
    # 01-01 index
    "S100": "1", "S101": "D", "S102": "D", "S103": "D", "S104": "D", "S105": "D",
    "S106": "X-hook", "S107": "X-hook", "S108": "X-hook", "S109": "X-hook",
    "S10a": "1-curved", "S10b": "1-hinge", "S10c": "1-hinge", "S10d": "1-hinge",
    # 01-02 index and middle
    "S10e": "V", "S10f": "V", "S110": "V-hook", "S111": "V-hook", "S112": "U-hinge",
    "S113": "K", "S114": "K", "S115": "U", "S116": "U", "S117": "U", "S118": "CH",
    "S119": "U-hinge", "S11a": "R", "S11b": "R", "S11c": "R", "S11d": "R",
    # 01-03 index, middle and thumb
    "S11e": "3", "S11f": "3", "S120": "3", "S121": "3", "S122": "3", "S124": "K",
    "S125": "K", "S126": "K", "S127": "K", "S128": "C", "S129": "O", "S12b": "flat-O",
    "S12c": "K",
    # 01-04 four fingers
    "S144": "4", "S145": "claw", "S146": "bent-B", "S147": "B", "S148": "B", "S149": "claw",
    "S14a": "E", "S14b": "bent-B",
    # 01-05 five fingers
    "S14c": "5", "S14d": "5", "S14e": "claw", "S14f": "claw", "S150": "claw", "S151": "claw",
    "S152": "5", "S153": "C", "S154": "C", "S155": "bent-B", "S156": "O", "S157": "bent-B",
    "S158": "bent-B", "S159": "bent-B", "S15a": "B", "S15b": "B", "S15c": "B",
    "S15d": "B-thumb", "S15e": "B-thumb", "S15f": "B", "S160": "B-thumb", "S161": "B-thumb",
    "S162": "B", "S163": "B-thumb", "S164": "B", "S165": "B", "S166": "claw", "S167": "claw",
    "S168": "claw", "S169": "claw", "S16a": "E", "S16b": "E", "S16c": "C", "S16d": "C",
    "S16e": "C", "S16f": "C", "S170": "C", "S171": "C", "S172": "C", "S173": "C",
    "S174": "O", "S175": "O", "S176": "O", "S177": "O", "S178": "O", "S179": "O", "S17a": "O",
    "S17b": "bent-B", "S17c": "bent-B", "S17d": "flat-O", "S17e": "flat-O", "S17f": "bent-B",
    "S180": "bent-B", "S181": "bent-B", "S182": "bent-B", "S183": "bent-B", "S184": "bent-B",
    "S185": "bent-B",
    # 01-06 index-middle-ring, little finger
    "S186": "W", "S187": "W", "S188": "W", "S189": "W", "S18b": "W", "S18c": "W",
    "S18d": "W", "S18e": "W", "S192": "I", "S193": "I", "S194": "I", "S195": "I",
    "S196": "I", "S197": "I", "S198": "I", "S19a": "Y", "S19b": "Y",
    # 01-09 thumb with index, and middle-ring-little
    "S1cd": "F", "S1ce": "F", "S1cf": "F", "S1d0": "F", "S1d1": "F", "S1d2": "F",
    "S1d3": "F", "S1d4": "F", "S1d5": "F", "S1db": "G", "S1dc": "L", "S1dd": "L",
    "S1de": "L", "S1df": "L", "S1e0": "L", "S1e1": "L", "S1e4": "L", "S1e6": "X-hook",
    "S1e8": "C", "S1e9": "C", "S1ea": "C", "S1eb": "O", "S1ec": "C", "S1ed": "C",
    "S1ee": "G", "S1ef": "G", "S1f0": "G", "S1f1": "G", "S1f2": "G", "S1f3": "G", "S1f4": "G",
    # 01-10 thumb and fist
    "S1f5": "thumb", "S1f6": "thumb", "S1f7": "A", "S1f8": "A", "S1f9": "A", "S1fa": "thumb",
    "S1fb": "S", "S1fc": "S", "S1fd": "S", "S1fe": "S", "S1ff": "S", "S200": "S",
    "S201": "S", "S202": "E", "S203": "S", "S204": "S",
}

#: The ISWA hand group (second field of the symbol id) → the shape of its bases that
#: :data:`HAND_SHAPES` does not list: the group's "number" shape (ISWA groups hands by the
#: ASL numbers 1–10).
GROUP_SHAPES: dict[str, str] = {
    "01": "1", "02": "V", "03": "3", "04": "4", "05": "5", "06": "I", "07": "W", "08": "5",
    "09": "F", "10": "S",
}

#: Shapes the table gives only approximately (the lexicon has no closer one): an entry that
#: uses one gets confidence L. Bases by their group default are approximate too.
APPROXIMATE_SHAPES = frozenset({
    "S101", "S102", "S103", "S104", "S105", "S107", "S108", "S10d", "S10f", "S116", "S117",
    "S11b", "S11c", "S11d", "S11f", "S120", "S121", "S122", "S128", "S129", "S12b", "S12c",
    "S148", "S14a", "S155", "S156", "S162", "S164", "S165", "S16a", "S16b", "S174", "S175",
    "S17b", "S17c", "S181", "S182", "S183", "S184", "S185", "S187", "S188", "S189", "S18c",
    "S18d", "S193", "S194", "S195", "S196", "S197", "S198", "S19b", "S1cf", "S1d0", "S1d1",
    "S1d2", "S1d3", "S1d4", "S1d5", "S1dd", "S1e0", "S1e1", "S1e4", "S1e6", "S1e8", "S1e9",
    "S1ec", "S1ee", "S1ef", "S1f1", "S1f2", "S1f3", "S1f4", "S1f9", "S1fb", "S1fc", "S1fd",
    "S1fe", "S1ff", "S200", "S201", "S202",
})


def hand_group(base: str) -> str:
    """The ISWA hand group of a base (``"S15d"`` → ``"05"``, five fingers)."""
    row = symbol_table().describe(base)
    return row[0][3:5] if row else "01"


def handshape_of(base: str) -> tuple[str, bool]:
    """``(handshape name, approximate)`` for an ISWA hand base (``"S15d"`` → ``"B-thumb"``)."""
    if base in HAND_SHAPES:
        return HAND_SHAPES[base], base in APPROXIMATE_SHAPES
    return GROUP_SHAPES.get(hand_group(base), "5"), True


def _page_angle(rotation: int) -> float:
    """Radians counter-clockwise from "up" on the page (mirrored rotations turn clockwise)."""
    r = rotation & 7
    return math.radians(45.0 * r) * (-1.0 if rotation >= 8 else 1.0)


def hand_directions(fill: int, rotation: int) -> tuple[tuple[float, float, float],
                                                       tuple[float, float, float]]:
    """``(fingers, palm)`` unit vectors in avatar space (+x the avatar's left, +y behind it,
    +z up) for a hand symbol's fill and rotation.

    SignWriting is written from the signer's own view, so "left" on the page is the signer's
    left (+x). Wall plane (fills 0–2): the fingers point in the page direction of the
    rotation (up = up); floor plane (3–5): up on the page is forward, away from the signer.
    Palm: 0 toward the signer, 2 away from the signer, 3 up, 5 down; 1 and 4 sideways, turned
    a quarter from the fingers toward the thumb side of that hand (the right hand's palm
    faces the midline when its fingers point up or forward).
    """
    a = _page_angle(rotation)
    right = rotation < 8
    side = a + (math.pi / 2 if right else -math.pi / 2)

    def wall(t: float) -> tuple[float, float, float]:
        return _clean((math.sin(t), 0.0, math.cos(t)))

    def floor(t: float) -> tuple[float, float, float]:
        return _clean((math.sin(t), -math.cos(t), 0.0))

    if fill <= 2:
        fingers = wall(a)
        palm = {0: (0.0, 1.0, 0.0), 2: (0.0, -1.0, 0.0)}.get(fill) or wall(side)
    else:
        fingers = floor(a)
        palm = {3: (0.0, 0.0, 1.0), 5: (0.0, 0.0, -1.0)}.get(fill) or floor(side)
    return fingers, palm


def _clean(v: tuple[float, float, float]) -> tuple[float, float, float]:
    # sin(pi) is 1.2e-16, not 0: round so that the file says "up", not "1.2e-16 0 1"
    return tuple(0.0 if abs(c) < 1e-12 else round(c, 12) for c in v)


# ------------------------------------------------------------------------------ arrows

#: Path length in metres by the size word of an arrow's name (what SignWriting leaves open;
#: documented defaults). An arrow without a size word is ``Medium``.
ARROW_SIZES = {"Small": 0.05, "Medium": 0.09, "Large": 0.14, "Largest": 0.2}


@dataclass(frozen=True)
class Arrow:
    """What the importer reads from a movement symbol.

    Attributes:
        shape: ``straight``, ``curve`` (quarter to three-quarter arc), ``hump``, ``circle``,
            ``zigzag`` (zigzag, peaks, waves, shaking) or ``wrist`` (a wrist flex or circle).
        plane: ``wall``, ``floor`` or ``diagonal`` (away from or toward the signer).
        size: path length in metres (:data:`ARROW_SIZES`).
        repeat: how many times the movement is made (double 2, triple 3).
        alternating: the hands move in turn.
        hands: ``"P"``, ``"L"`` or ``"both"``, from the arrowhead's fill (right, left, both).
        direction: ``(3,)`` unit vector in avatar space of the movement (first leg).
        extent: fraction of a circle for curves (0.25, 0.5, 0.75) and 1 for circles.
        toward: for diagonal arrows, ``-1`` away from the signer, ``+1`` toward.
    """

    shape: str
    plane: str
    size: float
    repeat: int
    alternating: bool
    hands: str
    direction: tuple[float, float, float]
    extent: float = 0.0
    toward: int = 0


def arrow_of(symbol: Symbol) -> Arrow:
    """The movement an arrow symbol (``kind == "arrow"``) writes."""
    name = symbol.name
    group = symbol.symid[3:5]
    size = next((v for k, v in ARROW_SIZES.items() if re.search(rf"\b{k}\b", name)),
                ARROW_SIZES["Medium"])
    repeat = 3 if "Triple" in name else 2 if "Double" in name else 1
    alternating = "Alternat" in name
    hands = {0: "P", 1: "L"}.get(symbol.fill, "both")
    if group in ("05", "09") or "Floor" in name and "Hits" not in name:
        plane = "floor"
    elif group == "04":
        plane = "diagonal"
    else:
        plane = "wall"
    if "Wrist" in name:
        shape = "wrist"
    elif group == "10" or "Rotation" in name or "Loop" in name or "Spiral" in name:
        shape = "circle"
    elif any(w in name for w in ("Zigzag", "Peaks", "Wave", "Shaking", "Cross", "Box")):
        shape = "zigzag"
    elif "Hump" in name:
        shape = "hump"
    elif group in ("06", "07", "08", "09") or any(w in name for w in ("Curve", "Bend",
                                                                     "Corner", "Check")):
        shape = "curve"
    else:
        shape = "straight"
    extent = 1.0 if shape == "circle" else (
        0.75 if "3 Quarter" in name else 0.25 if "Quarter" in name else 0.5)
    a = _page_angle(symbol.rotation)
    toward = 0
    if plane == "floor":
        direction = _clean((math.sin(a), -math.cos(a), 0.0))
    elif plane == "diagonal":
        toward = 1 if "Towards" in name else -1
        # a wall-plane direction tilted 45° away from (or toward) the signer
        s = math.sqrt(0.5)
        direction = _clean((math.sin(a) * s, toward * s, math.cos(a) * s))
    else:
        direction = _clean((math.sin(a), 0.0, math.cos(a)))
    return Arrow(shape, plane, size, repeat, alternating, hands, direction, extent, toward)


# ---------------------------------------------------------------------------- contacts

#: Contact base → ``(kind, repeated, between)``: touch, grasp, strike, brush, rub or surface;
#: "Multiple" contacts are made twice; "Between" contacts are between the fingers or hands.
CONTACTS: dict[str, tuple[str, bool, bool]] = {
    "S205": ("touch", False, False), "S206": ("touch", True, False),
    "S207": ("touch", False, True), "S208": ("grasp", False, False),
    "S209": ("grasp", True, False), "S20a": ("grasp", False, True),
    "S20b": ("strike", False, False), "S20c": ("strike", True, False),
    "S20d": ("strike", False, True), "S20e": ("brush", False, False),
    "S20f": ("brush", True, False), "S210": ("brush", False, True),
    "S211": ("rub", False, False), "S212": ("rub", True, False),
    "S213": ("rub", False, True), "S214": ("surface", False, False),
    "S215": ("surface", False, True),
}

#: Dynamics base → effect: a factor on the movement times, or a timing mode of two hands.
DYNAMICS: dict[str, str] = {
    "S2f7": "fast", "S2f8": "slow", "S2f9": "tense", "S2fa": "relaxed",
    "S2fb": "simultaneous", "S2fc": "alternating", "S2fd": "alternating", "S2fe": "slow",
}
