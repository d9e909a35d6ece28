"""SRT and WebVTT writers."""

from __future__ import annotations

import os

import pytest

from signtrans.errors import OutputError
from signtrans.motion import Cue
from signtrans.output.subtitles import (
    format_srt,
    format_timestamp,
    format_vtt,
    write_srt,
    write_vtt,
)

CUES = [Cue(0.2, 1.3456, "Jedu"), Cue(1.3456, 3.0, "do Jihlavy."), Cue(3661.5, 3661.5, "x")]


def test_srt_exact():
    assert format_srt(CUES) == (
        "1\n00:00:00,200 --> 00:00:01,346\nJedu\n\n"
        "2\n00:00:01,346 --> 00:00:03,000\ndo Jihlavy.\n\n"
        "3\n01:01:01,500 --> 01:01:01,501\nx\n"
    )


def test_vtt_exact_and_escaped():
    text = format_vtt([Cue(0, 1, "a --> b <i>&"), Cue(1, 2, "  "), Cue(2, 3, "one\n\ntwo")])
    assert text == ("WEBVTT\n\n00:00:00.000 --> 00:00:01.000\na --&gt; b &lt;i&gt;&amp;\n\n"
                    "00:00:02.000 --> 00:00:03.000\none\ntwo\n")


def test_timestamps():
    assert format_timestamp(0) == "00:00:00.000"
    assert format_timestamp(59.9996) == "00:01:00.000"
    assert format_timestamp(360000.0, sep=",") == "100:00:00,000"
    with pytest.raises(OutputError):
        format_timestamp(-1)
    with pytest.raises(OutputError):
        format_srt([Cue(float("nan"), 1, "a")])


def test_empty():
    assert format_srt([]) == ""
    assert format_vtt([]) == "WEBVTT\n"


def test_write_is_atomic_and_utf8(tmp_path):
    srt = tmp_path / "out.srt"
    vtt = tmp_path / "out.vtt"
    srt.write_text("old good file")
    write_srt([Cue(0, 1, "Žluťoučký kůň")], srt)
    write_vtt([Cue(0, 1, "Žluťoučký kůň")], vtt)
    assert "Žluťoučký kůň" in srt.read_text(encoding="utf-8")
    assert vtt.read_bytes().startswith(b"WEBVTT\n")
    assert sorted(os.listdir(tmp_path)) == ["out.srt", "out.vtt"]  # no temporary left behind


def test_unwritable_is_an_output_error(tmp_path):
    with pytest.raises(OutputError, match="nowhere"):
        write_srt(CUES, tmp_path / "nowhere" / "x.srt")
    (tmp_path / "dir.srt").mkdir()
    with pytest.raises(OutputError, match="dir.srt"):
        write_srt(CUES, tmp_path / "dir.srt")
    assert [p.name for p in tmp_path.iterdir()] == ["dir.srt"]


def test_timeline_words_to_subtitles(tmp_path):
    from motion_support import clip, flex, keyframe, pause, sign, synthetic_skeleton

    from signtrans.motion import Timeline

    c = clip("A", keyframe(0, PUKazovacekA=flex("PUKazovacekA", 30)))
    tl = Timeline.build([(sign("A", "Ahoj"), [c]), (pause("!"), [])], synthetic_skeleton())
    write_vtt(tl.words, tmp_path / "a.vtt")
    lines = (tmp_path / "a.vtt").read_text().splitlines()
    assert lines[0] == "WEBVTT" and lines[-1] == "Ahoj!"
