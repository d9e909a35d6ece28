"""Cal3D binary files: readers and writers for .csf, .cmf, .caf and .crf (reference §2).

Little-endian int32/float32 without padding; strings are an int32 length that includes the
trailing NUL, then the bytes. The header is a 4-byte magic and an int32 version in
699..1100; the 0.11 layout has no version-dependent fields.

Like Cal3D, the mesh reader may swap the 2nd and 3rd index of every face of a submesh: when the
first face's ``(p0 − p1) × (p2 − p1)`` points along its first vertex's normal, i.e. the face is
clockwise seen from that normal (computed in float32, as the library does). The XML reader
never does this, so a mesh whose first face is counter-clockwise reads the same from both.

Every count is checked against the bytes that remain before anything is allocated, so a
corrupt or hostile count cannot ask for gigabytes; non-finite floats, negative counts and ids,
out-of-range vertex ids and trailing bytes are refused (deliberate deviations: the library
would read garbage or crash). Values are float32 in these files: writing rounds float64 data to
float32, so write → read is exact for float32-representable data (the test character is).
"""

from __future__ import annotations

import os
import struct
import sys
from pathlib import Path

import numpy as np

from ... import rotation
from ...errors import ModelError, OutputError
from ...fileio import write_atomic
from ..model import Animation, Material, Mesh, Skeleton, Submesh, Track
from .common import (
    BINARY_MAGIC,
    FLOAT32_MAX,
    MAX_INFLUENCES,
    MAX_TEXCOORD_SETS,
    WRITE_VERSION,
    check_binary_version,
    check_skeleton_links,
    read_file_bytes,
    stem,
)

__all__ = [
    "read_skeleton_binary",
    "read_mesh_binary",
    "read_material_binary",
    "read_animation_binary",
    "write_skeleton_binary",
    "write_mesh_binary",
    "write_material_binary",
    "write_animation_binary",
]

_I = struct.Struct("<i")


def _finite32(bits: np.ndarray) -> np.ndarray:
    """Which float32 bit patterns are finite (the exponent not all ones), tested on the bits:
    casting a signalling NaN to float64 would raise numpy's "invalid value" warning first."""
    return (bits & 0x7F800000) != 0x7F800000


class _Reader:
    """A bounds-checked cursor over a binary model file."""

    def __init__(self, path, kind: str) -> None:
        self.path = os.fspath(path)
        self.data = read_file_bytes(path)
        self.pos = 0
        magic = BINARY_MAGIC[kind]
        if self.data[:4] != magic:
            raise ModelError(
                f"invalid file format: not a binary Cal3D {kind} (magic {self.data[:4]!r}, "
                f"expected {magic!r})", self.path, None, "header")
        self.pos = 4
        check_binary_version(self.int("header version"), self.path)

    def fail(self, message: str, item: str):
        raise ModelError(f"{message} (at byte {self.pos})", self.path, None, item)

    def need(self, n: int, item: str) -> None:
        if self.pos + n > len(self.data):
            self.fail(f"file is truncated: {n} more bytes needed, {len(self.data) - self.pos} "
                      "left", item)

    def int(self, item: str) -> int:
        self.need(4, item)
        (v,) = _I.unpack_from(self.data, self.pos)
        self.pos += 4
        return v

    def ints(self, n: int, item: str) -> np.ndarray:
        self.need(4 * n, item)
        v = np.frombuffer(self.data, "<i4", n, self.pos).astype(np.int32)
        self.pos += 4 * n
        return v

    def floats(self, n: int, item: str) -> np.ndarray:
        self.need(4 * n, item)
        if not np.all(_finite32(np.frombuffer(self.data, "<u4", n, self.pos))):
            self.fail("non-finite number (NaN or infinity)", item)
        v = np.frombuffer(self.data, "<f4", n, self.pos).astype(np.float64)
        self.pos += 4 * n
        return v

    def count(self, item: str, min_bytes_each: int, minimum: int = 0) -> int:
        """A count field, refused when negative or larger than the rest of the file allows."""
        n = self.int(item)
        if n < minimum:
            self.fail(f"count {n} must be at least {minimum}", item)
        left = len(self.data) - self.pos
        if n * min_bytes_each > left:
            self.fail(f"count {n} needs at least {n * min_bytes_each} bytes, only {left} left",
                      item)
        return n

    def string(self, item: str) -> str:
        n = self.count(item, 1)
        raw = self.data[self.pos:self.pos + n]
        self.pos += n
        raw = raw.split(b"\0", 1)[0]  # the library builds a C string: it ends at the NUL
        try:
            return raw.decode("utf-8")
        except UnicodeDecodeError:
            self.fail(f"string {raw!r} is not UTF-8", item)

    def done(self) -> None:
        if self.pos != len(self.data):
            self.fail(f"{len(self.data) - self.pos} unexpected bytes after the end of the data",
                      "end of file")


