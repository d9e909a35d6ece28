"""Import SignWriting signs into a lexicon: ``signtrans lexicon import-fsw SOURCE… -o DIR``.

Sources are SignPuddle's SPML export (XML, one ``<entry>`` per sign) or tables of glosses and
signs (TSV, CSV, JSON Lines or a JSON array), each sign in Formal SignWriting (FSW) or
SignWriting in Unicode (SWU). Signs are parsed with the ``signwriting`` package, read symbol
by symbol (:mod:`.iswa`, :mod:`.mapping`) and written as ordinary keyframe files with an
index block (:mod:`.block`); the rest of signtrans uses them unchanged. Every problem is one
:class:`~signtrans.lexicon.lexicon.Problem` naming the file, line and entry; the other entries
are still imported. The format and the mapping are in ``docs/signwriting.md``.

The ``signwriting`` package (and Pillow, which it needs for its fonts) is imported only here,
when an import runs.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
import unicodedata
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import InputFileError, LexiconError, SigntransError
from ..lexicon.lexicon import Problem
from ..xmlsafe import read_bytes

__all__ = [
    "SourceSign",
    "Gloss",
    "ImportedEntry",
    "ImportReport",
    "FswError",
    "read_source",
    "parse_sign",
    "parse_signs",
    "parse_gloss",
    "sign_clip",
    "build_entries",
    "import_fsw",
    "SOURCE_FORMATS",
]

#: File suffix → source format.
SOURCE_FORMATS = {".spml": "spml", ".xml": "spml", ".tsv": "tsv", ".txt": "tsv", ".csv": "csv",
                  ".jsonl": "jsonl", ".ndjson": "jsonl", ".json": "json"}
#: A sanity bound on one source file (SignPuddle's largest puddles export to ~30 MB of SPML).
MAX_SOURCE_BYTES = 256 * 1024 * 1024
#: A sign has at most this many symbols (the largest SignPuddle signs have about 40).
MAX_SYMBOLS = 200
#: A phrase entry has at most this many signs.
MAX_SIGNS = 16
INSTALL_HINT = "the FSW importer needs the 'signwriting' package: pip install signwriting"


class FswError(SigntransError):
    """A SignWriting string cannot be read (the message says why)."""


@dataclass(frozen=True)
class SourceSign:
    """One sign as a source gives it.

    Attributes:
        glosses: the entry's glosses as written; the first names the entry, the others are
            synonyms (SPML entries may have several).
        sign: the FSW or SWU string as written.
        tag: the entry's source tag (SPML ``<src>``, the table's source column), or ``""``.
        path: the file it came from.
        line: its line in the file.
    """

    glosses: tuple[str, ...]
    sign: str
    tag: str
    path: str
    line: int | None


@dataclass(frozen=True)
class Gloss:
    """A dictionary gloss, read (``"10. (pořadí) B"``, ``"dát_mi"``).

    Attributes:
        words: the headword's words, variant letters and sense notes removed.
        variant: the variant label (``"B"``, ``"2"``, ``"v2"``) or ``""``.
        notes: the parenthesised sense notes (``("pořadí",)``).
        number: for a number headword, its digits; ``ordinal`` says whether it has the dot.
    """

    raw: str
    words: tuple[str, ...]
    variant: str = ""
    notes: tuple[str, ...] = ()
    number: str | None = None
    ordinal: bool = False

    @property
    def gloss(self) -> str:
        """The entry's gloss: the words in capitals joined by ``-`` (``DÁT-MI``), a number's
        digits (``16``), an ordinal's digits and dot (``10.``)."""
        if self.number is not None:
            return self.number + ("." if self.ordinal else "")
        # Only what an index gloss may hold (no white space, / \\ : = , #), and short
        # enough to be a file name everywhere.
        text = _UNSAFE_RE.sub("-", "-".join(w.upper() for w in self.words))
        text = re.sub(r"-{2,}", "-", text).strip("-.")[:MAX_GLOSS].rstrip("-.")
        return text or "SIGN"


