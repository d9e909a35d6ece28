"""The cost of the non-manual channels (face, head, body): render and encode time of a 720p
video with them and without them (the same manual timeline), and the track's own sampling.

Target (issue 14): under 10 % more render and encode time.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

TEXT = "Dobrý den, jmenuji se Kateřina."


def main() -> None:
    from signtrans.pipeline import Pipeline, RenderSettings

    pipe = Pipeline()
    items = pipe.plan(TEXT)
    face = pipe.timeline(items)
    manual = pipe.timeline(items)
    manual.nonmanual = None  # the manual channel alone
    settings = RenderSettings(width=1280, height=720)
    renderer = pipe.renderer(settings)
    skeleton = pipe.model.skeleton

    def render_only(tl):
        from signtrans.character.kinematics import pose_transforms

        times = tl.frame_times(settings.fps)
        for start in range(0, len(times), 64):
            for _ in renderer.render_many(pose_transforms(skeleton, tl.poses_at(
                    times[start:start + 64]))):
                pass
        return len(times)

    runs = {("render", "with face"): [], ("render", "manual only"): [],
            ("render + encode", "with face"): [], ("render + encode", "manual only"): []}
    with tempfile.TemporaryDirectory() as tmp:
        pipe.render_timeline(manual, Path(tmp) / "warm.mp4", settings)  # GL and encoder warm
        for _ in range(3):  # alternate, so that drift in the machine's load hits both
            for name, tl in (("with face", face), ("manual only", manual)):
                t0 = time.perf_counter()
                frames = render_only(tl)
                runs[("render", name)].append(time.perf_counter() - t0)
                t0 = time.perf_counter()
                pipe.render_timeline(tl, Path(tmp) / "out.mp4", settings)
                runs[("render + encode", name)].append(time.perf_counter() - t0)
    print(f"720p, {frames} frames ({face.duration:.2f} s of signing), best of 3")
    for what in ("render", "render + encode"):
        a, b = min(runs[(what, "with face")]), min(runs[(what, "manual only")])
        print(f"  {what:16s} with face {a:6.2f} s, manual only {b:6.2f} s, ratio {a / b:5.3f}"
              "  (target < 1.10)")
    frame_times = face.frame_times(25.0)
    t0 = time.perf_counter()
    for _ in range(5):
        face.nonmanual.apply(face.spline.evaluate(frame_times), frame_times)
    per_frame = (time.perf_counter() - t0) / 5 / len(frame_times)
    print(f"  the track alone: {per_frame * 1e6:.0f} µs per frame")


if __name__ == "__main__":
    main()