def read_skeleton_binary(path: str | os.PathLike[str]) -> Skeleton:
    """Read a binary skeleton (.csf)."""
    r = _Reader(path, "skeleton")
    # A bone is at least a 4-byte string length, 14 floats and 2 ints.
    n = r.count("bone count", 4 + 14 * 4 + 8, minimum=1)
    names, parents, children = [], [], []
    values = np.empty((n, 14))
    for i in range(n):
        item = f"bone {i}"
        names.append(r.string(item + " name"))
        item = f"bone {i} {names[-1]!r}"
        values[i] = r.floats(14, item)
        parents.append(r.int(item + " parent id"))
        kids = r.count(item + " child count", 4)
        children.append(tuple(int(c) for c in r.ints(kids, item + " child ids")))
    r.done()
    parents_a = np.array(parents, np.int32)
    check_skeleton_links(parents_a, tuple(children), r.path, None, names)
    return Skeleton(
        names=tuple(names), parents=parents_a, children=tuple(children),
        translation=values[:, 0:3].copy(), rotation=rotation.from_cal3d(values[:, 3:7]),
        inv_bind_translation=values[:, 7:10].copy(),
        inv_bind_rotation=rotation.from_cal3d(values[:, 10:14]),
    )


def read_animation_binary(path: str | os.PathLike[str]) -> Animation:
    """Read a binary animation (.caf); keys are sorted by time (stable), as Cal3D does."""
    r = _Reader(path, "animation")
    (duration,) = r.floats(1, "duration")
    if not duration > 0:
        r.fail(f"the duration of the animation is invalid: {duration!r} must be > 0", "duration")
    n = r.count("track count", 8 + 32, minimum=1)  # the binary loader needs a track
    tracks = []
    seen: dict[int, int] = {}
    for k in range(n):
        bone = r.int(f"track {k} bone id")
        if bone < 0:
            r.fail(f"bone id {bone} must be >= 0", f"track {k}")
        if bone in seen:
            r.fail(f"a second track for bone {bone} (the first is track {seen[bone]})",
                   f"track {k}")
        seen[bone] = k
        item = f"track {k} (bone {bone})"
        nk = r.count(item + " keyframe count", 32, minimum=1)
        keys = r.floats(8 * nk, item + " keyframes").reshape(nk, 8)
        order = np.argsort(keys[:, 0], kind="stable")
        keys = keys[order]
        if np.any(np.diff(keys[:, 0]) == 0):
            r.fail("two keyframes at the same time (interpolating between them divides by "
                   "zero)", item)
        tracks.append(Track(bone=bone, times=keys[:, 0].copy(), translations=keys[:, 1:4].copy(),
                            rotations=rotation.from_cal3d(keys[:, 4:8])))
    r.done()
    return Animation(name=stem(path), duration=float(duration), tracks=tuple(tracks))


def _flip_winding(positions: np.ndarray, normals: np.ndarray, faces: np.ndarray) -> bool:
    """The binary loader's decision, in float32 like the library's CalVector arithmetic."""
    if len(faces) == 0:
        return False
    p = positions.astype(np.float32)
    a, b, c = faces[0]
    n = np.cross(p[a] - p[b], p[c] - p[b])
    return bool(np.dot(n, normals[a].astype(np.float32)) > 0)


