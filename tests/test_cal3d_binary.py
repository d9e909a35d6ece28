"""Binary Cal3D files (reference/cal3d.md §2): layout, version range, winding rule, hostile
counts and truncation, and XML == binary for the same character."""

from __future__ import annotations

import struct

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_cal3d_common import DATA, assert_same

from signtrans.character import cal3d
from signtrans.character.model import Mesh, Submesh
from signtrans.errors import ModelError

PAIRS = [("chain.xsf", "chain.csf", cal3d.read_skeleton), ("chain.xmf", "chain.cmf", cal3d.read_mesh),
         ("skin.xrf", "skin.crf", cal3d.read_material), ("wave.xaf", "wave.caf", cal3d.read_animation)]


@pytest.mark.parametrize("xml,binary,reader", PAIRS)
def test_xml_and_binary_files_of_the_same_character_load_to_identical_data(xml, binary, reader):
    assert_same(reader(DATA / xml), reader(DATA / binary))


def test_whole_models_from_xml_and_binary_cfgs_are_identical():
    a = cal3d.load_model(DATA / "chain.cfg")
    b = cal3d.load_model(DATA / "chain_bin.cfg")
    assert_same(a.skeleton, b.skeleton)
    assert_same(a.meshes, b.meshes)
    assert_same(a.materials, b.materials)
    assert_same(a.animations, b.animations)


@pytest.mark.parametrize("xml,binary,reader", PAIRS)
def test_binary_write_read_is_exact_and_stable(tmp_path, xml, binary, reader):
    obj = reader(DATA / binary)
    writer = {"csf": cal3d.write_skeleton, "cmf": cal3d.write_mesh, "crf": cal3d.write_material,
              "caf": cal3d.write_animation}[binary[-3:]]
    writer(obj, tmp_path / binary)
    again = reader(tmp_path / binary)
    assert_same(obj, again)
    (tmp_path / "2").mkdir()
    writer(again, tmp_path / "2" / binary)
    assert (tmp_path / binary).read_bytes() == (tmp_path / "2" / binary).read_bytes()


def test_layout_of_a_binary_skeleton_by_hand():
    data = (DATA / "chain.csf").read_bytes()
    assert data[:4] == b"CSF\0"
    version, count, name_len = struct.unpack_from("<iii", data, 4)
    assert (version, count) == (1100, 4)
    assert data[16:16 + name_len] == b"root\0"  # the length counts the NUL
    values = struct.unpack_from("<14f", data, 16 + name_len)
    sk = cal3d.read_skeleton(DATA / "chain.csf")
    np.testing.assert_array_equal(values[:3], sk.translation[0])
    x, y, z, w = values[3:7]
    np.testing.assert_array_equal([w, -x, -y, -z], sk.rotation[0])


def with_version(tmp_path, name, version):
    data = bytearray((DATA / name).read_bytes())
    data[4:8] = struct.pack("<i", version)
    p = tmp_path / name
    p.write_bytes(bytes(data))
    return p


@pytest.mark.parametrize("version", [699, 700, 1000, 1100])
def test_binary_versions_699_to_1100_load(tmp_path, version):
    cal3d.read_skeleton(with_version(tmp_path, "chain.csf", version))
    cal3d.read_animation(with_version(tmp_path, "wave.caf", version))


@pytest.mark.parametrize("version", [698, 1101, 1200, 1300, -1])
def test_binary_versions_outside_the_range_are_refused(tmp_path, version):  # surprise 3
    with pytest.raises(ModelError, match="incompatible file version"):
        cal3d.read_mesh(with_version(tmp_path, "chain.cmf", version))


def test_wrong_magic_is_refused(tmp_path):
    p = tmp_path / "wave.csf"
    p.write_bytes((DATA / "wave.caf").read_bytes())
    with pytest.raises(ModelError, match="not a binary Cal3D skeleton"):
        cal3d.read_skeleton(p)


def triangle(faces):
    return Mesh(name="t", submeshes=(Submesh(
        material=0, positions=np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]]),
        normals=np.array([[0, 0, 1.0]] * 3), texcoords=np.zeros((3, 0, 2)),
        influence_bones=np.zeros((3, 1), np.int32), influence_weights=np.ones((3, 1)),
        faces=np.array(faces, np.int32), collapse_ids=np.full(3, -1, np.int32),
        collapse_counts=np.zeros(3, np.int32)),))


def test_binary_loader_flips_a_clockwise_submesh_and_xml_does_not(tmp_path):  # surprise 7
    cw = triangle([[0, 2, 1], [1, 2, 0]])  # first face clockwise seen from its normal +z
    cal3d.write_mesh(cw, tmp_path / "t.cmf")
    cal3d.write_mesh(cw, tmp_path / "t.xmf")
    assert cal3d.read_mesh(tmp_path / "t.xmf").submeshes[0].faces.tolist() == [[0, 2, 1], [1, 2, 0]]
    # the decision of the first face is applied to every face of the submesh
    assert cal3d.read_mesh(tmp_path / "t.cmf").submeshes[0].faces.tolist() == [[0, 1, 2], [1, 0, 2]]
    ccw = triangle([[0, 1, 2], [1, 2, 0]])
    cal3d.write_mesh(ccw, tmp_path / "u.cmf")
    assert cal3d.read_mesh(tmp_path / "u.cmf").submeshes[0].faces.tolist() == [[0, 1, 2], [1, 2, 0]]


