"""The timeline build memo on disk, so that a new process starts warm (issue 16, sixth round).

Within one process :meth:`Timeline.build <signtrans.motion.timeline.Timeline.build>` keeps
the placements, via keys and ready pose it solved in a memo dict (the pipeline keeps one for
all its timelines), and most of a long sentence's build is those solves. Every CLI run and
every batch worker used to start with an empty one; :class:`DiskMemo` stores it beside the
lemma index and the model cache (``$XDG_CACHE_HOME/signtrans/motion``) and loads it into
the next process's memo.

Why it cannot give a wrong answer:

* **What an entry is keyed on.** Every entry of the memo is keyed on all of its own inputs
  as they are (the pose it starts from, to the bit; the placement's hand, site, offset,
  palm, fingers and contact; a transition's end pose, time and speed limits; …): a changed
  lexicon entry, another tempo or another sign gives other keys, so it meets no entry of the
  old one. What the keys leave out is what the in-process memo takes to be fixed: the
  skeleton, the body sites and the code that solves them. The file's name is a SHA-256 of
  those: the skeleton's and the sites' *content* (every array, name and number, not their
  ids or file names), the sources of the modules the motion is decided in
  (:data:`_SOURCES`), the signtrans, numpy and Python versions and the machine's
  architecture, and :data:`FORMAT`. Anything else is another file.
* **Damage.** The entry is an uncompressed ``.npz`` of the poses (``(k, bones, 4)``
  float64, each distinct pose once), one byte buffer (the keys' byte strings) and a JSON
  tree; the zip's CRC-32 of each member is checked as it is read, the file must name its
  own key, format and bone count, and every pose must be finite. A truncated, corrupt or
  foreign file is ignored (a cold start) and rewritten by the next save. No pickle: loading
  runs no code from the file.
* **Concurrency.** A save reads the file again, adds this process's entries (its own win)
  and replaces it atomically (:func:`signtrans.fileio.atomic_file`): batch workers that save
  at once lose at most the other's newest entries (last writer wins), never the file.
* **Bounded.** At most :data:`signtrans.motion.timeline._MEMO_SIZE` entries of each kind
  (the newest); other keys' files (another avatar, older code) are trimmed to
  :data:`MAX_CACHE_BYTES` in all, least recently used first.
* **Optional.** ``SIGNTRANS_NO_CACHE=1`` reads and writes nothing; a folder that cannot be
  written only costs speed, and is reported once on the ``signtrans.cache`` logger, which
  ``--verbose`` shows.
"""

from __future__ import annotations

import os
from dataclasses import fields
from functools import cache
from pathlib import Path

import numpy as np

__all__ = ["DiskMemo", "FORMAT", "MAX_CACHE_BYTES", "memo_directory"]

#: Bumped whenever the file layout or the memo's structure changes.
FORMAT = 2
#: The memo folder is trimmed to this size, least recently used files first (one file is at
#: most about 2 × 2,048 entries of a few KB: ~20 MB with the bundled avatar).
MAX_CACHE_BYTES = 128 * 1024 * 1024
#: Whether pipelines use the disk memo at all. The test suite turns it off in its own
#: process (tests/conftest.py): a test that patches a motion function and builds through a
#: pipeline would otherwise leave entries solved by the patched code for the tests after it
#: (the code digest covers the sources, not what a test patches in at run time).
ENABLED = True
#: The sources the remembered solves depend on besides their inputs (relative to the
#: package): the motion, the character (skeleton, kinematics, skinning, sites), the
#: rotation, spatial and banded helpers, and the keyframe model the placements come from.
_SOURCES = ("motion/*.py", "character/*.py", "rotation.py", "spatial.py", "banded.py",
            "lexicon/keyframes.py")


def memo_directory() -> Path:
    """``$XDG_CACHE_HOME/signtrans/motion`` (default ``~/.cache/signtrans/motion``).

    Raises:
        RuntimeError: when there is no ``XDG_CACHE_HOME`` and no home directory.
    """
    from ..cache import cache_dir

    return cache_dir() / "motion"


@cache
def _code_digest() -> bytes:
    """SHA-256 of the code the memo's solves depend on and of the versions that run it."""
    import platform
    import sys

    from .. import __version__
    from ..cache import source_digest

    return source_digest(f"signtrans-motion-memo {FORMAT} {__version__} {np.__version__} "
                         f"{sys.version_info[:3]} {platform.machine()}",
                         Path(__file__).resolve().parent.parent, _SOURCES)


