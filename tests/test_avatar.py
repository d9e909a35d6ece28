"""The bundled avatar (models/anna/) and its generator: the bars of issue 3."""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from signtrans import rotation
from signtrans.character.anatomy import anatomical_rotation
from signtrans.character.bones import FINGERS, HELPER_BONES, POSE_BONES, side_of
from signtrans.character.kinematics import (
    absolute_transforms,
    joint_positions,
    local_rotations,
    pose_transforms,
)
from signtrans.character.skinning import skin
from signtrans.paths import default_model_cfg

MODEL_DIR = default_model_cfg().parent


@cache
def model():
    from signtrans.character.cal3d import load_model

    return load_model(default_model_cfg())


def submeshes():
    m = model()
    return [(m.materials[s.material].name, s) for s in m.meshes[0].submeshes]


def all_vertices():
    return np.concatenate([s.positions for _, s in submeshes()])


# --------------------------------------------------------------------------- generator


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    from signtrans.character.avatar import generate

    out = tmp_path_factory.mktemp("gen")
    generate(out)
    return out / "anna"


def test_committed_files_are_exactly_what_the_generator_writes(fresh):
    made = sorted(p.name for p in fresh.iterdir())
    committed = sorted(p.name for p in MODEL_DIR.iterdir())
    assert made == committed
    for name in made:
        assert (fresh / name).read_bytes() == (MODEL_DIR / name).read_bytes(), name


def test_generator_is_deterministic(fresh, tmp_path):
    from signtrans.character.avatar.__main__ import main

    assert main(["--out", str(tmp_path)]) == 0
    for p in fresh.iterdir():
        assert (tmp_path / "anna" / p.name).read_bytes() == p.read_bytes(), p.name


