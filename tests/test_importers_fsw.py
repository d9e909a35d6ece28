"""The SignWriting importer (signtrans/importers/): sources, glosses, FSW parsing, the
symbol-to-keyframe mapping, writing into a lexicon, and the bundled imported signs."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("signwriting")

from signtrans.errors import InputFileError  # noqa: E402
from signtrans.importers import fsw as fswmod  # noqa: E402
from signtrans.importers.fsw import FswError, parse_gloss, parse_sign, parse_signs  # noqa: E402
from signtrans.importers.iswa import hand_directions, hand_group, handshape_of  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
DATA = Path(__file__).resolve().parent / "data" / "signwriting"
SAMPLE = DATA / "slovnik-cz-sample.tsv"
LEXICON = ROOT / "lexicon"
DOC = ROOT / "docs" / "signwriting.md"
SESTRA = "M534x521S2ff00482x483S15b10509x494S15b18481x493S20602524x493S20602468x495"


def _run(*args, cwd=None):
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, "-m", "signtrans", *args], capture_output=True,
                          text=True, env=env, cwd=cwd, timeout=300)


def _no_reach(*_, **__):
    return True


# ------------------------------------------------------------------------------ glosses


@pytest.mark.parametrize("raw, words, variant, gloss", [
    ("jet B", ("jet",), "B", "JET"),
    ("sestra", ("sestra",), "", "SESTRA"),
    ("dát_mi", ("dát", "mi"), "", "DÁT-MI"),
    ("tam-dole", ("tam", "dole"), "", "TAM-DOLE"),
    ("doporučit C (někomu)", ("doporučit",), "C", "DOPORUČIT"),
    ("(svět) strany", ("strany",), "", "STRANY"),
    ("pravdaL", ("pravda",), "L", "PRAVDA"),
    ("chromozom 2", ("chromozom",), "2", "CHROMOZOM"),
    ("reálný čas v2", ("reálný", "čas"), "v2", "REÁLNÝ-ČAS"),
    ("CD", ("CD",), "", "CD"),
    ("FEMELLE LISTE: ANIMAUX", ("FEMELLE", "LISTE", "ANIMAUX"), "", "FEMELLE-LISTE-ANIMAUX"),
])
def test_gloss_keeps_the_headword_and_the_variant(raw, words, variant, gloss):
    g = parse_gloss(raw)
    assert (g.words, g.variant, g.gloss) == (words, variant, gloss)


def test_gloss_numbers_and_ordinals():
    g = parse_gloss("10. (pořadí) B")
    assert (g.number, g.ordinal, g.variant, g.notes, g.gloss) == ("10", True, "B", ("pořadí",),
                                                                  "10.")
    g = parse_gloss("16 B")
    assert (g.number, g.ordinal, g.gloss) == ("16", False, "16")


def test_lemmas_go_through_the_text_lemmatiser():
    from signtrans.text import tokenize

    assert fswmod._lemma_key(parse_gloss("ženy"), tokenize) == ("žena",)
    assert fswmod._lemma_key(parse_gloss("dát_mi"), tokenize) == ("dát", "já")
    # a negated headword keeps its "ne" (the lemmatiser would make it the positive)
    assert fswmod._lemma_key(parse_gloss("nechápat A"), tokenize) == ("nechápat",)


# ------------------------------------------------------------------------------ parsing


def test_parse_fsw_and_swu_give_the_same_symbols():
    from signwriting.formats.fsw_to_swu import fsw2swu

    a = parse_sign(SESTRA)
    b = parse_sign(fsw2swu(SESTRA))
    assert [(s.key, s.x, s.y) for s in a] == [(s.key, s.x, s.y) for s in b]
    assert [s.kind for s in a] == ["head", "hand", "hand", "contact", "contact"]
    assert a[1].name == "Flat, Between Palm Facings" and a[1].symid == "01-05-016-01"


@pytest.mark.parametrize("text, why", [
    ("M534x521S2ff00482x483garbage", "not a valid FSW sign"),
    ("S2ff00482x483", "not a valid FSW sign"),  # no box
    ("M534x521S39a00482x483", "unknown symbol S39a00"),  # no such base
    ("M534x521S22a08482x483", "unknown symbol S22a08"),  # a rotation ISWA lacks
    ("M934x521S2ff00482x483", "not a valid FSW sign"),  # coordinate out of range
    ("", "empty sign"),
    ("\U0001D800\U00040001", "not a valid SignWriting in Unicode"),
])
def test_parse_refuses_what_is_not_a_sign(text, why):
    with pytest.raises(FswError, match=re.escape(why)):
        parse_signs(text)


def test_a_phrase_is_several_signs():
    signs = parse_signs("M518x529S14c20481x471 M518x529S15a00481x471")
    assert [[s.key for s in sign] for sign in signs] == [["S14c20"], ["S15a00"]]


# ------------------------------------------------------------------------------ sources


def test_read_tsv_csv_jsonl_and_spml(tmp_path):
    signs, problems, _ = fswmod.read_source(SAMPLE)
    assert not problems and len(signs) == 10
    assert signs[0].glosses == ("10. (pořadí) B",) and signs[0].tag == "UPOL"
    csv_path = tmp_path / "s.csv"
    csv_path.write_text(f"source,gloss,fsw\nUPOL,sestra,{SESTRA}\n", encoding="utf-8")
    (s,), problems, _ = fswmod.read_source(csv_path)
    assert (s.glosses, s.tag, s.sign, s.line) == (("sestra",), "UPOL", SESTRA, 2)
    jl = tmp_path / "s.jsonl"
    jl.write_text(json.dumps({"gloss": "sestra", "fsw": SESTRA}) + "\n{bad\n",
                  encoding="utf-8")
    signs, problems, _ = fswmod.read_source(jl)
    assert len(signs) == 1 and len(problems) == 1 and problems[0].line == 2
    spml = tmp_path / "p.spml"
    spml.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<!DOCTYPE spml SYSTEM "http://www.signbank.org/SignPuddle1.6/spml_1.0.dtd">\n'
        '<spml root="http://signpuddle.org" type="sgn" puddle="52">\n'
        "  <term>sgn52</term><term><![CDATA[Slovník CZ]]></term>\n"
        f'  <entry id="7"><term>{SESTRA}</term><term><![CDATA[sestra]]></term>'
        "<text>a note</text><src>UPOL</src></entry>\n"
        '  <entry id="8"><term><![CDATA[teta]]></term></entry>\n'
        "</spml>\n", encoding="utf-8")
    signs, problems, info = fswmod.read_source(spml)
    assert info == {"puddle": "52", "name": "Slovník CZ"}
    assert [(s.glosses, s.tag, s.line) for s in signs] == [(("sestra",), "UPOL", 5)]
    assert [(p.line, p.item) for p in problems] == [(6, "teta")]
    assert "no SignWriting term" in problems[0].message


@pytest.mark.parametrize("doc", [
    '<?xml version="1.0"?>\n<!DOCTYPE spml [<!ENTITY a "aaaa"><!ENTITY b "&a;&a;&a;">]>\n'
    "<spml><entry><term>&b;</term></entry></spml>",
    '<?xml version="1.0"?>\n<!DOCTYPE spml SYSTEM "file:///etc/passwd" [<!ENTITY x SYSTEM '
    '"file:///etc/passwd">]>\n<spml><entry><term>&x;</term></entry></spml>',
    '<?xml version="1.0"?>\n<spml><entry><term>M5',
])
def test_hostile_or_broken_spml_is_one_clean_error(tmp_path, doc):
    path = tmp_path / "evil.spml"
    path.write_text(doc, encoding="utf-8")
    with pytest.raises(InputFileError) as e:
        fswmod.read_source(path)
    assert str(e.value).startswith(str(path))


# ------------------------------------------------------------------------------ mapping


def test_fill_and_rotation_give_palm_and_fingers():
    up, back = (0.0, 0.0, 1.0), (0.0, 1.0, 0.0)
    assert hand_directions(0, 0) == (up, back)  # palm toward the signer, fingers up
    assert hand_directions(2, 0) == (up, (0.0, -1.0, 0.0))  # back of the hand toward the signer
    assert hand_directions(3, 0) == ((0.0, -1.0, 0.0), up)  # floor plane: palm up, forward
    assert hand_directions(5, 0)[1] == (0.0, 0.0, -1.0)
    assert hand_directions(0, 2)[0] == (1.0, 0.0, 0.0)  # 90° counter-clockwise: to the left
    assert hand_directions(0, 10)[0] == (-1.0, 0.0, 0.0)  # mirrored: to the right
    assert hand_directions(1, 0)[1] == (1.0, 0.0, 0.0)  # right hand sideways: palm to the midline
    assert hand_directions(1, 8)[1] == (-1.0, 0.0, 0.0)  # left hand: its midline is the right


def _doc_table() -> dict[str, str]:
    rows = re.findall(r"^\| (S1[0-9a-f]{2}|S20[0-4]) \| [0-9-]+ \| [^|]+ \| `([^`]+)` \|",
                      DOC.read_text(encoding="utf-8"), re.MULTILINE)
    return dict(rows)


def _doc_groups() -> dict[str, str]:
    return dict(re.findall(r"^\| 01-(\d\d) \| [^|]+ \| `([^`]+)` \|",
                           DOC.read_text(encoding="utf-8"), re.MULTILINE))


def test_handshape_table_matches_the_reference_doc():
    from signtrans.lexicon import Lexicon

    table = _doc_table()
    assert len(table) >= 40
    shapes = Lexicon.load(LEXICON).handshapes
    for base, shape in table.items():
        assert handshape_of(base)[0] == shape, base
        assert shape in shapes, f"{base}: no handshape file {shape}"
    groups = _doc_groups()
    assert len(groups) == 10
    for base in ("S1a4", "S1ba", "S123"):  # not in the table: the group's shape
        assert base not in table
        assert handshape_of(base)[0] == groups[hand_group(base)]


def test_two_flat_hands_touching_beside_the_head():
    from signtrans.importers.mapping import map_sign

    form = map_sign(parse_sign(SESTRA), _no_reach)
    assert form.hands == "both" and form.relation == "mirrored"
    assert [(c.hand, c.site, c.repeated) for c in form.contacts] == [
        ("P", "ear", True), ("L", "ear", True)]
    p, q = form.tracks
    assert p.poses[0][1] == q.poses[0][1] == "B"
    assert p.poses[0][3] == (1.0, 0.0, 0.0) and q.poses[0][3] == (-1.0, 0.0, 0.0)


def test_a_contact_is_written_as_the_touching_part_on_the_site():
    """The motion stage puts the named part on the site's skin (``<place contact=…>``), so
    the contact key's offset is no palm-centre guess but only the slide over the surface; a
    repeated touch comes back to touch, the tap's way out does not."""
    from signtrans.lexicon.keyframes import CONTACT_PARTS

    # asie: the fingers of a flat hand rub the forehead (a head, no arrow)
    clip, _ = fswmod.sign_clip(parse_signs("M525x518S2ff00482x483S21100495x482S1c501500x456"),
                               "ASIE", {})
    (place,) = clip.keyframes[0].placements
    assert place.location == "forehead" and place.contact in CONTACT_PARTS
    np.testing.assert_array_equal(place.offset, 0.0)
    # sestra: both flat hands tap the side of the head twice
    clip, _ = fswmod.sign_clip(parse_signs(SESTRA), "SESTRA", {})
    touching = [[p.contact for p in k.placements] for k in clip.keyframes]
    assert touching[0] == touching[2] == ["palm", "palm"] and touching[1] == [None, None]
    for k in (0, 2):
        for p in clip.keyframes[k].placements:
            np.testing.assert_array_equal(p.offset, 0.0)
    # without a head nothing is touched
    clip, _ = fswmod.sign_clip(parse_signs("M507x526S15a50494x499S26500493x475"), "JET", {})
    assert all(p.contact is None for k in clip.keyframes for p in k.placements)


