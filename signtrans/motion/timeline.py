"""The sequencer: a plan's clips placed in time, and the poses it gives at any time.

:meth:`Timeline.build` walks the plan and lays down **keys** (a full pose per key, one rotation
per skeleton bone):

1. the ready pose (:func:`ready_pose`, hands in front) at ``t = 0``, held for
   ``policy.lead_in``;
2. for each item: a ``pause`` holds the current pose for the policy's length of its
   punctuation; ``dropped`` and ``skipped`` items take no time; any other item plays its clips
   in order. A clip's first keyframe is reached from wherever the previous one ended, over a
   transition whose length the policy chooses (``from_rest``, ``between_signs``,
   ``between_letters`` inside a fingerspelled word, ``after_pause``); every later keyframe
   takes its own ``time``. Bones a keyframe omits keep their previous value, except that
   bones an item never sets relax to rest over the transition into it
   (``policy.relax_unused``: the other hand drops after a two-handed sign). A keyframe's
   ``hold`` (and the policy's ``sign_hold``/``letter_hold`` at a clip's last keyframe) adds a
   second key with the same pose;
3. back to the ready pose over ``policy.to_rest``, held for ``policy.lead_out`` (a pause
   after the last sign is not played; other pauses settle toward the ready pose).

Everything is divided by ``speed``. Hand placements are solved by arm IK when their keyframe
is laid down (:mod:`signtrans.motion.ik`; the palm centre goes to the target), so later
keyframes hold the solved arm like any other bone. A transition in which a wrist travels far
gets a *via* key halfway, with the arm placed by IK on the hand's straight path, so that the
hand does not sweep out sideways (``policy.via_keys``). A left-handed timeline mirrors every
key pose (:mod:`signtrans.motion.mirror`).

The keys are joined by the rotation spline of :mod:`signtrans.motion.interpolate`. Between
two stops (rest, holds, pauses) the key velocities follow the C² condition over all the keys
of the run, clips and transitions alike (a clip whose last key repeats its first is a closed
loop, such as a circle, and gets the periodic condition), so the acceleration is continuous
and the motion flows through a sign without a stop at each key; each stop-to-stop movement
is a minimum-jerk stroke, a via key its middle (:func:`_fit_c2`).
Easing (a keyframe's ``ease``): ``smooth`` (default) as above; ``linear``: the way into the key
at constant speed; ``in``: start from rest at the previous key; ``out``: come to rest at this
key.

Finally no joint may turn faster than ``policy.max_speed × speed`` (rad/s, relative to its
parent): segments that would are lengthened (and the spline refitted) until none does.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from itertools import islice
from typing import TYPE_CHECKING

import numpy as np

from .. import rotation
from ..errors import KeyframeError, OptionError
from .interpolate import (
    QuaternionSpline,
    acceleration_residuals,
    key_velocities,
    run_tangents,
    stroke_pace,
)
from .limits import ELBOW_BELOW, SoftLimits, below_shoulder, into_flexion_onset, onto_hinge
from .policy import DEFAULT_POLICY, TransitionPolicy

if TYPE_CHECKING:
    from ..character.model import Skeleton
    from ..lexicon.keyframes import Clip
    from ..lexicon.plan import PlanItem

__all__ = ["Continuation", "Cue", "KeyRef", "Timeline", "frame_count", "ready_pose"]

_TIMED_KINDS_EXCLUDED = ("pause", "dropped", "skipped")
_EASINGS = (None, "smooth", "linear", "in", "out")


@dataclass(frozen=True)
class Cue:
    """A stretch of the timeline with a text: a subtitle, a gloss.

    Attributes:
        start, end: seconds, ``start <= end``.
        text: the words (for :attr:`Timeline.words`) or the gloss.
        kind: the plan item's kind (``sign``, ``fingerspelled``, ``pause``, …) or ``""``.
    """

    start: float
    end: float
    text: str
    kind: str = ""

    def to_json(self) -> dict:
        """A JSON-ready dict (the plan's gloss track)."""
        return {"start": round(self.start, 4), "end": round(self.end, 4), "text": self.text,
                "kind": self.kind}


@dataclass(frozen=True)
class KeyRef:
    """Where a key of the timeline came from.

    Attributes:
        key: index of the key in :attr:`Timeline.times`.
        role: ``rest``, ``keyframe``, ``hold`` (the end of a hold), ``pause`` or ``via`` (a key
            the sequencer put halfway through a long transition).
        item: index of the plan item (``-1`` for the rest keys).
        clip: index of the clip among the item's clips (``-1`` when not a keyframe/hold).
        keyframe: index of the keyframe in its clip (``-1`` when not a keyframe/hold).
    """

    key: int
    role: str
    item: int = -1
    clip: int = -1
    keyframe: int = -1


@dataclass(frozen=True)
class Continuation:
    """Where a timeline ended, for the timeline of the next sentence to go on from
    (:meth:`Timeline.build`'s ``start``; :attr:`Timeline.end`).

    A text's sentences flow into each other: the next one starts from the pose and at the
    time the previous one ended, with its transition chosen by what came last. Built from a
    key at which the motion stops (the end of a pause), the pieces join into exactly the
    timeline of the whole text, because the spline's velocities are solved run by run between
    stops.

    Attributes:
        pose: ``(n_bones, 4) float64`` the last key's pose before any mirroring.
        time: seconds from the text's start to this point (the next timeline's
            :attr:`Timeline.offset`).
        state: what the next transition starts from: ``rest``, ``pause`` or ``sign``.
        stop: whether the last key is a stop (the motion at rest there): only then does a
            continued build equal the one-piece one.
        blinks: the non-manual blink schedule's state, ``(last blink, pending candidates)``
            in text seconds (:meth:`~signtrans.motion.nonmanual.NonManualTrack.build`), or
            ``None`` without the non-manual channels.
        carry: the non-manual curves that run on into the next sentence (a question's brows
            easing out after its pause): :attr:`NonManualTrack.carry`.
    """

    pose: np.ndarray
    time: float
    state: str
    stop: bool
    blinks: tuple | None = None
    carry: tuple = ()


def frame_count(duration: float, fps: float) -> int:
    """Frames of a timeline of ``duration`` seconds at ``fps``: ``floor(duration·fps) + 1``.

    Frame i shows time ``i / fps``, from 0 through the last frame time not after the end (a
    nanosecond of slack absorbs float rounding, so 2 s at 25 fps is 51 frames).
    """
    return int(math.floor(duration * fps + 1e-9)) + 1


#: The ready pose's palm centres (right hand; the left is its mirror image), as fractions of
#: the skeleton's measures: across from the midline (× shoulder width), in front of the
#: shoulders (× arm length) and up from the hips (× hip-to-shoulder height).
_READY_ACROSS = 0.5
_READY_FORWARD = 0.5
_READY_UP = 0.3
#: The ready pose's finger flexion (degrees) at the knuckle, middle and end joints: relaxed.
_READY_CURL = {"A": 12.0, "B": 18.0, "C": 10.0}


def ready_pose(skeleton: Skeleton) -> np.ndarray:
    """``(n_bones, 4)`` the relaxed ready pose a sentence starts and ends in: both hands in
    front of the body just above the hips, palms turned up and in, fingers loosely curled,
    upper arms hanging almost straight down. Placed by the arm IK from the skeleton's own
    measures, so it fits any avatar; a skeleton without the arm chains gets the rest pose.
    """
    from ..character.anatomy import anatomical_rotation
    from ..character.kinematics import joint_positions
    from ..errors import ModelError
    from .ik import palm_centre, solve_arm

    n = len(skeleton)
    pose = rotation.identity(n)
    names = skeleton.names
    try:
        joints = joint_positions(skeleton, pose)
        shoulder = {h: joints[skeleton.index(f"{h}Paze")] for h in "PL"}
        wrist = {h: joints[skeleton.index(f"{h}Zapesti")] for h in "PL"}
    except (KeyError, ModelError):
        return pose
    hips_z = float(joints[:, 2].min()) if "Panev" not in names else float(
        joints[skeleton.index("Panev")][2])
    mid_x = 0.5 * float(shoulder["P"][0] + shoulder["L"][0])
    arm = float(np.linalg.norm(shoulder["P"] - wrist["P"]))
    height = float(shoulder["P"][2]) - hips_z
    for hand in ("P", "L"):
        side = float(np.sign(shoulder[hand][0] - mid_x)) or (-1.0 if hand == "P" else 1.0)
        across = abs(float(shoulder[hand][0]) - mid_x) * _READY_ACROSS
        target = np.array([mid_x + side * across, float(shoulder[hand][1]) - _READY_FORWARD * arm,
                           hips_z + _READY_UP * height])
        palm = np.array([-side * 0.8, 0.0, 0.6])
        fingers = np.array([-side * 0.35, -1.0, 0.0])
        try:
            solution = solve_arm(skeleton, pose, hand, target, palm=palm, fingers=fingers,
                                 hand_point=palm_centre(skeleton, hand), contact=False)
        except ModelError:
            continue
        for bone, q in solution.rotations.items():
            pose[skeleton.index(bone)] = q
        for i, name in enumerate(names):
            if (name.startswith(hand) and name[-1] in _READY_CURL
                    and name[1:-1] in ("UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")):
                pose[i] = anatomical_rotation(name, _READY_CURL[name[-1]])
    return pose


class _Builder:
    """Key table under construction."""

    def __init__(self, start: np.ndarray) -> None:
        self.durations: list[float] = [0.0]
        self.poses: list[np.ndarray] = [start]
        self.stops: list[bool] = [True]
        self.linear: list[bool] = []  # per segment (into key i + 1)
        self.refs: list[KeyRef] = [KeyRef(0, "rest")]

    @property
    def last(self) -> int:
        return len(self.poses) - 1

    def add(self, duration: float, pose: np.ndarray, *, stop: bool = False,
            linear: bool = False) -> int:
        self.durations.append(duration)
        self.poses.append(pose)
        self.stops.append(stop)
        self.linear.append(linear)
        return self.last

    def hold(self, duration: float, role: str, toward: np.ndarray | None = None,
             fraction: float = 0.0, **where) -> None:
        """Keep the current pose for ``duration`` seconds (both ends at rest), or, with
        ``toward``, drift that ``fraction`` of the way to that pose meanwhile."""
        if duration <= 0.0:
            return
        self.stops[-1] = True
        pose = self.poses[-1]
        if toward is not None and fraction > 0.0:
            pose = rotation.slerp(pose, toward, fraction)
        k = self.add(duration, pose, stop=True)
        self.refs.append(KeyRef(k, role, **where))


def _is_letter(item: PlanItem, clip_index: int, clip: Clip) -> bool:
    """Whether a clip is a fingerspelled letter (its transitions are the short ones)."""
    if item.kind == "fingerspelled":
        return True
    if item.kind != "compound":
        return False
    name = item.clips[clip_index] if clip_index < len(item.clips) else clip.name
    # letter glosses are one letter ("J", "Á") or the digraph CH, and a repeated letter is the
    # letter's gloss with "+" (the lexicon's convention: "N+", "CH+")
    base = name[:-1] if name.endswith("+") else name
    return (len(base) == 1 and base.isalpha()) or base == "CH"


class Timeline:
    """Poses over time (see the module docstring for how they are laid down).

    Attributes:
        bones: the skeleton's bone names, the order of a pose's rows.
        spline: the rotation curve (:class:`~signtrans.motion.interpolate.QuaternionSpline`).
        keys: where each key came from (:class:`KeyRef`, several may share one key).
        words: subtitle cues: the source words of each signed item (see :meth:`build`).
        glosses: one cue per signed item and pause, with its gloss and kind.
        clip_cues: one cue per played clip (a sign, a letter), with the clip's name.
        left_handed: whether the poses were mirrored.
        nonmanual: the face, head and body channels
            (:class:`~signtrans.motion.nonmanual.NonManualTrack`) composed onto the manual
            poses by :meth:`pose_at`, :meth:`poses_at` and :meth:`sample`, or ``None``. The
            spline (and :attr:`key_poses`) is the manual channel alone.
        offset: seconds of the text before this timeline (0 unless it continues another
            one: :meth:`build`'s ``start``); its own times start at 0.
        end: where it ended (:class:`Continuation`), for the next sentence's build.
        limits: the soft end ranges that keep the arm joints within their limits between
            keys (:class:`~signtrans.motion.limits.SoftLimits`), applied by :meth:`poses_at`
            before the non-manual channels, or ``None``; the spline is uncorrected.
    """

    def __init__(self, bones: tuple[str, ...], spline: QuaternionSpline, keys: tuple[KeyRef, ...],
                 words: list[Cue], glosses: list[Cue], clip_cues: list[Cue],
                 left_handed: bool = False, nonmanual=None, offset: float = 0.0,
                 end: Continuation | None = None, limits=None) -> None:
        self.bones = bones
        self.spline = spline
        self.keys = keys
        self.words = words
        self.glosses = glosses
        self.clip_cues = clip_cues
        self.left_handed = left_handed
        self.nonmanual = nonmanual
        self.offset = float(offset)
        self.end = end
        self.limits = limits

    # ------------------------------------------------------------------ queries
    @property
    def duration(self) -> float:
        """Seconds from the first frame to the last (rest to rest)."""
        return float(self.spline.times[-1])

    @property
    def times(self) -> np.ndarray:
        """``(K,) float64`` the key times (s)."""
        return self.spline.times

    @property
    def key_poses(self) -> np.ndarray:
        """``(K, n_bones, 4) float64`` the key poses, ``w x y z`` (signs aligned along time)."""
        return self.spline.keys

    def pose_at(self, t: float) -> np.ndarray:
        """``(n_bones, 4) float64`` keyframe-relative rotations (``w x y z``, skeleton bone
        order, identity = rest) at time ``t`` seconds; clamped to ``[0, duration]``."""
        return self.poses_at(np.float64(t))

    def poses_at(self, times: np.ndarray) -> np.ndarray:
        """``(..., n_bones, 4)`` poses at an array of times ``(...)``."""
        times = np.asarray(times, dtype=np.float64)
        poses = self.spline.evaluate(times)
        if self.limits is not None:
            poses = self.limits.apply(times, poses)
        if self.nonmanual is not None:
            poses = self.nonmanual.apply(poses, np.clip(times, 0.0, self.duration))
        return poses

    def frame_count(self, fps: float) -> int:
        """``floor(duration · fps) + 1`` (:func:`frame_count`)."""
        return frame_count(self.duration, fps)

    def frame_times(self, fps: float) -> np.ndarray:
        """``(n_frames,) float64``: frame i at ``i / fps``."""
        _check_fps(fps)
        return np.arange(self.frame_count(fps)) / float(fps)

    def sample(self, fps: float) -> np.ndarray:
        """``(n_frames, n_bones, 4) float64`` poses of every frame (frame i at time i / fps,
        ``n_frames = floor(duration · fps) + 1``), computed in one vectorised pass."""
        return self.poses_at(self.frame_times(fps))

    def __repr__(self) -> str:
        return (f"Timeline({self.duration:.3f} s, {len(self.times)} keys, "
                f"{len(self.bones)} bones, {len(self.words)} words)")

    # ------------------------------------------------------------------ building
    @classmethod
    def build(
        cls,
        items: Sequence[tuple[PlanItem, Sequence[Clip]]],
        skeleton: Skeleton,
        *,
        sites=None,
        policy: TransitionPolicy | None = None,
        speed: float = 1.0,
        left_handed: bool = False,
        nonmanual: bool = False,
        mouthing: bool = True,
        memo: dict | None = None,
        start: Continuation | None = None,
        final: bool = True,
    ) -> Timeline:
        """The timeline of a resolved plan.

        Args:
            items: each plan item with the clips the lexicon resolved for it (handshapes
                expanded); pause, dropped and skipped items have none.
            skeleton: the avatar's skeleton (the pose rows follow its bone order).
            sites: the avatar's body sites for hand placements with a named ``location``
                (see :func:`signtrans.motion.ik.resolve_site`); ``None`` allows only absolute
                points.
            policy: transition, hold and pause lengths (:data:`DEFAULT_POLICY`).
            speed: tempo factor: 2 signs twice as fast (every duration halves).
            left_handed: mirror every pose (the left hand leads).
            nonmanual: add the face, head and body channels (:attr:`nonmanual`; the
                pipeline does; off here so that a bare timeline is the manual channel).
            mouthing: with ``nonmanual``, play the mouthing (``False``: the jaw and lips
                stay neutral; every other bone is as with it).
            memo: a dict kept between builds (the pipeline keeps one) in which the solved
                placements and via keys of repeated letters and signs (those of the
                transitions and of the signs' own movements) and the ready pose are
                remembered, so that the next sentence does not solve them again
                (:func:`_place_once`, :func:`_via_once`, :func:`_surface_via_once`); at most
                :data:`_MEMO_SIZE` of each. ``None``: within this build only.
            start: go on from where the previous sentence's timeline ended (its
                :attr:`end`) instead of from the ready pose: no lead-in, the first key is its
                last pose, the first transition the one its state calls for, and the
                non-manual blinks keep their rhythm. The times of this timeline start at 0;
                :attr:`offset` says where that is in the text. ``None``: a text's start.
            final: whether the text ends with these items: back to the ready pose and the
                lead-out. ``False``: the last pause is held like any other (more sentences
                follow) and the timeline ends at its last key.

        A text cut into sentences that each end in a pause (:func:`chunks`), built one after
        the other with ``start`` = the previous :attr:`end` and ``final`` only for the last,
        gives the same keys, times (plus :attr:`offset`) and cues as one build of the whole
        text (the manual channel to float rounding; the non-manual body sway is sampled per
        piece, so it differs by a fraction of a degree near the joins).

        The :attr:`words` cues: one per signed item, from the start of the transition into it
        to the end of its last keyframe (with its hold). Words of dropped and skipped items are
        joined to the next signed item's cue (the last one at the end), and a pause's
        punctuation to the cue before it, whose time then runs to the end of the pause, so the
        subtitles show the whole sentence and do not blink off at a comma.

        Raises:
            KeyframeError: a keyframe names a bone the skeleton lacks, has a rotation that is
                not a finite non-zero quaternion, an unknown easing, a malformed placement, or
                a body site the avatar does not have (file, line and item in the message).
            OptionError: a speed that is not a positive number.
        """
        policy = policy or DEFAULT_POLICY
        try:
            speed = float(speed)
        except (TypeError, ValueError):
            raise OptionError(f"speed must be a number, not {speed!r}") from None
        if not (speed > 0.0 and math.isfinite(speed)):
            raise OptionError(f"speed must be a positive number, not {speed!r}")
        n = len(skeleton)
        index = {name: i for i, name in enumerate(skeleton.names)}
        placed, routed = _memo(memo, skeleton, sites)
        if not policy.ready_pose:
            rest = rotation.identity(n)
        elif memo is not None:
            # the same skeleton's ready pose (two arm IK solves) for every sentence of a text
            rest = memo.get("ready")
            if rest is None:
                rest = memo["ready"] = ready_pose(skeleton)
            rest = rest.copy()
        else:
            rest = ready_pose(skeleton)
        if start is None:
            b = _Builder(rest)
            b.hold(policy.lead_in / speed, "rest")
            state = "rest"  # what the next transition starts from: rest | pause | sign
        else:
            b = _Builder(np.array(start.pose, dtype=np.float64))
            b.stops[0] = bool(start.stop)
            state = start.state

        clip_runs: list[tuple[int, int]] = []  # first and last key of each clip
        item_spans: list[tuple[int, int, int]] = []  # (item, key before, last key)
        clip_spans: list[tuple[str, int, int]] = []
        pauses: list[tuple[int, int, int]] = []
        item_keys: list[tuple[int, int, int, int]] = []  # (item, before, first keyframe, last)
        signed = [i for i, (item, clips) in enumerate(items)
                  if item.kind not in _TIMED_KINDS_EXCLUDED and any(c.keyframes for c in clips or ())]
        last_signed = signed[-1] if signed else -1
        # the routing's keys keep their distance in the time a move will take once the
        # spline is slowed to the speed limits (_stroke_time)
        speeds = (policy.max_speed * speed, policy.max_wrist_speed * speed)
        for item_index, (item, clips) in enumerate(items):
            if item.kind == "pause":
                before = b.last
                # the pause after the last sign is the way back to the ready pose: standing
                # still first would only freeze the end
                if last_signed < 0 or item_index < last_signed or not final:
                    # the hands settle a little toward the ready pose instead of freezing,
                    # so sentences flow into each other
                    length = policy.pause_length(item.gloss, item.pause) / speed
                    if (state == "sign" and policy.via_keys and sites is not None
                            and policy.pause_settle > 0.0 and length > 0.0):
                        # a move like any other: routed round the body and off a touch
                        _settle_once(routed, b, skeleton, rest, length, policy.pause_settle,
                                     sites, item_index, speeds)
                    else:
                        b.hold(length, "pause", toward=rest if state == "sign" else None,
                               fraction=policy.pause_settle, item=item_index)
                pauses.append((item_index, before, b.last))
                if state == "sign":
                    state = "pause"
                continue
            played = [(ci, c) for ci, c in enumerate(clips or ()) if c.keyframes]
            if item.kind in ("dropped", "skipped") or not played:
                item_spans.append((item_index, -1, -1))
                continue
            item_before = b.last
            item_first = -1
            prev_letter = None
            relax = _unused_bones(played, index) if policy.relax_unused else ()
            for ci, clip in played:
                letter = _is_letter(item, ci, clip)
                clip_before = b.last
                first_key = None
                for ki, kf in enumerate(clip.keyframes):
                    if ki == 0:
                        if state == "rest":
                            dur = policy.from_rest
                        elif state == "pause":
                            dur = policy.after_pause
                        elif letter and prev_letter:
                            dur = policy.between_letters
                        else:
                            dur = policy.between_signs
                    else:
                        dur = kf.time * policy.movement_scale
                    dur /= speed
                    pose = b.poses[-1].copy()
                    if ki == 0 and ci == played[0][0]:
                        pose[list(relax)] = rest[list(relax)]
                    for bone, q in kf.rotations.items():
                        line = kf.lines.get(bone, kf.line)
                        if bone not in index:
                            raise KeyframeError("the avatar's skeleton has no such bone",
                                                clip.source, line, bone)
                        q = np.asarray(q, dtype=np.float64)
                        size = float(np.linalg.norm(q)) if q.shape == (4,) else 0.0
                        if not (math.isfinite(size) and size > 1e-6):
                            raise KeyframeError("the rotation is not a finite, non-zero "
                                                f"quaternion: {q.tolist()!r}", clip.source,
                                                line, bone)
                        pose[index[bone]] = q / size
                    # a recorded elbow held at its 145° limit: back to the soft range's onset
                    # (limits.into_flexion_onset); only the forearms this keyframe writes, not
                    # one it holds as the IK solved it for the key before
                    written = "".join(h for h in "PL" if f"{h}Predlokti" in kf.rotations)
                    if written:
                        pose = into_flexion_onset(skeleton, pose, written)
                    if written == "PL" and not kf.placements and sites is not None:
                        # a recorded pose of both arms (the two-handed letters): hands it
                        # puts together touch, not pass into each other (clearance)
                        from .clearance import unpress_hands

                        unpress_hands(sites, skeleton, pose)
                    if written == "PL" and not kf.placements:
                        # the importer's IK chose the recorded arms' elbows: one at the
                        # shoulder's height is swivelled down, the hands kept (recorded.py)
                        from .recorded import lower_elbows

                        pose = lower_elbows(skeleton, pose)
                    for placement in kf.placements:
                        _place_once(placed, skeleton, pose, placement, sites, clip, kf)
                    ease = kf.ease
                    if ease not in _EASINGS:
                        raise KeyframeError(f"unknown easing {ease!r} (known: linear, smooth, "
                                            "in, out)", clip.source, kf.line, clip.name)
                    ref = dict(item=item_index, clip=ci, keyframe=ki)
                    if dur <= 0.0 and np.allclose(pose, b.poses[-1], rtol=0.0, atol=1e-12):
                        # the same pose at the same time: one key serves both keyframes
                        b.refs.append(KeyRef(b.last, "keyframe", **ref))
                    else:
                        dur = max(dur, policy.min_segment / speed)
                        if ease == "in":
                            b.stops[-1] = True
                        if ki == 0 and policy.via_keys:
                            dur = _via_once(routed, b, skeleton, pose, dur, ease == "linear",
                                            sites, speeds=speeds)
                        elif policy.via_keys and sites is not None:
                            dur = _surface_via_once(routed, b, skeleton, pose, dur,
                                                    ease == "linear", sites,
                                                    clip.keyframes[ki - 1], kf, speeds)
                        k = b.add(dur, pose, stop=(ease == "out"), linear=(ease == "linear"))
                        b.refs.append(KeyRef(k, "keyframe", **ref))
                    if first_key is None:
                        first_key = b.last
                        if ci == played[0][0]:
                            item_first = b.last
                    last_key = b.last
                    hold = kf.hold * policy.hold_scale
                    if ki == len(clip.keyframes) - 1:
                        hold = max(hold, policy.letter_hold if letter else policy.sign_hold)
                    b.hold(hold / speed, "hold", **ref)
                clip_runs.append((first_key, last_key))
                clip_spans.append((clip.name, clip_before, b.last))
                state = "sign"
                prev_letter = letter
            item_spans.append((item_index, item_before, b.last))
            item_keys.append((item_index, item_before, item_first, b.last))
        if final:
            if state != "rest":
                dur = max(policy.to_rest, policy.min_segment) / speed
                if policy.via_keys:
                    dur = _via_once(routed, b, skeleton, rest, dur, False, sites,
                                    speeds=speeds)
                k = b.add(dur, rest, stop=True)
                b.refs.append(KeyRef(k, "rest"))
            b.hold(policy.lead_out / speed, "rest")
        if b.last == 0:
            # nothing at all, not even a lead-in: a single frame of rest
            b.hold(policy.min_segment / speed, "rest")

        poses = np.stack(b.poses)
        if left_handed:
            from .mirror import mirror_poses

            poses = mirror_poses(poses, skeleton)
        durations = np.array(b.durations[1:])
        vias = np.zeros(len(b.poses), bool)
        vias[[r.key for r in b.refs if r.role == "via"]] = True
        spline = _fit_limited(durations, poses, np.array(b.stops), np.array(b.linear),
                              clip_runs, policy.max_speed * speed, vias, skeleton,
                              policy.max_wrist_speed * speed)
        limits = SoftLimits.fit(skeleton, spline, policy.max_speed * speed, cap=False)
        for _ in range(_LIMIT_ROUNDS):
            if limits is None or limits.overspeed is None or limits.overspeed.max() <= 1.0:
                break
            # the soft end ranges turn a bone too fast there: slow those segments down as
            # the limiter does (with its 1 % to spare: stretched by the ratio alone, a PUD
            # sentence's segment came back at 1.0000x), and fit again
            over = limits.overspeed
            durations = np.diff(spline.times) * np.where(over > 1.0, 1.01 * over, 1.0)
            spline = _fit_limited(durations, poses, np.array(b.stops), np.array(b.linear),
                                  clip_runs, policy.max_speed * speed, vias, skeleton,
                                  policy.max_wrist_speed * speed)
            limits = SoftLimits.fit(skeleton, spline, policy.max_speed * speed, cap=False)
        if limits is not None and limits.overspeed is not None and limits.overspeed.max() > 1.0:
            # the last check's answer capped, not the same spline probed again
            limits = limits.capped()
        times = spline.times

        words, glosses = _item_cues([it for it, _ in items], item_spans, pauses, times)
        clip_cues = [Cue(float(times[a]), float(times[z]), name, "clip")
                     for name, a, z in clip_spans]
        offset = 0.0 if start is None else float(start.time)
        track = None
        blinks, carry = None, ()
        if nonmanual:
            from .nonmanual import ItemTiming, NonManualTrack

            plan = [it for it, _ in items]
            timings = [ItemTiming(i, float(times[a]), float(times[f]), float(times[z]))
                       for i, a, f, z in item_keys]
            attrs = [dict(clips[0].metadata) if it.kind in ("sign", "number") and clips
                     else {} for it, clips in items]
            track = NonManualTrack.build(
                plan, timings, [(float(times[a]), float(times[z])) for _, a, z in pauses],
                float(times[-1]), skeleton, spline.evaluate, attrs=attrs, mouthing=mouthing,
                speed=speed, touches=_touch_spans(items, b.refs, times, left_handed),
                offset=offset, blinks=None if start is None else start.blinks,
                final=final,
                rest=None if start is None else _mirrored(rest, skeleton, left_handed)[None],
                carry=() if start is None else start.carry)
            blinks, carry = track.blink_state, track.carry
        # a final timeline is back in the ready pose: what follows it starts from rest
        end = Continuation(b.poses[-1].copy(), offset + float(times[-1]),
                           "rest" if final else state, bool(b.stops[-1]), blinks, carry)
        return cls(tuple(skeleton.names), spline, tuple(b.refs), words, glosses, clip_cues,
                   left_handed, track, offset, end, limits)


def _mirrored(pose: np.ndarray, skeleton: Skeleton, left_handed: bool) -> np.ndarray:
    """``pose`` as the timeline shows it: mirrored for a left-handed one."""
    if not left_handed:
        return pose
    from .mirror import mirror_poses

    return mirror_poses(pose[None], skeleton)[0]


#: A transition moves a wrist at least this far (m) before it gets a via key.
_VIA_TRAVEL = 0.12


def _add_via(b: _Builder, skeleton: Skeleton, pose: np.ndarray, dur: float,
             linear: bool, sites=None, sweep: bool = True,
             speeds: tuple[float, float] | None = None) -> float:
    """Add a via key halfway through a long transition; returns the rest of the duration.

    Joint-space interpolation between two distant arm poses lets the elbow straighten before
    the shoulder has come round, so the hand sweeps far out to the side (most visibly on the
    way back to rest). Halfway through a transition in which a wrist travels more than
    :data:`_VIA_TRAVEL`, the arm is put by IK where the hand would be on a straight path
    (midway between its two places, a little in front of that line so that it passes in front
    of the body) with the natural elbow; every other bone, the wrist included, is at the
    halfway rotation of its own shortest arc.

    ``sites``: the avatar's body sites (the build's ``sites``): with a body surface the via
    is routed round the body and the other hand (:mod:`signtrans.motion.clearance`);
    ``None`` routes nothing. ``sweep=False``: no halfway key for a long move (a pause's
    settle, which is no sweep across the body), only the clearance keys. ``speeds``: the
    build's joint and wrist speed limits (rad/s, m/s), for the time the move will take
    (:func:`_stroke_time`; ``None``: ``dur``).
    """
    from ..character.kinematics import absolute_transforms, local_rotations
    from ..errors import ModelError
    from .clearance import needs_via, route_point
    from .ik import solve_arm

    start = b.poses[-1]
    both = np.stack([start, pose])
    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation,
                                          local_rotations(skeleton, both))
    via = None
    for hand in ("P", "L"):
        try:
            w = skeleton.index(f"{hand}Zapesti")
        except KeyError:
            continue
        a, z = abs_t[0, w], abs_t[1, w]
        travel = float(np.linalg.norm(z - a))
        if travel < _VIA_TRAVEL or not sweep:
            continue
        if via is None:
            via = rotation.slerp(start, pose, 0.5)
        target = 0.5 * (a + z) + np.array([0.0, -0.25 * travel, 0.0])
        try:
            # a via touches nothing: its elbow within the soft range's onset (ik.ELBOW_FREE_FLEX)
            solution = solve_arm(skeleton, via, hand, target, contact=False)
        except ModelError:  # a skeleton without a usable arm chain: no via key for it
            continue
        for bone, q in solution.rotations.items():
            via[skeleton.index(bone)] = q
        if sites is not None:
            # round the body and the other hand, not through them (motion/clearance.py)
            route_point(sites, skeleton, via, hand, target,
                        lambda t, turn=None, via=via, hand=hand: solve_arm(
                            skeleton, via, hand, t, contact=False).rotations)
    if via is None and sites is not None:
        # a short transition gets a via key too when its halfway pose has a hand in the
        # body or in the other hand: there the hand is routed out
        via = needs_via(sites, skeleton, start, pose)
    keys = [] if via is None else [(0.5, via)]
    span = _stroke_time(skeleton, start, keys, pose, dur, speeds)
    landings = ()
    if sites is not None and (dur >= _LIFT_MIN_MOVE or speeds is not None):
        # off a touch and onto one along the surface's normal, not at a slant under the skin
        lifts = _lift_keys(skeleton, start, pose, abs_t, sites)
        if lifts and (dur >= _LIFT_MIN_MOVE or span() >= _LIFT_MIN_MOVE):
            keys += lifts
            landings = _landings(lifts)
    return _keys_at(b, keys, dur, linear, None if sites is None else (skeleton, pose, sites),
                    span=span, landings=landings)


