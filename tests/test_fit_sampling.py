"""The speed-limited fit samples only the segments a round changed (issue 16): the same
timeline to the bit as sampling every segment every round, at a fraction of the sampling."""

from __future__ import annotations

import numpy as np
from motion_support import clip, flex, keyframe, pause, place, sign, synthetic_skeleton

import signtrans.motion.timeline as timeline
from signtrans.motion import Timeline
from signtrans.motion.interpolate import QuaternionSpline

SK = synthetic_skeleton()


def _items():
    # a fast sign between slow ones, each its own run between stops: the limiter lengthens
    # the fast run and leaves the slow ones as they were
    slow = [clip(f"S{i}", keyframe(0), keyframe(600, PPaze=flex("PPaze", 20 + 10 * i)),
                 keyframe(1200, PPredlokti=flex("PPredlokti", 30))) for i in range(2)]
    fast = clip("F", keyframe(0),
                keyframe(60, PUKazovacekA=[0.104175, 0.868122, -0.217031, 0.434061]),
                keyframe(120, PUKazovacekA=[0.0, -0.707107, -0.707107, 0.0]),
                keyframe(200, placements=[place("P", [0.0, -0.5, 1.0])]))
    return [(sign("S0", "a", 0, "sign", ["S0"]), [slow[0]]), (pause(",", 1), []),
            (sign("F", "b", 2, "sign", ["F"]), [fast]), (pause(",", 3), []),
            (sign("S1", "c", 4, "sign", ["S1"]), [slow[1]])]


def _spline_bytes(tl: Timeline) -> dict[str, bytes]:
    return {k: v.tobytes() for k, v in vars(tl.spline).items() if isinstance(v, np.ndarray)}


def test_sampling_a_subset_gives_each_segment_bit_for_bit():
    tl = Timeline.build(_items(), SK)
    spline = tl.spline
    n = len(spline.times) - 1
    pick = np.array([n - 1, 0, n // 2, 3])
    assert spline.peak_speeds().max() > 0
    assert spline.peak_speeds(segments=pick).tobytes() == spline.peak_speeds()[pick].tobytes()
    whole = timeline._wrist_peaks(spline, SK, 17)
    assert whole.max() > 0
    assert timeline._wrist_peaks(spline, SK, 17, pick).tobytes() == whole[pick].tobytes()


def test_limited_fit_samples_changed_segments_only_and_builds_the_same(monkeypatch):
    sampled: list[tuple[int, int]] = []
    real = QuaternionSpline.peak_speeds

    def counted(self, probes=17, chunk=16384, segments=None):
        n = len(self.times) - 1
        sampled.append((n, n if segments is None else len(segments)))
        return real(self, probes, chunk, segments)

    monkeypatch.setattr(QuaternionSpline, "peak_speeds", counted)
    memo = Timeline.build(_items(), SK)
    rounds = [s for s in sampled if s[0] > 2]
    # the case exercises the memo: several rounds, the later ones sample fewer segments
    assert len(rounds) >= 3
    assert rounds[0][1] == rounds[0][0]
    assert any(k < n for n, k in rounds[1:])
    assert sum(k for _, k in rounds) < sum(n for n, _ in rounds)

    # every segment sampled in every round, as before the memo: no two signatures equal
    fresh = iter(range(10**9))
    monkeypatch.setattr(timeline, "_segment_signatures",
                        lambda spline: [next(fresh) for _ in range(len(spline.times) - 1)])
    every = Timeline.build(_items(), SK)
    assert _spline_bytes(memo) == _spline_bytes(every)
    assert memo.sample(25).tobytes() == every.sample(25).tobytes()
