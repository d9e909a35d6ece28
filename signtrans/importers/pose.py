"""Import signs from pose-landmark recordings: ``signtrans lexicon import-pose CLIP.pose… -o DIR``.

A clip is MediaPipe Holistic landmarks in the ``.pose`` format of the ``pose-format``
package (body 33 points, both hands 21 points each). It is retargeted onto the avatar
(``docs/pose-import.md``):

* **clean-up**: landmarks with zero confidence are missing; gaps are filled by linear
  interpolation along time, and the tracks are smoothed (a centred 5-frame Savitzky–Golay
  filter) against the tracker's jitter; frames in which a hand the sign uses is missing at
  the start or end are dropped;
* **hold**: the window of lowest landmark speed is the held part; the keyframes cover the
  clip from there, reduced (Douglas–Peucker on every landmark, :data:`KEY_TOLERANCE`);
* **fingers**: each finger bone is turned so that it points where the recording's segment
  points, in the hand's own frame (wrist, index and little-finger knuckles), then clamped to
  the anatomical limits (:data:`LIMITS`, ``reference/anatomy.md``) with no twist;
* **wrist**: the palm plane's frame, through the arm IK (:func:`signtrans.motion.ik.solve_arm`);
* **arm**: the palm centre relative to the shoulders, scaled by the ratio of the avatar's
  shoulder width to the signer's (sideways) and of the arm lengths (up and forward);
* **contact**: where a fingertip of one hand is within :data:`CONTACT_DISTANCE` of the other
  hand in the recording (after scaling), both hands are moved until the avatar's hands touch
  at the same place (their finger surfaces, :data:`FINGER_RADIUS` round the bones), and
  apart where a finger would pass into the other hand.

The result is an ordinary keyframe file (``<quat>`` per bone) whose ``source=`` names the
clip and the frame range it came from, so the entry can be re-derived. ``pose-format`` is
imported only here.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputFileError, SigntransError
from ..lexicon.lexicon import Problem
from ..xmlsafe import read_bytes

__all__ = [
    "Recording",
    "PoseImportError",
    "read_pose",
    "landmark_angles",
    "Retargeter",
    "import_pose",
    "FINGER_JOINTS",
]

INSTALL_HINT = "the pose importer needs the 'pose-format' package: pip install pose-format"
#: A sanity bound on one clip (a minute of Holistic landmarks at 25 fps is ~30 MB).
MAX_CLIP_BYTES = 512 * 1024 * 1024
#: Hand-to-hand distance (m, after scaling) below which the recording's hands touch.
CONTACT_DISTANCE = 0.02
#: Half the thickness of a finger (reference/anatomy.md: 18–20 mm at the proximal segment).
FINGER_RADIUS = 0.009
#: Largest landmark error (m) the keyframe reduction leaves between keys.
KEY_TOLERANCE = 0.015
#: Fewest frames that must show a hand for the clip to be a sign.
MIN_FRAMES = 2
#: Milliseconds the avatar takes into the first key (as the hand-written letters).
FIRST_KEY_MS = 250.0
#: How far (m) the hands may sink below the hold and still be signing (not dropping to rest).
SIGN_SPACE_DROP = 0.03
#: How far (m) a joint or fingertip may pass into the other hand's finger surface.
MAX_PENETRATION = 0.005
#: Rounds of IK that bring touching hands together.
CONTACT_ROUNDS = 20

#: Landmark indices of each finger's chain, from the joint before the A bone to the tip:
#: the segment ``[k] → [k+1]`` is the direction of bone k (A, B, C).
FINGER_JOINTS = {
    "Palec": (0, 1, 2, 3, 4),
    "UKazovacek": (0, 5, 6, 7, 8),
    "Prostrednicek": (0, 9, 10, 11, 12),
    "Prstenicek": (0, 13, 14, 15, 16),
    "Malicek": (0, 17, 18, 19, 20),
}
#: Anatomical limits (degrees): (flex min, flex max, spread min, spread max) per joint
#: (reference/anatomy.md). The thumb's CMC carries its abduction as spread.
LIMITS = {
    "A": (-25.0, 90.0, -20.0, 20.0),
    "B": (0.0, 110.0, 0.0, 0.0),
    "C": (-10.0, 90.0, 0.0, 0.0),
    "PalecA": (-20.0, 45.0, -20.0, 70.0),
    "PalecB": (-10.0, 60.0, -10.0, 10.0),
    "PalecC": (-15.0, 80.0, 0.0, 0.0),
}
#: Range (degrees) of the thumb metacarpal's twist about its own length, the rotation that
#: opposition adds to abduction and flexion (reference/anatomy.md: "plus opposition"). It
#: turns the plane the thumb's MCP and IP bend in, so a thumb folded across the palm (H, R,
#: U, V, W: twist 37° in the handshapes) came back up to 29° off without it. The other
#: fingers' knuckles do not twist.
THUMB_TWIST = (-10.0, 80.0)
#: Finger segment lengths beyond the last joint (m, the distal phalanx; reference/anatomy.md).
DISTAL = {"Palec": 0.023, "UKazovacek": 0.016, "Prostrednicek": 0.017, "Prstenicek": 0.017,
          "Malicek": 0.016}

#: Landmarks of the palm, which the fingers' joints do not move: the wrist and the knuckles.
_PALM = (0, 5, 9, 13, 17)
#: Weight of the tracker's depth against its image positions when fitting a finger: it
#: breaks ties between bends that look alike from the front, no more (its depth of curled
#: fingers is a fraction of the true one).
DEPTH_WEIGHT = 0.1
#: Steps (degrees) of the finger fit: a grid over each joint's range, then finer ones
#: round the best value (one step either side).
FIT_STEPS = (10.0, 5.0, 2.5)

_HANDS = {"L": "LEFT_HAND_LANDMARKS", "P": "RIGHT_HAND_LANDMARKS"}
_BODY = "POSE_LANDMARKS"
_SHOULDER = {"L": 11, "P": 12}
_ELBOW = {"L": 13, "P": 14}
_WRIST = {"L": 15, "P": 16}
# image (x right, y down, z away from the camera) → avatar (x its left, y back, z up): the
# signer faces the camera, so the image's right is the signer's (and the avatar's) left.
_TO_AVATAR = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


class PoseImportError(SigntransError):
    """A recording cannot be turned into a sign (the message says why)."""


@dataclass(frozen=True, eq=False)
class Recording:
    """One clip's landmarks, in avatar axes (x the signer's left, y back, z up), the
    recording's own units.

    Attributes:
        path: the file.
        fps: frames per second.
        hands: ``{"L"|"P": (n, 21, 3) float64}``, NaN where a landmark is missing.
        body: ``(n, 33, 3) float64``, NaN where missing.
    """

    path: str
    fps: float
    hands: dict[str, np.ndarray]
    body: np.ndarray

    @property
    def frames(self) -> int:
        return len(self.body)


def _pose_format():
    try:
        from pose_format import Pose
    except ImportError:
        raise PoseImportError(INSTALL_HINT) from None
    return Pose


def read_pose(path: str | os.PathLike[str]) -> Recording:
    """Read a ``.pose`` file (MediaPipe Holistic components).

    Raises:
        InputFileError: the file is missing, not a readable ``.pose`` file, lacks the hand
            or body components, or has no frame.
    """
    Pose = _pose_format()
    p = Path(path)
    # The project's one bounded reader: regular files only (a FIFO would block), the size
    # checked on the open file before reading.
    data = read_bytes(p, MAX_CLIP_BYTES, too_large=InputFileError)
    try:
        pose = Pose.read(data)
        header = pose.header
        names = [c.name for c in header.components]
        body = pose.body.data
        conf = pose.body.confidence
        fps = float(pose.body.fps)
    except Exception as e:  # pose-format raises struct/index/value errors on bad bytes
        raise InputFileError(f"not a readable .pose file ({type(e).__name__}"
                             f"{': ' + str(e) if str(e) else ''})", path=p) from None
    needed = [_BODY, *_HANDS.values()]
    missing = [n for n in needed if n not in names]
    if missing:
        raise InputFileError(f"not a MediaPipe Holistic recording: no {missing[0]} component "
                             f"(it has {', '.join(names) or 'none'})", path=p)
    if body.ndim != 4 or body.shape[0] < 1:
        raise InputFileError("the clip has no frame", path=p)
    if not (np.isfinite(fps) and fps > 0):
        raise InputFileError(f"frame rate {fps} is not a positive number", path=p)
    starts = {}
    offset = 0
    for c in header.components:
        starts[c.name] = (offset, len(c.points))
        offset += len(c.points)
    xyz = np.ma.filled(np.ma.asarray(body[:, 0], dtype=np.float64), np.nan)
    ok = np.ma.filled(np.asarray(conf[:, 0], dtype=np.float64), 0.0) > 0
    if xyz.shape[-1] == 2:
        xyz = np.concatenate([xyz, np.zeros(xyz.shape[:-1] + (1,))], axis=-1)
    xyz[~ok] = np.nan
    xyz[~np.isfinite(xyz).all(axis=-1)] = np.nan
    # pose-format stores MediaPipe's x and y in pixels but its z as the tracker gives it,
    # in units of the image width (the hands' depth looked flat, hundredths of a "pixel");
    # in pixels, the hands' segment lengths vary least as they turn (measured over the
    # 34 clips: 19.4 % flat, 16.6 % at the width). The body's z is left alone: its scale
    # is not MediaPipe's (wrists 1.5 widths in front of the shoulders), and only its
    # sign-less depth of the wrists is used, bounded.
    width = float(getattr(header.dimensions, "width", 0) or 0)
    if width > 0:
        for name in _HANDS.values():
            start, count = starts[name]
            xyz[:, start:start + count, 2] *= width
    xyz = xyz @ _TO_AVATAR.T

    def part(name):
        start, count = starts[name]
        return xyz[:, start:start + count]

    hands = {h: part(n) for h, n in _HANDS.items()}
    if any(v.shape[1] != 21 for v in hands.values()) or part(_BODY).shape[1] != 33:
        raise InputFileError("not a MediaPipe Holistic recording: hands need 21 points and "
                             "the body 33", path=p)
    return Recording(os.fspath(p), fps, hands, part(_BODY))


#: Video files that ``import-pose`` runs MediaPipe Holistic on first (``signtrans[capture]``).
VIDEO_SUFFIXES = (".mp4", ".webm", ".mov", ".mkv", ".avi")
CAPTURE_HINT = ("reading a video needs MediaPipe Holistic: pip install 'signtrans[capture]' "
                "(mediapipe 0.10.x up to 0.10.14, which ship the Holistic models; Python "
                "3.9-3.12)")
#: A bound on the frames of one video (a sign is seconds long; 2 minutes at 30 fps).
MAX_VIDEO_FRAMES = 3600


def _holistic():
    # MediaPipe's C++ logging writes to stderr at import and on the first frame; only the
    # CLI talks to the terminal here, so keep it to errors unless the user asked otherwise
    os.environ.setdefault("GLOG_minloglevel", "2")
    os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "2")
    try:
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            import mediapipe as mp

        return mp.solutions.holistic
    except (ImportError, AttributeError):
        # AttributeError: mediapipe 0.10.15 and later dropped the solutions API and its models
        raise PoseImportError(CAPTURE_HINT) from None


def read_video(path: str | os.PathLike[str], *, holistic_factory=None) -> Recording:
    """Run MediaPipe Holistic on every frame of a video: its landmarks as a
    :class:`Recording` (pixel units, as the ``.pose`` files have them).

    ``holistic_factory`` makes the tracker (default: ``mediapipe.solutions.holistic.Holistic``
    with the model complexity whose models the wheel ships); each hand is assigned to the
    body's wrist it is nearer to, since the tracker can swap them.

    Raises:
        InputFileError: the file is missing or not a readable video, or has no frame.
        PoseImportError: MediaPipe is not installed (the message says what to install).
    """
    p = Path(path)
    if holistic_factory is None:
        holistic = _holistic()

        def holistic_factory():
            return holistic.Holistic(static_image_mode=False, model_complexity=1,
                                     refine_face_landmarks=False)
    if not p.is_file():
        raise InputFileError("no such file" if not p.exists() else "is not a file", path=p)
    import av

    body, hands_l, hands_r = [], [], []
    fps = 25.0
    try:
        with av.open(os.fspath(p)) as container, holistic_factory() as tracker:
            stream = container.streams.video[0]
            if stream.average_rate:
                fps = float(stream.average_rate)
            for frame in container.decode(stream):
                if len(body) >= MAX_VIDEO_FRAMES:
                    raise InputFileError(f"more than {MAX_VIDEO_FRAMES} frames; cut the sign "
                                         "out first", path=p)
                image = frame.to_ndarray(format="rgb24")
                h, w = image.shape[:2]
                res = tracker.process(image)
                scale = np.array([w, h, w], dtype=np.float64)

                def points(landmarks, count, scale=scale):
                    if landmarks is None:
                        return np.full((count, 3), np.nan)
                    return np.array([[m.x, m.y, m.z] for m in landmarks.landmark]) * scale

                body.append(points(res.pose_landmarks, 33))
                hands_l.append(points(res.left_hand_landmarks, 21))
                hands_r.append(points(res.right_hand_landmarks, 21))
    except InputFileError:
        raise
    except (av.error.FFmpegError, IndexError, ValueError, OSError) as e:
        raise InputFileError(f"not a readable video ({e})", path=p) from None
    if not body:
        raise InputFileError("the video has no frame", path=p)
    b = np.array(body)
    left, right = _assign_hands(b, np.array(hands_l), np.array(hands_r))
    convert = _TO_AVATAR.T
    return Recording(os.fspath(p), fps, {"L": left @ convert, "P": right @ convert},
                     b @ convert)


def _assign_hands(body: np.ndarray, left: np.ndarray, right: np.ndarray):
    """``(left, right)``: the tracker's ``(n, 21, 3)`` hands (image pixels, NaN where not
    seen), each frame's hands given to the body wrist ``body (n, 33, 3)`` each is nearer to,
    since the tracker can swap them.

    Nearer in the image (x, y) only: a hand's z is relative to its own wrist (0 there),
    while the body's z is the depth from the hips, so a raised wrist, well in front of the
    body, looked farther from its own hand than the resting one did (the right hand of
    a rendered letter went to the left in most frames of its approach).
    """
    left, right = left.copy(), right.copy()
    wrists = body[:, [15, 16], :2]  # (n, 2, 2): the left and right wrist in the image

    def dist(hand, w):
        return float(np.linalg.norm(hand[:2] - w)) if np.isfinite(w).all() else np.inf

    for i in range(len(body)):
        seen_l, seen_r = np.isfinite(left[i, 0]).all(), np.isfinite(right[i, 0]).all()
        if seen_l and seen_r:
            keep = dist(left[i, 0], wrists[i, 0]) + dist(right[i, 0], wrists[i, 1])
            swap = dist(left[i, 0], wrists[i, 1]) + dist(right[i, 0], wrists[i, 0])
            if swap < keep:
                left[i], right[i] = right[i].copy(), left[i].copy()
        elif seen_l or seen_r:
            one = (left[i] if seen_l else right[i]).copy()
            missing = np.full((21, 3), np.nan)
            if dist(one[0], wrists[i, 0]) < dist(one[0], wrists[i, 1]):
                left[i], right[i] = one, missing
            elif dist(one[0], wrists[i, 1]) < dist(one[0], wrists[i, 0]):
                left[i], right[i] = missing, one
            # equally near (no body seen): the tracker's own label stands
    return left, right


def read_clip(path: str | os.PathLike[str]) -> Recording:
    """A ``.pose`` file (:func:`read_pose`) or a video (:func:`read_video`), by its suffix."""
    if Path(path).suffix.lower() in VIDEO_SUFFIXES:
        return read_video(path)
    return read_pose(path)


def landmark_angles(points: np.ndarray) -> np.ndarray:
    """``(..., 5, 3)`` joint angles in degrees (A, B, C of thumb, index, middle, ring,
    little) of ``(..., 21, 3)`` hand landmarks: at each joint, the angle between the segment
    into it and the segment out of it (0 = straight). The formula the bars compare with."""
    out = []
    for chain in FINGER_JOINTS.values():
        seg = np.diff(points[..., list(chain), :], axis=-2)  # (..., 4, 3)
        a, b = seg[..., :-1, :], seg[..., 1:, :]
        cos = np.sum(a * b, -1) / (np.linalg.norm(a, axis=-1) * np.linalg.norm(b, axis=-1))
        out.append(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))))
    return np.stack(out, axis=-2)


def _fill_and_smooth(track: np.ndarray) -> np.ndarray:
    """Linear interpolation over missing frames (held at the ends), then the smoothing."""
    out = track.copy()
    n = len(out)
    t = np.arange(n)
    flat = out.reshape(n, -1)
    for j in range(flat.shape[1]):
        good = np.isfinite(flat[:, j])
        if good.any() and not good.all():
            flat[:, j] = np.interp(t, t[good], flat[good, j])
    if n >= 5:
        # the 5-point quadratic Savitzky–Golay filter, the ends padded with their values
        # (scipy.signal's import alone costs more than importing a whole alphabet)
        padded = np.concatenate([flat[:1], flat[:1], flat, flat[-1:], flat[-1:]])
        flat[:] = sum(c * padded[i:i + n] for i, c in enumerate(_SAVGOL))
    return flat.reshape(track.shape)


_SAVGOL = np.array([-3.0, 12.0, 17.0, 12.0, -3.0]) / 35.0


def _hand_basis(points: np.ndarray, hand: str) -> np.ndarray:
    """``(3, 3)`` columns: radial, distal, palm normal of one hand's 21 landmarks (the same
    formula for the avatar and for the recording, so mapping between them needs no sign
    convention)."""
    wrist, index, middle, little = points[0], points[5], points[9], points[17]
    distal = middle - wrist
    distal /= np.linalg.norm(distal)
    radial = index - little
    radial -= np.dot(radial, distal) * distal
    radial /= np.linalg.norm(radial)
    normal = np.cross(radial, distal)
    return np.stack([radial, distal, normal], axis=1)


def _knuckle(name: str, flex, spread, twist=0.0) -> np.ndarray:
    """The keyframe quaternion of a finger's first joint (a knuckle, or the thumb's CMC
    with its abduction as spread and its opposition as twist): its flexion, spread and
    twist in the anatomical convention
    (:func:`signtrans.character.anatomy.anatomical_rotation`'s formula, for scalars or
    arrays of degrees: ``(..., 4)``)."""
    from .. import rotation
    from ..character.anatomy import axis_signs, mirror_rotation, side_of

    flex, spread, twist = np.broadcast_arrays(np.asarray(flex, np.float64),
                                              np.asarray(spread, np.float64),
                                              np.asarray(twist, np.float64))
    s_spread, s_twist = axis_signs(name)
    angles = np.stack([s_spread * spread, flex, s_twist * twist], axis=-1)
    q = rotation.from_euler("ZXY", angles)
    return mirror_rotation(q) if side_of(name) == "L" else q


def _chain_points(joints: np.ndarray, dofs: tuple, values: list[np.ndarray]) -> np.ndarray:
    """The B and C joints and the tip of a finger (``joints (4, 3)`` at rest: A, B, C, tip),
    from the A joint, for every combination of ``values`` (one array of degrees per degree
    of freedom in ``dofs``: ``(bone k, rest world axis, low, high)``, distal first):
    ``(n_last, …, n_first, 3, 3)``. Each turn about a rest axis carries the bones beyond
    it: applied distal bone first (and within a bone, in the reverse of its Euler order),
    that is the chain's composition."""
    pts = joints[1:]
    for (k, axis, _, _), vals in zip(dofs, values, strict=True):
        # Rodrigues' formula, the parts that do not depend on the angle computed once
        v = pts[..., k:, :] - joints[k]
        along = (v @ axis)[..., None] * axis
        across = np.cross(axis, v)
        t = np.radians(vals).reshape((len(vals),) + (1,) * v.ndim)
        moved = (v - along) * np.cos(t) + across * np.sin(t) + (along + joints[k])
        kept = np.broadcast_to(pts[..., :k, :], (len(vals),) + pts[..., :k, :].shape)
        pts = np.concatenate([kept, moved], axis=-2)
    return pts - joints[0]


