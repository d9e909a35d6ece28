"""The timeline as a Cal3D animation: the same skinned vertices as the timeline at frame times."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from motion_support import (
    clip,
    flex,
    keyframe,
    pause,
    place,
    sign,
    synthetic_skeleton,
    synthetic_submesh,
)

from signtrans.character.cal3d import read_animation
from signtrans.character.kinematics import (
    absolute_transforms,
    pose_transforms,
    sample_animation,
    skinning_transforms,
)
from signtrans.character.skinning import skin
from signtrans.errors import ModelError
from signtrans.motion import Timeline, export_xaf

ANNA = Path(__file__).resolve().parents[1] / "models" / "anna" / "anna.cfg"


def _items():
    wave = clip("MAVAT", keyframe(0, placements=[place("P", [-0.2, -0.3, 1.3], palm=(0, -1, 0))]),
                keyframe(200, PZapesti=flex("PZapesti", 30, 10)),
                keyframe(200, PZapesti=flex("PZapesti", -30, -10), Hlava=flex("Hlava", 10)),
                keyframe(300, 100, PUKazovacekA=flex("PUKazovacekA", 80),
                         PUKazovacekB=flex("PUKazovacekB", 90)))
    return [(sign("MAVAT", "mávat"), [wave]), (pause(","), []),
            (sign("B", "b"), [clip("B", keyframe(0, Zada=flex("Zada", 15),
                                                 LPaze=flex("LPaze", 40, 20)))])]


def _check(skeleton, submesh, timeline, path, fps=25):
    animation = export_xaf(timeline, skeleton, path, fps=fps)
    back = read_animation(path)
    assert back.duration == pytest.approx(timeline.duration, abs=1e-6)
    assert len(back.tracks) == len(animation.tracks)
    frames = np.linspace(0, timeline.frame_count(fps) - 1, 10).round().astype(int)
    times = frames / fps
    rel_t, rel_q = sample_animation(back, skeleton, times)
    cal3d = skinning_transforms(skeleton, *absolute_transforms(skeleton, rel_t, rel_q))
    ours = pose_transforms(skeleton, timeline.poses_at(times))
    worst = 0.0
    for i in range(len(times)):
        a, _ = skin(submesh, cal3d[i])
        b, _ = skin(submesh, ours[i])
        worst = max(worst, np.abs(a - b).max())
    assert worst < 1e-4
    return worst


def test_export_reproduces_the_timeline_synthetic(tmp_path):
    sk = synthetic_skeleton()
    tl = Timeline.build(_items(), sk)
    _check(sk, synthetic_submesh(sk), tl, tmp_path / "mavat.xaf")
    # bones that never move get no track; the root always has one
    anim = read_animation(tmp_path / "mavat.xaf")
    moved = {sk.names[t.bone] for t in anim.tracks}
    assert {"Panev", "PZapesti", "Hlava", "LPaze"} <= moved
    assert "PMalicekC" not in moved


def test_export_reproduces_the_timeline_on_anna(tmp_path):
    if not ANNA.exists():
        pytest.skip("the bundled avatar models/anna is not there")
    from signtrans.character.cal3d import load_model
    from signtrans.character.sites import load_sites

    model = load_model(ANNA)
    tl = Timeline.build(_items(), model.skeleton, sites=load_sites(model), left_handed=True)
    sub = max((s for m in model.meshes for s in m.submeshes), key=lambda s: len(s.positions))
    _check(model.skeleton, sub, tl, tmp_path / "anna.xaf", fps=30)


def test_export_refuses_another_skeleton(tmp_path):
    sk = synthetic_skeleton()
    tl = Timeline.build(_items(), sk)
    from signtrans.character.model import Skeleton

    other = Skeleton(sk.names[:-1], sk.parents[:-1], sk.children[:-1], sk.translation[:-1],
                     sk.rotation[:-1], sk.inv_bind_translation[:-1], sk.inv_bind_rotation[:-1])
    with pytest.raises(ModelError):
        export_xaf(tl, other, tmp_path / "x.xaf")
