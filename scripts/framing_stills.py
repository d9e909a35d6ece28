"""Before-and-after stills for the docs (issue 15): HLAVA, Ř and the rise into the first sign.

``python scripts/framing_stills.py BEFORE_TREE [OUT_DIR]`` renders each still twice with the
command line a user runs (``signtrans TEXT --still T -o X.png --size 640x360``): once with
the code and avatar of ``BEFORE_TREE`` (an export of an older commit: ``git archive REV |
tar -x -C DIR``) and once with this tree's, at the same moment of the same sign in each (the
middle of the sign's clip cue, which the tempo change moved). The PNGs are reduced to 256
colours to keep the docs small. Needs the renderer (EGL) and Pillow.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: name → (text, clip of the sign shown, where in that clip: 0 its start, 1 its end).
STILLS = {
    "hlava": ("Jedu do Jihlavy.", "HLAVA", 0.5),
    "r": ("Dobrý den, jmenuji se Kateřina.", "Ř", 0.5),
    # the rise from the starting pose into the first sign, a third of the way
    "rise": ("Dobrý den, jmenuji se Kateřina.", None, 0.35),
}

_CUES = """
import json, sys
from signtrans.pipeline import Pipeline
p = Pipeline()
tl = p.timeline(p.plan(sys.argv[1]))
print(json.dumps([[c.text, c.start, c.end] for c in tl.clip_cues]))
"""


def _env(tree: Path) -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(tree)
    return env


def _moment(tree: Path, text: str, clip: str | None, where: float) -> float:
    # run in the tree: ``python -c`` puts the working directory before PYTHONPATH
    out = subprocess.run([sys.executable, "-c", _CUES, text], env=_env(tree), cwd=tree,
                         check=True, capture_output=True, text=True).stdout
    cues = json.loads(out)
    if clip is None:  # from the start of the signing to its first sign's cue's end
        return where * cues[0][2]
    start, end = next((s, e) for c, s, e in cues if c == clip)
    return start + where * (end - start)


def _still(tree: Path, text: str, t: float, path: Path) -> None:
    subprocess.run(["signtrans", text, "--still", f"{t:.3f}", "-o", str(path.resolve()),
                    "--size", "640x360"], env=_env(tree), cwd=tree, check=True)
    from PIL import Image

    with Image.open(path) as im:
        small = im.convert("RGB").quantize(256, method=Image.Quantize.MEDIANCUT, dither=0)
    small.save(path, optimize=True)


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    before = Path(argv[0]).resolve()
    out = Path(argv[1]) if len(argv) > 1 else ROOT / "docs" / "images"
    out.mkdir(parents=True, exist_ok=True)
    for name, (text, clip, where) in STILLS.items():
        for label, tree in (("before", before), ("after", ROOT)):
            t = _moment(tree, text, clip, where)
            _still(tree, text, t, out / f"framing-{name}-{label}.png")
            print(f"{name} {label}: {text!r} at {t:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
