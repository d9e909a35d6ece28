"""Shared helpers of the Cal3D tests (the chain test character, deep equality of models) and
tests of what the XML and binary codecs share (dispatch by extension, atoi)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from signtrans.character import cal3d
from signtrans.character.cal3d.common import atoi, is_xml_name
from signtrans.errors import ModelError

DATA = Path(__file__).parent / "data" / "cal3d"

SKELETON_XSF = """<HEADER MAGIC="XSF" VERSION="910"/>
<SKELETON NUMBONES="3">
  <BONE ID="0" NAME="root" NUMCHILDS="1">
    <TRANSLATION>0 0 0</TRANSLATION>
    <ROTATION>0 0 0 1</ROTATION>
    <LOCALTRANSLATION>0 0 0</LOCALTRANSLATION>
    <LOCALROTATION>0 0 0 1</LOCALROTATION>
    <PARENTID>-1</PARENTID>
    <CHILDID>1</CHILDID>
  </BONE>
  <BONE ID="1" NAME="mid" NUMCHILDS="1">
    <TRANSLATION>0 1 0</TRANSLATION>
    <ROTATION>0 0 0 1</ROTATION>
    <LOCALTRANSLATION>0 -1 0</LOCALTRANSLATION>
    <LOCALROTATION>0 0 0 1</LOCALROTATION>
    <PARENTID>0</PARENTID>
    <CHILDID>2</CHILDID>
  </BONE>
  <BONE ID="2" NAME="tip" NUMCHILDS="0">
    <TRANSLATION>0 1 0</TRANSLATION>
    <ROTATION>0 0 0 1</ROTATION>
    <LOCALTRANSLATION>0 -2 0</LOCALTRANSLATION>
    <LOCALROTATION>0 0 0 1</LOCALROTATION>
    <PARENTID>1</PARENTID>
  </BONE>
</SKELETON>
"""


def assert_same(a, b, path: str = "") -> None:
    """Deep equality of dataclasses, tuples and arrays (same dtype, exactly equal values)."""
    if dataclasses.is_dataclass(a):
        assert type(a) is type(b), path
        for f in dataclasses.fields(a):
            if f.name == "source":
                continue
            assert_same(getattr(a, f.name), getattr(b, f.name), f"{path}.{f.name}")
    elif isinstance(a, (tuple, list)):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_same(x, y, f"{path}[{i}]")
    elif isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray), path
        assert a.dtype == b.dtype, (path, a.dtype, b.dtype)
        assert a.shape == b.shape, (path, a.shape, b.shape)
        assert np.array_equal(a, b), path
    else:
        assert a == b, (path, a, b)


# ---- tests of the parts the XML and binary codecs share -------------------------------------


@pytest.mark.parametrize("name,kind,xml", [
    ("a.xsf", "skeleton", True), ("chain.XSF", "skeleton", True), ("a.XsF", "skeleton", True),
    ("a.xml", "skeleton", False), ("a.csf", "skeleton", False), ("a.xmf", "skeleton", False),
    ("body.xmf", "mesh", True), ("walk.xaf", "animation", True), ("skin.xrf", "material", True),
    ("noext", "skeleton", False), ("dir.xsf/file", "skeleton", False), ("axsf", "skeleton", True),
])
def test_dispatch_is_by_the_last_three_characters(name, kind, xml):
    assert is_xml_name(name, kind) is xml


@pytest.mark.parametrize("text,value", [
    ("910", 910), ("  1100", 1100), ("+700", 700), ("-5", -5), ("abc", 0), ("12abc", 12), ("", 0),
])
def test_atoi_is_c_atoi(text, value):
    assert atoi(text) == value


def test_upper_case_extension_loads_as_xml(tmp_path):  # surprise 5
    p = tmp_path / "chain.XSF"
    p.write_bytes((DATA / "chain.xsf").read_bytes())
    assert_same(cal3d.read_skeleton(p), cal3d.read_skeleton(DATA / "chain.xsf"))


def test_xml_skeleton_named_xml_goes_to_the_binary_reader(tmp_path):  # surprise 5
    p = tmp_path / "chain.xml"
    p.write_bytes((DATA / "chain.xsf").read_bytes())
    with pytest.raises(ModelError, match="invalid file format: not a binary Cal3D skeleton"):
        cal3d.read_skeleton(p)


def test_binary_skeleton_named_xsf_fails_as_xml(tmp_path):  # surprise 5
    p = tmp_path / "chain.xsf"
    p.write_bytes((DATA / "chain.csf").read_bytes())
    with pytest.raises(ModelError, match=str(p)):
        cal3d.read_skeleton(p)


def test_writer_refuses_an_unknown_extension(tmp_path):
    from signtrans.errors import OutputError

    sk = cal3d.read_skeleton(DATA / "chain.xsf")
    with pytest.raises(OutputError, match=r"\.xsf \(XML\) or \.csf \(binary\)"):
        cal3d.write_skeleton(sk, tmp_path / "chain.xml")


def test_missing_file_is_a_model_error(tmp_path):
    for reader, name in ((cal3d.read_skeleton, "a.xsf"), (cal3d.read_mesh, "a.cmf")):
        with pytest.raises(ModelError, match="no such file"):
            reader(tmp_path / name)
