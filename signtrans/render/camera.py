"""The virtual camera: presets, orbit angles and framing computed from the avatar's skeleton.

Pure numpy, no GL. World space is the project's (right-handed, Z up, metres; the avatar stands
at the origin facing −Y, its left side toward +X). A camera looks at a *target* from an *eye*;
matrices are OpenGL's (column vectors, clip space −1..1 in x, y and z).

Azimuth is measured around the vertical axis from the front: 0° looks at the avatar's face,
positive angles move the camera toward the avatar's **left** side (+X). Elevation is the angle
above the horizontal plane through the target. Framing decides what the picture shows and is
derived from the rest-pose joint positions (and the mesh, when a whole model is given), so an
avatar of another size or proportion is framed the same way.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import OptionError

__all__ = [
    "Camera",
    "PRESETS",
    "FRAMINGS",
    "DEFAULT_FOV",
    "FramingBox",
    "SigningReach",
    "framing_box",
    "frame_edges",
    "hand_reach",
    "look_at",
    "perspective",
]

#: Camera presets: name → (azimuth, elevation) in degrees.
PRESETS: dict[str, tuple[float, float]] = {
    "front": (0.0, 0.0),
    "three-quarter-left": (40.0, 0.0),
    "three-quarter-right": (-40.0, 0.0),
    # The default side view shows the right (usually dominant) hand's profile.
    "side": (-90.0, 0.0),
    "right": (-90.0, 0.0),
    "left": (90.0, 0.0),
}

#: Framings: what part of the avatar fills the picture.
FRAMINGS = ("signing", "face", "hands", "full")

#: Vertical field of view in degrees: a mild telephoto keeps the hands' size true to depth.
DEFAULT_FOV = 30.0

#: Fraction of the picture's half-extent left free around the framed box.
_MARGIN = 0.06

#: The margin of a framing fitted to one signing's reach (:class:`SigningReach`): smaller,
#: as the fit is exact (every hand vertex of every frame is inside it), so the signer is as
#: large as it can be; at 640×360 it leaves 7 px between the highest fingertip and the edge.
_FIT_MARGIN = 0.04

#: Every how many head vertices a :class:`SigningReach` follows: the head moves rigidly
#: (nods, tilts), so a sample of its dense mesh (9,841 vertices on the bundled avatar, 1 to
#: 2 mm apart) finds its top and sides within a millimetre at a quarter of the cost.
_HEAD_STRIDE = 4

# The signing framing (broadcast interpreter framing: head to waist, the whole reach of the
# hands), as fractions of the pelvis-to-shoulder height: room above the top of the head for
# a hand raised over it (a wave, AHOJ: fingertips up to about 8 cm above the head on the
# bundled avatar with the shoulder girdle raised), and the bottom edge below the pelvis joint: hands low in front of the
# body (the ready pose, signs at the waist) are half a metre nearer the camera than the
# body and so appear lower in the picture (in the first PUD sentence up to 60 px below a
# box ending at the waist).
_RAISED_HAND = 0.21
_WAIST = -0.1

# A head reaches about 0.3 of the hip-to-skull-base height above its pivot joint (the bundled
# avatar: 0.30; adult proportions: 0.28-0.32); used
# only when no mesh tells where the top of the head is.
_HEAD_TOP_FRACTION = 0.30


@dataclass(frozen=True)
class FramingBox:
    """An axis-aligned box in world space that a framing must show.

    Attributes:
        lo: ``(3,) float64`` minimum corner (x, y, z) in metres.
        hi: ``(3,) float64`` maximum corner.
    """

    lo: np.ndarray
    hi: np.ndarray

    @property
    def center(self) -> np.ndarray:
        """``(3,) float64`` middle of the box."""
        return (self.lo + self.hi) / 2.0

    @property
    def half_extent(self) -> np.ndarray:
        """``(3,) float64`` half of the box's size along x, y, z."""
        return (self.hi - self.lo) / 2.0