@dataclass
class ImportedEntry:
    """One entry an import writes.

    Attributes:
        gloss: its gloss; ``kind``: ``sign`` or ``number`` (its file is in ``signs/`` or
            ``numbers/``).
        lemmas: index lemmas (lemma sequences as text, words separated by spaces).
        clip_xml: the keyframe file's bytes.
        variants: ``(label, fsw)`` of every variant; the first is the one played.
        sources: ``(path, line)`` of each variant, for messages.
        contacts: ``(key, hand, site)`` of the contacts read, for checks.
        handshapes: the handshape names the file uses.
        fsw: the played variant's FSW.
    """

    gloss: str
    kind: str
    lemmas: list[str]
    clip_xml: bytes
    variants: list[tuple[str, str]]
    sources: list[tuple[str, int | None]]
    contacts: list[tuple[int, str, str | None]] = field(default_factory=list)
    handshapes: set[str] = field(default_factory=set)
    fsw: str = ""
    confidence: str = "L"


@dataclass
class ImportReport:
    """What an import did.

    Attributes:
        signs: source signs read.
        entries: entries written (variants of one lemma are one entry).
        problems: one per sign or file that failed, naming it and why.
        replaced: glosses of provisional entries that an imported sign replaced.
        directory: the lexicon folder written.
    """

    signs: int = 0
    entries: list[ImportedEntry] = field(default_factory=list)
    problems: list[Problem] = field(default_factory=list)
    replaced: list[str] = field(default_factory=list)
    directory: str = ""

    @property
    def imported(self) -> int:
        """Source signs that became (a variant of) an entry."""
        return sum(len(e.variants) for e in self.entries)


# ------------------------------------------------------------------------------ sources


def _problem(message: str, path, line=None, item=None) -> Problem:
    return Problem(message, os.fspath(path) if path is not None else None, line, item)


def _read(path: Path) -> bytes:
    # The project's one bounded reader: regular files only (a FIFO would block), the size
    # checked on the open file before reading.
    return read_bytes(path, MAX_SOURCE_BYTES, too_large=InputFileError)


def _text(data: bytes, path: Path) -> str:
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        raise InputFileError("not UTF-8 text", path=path, line=line) from None


def read_source(path: str | os.PathLike[str], fmt: str | None = None
                ) -> tuple[list[SourceSign], list[Problem], dict[str, str]]:
    """Read one source file: ``(signs, problems, info)``.

    ``fmt`` is one of :data:`SOURCE_FORMATS`' values (default: by the suffix). ``info`` has
    what the file says about itself (an SPML puddle's ``puddle`` number and ``name``).

    Raises:
        InputFileError: the file cannot be read at all (missing, not UTF-8, hostile or
            malformed XML); a problem with one entry is in ``problems`` instead.
    """
    path = Path(path)
    fmt = fmt or SOURCE_FORMATS.get(path.suffix.lower())
    if fmt is None:
        raise InputFileError(f"unknown source format {path.suffix!r} (use .spml, .xml, .tsv, "
                             ".csv, .jsonl or .json)", path=path)
    data = _read(path)
    if fmt == "spml":
        return _read_spml(data, path)
    text = _text(data, path)
    if fmt in ("jsonl", "json"):
        return _read_json(text, path, fmt)
    return _read_table(text, path, fmt)


_DOCTYPE_RE = re.compile(
    rb'^(\s*(?:<\?xml[^>]*\?>)?\s*)(<!DOCTYPE\s+spml\s+(?:SYSTEM\s+("[^"<>\[\]]*"|\'[^\'<>\[\]]*\')'
    rb'|PUBLIC\s+("[^"<>\[\]]*"|\'[^\'<>\[\]]*\')\s+("[^"<>\[\]]*"|\'[^\'<>\[\]]*\'))\s*>)',
    re.IGNORECASE)


def _strip_spml_doctype(data: bytes) -> bytes:
    """SignPuddle's exports begin with ``<!DOCTYPE spml SYSTEM "…spml_1.0.dtd">``. A bare
    external identifier (no internal subset, so no entity can be declared) is blanked out
    before parsing: the hardened parser never loads a DTD, and refuses every other one."""
    m = _DOCTYPE_RE.match(data)
    if not m:
        return data
    doctype = m.group(2)
    blank = b"".join(b"\n" if c == 10 else b" " for c in doctype)  # keep the line numbers
    return data[:m.start(2)] + blank + data[m.end(2):]


