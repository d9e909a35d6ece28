"""Cal3D XML files: readers and writers for skeletons (.xsf), meshes (.xmf), animations (.xaf)
and materials (.xrf).

Reading follows the Cal3D 0.11 loaders (reference/cal3d.md §1): the file is wrapped in a dummy
root because it has two top-level elements; the HEADER is optional; MAGIC and VERSION are
checked on the HEADER and, when present, on the main element (VERSION >= 699, no upper bound);
element names compare case-insensitively, attribute names case-sensitively; children are read
positionally; ``ID``, ``NUMBONES``, ``NUMCHILD(S)`` and ``NUMMAPS`` are ignored; quaternions are
converted from Cal3D's conjugated ``x y z w`` at this boundary (``rotation.from_cal3d``) and
nothing the file says is normalised.

Deliberate deviations (the library crashes, or silently reads something the file does not
say): a HEADER without MAGIC or VERSION, a missing required attribute or ``NAME``, a text field
with too many numbers (Cal3D's shared stringstream leaks them into the next field) or too few
(Cal3D reads 0), non-finite numbers, out-of-range PARENTID/CHILDID/face/spring ids, a count
attribute that disagrees with the number of elements, duplicate tracks or keyframe times, and
malformed XML (TinyXML tolerates a missing end tag) are all refused with a :class:`ModelError`
naming the file, line and item.

Each reader takes an optional ``data``, the file's bytes when the caller has read them already
(the parse cache does, so that what it stores is the parse of exactly the bytes it hashed);
``path`` then only names the part and the file in messages.

Writers emit ``repr()`` floats (the shortest text that reads back exactly), so write → read
gives identical arrays.
"""

from __future__ import annotations

import os
import re

import numpy as np

from ... import rotation
from ...errors import InputFileError, ModelError, OutputError, XMLSecurityError
from ...fileio import write_atomic
from ...xmlsafe import parse_float, parse_int, parse_xml
from ..model import Animation, Material, Mesh, Skeleton, Submesh, Track
from .common import (
    FLOAT32_MAX,
    MAX_FILE_BYTES,
    MAX_INFLUENCES,
    MAX_TEXCOORD_SETS,
    WRITE_VERSION,
    XML_MAGIC,
    check_skeleton_links,
    check_xml_version,
    finite_float,
    read_file_bytes,
    stem,
)

__all__ = [
    "read_skeleton_xml",
    "read_mesh_xml",
    "read_material_xml",
    "read_animation_xml",
    "write_skeleton_xml",
    "write_mesh_xml",
    "write_material_xml",
    "write_animation_xml",
]

_MAIN = {"skeleton": "SKELETON", "mesh": "MESH", "animation": "ANIMATION", "material": "MATERIAL"}


# --------------------------------------------------------------------------------- reading


