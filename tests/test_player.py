"""The web player folder (signtrans.player, ``signtrans player``), without a browser: what
it holds, its size, that it names nothing outside itself, and how it is written."""

from __future__ import annotations

import base64
import json
import re
from pathlib import Path

import pytest

from signtrans.cli import main
from signtrans.errors import InputFileError, OutputError

#: a text of about ten seconds of signing (10.1 s with the bundled lexicon at the fluent tempo)
TEN_SECONDS = ("Dobrý den, jedu vlakem do Jihlavy a potom do Prahy. Jak se máš? "
               "Zítra bude pršet a v Praze bude zima.")


@pytest.fixture(scope="module")
def pipe():
    from signtrans.pipeline import Pipeline

    with Pipeline() as p:
        yield p


@pytest.fixture(scope="module")
def ten_seconds(pipe, tmp_path_factory):
    from signtrans.output.gltf import export_gltf

    timeline = pipe.timeline(pipe.plan(TEN_SECONDS))
    path = tmp_path_factory.mktemp("player") / "ten.glb"
    export_gltf(timeline, pipe.model, path)
    return timeline, path


def _data(folder: Path) -> dict:
    text = (folder / "signing.js").read_text(encoding="ascii")
    return json.loads(re.search(r"window\.SIGNTRANS_DATA = (\{.*\});\s*$", text, re.S).group(1))


def test_folder_holds_the_page_three_js_the_glb_and_captions(ten_seconds, tmp_path):
    from signtrans.player import write_player

    timeline, glb = ten_seconds
    out = tmp_path / "player"
    result = write_player(glb, out)
    names = {p.name for p in out.iterdir()}
    assert {"index.html", "player.js", "player.css", "three.bundle.min.js", "three.LICENSE.txt",
            "signing.js", "captions.vtt", "ten.glb"} <= names
    assert (out / "ten.glb").read_bytes() == glb.read_bytes()
    data = _data(out)
    assert base64.b64decode(data["glb"]) == glb.read_bytes()
    assert [w["text"] for w in data["words"]] == [w.text for w in timeline.words]
    assert [g["text"] for g in data["glosses"]] == [g.text for g in timeline.glosses]
    vtt = (out / "captions.vtt").read_text(encoding="utf-8")
    assert vtt.startswith("WEBVTT") and timeline.words[0].text in vtt
    assert "MIT" in (out / "three.LICENSE.txt").read_text(encoding="utf-8")
    page = (out / "index.html").read_text(encoding="utf-8")
    assert "<title>Dobrý den, jedu vlakem" in page
    assert result.bytes == sum(p.stat().st_size for p in out.iterdir())


def test_a_ten_second_text_weighs_under_5_mb_three_js_included(ten_seconds, tmp_path):
    from signtrans.player import write_player

    timeline, glb = ten_seconds
    assert timeline.duration >= 10.0
    out = tmp_path / "player"
    write_player(glb, out)
    total = sum(p.stat().st_size for p in out.iterdir())
    assert total < 5_000_000, f"{total / 1e6:.2f} MB"


def test_the_page_names_nothing_outside_its_folder(ten_seconds, tmp_path):
    """Offline: no URL with a scheme or a host in the page, its script and its style; every
    file it loads is in the folder (the browser test checks the network log as well)."""
    from signtrans.player import write_player

    _, glb = ten_seconds
    out = tmp_path / "player"
    write_player(glb, out)
    page = (out / "index.html").read_text(encoding="utf-8")
    for name in ("index.html", "player.js", "player.css"):
        text = (out / name).read_text(encoding="utf-8")
        assert not re.search(r"(https?:)?//[a-z0-9.-]+\.[a-z]{2,}/", text), name
    for ref in re.findall(r'(?:src|href)="([^"]+)"', page):
        assert (out / ref).is_file(), ref
    assert "import " not in (out / "player.js").read_text(encoding="utf-8")  # a classic script