def _read_spml(data: bytes, path: Path):
    from ..xmlsafe import parse_xml

    root = parse_xml(_strip_spml_doctype(data), path, max_bytes=MAX_SOURCE_BYTES)
    if root.tag != "spml":
        raise InputFileError(f"the root element is <{root.tag}>, not <spml>", path=path,
                             line=root.sourceline)
    info = {"puddle": (root.get("puddle") or "").strip()}
    names = [(t.text or "").strip() for t in root if t.tag == "term"]
    if len(names) > 1:
        info["name"] = names[1]
    elif names:
        info["name"] = names[0]
    signs: list[SourceSign] = []
    problems: list[Problem] = []
    for entry in root.iter("entry"):
        line = entry.sourceline
        eid = entry.get("id")
        terms = [(t.text or "").strip() for t in entry if t.tag == "term"]
        tag = " ".join((t.text or "").strip() for t in entry if t.tag == "src").strip()
        sign = next((t for t in terms if _looks_like_sign(t)), None)
        glosses = tuple(t for t in terms if t and t is not sign and not _looks_like_sign(t))
        item = glosses[0] if glosses else f"entry {eid}" if eid else "entry"
        if sign is None:
            problems.append(_problem("no SignWriting term (FSW or SWU) in the entry", path, line,
                                     item))
            continue
        if not glosses:
            problems.append(_problem("no gloss term in the entry", path, line, item))
            continue
        signs.append(SourceSign(glosses, sign, tag, os.fspath(path), line))
    return signs, problems, info


def _looks_like_sign(text: str) -> bool:
    """FSW (``M518x529S14c20…``, possibly with an ``A…`` sort prefix) or SWU characters."""
    if re.match(r"^(A(S[123][0-9a-f]{2}[0-5][0-9a-f])+)?[BLMR]\d{3}x\d{3}", text):
        return True
    return any(0x1D800 <= ord(c) <= 0x1DAAF or 0x40000 <= ord(c) <= 0x4FFFF for c in text[:4])


_GLOSS_KEYS = ("gloss", "glosses", "term", "word", "spoken", "gloss_id", "sign_id")
_SIGN_KEYS = ("fsw", "swu", "sign", "signwriting")
_TAG_KEYS = ("source", "src", "tag")


def _read_json(text: str, path: Path, fmt: str):
    signs: list[SourceSign] = []
    problems: list[Problem] = []
    rows: list[tuple[int | None, object]] = []
    if fmt == "json":
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as e:
            raise InputFileError(f"not JSON: {e.msg}", path=path, line=e.lineno) from None
        if not isinstance(doc, list):
            raise InputFileError("expected a JSON array of objects", path=path)
        rows = [(None, r) for r in doc]
    else:
        for n, line in enumerate(text.splitlines(), start=1):
            if not line.strip():
                continue
            try:
                rows.append((n, json.loads(line)))
            except json.JSONDecodeError as e:
                problems.append(_problem(f"not JSON: {e.msg}", path, n))
    for i, (n, row) in enumerate(rows):
        where = n if n is not None else None
        item = None if n is not None else f"item {i + 1}"
        if not isinstance(row, dict):
            problems.append(_problem("expected an object", path, where, item))
            continue
        gloss = next((row[k] for k in _GLOSS_KEYS if row.get(k)), None)
        sign = next((row[k] for k in _SIGN_KEYS if row.get(k)), None)
        tag = next((row[k] for k in _TAG_KEYS if row.get(k)), "")
        glosses = tuple(str(g) for g in gloss) if isinstance(gloss, list) else (
            (str(gloss),) if gloss is not None else ())
        if not glosses or not glosses[0].strip():
            problems.append(_problem("no gloss (a 'gloss' key)", path, where, item))
            continue
        if not isinstance(sign, str) or not sign.strip():
            problems.append(_problem("no sign (an 'fsw' or 'swu' key)", path, where,
                                     glosses[0]))
            continue
        signs.append(SourceSign(tuple(g.strip() for g in glosses), sign.strip(),
                                str(tag).strip(), os.fspath(path), n))
    return signs, problems, {}