def test_no_head_means_neutral_space_and_arrows_move_the_hand():
    from signtrans.importers.mapping import map_sign

    # jet B: a flat hand, palm down, moving forward (a floor-plane arrow, rotation 0)
    form = map_sign(parse_sign("M507x526S15a50494x499S26500493x475"), _no_reach)
    (t,) = form.tracks
    assert t.poses[0][4] == "neutral" and t.poses[0][3] == (0.0, 0.0, -1.0)
    move = np.subtract(t.poses[-1][5], t.poses[0][5])
    assert move[1] < -0.04 and abs(move[0]) < 1e-9 and abs(move[2]) < 1e-9  # forward


def test_a_left_hand_only_sign_is_signed_by_the_dominant_hand():
    from signtrans.importers.mapping import map_sign

    form = map_sign(parse_sign("M518x529S14c28481x471"), _no_reach)
    assert [t.hand for t in form.tracks] == ["P"]
    assert "mirrored" in "; ".join(form.notes)


def test_a_sign_without_hands_is_refused():
    with pytest.raises(FswError, match="no hand symbol"):
        fswmod.sign_clip(parse_signs("M518x523S30a00482x488S30100482x477"), "OTAZKA", {})


# ------------------------------------------------------------------------ into a lexicon


def test_import_command_writes_a_lexicon_and_reports_each_problem(tmp_path):
    src = tmp_path / "mixed.tsv"
    lines = SAMPLE.read_text(encoding="utf-8").splitlines()
    lines += ["rozbitý\t-\tM518x529S14c20481x471ZZZ", "neznámý\t-\tM518x529S39a00481x471"]
    src.write_text("\n".join(lines) + "\n", encoding="utf-8")
    out = tmp_path / "lex"
    r = _run("lexicon", "import-fsw", str(src), "-o", str(out), "--license", "CC BY-SA 3.0")
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr
    errors = [line for line in r.stderr.splitlines() if line.startswith("Error: ")]
    assert len(errors) == 3
    assert re.search(r"mixed.tsv:4: _OTAZKA_: no hand symbol", r.stderr)
    assert re.search(r"mixed.tsv:12: rozbitý: not a valid FSW sign", r.stderr)
    assert re.search(r"mixed.tsv:13: neznámý: unknown symbol S39a00", r.stderr)
    assert "imported 9 of 12 signs as 8 entries" in r.stderr
    check = _run("lexicon", "check", str(out))
    assert check.returncode == 0, check.stdout + check.stderr
    index = (out / "index.txt").read_text(encoding="utf-8")
    assert "sign BRIGÁDA: brigáda" in index and "sign DÁT-MI: dát já" in index
    assert "number 16" in index and "sign 10.: 10." in index
    brigada = (out / "signs" / "BRIGÁDA.xml").read_text(encoding="utf-8")
    assert 'variants="B=M555x520' in brigada and 'license="CC BY-SA 3.0"' in brigada
    assert 'source="mixed.tsv; entry source UPOL"' in brigada
    # the same import again gives the same bytes
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    _run("lexicon", "import-fsw", str(src), "-o", str(out), "--license", "CC BY-SA 3.0")
    after = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert before == after


