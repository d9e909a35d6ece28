"""Arm posture benchmark: joint angles of every frame against the limits of anatomy.md.

Prints, for the three sentences of issue 15 and for the first 50 PUD sentences
(tests/data/corpus/cs_pud-ud-test.conllu): the wrist's largest flexion, extension and
deviation, the largest pronation, the elbow's height over the shoulder, the frames with the
elbow above the shoulder ("salute" frames) and every joint beyond its limit
(:mod:`signtrans.motion.posture`); then the CPU time of the timeline builds. Nothing is asserted
(tests/test_posture.py holds the bars).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SENTENCES = ("Dobrý den, jmenuji se Kateřina.", "Jedu do Jihlavy.",
             "Zítra bude pršet a v Praze bude zima.")
FPS = 25


def pud_sentences(n: int = 50) -> list[str]:
    path = ROOT / "tests" / "data" / "corpus" / "cs_pud-ud-test.conllu"
    texts = [line[len("# text = "):].strip() for line in path.read_text(encoding="utf-8")
             .splitlines() if line.startswith("# text = ")]
    return texts[:n]


def measure(pipeline, text: str):
    """``(worst figures per hand, violations, frames, build CPU seconds)`` of one text."""
    from signtrans.motion import posture

    items = pipeline.plan(text)
    t0 = time.process_time()
    tl = pipeline.timeline(items)
    build = time.process_time() - t0
    poses = tl.sample(FPS)
    sk = pipeline.model.skeleton
    worst, bad = {}, []
    for hand in "PL":
        a = posture.arm_angles(sk, poses, hand)
        worst[hand] = posture.worst_angles(a)
        bad += posture.violations(a)
    return worst, bad, len(poses), build


def main(argv: list[str] | None = None) -> None:
    from signtrans.pipeline import Pipeline

    n = int((argv or sys.argv[1:] or ["50"])[0])
    p = Pipeline()
    p.timeline(p.plan("A"))  # warm: lexicon, avatar, scipy
    print(f"arms: limits wrist flex/ext 75/70, deviation +20/-30, pronation 80, elbow <= "
          f"shoulder (frames at {FPS} fps)")
    for text in SENTENCES:
        worst, bad, frames, build = measure(p, text)
        for hand in "PL":
            w = worst[hand]
            print(f"arms: {text[:34]:34s} {hand} flex {w['wrist_flex']:5.1f} ext "
                  f"{w['wrist_extend']:5.1f} rad {w['wrist_radial']:5.1f} uln "
                  f"{w['wrist_ulnar']:5.1f} pron {w['pronation']:5.1f} elbow-over "
                  f"{w['elbow_above'] * 100:5.1f} cm salute {w['salute_poses']:3d}/{frames}")
        worst_joint = max(bad, key=lambda v: v.value - v.limit, default=None)
        print(f"arms: {text[:34]:34s}   {len(bad)} limits broken; worst: {worst_joint or '-'}"
              f"; build {build * 1e3:.0f} ms CPU")
    totals = {"frames": 0, "salute": 0, "broken": 0, "build": 0.0}
    extremes: dict[str, float] = {}
    worst_all = None
    for text in pud_sentences(n):
        worst, bad, frames, build = measure(p, text)
        totals["frames"] += frames
        totals["build"] += build
        totals["broken"] += len(bad)
        for hand in "PL":
            totals["salute"] += worst[hand]["salute_poses"]
            for k, v in worst[hand].items():
                extremes[k] = max(extremes.get(k, -1e9), v)
        for v in bad:
            if worst_all is None or v.value - v.limit > worst_all[0].value - worst_all[0].limit:
                worst_all = (v, text)
    print(f"arms: {n} PUD sentences, {totals['frames']} frames: wrist flex "
          f"{extremes['wrist_flex']:.1f} ext {extremes['wrist_extend']:.1f} rad "
          f"{extremes['wrist_radial']:.1f} uln {extremes['wrist_ulnar']:.1f} pron "
          f"{extremes['pronation']:.1f}; elbow over shoulder {extremes['elbow_above'] * 100:.1f} "
          f"cm, salute frames {totals['salute']}; {totals['broken']} (sentence, limit) pairs "
          f"broken")
    if worst_all:
        print(f"arms: worst joint: {worst_all[0]} in {worst_all[1][:50]!r}")
    print(f"arms: timeline builds {totals['build']:.2f} s CPU for {n} sentences")


if __name__ == "__main__":
    main()