def _stroke_time(skeleton: Skeleton, start: np.ndarray, keys, end: np.ndarray, dur: float,
                 speeds: tuple[float, float] | None):
    """A function of no arguments that gives the time (s) a move laid down in ``dur``
    from ``start`` through the via keys ``keys`` ``(fraction, pose)`` to ``end`` takes in
    the timeline: the spline's fit lengthens a move, its via keys with it, until no joint
    and no wrist is faster than ``speeds`` (rad/s, m/s; ``None``: ``dur``). Worked out the
    first time it is asked for, by the same fit on the move alone (from rest to rest): a
    few tens of milliseconds, so only where a decision depends on it.

    The via keys' spacing rules (:data:`_LIFT_MIN_MOVE`, :data:`_SEGMENT_GAP`) are about
    keys a few milliseconds apart in the timeline, not in the laid-down time: ŽENA's
    transition to the ear in a PUD sentence is laid down in 0.15 s but lasts 0.42 s (this
    fit: 0.415 s), and measured in the 0.15 s it got neither the lift key onto the ear nor
    a key between its halfway key and the ear: the hand passed 2.7 cm through the cheek."""
    from functools import cache

    @cache
    def span() -> float:
        if speeds is None or dur <= 0.0:
            return dur
        ordered = sorted(keys, key=lambda k: k[0])
        fractions = np.array([0.0, *(f for f, _ in ordered), 1.0])
        poses = np.stack([start, *(p for _, p in ordered), end])
        n = len(poses)
        vias = np.zeros(n, bool)
        vias[1:-1] = True
        stops = np.zeros(n, bool)
        stops[[0, -1]] = True
        spline = _fit_limited(np.diff(fractions) * dur, poses, stops, np.zeros(n - 1, bool),
                              [], speeds[0], vias, skeleton, speeds[1])
        return max(dur, float(spline.times[-1]))
    return span