class _File:
    """One XML model file being read: its path, for messages, and its checked main element."""

    def __init__(self, path: str | os.PathLike[str], kind: str, data: bytes | None = None) -> None:
        self.path = os.fspath(path)
        self.kind = kind
        if data is None:
            data = read_file_bytes(path)
        try:
            root = parse_xml(data, self.path, wrap=True, max_bytes=MAX_FILE_BYTES)
        except XMLSecurityError:
            raise
        except InputFileError as e:
            raise ModelError(e.message, e.path, e.line, e.item) from None
        elements = [c for c in root if isinstance(c.tag, str)]
        main_name = _MAIN[kind]
        if not elements:
            raise ModelError(f"empty file: no <{main_name}> element", self.path)
        i = 0
        if _tag(elements[0]) == "HEADER":
            header = elements[0]
            magic = header.get("MAGIC")
            version = header.get("VERSION")
            # Cal3D dereferences NULL here (a segfault): a deliberate, clear refusal instead.
            if magic is None:
                self.fail("HEADER has no MAGIC attribute", header, "HEADER")
            if version is None:
                self.fail("HEADER has no VERSION attribute", header, "HEADER")
            self.check_magic(magic, header, "HEADER")
            check_xml_version(version, self.path, header.sourceline, "HEADER")
            i = 1
        if i >= len(elements):
            raise ModelError(f"no <{main_name}> element after the HEADER", self.path)
        main = elements[i]
        if _tag(main) != main_name:
            self.fail(f"expected <{main_name}>, found <{main.tag}>", main)
        if main.get("MAGIC") is not None:
            self.check_magic(main.get("MAGIC"), main, main_name)
        if main.get("VERSION") is not None:
            check_xml_version(main.get("VERSION"), self.path, main.sourceline, main_name)
        self.main = main

    def fail(self, message: str, element=None, item: str | None = None):
        line = element.sourceline if element is not None else None
        raise ModelError(message, self.path, line, item)

    def check_magic(self, magic: str, element, item: str) -> None:
        want = XML_MAGIC[self.kind]
        if magic.upper() != want:
            self.fail(f"invalid file format: MAGIC is {magic!r}, expected {want!r}", element, item)

    # -- attributes (Cal3D: atoi / atof on a required attribute, or a crash when missing)

    def attr(self, element, name: str, item: str) -> str:
        value = element.get(name)
        if value is None:
            self.fail(f"missing required attribute {name}", element, item)
        return value

    def int_attr(self, element, name: str, item: str, minimum: int | None = None) -> int:
        text = self.attr(element, name, item)
        value = self.parse_int(text, element, f"{item} {name}")
        if minimum is not None and value < minimum:
            self.fail(f"{name}={value} must be at least {minimum}", element, item)
        return value

    def float_attr(self, element, name: str, item: str) -> float:
        return self.parse_floats(self.attr(element, name, item), 1, element, f"{item} {name}")[0]

    def int_list_attr(self, element, name: str, count: int, item: str) -> list[int]:
        text = self.attr(element, name, item)
        parts = text.split()
        if len(parts) != count:
            self.fail(f"{name} needs {count} integers, found {len(parts)}: {text!r}", element, item)
        return [self.parse_int(p, element, f"{item} {name}") for p in parts]

    # -- element text

    def parse_int(self, text: str, element, item: str) -> int:
        try:
            return parse_int(text)
        except ValueError:
            self.fail(f"not an integer: {text!r}", element, item)

    def parse_floats(self, text: str, count: int, element, item: str) -> list[float]:
        parts = text.split()
        if len(parts) != count:
            # Cal3D reads every field from one shared stringstream: extra numbers leak into
            # the next field, missing ones read as 0. Both silently corrupt; refuse.
            what = "extra numbers would leak into the next field" if len(parts) > count \
                else "Cal3D would read the missing ones as 0"
            self.fail(f"expected {count} number{'s' * (count > 1)}, found {len(parts)} ({what})",
                      element, item)
        try:
            values = [parse_float(p) for p in parts]
        except ValueError:
            self.fail(f"not a number: {text.strip()!r}", element, item)
        for v in values:
            if v != v or v in (float("inf"), float("-inf")):
                self.fail(f"non-finite number in {text.strip()!r}", element, item)
            if abs(v) > FLOAT32_MAX:
                # Cal3D reads a float: 1e300 is infinity there, and a float32 cast here.
                self.fail(f"number out of the float range Cal3D reads in {text.strip()!r}",
                          element, item)
        return values

    def floats(self, element, count: int, item: str) -> list[float]:
        return self.parse_floats(element.text or "", count, element, item)

    def int_text(self, element, item: str) -> int:
        return self.parse_int(element.text or "", element, item)


def _tag(element) -> str:
    return element.tag.upper() if isinstance(element.tag, str) else ""


class _Children:
    """The positional reading of Cal3D: first child, then each next sibling, in order."""

    def __init__(self, f: _File, parent, item: str) -> None:
        self.f = f
        self.parent = parent
        self.item = item
        self.items = [c for c in parent if isinstance(c.tag, str)]
        self.i = 0

    def peek(self, name: str) -> bool:
        return self.i < len(self.items) and _tag(self.items[self.i]) == name

    def take(self, name: str, note: str = ""):
        if self.i >= len(self.items):
            self.f.fail(f"missing <{name}>{note}", self.parent, self.item)
        el = self.items[self.i]
        if _tag(el) != name:
            self.f.fail(f"expected <{name}>{note}, found <{el.tag}>", el, self.item)
        self.i += 1
        return el

    def end(self, what: str) -> None:
        if self.i < len(self.items):
            el = self.items[self.i]
            self.f.fail(f"unexpected <{el.tag}> ({what})", el, self.item)


