"""Joint limits between keys: soft end ranges on the interpolated arms.

The arm IK keeps every key :data:`~signtrans.motion.posture.SOLVE_MARGIN` inside the joint
limits of :mod:`signtrans.motion.posture`, and the spline's limiter keeps each bone within the
range of its keys along its own direction of travel. Neither keeps an *anatomical* angle within
its limit between two keys: the angles are a swing–twist reading of the bone's rotation, and the
shortest arc between two rotations that bend differently does not keep their twist between the
keys' twists. UŽ's wrist flexes 86° between two keys that both pronate the forearm 76°; on the
way the pronation reached 86.8° (limit 80°). Signs and the transitions into them did the same by
2–7° (pronation, the wrist's deviation, the upper arm's rotation, the elbow).

A real joint's range ends softly: the tissue stiffens over the last degrees. :class:`SoftLimits`
gives each angle such an end range. Up to ``onset = limit − SOLVE_MARGIN`` (where every key the
IK solves lies) the angle is untouched; beyond it, ``onset + m · tanh((angle − onset) / m)``
with ``m = SOLVE_MARGIN − TARGET_MARGIN``, which never reaches ``limit − TARGET_MARGIN``. The map
has slope 1 and curvature 0 at the onset, so the curve keeps continuous angular velocity and
acceleration, and the keys within the IK's margin (contacts, handshapes) stay exactly as solved.
The angles and their corrections are the swing–twist angles of
:func:`~signtrans.motion.posture.anatomical_angles`:

* the wrist's flexion/extension and radial/ulnar deviation (its swing);
* pronation/supination: the forearm's twist plus the wrist's, corrected in the shares the
  radius and ulna turn them (:data:`~signtrans.motion.posture.FOREARM_TWIST_SHARE`);
* the elbow's flexion, and its spread off the hinge;
* the upper arm's internal/external rotation (its twist).

A twist is corrected by turning the bone about its own axis (the swing is untouched), a swing by
re-composing it with the corrected angle (the twist is untouched). A segment whose key is itself
past an onset (an authored pose, not one the IK solved) is left alone in that angle. Shoulder elevation and
extension and the elbow's height are positions of the arm, not joint angles to saturate: the
IK and the sign forms answer for those.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .. import rotation
from . import posture

__all__ = ["ELBOW_BELOW", "TARGET_MARGIN", "SoftLimits", "below_shoulder", "into_flexion_onset",
           "onto_hinge", "soft_limit"]

#: The soft range never brings an angle nearer its limit than this (degrees).
TARGET_MARGIN = 1.0

# (bone suffixes, component, low limit, high limit): component 0 flexion (swing about X),
# 1 spread (swing about Z), 2 twist; two bones: the twist of both together (pronation).
_CHANNELS = (
    (("Zapesti",), 0, -posture.WRIST_EXTEND, posture.WRIST_FLEX),
    (("Zapesti",), 1, -posture.WRIST_ULNAR, posture.WRIST_RADIAL),
    (("Predlokti", "Zapesti"), 2, -posture.PRONATION, posture.PRONATION),
    (("Predlokti",), 0, 0.0, posture.ELBOW_FLEX),
    (("Predlokti",), 1, -posture.ELBOW_OFF_HINGE, posture.ELBOW_OFF_HINGE),
    (("Paze",), 2, -posture.SHOULDER_EXTERNAL, posture.SHOULDER_INTERNAL),
)
_ARM = ("Paze", "Predlokti", "Zapesti")
#: A key counts as within its onset this near it (degrees): the IK clamps to the onset exactly.
_KEY_TOL = 1e-6
#: Probes per segment, and the farthest beyond a limit (degrees) an excursion between two keys
#: within it is taken for the interpolation's overshoot (measured: up to 29°, PUD sentence 48).
_PROBES, _MAX_OVERSHOOT = 17, 45.0
#: The largest bend (degrees) of a bone whose angles are corrected (the elbow's limit is 145°).
_MAX_SWING = 155.0
_SHARES = {("Predlokti", "Zapesti"): (posture.FOREARM_TWIST_SHARE,
                                      1.0 - posture.FOREARM_TWIST_SHARE)}


def soft_limit(x: np.ndarray, lo: float, hi: float, soft: float = posture.SOLVE_MARGIN,
               margin: float = TARGET_MARGIN) -> np.ndarray:
    """``x`` (degrees) with soft end ranges: unchanged within ``[lo + soft, hi − soft]``,
    beyond it ``onset ± m · tanh(excess / m)``, ``m = soft − margin``, so never nearer ``lo``
    or ``hi`` than ``margin``; slope 1 and curvature 0 at the onsets (C²)."""
    x = np.asarray(x, dtype=np.float64)
    m = soft - margin
    top, bottom = hi - soft, lo + soft
    out = np.where(x > top, top + m * np.tanh((x - top) / m), x)
    return np.where(x < bottom, bottom - m * np.tanh((bottom - x) / m), out)


#: Where a via key's elbow goes back toward its hinge (degrees): the soft range's onset.
_HINGE_ONSET = posture.ELBOW_OFF_HINGE - posture.SOLVE_MARGIN


def onto_hinge(skeleton, pose: np.ndarray) -> np.ndarray:
    """``pose`` ``(n_bones, 4)`` with each elbow off its hinge by more than the soft range's
    onset (``ELBOW_OFF_HINGE − SOLVE_MARGIN``) brought back to it, its flexion and twist kept;
    the same array where no elbow is that far off.

    The clearance's via keys start from a joint-space slerp of the move's ends and place by IK
    only the hand they route; the other arm keeps the slerp. A forearm whose flexion and twist
    both change (the transitions into the two-handed letters: 97° → 145° bent, −35° → 41°
    turned) is off its hinge there: D's lift key held the right elbow 18.4° off it (limit 10°),
    a key the soft ranges leave alone as authored. Back at the onset, the key is one the soft
    ranges start from, and the spline between it and its neighbours stays within the limit."""
    out = None
    for side in "PL":
        bone = f"{side}Predlokti"
        if bone not in skeleton.names:
            continue
        i = skeleton.index(bone)
        flex, spread, twist = posture.anatomical_angles(bone, pose[i])
        if abs(float(spread)) <= _HINGE_ONSET + _KEY_TOL:  # one already put back reads 6 + 4e-15
            continue
        if out is None:
            out = np.array(pose, dtype=np.float64, copy=True)
        q = posture._from_angles(bone, flex, np.clip(spread, -_HINGE_ONSET, _HINGE_ONSET), twist)
        out[i] = q if float(np.dot(q, pose[i])) >= 0.0 else -q
    return pose if out is None else out


#: Where an authored key's elbow flexion goes back to (degrees): the soft range's onset (the
#: IK itself still solves up to the limit, ``ik.ELBOW_MAX_FLEX``: solving within the onset
#: cost close touches their reach, docs/motion.md).
_FLEX_ONSET = posture.ELBOW_FLEX - posture.SOLVE_MARGIN
#: How far past the limit an authored elbow still counts as held at it (degrees): the
#: joint-limit bar's tolerance. One bent farther is an authored pose beyond the limit, left
#: alone like every other angle of such a key.
_FLEX_HELD = 0.5


def into_flexion_onset(skeleton, pose: np.ndarray, sides: str = "PL") -> np.ndarray:
    """``pose`` ``(n_bones, 4)`` with each elbow of ``sides`` bent past the soft range's onset
    (``ELBOW_FLEX − SOLVE_MARGIN``, 141°) but not past the limit (145°, within
    :data:`_FLEX_HELD`) bent back to the onset, its spread and twist kept; the same array
    where no elbow is so bent.

    The two-handed letters are recorded poses whose elbows the importer clamped at the
    anatomical 145°, and many of their keys follow one another there: a key at the limit
    leaves a soft range no room, and the spline between two such keys overshot (R 150.5°,
    E 147.9°, CH 146.5°). At the onset the key is one the soft ranges start from; the hand moves by the 4° of the forearm's arc at most."""
    out = None
    for side in sides:
        bone = f"{side}Predlokti"
        if bone not in skeleton.names:
            continue
        i = skeleton.index(bone)
        flex, spread, twist = posture.anatomical_angles(bone, pose[i])
        flex = float(flex)
        if not (_FLEX_ONSET + _KEY_TOL < flex <= posture.ELBOW_FLEX + _FLEX_HELD):
            continue
        if out is None:
            out = np.array(pose, dtype=np.float64, copy=True)
        q = posture._from_angles(bone, _FLEX_ONSET, spread, twist)
        out[i] = q if float(np.dot(q, pose[i])) >= 0.0 else -q
    return pose if out is None else out