def _grid_features(model: np.ndarray) -> np.ndarray:
    """``(G, 18)``: what the fit's cost needs of each of ``G`` posed fingers ``model (G, 3,
    3)`` (B, C and tip from A): the sum of its points' outer products (9) and its points (9).

    The cost of a pose against a recorded finger is ``Σ_j |W^½ (turn m_j − t_j)|²``, which
    is ``<turnᵀ W turn, Σ_j m_j m_jᵀ> − 2 Σ_j <turnᵀ W t_j, m_j> + const``: linear in these
    features, so the coarse grid's poses are computed once per finger and each recorded
    frame costs one matrix product (posing and turning every grid point per frame was two
    thirds of the import)."""
    outer = np.einsum("gja,gjb->gab", model, model).reshape(len(model), 9)
    return np.concatenate([outer, model.reshape(len(model), 9)], axis=1)


def _cost_weights(turn: np.ndarray, target: np.ndarray) -> np.ndarray:
    """``(18, K)``: the coefficients of :func:`_grid_features` for ``K`` frames' palm turns
    ``turn (K, 3, 3)`` and targets ``target (K, 3, 3)``, the depth weighted
    :data:`DEPTH_WEIGHT`."""
    weight = np.array([1.0, DEPTH_WEIGHT, 1.0])
    quad = np.einsum("kia,i,kib->kab", turn, weight, turn).reshape(len(turn), 9)
    lin = -2.0 * np.einsum("kia,i,kji->kja", turn, weight, target).reshape(len(turn), 9)
    # C order: a transposed (Fortran-order) right operand made the grid's product 20 times
    # slower
    return np.ascontiguousarray(np.concatenate([quad, lin], axis=1).T)