def read_skeleton_xml(path: str | os.PathLike[str], data: bytes | None = None) -> Skeleton:
    """Read an XML skeleton (.xsf)."""
    f = _File(path, "skeleton", data)
    names, parents, children, lines = [], [], [], []
    t, q, lt, lq = [], [], [], []
    for i, bone in enumerate(c for c in f.main if isinstance(c.tag, str)):
        item = f"BONE {i}"
        if _tag(bone) != "BONE":
            f.fail(f"expected <BONE>, found <{bone.tag}>", bone, item)
        name = bone.get("NAME")
        if name is None:  # Cal3D throws std::logic_error
            f.fail("BONE has no NAME attribute", bone, item)
        item = f"BONE {i} {name!r}"
        ch = _Children(f, bone, item)
        t.append(f.floats(ch.take("TRANSLATION"), 3, item + " TRANSLATION"))
        q.append(f.floats(ch.take("ROTATION"), 4, item + " ROTATION"))
        lt.append(f.floats(ch.take("LOCALTRANSLATION"), 3, item + " LOCALTRANSLATION"))
        lq.append(f.floats(ch.take("LOCALROTATION"), 4, item + " LOCALROTATION"))
        parents.append(f.int_text(ch.take("PARENTID"), item + " PARENTID"))
        kids = []
        while ch.peek("CHILDID"):
            kids.append(f.int_text(ch.take("CHILDID"), item + " CHILDID"))
        ch.end("only CHILDID elements may follow PARENTID")
        names.append(name)
        children.append(tuple(kids))
        lines.append(bone.sourceline)
    if not names:
        f.fail("skeleton has no bones", f.main, "SKELETON")
    parents_a = np.array(parents, dtype=np.int32)
    children_t = tuple(children)
    check_skeleton_links(parents_a, children_t, f.path, lines, names)
    return Skeleton(
        names=tuple(names),
        parents=parents_a,
        children=children_t,
        translation=np.array(t, dtype=np.float64),
        rotation=rotation.from_cal3d(np.array(q, dtype=np.float64)),
        inv_bind_translation=np.array(lt, dtype=np.float64),
        inv_bind_rotation=rotation.from_cal3d(np.array(lq, dtype=np.float64)),
    )


def _exact_count(f: _File, parent, name: str, count: int, attr: str, item: str, start=0,
                 kids=None):
    """The ``count`` children named ``name`` from ``start`` on, and the children after them.

    ``kids`` is the parent's element children when the caller already has them (a submesh
    asks three times: vertices, springs, faces).
    """
    if kids is None:
        kids = [c for c in parent if isinstance(c.tag, str)]
    got = kids[start:start + count]
    if not all(el.tag == name for el in got):  # the exact spelling is the common case
        for j, el in enumerate(got):
            if _tag(el) != name:
                f.fail(f"expected <{name}> number {j + 1} of {attr}={count}, found "
                       f"<{el.tag}>", el, item)
    if len(got) < count:
        f.fail(f"{attr}={count} but only {len(got)} <{name}> elements", parent, item)
    return got, kids[start + count:]


def read_mesh_xml(path: str | os.PathLike[str], data: bytes | None = None) -> Mesh:
    """Read an XML mesh (.xmf). Faces are kept exactly as written (the XML loader never flips)."""
    f = _File(path, "mesh", data)
    n_sub = f.int_attr(f.main, "NUMSUBMESH", "MESH", minimum=0)
    subs, rest = _exact_count(f, f.main, "SUBMESH", n_sub, "NUMSUBMESH", "MESH")
    if rest:
        f.fail(f"more than NUMSUBMESH={n_sub} elements (Cal3D ignores the rest; refused)",
               rest[0], "MESH")
    return Mesh(name=stem(path), submeshes=tuple(_read_submesh(f, s, k) for k, s in enumerate(subs)))


