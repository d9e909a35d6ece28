"""How long the sequencer's transitions, holds and pauses take (design §1, stage 3)."""

from __future__ import annotations

from dataclasses import dataclass, field, fields

from ..errors import OptionError

__all__ = ["TransitionPolicy", "DEFAULT_POLICY"]


@dataclass(frozen=True)
class TransitionPolicy:
    """Durations (seconds, at speed 1) that the sequencer chooses; the lexicon's keyframes
    keep their own times.

    Attributes:
        lead_in: the rest pose shown before anything moves.
        from_rest: from the rest pose to the first keyframe of the first sign (and of the first
            sign after a pause that returned to rest).
        between_signs: from the end of one sign (or compound part, or number) to the first
            keyframe of the next.
        between_letters: from one letter to the next within a fingerspelled word (or between
            consecutive letter parts of a compound).
        after_pause: from the pose held during a pause to the next sign.
        to_rest: from the last sign back to the rest pose.
        lead_out: the rest pose shown at the end.
        movement_scale: a clip's keyframe times (after its first keyframe) are multiplied by
            this: the lexicon's times are a careful citation pace, fluent signing is faster.
        hold_scale: a keyframe's own ``hold`` is multiplied by this (short holds), before
            ``sign_hold``/``letter_hold`` apply.
        sign_hold: minimum hold of a sign's last keyframe (a sign's final pose is readable).
        letter_hold: minimum hold of a letter's last keyframe.
        pauses: overrides of the plan's pause lengths, by punctuation (the pause item's
            gloss), in seconds. Empty by default: the planner decides how long each kind of
            punctuation pauses (``signtrans.lexicon.planner.PAUSES``), and a plan item with
            ``pause == 0`` (quotes, brackets) does not pause at all.
        max_speed: the fastest any joint may turn relative to its parent (rad/s, at speed 1).
            Segments whose motion would be faster are lengthened until it is not (no
            teleports). 12 rad/s ≈ 690°/s: brisk fingerspelling, not a jump.
        max_wrist_speed: the fastest either wrist joint may move (m/s in model space, at
            speed 1); segments whose motion would be faster are lengthened like those over
            ``max_speed``.
        min_segment: the shortest time between two different poses (a keyframe ``time="0"``
            that changes the pose is given at least this long before the speed limit applies).
        relax_unused: bones that a signed item never sets (directly or through a hand
            placement) return to the rest pose over the transition into it, so the other hand
            drops after a two-handed sign and the head straightens after a tilt. Within an item
            (a word's letters, a compound's parts) and within a clip, omitted bones hold, as
            the seed program did; ``False`` holds them across items too.
        via_keys: a transition in which a wrist travels far (12 cm or more) gets a via key
            halfway, with the arm placed by IK on the hand's straight path, so that the hand
            does not sweep out to the side (``signtrans.motion.timeline._add_via``).
        ready_pose: the rest keys (start, end, and bones an item does not use) are the
            relaxed ready pose, hands in front of the body
            (:func:`signtrans.motion.timeline.ready_pose`); ``False``: the skeleton's rest
            pose, arms hanging at the sides.
        pause_settle: in a pause after a sign, the hands drift this fraction of the way
            toward the ready pose (on the shortest arc of every joint) instead of freezing,
            and the next sign starts from there: the sentences of a text flow into each
            other. 0 holds the pose as it was.
    """

    lead_in: float = 0.1
    from_rest: float = 0.35
    between_signs: float = 0.15
    between_letters: float = 0.1
    after_pause: float = 0.2
    to_rest: float = 0.35
    lead_out: float = 0.1
    sign_hold: float = 0.05
    letter_hold: float = 0.05
    movement_scale: float = 0.7
    hold_scale: float = 0.4
    pauses: dict[str, float] = field(default_factory=dict)
    max_speed: float = 24.0
    max_wrist_speed: float = 2.5
    min_segment: float = 0.02
    relax_unused: bool = True
    via_keys: bool = True
    ready_pose: bool = True
    pause_settle: float = 0.25

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name in ("relax_unused", "via_keys", "ready_pose"):
                continue
            if f.name == "pause_settle":
                if not 0.0 <= float(value) <= 1.0:
                    raise OptionError("transition policy: pause_settle must be between 0 and "
                                      f"1, got {value!r}")
                continue
            if f.name == "pauses":
                for key, seconds in value.items():
                    _check_seconds(f"pauses[{key!r}]", seconds)
            else:
                _check_seconds(f.name, value)
        if self.max_speed <= 0.0:
            raise OptionError(
                f"transition policy: max_speed must be positive, got {self.max_speed}"
            )
        if self.max_wrist_speed <= 0.0:
            raise OptionError(
                f"transition policy: max_wrist_speed must be positive, got {self.max_wrist_speed}"
            )
        if self.min_segment <= 0.0:
            raise OptionError(
                f"transition policy: min_segment must be positive, got {self.min_segment}"
            )

    def pause_length(self, punctuation: str, planned: float = 0.0) -> float:
        """Seconds of a pause item: an override for its punctuation, else the plan's length.

        One table decides (the planner's); the policy only overrides it where a caller asks,
        so the plan's ``--json`` and the video agree on every pause."""
        return self.pauses.get(punctuation, planned)


def _check_seconds(name: str, value: float) -> None:
    try:
        ok = float(value) >= 0.0 and float(value) < float("inf")
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise OptionError(f"transition policy: {name} must be a finite number >= 0, got {value!r}")


DEFAULT_POLICY = TransitionPolicy()
