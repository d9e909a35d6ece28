"""A prepared on-disk copy of parsed XML model files, so that a cold start skips the XML parse.

Parsing the bundled avatar's 5.7 MB ``.xmf`` costs most of a second; loading the same arrays
from an uncompressed ``.npz`` costs a few milliseconds. After a *successful* XML parse the
dataclasses are stored under :func:`cache_directory` (``$XDG_CACHE_HOME/signtrans/cal3d``);
the next read of the same bytes loads them instead.

Safety, in order of what could go wrong:

* **Stale entries.** An entry is keyed by a SHA-256 of the file's *content* (plus the cache
  format, the signtrans version and a digest of the parser's own source), not by its path,
  size and mtime: a same-size rewrite inside the mtime granularity, a restored backup or a
  ``cp -p`` would fool a stat key, and the XML reader changing during development would fool a
  version number. SHA-256 of the 5.7 MB mesh takes about 8 ms here (SHA extensions; blake2b
  took 15 ms, MD5 16 ms), against ~2 ms of reading the file, which every path does anyway.
  What is stored is the parse of exactly the bytes that were hashed (read once, parsed from
  memory), so a file changing during the read cannot put the wrong arrays under its key.
* **Damaged entries.** Every buffer is checked against the dtype and size the entry's metadata
  records and every array must lie inside its buffer, the zip members' CRC-32 is verified as
  they are read, the entry's key and kind must match, and the loaded objects must be self-consistent (shapes, face/spring/parent ids in
  range, finite values). Anything else (truncation, a flipped byte, another version's layout, a
  foreign file) is a miss: the file is parsed again and the entry rewritten.
* **No pickle**: everything is a numeric array; the object tree and strings are JSON in a
  ``uint8`` array, and loading uses ``allow_pickle=False``.
* **Optional**: a missing home directory, an unwritable or full disk, or ``SIGNTRANS_NO_CACHE=1``
  just means every read parses. Nothing is printed and no cache problem is ever raised (one
  that cannot be written is reported on the ``signtrans.cache`` logger, which ``--verbose``
  shows); errors in the source file come from the XML parse, exactly as without the cache
  (only a successful parse is stored, and a changed file has a new key).

Entries are written beside their final name and renamed (atomic), and read into memory
(``np.load`` without ``mmap_mode``, the zip CRC checked), never memory-mapped: a mapped file
that shrinks or is cut short is SIGBUS, not an exception. The directory is kept under
:data:`MAX_CACHE_BYTES` by deleting the least recently used entries (a hit refreshes the
entry's mtime).
"""

from __future__ import annotations

import os
from dataclasses import fields, is_dataclass, replace
from functools import cache
from pathlib import Path

import numpy as np

from ...cache import cache_dir, cache_disabled, report_skipped
from ..model import Animation, Material, Mesh, Skeleton, Submesh, Track
from .common import check_skeleton_links, read_file_bytes, stem

__all__ = ["cache_directory", "cached_read", "CACHE_FORMAT", "MIN_SOURCE_BYTES",
           "MAX_CACHE_BYTES"]

#: Bumped whenever the entry layout changes, so old entries are never misread.
CACHE_FORMAT = 1
#: Smaller XML files are parsed every time: below this, opening an ``.npz`` costs more than
#: the parse it saves (a 6 KB mesh parses in 0.3 ms and loads in 0.5 ms; the avatar's 15 KB
#: skeleton parses in 0.9 ms and loads in 0.4 ms; see ``benchmarks/bench_cal3d.py``).
MIN_SOURCE_BYTES = 8 * 1024
#: The cache directory is trimmed to this size, least recently used entries first.
MAX_CACHE_BYTES = 256 * 1024 * 1024

_TYPES = {c.__name__: c for c in (Skeleton, Submesh, Mesh, Material, Track, Animation)}
_KIND_TYPE = {"skeleton": Skeleton, "mesh": Mesh, "material": Material, "animation": Animation}
#: What a cached entry depends on besides the file: the parser, the data classes, the codec.
_SOURCES = ("xml.py", "common.py", "cache.py", "../model.py", "../../rotation.py",
            "../../xmlsafe.py")


def cache_directory() -> Path:
    """``$XDG_CACHE_HOME/signtrans/cal3d`` (default ``~/.cache/signtrans/cal3d``).

    Raises:
        RuntimeError: when there is no ``XDG_CACHE_HOME`` and no home directory.
    """
    return cache_dir() / "cal3d"


@cache
def _code_digest() -> bytes:
    """Digest of everything the parse result depends on besides the file itself."""
    from ... import __version__
    from ...cache import source_digest

    return source_digest(f"signtrans-cal3d-cache {CACHE_FORMAT} {__version__}",
                         Path(__file__).parent, _SOURCES)


def _key(kind: str, data: bytes) -> str:
    import hashlib

    h = hashlib.sha256(_code_digest())
    h.update(kind.encode() + b"\0")
    h.update(data)
    return h.hexdigest()[:32]


