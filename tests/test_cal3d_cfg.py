"""The demos' .cfg model file (reference/cal3d.md §3)."""

from __future__ import annotations

import os

import pytest
from test_cal3d_common import DATA, assert_same

from signtrans.character import cal3d
from signtrans.errors import ModelError, OutputError


def test_read_cfg_of_the_chain():
    c = cal3d.read_cfg(DATA / "chain.cfg")
    assert c.skeleton == (DATA / "chain.xsf").resolve()
    assert c.meshes == ((DATA / "chain.xmf").resolve(),)
    assert c.materials == ((DATA / "skin.xrf").resolve(),)
    assert c.animations == ((DATA / "wave.xaf").resolve(),)
    assert c.scale == 0.5 and c.unknown == ()


def test_syntax_path_prefix_comments_and_unknown_keys(tmp_path):
    d = tmp_path / "parts"
    d.mkdir()
    for name in ("chain.xsf", "chain.xmf", "wave.xaf", "skin.xrf"):
        (d / name).write_bytes((DATA / name).read_bytes())
    cfg = tmp_path / "m.cfg"
    cfg.write_text("# a model\n\n  scale = 0.01 \npath=parts\nskeleton = chain.xsf\n"
                   "mesh=chain.xmf\nmorphanim=foo.xpf\nanimation=wave.xaf\nmaterial=skin.xrf\n")
    c = cal3d.read_cfg(cfg)
    assert c.scale == 0.01 and c.unknown == ((7, "morphanim"),)
    assert c.skeleton == (d / "chain.xsf").resolve()
    old = os.getcwd()
    os.chdir(DATA)  # resolved against the cfg's folder, not the current directory
    try:
        m = cal3d.load_model(cfg)
    finally:
        os.chdir(old)
    assert m.name == "m" and m.scale == 0.01
    assert [a.name for a in m.animations] == ["wave"]


def test_path_falls_back_to_the_current_directory(tmp_path, monkeypatch):
    cfg = tmp_path / "c" / "m.cfg"
    cfg.parent.mkdir()
    cfg.write_text("skeleton=chain.xsf\n")
    monkeypatch.chdir(DATA)
    assert cal3d.read_cfg(cfg).skeleton == (DATA / "chain.xsf").resolve()


@pytest.mark.parametrize("text,line,match", [
    ("mesh=a.xmf\nskeleton=s.xsf\n", 1, "mesh before the skeleton"),
    ("skeleton=s.xsf\nskeleton=t.xsf\n", 2, "a second skeleton"),
    ("# nothing\n", None, "no skeleton= line"),
    ("skeleton=s.xsf\nscale=big\n", 2, "scale must be a positive number"),
    ("skeleton=s.xsf\nscale=-1\n", 2, "scale must be a positive number"),
    ("skeleton=s.xsf\nscale=nan\n", 2, "scale must be a positive number"),
    ("skeleton=s.xsf\njust words\n", 2, "expected key=value"),
    ("skeleton=\n", 1, "names no file"),
])
def test_cfg_errors_name_the_line(tmp_path, text, line, match):
    cfg = tmp_path / "m.cfg"
    cfg.write_text(text)
    with pytest.raises(ModelError, match=match) as e:
        cal3d.read_cfg(cfg)
    assert e.value.line == line and e.value.path == str(cfg)


def test_missing_part_names_its_file(tmp_path):
    cfg = tmp_path / "m.cfg"
    cfg.write_text(f"skeleton={DATA / 'chain.xsf'}\nmesh=nothere.xmf\n")
    with pytest.raises(ModelError, match="nothere.xmf: no such file"):
        cal3d.load_model(cfg)


def test_write_cfg_round_trips(tmp_path):
    cal3d.write_cfg(tmp_path / "a.cfg", "s.xsf", ["m1.xmf", "m2.cmf"], ["k.xrf"], ["w.xaf"],
                    scale=0.25, comment="two\nlines")
    c = cal3d.read_cfg(tmp_path / "a.cfg")
    assert c.skeleton.name == "s.xsf" and [p.name for p in c.meshes] == ["m1.xmf", "m2.cmf"]
    assert c.scale == 0.25
    with pytest.raises(OutputError):
        cal3d.write_cfg(tmp_path / "b.cfg", "bad\nname.xsf")
    with pytest.raises(OutputError):
        cal3d.write_cfg(tmp_path / "b.cfg", "s.xsf", scale=0.0)


def test_write_model_binary_then_load(tmp_path):
    a = cal3d.load_model(DATA / "chain_bin.cfg")
    cfg = cal3d.write_model(a, tmp_path, binary=True)
    assert cfg.name == "chain_bin.cfg" and (tmp_path / "chain_bin.csf").exists()
    assert_same(a, cal3d.load_model(cfg))