def test_generator_reports_an_unwritable_folder(tmp_path, capsys):
    from signtrans.character.avatar.__main__ import main

    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["--out", str(blocker)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("Error: ") and str(blocker) in err and err.count("\n") == 1


def test_files_are_small():
    total = sum(p.stat().st_size for p in MODEL_DIR.iterdir())
    assert total < 8_000_000


# --------------------------------------------------------------------------- Cal3D validity


def test_files_carry_cal3d_headers_and_counts():
    for path in MODEL_DIR.iterdir():
        ext = path.suffix.upper()[1:]
        if ext not in ("XSF", "XMF", "XRF"):
            continue
        text = path.read_text(encoding="utf-8")
        assert re.match(rf'<HEADER MAGIC="{ext}" VERSION="(\d+)"/>', text), path.name
        version = int(re.match(r'<HEADER MAGIC="\w+" VERSION="(\d+)"', text).group(1))
        assert version >= 699
    mesh = (MODEL_DIR / "anna.xmf").read_text(encoding="utf-8")
    n_sub = int(re.search(r'NUMSUBMESH="(\d+)"', mesh).group(1))
    subs = re.findall(r'<SUBMESH ([^>]*)>', mesh)
    assert len(subs) == n_sub == len(model().meshes[0].submeshes)
    for attrs, (_, sub) in zip(subs, submeshes(), strict=True):
        a = dict(re.findall(r'(\w+)="([^"]*)"', attrs))
        assert set(a) >= {"MATERIAL", "NUMVERTICES", "NUMFACES", "NUMLODSTEPS", "NUMSPRINGS",
                          "NUMTEXCOORDS"}
        assert int(a["NUMVERTICES"]) == len(sub.positions)
        assert int(a["NUMFACES"]) == len(sub.faces)
        assert 0 <= int(a["MATERIAL"]) < len(model().materials)


def test_skeleton_child_lists_reach_every_bone():
    sk = model().skeleton
    assert list(sk.parents).count(-1) == 1
    seen, stack = set(), [int(np.nonzero(sk.parents == -1)[0][0])]
    while stack:
        b = stack.pop()
        seen.add(b)
        for c in sk.children[b]:
            assert sk.parents[c] == b
            stack.append(c)
    assert seen == set(range(len(sk)))
    text = (MODEL_DIR / "anna.xsf").read_text(encoding="utf-8")
    assert text.count("<CHILDID>") == len(sk) - 1


def test_cfg_lists_skeleton_first_and_every_part():
    lines = [ln for ln in (MODEL_DIR / "anna.cfg").read_text().splitlines()
             if ln and not ln.startswith("#")]
    assert lines[0] == "skeleton=anna.xsf"
    assert "mesh=anna.xmf" in lines
    mats = [ln.split("=", 1)[1] for ln in lines if ln.startswith("material=")]
    assert mats == [f"{m.name}.xrf" for m in model().materials]


def test_bone_names_are_the_project_names():
    assert set(model().skeleton.names) == set(POSE_BONES) | set(HELPER_BONES)
    assert model().skeleton.names[0] == "Panev"


# --------------------------------------------------------------------------- proportions


def test_adult_proportions():
    sk = model().skeleton
    j = {n: p for n, p in zip(sk.names, joint_positions(sk, {}), strict=True)}
    top = all_vertices()[:, 2].max()
    assert 1.68 <= top <= 1.73  # stature, hair included
    assert all_vertices()[:, 2].min() == pytest.approx(0.0, abs=0.005)  # on the floor
    for s in "LP":
        assert 1.36 <= j[f"{s}Paze"][2] <= 1.41
        assert 0.29 <= np.linalg.norm(j[f"{s}Predlokti"] - j[f"{s}Paze"]) <= 0.31
        assert 0.25 <= np.linalg.norm(j[f"{s}Zapesti"] - j[f"{s}Predlokti"]) <= 0.27
        assert 1.05 <= j[f"{s}Predlokti"][2] <= 1.09
        assert 0.80 <= j[f"{s}Zapesti"][2] <= 0.84
    assert 0.34 <= np.linalg.norm(j["LPaze"] - j["PPaze"]) <= 0.39
    eye = j["PVicko"][2]
    assert 1.56 <= eye <= 1.60


def _bone_vertices(bone):
    sk = model().skeleton
    b = sk.index(bone)
    return np.concatenate([s.positions[s.influence_bones[:, 0] == b] for _, s in submeshes()])


def test_hand_is_18_to_19_cm_long():
    sk = model().skeleton
    j = {n: p for n, p in zip(sk.names, joint_positions(sk, {}), strict=True)}
    for s in "LP":
        tip = _bone_vertices(f"{s}ProstrednicekC")[:, 2].min()
        length = j[f"{s}Zapesti"][2] - tip
        assert 0.18 <= length <= 0.19
        palm = j[f"{s}Zapesti"][2] - j[f"{s}ProstrednicekA"][2]
        assert 0.095 <= palm <= 0.11
        # palm breadth at the knuckles
        palm_v = _bone_vertices(f"{s}Zapesti")
        near = palm_v[palm_v[:, 2] < j[f"{s}Zapesti"][2] - 0.07]
        assert 0.075 <= np.ptp(near[:, 1]) <= 0.095


def test_triangle_budget():
    assert sum(len(s.faces) for _, s in submeshes()) <= 60_000


def test_materials_dark_top_and_skin_coloured_hands_and_face():
    mats = {m.name: m for m in model().materials}

    def luma(c):
        return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]

    assert luma(mats["top"].diffuse) < 60
    assert luma(mats["skin"].diffuse) > 150
    # hands and face are skin
    sk = model().skeleton
    skin_sub = dict(submeshes())["skin"]
    main = {sk.names[b] for b in np.unique(skin_sub.influence_bones[:, 0])}
    assert {"PZapesti", "LZapesti", "Hlava", "PUKazovacekC", "LPalecC"} <= main
    top_sub = dict(submeshes())["top"]
    top_main = {sk.names[b] for b in np.unique(top_sub.influence_bones[:, 0])}
    assert "PPredlokti" in top_main and not any("Zapesti" in b for b in top_main)


def test_face_features_move_with_their_bones():
    sk = model().skeleton
    for bone, material in (("Celist", "lips"), ("PVicko", "skin"), ("LVicko", "skin"),
                           ("POboci", "brows"), ("LOboci", "brows")):
        sub = dict(submeshes())[material]
        assert np.any(sub.influence_bones == sk.index(bone)), bone
    names = {n for n, _ in submeshes()}
    assert {"eye", "iris", "pupil", "hair", "lips", "nail", "brows"} <= names