def _read_submesh(f: _File, sub, k: int) -> Submesh:
    item = f"SUBMESH {k}"
    material = f.int_attr(sub, "MATERIAL", item)
    nv = f.int_attr(sub, "NUMVERTICES", item, minimum=0)
    nf = f.int_attr(sub, "NUMFACES", item, minimum=0)
    nl = f.int_attr(sub, "NUMLODSTEPS", item, minimum=0)
    ns = f.int_attr(sub, "NUMSPRINGS", item, minimum=0)
    nt = f.int_attr(sub, "NUMTEXCOORDS", item, minimum=0)
    if nt > MAX_TEXCOORD_SETS:
        f.fail(f"NUMTEXCOORDS={nt} is more than the limit of {MAX_TEXCOORD_SETS}", sub, item)
    # Every count is checked against the elements present before anything is allocated.
    kids = [c for c in sub if isinstance(c.tag, str)]
    verts, rest = _exact_count(f, sub, "VERTEX", nv, "NUMVERTICES", item, kids=kids)
    fast = _fast_vertices(verts, nt, ns)
    pos, nrm, uv, cid, ccount, phys, inf_b, inf_w = fast if fast is not None else \
        _careful_vertices(f, verts, item, nt, ns)
    spring_els, rest = _exact_count(f, sub, "SPRING", ns, "NUMSPRINGS", item, start=nv,
                                    kids=kids)
    springs = np.zeros((ns, 2), np.int32)
    coef = np.zeros(ns)
    length = np.zeros(ns)
    for j, el in enumerate(spring_els):
        si = f"{item} SPRING {j}"
        springs[j] = _check_ids(f, f.int_list_attr(el, "VERTEXID", 2, si), nv, el, si)
        coef[j] = f.float_attr(el, "COEF", si)
        length[j] = f.float_attr(el, "LENGTH", si)
    face_els, rest = _exact_count(f, sub, "FACE", nf, "NUMFACES", item, start=nv + ns,
                                  kids=kids)
    faces = _fast_faces(face_els, nv)
    if faces is None:
        faces = np.zeros((nf, 3), np.int32)
        for j, el in enumerate(face_els):
            fi = f"{item} FACE {j}"
            faces[j] = _check_ids(f, f.int_list_attr(el, "VERTEXID", 3, fi), nv, el, fi)
    if rest:
        f.fail(f"unexpected <{rest[0].tag}> after the NUMFACES={nf} faces", rest[0], item)
    width = max((len(b) for b in inf_b), default=0)
    bones_a = np.full((nv, width), -1, np.int32)
    weights_a = np.zeros((nv, width))
    for i, (b, w) in enumerate(zip(inf_b, inf_w, strict=True)):
        bones_a[i, :len(b)] = b
        weights_a[i, :len(w)] = w
    return Submesh(
        material=material, positions=pos, normals=nrm, texcoords=uv,
        influence_bones=bones_a, influence_weights=weights_a, faces=faces,
        collapse_ids=cid, collapse_counts=ccount, lod_count=nl, physique=phys,
        springs=springs, spring_coefficients=coef, spring_lengths=length,
    )


def _careful_vertices(f: _File, verts, item: str, nt: int, ns: int):
    """Every vertex read by the rules, element by element, with a precise error for each
    problem: the authoritative path (the fast one only takes files it can prove regular)."""
    nv = len(verts)
    pos = np.empty((nv, 3))
    nrm = np.empty((nv, 3))
    uv = np.empty((nv, nt, 2))
    cid = np.full(nv, -1, np.int32)
    ccount = np.zeros(nv, np.int32)
    phys = np.empty(nv) if ns > 0 else None
    inf_b: list[list[int]] = []
    inf_w: list[list[float]] = []
    for i, v in enumerate(verts):
        vi = f"{item} VERTEX {i}"
        n_inf = f.int_attr(v, "NUMINFLUENCES", vi, minimum=0)
        if n_inf > MAX_INFLUENCES:
            f.fail(f"NUMINFLUENCES={n_inf} is more than the limit of {MAX_INFLUENCES}", v, vi)
        ch = _Children(f, v, vi)
        pos[i] = f.floats(ch.take("POS"), 3, vi + " POS")
        nrm[i] = f.floats(ch.take("NORM"), 3, vi + " NORM")
        if ch.peek("COLLAPSEID"):
            cid[i] = f.int_text(ch.take("COLLAPSEID"), vi + " COLLAPSEID")
            ccount[i] = f.int_text(ch.take("COLLAPSECOUNT", " after COLLAPSEID"),
                                   vi + " COLLAPSECOUNT")
        for j in range(nt):
            uv[i, j] = f.floats(ch.take("TEXCOORD", f" (NUMTEXCOORDS={nt})"), 2, vi + " TEXCOORD")
        bones, weights = [], []
        for _ in range(n_inf):
            el = ch.take("INFLUENCE", f" (NUMINFLUENCES={n_inf})")
            bones.append(f.int_attr(el, "ID", vi + " INFLUENCE", minimum=0))
            weights.append(f.floats(el, 1, vi + " INFLUENCE")[0])
        inf_b.append(bones)
        inf_w.append(weights)
        if phys is not None:
            phys[i] = f.floats(ch.take("PHYSIQUE", f" (NUMSPRINGS={ns})"), 1, vi + " PHYSIQUE")[0]
        ch.end("after the influences" + (" and PHYSIQUE" if ns else ""))
    return pos, nrm, uv, cid, ccount, phys, inf_b, inf_w


