"""The command line's glTF outputs: ``-o out.glb``/``.gltf`` and ``--export-gltf``."""

from __future__ import annotations

import json

import pytest
from gltf_support import Gltf

from signtrans.cli import main


def _run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_output_glb_is_the_signing_of_the_text(tmp_path, capsys):
    path = tmp_path / "jedu.glb"
    code, out, err = _run(capsys, "Jedu do Jihlavy", "-o", str(path), "--camera", "side")
    assert code == 0, err
    assert out == "" and err == ""
    g = Gltf(path.read_bytes())
    code, out, _ = _run(capsys, "--json", "Jedu do Jihlavy")
    plan = json.loads(out)
    anim = g.doc["animations"][0]
    keys = g.accessor(anim["samplers"][0]["input"])[:, 0]
    assert keys[-1] == pytest.approx(plan["duration"], abs=1e-4)
    assert [w["text"] for w in anim["extras"]["words"]] == [w["text"] for w in plan["words"]]
    # --camera side: the asset's camera looks at the avatar from its right (−X in Z-up,
    # which the root node keeps as −X in glTF's Y-up)
    cam = next(i for i, n in enumerate(g.doc["nodes"]) if "camera" in n)
    eye = g.world_matrices()[cam][:3, 3]
    assert eye[0] < -1.0 and abs(eye[2]) < 0.2


def test_output_gltf_json_and_subtitles_beside_it(tmp_path, capsys):
    path = tmp_path / "ahoj.gltf"
    srt = tmp_path / "ahoj.srt"
    code, _, err = _run(capsys, "Ahoj", "-o", str(path), "--subtitles", str(srt))
    assert code == 0, err
    doc = json.loads(path.read_text(encoding="utf-8"))
    assert doc["asset"]["version"] == "2.0"
    assert doc["buffers"][0]["uri"].startswith("data:")
    assert "Ahoj" in srt.read_text(encoding="utf-8")


def test_export_gltf_beside_a_video(tmp_path, capsys):
    video = tmp_path / "ahoj.mp4"
    glb = tmp_path / "ahoj.glb"
    code, _, err = _run(capsys, "Ahoj", "-o", str(video), "--size", "64x36", "--fps", "10",
                        "--samples", "0", "-q", "--export-gltf", str(glb))
    assert code == 0, err
    assert video.stat().st_size > 0
    g = Gltf(glb.read_bytes())
    assert len(g.doc["skins"][0]["joints"]) > 40
    # the camera's aspect is the video's
    assert g.doc["cameras"][0]["perspective"]["aspectRatio"] == pytest.approx(64 / 36)


@pytest.mark.parametrize("argv, message", [
    (["-o", "{d}/a.glb", "--transparent"], "--transparent"),
    (["-o", "{d}/a.glb", "--still", "1"], "--still"),
    (["-o", "{d}/a.glb", "--export-gltf", "{d}/b.glb"], "--export-gltf"),
    (["-o", "{d}/a.mp4", "--export-gltf", "{d}/b.obj"], ".glb"),
    (["--gloss", "--export-gltf", "{d}/b.glb"], "--export-gltf"),
    (["-o", "{d}/a.glb", "--camera", "up"], "--camera"),
])
def test_usage_errors_are_one_line_exit_2_and_write_nothing(tmp_path, capsys, argv, message):
    argv = [a.format(d=tmp_path) for a in argv]
    code, out, err = _run(capsys, "Ahoj", *argv)
    assert code == 2
    assert err.startswith("Error: ") and err.count("\n") == 1 and message in err
    assert list(tmp_path.iterdir()) == []


def test_missing_folder_is_exit_1_before_any_work(tmp_path, capsys):
    code, _, err = _run(capsys, "Ahoj", "-o", str(tmp_path / "no" / "a.glb"))
    assert code == 1
    assert err.startswith("Error: ") and "no" in err and err.count("\n") == 1


def test_nothing_to_sign_is_exit_1_and_no_file(tmp_path, capsys):
    code, _, err = _run(capsys, "😀", "-o", str(tmp_path / "a.glb"))
    assert code == 1 and err.startswith("Error: ")
    assert list(tmp_path.iterdir()) == []
