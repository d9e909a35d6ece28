"""Anna's body, made of parts: hands first, then arms, torso, head and face, legs.

Only the right side and the midline are modelled; :func:`build_parts` mirrors the right side
into the left one (positions x → −x, faces reversed, bones renamed), which keeps the two
sides exact mirror images. Sizes follow reference/anatomy.md (stature 1.70 m). Every part is
weighted to the bones that carry it (``geometry.chain_weights``) and to no bone of another
limb.
"""

from __future__ import annotations

import numpy as np

from ..bones import mirror_name
from .geometry import Joint, Part, chain_weights, rigid, smoothstep, tube
from .skeleton import HAND, MIRROR, BoneSpec

__all__ = ["build_parts", "CUFF_ABOVE_WRIST", "CUFF_TAPER", "CUFF_EASE"]

#: Where the sleeve ends: metres above the wrist joint, along the forearm.
CUFF_ABOVE_WRIST = 0.03
#: Length over which the sleeve narrows from its loose cut to the fitted cuff (m).
CUFF_TAPER = 0.06
#: Room between the fitted cuff and the skin under it (m).
CUFF_EASE = 0.003


def _straight_frames(axis: np.ndarray, a_hint: np.ndarray, m: int) -> np.ndarray:
    """``(m, 3, 3)`` identical ring frames: columns A (≈ a_hint), B, T = axis."""
    t = np.asarray(axis, float) / np.linalg.norm(axis)
    a = np.asarray(a_hint, float) - np.dot(a_hint, t) * t
    a /= np.linalg.norm(a)
    b = np.cross(t, a)
    return np.broadcast_to(np.stack([a, b, t], axis=1), (m, 3, 3)).copy()