def _fit_chain(joints: np.ndarray, dofs: tuple, turn: np.ndarray, target: np.ndarray,
               grid: tuple | None = None) -> np.ndarray:
    """``(K, len(dofs))`` degrees: per frame, the values within the ranges of ``dofs`` whose
    finger, turned by the palm's rotation ``turn (K, 3, 3)``, best matches ``target (K, 3,
    3)`` (the recording's B, C and tip from A, avatar metres) in the image plane (avatar x
    and z), the depth (avatar y) weighted :data:`DEPTH_WEIGHT`: the best of a grid of
    :data:`FIT_STEPS` ``[0]`` over the ranges (``grid``: its ``(values, features)`` from
    :func:`_finger_grid`, else computed), then finer steps round it."""
    if grid is None:
        grid = _finger_grid(joints, dofs)
    values, features = grid
    coeffs = _cost_weights(turn, target)
    best = np.argmin(features @ coeffs, axis=0)  # (K,) flat grid indices
    shape = tuple(len(v) for v in values)[::-1]  # the grid's axes: last dof first
    index = np.unravel_index(best, shape)[::-1]  # first dof first
    centres = np.stack([v[i] for v, i in zip(values, index, strict=True)], axis=1)
    weight = np.array([1.0, DEPTH_WEIGHT, 1.0])
    low = np.array([lo for _, _, lo, _ in dofs])
    high = np.array([hi for _, _, _, hi in dofs])
    # every combination of one step down, none and one up at each degree of freedom
    offsets = np.stack(np.meshgrid(*[[-1.0, 0.0, 1.0]] * len(dofs), indexing="ij"),
                       axis=-1).reshape(-1, len(dofs))
    for step in FIT_STEPS[1:]:
        # all frames at once: (K, 3**dofs) candidates round each frame's best
        cand = np.clip(centres[:, None, :] + step * offsets[None], low, high)
        model = _chain_points_at(joints, dofs, cand.reshape(-1, len(dofs)))
        # turned by each frame's palm rotation: one stacked product per frame
        model = (model.reshape(len(turn), -1, 3) @ turn.transpose(0, 2, 1)).reshape(
            len(turn), -1, 3, 3)
        cost = (((model - target[:, None]) ** 2) * weight).sum(axis=(-2, -1))
        centres = cand[np.arange(len(turn)), np.argmin(cost, axis=1)]
    return centres