def _parse(kind: str, path, data: bytes):
    from . import xml

    return getattr(xml, f"read_{kind}_xml")(path, data)


def cached_read(kind: str, path: str | os.PathLike[str]):
    """The XML ``kind`` file at ``path`` (``"skeleton"``, ``"mesh"``, ``"material"`` or
    ``"animation"``), from the cache when it holds these exact bytes, else parsed (and stored).

    Identical, array for array and bit for bit, to ``xml.read_<kind>_xml(path)``, and raises
    exactly what that raises for a bad file.
    """
    data = read_file_bytes(path)
    if len(data) < MIN_SOURCE_BYTES or cache_disabled():
        return _parse(kind, path, data)
    try:
        key = _key(kind, data)
        entry = cache_directory() / f"{kind}-{key}.npz"
    except (OSError, RuntimeError) as err:  # sources unreadable; no home directory
        report_skipped(f"no model cache ({err}); models are parsed every time")
        return _parse(kind, path, data)
    obj = _load(entry, kind, key)
    if obj is None:
        obj = _parse(kind, path, data)
        _store(entry, kind, key, obj)
    if kind != "skeleton":  # parts are named by their file, which the content does not say
        obj = replace(obj, name=stem(path))
    return obj


# ------------------------------------------------------------------------------ encoding


class _Packer:
    """Collects a tree's arrays into one flat buffer per dtype.

    An ``.npz`` member costs a header parse (``ast.literal_eval``) on load, about 0.1 ms: the
    avatar's 130 arrays as members took longer to load than the rest of the entry together.
    """

    def __init__(self) -> None:
        self.parts: dict[str, list[np.ndarray]] = {}
        self.sizes: dict[str, int] = {}

    def encode(self, value):
        """A JSON-able tree for ``value``."""
        if isinstance(value, np.ndarray):
            if value.dtype.kind not in "biuf":
                raise TypeError(f"cannot cache an array of dtype {value.dtype}")
            dt = value.dtype.str
            offset = self.sizes.get(dt, 0)
            self.parts.setdefault(dt, []).append(value.ravel())
            self.sizes[dt] = offset + value.size
            return {"dtype": dt, "offset": offset, "shape": list(value.shape)}
        if is_dataclass(value) and type(value).__name__ in _TYPES:
            return {"type": type(value).__name__,
                    "fields": {f.name: self.encode(getattr(value, f.name)) for f in fields(value)}}
        if isinstance(value, tuple):
            return [self.encode(v) for v in value]
        if isinstance(value, float):
            return {"float": value.hex()}  # exact, and no JSON float formatting involved
        if value is None or isinstance(value, str) or (isinstance(value, int)
                                                       and not isinstance(value, bool)):
            return value
        raise TypeError(f"cannot cache a {type(value).__name__}")

    def buffers(self) -> dict[str, np.ndarray]:
        """The members to save: ``b0``, ``b1``, … in the order of :attr:`dtypes`."""
        return {f"b{i}": np.concatenate(self.parts[dt]) for i, dt in enumerate(self.parts)}

    @property
    def dtypes(self) -> list[str]:
        return list(self.parts)


def _decode(node, buffers: dict[str, np.ndarray]):
    if node is None or isinstance(node, str) or (isinstance(node, int)
                                                 and not isinstance(node, bool)):
        return node
    if isinstance(node, list):
        return tuple(_decode(v, buffers) for v in node)
    if isinstance(node, dict):
        if set(node) == {"dtype", "offset", "shape"}:
            buf = buffers[node["dtype"]]
            shape = tuple(int(n) for n in node["shape"])
            start = int(node["offset"])
            stop = start + int(np.prod(shape, dtype=np.int64))
            if min(shape, default=0) < 0 or not 0 <= start <= stop <= len(buf):
                raise ValueError("array outside its buffer")
            return buf[start:stop].reshape(shape)
        if set(node) == {"float"}:
            return float.fromhex(node["float"])
        if set(node) == {"type", "fields"}:
            cls = _TYPES[node["type"]]
            given = node["fields"]
            if not isinstance(given, dict) or set(given) != {f.name for f in fields(cls)}:
                raise ValueError(f"fields of {cls.__name__} do not match")
            return cls(**{k: _decode(v, buffers) for k, v in given.items()})
    raise ValueError("unexpected node")


# ------------------------------------------------------------------------------ checking


def _want(ok: bool) -> None:
    if not ok:
        raise ValueError("inconsistent cache entry")


def _arr(a, dtype: str, shape: tuple) -> None:
    """``a`` is an array of ``dtype`` whose shape matches ``shape`` (``None`` = any length)."""
    _want(isinstance(a, np.ndarray) and a.dtype == np.dtype(dtype) and a.ndim == len(shape)
          and all(s is None or s == n for s, n in zip(shape, a.shape, strict=True)))
    if a.dtype.kind == "f":
        _want(bool(np.isfinite(a).all()))


def _ids(a, n: int) -> None:
    _want(a.size == 0 or (int(a.min()) >= 0 and int(a.max()) < n))