@pytest.mark.parametrize("name", ["chain.csf", "chain.cmf", "skin.crf", "wave.caf"])
def test_every_truncation_is_a_clear_error(tmp_path, name):
    data = (DATA / name).read_bytes()
    reader = {"csf": cal3d.read_skeleton, "cmf": cal3d.read_mesh, "crf": cal3d.read_material,
              "caf": cal3d.read_animation}[name[-3:]]
    p = tmp_path / name
    # every cut in the header and the first records, then a spread over the rest
    for cut in sorted(set(range(min(len(data), 96))) | set(range(96, len(data), 13))):
        p.write_bytes(data[:cut])
        with pytest.raises(ModelError) as e:
            reader(p)
        assert str(p) in str(e.value)
    p.write_bytes(data + b"\0")
    with pytest.raises(ModelError, match="1 unexpected bytes after the end"):
        reader(p)


def test_huge_counts_are_refused_before_allocating(tmp_path):
    head = b"CMF\0" + struct.pack("<ii", 1100, 1)
    p = tmp_path / "h.cmf"
    p.write_bytes(head + struct.pack("<6i", 0, 2**31 - 1, 2**31 - 1, 0, 0, 1000))
    with pytest.raises(ModelError, match="need more bytes than the file has left"):
        cal3d.read_mesh(p)
    p = tmp_path / "h.csf"
    p.write_bytes(b"CSF\0" + struct.pack("<ii", 1100, 2**31 - 1))
    with pytest.raises(ModelError, match="count 2147483647 needs at least"):
        cal3d.read_skeleton(p)
    p = tmp_path / "s.csf"
    p.write_bytes(b"CSF\0" + struct.pack("<iii", 1100, 1, 2**30) + b"x" * 100)
    with pytest.raises(ModelError, match="bone 0 name"):
        cal3d.read_skeleton(p)


@pytest.mark.parametrize("field,value,match", [
    (8, struct.pack("<f", float("nan")), "non-finite"),
    (8, struct.pack("<f", 0.0), "duration of the animation is invalid"),
    (12, struct.pack("<i", 0), "count 0 must be at least 1"),  # binary needs a track
    (16, struct.pack("<i", -1), "bone id -1 must be >= 0"),
])
def test_animation_field_checks(tmp_path, field, value, match):
    data = bytearray((DATA / "wave.caf").read_bytes())
    data[field:field + 4] = value
    p = tmp_path / "w.caf"
    p.write_bytes(bytes(data))
    with pytest.raises(ModelError, match=match):
        cal3d.read_animation(p)


def test_out_of_range_face_id_is_refused(tmp_path):
    data = bytearray((DATA / "chain.cmf").read_bytes())
    sub = cal3d.read_mesh(DATA / "chain.cmf").submeshes[-1]
    data[-4:] = struct.pack("<i", len(sub.positions))
    p = tmp_path / "m.cmf"
    p.write_bytes(bytes(data))
    with pytest.raises(ModelError, match="vertex id 6 is out of range"):
        cal3d.read_mesh(p)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(kind=st.sampled_from(["csf", "cmf", "crf", "caf"]), body=st.binary(max_size=200))
def test_random_bytes_after_a_valid_header_give_only_model_errors(tmp_path, kind, body):
    p = tmp_path / f"r.{kind}"
    p.write_bytes(kind.upper().encode() + b"\0" + struct.pack("<i", 1000) + body)
    reader = {"csf": cal3d.read_skeleton, "cmf": cal3d.read_mesh, "crf": cal3d.read_material,
              "caf": cal3d.read_animation}[kind]
    try:
        reader(p)
    except ModelError as e:
        assert str(p) in str(e)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(pos=st.integers(8, 1091), byte=st.integers(0, 255))
def test_corrupted_mesh_bytes_give_a_mesh_or_a_model_error(tmp_path, pos, byte):
    data = bytearray((DATA / "chain.cmf").read_bytes())
    data[pos] = byte
    p = tmp_path / "c.cmf"
    p.write_bytes(bytes(data))
    try:
        m = cal3d.read_mesh(p)
    except ModelError:
        return
    for s in m.submeshes:
        assert np.all(np.isfinite(s.positions))
        assert s.faces.size == 0 or (s.faces.min() >= 0 and s.faces.max() < len(s.positions))


def test_random_bytes_in_xml_give_only_model_errors(tmp_path):
    rng = np.random.default_rng(1)
    text = (DATA / "chain.xsf").read_bytes()
    p = tmp_path / "r.xsf"
    for _ in range(100):
        data = bytearray(text)
        for i in rng.integers(0, len(data), size=3):
            data[i] = int(rng.integers(0, 256))
        p.write_bytes(bytes(data))
        try:
            cal3d.read_skeleton(p)
        except ModelError:
            pass
