"""Review pictures of the bundled avatar: ``python -m signtrans.character.avatar.review``.

Renders ``docs/images/avatar-*.png`` with the project's renderer: the whole signing frame
from the front, three-quarter and side; the face; close-ups of the right hand open, in a
fist, pointing with the index, in a C and with the fingers spread; and the four contrasting
handshapes at the default 1280×720 waist-up framing, where they must read.

This is a development tool (it needs a GL context); the library never imports it.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from ..anatomy import anatomical_rotation as ar

__all__ = ["HANDSHAPES", "ARM_UP", "CUFF_POSES", "handshape_pose", "render_cuff", "render_review"]

FOUR = ("UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")

#: Right-hand shapes as (bone suffix → (flex, spread, twist) degrees).
HANDSHAPES: dict[str, dict[str, tuple[float, float, float]]] = {
    "open": {**{f"{f}A": (4, s, 0) for f, s in zip(FOUR, (3, 0, 2, 4), strict=True)},
             "PalecA": (0, 5, 0)},
    "fist": {**{f"{f}{j}": (a, 0, 0) for f in FOUR for j, a in zip("ABC", (90, 100, 65),
                                                                   strict=True)},
             "PalecA": (50, 30, 35), "PalecB": (35, 0, 0), "PalecC": (20, 0, 0)},
    "pointing": {**{f"{f}{j}": (a, 0, 0) for f in FOUR[1:] for j, a in zip("ABC", (90, 100, 65),
                                                                           strict=True)},
                 "UKazovacekA": (0, 0, 0),
                 "PalecA": (32, 22, 25), "PalecB": (35, 0, 0), "PalecC": (25, 0, 0)},
    "C": {**{f"{f}{j}": (a, 0, 0) for f in FOUR for j, a in zip("ABC", (40, 45, 25),
                                                                strict=True)},
          "PalecA": (-5, 40, 15), "PalecB": (10, 0, 0), "PalecC": (15, 0, 0)},
    "spread": {**{f"{f}A": (0, s, 0) for f, s in zip(FOUR, (16, 5, 12, 22), strict=True)},
               "PalecA": (-8, 8, 0), "PalecB": (-5, 0, 0)},
}

#: The right arm raised so that the hand stands in front of the chest, palm to the viewer.
ARM_UP = {"PPaze": (35, 18, 0), "PPredlokti": (110, 0, 75), "PZapesti": (5, 0, 0)}
#: The C is read from the side (its opening toward the viewer's side): palm toward the midline.
ARM_SIDE = {"PPaze": (35, 18, 0), "PPredlokti": (110, 0, -5), "PZapesti": (5, 0, 0)}


def handshape_pose(shape: str, side: str = "P", arm: dict | None = None) -> dict:
    """Keyframe rotations (bone → ``w x y z``) of ``shape`` on ``side``, with the arm raised."""
    if arm is None:
        arm = ARM_SIDE if shape == "C" else ARM_UP
    pose = {}
    for bone, angles in {**arm, **HANDSHAPES[shape]}.items():
        name = side + bone[1:] if bone.startswith("P") and bone[1].isupper() else side + bone
        pose[name] = ar(name, *angles)
    return pose


def _write_png(path: Path, image: np.ndarray) -> None:
    # The still writer: atomic, and a full disk is an error rather than an empty picture.
    from ...output import write_still

    write_still(np.ascontiguousarray(image), path)


def render_review(out_dir: str | Path = "docs/images") -> list[Path]:
    """Render every review picture into ``out_dir``; returns the paths written."""
    from ... import rotation
    from ...errors import RenderError
    from ...paths import default_model_cfg
    from ...render.camera import Camera
    from ...render.renderer import Renderer
    from ..cal3d import load_model
    from ..kinematics import absolute_transforms, joint_positions, local_rotations, pose_transforms

    model = load_model(default_model_cfg())
    sk = model.skeleton
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []

    def save(name: str, image: np.ndarray) -> None:
        if float(np.std(image)) < 1.0:
            # a blank picture means the renderer drew nothing: never overwrite good pictures
            raise RenderError(f"the renderer drew an empty picture for {name!r}")
        path = out / f"avatar-{name}.png"
        _write_png(path, image)
        written.append(path)

    rest = pose_transforms(sk, {})
    w, h = 1280, 720
    for name, preset in (("front", "front"), ("three-quarter", "three-quarter-right"),
                         ("side", "side")):
        with Renderer(model, w, h, camera=Camera.preset(preset, model, aspect=w / h)) as r:
            save(name, r.render(rest))
    with Renderer(model, 800, 600,
                  camera=Camera.preset("front", model, framing="face", aspect=4 / 3)) as r:
        save("face", r.render(rest))

    index = {n: i for i, n in enumerate(sk.names)}
    for shape in HANDSHAPES:
        pose = handshape_pose(shape)
        j = joint_positions(sk, pose)
        centre = 0.5 * (j[index["PZapesti"]] + j[index["PProstrednicekA"]])
        az, el = -12.0, 5.0
        if shape == "C":
            # a C is read along the flexion axis, from the thumb's side
            _, q, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, pose))
            x = rotation.rotate(q[index["PZapesti"]], np.array([1.0, 0.0, 0.0]))
            az = float(np.degrees(np.arctan2(x[0], -x[1])))
            el = float(np.clip(np.degrees(np.arcsin(x[2])), -60.0, 60.0))
        cam = Camera.orbit(centre + np.array([0.0, 0.0, 0.02]), 0.42, az, el, fov=30.0)
        with Renderer(model, 640, 480, camera=cam) as r:
            save(f"hand-{shape}", r.render(pose_transforms(sk, pose)))

    # the bar: the four contrasting shapes at the default framing, both hands
    sheet = []
    cam = Camera.preset("front", model, aspect=w / h)
    with Renderer(model, w, h, camera=cam) as r:
        for shape in ("fist", "pointing", "spread", "C"):
            pose = {**handshape_pose(shape, "P"), **handshape_pose(shape, "L")}
            sheet.append(r.render(pose_transforms(sk, pose)))
    top = np.concatenate(sheet[:2], axis=1)
    bottom = np.concatenate(sheet[2:], axis=1)
    # four full 1280×720 frames side by side: each keeps the resolution the bar names
    save("handshapes-1280x720", np.ascontiguousarray(np.concatenate([top, bottom], axis=0)))
    return written


#: The wrist cases of docs/images/cuff-*.png: the sentence frame where the issue saw the
#: sleeve poke through the flexed hand, and the wrist at its limits (elbow bent 90°).
CUFF_SENTENCE = ("Jmenuji se Kateřina Dvořáková.", 4.5)
CUFF_POSES = {
    "flexed 75°, radial 20°": {"PPredlokti": (90, 0, 0), "PZapesti": (75, 20, 0)},
    "flexed 75°, pronated 80°": {"PPredlokti": (90, 0, 0), "PZapesti": (75, 0, -80)},
    "extended 75°, ulnar 30°": {"PPredlokti": (90, 0, 0), "PZapesti": (-75, -30, 0)},
}


def render_cuff(out_path: str | Path, model_cfg: str | Path | None = None) -> Path:
    """One picture of the right wrist close up in the :data:`CUFF_POSES` and at the
    :data:`CUFF_SENTENCE` frame, side by side, seen from the back of the hand and the thumb's
    side; ``model_cfg`` another avatar's files (the previous commit's, for a "before")."""
    from ... import rotation
    from ...errors import RenderError
    from ...pipeline import Pipeline
    from ...render.camera import Camera
    from ...render.renderer import Renderer
    from ..kinematics import absolute_transforms, local_rotations, pose_transforms

    pipeline = Pipeline(model_cfg=model_cfg)
    model = pipeline.model
    sk = model.skeleton
    text, t = CUFF_SENTENCE
    poses = [pipeline.timeline(pipeline.plan(text)).pose_at(t)]
    for angles in CUFF_POSES.values():
        poses.append({b: ar(b, *a) for b, a in angles.items()})
    wrist = sk.index("PZapesti")
    panels = []
    with Renderer(model, 480, 400) as r:
        for pose in poses:
            _, q, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, pose))
            j, _, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, pose))
            hand = rotation.rotate(q[wrist], np.eye(3))  # rows: the hand's X, Y, Z in world
            # from the back of the hand (−Z), a little from the thumb's side (+X) and up
            v = -hand[2] + 0.5 * hand[0] + np.array([0.0, -0.3, 0.3])
            v /= np.linalg.norm(v)
            az = float(np.degrees(np.arctan2(v[0], -v[1])))
            el = float(np.clip(np.degrees(np.arcsin(v[2])), -80.0, 80.0))
            r.camera = Camera.orbit(j[wrist] + 0.03 * hand[1], 0.30, az, el, fov=30.0)
            image = r.render(pose_transforms(sk, pose))
            if float(np.std(image)) < 1.0:
                raise RenderError("the renderer drew an empty picture of the cuff")
            panels.append(image)
    path = Path(out_path)
    _write_png(path, np.ascontiguousarray(np.concatenate(panels, axis=1)))
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m signtrans.character.avatar.review",
                                     description="Render the avatar's review pictures.")
    parser.add_argument("--out", default="docs/images", help="folder (default: docs/images)")
    parser.add_argument("--cuff", metavar="PNG",
                        help="render only the wrist close-ups (docs/images/cuff-after.png)")
    parser.add_argument("--model", help="the avatar's .cfg for --cuff (default: the bundled)")
    args = parser.parse_args(argv)
    from ...errors import SigntransError

    try:
        if args.cuff:
            render_cuff(args.cuff, args.model)
        else:
            render_review(args.out)
            render_cuff(Path(args.out) / "cuff-after.png")
    except (SigntransError, OSError) as e:
        sys.stderr.write(f"Error: {e}\n")
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
