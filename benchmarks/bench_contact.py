"""Contact and penetration benchmark (issue 15, items 3-4), on the CPU-skinned avatar.

Prints, for the issue's three sentences and for 50 PUD sentences
(``tests/data/corpus/cs_pud-ud-test.conllu``): the share of frames (25 fps) with a hand more
than 0.5 cm inside the head, neck, torso or other hand, the deepest such point, and for the
lexicon's contact entries the gap between the touching part and the site's surface at the
contact key (bar: within 1 cm) and the clearance of non-contact keys at body sites (bar: at
least 1 cm). Nothing is asserted; ``--quick`` measures only the three sentences.

Run from the repository root: ``PYTHONPATH=$PWD python benchmarks/bench_contact.py``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SENTENCES = ("Dobrý den, jmenuji se Kateřina.", "Jedu do Jihlavy.",
             "Zítra bude pršet a v Praze bude zima.")
FPS = 25.0


def pud_sentences(n: int = 50) -> list[str]:
    """The first ``n`` sentences' texts of the PUD test corpus."""
    out = []
    path = ROOT / "tests" / "data" / "corpus" / "cs_pud-ud-test.conllu"
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("# text = "):
            out.append(line[len("# text = "):])
            if len(out) == n:
                break
    return out


def penetration(pipeline, probe, text: str):
    """``(frames, frames > 0.5 cm, deepest (m), seconds of CPU)`` of one sentence."""
    t0 = time.process_time()
    tl = pipeline.timeline(pipeline.plan(text))
    poses = tl.sample(FPS)
    d = probe.depths(poses)
    worst = np.maximum(d.body.max(axis=1), d.hands)
    return len(poses), int((worst > 0.005).sum()), float(worst.max()), time.process_time() - t0


def contact_entries(pipeline, probe, limit=None):
    """Per contact key and per non-contact key at a body site: the gap (m)."""
    from signtrans.lexicon.plan import PlanItem
    from signtrans.motion import Timeline

    lex = pipeline.lexicon
    gaps, clear = [], []
    glosses = sorted(g for g in lex.entries if lex.entries[g].kind == "sign") \
        if hasattr(lex, "entries") else []
    for g in glosses[:limit]:
        item = PlanItem(gloss=g, kind="sign", span=(0, 1), surface=g, lemma=g, clips=(g,))
        try:
            clips = lex.clips_for(item)
        except Exception:  # noqa: BLE001 - a benchmark reports what it can measure
            continue
        tl = Timeline.build([(item, clips)], pipeline.model.skeleton, sites=pipeline.sites)
        for ref in tl.keys:
            if ref.role != "keyframe":
                continue
            kf = clips[ref.clip].keyframes[ref.keyframe]
            pose = tl.key_poses[ref.key]
            for pl in kf.placements:
                if pl.location in (None, "neutral", "fingerspelling"):
                    continue
                if pl.contact:
                    gaps.append((g, abs(float(probe.part_gap(pl.hand, pl.contact, pose)))))
                else:
                    clear.append((g, float(probe.hand_distance(pose, pl.hand).min())))
    return gaps, clear


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    sys.path.insert(0, str(ROOT))
    from signtrans.motion.contact import SkinProbe
    from signtrans.pipeline import Pipeline

    p = Pipeline()
    probe = SkinProbe(p.model)
    print("sentence                                   frames  >0.5cm  deepest  cpu s")
    texts = list(SENTENCES) + ([] if "--quick" in argv else pud_sentences(50))
    total = over = 0
    deepest = 0.0
    for i, text in enumerate(texts):
        n, k, worst, cpu = penetration(p, probe, text)
        total += n
        over += k
        deepest = max(deepest, worst)
        if i < len(SENTENCES) or "--all" in argv:
            print(f"{text[:42]:42s} {n:6d} {k:7d} {worst * 100:6.2f} cm {cpu:5.1f}")
    pud = len(texts) - len(SENTENCES)
    print(f"all {len(texts)} sentences ({pud} PUD): {over}/{total} frames "
          f"({100.0 * over / max(total, 1):.2f} %) more than 0.5 cm inside (bar 0.5 %), "
          f"deepest {deepest * 100:.2f} cm (bar 1 cm)")
    if "--quick" not in argv:
        gaps, clear = contact_entries(p, probe)
        if gaps:
            g = np.array([x for _, x in gaps])
            print(f"contact keys: {len(g)}, gap median {np.median(g) * 100:.2f} cm, worst "
                  f"{g.max() * 100:.2f} cm ({max(gaps, key=lambda x: x[1])[0]}), "
                  f"{int((g > 0.01).sum())} over 1 cm (bar 0)")
        if clear:
            c = np.array([x for _, x in clear])
            print(f"non-contact keys at body sites: {len(c)}, {int((c < 0.01).sum())} closer "
                  f"than 1 cm (bar 0), worst {c.min() * 100:.2f} cm "
                  f"({min(clear, key=lambda x: x[1])[0]})")


if __name__ == "__main__":
    main()
