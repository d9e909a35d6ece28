"""Renderer tests: the camera (pure numpy), and GL renders on small framebuffers checked for
colour, depth, transparency, presets, the GPU-vs-CPU skinning bar and golden images."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from render_fixtures import SKIN_RGB, TOP_RGB, make_character, sample_poses

from signtrans.character.kinematics import joint_positions, pose_transforms
from signtrans.character.skinning import skin_model
from signtrans.errors import OptionError, RenderError
from signtrans.render.camera import PRESETS, Camera, framing_box

GOLDEN = Path(__file__).parent / "golden"


@pytest.fixture(scope="module")
def model():
    return make_character()


def _mesh_points(model) -> np.ndarray:
    return np.concatenate([s.positions for m in model.meshes for s in m.submeshes])


# -- camera (no GL) ----------------------------------------------------------------------------


def test_front_camera_looks_at_the_avatar_from_minus_y(model):
    cam = Camera.preset("front", model)
    assert cam.eye[1] < -1.0
    assert abs(cam.eye[0]) < 1e-12
    px, depth = cam.project(np.array([cam.target]), 640, 360)
    assert np.allclose(px, [[320.0, 180.0]])
    assert depth[0] == pytest.approx(cam.distance)


def test_projection_orientation_left_is_image_right_and_up_is_up(model):
    cam = Camera.preset("front", model)
    t = cam.target
    px, _ = cam.project(np.array([t + [0.1, 0, 0], t + [0, 0, 0.1]]), 640, 360)
    assert px[0, 0] > 320.0  # the avatar's left (+X) on the picture's right, facing us
    assert px[1, 1] < 180.0  # rows count from the top


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_presets_orbit_at_the_same_distance(model, name):
    front = Camera.preset("front", model)
    cam = Camera.preset(name, model)
    assert cam.distance == pytest.approx(front.distance)
    assert np.allclose(cam.target, front.target)
    az, _ = PRESETS[name]
    direction = (cam.eye - cam.target) / cam.distance
    assert direction[0] == pytest.approx(np.sin(np.radians(az)), abs=1e-9)
    assert direction[1] == pytest.approx(-np.cos(np.radians(az)), abs=1e-9)


def test_three_quarter_left_sees_the_left_side_nearer(model):
    joints = joint_positions(model.skeleton, {})
    left, right = model.skeleton.index("LZapesti"), model.skeleton.index("PZapesti")
    for name, nearer in (("three-quarter-left", left), ("three-quarter-right", right),
                         ("left", left), ("side", right)):
        _, depth = Camera.preset(name, model).project(joints, 64, 64)
        other = right if nearer == left else left
        assert depth[nearer] < depth[other], name


def test_signing_framing_shows_head_to_hips_and_elbow_reach(model):
    cam = Camera.preset("front", model, aspect=16 / 9)
    pts = _mesh_points(model)
    px, _ = cam.project(pts, 1280, 720)
    head_top = pts[:, 2].max()
    top_row = px[np.argmax(pts[:, 2]), 1]
    assert 720 * 0.05 < top_row < 720 * 0.15  # the top of the head inside the picture
    box = framing_box(model, "signing")
    # broadcast framing: room for a hand over the head (a raised hand with the shoulder
    # girdle lifted: about 10 cm on this avatar), the bottom at the waist
    assert head_top + 0.05 < box.hi[2] < head_top + 0.12
    assert 0.9 < box.lo[2] < 1.0  # a little below the pelvis joint (hands in front of it)
    # The hips at the bottom edge: the pelvis joint just above the last row.
    hips, _ = cam.project(np.array([[0.0, 0.0, 1.0]]), 1280, 720)
    assert 720 * 0.85 < hips[0, 1] <= 720
    # The elbows' reach (shoulder + upper arm, sideways) fits across.
    reach, _ = cam.project(np.array([[box.lo[0], 0, 1.4], [box.hi[0], 0, 1.4]]), 1280, 720)
    assert reach[0, 0] > 0 and reach[1, 0] < 1280


def test_full_framing_shows_every_vertex_and_face_is_closer(model):
    full = Camera.preset("front", model, framing="full")
    px, _ = full.project(_mesh_points(model), 320, 180)
    assert px[:, 0].min() >= 0 and px[:, 0].max() <= 320
    assert px[:, 1].min() >= 0 and px[:, 1].max() <= 180
    signing = Camera.preset("front", model)
    face = Camera.preset("front", model, framing="face")
    hands = Camera.preset("front", model, framing="hands")
    assert face.distance < hands.distance < signing.distance < full.distance


def test_skeleton_only_framing_estimates_the_head_top(model):
    # Without a mesh the top of the head comes from proportions; it stays within a few cm.
    with_mesh = framing_box(model, "signing")
    bones_only = framing_box(model.skeleton, "signing")
    assert bones_only.hi[2] == pytest.approx(with_mesh.hi[2], abs=0.05)
    assert np.allclose(bones_only.lo[[0, 2]], with_mesh.lo[[0, 2]])


def test_framing_follows_the_model_scale():
    metres = Camera.preset("front", make_character())
    centimetres = Camera.preset("front", make_character(scale=0.01))
    assert np.allclose(metres.eye, centimetres.eye, atol=1e-9)
    assert np.allclose(metres.target, centimetres.target, atol=1e-9)


def test_camera_options_override_the_preset(model):
    cam = Camera.preset("front", model, azimuth=30, elevation=20, distance=3.0, fov=40)
    assert cam.distance == pytest.approx(3.0)
    d = (cam.eye - cam.target) / 3.0
    assert np.degrees(np.arcsin(d[2])) == pytest.approx(20.0)
    assert cam.fov == 40


@pytest.mark.parametrize(
    "kwargs",
    [{"name": "top"}, {"framing": "knees"}, {"distance": -1.0}, {"elevation": 95.0},
     {"fov": 0.0}, {"azimuth": float("nan")}],
)
def test_bad_camera_options_raise_option_error(model, kwargs):
    name = kwargs.pop("name", "front")
    with pytest.raises(OptionError):
        Camera.preset(name, model, **kwargs)


@settings(max_examples=40, deadline=None)
@given(
    st.floats(-180, 180), st.floats(-60, 60), st.floats(0.5, 8.0),
    st.lists(st.floats(-1, 1), min_size=3, max_size=3),
)
def test_project_matches_the_clip_space_matrices(az, el, dist, offset):
    cam = Camera.orbit(np.array([0.0, 0.0, 1.3]), dist, az, el)
    p = cam.target + 0.2 * np.array(offset)
    clip = cam.view_projection(2.0) @ np.append(p, 1.0)
    ndc = clip[:3] / clip[3]
    px, depth = cam.project(p[None], 200, 100)
    assert px[0, 0] == pytest.approx((ndc[0] + 1) * 100, abs=1e-6)
    assert px[0, 1] == pytest.approx((1 - ndc[1]) * 50, abs=1e-6)
    assert depth[0] == pytest.approx(np.dot(p - cam.eye, cam.target - cam.eye) / dist, abs=1e-9)


# -- GL ----------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def gl():
    from signtrans.render.context import create_context

    try:
        ctx = create_context()
    except RenderError as exc:
        pytest.skip(f"no OpenGL context: {exc}")
    ctx.release()


def _renderer(model, w, h, **kw):
    from signtrans.render import Renderer

    return Renderer(model, w, h, **kw)




@pytest.mark.gl
def test_context_failure_names_the_packages(monkeypatch):
    import moderngl

    from signtrans.render import context

    def broken(**_):
        raise Exception("eglGetDisplay failed")

    monkeypatch.setattr(moderngl, "create_context", broken)
    with pytest.raises(RenderError, match="libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1"):
        context.create_context()


@pytest.mark.gl
def test_background_colour_is_exact_and_avatar_is_lit(gl, model):
    rest = pose_transforms(model.skeleton, {})
    with _renderer(model, 64, 36, background="#d9dde3", antialias="none") as r:
        img = r.render(rest)
        assert img.shape == (36, 64, 3) and img.dtype == np.uint8
        assert tuple(img[0, 0]) == (0xD9, 0xDD, 0xE3)
        assert tuple(img[-1, -1]) == (0xD9, 0xDD, 0xE3)
        mask = r.render_mask(rest)
    assert 0.05 < mask.mean() < 0.6
    assert np.all(img[~mask] == (0xD9, 0xDD, 0xE3))


@pytest.mark.gl
def test_material_colours_reach_the_pixels(gl, model):
    rest = pose_transforms(model.skeleton, {})
    with _renderer(model, 128, 128, antialias="none", shadows=False) as r:
        img = r.render(rest).astype(int)
        cam = r.camera
        (head, torso), _ = cam.project(np.array([[0, -0.1, 1.7], [0, -0.11, 1.35]]), 128, 128)
    h = img[int(head[1]), int(head[0])]
    t = img[int(torso[1]), int(torso[0])]
    # Skin: warm (R > G > B) and bright; the top: dark and blue-ish, as their materials.
    assert h[0] > h[1] > h[2] and h.sum() > 3 * 120
    assert t[2] > t[0] and t.sum() < 3 * 110
    assert SKIN_RGB[0] > SKIN_RGB[2] and TOP_RGB[2] > TOP_RGB[0]


@pytest.mark.gl
def test_depth_is_the_distance_to_the_nearest_surface(gl, model):
    rest = pose_transforms(model.skeleton, {})
    with _renderer(model, 96, 96) as r:
        depth = r.render_depth(rest)
        cam = r.camera
        (px,), _ = cam.project(np.array([[0.0, -0.11, 1.35]]), 96, 96)
    assert np.isinf(depth[0, 0])
    # The torso's front face is the plane y = -0.11 and the front camera looks along +Y.
    expected = -0.11 - cam.eye[1]
    assert depth[int(px[1]), int(px[0])] == pytest.approx(expected, abs=2e-3)


@pytest.mark.gl
def test_transparent_background(gl, model):
    rest = pose_transforms(model.skeleton, {})
    with _renderer(model, 64, 64, transparent=True) as r:
        img = r.render(rest)
        mask = r.render_mask(rest)
    assert img.shape == (64, 64, 4)
    assert np.all(img[..., 3][~_dilate(mask, 2)] == 0)
    assert np.all(img[..., 3][_erode(mask, 2)] == 255)
    # Edge pixels carry straight (not premultiplied) colour: no dark fringe.
    edge = (img[..., 3] > 0) & (img[..., 3] < 255)
    if edge.any():
        assert img[..., :3][edge].max() > 20


def _dilate(mask: np.ndarray, r: int) -> np.ndarray:
    out = mask.copy()
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out |= np.roll(np.roll(mask, dy, 0), dx, 1)
    return out


def _erode(mask: np.ndarray, r: int) -> np.ndarray:
    return ~_dilate(~mask, r)


@pytest.mark.gl
@pytest.mark.parametrize("mode", ["fxaa", "msaa"])
def test_antialiasing_softens_silhouettes(gl, model, mode):
    rest = pose_transforms(model.skeleton, {})
    with _renderer(model, 96, 96, antialias="none", shadows=False) as r:
        hard = r.render(rest).astype(int)
    with _renderer(model, 96, 96, antialias=mode, samples=4, shadows=False) as r:
        assert r.antialias == mode
        soft = r.render(rest).astype(int)
    bg = np.array([0xD9, 0xDD, 0xE3])

    def blended(img):
        # Pixels between background and avatar along the silhouette.
        d = np.abs(img - bg).sum(axis=2)
        return np.count_nonzero((d > 30) & (d < 200))

    assert blended(soft) > blended(hard)
    # Anti-aliasing only touches edges: the bulk of the picture is the same.
    assert np.mean(np.abs(soft - hard).sum(axis=2) < 6) > 0.9


@pytest.mark.gl
def test_fxaa_limited_to_the_footprint_equals_the_full_frame_pass(gl, model, monkeypatch):
    """The per-frame footprint (screen tiles bounded from per-bone boxes) must hold every
    pixel the filter changes: limiting the pass to it may not alter the picture."""
    with _renderer(model, 160, 120, antialias="fxaa", camera="three-quarter-right") as r:
        for pose in sample_poses():
            t = pose_transforms(model.skeleton, pose)
            limited = r.render(t)
            assert r._footprint_tiles(True) is not None
            with monkeypatch.context() as m:
                m.setattr(r, "_footprint_tiles", lambda skinned: None)
                full = r.render(t)
            assert np.array_equal(limited, full)


@pytest.mark.gl
def test_shadow_darkens_the_body_under_a_raised_arm(gl, model):
    from signtrans import rotation

    pose = {"PPaze": rotation.from_axis_angle(np.array([1.0, 0, 0]), np.array(-1.3))}
    t = pose_transforms(model.skeleton, pose)
    with _renderer(model, 128, 128, shadows=False, antialias="none") as r:
        lit = r.render(t).astype(int)
    with _renderer(model, 128, 128, shadows=True, antialias="none") as r:
        shadowed = r.render(t).astype(int)
        mask = r.render_mask(t)
    diff = (lit - shadowed).sum(axis=2)
    assert diff.min() >= -3  # a shadow never brightens
    assert np.count_nonzero(diff[mask] > 10) > 20  # something is in the key light's shadow


@pytest.mark.gl
def test_gpu_skinning_matches_cpu_skinning(gl, model):
    """The bar: joints land on avatar pixels and the GPU silhouette matches the CPU-skinned
    mesh (IoU ≥ 0.99 at 512×512) for every test pose."""
    with _renderer(model, 512, 512, camera="three-quarter-left") as r:
        for pose in sample_poses():
            t = pose_transforms(model.skeleton, pose)
            gpu = r.render_mask(t)
            cpu_positions = [p for mesh in skin_model(model, t) for p, _ in mesh]
            cpu = r.render_mask(positions=cpu_positions)
            iou = np.count_nonzero(gpu & cpu) / np.count_nonzero(gpu | cpu)
            assert iou >= 0.99, (pose.keys(), iou)
            joints = joint_positions(model.skeleton, pose)
            px, _ = r.camera.project(joints, 512, 512)
            cols = np.clip(px[:, 0].astype(int), 0, 511)
            rows = np.clip(px[:, 1].astype(int), 0, 511)
            missed = [model.skeleton.names[i] for i in np.flatnonzero(~gpu[rows, cols])]
            assert not missed, (pose.keys(), missed)
        # The comparison can fail: another pose's CPU mesh does not match.
        a, b = (pose_transforms(model.skeleton, p) for p in sample_poses()[:2])
        other = r.render_mask(positions=[p for mesh in skin_model(model, b) for p, _ in mesh])
        gpu = r.render_mask(a)
        assert np.count_nonzero(gpu & other) / np.count_nonzero(gpu | other) < 0.95


@pytest.mark.gl
@pytest.mark.slow
def test_gpu_skinning_matches_cpu_skinning_on_the_bundled_avatar(gl):
    from signtrans.character.anatomy import anatomical_rotation
    from signtrans.character.cal3d import load_model
    from signtrans.paths import default_model_cfg

    try:
        cfg = default_model_cfg()
    except Exception as exc:  # no bundled avatar in this checkout
        pytest.skip(str(exc))
    if not cfg.exists():
        pytest.skip(f"{cfg} not generated yet")
    avatar = load_model(cfg)
    names = set(avatar.skeleton.names)
    poses = [{}]
    for flex, spread, elbow, fingers in ((60, 30, 90, 70), (80, 10, 40, 20), (30, 50, 120, 90)):
        pose = {}
        for side in "LP":
            pose[f"{side}Paze"] = anatomical_rotation(f"{side}Paze", flex, spread)
            pose[f"{side}Predlokti"] = anatomical_rotation(f"{side}Predlokti", elbow, 0, 30)
            for b in names:
                if b[0] == side and b[1:-1] in ("UKazovacek", "Prostrednicek", "Prstenicek",
                                                "Malicek", "Palec"):
                    pose[b] = anatomical_rotation(b, fingers)
        poses.append({k: v for k, v in pose.items() if k in names})
    for camera in ("front", "three-quarter-right"):
        full = Camera.preset(camera, avatar, aspect=1.0, framing="full")
        with _renderer(avatar, 512, 512, camera=full) as r:
            for pose in poses:
                t = pose_transforms(avatar.skeleton, pose)
                gpu = r.render_mask(t)
                cpu = r.render_mask(
                    positions=[p for mesh in skin_model(avatar, t) for p, _ in mesh]
                )
                iou = np.count_nonzero(gpu & cpu) / np.count_nonzero(gpu | cpu)
                assert iou >= 0.99, (camera, sorted(pose), iou)
                px, _ = r.camera.project(joint_positions(avatar.skeleton, pose), 512, 512)
                # A hand raised above the head may leave the picture; judge the joints in it.
                seen = np.all((px >= 0) & (px < 512), axis=1)
                assert seen.mean() > 0.7
                cols = np.clip(px[:, 0].astype(int), 0, 511)
                rows = np.clip(px[:, 1].astype(int), 0, 511)
                missed = [avatar.skeleton.names[i]
                          for i in np.flatnonzero(seen & ~gpu[rows, cols])]
                assert not missed, (camera, missed)


@pytest.mark.gl
def test_render_many_yields_independent_frames(gl, model):
    poses = sample_poses()[:3]
    ts = np.stack([pose_transforms(model.skeleton, p) for p in poses])
    with _renderer(model, 48, 32) as r:
        frames = list(r.render_many(ts))
        singles = [r.render(t) for t in ts]
    assert len(frames) == 3
    for f, s in zip(frames, singles, strict=True):
        assert np.array_equal(f, s)
    assert not np.array_equal(frames[0], frames[1])


@pytest.mark.gl
def test_two_renderers_alive_at_once_each_draw_their_own(gl, model):
    """Each renderer owns a context and makes it current per call, so interleaved use of two
    (a video and a preview, say) never draws with the other's GL objects."""
    rest = pose_transforms(model.skeleton, {})
    with _renderer(model, 32, 32, background="#ff0000") as red, \
            _renderer(model, 32, 32, background="#0000ff") as blue:
        for _ in range(2):
            assert tuple(red.render(rest)[0, 0]) == (255, 0, 0)
            assert tuple(blue.render(rest)[0, 0]) == (0, 0, 255)
            assert red._ctx.error == "GL_NO_ERROR" and blue._ctx.error == "GL_NO_ERROR"