def read_mesh_binary(path: str | os.PathLike[str]) -> Mesh:
    """Read a binary mesh (.cmf), with Cal3D's load-time face winding rule (module doc)."""
    r = _Reader(path, "mesh")
    n_sub = r.count("submesh count", 24)
    subs = []
    for k in range(n_sub):
        item = f"submesh {k}"
        head = r.ints(6, item)
        material, nv, nf, nl, ns, nt = (int(x) for x in head)
        for name, value in (("vertex", nv), ("face", nf), ("LOD", nl), ("spring", ns),
                            ("texture coordinate", nt)):
            if value < 0:
                r.fail(f"{name} count {value} must be >= 0", item)
        per_vertex = 24 + 8 + 8 * nt + 4 + (4 if ns else 0)
        if nv * per_vertex + ns * 16 + nf * 12 > len(r.data) - r.pos:
            r.fail(f"counts ({nv} vertices, {ns} springs, {nf} faces) need more bytes than the "
                   "file has left", item)
        if nt > MAX_TEXCOORD_SETS:  # the byte check cannot see it in a submesh without vertices
            r.fail(f"{nt} texture coordinate sets, more than the limit of {MAX_TEXCOORD_SETS}",
                   item)
        pos, nrm, uv, cid, ccount, bones_a, weights_a, phys = _read_vertices(r, item, nv, nt, ns)
        springs = np.empty((ns, 2), np.int32)
        coef = np.empty(ns)
        length = np.empty(ns)
        for j in range(ns):
            springs[j] = r.ints(2, f"{item} spring {j}")
            coef[j], length[j] = r.floats(2, f"{item} spring {j}")
        faces = r.ints(3 * nf, item + " faces").reshape(nf, 3)
        for what, ids in (("spring", springs), ("face", faces)):
            bad = (ids < 0) | (ids >= nv)
            if bad.any():
                j = int(np.argwhere(bad)[0, 0])
                r.fail(f"vertex id {int(ids[bad][0])} is out of range (0..{nv - 1})",
                       f"{item} {what} {j}")
        if _flip_winding(pos, nrm, faces):
            faces = faces[:, [0, 2, 1]]
        subs.append(Submesh(
            material=material, positions=pos, normals=nrm, texcoords=uv,
            influence_bones=bones_a, influence_weights=weights_a,
            faces=np.ascontiguousarray(faces, np.int32), collapse_ids=cid,
            collapse_counts=ccount, lod_count=nl, physique=phys, springs=springs,
            spring_coefficients=coef, spring_lengths=length,
        ))
    r.done()
    return Mesh(name=stem(path), submeshes=tuple(subs))


def _read_vertices(r: _Reader, item: str, nv: int, nt: int, ns: int):
    """A submesh's vertex records, vectorised: one cheap pass finds where each record starts
    (they differ only in their influence count), then numpy gathers every field at once."""
    data = r.data
    n_words = len(data) // 4
    words_i = np.frombuffer(data, "<i4", n_words)
    words_f = np.frombuffer(data, "<f4", n_words)
    words_u = np.frombuffer(data, "<u4", n_words)
    # Every CMF field is 4 bytes, so records start on word boundaries.
    ints = memoryview(data)[:n_words * 4].cast("i") if sys.byteorder == "little" else words_i
    fixed = 8 + 2 * nt  # pos 3, normal 3, collapse id and count, texture coordinates
    extra = 1 if ns else 0  # the physique weight
    starts = np.empty(nv, np.int64)
    counts = np.empty(nv, np.int64)
    w = r.pos // 4
    for i in range(nv):
        at = w + fixed
        if at >= n_words:
            r.pos = 4 * w
            r.need(4 * (fixed + 1), f"{item} vertex {i}")
        c = int(ints[at])
        if c < 0 or c > MAX_INFLUENCES:
            r.pos = 4 * at
            r.fail(f"influence count {c} must be >= 0" if c < 0 else
                   f"{c} influences, more than the limit of {MAX_INFLUENCES}",
                   f"{item} vertex {i}")
        starts[i] = w
        counts[i] = c
        w = at + 1 + 2 * c + extra
    if w > n_words:
        r.pos = 4 * int(starts[-1])
        r.need(4 * (w - int(starts[-1])), f"{item} vertex {nv - 1}")

    def floats(offsets, what):
        bad = ~_finite32(words_u[offsets])
        if bad.any():
            i = int(np.argwhere(bad)[0, 0])
            r.pos = 4 * int(starts[i])
            r.fail(f"non-finite number (NaN or infinity) in the {what}", f"{item} vertex {i}")
        return words_f[offsets].astype(np.float64)

    s = starts[:, None]
    pos = floats(s + np.arange(3), "position")
    nrm = floats(s + 3 + np.arange(3), "normal")
    cid = words_i[starts + 6].astype(np.int32)
    ccount = words_i[starts + 7].astype(np.int32)
    uv = floats(s + 8 + np.arange(2 * nt), "texture coordinates").reshape(nv, nt, 2)
    base = starts + fixed + 1
    width = int(counts.max()) if nv else 0
    bones = np.full((nv, width), -1, np.int32)
    weights = np.zeros((nv, width))
    for j in range(width):
        used = counts > j
        b = words_i[base[used] + 2 * j]
        if np.any(b < 0):
            i = int(np.nonzero(used)[0][np.argmax(b < 0)])
            r.pos = 4 * int(starts[i])
            r.fail(f"negative influence bone id {int(b.min())}", f"{item} vertex {i}")
        bones[used, j] = b
        at = base[used] + 2 * j + 1
        bad = ~_finite32(words_u[at])
        if bad.any():
            i = int(np.nonzero(used)[0][np.argmax(bad)])
            r.pos = 4 * int(starts[i])
            r.fail("non-finite influence weight", f"{item} vertex {i}")
        weights[used, j] = words_f[at]
    phys = floats(base + 2 * counts, "physique weight") if ns else None
    r.pos = 4 * w
    return pos, nrm, uv, cid, ccount, bones, weights, phys


