"""The signs imported into the bundled lexicon from SignWriting (lexicon/tools/slovnik-cz-300.tsv,
docs/signwriting.md): the bars of the import, on the lexicon as committed."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("signwriting")

from test_importers_fsw import _doc_groups, _doc_table, _run  # noqa: E402

from signtrans.importers import fsw as fswmod  # noqa: E402
from signtrans.importers.fsw import parse_signs  # noqa: E402
from signtrans.importers.iswa import hand_group  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
LEXICON = ROOT / "lexicon"




@pytest.fixture(scope="module")
def bundled():
    from signtrans.lexicon import Lexicon

    return Lexicon.load(LEXICON)


def _imported(lexicon):
    from signtrans.lexicon.keyframes import read_keyframes

    out = {}
    for gloss, e in lexicon.entries.items():
        if e.kind in ("sign", "number"):
            meta = read_keyframes(e.path).metadata
            if "fsw" in meta:
                out[gloss] = meta
    return out


def test_the_300_shared_signs_are_in_the_bundled_lexicon(bundled):
    imported = _imported(bundled)
    variants = sum(1 + len(m.get("variants", "").split()) for m in imported.values())
    assert variants >= 280
    for meta in imported.values():
        assert meta["source"].startswith("SignPuddle Online, puddle 52 Slovník CZ")
        assert meta["license"] == "CC BY-SA 3.0" and meta["confidence"] in ("M", "L")
    # every one that is not there is listed with its reason in the notes
    notes = (LEXICON / "NOTES.md").read_text(encoding="utf-8")
    for gloss in ("A", "E", "S", "k (ke) A", "x", "_OTAZKA_", "výraz-M"):
        assert f"`{gloss}`" in notes, gloss


def test_every_bundled_imported_handshape_is_the_one_its_symbol_names(bundled):
    table, groups = _doc_table(), _doc_groups()
    for gloss, meta in _imported(bundled).items():
        clip = bundled._read(bundled.entries[gloss].path, gloss)
        used = {h for k in clip.keyframes for h in k.handshapes.values()}
        named = set()
        for sign in parse_signs(meta["fsw"]):
            for s in sign:
                if s.kind == "hand":
                    named.add(table.get(s.base) or groups[hand_group(s.base)])
        # a squeeze or flick adds the closed or open hand it moves to
        assert used - {"S", "5"} <= named, f"{gloss}: file {used}, symbols {named}"
        assert named & used, gloss


def test_imported_two_handed_signs_keep_the_palms_apart(bundled):
    from signtrans.importers.mapping import MIN_HANDS_GAP, SITE_POINTS

    nx = SITE_POINTS["neutral"][0]
    for gloss in _imported(bundled):
        for k in bundled.clip(gloss).keyframes:
            hands = {p.hand: p for p in k.placements}
            if set(hands) == {"P", "L"} and hands["P"].location == hands["L"].location == \
                    "neutral":
                gap = (-nx + hands["L"].offset[0]) - (nx + hands["P"].offset[0])
                assert gap >= MIN_HANDS_GAP - 1e-6, gloss


def test_sestra_teta_radost_are_signed_with_the_imported_signs():
    r = _run("--gloss", "Moje sestra a teta mají radost.")
    assert r.returncode == 0 and "SESTRA (a) TETA MÍT RADOST." in r.stdout
    r = _run("--json", "Moje sestra a teta mají radost.")
    plan = {i["gloss"]: i for i in json.loads(r.stdout)["plan"]}
    assert {plan[g]["form"] for g in ("SESTRA", "TETA", "RADOST")} == {"sourced"}
    assert plan["MÍT"]["form"] == "provisional" and "form" not in plan["A"]


def test_site_points_are_the_bundled_avatars():
    from signtrans import paths
    from signtrans.character.cal3d import load_model
    from signtrans.character.sites import load_sites, read_sites, site_position
    from signtrans.importers.mapping import SITE_POINTS

    # SITE_POINTS are the points of sites.txt, which the SignWriting mapping reads symbols by;
    # load_sites then moves them onto the skinned surface for contact (motion/contact.py)
    model = load_model(paths.default_model_cfg())
    sites = read_sites(Path(paths.default_model_cfg()).parent / "sites.txt")
    load_sites(model)  # the file is still one the avatar loads
    for name, point in SITE_POINTS.items():
        np.testing.assert_allclose(site_position(sites[name], "P", model.skeleton), point,
                                   atol=1e-3, err_msg=name)


def _edited_by_hand(gloss: str) -> bool:
    """Whether the bundled file of ``gloss`` says (in its header comment) that it was edited
    by hand after the import."""
    from signtrans import paths

    head = (paths.default_lexicon_dir() / "signs" / f"{gloss}.xml").read_text(
        encoding="utf-8").split("<keyframes", 1)[0]
    return "edited by hand" in head


@pytest.mark.slow
def test_contacts_with_a_head_touch_the_site_on_the_skinned_avatar(bundled):
    """For every imported entry with a head and a contact symbol, the hand's skin comes
    within 1.5 cm of the body site at the contact key."""
    from signtrans import paths
    from signtrans.authoring import clip_pose
    from signtrans.character.cal3d import load_model
    from signtrans.character.kinematics import pose_transforms
    from signtrans.character.sites import load_sites, site_position
    from signtrans.character.skinning import skin
    from signtrans.importers.mapping import map_sign

    model = load_model(paths.default_model_cfg())
    skeleton, sites = model.skeleton, load_sites(model)
    reach = fswmod.avatar_reach()
    submeshes = [sm for mesh in model.meshes for sm in mesh.submeshes]

    def hand_vertices(hand):
        bones = [i for i, n in enumerate(skeleton.names) if n.startswith(hand) and (
            n[1:] == "Zapesti" or n[1:].startswith(("Palec", "UKazovacek", "Prostrednicek",
                                                    "Prstenicek", "Malicek")))]
        out = []
        for sm in submeshes:
            main = np.take_along_axis(sm.influence_bones,
                                      np.argmax(sm.influence_weights, axis=1)[:, None], 1)[:, 0]
            out.append(np.isin(main, bones))
        return out

    masks = {h: hand_vertices(h) for h in "PL"}
    checked, moved = [], []
    for gloss, meta in _imported(bundled).items():
        key0 = 0
        clip = bundled.clip(gloss)
        for symbols in parse_signs(meta["fsw"]):
            form = map_sign(symbols, reach)
            if form.has_head:
                for c in form.contacts:
                    if c.site is None:
                        continue
                    key = key0 + c.key
                    placed = clip.keyframes[key].placements[0].location
                    assert placed is not None
                    if placed != c.site and _edited_by_hand(gloss):
                        # a place moved by hand after the import, and said so in the file
                        # (ŠTERNBERK: the temple, as the arm cannot reach the ear within its
                        # limits, lexicon/NOTES.md); its touch is checked on the skin in
                        # test_posture.py::test_hands_by_the_head_keep_the_arm_within_…
                        moved.append((gloss, c.site, placed))
                        continue
                    pose = clip_pose(clip, skeleton, sites, key)
                    transforms = pose_transforms(skeleton, pose)
                    target = site_position(sites[c.site], c.hand, skeleton, pose)
                    gap = min(float(np.min(np.linalg.norm(skin(sm, transforms)[0][m] - target,
                                                          axis=1)))
                              for sm, m in zip(submeshes, masks[c.hand], strict=True) if m.any())
                    checked.append((gloss, c.hand, c.site, gap))
            key0 += max(len(t.poses) for t in form.tracks)
    assert len(checked) >= 15
    # a few documented edits (lexicon/NOTES.md), named, not a way round the check: VEJCE's
    # curled index taps the chin, not its palm the neck; SUŠIT's fists meet each other, not
    # the stomach (the import's touch is between the hands); ŠTERNBERK's hand is beside the
    # temple, not on the ear no arm within its limits reaches; their touches, where they
    # have one, are in test_contact.py's lexicon-wide bar
    assert sorted(g for g, _, _ in moved) == ["SUŠIT", "VEJCE", "ŠTERNBERK"], moved
    far = [(g, h, s, round(d * 1000, 1)) for g, h, s, d in checked if d > 0.015]
    assert not far, f"hands farther than 1.5 cm from the site (mm): {far}"


def test_coverage_gives_the_sourced_and_provisional_shares(tmp_path, bundled):
    from signtrans.lexicon import coverage

    path = tmp_path / "t.conllu"
    rows = [("sestra", "sestra", "NOUN"), ("hlava", "hlava", "NOUN"), ("jede", "jet", "VERB"),
            ("4", "4", "NUM"), ("5", "5", "NUM"), ("teta", "teta", "NOUN")]
    path.write_text("# text = x\n" + "".join(
        f"{i}\t{f}\t{lemma}\t{u}\t_\t_\t0\tdep\t_\t_\n" for i, (f, lemma, u) in
        enumerate(rows, start=1)), encoding="utf-8")
    report = coverage(path, lexicon=bundled)
    assert report.forms == {"sourced": 4, "provisional": 2}  # HLAVA and 5 are placeholders
    assert report.form_share("sourced") == pytest.approx(4 / 6)
    assert dict(report.provisional) == {"hlava": 1, "5": 1}
    doc = report.to_json()
    assert doc["forms"] == {"sourced": 4, "provisional": 2}
    assert "sourced" in report.format() and "provisional sign: " in report.format()


def test_an_imported_ordinal_is_signed_for_an_ordinal_number(bundled):
    from signtrans.lexicon import Planner

    items = list(Planner(bundled).plan("Byl to 10. den. Mám 10 let."))
    ordinal, cardinal = (i for i in items if i.surface.startswith("10"))
    assert (ordinal.gloss, ordinal.kind) == ("10.", "sign")
    assert cardinal.kind == "number" and cardinal.gloss == "10"


def test_signwriting_tile_draws_the_sign_on_white():
    from signtrans.authoring import signwriting_tile

    tile = signwriting_tile("M534x521S2ff00482x483S15b10509x494S15b18481x493", (64, 48))
    assert tile.shape == (48, 64, 3) and tile.dtype == np.uint8
    dark = (tile.sum(axis=2) < 200).mean()
    assert 0.02 < dark < 0.5  # the strokes of the head and the hands, on white
    assert tile[0, 0].tolist() == [255, 255, 255]


@pytest.mark.gl
def test_sheet_shows_the_signwriting_beside_the_avatar(tmp_path, bundled):
    from test_authoring import _gl_or_skip

    _gl_or_skip()
    import OpenImageIO as oiio

    from signtrans.authoring import imported_entries, signwriting_sheet
    from signtrans.errors import OptionError

    out = tmp_path / "sw.png"
    assert signwriting_sheet(bundled, out, glosses=["SESTRA", "JET"], tile=(48, 48),
                             frames=3) == 2
    img = oiio.ImageBuf(str(out)).get_pixels(oiio.UINT8)
    label = 12
    assert img.shape == (2 * (48 + label), 4 * 48, 3)
    picture, frame = img[:48, :48].astype(int), img[:48, 48:96].astype(int)
    assert (picture.sum(axis=2) > 700).mean() > 0.5  # white ground of the SignWriting
    assert (frame.sum(axis=2) > 700).mean() < 0.1  # the avatar's grey background
    # the 284 imported from SignPuddle, and ENERGIE and ČÍNSKÝ, which play ENERGETICKÝ's and
    # Čína's forms (NOTES.md)
    assert len(imported_entries(bundled)) == 286
    with pytest.raises(OptionError, match="HLAVA: not an entry imported"):
        signwriting_sheet(bundled, out, glosses=["HLAVA"])
    r = _run("lexicon", "sheet", "--gloss", "SESTRA", "-o", str(out))
    assert r.returncode == 2 and "--gloss goes with --only imported" in r.stderr
