"""XML Cal3D files: the library's rules (reference/cal3d.md §1), the refusals, exact round trips."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_cal3d_common import DATA, SKELETON_XSF, assert_same

from signtrans import rotation
from signtrans.character import cal3d, kinematics
from signtrans.character.model import Animation, Material, Mesh, Skeleton, Submesh, Track
from signtrans.errors import ModelError, SigntransError


@pytest.fixture(autouse=True)
def _parse_every_time(monkeypatch):
    """These tests are about the parser: none is answered from the parse cache."""
    monkeypatch.setenv("SIGNTRANS_NO_CACHE", "1")


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def refuse(tmp_path, name, text, match, reader=None):
    p = write(tmp_path, name, text)
    reader = reader or {"xsf": cal3d.read_skeleton, "xmf": cal3d.read_mesh,
                        "xaf": cal3d.read_animation, "xrf": cal3d.read_material}[name[-3:]]
    with pytest.raises(ModelError, match=match) as info:
        reader(p)
    assert str(p) in str(info.value)
    assert "\n" not in str(info.value)
    return info.value


# ---- the chain character -------------------------------------------------------------------

def test_chain_loads_from_its_cfg():
    m = cal3d.load_model(DATA / "chain.cfg")
    assert m.name == "chain" and m.scale == 0.5
    assert m.skeleton.names == ("root", "mid", "tip", "side")
    assert m.skeleton.children == ((1, 3), (2,), (), ())
    assert [len(s.positions) for s in m.meshes[0].submeshes] == [9, 6]
    assert m.materials[0].maps == ("skin.png",)
    assert m.animation("wave").duration == 2.0


def test_keyframes_are_sorted_by_time_on_load():
    text = (DATA / "wave.xaf").read_text()
    track = text.split("<TRACK")[2]
    times = [float(x.split('"')[1]) for x in track.split("TIME=")[1:]]
    assert times != sorted(times)  # the file lists them out of order
    anim = cal3d.read_animation(DATA / "wave.xaf")
    assert anim.tracks[1].times.tolist() == sorted(times)


@pytest.mark.parametrize("name", ["chain.xsf", "chain.xmf", "skin.xrf", "wave.xaf"])
def test_read_write_read_is_exact(tmp_path, name):
    reader = {"xsf": cal3d.read_skeleton, "xmf": cal3d.read_mesh, "xrf": cal3d.read_material,
              "xaf": cal3d.read_animation}[name[-3:]]
    writer = {"xsf": cal3d.write_skeleton, "xmf": cal3d.write_mesh,
              "xrf": cal3d.write_material, "xaf": cal3d.write_animation}[name[-3:]]
    a = reader(DATA / name)
    writer(a, tmp_path / name)
    b = reader(tmp_path / name)
    assert_same(a, b)
    writer(b, tmp_path / ("2" + name))
    assert (tmp_path / name).read_bytes() == (tmp_path / ("2" + name)).read_bytes()


def test_write_model_then_load_model_is_exact(tmp_path):
    a = cal3d.load_model(DATA / "chain.cfg")
    cfg = cal3d.write_model(a, tmp_path / "out")
    b = cal3d.load_model(cfg)
    assert_same(a, b)


# ---- random data: exact round trips through repr() -------------------------------------------

# Every float64 within the float range Cal3D reads (beyond it, Cal3D reads infinity: refused).
finite = st.floats(min_value=-3.4028234663852886e38, max_value=3.4028234663852886e38, width=64)


@settings(max_examples=25, deadline=None)
@given(st.integers(1, 6).flatmap(lambda n: st.tuples(
    st.just(n), st.lists(finite, min_size=14 * n, max_size=14 * n))))
def test_random_skeleton_round_trips_exactly(tmp_path_factory, data):
    n, values = data
    v = np.array(values).reshape(n, 14)
    parents = np.array([-1] + list(range(n - 1)), np.int32)
    children = tuple((i + 1,) if i + 1 < n else () for i in range(n))
    sk = Skeleton(names=tuple(f"b{i}&<\"é" for i in range(n)), parents=parents,
                  children=children, translation=v[:, :3], rotation=v[:, 3:7],
                  inv_bind_translation=v[:, 7:10], inv_bind_rotation=v[:, 10:14])
    p = tmp_path_factory.mktemp("sk") / "r.xsf"
    cal3d.write_skeleton(sk, p)
    assert_same(sk, cal3d.read_skeleton(p))


@settings(max_examples=20, deadline=None)
@given(st.lists(st.tuples(finite, st.lists(finite, min_size=7, max_size=7)), min_size=1,
                max_size=5, unique_by=lambda k: k[0]),
       st.floats(min_value=1e-6, max_value=1e6))
def test_random_animation_round_trips_exactly(tmp_path_factory, keys, duration):
    keys = sorted(keys, key=lambda k: k[0])
    times = np.array([k[0] for k in keys])
    vals = np.array([k[1] for k in keys])
    anim = Animation(name="r", duration=duration, tracks=(
        Track(bone=3, times=times, translations=vals[:, :3], rotations=vals[:, 3:]),))
    p = tmp_path_factory.mktemp("an") / "r.xaf"
    cal3d.write_animation(anim, p)
    assert_same(anim, cal3d.read_animation(p))


def test_mesh_with_springs_collapse_and_no_influence_round_trips(tmp_path):
    sub = Submesh(
        material=2, positions=np.array([[0.125, 0.25, -0.375], [1, 0.25, -0.375], [0.125, 1, -0.375]]),
        normals=np.array([[0, 0, 1.0], [0, 1, 0], [1, 0, 0]]),
        texcoords=np.zeros((3, 2, 2)) + 0.25,
        influence_bones=np.array([[0, 1], [-1, -1], [2, -1]], np.int32),
        influence_weights=np.array([[0.5, 0.75], [0, 0], [1.0, 0]]),
        faces=np.array([[0, 1, 2]], np.int32), collapse_ids=np.array([-1, 0, -1], np.int32),
        collapse_counts=np.array([0, 1, 0], np.int32), lod_count=1,
        physique=np.array([0.0, 1.0, 0.5]), springs=np.array([[0, 1]], np.int32),
        spring_coefficients=np.array([0.25]), spring_lengths=np.array([1.5]))
    mesh = Mesh(name="m", submeshes=(sub,))
    cal3d.write_mesh(mesh, tmp_path / "m.xmf")
    assert_same(mesh, cal3d.read_mesh(tmp_path / "m.xmf"))
    # float32-representable values, so the binary form is exact too
    cal3d.write_mesh(mesh, tmp_path / "m.cmf")
    assert_same(mesh, cal3d.read_mesh(tmp_path / "m.cmf"))


def test_writer_refuses_non_finite_numbers(tmp_path):
    from signtrans.errors import OutputError

    sk = cal3d.read_skeleton(DATA / "chain.xsf")
    bad = Skeleton(sk.names, sk.parents, sk.children, sk.translation * np.nan, sk.rotation,
                   sk.inv_bind_translation, sk.inv_bind_rotation)
    with pytest.raises(OutputError, match="non-finite"):
        cal3d.write_skeleton(bad, tmp_path / "bad.xsf")
    assert not (tmp_path / "bad.xsf").exists()


# ---- HEADER, MAGIC, VERSION (surprises 3 and 4) ----------------------------------------------

def test_two_top_level_elements_load(tmp_path):
    sk = cal3d.read_skeleton(write(tmp_path, "s.xsf", SKELETON_XSF))
    assert sk.names == ("root", "mid", "tip")


def test_header_is_optional_and_main_element_may_carry_magic_and_version(tmp_path):
    body = SKELETON_XSF.split("\n", 1)[1]
    cal3d.read_skeleton(write(tmp_path, "a.xsf", body))
    cal3d.read_skeleton(write(tmp_path, "b.xsf", body.replace(
        "<SKELETON ", '<SKELETON MAGIC="XSF" VERSION="1100" ')))
    refuse(tmp_path, "c.xsf", body.replace("<SKELETON ", '<SKELETON VERSION="600" '),
           "incompatible file version '600'")
    refuse(tmp_path, "d.xsf", body.replace("<SKELETON ", '<SKELETON MAGIC="XMF" '),
           "invalid file format: MAGIC is 'XMF'")


@pytest.mark.parametrize("version", ["699", "919", "1300", "99999", " 1000"])
def test_xml_versions_have_no_upper_bound(tmp_path, version):
    cal3d.read_skeleton(write(tmp_path, "s.xsf", SKELETON_XSF.replace('"910"', f'"{version}"')))


@pytest.mark.parametrize("version", ["600", "698", "abc", "-1000"])
def test_old_or_unreadable_xml_versions_are_refused(tmp_path, version):
    e = refuse(tmp_path, "s.xsf", SKELETON_XSF.replace('"910"', f'"{version}"'),
               "incompatible file version")
    assert e.line == 1 and e.item == "HEADER"


@pytest.mark.parametrize("magic", ["XFS", "XMF", "CSF"])
def test_wrong_magic_is_refused(tmp_path, magic):  # the 0.11 fileformats.txt example is XFS
    refuse(tmp_path, "s.xsf", SKELETON_XSF.replace('"XSF"', f'"{magic}"'), "invalid file format")


def test_magic_is_case_insensitive_and_element_names_too(tmp_path):
    text = SKELETON_XSF.replace('"XSF"', '"xsf"').replace("<HEADER", "<Header")
    text = text.replace("<BONE ", "<bone ").replace("</BONE>", "</bone>")
    assert cal3d.read_skeleton(write(tmp_path, "s.xsf", text)).names == ("root", "mid", "tip")


def test_header_without_magic_or_version_is_refused_not_a_crash(tmp_path):  # surprise 4
    e = refuse(tmp_path, "a.xsf", SKELETON_XSF.replace(' MAGIC="XSF"', ""),
               "HEADER has no MAGIC attribute")
    assert e.line == 1
    refuse(tmp_path, "b.xsf", SKELETON_XSF.replace(' VERSION="910"', ""),
           "HEADER has no VERSION attribute")
    # attribute names are case-sensitive: magic= is not MAGIC=
    refuse(tmp_path, "c.xsf", SKELETON_XSF.replace("MAGIC=", "magic="), "no MAGIC attribute")


@pytest.mark.parametrize("attr", ["NUMTRACKS", "DURATION"])
def test_missing_count_attribute_is_refused_not_a_crash(tmp_path, attr):  # surprise 4
    text = (DATA / "wave.xaf").read_text()
    text = text.replace(f' {attr}="', ' X="', 1)
    refuse(tmp_path, "w.xaf", text, f"missing required attribute {attr}")


def test_missing_numsprings_and_bone_name_are_refused(tmp_path):
    text = (DATA / "chain.xmf").read_text().replace(' NUMSPRINGS="0"', "", 1)
    e = refuse(tmp_path, "m.xmf", text, "missing required attribute NUMSPRINGS")
    assert e.item == "SUBMESH 0"
    refuse(tmp_path, "s.xsf", SKELETON_XSF.replace(' NAME="mid"', ""), "BONE has no NAME")


def test_empty_and_malformed_files_are_refused_with_a_line(tmp_path):  # surprise 4
    refuse(tmp_path, "a.xsf", "", "empty file")
    refuse(tmp_path, "b.xsf", "   \n", "empty file")
    # TinyXML loads a file without </SKELETON>; we refuse malformed XML, naming the line.
    e = refuse(tmp_path, "c.xsf", SKELETON_XSF.replace("</SKELETON>", ""), "malformed XML")
    assert e.line is not None
    refuse(tmp_path, "d.xsf", SKELETON_XSF[:300], "malformed XML")


def test_declaration_and_comments_are_fine_and_lines_stay_true(tmp_path):
    text = '<?xml version="1.0"?>\n<!-- exported -->\n' + SKELETON_XSF.replace(
        "<TRANSLATION>0 1 0</TRANSLATION>", "<TRANSLATION>0 1 0 7</TRANSLATION>", 1)
    e = refuse(tmp_path, "s.xsf", text, "expected 3 numbers, found 4")
    want = text.split("\n").index("    <TRANSLATION>0 1 0 7</TRANSLATION>") + 1
    assert e.line == want
    assert e.item == "BONE 1 'mid' TRANSLATION"


# ---- numbers (surprise 6) and positional children --------------------------------------------

def test_extra_numbers_are_refused_not_leaked_into_the_next_field(tmp_path):  # surprise 6
    text = SKELETON_XSF.replace("<TRANSLATION>0 1 0</TRANSLATION>",
                                "<TRANSLATION>-1 0 0 0.25</TRANSLATION>", 1)
    refuse(tmp_path, "s.xsf", text, "extra numbers would leak into the next field")


def test_missing_numbers_are_refused_not_read_as_zero(tmp_path):
    text = SKELETON_XSF.replace("<ROTATION>0 0 0 1</ROTATION>", "<ROTATION>0 0 1</ROTATION>", 1)
    refuse(tmp_path, "s.xsf", text, "missing ones as 0")


@pytest.mark.parametrize("bad", ["nan", "inf", "-inf", "1_0", "0x10", "one"])
def test_non_numbers_and_non_finite_numbers_are_refused(tmp_path, bad):
    text = SKELETON_XSF.replace("<TRANSLATION>0 1 0</TRANSLATION>",
                                f"<TRANSLATION>0 {bad} 0</TRANSLATION>", 1)
    refuse(tmp_path, "s.xsf", text, "non-finite|not a number")


def test_children_are_positional(tmp_path):
    text = SKELETON_XSF.replace(
        "<TRANSLATION>0 0 0</TRANSLATION>\n    <ROTATION>0 0 0 1</ROTATION>",
        "<ROTATION>0 0 0 1</ROTATION>\n    <TRANSLATION>0 0 0</TRANSLATION>", 1)
    refuse(tmp_path, "a.xsf", text, "expected <TRANSLATION>, found <ROTATION>")
    text = SKELETON_XSF.replace("<PARENTID>-1</PARENTID>\n    <CHILDID>1</CHILDID>",
                                "<CHILDID>1</CHILDID>\n    <PARENTID>-1</PARENTID>")
    refuse(tmp_path, "b.xsf", text, "expected <PARENTID>, found <CHILDID>")
    text = SKELETON_XSF.replace("<CHILDID>1</CHILDID>", "<CHILDID>1</CHILDID><FOO/>")
    refuse(tmp_path, "c.xsf", text, "unexpected <FOO>")
    refuse(tmp_path, "d.xsf", SKELETON_XSF.replace("</SKELETON>", "<BOON/></SKELETON>"),
           "expected <BONE>, found <BOON>")


def test_ids_and_informational_counts_are_ignored(tmp_path):
    text = SKELETON_XSF.replace('ID="0"', 'ID="7"').replace('NUMBONES="3"', 'NUMBONES="99"')
    text = text.replace('NUMCHILDS="1"', 'NUMCHILDS="5"')
    assert_same(cal3d.read_skeleton(write(tmp_path, "s.xsf", text)),
                cal3d.read_skeleton(write(tmp_path, "t.xsf", SKELETON_XSF)))


def test_duplicate_bone_names_resolve_to_the_last(tmp_path):
    sk = cal3d.read_skeleton(write(tmp_path, "s.xsf", SKELETON_XSF.replace('"tip"', '"mid"')))
    assert sk.index("mid") == 2


# ---- skeleton links (surprise 8) -------------------------------------------------------------

def test_bone_without_childid_path_loads_and_is_unreached(tmp_path):  # surprise 8
    sk = cal3d.read_skeleton(write(tmp_path, "s.xsf",
                                   SKELETON_XSF.replace("<CHILDID>1</CHILDID>", "")))
    assert kinematics.reachable(sk).tolist() == [True, False, False]


@pytest.mark.parametrize("old,new,match", [
    ("<PARENTID>0</PARENTID>", "<PARENTID>5</PARENTID>", "PARENTID 5 is out of range"),
    ("<CHILDID>2</CHILDID>", "<CHILDID>9</CHILDID>", "CHILDID 9 is out of range"),
    ("<CHILDID>2</CHILDID>", "<CHILDID>2</CHILDID><CHILDID>2</CHILDID>", "listed twice"),
    ("<CHILDID>1</CHILDID>", "<CHILDID>1</CHILDID><CHILDID>2</CHILDID>", "stale state"),
    ("<PARENTID>1</PARENTID>", "<PARENTID>2</PARENTID>", "its own parent"),
])
def test_inconsistent_links_are_refused(tmp_path, old, new, match):
    refuse(tmp_path, "s.xsf", SKELETON_XSF.replace(old, new), match)


def test_skeleton_without_bones_is_refused(tmp_path):
    refuse(tmp_path, "s.xsf", '<HEADER MAGIC="XSF" VERSION="910"/><SKELETON/>', "no bones")


# ---- meshes ----------------------------------------------------------------------------------

MESH = """<HEADER MAGIC="XMF" VERSION="910"/>
<MESH NUMSUBMESH="1">
  <SUBMESH NUMVERTICES="3" NUMFACES="1" NUMLODSTEPS="0" NUMSPRINGS="0" NUMTEXCOORDS="1" MATERIAL="0">
    <VERTEX ID="0" NUMINFLUENCES="1"><POS>0 0 0</POS><NORM>0 0 1</NORM><TEXCOORD>0 0</TEXCOORD><INFLUENCE ID="0">1</INFLUENCE></VERTEX>
    <VERTEX ID="1" NUMINFLUENCES="2"><POS>1 0 0</POS><NORM>0 0 1</NORM><COLLAPSEID>0</COLLAPSEID><COLLAPSECOUNT>1</COLLAPSECOUNT><TEXCOORD>1 0</TEXCOORD><INFLUENCE ID="0">0.5</INFLUENCE><INFLUENCE ID="1">0.7</INFLUENCE></VERTEX>
    <VERTEX ID="2" NUMINFLUENCES="0"><POS>0 1 0</POS><NORM>0 0 1</NORM><TEXCOORD>0 1</TEXCOORD></VERTEX>
    <FACE VERTEXID="0 1 2"/>
  </SUBMESH>