def read_material_binary(path: str | os.PathLike[str]) -> Material:
    """Read a binary material (.crf)."""
    r = _Reader(path, "material")
    r.need(12, "colours")
    colours = np.frombuffer(r.data, np.uint8, 12, r.pos).reshape(3, 4).copy()
    r.pos += 12
    (shininess,) = r.floats(1, "shininess")
    n = r.count("map count", 4)
    maps = tuple(r.string(f"map {i}") for i in range(n))
    r.done()
    return Material(name=stem(path), ambient=colours[0], diffuse=colours[1],
                    specular=colours[2], shininess=float(shininess), maps=maps)


# --------------------------------------------------------------------------------- writing


def _f32(values) -> bytes:
    if isinstance(values, (list, tuple)):
        values = np.concatenate([np.ravel(np.asarray(v, dtype=np.float64)) for v in values])
    a = np.asarray(values, dtype=np.float64).ravel()
    _check_f32(a)
    return a.astype("<f4").tobytes()


def _check_f32(a: np.ndarray) -> None:
    """Refuse what a float32 cannot hold (the cast would overflow to infinity, with a warning)."""
    if not np.all(np.isfinite(a)):
        raise ValueError("cannot write non-finite numbers")
    if a.size and float(np.max(np.abs(a))) > FLOAT32_MAX:
        raise ValueError(f"cannot write {float(np.max(np.abs(a))):g}: beyond the float range")


def _i32(values) -> bytes:
    return np.asarray(values, dtype=np.int64).ravel().astype("<i4").tobytes()


def _str(text: str) -> bytes:
    raw = text.encode("utf-8")
    if b"\0" in raw:
        raise ValueError(f"string {text!r} contains a NUL")
    return _I.pack(len(raw) + 1) + raw + b"\0"


def _head(kind: str) -> bytes:
    return BINARY_MAGIC[kind] + _I.pack(WRITE_VERSION)


def _write(path, kind: str, build) -> None:
    target = Path(path)
    try:
        data = b"".join(build())
    except ValueError as e:
        raise OutputError(f"{target}: {kind}: {e}") from None
    write_atomic(target, data)


def write_skeleton_binary(skeleton: Skeleton, path: str | os.PathLike[str]) -> None:
    """Write ``skeleton`` as a binary skeleton (.csf)."""

    def build():
        yield _head("skeleton") + _I.pack(len(skeleton))
        q = rotation.to_cal3d(skeleton.rotation)
        lq = rotation.to_cal3d(skeleton.inv_bind_rotation)
        for i, name in enumerate(skeleton.names):
            yield _str(name)
            yield _f32([skeleton.translation[i], q[i], skeleton.inv_bind_translation[i], lq[i]])
            kids = skeleton.children[i]
            yield _i32([int(skeleton.parents[i]), len(kids), *kids])

    _write(path, "skeleton", build)


