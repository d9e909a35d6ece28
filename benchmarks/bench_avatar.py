"""Avatar figures: generator time, file sizes, load time, mesh budget, CPU skinning per frame.

Targets (issue 3): ≤ 60 000 triangles; a generator fast enough for the determinism test
(a few seconds); files of a few MB.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path


def _best(fn, repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    import numpy as np

    from signtrans.character.anatomy import anatomical_rotation
    from signtrans.character.avatar import build_model, generate
    from signtrans.character.cal3d import load_model
    from signtrans.character.kinematics import pose_transforms
    from signtrans.character.skinning import skin_model
    from signtrans.paths import default_model_cfg

    t_build = _best(build_model, 2)
    with tempfile.TemporaryDirectory() as tmp:
        t_gen = _best(lambda: generate(tmp), 2)
    folder = default_model_cfg().parent
    sizes = {p.name: p.stat().st_size for p in folder.iterdir()}
    t_load = _best(lambda: load_model(default_model_cfg()), 3)
    import os

    os.environ["SIGNTRANS_NO_CACHE"] = "1"  # the XML parse itself, without the parse cache
    try:
        t_parse = _best(lambda: load_model(default_model_cfg()), 2)
    finally:
        del os.environ["SIGNTRANS_NO_CACHE"]
    model = load_model(default_model_cfg())
    subs = model.meshes[0].submeshes
    tris = sum(len(s.faces) for s in subs)
    verts = sum(len(s.positions) for s in subs)
    fingers = ("UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")
    pose = {f"P{f}{j}": anatomical_rotation(f"P{f}{j}", flex=60) for f in fingers for j in "ABC"}
    pose["PPredlokti"] = anatomical_rotation("PPredlokti", flex=100)
    transforms = pose_transforms(model.skeleton, pose)
    t_skin = _best(lambda: skin_model(model, transforms), 5)
    t_pose = _best(lambda: pose_transforms(model.skeleton, {k: np.broadcast_to(v, (25, 4))
                                                            for k, v in pose.items()}), 5)
    print(f"bones                         {len(model.skeleton)}")
    print(f"vertices / triangles          {verts} / {tris}   (budget 60000 triangles)")
    print(f"build_model (in memory)       {t_build:.2f} s")
    print(f"generate (write all files)    {t_gen:.2f} s")
    print(f"files                         {sum(sizes.values()) / 1e6:.2f} MB in {len(sizes)} "
          f"(mesh {sizes['anna.xmf'] / 1e6:.2f} MB)")
    print(f"load_model(anna.cfg)          {t_load * 1000:.0f} ms cached, "
          f"{t_parse * 1000:.0f} ms parsing the XML")
    print(f"CPU skinning, one frame       {t_skin * 1000:.1f} ms")
    print(f"pose_transforms, 25 frames    {t_pose * 1000:.1f} ms")
    print(f"({Path(folder)})")


if __name__ == "__main__":
    main()