def _read_table(text: str, path: Path, fmt: str):
    """Rows of gloss, [source tag,] sign; a header row naming the columns (``gloss``,
    ``fsw``/``swu``/``sign``, ``source``) may come first; ``#`` lines are comments."""
    signs: list[SourceSign] = []
    problems: list[Problem] = []
    lines = text.splitlines()
    numbered = [(n, line) for n, line in enumerate(lines, start=1)
                if line.strip() and not line.lstrip().startswith("#")]
    delimiter = "\t" if fmt == "tsv" else ","
    reader = csv.reader(io.StringIO("\n".join(line for _, line in numbered)),
                        delimiter=delimiter)
    columns: dict[str, int] | None = None
    for (n, _), cells in zip(numbered, reader, strict=False):
        cells = [c.strip() for c in cells]
        lowered = [c.lower() for c in cells]
        if columns is None and any(k in lowered for k in _SIGN_KEYS) and any(
                k in lowered for k in _GLOSS_KEYS):
            columns = {c: i for i, c in enumerate(lowered)}
            continue
        if columns is not None:
            def col(keys, cells=cells, columns=columns):
                for k in keys:
                    i = columns.get(k)
                    if i is not None and i < len(cells) and cells[i]:
                        return cells[i]
                return ""
            gloss, sign, tag = col(_GLOSS_KEYS), col(_SIGN_KEYS), col(_TAG_KEYS)
        elif len(cells) >= 3:
            gloss, tag, sign = cells[0], cells[1], cells[-1]
        elif len(cells) == 2:
            gloss, tag, sign = cells[0], "", cells[1]
        else:
            problems.append(_problem("expected: gloss, [source,] sign", path, n,
                                     cells[0] if cells else None))
            continue
        if tag == "-":
            tag = ""
        if not gloss:
            problems.append(_problem("no gloss", path, n))
            continue
        if not sign:
            problems.append(_problem("no sign", path, n, gloss))
            continue
        signs.append(SourceSign((gloss,), sign, tag, os.fspath(path), n))
    return signs, problems, {}


# --------------------------------------------------------------------------- FSW parsing


def signwriting_visualizer():
    """The ``signwriting`` package's visualizer module, its fonts set to Pillow's basic
    layout.

    Pillow lays text out with HarfBuzz (raqm) where it can, and in a process where
    OpenImageIO has drawn text (the sheets' labels) that layout returns garbage widths
    (970,819 px for a 36 px head symbol): OpenImageIO brings its own HarfBuzz and FreeType.
    A SignWriting symbol is one glyph that needs no shaping, so the basic layout draws and
    measures it the same, in any process.
    """
    try:
        from PIL import ImageFont
        from signwriting.visualizer import visualize
    except ImportError as e:
        raise SigntransError(f"{INSTALL_HINT} ({e})") from None
    if not getattr(visualize, "_signtrans_basic_layout", False):
        from functools import cache

        @cache
        def get_font(font_name: str):
            path = Path(visualize.__file__).parent / f"{font_name}.ttf"
            return ImageFont.truetype(str(path), 30, layout_engine=ImageFont.Layout.BASIC)

        visualize.get_font = get_font  # the module's functions look it up when called
        visualize.get_symbol_size.cache_clear()
        visualize._signtrans_basic_layout = True
    return visualize


def _signwriting():
    try:
        from signwriting.formats.fsw_to_sign import fsw_to_sign
        from signwriting.formats.sign_to_fsw import sign_to_fsw
        from signwriting.formats.swu import is_swu
        from signwriting.formats.swu_to_fsw import swu2fsw
    except ImportError as e:
        raise SigntransError(f"{INSTALL_HINT} ({e})") from None
    return fsw_to_sign, sign_to_fsw, is_swu, swu2fsw, signwriting_visualizer().get_symbol_size


_PREFIX_RE = re.compile(r"^A(?:S[123][0-9a-f]{2}[0-5][0-9a-f])+")


def to_fsw(text: str) -> str:
    """The FSW of a sign written in FSW or SWU (SWU converted by the ``signwriting``
    package); a sort prefix (``A…``) is dropped, it carries no layout."""
    _, _, is_swu, swu2fsw, _ = _signwriting()
    text = text.strip()
    if text and not text.isascii():
        if not is_swu(text):
            raise FswError("not a valid SignWriting in Unicode (SWU) sign")
        text = swu2fsw(text)
    return " ".join(_PREFIX_RE.sub("", part) for part in text.split())


def parse_signs(text: str):
    """Parse a sign or a phrase (signs separated by spaces, FSW or SWU) into one list of ISWA
    symbols (:class:`.iswa.Symbol`) per sign, with the ``signwriting`` package.

    Raises:
        FswError: a sign is not well formed, or names a symbol that ISWA 2010 does not have.
    """
    parts = to_fsw(text).split()
    if not parts:
        raise FswError("empty sign")
    if len(parts) > MAX_SIGNS:
        raise FswError(f"{len(parts)} signs in one entry, more than {MAX_SIGNS}")
    out = []
    for i, part in enumerate(parts):
        try:
            out.append(parse_sign(part))
        except FswError as e:
            if len(parts) == 1:
                raise
            raise FswError(f"sign {i + 1} of {len(parts)}: {e}") from None
    return out