def _lift_keys(skeleton: Skeleton, start: np.ndarray, pose: np.ndarray, abs_t: np.ndarray,
               sites) -> list[tuple[float, np.ndarray]]:
    """``(fraction, pose)`` via keys of a transition from ``start`` to ``pose`` that lift
    a hand touching the body at either end off it along the normal
    (:func:`signtrans.motion.clearance.lift_via`), at the fraction at which the wrist's
    stroke covers the lift (:func:`~signtrans.motion.clearance.lift_fraction`).
    ``abs_t``: ``(2, n, 3)`` the joint positions of the two ends."""
    from .clearance import CLEARANCE, lift_fraction, lift_via

    travel = {}
    for hand in ("P", "L"):
        if f"{hand}Zapesti" in skeleton.names:
            w = skeleton.index(f"{hand}Zapesti")
            travel[hand] = float(np.linalg.norm(abs_t[1, w] - abs_t[0, w]))
    out = []
    for at, leaving in ((start, True), (pose, False)):
        hands = [h for h, d in travel.items() if lift_fraction(CLEARANCE, d) is not None]
        if not hands:
            continue
        fraction = lift_fraction(CLEARANCE, max(travel[h] for h in hands))
        if not leaving:
            fraction = 1.0 - fraction
        via = lift_via(sites, skeleton, start, pose, fraction, at, hands)
        if via is not None:
            out.append((fraction, via))
    return out