def look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray) -> np.ndarray:
    """``(4, 4) float64`` view matrix (world → camera; the camera looks down its −Z)."""
    eye = np.asarray(eye, dtype=np.float64)
    forward = np.asarray(target, dtype=np.float64) - eye
    forward /= np.linalg.norm(forward)
    side = np.cross(forward, np.asarray(up, dtype=np.float64))
    n = np.linalg.norm(side)
    if n < 1e-9:
        # Looking straight along "up": any perpendicular will do; keep +X as screen right.
        side = np.cross(forward, np.array([0.0, 1.0, 0.0]))
        n = np.linalg.norm(side)
    side /= n
    true_up = np.cross(side, forward)
    m = np.eye(4)
    m[0, :3] = side
    m[1, :3] = true_up
    m[2, :3] = -forward
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fov_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    """``(4, 4) float64`` OpenGL perspective projection (vertical field of view in degrees)."""
    f = 1.0 / math.tan(math.radians(fov_deg) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


@dataclass(frozen=True)
class Camera:
    """A perspective camera.

    Attributes:
        eye: ``(3,) float64`` camera position, metres.
        target: ``(3,) float64`` the point it looks at.
        up: ``(3,) float64`` the world direction that appears upward (+Z).
        fov: vertical field of view, degrees.
        near, far: clipping distances, metres.
    """

    eye: np.ndarray
    target: np.ndarray
    up: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    fov: float = DEFAULT_FOV
    near: float = 0.05
    far: float = 50.0

    def __post_init__(self) -> None:
        for name in ("eye", "target", "up"):
            v = np.asarray(getattr(self, name), dtype=np.float64)
            if v.shape != (3,) or not np.all(np.isfinite(v)):
                raise OptionError(f"camera {name} must be 3 finite numbers, got {v!r}")
            object.__setattr__(self, name, v)
        if np.linalg.norm(self.target - self.eye) < 1e-9:
            raise OptionError("camera eye and target coincide")
        if not (0.5 <= self.fov <= 170.0):
            raise OptionError(f"camera field of view {self.fov:g}°: must be between 0.5 and 170")
        if not (0.0 < self.near < self.far):
            raise OptionError(f"camera clipping range {self.near:g}..{self.far:g} is empty")

    # -- matrices ---------------------------------------------------------------------------
    def view_matrix(self) -> np.ndarray:
        """``(4, 4) float64`` world → camera."""
        return look_at(self.eye, self.target, self.up)

    def projection_matrix(self, aspect: float) -> np.ndarray:
        """``(4, 4) float64`` camera → clip space for a picture of ``aspect`` = width / height."""
        return perspective(self.fov, aspect, self.near, self.far)

    def view_projection(self, aspect: float) -> np.ndarray:
        """``(4, 4) float64`` world → clip space."""
        return self.projection_matrix(aspect) @ self.view_matrix()

    @property
    def distance(self) -> float:
        """Eye-to-target distance in metres."""
        return float(np.linalg.norm(self.target - self.eye))

    def project(self, points: np.ndarray, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
        """Where world points appear in a ``width × height`` picture.

        Args:
            points: ``(..., 3)`` world positions.

        Returns:
            ``(pixels, depth)``: ``(..., 2) float64`` pixel coordinates (x to the right, y
            downward, ``(0, 0)`` the top-left corner of the top-left pixel, so pixel ``(i, j)``
            covers ``[i, i+1) × [j, j+1)``), and ``(...,) float64`` distance in front of the
            camera along its viewing axis (negative behind it).
        """
        p = np.asarray(points, dtype=np.float64)
        homo = np.concatenate([p, np.ones(p.shape[:-1] + (1,))], axis=-1)
        cam = homo @ self.view_matrix().T
        clip = cam @ self.projection_matrix(width / height).T
        ndc = clip[..., :2] / clip[..., 3:4]
        px = np.stack(
            [(ndc[..., 0] + 1.0) * 0.5 * width, (1.0 - ndc[..., 1]) * 0.5 * height], axis=-1
        )
        return px, -cam[..., 2]

    # -- construction -----------------------------------------------------------------------
    @classmethod
    def orbit(
        cls,
        target: np.ndarray,
        distance: float,
        azimuth: float = 0.0,
        elevation: float = 0.0,
        *,
        fov: float = DEFAULT_FOV,
        depth_range: float = 3.0,
    ) -> Camera:
        """A camera ``distance`` metres from ``target`` at ``azimuth``/``elevation`` degrees.

        ``depth_range`` is how far (metres) in front of and behind the target the scene reaches;
        it sets the clipping planes.
        """
        if not (math.isfinite(distance) and distance > 0.0):
            raise OptionError(f"camera distance {distance:g}: must be a positive number of metres")
        if not (math.isfinite(azimuth) and math.isfinite(elevation)):
            raise OptionError("camera azimuth and elevation must be finite")
        if not (-89.0 <= elevation <= 89.0):
            raise OptionError(f"camera elevation {elevation:g}°: must be between -89 and 89")
        az, el = math.radians(azimuth), math.radians(elevation)
        # Azimuth 0 puts the eye on −Y (in front of the avatar); + turns toward +X (its left).
        direction = np.array(
            [math.sin(az) * math.cos(el), -math.cos(az) * math.cos(el), math.sin(el)]
        )
        target = np.asarray(target, dtype=np.float64)
        near = max(0.01, distance - depth_range)
        far = distance + depth_range
        return cls(eye=target + distance * direction, target=target, fov=fov, near=near, far=far)

    @classmethod
    def preset(
        cls,
        name: str = "front",
        model=None,
        *,
        aspect: float = 16 / 9,
        azimuth: float | None = None,
        elevation: float | None = None,
        distance: float | None = None,
        framing: str | None = None,
        fov: float | None = None,
        hand_reach=None,
    ) -> Camera:
        """The camera of a preset, framed for ``model``.

        Args:
            name: one of :data:`PRESETS` (``front``, ``three-quarter-left``,
                ``three-quarter-right``, ``side``, ``left``, ``right``).
            model: a :class:`~signtrans.character.model.CoreModel` (its mesh refines the
                framing and its ``scale`` applies) or a bare
                :class:`~signtrans.character.model.Skeleton`.
            aspect: picture width / height the framing must fit.
            azimuth, elevation: degrees; override the preset's angles.
            distance: metres from the target; overrides the framing's distance.
            framing: one of :data:`FRAMINGS`; ``signing`` (default) is broadcast interpreter
                framing: the waist to a hand raised over the head, the elbows' reach across.
            hand_reach: where the arms and head go in the signing to be shown (a
                :class:`SigningReach` from :func:`hand_reach`, or ``(lo, hi)`` corners):
                without a ``distance`` the ``signing`` framing then places the nearest eye
                from which it and the body from head to waist are inside the frame, exactly
                where the reach was measured for this camera's :func:`frame_edges`, by the
                reach's box otherwise (:meth:`for_timeline` does both steps).
            fov: vertical field of view in degrees.

        Raises:
            OptionError: an unknown preset or framing, or an unusable angle or distance.
        """
        az, el = _preset_angles(name, azimuth, elevation)
        framing = framing or "signing"
        if framing not in FRAMINGS:
            raise OptionError(f"unknown framing {framing!r}; choose one of {', '.join(FRAMINGS)}")
        if not (math.isfinite(aspect) and aspect > 0):
            raise OptionError(f"picture aspect {aspect!r} must be positive")
        fov = DEFAULT_FOV if fov is None else float(fov)
        if not (0.5 <= fov <= 170.0):
            raise OptionError(f"camera field of view {fov:g}°: must be between 0.5 and 170")
        if model is None:
            raise OptionError("a camera preset needs the avatar (model or skeleton) to frame")
        box = framing_box(model, framing, hand_reach)
        half = box.half_extent
        depth_range = float(np.linalg.norm(half)) + 2.0
        if framing == "signing" and hand_reach is not None and distance is None:
            # Fitted to this signing from this very angle: the nearest eye from which the
            # body (head to waist) and every vertex of the reach are inside the frame.
            eye, forward = _fit_eye(model, hand_reach, az, el, aspect, fov)
            d = float(forward @ (box.center - eye))
            return cls.orbit(eye + d * forward, d, az, el, fov=fov,
                             depth_range=max(depth_range, 0.5 * d))
        # The box is fitted as seen from the front; other azimuths orbit at the same distance
        # so that switching presets keeps the avatar's size on screen.
        tan_half = math.tan(math.radians(fov) / 2.0) * (1.0 - _MARGIN)
        fit = max(half[2] / tan_half, half[0] / (aspect * tan_half))
        # The front face of the box is nearer to the camera than its centre.
        fit += half[1]
        d = fit if distance is None else float(distance)
        return cls.orbit(box.center, d, az, el, fov=fov, depth_range=max(depth_range, 0.5 * d))


    @classmethod
    def for_timeline(
        cls,
        name: str,
        model,
        timeline,
        fps: float,
        *,
        aspect: float = 16 / 9,
        azimuth: float | None = None,
        elevation: float | None = None,
        distance: float | None = None,
        framing: str | None = None,
        fov: float | None = None,
    ) -> Camera:
        """:meth:`preset` framed for ``timeline`` rendered at ``fps``: the ``signing``
        framing (the default) without a ``distance`` is fitted exactly to where the arms
        (every vertex to the fingertips) and the head go at those frames (:func:`hand_reach`
        with this camera's :func:`frame_edges`), so no fingertip leaves the picture and the
        signer is as large as that allows; other framings, or an avatar without the arm and
        head bones (or their vertices) that framing needs, get :meth:`preset` as it is."""
        kwargs = dict(aspect=aspect, azimuth=azimuth, elevation=elevation,
                      distance=distance, framing=framing, fov=fov)
        skeleton = getattr(model, "skeleton", model)
        needed = ("Hlava", "LPaze", "PPaze", "LPredlokti", "PPredlokti")
        if ((framing or "signing") != "signing" or distance is not None
                or not getattr(model, "meshes", None)
                or any(n not in skeleton.names for n in needed) or not _moving_parts(model)):
            return cls.preset(name, model, **kwargs)
        times = timeline.frame_times(fps)
        edges = frame_edges(name, aspect=aspect, azimuth=azimuth, elevation=elevation, fov=fov)
        # in chunks: memory for 256 poses, whatever the length of the text
        chunks = (timeline.poses_at(times[i:i + 256]) for i in range(0, len(times), 256))
        return cls.preset(name, model, hand_reach=hand_reach(model, chunks, edges=edges),
                          **kwargs)


def _preset_angles(name: str | None, azimuth: float | None,
                   elevation: float | None) -> tuple[float, float]:
    """``(azimuth, elevation)`` degrees of preset ``name`` with the overrides given."""
    key = (name or "front").strip().lower().replace("_", "-").replace(" ", "-")
    if key not in PRESETS:
        raise OptionError(f"unknown camera preset {name!r}; choose one of {', '.join(PRESETS)}")
    az0, el0 = PRESETS[key]
    return (az0 if azimuth is None else float(azimuth),
            el0 if elevation is None else float(elevation))


def _support_for(reach, edges: np.ndarray) -> np.ndarray | None:
    """``(4,)`` how far ``reach`` goes toward each of ``edges``, where it was measured for
    them (each edge one of its own, in any order), else ``None``."""
    r_edges, r_support = getattr(reach, "edges", None), getattr(reach, "support", None)
    if r_edges is None or r_support is None:
        return None
    out = np.empty(len(edges))
    for k, e in enumerate(edges):
        match = np.nonzero(np.all(np.isclose(r_edges, e, rtol=0.0, atol=1e-9), axis=1))[0]
        if not len(match):
            return None
        out[k] = r_support[match[0]]
    return out


def _corners(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """``(8, 3)`` corners of the box ``lo``–``hi``."""
    return np.array([[(lo, hi)[i][0], (lo, hi)[j][1], (lo, hi)[k][2]]
                     for i in (0, 1) for j in (0, 1) for k in (0, 1)])


def _fit_eye(model, reach, azimuth: float, elevation: float, aspect: float,
             fov: float) -> tuple[np.ndarray, np.ndarray]:
    """``(eye, forward)``: the nearest eye looking along ``forward`` (the angles' direction)
    from which the body (:func:`framing_box`'s signing box without the reach: head to waist)
    and all of ``reach`` are inside the frame edges (:func:`frame_edges`).

    With the edges' normals ``n_k`` and how far the points reach toward each, ``S_k = max
    n_k · p``, a point is inside from ``e`` when ``n_k · e >= S_k`` for each ``k``: in the
    camera's axes (``e = u·right + v·up + w·forward``) that is ``u − a·w >= S_right``,
    ``−u − a·w >= S_left`` (and the same with ``t`` and ``v`` for top and bottom), whose
    nearest solution is ``w = −(S_right + S_left) / 2a``, ``u = (S_right − S_left) / 2``, the
    smaller ``w`` of the two pairs binding (a linear programme solved in closed form); on
    the other axis the eye has room and centres the body."""
    right, up, forward = _camera_basis(azimuth, elevation)
    edges = frame_edges(aspect=aspect, azimuth=azimuth, elevation=elevation, fov=fov)
    body = framing_box(model, "signing", _EMPTY_REACH)
    r_support = _support_for(reach, edges)
    if r_support is not None:
        # The reach holds the head's own vertices as it moves: the body adds the torso up
        # to the neck (the corner of a box around the head would stand in front of its top
        # and cost 10 px at 640×360).
        neck = framing_box(model, "face").lo[2]
        torso_hi = np.array([body.hi[0], body.hi[1], min(body.hi[2], neck)])
        support = np.maximum((_corners(body.lo, torso_hi) @ edges.T).max(axis=0), r_support)
    else:  # measured for another camera (or only a box): its box's corners, which hold it
        lo, hi = (np.asarray(c, dtype=np.float64) for c in reach)
        support = np.maximum((_corners(body.lo, body.hi) @ edges.T).max(axis=0),
                             (_corners(lo, hi) @ edges.T).max(axis=0))
    t = math.tan(math.radians(fov) / 2.0) * (1.0 - _FIT_MARGIN)
    a = aspect * t
    w = min(-(support[0] + support[1]) / (2.0 * a), -(support[2] + support[3]) / (2.0 * t))
    # Along the axis that does not bind, the eye may move sideways (or up and down) within
    # a range and still show everything: then it centres the body as nearly as it can (the
    # reach of a right-handed signing lies mostly to one side; a signer off-centre looks
    # like a mistake).
    c = body.center
    u = float(np.clip(right @ c, support[0] + a * w, -support[1] - a * w))
    v = float(np.clip(up @ c, support[2] + t * w, -support[3] - t * w))
    return u * right + v * up + w * forward, forward


# -- framing from the skeleton ---------------------------------------------------------------


def _bind_joint_positions(skeleton) -> np.ndarray:
    """``(n, 3) float64`` each bone's joint (origin) in model space in the rest pose."""
    from ..character.kinematics import joint_positions

    return np.asarray(joint_positions(skeleton, {}), dtype=np.float64)


def _landmarks(skeleton, joints: np.ndarray) -> dict[str, np.ndarray]:
    index = {name: i for i, name in enumerate(skeleton.names)}
    out: dict[str, np.ndarray] = {}
    for name in ("Hlava", "Krk", "Zada", "Panev"):
        if name in index:
            out[name] = joints[index[name]]
    for side in ("L", "P"):
        for bone in ("Rameno", "Paze", "Predlokti", "Zapesti"):
            if side + bone in index:
                out[side + bone] = joints[index[side + bone]]
    return out


def _subtree(skeleton, root: int) -> np.ndarray:
    parents = np.asarray(skeleton.parents)
    inside = np.zeros(len(parents), dtype=bool)
    inside[root] = True
    # Parents precede children in Cal3D files but not necessarily; iterate to a fixed point.
    for _ in range(len(parents)):
        grown = inside | ((parents >= 0) & inside[np.maximum(parents, 0)])
        if np.array_equal(grown, inside):
            break
        inside = grown
    return inside


def _mesh_points(model, bones: np.ndarray | None = None) -> np.ndarray:
    """Bind-pose vertices (``(v, 3)``), optionally only those dominated by ``bones`` (mask)."""
    chunks = []
    for mesh in getattr(model, "meshes", ()):
        for sub in mesh.submeshes:
            pos = np.asarray(sub.positions, dtype=np.float64)
            if bones is not None:
                ids = np.asarray(sub.influence_bones)
                w = np.where(ids >= 0, np.asarray(sub.influence_weights, dtype=np.float64), -1.0)
                if ids.shape[1] == 0:
                    continue
                top = ids[np.arange(len(ids)), np.argmax(w, axis=1)]
                keep = (top >= 0) & bones[np.maximum(top, 0)]
                pos = pos[keep]
            chunks.append(pos)
    return np.concatenate(chunks) if chunks else np.zeros((0, 3))


def framing_box(model, framing: str = "signing", hand_reach=None) -> FramingBox:
    """The world-space box a framing shows, from the rest joints (and mesh) of ``model``.

    ``hand_reach``: ``(lo, hi)`` world-space corners of everywhere the arms and head go in
    the signing to be shown (:func:`hand_reach`); with it the ``signing`` box is that of the
    signing (the head, down to the pelvis joint, and the reach) instead of leaving room for a
    hand raised over the head. (:meth:`Camera.preset` fits the reach itself, not this box,
    where it can.)

    ``model`` is a CoreModel (its mesh locates the top of the head and the full body; its
    ``scale`` applies) or a Skeleton. Framings: ``signing`` (broadcast interpreter framing:
    the waist to a hand raised over the head, the hands' reach sideways), ``face`` (head and shoulders), ``hands`` (chest and belly, where
    the hands sign), ``full`` (the whole avatar).
    """
    if framing not in FRAMINGS:
        raise OptionError(f"unknown framing {framing!r}; choose one of {', '.join(FRAMINGS)}")
    skeleton = getattr(model, "skeleton", model)
    scale = float(getattr(model, "scale", 1.0) or 1.0)
    joints = _bind_joint_positions(skeleton)
    mesh_all = _mesh_points(model)
    marks = _landmarks(skeleton, joints)
    everything = np.concatenate([joints, mesh_all]) if len(mesh_all) else joints
    needed = ("Hlava", "LPaze", "PPaze", "LPredlokti", "PPredlokti")
    if framing == "full" or any(k not in marks for k in needed):
        # Without the canonical landmarks only the whole avatar can be framed sensibly.
        lo, hi = everything.min(axis=0), everything.max(axis=0)
        return _scaled(lo, hi, scale)

    head = marks["Hlava"]
    hips = marks.get("Panev", marks.get("Zada"))
    if hips is None or hips[2] >= head[2]:
        hips = np.array([head[0], head[1], everything[:, 2].min()])
    head_bones = _subtree(skeleton, skeleton.index("Hlava"))
    head_mesh = _mesh_points(model, head_bones)
    if len(head_mesh):
        head_top = float(head_mesh[:, 2].max())
        head_lo, head_hi = head_mesh.min(axis=0), head_mesh.max(axis=0)
    else:
        head_top = float(head[2] + _HEAD_TOP_FRACTION * (head[2] - hips[2]))
        r = 0.45 * (head_top - head[2])
        head_lo = np.array([head[0] - r, head[1] - r, head[2] - r])
        head_hi = np.array([head[0] + r, head[1] + r, head_top])

    shoulders = [marks[s + "Paze"] for s in "LP"]
    elbows = [marks[s + "Predlokti"] for s in "LP"]
    mid_x = float((shoulders[0][0] + shoulders[1][0]) / 2.0)
    # Elbows' reach: an upper arm raised sideways from the shoulder joint.
    reach = max(
        abs(float(s[0]) - mid_x) + float(np.linalg.norm(e - s)) for s, e in zip(shoulders, elbows, strict=True)
    )
    shoulder_half = max(abs(float(s[0]) - mid_x) for s in shoulders)
    shoulder_z = float(np.mean([s[2] for s in shoulders]))
    depth = np.array([joints[:, 1].min(), joints[:, 1].max()])
    if len(mesh_all):
        depth = np.array([mesh_all[:, 1].min(), mesh_all[:, 1].max()])

    if framing == "signing":
        torso = shoulder_z - float(hips[2])
        if hand_reach is None:
            # any signing: room for a hand raised over the head
            waist = float(hips[2]) + _WAIST * torso
            lo = np.array([mid_x - reach, depth[0], waist])
            hi = np.array([mid_x + reach, depth[1], head_top + _RAISED_HAND * torso])
        else:
            # this signing: head to waist (the pelvis joint: the hands low in front of the
            # body are in the reach) and wherever the arms and the head go
            h_lo, h_hi = (np.asarray(c, dtype=np.float64) / scale for c in hand_reach)
            lo = np.minimum([mid_x - shoulder_half, depth[0], float(hips[2])], h_lo)
            hi = np.maximum([mid_x + shoulder_half, depth[1], head_top], h_hi)
    elif framing == "face":
        neck_z = shoulder_z - 0.1 * (head_top - shoulder_z)
        half_w = max(shoulder_half, 0.5 * (head_hi[0] - head_lo[0]))
        lo = np.array([mid_x - half_w, head_lo[1], neck_z])
        hi = np.array([mid_x + half_w, head_hi[1], head_top])
    else:  # hands
        chin_z = float(head_lo[2])
        lo = np.array([mid_x - reach * 0.8, depth[0], hips[2]])
        hi = np.array([mid_x + reach * 0.8, depth[1], chin_z])
    return _scaled(lo, hi, scale)


@dataclass(frozen=True)
class SigningReach:
    """Everywhere the arms (to every fingertip vertex) and the head go in one signing.

    Unpacks as ``lo, hi = reach``. With ``edges`` it also holds, for the frame edges of one
    or more cameras, how far the skinned vertices reach toward each: what
    :meth:`Camera.preset` needs to fit such a camera exactly (no vertex outside, none of the
    picture wasted); any other camera is fitted to the box ``lo``–``hi``, which holds them all
    but wastes some of the picture.

    Attributes:
        lo: ``(3,) float64`` world-space minimum corner (x, y, z) of every vertex, metres.
        hi: ``(3,) float64`` maximum corner.
        edges: ``(k, 3) float64`` outward normals of frame edges (:func:`frame_edges`: the
            right, left, top and bottom of one or more cameras), or ``None``.
        support: ``(k,) float64`` the largest ``edges[k] · p`` over every vertex ``p`` of
            every pose, or ``None``.
    """

    lo: np.ndarray
    hi: np.ndarray
    edges: np.ndarray | None = None
    support: np.ndarray | None = None

    def __iter__(self):
        yield self.lo
        yield self.hi


def _camera_basis(azimuth: float, elevation: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(right, up, forward)`` unit vectors of a camera at ``azimuth``/``elevation`` degrees
    (as :meth:`Camera.orbit` places it and :func:`look_at` orients it)."""
    az, el = math.radians(azimuth), math.radians(elevation)
    forward = -np.array([math.sin(az) * math.cos(el), -math.cos(az) * math.cos(el),
                         math.sin(el)])
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    return right, np.cross(right, forward), forward


def frame_edges(name: str | None = "front", *, aspect: float = 16 / 9,
                azimuth: float | None = None, elevation: float | None = None,
                fov: float | None = None, margin: float = _FIT_MARGIN) -> np.ndarray:
    """``(4, 3) float64`` outward normals of the right, left, top and bottom planes of the
    view frustum of the camera of preset ``name`` (with the angles and field of view of
    :meth:`Camera.preset`), each plane moved in by ``margin`` of the
    picture's half-extent: a point ``p`` is inside them, seen from an eye ``e``, when
    ``edges @ (p - e) <= 0`` (the normals are ``±right − a·forward`` and ``±up − t·forward``
    with ``t = tan(fov / 2)·(1 − margin)`` and ``a = aspect·t``)."""
    azimuth, elevation = _preset_angles(name, azimuth, elevation)
    fov = DEFAULT_FOV if fov is None else float(fov)
    right, up, forward = _camera_basis(azimuth, elevation)
    t = math.tan(math.radians(fov) / 2.0) * (1.0 - margin)
    a = aspect * t
    return np.stack([right - a * forward, -right - a * forward, up - t * forward,
                     -up - t * forward])


def _moving_parts(model) -> list:
    """The submeshes reduced to the vertices of the arms (each ``Paze`` subtree: upper arm,
    forearm, hand, fingers) and every :data:`_HEAD_STRIDE`-th vertex of the head, by each
    vertex's main bone."""
    skeleton = model.skeleton
    arms = np.zeros(len(skeleton), dtype=bool)
    for side in ("L", "P"):
        for bone in ("Paze", "Zapesti"):  # an arm without an upper-arm bone: its hand
            if f"{side}{bone}" in skeleton.names:
                arms |= _subtree(skeleton, skeleton.index(f"{side}{bone}"))
                break
    head = (_subtree(skeleton, skeleton.index("Hlava")) if "Hlava" in skeleton.names
            else np.zeros(len(skeleton), dtype=bool))
    parts = []
    for mesh in model.meshes:
        for sub in mesh.submeshes:
            ids = np.asarray(sub.influence_bones)
            if ids.shape[1] == 0 or len(ids) == 0:
                continue
            w = np.where(ids >= 0, np.asarray(sub.influence_weights, dtype=np.float64), -1.0)
            top = ids[np.arange(len(ids)), np.argmax(w, axis=1)]
            ok = top >= 0
            top = np.maximum(top, 0)
            on_head = ok & head[top] & ~arms[top]
            on_head &= np.cumsum(on_head) % _HEAD_STRIDE == 1
            keep = np.nonzero((ok & arms[top]) | on_head)[0]
            if len(keep):
                parts.append(_vertex_subset(sub, keep))
    return parts


def hand_reach(model, poses, step: int = 1, *, edges: np.ndarray | None = None) -> SigningReach:
    """Where the arms (every vertex to the fingertips) and the head go over ``poses``, by CPU
    skinning: ``(n, n_bones, 4)`` keyframe-relative poses (e.g. ``timeline.sample(fps)``) or
    an iterable of such chunks (a long text in bounded memory); every ``step``-th pose of
    each array is used.

    For :meth:`Camera.preset`'s ``hand_reach``: its ``signing`` framing then shows every
    fingertip of that signing. ``edges`` (``(k, 3)``, the :func:`frame_edges` of the camera
    to be fitted) make that fit exact; the default measures those of every preset at 16:9.
    A camera whose edges were not measured is fitted to the reach's box, which holds every
    vertex but wastes some of the picture.

    Raises:
        OptionError: the model has no arm or head vertices, or no poses were given.
    """
    from ..character.kinematics import pose_transforms
    from ..character.skinning import blend_matrices

    skeleton = model.skeleton
    scale = float(getattr(model, "scale", 1.0) or 1.0)
    parts = [(part, np.asarray(part.positions, dtype=np.float64)) for part in _moving_parts(model)]
    # Without a camera named, the edges of every preset's camera at 16:9 (the default size)
    # are measured: a 16:9 preset fitted with this reach is fitted exactly.
    edges = (_preset_edges() if edges is None
             else np.asarray(edges, dtype=np.float64).reshape(-1, 3))
    # The box's six directions and the frame's edges in one product per frame.
    dirs = np.concatenate([np.eye(3), -np.eye(3)] + ([edges] if edges is not None else []))
    best = np.full(len(dirs), -np.inf)
    chunks = [poses] if isinstance(poses, np.ndarray) else poses
    for chunk in chunks:
        chunk = np.asarray(chunk, dtype=np.float64)[::max(1, int(step))]
        for start in range(0, len(chunk), 64):
            transforms = pose_transforms(skeleton, chunk[start:start + 64])
            for m in transforms:
                for part, p in parts:
                    b = blend_matrices(part, m)  # positions only: no normals needed here
                    pos = np.einsum("vij,vj->vi", b[..., :3], p) + b[..., 3]
                    best = np.maximum(best, (pos * scale @ dirs.T).max(axis=0))
    if not parts or not np.all(np.isfinite(best)):
        raise OptionError("hand reach: the model has no arm or head vertices, or no poses "
                          "were given")
    return SigningReach(-best[3:6], best[:3], edges, best[6:])


def _preset_edges() -> np.ndarray:
    """``(k, 3)`` the :func:`frame_edges` of every preset's camera at 16:9, each once."""
    edges = np.concatenate([frame_edges(name) for name in PRESETS])
    return np.unique(np.round(edges, 12), axis=0)


def _vertex_subset(sub, keep: np.ndarray):
    """The submesh reduced to the vertices ``keep`` (their influences only; no faces)."""
    import dataclasses

    return dataclasses.replace(
        sub, positions=np.asarray(sub.positions)[keep], normals=np.asarray(sub.normals)[keep],
        influence_bones=np.asarray(sub.influence_bones)[keep],
        influence_weights=np.asarray(sub.influence_weights)[keep])


#: A reach of no points: :func:`framing_box`'s signing box of the body alone.
_EMPTY_REACH = (np.full(3, np.inf), np.full(3, -np.inf))


def _scaled(lo: np.ndarray, hi: np.ndarray, scale: float) -> FramingBox:
    lo, hi = np.asarray(lo, float) * scale, np.asarray(hi, float) * scale
    return FramingBox(np.minimum(lo, hi), np.maximum(lo, hi))
