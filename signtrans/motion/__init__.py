"""Stage 3: plan → timeline → poses (sequencer, interpolation, IK, mirroring, export).

``Timeline.build(items, skeleton, …)`` is the entry point; see ``docs/motion.md``. Heavy
modules (scipy) load when a timeline is first built.
"""

from __future__ import annotations

from .policy import DEFAULT_POLICY, TransitionPolicy
from .timeline import Continuation, Cue, KeyRef, Timeline, frame_count

__all__ = ["Timeline", "Continuation", "Cue", "KeyRef", "TransitionPolicy", "DEFAULT_POLICY",
           "frame_count", "export_xaf"]


def export_xaf(timeline, skeleton, path, fps: float = 25, **options):
    """The whole timeline as a Cal3D ``.xaf`` animation (see :mod:`signtrans.motion.export`)."""
    from .export import export_xaf as _export

    return _export(timeline, skeleton, path, fps=fps, **options)
