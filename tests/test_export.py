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
from signtrans.motion import Timeline, TransitionPolicy, export_xaf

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
    # from and to the hanging rest pose, so that some bones stay at rest all along
    tl = Timeline.build(_items(), sk, policy=TransitionPolicy(ready_pose=False))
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


# ------------------------------------------------------------------ between keys: the skin bar

def _skin_gap(timeline, skeleton, submeshes, animation, times):
    """Largest distance (m) between a skinned vertex as Cal3D interpolates ``animation`` and
    the same vertex of the timeline, over ``times`` (every vertex, the real skinning)."""
    rel_t, rel_q = sample_animation(animation, skeleton, times)
    cal3d = skinning_transforms(skeleton, *absolute_transforms(skeleton, rel_t, rel_q))
    ours = pose_transforms(skeleton, timeline.poses_at(times))
    worst = 0.0
    for i in range(len(times)):
        for sub in submeshes:
            a, _ = skin(sub, cal3d[i])
            b, _ = skin(sub, ours[i])
            worst = max(worst, float(np.linalg.norm(a - b, axis=1).max()))
    return worst


def _between_keys(animation, per_interval=7):
    """Times strictly inside every interval between the animation's keys."""
    keys = animation.tracks[0].times
    f = np.arange(1, per_interval + 1) / (per_interval + 1)
    return (keys[:-1, None] + np.diff(keys)[:, None] * f[None, :]).ravel()


def test_keys_are_added_until_the_skin_is_within_2_mm_between_them():
    from signtrans.character.model import CoreModel, Mesh
    from signtrans.motion.export import SKIN_TOLERANCE, timeline_animation

    sk = synthetic_skeleton()
    sub = synthetic_submesh(sk)
    tl = Timeline.build(_items(), sk)
    model = CoreModel("synthetic", sk, meshes=(Mesh("m", (sub,)),))
    frames_only = timeline_animation(tl, sk, 10, model=model, tolerance=1e9)
    adaptive = timeline_animation(tl, sk, 10, model=model)
    # at 10 fps the chords of the frame keys alone miss the skin by far more than the bar,
    # so the check below can fail
    assert _skin_gap(tl, sk, [sub], frames_only, _between_keys(frames_only)) > 3 * SKIN_TOLERANCE
    assert _skin_gap(tl, sk, [sub], adaptive, _between_keys(adaptive)) < SKIN_TOLERANCE
    # every frame time is still a key, so a player sampling at frames is exact
    keys = adaptive.tracks[0].times
    assert np.all(np.isin(tl.frame_times(10), keys))
    assert len(keys) > len(frames_only.tracks[0].times)


_CAL3D_PLAY = r"""
// Load a model and a .xaf with the Cal3D library; for each time on stdin evaluate every track
// (CalCoreTrack::getState, what the mixer does for one animation at full weight) and print
// every skinned vertex.
#include <cal3d/cal3d.h>
#include <cal3d/coretrack.h>
#include <cstdio>
#include <iostream>
#include <list>
#include <string>
#include <vector>
int main(int argc, char** argv) {
  std::string dir = argv[1];
  CalCoreModel core("m");
  if (!core.loadCoreSkeleton(dir + "/" + argv[2])) { CalError::printLastError(); return 1; }
  int mesh = core.loadCoreMesh(dir + "/" + argv[3]);
  int anim = core.loadCoreAnimation(argv[4]);
  if (mesh < 0 || anim < 0) { CalError::printLastError(); return 2; }
  CalModel model(&core);
  model.attachMesh(mesh);
  CalSkeleton* sk = model.getSkeleton();
  std::list<CalCoreTrack*>& tracks = core.getCoreAnimation(anim)->getListCoreTrack();
  float t;
  while (std::cin >> t) {
    sk->clearState();
    for (CalCoreTrack* track : tracks) {
      CalVector tr; CalQuaternion q;
      track->getState(t, tr, q);
      sk->getBone(track->getCoreBoneId())->blendState(1.0f, tr, q);
    }
    for (size_t i = 0; i < sk->getVectorBone().size(); ++i) sk->getBone(i)->lockState();
    sk->calculateState();
    model.getPhysique()->update();
    CalRenderer* r = model.getRenderer();
    r->beginRendering();
    for (int s = 0; s < r->getSubmeshCount(0); ++s) {
      r->selectMeshSubmesh(0, s);
      int v = r->getVertexCount();
      std::vector<float> pos(3 * v);
      r->getVertices(&pos[0]);
      for (int i = 0; i < v; ++i) printf("%.7g %.7g %.7g\n", pos[3*i], pos[3*i+1], pos[3*i+2]);
    }
    r->endRendering();
  }
  return 0;
}
"""


@pytest.mark.slow
def test_the_cal3d_library_plays_the_export_within_2_mm_of_the_timeline(tmp_path):
    """The reference library, sampling the exported "Jedu do Jihlavy" between its keys (where
    25 fps keys alone were 15–17 mm off), puts every vertex within 2 mm of the timeline's."""
    import shutil
    import subprocess

    if shutil.which("g++") is None or not Path("/usr/include/cal3d/cal3d.h").exists():
        pytest.skip("needs g++ and the Cal3D library headers (Debian: libcal3d12-dev)")
    from signtrans.motion.export import SKIN_TOLERANCE
    from signtrans.pipeline import Pipeline

    src, exe = tmp_path / "play.cpp", tmp_path / "play"
    src.write_text(_CAL3D_PLAY)
    subprocess.run(["g++", "-O1", str(src), "-o", str(exe), "-lcal3d"], check=True,
                   capture_output=True)
    with Pipeline() as pipe:
        tl = pipe.timeline(pipe.plan("Jedu do Jihlavy"))
        model = pipe.model
    animation = export_xaf(tl, model.skeleton, tmp_path / "jedu.xaf", model=model)
    times = _between_keys(animation, 3)[::4]  # every fourth, to keep the run short
    run = subprocess.run([str(exe), str(ANNA.parent), "anna.xsf", "anna.xmf",
                          str(tmp_path / "jedu.xaf")],
                         input="\n".join(repr(float(t)) for t in times),
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    theirs = np.array(run.stdout.split(), float).reshape(len(times), -1, 3)
    subs = [s for m in model.meshes for s in m.submeshes]
    ours = pose_transforms(model.skeleton, tl.poses_at(times))
    for i in range(len(times)):
        mine = np.concatenate([skin(s, ours[i])[0] for s in subs])
        assert np.linalg.norm(theirs[i] - mine, axis=1).max() < SKIN_TOLERANCE, times[i]
