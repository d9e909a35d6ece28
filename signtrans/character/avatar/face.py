"""Anna's head: skull and face surface, eyes, lids, brows, nose, lips, mouth, ears, hair.

The head surface is a deformed ellipsoid (a jaw taper, a flatter face, eye sockets, a mouth
opening); the features are separate small meshes placed on it. The jaw, the lips, the mouth
corners, the eyeballs, the upper lids and the brows are weighted to their bones (``Celist``,
``HorniRet``, ``DolniRet``, ``L/PKoutek``, ``L/POko``, ``L/PVicko``, ``L/POboci``) so that
mouthing, gaze, blinks and brow raises move them.
"""

from __future__ import annotations

import numpy as np

from .geometry import Part, rigid, smoothstep, tube
from .skeleton import BoneSpec

__all__ = ["build_face", "HEAD_CENTRE", "MOUTH_Z"]

HEAD_CENTRE = np.array([0.0, 0.006, 1.592])
HEAD_AXES = np.array([0.0745, 0.0975, 0.113])
MOUTH_Z = 1.5150
EYE_RADIUS = 0.0118


def _sphere_grid(n_rings: int, n_around: int, axis: np.ndarray, a_hint: np.ndarray,
                 extra_heights=()):
    """Unit-sphere points ``(n_rings + 2, n_around, 3)`` from the −axis pole to the +axis pole
    (pole rings collapsed), with their frame (A, B, T = axis) right-handed. ``extra_heights``
    adds rings at those heights along the axis (−1..1)."""
    t = axis / np.linalg.norm(axis)
    a = a_hint - np.dot(a_hint, t) * t
    a /= np.linalg.norm(a)
    b = np.cross(t, a)
    theta = np.linspace(np.pi, 0.0, n_rings + 2)  # angle from +axis
    if len(extra_heights):
        theta = np.sort(np.concatenate([theta, np.arccos(extra_heights)]))[::-1]
    phi = 2.0 * np.pi * np.arange(n_around) / n_around
    st, ct = np.sin(theta)[:, None, None], np.cos(theta)[:, None, None]
    ring = np.cos(phi)[:, None] * a + np.sin(phi)[:, None] * b
    return st * ring[None] + ct * t, theta


def _grid_part(material: str, pts: np.ndarray) -> Part:
    m, n = pts.shape[:2]
    idx = np.arange(m * n).reshape(m, n)
    i0, i1 = idx[:-1], np.roll(idx, -1, axis=1)[:-1]
    j0, j1 = idx[1:], np.roll(idx, -1, axis=1)[1:]
    faces = np.concatenate([np.stack([i0, i1, j1], -1).reshape(-1, 3),
                            np.stack([i0, j1, j0], -1).reshape(-1, 3)])
    p = pts.reshape(-1, 3)
    area = np.linalg.norm(np.cross(p[faces[:, 1]] - p[faces[:, 0]],
                                   p[faces[:, 2]] - p[faces[:, 0]]), axis=1)
    return Part(material, p, faces[area > 1e-14])


def _gauss(x, z, cx, cz, sx, sz):
    return np.exp(-(((x - cx) / sx) ** 2) - ((z - cz) / sz) ** 2)


def head_surface(unit: np.ndarray) -> np.ndarray:
    """Map unit-sphere directions ``(..., 3)`` to points of the head surface."""
    u = np.asarray(unit, float)
    X, Y, Z = u[..., 0], u[..., 1], u[..., 2]
    low = np.clip(-Z, 0.0, 1.0)
    # the jaw keeps its width down to the jaw angle, then narrows to the chin
    x = HEAD_AXES[0] * X * (1.0 - 0.30 * low ** 2.2) * (1.0 + 0.05 * np.exp(-((Z + 0.3) / 0.3) ** 2))
    front = Y < 0
    back_taper = 1.0 - 0.42 * low ** 1.3
    y_scale = np.where(front, 0.93 * (1.0 - 0.05 * np.clip(Z - 0.2, 0, 1)), back_taper)
    y = HEAD_AXES[1] * Y * y_scale
    # the chin comes forward a little and the face below the nose is a gentle muzzle
    z = HEAD_AXES[2] * Z * np.where(Z < 0, 1.03, 1.0)
    # The face hangs below the cranium in front: shear the lower head forward so that the
    # mouth and chin come out to the plane of the forehead (an ellipsoid alone gives a
    # receding, egg-like lower face).
    y = y - 0.080 * low ** 3
    p = np.stack([x, y, z], -1) + HEAD_CENTRE
    px, pz = p[..., 0], p[..., 2]
    fr = smoothstep(-Y / 0.5)
    muzzle = 0.0055 * _gauss(px, pz, 0.0, MOUTH_Z + 0.002, 0.026, 0.022)
    chin = 0.006 * _gauss(px, pz, 0.0, 1.484, 0.017, 0.011)
    socket = sum(0.0095 * _gauss(px, pz, ex, 1.583, 0.0155, 0.0105) for ex in (-0.0315, 0.0315))
    cheek = sum(0.003 * _gauss(px, pz, ex, 1.548, 0.02, 0.02) for ex in (-0.045, 0.045))
    p[..., 1] += fr * (-muzzle - chin + socket - cheek)
    return p