def _cap_stations(length: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Offsets and radius scales of ``n`` rings rounding a tube end over ``length``."""
    ang = np.linspace(0.0, np.pi / 2, n + 1)[1:]
    return length * np.sin(ang), np.cos(ang)


class _Builder:
    def __init__(self, specs: list[BoneSpec]):
        self.spec = {s.name: s for s in specs}
        self.parts: list[Part] = []
        self.mirrored: list[bool] = []

    def add(self, part: Part, mirror: bool = True) -> Part:
        """Keep ``part``; ``mirror``: it is on the right and gets a left twin."""
        self.parts.append(part)
        self.mirrored.append(mirror)
        return part

    def joint(self, name: str, band: float) -> Joint:
        s = self.spec[name]
        return Joint(s.joint, s.frame[:, 1], band, s.parent, name)

    # ------------------------------------------------------------------------ hands

    def hand_to_world(self, p: np.ndarray) -> np.ndarray:
        w = self.spec["PZapesti"]
        return w.joint + np.asarray(p, float) @ w.frame.T

    def palm(self) -> None:
        hand = self.spec["PZapesti"].frame
        hx, hy, hz = hand[:, 0], hand[:, 1], hand[:, 2]
        n_around = 32
        # t < 0: the forearm's skin runs on under the sleeve (its cuff ends CUFF_ABOVE_WRIST
        # above the wrist) far enough that the open end of the skin never shows
        t = np.concatenate([[-0.25, -0.14, -0.06], np.linspace(0.0, 1.0, 22),
                            [1.04, 1.075, 1.10]])
        # palm half-width (toward the thumb / little finger), dorsal and palmar depth
        st = np.array([0.0, 0.20, 0.32, 0.45, 0.70, 1.0])
        half_w = np.array([0.0240, 0.0262, 0.0320, 0.0395, 0.0420, 0.0420])
        dorsal = np.array([0.0160, 0.0135, 0.0115, 0.0110, 0.0110, 0.0108])
        palmar = np.array([0.0160, 0.0150, 0.0160, 0.0155, 0.0135, 0.0105])
        close = np.array([1.0, 0.8, 0.45, 0.0])
        hy0 = -0.040
        phi = 2.0 * np.pi * np.arange(n_around) / n_around
        c, s = np.cos(phi), np.sin(phi)
        cx = np.sign(c) * np.abs(c) ** (2.0 / 2.6)
        sz = np.sign(s) * np.abs(s) ** (2.0 / 2.3)
        pts = np.zeros((len(t), n_around, 3))
        knuckle_x = np.array([-0.045, -0.0265, -0.0095, 0.0085, 0.0265, 0.045])
        knuckle_y = np.array([0.0700, 0.0835, 0.0955, 0.1000, 0.0955, 0.0860]) - 0.008
        for i, ti in enumerate(t):
            tt = min(max(ti, 0.0), 1.0)
            scale = 1.0 if ti <= 1.0 else close[min(int(round((ti - 1.0) / 0.035)), 3)]
            w = np.interp(tt, st, half_w) * (1.0 if ti <= 1.0 else 0.85 + 0.15 * scale)
            d = np.interp(tt, st, dorsal) * scale
            pl = np.interp(tt, st, palmar) * scale
            x = w * cx
            z = np.where(sz > 0, pl * sz, d * sz)
            y_end = np.interp(x, knuckle_x, knuckle_y)
            y = hy0 + tt * (y_end - hy0) + (ti - tt) * (0.05 if ti > 1.0 else 0.13)
            # the palm's pads: the thenar (thumb side, toward the wrist), the hypothenar
            # (little-finger side) and a hollow between them
            u = x / w
            pads = (0.0075 * np.exp(-((u - 0.55) / 0.40) ** 2 - ((y - 0.030) / 0.028) ** 2)
                    + 0.0040 * np.exp(-((u + 0.60) / 0.35) ** 2 - ((y - 0.045) / 0.030) ** 2)
                    - 0.0020 * np.exp(-(u / 0.35) ** 2 - ((y - 0.055) / 0.020) ** 2))
            z = z + np.where(sz > 0, pads * sz * scale, 0.0)
            pts[i] = (x[:, None] * hx + y[:, None] * hy + z[:, None] * hz)
        wrist = self.spec["PZapesti"].joint
        part = Part("skin", wrist + pts.reshape(-1, 3), _ring_faces(len(t), n_around))
        # rings run from the thumb side toward the palm: hx × hz = −hy, so the faces as
        # built point inward; reverse them
        part.faces = part.faces[:, [0, 2, 1]]
        part = _drop_degenerate(part)
        # what the sleeve's cuff must hold (``sleeve`` fits the cuff around it)
        self.forearm_skin = part.positions.copy()
        self.add(chain_weights(part, "PPredlokti", [self.joint("PZapesti", 0.022)]))

    def finger(self, finger: str) -> None:
        names = [f"P{finger}{j}" for j in "ABC"]
        a = self.spec[names[0]]
        seg = np.array([self.spec[n].length for n in names])
        r0 = HAND.radius[finger]
        hx, hy, hz = a.frame[:, 0], a.frame[:, 1], a.frame[:, 2]
        joints_s = np.concatenate([[0.0], np.cumsum(seg)])  # MCP, PIP, DIP, tip
        length = joints_s[-1]
        # radius along the finger (sideways), thickness is 0.86 of it
        prof_s = [-0.016, 0.0, 0.5 * seg[0], joints_s[1], joints_s[1] + 0.5 * seg[1],
                  joints_s[2], length - 0.006, length]
        prof_r = np.array([1.12, 1.0, 0.93, 0.90, 0.85, 0.82, 0.80, 0.78]) * r0
        stations = [-0.016, -0.010, -0.006]
        for k in range(3):
            j = joints_s[k]
            band = min(r0, 0.42 * seg[k], 0.42 * seg[k - 1] if k else r0)
            stations += [j - band, j - 0.5 * band, j - 0.12 * band, j + 0.12 * band,
                         j + 0.5 * band, j + band]
            stations.append(j + 0.5 * seg[k])
        stations = np.array(sorted(stations))
        stations = stations[stations < length - 0.0065]
        cap_off, cap_scale = _cap_stations(0.0075, 6)
        s_all = np.concatenate([stations, length - 0.0075 + cap_off])
        scale = np.concatenate([np.ones(len(stations)), cap_scale])
        r = np.interp(np.minimum(s_all, length - 0.0075), prof_s, prof_r) * scale
        n_around = 16
        phi = 2.0 * np.pi * np.arange(n_around) / n_around
        _c, s = np.cos(phi), np.sin(phi)
        radii = np.zeros((len(s_all), n_around, 2))
        for i, si in enumerate(s_all):
            # knuckle bulge on the back (−hz), crease on the palm (+hz) at each joint
            bump = sum(np.exp(-((si - joints_s[k]) / (0.35 * r0)) ** 2) for k in range(3))
            back = 1.0 + 0.10 * bump
            front = 1.0 - 0.07 * bump
            pad = 1.0 + 0.10 * np.exp(-((si - (length - 0.008)) / 0.006) ** 2)
            radii[i, :, 0] = r[i]
            # ring B is the back of the finger (−hz): sin φ > 0 is dorsal
            radii[i, :, 1] = 0.86 * r[i] * np.where(s > 0, back, front * pad)
        centres = a.joint + s_all[:, None] * hy + (0.0008 * np.ones_like(s_all))[:, None] * hz
        frames = np.broadcast_to(np.stack([hx, hz, hy], axis=1), (len(s_all), 3, 3))
        # A × B must equal T: hx × hz = −hy, so run the ring the other way round.
        part = tube("skin", centres, frames * np.array([1.0, -1.0, 1.0]), radii, n_around)
        joints = [self.joint(names[k], min(r0, 0.42 * seg[k], 0.42 * seg[k - 1] if k else r0))
                  for k in (1, 2)]
        base_band = 0.9 * r0
        chain = [Joint(a.joint, hy, base_band, "PZapesti", names[0])] + joints
        self.add(chain_weights(part, "PZapesti", chain))
        self.nail(names[2], a.joint + joints_s[2] * hy, seg[2], r0 * 0.80, hx, hy, hz)

    def nail(self, bone: str, start: np.ndarray, seg: float, r: float, hx, hy, hz) -> None:
        """A nail plate on the back of the distal segment, slightly proud of the skin."""
        u = np.linspace(0.0, 1.0, 8)
        ang = np.linspace(-0.85, 0.85, 9)  # around the back of the finger
        uu, aa = np.meshgrid(u, ang, indexing="ij")
        # a rounded cuticle: the plate starts further out at its sides
        start_s = 0.30 * seg + 0.0025 * (aa / 0.85) ** 2
        ss = start_s + uu * (seg - 0.0016 - start_s)
        rr = r * 1.04 + 0.0005
        # proud of the skin by about half a millimetre everywhere (depth precision at a
        # waist-up framing needs it)
        lift = 0.88 * rr * np.cos(aa) + 0.0005
        # the free edge curls a little over the tip
        tip = np.clip((ss - (seg - 0.004)) / 0.002, 0.0, 1.0)
        pts = (start + ss[..., None] * hy - (lift * (1.0 - 0.25 * tip))[..., None] * hz
               + (rr * np.sin(aa))[..., None] * hx)
        idx = np.arange(pts.shape[0] * pts.shape[1]).reshape(pts.shape[:2])
        f1 = np.stack([idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:]], -1).reshape(-1, 3)
        f2 = np.stack([idx[:-1, :-1], idx[1:, 1:], idx[:-1, 1:]], -1).reshape(-1, 3)
        part = Part("nail", pts.reshape(-1, 3), np.concatenate([f1, f2]))
        _orient_outward(part, -hz)
        self.add(rigid(part, bone))

    def thumb(self) -> None:
        names = [f"PPalec{j}" for j in "ABC"]
        a = self.spec[names[0]]
        x, y, z = a.frame[:, 0], a.frame[:, 1], a.frame[:, 2]
        seg = np.array([self.spec[n].length for n in names])
        joints_s = np.concatenate([[0.0], np.cumsum(seg)])
        length = joints_s[-1]
        r0 = HAND.thumb_radius
        prof_s = [-0.012, 0.0, 0.018, joints_s[1], joints_s[1] + 0.5 * seg[1], joints_s[2],
                  length - 0.007, length]
        prof_r = np.array([1.15, 1.45, 1.45, 1.0, 0.95, 0.92, 0.88, 0.86]) * r0
        stations = [-0.012, -0.006, 0.0, 0.009, 0.018, 0.030]
        for k in (1, 2):
            j = joints_s[k]
            band = min(r0, 0.42 * seg[k])
            stations += [j - band, j - 0.5 * band, j - 0.12 * band, j + 0.12 * band,
                         j + 0.5 * band, j + band, j + 0.5 * seg[k]]
        stations = np.array(sorted(stations))
        stations = stations[stations < length - 0.0075]
        cap_off, cap_scale = _cap_stations(0.0085, 6)
        s_all = np.concatenate([stations, length - 0.0085 + cap_off])
        scale = np.concatenate([np.ones(len(stations)), cap_scale])
        r = np.interp(np.minimum(s_all, length - 0.0085), prof_s, prof_r) * scale
        n_around = 16
        phi = 2.0 * np.pi * np.arange(n_around) / n_around
        s = np.sin(phi)
        radii = np.zeros((len(s_all), n_around, 2))
        for i, si in enumerate(s_all):
            bump = sum(np.exp(-((si - joints_s[k]) / (0.35 * r0)) ** 2) for k in (1, 2))
            # the thenar pad: the metacarpal's palmar side is a thick muscle
            thenar = 1.0 + 0.75 * np.exp(-((si - 0.015) / 0.020) ** 2)
            pad = 1.0 + 0.12 * np.exp(-((si - (length - 0.009)) / 0.007) ** 2)
            radii[i, :, 0] = r[i]
            # ring B is the back of the thumb (−z): sin φ < 0 is the pad side
            radii[i, :, 1] = 0.84 * r[i] * np.where(s < 0, thenar * pad * (1 - 0.06 * bump),
                                                     1 + 0.08 * bump)
        centres = a.joint + s_all[:, None] * y
        frames = np.broadcast_to(np.stack([x, -z, y], axis=1), (len(s_all), 3, 3))
        part = tube("skin", centres, frames, radii, n_around)
        chain = [Joint(a.joint, y, 0.016, "PZapesti", names[0])]
        chain += [self.joint(names[k], min(r0, 0.42 * seg[k])) for k in (1, 2)]
        self.add(chain_weights(part, "PZapesti", chain))
        self.nail(names[2], a.joint + joints_s[2] * y, seg[2], r0 * 0.86, x, y, z)

    # ------------------------------------------------------------------------ arm, torso

    def sleeve(self) -> None:
        sh = self.spec["PPaze"]
        el = self.spec["PPredlokti"]
        down = sh.frame[:, 1]
        upper, fore = sh.length, el.length
        total = upper + fore
        # The cuff ends above the wrist, not at it: a hand bent to its limits (flexion 75°,
        # deviation 30°) swings the skin beside the joint up to about 2 cm back along the
        # forearm, and a cuff nearer the joint would close over it (issue 15).
        cuff = total - CUFF_ABOVE_WRIST
        prof_s = [0.0, 0.05, 0.12, 0.22, upper - 0.02, upper, upper + 0.04, upper + 0.10,
                  upper + 0.18, cuff]
        # a (across the body) and b (front to back) half-extents of the loose sleeve
        prof_a = [0.046, 0.044, 0.040, 0.038, 0.037, 0.037, 0.038, 0.036, 0.031, 0.0285]
        prof_b = [0.047, 0.046, 0.043, 0.041, 0.040, 0.040, 0.039, 0.038, 0.035, 0.0345]
        stations = list(np.linspace(0.0, upper - 0.06, 9)) + list(
            np.linspace(upper + 0.06, cuff - CUFF_TAPER, 7))
        stations += [cuff - d for d in (0.06, 0.045, 0.032, 0.022, 0.014, 0.008, 0.004, 0.0)]
        for j in (0.0, upper):
            stations += [j + d for d in (-0.04, -0.02, -0.005, 0.005, 0.02, 0.04)]
        stations = np.array(sorted(set(np.round(stations, 6))))
        stations = stations[stations >= 0.0]
        cap_off, cap_scale = _cap_stations(0.024, 8)
        top_s = -cap_off[::-1]
        top_scale = cap_scale[::-1]
        s_all = np.concatenate([top_s, stations, [cuff + 0.0005, cuff + 0.001]])
        scale = np.concatenate([top_scale, np.ones(len(stations)), [0.7, 0.0]])
        ra = np.interp(np.clip(s_all, 0, cuff), prof_s, prof_a)
        rb = np.interp(np.clip(s_all, 0, cuff), prof_s, prof_b)
        frames = _straight_frames(down, np.array([1.0, 0.0, 0.0]), len(s_all))
        axis_a, axis_b = frames[0, :, 0], frames[0, :, 1]
        # elbow points back (+y): the forearm sits a little in front of the upper arm's axis
        off = np.clip((s_all - upper) / 0.1, 0, 1)[:, None] * (-0.004 * np.array([0., 1., 0.]))
        # The fitted cuff: over its last CUFF_TAPER the sleeve closes in to the skin it covers,
        # an ellipse around the forearm's skin there (centred on it) plus CUFF_EASE of cloth.
        fa, fb, fc = self._cuff_fit(sh.joint, down, axis_a, axis_b, cuff)
        k = smoothstep((s_all - (cuff - CUFF_TAPER)) / CUFF_TAPER)
        ra = ((1.0 - k) * ra + k * fa) * scale
        rb = ((1.0 - k) * rb + k * fb) * scale
        off = (1.0 - k)[:, None] * off + k[:, None] * fc
        centres = sh.joint + s_all[:, None] * down + off
        part = tube("top", centres, frames, np.stack([ra, rb], -1), 28)
        joints = [Joint(sh.joint, down, 0.03, "PRameno", "PPaze"),
                  Joint(el.joint, down, 0.04, "PPaze", "PPredlokti")]
        chain_weights(part, "PRameno", joints)
        # Above the joint the sleeve rides on the shoulder girdle; where it lies close to the
        # girdle's own axis (inside the trunk) a share of the arm would swing it far from it.
        rm = self.spec["PRameno"]
        rel = part.positions - rm.joint
        axis = rm.frame[:, 1]
        d = np.linalg.norm(rel - np.outer(rel @ axis, axis), axis=1)
        on_girdle = part.bones[:, 0] == "PRameno"
        keep = smoothstep((d - 0.012) / 0.02)
        moved = on_girdle & (part.weights[:, 1] > 0)
        part.weights[moved, 1] *= keep[moved]
        part.weights[moved, 0] = 1.0 - part.weights[moved, 1]
        self.add(part)

    def _cuff_fit(self, origin, down, axis_a, axis_b, cuff):
        """Half-extents ``(a, b)`` and centre offset ``(3,)`` of an ellipse that holds the
        forearm's skin over the last CUFF_TAPER of the sleeve with CUFF_EASE to spare."""
        p = self.forearm_skin - origin
        s = p @ down
        near = p[(s >= cuff - CUFF_TAPER) & (s <= cuff + 0.002)]
        pa, pb = near @ axis_a, near @ axis_b
        ca, cb = 0.5 * (pa.max() + pa.min()), 0.5 * (pb.max() + pb.min())
        ha, hb = 0.5 * (pa.max() - pa.min()), 0.5 * (pb.max() - pb.min())
        # the skin's section is boxier than an ellipse: grow the ellipse until it holds it
        grow = float(np.sqrt(np.max(((pa - ca) / ha) ** 2 + ((pb - cb) / hb) ** 2)))
        return grow * ha + CUFF_EASE, grow * hb + CUFF_EASE, ca * axis_a + cb * axis_b

    def torso(self) -> None:
        # the top rings rise from the shoulder caps to the neck: the trapezius slope
        z = [0.90, 0.96, 1.04, 1.10, 1.17, 1.24, 1.31, 1.36, 1.395, 1.418, 1.436, 1.452, 1.465,
             1.475]
        a = [0.158, 0.160, 0.146, 0.136, 0.140, 0.148, 0.154, 0.160, 0.166, 0.160, 0.128,
             0.092, 0.064, 0.052]
        b = [0.100, 0.098, 0.090, 0.088, 0.096, 0.106, 0.106, 0.098, 0.086, 0.074, 0.064,
             0.056, 0.050, 0.046]
        cy = [0.0, 0.0, 0.004, 0.006, 0.0, -0.008, -0.008, -0.002, 0.004, 0.008, 0.010, 0.012,
              0.012, 0.012]
        ex = [2.6, 2.6, 2.5, 2.4, 2.4, 2.5, 2.6, 2.7, 2.8, 2.8, 2.7, 2.4, 2.2, 2.0]
        zs = np.concatenate([np.linspace(0.90, 1.36, 24), np.linspace(1.372, 1.475, 10)])
        m = len(zs)
        centres = np.stack([np.zeros(m), np.interp(zs, z, cy), zs], -1)
        frames = _straight_frames(np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0]), m)
        radii = np.stack([np.interp(zs, z, a), np.interp(zs, z, b)], -1)
        part = tube("top", centres, frames, radii, 48, np.interp(zs, z, ex))
        # neckline: close the top inward so that no gap shows around the neck
        part = _close_end(part, 48)
        joints = [self.joint("Zada", 0.06), self.joint("Krk", 0.03)]
        chain_weights(part, "Panev", joints)
        p = part.positions
        for sign, bone in ((-1.0, "PRameno"), (1.0, "LRameno")):
            # the top of the trunk beside the neck rides with the shoulder girdle
            share = 0.6 * smoothstep((sign * p[:, 0] - 0.07) / 0.08) * \
                smoothstep((p[:, 2] - 1.30) / 0.08)
            _blend_to(part, share, bone)
        self.add(part, mirror=False)

    def neck(self) -> None:
        zs = np.linspace(1.40, 1.62, 14)
        m = len(zs)
        cy = np.interp(zs, [1.40, 1.50, 1.62], [0.012, 0.010, 0.016])
        centres = np.stack([np.zeros(m), cy, zs], -1)
        frames = _straight_frames(np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0]), m)
        ra = np.interp(zs, [1.40, 1.47, 1.55, 1.62], [0.058, 0.052, 0.048, 0.048])
        rb = np.interp(zs, [1.40, 1.47, 1.55, 1.62], [0.054, 0.050, 0.046, 0.046])
        part = tube("skin", centres, frames, np.stack([ra, rb], -1), 28)
        chain_weights(part, "Zada", [self.joint("Krk", 0.03), self.joint("Hlava", 0.04)])
        self.add(part, mirror=False)

    def hips_and_legs(self) -> None:
        zs = np.linspace(0.78, 1.00, 10)
        m = len(zs)
        centres = np.stack([np.zeros(m), np.full(m, 0.004), zs], -1)
        frames = _straight_frames(np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0]), m)
        ra = np.interp(zs, [0.78, 0.86, 0.92, 1.00], [0.150, 0.162, 0.164, 0.154])
        rb = np.interp(zs, [0.78, 0.86, 0.92, 1.00], [0.090, 0.102, 0.104, 0.098])
        part = _close_end(tube("trousers", centres, frames, np.stack([ra, rb], -1), 48, 2.6),
                          48, at_start=True)
        self.add(rigid(part, "Panev"), mirror=False)
        # a plain leg: thigh, knee, calf, ankle, then a shoe
        zs = np.array([0.86, 0.78, 0.66, 0.55, 0.50, 0.44, 0.34, 0.22, 0.12, 0.07])
        rad = np.array([0.078, 0.074, 0.064, 0.053, 0.050, 0.052, 0.050, 0.040, 0.034, 0.034])
        xs = np.interp(zs, [0.07, 0.50, 0.86], [-0.105, -0.100, -0.092])
        m = len(zs)
        centres = np.stack([xs, np.full(m, 0.005), zs], -1)
        frames = _straight_frames(np.array([0.0, 0.0, -1.0]), np.array([-1.0, 0.0, 0.0]), m)
        leg = tube("trousers", centres, frames, np.stack([rad, rad * 1.02], -1), 24)
        self.add(rigid(leg, "Panev"))
        ys = np.array([0.060, 0.055, 0.030, -0.04, -0.10, -0.135, -0.150])
        hw = np.array([0.0, 0.036, 0.040, 0.044, 0.043, 0.030, 0.0])
        hh = np.array([0.0, 0.045, 0.050, 0.040, 0.030, 0.022, 0.0])
        cz = np.array([0.050, 0.050, 0.050, 0.040, 0.032, 0.028, 0.030])
        m = len(ys)
        centres = np.stack([np.full(m, -0.105), ys, cz], -1)
        frames = _straight_frames(np.array([0.0, -1.0, 0.0]), np.array([-1.0, 0.0, 0.0]), m)
        shoe = tube("shoes", centres, frames, np.stack([hw, hh], -1), 24, 3.0)
        shoe.positions[:, 2] = np.maximum(shoe.positions[:, 2], 0.0)
        self.add(rigid(shoe, "Panev"))

    # ------------------------------------------------------------------------ head

    def head(self) -> None:
        add_head(self)


