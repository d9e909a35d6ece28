"""The default camera framed for the signing it shows (issue 15 item 6).

Fast tests on the synthetic character of ``render_fixtures`` (a fit to a point cloud, the
reach of a few poses) and on the bundled avatar for one short sentence; the 50 PUD sentences
in the slow suite. Figures: ``benchmarks/bench_framing.py``.
"""

from __future__ import annotations

import numpy as np
import pytest
from framing_support import SENTENCES, framing, hand_parts, pud_sentences
from render_fixtures import make_character, sample_poses

from signtrans import rotation
from signtrans.render.camera import Camera

W, H = 1280, 720


@pytest.fixture(scope="module")
def model():
    return make_character()


def _reach_of(points, name="front", aspect=16 / 9, **angles):
    from signtrans.render.camera import SigningReach, frame_edges

    edges = frame_edges(name, aspect=aspect, **angles)
    return SigningReach(points.min(axis=0), points.max(axis=0), edges,
                        (points @ edges.T).max(axis=0))


def _cloud(seed=3):
    """Hands' points in front of and around the synthetic character, one far up and out."""
    rng = np.random.default_rng(seed)
    pts = rng.uniform([-0.45, -0.55, 0.9], [0.35, -0.05, 1.6], size=(400, 3))
    return np.vstack([pts, [[-0.5, -0.6, 1.75], [0.2, -0.5, 0.85]]])


@pytest.mark.parametrize("name,aspect,angles", [
    ("front", 16 / 9, {}),
    ("front", 9 / 16, {}),
    ("three-quarter-left", 16 / 9, {}),
    ("side", 4 / 3, {}),
    ("front", 16 / 9, {"elevation": 20.0, "azimuth": 10.0}),
])
def test_a_fitted_camera_shows_every_point_of_the_reach_and_wastes_no_room(
        model, name, aspect, angles):
    from signtrans.render.camera import _FIT_MARGIN

    pts = _cloud()
    w, h = (W, int(W / aspect)) if aspect >= 1 else (int(H * aspect), H)
    cam = Camera.preset(name, model, aspect=w / h, hand_reach=_reach_of(pts, name, w / h,
                                                                          **angles), **angles)
    px, depth = cam.project(pts, w, h)
    assert (depth > cam.near).all()
    gap = np.stack([px[:, 0], w - px[:, 0], px[:, 1], h - px[:, 1]], axis=1).min(axis=0)
    margins = np.array([w, w, h, h]) / 2 * _FIT_MARGIN
    # inside the margin on every side, and tight on two opposite ones (the binding axis)
    assert (gap >= margins - 0.01).all(), gap
    tight = np.isclose(gap, margins, atol=0.5)
    assert (tight[0] and tight[1]) or (tight[2] and tight[3]), (gap, margins)


def test_a_reach_known_only_as_a_box_is_shown_whole(model):
    """A ``(lo, hi)`` reach (or one measured for another camera) is held by its corners: a
    hand raised high half a metre in front of the body came out of the top of the frame
    when the box kept the body's depth."""
    lo, hi = np.array([-0.45, -0.6, 0.9]), np.array([0.35, 0.0, 1.75])
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])
    cam = Camera.preset("front", model, aspect=16 / 9, hand_reach=(lo, hi))
    px, _ = cam.project(corners, W, H)
    assert (px >= 0).all() and (px[:, 0] <= W).all() and (px[:, 1] <= H).all(), px
    # measured for another camera's edges: the same
    cam = Camera.preset("front", model, aspect=16 / 9, hand_reach=_reach_of(corners, "side"))
    px, _ = cam.project(corners, W, H)
    assert (px >= 0).all() and (px[:, 0] <= W).all() and (px[:, 1] <= H).all(), px


def test_the_fit_centres_the_body_where_the_reach_leaves_room(model):
    pts = _cloud() + [-0.1, 0.0, 0.0]  # the hands mostly to the avatar's right
    cam = Camera.preset("front", model, aspect=16 / 9, hand_reach=_reach_of(pts))
    spine = np.array([[0.0, 0.0, 1.2]])
    px, _ = cam.project(spine, W, H)
    assert abs(px[0, 0] - W / 2) < 1.0  # 16:9: the width has room, the body stays centred


def _poses(model):
    """The synthetic sample poses as ``(n, n_bones, 4)`` keyframe-relative rotations."""
    sk = model.skeleton
    out = []
    for pose in sample_poses():
        q = rotation.identity((len(sk),))
        for name, rot in pose.items():
            q[sk.index(name)] = rot
        out.append(q)
    return np.asarray(out)