def _small_lexicon(tmp_path, source: str) -> Path:
    import shutil

    lex = tmp_path / "lex"
    (lex / "signs").mkdir(parents=True)
    shutil.copytree(LEXICON / "handshapes", lex / "handshapes")
    (lex / "index.txt").write_text("sign SESTRA: sestra, ségra\ncompound SS = SESTRA SESTRA\n"
                                   "sign TETA: teta\n", encoding="utf-8")
    for gloss in ("SESTRA", "TETA"):
        (lex / "signs" / f"{gloss}.xml").write_text(
            f'<keyframes gloss="{gloss}" source="{source}" confidence="L" note="{source}">'
            '<keyframe time="300"><handshape hand="P" name="B"/></keyframe></keyframes>',
            encoding="utf-8")
    return lex


def test_a_sourced_sign_replaces_a_provisional_one_and_takes_its_lemmas(tmp_path):
    from signtrans.lexicon import Lexicon

    lex = _small_lexicon(tmp_path, "provisional")
    (lex / "index.txt").write_text("sign SESTRA: sestra, ségra\nsign TETA: teta\n",
                                   encoding="utf-8")
    report = fswmod.import_fsw([SAMPLE], lex, reach=_no_reach)
    assert sorted(report.replaced) == ["SESTRA", "TETA"]
    loaded = Lexicon.load(lex)
    assert loaded.lookup("ségra").gloss == "SESTRA"
    assert loaded.provenance("SESTRA") == "sourced"
    assert loaded.check() == []