_UINT_LINES = re.compile(r"(?:[0-9]+\n)*")
_FACE_LINES = re.compile(r"(?:[ \t]*[0-9]+[ \t]+[0-9]+[ \t]+[0-9]+[ \t]*\n)*")


def _fast_vertices(verts, nt: int, ns: int):
    """The common, regular layout read with as little Python per vertex as possible.

    Takes the vertices only when each one's children are exactly POS, NORM, NUMTEXCOORDS
    TEXCOORDs, NUMINFLUENCES INFLUENCEs (plain ids) and PHYSIQUE iff springs, with the right
    count of tokens in each; returns ``None`` on anything else (including any number that does
    not parse or is not finite), and the careful reader then finds and reports the problem.
    Values are parsed with ``float()``, exactly as the careful path does.
    """
    nv = len(verts)
    patterns: dict[str, list[str]] = {}
    tail = ["PHYSIQUE"] if ns else []
    vec: list[str] = []  # pos, normal and texture coordinates, 6 + 2 nt tokens per vertex
    counts: list[str] = []
    ids: list[str] = []
    weights: list[str] = []
    phys: list[str] = []
    n_fixed = 2 + nt
    for v in verts:
        n_text = v.get("NUMINFLUENCES")
        pattern = patterns.get(n_text)
        if pattern is None:
            if n_text is None or not _UINT_LINES.fullmatch(n_text + "\n") \
                    or len(n_text) > 6 or int(n_text) > MAX_INFLUENCES:
                return None  # the careful path says what is wrong (before any allocation)
            pattern = patterns[n_text] = ["POS", "NORM"] + ["TEXCOORD"] * nt + \
                ["INFLUENCE"] * int(n_text) + tail
        kids = list(v)
        if [k.tag for k in kids] != pattern:
            return None
        counts.append(n_text)
        for k in kids[:n_fixed]:
            vec.append(k.text or "")
        for k in kids[n_fixed:len(pattern) - len(tail)]:
            ids.append(k.get("ID") or "x")
            weights.append(k.text or "")
        if ns:
            phys.append(kids[-1].text or "")
    vec_tokens = " ".join(vec).split()
    if len(vec_tokens) != nv * (6 + 2 * nt):
        return None
    # one token per field: a field with two numbers and one with none would sum up right
    if any(len(t.split()) != n for t, n in zip(vec, ([3, 3] + [2] * nt) * nv, strict=True)):
        return None
    w_tokens = [w.strip() for w in weights]
    p_tokens = [w.strip() for w in phys]
    if any(not w or " " in w for w in w_tokens + p_tokens):
        return None
    if not _UINT_LINES.fullmatch("\n".join(ids) + "\n" if ids else ""):
        return None
    tokens = vec_tokens + w_tokens + p_tokens
    # ASCII and no underscore is what separates float()'s forms from C's: other scripts'
    # digits and "1_0" go to the careful path, which refuses them with the place.
    if any("_" in t for t in tokens) or not "".join(tokens).isascii():
        return None
    try:
        values = np.array([float(t) for t in tokens], dtype=np.float64)
    except ValueError:
        return None
    if not np.all(np.abs(values) <= FLOAT32_MAX):  # NaN and infinities fail this too
        return None
    n_vec = len(vec_tokens)
    block = values[:n_vec].reshape(nv, 6 + 2 * nt)
    flat_w = values[n_vec:n_vec + len(w_tokens)].tolist()
    flat_b = [int(i) for i in ids]
    inf_b, inf_w = [], []
    at = 0
    for c in map(int, counts):
        inf_b.append(flat_b[at:at + c])
        inf_w.append(flat_w[at:at + c])
        at += c
    return (
        block[:, 0:3].copy(), block[:, 3:6].copy(), block[:, 6:].reshape(nv, nt, 2).copy(),
        np.full(nv, -1, np.int32), np.zeros(nv, np.int32),
        values[n_vec + len(w_tokens):].copy() if ns else None, inf_b, inf_w,
    )