</MESH>
"""


def test_mesh_reads_influences_collapse_and_faces_as_written(tmp_path):
    m = cal3d.read_mesh(write(tmp_path, "m.xmf", MESH))
    s = m.submeshes[0]
    assert s.influence_bones.tolist() == [[0, -1], [0, 1], [-1, -1]]
    assert s.influence_weights.tolist() == [[1, 0], [0.5, 0.7], [0, 0]]  # not normalised
    assert s.collapse_ids.tolist() == [-1, 0, -1] and s.collapse_counts.tolist() == [0, 1, 0]
    assert s.faces.tolist() == [[0, 1, 2]] and s.physique is None
    # the XML loader never flips winding, even for a clockwise first face (surprise 7)
    cw = cal3d.read_mesh(write(tmp_path, "cw.xmf", MESH.replace('"0 1 2"', '"0 2 1"')))
    assert cw.submeshes[0].faces.tolist() == [[0, 2, 1]]


@pytest.mark.parametrize("old,new,match", [
    ('NUMVERTICES="3"', 'NUMVERTICES="4"', "expected <VERTEX> number 4 of NUMVERTICES=4"),
    ('NUMVERTICES="3"', 'NUMVERTICES="2"', "expected <FACE>"),
    ('NUMFACES="1"', 'NUMFACES="2"', "NUMFACES=2 but only 1"),
    ('NUMFACES="1"', 'NUMFACES="0"', "unexpected <FACE>"),
    ('NUMSUBMESH="1"', 'NUMSUBMESH="2"', "NUMSUBMESH=2 but only 1"),
    ('NUMSUBMESH="1"', 'NUMSUBMESH="0"', "more than NUMSUBMESH=0"),
    ('"0 1 2"', '"0 1 3"', "vertex id 3 is out of range"),
    ('"0 1 2"', '"0 1"', "VERTEXID needs 3 integers"),
    ('NUMTEXCOORDS="1"', 'NUMTEXCOORDS="2"', "expected <TEXCOORD>"),
    ('NUMINFLUENCES="2"', 'NUMINFLUENCES="3"', "missing <INFLUENCE>"),
    ('NUMINFLUENCES="2"', 'NUMINFLUENCES="1"', "unexpected <INFLUENCE>"),
    ('<INFLUENCE ID="1">', '<INFLUENCE ID="-1">', "ID=-1 must be at least 0"),
    ('<INFLUENCE ID="1">', "<INFLUENCE>", "missing required attribute ID"),
    ('NUMSPRINGS="0"', 'NUMSPRINGS="1"', "missing <PHYSIQUE>"),
    ("<COLLAPSECOUNT>1</COLLAPSECOUNT>", "", "expected <COLLAPSECOUNT> after COLLAPSEID"),
    ('NUMLODSTEPS="0"', 'NUMLODSTEPS="x"', "not an integer"),
])
def test_mesh_errors(tmp_path, old, new, match):
    refuse(tmp_path, "m.xmf", MESH.replace(old, new, 1), match)


def test_out_of_range_influence_is_refused_at_model_load(tmp_path):
    skel = write(tmp_path, "s.xsf", SKELETON_XSF)
    mesh = write(tmp_path, "m.xmf", MESH.replace('<INFLUENCE ID="1">', '<INFLUENCE ID="3">'))
    with pytest.raises(ModelError, match="influence bone id 3 is out of range") as e:
        cal3d.load_model_files(skel, meshes=[mesh])
    assert str(mesh) in str(e.value) and "SUBMESH 0 VERTEX 1" in str(e.value)


# ---- animations ------------------------------------------------------------------------------

ANIM = """<HEADER MAGIC="XAF" VERSION="910"/>
<ANIMATION DURATION="2" NUMTRACKS="1">
  <TRACK BONEID="1" NUMKEYFRAMES="2">
    <KEYFRAME TIME="1"><TRANSLATION>0 1 0</TRANSLATION><ROTATION>0 0 0.7071067811865476 0.7071067811865476</ROTATION></KEYFRAME>
    <KEYFRAME TIME="0"><TRANSLATION>0 1 0</TRANSLATION><ROTATION>0 0 0 1</ROTATION></KEYFRAME>
  </TRACK>
