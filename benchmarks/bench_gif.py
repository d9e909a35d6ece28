"""GIF against mp4 (issue 16, item 3): the CPU time of

    signtrans "Jedu do Jihlavy" --size 640x360 -o out.gif     (and -o out.mp4)

each a fresh process, measured as the children's user + system time (steadier than the wall
clock on a shared machine), and the GIF's quality: PSNR of its decoded frames against the
mp4's source frames (the same render written as a lossless PNG sequence).

Target: the GIF costs at most 1.5× the CPU time of the mp4.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_cli import _children_cpu, _signtrans  # noqa: E402

TEXT = "Jedu do Jihlavy"
SIZE = "640x360"


def _cpu_of(target: Path, runs: int = 2) -> float:
    """The smallest CPU time of ``runs`` runs writing ``target``."""
    best = float("inf")
    for _ in range(runs):
        c0 = _children_cpu()
        subprocess.run(_signtrans() + ["-q", TEXT, "--size", SIZE, "-o", str(target)],
                       check=True, stdout=subprocess.DEVNULL)
        best = min(best, _children_cpu() - c0)
    return best


def _psnr(gif: Path, pngs: Path) -> float:
    import av
    import OpenImageIO as oiio

    with av.open(str(gif)) as c:
        got = np.stack([f.to_ndarray(format="rgb24") for f in c.decode(video=0)])
    ref = []
    for p in sorted(pngs.glob("*.png")):
        inp = oiio.ImageInput.open(str(p))
        ref.append(inp.read_image("uint8")[..., :3])
        inp.close()
    ref = np.stack(ref)
    n = min(len(got), len(ref))
    mse = np.mean((got[:n].astype(np.float64) - ref[:n]) ** 2)
    return float(10 * np.log10(255.0**2 / max(mse, 1e-12)))


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        mp4 = _cpu_of(d / "out.mp4")
        gif = _cpu_of(d / "out.gif")
        subprocess.run(_signtrans() + ["-q", TEXT, "--size", SIZE, "-o", str(d / "png") + "/"],
                       check=True, stdout=subprocess.DEVNULL)
        psnr = _psnr(d / "out.gif", d / "png")
        size = (d / "out.gif").stat().st_size
    print(f"mp4 {SIZE}: {mp4:.2f} s CPU")
    print(f"gif {SIZE}: {gif:.2f} s CPU, {gif / mp4:.2f}× the mp4 (target ≤ 1.5×), "
          f"{size / 1e6:.2f} MB, PSNR {psnr:.1f} dB against the rendered frames")


if __name__ == "__main__":
    main()
