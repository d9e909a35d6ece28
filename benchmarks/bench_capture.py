"""Round trip through the capture extra: one-handed letters that signtrans renders (``preview``
of ``lexicon/letters/X.xml``), read back by MediaPipe Holistic (``lexicon import-pose
VIDEO``), compared joint by joint with the original letter at its hold (the landmark-angle
formula on the avatar, both poses). Needs ``signtrans[capture]``.
``python3 benchmarks/bench_capture.py [LETTER…]``."""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LETTERS = "A B C D E F G H I K L M N O P Q R S T U V W X Y".split()  # static: J, Z move
SIZE = "640x480"


def main(letters: list[str]) -> int:
    sys.path.insert(0, str(ROOT))
    import numpy as np

    from signtrans.character.sites import load_sites
    from signtrans.importers.pose import (
        PoseImportError,
        Retargeter,
        _holistic,
        import_pose,
        landmark_angles,
    )
    from signtrans.lexicon import Lexicon

    try:
        _holistic()
    except PoseImportError as e:
        print(f"capture extra missing: {e}")
        return 0
    from signtrans.authoring import clip_pose as pose_of

    ret = Retargeter()
    lex = Lexicon.load(ROOT / "lexicon")
    sites = load_sites(ret.model)
    found = 0
    worst = []
    with tempfile.TemporaryDirectory() as tmp:
        for letter in letters:
            video = Path(tmp) / f"{letter}.mp4"
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-m", "signtrans", "preview",
                            str(ROOT / "lexicon" / "letters" / f"{letter}.xml"), "-o",
                            str(video), "--size", SIZE, "-q"], check=True, cwd=tmp)
            report = import_pose([video], [letter], None, retargeter=ret)
            if report.problems:
                print(f"{letter}: not found ({report.problems[0].message}), "
                      f"{time.perf_counter() - t0:.0f} s")
                continue
            res = report.results[letter]
            original = pose_of(lex.clip(letter), ret.skeleton, sites,
                               key=len(lex.clip(letter).keyframes) - 1)
            want = landmark_angles(ret.landmarks(original, "P"))
            got = landmark_angles(ret.landmarks(res.pose, "P"))
            diff = np.abs(want - got)
            found += 1
            worst.append(diff.max())
            print(f"{letter}: joints max {diff.max():.0f}°, mean {diff.mean():.1f}°, "
                  f"{int((diff <= 20).sum())}/15 within 20°, {time.perf_counter() - t0:.0f} s")
    print(f"found {found} of {len(letters)} letters; within 20° at every joint: "
          f"{sum(w <= 20 for w in worst)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or LETTERS))
