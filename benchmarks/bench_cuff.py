"""Cuff benchmark (issue 15, item 2): the hand against its sleeve, the wrist skin's squeeze.

For the sentences of the issue and 50 PUD sentences, every frame at 25 fps is skinned on the
CPU and measured with :class:`signtrans.character.avatar.cuff.CuffGauge` (both hands). Prints
per group: frames, the worst depth of a hand vertex inside the sleeve, the share of frames with
a hand more than 0.5 cm and more than 1 cm inside, and the worst wrist compression (bars:
no depth above 0.5 cm, no compression below 0.5). Nothing is asserted.

``python benchmarks/bench_cuff.py [--model CFG] [--sentences N]``: ``--model`` measures another
avatar's files with this code (for example an export of the previous commit's
``models/anna/anna.cfg``, to print the "before" figures).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests" / "data" / "corpus" / "cs_pud-ud-test.conllu"

ISSUE_SENTENCES = (
    "Dobrý den, jmenuji se Kateřina.",
    "Jedu do Jihlavy.",
    "Zítra bude pršet a v Praze bude zima.",
    # where the issue saw the sleeve poke through the back of the flexed hand (at 4.5 s)
    "Jmenuji se Kateřina Dvořáková.",
)
FPS = 25.0


def _figures(gauge, pipeline, texts):
    from signtrans.character.kinematics import pose_transforms

    depth, squeeze = [], []
    for text in texts:
        timeline = pipeline.timeline(pipeline.plan(text))
        poses = timeline.sample(FPS)
        for start in range(0, len(poses), 64):
            f = gauge.measure(pose_transforms(pipeline.model.skeleton, poses[start:start + 64]))
            depth.append(f.depth.max(axis=1))
            squeeze.append(f.compression.min(axis=1))
    return np.concatenate(depth), np.concatenate(squeeze)


def _line(name, depth, squeeze, seconds):
    print(f"{name:28s} {len(depth):6d} frames  worst depth {100 * depth.max():5.2f} cm  "
          f"> 0.5 cm {100 * np.mean(depth > 0.005):5.1f} %  > 1 cm "
          f"{100 * np.mean(depth > 0.01):5.1f} %  worst compression {squeeze.min():.2f}  "
          f"({seconds:.0f} s CPU)")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", help="the avatar's .cfg (default: the bundled one)")
    parser.add_argument("--sentences", type=int, default=50, help="PUD sentences (default 50)")
    args = parser.parse_args(argv if argv is not None else [])
    sys.path.insert(0, str(ROOT))
    from signtrans.character.avatar.cuff import CuffGauge
    from signtrans.pipeline import Pipeline
    from signtrans.text.conllu import read_conllu

    pipeline = Pipeline(model_cfg=args.model)
    gauge = CuffGauge(pipeline.model)
    print(f"# model {pipeline.model_cfg}; CPU time (the shared machine's wall time is noise)")
    for name, texts in (("issue sentences", ISSUE_SENTENCES),
                        (f"{args.sentences} PUD sentences",
                         [t for t, _ in read_conllu(CORPUS)][:args.sentences])):
        if not texts:
            continue
        t = time.process_time()
        depth, squeeze = _figures(gauge, pipeline, texts)
        _line(name, depth, squeeze, time.process_time() - t)
    for text in ISSUE_SENTENCES:
        t = time.process_time()
        depth, squeeze = _figures(gauge, pipeline, [text])
        _line(text[:28], depth, squeeze, time.process_time() - t)
    print("bars: worst depth <= 0.5 cm, worst compression >= 0.50")


if __name__ == "__main__":
    main(sys.argv[1:])
