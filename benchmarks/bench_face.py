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
    from signtrans.character.kinematics import pose_transforms
    from signtrans.output import open_sink

    times = face.frame_times(settings.fps)
    # The two timelines are rendered frame by frame in turn, so that the load of a shared
    # machine, which drifts over seconds, falls on both alike.
    spent = {"with face": 0.0, "manual only": 0.0}
    frames = {"with face": [], "manual only": []}
    renderer.render(pose_transforms(skeleton, manual.pose_at(0.0)))  # GL warm
    for start in range(0, len(times), 32):
        chunk = times[start:start + 32]
        for i in range(len(chunk)):
            for name, tl in (("with face", face), ("manual only", manual)):
                t0 = time.perf_counter()
                frame = renderer.render(pose_transforms(skeleton, tl.pose_at(chunk[i])))
                spent[name] += time.perf_counter() - t0
                if len(frames[name]) < 100:
                    frames[name].append(frame)
    print(f"720p, {len(times)} frames ({face.duration:.2f} s of signing)")
    a, b = spent["with face"], spent["manual only"]
    print(f"  render (poses + frames)  with face {a:6.2f} s, manual only {b:6.2f} s, "
          f"ratio {a / b:5.3f}  (target < 1.10)")
    # Encoding: the first 100 frames of each, H.264 as the default mp4, in turn, 3 times.
    enc = {"with face": [], "manual only": []}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(3):
            for name in enc:
                t0 = time.perf_counter()
                with open_sink(Path(tmp) / "out.mp4", fps=settings.fps, width=1280,
                               height=720) as sink:
                    for frame in frames[name]:
                        sink.write(frame)
                enc[name].append(time.perf_counter() - t0)
    a, b = min(enc["with face"]), min(enc["manual only"])
    print(f"  encode 100 frames        with face {a:6.2f} s, manual only {b:6.2f} s, "
          f"ratio {a / b:5.3f}")
    frame_times = face.frame_times(25.0)
    t0 = time.perf_counter()
    for _ in range(5):
        face.nonmanual.apply(face.spline.evaluate(frame_times), frame_times)
    per_frame = (time.perf_counter() - t0) / 5 / len(frame_times)
    print(f"  the track alone: {per_frame * 1e6:.0f} µs per frame")


if __name__ == "__main__":
    main()
