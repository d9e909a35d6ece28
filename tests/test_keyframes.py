"""Keyframe files: the seed format, the extensions, validation with lines, exact round trips."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signtrans.character.anatomy import anatomical_rotation
from signtrans.character.bones import HELPER_BONES, POSE_BONES
from signtrans.errors import KeyframeError, SigntransError, XMLSecurityError
from signtrans.lexicon.keyframes import (
    DIRECTIONS,
    EASINGS,
    SITES,
    Clip,
    HandPlacement,
    Keyframe,
    _ms_text,
    finger_bones,
    format_keyframes,
    parse_keyframes,
    read_keyframes,
    validate_keyframes,
    write_keyframes,
)

SEED = b"""<keyframes>
  <keyframe time="400">
    <quat boneName="PUKazovacekA" w="0.94" x="0.34" y="0" z="0"/>
  </keyframe>
  <keyframe time="250">
    <quat boneName="PPaze" w="1" x="0" y="0" z="0"/>
  </keyframe>
</keyframes>
"""


def doc(body: str, root_attrs: str = "") -> bytes:
    return f"<keyframes{root_attrs}>\n{body}\n</keyframes>\n".encode()


def test_seed_format():
    clip = parse_keyframes(SEED, "lexicon/signs/UKAZ.xml")
    assert clip.name == "UKAZ" and clip.source == "lexicon/signs/UKAZ.xml"
    k1, k2 = clip.keyframes
    assert k1.time == 0.4 and k2.time == 0.25 and k1.line == 2 and k2.line == 5
    # A keyframe stores only what it sets: PUKazovacekA holds through the second keyframe.
    assert set(k1.rotations) == {"PUKazovacekA"} and set(k2.rotations) == {"PPaze"}
    q = k1.rotations["PUKazovacekA"]
    # Hand-typed seed quaternions within 1 % of unit length are normalised.
    assert math.isclose(float(np.linalg.norm(q)), 1.0, abs_tol=1e-15)
    np.testing.assert_allclose(q, np.array([0.94, 0.34, 0, 0]) / math.hypot(0.94, 0.34))
    assert clip.duration == pytest.approx(0.65)
    assert clip.bones() == {"PUKazovacekA", "PPaze"}
    assert k1.hold == 0 and k1.ease is None and not k1.handshapes and not k1.placements


def test_extensions():
    data = doc(
        """  <keyframe time="0" hold="150" ease="linear">
    <handshape hand="P" name="B"/>
    <angles boneName="PZapesti" flex="20" twist="-30"/>
    <angles boneName="LPaze" spread="15"/>
    <place hand="P" location="chin" offset="0 -0.05 0" palm="back" fingers="0 3 4"/>
    <place hand="L" offset="0.2 -0.3 1.2"/>
  </keyframe>""",
        ' gloss="BRADA" source="dictio" confidence="M" note="provisional" hands="both"',
    )
    clip = parse_keyframes(data, "x/BRADA.xml")
    assert clip.name == "BRADA"
    assert clip.metadata == {"gloss": "BRADA", "source": "dictio", "confidence": "M",
                             "note": "provisional", "hands": "both"}
    (k,) = clip.keyframes
    assert k.time == 0 and k.hold == 0.15 and k.ease == "linear"
    assert k.handshapes == {"P": "B"}
    np.testing.assert_array_equal(k.rotations["PZapesti"], anatomical_rotation("PZapesti", 20, 0, -30))
    np.testing.assert_array_equal(k.rotations["LPaze"], anatomical_rotation("LPaze", 0, 15, 0))
    chin, point = k.placements
    assert chin.hand == "P" and chin.location == "chin" and chin.line == 6
    np.testing.assert_array_equal(chin.offset, [0, -0.05, 0])
    np.testing.assert_array_equal(chin.palm, DIRECTIONS["back"])
    np.testing.assert_allclose(chin.fingers, [0, 0.6, 0.8])
    assert point.location is None and point.palm is None
    np.testing.assert_array_equal(point.offset, [0.2, -0.3, 1.2])
    assert k.lines == {"PZapesti": 4, "LPaze": 5} and k.line == 2


def test_later_elements_override_earlier_ones():
    data = doc("""<keyframe time="0">
    <quat boneName="PMalicekA" w="0" x="1" y="0" z="0"/>
    <quat boneName="PPaze" w="0" x="1" y="0" z="0"/>
    <handshape hand="P" name="S"/>
    <quat boneName="PPalecA" w="0" x="0" y="1" z="0"/>
  </keyframe>""")
    (k,) = parse_keyframes(data, "t.xml").keyframes
    # The handshape replaces the finger set before it; the thumb after it tweaks the shape;
    # the arm is not a finger and stays.
    assert set(k.rotations) == {"PPaze", "PPalecA"}
    assert k.handshapes == {"P": "S"}


def test_helper_bones_are_known():
    body = "".join(f'<quat boneName="{b}" w="1" x="0" y="0" z="0"/>' for b in HELPER_BONES)
    clip = parse_keyframes(doc(f'<keyframe time="0">{body}</keyframe>'), "t.xml")
    assert set(clip.keyframes[0].rotations) == set(HELPER_BONES)


BAD = [
    ('<keyframe time="0"><quat boneName="PRuka" w="1" x="0" y="0" z="0"/></keyframe>', "unknown bone 'PRuka'", 2),
    ('<keyframe time="0"><quat boneName="PPaze" w="one" x="0" y="0" z="0"/></keyframe>', "w='one' is not a number", 2),
    ('<keyframe time="0"><quat boneName="PPaze" w="nan" x="0" y="0" z="0"/></keyframe>', "w='nan' is not finite", 2),
    ('<keyframe time="0"><quat boneName="PPaze" w="inf" x="0" y="0" z="0"/></keyframe>', "w='inf' is not finite", 2),
    ('<keyframe time="0"><quat boneName="PPaze" w="0" x="0" y="0" z="0"/></keyframe>', "zero quaternion", 2),
    ('<keyframe time="0"><quat boneName="PPaze" w="0.9" x="0" y="0" z="0"/></keyframe>', "not a unit quaternion", 2),
    ('<keyframe time="0"><quat boneName="PPaze" x="0" y="0" z="0"/></keyframe>', "missing attribute w", 2),
    ('<keyframe time="-5"/>', "time='-5' is negative", 2),
    ('<keyframe time="soon"/>', "time='soon' is not a number", 2),
    ('<keyframe/>', "missing attribute time", 2),
    ('<keyframe time="0" hold="-1"/>', "hold='-1' is negative", 2),
    ('<keyframe time="0" ease="bouncy"/>', "unknown ease='bouncy'", 2),
    ('<keyframe time="0" speed="2"/>', "unknown attribute 'speed'", 2),
    ('<keyframe time="0">\n<quat boneName="PPaze" w="1" x="0" y="0" z="0"/>\n'
     '<angles boneName="PPaze" flex="3"/></keyframe>', "bone 'PPaze' set twice in one keyframe (first on line 3)", 4),
    ('<keyframe time="0"><angles boneName="PPaze" flex="a lot"/></keyframe>', "flex='a lot' is not a number", 2),
    ('<keyframe time="0"><angles boneName="PPaze" bend="3"/></keyframe>', "unknown attribute 'bend'", 2),
    ('<keyframe time="0"><handshape hand="X" name="B"/></keyframe>', "hand='X' is not one of P, L", 2),
    ('<keyframe time="0"><handshape hand="P"/></keyframe>', "name=None is not a handshape name", 2),
    ('<keyframe time="0"><handshape hand="P" name="B"/><handshape hand="P" name="S"/></keyframe>', "hand P given two handshapes", 2),
    ('<keyframe time="0"><place hand="P" location="knee"/></keyframe>', "unknown site location='knee'", 2),
    ('<keyframe time="0"><place hand="P"/></keyframe>', "needs a location, an offset, or both", 2),
    ('<keyframe time="0"><place hand="P" location="chin" offset="1 2"/></keyframe>', "needs three numbers", 2),
    ('<keyframe time="0"><place hand="P" location="chin" palm="sideways"/></keyframe>', "neither a direction", 2),
    ('<keyframe time="0"><place hand="P" location="chin" fingers="0 0 0"/></keyframe>', "zero vector", 2),
    ('<keyframe time="0"><wiggle/></keyframe>', "unknown element <wiggle> in <keyframe>", 2),
    ('<pose/>', "unknown element <pose> in <keyframes>", 2),
    ('<keyframe time="0">oops</keyframe>', "unexpected text 'oops'", 2),
    ('<keyframe time="0"><quat boneName="PPaze" w="1" x="0" y="0" z="0"><x/></quat></keyframe>', "<quat> must be empty", 2),
    ("", "no keyframes", 1),
]


@pytest.mark.parametrize("body,message,line", BAD)
def test_validation_names_file_and_line(body, message, line):
    with pytest.raises(KeyframeError) as info:
        parse_keyframes(doc(body), "lexicon/signs/X.xml")
    err = info.value
    assert message in err.message
    assert err.path == "lexicon/signs/X.xml" and err.line == line and err.item == "X"
    assert str(err).startswith(f"lexicon/signs/X.xml:{line}: X: ")
    assert "\n" not in str(err)


def test_bad_metadata_and_root():
    with pytest.raises(KeyframeError, match="confidence='sure' is not one of H, M, L"):
        parse_keyframes(doc('<keyframe time="0"/>', ' confidence="sure"'), "t.xml")
    with pytest.raises(KeyframeError, match="hands='three'"):
        parse_keyframes(doc('<keyframe time="0"/>', ' hands="three"'), "t.xml")
    with pytest.raises(KeyframeError, match="unknown attribute 'author'"):
        parse_keyframes(doc('<keyframe time="0"/>', ' author="me"'), "t.xml")
    with pytest.raises(KeyframeError, match="root element is <animation>"):
        parse_keyframes(b"<animation/>", "t.xml")
    with pytest.raises(KeyframeError, match="malformed XML") as info:
        parse_keyframes(b"<keyframes>\n<keyframe time='0'>\n</keyframes>", "t.xml")
    assert info.value.line == 3


def test_all_problems_are_collected():
    data = doc("""<keyframe time="-1" foo="1">
