"""Quaternion and rotation helpers in the project's convention, vectorised over bones.

Convention (design §2): Hamilton quaternions, **scalar first** ``(w, x, y, z)``, active
rotation ``v' = q v q*``, composition ``parent ⊗ child`` (apply the child's rotation first).
Arrays of rotations have shape ``(..., 4)`` float64, ``w x y z``. scipy's ``Rotation`` is scalar
last; :func:`to_scipy` / :func:`from_scipy` convert. Cal3D files store the conjugate in
``x y z w`` order: :func:`from_cal3d` / :func:`to_cal3d` are the only crossing of that boundary.

Nothing here normalises silently except :func:`normalize`; the interpolators return unit
quaternions for unit inputs.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "IDENTITY",
    "identity",
    "multiply",
    "conjugate",
    "inverse",
    "normalize",
    "norm",
    "rotate",
    "to_matrix",
    "from_matrix",
    "from_axis_angle",
    "to_axis_angle",
    "angle_between",
    "canonical",
    "slerp",
    "to_scipy",
    "from_scipy",
    "from_cal3d",
    "to_cal3d",
    "from_euler",
]

IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])


def identity(n: int | tuple[int, ...] = ()) -> np.ndarray:
    """``(*n, 4)`` identity rotations, ``w x y z``."""
    shape = (n,) if isinstance(n, int) else tuple(n)
    q = np.zeros(shape + (4,))
    q[..., 0] = 1.0
    return q


def multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a ⊗ b`` of ``(..., 4)`` arrays (broadcasting): apply b, then a."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    # Component views by indexing, written into one output array: np.moveaxis and np.stack
    # cost more than the arithmetic for the small arrays the IK and the sequencer multiply
    # thousands of times.
    aw, ax, ay, az = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bw, bx, by, bz = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    # np.broadcast_shapes costs more than a small product: most products are of equal shapes
    out = np.empty(a.shape if a.shape == b.shape else np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = aw * bw - ax * bx - ay * by - az * bz
    out[..., 1] = aw * bx + ax * bw + ay * bz - az * by
    out[..., 2] = aw * by - ax * bz + ay * bw + az * bx
    out[..., 3] = aw * bz + ax * by - ay * bx + az * bw
    return out


def conjugate(q: np.ndarray) -> np.ndarray:
    """``(w, -x, -y, -z)``: the inverse rotation of a unit quaternion."""
    q = np.asarray(q, dtype=np.float64)
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def norm(q: np.ndarray) -> np.ndarray:
    """``(...,)`` Euclidean norm of each quaternion."""
    return np.linalg.norm(np.asarray(q, dtype=np.float64), axis=-1)


def inverse(q: np.ndarray) -> np.ndarray:
    """Multiplicative inverse ``q* / |q|²`` (equals the conjugate for unit quaternions)."""
    q = np.asarray(q, dtype=np.float64)
    return conjugate(q) / np.sum(q * q, axis=-1, keepdims=True)


def normalize(q: np.ndarray) -> np.ndarray:
    """Unit quaternions; raises ValueError for zero or non-finite ones."""
    q = np.asarray(q, dtype=np.float64)
    n = norm(q)
    if not np.all(np.isfinite(n)) or np.any(n == 0.0):
        raise ValueError("cannot normalise a zero or non-finite quaternion")
    return q / n[..., None]


def canonical(q: np.ndarray) -> np.ndarray:
    """The same rotations with ``w >= 0`` (q and -q are one rotation), for comparisons."""
    q = np.asarray(q, dtype=np.float64)
    return np.where(q[..., :1] < 0.0, -q, q)


def rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate ``(..., 3)`` vectors by ``(..., 4)`` unit quaternions: ``q v q*``."""
    q = np.asarray(q, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    w = q[..., :1]
    u = q[..., 1:]
    # v' = v + 2w (u × v) + 2 u × (u × v), the usual expansion of q v q* for |q| = 1
    t = 2.0 * _cross(u, v)
    return v + w * t + _cross(u, t)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a × b`` over the last axis; np.cross's axis handling dominates for small arrays,
    and so does np.stack's (written into one output array instead, as :func:`multiply`)."""
    ax, ay, az = a[..., 0], a[..., 1], a[..., 2]
    bx, by, bz = b[..., 0], b[..., 1], b[..., 2]
    # equal shapes and float64 (most calls) without asking numpy: both ask more than the
    # arithmetic of a small array costs
    same = a.shape == b.shape
    out = np.empty(a.shape if same else np.broadcast_shapes(a.shape, b.shape),
                   dtype=np.float64 if same and a.dtype == b.dtype == np.float64
                   else np.result_type(a, b))
    out[..., 0] = ay * bz - az * by
    out[..., 1] = az * bx - ax * bz
    out[..., 2] = ax * by - ay * bx
    return out


def to_matrix(q: np.ndarray) -> np.ndarray:
    """``(..., 3, 3)`` rotation matrices of ``(..., 4)`` unit quaternions (column vectors)."""
    q = np.asarray(q, dtype=np.float64)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    xx, yy, zz = x * x, y * y, z * z
    xy, xz, yz = x * y, x * z, y * z
    wx, wy, wz = w * x, w * y, w * z
    m = np.stack(
        [
            1 - 2 * (yy + zz), 2 * (xy - wz), 2 * (xz + wy),
            2 * (xy + wz), 1 - 2 * (xx + zz), 2 * (yz - wx),
            2 * (xz - wy), 2 * (yz + wx), 1 - 2 * (xx + yy),
        ],
        axis=-1,
    )
    return m.reshape(q.shape[:-1] + (3, 3))


def from_matrix(m: np.ndarray) -> np.ndarray:
    """``(..., 4)`` unit quaternions (``w >= 0``) of ``(..., 3, 3)`` rotation matrices."""
    from scipy.spatial.transform import Rotation

    m = np.asarray(m, dtype=np.float64)
    flat = m.reshape(-1, 3, 3)
    q = from_scipy(Rotation.from_matrix(flat).as_quat())
    return canonical(q).reshape(m.shape[:-2] + (4,))


def from_axis_angle(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotation by ``angle`` radians ``(...)`` about ``axis`` ``(..., 3)`` (normalised here)."""
    axis = np.asarray(axis, dtype=np.float64)
    angle = np.asarray(angle, dtype=np.float64)
    n = np.linalg.norm(axis, axis=-1, keepdims=True)
    if np.any(n == 0.0):
        raise ValueError("rotation axis must not be the zero vector")
    half = 0.5 * angle[..., None]
    return np.concatenate([np.cos(half), np.sin(half) * axis / n], axis=-1)


def to_axis_angle(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(axis (..., 3), angle (...))`` of unit quaternions, angle in ``[0, π]``."""
    q = canonical(q)
    s = np.linalg.norm(q[..., 1:], axis=-1)
    angle = 2.0 * np.arctan2(s, q[..., 0])
    axis = np.where(s[..., None] > 1e-12, q[..., 1:] / np.maximum(s, 1e-300)[..., None],
                    np.array([1.0, 0.0, 0.0]))
    return axis, angle


def angle_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Smallest rotation angle (radians, ``[0, π]``) taking rotation a to rotation b."""
    d = np.abs(np.sum(np.asarray(a, float) * np.asarray(b, float), axis=-1))
    return 2.0 * np.arccos(np.clip(d, 0.0, 1.0))


def slerp(a: np.ndarray, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Shortest-arc spherical interpolation from a to b at fraction t (broadcasting).

    ``a``, ``b``: ``(..., 4)`` unit quaternions; ``t``: ``(...)``. The sign of b is flipped
    where ``a·b < 0`` so that the path is the short one; nearly equal rotations fall back to a
    normalised lerp. ``t`` is not clamped (as Cal3D's ``blend``).
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    t = np.asarray(t, dtype=np.float64)[..., None]
    d = np.sum(a * b, axis=-1, keepdims=True)
    b = np.where(d < 0.0, -b, b)
    d = np.abs(d)
    theta = np.arccos(np.clip(d, -1.0, 1.0))
    sin_theta = np.sin(theta)
    near = sin_theta < 1e-6
    safe = np.where(near, 1.0, sin_theta)
    wa = np.where(near, 1.0 - t, np.sin((1.0 - t) * theta) / safe)
    wb = np.where(near, t, np.sin(t * theta) / safe)
    out = wa * a + wb * b
    return out / np.linalg.norm(out, axis=-1, keepdims=True)


def to_scipy(q: np.ndarray) -> np.ndarray:
    """``w x y z`` → scipy's scalar-last ``x y z w``."""
    q = np.asarray(q, dtype=np.float64)
    return np.concatenate([q[..., 1:], q[..., :1]], axis=-1)


def from_scipy(q: np.ndarray) -> np.ndarray:
    """scipy's ``x y z w`` → ``w x y z``."""
    q = np.asarray(q, dtype=np.float64)
    return np.concatenate([q[..., 3:], q[..., :3]], axis=-1)


def from_cal3d(q_cal: np.ndarray) -> np.ndarray:
    """A Cal3D file quaternion ``x y z w`` (which rotates by its inverse) → ours ``w x y z``.

    ``q_std = conj(q_cal)`` (reference/cal3d.md §4). Exact: only signs and order change.
    """
    q = np.asarray(q_cal, dtype=np.float64)
    return np.concatenate([q[..., 3:], -q[..., :3]], axis=-1)


def to_cal3d(q: np.ndarray) -> np.ndarray:
    """Ours ``w x y z`` → a Cal3D file quaternion ``x y z w`` (exact inverse of from_cal3d)."""
    q = np.asarray(q, dtype=np.float64)
    return np.concatenate([-q[..., 1:], q[..., :1]], axis=-1)


def from_euler(axes: str, angles_deg: np.ndarray) -> np.ndarray:
    """Intrinsic rotations about the named local axes, in order, angles in degrees.

    ``from_euler("ZXY", (a, b, c)) = Rz(a) ⊗ Rx'(b) ⊗ Ry''(c)``: first about Z, then about the
    rotated X, then about the twice-rotated Y. ``angles_deg`` has shape ``(..., len(axes))``.
    """
    angles = np.radians(np.asarray(angles_deg, dtype=np.float64))
    unit = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}
    q = identity(angles.shape[:-1])
    for i, name in enumerate(axes.upper()):
        q = multiply(q, from_axis_angle(np.array(unit[name]), angles[..., i]))
    return q