@pytest.mark.gl
def test_release_is_idempotent_and_final(gl, model):
    r = _renderer(model, 16, 16)
    r.release()
    r.release()
    with pytest.raises(RenderError, match="released"):
        r.render(pose_transforms(model.skeleton, {}))


@pytest.mark.gl
def test_bad_inputs(gl, model):
    with _renderer(model, 16, 16) as r:
        with pytest.raises(RenderError, match="shape"):
            r.render(np.zeros((3, 3, 4)))
    with pytest.raises(OptionError):
        _renderer(model, 16, 16, background="#12345")
    with pytest.raises(OptionError):
        _renderer(model, 16, 16, antialias="ssaa")
    with pytest.raises(OptionError):
        _renderer(model, 0, 16)


# -- golden images -----------------------------------------------------------------------------

_GOLDEN_CASES = {
    "front_rest": dict(camera="front", pose=0),
    "three_quarter_left_pose": dict(camera="three-quarter-left", pose=1),
    "side_transparent": dict(camera="side", pose=2, transparent=True),
}


@pytest.mark.gl
@pytest.mark.parametrize("name", sorted(_GOLDEN_CASES))
def test_golden(gl, model, name):
    import OpenImageIO as oiio

    case = dict(_GOLDEN_CASES[name])
    pose = sample_poses()[case.pop("pose")]
    with _renderer(model, 96, 64, **case) as r:
        img = r.render(pose_transforms(model.skeleton, pose))
    path = GOLDEN / f"{name}.png"
    if os.environ.get("SIGNTRANS_REGEN_GOLDEN") == "1":
        from signtrans.output import write_still

        GOLDEN.mkdir(exist_ok=True)
        write_still(img, path)
    if not path.exists():
        pytest.fail(f"{path} is missing; run `make golden`")
    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)  # compare the stored, straight alpha
    ref = oiio.ImageInput.open(str(path), config)
    want = ref.read_image("uint8")
    ref.close()
    assert want.shape == img.shape
    diff = np.abs(want.astype(int) - img.astype(int)).max(axis=2)
    # Drivers differ in the last bit and along edges; the look may not.
    assert np.mean(diff <= 6) >= 0.99, f"{name}: {np.mean(diff > 6):.2%} pixels differ"
    assert diff.max() <= 96, f"{name}: a pixel differs by {diff.max()}"


# -- small pure helpers ------------------------------------------------------------------------


def test_importing_render_and_output_loads_no_heavy_library():
    import subprocess
    import sys

    code = (
        "import sys, signtrans.render, signtrans.output, signtrans.render.camera\n"
        "heavy = [m for m in ('moderngl', 'av', 'OpenImageIO') if m in sys.modules]\n"
        "assert not heavy, heavy\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, cwd=Path(__file__).parents[1])


@settings(max_examples=200, deadline=None)
@given(st.one_of(st.text(max_size=12), st.lists(st.floats(allow_nan=True), max_size=4)))
def test_parse_background_accepts_colours_or_raises_option_error(value):
    from signtrans.render.renderer import parse_background

    try:
        rgb = parse_background(value)
    except OptionError:
        return
    assert len(rgb) == 3 and all(0.0 <= c <= 1.0 for c in rgb)


@given(st.integers(0, 255), st.integers(0, 255), st.integers(0, 255))
def test_parse_background_hex_round_trip(r, g, b):
    from signtrans.render.renderer import parse_background

    rgb = parse_background(f"#{r:02x}{g:02X}{b:02x}")
    assert [round(c * 255) for c in rgb] == [r, g, b]