def write_animation_binary(animation: Animation, path: str | os.PathLike[str]) -> None:
    """Write ``animation`` as a binary animation (.caf); the format needs at least one track."""

    def build():
        if not animation.tracks:
            raise ValueError("a binary animation needs at least one track")
        if not animation.duration > 0:
            raise ValueError(f"duration {animation.duration!r} must be > 0")
        yield _head("animation") + _f32([animation.duration]) + _I.pack(len(animation.tracks))
        for tr in animation.tracks:
            yield _i32([tr.bone, len(tr.times)])
            keys = np.column_stack([tr.times, tr.translations, rotation.to_cal3d(tr.rotations)])
            yield _f32(keys)

    _write(path, "animation", build)


def write_mesh_binary(mesh: Mesh, path: str | os.PathLike[str]) -> None:
    """Write ``mesh`` as a binary mesh (.cmf); faces are written as stored (see module doc)."""

    def build():
        yield _head("mesh") + _I.pack(len(mesh.submeshes))
        for s in mesh.submeshes:
            nv = len(s.positions)
            nt = s.texcoords.shape[1] if s.texcoords.ndim == 3 else 0
            ns = len(s.springs)
            if ns and s.physique is None:
                raise ValueError("a submesh with springs needs physique weights")
            yield _i32([s.material, nv, len(s.faces), s.lod_count, ns, nt])
            yield _vertex_records(s, nt, ns)
            for (a, b), c, ln in zip(s.springs, s.spring_coefficients, s.spring_lengths,
                                     strict=True):
                yield _i32([a, b]) + _f32([c, ln])
            yield _i32(s.faces)

    _write(path, "mesh", build)


def _vertex_records(s: Submesh, nt: int, ns: int) -> bytes:
    """All vertex records of a submesh in one numpy buffer (the inverse of _read_vertices)."""
    nv = len(s.positions)
    bones = np.asarray(s.influence_bones)
    used = bones >= 0
    counts = used.sum(axis=1).astype(np.int64)
    fixed = 8 + 2 * nt
    extra = 1 if ns else 0
    sizes = fixed + 1 + 2 * counts + extra
    starts = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
    buf = np.zeros(int(sizes.sum()), "<i4")
    fbuf = buf.view("<f4")
    st = starts[:, None]

    def put_floats(offsets, values):
        values = np.asarray(values, dtype=np.float64)
        _check_f32(values)
        fbuf[offsets] = values.astype(np.float32)

    put_floats(st + np.arange(3), s.positions)
    put_floats(st + 3 + np.arange(3), s.normals)
    buf[starts + 6] = s.collapse_ids
    buf[starts + 7] = s.collapse_counts
    put_floats(st + 8 + np.arange(2 * nt), np.asarray(s.texcoords).reshape(nv, 2 * nt))
    buf[starts + fixed] = counts
    # Influences keep their file order: the j-th used slot of a vertex is its j-th influence.
    slot = np.cumsum(used, axis=1) - 1
    rows, cols = np.nonzero(used)
    at = starts[rows] + fixed + 1 + 2 * slot[rows, cols]
    buf[at] = bones[rows, cols]
    put_floats(at + 1, np.asarray(s.influence_weights)[rows, cols])
    if ns:
        put_floats(starts + fixed + 1 + 2 * counts, s.physique)
    return buf.tobytes()


def write_material_binary(material: Material, path: str | os.PathLike[str]) -> None:
    """Write ``material`` as a binary material (.crf)."""

    def build():
        colours = np.array([material.ambient, material.diffuse, material.specular])
        if colours.shape != (3, 4) or np.any(colours < 0) or np.any(colours > 255):
            raise ValueError("colours must be three RGBA quadruples in 0..255")
        yield _head("material") + colours.astype(np.uint8).tobytes()
        yield _f32([material.shininess]) + _I.pack(len(material.maps))
        for m in material.maps:
            yield _str(m)

    _write(path, "material", build)