def parse_sign(text: str):
    """Parse one sign (FSW or SWU) into ISWA symbols (:class:`.iswa.Symbol`).

    Raises:
        FswError: the string is not one well-formed sign, or names a symbol that ISWA 2010
            does not have.
    """
    from .iswa import Symbol, symbol_table

    fsw_to_sign, sign_to_fsw, _, _, get_symbol_size = _signwriting()
    fsw = to_fsw(text)
    if not fsw:
        raise FswError("empty sign")
    if " " in fsw:
        raise FswError("more than one sign; use parse_signs for a phrase")
    sign = fsw_to_sign(fsw)
    # The package's parser picks what it recognises out of any text; a sign is well formed
    # only if writing the parsed sign back gives the text again.
    try:
        again = sign_to_fsw(sign, fix_out_of_range=False)
    except ValueError as e:
        raise FswError(f"not a valid FSW sign ({e})") from None
    if again != fsw:
        bad = _first_difference(fsw, again)
        raise FswError(f"not a valid FSW sign (cannot read it from {bad!r})")
    if len(sign["symbols"]) > MAX_SYMBOLS:
        raise FswError(f"{len(sign['symbols'])} symbols, more than {MAX_SYMBOLS}")
    table = symbol_table()
    out = []
    for s in sign["symbols"]:
        key = s["symbol"]
        base = key[:4]
        row = table.describe(base)
        if row is None:
            raise FswError(f"unknown symbol {key}: ISWA 2010 has no base {base}")
        width, height = get_symbol_size(key)
        if height == 0:
            raise FswError(f"unknown symbol {key}: ISWA 2010 has no fill {key[4]} rotation "
                           f"{key[5]} of {base} ({row[1]})")
        x, y = s["position"]
        out.append(Symbol(key, base, int(key[4], 16), int(key[5], 16), table.kind(base), row[0],
                          row[1], x, y, width, height))
    return out


def _first_difference(a: str, b: str) -> str:
    i = next((i for i, (x, y) in enumerate(zip(a, b, strict=False)) if x != y),
             min(len(a), len(b)))
    return a[max(0, i - 2):i + 8] or a[-8:]


# ------------------------------------------------------------------------------ glosses

_NOTE_RE = re.compile(r"\(([^()]*)\)")
#: Characters a gloss does not keep (the index's separators, path characters, controls).
_UNSAFE_RE = re.compile(r"[^\w+'.-]", re.UNICODE)
#: Separators between the words of a headword (a phrase's ``_`` and ``-`` included).
_WORD_SPLIT_RE = re.compile(r"[\s_\-,;:/\\#=|\"“”„]+")
MAX_GLOSS = 60
_VARIANT_WORD_RE = re.compile(r"^(?:[A-Z]|v?\d)$")
_GLUED_VARIANT_RE = re.compile(r"^(.*[a-záčďéěíňóřšťúůýž])[-_]?([A-Z])$")


def parse_gloss(raw: str) -> Gloss:
    """Read a dictionary gloss (``docs/signwriting.md``): sense notes in parentheses and a
    trailing variant label are removed, ``_`` and ``-`` join the words of a phrase, a number
    (``16``) or an ordinal (``10.``) headword is recognised.

    Raises:
        FswError: nothing is left of the gloss.
    """
    text = unicodedata.normalize("NFC", raw).strip()
    notes = tuple(n.strip() for n in _NOTE_RE.findall(text) if n.strip())
    text = _NOTE_RE.sub(" ", text)
    words = text.split()
    variant = ""
    if len(words) > 1 and _VARIANT_WORD_RE.match(words[-1]):
        variant = words.pop()
    elif len(words) == 1:
        m = _GLUED_VARIANT_RE.match(words[0])
        if m and not words[0].isupper():
            words, variant = [m.group(1)], m.group(2)
    if len(words) == 1 and re.fullmatch(r"\d+\.?", words[0]):
        digits = words[0].rstrip(".")
        return Gloss(raw, (digits,), variant, notes, digits.lstrip("0") or "0",
                     words[0].endswith("."))
    joined = " ".join(words).strip("_- ")
    parts = tuple(w for w in _WORD_SPLIT_RE.split(joined) if w and any(c.isalnum() for c in w))
    if not parts:
        raise FswError(f"no headword in the gloss {raw!r}")
    return Gloss(raw, parts, variant, notes)