def _surface_y(head: np.ndarray, x: np.ndarray, z: np.ndarray) -> np.ndarray:
    """The front-most y of the head surface at points ``(x, z)`` (inverse-distance average)."""
    front = head[head[:, 1] < -0.03]
    out = np.zeros(len(x))
    for i, (xi, zi) in enumerate(zip(x, z, strict=True)):
        d2 = (front[:, 0] - xi) ** 2 + (front[:, 2] - zi) ** 2
        k = np.argsort(d2)[:4]
        w = 1.0 / (np.sqrt(d2[k]) + 1e-5)
        out[i] = np.sum(w * front[k, 1]) / np.sum(w)
    return out


def _curve_tube(material: str, pts: np.ndarray, up: np.ndarray, r_up: np.ndarray,
                r_out: np.ndarray, n_around: int) -> Part:
    """A tube along a polyline whose rings are ellipses (``r_up`` along ``up``)."""
    tangents = np.gradient(pts, axis=0)
    tangents /= np.linalg.norm(tangents, axis=1, keepdims=True)
    frames = np.zeros((len(pts), 3, 3))
    for i, t in enumerate(tangents):
        a = up - np.dot(up, t) * t
        a /= np.linalg.norm(a)
        frames[i] = np.stack([a, np.cross(t, a), t], axis=1)
    return tube(material, pts, frames, np.stack([r_up, r_out], -1), n_around)


def _jaw_share(p: np.ndarray) -> np.ndarray:
    """How much of a face vertex the jaw carries: the lower face in front of the hinge."""
    # broad bands: the cheeks stretch over the whole jaw instead of creasing at one line
    below = smoothstep((MOUTH_Z - 0.001 - p[:, 2]) / 0.022)
    # right under the lower lip the skin goes wholly with the jaw, or the lip, which the jaw
    # carries rigidly, slides back under the chin's skin when the mouth opens (mouthing)
    near = 1.0 - smoothstep((np.abs(p[:, 0]) - 0.016) / 0.02)
    under_lip = smoothstep((MOUTH_Z - 0.0005 - p[:, 2]) / 0.0015) * near
    ahead = smoothstep((0.004 - p[:, 1]) / 0.055)
    return np.maximum(below, under_lip) * ahead


def _weight_head(part: Part, share: np.ndarray, corner: np.ndarray | None = None,
                 lip: tuple[str, np.ndarray] | None = None) -> Part:
    """Weight a head part: ``share`` of each vertex to the jaw, ``corner`` to the mouth
    corner on its side, ``lip`` (bone, share) to a lip bone; the head keeps the rest.

    The corner takes its share of the whole vertex first, and the jaw and a lip bone share
    what is left, so the weights sum to one.
    """
    n = len(part.positions)
    corner = np.zeros(n) if corner is None else np.clip(corner, 0.0, 1.0)
    share = np.clip(share, 0.0, 1.0) * (1.0 - corner)
    lip_bone, lip_share = lip if lip is not None else ("", np.zeros(n))
    lip_share = np.clip(lip_share, 0.0, 1.0) * (1.0 - corner)
    if lip_bone == "DolniRet":  # the lower lip's bone rides on the jaw: it takes the jaw's part
        lip_share = np.minimum(lip_share, share)
        share = share - lip_share
    head = np.clip(1.0 - corner - share - lip_share, 0.0, 1.0)
    side = np.where(part.positions[:, 0] < 0.0, "PKoutek", "LKoutek")
    columns = [(np.full(n, "Hlava", dtype=object), head),
               (np.full(n, "Celist", dtype=object), share),
               (side.astype(object), corner),
               (np.full(n, lip_bone or "Hlava", dtype=object), lip_share)]
    part.bones[:, :] = ""
    part.weights[:, :] = 0.0
    slot = np.zeros(n, dtype=np.int64)
    for bone, w in columns:
        use = w > 1e-4
        rows = np.nonzero(use)[0]
        part.bones[rows, slot[rows]] = bone[rows]
        part.weights[rows, slot[rows]] = w[rows]
        slot[rows] += 1
    return part