def test_mesh_is_mirror_symmetric():
    """Left and right are exact mirror images (vertex sets, to the file precision)."""
    for name, sub in submeshes():
        p = np.round(sub.positions, 5)
        key = {tuple(v) for v in p}
        mirrored = {(-x + 0.0, y, z) for x, y, z in p}
        assert key == mirrored, name


# --------------------------------------------------------------------------- skin weights


def test_weights_are_smooth_and_well_formed():
    for name, sub in submeshes():
        ids, w = sub.influence_bones, sub.influence_weights
        used = ids >= 0
        assert ids.shape[1] <= 4, name
        assert used[:, 0].all(), name  # every vertex has an influence
        assert np.all(w[used] > 0.0), name  # none zero
        assert np.allclose(w.sum(axis=1), 1.0, atol=1e-6), name
        assert np.all(w[~used] == 0.0)


def _limb(bone: str):
    """The limb a bone belongs to: (side, finger) for finger bones, (side, None) for the rest
    of a side, None for the midline."""
    side = side_of(bone)
    if side is None:
        return None
    for f in FINGERS:
        if bone[1:].startswith(f):
            return (side, f)
    return (side, None)


def test_no_vertex_is_weighted_to_two_limbs():
    sk = model().skeleton
    limb = [_limb(n) for n in sk.names]
    for name, sub in submeshes():
        for row in sub.influence_bones:
            limbs = {limb[b] for b in row if b >= 0} - {None}
            sides = {s for s, _ in limbs}
            fingers = {f for _, f in limbs if f is not None}
            assert len(sides) <= 1 and len(fingers) <= 1, (name, [sk.names[b] for b in row
                                                              if b >= 0])


FOUR = ("UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")

TEST_POSES = {
    "elbow flexed 130°": {f"{s}Predlokti": anatomical_rotation(f"{s}Predlokti", flex=130)
                          for s in "LP"},
    "wrist flexed 70° and twisted 90°": {
        f"{s}Zapesti": anatomical_rotation(f"{s}Zapesti", flex=70, twist=90) for s in "LP"},
    "wrist flexed 70°, forearm twisted 90°": {
        **{f"{s}Predlokti": anatomical_rotation(f"{s}Predlokti", twist=90) for s in "LP"},
        **{f"{s}Zapesti": anatomical_rotation(f"{s}Zapesti", flex=70) for s in "LP"}},
    "wrist extended 70°": {f"{s}Zapesti": anatomical_rotation(f"{s}Zapesti", flex=-70)
                           for s in "LP"},
    "every finger joint flexed 90°": {
        f"{s}{f}{j}": anatomical_rotation(f"{s}{f}{j}", flex=90)
        for s in "LP" for f in FINGERS for j in "ABC"},
    "shoulder raised 90°": {f"{s}Paze": anatomical_rotation(f"{s}Paze", spread=90)
                            for s in "LP"},
    "shoulder flexed 90°": {f"{s}Paze": anatomical_rotation(f"{s}Paze", flex=90)
                            for s in "LP"},
}


def _axis_distance(points, origin, direction):
    rel = points - origin
    return np.linalg.norm(np.cross(rel, direction), axis=-1)