def test_a_sourced_entry_or_a_compound_part_is_never_replaced(tmp_path):
    lex = _small_lexicon(tmp_path, "a dictionary")
    report = fswmod.import_fsw([SAMPLE], lex, reach=_no_reach)
    msgs = {p.item: p.message for p in report.problems}
    assert "SESTRA (index.txt line 1) is a sourced entry" in msgs["SESTRA"]
    assert "TETA (index.txt line 3) is a sourced entry" in msgs["TETA"]
    lex2 = _small_lexicon(tmp_path / "b", "provisional")
    report = fswmod.import_fsw([SAMPLE], lex2, reach=_no_reach)
    msgs = {p.item: p.message for p in report.problems}
    assert "would break the compound SS" in msgs["SESTRA"]
    assert report.replaced == ["TETA"]


@pytest.mark.slow
def test_every_dgs_sign_of_the_signwriting_package_imports_or_says_why(tmp_path):
    """Robustness on SignWriting nobody here chose: the 3,772 FSW strings of the signwriting
    package's hamnosys/parallel.json (German Sign Language)."""
    import signwriting

    source = Path(signwriting.__file__).parent / "hamnosys" / "parallel.json"
    r = _run("lexicon", "import-fsw", str(source), "-o", str(tmp_path / "dgs"), "--license",
             "see the signwriting package")
    assert "Traceback" not in r.stderr and "internal error" not in r.stderr
    lines = r.stderr.splitlines()
    errors = [line for line in lines if line.startswith("Error: ")]
    assert len(lines) == len(errors) + 1  # one line per problem, and the summary
    m = re.search(r"imported (\d+) of (\d+) signs", lines[-1])
    imported, total = int(m.group(1)), int(m.group(2))
    assert total == 3772 and imported + len(errors) == total
    assert imported / total >= 0.99
    check = _run("lexicon", "check", "-q", str(tmp_path / "dgs"))
    assert check.returncode == 0, check.stdout[:2000]


