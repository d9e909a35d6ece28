"""The authoring tools: hand geometry, the pose tool's keyframes and XML, the generator's
table reader, and (with GL) the still, preview and contact sheet."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signtrans.authoring import (
    finger_states,
    hand_geometry,
    joint_bends,
    keyframe_xml,
    pose_keyframe,
)
from signtrans.character.anatomy import anatomical_rotation
from signtrans.errors import LexiconError, OptionError

ROOT = Path(__file__).resolve().parent.parent
LEXICON = ROOT / "lexicon"


@pytest.fixture(scope="module")
def skeleton():
    cfg = ROOT / "models" / "anna" / "anna.cfg"
    if cfg.exists():
        from signtrans.character.cal3d import load_model

        return load_model(cfg).skeleton
    try:
        from signtrans.character.avatar.skeleton import build_skeleton
    except ImportError:
        pytest.skip("no avatar")
    return build_skeleton()


def _finger_pose(finger: str, mcp: float, pip: float, dip: float) -> dict:
    return {f"P{finger}A": anatomical_rotation(f"P{finger}A", mcp),
            f"P{finger}B": anatomical_rotation(f"P{finger}B", pip),
            f"P{finger}C": anatomical_rotation(f"P{finger}C", dip)}


def test_rest_hand_is_straight(skeleton):
    g = hand_geometry(skeleton, {})
    assert finger_states(g)[1:] == "EEEE"
    np.testing.assert_allclose(joint_bends(g)[1:], 0.0, atol=1e-6)
    # fingers point along +y of the hand frame, and the index is on the thumb side (+x)
    assert np.all(g.tips[1:, 1] > 0.14)
    assert g.tips[1, 0] > g.tips[4, 0]


@settings(max_examples=40, deadline=None)
@given(mcp=st.floats(0, 90), pip=st.floats(0, 100), dip=st.floats(0, 70))
def test_measured_bends_are_the_flexion_angles(skeleton, mcp, pip, dip):
    """FK + geometry recover the flexion put in (one axis, so the angles add up exactly)."""
    g = hand_geometry(skeleton, _finger_pose("Prostrednicek", mcp, pip, dip))
    np.testing.assert_allclose(joint_bends(g)[2], [mcp, pip, dip], atol=1e-4)


@pytest.mark.parametrize("angles,state", [
    ((0, 0, 0), "E"), ((88, 105, 65), "C"), ((5, 90, 65), "H"), ((85, 5, 5), "B"),
    ((35, 50, 25), "c"),
])
def test_finger_state_names(skeleton, angles, state):
    g = hand_geometry(skeleton, _finger_pose("UKazovacek", *angles))
    assert finger_states(g)[1] == state


def test_left_hand_reads_like_the_right(skeleton):
    from signtrans.character.anatomy import mirror_rotation
    from signtrans.character.bones import mirror_name

    right = _finger_pose("Prstenicek", 60, 70, 40)
    left = {mirror_name(b): mirror_rotation(q) for b, q in right.items()}
    np.testing.assert_allclose(hand_geometry(skeleton, left, "L").points,
                               hand_geometry(skeleton, right, "P").points, atol=1e-9)


def test_pose_keyframe_round_trips_through_xml(tmp_path):
    from signtrans.lexicon.keyframes import read_keyframes

    clip = pose_keyframe(
        handshapes={"P": "V"},
        angles=[("PUKazovacekA", 20, 5, 0), ("PZapesti", 15, 0, -30)],
        places=[{"hand": "P", "location": "chin", "offset": "0 -0.03 0", "palm": "back",
                 "fingers": "up"}],
        time_ms=250, hold_ms=100,
    )
    xml = keyframe_xml(clip)
    assert '<handshape hand="P" name="V"/>' in xml
    assert '<angles boneName="PZapesti" flex="15" twist="-30"/>' in xml
    assert 'location="chin" offset="0 -0.03 0" palm="back" fingers="up"' in xml
    path = tmp_path / "X.xml"
    path.write_text(f"<keyframes>\n{xml}</keyframes>\n", encoding="utf-8")
    back = read_keyframes(path).keyframes[0]
    assert back.time == 0.25 and back.hold == 0.1 and back.handshapes == {"P": "V"}
    for bone, q in clip.keyframes[0].rotations.items():
        np.testing.assert_allclose(back.rotations[bone], q, atol=1e-4)
    p = back.placements[0]
    assert p.location == "chin"
    np.testing.assert_allclose(p.offset, [0, -0.03, 0])
    np.testing.assert_allclose(p.palm, [0, 1, 0])


def test_pose_keyframe_starts_from_a_file_and_a_handshape_replaces_fingers():
    from signtrans.lexicon.keyframes import read_keyframes

    base = read_keyframes(LEXICON / "signs" / "HLAVA.xml")
    tweak = pose_keyframe(base=base, angles=[("PUKazovacekA", 30, 0, 0)])
    k = tweak.keyframes[0]
    assert k.handshapes == {"P": "1"} and "PUKazovacekA" in k.rotations
    assert k.placements[0].location == "forehead"
    reshaped = pose_keyframe(base=tweak, handshapes={"P": "B"})
    assert reshaped.keyframes[0].handshapes == {"P": "B"}
    assert "PUKazovacekA" not in reshaped.keyframes[0].rotations


@pytest.mark.parametrize("kwargs,message", [
    ({"angles": [("PNoSuchBone", 1, 0, 0)]}, "unknown bone"),
    ({"handshapes": {"Q": "B"}}, "unknown hand"),
    ({"places": [{"hand": "P", "location": "knee"}]}, "unknown body site"),
    ({"places": [{"hand": "P", "location": "chin", "palm": "sideways"}]}, "palm 'sideways'"),
    ({"places": [{"hand": "P", "location": "chin", "offset": "1 2"}]}, "three numbers"),
    ({"places": [{"hand": "P"}]}, "needs a location"),
])
def test_pose_keyframe_rejects_bad_settings(kwargs, message):
    with pytest.raises(OptionError, match=message):
        pose_keyframe(**kwargs)


def test_pose_command_prints_xml_without_rendering(capsys):
    from signtrans import cli

    code = cli.main(["pose", "--handshape", "B", "--place", "chest", "--palm", "back",
                     "--angles", "PZapesti:10:0:5"])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert '<handshape hand="P" name="B"/>' in out and 'location="chest"' in out
    assert 'boneName="PZapesti" flex="10" twist="5"' in out
    assert cli.main(["pose", "--angles", "PZapesti:x"]) == 2
    assert cli.main(["pose", "--handshape", "NOPE"]) == 2
    out, err = capsys.readouterr()
    assert "BONE:FLEX" in err and "unknown handshape" in err and out == ""


def test_sign_table_reader_reports_lines(tmp_path):
    from signtrans.authoring_data import read_sign_table

    table = tmp_path / "signs.txt"
    good = "A | a | 1 | B | chin | - | in | up | tap\n"
    table.write_text(good, encoding="utf-8")
    (row,) = read_sign_table(table)
    assert row.gloss == "A" and row.confidence == "L" and row.source.startswith("provisional")
    for bad, message in [
        ("A | a | 3 | B | chin | - | in | up | tap", "hands must be 1 or 2"),
        ("A | a | 1 | B | knee | - | in | up | tap", "unknown site"),
        ("A | a | 1 | B | chin | 1 2 | in | up | tap", "three numbers"),
        ("A | a | 1 | B | chin | - | sideways | up | tap", "unknown direction"),
        ("A | a | 1 | B | chin | - | in | up | jump", "unknown movement"),
        ("A | a | 1 | B | chin | - | in | up | tap | Z", "confidence"),
        ("A | | 1 | B | chin | - | in | up | tap", "no lemmas"),
        ("A | a | 1", "columns"),
    ]:
        table.write_text("# header\n" + bad + "\n", encoding="utf-8")
        with pytest.raises(LexiconError, match=message) as info:
            read_sign_table(table)
        assert info.value.line == 2


def test_generator_refuses_lookalikes_and_shared_lemmas(tmp_path):
    import shutil

    from signtrans.authoring_data import generate

    copy = tmp_path / "lexicon"
    shutil.copytree(LEXICON, copy)
    table = copy / "tools" / "signs.txt"
    original = table.read_text(encoding="utf-8")
    # AHOJ is a generated row (HLAVA, the example before, is now hand-written: `file`)
    ahoj = next(line for line in original.splitlines() if line.startswith("AHOJ "))
    twin = "AHOJ2 | ahoj2 |" + ahoj.split("|", 2)[2]
    table.write_text(original + twin + "\n", encoding="utf-8")
    with pytest.raises(LexiconError, match="looks exactly like AHOJ"):
        generate(copy)
    table.write_text(original + "AHOJ2 | ahoj | 1 | 5 | nose | - | in | up | tap\n",
                     encoding="utf-8")
    with pytest.raises(LexiconError, match="already belongs to AHOJ"):
        generate(copy)


def test_generator_keeps_hand_written_files(tmp_path):
    import shutil

    from signtrans.authoring_data import generate

    copy = tmp_path / "lexicon"
    shutil.copytree(LEXICON, copy)
    mine = '<keyframes gloss="HLAVA"><keyframe time="0"><handshape hand="P" name="B"/>' \
           "</keyframe></keyframes>\n"
    (copy / "signs" / "HLAVA.xml").write_text(mine, encoding="utf-8")
    table = copy / "tools" / "signs.txt"
    lines = table.read_text(encoding="utf-8").splitlines()
    for i, line in enumerate(lines):
        if line.startswith("HLAVA "):
            lines[i] = line.rsplit("|", 1)[0] + "| file"
    table.write_text("\n".join(lines) + "\n", encoding="utf-8")
    generate(copy)
    assert (copy / "signs" / "HLAVA.xml").read_text(encoding="utf-8") == mine
    assert "sign HLAVA: hlava" in (copy / "index.txt").read_text(encoding="utf-8")


# ------------------------------------------------------------------------------ rendering


def _gl_or_skip():
    try:
        from signtrans.render.context import create_context

        ctx = create_context()
        ctx.release()
    except Exception as e:  # noqa: BLE001 - any failure means: no GL here
        pytest.skip(f"no OpenGL context: {e}")


@pytest.mark.gl
def test_render_pose_still_shows_the_hand(tmp_path):
    _gl_or_skip()
    import OpenImageIO as oiio

    from signtrans.authoring import render_pose_still

    out = tmp_path / "still.png"
    still = pose_keyframe(handshapes={"P": "5"}, places=[
        {"hand": "P", "location": "fingerspelling", "palm": "forward", "fingers": "up"}])
    render_pose_still(still, out, size=(96, 64), framing="signing")
    rest = pose_keyframe()  # a handshape alone would be shown raised too
    render_pose_still(rest, tmp_path / "rest.png", size=(96, 64), framing="signing")
    a = oiio.ImageBuf(str(out)).get_pixels(oiio.UINT8)
    b = oiio.ImageBuf(str(tmp_path / "rest.png")).get_pixels(oiio.UINT8)
    assert a.shape == (64, 96, 3)
    # a raised hand changes the picture in its upper half (the arm hangs in the rest one)
    assert np.abs(a[:32].astype(int) - b[:32].astype(int)).sum() > 1000


@pytest.mark.gl
def test_contact_sheet_has_one_labelled_tile_per_entry(tmp_path):
    _gl_or_skip()
    import OpenImageIO as oiio

    from signtrans.authoring import contact_sheet
    from signtrans.lexicon import Lexicon

    lex = Lexicon.load(LEXICON)
    out = tmp_path / "numbers.png"
    n = contact_sheet(lex, out, only="numbers", tile=(48, 48), columns=4)
    # 0–10 and the imported 16 and 700
    assert n == len(lex.numbers) == 13
    img = oiio.ImageBuf(str(out)).get_pixels(oiio.UINT8)
    label = max(12, 48 // 8)
    assert img.shape == (4 * (48 + label), 4 * 48, 3)
    with pytest.raises(OptionError, match="unknown sheet group"):
        contact_sheet(lex, out, only="glosses")


@pytest.mark.gl
@pytest.mark.slow
def test_preview_writes_a_gif(tmp_path):
    _gl_or_skip()
    from signtrans.authoring import preview_clip
    from signtrans.pipeline import RenderSettings

    out = tmp_path / "hlava.gif"
    result = preview_clip(LEXICON / "signs" / "HLAVA.xml", out,
                          settings=RenderSettings(width=64, height=48, fps=10, samples=0))
    assert out.exists() and result.frames >= 5


@pytest.mark.gl
def test_sentence_sheet_has_a_frame_per_keyframe(tmp_path):
    _gl_or_skip()
    import OpenImageIO as oiio

    from signtrans.authoring import sentence_sheet
    from signtrans.lexicon import Lexicon

    lex = Lexicon.load(LEXICON)
    out = tmp_path / "ahoj.png"
    n = sentence_sheet("Ahoj, Eva.", out, tile=(48, 48), columns=20)
    expected = sum(len(lex.clip(g).keyframes) for g in ("AHOJ", "E", "V", "A"))
    assert n == expected
    assert oiio.ImageBuf(str(out)).spec().width == n * 48


@pytest.mark.gl
def test_pose_command_hand_close_up(tmp_path, capsys):
    from signtrans import cli

    out = tmp_path / "c.png"
    code = cli.main(["pose", "--handshape", "C", "--place", "fingerspelling", "--palm", "forward",
                     "--framing", "hand", "-o", str(out), "--size", "64x48"])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    assert '<handshape hand="P" name="C"/>' in captured.out
    assert out.stat().st_size > 0


def test_a_handshape_alone_is_shown_at_the_fingerspelling_place():
    from signtrans.authoring import posed_hand, shown_at_fingerspelling_place

    alone = pose_keyframe(handshapes={"P": "C"})
    shown = shown_at_fingerspelling_place(alone).keyframes[0]
    assert [(p.hand, p.location) for p in shown.placements] == [("P", "fingerspelling")]
    assert np.allclose(shown.placements[0].palm, (0, -1, 0))  # to the viewer
    assert "<place" not in keyframe_xml(alone)  # the XML stays what was asked for
    left = shown_at_fingerspelling_place(pose_keyframe(handshapes={"L": "V"}))
    assert [p.hand for p in left.keyframes[0].placements] == ["L"]
    assert posed_hand(left) == "L"
    # A placement or the arm's own angles already say where the hand is.
    placed = pose_keyframe(handshapes={"P": "C"}, places=[{"hand": "P", "location": "chin"}])
    assert shown_at_fingerspelling_place(placed).keyframes[0].placements == \
        placed.keyframes[0].placements
    arm = pose_keyframe(handshapes={"P": "C"}, angles=[("PPaze", 30.0, 0.0, 0.0)])
    assert shown_at_fingerspelling_place(arm).keyframes[0].placements == ()


def _skin(img: np.ndarray) -> np.ndarray:
    """Pixels of the avatar's skin: warm and light (the background is cool grey, the top
    dark)."""
    r, g, b = (img[..., i].astype(int) for i in range(3))
    return (r > 150) & (r > b + 30) & (r >= g)


@pytest.mark.gl
def test_pose_with_a_handshape_alone_shows_the_raised_hand(tmp_path, capsys):
    """The README's `signtrans pose --handshape C --hand P -o c.png` rendered the rest pose,
    the hand below the frame; `--framing hand` without --place showed an empty close-up."""
    _gl_or_skip()
    import OpenImageIO as oiio

    from signtrans import cli

    still, close = tmp_path / "c.png", tmp_path / "c-hand.png"
    assert cli.main(["pose", "--handshape", "C", "--hand", "P", "-o", str(still),
                     "--size", "96x64"]) == 0
    assert cli.main(["pose", "--handshape", "C", "--framing", "hand", "-o", str(close),
                     "--size", "64x48"]) == 0
    assert "<place" not in capsys.readouterr().out
    img = oiio.ImageBuf(str(still)).get_pixels(oiio.UINT8)
    # The avatar faces the viewer: its right hand, raised beside the shoulder, is in the
    # image's upper left, away from the face in the middle.
    assert _skin(img[:32, :36]).sum() >= 20
    hand = _skin(oiio.ImageBuf(str(close)).get_pixels(oiio.UINT8))
    assert hand[20:28, 28:36].mean() > 0.5 and hand.mean() > 0.1  # the hand in the middle