#: Moves shorter than this (s) get no lift keys onto or off a touch: a lift a few tens of
#: milliseconds from the key it leaves made the wrist's acceleration jump 31 m/s² there (a
#: 0.12 s movement of a PUD sentence's sign), and so short a move slants little under the skin.
_LIFT_MIN_MOVE = 0.2
#: The way from a lift key onto its touch, from rest to rest (:func:`_landings`), takes at
#: least this long (s): in the 31 ms a fifth of ŘÍCI's short way in gave it, the wrist's
#: acceleration jumped 11.5 m/s² at both ends (a PUD sentence); in 60 ms, 2.8 at most.
_LANDING_TIME = 0.06
#: Via keys of one move closer than this fraction of it are not both kept: two poses a few
#: milliseconds apart make the spline's acceleration jump (a halfway via and an arrival lift
#: 8.6 ms apart in a PUD sentence: 100 m/s² at the wrist).
_VIA_SPACING = 0.2


#: Keys that take the way between two keys of a move out of the body
#: (:func:`_cleared_between`) keep this fraction of the move from the others and its ends.
_SEGMENT_SPACING = 0.1
#: ... and at least this many seconds: in a short move a tenth is a few tens of milliseconds
#: (BRZY's 0.11 s movement in a PUD sentence got keys 24 ms apart, and the wrist's
#: acceleration jumped 12 m/s² there; with a 25 fps frame between them the sentence's largest
#: jump is 4.0, at another key).
_SEGMENT_GAP = 0.04
#: Rounds of :func:`_cleared_between` (each can split a stretch between two keys).
_SEGMENT_ROUNDS = 2


def _keys_at(b: _Builder, keys: list[tuple[float, np.ndarray]], dur: float,
             linear: bool, clear=None, span=None, landings=()) -> float:
    """Add via keys ``(fraction, pose)`` through a move of ``dur``, the earlier in ``keys``
    first where two are closer than :data:`_VIA_SPACING`; the rest of it. ``clear``:
    ``(skeleton, end pose, sites)``: the way between the keys is checked too
    (:func:`_cleared_between`), its keys spaced in the time the move will take, ``span()``
    (:func:`_stroke_time`; ``None``: ``dur``). ``landings``: the fractions of the keys at
    which the hand comes to rest (:func:`_landings`: the lift key onto a touch); the way on
    from the last of them takes at least :data:`_LANDING_TIME`."""
    kept: list[tuple[float, np.ndarray]] = []
    for fraction, via in keys:
        if all(abs(fraction - f) >= _VIA_SPACING for f, _ in kept):
            kept.append((fraction, via))
    if clear is not None:
        # the clearance's keys leave the arm they do not route on the slerp, off its hinge
        # where flexion and twist change together (D's lift key 18.4°, limit 10°); back on
        # it before the way between the keys is checked
        kept = [(fraction, onto_hinge(clear[0], via)) for fraction, via in kept]
        # and a hand coming down from above the head: the elbow lags behind it
        kept = _elbow_lowered_between(b.poses[-1], kept, clear[0], clear[1], dur)
        kept = _cleared_between(b.poses[-1], kept, *clear, dur=dur, span=span)
        # and a via's elbow bent past the soft range's onset back to it (the lift keys are
        # solved within it, ik.ELBOW_FREE_FLEX): the two-handed Y's via after its last
        # keyframe held the right elbow at 144.4°, 146.2° between. Not in the router's own
        # search: solved there within 141°, CHLAPEC's vias changed and its elbow rose
        # 1.0 -> 1.5 cm above the shoulder between keys
        kept = [(fraction, into_flexion_onset(clear[0], via)) for fraction, via in kept]
        # and a via's elbow turned down on its swivel where its hand is below the head
        # (limits.below_shoulder): CHLAPEC's way onto the forehead had a key 1.4 cm below the
        # shoulder between two 6 cm below, and the spline overshot it to 1.0 cm above
        kept = [(fraction, below_shoulder(clear[0], via)) for fraction, via in kept]
    done = 0.0
    for fraction, via in sorted(kept, key=lambda k: k[0]):
        k = b.add((fraction - done) * dur, via, linear=linear, stop=fraction in landings)
        b.refs.append(KeyRef(k, "via"))
        done = fraction
    if done in landings:
        # from rest to rest: the way down onto the touch gets time of its own
        return max((1.0 - done) * dur, _LANDING_TIME)
    return (1.0 - done) * dur