def test_a_hostile_source_is_one_line_and_the_others_are_imported(tmp_path):
    evil = tmp_path / "evil.spml"
    evil.write_text('<?xml version="1.0"?>\n<!DOCTYPE spml [<!ENTITY a "aaaa">]>\n'
                    "<spml><entry><term>&a;</term></entry></spml>\n", encoding="utf-8")
    r = _run("lexicon", "import-fsw", str(evil), str(SAMPLE), "-o", str(tmp_path / "lex"))
    assert r.returncode == 1 and "Traceback" not in r.stderr
    errors = [line for line in r.stderr.splitlines() if line.startswith("Error: ")]
    assert len(errors) == 2  # the hostile file, and _OTAZKA_ of the sample
    assert re.match(rf"Error: {re.escape(str(evil))}:2: document type / entity declarations "
                    r"are not allowed", errors[0])
    assert "imported 9 of 10 signs as 8 entries" in r.stderr


def test_symbol_sizes_are_right_after_openimageio_has_drawn_text():
    """OpenImageIO's text (the sheets' labels) used to leave Pillow's HarfBuzz layout giving
    a 36 px head symbol a width of about 970,000 px, so a sign read after a sheet lost its
    head (and its contacts). A fresh process, as the order matters."""
    code = (
        "import OpenImageIO as oiio\n"
        "buf = oiio.ImageBuf(oiio.ImageSpec(64, 32, 3, 'uint8'))\n"
        "assert oiio.ImageBufAlgo.render_text(buf, 2, 20, 'AB', 12)\n"
        "from signtrans.importers.fsw import parse_sign\n"
        f"head = [s for s in parse_sign({SESTRA!r}) if s.key == 'S2ff00'][0]\n"
        "print(head.width, head.height)\n"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 0, run.stderr
    assert run.stdout.split() == ["36", "36"]


def test_a_fifo_source_is_refused_not_waited_on(tmp_path):
    """Sources go through the project's bounded reader: a named pipe used to block the import
    for ever (stat says 0 bytes, then the read waits for a writer)."""
    fifo = tmp_path / "signs.tsv"
    os.mkfifo(fifo)
    r = subprocess.run([sys.executable, "-m", "signtrans", "lexicon", "import-fsw", str(fifo),
                        "-o", str(tmp_path / "lex")], capture_output=True, text=True,
                       timeout=60, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert r.returncode == 1
    assert f"Error: {fifo}: is a FIFO" in r.stderr and "Traceback" not in r.stderr
