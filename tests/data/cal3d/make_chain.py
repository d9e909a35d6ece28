"""Generate the Cal3D test character ``chain`` in XML and binary form (run from the repo root).

    python3 tests/data/cal3d/make_chain.py

Four bones (root -> mid -> tip, root -> side) with non-identity rest and bind rotations, two
submeshes whose vertices have one to three influences, one material and a 2-second animation
with multi-key tracks (root 3 keys, with translation; mid 4 keys; tip 1 key; side none). Every
number is float32-representable, so the XML and the binary files hold identical data. The
inverse bind pose is computed here with Cal3D's own formulas on Cal3D quaternions (x y z w,
rotating by the conjugate), independently of signtrans.character.kinematics.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from signtrans import rotation
from signtrans.character import cal3d
from signtrans.character.model import Animation, Material, Mesh, Skeleton, Submesh, Track

HERE = Path(__file__).resolve().parent


def f32(x):
    return np.asarray(x, dtype=np.float32).astype(np.float64)


def qcal(axis, deg):
    """Cal3D quaternion (x y z w) that Cal3D applies as a rotation by +deg about axis."""
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    h = math.radians(deg) / 2
    # Cal3D rotates by the conjugate, so store the conjugate of the wanted rotation.
    return np.array([*(-a * math.sin(h)), math.cos(h)])


def cal_mul(a, b):
    """Cal3D's a *= b (Hamilton a ⊗ b) on x y z w quaternions."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ])


def cal_rot(v, q):
    """Cal3D's v *= q: conj(q) ⊗ v ⊗ q."""
    conj = np.array([-q[0], -q[1], -q[2], q[3]])
    r = cal_mul(cal_mul(conj, np.array([*v, 0.0])), q)
    return r[:3]


def main() -> None:
    names = ("root", "mid", "tip", "side")
    parents = [-1, 0, 1, 0]
    children = ((1, 3), (2,), (), ())
    t = f32([[0.1, 0.0, 0.2], [0.0, 1.0, 0.0], [0.0, 0.8, 0.1], [0.5, 0.0, 0.0]])
    q = f32([qcal([0, 0, 1], 30), qcal([1, 0, 0], 20), qcal([0, 1, 0], -15),
             qcal([1, 1, 0], 40)])
    q = f32(q / np.linalg.norm(q, axis=1, keepdims=True))
    # Bind pose = rest pose; LOCAL* = inverse of the absolute bind transform (Cal3D §5).
    t_abs = np.zeros((4, 3))
    q_abs = np.zeros((4, 4))
    for i in range(4):
        if parents[i] == -1:
            t_abs[i], q_abs[i] = t[i], q[i]
        else:
            p = parents[i]
            t_abs[i] = cal_rot(t[i], q_abs[p]) + t_abs[p]
            q_abs[i] = cal_mul(q[i], q_abs[p])
    lq = np.array([[-x, -y, -z, w] for x, y, z, w in q_abs])
    lt = np.array([-cal_rot(t_abs[i], lq[i]) for i in range(4)])
    lq, lt = f32(lq), f32(lt)
    skeleton = Skeleton(
        names=names, parents=np.array(parents, np.int32), children=children,
        translation=t, rotation=rotation.from_cal3d(q),
        inv_bind_translation=lt, inv_bind_rotation=rotation.from_cal3d(lq),
    )

    rng = np.random.default_rng(20261213)

    def submesh(n, material, bones_pool):
        pos = f32(t_abs[bones_pool].mean(0) + rng.normal(scale=0.3, size=(n, 3)))
        nrm = rng.normal(size=(n, 3))
        nrm = f32(nrm / np.linalg.norm(nrm, axis=1, keepdims=True))
        counts = np.arange(n) % 3 + 1  # 1, 2, 3 influences in turn
        ib = np.full((n, 3), -1, np.int32)
        iw = np.zeros((n, 3))
        for i, c in enumerate(counts):
            ib[i, :c] = rng.choice(bones_pool, size=c, replace=False)
            w = rng.uniform(0.2, 1.0, size=c)
            iw[i, :c] = f32(w / w.sum())
        faces = np.array([[i, i + 1, i + 2] for i in range(n - 2)], np.int32)
        # Make the first face counter-clockwise seen from its first vertex's normal, so the
        # binary loader's winding rule keeps it (reference §2) and XML == binary.
        p0, p1, p2 = pos[faces[0]]
        if np.dot(np.cross(p1 - p0, p2 - p0), nrm[faces[0, 0]]) < 0:
            faces[:, [1, 2]] = faces[:, [2, 1]]
        uv = f32(rng.uniform(size=(n, 1, 2)))
        return Submesh(material=material, positions=pos, normals=nrm, texcoords=uv,
                       influence_bones=ib, influence_weights=iw, faces=faces,
                       collapse_ids=np.full(n, -1, np.int32), collapse_counts=np.zeros(n, np.int32))

    mesh = Mesh(name="chain", submeshes=(submesh(9, 0, [0, 1, 2]), submesh(6, 0, [0, 3, 1])))
    material = Material(name="skin", ambient=np.array([40, 30, 30, 255], np.uint8),
                        diffuse=np.array([220, 180, 160, 255], np.uint8),
                        specular=np.array([10, 10, 10, 255], np.uint8), shininess=12.5,
                        maps=("skin.png",))

    def track(bone, times, trans, quats):
        quats = np.asarray(quats)
        return Track(bone=bone, times=f32(times), translations=f32(trans),
                     rotations=rotation.from_cal3d(f32(quats)))

    root_keys = [cal_mul(qcal([0, 0, 1], a), q[0]) for a in (0, 50, -30)]
    mid_keys = [cal_mul(qcal([1, 0, 0], a), q[1]) for a in (0, 170, 80, 10)]
    anim = Animation(name="wave", duration=2.0, tracks=(
        track(0, [0.0, 0.9, 2.0], [t[0], t[0] + [0, 0.2, 0], t[0] + [0.1, 0, -0.1]], root_keys),
        # Listed out of time order on purpose: Cal3D re-sorts keyframes by TIME.
        track(1, [0.0, 1.25, 0.5, 1.75], [t[1]] * 4, mid_keys),
        track(2, [0.3], [t[2]], [cal_mul(qcal([0, 1, 0], 45), q[2])]),
    ))

    for ext, suffix in (("xsf xmf xrf xaf", ""), ("csf cmf crf caf", "_bin")):
        e = ext.split()
        cal3d.write_skeleton(skeleton, HERE / f"chain.{e[0]}")
        cal3d.write_mesh(mesh, HERE / f"chain.{e[1]}")
        cal3d.write_material(material, HERE / f"skin.{e[2]}")
        cal3d.write_animation(anim, HERE / f"wave.{e[3]}")
        cal3d.write_cfg(HERE / f"chain{suffix}.cfg", f"chain.{e[0]}", [f"chain.{e[1]}"],
                        [f"skin.{e[2]}"], [f"wave.{e[3]}"], scale=0.5,
                        comment="test character, generated by make_chain.py")


if __name__ == "__main__":
    main()
