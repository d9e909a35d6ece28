"""Skinned vertices of the chain test character against reference/cal3d.md §5-8, written out
here independently: the raw file quaternions (x y z w, Cal3D's conjugated convention), Cal3D's
own formulas (rot(v, q) = conj(q) ⊗ v ⊗ q, qAbs = q ⊗ qAbs_parent, CHILDID recursion, blend,
physique), nothing from signtrans except the code under test."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from signtrans.character import cal3d, kinematics, skinning

DATA = Path(__file__).parent / "data" / "cal3d"


# ---- Cal3D 0.11, transcribed ----------------------------------------------------------------

def qmul(a, b):  # CalQuaternion a *= b  (x y z w)
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


def vrot(v, q):  # CalVector v *= q
    t = qmul((-q[0], -q[1], -q[2], q[3]), (v[0], v[1], v[2], 0.0))
    t = qmul(t, q)
    return np.array(t[:3])


def cal_matrix(q):  # CalMatrix(q), applied as v' = M v
    x, y, z, w = q
    xx2, yy2, zz2 = 2 * x * x, 2 * y * y, 2 * z * z
    xy2, xz2, yz2 = 2 * x * y, 2 * x * z, 2 * y * z
    wx2, wy2, wz2 = 2 * w * x, 2 * w * y, 2 * w * z
    return np.array([[1 - yy2 - zz2, xy2 + wz2, xz2 - wy2],
                     [xy2 - wz2, 1 - xx2 - zz2, yz2 + wx2],
                     [xz2 + wy2, yz2 - wx2, 1 - xx2 - yy2]])


def blend(d, a, b):  # CalQuaternion::blend: a.blend(d, b)
    norm = sum(a[i] * b[i] for i in range(4))
    flip = norm < 0
    if flip:
        norm = -norm
    if 1.0 - norm < 1e-6:
        inv_d = 1.0 - d
    else:
        theta = math.acos(norm)
        s = 1.0 / math.sin(theta)
        inv_d = math.sin((1.0 - d) * theta) * s
        d = math.sin(d * theta) * s
    if flip:
        d = -d
    return tuple(inv_d * a[i] + d * b[i] for i in range(4))


def track_state(keys, t):  # CalCoreTrack::getState, keys sorted by time
    if len(keys) == 1:
        return keys[0][1], keys[0][2]
    k = next((i for i in range(1, len(keys)) if t < keys[i][0]), len(keys) - 1)
    (t0, tr0, q0), (t1, tr1, q1) = keys[k - 1], keys[k]
    f = (t - t0) / (t1 - t0)
    return tr0 + f * (tr1 - tr0), blend(f, q0, q1)


def numbers(el):
    return [float(x) for x in el.text.split()]


def load_raw(folder=DATA):
    def root(name):
        return etree.fromstring(b"<r>" + (folder / name).read_bytes() + b"</r>")

    bones = []
    for b in root("chain.xsf").find("SKELETON"):
        bones.append(dict(t=np.array(numbers(b.find("TRANSLATION"))),
                          q=tuple(numbers(b.find("ROTATION"))),
                          lt=np.array(numbers(b.find("LOCALTRANSLATION"))),
                          lq=tuple(numbers(b.find("LOCALROTATION"))),
                          parent=int(b.find("PARENTID").text),
                          children=[int(c.text) for c in b.findall("CHILDID")]))
    tracks = {}
    for tr in root("wave.xaf").find("ANIMATION"):
        keys = [(float(k.get("TIME")), np.array(numbers(k.find("TRANSLATION"))),
                 tuple(numbers(k.find("ROTATION")))) for k in tr]
        tracks[int(tr.get("BONEID"))] = sorted(keys, key=lambda k: k[0])
    subs = []
    for s in root("chain.xmf").find("MESH"):
        verts = []
        for v in s.findall("VERTEX"):
            verts.append((np.array(numbers(v.find("POS"))), np.array(numbers(v.find("NORM"))),
                          [(int(i.get("ID")), float(i.text)) for i in v.findall("INFLUENCE")]))
        subs.append(verts)
    return bones, tracks, subs


def oracle(t, folder=DATA):
    bones, tracks, subs = load_raw(folder)
    # a bone that propagation never reaches keeps CalBone's cleared state: zero matrices
    state = {i: (np.zeros(3), (0.0, 0.0, 0.0, 1.0), np.zeros((3, 3)), np.zeros(3))
             for i in range(len(bones))}

    def calculate_state(i):  # CalBone::calculateState
        b = bones[i]
        tr, q = track_state(tracks[i], t) if i in tracks else (b["t"], b["q"])
        if b["parent"] == -1:
            t_abs, q_abs = tr, q
        else:
            pt, pq = state[b["parent"]][:2]
            t_abs, q_abs = vrot(tr, pq) + pt, qmul(q, pq)
        t_bs = vrot(b["lt"], q_abs) + t_abs
        q_bs = qmul(b["lq"], q_abs)
        state[i] = (t_abs, q_abs, cal_matrix(q_bs), t_bs)
        for c in b["children"]:
            calculate_state(c)

    for i, b in enumerate(bones):
        if b["parent"] == -1:
            calculate_state(i)
    out = []
    for verts in subs:  # CalPhysique::calculateVertices / calculateNormals
        pos, nrm = [], []
        for p, n, infl in verts:
            if not infl:
                pos.append(p)
                nrm.append(n / np.linalg.norm(n))
                continue
            vp = sum(w * (state[b][2] @ p + state[b][3]) for b, w in infl)
            vn = sum(w * (state[b][2] @ n) for b, w in infl)
            pos.append(vp)
            nrm.append(vn / np.linalg.norm(vn))
        out.append((np.array(pos), np.array(nrm)))
    return out, state


@pytest.mark.parametrize("cfg", ["chain.cfg", "chain_bin.cfg"])
@pytest.mark.parametrize("t", [-0.4, 0.0, 0.3, 0.5, 0.9, 1.1, 1.25, 1.9, 2.0, 2.6])
def test_skinned_vertices_match_cal3d_formulas(cfg, t):
    model = cal3d.load_model(DATA / cfg)
    anim = model.animation("wave")
    transforms = kinematics.animation_transforms(anim, model.skeleton, t)
    got = skinning.skin_model(model, transforms)[0]
    want, _ = oracle(t)
    for (gp, gn), (wp, wn) in zip(got, want, strict=True):
        np.testing.assert_allclose(gp, wp, atol=1e-5)
        np.testing.assert_allclose(gn, wn, atol=1e-5)


def test_bone_states_match_cal3d_formulas():
    model = cal3d.load_model(DATA / "chain.cfg")
    for t in (0.2, 1.6, 3.0):
        rel_t, rel_q = kinematics.sample_animation(model.animation("wave"), model.skeleton, t)
        abs_t, abs_q, reached = kinematics.absolute_transforms(model.skeleton, rel_t, rel_q)
        assert reached.all()
        _, state = oracle(t)
        for i in range(len(model.skeleton)):
            np.testing.assert_allclose(abs_t[i], state[i][0], atol=1e-6)
            # our quaternion is conj of Cal3D's, in w x y z order
            x, y, z, w = state[i][1]
            np.testing.assert_allclose(abs_q[i], [w, -x, -y, -z], atol=1e-6)


def test_character_has_what_the_bar_asks_for():
    model = cal3d.load_model(DATA / "chain.cfg")
    sk = model.skeleton
    assert np.abs(sk.inv_bind_rotation[:, 1:]).max() > 0.1  # non-identity bind rotations
    counts = np.concatenate([s.influence_counts for s in model.meshes[0].submeshes])
    assert set(counts.tolist()) == {1, 2, 3}
    assert max(len(tr.times) for tr in model.animation("wave").tracks) >= 3


def test_bind_pose_is_identity_up_to_float32_rounding():
    model = cal3d.load_model(DATA / "chain.cfg")
    m = kinematics.pose_transforms(model.skeleton, {})
    eye = np.concatenate([np.eye(3), np.zeros((3, 1))], axis=1)
    np.testing.assert_allclose(m, np.broadcast_to(eye, m.shape), atol=1e-6)
    for sub, (p, _) in zip(model.meshes[0].submeshes, skinning.skin_model(model, m)[0],
                           strict=True):
        np.testing.assert_allclose(p, sub.positions, atol=1e-5)


def surprising_chain(tmp_path):
    """The chain with the §9 surprises the project keeps: an unreachable bone (root's
    CHILDID 3 removed, so "side" is never posed), a non-unit rest rotation and a non-unit
    keyframe rotation (not normalised), weights that sum to 1.2 (not normalised) and a vertex
    without influences (copied unchanged)."""
    for name in ("chain.xsf", "chain.xmf", "skin.xrf", "wave.xaf", "chain.cfg"):
        (tmp_path / name).write_bytes((DATA / name).read_bytes())
    sk = (tmp_path / "chain.xsf").read_text()
    sk = sk.replace("    <CHILDID>3</CHILDID>\n", "", 1)
    sk = sk.replace("<ROTATION>-0.1736481785774231 -0.0 -0.0 0.9848077297210693</ROTATION>",
                    "<ROTATION>-0.19 -0.0 -0.0 1.08</ROTATION>", 1)
    (tmp_path / "chain.xsf").write_text(sk)
    mesh = (tmp_path / "chain.xmf").read_text()
    mesh = mesh.replace('<VERTEX ID="0" NUMINFLUENCES="1">', '<VERTEX ID="0" NUMINFLUENCES="0">', 1)
    mesh = mesh.replace('      <INFLUENCE ID="2">1.0</INFLUENCE>\n', "", 1)
    mesh = mesh.replace('<INFLUENCE ID="0">0.6857937574386597</INFLUENCE>',
                        '<INFLUENCE ID="0">0.5</INFLUENCE>', 1)
    mesh = mesh.replace('<INFLUENCE ID="1">0.3142062723636627</INFLUENCE>',
                        '<INFLUENCE ID="1">0.7</INFLUENCE>', 1)
    (tmp_path / "chain.xmf").write_text(mesh)
    anim = (tmp_path / "wave.xaf").read_text()
    anim = anim.replace("<ROTATION>0.0 0.0 -0.6427875757217407 0.7660444378852844</ROTATION>",
                        "<ROTATION>0.0 0.0 -0.6 0.9</ROTATION>", 1)
    (tmp_path / "wave.xaf").write_text(anim)
    return tmp_path


def test_surprises_the_project_keeps_match_cal3d_formulas(tmp_path):
    folder = surprising_chain(tmp_path)
    model = cal3d.load_model(folder / "chain.cfg")
    assert kinematics.reachable(model.skeleton).tolist() == [True, True, True, False]
    anim = model.animation("wave")
    side_vertices = 0
    for t in (-0.2, 0.45, 1.3, 2.4):
        got = skinning.skin_model(model, kinematics.animation_transforms(anim, model.skeleton, t))
        want, _ = oracle(t, folder)
        for (gp, gn), (wp, wn) in zip(got[0], want, strict=True):
            np.testing.assert_allclose(gp, wp, atol=1e-5)
            np.testing.assert_allclose(gn, wn, atol=1e-5)
        # the vertex without influences did not move
        np.testing.assert_array_equal(got[0][0][0][0], model.meshes[0].submeshes[0].positions[0])
        sub1 = model.meshes[0].submeshes[1]
        side_vertices = int(np.any(sub1.influence_bones == 3, axis=1).sum())
    assert side_vertices > 0  # the unreachable bone does weigh on some vertices