@pytest.mark.parametrize("pose_name", list(TEST_POSES))
def test_skinning_keeps_vertices_near_their_bones(pose_name):
    """Each vertex keeps 0.6–1.4× its distance to the axis of its main bone, and moves no
    further than the bones it is weighted to carry it."""
    pose = TEST_POSES[pose_name]
    m = model()
    sk = m.skeleton
    transforms = pose_transforms(sk, pose)
    at, aq, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, pose))
    rt, rq, _ = absolute_transforms(sk, sk.translation, sk.rotation)
    y_rest = rotation.rotate(rq, np.array([0.0, 1.0, 0.0]))
    y_pose = rotation.rotate(aq, np.array([0.0, 1.0, 0.0]))
    checked = 0
    for name, sub in submeshes():
        posed, _ = skin(sub, transforms)
        main = sub.influence_bones[:, 0]
        d0 = _axis_distance(sub.positions, rt[main], y_rest[main])
        d1 = _axis_distance(posed, at[main], y_pose[main])
        ok = d0 > 0.002  # a vertex on the axis has no distance to keep
        ratio = d1[ok] / d0[ok]
        worst = np.argmax(np.abs(np.log(ratio)))
        assert 0.6 <= ratio.min() and ratio.max() <= 1.4, (
            name, sk.names[main[ok][worst]], float(ratio[worst]))
        checked += ok.sum()
        # reach: the move is bounded by the furthest move of any of its bones alone
        rigid = [transforms[np.maximum(sub.influence_bones[:, k], 0)] for k in
                 range(sub.influence_bones.shape[1])]
        reach = np.zeros(len(posed))
        for k, t in enumerate(rigid):
            moved = np.einsum("vij,vj->vi", t[:, :, :3], sub.positions) + t[:, :, 3]
            step = np.linalg.norm(moved - sub.positions, axis=1)
            reach = np.maximum(reach, np.where(sub.influence_bones[:, k] >= 0, step, 0.0))
        assert np.all(np.linalg.norm(posed - sub.positions, axis=1) <= reach + 1e-9), name
    assert checked > 20_000


def test_spread_fingers_are_separate():
    """Spread wide, no triangle of one finger is joined to another: fingers carry only their
    own bones (and the wrist at the knuckle), and their skin does not touch."""
    sk = model().skeleton
    pose = {}
    for s in "LP":
        for f, a in zip(FOUR, (20, 8, 15, 25), strict=True):
            pose[f"{s}{f}A"] = anatomical_rotation(f"{s}{f}A", spread=a)
    sub = dict(submeshes())["skin"]
    finger_of = np.array([_limb(n)[1] if _limb(n) else None for n in sk.names], dtype=object)
    for row in sub.faces:  # no web: no triangle spans two fingers
        fingers = {finger_of[sub.influence_bones[v, 0]] for v in row} - {None}
        assert len(fingers) <= 1, fingers
    posed, _ = skin(sub, pose_transforms(sk, pose))
    for s in "LP":
        pts = {}
        for f in FOUR:
            ids = {sk.index(f"{s}{f}{j}") for j in "BC"}
            pts[f] = posed[np.isin(sub.influence_bones[:, 0], list(ids))]
        for a, b in zip(FOUR, FOUR[1:], strict=False):
            gap = np.min(np.linalg.norm(pts[a][:, None, ::1] - pts[b][None, :, ::1], axis=2))
            assert gap > 0.003, (s, a, b)


# --------------------------------------------------------------------------- the Cal3D library

_CAL3D_POSE = r"""
// Load a model with the Cal3D library, pose it from relative rotations read on stdin
// ("bone x y z w" per line, Cal3D quaternions), print every skinned vertex.
#include <cal3d/cal3d.h>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>
int main(int argc, char** argv) {
  std::string dir = argv[1];
  int nmat = atoi(argv[2]);
  CalCoreModel core("m");
  if (!core.loadCoreSkeleton(dir + "/" + argv[3])) { CalError::printLastError(); return 1; }
  int mesh = core.loadCoreMesh(dir + "/" + argv[4]);
  if (mesh < 0) { CalError::printLastError(); return 2; }
  for (int i = 0; i < nmat; ++i) {
    int id = core.loadCoreMaterial(dir + "/" + argv[5 + i]);
    if (id < 0) { CalError::printLastError(); return 3; }
    core.createCoreMaterialThread(i);
    core.setCoreMaterialId(i, 0, id);
  }
  CalModel model(&core);
  model.attachMesh(mesh);
  model.setMaterialSet(0);
  CalSkeleton* sk = model.getSkeleton();
  sk->clearState();
  int b; float x, y, z, w;
  // a bone with no blended state falls back to its core rest, so blend the pose in fully
  while (std::cin >> b >> x >> y >> z >> w) {
    CalBone* bone = sk->getBone(b);
    bone->blendState(1.0f, bone->getCoreBone()->getTranslation(), CalQuaternion(x, y, z, w));
  }
  for (size_t i = 0; i < sk->getVectorBone().size(); ++i) sk->getBone(i)->lockState();
  sk->calculateState();
  model.getPhysique()->update();
  CalRenderer* r = model.getRenderer();
  r->beginRendering();
  for (int s = 0; s < r->getSubmeshCount(0); ++s) {
    r->selectMeshSubmesh(0, s);
    int v = r->getVertexCount();
    std::vector<float> pos(3 * v);
    r->getVertices(&pos[0]);
    for (int i = 0; i < v; ++i) printf("%.7g %.7g %.7g\n", pos[3*i], pos[3*i+1], pos[3*i+2]);
  }
  r->endRendering();
  return 0;
}
"""