def _fast_faces(face_els, nv: int):
    """``(f, 3) int32`` faces when every VERTEXID is three plain in-range ids, else ``None``."""
    if not face_els:
        return np.zeros((0, 3), np.int32)
    text = "\n".join(el.get("VERTEXID") or "x" for el in face_els) + "\n"
    if not _FACE_LINES.fullmatch(text):
        return None
    faces = np.array(text.split(), dtype=np.int64).reshape(len(face_els), 3)
    if faces.max() >= nv:
        return None
    return faces.astype(np.int32)

def _check_ids(f: _File, ids: list[int], n: int, element, item: str) -> list[int]:
    for i in ids:
        if not 0 <= i < n:  # Cal3D indexes past its vertex buffer
            f.fail(f"vertex id {i} is out of range (0..{n - 1})", element, item)
    return ids


def read_material_xml(path: str | os.PathLike[str], data: bytes | None = None) -> Material:
    """Read an XML material (.xrf)."""
    f = _File(path, "material", data)
    ch = _Children(f, f.main, "MATERIAL")
    colours = []
    for name in ("AMBIENT", "DIFFUSE", "SPECULAR"):
        el = ch.take(name)
        values = []
        for part in (el.text or "").split():
            values.append(f.parse_int(part, el, f"MATERIAL {name}"))
        if len(values) != 4:
            f.fail(f"expected 4 integers r g b a, found {len(values)}", el, f"MATERIAL {name}")
        if any(not 0 <= c <= 255 for c in values):  # Cal3D wraps them into a byte
            f.fail(f"colour components must be 0..255, found {values}", el, f"MATERIAL {name}")
        colours.append(np.array(values, dtype=np.uint8))
    shininess = f.floats(ch.take("SHININESS"), 1, "MATERIAL SHININESS")[0]
    maps = []
    while ch.peek("MAP"):
        el = ch.take("MAP")
        name = (el.text or "").strip()
        if not name:
            f.fail("empty MAP (no texture file name)", el, "MATERIAL MAP")
        maps.append(name)
    ch.end("only MAP elements may follow SHININESS")
    return Material(name=stem(path), ambient=colours[0], diffuse=colours[1],
                    specular=colours[2], shininess=shininess, maps=tuple(maps))


def read_animation_xml(path: str | os.PathLike[str], data: bytes | None = None) -> Animation:
    """Read an XML animation (.xaf). Keyframes are sorted by TIME (stable), as Cal3D does."""
    f = _File(path, "animation", data)
    duration = f.float_attr(f.main, "DURATION", "ANIMATION")
    if not duration > 0:
        f.fail(f"the duration of the animation is invalid: DURATION={duration!r} must be > 0",
               f.main, "ANIMATION")
    n_tracks = f.int_attr(f.main, "NUMTRACKS", "ANIMATION", minimum=0)
    track_els, rest = _exact_count(f, f.main, "TRACK", n_tracks, "NUMTRACKS", "ANIMATION")
    if rest:
        f.fail(f"more than NUMTRACKS={n_tracks} elements (Cal3D ignores the rest; refused)",
               rest[0], "ANIMATION")
    tracks = []
    seen: dict[int, int] = {}
    for k, tr in enumerate(track_els):
        item = f"TRACK {k}"
        bone = f.int_attr(tr, "BONEID", item, minimum=0)
        if bone in seen:
            f.fail(f"a second track for BONEID {bone} (the first is TRACK {seen[bone]}; Cal3D "
                   "would blend both)", tr, item)
        seen[bone] = k
        item = f"TRACK {k} (BONEID {bone})"
        nk = f.int_attr(tr, "NUMKEYFRAMES", item, minimum=1)
        key_els, rest = _exact_count(f, tr, "KEYFRAME", nk, "NUMKEYFRAMES", item)
        if rest:
            f.fail(f"more than NUMKEYFRAMES={nk} elements (Cal3D ignores the rest; refused)",
                   rest[0], item)
        times = np.empty(nk)
        trans = np.empty((nk, 3))
        rots = np.empty((nk, 4))
        lines = []
        for j, key in enumerate(key_els):
            ki = f"{item} KEYFRAME {j}"
            times[j] = f.float_attr(key, "TIME", ki)
            ch = _Children(f, key, ki)
            # TRANSLATION is required by the 0.11 loader (later versions made it optional).
            trans[j] = f.floats(ch.take("TRANSLATION"), 3, ki + " TRANSLATION")
            rots[j] = f.floats(ch.take("ROTATION"), 4, ki + " ROTATION")
            ch.end("a KEYFRAME holds TRANSLATION and ROTATION only")
            lines.append(key.sourceline)
        order = np.argsort(times, kind="stable")
        times, trans, rots = times[order], trans[order], rots[order]
        dup = np.nonzero(np.diff(times) == 0)[0]
        if dup.size:
            f.fail(f"two keyframes at TIME={float(times[dup[0]])!r} (interpolating between them "
                   "divides by zero)", key_els[int(order[dup[0] + 1])], item)
        tracks.append(Track(bone=bone, times=times, translations=trans,
                            rotations=rotation.from_cal3d(rots)))
    return Animation(name=stem(path), duration=duration, tracks=tuple(tracks))