def _lemma_key(gloss: Gloss, analyzer: Callable[[str], Iterable]) -> tuple[str, ...]:
    """The index key of a headword: its words as the text stage lemmatises them (so that
    "ženy" finds "žena"). A negated word whose lemma loses the "ne" keeps the headword."""
    if gloss.number is not None:
        return (gloss.number + ("." if gloss.ordinal else ""),)
    tokens = [t for t in analyzer(" ".join(gloss.words)) if t.kind in ("word", "number")]
    if len(tokens) != len(gloss.words):
        return tuple(gloss.words)
    key = []
    for word, tok in zip(gloss.words, tokens, strict=True):
        lemma = tok.lemma or word
        if word.lower().startswith("ne") and lemma.lower() == word.lower()[2:]:
            lemma = word  # "nechápat" is not "chápat"
        key.append(lemma)
    return tuple(key)


# ------------------------------------------------------------------------------ mapping


def avatar_reach(model_cfg=None):
    """A ``reach(hand, site, offset, palm, fingers, exact=True) -> bool`` test on the avatar
    (the bundled one by default): whether its arm IK, from the rest pose, puts the palm
    centre at the site plus the offset with that palm and finger direction
    (:func:`signtrans.motion.ik.solve_arm`); ``exact=False`` only checks that the point is
    within the arm's length (quick, for hands that touch nothing)."""
    import numpy as np

    from .. import paths
    from ..character.cal3d import load_model
    from ..character.kinematics import joint_positions
    from ..character.sites import load_sites, site_position
    from ..motion.ik import palm_centre, solve_arm

    model = load_model(model_cfg or paths.default_model_cfg())
    sites = load_sites(model)
    skeleton = model.skeleton
    rest = np.tile([1.0, 0.0, 0.0, 0.0], (len(skeleton.names), 1))
    joints = joint_positions(skeleton, rest)
    arm = {}
    for hand in ("P", "L"):
        s, e, w = (skeleton.index(f"{hand}{b}") for b in ("Paze", "Predlokti", "Zapesti"))
        length = (np.linalg.norm(joints[e] - joints[s]) + np.linalg.norm(joints[w] - joints[e])
                  + np.linalg.norm(palm_centre(skeleton, hand)))
        arm[hand] = (joints[s], 0.97 * length)
    points = {(name, hand): site_position(site, hand, skeleton)
              for name, site in sites.items() for hand in ("P", "L")}
    cache: dict = {}

    def reach(hand, site, offset, palm, fingers, exact: bool = True) -> bool:
        if not exact:
            # the quick test, for hands that touch nothing: within the arm's length
            shoulder, length = arm[hand]
            target = points[site, hand] + np.asarray(offset)
            return bool(np.linalg.norm(target - shoulder) <= length)
        key = (hand, site, tuple(offset), tuple(palm), tuple(fingers))
        if key not in cache:
            target = points[site, hand] + np.asarray(offset)
            sol = solve_arm(skeleton, rest, hand, target, palm=np.asarray(palm),
                            fingers=np.asarray(fingers), hand_point=palm_centre(skeleton, hand))
            cache[key] = bool(sol.reachable)
        return cache[key]

    return reach