def _chain_points_at(joints: np.ndarray, dofs: tuple, angles: np.ndarray) -> np.ndarray:
    """:func:`_chain_points` for ``N`` given poses ``angles (N, len(dofs))`` (degrees, in the
    order of ``dofs``) rather than a grid: ``(N, 3, 3)``, the B and C joints and the tip
    from the A joint."""
    pts = np.broadcast_to(joints[1:], (len(angles), 3, 3)).copy()
    for (k, axis, _, _), col in zip(dofs, angles.T, strict=True):
        # Rodrigues' formula about the rest axis through the rest joint (distal first, so
        # neither has moved yet); the cross product with the axis as a matrix product
        skew = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]],
                         [-axis[1], axis[0], 0.0]])
        v = pts[:, k:] - joints[k]
        along = (v @ axis)[..., None] * axis
        t = np.radians(col)[:, None, None]
        pts[:, k:] = (v - along) * np.cos(t) + (v @ skew.T) * np.sin(t) + along + joints[k]
    return pts - joints[0]


def _finger_grid(joints: np.ndarray, dofs: tuple) -> tuple:
    """``(values, features)``: the coarse grid of one finger (one array of degrees per
    degree of freedom, :data:`FIT_STEPS` ``[0]`` apart) and its :func:`_grid_features`."""
    values = [np.arange(lo, hi + 1e-9, FIT_STEPS[0]) for _, _, lo, hi in dofs]
    model = _chain_points(joints, dofs, values)
    return values, _grid_features(model.reshape(-1, 3, 3))


def _point_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances from points ``p (m, 3)`` to segments ``a→b (k, 3)``: ``(m, k)``."""
    ab = b - a
    ap = p[:, None, :] - a[None]
    t = np.clip(np.sum(ap * ab, -1) / np.maximum(np.sum(ab * ab, -1), 1e-12), 0.0, 1.0)
    return np.linalg.norm(ap - t[..., None] * ab[None], axis=-1)


_SEGMENTS = np.array([(c[k], c[k + 1]) for c in FINGER_JOINTS.values() for k in range(4)]
                     + [(5, 9), (9, 13), (13, 17), (0, 17)])
_TIPS = np.array([4, 8, 12, 16, 20])
#: The landmarks at joints (not fingertips): the wrist, then each finger's A, B and C.
_JOINT_LANDMARKS = np.array([0] + [c[k] for c in FINGER_JOINTS.values() for k in (1, 2, 3)])


def _distances(a: np.ndarray, b: np.ndarray, points=_TIPS) -> np.ndarray:
    """``(2, len(points), k)``: distances from ``points`` of each hand to the other's bones."""
    return np.stack([_point_segment(a[points], b[_SEGMENTS[:, 0]], b[_SEGMENTS[:, 1]]),
                     _point_segment(b[points], a[_SEGMENTS[:, 0]], a[_SEGMENTS[:, 1]])])


