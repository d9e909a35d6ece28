"""glTF export (signtrans.output.gltf): the asset read back by an independent reader
(tests/gltf_support.py) and, where Node is installed, by the Khronos glTF-Validator."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from gltf_support import Gltf, quat_matrix

from signtrans.errors import OptionError, OutputError

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests" / "data" / "corpus" / "cs_pud-ud-test.conllu"
#: npm packages of the tests (tests/js/package.json, installed by scripts/system-deps.sh)
NODE_MODULES = ROOT / "tests" / "js" / "node_modules"


def _text_of_words(n: int) -> str:
    """The first ``n`` words of the PUD corpus's sentences (real Czech news text)."""
    words: list[str] = []
    for line in CORPUS.read_text(encoding="utf-8").splitlines():
        if line.startswith("# text = "):
            words.extend(line[9:].split())
            if len(words) >= n:
                break
    return " ".join(words[:n])


@pytest.fixture(scope="module")
def pipe():
    from signtrans.pipeline import Pipeline

    with Pipeline() as p:
        yield p


@pytest.fixture(scope="module")
def jedu(pipe, tmp_path_factory):
    from signtrans.output.gltf import export_gltf

    timeline = pipe.timeline(pipe.plan("Jedu do Jihlavy"))
    path = tmp_path_factory.mktemp("gltf") / "jedu.glb"
    result = export_gltf(timeline, pipe.model, path)
    return timeline, path, result


def _bone_nodes(g: Gltf, names) -> list[int]:
    skin = g.doc["skins"][0]
    by_name = {g.doc["nodes"][j]["name"]: j for j in skin["joints"]}
    return [by_name[n] for n in names]


def _root_matrix(g: Gltf) -> np.ndarray:
    """The world matrix of the skeleton's root's parent (the Z-up → Y-up node)."""
    world = g.world_matrices()
    for i, node in enumerate(g.doc["nodes"]):
        if node.get("name") == "signtrans":
            return world[i]
    raise AssertionError("no signtrans root node")


def test_bone_world_positions_follow_the_timeline_within_1_mm(pipe, jedu):
    from signtrans.character.kinematics import joint_positions

    timeline, path, _ = jedu
    g = Gltf(path.read_bytes())
    skeleton = pipe.model.skeleton
    nodes = _bone_nodes(g, skeleton.names)
    root = _root_matrix(g)
    worst = 0.0
    for t in np.linspace(0.0, timeline.duration, 100):
        world = g.world_matrices(g.sample_rotations(0, float(t)))
        ours = joint_positions(skeleton, timeline.pose_at(float(t)))
        ours = ours @ root[:3, :3].T + root[:3, 3]
        theirs = np.array([world[j][:3, 3] for j in nodes])
        worst = max(worst, float(np.linalg.norm(theirs - ours, axis=1).max()))
    assert worst < 0.001, f"a bone is {worst * 1000:.2f} mm off the timeline"


def test_skinned_vertices_follow_the_timeline_within_1_mm(pipe, jedu):
    """Skinning by the glTF rules (joint world matrix × inverse bind matrix, weighted) against
    the project's CPU skinning of the timeline's pose, between keys where the error peaks."""
    from signtrans.character.kinematics import pose_transforms
    from signtrans.character.skinning import skin

    timeline, path, _ = jedu
    g = Gltf(path.read_bytes())
    model = pipe.model
    skin_doc = g.doc["skins"][0]
    ibm = g.accessor(skin_doc["inverseBindMatrices"]).reshape(-1, 4, 4).transpose(0, 2, 1)
    keys = g.accessor(g.doc["animations"][0]["samplers"][0]["input"])[:, 0]
    mids = (keys[:-1] + keys[1:]) / 2
    times = mids[np.linspace(0, len(mids) - 1, 12).round().astype(int)]
    root = _root_matrix(g)
    prims = g.doc["meshes"][0]["primitives"]
    subs = [s for s in model.meshes[0].submeshes if len(s.positions)]
    worst = 0.0
    for t in times:
        world = g.world_matrices(g.sample_rotations(0, float(t)))
        joint_m = np.array([world[j] for j in skin_doc["joints"]]) @ ibm
        ours_t = pose_transforms(model.skeleton, timeline.pose_at(float(t)))
        for prim, sub in zip(prims, subs, strict=True):
            pos = g.accessor(prim["attributes"]["POSITION"])
            jnt = g.accessor(prim["attributes"]["JOINTS_0"]).astype(int)
            wgt = g.accessor(prim["attributes"]["WEIGHTS_0"])
            m = np.einsum("vk,vkij->vij", wgt, joint_m[jnt])
            theirs = np.einsum("vij,vj->vi", m[:, :3, :3], pos) + m[:, :3, 3]
            ours, _ = skin(sub, ours_t)
            ours = ours @ root[:3, :3].T + root[:3, 3]
            worst = max(worst, float(np.linalg.norm(theirs - ours, axis=1).max()))
    assert worst < 0.001, f"a skinned vertex is {worst * 1000:.2f} mm off the timeline"


