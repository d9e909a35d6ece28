"""A small, independent glTF 2.0 reader for the tests: GLB container, accessors, the node
hierarchy and animation sampling by the specification's rules (§3.11 and Appendix C:
LINEAR rotations are a shortest-arc slerp, STEP holds, times are clamped). It shares no code
with ``signtrans.output.gltf``, so the export is checked against the specification, not
against itself."""

from __future__ import annotations

import json
import struct

import numpy as np

_DTYPES = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32,
           5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


class Gltf:
    """A parsed glb: ``doc`` (the JSON) and ``bin`` (the BIN chunk)."""

    def __init__(self, data: bytes) -> None:
        assert data[:4] == b"glTF", "not a glb"
        version, length = struct.unpack_from("<II", data, 4)
        assert version == 2 and length == len(data)
        size, kind = struct.unpack_from("<II", data, 12)
        assert kind == 0x4E4F534A
        self.doc = json.loads(data[20:20 + size])
        off = 20 + size
        self.bin = b""
        if off < len(data):
            bsize, bkind = struct.unpack_from("<II", data, off)
            assert bkind == 0x004E4942
            self.bin = data[off + 8:off + 8 + bsize]

    def accessor(self, i: int) -> np.ndarray:
        acc = self.doc["accessors"][i]
        view = self.doc["bufferViews"][acc["bufferView"]]
        dtype = np.dtype(_DTYPES[acc["componentType"]])
        width = _WIDTH[acc["type"]]
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        assert "byteStride" not in view or view["byteStride"] == dtype.itemsize * width
        arr = np.frombuffer(self.bin, dtype, acc["count"] * width, start)
        arr = arr.reshape(acc["count"], width).astype(np.float64)
        if acc.get("normalized"):  # spec §3.11: unsigned c / (2^bits − 1)
            assert dtype.kind == "u", "signed normalised integers are not used here"
            arr = arr / float(np.iinfo(dtype).max)
        return arr

    # -- nodes ----------------------------------------------------------------------------
    def local_matrices(self, rotations: dict[int, np.ndarray] | None = None) -> list[np.ndarray]:
        out = []
        for i, node in enumerate(self.doc["nodes"]):
            if "matrix" in node:
                out.append(np.array(node["matrix"]).reshape(4, 4).T)
                continue
            t = np.array(node.get("translation", [0, 0, 0]), float)
            q = np.array(rotations[i] if rotations and i in rotations
                         else node.get("rotation", [0, 0, 0, 1]), float)
            s = np.array(node.get("scale", [1, 1, 1]), float)
            m = np.eye(4)
            m[:3, :3] = quat_matrix(q) * s[None, :]
            m[:3, 3] = t
            out.append(m)
        return out

    def world_matrices(self, rotations=None) -> list[np.ndarray]:
        local = self.local_matrices(rotations)
        world: list[np.ndarray | None] = [None] * len(local)

        def walk(i, parent):
            world[i] = parent @ local[i]
            for c in self.doc["nodes"][i].get("children", []):
                walk(c, world[i])

        for r in self.doc["scenes"][self.doc.get("scene", 0)]["nodes"]:
            walk(r, np.eye(4))
        return world

    # -- animation ------------------------------------------------------------------------
    def sample_rotations(self, animation: int, t: float) -> dict[int, np.ndarray]:
        anim = self.doc["animations"][animation]
        out = {}
        for ch in anim["channels"]:
            if ch["target"]["path"] != "rotation":
                continue
            s = anim["samplers"][ch["sampler"]]
            times = self.accessor(s["input"])[:, 0]
            values = self.accessor(s["output"])
            out[ch["target"]["node"]] = sample(times, values, t, s.get("interpolation", "LINEAR"))
        return out


def quat_matrix(q) -> np.ndarray:
    """3×3 rotation of a unit ``x y z w`` quaternion."""
    x, y, z, w = np.asarray(q, float) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def slerp(a, b, u):
    """The specification's slerp (Appendix C), shortest arc."""
    d = float(np.dot(a, b))
    if d < 0:
        b, d = -b, -d
    if d > 0.9995:
        q = a + u * (b - a)
        return q / np.linalg.norm(q)
    theta = np.arccos(d)
    return (np.sin((1 - u) * theta) * a + np.sin(u * theta) * b) / np.sin(theta)


def sample(times, values, t, interpolation):
    if t <= times[0]:
        return values[0]
    if t >= times[-1]:
        return values[len(times) - 1]
    k = int(np.searchsorted(times, t, side="right") - 1)
    if interpolation == "STEP":
        return values[k]
    assert interpolation == "LINEAR", interpolation
    u = (t - times[k]) / (times[k + 1] - times[k])
    return slerp(values[k], values[k + 1], u)
