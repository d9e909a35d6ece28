"""Motion benchmark: building a timeline and sampling 10 s at 25 fps for every bone.

Prints figures; nothing is asserted (target: sampling under 20 ms). Uses the bundled avatar's
skeleton when it is there (its bone count is what rendering samples), else the synthetic test
skeleton.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _skeleton():
    cfg = ROOT / "models" / "anna" / "anna.cfg"
    if cfg.exists():
        from signtrans.character.cal3d import load_model

        return load_model(cfg).skeleton, "anna"
    sys.path.insert(0, str(ROOT / "tests"))
    from motion_support import synthetic_skeleton

    return synthetic_skeleton(), "synthetic"


def _plan(skeleton, seconds: float):
    """Signs of random finger, wrist and arm keyframes until the plan lasts ``seconds``."""
    from signtrans.character.anatomy import anatomical_rotation
    from signtrans.lexicon.keyframes import Clip, Keyframe
    from signtrans.lexicon.plan import PlanItem

    rng = np.random.default_rng(0)
    bones = [b for b in skeleton.names if b[0] in "PL" and b[1:] not in ("Vicko", "Oboci")]
    items, total, i = [], 0.8, 0
    while total < seconds:
        kfs = []
        for k in range(3):
            rot = {b: anatomical_rotation(b, *rng.uniform(-20, 60, 3))
                   for b in rng.choice(bones, 12, replace=False)}
            kfs.append(Keyframe(time=0.0 if k == 0 else 0.25, rotations=rot))
        items.append((PlanItem(f"S{i}", "sign", (i, i + 1), f"w{i}", f"w{i}", (f"S{i}",)),
                      [Clip(f"S{i}", tuple(kfs))]))
        total += 0.25 * 2 + 0.25 + 0.1
        i += 1
    return items


def _best(fn, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def main() -> None:
    from signtrans.motion import Timeline

    skeleton, which = _skeleton()
    items = _plan(skeleton, 10.0)
    Timeline.build(items, skeleton)  # warm: scipy import, caches
    build = _best(lambda: Timeline.build(items, skeleton), 3)
    tl = Timeline.build(items, skeleton)
    fps = 25
    n = tl.frame_count(fps)
    sample = _best(lambda: tl.sample(fps), 20)
    one = _best(lambda: tl.pose_at(tl.duration / 3), 200)
    # the same 10 s exactly, as the issue states it
    times = np.arange(251) / 25.0
    ten = _best(lambda: tl.poses_at(times), 20)
    print(f"motion: skeleton {which}, {len(skeleton)} bones; timeline {tl.duration:.2f} s, "
          f"{len(tl.times)} keys, {len(items)} signs")
    print(f"motion: build timeline          {build * 1e3:8.2f} ms")
    print(f"motion: sample 10 s at 25 fps   {ten * 1e3:8.2f} ms  (251 frames x {len(skeleton)} "
          f"bones; target < 20 ms)")
    print(f"motion: sample whole timeline   {sample * 1e3:8.2f} ms  ({n} frames)")
    print(f"motion: pose_at (one frame)     {one * 1e6:8.1f} µs")

    # hand placement by IK: the wrist alone, and the palm centre with a palm/finger direction
    from signtrans import rotation
    from signtrans.motion.ik import palm_centre, solve_arm

    if "PZapesti" in skeleton.names:
        rest = rotation.identity(len(skeleton))
        target = np.array([-0.1, -0.3, 1.2])
        wrist = _best(lambda: solve_arm(skeleton, rest, "P", target), 50)
        centre = palm_centre(skeleton, "P")
        palm = _best(lambda: solve_arm(skeleton, rest, "P", target, palm=np.array([0, -1.0, 0]),
                                       fingers=np.array([0, 0, 1.0]), hand_point=centre), 50)
        print(f"motion: IK, wrist at a point     {wrist * 1e3:8.2f} ms")
        print(f"motion: IK, palm centre + facing {palm * 1e3:8.2f} ms")


if __name__ == "__main__":
    main()
