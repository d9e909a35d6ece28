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
from pathlib import Path

import numpy as np

from ... import rotation
from ...errors import ModelError, OutputError
from ..model import Animation, Material, Mesh, Skeleton, Submesh, Track
from .common import (
    BINARY_MAGIC,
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
        v = np.frombuffer(self.data, "<f4", n, self.pos).astype(np.float64)
        if not np.all(np.isfinite(v)):
            self.fail("non-finite number (NaN or infinity)", item)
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
        pos = np.empty((nv, 3))
        nrm = np.empty((nv, 3))
        cid = np.empty(nv, np.int32)
        ccount = np.empty(nv, np.int32)
        uv = np.empty((nv, nt, 2))
        phys = np.empty(nv) if ns else None
        inf_b, inf_w = [], []
        for i in range(nv):
            vi = f"{item} vertex {i}"
            v = r.floats(6, vi)
            pos[i], nrm[i] = v[:3], v[3:]
            cid[i], ccount[i] = r.ints(2, vi + " collapse")
            uv[i] = r.floats(2 * nt, vi + " texture coordinates").reshape(nt, 2)
            ni = r.count(vi + " influence count", 8)
            raw = r.data[r.pos:r.pos + 8 * ni]
            r.pos += 8 * ni
            pairs = np.frombuffer(raw, np.dtype([("bone", "<i4"), ("weight", "<f4")]))
            if np.any(pairs["bone"] < 0):
                r.fail(f"negative influence bone id {int(pairs['bone'].min())}", vi)
            w = pairs["weight"].astype(np.float64)
            if not np.all(np.isfinite(w)):
                r.fail("non-finite influence weight", vi)
            inf_b.append(pairs["bone"].astype(np.int32))
            inf_w.append(w)
            if phys is not None:
                (phys[i],) = r.floats(1, vi + " physique")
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
        width = max((len(b) for b in inf_b), default=0)
        bones_a = np.full((nv, width), -1, np.int32)
        weights_a = np.zeros((nv, width))
        for i, (b, w) in enumerate(zip(inf_b, inf_w, strict=True)):
            bones_a[i, :len(b)] = b
            weights_a[i, :len(w)] = w
        subs.append(Submesh(
            material=material, positions=pos, normals=nrm, texcoords=uv,
            influence_bones=bones_a, influence_weights=weights_a,
            faces=np.ascontiguousarray(faces, np.int32), collapse_ids=cid,
            collapse_counts=ccount, lod_count=nl, physique=phys, springs=springs,
            spring_coefficients=coef, spring_lengths=length,
        ))
    r.done()
    return Mesh(name=stem(path), submeshes=tuple(subs))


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
    if not np.all(np.isfinite(a)):
        raise ValueError("cannot write non-finite numbers")
    return a.astype("<f4").tobytes()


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
    tmp = target.with_name(f".{target.name}.tmp{os.getpid()}")
    try:
        tmp.write_bytes(data)
        os.replace(tmp, target)
    except OSError as e:
        tmp.unlink(missing_ok=True)
        raise OutputError(f"{target}: cannot write: {e.strerror or e}") from None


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
            counts = s.influence_counts
            for i in range(nv):
                used = s.influence_bones[i] >= 0
                inf = np.zeros(int(counts[i]), np.dtype([("bone", "<i4"), ("weight", "<f4")]))
                inf["bone"] = s.influence_bones[i][used]
                w = s.influence_weights[i][used]
                if not np.all(np.isfinite(w)):
                    raise ValueError("cannot write non-finite numbers")
                inf["weight"] = w
                parts = [_f32([s.positions[i], s.normals[i]]),
                         _i32([s.collapse_ids[i], s.collapse_counts[i]]),
                         _f32(s.texcoords[i]), _I.pack(int(counts[i])), inf.tobytes()]
                if ns:
                    parts.append(_f32([s.physique[i]]))
                yield b"".join(parts)
            for (a, b), c, ln in zip(s.springs, s.spring_coefficients, s.spring_lengths,
                                     strict=True):
                yield _i32([a, b]) + _f32([c, ln])
            yield _i32(s.faces)

    _write(path, "mesh", build)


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