</ANIMATION>
"""


def test_animation_keys_are_full_relative_transforms_converted_at_the_boundary(tmp_path):
    a = cal3d.read_animation(write(tmp_path, "a.xaf", ANIM))
    tr = a.tracks[0]
    assert tr.times.tolist() == [0.0, 1.0]
    s = np.sqrt(0.5)
    np.testing.assert_allclose(tr.rotations, [[1, 0, 0, 0], [s, 0, 0, -s]])  # conj, w first


@pytest.mark.parametrize("old,new,match", [
    ('DURATION="2"', 'DURATION="0"', "duration of the animation is invalid"),
    ('DURATION="2"', 'DURATION="-1"', "duration of the animation is invalid"),
    ('NUMTRACKS="1"', 'NUMTRACKS="2"', "NUMTRACKS=2 but only 1"),
    ('NUMTRACKS="1"', 'NUMTRACKS="0"', "more than NUMTRACKS=0"),
    ('NUMKEYFRAMES="2"', 'NUMKEYFRAMES="0"', "NUMKEYFRAMES=0 must be at least 1"),
    ('NUMKEYFRAMES="2"', 'NUMKEYFRAMES="3"', "NUMKEYFRAMES=3 but only 2"),
    ('TIME="1"', 'TIME="0"', "two keyframes at TIME=0.0"),
    ('TIME="1"', "", "missing required attribute TIME"),
    ('BONEID="1"', "", "missing required attribute BONEID"),
    ("<TRANSLATION>0 1 0</TRANSLATION><ROTATION>0 0 0 1", "<ROTATION>0 0 0 1",
     "expected <TRANSLATION>, found <ROTATION>"),  # required in 0.11
])
def test_animation_errors(tmp_path, old, new, match):
    refuse(tmp_path, "a.xaf", ANIM.replace(old, new, 1), match)


def test_zero_tracks_load_in_xml(tmp_path):
    text = ANIM.replace('NUMTRACKS="1"', 'NUMTRACKS="0"').split("<TRACK")[0] + "</ANIMATION>"
    assert cal3d.read_animation(write(tmp_path, "a.xaf", text)).tracks == ()


def test_duplicate_tracks_are_refused(tmp_path):
    track = ANIM.split("<TRACK")[1].split("</TRACK>")[0]
    text = ANIM.replace('NUMTRACKS="1"', 'NUMTRACKS="2"').replace(
        "</TRACK>", "</TRACK>\n<TRACK" + track + "</TRACK>", 1)
    refuse(tmp_path, "a.xaf", text, "a second track for BONEID 1")


def test_out_of_range_boneid_is_refused_at_model_load(tmp_path):
    skel = write(tmp_path, "s.xsf", SKELETON_XSF)
    anim = write(tmp_path, "a.xaf", ANIM.replace('BONEID="1"', 'BONEID="3"'))
    with pytest.raises(ModelError, match="BONEID 3 is out of range"):
        cal3d.load_model_files(skel, animations=[anim])


# ---- materials -------------------------------------------------------------------------------

MATERIAL = """<HEADER MAGIC="XRF" VERSION="910"/>
<MATERIAL NUMMAPS="2">
  <AMBIENT>10 20 30 255</AMBIENT>
  <DIFFUSE>200 180 160 255</DIFFUSE>
  <SPECULAR>0 0 0 0</SPECULAR>
  <SHININESS>0.5</SHININESS>
  <MAP>skin.png</MAP>
  <MAP>bump map.tga</MAP>