def hand_gap(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """``(contact, penetration)`` of two hands' ``(21, 3)`` landmarks, in metres.

    ``contact``: the gap between the surfaces of a fingertip of either hand and the other
    hand's nearest bone (fingers :data:`FINGER_RADIUS` round their bones; 0 when touching).
    ``penetration``: how far the deepest joint or fingertip of either hand passes into the
    other hand's bones (0 if none does).
    """
    tips = _distances(a, b).min()
    every = _distances(a, b, np.arange(21)).min()
    return (float(max(tips - 2 * FINGER_RADIUS, 0.0)),
            float(max(2 * FINGER_RADIUS - every, 0.0)))


def _closest_pair(a: np.ndarray, b: np.ndarray, points=_TIPS):
    """The point of either hand nearest the other hand's bones: ``(side, landmark, segment,
    distance)`` with ``side`` 0 for a point of ``a``, 1 for one of ``b``."""
    d = _distances(a, b, points)
    side, i, j = np.unravel_index(np.argmin(d), d.shape)
    return int(side), int(points[i]), int(j), float(d[side, i, j])


def _nearest_on(p, a, b):
    ab = b - a
    t = np.clip(np.dot(p - a, ab) / max(np.dot(ab, ab), 1e-12), 0.0, 1.0)
    return a + t * ab


class Retargeter:
    """The avatar side of the import: its rest geometry, and poses for landmark frames."""

    def __init__(self, model_cfg=None) -> None:
        from .. import paths
        from ..character.cal3d import load_model
        from ..character.kinematics import joint_positions
        from ..motion.ik import palm_centre

        self.model = load_model(model_cfg or paths.default_model_cfg())
        sk = self.skeleton = self.model.skeleton
        self.rest = np.tile([1.0, 0.0, 0.0, 0.0], (len(sk.names), 1))
        joints = joint_positions(sk, self.rest)
        self.shoulders = {h: joints[sk.index(f"{h}Paze")] for h in "LP"}
        self.arm_length = {h: float(np.linalg.norm(joints[sk.index(f"{h}Predlokti")]
                                                   - self.shoulders[h])
                                    + np.linalg.norm(joints[sk.index(f"{h}Zapesti")]
                                                     - joints[sk.index(f"{h}Predlokti")]))
                           for h in "LP"}
        self.palm_point = {h: palm_centre(sk, h) for h in "LP"}
        self._rest_hand: dict | None = None

    # -- forward kinematics

    def _abs(self, pose):
        from ..character.kinematics import absolute_transforms, local_rotations

        sk = self.skeleton
        t, q, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, pose))
        return t, q

    def landmarks(self, pose: np.ndarray, hand: str) -> np.ndarray:
        """``(21, 3)`` the avatar's hand landmarks in a pose (joint positions; fingertips
        at the distal phalanx's length along the last bone)."""

        t, q = self._abs(pose)
        return self._landmarks_from(t, q, hand)

    def _landmarks_from(self, t, q, hand):
        from .. import rotation

        joints, last, distal = self._landmark_bones(hand)
        out = np.empty((21, 3))
        out[_JOINT_LANDMARKS] = t[joints]
        # the fingertips: the distal phalanx's length along each last bone, in one rotation
        out[_TIPS] = t[last] + rotation.rotate(q[last], distal)
        return out

    def _landmark_bones(self, hand):
        """``(joints, last, distal)``: the bones at landmarks :data:`_JOINT_LANDMARKS`, each
        finger's last bone, and ``(5, 3)`` its distal phalanx (bone axes), cached: looking
        bones up by name on every frame was a tenth of the contact rounds."""
        cache = self.__dict__.setdefault("_lm_bones", {})
        if hand not in cache:
            sk = self.skeleton
            names = [f"{hand}Zapesti"] + [f"{hand}{finger}{bone}" for finger in FINGER_JOINTS
                                         for bone in "ABC"]
            last = [sk.index(f"{hand}{finger}C") for finger in FINGER_JOINTS]
            distal = np.array([[0.0, DISTAL[finger], 0.0] for finger in FINGER_JOINTS])
            cache[hand] = (np.array([sk.index(n) for n in names]), np.array(last), distal)
        return cache[hand]

    def landmarks_both(self, pose: np.ndarray) -> dict[str, np.ndarray]:
        """:meth:`landmarks` of both hands from one forward-kinematics pass."""
        t, q = self._abs(pose)
        return {h: self._landmarks_from(t, q, h) for h in "LP"}

    # -- one hand's shape

    def _joint_rotation(self, hand: str, finger: str, bone: str, value: float) -> np.ndarray:
        """The keyframe quaternion of one finger joint turned by ``value`` degrees (clamped
        to :data:`LIMITS`): flexion about the bone's X, the thumb's CMC abduction about Z
        (signed per bone, mirrored on the left); ``anatomical_rotation``'s formula for one
        angle, without its Euler conversion (a fifth of the import's time)."""
        from ..character.anatomy import axis_signs

        lim = LIMITS.get(f"{finger}{bone}", LIMITS[bone])
        name = f"{hand}{finger}{bone}"
        value = np.asarray(value, dtype=np.float64)
        q = np.zeros(value.shape + (4,))
        if finger == "Palec" and bone == "A":
            half = np.radians(axis_signs(name)[0] * np.clip(value, *lim[2:])) / 2
            q[..., 0], q[..., 3] = np.cos(half), np.sin(half) * (-1.0 if hand == "L" else 1.0)
        else:
            half = np.radians(np.clip(value, *lim[:2])) / 2
            q[..., 0], q[..., 1] = np.cos(half), np.sin(half)
        return q

    def _finger_models(self, hand: str) -> dict:
        """Per finger, the avatar's rest geometry the fit poses: ``joints (4, 3)`` (the A
        joint, B, C and the fingertip, world) and its degrees of freedom, distal first:
        ``(bone k, world axis of a positive value, low, high)`` within :data:`LIMITS`
        (flexion at every joint; the knuckles also spread, and the thumb's CMC abducts). Under ``"palm"``: the palm's rest points in their own plane."""
        from .. import rotation

        cache = self.__dict__.setdefault("_fingers", {})
        if hand in cache:
            return cache[hand]
        sk = self.skeleton
        t, q = self._abs(self.rest)
        rest = self._landmarks_from(t, q, hand)

        def axis(name, local_turn):
            local = local_turn[1:] / np.linalg.norm(local_turn[1:])
            return rotation.rotate(q[sk.index(name)], local)

        models = {}
        for finger, chain in FINGER_JOINTS.items():
            dofs = []
            for k, bone in ((2, "C"), (1, "B"), (0, "A")):
                lim = LIMITS.get(f"{finger}{bone}", LIMITS[bone])
                name = f"{hand}{finger}{bone}"
                if bone != "A":
                    dofs.append((k, axis(name, self._joint_rotation(hand, finger, bone, 90.0)),
                                 lim[0], lim[1]))
                    continue
                # the knuckle (and the thumb's CMC) flexes and spreads, and the thumb's CMC
                # twists; the Euler order is ZXY (spread ⊗ flexion ⊗ twist), so about the
                # rest axes twist is applied first and spread last
                if finger == "Palec":
                    dofs.append((k, axis(name, _knuckle(name, 0.0, 0.0, 90.0)), *THUMB_TWIST))
                dofs.append((k, axis(name, _knuckle(name, 90.0, 0.0)), lim[0], lim[1]))
                dofs.append((k, axis(name, _knuckle(name, 0.0, 90.0)), lim[2], lim[3]))
            joints = rest[list(chain[1:])]
            models[finger] = (joints, tuple(dofs), _finger_grid(joints, tuple(dofs)))
        palm = rest[list(_PALM)] - rest[list(_PALM)].mean(axis=0)
        plane = np.linalg.svd(palm)[2][:2]
        models["palm"] = palm @ plane.T
        cache[hand] = models
        return models

    def hand_rotations(self, points: np.ndarray, hand: str) -> dict[str, np.ndarray]:
        """Finger bone rotations (keyframe quaternions) that reproduce the recording's hand.

        The tracker's image positions are good, its depth is not: for fingers curled toward
        the camera it reads a fraction of the true depth (a rendered fist came back with its
        knuckles bent 30-40° instead of 88°). So each finger's three joint values are found
        by fitting the avatar's own finger (its bone lengths, its joint axes, within
        :data:`LIMITS`) in the recording's palm frame to the image positions of its joints
        and tip, at the hand's size in the picture (the palm's, which is rigid); a finger
        foreshortened toward the camera is then bent as far as its known length needs. Only
        flexion toward the palm is possible, which decides which way out of the picture a
        segment points; the tracker's depth, weighted :data:`DEPTH_WEIGHT`, breaks the
        remaining ties.
        """
        return self.hand_shapes(np.asarray(points, dtype=np.float64)[None], hand)[0]

    def hand_shapes(self, points: np.ndarray, hand: str) -> list[dict[str, np.ndarray]]:
        """:meth:`hand_rotations` of ``K`` frames ``points (K, 21, 3)`` at once (each
        finger's coarse grid is scored for all frames in one product): one dict per frame,
        empty where a landmark is missing or the palm has no size."""
        points = np.asarray(points, dtype=np.float64)
        out: list[dict[str, np.ndarray]] = [{} for _ in points]
        models = self._finger_models(hand)
        basis = self._rest_frames()[hand][0]
        turns, scales, rows = [], [], []
        for k, frame in enumerate(points):
            if not np.isfinite(frame).all():
                continue
            # the hand's size in the picture: the palm's largest stretch in the image plane
            # (a rigid shape tilted out of the picture shrinks across, never along, its tilt)
            seen = frame[list(_PALM)][:, [0, 2]]
            fit = np.linalg.lstsq(models["palm"], seen - seen.mean(axis=0), rcond=None)[0]
            scale = float(np.linalg.svd(fit, compute_uv=False)[0])
            if not scale > 0:
                continue
            turns.append(_hand_basis(frame, hand) @ basis.T)  # world rotation, rest → recorded
            scales.append(scale)
            rows.append(k)
        if not rows:
            return out
        turn = np.array(turns)
        scale = np.array(scales)[:, None, None]
        for finger, chain in FINGER_JOINTS.items():
            joints, dofs, grid = models[finger]
            # the recording's B, C joints and tip from its A joint, in avatar metres
            target = (points[rows][:, list(chain[2:])] - points[rows][:, chain[1:2]]) / scale
            fitted = _fit_chain(joints, dofs, turn, target, grid)
            # columns: C, B, then the A joint's (twist,) flexion, spread (the dofs' order)
            twist = fitted[:, 2] if len(dofs) == 5 else 0.0
            quats = {f"{hand}{finger}C": self._joint_rotation(hand, finger, "C", fitted[:, 0]),
                     f"{hand}{finger}B": self._joint_rotation(hand, finger, "B", fitted[:, 1]),
                     f"{hand}{finger}A": _knuckle(f"{hand}{finger}A", fitted[:, -2],
                                                  fitted[:, -1], twist)}
            for i, k in enumerate(rows):
                for name, q in quats.items():
                    out[k][name] = q[i]
        return out

    def _rest_frames(self) -> dict:
        """Per hand ``(palm basis, palm direction, finger direction, palm-centre offset)`` at
        rest, world (:func:`_hand_basis`; the wrist's Z and Y axes)."""
        from .. import rotation

        if self._rest_hand is None:
            _, q = self._abs(self.rest)
            self._rest_hand = {}
            for h in "LP":
                qh = q[self.skeleton.index(f"{h}Zapesti")]
                self._rest_hand[h] = (_hand_basis(self.landmarks(self.rest, h), h),
                                      rotation.rotate(qh, np.array([0.0, 0.0, 1.0])),
                                      rotation.rotate(qh, np.array([0.0, 1.0, 0.0])),
                                      rotation.rotate(qh, self.palm_point[h]))
        return self._rest_hand

    # -- a whole frame

    def hand_orientation(self, points: np.ndarray, hand: str):
        """``(palm, fingers, reach)``: world directions for the IK that turn the avatar's hand to
        the recording's palm frame (wrist, index and little-finger knuckles, which the
        fingers' own rotations do not move), and the palm centre's offset from the wrist
        in that orientation."""
        basis, palm, fingers, reach = self._rest_frames()[hand]
        turn = _hand_basis(points, hand) @ basis.T  # world rotation, rest → recorded
        return turn @ palm, turn @ fingers, turn @ reach

    def solve(self, targets: dict[str, np.ndarray], shapes: dict[str, dict],
              orient: dict[str, tuple]) -> np.ndarray:
        """The pose with each hand's finger shape, palm frame and palm centre at its target."""
        return self.solve_many([targets], [shapes], [orient])[0]

    def solve_many(self, targets: list[dict], shapes: list[dict],
                   orient: list[dict]) -> list[np.ndarray]:
        """:meth:`solve` for many frames: every frame's arms in one batched IK call
        (:func:`signtrans.motion.ik.solve_arms`; one call per arm per frame was most of the
        import's time after the finger fit). The arms do not move each other: each has
        its own girdle, and the trunk stays at rest."""
        from ..motion.ik import solve_arms

        sk = self.skeleton
        poses = []
        rows, hands, goals, palms, fingers = [], [], [], [], []
        for i, (tgt, shp, ori) in enumerate(zip(targets, shapes, orient, strict=True)):
            pose = self.rest.copy()
            for hand in tgt:
                for name, qq in shp[hand].items():
                    pose[sk.index(name)] = qq
            poses.append(pose)
            for hand, target in tgt.items():
                palm, finger, reach = ori[hand]
                # palm and fingers fix the hand's orientation, so the wrist's target is
                # known without solve_arm's fixed-point steps
                rows.append(i)
                hands.append(hand)
                goals.append(target - reach)
                palms.append(palm)
                fingers.append(finger)
        if not rows:
            return poses
        sols = solve_arms(sk, np.array([poses[i] for i in rows]), hands, np.array(goals),
                          palm=np.array(palms), fingers=np.array(fingers))
        for r, i in enumerate(rows):
            for j in range(sols.bones.shape[1]):
                if sols.bones[r, j] >= 0:
                    poses[i][sols.bones[r, j]] = sols.rotations[r, j]
        return poses