# --------------------------------------------------------------------------------- writing


def _nums(values) -> str:
    return " ".join(finite_float(v) for v in np.asarray(values, dtype=np.float64).ravel())


def _escape(text: str) -> str:
    for a, b in (("&", "&amp;"), ("<", "&lt;"), (">", "&gt;"), ('"', "&quot;")):
        text = text.replace(a, b)
    if any(ord(c) < 32 and c not in "\t\n\r" for c in text):
        raise OutputError(f"name {text!r} contains control characters XML cannot hold")
    return text


def _write_text(path: str | os.PathLike[str], lines: list[str]) -> None:
    """Write beside the target and rename, so a failed write never leaves half a file."""
    write_atomic(path, "\n".join(lines) + "\n")


def _header(kind: str) -> str:
    return f'<HEADER MAGIC="{XML_MAGIC[kind]}" VERSION="{WRITE_VERSION}"/>'


def _guard(what: str, fn):
    try:
        return fn()
    except ValueError as e:
        raise OutputError(f"{what}: {e}") from None


def write_skeleton_xml(skeleton: Skeleton, path: str | os.PathLike[str]) -> None:
    """Write ``skeleton`` as an XML skeleton file."""
    q = rotation.to_cal3d(skeleton.rotation)
    lq = rotation.to_cal3d(skeleton.inv_bind_rotation)

    def build():
        out = [_header("skeleton"), f'<SKELETON NUMBONES="{len(skeleton)}">']
        for i, name in enumerate(skeleton.names):
            kids = skeleton.children[i]
            out.append(f'  <BONE ID="{i}" NAME="{_escape(name)}" NUMCHILDS="{len(kids)}">')
            out.append(f"    <TRANSLATION>{_nums(skeleton.translation[i])}</TRANSLATION>")
            out.append(f"    <ROTATION>{_nums(q[i])}</ROTATION>")
            out.append(f"    <LOCALTRANSLATION>{_nums(skeleton.inv_bind_translation[i])}"
                       "</LOCALTRANSLATION>")
            out.append(f"    <LOCALROTATION>{_nums(lq[i])}</LOCALROTATION>")
            out.append(f"    <PARENTID>{int(skeleton.parents[i])}</PARENTID>")
            out.extend(f"    <CHILDID>{int(c)}</CHILDID>" for c in kids)
            out.append("  </BONE>")
        out.append("</SKELETON>")
        return out

    _write_text(path, _guard(f"{path}: skeleton", build))