def _corner_share(p: np.ndarray, reach: float) -> np.ndarray:
    """How much of a vertex near the mouth follows its mouth corner: one at the corner,
    fading over ``reach`` metres (the cheek and the lips stretch with it)."""
    d2 = (np.abs(p[:, 0]) - 0.0255) ** 2 + ((p[:, 2] - MOUTH_Z) * 1.3) ** 2
    front = smoothstep((-0.06 - p[:, 1]) / 0.02)
    return 0.9 * np.exp(-d2 / reach ** 2) * front


def build_face(spec: dict[str, BoneSpec]) -> list[tuple[Part, bool]]:
    """The head's parts as ``(part, mirror)``: ``mirror`` parts are the right-side feature
    whose left twin the caller makes."""
    out: list[tuple[Part, bool]] = []
    up = np.array([0.0, 0.0, 1.0])
    fwd = np.array([0.0, -1.0, 0.0])
    xaxis = np.array([1.0, 0.0, 0.0])

    # --- skull and face skin, with a mouth opening
    # two rings straddle the mouth line, so that the opening between them is a clean slot
    # (cutting faces out of the coarse grid would leave a saw-toothed hole)
    z_mouth = (MOUTH_Z - HEAD_CENTRE[2]) / (HEAD_AXES[2] * 1.03)
    slot = 0.0026 / (HEAD_AXES[2] * 1.03)
    unit, _ = _sphere_grid(44, 60, up, xaxis, (z_mouth - slot, z_mouth + slot))
    head_pts = head_surface(unit)
    head = _grid_part("skin", head_pts)
    p = head.positions
    uz = unit.reshape(-1, 3)[:, 2]
    in_slot = (np.abs(uz - z_mouth) < slot + 1e-9)[head.faces].all(axis=1)
    c = p[head.faces].mean(axis=1)
    mouth = in_slot & (np.abs(c[:, 0]) < 0.019) & (c[:, 1] < -0.06)
    head.faces = head.faces[~mouth]
    out.append((_weight_head(head, _jaw_share(p), _corner_share(p, 0.013)), False))
    surface = head.positions

    # --- mouth: a dark cavity behind the opening, lips around it
    cav_unit, _ = _sphere_grid(10, 24, up, xaxis)
    cav = cav_unit * np.array([0.021, 0.010, 0.009]) + np.array([0.0, -0.068, MOUTH_Z - 0.002])
    cavity = _grid_part("mouth", cav)
    out.append((_weight_head(cavity, smoothstep((MOUTH_Z - cavity.positions[:, 2]) / 0.008)),
                False))
    xs = np.linspace(-0.0255, 0.0255, 23)
    for lower in (False, True):
        bulge = np.sqrt(np.clip(1.0 - (xs / 0.0265) ** 2, 0.0, 1.0))
        if lower:
            # the lips meet along the mouth line, so the opening shows only when the jaw drops
            zc = MOUTH_Z - 0.0038 - 0.0010 * bulge
            r_up = 0.0001 + 0.0044 * bulge
            r_out = 0.0001 + 0.0044 * bulge
        else:
            cupid = 0.0009 * np.exp(-((np.abs(xs) - 0.006) / 0.004) ** 2)
            zc = MOUTH_Z + 0.0033 + 0.0010 * bulge + cupid
            r_up = 0.0001 + 0.0038 * bulge
            r_out = 0.0001 + 0.0036 * bulge
        yc = _surface_y(surface, xs, zc) + 0.0032 * bulge
        lip = _curve_tube("lips", np.stack([xs, yc, zc], -1), up, r_up, r_out, 14)
        lx = np.abs(lip.positions[:, 0])
        share = (1.0 - 0.5 * smoothstep((lx - 0.012) / 0.013)) \
            if lower else np.zeros(len(lip.positions))
        # the middle of each lip follows its lip bone; toward the corners the corner takes over
        middle = 1.0 - smoothstep((lx - 0.006) / 0.014)
        corner = 0.9 * smoothstep((lx - 0.008) / 0.0175)
        lip_bone = ("DolniRet", share * middle) if lower else ("HorniRet", middle)
        out.append((_weight_head(lip, share, corner, lip_bone), False))

    # --- nose: a ridge from the bridge to the tip, wings at its base
    s = np.linspace(0.0, 1.0, 16)
    zc = 1.588 - 0.050 * s
    yc = _surface_y(surface, np.zeros_like(s), zc) - (0.001 + 0.0105 * s ** 1.6)
    r_w = 0.0050 + 0.0080 * s ** 2
    r_d = 0.006 + 0.005 * s
    cap = np.array([0.6, 0.3, 0.0])
    centres = np.stack([np.zeros(19), np.concatenate([yc, yc[-1] + 0.004 * np.array([1, 2, 3])]),
                        np.concatenate([zc, zc[-1] - np.array([0.003, 0.005, 0.006])])], -1)
    frames = np.zeros((19, 3, 3))
    for i in range(19):
        t = np.array([0.0, -0.35, -1.0])
        t /= np.linalg.norm(t)
        a = xaxis
        frames[i] = np.stack([a, np.cross(t, a), t], axis=1)
    radii = np.stack([np.concatenate([r_w, r_w[-1] * cap]), np.concatenate([r_d, r_d[-1] * cap])], -1)
    out.append((rigid(tube("skin", centres, frames, radii, 20), "Hlava"), False))
    # a rounded tip over the end of the ridge
    tip_unit, _ = _sphere_grid(10, 20, up, xaxis)
    tip = tip_unit * np.array([0.0085, 0.0080, 0.0080]) + np.array([0.0, yc[-1] + 0.0035,
                                                                     zc[-1] + 0.0015])
    out.append((rigid(_grid_part("skin", tip), "Hlava"), False))
    for sx in (-1.0, 1.0):  # nostril wings
        wing_unit, _ = _sphere_grid(8, 16, up, xaxis)
        wing = wing_unit * np.array([0.0065, 0.0075, 0.0058]) + \
            np.array([sx * 0.0105, yc[-1] + 0.0085, zc[-1] + 0.0015])
        out.append((rigid(_grid_part("skin", wing), "Hlava"), False))

    # --- eyes (right side; mirrored by the caller): white, iris, pupil on one sphere
    eye = spec["PVicko"].joint
    eye_unit, theta = _sphere_grid(16, 24, fwd, xaxis)
    eye_pts = eye + EYE_RADIUS * eye_unit
    ball = _grid_part("eye", eye_pts)
    ring = np.repeat(np.arange(len(theta)), 24)
    ang = np.degrees(theta)[ring]
    fang = ang[ball.faces].max(axis=1)
    for material, lo, hi in (("eye", 34.0, 181.0), ("iris", 13.0, 34.0), ("pupil", -1.0, 13.0)):
        keep = (fang > lo) & (fang <= hi)
        piece = Part(material, ball.positions.copy(), ball.faces[keep])
        out.append((rigid(piece, "POko"), True))

    # --- lids: upper lid (moves with PVicko), lower lid (fixed), lash line
    for lid_bone, r, lo, hi in (("PVicko", EYE_RADIUS + 0.0011, 0.0, 66.0),
                                (None, EYE_RADIUS + 0.0005, 117.0, 180.0)):
        th_new = np.radians(np.linspace(lo, hi, 9))
        phi = 2.0 * np.pi * np.arange(24) / 24
        ring_dir = np.cos(phi)[:, None] * xaxis + np.sin(phi)[:, None] * np.cross(up, xaxis)
        pts = np.sin(th_new)[:, None, None] * ring_dir[None] + np.cos(th_new)[:, None, None] * up
        # rings ordered upward, so that the faces point out of the eye
        lid = _grid_part("skin", eye + r * pts[::-1])
        out.append((rigid(lid, lid_bone or "Hlava"), True))
        # the lid margin: a thin dark line of lashes along the visible edge
        edge_th = np.radians(hi if lo == 0.0 else lo)
        psi = np.radians(np.linspace(-80.0, 80.0, 17))
        edge_dir = np.sin(psi)[:, None] * xaxis + np.cos(psi)[:, None] * fwd
        edge = eye + (r + 0.0002) * (np.sin(edge_th) * edge_dir + np.cos(edge_th) * up)
        rr = np.full(len(psi), 0.00075 if lo == 0.0 else 0.0004)
        rr[[0, -1]] = 0.0
        lash = _curve_tube("brows", edge, fwd, rr, rr, 6)
        out.append((rigid(lash, lid_bone or "Hlava"), True))

    # --- brow (right side)
    bx = np.linspace(-0.0135, -0.052, 14)
    t = (bx - bx[0]) / (bx[-1] - bx[0])
    bz = 1.6015 + 0.0055 * np.sin(np.pi * np.clip(t * 0.9 + 0.05, 0, 1)) - 0.003 * t
    by = _surface_y(surface, bx, bz) - 0.0012
    r_up = 0.0018 * (1.0 - 0.55 * t) + 0.0006
    r_up[[0, -1]] *= 0.5
    brow = _curve_tube("brows", np.stack([bx, by, bz], -1), up, r_up, 0.0012 + 0 * r_up, 8)
    out.append((rigid(brow, "POboci"), True))

    # --- ear (right side): a flattened, slightly cupped shell tilted back
    ear_unit, _ = _sphere_grid(12, 24, np.array([-1.0, 0.0, 0.0]), up)
    ear = ear_unit * np.array([0.0075, 0.0165, 0.0285])
    tilt = np.radians(12.0)
    rot = np.array([[1, 0, 0], [0, np.cos(tilt), -np.sin(tilt)], [0, np.sin(tilt), np.cos(tilt)]])
    ear = ear @ rot.T + np.array([-0.0745, 0.010, 1.577])
    out.append((rigid(_grid_part("skin", ear), "Hlava"), True))

    # --- hair: a shell over the skull from the hairline up, and a bun at the back. Its own
    # grid runs from the hairline (a smooth curve, every vertex on it) to the crown, so the
    # hairline is not a staircase of the skin's facets.
    out.append((rigid(_hair(), "Hlava"), False))
    bun_unit, _ = _sphere_grid(14, 28, np.array([0.0, 1.0, 0.3]), xaxis)
    bun = bun_unit * np.array([0.036, 0.030, 0.034]) + np.array([0.0, 0.104, 1.612])
    out.append((rigid(_grid_part("hair", bun), "Hlava"), False))
    return out


