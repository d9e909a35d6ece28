"""Round trip through the capture extra: one-handed letters that signtrans renders (``preview``
of ``lexicon/letters/X.xml``), read back by MediaPipe Holistic (``lexicon import-pose
VIDEO``), compared joint by joint with the original letter at its hold (the landmark-angle
formula on the avatar, both poses). Needs ``signtrans[capture]``.

Where the error comes from, per letter, at the frames of the hold: ``tracker`` is how far
MediaPipe's image positions of the 21 landmarks are from the avatar's joints projected by
the render's camera (mean and largest, pixels; ``palm`` the wrist to middle knuckle in the
picture), and ``exact`` what the importer's finger fit gives from those projected joints
themselves (the camera's depth) instead of the tracker's: the fit's own error.
``python3 benchmarks/bench_capture.py [--size WxH] [LETTER…]``."""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LETTERS = "A B C D E F G H I K L M N O P Q R S T U V W X Y".split()  # static: J, Z move
SIZE = "640x480"


def main(letters: list[str], size: str = SIZE) -> int:
    sys.path.insert(0, str(ROOT))
    import numpy as np

    from signtrans.authoring import _timeline_of, clip_pose
    from signtrans.character.sites import load_sites
    from signtrans.importers.pose import (
        _TO_AVATAR,
        PoseImportError,
        Retargeter,
        _holistic,
        landmark_angles,
        read_video,
        retarget_clip,
    )
    from signtrans.lexicon import Lexicon
    from signtrans.render.camera import Camera

    try:
        _holistic()
    except PoseImportError as e:
        print(f"capture extra missing: {e}")
        return 0
    ret = Retargeter()
    lex = Lexicon.load(ROOT / "lexicon")
    sites = load_sites(ret.model)
    width, height = (int(v) for v in size.split("x"))
    # the front preset at its fixed distance: a webcam's picture (preview's default camera is
    # fitted to each clip, so it is passed as --distance to preview below)
    camera = Camera.preset("front", ret.model, aspect=width / height)
    distance = float(np.linalg.norm(camera.target - camera.eye))

    def angles_of(shape):
        pose = ret.rest.copy()
        for name, q in shape.items():
            pose[ret.skeleton.index(name)] = q
        return landmark_angles(ret.landmarks(pose, "P"))

    found = 0
    worst, means = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for letter in letters:
            video = Path(tmp) / f"{letter}.mp4"
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-m", "signtrans", "preview",
                            str(ROOT / "lexicon" / "letters" / f"{letter}.xml"), "-o",
                            str(video), "--size", size, "--distance", f"{distance:.6f}", "-q"],
                           check=True, cwd=tmp)
            rec = read_video(video)
            try:
                _, res = retarget_clip(rec, ret, letter, {})
            except PoseImportError as e:
                print(f"{letter}: not found ({e}), {time.perf_counter() - t0:.0f} s")
                continue
            clip = lex.clip(letter)  # resolved: the handshapes are finger rotations
            original = clip_pose(clip, ret.skeleton, sites, key=len(clip.keyframes) - 1)
            want = landmark_angles(ret.landmarks(original, "P"))
            got = landmark_angles(ret.landmarks(res.pose, "P"))
            diff = np.abs(want - got)
            found += 1
            worst.append(diff.max())
            means.append(diff.mean())
            # the tracker against the truth, and the fit from the truth, over the hold
            timeline = _timeline_of(clip, ret.skeleton, sites)
            frames = [f for f in range(res.hold[0], res.hold[1] + 1)
                      if np.isfinite(rec.hands["P"][f]).all()]
            poses = timeline.poses_at(timeline.frame_times(rec.fps)[frames])
            px_err, exact, palm = [], [], []
            for f, pose in zip(frames, poses, strict=True):
                true = ret.landmarks(pose, "P")
                px, depth = camera.project(true, width, height)
                seen = (rec.hands["P"][f] @ _TO_AVATAR)[:, :2]  # back to image pixels
                px_err.append(np.linalg.norm(seen - px, axis=-1))
                per_m = np.linalg.norm(px[0] - px[9]) / np.linalg.norm(true[0] - true[9])
                palm.append(np.linalg.norm(px[0] - px[9]))
                image = np.concatenate([px, ((depth - depth[0]) * per_m)[:, None]], axis=1)
                exact.append(np.abs(angles_of(ret.hand_rotations(image @ _TO_AVATAR.T, "P"))
                                    - want))
            px_err, exact = np.mean(px_err, axis=0), np.mean(exact, axis=0)
            print(f"{letter}: joints max {diff.max():.0f}°, mean {diff.mean():.1f}°, "
                  f"{int((diff <= 20).sum())}/15 within 20°; tracker {px_err.mean():.1f} / "
                  f"{px_err.max():.0f} px (palm {np.mean(palm):.0f} px); exact: max "
                  f"{exact.max():.0f}°, mean {exact.mean():.1f}°; "
                  f"{time.perf_counter() - t0:.0f} s")
    print(f"found {found} of {len(letters)} letters; mean {np.mean(means):.1f}°; within 20° "
          f"at every joint: {sum(w <= 20 for w in worst)}")
    return 0


if __name__ == "__main__":
    args = sys.argv[1:]
    size = SIZE
    if args[:1] == ["--size"]:
        size, args = args[1], args[2:]
    sys.exit(main(args or LETTERS, size))