@dataclass
class ClipResult:
    """What one clip became: the entry, and the figures the bars check."""

    entry: object
    hands: tuple[str, ...]
    hold: tuple[int, int]
    keys: list[int]
    recorded_angles: dict[str, np.ndarray]
    avatar_angles: dict[str, np.ndarray]
    contact: bool
    gap: tuple[float, float] | None
    pose: np.ndarray = field(repr=False, default=None)


def _scale(rec: Recording, ret: Retargeter) -> tuple[float, float]:
    """``(sideways, up/forward)`` scale factors: shoulder widths, then arm lengths."""
    b = rec.body
    sw = np.nanmedian(np.linalg.norm((b[:, 11] - b[:, 12])[:, [0, 2]], axis=-1))
    arm = []
    for h in "LP":
        s, e, w = b[:, _SHOULDER[h]], b[:, _ELBOW[h]], b[:, _WRIST[h]]
        arm.append(np.linalg.norm((e - s)[:, [0, 2]], axis=-1)
                   + np.linalg.norm((w - e)[:, [0, 2]], axis=-1))
    signer_arm = np.nanmax(np.concatenate(arm)) if np.isfinite(np.concatenate(arm)).any() else 0
    avatar_sw = float(np.linalg.norm(ret.shoulders["L"] - ret.shoulders["P"]))
    if not np.isfinite(sw) or sw <= 0:
        raise PoseImportError("no shoulders in the recording (the body landmarks are missing)")
    k_side = avatar_sw / sw
    k_arm = (np.mean(list(ret.arm_length.values())) / signer_arm
             if np.isfinite(signer_arm) and signer_arm > 0 else k_side)
    return float(k_side), float(k_arm)


def _hold(speed: np.ndarray) -> tuple[int, int]:
    """The held part: the 5-frame window of least landmark speed, grown while the speed
    stays under 1.5 times that window's mean."""
    n = len(speed)
    win = min(5, n)
    means = np.convolve(speed, np.ones(win) / win, mode="valid")
    s0 = int(np.argmin(means))
    limit = max(means[s0] * 1.5, 0.05)
    h0, h1 = s0, s0 + win - 1
    while h0 > 0 and speed[h0 - 1] <= limit:
        h0 -= 1
    while h1 < n - 1 and speed[h1 + 1] <= limit:
        h1 += 1
    return h0, h1


#: A hand is at rest (the arm hanging) when its upper arm points down at least this much
#: (the sine of its angle below the horizontal, in the picture) and its wrist is below the
#: elbow at least :data:`HANGING_FOREARM` (the same for the forearm): by the hip, as a
#: rendered letter starts and ends; signing raises the wrist above the elbow.
HANGING_UPPER_ARM = 0.8
HANGING_FOREARM = 0.2
#: A hand at rest in this share of the frames that show it is not one the sign uses.
RESTING_SHARE = 0.9


def _hanging(body: np.ndarray, hands) -> np.ndarray:
    """``(n,) bool``: frames of ``body (n, 33, 3)`` (avatar axes, z up) in which every hand
    of ``hands`` is at rest (:data:`HANGING_UPPER_ARM`); False where the body is not seen."""
    out = np.ones(len(body), dtype=bool)
    for h in hands:
        s, e, w = body[:, _SHOULDER[h]], body[:, _ELBOW[h]], body[:, _WRIST[h]]
        with np.errstate(invalid="ignore", divide="ignore"):
            upper = (s[:, 2] - e[:, 2]) / np.linalg.norm((e - s)[:, [0, 2]], axis=-1)
            fore = (e[:, 2] - w[:, 2]) / np.linalg.norm((w - e)[:, [0, 2]], axis=-1)
            out &= (upper >= HANGING_UPPER_ARM) & (fore >= HANGING_FOREARM)
    return out