#: Probes of each stretch between two keys of a move for an elbow near the shoulder.
_ELBOW_PROBES = 9


def _elbow_lowered_between(start: np.ndarray, keys: list[tuple[float, np.ndarray]],
                           skeleton: Skeleton, end: np.ndarray, dur: float
                           ) -> list[tuple[float, np.ndarray]]:
    """``keys`` ``(fraction, pose)`` of a move from ``start`` to ``end`` with a key added
    in each stretch between two of them that brings a hand down from above the top of the
    head (or up to it) and whose joint-space way has that arm's elbow less than
    :data:`~signtrans.motion.limits.ELBOW_BELOW` below the shoulder while the hand is below
    the head: at the highest such probe, that pose with the elbow turned down on its swivel,
    the hand kept (:func:`signtrans.motion.limits.below_shoulder`), spaced as
    :func:`_cleared_between` spaces its keys.

    Above the head the elbow is above the shoulder; on the way down the spline, easing out
    of the key, lowers the hand past the top of the head before the elbow has come down:
    DĚLITELNOST's index, leaving its place above the head, had the elbow 1.2 cm above the
    shoulder at a 25 fps frame (3.0 cm at 100 fps), its halfway key 22 cm below. The
    joint-space way itself read the elbow 1.3 cm below the shoulder there, hence the margin."""
    from .posture import arm_angles

    sides = [h for h in "PL" if f"{h}Zapesti" in skeleton.names]
    room = max(_SEGMENT_SPACING, _SEGMENT_GAP / dur) if dur > 0 else 1.0
    ends = [(0.0, start), *sorted(keys, key=lambda k: k[0]), (1.0, end)]
    added = []
    for (fa, a), (fz, z) in zip(ends, ends[1:], strict=False):
        if fz - fa <= 2.0 * room:
            continue
        at = np.linspace(0.0, 1.0, _ELBOW_PROBES + 2)[1:-1]
        poses = rotation.slerp(a[None], z[None], at[:, None])
        worst, where = -np.inf, None
        for side in sides:
            if not any(arm_angles(skeleton, key, side).hand_above_head[0] for key in (a, z)):
                continue
            arm = arm_angles(skeleton, poses, side)
            high = np.where(arm.hand_above_head, -np.inf, arm.elbow_height)
            f = fa + at * (fz - fa)
            high[(f - fa < room) | (fz - f < room)] = -np.inf
            i = int(np.argmax(high))
            if high[i] > max(worst, -ELBOW_BELOW):
                worst, where = float(high[i]), i
        if where is None:
            continue
        # one name for the probe: each poses[where] is a new view, never `is` the last
        probe = poses[where]
        pose = below_shoulder(skeleton, probe)
        if pose is probe:  # not turned: the joint-space way is no key of its own
            continue
        added.append((fa + at[where] * (fz - fa), pose))
    return sorted([*keys, *added], key=lambda k: k[0])


def _landings(lifts: list[tuple[float, np.ndarray]]) -> tuple[float, ...]:
    """The fractions of a move's lift keys ``(fraction, pose)`` (:func:`_lift_keys`) at
    which the hand stops: the lift onto a touch (in the move's second half; the lift off
    one is in its first). The hand comes to rest there, over the touch
    along its normal, and then goes onto it: through that key at speed the spline rounded
    the corner from the way in to the normal, and the hand cut under the skin beside the
    touch (DCERA's pad came in 2.4 cm under the cheek 30 ms before the touch, the joint-space
    way between the lift key and the touch clear of it)."""
    return tuple(f for f, _ in lifts if f > 0.5)


def _cleared_between(start: np.ndarray, keys: list[tuple[float, np.ndarray]],
                     skeleton: Skeleton, end: np.ndarray, sites, dur: float = 1.0,
                     span=None) -> list[tuple[float, np.ndarray]]:
    """``keys`` ``(fraction, pose)`` of a move from ``start`` to ``end`` with a key added
    in each stretch between two of them (the ends included) whose joint-space way has a hand
    in the body or in the other hand, routed out there
    (:func:`signtrans.motion.clearance.segment_via`, at the deepest point where a key may
    go), at most :data:`_SEGMENT_ROUNDS` times over; no key comes nearer than
    :data:`_SEGMENT_SPACING` of the move to another or to an end (two keys a few
    milliseconds apart make the acceleration jump), nor nearer than :data:`_SEGMENT_GAP`
    seconds in the time the move takes: ``span()`` (:func:`_stroke_time`), asked for only
    where the laid-down ``dur`` (which the fit only lengthens) would leave a key out."""
    from .clearance import segment_via

    def spacing(seconds: float) -> float:
        return max(_SEGMENT_SPACING, _SEGMENT_GAP / seconds) if seconds > 0 else 1.0

    def clear(at: float, room: float, others) -> bool:
        return all(abs(at - g) >= room for g, _ in others)

    def deepest(fa: float, a: np.ndarray, fz: float, z: np.ndarray, margin: float):
        """``(fraction of the move, via)`` at the deepest probe between the keys ``a`` at
        ``fa`` and ``z`` at ``fz`` that is ``margin`` of the move from both, or ``None``."""
        length = fz - fa
        found = segment_via(sites, skeleton, a, z,
                            within=(margin / length, 1.0 - margin / length))
        return None if found is None else (fa + found[0] * length, found[1])

    keys = sorted(keys, key=lambda k: k[0])
    sure = spacing(dur)  # far enough whatever the fit makes of the move
    for _ in range(_SEGMENT_ROUNDS):
        ends = [(0.0, start), *keys, (1.0, end)]
        added = []
        for (fa, a), (fz, z) in zip(ends, ends[1:], strict=False):
            # only where a key may go: the deepest point can be too near an end while the
            # hand is in the body farther on too (leaving ŽENA's ear after a pause)
            length = fz - fa
            if length <= 2.0 * _SEGMENT_SPACING:
                continue
            found = deepest(fa, a, fz, z, _SEGMENT_SPACING)
            if found is None:
                continue
            if not clear(found[0], sure, ends + added):
                room = spacing(span()) if span is not None else sure
                if room > sure - 1e-12 or length <= 2.0 * room:
                    continue
                if not clear(found[0], room, ends + added):
                    found = deepest(fa, a, fz, z, room)
                    if found is None or not clear(found[0], room, ends + added):
                        continue
            added.append(found)
        if not added:
            break
        keys = sorted(keys + added, key=lambda k: k[0])
    return keys


def _halfway(b: _Builder, via: np.ndarray | None, dur: float, linear: bool) -> float:
    """Add ``via`` (if any) as a key halfway through a move of ``dur``; the rest of it."""
    if via is None:
        return dur
    k = b.add(0.5 * dur, via, linear=linear)
    b.refs.append(KeyRef(k, "via"))
    return 0.5 * dur


def _via_once(routed: dict, b: _Builder, skeleton: Skeleton, pose: np.ndarray, dur: float,
              linear: bool, sites, sweep: bool = True, speeds: tuple[float, float] | None = None) -> float:
    """:func:`_add_via`, worked out once per build for each transition.

    A transition from the same pose to the same pose in the same time gets the same via key
    (or none): its IK and routing round the body depend on nothing else but the sites, which
    are one object for all of ``routed`` (:func:`_memo`). So the keys :func:`_add_via` adds
    are recorded on a scratch builder the first time and appended again for a repeat (the
    transitions of repeated letters and signs). ``routed`` maps the inputs to the record."""
    start = b.poses[-1]
    # the stop at the last key goes into the record too (_replayed sets it back)
    key = (start.tobytes(), pose.tobytes(), float(dur), bool(linear), bool(b.stops[-1]),
           speeds)
    if not sweep:
        key += ("no sweep",)
    return _replayed(routed, key, b, lambda scratch: _add_via(scratch, skeleton, pose, dur,
                                                              linear, sites, sweep,
                                                              speeds))


def _settle_once(routed: dict, b: _Builder, skeleton: Skeleton, rest: np.ndarray,
                 dur: float, fraction: float, sites, item: int,
                 speeds: tuple[float, float] | None = None) -> None:
    """A pause of ``dur`` after a sign: the hands settle ``fraction`` of the way toward
    ``rest`` (as :meth:`_Builder.hold` with ``toward``), through the checks of a transition.

    The settle key is a key like any other: a hand that the joint-space drift puts into the
    body or into the other hand is routed out (:func:`signtrans.motion.clearance.settled`),
    and the move to it gets the clearance keys of a transition (:func:`_via_once` without
    the halfway sweep: off a touch along the surface's normal, round the body): ŽENA's palm
    on the ear drifted 4 cm into the head in the comma's pause that followed."""
    from .clearance import lift_via, settled

    b.stops[-1] = True
    start = b.poses[-1]
    key = ("settle", start.tobytes(), rest.tobytes(), float(fraction))
    pose = routed.get(key)
    if pose is None:
        # a hand that touches the body lifts off it along the normal and waits there, turned
        # as it touched; the rest of the body settles. Drifting on toward the ready pose
        # from the touch swung ŽENA's fingers through the cheek, whatever keys were between
        pose = lift_via(sites, skeleton, start, rest, fraction, start, ("P", "L"))
        if pose is None:
            pose = rotation.slerp(start, rest, fraction)
        # the drift is a slerp: a forearm whose flexion and twist both change goes off its
        # hinge (PUD sentence 22's comma after POKOJ: 15.7°, limit 10)
        pose = onto_hinge(skeleton, pose)
        out = settled(sites, skeleton, pose)
        pose = routed[key] = pose if out is None else out
    dur = _via_once(routed, b, skeleton, pose.copy(), dur, False, sites, sweep=False,
                    speeds=speeds)
    k = b.add(dur, pose.copy(), stop=True)
    b.refs.append(KeyRef(k, "pause", item=item))


