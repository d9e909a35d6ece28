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


def cold_process(code: str, env: dict[str, str], runs: int) -> float:
    """Median wall-clock seconds of a fresh ``python3 -c code`` (interpreter start included)."""
    import os
    import subprocess

    full = {**os.environ, "PYTHONPATH": str(ROOT), **env}
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=full, check=True)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def cache_figures(cfg: Path, runs: int = 7) -> None:
    """Cold-process load_model with and without the parse cache, in a private cache folder."""
    from signtrans.character.cal3d import cache, xml

    load = f"from signtrans.character.cal3d import load_model; load_model({str(cfg)!r})"
    floor = "import signtrans.character.cal3d"
    with tempfile.TemporaryDirectory() as d:
        on = {"XDG_CACHE_HOME": d, "SIGNTRANS_NO_CACHE": ""}
        off = {"XDG_CACHE_HOME": d, "SIGNTRANS_NO_CACHE": "1"}
        # interleaved, so that a busy machine weighs on every variant alike
        t_floor, t_off, first, t_on = [], [], [], []
        for _ in range(runs):
            t_floor.append(cold_process(floor, off, 1))
            t_off.append(cold_process(load, off, 1))
            for entry in Path(d).glob("signtrans/cal3d/*.npz"):
                entry.unlink()
            first.append(cold_process(load, on, 1))
            t_on.append(cold_process(load, on, 1))
        entries = sorted(Path(d).glob("signtrans/cal3d/*.npz"))
        size = sum(p.stat().st_size for p in entries)
        med = statistics.median
        print(f"cold process, import only:          {med(t_floor):8.3f} s (median of {runs})")
        print(f"cold load_model, no cache:          {med(t_off):8.3f} s "
              f"(SIGNTRANS_NO_CACHE=1; +{med(t_off) - med(t_floor):.3f} s over the import)")
        print(f"cold load_model, first (stores):    {med(first):8.3f} s")
        print(f"cold load_model, cached:            {med(t_on):8.3f} s "
              f"(+{med(t_on) - med(t_floor):.3f} s over the import; {len(entries)} entries, "
              f"{size / 1e6:.1f} MB)")

        mesh_file = cal3d.read_cfg(cfg).meshes[0]
        data = mesh_file.read_bytes()
        print(f"in process: parse mesh XML:         "
              f"{best(lambda: xml.read_mesh_xml(mesh_file), 3) * 1e3:8.1f} ms")
        import os

        saved = {k: os.environ.get(k) for k in ("XDG_CACHE_HOME", "SIGNTRANS_NO_CACHE")}
        os.environ["XDG_CACHE_HOME"] = d
        os.environ.pop("SIGNTRANS_NO_CACHE", None)
        try:
            cal3d.read_mesh(mesh_file)
            print(f"in process: mesh from the cache:    "
                  f"{best(lambda: cal3d.read_mesh(mesh_file), 7) * 1e3:8.1f} ms "
                  f"(of which SHA-256 of {len(data) / 1e6:.1f} MB: "
                  f"{best(lambda: cache._key('mesh', data), 7) * 1e3:.1f} ms)")
        finally:
            for k, v in saved.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v


def main() -> None:
    import os

    # The file figures are of the parsers themselves; the cache has its own section.
    os.environ["SIGNTRANS_NO_CACHE"] = "1"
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
    print(f"load_model (XML parse, whole cfg):  {best(lambda: cal3d.load_model(cfg), 3):8.3f} s")

    print("\n-- parse cache (signtrans.character.cal3d.cache)")
    cache_figures(cfg)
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