@pytest.mark.slow
def test_the_cal3d_library_loads_and_skins_the_avatar_as_we_do(tmp_path):
    """The reference library (libcal3d, 0.11) reads every file and, posed, puts every vertex
    where signtrans's own skinning does (to float precision)."""
    import shutil
    import subprocess

    if shutil.which("g++") is None or not Path("/usr/include/cal3d/cal3d.h").exists():
        pytest.skip("needs g++ and the Cal3D library headers (Debian: libcal3d12-dev)")
    src = tmp_path / "pose.cpp"
    src.write_text(_CAL3D_POSE)
    exe = tmp_path / "pose"
    subprocess.run(["g++", "-O1", str(src), "-o", str(exe), "-lcal3d"], check=True,
                   capture_output=True)
    m = model()
    sk = m.skeleton
    pose = {"PPredlokti": anatomical_rotation("PPredlokti", flex=110, twist=-60),
            "PZapesti": anatomical_rotation("PZapesti", flex=30, spread=10),
            "PUKazovacekA": anatomical_rotation("PUKazovacekA", flex=80),
            "LPalecB": anatomical_rotation("LPalecB", flex=40),
            "Hlava": anatomical_rotation("Hlava", twist=20),
            "Celist": anatomical_rotation("Celist", flex=10),
            "LVicko": anatomical_rotation("LVicko", flex=40),
            "LPaze": anatomical_rotation("LPaze", spread=70)}
    q = local_rotations(sk, pose)
    lines = "\n".join(f"{i} " + " ".join(repr(float(c)) for c in rotation.to_cal3d(q[i]))
                      for i in range(len(sk)))
    mats = [f"{x.name}.xrf" for x in m.materials]
    run = subprocess.run([str(exe), str(MODEL_DIR), str(len(mats)), "anna.xsf", "anna.xmf",
                          *mats], input=lines, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    theirs = np.array([ln.split() for ln in run.stdout.splitlines()], float)
    transforms = pose_transforms(sk, pose)
    ours = np.concatenate([skin(s, transforms)[0] for _, s in submeshes()])
    assert theirs.shape == ours.shape
    assert np.abs(theirs - ours).max() < 1e-5
    rest = np.concatenate([s.positions for _, s in submeshes()])
    assert np.abs(theirs - rest).max() > 0.1  # the pose really moved the arm


def _posed(material: str, pose: dict):
    sub = dict(submeshes())[material]
    return sub, skin(sub, pose_transforms(model().skeleton, pose))[0]


def test_jaw_lids_and_brows_move_the_face():
    sk = model().skeleton
    # the jaw opens the mouth: the lower lip drops, the upper lip stays
    sub, posed = _posed("lips", {"Celist": anatomical_rotation("Celist", flex=12)})
    # (the middle of the lower lip hangs on DolniRet, the jaw's child)
    lower = np.isin(sub.influence_bones, [sk.index("Celist"), sk.index("DolniRet")]).any(axis=1)
    drop = sub.positions[:, 2] - posed[:, 2]
    assert lower.any() and (~lower).any()
    assert drop[lower].max() > 0.008 and np.abs(drop[~lower]).max() < 1e-9
    # a blink brings the upper lid down over the pupil
    pupil = dict(submeshes())["pupil"]
    pupil_p = pupil.positions[pupil.positions[:, 0] < 0]
    sub, posed = _posed("skin", {"PVicko": anatomical_rotation("PVicko", flex=50)})
    lid = sub.influence_bones[:, 0] == sk.index("PVicko")
    assert sub.positions[lid, 2].min() > pupil_p[:, 2].max()  # open: above the pupil
    assert posed[lid, 2].min() < pupil_p[:, 2].min()  # closed: below it
    # a brow raise lifts the brow
    sub, posed = _posed("brows", {"LOboci": anatomical_rotation("LOboci", flex=8)})
    brow = sub.influence_bones[:, 0] == sk.index("LOboci")
    lift = posed[brow, 2] - sub.positions[brow, 2]
    assert lift.min() > 0.002 and lift.mean() > 0.004


# --------------------------------------------------------------------------- rendered


@pytest.fixture(scope="module")
def renderer():
    from signtrans.errors import RenderError
    from signtrans.render.renderer import Renderer

    try:
        r = Renderer(model(), 256, 256, samples=0, shadows=False)
    except RenderError as e:
        pytest.skip(f"no OpenGL context: {e}")
    yield r
    r.release()


def _colour_at(renderer, camera, pose, points):
    from signtrans.render.camera import Camera  # noqa: F401  (the type the renderer takes)

    renderer.camera = camera
    image = renderer.render(pose_transforms(model().skeleton, pose))
    px, _ = camera.project(np.asarray(points, float), renderer.width, renderer.height)
    return [image[int(y), int(x)].astype(int) for x, y in px]


def _is_skin(c):
    return c[0] > 120 and c[0] > c[1] > c[2] and c[0] - c[2] > 30


def _is_dark(c):
    return max(c) < 90


@pytest.mark.gl
def test_rendered_front_shows_skin_hands_and_face_on_a_dark_top(renderer):
    """Faces point outward (the renderer culls back faces): the head, the raised palm and the
    chest show their own materials from the front, the hair from behind."""
    from signtrans.character.avatar.review import handshape_pose
    from signtrans.render.camera import Camera

    sk = model().skeleton
    pose = handshape_pose("open")
    j = {n: p for n, p in zip(sk.names, joint_positions(sk, pose), strict=True)}
    palm = 0.5 * (j["PZapesti"] + j["PProstrednicekA"])
    face = j["Hlava"] + np.array([0.025, -0.09, 0.0])  # the cheek beside the nose
    chest = j["Zada"] + np.array([0.0, -0.1, 0.18])
    front = Camera.orbit(np.array([0.0, 0.0, 1.35]), 1.6, 0.0, 0.0, fov=40)
    c_face, c_palm, c_chest = _colour_at(renderer, front, pose, [face, palm, chest])
    assert _is_skin(c_face), c_face
    assert _is_skin(c_palm), c_palm
    assert _is_dark(c_chest), c_chest
    back = Camera.orbit(np.array([0.0, 0.0, 1.35]), 1.6, 180.0, 0.0, fov=40)
    (c_hair,) = _colour_at(renderer, back, {}, [j["Hlava"] + np.array([0.0, 0.1, 0.08])])
    assert c_hair[0] > c_hair[2] and max(c_hair) < 140, c_hair  # brown, not skin or background


def _components(n: int, faces: np.ndarray) -> np.ndarray:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    a = np.concatenate([faces[:, 0], faces[:, 1], faces[:, 2]])
    b = np.concatenate([faces[:, 1], faces[:, 2], faces[:, 0]])
    graph = coo_matrix((np.ones(len(a)), (a, b)), shape=(n, n))
    return connected_components(graph, directed=False)[1]


def test_every_piece_faces_outward():
    """The renderer culls back faces, so an inside-out piece would vanish or show its far
    side: every connected piece encloses a positive volume as seen from its own centre."""
    pieces = 0
    for name, sub in submeshes():
        label = _components(len(sub.positions), sub.faces)
        face_label = label[sub.faces[:, 0]]
        for k in np.unique(face_label):
            f = sub.faces[face_label == k]
            p = sub.positions - sub.positions[np.unique(f)].mean(axis=0)
            volume = np.einsum("ij,ij->i", p[f[:, 0]], np.cross(p[f[:, 1]], p[f[:, 2]])).sum()
            assert volume > 0.0, (name, int(k), len(f))
            pieces += 1
    assert pieces >= 50  # fingers, nails, eyes, lids, lips … each its own piece
