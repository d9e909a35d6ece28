"""Keyframe files (sign clips): the data model.

The file format is the seed program's, unchanged (design §2)::

    <keyframes>
      <keyframe time="400">
        <quat boneName="PUKazovacekA" w="0.94" x="0.34" y="0" z="0"/>
      </keyframe>
    </keyframes>

``time`` is the milliseconds the avatar takes to reach the keyframe's pose from the previous
one; a bone that a keyframe omits keeps its previous rotation. Extensions are optional
attributes and elements; old files keep their meaning.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["HandPlacement", "Keyframe", "Clip"]


@dataclass(frozen=True, eq=False)
class HandPlacement:
    """Where a hand goes, solved by the arm IK of the motion stage (an extension element).

    Attributes:
        hand: ``"P"`` (right) or ``"L"`` (left), the avatar's own sides.
        location: a named place on the body (``"chin"``, ``"chest"``, ``"neutral"``, …) or
            ``None`` when ``point`` is given.
        offset: ``(3,) float64`` metres added to the location (avatar space: x to the avatar's
            left, y backwards, z up), or the point itself when ``location`` is ``None``.
        palm: ``(3,) float64`` unit direction the palm faces, or ``None`` to keep the wrist.
        fingers: ``(3,) float64`` unit direction the fingers point, or ``None``.
        line: source line, for error messages.
    """

    hand: str
    location: str | None
    offset: np.ndarray
    palm: np.ndarray | None = None
    fingers: np.ndarray | None = None
    line: int | None = None


@dataclass(frozen=True, eq=False)
class Keyframe:
    """One key pose of a clip.

    Attributes:
        time: seconds to reach this pose from the previous one (the file's ``time`` in ms).
        rotations: bone name → ``(4,) float64`` rotation ``w x y z`` relative to the bone's
            rest frame. Only the bones this keyframe sets; the others hold.
        hold: seconds the pose is held after it is reached (extension, default 0).
        ease: easing name for the way into this key (extension), ``None`` for the default.
        handshapes: hand (``"P"``/``"L"``) → named handshape applied at this key (extension).
        placements: hand placements solved by IK at this key (extension).
        line: source line of the ``<keyframe>`` element.
    """

    time: float
    rotations: dict[str, np.ndarray]
    hold: float = 0.0
    ease: str | None = None
    handshapes: dict[str, str] = field(default_factory=dict)
    placements: tuple[HandPlacement, ...] = ()
    line: int | None = None


@dataclass(frozen=True, eq=False)
class Clip:
    """A sign, letter or handshape as a sequence of keyframes.

    ``source`` is the file it came from (for messages); ``name`` is its gloss or file stem.
    """

    name: str
    keyframes: tuple[Keyframe, ...]
    source: str | None = None

    @property
    def duration(self) -> float:
        """Seconds from the start of the first transition to the end of the last hold."""
        return float(sum(k.time + k.hold for k in self.keyframes))

    def bones(self) -> set[str]:
        """Every bone that some keyframe of the clip sets."""
        out: set[str] = set()
        for k in self.keyframes:
            out.update(k.rotations)
        return out