@dataclass(frozen=True, eq=False)
class SoftLimits:
    """The soft end ranges of a timeline's arms (see the module docstring).

    Attributes:
        names: the arm bones corrected (``sPaze``, ``sPredlokti``, ``sZapesti`` of each side
            with all three), ``bones`` ``(J,) int`` their skeleton indices.
        times: ``(K,)`` the spline's key times.
        eligible: ``(K - 1, 2, C) bool`` per segment, arm and channel of ``_CHANNELS``:
            whether both keys have the angle within its onsets and the curve between them
            goes no farther than ``_MAX_OVERSHOOT`` beyond the limit. A segment from or to a
            key that is itself past an onset (an authored pose the IK did not solve) is left
            as the spline gives it: a soft range there would move the key.
        overspeed: ``(K - 1,)`` per segment, how much faster than allowed the corrected
            curve turns an arm bone where the spline turns it slower (> 1: too fast; 0 where
            the corrections do not speed a bone up), or ``None`` without a ``max_speed``.
        over: ``(K - 1, 2)`` the same per segment and arm (``overspeed`` is its maximum over
            the arms), or ``None`` without a ``max_speed``: what :meth:`capped` needs.
    """

    names: tuple[str, ...]
    bones: np.ndarray
    times: np.ndarray
    eligible: np.ndarray
    overspeed: np.ndarray | None = None
    over: np.ndarray | None = None

    @classmethod
    def fit(cls, skeleton, spline, max_speed: float | None = None,
            cap: bool = True) -> SoftLimits | None:
        """The limits of ``spline`` (a :class:`~signtrans.motion.interpolate.QuaternionSpline`
        over ``skeleton``'s bones), or ``None`` if the skeleton has no complete arm or the
        spline a single key.

        ``max_speed`` (rad/s): moving a twist between the forearm and the wrist (pronation's
        shares) can turn one of them faster than the spline does, and faster than the
        spline's limiter allows (random keys of the timeline's property test: the wrist at
        26.2 rad/s where the spline peaks at 23.9, limit 24). :attr:`overspeed` says where
        (:func:`_overspeed`), so that the build can lengthen those segments; with ``cap``
        such a segment's arm also keeps the spline's curve (its corrections are 0 and flat
        at both keys of an eligible segment, so the curve stays continuous), the last resort.
        """
        names = tuple(f"{h}{b}" for h in "PL" for b in _ARM
                      if all(f"{h}{a}" in skeleton.names for a in _ARM))
        if not names or len(spline.times) < 2:
            return None
        bones = np.array([skeleton.index(n) for n in names])
        keys = np.asarray(spline.keys)
        inside = np.zeros((len(keys), len(names) // 3, len(_CHANNELS)), bool)
        for arm, angles in enumerate(_arm_angles(names, bones, keys)):
            for c, (parts, comp, lo, hi) in enumerate(_CHANNELS):
                value = sum(angles[b][:, comp] for b in parts)
                inside[:, arm, c] = (value <= hi - posture.SOLVE_MARGIN + _KEY_TOL) & (
                    value >= lo + posture.SOLVE_MARGIN - _KEY_TOL)
        eligible = inside[:-1] & inside[1:]
        # probe the segments: an excursion far beyond a limit is no overshoot of two keys
        # within it (a wrist swung through 180° reads its deviation as 0 at the key)
        n_seg = len(keys) - 1
        tau = np.linspace(0.0, 1.0, _PROBES)
        probed = spline.evaluate_segments(np.repeat(np.arange(n_seg), _PROBES),
                                          np.tile(tau, n_seg), bones)
        full = np.zeros((len(probed),) + keys.shape[1:])
        full[:, bones] = probed
        for arm, angles in enumerate(_arm_angles(names, bones, full)):
            # near a swing of 180° the swing–twist reading is singular (its twist and its
            # swing's axis jump): no correction of a bone bent that far
            regular = {b: (np.hypot(angles[b][:, 0], angles[b][:, 1]).reshape(n_seg, _PROBES)
                           .max(axis=1) < _MAX_SWING) for b in _ARM}
            for c, (parts, comp, lo, hi) in enumerate(_CHANNELS):
                value = sum(angles[b][:, comp] for b in parts).reshape(n_seg, _PROBES)
                eligible[:, arm, c] &= (value.max(axis=1) <= hi + _MAX_OVERSHOOT) & (
                    value.min(axis=1) >= lo - _MAX_OVERSHOOT)
                for b in parts:
                    eligible[:, arm, c] &= regular[b]
        times = np.asarray(spline.times, dtype=np.float64)
        overspeed = over = None
        if max_speed is not None and np.any(eligible):
            over = _overspeed(names, bones, spline, eligible, full, tau, max_speed)
            overspeed = over.max(axis=1)
        if not np.any(eligible):
            return None
        limits = cls(names, bones, times, eligible, overspeed, over)
        return limits.capped() if cap else limits

    def capped(self) -> SoftLimits | None:
        """These limits with ``cap``: an arm of a segment whose corrected curve turns too
        fast (:attr:`over` > 1) keeps the spline's curve there (not eligible); ``None`` where
        no segment is left eligible. The same as :meth:`fit` with ``cap`` on the same spline,
        without probing it again (the build checks without ``cap`` first and caps only what
        its rounds of lengthening left too fast)."""
        if self.over is None:
            return self
        eligible = self.eligible & ~(self.over > 1.0)[:, :, None]
        if not np.any(eligible):
            return None
        return replace(self, eligible=eligible)

    def apply(self, times: np.ndarray, poses: np.ndarray) -> np.ndarray:
        """``poses`` ``(..., n_bones, 4)`` (the spline at ``times`` ``(...)``) with every arm
        angle in its soft range; the same array when no angle is past an onset, else a
        corrected copy (only the poses past an onset differ)."""
        poses = np.asarray(poses, dtype=np.float64)
        flat = poses.reshape((-1,) + poses.shape[-2:])
        t = np.asarray(times, dtype=np.float64).reshape(-1)
        seg = np.clip(np.searchsorted(self.times, t, side="right") - 1, 0, len(self.eligible) - 1)
        out = None
        for arm, angles in enumerate(_arm_angles(self.names, self.bones, flat)):
            side = self.names[3 * arm][0]
            delta = {b: np.zeros_like(angles[b]) for b in _ARM}
            for c, (parts, comp, lo, hi) in enumerate(_CHANNELS):
                value = sum(angles[b][:, comp] for b in parts)
                change = np.where(self.eligible[seg, arm, c], soft_limit(value, lo, hi) - value,
                                  0.0)
                for b, share in zip(parts, _SHARES.get(parts, (1.0,)), strict=True):
                    delta[b][:, comp] += share * change
            for k, b in enumerate(_ARM):
                moved = np.nonzero(np.any(delta[b] != 0.0, axis=1))[0]
                if not len(moved):
                    continue
                if out is None:
                    out = flat.copy()
                new = angles[b][moved] + delta[b][moved]
                col = self.bones[3 * arm + k]
                q = posture._from_angles(f"{side}{b}", new[:, 0], new[:, 1], new[:, 2])
                # keep each quaternion's sign as the spline gave it (signs aligned along time)
                same = np.sum(q * flat[moved, col], axis=-1, keepdims=True) >= 0.0
                out[moved, col] = np.where(same, q, -q)
        return poses if out is None else out.reshape(poses.shape)


#: Probes per segment of the speed check of corrected segments: a correction's onset
#: sharpens the speed's peak (a wrist at 24.4 rad/s between probes 1/16 of its segment apart
#: that read 23.5, and 25.1 at 2,000 fps).
_SPEED_PROBES = 129


def _overspeed(names, bones, spline, eligible: np.ndarray, probed: np.ndarray,
               tau: np.ndarray, max_speed: float) -> np.ndarray:
    """``(S, arms)`` for each segment and arm, the fastest the corrected curve turns one of
    the arm's bones, as a multiple of ``max_speed`` less a margin, where that is faster than
    the spline turns it (0 elsewhere). ``probed``: ``(S * P, n_bones, 4)`` the spline at
    fractions ``tau`` ``(P,)`` of each of the ``S`` segments; the segments corrected there
    are probed again, :data:`_SPEED_PROBES` times."""
    from .. import rotation

    times = np.asarray(spline.times, dtype=np.float64)
    n_seg = len(times) - 1
    out = np.zeros((n_seg, len(names) // 3))
    dt = np.diff(times)
    limits = SoftLimits(names, bones, times, eligible)
    at = (times[:-1, None] + tau[None, :] * dt[:, None]).reshape(-1)
    corrected = limits.apply(at, probed)
    if corrected is probed:
        return out
    moved = np.any(corrected[:, bones] != probed[:, bones], axis=(1, 2))
    segs = np.nonzero(moved.reshape(n_seg, len(tau)).any(axis=1))[0]
    fine = np.linspace(0.0, 1.0, _SPEED_PROBES)
    raw = np.zeros((len(segs) * len(fine), probed.shape[1], 4))
    raw[..., 0] = 1.0
    raw[:, bones] = spline.evaluate_segments(np.repeat(segs, len(fine)),
                                             np.tile(fine, len(segs)), bones)
    # the probes' times, inside each segment (its end key belongs to the next one)
    at = (times[segs, None] + np.minimum(fine, 1.0 - 1e-9)[None, :] * dt[segs, None])
    soft = limits.apply(at.reshape(-1), raw)

    def peaks(poses):  # (segs, arms): the fastest of each arm's bones on each segment
        q = poses[:, bones].reshape(len(segs), len(fine), len(bones), 4)
        step = rotation.angle_between(q[:, :-1], q[:, 1:]).max(axis=1)
        speed = step / (dt[segs, None] * (fine[1] - fine[0]))
        return speed.reshape(len(segs), -1, 3).max(axis=-1)

    fast, slow = peaks(soft), peaks(raw)
    # a margin: sampled peaks still slightly underestimate the true one
    out[segs] = np.where(fast > slow, fast / (0.995 * max_speed), 0.0)
    return out


def _arm_angles(names, bones, flat: np.ndarray):
    """Per arm of ``names`` (three bones each): ``{bone suffix: (F, 3) degrees}`` of the
    poses ``flat`` ``(F, n_bones, 4)``."""
    for i in range(0, len(names), 3):
        yield {b: np.stack(posture.anatomical_angles(names[i + k], flat[:, bones[i + k]]), -1)
               for k, b in enumerate(_ARM)}


#: How far below the shoulder joint (m) a via key's elbow is brought where its hand is below
#: the top of the head (:func:`below_shoulder`): the spline rises above a key that stands
#: higher than its neighbours. CHLAPEC's key 1.4 cm below the shoulder, between two 6 cm
#: below, was overshot to 1.0 cm above; brought to 1 cm below (``ik.ELBOW_CLEARANCE``, the
#: IK's girdle's margin) it was not moved, at 3 cm the spline stays 0.6 cm below.
ELBOW_BELOW = 0.03
# (ArmAngles field, limit) of the angles a swivel can move: a key's turn may take none of
# them past its soft range's onset (or further past it, where the key already was)
_SWIVEL_GUARDS = (
    ("wrist_flex", posture.WRIST_FLEX), ("-wrist_flex", posture.WRIST_EXTEND),
    ("wrist_deviation", posture.WRIST_RADIAL), ("-wrist_deviation", posture.WRIST_ULNAR),
    ("pronation", posture.PRONATION), ("-pronation", posture.PRONATION),
    ("shoulder_rotation", posture.SHOULDER_INTERNAL),
    ("-shoulder_rotation", posture.SHOULDER_EXTERNAL),
    ("shoulder_extension", posture.SHOULDER_EXTEND),
)
#: The shares of the full turn tried, the largest first, where the full one would take an
#: angle past its onset.
_SWIVEL_SHARES = (1.0, 0.75, 0.5, 0.25)


#: The farthest (m) the palm centre of a turned key may move: the wrist held at its onset
#: turns the hand a little from where it was (a touching via key stays on the skin).
_SWIVEL_HAND_MOVE = 0.002


def _hand_point(abs_t, abs_q, w: int, palm) -> np.ndarray:
    """``(3,)`` the palm centre (``palm``, in the hand's frame; ``None``: the wrist)."""
    return abs_t[w] + (rotation.rotate(abs_q[w], palm) if palm is not None else 0.0)


def _guarded(a) -> np.ndarray:
    """``(len(_SWIVEL_GUARDS),)`` the guarded angles of one pose's :class:`ArmAngles`."""
    return np.array([(-1.0 if name[0] == "-" else 1.0) * float(getattr(a, name.lstrip("-"))[0])
                     for name, _ in _SWIVEL_GUARDS])


def below_shoulder(skeleton, pose: np.ndarray, ceiling: float | dict = ELBOW_BELOW,
                   sides: str = "PL") -> np.ndarray:
    """``pose`` ``(n_bones, 4)`` with each arm of ``sides`` whose hand is below the top of
    the head and whose elbow is less than ``ceiling`` (m; or ``{side: m}``) below the
    shoulder joint turned about its shoulder–wrist line (its swivel) until the elbow is that
    far below, or as low as the turn takes it; the wrist stays where it was and the hand
    turned as it was (the wrist's own rotation takes the turn back), so the hand does not
    move. A turn that would take the wrist, the forearm's twist or the upper arm's twist past
    its soft range's onset is taken in part (:data:`_SWIVEL_SHARES`), or not at all. The
    same array where no arm is turned.

    The clearance's via keys are the joint-space slerp of the move's ends with a hand
    placed where it is routed: the girdle and upper arm of the slerp, the hand at a place
    the ends' IK did not solve, and nothing holds the elbow down there as the IK does at its
    keys. VYPADAT's V moving round the eyes had its surface keys 0.1 and 0.4 cm above the
    shoulder (0.6 cm between them), CHLAPEC's way onto the forehead a key 1.4 cm below it
    between two 6 cm below, which the spline overshot to 1.0 cm above."""
    from ..character.kinematics import absolute_transforms, local_rotations
    from .ik import palm_centre

    out = None
    for side in sides:
        names = [f"{side}{b}" for b in ("Paze", "Predlokti", "Zapesti")]
        if any(n not in skeleton.names for n in names):
            continue
        want = -float(ceiling[side] if isinstance(ceiling, dict) else ceiling)
        cur = pose if out is None else out
        a0 = posture.arm_angles(skeleton, cur, side)
        if a0.hand_above_head[0] or float(a0.elbow_height[0]) <= want:
            continue
        s, e, w = (skeleton.index(n) for n in names)
        abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation,
                                              local_rotations(skeleton, cur))
        axis = abs_t[w] - abs_t[s]
        length = float(np.linalg.norm(axis))
        if length < 1e-6:
            continue
        axis /= length
        elbow = abs_t[e] - abs_t[s]
        along = float(np.dot(elbow, axis)) * axis
        across, side_v = elbow - along, np.cross(axis, elbow)

        def height(phi, z=(along[2], across[2], side_v[2])):
            # the elbow's height above the shoulder joint, the arm turned by phi
            return z[0] + np.cos(phi) * z[1] + np.sin(phi) * z[2]

        # the lowest point of the elbow's circle; from 0 toward it the height falls
        lowest = float(np.arctan2(-side_v[2], -across[2]))
        if height(lowest) >= height(0.0) - 1e-9:
            continue
        lo, hi = 0.0, 1.0
        if height(lowest) < want:
            for _ in range(40):
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if height(mid * lowest) > want else (lo, mid)
        full = hi * lowest
        g0 = _guarded(a0)
        onsets = np.array([limit for _, limit in _SWIVEL_GUARDS]) - posture.SOLVE_MARGIN
        room = np.maximum(onsets, g0) + _KEY_TOL
        palm = palm_centre(skeleton, side)
        hand_at = _hand_point(abs_t, abs_q, w, palm)
        wrist_within = not bool(posture.limit_wrist(side, cur[w], posture.SOLVE_MARGIN)[1])
        frame_s = rotation.multiply(abs_q[s], rotation.conjugate(cur[s]))
        frame_w = rotation.multiply(abs_q[w], rotation.conjugate(cur[w]))
        for share in _SWIVEL_SHARES:
            world = rotation.from_axis_angle(axis, share * full)
            trial = np.array(cur, dtype=np.float64, copy=True)
            # the turn is in model space; a key's rotation is in its bone's rest frame
            # (the bone's absolute rotation without the key's own)
            turn_s = rotation.multiply(rotation.multiply(rotation.conjugate(frame_s), world),
                                       frame_s)
            trial[s] = rotation.normalize(rotation.multiply(turn_s, cur[s]))
            # the hand's frame turns with the forearm: the wrist turns it back
            back_w = rotation.multiply(rotation.multiply(rotation.conjugate(frame_w),
                                                         rotation.conjugate(world)), frame_w)
            trial[w] = rotation.normalize(rotation.multiply(back_w, cur[w]))
            if wrist_within:
                # a wrist the IK held at its onset (CHLAPEC's radial deviation, 16°) turns
                # past it by a fraction of a degree: held there, the hand as near as it goes
                q_w = posture.limit_wrist(side, trial[w], posture.SOLVE_MARGIN)[0]
                trial[w] = q_w if float(np.dot(q_w, trial[w])) >= 0.0 else -q_w
            a1 = posture.arm_angles(skeleton, trial, side)
            t1, q1, _ = absolute_transforms(skeleton, skeleton.translation,
                                            local_rotations(skeleton, trial))
            moved = float(np.linalg.norm(_hand_point(t1, q1, w, palm) - hand_at))
            if (np.all(_guarded(a1) <= room) and not a1.hand_above_head[0]
                    and moved <= _SWIVEL_HAND_MOVE):
                out = trial
                break
    return pose if out is None else out