def _digest(value, h) -> None:
    """Feed the content of ``value`` (a skeleton, a site table and what they hold) into
    ``h``, tagged by type so that different structures cannot collide; ``TypeError`` for
    anything it does not know (then there is no disk memo, rather than a guessed key)."""
    if value is None or isinstance(value, (bool, np.bool_)):
        h.update(f"<{value!r}>".encode())
    elif isinstance(value, (int, np.integer)):
        h.update(f"i{int(value)};".encode())
    elif isinstance(value, (float, np.floating)):
        h.update(f"f{float(value).hex()};".encode())
    elif isinstance(value, str):
        h.update(f"s{len(value)}:".encode() + value.encode("utf-8"))
    elif isinstance(value, np.ndarray):
        a = np.ascontiguousarray(value)
        h.update(f"a{a.dtype.str}{a.shape}:".encode())
        h.update(a.tobytes())
    elif isinstance(value, (tuple, list)):
        h.update(f"t{len(value)}(".encode())
        for v in value:
            _digest(v, h)
        h.update(b")")
    elif isinstance(value, dict):
        h.update(f"d{type(value).__name__}{len(value)}{{".encode())
        for k in sorted(value, key=repr):
            _digest(k, h)
            _digest(value[k], h)
        h.update(b"}")
        # a site table's parts, skin and hand samples live in attributes, not items
        for name in ("parts", "surface", "hands"):
            if hasattr(value, name):
                h.update(name.encode())
                _digest(getattr(value, name), h)
    elif hasattr(value, "__dataclass_fields__"):
        h.update(f"D{type(value).__name__}(".encode())
        for f in fields(value):
            h.update(f.name.encode())
            _digest(getattr(value, f.name), h)
        h.update(b")")
    elif type(value).__name__ == "BodySurface":
        # its trees and boxes are built from the regions
        h.update(b"BodySurface")
        _digest(value.regions, h)
    else:
        raise TypeError(f"cannot key the disk memo on a {type(value).__name__}")


def memo_key(skeleton, sites) -> str:
    """The file key for this skeleton and these sites with this code (hex)."""
    import hashlib

    h = hashlib.sha256(_code_digest())
    _digest(skeleton, h)
    h.update(b"|sites|")
    _digest(sites, h)
    return h.hexdigest()[:32]


# ------------------------------------------------------------------------------ encoding


class _Packer:
    """Encodes memo entries as a JSON-able tree over one byte buffer and one array of poses,
    each distinct byte string and pose once (the same pose starts many keys and ends
    others)."""

    def __init__(self, n_bones: int) -> None:
        self.n_bones = n_bones
        self.chunks: list[bytes] = []
        self.size = 0
        self.seen: dict[bytes, int] = {}
        self.poses: list[np.ndarray] = []
        self.pose_ids: dict[bytes, int] = {}

    def _bytes(self, data: bytes) -> list[int]:
        offset = self.seen.get(data)
        if offset is None:
            offset = self.seen[data] = self.size
            self.chunks.append(data)
            self.size += len(data)
        return [offset, len(data)]

    def _pose(self, pose: np.ndarray) -> int:
        if pose.dtype != np.float64 or pose.shape != (self.n_bones, 4):
            raise TypeError(f"not a pose: {pose.dtype} {pose.shape}")
        data = pose.tobytes()
        i = self.pose_ids.get(data)
        if i is None:
            i = self.pose_ids[data] = len(self.poses)
            self.poses.append(pose)
        return i

    def encode(self, value):
        from .timeline import KeyRef, _Builder

        if value is None or isinstance(value, (bool, str)):
            return value
        if isinstance(value, np.bool_):
            return bool(value)
        if isinstance(value, int):
            return value
        if isinstance(value, (float, np.floating)):
            return {"f": float(value).hex()}  # exact
        if isinstance(value, bytes):
            return {"y": self._bytes(value)}
        if isinstance(value, np.ndarray):
            return {"p": self._pose(value)}
        if isinstance(value, tuple):
            return {"t": [self.encode(v) for v in value]}
        if type(value) is _Builder:
            return {"B": [[float(d).hex() for d in value.durations],
                          [self._pose(p) for p in value.poses],
                          [bool(s) for s in value.stops],
                          [bool(s) for s in value.linear],
                          [[getattr(r, f.name) for f in fields(KeyRef)] for r in value.refs]]}
        raise TypeError(f"cannot store a {type(value).__name__} in the disk memo")

    def buffers(self) -> dict[str, np.ndarray]:
        poses = (np.stack(self.poses) if self.poses
                 else np.zeros((0, self.n_bones, 4), np.float64))
        return {"blob": np.frombuffer(b"".join(self.chunks), dtype=np.uint8), "poses": poses}