def _replayed(routed: dict, key: tuple, b: _Builder, add) -> float:
    """The keys ``add(builder) -> rest of the duration`` lays down after ``b``'s last key,
    recorded on a scratch builder under ``key`` the first time and appended again from the
    record after that (:func:`_via_once`, :func:`_surface_via_once`)."""
    record = routed.get(key)
    if record is None:
        scratch = _Builder(b.poses[-1])
        scratch.stops[0] = b.stops[-1]
        record = routed[key] = (add(scratch), scratch)
    rest_of, scratch = record
    b.stops[-1] = scratch.stops[0]
    offset = b.last
    for i in range(1, len(scratch.poses)):
        b.add(scratch.durations[i], scratch.poses[i].copy(), stop=scratch.stops[i],
              linear=scratch.linear[i - 1])
    for ref in scratch.refs[1:]:
        b.refs.append(replace(ref, key=ref.key + offset))
    return rest_of


def _surface_via_once(routed: dict, b: _Builder, skeleton: Skeleton, pose: np.ndarray,
                      dur: float, linear: bool, sites, before, key,
                      speeds: tuple[float, float] | None = None) -> float:
    """:func:`_add_surface_via`, worked out once per build for each movement.

    Its keys depend on the pose before the movement and after it, its time, and of the two
    keyframes' placements only on each one's hand, contact and site (which hands touch at
    both ends, which are placed near the body): a repeated sign's movement from the same pose
    gets the same keys (:func:`_replayed`), as a transition does in :func:`_via_once`."""
    def ends(kf):
        return tuple((p.hand, p.contact, p.location) for p in kf.placements)

    # whether the hand came onto the movement's first key through a via (it lands there
    # before a brush): read off this builder, which the scratch one replaying it lacks
    landing = len(b.refs) > 1 and b.refs[-2].role == "via"
    # ... and whether it came to rest there, over the touch (a lift key onto it: _landings)
    landed = landing and len(b.stops) > 1 and bool(b.stops[-2])
    memo_key = ("surface", b.poses[-1].tobytes(), pose.tobytes(), float(dur), bool(linear),
                bool(b.stops[-1]), landing, ends(before), ends(key), speeds, landed)
    return _replayed(routed, memo_key, b, lambda scratch: _add_surface_via(
        scratch, skeleton, pose, dur, linear, sites, before, key, landing, speeds,
        landed=landed))


#: Via keys on the skin in a sign's movement between two touching keys.
_SURFACE_VIAS = 3


def _add_surface_via(b: _Builder, skeleton: Skeleton, pose: np.ndarray, dur: float,
                     linear: bool, sites, before, key, landing: bool = False,
                     speeds: tuple[float, float] | None = None, landed: bool = False) -> float:
    """Add via keys to a sign's movement from keyframe ``before`` to ``key``: where a hand
    touches the body at both, :data:`_SURFACE_VIAS` on the skin
    (:func:`signtrans.motion.clearance.surface_via`: the touching part stays on the skin
    instead of cutting under it); where ``key`` places a hand near the body without a
    touch, one halfway, clear of it (:func:`~signtrans.motion.clearance.near_via`). Returns
    the rest of the duration. ``landing``: the hand came onto ``before`` through a via key;
    ``landed``: it was at rest at that key, over the touch (:func:`_landings`).
    ``wrist_speed``: the build's wrist speed limit (m/s; :func:`_stroke_time`).
    """
    from ..lexicon.keyframes import AIR_SITES
    from .clearance import hands_via, near_via, surface_via

    ends = {p.hand: p.contact for p in before.placements if p.contact and p.location}
    contacts = [(p.hand, p.contact) for p in key.placements
                if p.contact and p.location and ends.get(p.hand) == p.contact]
    if not contacts:
        # hands placed at the body that do not touch it at both keys (moving near it, on
        # the way to a touch or away from one): one key in the middle, clear of it
        near = [p.hand for p in key.placements
                if p.location is not None and p.location not in AIR_SITES]
        start = b.poses[-1]
        if landed and not b.stops[-1] and any(p.contact and p.location
                                              for p in before.placements):
            # the hand came down onto the touch along the normal: it rests there before it
            # leaves, as it does before a brush. Through the touch at speed the spline's
            # tangent there leant the way in toward the way out, and DCERA's pad came onto
            # the cheek from under its skin (1.3 cm, with the lift key a stop)
            b.stops[-1] = True
        via = near_via(sites, skeleton, start, pose, near)
        keys = [] if via is None else [(0.5, via)]
        if via is None:
            # hands apart at both keys and in each other on the way: round each other
            passing = hands_via(sites, skeleton, start, pose)
            keys += [] if passing is None else [passing]
        span = _stroke_time(skeleton, start, keys, pose, dur, speeds)
        landings = ()
        if (dur >= _LIFT_MIN_MOVE or speeds is not None) and (
                near or any(p.contact for p in before.placements)):
            from ..character.kinematics import absolute_transforms, local_rotations

            abs_t, _, _ = absolute_transforms(skeleton, skeleton.translation,
                                              local_rotations(skeleton, np.stack([start, pose])))
            # onto a touch and off it along the surface's normal (HLAVA's index came in
            # from the temple and sank 0.75 cm into the forehead around the touch)
            lifts = _lift_keys(skeleton, start, pose, abs_t, sites)
            if lifts and (dur >= _LIFT_MIN_MOVE or span() >= _LIFT_MIN_MOVE):
                keys += lifts
                landings = _landings(lifts)
        return _keys_at(b, keys, dur, linear, (skeleton, pose, sites), span=span,
                        landings=landings)
    start = b.poses[-1]
    if landing and not b.stops[-1]:
        # a brush that starts from the air (the hand came in onto the skin along the normal,
        # through a via): the hand lands, then moves along the skin. Carrying the arrival's
        # speed into the turn along the surface overshot 0.7 cm into PRAHA's chest
        b.stops[-1] = True
    n = _SURFACE_VIAS + 1
    for i in range(1, n):
        via = surface_via(sites, skeleton, start, pose, contacts, i / n)
        if via is None:
            return dur if i == 1 else dur / n
        # the arm that does not touch keeps the slerp: back on its hinge (see _keys_at)
        k = b.add(dur / n, onto_hinge(skeleton, via), linear=linear)
        b.refs.append(KeyRef(k, "via"))
    return dur / n


def _unused_bones(played, index: dict[str, int]) -> tuple[int, ...]:
    """Indices of the skeleton bones that no keyframe of these clips sets (directly, or
    through a hand placement's arm chain)."""
    used: set[str] = set()
    for _, clip in played:
        for kf in clip.keyframes:
            used.update(kf.rotations)
            for placement in kf.placements:
                used.update(f"{placement.hand}{b}" for b in ("Paze", "Predlokti", "Zapesti"))
    return tuple(i for name, i in index.items() if name not in used)


def _check_fps(fps: float) -> None:
    if not (isinstance(fps, (int, float, np.floating, np.integer)) and fps > 0
            and math.isfinite(fps)):
        raise OptionError(f"fps must be a positive number, not {fps!r}")


#: Entries of each kind a build memo keeps (a placement's entry is about 4 KB with the bundled
#: avatar); a full memo drops its oldest half, so a book-length text's memo stays a few MB.
_MEMO_SIZE = 2048