def test_a_player_folder_is_replaced_and_other_folders_are_refused(ten_seconds, tmp_path):
    from signtrans.player import write_player

    _, glb = ten_seconds
    out = tmp_path / "player"
    write_player(glb, out)
    (out / "index.html").write_text("old", encoding="utf-8")
    write_player(glb, out, title="Nový")
    assert "<title>Nový</title>" in (out / "index.html").read_text(encoding="utf-8")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["player"]  # no temporaries left
    other = tmp_path / "site"
    other.mkdir()
    (other / "keep.txt").write_text("mine", encoding="utf-8")
    with pytest.raises(OutputError, match="other files"):
        write_player(glb, other)
    assert [p.name for p in other.iterdir()] == ["keep.txt"]
    with pytest.raises(OutputError, match="not a folder"):
        write_player(glb, other / "keep.txt")
    with pytest.raises(OutputError, match="missing|does not exist"):
        write_player(glb, tmp_path / "no" / "player")


def test_bad_assets_are_named(tmp_path):
    from signtrans.player import write_player

    with pytest.raises(InputFileError, match="nope.glb: no such file"):
        write_player(tmp_path / "nope.glb", tmp_path / "p")
    bad = tmp_path / "bad.glb"
    bad.write_bytes(b"not a glb")
    with pytest.raises(InputFileError, match="bad.glb: not a glTF file"):
        write_player(bad, tmp_path / "p")
    assert not (tmp_path / "p").exists()


def test_cli_player(ten_seconds, tmp_path, capsys):
    _, glb = ten_seconds
    out = tmp_path / "site"
    assert main(["player", str(glb), "-o", str(out)]) == 0
    assert (out / "index.html").is_file()
    capsys.readouterr()
    assert main(["player", str(tmp_path / "missing.glb"), "-o", str(tmp_path / "x")]) == 1
    err = capsys.readouterr().err
    assert err.startswith("Error: ") and "missing.glb" in err and err.count("\n") == 1
    assert main(["player", str(glb)]) == 2  # -o is required
    assert "-o" in capsys.readouterr().err
    assert main(["player", str(glb), "-o", str(tmp_path / "y"), "--background", "red"]) == 2
    assert not (tmp_path / "y").exists()


def test_a_gltf_json_asset_plays_and_an_asset_without_animation_is_refused(pipe, ten_seconds,
                                                                          tmp_path):
    from signtrans.output.gltf import build_gltf, export_gltf
    from signtrans.player import write_player

    timeline, _ = ten_seconds
    export_gltf(timeline, pipe.model, tmp_path / "ten.gltf")
    write_player(tmp_path / "ten.gltf", tmp_path / "p")
    glb = (tmp_path / "p" / "ten.glb").read_bytes()
    assert glb[:4] == b"glTF"
    assert [w["text"] for w in _data(tmp_path / "p")["words"]] == [w.text for w in timeline.words]
    still = tmp_path / "still.glb"
    still.write_bytes(b"".join(build_gltf(pipe.model).save_to_bytes()))
    with pytest.raises(InputFileError, match="still.glb: has no animation"):
        write_player(still, tmp_path / "q")
    assert not (tmp_path / "q").exists()


def test_a_failed_write_keeps_the_previous_player_and_leaves_no_temporary(ten_seconds, tmp_path,
                                                                          monkeypatch):
    import errno

    from signtrans import fileio
    from signtrans.player import write_player

    _, glb = ten_seconds
    out = tmp_path / "player"
    write_player(glb, out, title="Old")
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    real = fileio.TempDir.write_file
    calls = []

    def full_disk(self, name, data):
        calls.append(name)
        if len(calls) == 4:
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(self, name, data)

    monkeypatch.setattr(fileio.TempDir, "write_file", full_disk)
    with pytest.raises(OutputError, match="player: cannot write the player: No space left"):
        write_player(glb, out, title="New")
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["player"]
