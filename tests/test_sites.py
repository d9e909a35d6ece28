"""Named body sites: the file format, the bundled avatar's sites, and their positions."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signtrans.character.anatomy import anatomical_rotation
from signtrans.character.sites import (
    SITE_NAMES,
    BodySite,
    format_sites,
    load_sites,
    read_sites,
    site_palm,
    site_position,
)
from signtrans.errors import ModelError
from signtrans.paths import default_model_cfg

MIRROR = np.array([-1.0, 1.0, 1.0])


@cache
def model():
    from signtrans.character.cal3d import load_model

    return load_model(default_model_cfg())


@cache
def sites():
    return load_sites(model())


def pos(name, side="P", pose=None):
    return site_position(sites()[name], side, model().skeleton, pose)


def test_bundled_avatar_has_every_site():
    assert set(sites()) == set(SITE_NAMES)
    assert load_sites(default_model_cfg()).keys() == sites().keys()


def test_face_sites_lie_in_front_of_the_face_in_order():
    z = {n: pos(n)[2] for n in ("forehead", "eyes", "nose", "mouth", "chin")}
    assert z["forehead"] > z["eyes"] > z["nose"] > z["mouth"] > z["chin"]
    for n in ("forehead", "eyes", "nose", "mouth", "chin"):
        p = pos(n)
        assert p[0] == pytest.approx(0.0, abs=1e-9)
        assert -0.14 < p[1] < -0.06  # on the front of the face
        assert np.allclose(pos(n, "L"), p, atol=1e-12)  # midline: the same for both hands
    assert 1.55 < z["eyes"] < 1.61


def test_trunk_sites():
    assert pos("neck")[2] > pos("chest")[2] > pos("stomach")[2]
    assert pos("chest")[1] < -0.1


def test_sided_sites_take_the_hands_side_and_mirror():
    for n in ("cheek", "ear", "shoulder", "neutral", "fingerspelling"):
        p, q = pos(n, "P"), pos(n, "L")
        assert p[0] < 0.0 < q[0], n  # the right hand's site is on the avatar's right (−x)
        assert np.allclose(q, MIRROR * p, atol=1e-9), n
    assert np.allclose(pos("shoulder-other", "P"), pos("shoulder", "L"), atol=1e-12)
    assert np.allclose(pos("shoulder-other", "L"), pos("shoulder", "P"), atol=1e-12)


def test_fingerspelling_is_beside_the_dominant_shoulder_at_chin_height():
    sk = model().skeleton
    shoulder = {n: p for n, p in zip(sk.names, _joints(), strict=True)}["PPaze"]
    f = pos("fingerspelling", "P")
    assert f[0] <= shoulder[0] + 0.02  # out beside the right shoulder
    assert f[1] < -0.25  # in front of the body
    assert abs(f[2] - pos("chin")[2]) < 0.05
    palm = site_palm(sites()["fingerspelling"], "P")
    assert np.allclose(palm, [0.0, -1.0, 0.0])  # toward the viewer
    assert site_palm(sites()["chin"], "P") is None


def _joints():
    from signtrans.character.kinematics import joint_positions

    return joint_positions(model().skeleton, {})


def test_sites_follow_the_pose():
    """A site moves with its bone: the chin with the jaw, the nose when the head turns."""
    nose0 = pos("nose")
    turned = pos("nose", pose={"Hlava": anatomical_rotation("Hlava", twist=30)})
    assert turned[0] > nose0[0] + 0.02  # the face turns to the avatar's left
    chin0 = pos("chin")
    opened = pos("chin", pose={"Celist": anatomical_rotation("Celist", flex=15)})
    assert opened[2] < chin0[2] - 0.01
    shrug = pos("shoulder", "L", pose={"LRameno": anatomical_rotation("LRameno", spread=15)})
    assert shrug[2] > pos("shoulder", "L")[2] + 0.02
    with pytest.raises(ValueError):
        pos("nose", "X")


def test_round_trip_through_the_text_format(tmp_path):
    (tmp_path / "sites.txt").write_text(format_sites(sites(), header="test"), encoding="utf-8")
    again = read_sites(tmp_path / "sites.txt")
    for n, s in sites().items():
        t = again[n]
        assert (t.side, t.bone) == (s.side, s.bone)
        assert np.allclose(t.offset, s.offset)
        assert (t.palm is None) == (s.palm is None)


def _file(tmp_path, body):
    lines = [f"{n} mid Hlava 0 0 0" for n in SITE_NAMES if n not in body]
    p = tmp_path / "sites.txt"
    p.write_text(body + "\n" + "\n".join(lines) + "\n", encoding="utf-8")
    return p


@pytest.mark.parametrize("line, message", [
    ("chin mid Hlava 0 0", "expected: name side bone"),
    ("chin mid Hlava 0 0 x", "expected 3 numbers"),
    ("chin mid Hlava 0 0 nan", "finite"),
    ("chin left Hlava 0 0 0", "side must be"),
    ("chin mid PRameno 0 0 0", "midline site needs a midline bone"),
    ("cheek same LRameno 0 0 0", "right-side bone"),
    ("chin mid Hlava 0 0 0 palm=0,0,0", "must not be zero"),
    ("palm=0,0,0", "must not be zero"),
    ("palm=1,0", "expected 3"),
])
def test_bad_lines_name_the_file_and_line(tmp_path, line, message):
    p = _file(tmp_path, line)
    with pytest.raises(ModelError, match=message) as e:
        read_sites(p)
    assert f"{p}:1:" in str(e.value)


def test_missing_and_duplicate_sites(tmp_path):
    p = tmp_path / "sites.txt"
    p.write_text("chin mid Hlava 0 0 0\n", encoding="utf-8")
    with pytest.raises(ModelError, match="missing sites: forehead"):
        read_sites(p)
    p = _file(tmp_path, "chin mid Hlava 0 0 0\nchin mid Hlava 0 0 0")
    with pytest.raises(ModelError, match=":2: chin: site defined twice"):
        read_sites(p)
    with pytest.raises(ModelError, match="not found"):
        read_sites(tmp_path / "none.txt")


def test_unknown_bone_is_refused_for_a_loaded_model(tmp_path):
    import shutil

    from signtrans.character.cal3d import load_model

    folder = tmp_path / "anna"
    shutil.copytree(default_model_cfg().parent, folder)
    text = (folder / "sites.txt").read_text().replace("Celist", "Brada")
    (folder / "sites.txt").write_text(text)
    with pytest.raises(ModelError, match="'Brada' is not in the skeleton"):
        load_sites(load_model(folder / "anna.cfg"))


def test_a_model_built_in_memory_has_no_sites_file():
    from signtrans.character.model import CoreModel

    with pytest.raises(ModelError, match="no sites file"):
        load_sites(CoreModel(name="x", skeleton=model().skeleton))


@settings(max_examples=60, deadline=None)
@given(st.text(max_size=200))
def test_random_text_gives_sites_or_a_model_error(tmp_path_factory, text):
    p = tmp_path_factory.mktemp("s") / "sites.txt"
    p.write_text(text, encoding="utf-8")
    try:
        out = read_sites(p)
    except ModelError as e:
        assert str(e).startswith(str(p))
    else:
        assert all(isinstance(s, BodySite) for s in out.values())