def test_hand_reach_is_where_the_skinned_hands_go(model):
    from signtrans.character.kinematics import pose_transforms
    from signtrans.character.skinning import skin
    from signtrans.render.camera import frame_edges, hand_reach

    poses = _poses(model)
    edges = frame_edges(aspect=16 / 9)
    reach = hand_reach(model, iter([poses[:2], poses[2:]]), edges=edges)  # chunks alike
    whole = hand_reach(model, poses, edges=edges)
    assert np.allclose(reach.support, whole.support) and np.allclose(reach.lo, whole.lo)
    hands = np.concatenate([skin(p, pose_transforms(model.skeleton, poses))[0].reshape(-1, 3)
                            for p in hand_parts(model)])
    assert (hands >= reach.lo - 1e-9).all() and (hands <= reach.hi + 1e-9).all()
    assert ((hands @ edges.T).max(axis=0) <= reach.support + 1e-9).all()
    lo, hi = reach  # unpacks as the corners
    assert lo is reach.lo and hi is reach.hi


# -- the bundled avatar --------------------------------------------------------------------------
@pytest.fixture(scope="module")
def pipe():
    from signtrans.pipeline import Pipeline

    with Pipeline() as p:
        yield p


@pytest.fixture(scope="module")
def jedu(pipe):
    return pipe.timeline(pipe.plan(SENTENCES[1]))


def test_the_default_camera_fits_this_signing(pipe, jedu):
    from signtrans.pipeline import RenderSettings

    settings = RenderSettings(width=640, height=360)
    cam = pipe.camera(settings, jedu)
    generic = pipe.camera(settings)
    f = framing(jedu, pipe.model, cam, 640, 360, fill_fps=2.0)
    g = framing(jedu, pipe.model, generic, 640, 360, fill_fps=2.0)
    assert f.out == 0 and f.clearance > 0.0, f
    # larger than the framing for any signing (0.43 of the width before, 0.52 after)
    assert f.fill_width > g.fill_width + 0.05, (f, g)
    assert cam.distance < 0.8 * generic.distance


def test_other_framings_and_an_explicit_distance_are_not_fitted(pipe, jedu):
    from signtrans.pipeline import RenderSettings

    for settings in (RenderSettings(framing="face"), RenderSettings(distance=2.5),
                     RenderSettings(framing="full", camera="side")):
        a, b = pipe.camera(settings, jedu), pipe.camera(settings)
        assert np.allclose(a.eye, b.eye) and np.allclose(a.target, b.target)


@pytest.mark.gl
def test_a_render_uses_the_camera_fitted_to_its_timeline(pipe, jedu, tmp_path):
    from signtrans.errors import RenderError
    from signtrans.pipeline import RenderSettings

    settings = RenderSettings(width=64, height=36, samples=0, shadows=False, fps=5)
    try:
        pipe.render_still(jedu, 0.5, tmp_path / "x.png", settings)
    except RenderError as exc:
        pytest.skip(f"no OpenGL context: {exc}")
    used = pipe._renderer.camera
    fitted = pipe.camera(settings, jedu)
    assert np.allclose(used.eye, fitted.eye) and np.allclose(used.target, fitted.target)
    ahoj = pipe.timeline(pipe.plan("Ahoj"))  # the same renderer, a new clip: a new fit
    pipe.render_timeline(ahoj, tmp_path / "a.gif", settings)
    assert np.allclose(pipe._renderer.camera.eye, pipe.camera(settings, ahoj).eye)
    assert not np.allclose(pipe._renderer.camera.eye, used.eye)


@pytest.mark.slow
def test_no_hand_vertex_leaves_the_default_16_9_frame_in_fifty_pud_sentences(pipe):
    from signtrans.pipeline import RenderSettings

    settings = RenderSettings(width=W, height=H)
    failed = []
    for text in pud_sentences(50) + list(SENTENCES):
        tl = pipe.timeline(pipe.plan(text))
        f = framing(tl, pipe.model, pipe.camera(settings, tl), W, H, fill_fps=0.5)
        if f.out:
            failed.append((text, f))
    assert not failed, failed



class _Poses:
    """A timeline's two methods that framing uses, over the synthetic sample poses."""

    def __init__(self, poses):
        self.poses = poses

    def frame_times(self, fps):
        return np.arange(len(self.poses)) / fps

    def poses_at(self, times):
        return self.poses[np.rint(np.asarray(times) * 25.0).astype(int)]


def test_an_avatar_without_arm_vertices_gets_the_preset(model):
    """A skeleton with the canonical bones but a mesh all on the pelvis (no vertex on the
    arms or head) cannot be fitted: the preset as it is, not an error."""
    import dataclasses

    timeline = _Poses(_poses(model))
    pelvis = model.skeleton.index("Panev")
    bare = dataclasses.replace(model, meshes=tuple(
        dataclasses.replace(m, submeshes=tuple(
            dataclasses.replace(s, influence_bones=np.where(
                np.asarray(s.influence_bones) >= 0, pelvis, -1)) for s in m.submeshes))
        for m in model.meshes))
    a = Camera.for_timeline("front", bare, timeline, 25.0)
    b = Camera.preset("front", bare)
    assert np.allclose(a.eye, b.eye) and np.allclose(a.target, b.target)
    fitted = Camera.for_timeline("front", model, timeline, 25.0)
    assert not np.allclose(fitted.eye, Camera.preset("front", model).eye)
