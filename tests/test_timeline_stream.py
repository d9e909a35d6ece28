"""A text timed sentence by sentence (issue 16): ``Timeline.build``'s ``start``/``final``,
``Pipeline.timelines`` and the streamed ``--json``.

The avatar-free tests build synthetic sentences; those on the bundled avatar are slow (a
real sentence's timeline takes seconds on the 2-core machine). The pieces must join into the
one-piece timeline of the whole text: the same keys, times and
cues, the same poses. Tolerances: key times within 1e-4 s (the speed limiter's last
lengthening round runs over the whole text in one piece, over one sentence in pieces: a
segment just under its limit is stretched by a few microseconds more or less, 5.5e-6 s on the
3-sentence text); manual poses within 1e-3 (the same); the full poses within 0.02 (the body
sway is a curve through 10 Hz samples of the hands, taken per piece: up to 0.006 here, about
0.7° of the torso's turn, near the joins).
"""

from __future__ import annotations

import json
from functools import cache

import numpy as np
import pytest

from signtrans.pipeline import Pipeline

#: Three sentences (issue 15's kind): a statement, a yes/no question (brows raised from
#: before its first sign, during the pause before it), a wh-question with a comma inside.
TEXT = "Jedu do Jihlavy. Máma má ráda kávu? Ahoj, jak se máš."


@cache
def _pipe() -> Pipeline:
    return Pipeline()


@cache
def _built(text: str):
    pipe = _pipe()
    items = pipe.plan(text)
    return items, pipe.timeline(items), list(pipe.timelines(items))


def _stitched(pieces, times: np.ndarray, manual: bool) -> np.ndarray:
    out = np.full((len(times), len(pieces[0].bones), 4), np.nan)
    for p in pieces:
        inside = (times >= p.offset) & (times <= p.offset + p.duration)
        local = times[inside] - p.offset
        out[inside] = p.spline.evaluate(local) if manual else p.poses_at(local)
    return out


def _cues(tl, name: str, offset: float = 0.0) -> list:
    return [(round(c.start + offset, 4), round(c.end + offset, 4), c.text, c.kind)
            for c in getattr(tl, name)]


@pytest.mark.slow
def test_three_sentences_are_three_pieces_that_join():
    _, one, pieces = _built(TEXT)
    assert len(pieces) == 3
    assert pieces[0].offset == 0.0
    for a, b in zip(pieces, pieces[1:], strict=False):
        assert b.offset == pytest.approx(a.offset + a.duration, abs=1e-12)
        np.testing.assert_array_equal(b.key_poses[0], a.key_poses[-1])
    assert pieces[-1].offset + pieces[-1].duration == pytest.approx(one.duration, abs=1e-4)
    # the same keys: each piece starts with the key the one before ended with
    times = np.concatenate([p.offset + p.times[(i > 0):] for i, p in enumerate(pieces)])
    assert len(times) == len(one.times)
    np.testing.assert_allclose(times, one.times, atol=1e-4, rtol=0)


@pytest.mark.slow
def test_pieces_pose_as_the_one_piece_timeline():
    _, one, pieces = _built(TEXT)
    t = np.linspace(0.0, pieces[-1].offset + pieces[-1].duration, 700)
    np.testing.assert_allclose(_stitched(pieces, t, True), one.spline.evaluate(t), atol=1e-3,
                               rtol=0)
    # with the face and body: the brows of the question rise during the pause before it,
    # which belongs to the piece before (Pipeline._join)
    np.testing.assert_allclose(_stitched(pieces, t, False), one.poses_at(t), atol=0.02, rtol=0)


@pytest.mark.slow
def test_pieces_have_the_one_piece_cues():
    _, one, pieces = _built(TEXT)
    for name in ("words", "glosses", "clip_cues"):
        assert _cues(one, name) == sum((_cues(p, name, p.offset) for p in pieces), [])
    face = one.nonmanual
    assert _cues(face, "spans") == sum((_cues(p.nonmanual, "spans", p.offset) for p in pieces), [])
    assert _cues(face, "mouthing") == sum((_cues(p.nonmanual, "mouthing", p.offset)
                                           for p in pieces), [])
    assert np.round(face.blinks, 4).tolist() == [
        round(p.offset + float(b), 4) for p in pieces for b in p.nonmanual.blinks]