<quat boneName="Nos" w="1" x="0" y="0" z="0"/>
<quat boneName="PPaze" w="0" x="0" y="0" z="0"/>
</keyframe>
<keyframe time="x"/>""")
    clip, errors = validate_keyframes(data, "t.xml")
    assert clip is None
    assert [(e.line, e.message.split(":")[0]) for e in errors] == [
        (2, "<keyframe>"), (2, "time='-1' is negative"), (3, "<quat>"), (4, "<quat>"),
        (6, "time='x' is not a number"),
    ]
    with pytest.raises(KeyframeError, match=r"\(and 4 more problems\)"):
        parse_keyframes(data, "t.xml")


def test_xml_attacks_are_refused():
    bomb = b'<?xml version="1.0"?>\n<!DOCTYPE k [<!ENTITY a "aaaa">]>\n<keyframes/>'
    with pytest.raises(XMLSecurityError):
        parse_keyframes(bomb, "t.xml")


def test_read_missing_file(tmp_path):
    with pytest.raises(KeyframeError, match="no such file"):
        read_keyframes(tmp_path / "NIC.xml")


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=300))
def test_random_bytes_raise_only_signtrans_errors(data):
    try:
        parse_keyframes(data, "fuzz.xml")
    except SigntransError:
        pass


@settings(max_examples=200, deadline=None)
@given(st.text(alphabet=st.sampled_from(list('<>/="k eyframtiqubonsw0.-1 \nxz')), max_size=200))
def test_random_markup_raises_only_signtrans_errors(text):
    try:
        parse_keyframes(("<keyframes>" + text + "</keyframes>").encode(), "fuzz.xml")
    except SigntransError:
        pass


# -------------------------------------------------------------------------- round trips

BONES = list(POSE_BONES + HELPER_BONES)
# Within the loader's bounds (offsets to 10 m; a sign to 60 s, and a clip here has up to 4
# keyframes of a time and a hold each).
finite = st.floats(min_value=-10, max_value=10, allow_nan=False, allow_infinity=False)
seconds = st.one_of(
    st.floats(min_value=0, max_value=7.5, allow_nan=False, allow_infinity=False),
    st.sampled_from([0.0, 0.1, 0.001, 1 / 3, 0.4, 2.5e-7]),
)


@st.composite
def unit_quats(draw):
    v = np.array(draw(st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4)))
    n = np.linalg.norm(v)
    if n < 1e-3:
        v, n = np.array([1.0, 0, 0, 0]), 1.0
    return v / n


@st.composite
def directions(draw):
    if draw(st.booleans()):
        return np.array(DIRECTIONS[draw(st.sampled_from(sorted(DIRECTIONS)))])
    v = np.array(draw(st.lists(st.floats(-1, 1, allow_nan=False), min_size=3, max_size=3)))
    n = np.linalg.norm(v)
    return np.array([0.0, 0.0, 1.0]) if n < 1e-3 else v / n


@st.composite
def placements(draw):
    location = draw(st.one_of(st.none(), st.sampled_from(SITES)))
    offset = np.array(draw(st.lists(finite, min_size=3, max_size=3)))
    return HandPlacement(
        draw(st.sampled_from(["P", "L"])), location, offset,
        draw(st.one_of(st.none(), directions())), draw(st.one_of(st.none(), directions())),
    )


@st.composite
def keyframes(draw):
    bones = draw(st.lists(st.sampled_from(BONES), unique=True, max_size=8))
    handshapes = draw(st.dictionaries(st.sampled_from(["P", "L"]), st.sampled_from(["B", "S", "5", "CH"])))
    rotations = {b: draw(unit_quats()) for b in bones}
    return Keyframe(
        time=draw(seconds),
        rotations=rotations,
        hold=draw(seconds),
        ease=draw(st.one_of(st.none(), st.sampled_from(EASINGS))),
        handshapes=handshapes,
        placements=tuple(draw(st.lists(placements(), max_size=2))),
    )


@st.composite
def clips(draw):
    meta = draw(st.fixed_dictionaries({}, optional={
        "source": st.text(max_size=20).filter(lambda s: all(c.isprintable() for c in s)),
        "confidence": st.sampled_from("HML"),
        "note": st.sampled_from(["provisional", 'a "quoted" <note> & more']),
        "hands": st.sampled_from(["one", "both"]),
    }))
    return Clip(draw(st.sampled_from(["HLAVA", "Š", "DOBRÝ-DEN"])),
                tuple(draw(st.lists(keyframes(), min_size=1, max_size=4))), None, meta)


def same_array(a, b):
    if a is None or b is None:
        return a is None and b is None
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype == np.float64 and np.array_equal(a, b) and np.array_equal(np.signbit(a), np.signbit(b))


def assert_same_clip(a: Clip, b: Clip):
    assert a.name == b.name
    assert {**a.metadata, "gloss": a.name} == b.metadata
    assert len(a.keyframes) == len(b.keyframes)
    for ka, kb in zip(a.keyframes, b.keyframes, strict=True):
        assert ka.time == kb.time and ka.hold == kb.hold and ka.ease == kb.ease
        assert ka.handshapes == kb.handshapes
        # The writer puts handshapes first, so a finger rotation of a shaped hand survives.
        assert list(ka.rotations) == list(kb.rotations)
        for bone in ka.rotations:
            assert same_array(ka.rotations[bone], kb.rotations[bone]), bone
        assert len(ka.placements) == len(kb.placements)
        for pa, pb in zip(ka.placements, kb.placements, strict=True):
            assert (pa.hand, pa.location) == (pb.hand, pb.location)
            assert np.array_equal(pa.offset, pb.offset)
            assert same_array(pa.palm, pb.palm) and same_array(pa.fingers, pb.fingers)


@settings(max_examples=80, deadline=None)
@given(clips())
def test_write_read_round_trip_is_exact(clip):
    data = format_keyframes(clip)
    back = parse_keyframes(data, "rt.xml")
    assert_same_clip(clip, back)
    assert format_keyframes(back) == data  # and the text is stable


@settings(max_examples=300, deadline=None)
@given(st.floats(min_value=0, max_value=60, allow_nan=False, allow_infinity=False))
def test_times_round_trip_through_milliseconds(t):  # every time the loader accepts (<= 60 s)
    clip = Clip("T", (Keyframe(t, {}),))
    assert parse_keyframes(format_keyframes(clip), "t.xml").keyframes[0].time == t


def test_huge_exponents_are_cheap():
    clip = parse_keyframes(doc('<keyframe time="1e-999999" hold="0.5e-999999999"/>'), "t.xml")
    assert clip.keyframes[0].time == 0.0 and clip.keyframes[0].hold == 0.0
    with pytest.raises(KeyframeError, match="not finite"):
        parse_keyframes(doc('<keyframe time="1e999999"/>'), "t.xml")


def test_milliseconds_are_written_short():
    assert _ms_text(0.4) == "400" and _ms_text(0.1) == "100" and _ms_text(0.0) == "0"
    assert _ms_text(0.1005) == "100.5"


def test_seed_file_round_trips_through_the_writer(tmp_path):
    clip = parse_keyframes(SEED, "UKAZ.xml")
    path = tmp_path / "UKAZ.xml"
    write_keyframes(clip, path)
    assert_same_clip(clip, read_keyframes(path))


def test_angles_are_written_as_quaternions():
    clip = parse_keyframes(doc('<keyframe time="10"><angles boneName="LZapesti" flex="33" spread="-4" twist="12"/></keyframe>'), "A.xml")
    text = format_keyframes(clip).decode()
    assert "<quat boneName=\"LZapesti\"" in text and "angles" not in text
    assert_same_clip(clip, parse_keyframes(text.encode(), "A.xml"))


def test_write_is_atomic_and_keeps_the_mode(tmp_path):
    path = tmp_path / "X.xml"
    path.write_bytes(SEED)
    os.chmod(path, 0o640)
    clip = parse_keyframes(SEED, path)
    write_keyframes(clip, path)
    assert os.stat(path).st_mode & 0o777 == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["X.xml"]
    bad = Clip("X", (Keyframe(0.0, {"Ocas": np.array([1.0, 0, 0, 0])}),))
    with pytest.raises(KeyframeError, match="unknown bone 'Ocas'"):
        write_keyframes(bad, path)
    assert path.read_bytes() == format_keyframes(clip)  # the good file is untouched
    with pytest.raises(KeyframeError, match="time"):
        write_keyframes(Clip("X", (Keyframe(-1.0, {}),)), path)
    with pytest.raises(KeyframeError, match="not written: <quat>: zero quaternion"):
        write_keyframes(Clip("X", (Keyframe(0.0, {"PPaze": np.zeros(4)}),)), path)
    with pytest.raises(KeyframeError, match="not written: confidence='sure'"):
        write_keyframes(Clip("X", (Keyframe(0.0, {}),), metadata={"confidence": "sure"}), path)
    with pytest.raises(KeyframeError, match="shape"):
        write_keyframes(Clip("X", (Keyframe(0.0, {"PPaze": np.zeros(3)}),)), path)
    assert path.read_bytes() == format_keyframes(clip)
    with pytest.raises(SigntransError, match="cannot write"):
        write_keyframes(clip, tmp_path / "no" / "such" / "dir.xml")


def test_finger_bones():
    assert len(finger_bones("P")) == 15 and finger_bones("L")[0] == "LPalecA"
    assert set(finger_bones("P")) <= set(POSE_BONES)


def test_a_direction_with_a_negative_zero_round_trips_bit_for_bit(tmp_path):
    """(0, 1, -0) equals "back" but is not it bit for bit: the writer used to name it, and
    the file read back with +0 (found by the round-trip property test)."""
    from signtrans.lexicon.keyframes import HandPlacement, Keyframe, read_keyframes, write_keyframes

    fingers = np.array([0.0, 1.0, -0.0])
    clip = Clip("HLAVA", (Keyframe(time=0.0, rotations={}, placements=(
        HandPlacement(hand="P", location=None, offset=np.zeros(3), fingers=fingers),)),))
    write_keyframes(clip, tmp_path / "HLAVA.xml")
    back = read_keyframes(tmp_path / "HLAVA.xml").keyframes[0].placements[0].fingers
    assert np.array_equal(np.signbit(back), np.signbit(fingers))
