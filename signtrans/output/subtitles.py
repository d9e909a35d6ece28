"""Subtitles: the timeline's word cues as SubRip (``.srt``) or WebVTT (``.vtt``).

Cues are anything with ``start``, ``end`` (seconds) and ``text``, such as
:class:`signtrans.motion.Cue` (``timeline.words``). Writing is atomic: the text goes to a
temporary file beside the target, which is renamed over it at the end, so an interrupted run
never leaves a truncated subtitle file where a good one was.

What the formatters do with awkward cues: times are rounded to milliseconds and a cue always
lasts at least 1 ms (players drop empty cues); cues with no visible text are left out; line
breaks inside a text are kept, but blank lines (which end a cue in both formats) are removed;
WebVTT text is escaped (``&``, ``<``, ``>``), so that ``-->`` or markup in a word cannot break
the file.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable

from ..errors import OutputError

__all__ = ["format_srt", "format_vtt", "write_srt", "write_vtt", "format_timestamp"]


def format_timestamp(seconds: float, *, sep: str = ".") -> str:
    """``HH:MM:SS{sep}mmm`` for non-negative seconds (hours may exceed 99)."""
    if not math.isfinite(seconds) or seconds < 0:
        raise OutputError(f"subtitle time {seconds!r} is not a non-negative number")
    ms = int(round(seconds * 1000.0))
    h, rest = divmod(ms, 3_600_000)
    m, rest = divmod(rest, 60_000)
    s, ms = divmod(rest, 1000)
    return f"{h:02d}:{m:02d}:{s:02d}{sep}{ms:03d}"


def _cue_lines(text: str) -> list[str]:
    lines = [
        line.strip() for line in str(text).replace("\r\n", "\n").replace("\r", "\n").split("\n")
    ]
    return [line for line in lines if line]


def _timed(cues: Iterable) -> list[tuple[int, int, list[str]]]:
    out = []
    for cue in cues:
        lines = _cue_lines(cue.text)
        if not lines:
            continue
        start, end = float(cue.start), float(cue.end)
        if not (math.isfinite(start) and math.isfinite(end)) or start < 0:
            raise OutputError(f"subtitle cue {cue.text!r} has invalid times {start!r}–{end!r}")
        a = int(round(start * 1000.0))
        z = max(int(round(end * 1000.0)), a + 1)
        out.append((a, z, lines))
    return out


def format_srt(cues: Iterable) -> str:
    """The cues as a SubRip document (numbered from 1, ``HH:MM:SS,mmm``, LF line ends)."""
    blocks = []
    for n, (a, z, lines) in enumerate(_timed(cues), start=1):
        stamp = f"{format_timestamp(a / 1000, sep=',')} --> {format_timestamp(z / 1000, sep=',')}"
        blocks.append("\n".join([str(n), stamp, *lines]) + "\n")
    return "\n".join(blocks)


def _vtt_escape(line: str) -> str:
    return line.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def format_vtt(cues: Iterable) -> str:
    """The cues as a WebVTT document (``WEBVTT`` header, ``HH:MM:SS.mmm``, escaped text)."""
    out = ["WEBVTT\n"]
    for a, z, lines in _timed(cues):
        stamp = f"{format_timestamp(a / 1000)} --> {format_timestamp(z / 1000)}"
        out.append("\n".join([stamp, *(_vtt_escape(line) for line in lines)]) + "\n")
    return "\n".join(out)


def _write_atomic(text: str, path: str | os.PathLike[str]) -> None:
    from ..fileio import write_atomic

    try:
        write_atomic(path, text)
    except OutputError as e:
        raise OutputError(f"{e} (subtitles)") from None


def write_srt(cues: Iterable, path: str | os.PathLike[str]) -> None:
    """Write the cues as SubRip to ``path`` (UTF-8, atomically). Raises OutputError."""
    _write_atomic(format_srt(cues), path)


def write_vtt(cues: Iterable, path: str | os.PathLike[str]) -> None:
    """Write the cues as WebVTT to ``path`` (UTF-8, atomically). Raises OutputError."""
    _write_atomic(format_vtt(cues), path)