def _ring_faces(m: int, n: int) -> np.ndarray:
    idx = np.arange(m * n).reshape(m, n)
    i0, i1 = idx[:-1], np.roll(idx, -1, axis=1)[:-1]
    j0, j1 = idx[1:], np.roll(idx, -1, axis=1)[1:]
    return np.concatenate([np.stack([i0, i1, j1], -1).reshape(-1, 3),
                           np.stack([i0, j1, j0], -1).reshape(-1, 3)])


def _drop_degenerate(part: Part) -> Part:
    p, f = part.positions, part.faces
    area = np.linalg.norm(np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]]), axis=1)
    part.faces = f[area > 1e-14]
    return part


def _close_end(part: Part, n_around: int, at_start: bool = False) -> Part:
    """Close a tube's last (or first) ring with a fan around its centre."""
    p = part.positions
    ring = np.arange(n_around) if at_start else np.arange(len(p) - n_around, len(p))
    centre = p[ring].mean(axis=0)
    part.positions = np.concatenate([p, centre[None]])
    c = len(p)
    nxt = np.roll(ring, -1)
    fan = np.stack([ring, np.full(n_around, c), nxt], -1) if at_start else \
        np.stack([ring, nxt, np.full(n_around, c)], -1)
    part.faces = np.concatenate([part.faces, fan])
    part.bones = np.concatenate([part.bones, np.full((1, 4), "", dtype=object)])
    part.weights = np.concatenate([part.weights, np.zeros((1, 4))])
    return part