def _check(kind: str, obj) -> None:
    """The invariants every successful parse has; raises ``ValueError`` if one is broken."""
    _want(type(obj) is _KIND_TYPE[kind])
    if kind == "skeleton":
        n = len(obj.names)
        _want(n > 0 and all(isinstance(s, str) for s in obj.names) and len(obj.children) == n)
        _want(all(isinstance(c, int) for kids in obj.children for c in kids))
        _arr(obj.parents, "int32", (n,))
        for a, w in ((obj.translation, 3), (obj.rotation, 4), (obj.inv_bind_translation, 3),
                     (obj.inv_bind_rotation, 4)):
            _arr(a, "float64", (n, w))
        from ...errors import ModelError

        try:
            check_skeleton_links(obj.parents, obj.children, "cache")
        except ModelError:
            raise ValueError("bad skeleton links") from None
    elif kind == "mesh":
        for s in obj.submeshes:
            _want(type(s) is Submesh and isinstance(s.material, int)
                  and isinstance(s.lod_count, int))
            v = len(s.positions)
            _arr(s.positions, "float64", (v, 3))
            _arr(s.normals, "float64", (v, 3))
            _arr(s.texcoords, "float64", (v, None, 2))
            _arr(s.influence_bones, "int32", (v, None))
            _arr(s.influence_weights, "float64", s.influence_bones.shape)
            _want(s.influence_bones.size == 0 or int(s.influence_bones.min()) >= -1)
            _arr(s.faces, "int32", (None, 3))
            _ids(s.faces, v)
            _arr(s.collapse_ids, "int32", (v,))
            _arr(s.collapse_counts, "int32", (v,))
            _arr(s.springs, "int32", (None, 2))
            _ids(s.springs, v)
            _arr(s.spring_coefficients, "float64", (len(s.springs),))
            _arr(s.spring_lengths, "float64", (len(s.springs),))
            if len(s.springs):
                _arr(s.physique, "float64", (v,))
            else:
                _want(s.physique is None)
    elif kind == "material":
        for c in (obj.ambient, obj.diffuse, obj.specular):
            _arr(c, "uint8", (4,))
        _want(isinstance(obj.shininess, float) and all(isinstance(m, str) for m in obj.maps))
    else:
        _want(isinstance(obj.duration, float) and obj.duration > 0)
        for t in obj.tracks:
            _want(type(t) is Track and isinstance(t.bone, int) and t.bone >= 0)
            k = len(t.times)
            _want(k >= 1)
            _arr(t.times, "float64", (k,))
            _arr(t.translations, "float64", (k, 3))
            _arr(t.rotations, "float64", (k, 4))


# ------------------------------------------------------------------------------ the files


def _load(entry: Path, kind: str, key: str):
    """The objects in ``entry``, or ``None`` if it is missing, damaged or not for ``key``."""
    import json

    try:
        with np.load(entry, allow_pickle=False) as npz:
            meta = json.loads(npz["meta"].tobytes().decode("utf-8"))
            if not (isinstance(meta, dict) and meta.get("format") == CACHE_FORMAT
                    and meta.get("kind") == kind and meta.get("key") == key):
                return None
            buffers = {}
            for i, (dt, size) in enumerate(meta["buffers"]):
                b = npz[f"b{i}"]
                if b.dtype.str != dt or b.shape != (size,):
                    return None
                buffers[dt] = b
        obj = _decode(meta["tree"], buffers)
        _check(kind, obj)
    except Exception:  # noqa: BLE001 - missing or damaged in any way: a miss, never an error
        return None
    try:
        os.utime(entry)  # recently used: kept when the directory is trimmed
    except OSError:
        pass
    return obj


def _store(entry: Path, kind: str, key: str, obj) -> None:
    """Write ``obj`` as ``entry``, atomically; silently nothing if that is impossible."""
    import json

    from ...fileio import atomic_file

    try:
        packer = _Packer()
        tree = packer.encode(obj)
        buffers = packer.buffers()
        meta = json.dumps({"format": CACHE_FORMAT, "kind": kind, "key": key,
                           "buffers": [[dt, packer.sizes[dt]] for dt in packer.dtypes],
                           "tree": tree}, ensure_ascii=False).encode("utf-8")
        entry.parent.mkdir(parents=True, exist_ok=True)
        with atomic_file(entry, fsync=True) as handle:
            np.savez(handle, allow_pickle=False, meta=np.frombuffer(meta, np.uint8), **buffers)
        _trim(entry.parent, entry)
    except OSError as err:  # read-only or full: parse next time too, and say so
        report_skipped(f"{entry.parent}: cannot write the model cache "
                       f"({err.strerror or err}); models are parsed every time")
    except (ValueError, TypeError):  # not ours to encode: such a model is never cached
        pass


def _trim(directory: Path, keep: Path) -> None:
    """Delete least recently used entries beyond :data:`MAX_CACHE_BYTES`, and stale temps."""
    from ...cache import trim

    trim(directory, keep, MAX_CACHE_BYTES)
