"""Cal3D files, kinematics and CPU skinning: speed and memory figures (never asserted in tests).

    python3 benchmarks/bench_cal3d.py

Uses the bundled avatar (models/anna) when it is there, and the test character otherwise.
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from signtrans import rotation  # noqa: E402
from signtrans.character import cal3d, kinematics, skinning  # noqa: E402
from signtrans.errors import SigntransError  # noqa: E402


def best(fn, repeat: int = 5) -> float:
    """Median seconds of ``fn()`` over ``repeat`` runs."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def refusal(fn) -> tuple[float, float, str]:
    """(seconds, peak MB, message) of a read that must be refused."""
    tracemalloc.start()
    t0 = time.perf_counter()
    try:
        fn()
        msg = "NOT REFUSED"
    except SigntransError as e:
        msg = str(e)
    dt = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1] / 1e6
    tracemalloc.stop()
    return dt, peak, msg


def main() -> None:
    cfg = ROOT / "models" / "anna" / "anna.cfg"
    if not cfg.exists():
        cfg = ROOT / "tests" / "data" / "cal3d" / "chain.cfg"
    model = cal3d.load_model(cfg)
    sk = model.skeleton
    n_vert = sum(len(s.positions) for m in model.meshes for s in m.submeshes)
    mesh_file = cal3d.read_cfg(cfg).meshes[0]
    print(f"model {cfg.relative_to(ROOT)}: {len(sk)} bones, {n_vert} vertices, "
          f"mesh file {mesh_file.stat().st_size / 1e6:.1f} MB")

    print("\n-- files")
    print(f"load_model (XML, whole cfg):        {best(lambda: cal3d.load_model(cfg), 3):8.3f} s")
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        mesh = model.meshes[0]
        print(f"write mesh XML:                     "
              f"{best(lambda: cal3d.write_mesh(mesh, d / 'm.xmf'), 3):8.3f} s")
        print(f"write mesh binary:                  "
              f"{best(lambda: cal3d.write_mesh(mesh, d / 'm.cmf'), 3):8.3f} s")
        print(f"read mesh XML:                      "
              f"{best(lambda: cal3d.read_mesh(d / 'm.xmf'), 3):8.3f} s")
        print(f"read mesh binary:                   "
              f"{best(lambda: cal3d.read_mesh(d / 'm.cmf'), 3):8.3f} s")
        cal3d.write_skeleton(sk, d / "s.xsf")
        print(f"read skeleton XML:                  "
              f"{best(lambda: cal3d.read_skeleton(d / 's.xsf')) * 1e3:8.2f} ms")

        print("\n-- hostile input (seconds, peak traced MB)")
        xxe = d / "xxe.xsf"
        xxe.write_bytes(b'<!DOCTYPE S [<!ENTITY e SYSTEM "file:///etc/passwd">]><SKELETON>&e;'
                        b"</SKELETON>")
        laughs = d / "laughs.xsf"
        ref = "&l{};"
        ents = "".join(f'<!ENTITY l{i} "{ref.format(i - 1) * 10}">' for i in range(1, 10))
        laughs.write_text(f'<!DOCTYPE l [<!ENTITY l0 "lol">{ents}]><SKELETON>&l9;</SKELETON>')
        big = d / "big.xmf"
        with open(big, "wb") as f:
            f.truncate(100 * 1024 * 1024)
        trunc = d / "trunc.xmf"
        data = mesh_file.read_bytes()
        trunc.write_bytes(data[: len(data) // 2])
        big_bin = d / "big.cmf"
        with open(big_bin, "wb") as f:
            f.truncate(100 * 1024 * 1024)
        for label, fn in (("external entity", lambda: cal3d.read_skeleton(xxe)),
                          ("billion laughs", lambda: cal3d.read_skeleton(laughs)),
                          ("100 MB XML file", lambda: cal3d.read_mesh(big)),
                          ("100 MB binary file", lambda: cal3d.read_mesh(big_bin)),
                          ("half of the avatar mesh", lambda: cal3d.read_mesh(trunc))):
            dt, peak, msg = refusal(fn)
            print(f"{label + ':':36s}{dt:8.3f} s {peak:8.1f} MB  {msg[-70:]}")

    print("\n-- kinematics")
    rng = np.random.default_rng(0)
    from scipy.spatial.transform import Rotation

    poses = rotation.from_scipy(Rotation.random(250 * len(sk), random_state=rng).as_quat())
    poses = poses.reshape(250, len(sk), 4)
    one = poses[0]
    t1 = best(lambda: kinematics.pose_transforms(sk, one), 20)
    t250 = best(lambda: kinematics.pose_transforms(sk, poses), 5)
    print(f"pose_transforms, 1 frame:           {t1 * 1e3:8.3f} ms")
    print(f"pose_transforms, 250 frames:        {t250 * 1e3:8.3f} ms "
          f"({t250 / 250 * 1e6:.1f} µs/frame, {t1 * 250 / t250:.0f}x faster than frame by frame)")
    if model.animations:
        anim = model.animations[0]
        ts = np.linspace(0, anim.duration, 250)
        print(f"animation_transforms, 250 frames:   "
              f"{best(lambda: kinematics.animation_transforms(anim, sk, ts)) * 1e3:8.3f} ms")

    print("\n-- skinning")
    m1 = kinematics.pose_transforms(sk, one)
    ts1 = best(lambda: skinning.skin_model(model, m1), 5)
    print(f"skin_model, 1 frame:                {ts1 * 1e3:8.2f} ms ({n_vert} vertices, "
          f"{n_vert / ts1 / 1e6:.1f} M vertices/s)")
    m25 = kinematics.pose_transforms(sk, poses[:25])
    ts25 = best(lambda: skinning.skin_model(model, m25), 3)
    print(f"skin_model, 25 frames in one call:  {ts25 * 1e3:8.2f} ms ({ts25 / 25 * 1e3:.2f} ms/frame)")


if __name__ == "__main__":
    main()