def _orient_outward(part: Part, outward: np.ndarray) -> None:
    """Flip the faces of an open patch so that its normals face ``outward``."""
    p, f = part.positions, part.faces
    fn = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    if np.sum(fn @ outward) < 0.0:
        part.faces = f[:, [0, 2, 1]]


def _blend_to(part: Part, share: np.ndarray, bone: str) -> None:
    """Move ``share`` of each vertex's weight to ``bone`` (as a third influence at most)."""
    for v in np.nonzero(share > 1e-3)[0]:
        keep = 1.0 - share[v]
        part.weights[v] *= keep
        slot = int(np.count_nonzero(part.bones[v] != ""))
        part.bones[v, slot] = bone
        part.weights[v, slot] = share[v]


def _mirror_part(part: Part) -> Part:
    bones = np.vectorize(lambda b: mirror_name(b) if b else b, otypes=[object])(part.bones)
    out = Part(part.material, part.positions @ MIRROR.T, part.faces[:, [0, 2, 1]].copy(),
               bones, part.weights.copy())
    if part.normals is not None:
        out.normals = part.normals @ MIRROR.T
    return out


def add_head(builder: _Builder) -> None:
    from .face import build_face

    for part, mirror in build_face(builder.spec):
        builder.add(part, mirror)


def build_parts(specs: list[BoneSpec]) -> list[Part]:
    """Every part of the body, left side mirrored from the right; normals computed."""
    b = _Builder(specs)
    b.palm()
    for f in HAND.fingers:
        b.finger(f)
    b.thumb()
    b.sleeve()
    b.torso()
    b.neck()
    b.hips_and_legs()
    b.head()
    out: list[Part] = []
    for part, mirror in zip(b.parts, b.mirrored, strict=True):
        if part.normals is None:
            part.compute_normals()
        out.append(part)
        if mirror:
            out.append(_mirror_part(part))
    return out