</MATERIAL>
"""


def test_material_reads(tmp_path):
    m = cal3d.read_material(write(tmp_path, "skin.xrf", MATERIAL))
    assert m.name == "skin" and m.ambient.dtype == np.uint8
    assert m.diffuse.tolist() == [200, 180, 160, 255] and m.shininess == 0.5
    assert m.maps == ("skin.png", "bump map.tga")
    (tmp_path / "copy").mkdir()
    cal3d.write_material(m, tmp_path / "copy" / "skin.xrf")
    assert_same(m, cal3d.read_material(tmp_path / "copy" / "skin.xrf"))
    m2 = Material("x", m.ambient, m.diffuse, m.specular, 1.0, ())
    cal3d.write_material(m2, tmp_path / "x.xrf")
    assert_same(m2, cal3d.read_material(tmp_path / "x.xrf"))


@pytest.mark.parametrize("old,new,match", [
    ("10 20 30 255", "10 20 30 256", "0..255"),
    ("10 20 30 255", "10 20 30", "expected 4 integers"),
    ("<SHININESS>0.5</SHININESS>", "", "expected <SHININESS>, found <MAP>"),
    ("<MAP>skin.png</MAP>", "<MAP> </MAP>", "empty MAP"),
    ("</MATERIAL>", "<AMBIENT>1 1 1 1</AMBIENT></MATERIAL>", "only MAP elements"),
])
def test_material_errors(tmp_path, old, new, match):
    refuse(tmp_path, "m.xrf", MATERIAL.replace(old, new, 1), match)


def test_every_model_error_is_a_signtrans_error():
    assert issubclass(ModelError, SigntransError)


def test_quaternions_are_converted_at_the_boundary_only(tmp_path):  # surprise 1
    # +90 deg about z in the usual convention, stored as is in a Cal3D file, is -90 deg.
    s = float(np.sqrt(0.5))
    text = SKELETON_XSF.replace("<ROTATION>0 0 0 1</ROTATION>", f"<ROTATION>0 0 {s!r} {s!r}"
                                "</ROTATION>", 1)
    sk = cal3d.read_skeleton(write(tmp_path, "s.xsf", text))
    np.testing.assert_allclose(rotation.rotate(sk.rotation[0], [1, 0, 0]), [0, -1, 0],
                               atol=1e-15)


def test_fast_and_careful_mesh_paths_agree(tmp_path, monkeypatch):
    from signtrans.character.cal3d import xml as cal3d_xml

    sub = cal3d.read_mesh(DATA / "chain.xmf").submeshes[0]
    spring_mesh = Mesh("s", (Submesh(
        material=0, positions=sub.positions, normals=sub.normals, texcoords=sub.texcoords,
        influence_bones=sub.influence_bones, influence_weights=sub.influence_weights,
        faces=sub.faces, collapse_ids=sub.collapse_ids, collapse_counts=sub.collapse_counts,
        physique=np.linspace(0, 1, len(sub.positions)), springs=np.array([[0, 1]], np.int32),
        spring_coefficients=np.array([0.5]), spring_lengths=np.array([2.0])),))
    cal3d.write_mesh(spring_mesh, tmp_path / "s.xmf")
    lower = (DATA / "chain.xmf").read_text().replace("<POS>", "<pos>").replace("</POS>", "</pos>")
    (tmp_path / "lower.xmf").write_text(lower)
    files = [DATA / "chain.xmf", tmp_path / "s.xmf", tmp_path / "lower.xmf"]
    fast = [cal3d.read_mesh(p) for p in files]
    monkeypatch.setattr(cal3d_xml, "_fast_vertices", lambda *a: None)
    monkeypatch.setattr(cal3d_xml, "_fast_faces", lambda *a: None)
    careful = [cal3d.read_mesh(p) for p in files]
    for a, b in zip(fast, careful, strict=True):
        assert_same(a, b)
    assert_same(fast[0].submeshes, fast[2].submeshes)


@st.composite
def submeshes(draw):
    nv = draw(st.integers(0, 6))
    nt = draw(st.integers(0, 2))
    ns = draw(st.integers(0, 2)) if nv >= 2 else 0
    fl = finite

    def arr(*shape):
        n = int(np.prod(shape))
        return np.array(draw(st.lists(fl, min_size=n, max_size=n)), dtype=np.float64).reshape(shape)

    counts = draw(st.lists(st.integers(0, 3), min_size=nv, max_size=nv))
    k = max(counts, default=0)
    bones = np.full((nv, k), -1, np.int32)
    weights = np.zeros((nv, k))
    for i, c in enumerate(counts):
        bones[i, :c] = draw(st.lists(st.integers(0, 40), min_size=c, max_size=c))
        weights[i, :c] = arr(c) if c else []
    nf = draw(st.integers(0, 4)) if nv else 0
    faces = np.array(draw(st.lists(st.integers(0, max(nv - 1, 0)), min_size=3 * nf,
                                   max_size=3 * nf)), np.int32).reshape(nf, 3)
    collapse = draw(st.booleans())
    return Submesh(
        material=draw(st.integers(-1, 5)), positions=arr(nv, 3), normals=arr(nv, 3),
        texcoords=arr(nv, nt, 2), influence_bones=bones, influence_weights=weights, faces=faces,
        collapse_ids=(np.arange(nv, dtype=np.int32) if collapse else np.full(nv, -1, np.int32)),
        collapse_counts=np.full(nv, 2 if collapse else 0, np.int32),
        lod_count=draw(st.integers(0, 3)), physique=arr(nv) if ns else None,
        springs=np.array([[0, 1]] * ns, np.int32).reshape(ns, 2), spring_coefficients=arr(ns),
        spring_lengths=arr(ns))


@settings(max_examples=40, deadline=None)
@given(st.lists(submeshes(), min_size=0, max_size=3))
def test_random_meshes_round_trip_exactly(tmp_path_factory, subs):
    mesh = Mesh(name="r", submeshes=tuple(subs))
    p = tmp_path_factory.mktemp("mesh") / "r.xmf"
    cal3d.write_mesh(mesh, p)
    back = cal3d.read_mesh(p)
    # the reader sizes the influence slots to the largest count it meets
    for a, b in zip(mesh.submeshes, back.submeshes, strict=True):
        k = b.influence_bones.shape[1]
        assert np.all(a.influence_bones[:, k:] == -1)
        a_trim = dataclasses.replace(a, influence_bones=a.influence_bones[:, :k],
                                     influence_weights=a.influence_weights[:, :k])
        assert_same(a_trim, b)