@pytest.mark.slow
def test_left_handed_pieces_join():
    from signtrans.pipeline import TranslateOptions

    pipe = Pipeline(options=TranslateOptions(left_handed=True))
    pipe._lexicon, pipe._model, pipe._sites = _pipe().lexicon, _pipe().model, _pipe().sites
    items = pipe.plan(TEXT)
    one, pieces = pipe.timeline(items), list(pipe.timelines(items))
    t = np.linspace(0.0, one.duration - 1e-3, 400)
    np.testing.assert_allclose(_stitched(pieces, t, False), one.poses_at(t), atol=0.02, rtol=0)


@pytest.mark.slow
def test_timelines_stream_one_sentence_ahead():
    """A piece is given out once the next sentence has been built, not after the whole text
    has been read: the plan of a long text is never held whole."""
    pipe = _pipe()
    items = pipe.plan(" ".join([TEXT] * 4))
    read = []

    def stream():
        for item in items:
            read.append(item.sentence)
            yield item

    pieces = pipe.timelines(stream())
    first = next(pieces)
    assert first.offset == 0.0 and first.end.stop
    # sentence 0 is given out once sentence 1 is built, when sentence 2 has been read (and
    # the first item of sentence 3, which ends it)
    assert max(read) == 3
    assert len(list(pieces)) == 11


@pytest.mark.slow
def test_a_sentence_opening_with_a_bracket_joins_the_one_before():
    """"Ahoj.(" is the one-piece word cue (a pause's punctuation joins the words before it):
    the sentence that opens with it is not cut off from them."""
    _, one, pieces = _built("Ahoj. (Jak) se máš? Dobře!")
    assert len(pieces) == 2
    assert _cues(one, "words") == sum((_cues(p, "words", p.offset) for p in pieces), [])


def _json(capsys, *argv) -> dict:
    from signtrans.cli import main

    code = main(["--json", *argv])
    out, err = capsys.readouterr()
    assert code == 0, err
    return json.loads(out)


@pytest.mark.parametrize("text", [
    "Ahoj. Ahoj? Ahoj.",
    pytest.param(TEXT, marks=pytest.mark.slow),
])
def test_json_of_a_text_is_the_one_piece_document(capsys, text):
    doc = _json(capsys, text)
    items, one, pieces = _built(text)
    assert len(pieces) == 3
    assert doc["duration"] == pytest.approx(one.duration, abs=1e-4)
    assert doc["glosses"] == [c.to_json() for c in one.glosses]
    assert doc["words"] == [c.to_json() for c in one.words]
    assert doc["nonmanual"] == [c.to_json() for c in one.nonmanual.spans]
    assert doc["mouthing"] == [c.to_json() for c in one.nonmanual.mouthing]
    assert doc["blinks"] == [round(float(t), 4) for t in one.nonmanual.blinks]
    assert doc["plan"] == [i.to_json() | ({"form": d["form"]} if "form" in d else {})
                           for i, d in zip(items, doc["plan"], strict=True)]


# -- fast: Timeline.build's start/final on the synthetic skeleton (no avatar) -----------------

def _synthetic_text():
    """Three sentences of synthetic signs: statement, yes/no question, statement (items with
    their clips, the sentence index set as the planner does)."""
    from dataclasses import replace

    from motion_support import clip, flex, keyframe, pause, place, sign

    def small(name, bone, deg):
        return clip(name, keyframe(0, **{bone: flex(bone, deg)}),
                    keyframe(300, 100, **{bone: flex(bone, deg + 15)}))

    def placed(name, x):
        return clip(name, keyframe(0, placements=[place("P", (x, -0.3, 1.2))]),
                    keyframe(250, placements=[place("P", (x + 0.1, -0.3, 1.3))]))

    plan = []
    for s, (words, punct) in enumerate((("AB", "."), ("CD", "?"), ("EF", "."))):
        for k, w in enumerate(words):
            item = replace(sign(w, w.lower(), k), sentence=s)
            if punct == "?":
                item = replace(item, nonmanual=("yn-question",))
            c = placed(w, 0.05 * k - 0.1) if k else small(w, "PUKazovacekA", 10.0 + 10 * s)
            plan.append((item, [c]))
        plan.append((replace(pause(punct), sentence=s), []))
    return plan