def test_rest_pose_reproduces_the_bind_mesh(pipe, jedu):
    """With no animation applied, every joint matrix × inverse bind matrix is the Z-up → Y-up
    root alone: the inverse bind matrices are those of the skeleton's rest pose."""
    _, path, _ = jedu
    g = Gltf(path.read_bytes())
    skin_doc = g.doc["skins"][0]
    ibm = g.accessor(skin_doc["inverseBindMatrices"]).reshape(-1, 4, 4).transpose(0, 2, 1)
    world = g.world_matrices()
    root = _root_matrix(g)
    for j, m in zip(skin_doc["joints"], ibm, strict=True):
        assert np.allclose(world[j] @ m, root, atol=1e-5), g.doc["nodes"][j]["name"]


def test_asset_structure_materials_camera_and_word_timings(pipe, jedu):
    from signtrans.render.camera import Camera
    from signtrans.render.renderer import _srgb_to_linear

    timeline, path, result = jedu
    g = Gltf(path.read_bytes())
    doc = g.doc
    assert doc["asset"]["version"] == "2.0"
    assert len(doc["skins"][0]["joints"]) == len(pipe.model.skeleton) == result.joints
    # Y up: the root node turns the project's +Z to glTF's +Y
    root = _root_matrix(g)
    assert np.allclose(root[:3, :3] @ [0, 0, 1], [0, 1, 0])
    assert np.allclose(root[:3, :3] @ [0, -1, 0], [0, 0, 1])  # the avatar faces +Z
    # materials: metallic-roughness from the renderer's linear diffuse colour
    skin_mat = next(m for m in doc["materials"] if m["name"] == "skin")
    want = _srgb_to_linear(np.asarray(pipe.model.materials[0].diffuse[:3], float) / 255)
    pbr = skin_mat["pbrMetallicRoughness"]
    assert np.allclose(pbr["baseColorFactor"][:3], want, atol=1e-5)
    assert pbr["metallicFactor"] == 0.0 and 0.05 <= pbr["roughnessFactor"] <= 1.0
    # the camera is the renderer's front preset: same eye and field of view
    cam = Camera.preset("front", pipe.model, aspect=16 / 9)
    node = next(i for i, n in enumerate(doc["nodes"]) if "camera" in n)
    eye = g.world_matrices()[node][:3, 3]
    assert np.allclose(eye, root[:3, :3] @ cam.eye, atol=1e-6)
    forward = -g.world_matrices()[node][:3, 2]
    want_fwd = root[:3, :3] @ (cam.target - cam.eye)
    assert np.allclose(forward, want_fwd / np.linalg.norm(want_fwd), atol=1e-6)
    assert doc["cameras"][0]["perspective"]["yfov"] == pytest.approx(np.radians(cam.fov))
    # one animation whose length is the timeline's, with its word timings as extras
    anim = doc["animations"][0]
    keys = g.accessor(anim["samplers"][0]["input"])[:, 0]
    assert keys[0] == 0.0 and keys[-1] == pytest.approx(timeline.duration, abs=1e-5)
    extras = anim["extras"]
    assert [w["text"] for w in extras["words"]] == [w.text for w in timeline.words]
    assert [round(w.start, 4) for w in timeline.words] == [w["start"] for w in extras["words"]]
    assert [c["text"] for c in extras["glosses"]] == [c.text for c in timeline.glosses]
    # the face travels too: the jaw is animated (the mouthing of "Jedu do Jihlavy")
    animated = {doc["nodes"][c["target"]["node"]]["name"] for c in anim["channels"]}
    assert {"Celist", "PZapesti", "PUKazovacekA"} <= animated
    # quaternions are sign-continuous along each channel (component-wise importers)
    for s in anim["samplers"]:
        q = g.accessor(s["output"])
        assert np.all(np.sum(q[1:] * q[:-1], axis=1) >= 0)
    assert abs(np.linalg.det(quat_matrix([0, 0, 0, 1]))) == 1.0