def _memo(memo: dict | None, skeleton: Skeleton, sites) -> tuple[dict, dict]:
    """The placement and via dicts of a build: fresh ones, or those of ``memo`` for this
    skeleton and these sites (another avatar's or sites' results are not reused)."""
    if memo is None:
        return {}, {}
    if memo.get("for") != (id(skeleton), id(sites)):
        memo.clear()
        # the objects stay referenced, so that their ids are not reused while remembered
        memo.update({"for": (id(skeleton), id(sites)), "objects": (skeleton, sites),
                     "placed": {}, "routed": {}})
    for kind in ("placed", "routed"):
        entries = memo[kind]
        if len(entries) > _MEMO_SIZE:
            # the oldest half goes (a dict keeps its insertion order), not all of it: a memo
            # loaded full from disk (signtrans.motion.memofile) stays warm after one more
            # sentence's entries
            for key in list(islice(entries, len(entries) - _MEMO_SIZE // 2)):
                del entries[key]
    return memo["placed"], memo["routed"]


def _place_once(placed: dict, skeleton: Skeleton, pose: np.ndarray, placement, sites,
                clip: Clip, kf) -> None:
    """:func:`_place`, solved once per build for each placement and pose it starts from.

    A repeated letter or sign meets the same placement in the same pose again (the pose
    before a placement is the keyframe's rotations over the held bones), and the placement
    depends on nothing else: its IK, clearance and contact solve gives the same pose every
    time, so the first result is reused (in a long sentence most placements are repeats,
    and the solve is most of the build). ``placed`` maps the inputs to the solved pose."""
    key = (pose.tobytes(),) + _placement_key(placement)
    solved = placed.get(key)
    if solved is None:
        _place(skeleton, pose, placement, sites, clip, kf)
        placed[key] = pose.copy()
    else:
        pose[...] = solved


def _placement_key(placement) -> tuple:
    """Every field of a placement but its source line, as a memo key: ``(name, value)``
    pairs, vectors as their float64 bytes. All of them, not a list of the ones the solve
    reads today, so that a field added to the placement can never be left out of the key
    (the memo outlives the process: signtrans.motion.memofile)."""
    from dataclasses import fields

    key = []
    for f in fields(placement):
        if f.name == "line":  # only for error messages, which are never remembered
            continue
        v = getattr(placement, f.name)
        if v is not None and not isinstance(v, (str, int)):
            v = np.asarray(v, dtype=np.float64).tobytes()
        key.append((f.name, v))
    return tuple(key)


def _place(skeleton: Skeleton, pose: np.ndarray, placement, sites, clip: Clip, kf) -> None:
    """Solve one hand placement into ``pose`` (in place)."""
    from ..character.kinematics import absolute_transforms, local_rotations
    from ..errors import ModelError
    from .ik import palm_centre, resolve_site, solve_arm

    line = placement.line if placement.line is not None else kf.line
    if placement.hand not in ("P", "L"):
        raise KeyframeError(f"hand must be P or L, not {placement.hand!r}", clip.source, line,
                            clip.name)
    vectors = {"offset": placement.offset, "palm": placement.palm, "fingers": placement.fingers}
    for what, v in vectors.items():
        if v is None:
            continue
        v = np.asarray(v, dtype=np.float64)
        if v.shape != (3,) or not np.all(np.isfinite(v)) or (
                what != "offset" and not np.linalg.norm(v) > 1e-9):
            raise KeyframeError(f"<place> {what} must be three finite numbers"
                                + ("" if what == "offset" else ", not all zero"),
                                clip.source, line, clip.name)
    offset = np.asarray(placement.offset, dtype=np.float64).reshape(3)
    palm, fingers = placement.palm, placement.fingers
    try:
        if placement.location is None:
            target = offset
        else:
            if sites is None:
                raise KeyframeError(f"body site {placement.location!r} needs the avatar's "
                                    "sites, and none were given", clip.source, line, clip.name)
            abs_t, abs_q, _ = absolute_transforms(
                skeleton, skeleton.translation, local_rotations(skeleton, pose))
            try:
                site, site_palm = resolve_site(sites, placement.location, placement.hand,
                                               skeleton, abs_t, abs_q)
            except KeyError:
                raise KeyframeError(f"the avatar has no body site {placement.location!r}",
                                    clip.source, line, clip.name) from None
            target = site + offset
            if palm is None and fingers is None:
                palm = site_palm
        hand_point = palm_centre(skeleton, placement.hand)
        contact = getattr(placement, "contact", None)
        touch = None
        if contact is not None and placement.location is not None:
            # the touching part of the hand goes onto the site's surface (motion/contact.py)
            from .contact import contact_touch

            touch = contact_touch(sites, placement.location, placement.hand, contact,
                                  offset, skeleton, abs_t, abs_q)
            if touch is not None:
                target, hand_point, _ = touch
        # a hand in neutral space needs no more than the elbow's soft range's onset
        # (ik.ELBOW_FREE_FLEX): a key held past it leaves the spline between it and its
        # neighbours no room (PROFESOR 147.9° between two such keys). One at a body site
        # keeps the full range, touch or not: there the forearm straightened by the free
        # range took REGISTR's hand below the ear into the clearance, whose turn left the
        # upper arm rotated 118° (limit 70)
        touching = placement.location not in (None, "neutral")
        # a hand placed without a contact may draw the girdle back fully (ik.solve_arms)
        no_contact = contact is None
        solution = solve_arm(skeleton, pose, placement.hand, target, palm=palm,
                             fingers=fingers, hand_point=hand_point, contact=touching,
                             full_draw_back=no_contact)
        if touch is not None:
            from .contact import needs_tilt, tilt_to_touch

            if needs_tilt(sites, skeleton, pose, placement.hand, target, contact, solution):
                # the touch wins over the written orientation: the hand tilts about the
                # touching part until it reaches, the rest of it out of the body
                palm, fingers = tilt_to_touch(skeleton, pose, placement.hand, target,
                                              hand_point, touch[2], palm, fingers, solution,
                                              sites, contact)
                solution = solve_arm(skeleton, pose, placement.hand, target, palm=palm,
                                     fingers=fingers, hand_point=hand_point, contact=touching)
        for bone, q in solution.rotations.items():
            pose[skeleton.index(bone)] = q
        from .clearance import clear_placement, separate_hands, turned

        # out of the body: clear of it without a contact, only the touching part on it with
        # one, and apart from the other hand (motion/clearance.py)
        clear_placement(sites, skeleton, pose, placement.hand, target,
                        lambda t, turn=None: solve_arm(
                            skeleton, pose, placement.hand, t, palm=turned(palm, turn),
                            fingers=turned(fingers, turn), hand_point=hand_point,
                            contact=touching, full_draw_back=no_contact).rotations,
                        contact=contact if placement.location is not None else None)
        if contact is None:
            # the other hand may be a touch this keyframe placed before: its full range
            separate_hands(sites, skeleton, pose, lambda h, t: solve_arm(
                skeleton, pose, h, t, hand_point=palm_centre(skeleton, h),
                contact=h != placement.hand).rotations)
    except ModelError as exc:
        raise KeyframeError(f"cannot place the hand: {exc}", clip.source, line,
                            clip.name) from None


def _tangents(times: np.ndarray, poses: np.ndarray, stops: np.ndarray,
              clip_runs: list[tuple[int, int]], vias: np.ndarray,
              correction: np.ndarray | None = None):
    """Segment-end tangents ``(start, end)``, each ``(K-1, B, 3)``, and ``(K, B)`` bool the
    keys at which single bones come to rest.

    The tangents follow the C² condition over each run of keys between stops, across clips
    and transitions alike (so the acceleration does not jump where a transition meets a
    sign), in one banded solve. A closed clip (its last key repeats its first, no stop
    inside) keeps the periodic condition of its own loop. Where the overshoot limiter has to
    change a bone's tangent at a keyframe (the joint turns back there, or would bulge past
    its keys), that bone comes to rest at that key (its pace there is 0, so its
    acceleration is 0 on both sides) with the limited tangent, and the other tangents are
    solved again around it: the motion of the other bones goes on with its acceleration
    continuous. Via keys are left to the C² solution (they guide the path; nothing authored
    there can overshoot)."""
    from .interpolate import _limit_tangents, chord_velocities

    k, n_bones = poses.shape[:2]
    fixed = np.zeros((k, n_bones), bool)
    values = np.zeros((k, n_bones, 3))
    for first, last in clip_runs:
        if last - first < 3 or stops[first + 1:last].any():
            continue
        run_q = poses[first:last + 1]
        if not np.allclose(np.abs(np.sum(run_q[0] * run_q[-1], axis=-1)), 1.0, rtol=0,
                           atol=1e-12):
            continue
        values[first:last + 1] = key_velocities(times[first:last + 1], run_q, periodic=True)
        fixed[first:last + 1] = True
    start, end = run_tangents(times, poses, stops, fixed, values, correction)
    resting = np.zeros((k, n_bones), bool)
    if k < 3:
        return start, end, resting
    moving = ~np.asarray(stops, bool)
    moving[[0, -1]] = False
    chords = chord_velocities(times, poses)
    free = (moving & ~vias)[:, None] & ~fixed
    held = np.zeros((k, n_bones), bool)  # tangents the limiter would only shorten
    for _ in range(4):
        g = np.concatenate([start, end[-1:]])
        limited, _ = _limit_tangents(g, chords, moving, (start, end))
        change = np.zeros((k, n_bones), bool)
        change[:-1] = np.abs(limited - start).max(axis=-1) > 1e-9
        change &= free & ~resting & ~held
        if not change.any():
            break
        # a tangent turned or cut to nothing is a turning point: the bone rests there. One
        # only shortened (the Fritsch–Carlson bound on a stretch that slows down) keeps its
        # C² tangent: shortening it would break the acceleration at the key, and its bulge
        # is a slight follow-through along its own direction, not a swing back
        size = np.linalg.norm(start, axis=-1)
        along = np.sum(limited * start, axis=-1)
        scaled = np.zeros((k, n_bones), bool)
        scaled[:-1] = (np.linalg.norm(limited, axis=-1) > 1e-9 * np.maximum(size, 1.0)) & (
            np.abs(along - np.linalg.norm(limited, axis=-1) * size) <= 1e-9 * np.maximum(
                size * size, 1.0))
        held |= change & scaled
        turned = change & ~scaled
        if not turned.any():
            break
        values[:-1][turned[:-1]] = limited[turned[:-1]]
        resting |= turned
        start, end = run_tangents(times, poses, stops, fixed | resting, values, correction)
    g = np.concatenate([start, end[-1:]])
    limited_start, limited_end = _limit_tangents(g, chords, moving, (start, end))
    # the limiter's last word only at stops (each side by its own chord) and where a bone
    # rests; elsewhere the solved tangents pass the limiter unchanged or were fixed above
    keep = np.zeros((k, n_bones), bool)
    keep[:] = moving[:, None] & ~resting
    limited_start[keep[:-1]] = start[keep[:-1]]
    limited_end[keep[1:]] = end[keep[1:]]
    return limited_start, limited_end, resting


def _stroke_pace(stops: np.ndarray, vias: np.ndarray) -> np.ndarray:
    """``(K,)`` each key's pace: 0 at stops, 1 at moving keys, and at a via key the middle
    of one stroke from the key before it to the key after it (:func:`stroke_pace`)."""
    pace = (~stops).astype(np.float64)
    k = np.nonzero(vias & ~stops)[0]
    k = k[(k > 0) & (k < len(stops) - 1)]
    pace[k] = stroke_pace(pace[k - 1], pace[k + 1])
    return pace


def _wrist_peaks(spline: QuaternionSpline, skeleton: Skeleton | None, probes: int,
                 segments: np.ndarray | None = None) -> np.ndarray:
    """``(K-1,)`` the fastest either wrist joint moves (m/s, model space) on each segment; of
    the ``segments`` listed only, when given: ``(len(segments),)`` (each segment's figure is
    the same to the bit whichever segments are sampled with it)."""
    n_seg = len(spline.times) - 1
    if segments is None:
        segments = np.arange(max(n_seg, 0))
    segments = np.asarray(segments, dtype=np.intp)
    if skeleton is None or n_seg <= 0 or len(segments) == 0:
        return np.zeros(len(segments))
    wrists = [i for i, name in enumerate(skeleton.names) if name in ("PZapesti", "LZapesti")]
    if not wrists:
        return np.zeros(len(segments))
    # a wrist's place depends on its ancestors only: evaluate and move just those
    parents = np.asarray(skeleton.parents)
    chain: set[int] = set()
    for w in wrists:
        b = int(parents[w])
        while b >= 0 and b not in chain:
            chain.add(b)
            b = int(parents[b])
    bones = np.array(sorted(chain), dtype=int)
    moving = np.nonzero((np.abs(spline.b[segments][:, bones]).max(axis=(1, 2)) > 0)
                        | (np.abs(spline.a[segments][:, bones]).max(axis=(1, 2)) > 0))[0]
    moves = segments[moving]
    peak = np.zeros(len(segments))
    if len(moves) == 0 or len(bones) == 0:
        return peak
    tau = np.linspace(0.0, 1.0, probes)
    seg = np.repeat(moves, probes)
    q = dict(zip(bones.tolist(), np.moveaxis(
        spline.evaluate_segments(seg, np.tile(tau, len(moves)), bones), -2, 0), strict=True))
    p = np.stack([_chain_point(skeleton, parents, w, q) for w in wrists], axis=1)
    p = p.reshape(len(moves), probes, len(wrists), 3)
    step = np.linalg.norm(np.diff(p, axis=1), axis=-1).max(axis=(1, 2))
    peak[moving] = step / (np.diff(spline.times)[moves] * (tau[1] - tau[0]))
    return peak


def _chain_point(skeleton: Skeleton, parents: np.ndarray, bone: int, q: dict) -> np.ndarray:
    """``(n, 3)`` model-space joint of ``bone`` from the keyframe rotations ``q`` (bone →
    ``(n, 4)``) of its ancestors: forward kinematics along one chain only."""
    path = []
    b = int(parents[bone])
    while b >= 0:
        path.append(b)
        b = int(parents[b])
    path.reverse()
    n = len(next(iter(q.values())))
    abs_q = np.broadcast_to(rotation.IDENTITY, (n, 4))
    abs_t = np.zeros((n, 3))
    for b in path + [bone]:
        abs_t = abs_t + rotation.rotate(abs_q, np.broadcast_to(skeleton.translation[b], (n, 3)))
        if b != bone:
            abs_q = rotation.multiply(abs_q, rotation.multiply(skeleton.rotation[b], q[b]))
    return abs_t


#: Rounds of correcting the C² condition for rotations about several axes.
_C2_ROUNDS = 1


def _fit_c2(times, poses, stops, linear, clip_runs, vias, pace,
            rounds: int = _C2_ROUNDS, first: QuaternionSpline | None = None) -> QuaternionSpline:
    """The spline with the run tangents (:func:`_tangents`), corrected ``rounds`` times by
    the acceleration residuals measured on the fitted curve. ``first``: the uncorrected
    spline of these same arguments, when it is at hand (``rounds=0`` gave it), which is then
    not fitted again."""
    correction = None
    for round_ in range(rounds + 1):
        if round_ == 0 and first is not None:
            spline = first
            if rounds == 0 or len(times) < 3:
                return spline
            correction = acceleration_residuals(spline)
            continue
        start, end, resting = _tangents(times, poses, stops, clip_runs, vias, correction)
        # a linear segment keeps its constant speed: its ends are not slowed for one bone
        lin = np.nonzero(linear)[0]
        resting[lin] = resting[lin + 1] = False
        spline = QuaternionSpline.fit(times, poses, stops=stops,
                                      linear=linear if linear.any() else None,
                                      tangents=(start, end),
                                      pace=np.where(resting, 0.0, pace[:, None]), limit=False)
        if round_ == rounds or len(times) < 3:
            return spline
        residual = acceleration_residuals(spline)
        correction = residual if correction is None else correction + residual
    return spline


def _segment_signatures(spline: QuaternionSpline) -> list[bytes]:
    """``K - 1`` byte strings, one per segment: everything its sampled speeds depend on (its
    first key, its three coefficient vectors, the paces at its ends and its duration, of
    every bone), so two segments with equal bytes have equal peak speeds to the bit."""
    n = len(spline.times) - 1
    if n <= 0:
        return []
    rows = np.concatenate([spline.keys[:-1].reshape(n, -1), spline.a.reshape(n, -1),
                           spline.b.reshape(n, -1), spline.c.reshape(n, -1),
                           spline.pace[:-1].reshape(n, -1), spline.pace[1:].reshape(n, -1),
                           np.diff(spline.times)[:, None]], axis=1)
    return [row.tobytes() for row in np.ascontiguousarray(rows, dtype=np.float64)]


#: Times the segments whose soft joint limits turn a bone too fast are lengthened before
#: those segments keep the spline's curve instead (:meth:`SoftLimits.fit`'s ``cap``).
_LIMIT_ROUNDS = 2


def _fit_limited(durations: np.ndarray, poses: np.ndarray, stops: np.ndarray,
                 linear: np.ndarray, clip_runs, max_speed: float, vias: np.ndarray,
                 skeleton: Skeleton | None = None,
                 max_wrist_speed: float = math.inf) -> QuaternionSpline:
    """Fit the spline, lengthening segments until no joint turns faster than ``max_speed``
    (rad/s) and no wrist moves faster than ``max_wrist_speed`` (m/s).

    The two halves of a stroke through a via key are lengthened together, so that the via
    stays at the stroke's middle and the stroke keeps its single speed peak."""
    durations = durations.copy()
    probe = 17  # samples per segment for the speed check
    pace = _stroke_pace(stops, vias)
    # segments that belong together: a via key joins the segments on its two sides
    group = np.arange(len(durations))
    via_k = np.nonzero(vias[1:-1])[0] + 1
    group[via_k] = group[via_k - 1]
    # the runs of segments between stops (where the motion is at rest) settle each on its
    # own: a run within its limits is not lengthened again because another one is not, so a
    # sentence is timed the same whether it is built alone or within its text
    # (Pipeline.timelines builds a text's sentences one by one)
    run = np.cumsum(stops[:len(durations)])
    check_wrists = skeleton is not None and math.isfinite(max_wrist_speed)
    # each segment's ratio by the bytes it depends on (_segment_signatures): a round that
    # lengthens some runs leaves the other runs' segments as they were, and sampling them
    # again was most of the speed checks (the longest PUD sentence: 898 of 2,604 segments
    # sampled). The skeleton and limits are fixed for the call, so the memo lives in it
    seen: dict[bytes, float] = {}
    def ratios(spline):
        sigs = _segment_signatures(spline)
        todo = np.array([s for s, sig in enumerate(sigs) if sig not in seen], dtype=np.intp)
        if len(todo):
            # a little margin: sampled speeds slightly underestimate the true peak
            ratio = spline.peak_speeds(probe, segments=todo) / (max_speed * 0.97)
            if check_wrists:
                ratio = np.maximum(ratio, _wrist_peaks(spline, skeleton, probe, todo)
                                   / (max_wrist_speed * 0.97))
            seen.update(zip([sigs[s] for s in todo], ratio.tolist(), strict=True))
        return np.array([seen[sig] for sig in sigs], dtype=np.float64)

    for attempt in range(13):
        times = np.concatenate([[0.0], np.cumsum(durations)])
        # the speed checks need the timing, not the last fraction of C² accuracy: correct
        # the multi-axis residuals once the durations are settled
        spline = _fit_c2(times, poses, stops, linear, clip_runs, vias, pace, rounds=0)
        if len(durations) == 0:
            return spline
        ratio = ratios(spline)
        over = ratio > 0.98 / 0.97
        if not over.any() or attempt == 12:
            # the loop ends on the durations of its last fit: that fit is the first round
            # here. The corrections can speed a segment up (random keys of the property
            # test: a finger from 23.3 to 29.5 rad/s, limit 24), so the result is checked too
            fitted = _fit_c2(times, poses, stops, linear, clip_runs, vias, pace, first=spline)
            ratio = ratios(fitted)
            over = ratio > 0.98 / 0.97
            if not over.any() or attempt == 12:
                return fitted
        scale = np.ones(len(durations))
        np.maximum.at(scale, group, ratio)
        durations *= np.where(np.isin(run, run[over]), np.maximum(scale[group], 1.0), 1.0)
    raise AssertionError("unreachable: the last attempt returns")  # pragma: no cover


def _touch_spans(items, refs, times: np.ndarray, left_handed: bool
                 ) -> dict[str, list[tuple[float, float]]]:
    """``{side: [(start, end), ...]}``: when each hand touches the body (from a keyframe
    whose placement has a ``contact`` to the end of its hold), for the non-manual body
    channels, which must not move a touching hand off its touch or into the skin."""
    spans: dict[str, list[tuple[float, float]]] = {"P": [], "L": []}
    ends = {}
    for r in refs:
        if r.role in ("keyframe", "hold") and r.item is not None:
            ends[(r.item, r.clip, r.keyframe)] = float(times[r.key])
    for r in refs:
        if r.role != "keyframe" or r.item is None:
            continue
        clips = items[r.item][1] or ()
        kf = clips[r.clip].keyframes[r.keyframe]
        for p in kf.placements:
            if getattr(p, "contact", None) and p.location is not None and p.hand in spans:
                side = {"P": "L", "L": "P"}[p.hand] if left_handed else p.hand
                spans[side].append((float(times[r.key]), ends[(r.item, r.clip, r.keyframe)]))
    return spans


def _item_cues(items: list[PlanItem], spans, pauses, times: np.ndarray):
    """Word cues and gloss cues from the key spans of the items."""
    words: list[Cue] = []
    glosses: list[Cue] = []
    pending: list[str] = []
    events = sorted([(i, "item", a, z) for i, a, z in spans] +
                    [(i, "pause", a, z) for i, a, z in pauses])
    for i, what, a, z in events:
        item = items[i]
        if what == "pause":
            glosses.append(Cue(float(times[a]), float(times[z]), item.gloss, "pause"))
            punct = item.surface or item.gloss
            if words and punct and not pending:
                # the words stay up through their pause: subtitles that blink off for a comma
                # are harder to read
                last = words[-1]
                words[-1] = Cue(last.start, float(times[z]), last.text + punct, last.kind)
            elif punct:
                pending.append(punct)
            continue
        if a < 0:
            if item.surface:
                pending.append(item.surface)
            continue
        start, end = float(times[a]), float(times[z])
        text = " ".join(pending + ([item.surface] if item.surface else []))
        pending = []
        words.append(Cue(start, end, text, item.kind))
        glosses.append(Cue(start, end, item.gloss, item.kind))
    if pending and words:
        last = words[-1]
        words[-1] = Cue(last.start, last.end, " ".join([last.text] + pending), last.kind)
    return words, glosses