class _Unpacker:
    def __init__(self, blob: bytes, poses: np.ndarray) -> None:
        self.blob = blob
        self.poses = poses  # (k, bones, 4) float64, checked finite by the caller

    def _slice(self, where) -> bytes:
        offset, size = (int(x) for x in where)
        if not (0 <= offset and 0 <= size and offset + size <= len(self.blob)):
            raise ValueError("outside the buffer")
        return self.blob[offset:offset + size]

    def _pose(self, i) -> np.ndarray:
        if not (isinstance(i, int) and 0 <= i < len(self.poses)):
            raise ValueError("no such pose")
        return self.poses[i]

    def decode(self, node):
        if node is None or isinstance(node, (bool, str, int)):
            return node
        if isinstance(node, dict) and len(node) == 1:
            (tag, v), = node.items()
            if tag == "f":
                return float.fromhex(v)
            if tag == "y":
                return self._slice(v)
            if tag == "p":
                return self._pose(v)
            if tag == "t":
                return tuple(self.decode(x) for x in v)
            if tag == "B":
                return self._builder(*v)
        raise ValueError("unexpected node")

    def _builder(self, durations, poses, stops, linear, refs):
        from .timeline import KeyRef, _Builder

        b = _Builder(self._pose(poses[0]))
        b.durations = [float.fromhex(d) for d in durations]
        b.poses = [self._pose(p) for p in poses]
        b.stops = [bool(s) for s in stops]
        b.linear = [bool(s) for s in linear]
        b.refs = [KeyRef(*r) for r in refs]
        k = len(b.poses)
        if not (len(b.durations) == len(b.stops) == k and len(b.linear) == k - 1
                and all(isinstance(r.key, int) and 0 <= r.key < k for r in b.refs)):
            raise ValueError("inconsistent via record")
        return b


# ------------------------------------------------------------------------------ the file