def sign_clip(signs, gloss: str, meta: dict[str, str], reach=None):
    """``(Clip, [SignForm])``: the keyframes of a parsed sign or phrase (one symbol list per
    sign, :func:`.mapping.map_sign` each, played one after the other).

    Raises:
        FswError: no sign of it can be played (no hand symbol).
    """
    import numpy as np

    from ..lexicon.keyframes import Clip, HandPlacement, Keyframe
    from .mapping import HOLD_MS, MappingError, map_sign

    forms = []
    for i, symbols in enumerate(signs):
        try:
            forms.append(map_sign(symbols, reach))
        except MappingError as e:
            if len(signs) == 1:
                raise FswError(str(e)) from None
            forms.append(None)
            meta = dict(meta, note=f"sign {i + 1} not played: {e}")
    if not any(forms):
        raise FswError("no hand symbol in any of its signs")
    keyframes = []
    for form in (f for f in forms if f is not None):
        first = len(keyframes)
        count = max(len(t.poses) for t in form.tracks)
        for i in range(count):
            ms = 0.0
            handshapes: dict[str, str] = {}
            placements = []
            for t in form.tracks:
                if i >= len(t.poses):
                    continue  # this hand holds its last pose
                t_ms, shape, fingers, palm, location, offset = t.poses[i]
                ms = max(ms, t_ms)
                if shape is not None:
                    handshapes[t.hand] = shape
                part = t.touching.get(i)
                if part is not None:
                    # The motion stage puts the touching part on the site's skin: the offset
                    # is only the slide over the surface from where the hand first touched.
                    offset = tuple(round(a - b, 4) + 0.0 for a, b in
                                   zip(offset, t.touch_offset, strict=True))
                placements.append(HandPlacement(
                    t.hand, location, np.array(offset, dtype=np.float64),
                    np.array(palm, dtype=np.float64), np.array(fingers, dtype=np.float64),
                    contact=part))
            keyframes.append(Keyframe(time=round(ms) / 1000.0, rotations={},
                                      hold=(HOLD_MS / 1000.0 if i == count - 1 else 0.0),
                                      handshapes=handshapes, placements=tuple(placements)))
        for c in form.contacts:
            c.key += first
    played = [f for f in forms if f is not None]
    metadata = dict(meta)
    metadata["hands"] = "both" if any(f.hands == "both" for f in played) else "one"
    metadata["confidence"] = "L" if any(f.confidence == "L" for f in played) else "M"
    return Clip(gloss, tuple(keyframes), None, metadata), played


def _variant_order(g: Gloss, key: tuple[str, ...], index: int):
    # The played variant: the base form first (a headword that is its own lemma), then the
    # unlabelled one, then by label; the source order breaks ties.
    is_base = tuple(w.lower() for w in g.words) == tuple(w.lower() for w in key)
    return (not is_base, g.variant != "", g.variant, index)


def build_entries(signs: list[SourceSign], *, source: Callable[[SourceSign], str],
                  license: str | None, analyzer=None, reach=None
                  ) -> tuple[list[ImportedEntry], list[Problem]]:
    """Turn source signs into entries: glosses read, lemmas keyed, variants of one lemma
    grouped into one entry, each played variant mapped to keyframes.

    ``source(sign)`` gives the ``source=`` text of a sign's file.
    """
    from ..lexicon.keyframes import format_keyframes, validate_keyframes

    if analyzer is None:
        from ..text import tokenize as analyzer
    problems: list[Problem] = []
    groups: dict[tuple[str, ...], list[tuple[Gloss, SourceSign, list, int]]] = {}
    synonyms: dict[tuple[str, ...], list[tuple[str, ...]]] = {}
    for index, s in enumerate(signs):
        item = s.glosses[0]
        try:
            g = parse_gloss(s.glosses[0])
            symbols = parse_signs(s.sign)
        except FswError as e:
            problems.append(_problem(str(e), s.path, s.line, item))
            continue
        if not any(sym.kind == "hand" for sign in symbols for sym in sign):
            problems.append(_problem("no hand symbol (nothing for the hands to do)", s.path,
                                     s.line, item))
            continue
        key = _lemma_key(g, analyzer)
        groups.setdefault(key, []).append((g, s, symbols, index))
        for other in s.glosses[1:]:
            try:
                synonyms.setdefault(key, []).append(_lemma_key(parse_gloss(other), analyzer))
            except FswError:
                pass
    entries: list[ImportedEntry] = []
    used: dict[str, tuple[str, ...]] = {}
    for key, members in groups.items():
        members.sort(key=lambda m: _variant_order(m[0], key, m[3]))
        g, s, symbols, _ = members[0]
        gloss = g.gloss
        kind = "number" if g.number is not None and not g.ordinal else "sign"
        if gloss in used and used[gloss] != key:
            n = 2
            while f"{gloss}-{n}" in used:
                n += 1
            gloss = f"{gloss}-{n}"
        used[gloss] = key
        fsw = to_fsw(s.sign)
        variants = [(m[0].variant or "-", to_fsw(m[1].sign)) for m in members]
        meta = {"gloss": gloss, "source": source(s), "fsw": fsw}
        if license:
            meta["license"] = license
        if len(variants) > 1:
            meta["variants"] = " ".join(f"{label}={f}" for label, f in variants[1:])
        try:
            clip, forms = sign_clip(symbols, gloss, meta, reach)
        except FswError as e:
            problems.append(_problem(str(e), s.path, s.line, s.glosses[0]))
            continue
        note = [f"SignWriting {g.raw!r}"] + [f"({n})" for n in g.notes]
        if "note" in clip.metadata:
            note.append(clip.metadata["note"])
        for f in forms:
            note += [n for n in f.notes if n not in note]
        clip.metadata["note"] = "; ".join(note)
        data = format_keyframes(clip)
        _, errors = validate_keyframes(data, f"signs/{gloss}.xml", name=gloss)
        if errors:  # a mapping bug, not bad input: still one line, naming the entry
            problems.append(_problem(f"cannot write: {errors[0].message}", s.path, s.line,
                                     s.glosses[0]))
            continue
        lemmas = [" ".join(key)]
        if kind == "number":
            lemmas = []  # digits are signed by value; number words come from the text stage
        for extra in synonyms.get(key, []):
            text = " ".join(extra)
            if text not in lemmas and extra != key:
                lemmas.append(text)
        handshapes = {h for k in clip.keyframes for h in k.handshapes.values()}
        contacts = [(c.key, c.hand, c.site) for f in forms for c in f.contacts]
        entries.append(ImportedEntry(gloss, kind, lemmas, data, variants,
                                     [(m[1].path, m[1].line) for m in members], contacts,
                                     handshapes, fsw, clip.metadata["confidence"]))
    entries.sort(key=lambda e: e.gloss)
    return entries, problems


