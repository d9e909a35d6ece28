"""CPU linear blend skinning with CalPhysique's semantics (reference/cal3d.md §8)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation
from test_cal3d_common import DATA, SKELETON_XSF

from signtrans import rotation
from signtrans.character import cal3d, kinematics, skinning
from signtrans.character.model import Submesh
from signtrans.errors import ModelError


def submesh(positions, normals, bones, weights):
    v = len(positions)
    return Submesh(material=0, positions=np.array(positions, float),
                   normals=np.array(normals, float), texcoords=np.zeros((v, 0, 2)),
                   influence_bones=np.array(bones, np.int32),
                   influence_weights=np.array(weights, float),
                   faces=np.zeros((0, 3), np.int32), collapse_ids=np.full(v, -1, np.int32),
                   collapse_counts=np.zeros(v, np.int32))


def chain(tmp_path, text=SKELETON_XSF):
    p = tmp_path / "s.xsf"
    p.write_text(text)
    return cal3d.read_skeleton(p)


def test_weights_are_used_as_stored(tmp_path):  # surprise 9
    sk = chain(tmp_path)
    sub = submesh([[-0.5, 1, 0]], [[0, 0, 1]], [[0, 1]], [[0.5, 0.7]])
    pos, nrm = skinning.skin(sub, kinematics.pose_transforms(sk, {}))
    np.testing.assert_allclose(pos, [[-0.6, 1.2, 0]])  # 1.2x at rest, as Cal3D
    np.testing.assert_allclose(nrm, [[0, 0, 1]])  # normals are renormalised


def test_vertices_without_influences_are_copied_unchanged(tmp_path):  # surprise 9
    sk = chain(tmp_path)
    sub = submesh([[1, 2, 3], [0, 1, 0]], [[0, 2, 0], [1, 0, 0]], [[-1], [1]], [[0], [1]])
    pose = {"root": rotation.from_axis_angle([0, 0, 1], 1.0)}
    pos, nrm = skinning.skin(sub, kinematics.pose_transforms(sk, pose))
    np.testing.assert_array_equal(pos[0], [1, 2, 3])
    np.testing.assert_array_equal(nrm[0], [0, 1, 0])
    assert not np.allclose(pos[1], [0, 1, 0])


def test_normals_use_the_rotation_only_then_renormalise(tmp_path):
    sk = chain(tmp_path)
    q = rotation.from_axis_angle([1, 0, 0], 0.6)
    m = kinematics.pose_transforms(sk, {"root": q})
    m[0, :, 3] = [5, 6, 7]  # a translation never reaches normals
    sub = submesh([[0, 0, 0]] * 2, [[0, 0, 3], [0, 0, 0]], [[0], [0]], [[2.0], [1.0]])
    _, nrm = skinning.skin(sub, m)
    np.testing.assert_allclose(nrm[0], rotation.rotate(q, [0, 0, 1]), atol=1e-15)
    np.testing.assert_array_equal(nrm[1], [0, 0, 0])  # zero stays zero, not NaN


def test_unreachable_bone_collapses_its_vertices_to_the_origin(tmp_path):  # surprise 8
    sk = chain(tmp_path, SKELETON_XSF.replace("<CHILDID>1</CHILDID>", ""))
    sub = submesh([[0, 1.5, 0], [0, 2.5, 0.3]], [[1, 0, 0]] * 2, [[1], [2]], [[1], [1]])
    pos, _ = skinning.skin(sub, kinematics.pose_transforms(sk, {}))
    np.testing.assert_array_equal(pos, 0)


def test_single_influence_is_the_bone_transform():
    rng = np.random.default_rng(2)
    m = np.concatenate([Rotation.random(3, random_state=rng).as_matrix(),
                        rng.normal(size=(3, 3, 1))], axis=-1)
    p = rng.normal(size=(4, 3))
    sub = submesh(p, p, [[2], [0], [1], [2]], [[1], [1], [1], [1]])
    pos, _ = skinning.skin(sub, m)
    for i, b in enumerate([2, 0, 1, 2]):
        np.testing.assert_allclose(pos[i], m[b, :, :3] @ p[i] + m[b, :, 3], atol=1e-14)


def test_blend_of_several_influences_matches_the_sum():
    rng = np.random.default_rng(4)
    m = rng.normal(size=(5, 3, 4))
    p = rng.normal(size=(6, 3))
    n = rng.normal(size=(6, 3))
    bones = rng.integers(0, 5, size=(6, 3))
    bones[0, 2] = -1
    w = rng.uniform(size=(6, 3))
    pos, nrm = skinning.skin(submesh(p, n, bones, w), m)
    for i in range(6):
        used = [(b, wt) for b, wt in zip(bones[i], w[i], strict=True) if b >= 0]
        want_p = sum(wt * (m[b, :, :3] @ p[i] + m[b, :, 3]) for b, wt in used)
        want_n = sum(wt * (m[b, :, :3] @ n[i]) for b, wt in used)
        np.testing.assert_allclose(pos[i], want_p, atol=1e-12)
        np.testing.assert_allclose(nrm[i], want_n / np.linalg.norm(want_n), atol=1e-12)


def test_frames_in_one_call():
    model = cal3d.load_model(DATA / "chain.cfg")
    ts = np.linspace(0, 2, 7)
    m = kinematics.animation_transforms(model.animation("wave"), model.skeleton, ts)
    sub = model.meshes[0].submeshes[0]
    pos, nrm = skinning.skin(sub, m)
    assert pos.shape == (7, len(sub.positions), 3) and nrm.shape == pos.shape
    for i in (0, 4):
        p1, n1 = skinning.skin(sub, m[i])
        np.testing.assert_allclose(pos[i], p1, atol=1e-14)
        np.testing.assert_allclose(nrm[i], n1, atol=1e-14)
    res = skinning.skin_model(model, m[3])
    assert [len(x) for x in res] == [2] and res[0][1][0].shape == (6, 3)


def test_influence_beyond_the_transforms_is_an_error():
    sub = submesh([[0, 0, 0]], [[0, 0, 1]], [[3]], [[1]])
    with pytest.raises(ModelError, match="influence bone id 3 is out of range"):
        skinning.skin(sub, np.zeros((2, 3, 4)))