class DiskMemo:
    """The disk copy of a build memo for one skeleton and one set of sites.

    :meth:`load` puts what the file holds into a memo dict (``Timeline.build``'s ``memo``)
    before the first build; :meth:`save` writes what the builds added since, merged with
    what other processes wrote meanwhile. Neither ever raises for the cache itself: a
    missing, damaged or foreign file loads nothing, and a file that cannot be written is
    reported on the ``signtrans.cache`` logger once and skipped.

    Attributes:
        path: the file, or ``None`` when there is no disk memo (``SIGNTRANS_NO_CACHE``, no
            home folder, sites or a skeleton it cannot key on).
        loaded: entries the last :meth:`load` found (placements + vias).
        written: entries the file held after this object's last save (0: none written).
    """

    def __init__(self, skeleton, sites) -> None:
        from ..cache import cache_disabled, report_skipped

        self.skeleton = skeleton
        self.sites = sites
        self.path: Path | None = None
        self.loaded = 0
        self.written = 0
        self._saved: set = set()  # (kind, key) of the entries the file is known to hold
        if cache_disabled() or not ENABLED:
            return
        try:
            self.key = memo_key(skeleton, sites)
            self.path = memo_directory() / f"memo-{self.key}.npz"
        except (OSError, RuntimeError) as err:  # no sources, no home folder
            report_skipped(f"no motion memo ({err}); every run solves its placements anew")
        except TypeError:  # sites of a kind it cannot key on: no disk memo, quietly
            pass

    # -- reading -------------------------------------------------------------------------
    def _read(self) -> dict | None:
        """``{"placed": {…}, "routed": {…}, "ready": pose or None}`` from the file, or
        ``None`` when it is missing, damaged or not for this key."""
        import json

        if self.path is None:
            return None
        n = len(self.skeleton)
        try:
            with np.load(self.path, allow_pickle=False) as npz:
                meta = json.loads(npz["meta"].tobytes().decode("utf-8"))
                if not (isinstance(meta, dict) and meta.get("format") == FORMAT
                        and meta.get("key") == self.key and meta.get("bones") == n):
                    return None
                blob, poses = npz["blob"], npz["poses"]
            if not (blob.dtype == np.uint8 and blob.shape == (meta["size"],)
                    and poses.dtype == np.float64 and poses.ndim == 3
                    and poses.shape[1:] == (n, 4) and np.isfinite(poses).all()):
                return None
            unpack = _Unpacker(blob.tobytes(), poses)
            out = {kind: {unpack.decode(k): unpack.decode(v) for k, v in meta[kind]}
                   for kind in ("placed", "routed")}
            out["ready"] = None if meta["ready"] is None else unpack.decode(meta["ready"])
            for kind in ("placed", "routed"):
                if not all(isinstance(k, tuple) for k in out[kind]):
                    return None
        except Exception:  # noqa: BLE001 - missing or damaged in any way: a miss, never an error
            return None
        return out

    def load(self, memo: dict) -> int:
        """Put the file's entries into ``memo`` (set up for this skeleton and these sites,
        as ``Timeline.build`` would); the number of placements and vias loaded."""
        from .timeline import _memo

        placed, routed = _memo(memo, self.skeleton, self.sites)
        found = self._read()
        self.loaded = 0
        if found is None:
            return 0
        for kind, into in (("placed", placed), ("routed", routed)):
            for k, v in found[kind].items():
                into.setdefault(k, v)
                self._saved.add((kind, k))
        if found["ready"] is not None and memo.get("ready") is None:
            memo["ready"] = found["ready"]
        try:
            os.utime(self.path)  # recently used: kept when the folder is trimmed
        except OSError:
            pass
        self.loaded = len(found["placed"]) + len(found["routed"])
        return self.loaded

    # -- writing -------------------------------------------------------------------------
    def save(self, memo: dict) -> bool:
        """Write ``memo``'s entries (those of this skeleton and sites) merged with the
        file's, if the builds added any since :meth:`load` or the last save; whether it
        wrote."""
        from .timeline import _MEMO_SIZE

        if self.path is None or memo.get("for") != (id(self.skeleton), id(self.sites)):
            return False
        ours = {kind: memo.get(kind, {}) for kind in ("placed", "routed")}
        if all((kind, k) in self._saved for kind, d in ours.items() for k in d):
            return False
        found = self._read() or {"placed": {}, "routed": {}, "ready": None}
        merged = {}
        for kind in ("placed", "routed"):
            both = {k: v for k, v in found[kind].items() if k not in ours[kind]}
            both.update(ours[kind])  # ours last: the newest are kept
            keys = list(both)[-_MEMO_SIZE:]
            merged[kind] = [(k, both[k]) for k in keys]
        ready = memo.get("ready")
        if ready is None:
            ready = found["ready"]
        if self._write(merged, ready):
            self._saved = {(kind, k) for kind in merged for k, _ in merged[kind]}
            self.written = len(self._saved)
            return True
        return False

    def _write(self, merged: dict, ready) -> bool:
        import json

        from ..cache import report_skipped
        from ..fileio import atomic_file

        try:
            pack = _Packer(len(self.skeleton))
            tree = {kind: [[pack.encode(k), pack.encode(v)] for k, v in merged[kind]]
                    for kind in ("placed", "routed")}
            tree["ready"] = None if ready is None else pack.encode(ready)
            buffers = pack.buffers()
            meta = json.dumps({"format": FORMAT, "key": self.key, "bones": len(self.skeleton),
                               "size": int(buffers["blob"].size), **tree}).encode("utf-8")
        except (TypeError, ValueError):  # an entry it cannot store: keep no file, quietly
            return False
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            # no fsync: a file lost or cut short by a crash is only a damaged cache, which
            # the next load ignores (the zip's CRC), and a batch saves after every item
            with atomic_file(self.path, fsync=False) as handle:
                np.savez(handle, allow_pickle=False, meta=np.frombuffer(meta, np.uint8),
                         **buffers)
        except OSError as err:
            report_skipped(f"{self.path.parent}: cannot write the motion memo "
                           f"({err.strerror or err}); every run solves its placements anew")
            return False
        from ..cache import trim

        trim(self.path.parent, self.path, MAX_CACHE_BYTES)
        return True