def _hairline(y: np.ndarray) -> np.ndarray:
    """Height (unit-sphere z) of the hairline at a direction whose y is ``y``: high on the
    forehead, above the ears at the sides, low at the nape."""
    front = smoothstep(-y / 0.9)
    back = smoothstep(y / 0.9)
    return 0.44 * front + 0.08 * (1.0 - front - back) - 0.45 * back


def _hair() -> Part:
    n_around, n_rows = 60, 22
    phi = 2.0 * np.pi * np.arange(n_around) / n_around
    ring = np.stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)], -1)
    theta_line = np.arccos(_hairline(np.sin(phi)))
    k = np.linspace(0.0, 1.0, n_rows + 1)[:, None]
    theta = theta_line[None, :] * (1.0 - k)  # rows from the hairline (k=0) to the crown
    unit = np.sin(theta)[..., None] * ring[None] + np.cos(theta)[..., None] * np.array([0, 0, 1])
    surface = head_surface(unit)
    # offset straight out from the skull's centre: grid normals degenerate at the crown pole
    normals = surface - HEAD_CENTRE
    normals /= np.linalg.norm(normals, axis=-1, keepdims=True)
    # thickness: a fine edge at the hairline, full volume a little above it, more at the back
    rise = smoothstep(k / 0.18) * np.ones_like(theta)
    back = smoothstep(unit[..., 1] / 0.9)  # of the direction itself, so the crown is one point
    lift = 0.0009 + rise * (0.0085 + 0.006 * back)
    pts = surface + normals * lift[..., None]
    # rows run up from the hairline and each ring turns counter-clockwise about +z, so the
    # faces point outward as built
    return _grid_part("hair", pts)

