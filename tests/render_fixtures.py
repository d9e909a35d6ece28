"""A small synthetic skinned character for the render and output tests.

Eleven bones with the canonical names (pelvis, back, neck, head, both arms to the wrist), boxes
and cylinders for a body, two materials (a dark top, skin for the head and hands), blended
weights at the elbows and one vertex group without influences. It is built as the dataclasses of
:mod:`signtrans.character.model`, so it exercises the same code path as a Cal3D file, and it is
small enough to render at 16–512 px in milliseconds.
"""

from __future__ import annotations

import numpy as np

from signtrans import rotation
from signtrans.character.model import CoreModel, Material, Mesh, Skeleton, Submesh

__all__ = ["make_character", "TOP_RGB", "SKIN_RGB", "BONES"]

#: Diffuse colours (sRGB 0..255) of the two materials.
TOP_RGB = (40, 44, 60)
SKIN_RGB = (226, 178, 150)

# name, parent, translation relative to the parent, rest rotation relative to the parent
# (w x y z). The arm chains carry a non-trivial rest rotation so that the inverse bind matters.
_DOWN = rotation.from_axis_angle(np.array([1.0, 0.0, 0.0]), np.array(np.pi))  # Y along the bone
BONES: tuple[tuple[str, int, tuple[float, float, float], np.ndarray], ...] = (
    ("Panev", -1, (0.0, 0.0, 1.0), rotation.IDENTITY),
    ("Zada", 0, (0.0, 0.0, 0.1), rotation.IDENTITY),
    ("Krk", 1, (0.0, 0.0, 0.42), rotation.IDENTITY),
    ("Hlava", 2, (0.0, 0.0, 0.08), rotation.IDENTITY),
    ("LPaze", 1, (0.2, 0.0, 0.38), rotation.from_axis_angle(np.array([0.0, 1.0, 0.0]), np.array(-0.15))),
    ("LPredlokti", 4, (0.0, 0.0, -0.28), rotation.IDENTITY),
    ("LZapesti", 5, (0.0, 0.0, -0.25), rotation.IDENTITY),
    ("PPaze", 1, (-0.2, 0.0, 0.38), _DOWN),
    ("PPredlokti", 7, (0.0, 0.0, 0.28), rotation.IDENTITY),
    ("PZapesti", 8, (0.0, 0.0, 0.25), rotation.IDENTITY),
    ("Nohy", 0, (0.0, 0.0, -0.1), rotation.IDENTITY),
)


def _skeleton() -> Skeleton:
    n = len(BONES)
    names = tuple(b[0] for b in BONES)
    parents = np.array([b[1] for b in BONES], dtype=np.int32)
    t = np.array([b[2] for b in BONES], dtype=np.float64)
    q = np.array([b[3] for b in BONES], dtype=np.float64)
    t_abs = np.zeros((n, 3))
    q_abs = np.zeros((n, 4))
    for i in range(n):  # parents precede children in BONES
        p = parents[i]
        if p < 0:
            t_abs[i], q_abs[i] = t[i], q[i]
        else:
            t_abs[i] = rotation.rotate(q_abs[p], t[i]) + t_abs[p]
            q_abs[i] = rotation.multiply(q_abs[p], q[i])
    inv_q = rotation.conjugate(q_abs)
    inv_t = -rotation.rotate(inv_q, t_abs)
    children = tuple(tuple(j for j in range(n) if parents[j] == i) for i in range(n))
    return Skeleton(names, parents, children, t, q, inv_t, inv_q)


