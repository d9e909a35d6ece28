"""Framing benchmark (issue 15, item 6): what the default camera shows of each signing.

For the three sentences of the issue, "Ahoj" (whose fingertips left the top of the frame in
17 of 53 frames before) and 50 PUD sentences (``--pud N``), with the default camera at 16:9
(1280×720; ``Pipeline.camera``: fitted to each timeline's reach): every hand vertex of every
frame at 25 fps is CPU-skinned and projected. Prints per sentence the frames with a hand
vertex outside the picture (bar: none), the nearest a hand vertex comes to an edge, the
largest fraction of the picture's width and height the figure covers, and the CPU time of
the fit (``time.process_time``: wall time means little on the shared cores); ``--generic``
measures the framing for any signing (``Camera.preset`` without a reach: the framing before
this one) beside it. Nothing is asserted; ``tests/test_camera_framing.py`` holds the bar.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pud", type=int, default=50, help="PUD sentences (default 50)")
    parser.add_argument("--generic", action="store_true",
                        help="also measure the camera framed for any signing")
    parser.add_argument("--size", default="1280x720", help="picture size (default 1280x720)")
    args = parser.parse_args(argv if argv is not None else [])
    sys.path.insert(0, str(ROOT / "tests"))
    from framing_support import SENTENCES, framing, pud_sentences

    from signtrans.pipeline import Pipeline, RenderSettings, parse_size

    w, h = parse_size(args.size)
    settings = RenderSettings(width=w, height=h)
    pipe = Pipeline()
    rows = []
    texts = [(t, "issue") for t in SENTENCES] + [(t, "pud") for t in pud_sentences(args.pud)]
    print(f"{w}x{h}, default camera (front, signing framing), hands at 25 fps")
    for text, group in texts:
        tl = pipe.timeline(pipe.plan(text))
        t0 = time.process_time()
        cam = pipe.camera(settings, tl)
        fit_s = time.process_time() - t0
        f = framing(tl, pipe.model, cam, w, h, fill_fps=5.0 if group == "issue" else 1.0)
        rows.append((group, f))
        line = (f"{text[:40]:40s} frames out {f.out:3d}/{f.frames:4d}  nearest edge "
                f"{f.clearance:6.1f} px  fills {100 * f.fill_width:4.1f} % of the width, "
                f"{100 * f.fill_height:4.1f} % of the height  fit {1000 * fit_s:5.0f} ms CPU "
                f"({1000 * fit_s / f.frames:.1f} ms/frame)")
        if args.generic:
            g = framing(tl, pipe.model, pipe.camera(settings), w, h,
                        fill_fps=5.0 if group == "issue" else 1.0)
            line += (f"  | generic: out {g.out}, fills {100 * g.fill_width:4.1f} % / "
                     f"{100 * g.fill_height:4.1f} %")
        if group == "issue" or f.out:
            print(line, flush=True)
    pud = [f for g, f in rows if g == "pud"]
    if pud:
        print(f"{len(pud)} PUD sentences: frames with a hand vertex out "
              f"{sum(f.out for f in pud)}/{sum(f.frames for f in pud)} (bar: 0); nearest edge "
              f"{min(f.clearance for f in pud):.1f} px; figure fills "
              f"{100 * min(f.fill_width for f in pud):.0f}-{100 * max(f.fill_width for f in pud):.0f} % "
              f"of the width, {100 * min(f.fill_height for f in pud):.0f}-"
              f"{100 * max(f.fill_height for f in pud):.0f} % of the height")


if __name__ == "__main__":
    main(sys.argv[1:])
