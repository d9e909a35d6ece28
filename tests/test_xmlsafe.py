"""Hostile XML is refused with a clear error, quickly and in bounded memory (design §5).

Timings are figures for ``benchmarks/bench_cal3d.py``; these tests check the errors and the
memory bound (tracemalloc), never wall-clock time."""

from __future__ import annotations

import tracemalloc

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_cal3d_common import SKELETON_XSF

from signtrans.character import cal3d
from signtrans.character.cal3d import binary, xml  # noqa: F401  (imported before measuring)
from signtrans.errors import InputFileError, ModelError, SigntransError, XMLSecurityError
from signtrans.xmlsafe import MAX_XML_BYTES, parse_xml, parse_xml_file, read_bytes

XXE = b"""<?xml version="1.0"?>
<!DOCTYPE SKELETON [ <!ENTITY secret SYSTEM "file:///etc/passwd"> ]>
<SKELETON><BONE NAME="&secret;"/></SKELETON>"""

LAUGHS = b"""<?xml version="1.0"?>
<!DOCTYPE lolz [
 <!ENTITY lol "lol">
 <!ENTITY lol1 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
 <!ENTITY lol2 "&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;">
 <!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
 <!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
 <!ENTITY lol5 "&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;">
 <!ENTITY lol6 "&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;">
 <!ENTITY lol7 "&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;">
 <!ENTITY lol8 "&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;">
 <!ENTITY lol9 "&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;">
]>
<lolz>&lol9;</lolz>"""


def peak_bytes(fn):
    tracemalloc.start()
    try:
        fn()
    except SigntransError as e:
        err = e
    else:
        err = None
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return err, peak


@pytest.mark.parametrize("data,name", [(XXE, "external entity"), (LAUGHS, "billion laughs")])
def test_entity_attacks_are_refused_before_parsing(tmp_path, data, name):
    err, peak = peak_bytes(lambda: parse_xml(data, "x.xml"))
    assert isinstance(err, XMLSecurityError)
    assert "entity declarations are not allowed" in str(err) and str(err).startswith("x.xml:2:")
    assert peak < 1_000_000
    p = tmp_path / "evil.xsf"  # and through a Cal3D reader
    p.write_bytes(data)
    with pytest.raises(XMLSecurityError, match="evil.xsf:2"):
        cal3d.read_skeleton(p)


def test_external_entity_content_never_appears(tmp_path):
    p = tmp_path / "secret.txt"
    p.write_text("TOPSECRET")
    data = XXE.replace(b"file:///etc/passwd", p.as_uri().encode())
    with pytest.raises(XMLSecurityError) as e:
        parse_xml(data, "x.xml")
    assert "TOPSECRET" not in str(e.value)


@pytest.mark.parametrize("decl", [b"<!doctype x>", b"<! DOCTYPE x>", b"<!ELEMENT x ANY>",
                                  b"<!ATTLIST x a CDATA #IMPLIED>"])
def test_any_dtd_construct_is_refused(decl):
    with pytest.raises(XMLSecurityError):
        parse_xml(decl + b"<x/>", "x.xml")


def test_100_mb_file_is_refused_before_it_is_read(tmp_path):
    p = tmp_path / "big.xsf"
    with open(p, "wb") as f:  # sparse: no disk, no memory
        f.truncate(100 * 1024 * 1024)
    for reader in (lambda: parse_xml_file(p), lambda: read_bytes(p),
                   lambda: cal3d.read_skeleton(p)):
        err, peak = peak_bytes(reader)
        assert err is not None and "more than the limit" in str(err)
        assert peak < 1_000_000


def test_100_mb_binary_file_is_refused_before_it_is_read(tmp_path):
    p = tmp_path / "big.cmf"
    with open(p, "wb") as f:
        f.truncate(100 * 1024 * 1024)
    err, peak = peak_bytes(lambda: cal3d.read_mesh(p))
    assert isinstance(err, ModelError) and "more than the limit" in str(err)
    assert peak < 1_000_000


def test_oversized_in_memory_document_is_refused():
    with pytest.raises(XMLSecurityError, match="more than the limit"):
        parse_xml(b" " * 11, "x.xml", max_bytes=10)
    assert MAX_XML_BYTES >= 16 * 1024 * 1024  # room for a dense avatar mesh


@pytest.mark.parametrize("cut", [10, 100, 400, len(SKELETON_XSF) - 5])
def test_truncated_files_are_refused_with_a_line(tmp_path, cut):
    p = tmp_path / "t.xsf"
    p.write_text(SKELETON_XSF[:cut])
    err, peak = peak_bytes(lambda: cal3d.read_skeleton(p))
    assert isinstance(err, ModelError)
    assert str(err).startswith(f"{p}:") and "malformed XML" in str(err)
    assert err.line is not None
    assert peak < 2_000_000


def test_truncated_plain_xml_is_an_input_file_error():
    with pytest.raises(InputFileError, match=r"^k\.xml:2: malformed XML"):
        parse_xml(b"<keyframes>\n<keyframe time='1'>", "k.xml")


def test_deep_nesting_is_refused_quickly():
    data = b"<a>" * 100_000 + b"</a>" * 100_000
    err, peak = peak_bytes(lambda: parse_xml(data, "deep.xml"))
    assert isinstance(err, InputFileError)
    assert peak < 5_000_000


def test_wrap_keeps_line_numbers_after_a_multiline_declaration():
    data = b'<?xml version="1.0"\n encoding="UTF-8"?>\n<A/>\n<B>\n<C/></B>'
    root = parse_xml(data, "x.xsf", wrap=True)
    assert [(e.tag, e.sourceline) for e in root.iter() if e.tag != "signtrans-wrapper"] == \
        [("A", 3), ("B", 4), ("C", 5)]


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(InputFileError, match="no such file"):
        parse_xml_file(tmp_path / "none.xml")
    with pytest.raises(InputFileError, match="is a directory"):
        parse_xml_file(tmp_path)


@settings(max_examples=150, deadline=None)
@given(st.binary(max_size=300))
def test_random_bytes_give_an_element_or_an_input_file_error(data):
    try:
        parse_xml(data, "r.xml", wrap=True)
    except InputFileError as e:
        assert str(e).startswith("r.xml")


def test_wrapped_document_keeps_its_declared_encoding(tmp_path):
    text = SKELETON_XSF.replace('NAME="mid"', 'NAME="Předloktí"')
    data = b'\n<?xml version="1.0" encoding="ISO-8859-2"?>\n' + text.encode("iso-8859-2")
    p = tmp_path / "latin2.xsf"
    p.write_bytes(data)
    assert cal3d.read_skeleton(p).names[1] == "Předloktí"
    root = parse_xml(data, "x.xsf", wrap=True)
    assert root[1][1].get("NAME") == "Předloktí" and root[1][1].sourceline == 13


@pytest.mark.parametrize("encoding", ["utf-16", "utf-16-be", "utf-32"])
def test_doctype_in_another_encoding_is_refused(encoding):
    decl = f'<?xml version="1.0" encoding="{encoding.upper()}"?>\n'
    doc = (decl + '<!DOCTYPE a [<!ENTITY b "bomb">]>\n<a>&b;</a>').encode(encoding)
    with pytest.raises(XMLSecurityError, match="DOCTYPE"):
        parse_xml(doc, "wide.xml")