def retarget_clip(rec: Recording, ret: Retargeter, gloss: str, meta: dict[str, str]):
    """Turn one recording into ``(Clip, ClipResult)``.

    Raises:
        PoseImportError: no hand is detected, or the clip is shorter than one frame.
    """
    from ..lexicon.keyframes import Clip, Keyframe

    if rec.frames < 1:
        raise PoseImportError("the clip has no frame")
    seen = {h: np.isfinite(v).all(axis=-1).mean(axis=-1) > 0.5 for h, v in rec.hands.items()}
    any_hand = seen["P"] | seen["L"]
    if not any_hand.any():
        raise PoseImportError("no hand detected in any frame")
    # A hand the sign uses is seen in most of the frames that show a hand at all (a video
    # starts and ends at rest, where the tracker sees no hands, or a resting one now and
    # then); the same bound keeps a stray detection out.
    share = {h: float(seen[h].sum() / any_hand.sum()) for h in seen}
    hands = tuple(h for h in ("P", "L") if share[h] >= 0.5 and seen[h].sum() >= MIN_FRAMES)
    if not hands:
        raise PoseImportError(f"no hand detected in {MIN_FRAMES} frames or more")
    # A hand that hangs at rest (nearly) whenever it is seen takes no part in the sign: the
    # resting hand of a rendered one-handed letter, which the tracker sees throughout,
    # made the letter two-handed
    still = [h for h in hands if _hanging(rec.body[seen[h]], (h,)).mean() >= RESTING_SHARE]
    if len(still) < len(hands):
        hands = tuple(h for h in hands if h not in still)
    present = np.all([seen[h] for h in hands], axis=0)
    if not present.any():  # two hands, never seen together: the one seen more is the sign's
        hands = (max(hands, key=lambda h: seen[h].sum()),)
        present = seen[hands[0]]
    idx = np.flatnonzero(present)
    first, last = int(idx[0]), int(idx[-1])
    k_side, k_arm = _scale(rec, ret)
    body = _fill_and_smooth(rec.body[first:last + 1])
    mid = 0.5 * (body[:, 11] + body[:, 12])
    av_mid = 0.5 * (ret.shoulders["L"] + ret.shoulders["P"])
    n = last - first + 1
    pts = {h: _fill_and_smooth(rec.hands[h][first:last + 1]) for h in hands}
    # Where the hands are, in metres from the avatar's shoulders: the hands' common centre
    # scaled by the arm lengths (so that the avatar reaches as far, relative to its arms);
    # each hand's shape and its offset from the other at the shoulder-width scale (so that
    # hands that touch keep touching). A hand's own depth (z) is relative to its wrist in
    # MediaPipe; both wrists get the depth of the body landmarks' wrists, on average.
    centre = {h: 0.5 * (pts[h][:, 0] + pts[h][:, 9]) - mid for h in hands}
    common = np.mean([centre[h] for h in hands], axis=0)
    depth = np.mean([body[:, _WRIST[h], 1] - mid[:, 1] for h in hands], axis=0) * k_arm
    depth = np.minimum(depth, -0.15)
    world = {}
    tracks = {}
    for h in hands:
        shape = (pts[h] - pts[h][:, :1]) * k_side
        place = common * k_arm + (centre[h] - common) * k_side
        place[:, 1] = depth
        world[h] = shape + (place - 0.5 * shape[:, 9])[:, None, :]
        tracks[h] = (shape, place)
    allpts = np.concatenate([world[h] for h in hands], axis=1)
    # Whether and where the hands touch is read in the picture: each hand's depth is the
    # tracker's relative to its own wrist, so how far one hand is in front of the other
    # is not recorded (both wrists got the same depth above); seen flat, hands that
    # touch in the picture touch (and the contact rounds make them touch in 3-D).
    seen = {h: world[h].copy() for h in hands}
    for h in hands:
        seen[h][:, :, 1] = depth[:, None]
    speed = np.zeros(n)
    if n > 1:
        speed[1:] = np.linalg.norm(np.diff(allpts, axis=0), axis=-1).mean(axis=-1) * rec.fps
        speed[0] = speed[1]
    # The hands at rest (arms hanging) are the stillest part of a clip that starts and ends
    # there, but not the sign: a rendered letter, whose resting hand the tracker sees too,
    # was imported as its first frames, the hand by the hip (the hold is looked for
    # elsewhere when there is an elsewhere)
    resting = _hanging(body, hands)
    h0, h1 = _hold(np.where(resting, np.inf, speed) if not resting.all() else speed)
    # The gaps were filled by straight lines, which are slow: a hold found in a gap is
    # the tracker's silence, not the signer's (a palm-down letter rendered for the round
    # trip was seen only on its way up and down)
    tracked = present[first:last + 1]
    if not tracked[h0:h1 + 1].any():
        raise PoseImportError(f"the hand{'s are' if len(hands) == 2 else ' is'} not tracked "
                              f"while held (frames {first + h0}–{first + h1}; tracked in "
                              f"{int(tracked.sum())} of {n} frames)")
    # the sign: the frames round the hold while the hands stay in its space (the clips
    # raise the hands from rest before and drop them after; neither is part of the sign)
    height = np.mean([tracks[h][1][:, 2] for h in hands], axis=0)
    floor = height[h0:h1 + 1].min() - SIGN_SPACE_DROP
    r0, r1 = h0, h1
    while r0 > 0 and height[r0 - 1] >= floor:
        r0 -= 1
    while r1 < n - 1 and height[r1 + 1] >= floor:
        r1 += 1
    keys = [r0 + k for k in _reduce(allpts[r0:h0 + 1], KEY_TOLERANCE)]
    keys += [h1 + k for k in _reduce(allpts[h1:r1 + 1], KEY_TOLERANCE) if k > 0]
    keyframes = []
    hold_pose = None
    gap = None
    contact = False
    prev = None
    # the hold first: where it needed the hands moved for contact, the other keys start
    # from the same correction (their hands are close to the hold's), so their own contact
    # rounds are few
    correction = {h: np.zeros(3) for h in hands}
    poses = {}
    # every key's finger shapes in one fit per hand
    shape_of = {h: dict(zip(keys, ret.hand_shapes(tracks[h][0][keys], h), strict=True))
                for h in hands}
    frame = {}
    for f in keys:
        touching = (len(hands) == 2
                    and hand_gap(seen["P"][f], seen["L"][f])[0] <= CONTACT_DISTANCE)
        frame[f] = ({h: av_mid + tracks[h][1][f] for h in hands},
                    {h: shape_of[h][f] for h in hands},
                    {h: ret.hand_orientation(tracks[h][0][f], h) for h in hands}, touching)
    # the hold alone, then the other keys together (one batched IK per contact round)
    for group in ([h0], [f for f in keys if f != h0]):
        free = [f for f in group if not frame[f][3]]
        for f, pose in zip(free, ret.solve_many(*[[frame[f][i] for f in free]
                                                  for i in range(3)]), strict=True):
            poses[f] = (pose, False)
        touch = [f for f in group if frame[f][3]]
        if not touch:
            continue
        starts = [{h: frame[f][0][h] + correction[h] for h in hands} for f in touch]
        done = _make_contacts(ret, starts, [frame[f][1] for f in touch],
                              [frame[f][2] for f in touch],
                              [(seen["P"][f], seen["L"][f]) for f in touch])
        for f, (pose, moved) in zip(touch, done, strict=True):
            poses[f] = (pose, True)
            if f == h0:
                correction = {h: moved[h] - frame[f][0][h] for h in hands}
    for f in keys:
        pose, touching = poses[f]
        if len(hands) == 2:
            if f == h0:
                contact = touching
                av = ret.landmarks_both(pose)
                gap = hand_gap(av["P"], av["L"])
        rotations = {name: pose[ret.skeleton.index(name)] for name in _bones(hands)}
        if prev is None:
            ms = FIRST_KEY_MS
        else:
            ms = 1000.0 * (f - (h1 if prev == h0 else prev)) / rec.fps
        hold = (h1 - h0 + 1) / rec.fps if f == h0 else 0.0
        keyframes.append(Keyframe(time=round(ms) / 1000.0, rotations=rotations,
                                  hold=round(hold * 1000) / 1000.0))
        if f == h0:
            hold_pose = pose
        prev = f
    recorded = {h: landmark_angles(tracks[h][0][h0:h1 + 1]).mean(axis=0) for h in hands}
    av = ret.landmarks_both(hold_pose)
    avatar = {h: landmark_angles(av[h]) for h in hands}
    frames = (first + r0, first + r1)
    metadata = dict(meta)
    metadata["hands"] = "both" if len(hands) == 2 else "one"
    metadata["source"] = (f"{meta.get('source', '') + '; ' if meta.get('source') else ''}"
                          f"clip {Path(rec.path).name} frames {frames[0]}–{frames[1]} at "
                          f"{rec.fps:g} fps (hold {first + h0}–{first + h1})")
    metadata.setdefault("confidence", "M")
    err = np.mean([np.abs(recorded[h] - avatar[h]).mean() for h in hands])
    metadata["note"] = (f"retargeted from pose landmarks; finger joint angles within "
                        f"{err:.1f}° of the recording at the hold on average; keys within "
                        f"{KEY_TOLERANCE * 100:g} cm of the tracked landmarks")
    clip = Clip(gloss, tuple(keyframes), None, metadata)
    result = ClipResult(None, hands, (first + h0, first + h1), [first + k for k in keys],
                        recorded, avatar, contact, gap, hold_pose)
    return clip, result


def _bones(hands):
    from ..lexicon.keyframes import finger_bones

    out = []
    for h in hands:
        out += [f"{h}Paze", f"{h}Predlokti", f"{h}Zapesti", *finger_bones(h)]
    return out


def _reduce(points: np.ndarray, tol: float) -> list[int]:
    """Douglas–Peucker on a ``(n, m, 3)`` landmark track: indices of keys such that linear
    interpolation between them stays within ``tol`` of every landmark."""
    n = len(points)
    if n <= 2:
        return list(range(n))
    keep = {0, n - 1}
    stack = [(0, n - 1)]
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            continue
        t = (np.arange(a + 1, b) - a) / (b - a)
        lerp = points[a][None] + t[:, None, None] * (points[b] - points[a])[None]
        err = np.linalg.norm(points[a + 1:b] - lerp, axis=-1).max(axis=-1)
        i = int(np.argmax(err))
        if err[i] > tol:
            keep.add(a + 1 + i)
            stack += [(a, a + 1 + i), (a + 1 + i, b)]
    return sorted(keep)


