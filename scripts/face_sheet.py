"""Write docs/images/face-visemes.png and face-question-negation.png: close-ups of the
avatar's mouth in each viseme class, and of its face over a question and a negation.

    python scripts/face_sheet.py [OUT_DIR]
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np


def _font():
    from PIL import ImageFont

    # a font with the Czech letters (PIL's bitmap default has none)
    for path in ("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "DejaVuSans.ttf"):
        try:
            return ImageFont.truetype(path, 15)
        except OSError:
            continue
    return ImageFont.load_default(size=15)


def _label(image, text):
    from PIL import ImageDraw

    ImageDraw.Draw(image).text((8, 6), text, fill=(20, 20, 20), font=_font())
    return image


def main(out: str = "docs/images") -> None:
    from PIL import Image

    from signtrans.character.kinematics import pose_transforms
    from signtrans.motion.nonmanual import VISEME_SHAPES, viseme_pose
    from signtrans.pipeline import Pipeline, RenderSettings

    pipe = Pipeline()
    skeleton = pipe.model.skeleton
    renderer = pipe.renderer(RenderSettings(width=1280, height=720, framing="face"))

    def shot(pose, box):
        frame = np.asarray(renderer.render(pose_transforms(skeleton, pose)))[..., :3]
        return Image.fromarray(frame).crop(box)

    mouth_box = (490, 330, 790, 560)
    tiles = [_label(shot(viseme_pose(skeleton, None), mouth_box), "rest")]
    examples = {"closed": "p b m", "labiodental": "f v", "open": "a", "spread": "e i y",
                "rounded": "o", "protruded": "u ů", "postalveolar": "š ž č ř",
                "neutral": "t d k s …"}
    for v in VISEME_SHAPES:
        tiles.append(_label(shot(viseme_pose(skeleton, v), mouth_box), f"{v}: {examples[v]}"))
    w, h = tiles[0].size
    sheet = Image.new("RGB", (3 * w, 3 * h), "white")
    for i, tile in enumerate(tiles):
        sheet.paste(tile, ((i % 3) * w, (i // 3) * h))
    Path(out).mkdir(parents=True, exist_ok=True)
    sheet.save(Path(out) / "face-visemes.png", optimize=True)

    text = "Kde bydlíš? Máš psa? Ne."
    timeline = pipe.timeline(pipe.plan(text))
    spans = {s.text: s for s in timeline.nonmanual.spans}
    face_box = (470, 40, 810, 480)
    shots = [("neutral", timeline.duration - 0.1)]
    for mark in ("wh-question", "yn-question"):
        s = spans[mark]
        shots.append((mark, 0.5 * (s.start + s.end)))
    neg = spans["negation"]
    turn = timeline.nonmanual.angles(np.linspace(neg.start, neg.end, 200))[
        :, timeline.nonmanual.names.index("Hlava"), 2]
    ts = np.linspace(neg.start, neg.end, 200)
    shots += [("negation: shake right", float(ts[np.argmin(turn)])),
              ("negation: shake left", float(ts[np.argmax(turn)]))]
    tiles = [_label(shot(timeline.pose_at(t), face_box), f"{name} ({t:.2f} s)")
             for name, t in shots]
    w, h = tiles[0].size
    sheet = Image.new("RGB", (len(tiles) * w, h), "white")
    for i, tile in enumerate(tiles):
        sheet.paste(tile, (i * w, 0))
    sheet.save(Path(out) / "face-question-negation.png", optimize=True)
    pipe.close()


if __name__ == "__main__":
    main(*sys.argv[1:])