def _source_text(label: str, tag: str) -> str:
    return f"{label}; entry source {tag}" if tag else label


def import_fsw(
    sources: list[str | os.PathLike[str]],
    directory: str | os.PathLike[str],
    *,
    source_label: str | None = None,
    license: str | None = None,
    fmt: str | None = None,
    analyzer=None,
    reach=None,
) -> ImportReport:
    """Import the signs of ``sources`` into the lexicon folder ``directory`` (created if it
    does not exist): keyframe files, the handshapes they use, and the index block.

    ``source_label`` names where the signs come from in every file's ``source=`` (default:
    an SPML file's puddle, else the file's name); ``license`` is written as ``license=``
    (default: CC BY-SA 3.0 for SPML, SignPuddle's licence, else nothing).

    Returns the report; a source that cannot be read at all and every sign that fails are in
    its ``problems`` (the others are still imported).

    Raises:
        LexiconError: ``directory`` exists but is not a lexicon that can be written to.
    """
    from .lexdir import write_entries

    report = ImportReport(directory=os.fspath(directory))
    signs: list[SourceSign] = []
    labels: dict[str, str] = {}
    licenses: dict[str, str | None] = {}
    for src in sources:
        try:
            got, problems, info = read_source(src, fmt)
        except InputFileError as e:
            report.problems.append(Problem.from_error(e))
            continue
        report.problems += problems
        signs += got
        if source_label:
            label = source_label
        elif info.get("puddle") or info.get("name"):
            label = "SignPuddle Online, puddle " + " ".join(
                p for p in (info.get("puddle"), info.get("name")) if p)
        else:
            label = Path(src).name
        labels[os.fspath(src)] = label
        licenses[os.fspath(src)] = license if license is not None else (
            "CC BY-SA 3.0" if info else None)
    report.signs = len(signs) + sum(1 for p in report.problems if p.item)
    if reach is None:
        reach = avatar_reach()
    for lic in sorted({v for v in licenses.values() if v is not None}) or [None]:
        chosen = [s for s in signs if licenses.get(s.path) == lic]
        entries, problems = build_entries(
            chosen, source=lambda s: _source_text(labels[s.path], s.tag), license=lic,
            analyzer=analyzer, reach=reach)
        report.entries += entries
        report.problems += problems
    try:
        written, replaced, refused = write_entries(Path(directory), report.entries)
    except OSError as e:
        raise LexiconError(f"cannot write: {e.strerror or e}", path=directory) from None
    report.entries = written
    report.replaced = replaced
    report.problems += refused
    # In the order the sources were given, then by line within each.
    order = {os.fspath(src): i for i, src in reversed(list(enumerate(sources)))}
    report.problems.sort(key=lambda p: (order.get(p.path or "", len(order)), p.path or "",
                                        p.line or 0))
    return report