def write_mesh_xml(mesh: Mesh, path: str | os.PathLike[str]) -> None:
    """Write ``mesh`` as an XML mesh file."""

    def build():
        out = [_header("mesh"), f'<MESH NUMSUBMESH="{len(mesh.submeshes)}">']
        for s in mesh.submeshes:
            nv = len(s.positions)
            nt = s.texcoords.shape[1] if s.texcoords.ndim == 3 else 0
            ns = len(s.springs)
            if ns and s.physique is None:
                raise ValueError("a submesh with springs needs physique weights")
            out.append(
                f'  <SUBMESH NUMVERTICES="{nv}" NUMFACES="{len(s.faces)}" '
                f'NUMLODSTEPS="{int(s.lod_count)}" NUMSPRINGS="{ns}" NUMTEXCOORDS="{nt}" '
                f'MATERIAL="{int(s.material)}">'
            )
            counts = s.influence_counts
            for i in range(nv):
                out.append(f'    <VERTEX ID="{i}" NUMINFLUENCES="{int(counts[i])}">')
                out.append(f"      <POS>{_nums(s.positions[i])}</POS>")
                out.append(f"      <NORM>{_nums(s.normals[i])}</NORM>")
                if s.collapse_ids[i] != -1 or s.collapse_counts[i] != 0:
                    out.append(f"      <COLLAPSEID>{int(s.collapse_ids[i])}</COLLAPSEID>")
                    out.append(f"      <COLLAPSECOUNT>{int(s.collapse_counts[i])}</COLLAPSECOUNT>")
                for j in range(nt):
                    out.append(f"      <TEXCOORD>{_nums(s.texcoords[i, j])}</TEXCOORD>")
                for b, w in zip(s.influence_bones[i], s.influence_weights[i], strict=True):
                    if b >= 0:
                        out.append(f'      <INFLUENCE ID="{int(b)}">{finite_float(w)}</INFLUENCE>')
                if ns:
                    out.append(f"      <PHYSIQUE>{finite_float(s.physique[i])}</PHYSIQUE>")
                out.append("    </VERTEX>")
            for (a, b), c, ln in zip(s.springs, s.spring_coefficients, s.spring_lengths, strict=True):
                out.append(f'    <SPRING VERTEXID="{int(a)} {int(b)}" COEF="{finite_float(c)}" '
                           f'LENGTH="{finite_float(ln)}"/>')
            for a, b, c in s.faces:
                out.append(f'    <FACE VERTEXID="{int(a)} {int(b)} {int(c)}"/>')
            out.append("  </SUBMESH>")
        out.append("</MESH>")
        return out

    _write_text(path, _guard(f"{path}: mesh", build))


def write_material_xml(material: Material, path: str | os.PathLike[str]) -> None:
    """Write ``material`` as an XML material file."""

    def colour(c) -> str:
        c = np.asarray(c)
        if c.shape != (4,) or np.any(c < 0) or np.any(c > 255):
            raise ValueError(f"colour {c!r} is not 4 components in 0..255")
        return " ".join(str(int(x)) for x in c)

    def build():
        out = [_header("material"), f'<MATERIAL NUMMAPS="{len(material.maps)}">']
        out.append(f"  <AMBIENT>{colour(material.ambient)}</AMBIENT>")
        out.append(f"  <DIFFUSE>{colour(material.diffuse)}</DIFFUSE>")
        out.append(f"  <SPECULAR>{colour(material.specular)}</SPECULAR>")
        out.append(f"  <SHININESS>{finite_float(material.shininess)}</SHININESS>")
        for m in material.maps:
            if not m.strip() or m != m.strip():
                raise ValueError(f"map name {m!r} is empty or has surrounding spaces")
            out.append(f"  <MAP>{_escape(m)}</MAP>")
        out.append("</MATERIAL>")
        return out

    _write_text(path, _guard(f"{path}: material", build))


def write_animation_xml(animation: Animation, path: str | os.PathLike[str]) -> None:
    """Write ``animation`` as an XML animation file."""

    def build():
        if not animation.duration > 0:
            raise ValueError(f"duration {animation.duration!r} must be > 0")
        out = [_header("animation"),
               f'<ANIMATION DURATION="{finite_float(animation.duration)}" '
               f'NUMTRACKS="{len(animation.tracks)}">']
        for tr in animation.tracks:
            if len(tr.times) == 0:
                raise ValueError(f"track of bone {tr.bone} has no keyframes")
            out.append(f'  <TRACK BONEID="{int(tr.bone)}" NUMKEYFRAMES="{len(tr.times)}">')
            q = rotation.to_cal3d(tr.rotations)
            for t, tt, qq in zip(tr.times, tr.translations, q, strict=True):
                out.append(f'    <KEYFRAME TIME="{finite_float(t)}">')
                out.append(f"      <TRANSLATION>{_nums(tt)}</TRANSLATION>")
                out.append(f"      <ROTATION>{_nums(qq)}</ROTATION>")
                out.append("    </KEYFRAME>")
            out.append("  </TRACK>")
        out.append("</ANIMATION>")
        return out

    _write_text(path, _guard(f"{path}: animation", build))