def _pieces(plan, skeleton, cuts, **kw):
    from signtrans.motion import Timeline

    out, start = [], None
    for i, (a, z) in enumerate(zip(cuts, cuts[1:], strict=False)):
        tl = Timeline.build(plan[a:z], skeleton, start=start, final=i == len(cuts) - 2, **kw)
        out.append(tl)
        start = tl.end
    return out


@pytest.mark.parametrize("left_handed", [False, True])
def test_build_goes_on_from_where_the_last_sentence_ended(left_handed):
    from motion_support import synthetic_skeleton

    from signtrans.motion import Timeline

    sk = synthetic_skeleton()
    plan = _synthetic_text()
    one = Timeline.build(plan, sk, left_handed=left_handed, nonmanual=True)
    pieces = _pieces(plan, sk, [0, 3, 6, 9], left_handed=left_handed, nonmanual=True)
    # no lead-in or way back to rest inside the text: the same keys, one shared at each join
    times = np.concatenate([p.offset + p.times[(i > 0):] for i, p in enumerate(pieces)])
    np.testing.assert_allclose(times, one.times, atol=1e-4, rtol=0)
    assert [p.end.state for p in pieces] == ["pause", "pause", "rest"]
    assert all(p.end.stop for p in pieces)
    t = np.linspace(0.0, one.duration, 300)
    np.testing.assert_allclose(_stitched(pieces, t, True), one.spline.evaluate(t), atol=1e-3,
                               rtol=0)
    for name in ("words", "glosses", "clip_cues"):
        assert _cues(one, name) == sum((_cues(p, name, p.offset) for p in pieces), [])
    assert np.round(one.nonmanual.blinks, 4).tolist() == [
        round(p.offset + float(b), 4) for p in pieces for b in p.nonmanual.blinks]


def test_a_piece_that_is_not_final_ends_on_its_last_pause():
    from motion_support import synthetic_skeleton

    from signtrans.motion import Timeline

    sk = synthetic_skeleton()
    plan = _synthetic_text()[:3]
    final = Timeline.build(plan, sk)
    going_on = Timeline.build(plan, sk, final=False)
    # the final one plays no last pause and goes back to rest; the other holds the pause
    assert going_on.keys[-1].role == "pause" and final.keys[-1].role == "rest"
    assert going_on.end.state == "pause" and final.end.state == "rest"
    assert going_on.glosses[-1].kind == "pause"
    assert going_on.glosses[-1].end - going_on.glosses[-1].start > 0.3


@pytest.mark.slow
def test_a_sentence_built_again_solves_no_movement_again(monkeypatch):
    """The pipeline's memo keeps the via keys of a sign's own movements (on the skin, clear
    of the body) as it keeps the transitions': the same sentence again solves none of them,
    and its timeline is the same to the bit."""
    from signtrans.motion import timeline as tl_module

    pipe = _pipe()
    items = pipe.plan("Dobrý den, jmenuji se Kateřina.")
    pipe._motion_memo.clear()
    calls = []
    real = tl_module._add_surface_via
    monkeypatch.setattr(tl_module, "_add_surface_via",
                        lambda *a, **k: calls.append(1) or real(*a, **k))
    cold = pipe.timeline(items)
    assert calls  # the sentence has such movements
    calls.clear()
    warm = pipe.timeline(items)
    assert not calls
    np.testing.assert_array_equal(warm.times, cold.times)
    np.testing.assert_array_equal(warm.key_poses, cold.key_poses)