def _box(lo, hi) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """24 vertices with flat normals, 12 triangles wound counter-clockwise from outside."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    pos, nrm, faces = [], [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            u, v = (axis + 1) % 3, (axis + 2) % 3
            if sign < 0:
                u, v = v, u
            corners = []
            for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = np.where(sign > 0, hi, lo).copy()
                p[u] = (lo[u], hi[u])[a]
                p[v] = (lo[v], hi[v])[b]
                corners.append(p)
            base = len(pos)
            n = np.zeros(3)
            n[axis] = sign
            pos += corners
            nrm += [n] * 4
            faces += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return np.array(pos), np.array(nrm), np.array(faces, dtype=np.int32)


def _cylinder(p0, p1, radius, segments=16, rings=8):
    """A capped tube from p0 to p1; returns positions, normals, faces and the axial parameter
    ``(v,) in 0..1`` of every vertex (for blending weights along it)."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    axis = p1 - p0
    length = np.linalg.norm(axis)
    a = axis / length
    ref = np.array([0.0, 1.0, 0.0]) if abs(a[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(a, ref)
    u /= np.linalg.norm(u)
    v = np.cross(a, u)
    ang = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    radial = np.cos(ang)[:, None] * u + np.sin(ang)[:, None] * v
    ts = np.linspace(0.0, 1.0, rings + 1)
    pos = (p0 + ts[:, None, None] * axis + radius * radial[None]).reshape(-1, 3)
    nrm = np.broadcast_to(radial, (rings + 1, segments, 3)).reshape(-1, 3)
    tpar = np.repeat(ts, segments)
    faces = []
    for r in range(rings):
        for s in range(segments):
            a0 = r * segments + s
            a1 = r * segments + (s + 1) % segments
            b0, b1 = a0 + segments, a1 + segments
            faces += [(a0, a1, b1), (a0, b1, b0)]
    pos, nrm, tpar = list(pos), list(nrm), list(tpar)
    for end, sign, t in ((p0, -1.0, 0.0), (p1, 1.0, 1.0)):
        centre = len(pos)
        pos.append(end)
        nrm.append(sign * a)
        tpar.append(t)
        ring0 = len(pos)
        for s in range(segments):
            pos.append(end + radius * radial[s])
            nrm.append(sign * a)
            tpar.append(t)
        for s in range(segments):
            i, j = ring0 + s, ring0 + (s + 1) % segments
            faces.append((centre, j, i) if sign < 0 else (centre, i, j))
    # Orient the side faces outward: the winding above follows u × v = a.
    return np.array(pos), np.array(nrm), np.array(faces, dtype=np.int32), np.array(tpar)


class _Builder:
    def __init__(self) -> None:
        self.pos: list[np.ndarray] = []
        self.nrm: list[np.ndarray] = []
        self.faces: list[np.ndarray] = []
        self.bones: list[np.ndarray] = []
        self.weights: list[np.ndarray] = []
        self.count = 0

    def add(self, pos, nrm, faces, bones, weights) -> None:
        self.pos.append(pos)
        self.nrm.append(nrm)
        self.faces.append(faces + self.count)
        self.bones.append(np.asarray(bones, np.int32).reshape(len(pos), 2))
        self.weights.append(np.asarray(weights, float).reshape(len(pos), 2))
        self.count += len(pos)

    def submesh(self, material: int) -> Submesh:
        pos = np.concatenate(self.pos)
        v = len(pos)
        return Submesh(
            material=material,
            positions=pos,
            normals=np.concatenate(self.nrm),
            texcoords=np.zeros((v, 0, 2)),
            influence_bones=np.concatenate(self.bones),
            influence_weights=np.concatenate(self.weights),
            faces=np.concatenate(self.faces).astype(np.int32),
            collapse_ids=np.full(v, -1, np.int32),
            collapse_counts=np.zeros(v, np.int32),
        )


def _one(bone: int, n: int):
    return np.tile([bone, -1], (n, 1)), np.tile([1.0, 0.0], (n, 1))


def make_character(scale: float = 1.0) -> CoreModel:
    """The synthetic avatar (about 1.7 m tall, facing −Y, left arm toward +X)."""
    sk = _skeleton()
    idx = {name: i for i, name in enumerate(sk.names)}
    joints = -rotation.rotate(rotation.conjugate(sk.inv_bind_rotation), sk.inv_bind_translation)
    top, skin = _Builder(), _Builder()

    # Torso: lower half on the pelvis, upper half on the back.
    for lo, hi, bone in (((-0.17, -0.1, 0.95), (0.17, 0.1, 1.2), "Panev"),
                         ((-0.23, -0.11, 1.2), (0.23, 0.11, 1.52), "Zada")):
        p, n, f = _box(lo, hi)
        top.add(p, n, f, *_one(idx[bone], len(p)))
    # Legs stump without influences: Cal3D leaves such vertices where they are.
    p, n, f = _box((-0.15, -0.08, 0.55), (0.15, 0.08, 0.95))
    top.add(p, n, f, np.full((len(p), 2), -1), np.zeros((len(p), 2)))
    # Neck and head.
    p, n, f, _ = _cylinder((0, 0, 1.48), (0, 0, 1.6), 0.05)
    skin.add(p, n, f, *_one(idx["Krk"], len(p)))
    p, n, f = _box((-0.09, -0.11, 1.58), (0.09, 0.1, 1.82))
    skin.add(p, n, f, *_one(idx["Hlava"], len(p)))
    # Arms: sleeves blend shoulder→elbow weights linearly across the elbow.
    for side in "LP":
        sh, el, wr = (joints[idx[side + b]] for b in ("Paze", "Predlokti", "Zapesti"))
        p, n, f, t = _cylinder(sh, wr, 0.045, rings=10)
        split = np.linalg.norm(el - sh) / np.linalg.norm(wr - sh)
        w_fore = np.clip((t - split) / 0.2 + 0.5, 0.0, 1.0)
        bones = np.stack([np.full(len(p), idx[side + "Paze"]),
                          np.full(len(p), idx[side + "Predlokti"])], axis=1)
        weights = np.stack([1.0 - w_fore, w_fore], axis=1)
        top.add(p, n, f, bones, weights)
        hand_lo = wr + np.array([-0.035, -0.015, -0.16])
        hand_hi = wr + np.array([0.035, 0.015, 0.03])
        p, n, f = _box(hand_lo, hand_hi)
        skin.add(p, n, f, *_one(idx[side + "Zapesti"], len(p)))

    mesh = Mesh("body", (top.submesh(0), skin.submesh(1)))

    def material(name, rgb, shininess):
        rgba = np.array(list(rgb) + [255], dtype=np.uint8)
        amb = (rgba.astype(float) * 0.4).astype(np.uint8)
        amb[3] = 255
        return Material(name, amb, rgba, np.array([40, 40, 40, 255], np.uint8), shininess)

    mats = (material("top", TOP_RGB, 12.0), material("skin", SKIN_RGB, 24.0))
    if scale != 1.0:
        # The skeleton and mesh in centimetres-like units; the cfg scale brings them back.
        sk = Skeleton(sk.names, sk.parents, sk.children, sk.translation / scale, sk.rotation,
                      sk.inv_bind_translation / scale, sk.inv_bind_rotation)
        mesh = Mesh(mesh.name, tuple(
            Submesh(s.material, s.positions / scale, s.normals, s.texcoords, s.influence_bones,
                    s.influence_weights, s.faces, s.collapse_ids, s.collapse_counts)
            for s in mesh.submeshes))
    return CoreModel("synthetic", sk, (mesh,), mats, (), scale=scale)


def sample_poses() -> list[dict[str, np.ndarray]]:
    """A few poses (bone name → keyframe quaternion ``w x y z``) that bend every chain: arms
    raised and crossed in front of the body, elbows flexed, the head turned."""
    def rx(deg):
        return rotation.from_axis_angle(np.array([1.0, 0.0, 0.0]), np.array(np.radians(deg)))

    def ry(deg):
        return rotation.from_axis_angle(np.array([0.0, 1.0, 0.0]), np.array(np.radians(deg)))

    def rz(deg):
        return rotation.from_axis_angle(np.array([0.0, 0.0, 1.0]), np.array(np.radians(deg)))

    return [
        {},
        {"PPaze": rx(-70), "PPredlokti": rx(-60), "Hlava": rz(25)},
        {"LPaze": rotation.multiply(rx(60), ry(20)), "LPredlokti": rx(50),
         "PPaze": rx(-40), "PPredlokti": rz(40), "PZapesti": rx(30), "Zada": rx(8)},
        {"LPaze": ry(-70), "PPaze": ry(-60), "Krk": rx(-15), "Panev": rz(-20)},
    ]
