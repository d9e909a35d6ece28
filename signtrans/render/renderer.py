"""The offscreen renderer: a skinned Cal3D avatar to RGB(A) frames.

Skinning runs in the vertex shader (bone matrices in a uniform block), lighting is linear with
sRGB output, the key light casts a soft shadow (a depth map filtered by PCF), and edges are
anti-aliased by multisampling. Pictures come back as numpy arrays with the top row first: the
projection is flipped vertically so that OpenGL's bottom-up rows need no copy.

GL objects never leave this module; :meth:`Renderer.release` frees them deterministically.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from functools import cache
from pathlib import Path

import numpy as np

from ..errors import OptionError, RenderError
from .camera import Camera, look_at

__all__ = ["Renderer", "parse_background", "DEFAULT_BACKGROUND", "ANTIALIAS_MODES", "Lighting"]

#: Neutral light grey-blue: skin-coloured hands and a dark top both stand out on it.
DEFAULT_BACKGROUND = "#d9dde3"

#: Anti-aliasing methods the renderer offers.
ANTIALIAS_MODES = ("auto", "msaa", "fxaa", "none")

_SHADERS = Path(__file__).resolve().parent / "shaders"

# Side of the screen tiles that the FXAA pass filters (or skips, where the avatar is not).
_TILE = 32

# Cal3D influences beyond this many per vertex are dropped (the smallest weights first).
_MAX_INFLUENCES = 8


@cache
def _shader_source(name: str) -> str:
    return (_SHADERS / name).read_text(encoding="utf-8")


def _with_defines(source: str, defines: dict[str, int]) -> str:
    first, rest = source.split("\n", 1)  # the #version line must stay first
    lines = "".join(f"#define {k} {v}\n" for k, v in defines.items())
    return f"{first}\n{lines}{rest}"


def parse_background(value) -> tuple[float, float, float]:
    """``(r, g, b)`` floats in 0..1 (sRGB) from ``"#rrggbb"``, ``"#rgb"`` or three floats.

    Raises:
        OptionError: anything else.
    """
    if isinstance(value, str):
        text = value.strip()
        digits = text[1:] if text.startswith("#") else text
        if len(digits) == 3:
            digits = "".join(c * 2 for c in digits)
        if len(digits) != 6 or any(c not in "0123456789abcdefABCDEF" for c in digits):
            raise OptionError(f"background {value!r}: use a colour like '#d9dde3'")
        return tuple(int(digits[i : i + 2], 16) / 255.0 for i in (0, 2, 4))  # type: ignore[return-value]
    try:
        rgb = tuple(float(c) for c in value)
    except (TypeError, ValueError):
        raise OptionError(f"background {value!r}: use '#rrggbb' or three numbers 0..1") from None
    if len(rgb) != 3 or not all(0.0 <= c <= 1.0 for c in rgb):
        raise OptionError(f"background {value!r}: use '#rrggbb' or three numbers 0..1")
    return rgb  # type: ignore[return-value]


def _srgb_to_linear(c: np.ndarray) -> np.ndarray:
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


class Lighting:
    """The three lights, placed relative to the camera so that every view is lit from the front.

    Directions point *toward* the light, in camera terms: ``key`` comes from above the
    camera's left, ``fill`` from its right and a little below. Colours are linear RGB.
    """

    key = (-0.45, 0.55, 0.75)  # (right, up, back toward the camera) components
    key_color = (1.55, 1.5, 1.4)
    fill = (0.7, -0.1, 0.7)
    fill_color = (0.42, 0.45, 0.52)
    sky_color = (0.55, 0.58, 0.65)
    ground_color = (0.30, 0.27, 0.25)

    @staticmethod
    def directions(camera: Camera) -> tuple[np.ndarray, np.ndarray]:
        """World-space unit vectors toward the key and fill lights."""
        view = camera.view_matrix()
        right, up, back = view[0, :3], view[1, :3], view[2, :3]
        out = []
        for r, u, b in (Lighting.key, Lighting.fill):
            d = r * right + u * up + b * back
            out.append(d / np.linalg.norm(d))
        return out[0], out[1]


class _Geometry:
    """The model's submeshes packed into vertex arrays (one draw call for the whole avatar)."""

    def __init__(self, model, n_materials: int) -> None:
        positions, normals, bones, weights, materials, faces = [], [], [], [], [], []
        k_max = 1
        for mesh in model.meshes:
            for sub in mesh.submeshes:
                k_max = max(k_max, int(np.asarray(sub.influence_bones).shape[1]))
        self.influences = 4 if k_max <= 4 else 8
        base = 0
        for mesh in model.meshes:
            for s, sub in enumerate(mesh.submeshes):
                pos = np.asarray(sub.positions, dtype=np.float32).reshape(-1, 3)
                v = len(pos)
                if v == 0:
                    continue  # an empty submesh (Cal3D allows one) has nothing to draw
                f = np.asarray(sub.faces, dtype=np.int64).reshape(-1, 3)
                if f.size and (f.min() < 0 or f.max() >= v):
                    raise RenderError(
                        f"model {model.name!r}: mesh {mesh.name!r} submesh {s} has a face "
                        f"index outside its {v} vertices"
                    )
                # (v, k) as the readers give them; k may be 0 (no vertex has influences), which
                # reshape(v, -1) cannot infer.
                ids = np.asarray(sub.influence_bones, dtype=np.int32).reshape(v, -1) \
                    if np.size(sub.influence_bones) else np.full((v, 1), -1, np.int32)
                w = np.asarray(sub.influence_weights, dtype=np.float32).reshape(v, -1) \
                    if np.size(sub.influence_weights) else np.zeros((v, 1), np.float32)
                if np.any(ids >= len(model.skeleton)):
                    raise RenderError(
                        f"model {model.name!r}: mesh {mesh.name!r} submesh {s} names a bone "
                        f"beyond the skeleton's {len(model.skeleton)}"
                    )
                ids, w = _pack_influences(ids, w, self.influences)
                mat = sub.material if 0 <= sub.material < n_materials else n_materials
                positions.append(pos)
                normals.append(np.asarray(sub.normals, dtype=np.float32).reshape(v, 3))
                bones.append(ids)
                weights.append(w)
                materials.append(np.full(v, mat, dtype=np.int32))
                faces.append((f + base).astype(np.uint32))
                base += v
        if not positions:
            raise RenderError(f"model {model.name!r} has no mesh to render")
        self.positions = np.concatenate(positions)
        self.normals = np.concatenate(normals)
        self.bones = np.concatenate(bones)
        self.weights = np.concatenate(weights)
        self.materials = np.concatenate(materials)
        self.faces = np.ascontiguousarray(np.concatenate(faces))
        self.vertex_counts = [len(p) for p in positions]
        self.winding = self._winding()
        self._bone_boxes(len(model.skeleton))
        self.arm_faces = self._arm_faces(model.skeleton)

    def _arm_faces(self, skeleton) -> np.ndarray:
        """``(f,) bool``: triangles moved mainly by the arm chains (shoulder to fingertips),
        the shadow casters that matter for signing. All True if the skeleton has none."""
        from ..character.bones import ARM_BONES, FINGERS, side_of

        arm = np.array([
            side_of(n) is not None and (n[1:] in ARM_BONES or n[1:].startswith(FINGERS))
            for n in skeleton.names
        ] + [False])  # index -1 (no influence) maps to the extra False
        w = np.where(self.bones >= 0, self.weights, -np.inf)
        dominant = self.bones[np.arange(len(w)), np.argmax(w, axis=1)]
        on_arm = arm[dominant]
        faces = self.faces.reshape(-1, 3)
        casters = on_arm[faces].any(axis=1)
        return casters if casters.any() else np.ones(len(faces), dtype=bool)

    def _winding(self) -> int:
        """+1 when the triangles wind counter-clockwise seen from where their vertex normals
        point (so back faces can be culled), -1 when consistently the other way (the binary
        Cal3D loader may flip it), 0 when mixed: then nothing is culled."""
        p = self.positions.astype(np.float64)
        f = self.faces.astype(np.int64)
        if not len(f):
            return 0
        geometric = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
        stored = self.normals[f].astype(np.float64).sum(axis=1)
        agree = np.einsum("ij,ij->i", geometric, stored)
        decided = agree != 0.0
        share = float(np.mean(agree[decided] > 0.0)) if decided.any() else 0.5
        if share >= 0.995:
            return 1
        if share <= 0.005:
            return -1
        return 0

    def _bone_boxes(self, n_bones: int) -> None:
        """Per-bone bind-space boxes of the vertices each bone moves, so that a frame's screen
        footprint can be bounded from its bone transforms alone (no CPU skinning)."""
        pos = self.positions.astype(np.float64)
        lo = np.full((n_bones, 3), np.inf)
        hi = np.full((n_bones, 3), -np.inf)
        for j in range(self.bones.shape[1]):
            ids = self.bones[:, j]
            use = (ids >= 0) & (self.weights[:, j] > 0)
            np.minimum.at(lo, ids[use], pos[use])
            np.maximum.at(hi, ids[use], pos[use])
        self.box_bones = np.flatnonzero(np.all(np.isfinite(lo), axis=1))
        self.box_lo, self.box_hi = lo[self.box_bones], hi[self.box_bones]
        bare = self.bones[:, 0] < 0
        self.bare_box = (pos[bare].min(axis=0), pos[bare].max(axis=0)) if bare.any() else None
        # A skinned vertex lies in the hull of its bones' moved boxes only if its weights sum
        # to one; Cal3D never normalises, so other models get no footprint bound.
        sums = self.weights.sum(axis=1)
        self.boxes_bound = bool(np.all(np.abs(sums[~bare] - 1.0) < 1e-3))