def test_gltf_json_variant_holds_the_same_asset(pipe, jedu, tmp_path):
    import base64

    from signtrans.output.gltf import export_gltf

    timeline, glb, _ = jedu
    path = tmp_path / "jedu.gltf"
    export_gltf(timeline, pipe.model, path)
    doc = json.loads(path.read_text(encoding="utf-8"))
    uri = doc["buffers"][0]["uri"]
    assert uri.startswith("data:application/octet-stream;base64,")
    data = base64.b64decode(uri.split(",", 1)[1])
    g = Gltf(glb.read_bytes())
    assert data == g.bin
    doc["buffers"][0].pop("uri")
    assert doc == g.doc


def test_bad_names_and_unwritable_targets_are_one_error_and_leave_nothing(pipe, jedu, tmp_path):
    from signtrans.output.gltf import check_gltf_path, export_gltf

    timeline, _, _ = jedu
    with pytest.raises(OptionError, match=r"out\.obj.*\.glb"):
        check_gltf_path(tmp_path / "out.obj")
    with pytest.raises(OutputError, match="missing"):
        check_gltf_path(tmp_path / "missing" / "out.glb")
    with pytest.raises(OptionError):
        export_gltf(timeline, pipe.model, tmp_path / "out.obj")
    target = tmp_path / "ro" / "out.glb"
    target.parent.mkdir()
    os.chmod(target.parent, 0o500)
    try:
        if os.access(target.parent, os.W_OK):
            pytest.skip("running as a user who can write into a read-only folder (root)")
        with pytest.raises(OutputError, match="out.glb"):
            export_gltf(timeline, pipe.model, target)
        assert list(target.parent.iterdir()) == []
    finally:
        os.chmod(target.parent, 0o700)


# -- the Khronos glTF-Validator ---------------------------------------------------------------
def _validate(path: Path) -> dict:
    node = shutil.which("node")
    if node is None or not (NODE_MODULES / "gltf-validator").is_dir():
        pytest.skip("Node.js or the npm package gltf-validator is missing: run "
                    "scripts/system-deps.sh (it installs nodejs and tests/js/ with npm)")
    script = ROOT / "tests" / "js" / "validate.mjs"
    out = subprocess.run([node, str(script), str(path)], capture_output=True, text=True,
                         timeout=120, check=False)
    assert out.returncode in (0, 1), out.stderr
    return json.loads(out.stdout)


def test_validator_reports_no_errors_for_jedu_do_jihlavy(jedu):
    _, path, _ = jedu
    report = _validate(path)
    assert report["issues"]["numErrors"] == 0, report["issues"]["messages"][:10]
    assert report["issues"]["numWarnings"] == 0, report["issues"]["messages"][:10]


@pytest.mark.slow
def test_validator_reports_no_errors_for_a_50_word_text(pipe, tmp_path):
    from signtrans.output.gltf import export_gltf

    text = _text_of_words(50)
    assert len(text.split()) == 50
    timeline = pipe.timeline(pipe.plan(text))
    for name in ("fifty.glb", "fifty.gltf"):
        export_gltf(timeline, pipe.model, tmp_path / name)
        report = _validate(tmp_path / name)
        assert report["issues"]["numErrors"] == 0, report["issues"]["messages"][:10]