def _make_contacts(ret: Retargeter, targets: list[dict], shapes: list[dict],
                   orient: list[dict], recorded: list[tuple]) -> list[tuple]:
    """``[(pose, targets)]`` per frame: both hands moved, half each, until the fingertip
    that touches the other hand in the recording (``recorded[i]``: its right and left
    hands' landmarks) touches the same bone on the avatar (surfaces, not bone centres,
    meet), then apart where a joint or fingertip would pass more than
    :data:`MAX_PENETRATION` into the other hand. The frames' rounds run side by side, each
    round one batched IK of the frames still moving."""
    n = len(targets)
    targets = [dict(t) for t in targets]
    poses = ret.solve_many(targets, shapes, orient)
    pairs = [_closest_pair(rp, rl) for rp, rl in recorded]

    def gap_vector(a, b, point, seg):
        v = a[point] - _nearest_on(a[point], b[_SEGMENTS[seg, 0]], b[_SEGMENTS[seg, 1]])
        d = float(np.linalg.norm(v))
        return (v / d if d > 1e-9 else np.array([1.0, 0.0, 0.0])), d

    def rounds(step):
        active = list(range(n))
        for _ in range(CONTACT_ROUNDS):
            moving = []
            for i in active:
                m = step(i, ret.landmarks_both(poses[i]))
                if m is None:
                    continue
                side, direction, move = m
                mover, other = ("P", "L") if side == 0 else ("L", "P")
                targets[i][mover] = targets[i][mover] - 0.5 * move * direction
                targets[i][other] = targets[i][other] + 0.5 * move * direction
                moving.append(i)
            if not moving:
                return
            for i, pose in zip(moving, ret.solve_many([targets[i] for i in moving],
                                                      [shapes[i] for i in moving],
                                                      [orient[i] for i in moving]),
                               strict=True):
                poses[i] = pose
            active = moving

    def together(i, av):
        # the recording's touching fingertip onto the same bone
        side, tip, segment, _ = pairs[i]
        a, b = (av["P"], av["L"]) if side == 0 else (av["L"], av["P"])
        direction, d = gap_vector(a, b, tip, segment)
        move = d - 2 * FINGER_RADIUS
        return None if abs(move) < 0.002 else (side, direction, move)

    last: dict[int, float] = {}
    straight: set[int] = set()

    def apart(i, av):
        # where the avatar's other fingers (not the recording's: its fingers are thicker
        # or longer) pass into the other hand: along the sum of every penetrating point's
        # way out, since interlaced fingers pushed out one at a time push others in
        out, deepest = _way_out(av["P"], av["L"])
        length = float(np.linalg.norm(out))
        if deepest <= MAX_PENETRATION - 0.001 or length < 1e-9:
            return None
        if deepest >= last.get(i, np.inf):
            # no nearer the way out than a round ago: fingers interlaced so that every way
            # out of one pushes another in (two-handed B with a fitted thumb swung between
            # 1.0 and 1.7 cm for twenty rounds); from here the hands part along the line
            # between them, which frees every finger in the end
            straight.add(i)
        last[i] = deepest
        if i in straight:
            out = av["P"].mean(axis=0) - av["L"].mean(axis=0)
            length = float(np.linalg.norm(out))
            if length < 1e-9:
                return None
        return 0, out / length, -1.5 * (deepest - MAX_PENETRATION + 0.002)

    rounds(together)
    rounds(apart)
    return list(zip(poses, targets, strict=True))


def _way_out(p: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, float]:
    """``(direction, deepest)``: the penetration-weighted sum of the directions that take
    each point of hand ``p`` out of hand ``q``'s bones (and each of ``q``'s out of ``p``'s,
    reversed), and the deepest penetration."""
    total = np.zeros(3)
    deepest = 0.0
    for sign, a, b in ((1.0, p, q), (-1.0, q, p)):
        d = _point_segment(a, b[_SEGMENTS[:, 0]], b[_SEGMENTS[:, 1]])
        j = np.argmin(d, axis=1)
        depth = 2 * FINGER_RADIUS - d[np.arange(21), j]
        for i in np.flatnonzero(depth > 0):
            v = a[i] - _nearest_on(a[i], b[_SEGMENTS[j[i], 0]], b[_SEGMENTS[j[i], 1]])
            n = float(np.linalg.norm(v))
            if n > 1e-9:
                total += sign * depth[i] * v / n
        deepest = max(deepest, float(depth.max()))
    return total, deepest


@dataclass
class PoseImportReport:
    """What an import did: ``entries`` written, ``results`` per clip (figures), problems."""

    clips: int = 0
    entries: list = field(default_factory=list)
    results: dict[str, ClipResult] = field(default_factory=dict)
    problems: list[Problem] = field(default_factory=list)
    replaced: list[str] = field(default_factory=list)
    directory: str = ""


_WORKER: dict = {}


def _retarget_file(path: str, gloss: str, meta: dict[str, str], model_cfg=None,
                   retargeter: Retargeter | None = None):
    """``(clip, result, None)`` or ``(None, None, problem)`` for one clip (also the worker
    of a process pool: problems come back as data, errors do not cross processes)."""
    ret = retargeter or _WORKER.get(model_cfg)
    if ret is None:
        ret = _WORKER[model_cfg] = Retargeter(model_cfg)
    try:
        rec = read_clip(path)
        clip, result = retarget_clip(rec, ret, gloss, meta)
    except InputFileError as e:
        return None, None, Problem.from_error(e)
    except PoseImportError as e:
        return None, None, Problem(str(e), path, None, gloss)
    return clip, result, None


#: Below this many clips a process pool costs more than it saves.
MIN_CLIPS_PER_WORKER = 6


def import_pose(
    clips: list[str | os.PathLike[str]],
    glosses: list[str],
    directory: str | os.PathLike[str] | None,
    *,
    source_label: str | None = None,
    license: str | None = None,
    lemmas: list[list[str]] | None = None,
    retargeter: Retargeter | None = None,
    workers: int | None = None,
) -> PoseImportReport:
    """Import each clip as the sign ``glosses[i]`` into the lexicon ``directory`` (``None``:
    retarget only, write nothing). A clip that fails is one problem; nothing is written for
    it; the others are still imported.

    ``workers``: processes that retarget clips in parallel (default: one per CPU, for
    at least :data:`MIN_CLIPS_PER_WORKER` clips each; a given ``retargeter`` means one).

    Raises:
        LexiconError: ``directory`` exists but is not a lexicon that can be written to.
    """
    from ..errors import LexiconError
    from ..lexicon.keyframes import format_keyframes, validate_keyframes
    from .fsw import ImportedEntry

    if len(glosses) != len(clips):
        raise ValueError(f"{len(clips)} clips but {len(glosses)} glosses")
    _pose_format()  # the install hint before any work
    if any(Path(c).suffix.lower() in VIDEO_SUFFIXES for c in clips):
        _holistic()  # likewise for a video, before anything is read
        if workers is None:
            workers = 1  # the tracker is the cost, and it runs threads of its own
    report = PoseImportReport(clips=len(clips),
                              directory=os.fspath(directory) if directory else "")
    metas = []
    for gloss in glosses:
        meta = {"gloss": gloss}
        if source_label:
            meta["source"] = source_label
        if license:
            meta["license"] = license
        metas.append(meta)
    paths = [os.fspath(c) for c in clips]
    if workers is None:
        workers = 1 if retargeter is not None else max(
            1, min(os.cpu_count() or 1, len(paths) // MIN_CLIPS_PER_WORKER))
    if workers > 1:
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(workers) as pool:
            done = list(pool.map(_retarget_file, paths, glosses, metas,
                                 chunksize=max(1, len(paths) // (4 * workers))))
    else:
        ret = retargeter or Retargeter()
        done = [_retarget_file(p, g, m, retargeter=ret)
                for p, g, m in zip(paths, glosses, metas, strict=True)]
    entries = []
    for i, (path, gloss, (clip, result, problem)) in enumerate(zip(paths, glosses, done,
                                                                     strict=True)):
        if problem is not None:
            report.problems.append(problem)
            continue
        data = format_keyframes(clip)
        _, errors = validate_keyframes(data, f"signs/{gloss}.xml", name=gloss)
        if errors:
            report.problems.append(Problem(f"cannot write: {errors[0].message}", path, None,
                                           gloss))
            continue
        lem = lemmas[i] if lemmas else [gloss.lower()]
        entry = ImportedEntry(gloss, "sign", lem, data, [("-", "")], [(path, None)],
                              confidence=clip.metadata["confidence"])
        result.entry = entry
        report.results[gloss] = result
        entries.append(entry)
    if directory is None or not entries:
        # nothing to write: a failed import leaves no folder or index behind
        report.entries = entries
        return report
    from .lexdir import write_entries

    try:
        written, replaced, refused = write_entries(Path(directory), entries)
    except OSError as e:
        raise LexiconError(f"cannot write: {e.strerror or e}", path=directory) from None
    report.entries = written
    report.replaced = replaced
    report.problems += refused
    return report