def _pack_influences(ids: np.ndarray, w: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """``(v, k)`` bones and weights, valid slots first (the shader's "no influence" test), the
    largest weights kept when a vertex has more than ``k``."""
    v = len(ids)
    valid = ids >= 0
    if ids.shape[1] > k:
        order = np.argsort(np.where(valid, -w, np.inf), axis=1, kind="stable")
    else:
        order = np.argsort(~valid, axis=1, kind="stable")
    ids = np.take_along_axis(ids, order, axis=1)[:, :k]
    w = np.take_along_axis(w, order, axis=1)[:, :k]
    out_ids = np.full((v, k), -1, dtype=np.int32)
    out_w = np.zeros((v, k), dtype=np.float32)
    out_ids[:, : ids.shape[1]] = ids
    out_w[:, : w.shape[1]] = np.where(ids >= 0, w, 0.0)
    return out_ids, out_w


class Renderer:
    """Renders one avatar headlessly.

    Args:
        model: the :class:`~signtrans.character.model.CoreModel` to draw.
        width, height: picture size in pixels.
        camera: a :class:`~signtrans.render.camera.Camera`, a preset name (``"front"``,
            ``"three-quarter-left"``, …; framed for this model), or None for ``"front"``.
        samples: anti-aliasing strength: 0 or 1 = off, 2/4/8 = that many samples for MSAA
            (capped at the driver's maximum).
        antialias: ``"auto"`` (default: multisampling on a GPU, FXAA on a software rasteriser
            such as llvmpipe, which shades every sample and would run 3–4× slower), ``"msaa"``,
            ``"fxaa"`` (a post-process pass) or ``"none"``. Ignored when ``samples`` ≤ 1.
        background: ``"#rrggbb"`` or ``(r, g, b)`` floats in 0..1 (sRGB).
        transparent: clear to a transparent background and return RGBA frames (straight,
            not premultiplied, alpha).
        shadows: the key light's soft shadow (the hands on the body).
        shadow_size: side of the square shadow map in texels.
        shadow_casters: ``"arms"`` (default: the arms and hands cast shadows on everything,
            at less than half the geometry of the whole avatar) or ``"all"``.

    Use as a context manager, or call :meth:`release` (idempotent) when done.

    Raises:
        RenderError: no GL context, or a model that cannot be drawn.
        OptionError: a bad size, sample count or background.
    """

    def __init__(
        self,
        model,
        width: int = 1280,
        height: int = 720,
        *,
        camera: Camera | str | None = None,
        samples: int = 4,
        antialias: str = "auto",
        background=DEFAULT_BACKGROUND,
        transparent: bool = False,
        shadows: bool = True,
        shadow_size: int = 1024,
        shadow_casters: str = "arms",
    ) -> None:
        if not (isinstance(width, int | np.integer) and isinstance(height, int | np.integer)):
            raise OptionError(f"picture size {width!r}x{height!r}: must be whole pixels")
        if not (1 <= width <= 16384 and 1 <= height <= 16384):
            raise OptionError(f"picture size {width}x{height}: each side must be 1..16384 pixels")
        if not (isinstance(samples, int | np.integer) and 0 <= samples <= 64):
            raise OptionError(f"anti-aliasing samples {samples!r}: use 0, 2, 4 or 8")
        if antialias not in ANTIALIAS_MODES:
            raise OptionError(
                f"anti-aliasing {antialias!r}: choose one of {', '.join(ANTIALIAS_MODES)}"
            )
        if shadow_casters not in ("arms", "all"):
            raise OptionError(f"shadow casters {shadow_casters!r}: use 'arms' or 'all'")
        self.shadow_casters = shadow_casters
        if not (isinstance(shadow_size, int | np.integer) and 16 <= shadow_size <= 8192):
            raise OptionError(f"shadow map size {shadow_size!r}: use 16..8192 texels")
        self.model = model
        self.width, self.height = int(width), int(height)
        self.background = parse_background(background)
        self.transparent = bool(transparent)
        self.shadows = bool(shadows)
        self.components = 4 if self.transparent else 3
        self._n_bones = len(model.skeleton)
        self._ctx = None
        self._objects: list = []
        self._static: dict = {}
        self._transforms: np.ndarray | None = None
        from .context import create_context

        self._ctx = create_context()
        try:
            with self._ctx:
                self.antialias = self._choose_antialias(antialias, int(samples))
                self.samples = (
                    min(int(samples), int(self._ctx.max_samples))
                    if self.antialias == "msaa" else 0
                )
                self._build(model, int(shadow_size))
            self.camera = camera  # type: ignore[assignment]  # the setter resolves presets
        except BaseException:
            self.release()
            raise

    # -- setup ------------------------------------------------------------------------------
    def _choose_antialias(self, mode: str, samples: int) -> str:
        if samples <= 1 or mode == "none":
            return "none"
        if mode != "auto":
            return mode
        renderer = str(self._ctx.info.get("GL_RENDERER", "")).lower()
        software = any(name in renderer for name in ("llvmpipe", "softpipe", "swrast", "swiftshader"))
        return "fxaa" if software else "msaa"

    def _keep(self, obj):
        self._objects.append(obj)
        return obj

    def _build(self, model, shadow_size: int) -> None:
        ctx = self._ctx
        n_mat = len(model.materials)
        geo = _Geometry(model, n_mat)
        self._geometry = geo
        bone_bytes = max(self._n_bones, 1) * 48
        limit = int(ctx.info.get("GL_MAX_UNIFORM_BLOCK_SIZE", 16384))
        if bone_bytes > limit:
            raise RenderError(
                f"model {model.name!r} has {self._n_bones} bones; this GL driver's uniform "
                f"blocks hold at most {limit // 48}"
            )
        defines = {
            "MAX_BONES": max(self._n_bones, 1),
            "INFLUENCES": geo.influences,
            "MAX_MATERIALS": n_mat + 1,
            "SHADOWS": int(self.shadows),
        }
        vert = _with_defines(_shader_source("skin.vert"), {**defines, "SKINNING": 0})
        try:
            self._skin = self._keep(ctx.program(
                vertex_shader=_with_defines(_shader_source("skin.vert"), {**defines, "SKINNING": 1}),
                varyings=["tf_position", "tf_normal"],
            ))
            self._shade = self._keep(ctx.program(
                vertex_shader=vert,
                fragment_shader=_with_defines(_shader_source("shade.frag"), defines),
            ))
            self._flat = self._keep(ctx.program(
                vertex_shader=vert, fragment_shader=_shader_source("depth.frag")
            ))
            if self.antialias == "fxaa":
                self._fxaa = self._keep(ctx.program(
                    vertex_shader=_shader_source("fullscreen.vert"),
                    fragment_shader=_shader_source("fxaa.frag"),
                ))
                self._fxaa_tiles = self._keep(ctx.program(
                    vertex_shader=_shader_source("tiles.vert"),
                    fragment_shader=_shader_source("fxaa.frag"),
                ))
        except Exception as exc:
            raise RenderError(f"the GL driver rejected the shaders: {exc}") from None

        self._bones_ubo = self._keep(ctx.buffer(reserve=bone_bytes))
        self._bones_ubo.bind_to_uniform_block(0)
        self._skin["Bones"].binding = 0
        self._upload_materials(model, n_mat)
        _set(self._shade, "u_shadow_receive", tuple(_shadow_receive(model.skeleton)))

        self._vbo_pos = self._keep(ctx.buffer(geo.positions.tobytes()))
        self._vbo_nrm = self._keep(ctx.buffer(geo.normals.tobytes()))
        self._vbo_rest = self._keep(ctx.buffer(_interleave_influences(geo)))
        self._ibo = self._keep(ctx.buffer(geo.faces.tobytes()))
        rest_format, rest_names = _influence_layout(geo.influences)
        self._n_vertices = len(geo.positions)
        # Skinned once per frame into this buffer; both the shadow and the colour pass read it.
        self._posed = self._keep(ctx.buffer(reserve=self._n_vertices * 24))
        self._skin_vao = self._keep(ctx.vertex_array(self._skin, _active(self._skin, [
            (self._vbo_pos, "3f", "in_position"),
            (self._vbo_nrm, "3f", "in_normal"),
            (self._vbo_rest, rest_format, *rest_names),
        ])))
        self._vaos = {}
        for name, prog in (("shade", self._shade), ("flat", self._flat)):
            content = [
                (self._posed, "3f 3f", "in_position", "in_normal"),
                (self._vbo_rest, rest_format, *rest_names),
            ]
            self._vaos[name] = self._keep(ctx.vertex_array(
                prog, _active(prog, content), index_buffer=self._ibo, index_element_size=4
            ))
        self._index_count = int(geo.faces.size)
        casters = geo.faces.reshape(-1, 3)
        if self.shadow_casters == "arms":
            casters = casters[geo.arm_faces]
        self._ibo_casters = self._keep(ctx.buffer(np.ascontiguousarray(casters).tobytes()))
        self._caster_count = int(casters.size)
        self._shadow_vao = self._keep(ctx.vertex_array(
            self._flat,
            _active(self._flat, [
                (self._posed, "3f 3f", "in_position", "in_normal"),
                (self._vbo_rest, rest_format, *rest_names),
            ]),
            index_buffer=self._ibo_casters, index_element_size=4,
        ))

        w, h = self.width, self.height
        if self.antialias == "msaa":
            color = self._keep(ctx.renderbuffer((w, h), 4, samples=self.samples))
            depth = self._keep(ctx.depth_renderbuffer((w, h), samples=self.samples))
            self._fbo_draw = self._keep(ctx.framebuffer([color], depth))
            resolve = self._keep(ctx.renderbuffer((w, h), 4))
            self._fbo_read = self._keep(ctx.framebuffer([resolve]))
        elif self.antialias == "fxaa":
            self._scene_tex = self._keep(ctx.texture((w, h), 4))
            self._scene_tex.repeat_x = self._scene_tex.repeat_y = False
            depth = self._keep(ctx.depth_renderbuffer((w, h)))
            self._fbo_draw = self._keep(ctx.framebuffer([self._scene_tex], depth))
            out = self._keep(ctx.renderbuffer((w, h), 4))
            self._fbo_read = self._keep(ctx.framebuffer([out]))
            for prog in (self._fxaa, self._fxaa_tiles):
                _set(prog, "u_image", 1)
                _set(prog, "u_texel", (1.0 / w, 1.0 / h))
            self._fxaa_vao = self._keep(ctx.vertex_array(self._fxaa, []))
            tiles = (-(-w // _TILE)) * (-(-h // _TILE))
            self._tile_vbo = self._keep(ctx.buffer(reserve=tiles * 6 * 8))
            self._tile_vao = self._keep(ctx.vertex_array(
                self._fxaa_tiles, [(self._tile_vbo, "2f", "in_position")]
            ))
        else:
            color = self._keep(ctx.renderbuffer((w, h), 4))
            depth = self._keep(ctx.depth_renderbuffer((w, h)))
            self._fbo_draw = self._fbo_read = self._keep(ctx.framebuffer([color], depth))
        # Single-sample target for masks and depth (exact coverage, readable depth).
        self._aux_depth = self._keep(ctx.depth_texture((w, h)))
        aux_color = self._keep(ctx.renderbuffer((w, h), 4))
        self._fbo_aux = self._keep(ctx.framebuffer([aux_color], self._aux_depth))

        self._shadow_map = self._keep(ctx.depth_texture((shadow_size, shadow_size)))
        self._shadow_map.compare_func = "<="
        self._shadow_map.repeat_x = self._shadow_map.repeat_y = False
        import moderngl

        self._shadow_map.filter = (moderngl.LINEAR, moderngl.LINEAR)
        self._fbo_shadow = self._keep(ctx.framebuffer(depth_attachment=self._shadow_map))
        _set(self._shade, "u_shadow_map", 0)
        self._frame = np.empty((h, w, self.components), dtype=np.uint8)
        self._scene_bounds()

    def _upload_materials(self, model, n_mat: int) -> None:
        diffuse = np.zeros((n_mat + 1, 4), np.float32)
        ambient = np.zeros((n_mat + 1, 4), np.float32)
        specular = np.zeros((n_mat + 1, 4), np.float32)
        for i, m in enumerate(model.materials):
            diffuse[i, :3] = _srgb_to_linear(np.asarray(m.diffuse[:3], float) / 255.0)
            ambient[i, :3] = _srgb_to_linear(np.asarray(m.ambient[:3], float) / 255.0)
            specular[i, :3] = _srgb_to_linear(np.asarray(m.specular[:3], float) / 255.0)
            specular[i, 3] = float(m.shininess)
        # Submeshes without a (valid) material get a neutral grey, as the Cal3D viewers do.
        diffuse[n_mat, :3] = _srgb_to_linear(np.full(3, 0.7))
        specular[n_mat, :3] = 0.02
        specular[n_mat, 3] = 16.0
        data = np.concatenate([diffuse, ambient, specular]).tobytes()
        self._materials_ubo = self._keep(self._ctx.buffer(data))
        self._materials_ubo.bind_to_uniform_block(1)
        for prog in (self._shade, self._flat):
            if "Materials" in prog:
                prog["Materials"].binding = 1

    def _scene_bounds(self) -> None:
        pos = self._geometry.positions.astype(np.float64) * float(self.model.scale or 1.0)
        lo, hi = pos.min(axis=0), pos.max(axis=0)
        self._center = (lo + hi) / 2.0
        # Arms swing about the shoulders; the bind-pose sphere plus a margin holds every pose
        # a signer reaches, and is what the shadow map must cover.
        self._radius = float(np.linalg.norm(hi - lo) / 2.0) * 1.05 + 1e-6

    # -- camera and lights ------------------------------------------------------------------
    @property
    def camera(self) -> Camera:
        """The current camera; assign a Camera or a preset name to change it."""
        return self._camera

    @camera.setter
    def camera(self, value: Camera | str | None) -> None:
        if value is None or isinstance(value, str):
            value = Camera.preset(value or "front", self.model, aspect=self.width / self.height)
        if not isinstance(value, Camera):
            raise OptionError(f"camera must be a Camera or a preset name, not {value!r}")
        self._check_open()
        with self._ctx:
            self._set_camera(value)

    def _set_camera(self, value: Camera) -> None:
        self._camera = value
        aspect = self.width / self.height
        flip = np.diag([1.0, -1.0, 1.0, 1.0])  # top row first in memory
        self._view_proj = (flip @ value.view_projection(aspect)).astype(np.float32)
        key, fill = Lighting.directions(value)
        self._light_view_proj = self._shadow_matrix(key, value)
        s = self._shade
        _set(s, "u_eye", tuple(value.eye))
        _set(s, "u_key_dir", tuple(key))
        _set(s, "u_fill_dir", tuple(fill))
        _set(s, "u_key_color", Lighting.key_color)
        _set(s, "u_fill_color", Lighting.fill_color)
        _set(s, "u_sky_color", Lighting.sky_color)
        _set(s, "u_ground_color", Lighting.ground_color)
        _set(s, "u_light_view_proj", self._light_view_proj.T.tobytes())
        _set(s, "u_shadow_texel", 2.0 * self._radius / self._shadow_map.width)
        _set(s, "u_shadow_texel_uv", (1.0 / self._shadow_map.width, 1.0 / self._shadow_map.height))
        for prog in (self._shade, self._flat):
            _set(prog, "u_scale", float(self.model.scale or 1.0))

    def _shadow_matrix(self, key: np.ndarray, camera: Camera) -> np.ndarray:
        r, c = self._radius, self._center
        view = look_at(c + key * 2.0 * r, c, camera.view_matrix()[1, :3])
        ortho = np.eye(4)
        ortho[0, 0] = ortho[1, 1] = 1.0 / r
        ortho[2, 2] = -2.0 / (2.0 * r)  # near = r, far = 3r along the light's view axis
        ortho[2, 3] = -(3.0 * r + r) / (2.0 * r)
        return (ortho @ view).astype(np.float32)

    # -- drawing ----------------------------------------------------------------------------
    def _upload_bones(self, transforms) -> None:
        t = np.asarray(transforms)
        if t.shape != (self._n_bones, 3, 4):
            raise RenderError(
                f"bone transforms have shape {t.shape}; the model {self.model.name!r} needs "
                f"({self._n_bones}, 3, 4)"
            )
        self._transforms = np.asarray(t, dtype=np.float64)
        self._bones_ubo.write(np.ascontiguousarray(t, dtype=np.float32))
        import moderngl

        # A draw call, even one with the rasteriser off, needs a complete framebuffer bound.
        self._fbo_draw.use()
        self._skin_vao.transform(self._posed, mode=moderngl.POINTS, vertices=self._n_vertices)

    def _cull(self, flipped: bool) -> None:
        """Cull back faces when the mesh's winding is consistent: hidden back faces would
        otherwise be shaded, and shading is what a software rasteriser spends its time on."""
        ctx = self._ctx
        winding = self._geometry.winding
        if winding == 0:
            ctx.disable(ctx.CULL_FACE)
            return
        # The flipped projection mirrors the winding on screen.
        ccw = (winding > 0) != flipped
        ctx.front_face = "ccw" if ccw else "cw"
        ctx.cull_face = "back"
        ctx.enable(ctx.CULL_FACE)

    def _draw_shadow(self, vao, count: int) -> None:
        ctx = self._ctx
        self._fbo_shadow.use()
        self._fbo_shadow.clear(depth=1.0)
        self._flat["u_view_proj"].write(self._light_view_proj.T.tobytes())
        ctx.enable(ctx.DEPTH_TEST)
        self._cull(flipped=False)
        vao.render(vertices=count)
        ctx.disable(ctx.CULL_FACE)

    def _draw_frame(self, shade_vao, shadow_vao, skinned: bool) -> None:
        if self.shadows:
            self._draw_shadow(shadow_vao, self._caster_count)
        self._draw_scene(shade_vao)
        self._post_process(skinned)

    def _draw_scene(self, shade_vao) -> None:
        """The colour pass into the drawing framebuffer (the stages are apart so that
        benchmarks/bench_render.py can time each)."""
        ctx = self._ctx
        self._fbo_draw.use()
        bg = self.background
        if self.transparent:
            self._fbo_draw.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        else:
            self._fbo_draw.clear(bg[0], bg[1], bg[2], 1.0, depth=1.0)
        ctx.enable(ctx.DEPTH_TEST)
        self._cull(flipped=True)
        self._shadow_map.use(location=0)
        self._shade["u_view_proj"].write(self._view_proj.T.tobytes())
        shade_vao.render(vertices=self._index_count)
        ctx.disable(ctx.CULL_FACE)

    def _post_process(self, skinned: bool) -> None:
        """The multisample resolve or the FXAA pass into the framebuffer that is read."""
        ctx = self._ctx
        if self.antialias == "msaa":
            ctx.copy_framebuffer(self._fbo_read, self._fbo_draw)
        elif self.antialias == "fxaa":
            self._fbo_read.use()
            ctx.disable(ctx.DEPTH_TEST)
            self._scene_tex.use(location=1)
            # Outside the avatar's footprint the picture is plain background: clear it and
            # filter only the screen tiles the avatar can reach (a software rasteriser pays
            # per filtered pixel).
            quads = self._footprint_tiles(skinned)
            if quads is None:
                self._fxaa_vao.render(vertices=3)
            else:
                bg = (0.0, 0.0, 0.0, 0.0) if self.transparent else (*self.background, 1.0)
                self._fbo_read.clear(*bg)
                if len(quads):
                    self._tile_vbo.write(quads)
                    self._tile_vao.render(vertices=len(quads))

    def _footprint_boxes(self, skinned: bool) -> np.ndarray | None:
        """``(k, 4) float64`` pixel rectangles ``x0, y0, x1, y1`` (rows from the top), one per
        bone (and one for unskinned vertices), that together hold every pixel the avatar can
        cover in the current pose; None when that cannot be bounded."""
        geo = self._geometry
        if not skinned or not geo.boxes_bound or self._transforms is None:
            return None
        lo, hi = geo.box_lo, geo.box_hi
        corners = np.stack(
            [np.where(np.array([i & 1, i & 2, i & 4], bool), hi, lo) for i in range(8)], axis=1
        )  # (b, 8, 3)
        m = self._transforms[geo.box_bones]  # (b, 3, 4)
        groups = np.einsum("bij,bkj->bki", m[:, :, :3], corners) + m[:, None, :, 3]
        if geo.bare_box is not None:
            bare = np.array(geo.bare_box)
            bare_corners = np.stack(
                [np.where(np.array([i & 1, i & 2, i & 4], bool), bare[1], bare[0])
                 for i in range(8)]
            )
            groups = np.concatenate([groups, bare_corners[None]])
        pts = groups * float(self.model.scale or 1.0)
        clip = np.concatenate([pts, np.ones(pts.shape[:2] + (1,))], axis=-1) @ self._view_proj.T
        if np.any(clip[..., 3] <= 1e-6):
            return None  # part of the avatar is behind the camera plane
        ndc = clip[..., :2] / clip[..., 3:4]
        # Window coordinates of the flipped projection: y counts rows from the top.
        x = (ndc[..., 0] + 1.0) * 0.5 * self.width
        y = (ndc[..., 1] + 1.0) * 0.5 * self.height
        return np.stack([x.min(axis=1), y.min(axis=1), x.max(axis=1), y.max(axis=1)], axis=1)

    def _footprint(self, skinned: bool) -> tuple[int, int, int, int] | None:
        """``(x, y, w, h)``: the bounding rectangle of :meth:`_footprint_boxes`, padded."""
        boxes = self._footprint_boxes(skinned)
        if boxes is None:
            return None
        pad = 12  # FXAA reads up to 8 pixels away along an edge
        x0 = int(max(0, np.floor(boxes[:, 0].min()) - pad))
        y0 = int(max(0, np.floor(boxes[:, 1].min()) - pad))
        x1 = int(min(self.width, np.ceil(boxes[:, 2].max()) + pad))
        y1 = int(min(self.height, np.ceil(boxes[:, 3].max()) + pad))
        if x1 <= x0 or y1 <= y0:
            return (0, 0, 1, 1)
        return (x0, y0, x1 - x0, y1 - y0)

    def _footprint_tiles(self, skinned: bool) -> np.ndarray | None:
        """Two triangles per run of covered screen tiles, ``(6 r, 2) float32`` in normalised
        device coordinates; None when the footprint cannot be bounded."""
        boxes = self._footprint_boxes(skinned)
        if boxes is None:
            return None
        w, h = self.width, self.height
        cols, rows = -(-w // _TILE), -(-h // _TILE)
        pad = 12  # FXAA reads up to 8 pixels away along an edge
        t = np.floor((boxes + np.array([-pad, -pad, pad, pad])) / _TILE).astype(np.int64)
        t[:, [0, 2]] = np.clip(t[:, [0, 2]], 0, cols - 1)
        t[:, [1, 3]] = np.clip(t[:, [1, 3]], 0, rows - 1)
        grid = np.zeros((rows, cols + 1), dtype=bool)  # a spare False column ends every run
        for tx0, ty0, tx1, ty1 in t:
            grid[ty0 : ty1 + 1, tx0 : tx1 + 1] = True
        # Runs of covered tiles per row: where the row switches on and off.
        edges = np.diff(np.concatenate([np.zeros((rows, 1), bool), grid], axis=1).astype(np.int8))
        r_on, c_on = np.nonzero(edges == 1)
        r_off, c_off = np.nonzero(edges == -1)
        x0 = c_on * _TILE / w * 2.0 - 1.0
        x1 = np.minimum(c_off * _TILE, w) / w * 2.0 - 1.0
        y0 = r_on * _TILE / h * 2.0 - 1.0
        y1 = np.minimum((r_on + 1) * _TILE, h) / h * 2.0 - 1.0
        quads = np.stack([
            np.stack([x0, y0], 1), np.stack([x1, y0], 1), np.stack([x1, y1], 1),
            np.stack([x0, y0], 1), np.stack([x1, y1], 1), np.stack([x0, y1], 1),
        ], axis=1)
        return np.ascontiguousarray(quads.reshape(-1, 2), dtype=np.float32)

    def _read(self) -> np.ndarray:
        frame = np.empty((self.height, self.width, self.components), dtype=np.uint8)
        self._fbo_read.read_into(frame, components=self.components, alignment=1)
        if self.transparent and self.antialias == "msaa":
            _unpremultiply(frame)  # FXAA's pass writes straight alpha itself
        return frame

    def _check_open(self) -> None:
        if self._ctx is None:
            raise RenderError("the renderer has been released")

    def render(self, transforms) -> np.ndarray:
        """One picture of the avatar posed by ``transforms``.

        Args:
            transforms: ``(n_bones, 3, 4)`` float skinning transforms (rotation | translation
                rows, model space), as from ``kinematics.pose_transforms``.

        Returns:
            ``(height, width, 3) uint8`` RGB, or ``(height, width, 4)`` RGBA when transparent,
            top row first.
        """
        self._check_open()
        with self._ctx:  # current for this thread, even if another renderer was used since
            self._upload_bones(transforms)
            self._draw_frame(self._vaos["shade"], self._shadow_vao, True)
            return self._read()

    def render_many(self, transforms: Iterable) -> Iterator[np.ndarray]:
        """Pictures for many poses: ``(frames, n_bones, 3, 4)`` transforms (or any iterable of
        ``(n_bones, 3, 4)`` arrays) → an iterator of frames as :meth:`render` returns them.

        Each frame is a new array, so a sink may hold on to it (e.g. queue it for an encoder
        thread) while the next one renders.
        """
        self._check_open()
        for t in transforms:
            # Made current per frame: the consumer may use other GL contexts between frames.
            with self._ctx:
                self._upload_bones(t)
                self._draw_frame(self._vaos["shade"], self._shadow_vao, True)
                frame = self._read()
            yield frame

    # -- masks, depth and pre-skinned geometry ------------------------------------------------
    def _static_vaos(self, positions: Sequence[np.ndarray], normals: Sequence[np.ndarray] | None):
        geo = self._geometry
        pos = np.concatenate([np.asarray(p, np.float32).reshape(-1, 3) for p in positions])
        if len(pos) != len(geo.positions):
            raise RenderError(
                f"posed positions hold {len(pos)} vertices; the model has {len(geo.positions)}"
            )
        nrm = (
            geo.normals
            if normals is None
            else np.concatenate([np.asarray(n, np.float32).reshape(-1, 3) for n in normals])
        )
        for obj in self._static.values():
            obj.release()
        self._static = {}
        ctx = self._ctx
        self._static["pos"] = ctx.buffer(pos.tobytes())
        self._static["nrm"] = ctx.buffer(np.ascontiguousarray(nrm, np.float32).tobytes())
        rest_format, rest_names = _influence_layout(geo.influences)
        for name, prog in (("shade", self._shade), ("flat", self._flat)):
            content = [
                (self._static["pos"], "3f", "in_position"),
                (self._static["nrm"], "3f", "in_normal"),
                (self._vbo_rest, rest_format, *rest_names),
            ]
            self._static[name] = ctx.vertex_array(
                prog, _active(prog, content), index_buffer=self._ibo, index_element_size=4
            )
        self._static["shadow"] = ctx.vertex_array(
            self._flat, _active(self._flat, content), index_buffer=self._ibo_casters,
            index_element_size=4,
        )
        return self._static["shade"], self._static["flat"]

    def render_posed(
        self, positions: Sequence[np.ndarray], normals: Sequence[np.ndarray] | None = None
    ) -> np.ndarray:
        """A picture of already-posed geometry (e.g. CPU-skinned), lit and framed as
        :meth:`render` does.

        Args:
            positions: per submesh (in model order) ``(v, 3)`` model-space positions.
            normals: per submesh ``(v, 3)`` normals; the bind-pose normals when omitted.
        """
        self._check_open()
        with self._ctx:
            shade, _ = self._static_vaos(positions, normals)
            self._draw_frame(shade, self._static["shadow"], False)
            return self._read()

    def _draw_aux(self, vao, skinned: bool) -> None:
        ctx = self._ctx
        self._flat["u_view_proj"].write(self._view_proj.T.tobytes())
        self._fbo_aux.use()
        self._fbo_aux.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        ctx.enable(ctx.DEPTH_TEST)
        self._cull(flipped=True)
        vao.render(vertices=self._index_count)
        ctx.disable(ctx.CULL_FACE)

    def render_mask(self, transforms=None, *, positions: Sequence[np.ndarray] | None = None):
        """``(height, width) bool``: which pixels the avatar covers (no anti-aliasing).

        Pass ``transforms`` (skinned on the GPU) or ``positions`` (per submesh, already posed).
        """
        self._check_open()
        with self._ctx:
            vao, skinned = self._aux_source(transforms, positions)
            self._draw_aux(vao, skinned)
            red = np.empty((self.height, self.width), dtype=np.uint8)
            self._fbo_aux.read_into(red, components=1, alignment=1)
        return red > 127

    def render_depth(self, transforms=None, *, positions: Sequence[np.ndarray] | None = None):
        """``(height, width) float32`` distance in metres along the viewing axis to the nearest
        surface; ``inf`` where the background shows."""
        self._check_open()
        with self._ctx:
            vao, skinned = self._aux_source(transforms, positions)
            self._draw_aux(vao, skinned)
            raw = np.frombuffer(
                self._fbo_aux.read(attachment=-1, components=1, dtype="f4", alignment=1),
                dtype=np.float32,
            ).reshape(self.height, self.width)
        n, f = self._camera.near, self._camera.far
        ndc = raw.astype(np.float64) * 2.0 - 1.0
        depth = (2.0 * f * n / (f + n - ndc * (f - n))).astype(np.float32)
        depth[raw >= 1.0] = np.inf
        return depth

    def _aux_source(self, transforms, positions):
        if (transforms is None) == (positions is None):
            raise RenderError("give either bone transforms or posed positions")
        if positions is not None:
            return self._static_vaos(positions, None)[1], False
        self._upload_bones(transforms)
        return self._vaos["flat"], True

    # -- lifetime ---------------------------------------------------------------------------
    def release(self) -> None:
        """Free every GL object and the context (idempotent)."""
        if self._ctx is None:
            return
        ctx, self._ctx = self._ctx, None
        with ctx:  # objects are freed in their own context
            for obj in list(self._static.values()) + self._objects[::-1]:
                try:
                    obj.release()
                except Exception:  # already gone with a lost context; nothing left to free
                    pass
        self._static = {}
        self._objects = []
        ctx.release()

    def __enter__(self) -> Renderer:
        return self

    def __exit__(self, *exc) -> None:
        self.release()

    @property
    def gl_info(self) -> dict[str, str]:
        """The driver's GL_VENDOR / GL_RENDERER / GL_VERSION strings, and ``device``: the
        EGL device in words (:func:`~signtrans.render.context.context_device`)."""
        from .context import context_device

        self._check_open()
        info = self._ctx.info
        out = {k: str(info[k]) for k in ("GL_VENDOR", "GL_RENDERER", "GL_VERSION")}
        out["device"] = context_device(self._ctx)
        return out


#: The share of the arms' shadow that the head (and every bone under it) receives: a hand
#: in front of the face would otherwise put the eyes and mouth in the dark during signs at
#: the head, and they carry the grammar (issue 14).
FACE_SHADOW = 0.3


def _shadow_receive(skeleton) -> list[float]:
    """Per bone, the share of the key light's shadow its vertices take: :data:`FACE_SHADOW`
    for ``Hlava`` and its descendants (the face), 1 elsewhere (and everywhere without it)."""
    n = max(len(skeleton.names), 1)
    out = [1.0] * n
    if "Hlava" not in skeleton.names:
        return out
    stack = [skeleton.names.index("Hlava")]
    while stack:
        b = stack.pop()
        out[b] = FACE_SHADOW
        stack.extend(skeleton.children[b])
    return out


def _set(prog, name: str, value) -> None:
    """Set a uniform, bytes or value; the GLSL compiler drops unused ones (e.g. the shadow
    uniforms when shadows are compiled out), which is not an error."""
    if name not in prog:
        return
    if isinstance(value, bytes):
        prog[name].write(value)
    else:
        prog[name].value = value


def _influence_layout(k: int) -> tuple[str, tuple[str, ...]]:
    if k <= 4:
        return "4i 4f 1i", ("in_bones", "in_weights", "in_material")
    return "4i 4i 4f 4f 1i", ("in_bones", "in_bones2", "in_weights", "in_weights2", "in_material")


def _interleave_influences(geo: _Geometry) -> bytes:
    """Bones, weights and material of each vertex in one buffer (the layout above)."""
    v = len(geo.positions)
    k = geo.influences
    rec = np.empty((v, 2 * k + 1), dtype=np.int32)
    if k <= 4:
        rec[:, 0:4] = geo.bones
        rec[:, 4:8] = geo.weights.view(np.int32)
    else:
        rec[:, 0:4], rec[:, 4:8] = geo.bones[:, :4], geo.bones[:, 4:]
        rec[:, 8:12] = geo.weights[:, :4].view(np.int32)
        rec[:, 12:16] = geo.weights[:, 4:].view(np.int32)
    rec[:, 2 * k] = geo.materials
    return rec.tobytes()


def _active(prog, content: list[tuple]) -> list[tuple]:
    """The buffer bindings with attributes the compiler dropped (unused in a program) skipped
    as padding, since moderngl refuses to bind a name the program lacks."""
    out = []
    for buffer, fmt, *names in content:
        parts = fmt.split()
        kept_fmt, kept = [], []
        for part, name in zip(parts, names, strict=True):
            if name in prog:
                kept_fmt.append(part)
                kept.append(name)
            else:
                count = int(part[:-1]) if part[:-1] else 1
                kept_fmt.append(f"{4 * count}x")
        if kept:
            out.append((buffer, " ".join(kept_fmt), *kept))
    return out


def _unpremultiply(frame: np.ndarray) -> None:
    """Straight alpha in place: the multisample resolve averaged colour with the transparent
    (black, alpha 0) background, i.e. premultiplied the edge pixels."""
    alpha = frame[..., 3]
    edge = (alpha > 0) & (alpha < 255)
    if not edge.any():
        return
    a = alpha[edge].astype(np.float32)[:, None]
    rgb = frame[..., :3][edge].astype(np.float32)
    frame[..., :3][edge] = np.clip(rgb * (255.0 / a) + 0.5, 0, 255).astype(np.uint8)

