"""Rendering and encoding speed for the bundled avatar at 1280×720 with anti-aliasing.

Figures: render-only, encode-only (H.264 mp4) and end-to-end (render → mp4) frames per second
for 250 frames of the avatar in motion, each with the CPU time per frame (all threads; on a
shared machine it is steadier than the wall clock), and the time from the end of the imports to
the first complete frame on a stdout pipe (y4m), measured from outside the writing process.

Targets (issue 4): end-to-end ≥ 25 fps (aim 50) on a 2-core CPU with llvmpipe; first frame on
stdout < 0.5 s after imports.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import textwrap
import time
from fractions import Fraction
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
FRAMES = 250
STAGE_FRAMES = 50  # frames of the per-stage breakdown
WIDTH, HEIGHT, FPS = 1280, 720, 25


def _cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def motion(skeleton, frames: int = FRAMES) -> dict[str, np.ndarray]:
    """Signing-like motion: both arms raised and circling in front of the body, elbows and
    wrists bending, fingers curling, the head nodding; ``(frames, 4)`` per bone."""
    from signtrans.character.anatomy import anatomical_rotation

    t = np.arange(frames) / FPS
    names = set(skeleton.names)
    pose: dict[str, np.ndarray] = {}

    def put(bone, flex, spread=0.0, twist=0.0):
        if bone in names:
            pose[bone] = np.stack([
                anatomical_rotation(bone, float(f), float(s), float(w))
                for f, s, w in np.broadcast(flex, spread, twist)
            ])

    for side, phase in (("P", 0.0), ("L", 1.3)):
        w = 2 * np.pi * 0.6 * t + phase
        put(f"{side}Paze", 55 + 25 * np.sin(w), 20 + 15 * np.cos(w), 10 * np.sin(2 * w))
        put(f"{side}Predlokti", 80 + 30 * np.sin(w + 0.7), 0.0, 30 * np.sin(w))
        put(f"{side}Zapesti", 20 * np.sin(2 * w), 10 * np.cos(w))
        for finger in ("Palec", "UKazovacek", "Prostrednicek", "Prstenicek", "Malicek"):
            for j, joint in enumerate("ABC"):
                put(f"{side}{finger}{joint}", 35 + 35 * np.sin(3 * w + j + len(finger)))
    put("Hlava", 8 * np.sin(2 * np.pi * 0.3 * t))
    return pose


def _load():
    from signtrans.character.cal3d import load_model
    from signtrans.character.kinematics import pose_transforms
    from signtrans.paths import default_model_cfg

    model = load_model(default_model_cfg())
    transforms = pose_transforms(model.skeleton, motion(model.skeleton))
    return model, transforms


class _Clock:
    """Wall and CPU time over the whole run and per chunk of frames: the best chunk shows what
    the code does when the (shared) machine is not busy with something else."""

    def __init__(self, chunk: int = 25) -> None:
        self.chunk = chunk
        self.t0, self.c0 = time.perf_counter(), _cpu()
        self._t, self._c, self._n = self.t0, self.c0, 0
        self.best_wall = self.best_cpu = float("inf")
        self.frames = 0

    def tick(self) -> None:
        self.frames += 1
        self._n += 1
        if self._n == self.chunk:
            t, c = time.perf_counter(), _cpu()
            self.best_wall = min(self.best_wall, (t - self._t) / self._n)
            self.best_cpu = min(self.best_cpu, (c - self._c) / self._n)
            self._t, self._c, self._n = t, c, 0

    def report(self, label: str, target: str = "") -> None:
        wall, cpu = time.perf_counter() - self.t0, _cpu() - self.c0
        n = max(self.frames, 1)
        best = ""
        if self.best_wall < float("inf"):
            best = (f"   best {self.chunk}-frame chunk: {1 / self.best_wall:6.1f} fps, "
                    f"{1000 * self.best_cpu:5.1f} CPU-ms/frame")
        print(f"{label:<36} {n / wall:6.1f} fps {1000 * cpu / n:6.1f} CPU-ms/frame "
              f"({wall:5.2f} s){best}{target}", flush=True)


def bench_render(model, transforms, **kw) -> list[np.ndarray]:
    from signtrans.render import Renderer

    with Renderer(model, WIDTH, HEIGHT, **kw) as r:
        list(r.render_many(transforms[:3]))  # warm-up: shader JIT, first allocations
        clock = _Clock()
        out = []
        for frame in r.render_many(transforms):
            out.append(frame)
            clock.tick()
        label = f"render only ({r.antialias}"
        label += f" {r.samples}x" if r.antialias == "msaa" else ""
        label += ", shadows)" if r.shadows else ")"
    clock.report(label)
    return out


def bench_stages(model, transforms, frames: list[np.ndarray]) -> None:
    """CPU time per frame of each stage, each finished (``glFinish``) before the next starts,
    so that llvmpipe's rasteriser threads are charged to the stage that queued the work: bone
    upload and skinning (transform feedback), the shadow map, the colour pass, FXAA, the
    readback; then, on the rendered frames, PyAV's RGB → YUV 4:2:0 conversion and x264 alone.
    """
    import av

    from signtrans.render import Renderer

    stages = {"skinning": 0.0, "shadow map": 0.0, "colour pass": 0.0, "FXAA": 0.0,
              "readback": 0.0}
    with Renderer(model, WIDTH, HEIGHT) as r:
        list(r.render_many(transforms[:3]))
        ctx = r._ctx
        with ctx:
            for t in transforms:
                for name, step in (
                    ("skinning", lambda t=t: r._upload_bones(t)),
                    ("shadow map", lambda: r._draw_shadow(r._shadow_vao, r._caster_count)),
                    ("colour pass", lambda: r._draw_scene(r._vaos["shade"])),
                    ("FXAA", lambda: r._post_process(True)),
                    ("readback", r._read),
                ):
                    c0 = _cpu()
                    step()
                    ctx.finish()
                    stages[name] += _cpu() - c0
    n = len(transforms)
    c0 = _cpu()
    yuv = []
    for f in frames[:n]:
        vf = av.VideoFrame.from_ndarray(f, format="rgb24")
        yuv.append(vf.reformat(format="yuv420p", dst_colorspace="ITU709"))
    stages["RGB → YUV (PyAV)"] = _cpu() - c0
    codec = av.CodecContext.create("libx264", "w")
    codec.width, codec.height, codec.pix_fmt = WIDTH, HEIGHT, "yuv420p"
    codec.time_base = Fraction(1, FPS)
    codec.options = {"preset": "veryfast", "crf": "20"}
    c0 = _cpu()
    for i, vf in enumerate(yuv):
        vf.pts = i
        codec.encode(vf)
    codec.encode(None)
    stages["x264 veryfast"] = _cpu() - c0
    total = sum(stages.values())
    print(f"per stage, {n} frames (CPU-ms/frame, all threads):", flush=True)
    for name, cpu in stages.items():
        print(f"  {name:<20} {1000 * cpu / n:6.1f}")
    print(f"  {'total':<20} {1000 * total / n:6.1f}", flush=True)


def bench_encode(frames: list[np.ndarray], target: Path) -> None:
    from signtrans.output import open_sink

    clock = _Clock()
    with open_sink(target, fps=FPS, width=WIDTH, height=HEIGHT) as sink:
        for f in frames:
            sink.write(f)
            clock.tick()
    # Chunks time the hand-over to the encoder thread; only the total includes the drain.
    clock.best_wall = float("inf")
    clock.report(f"encode only ({target.suffix}, H.264 veryfast)")


def bench_end_to_end(model, transforms, target: Path) -> None:
    from signtrans.output import open_sink
    from signtrans.render import Renderer

    with Renderer(model, WIDTH, HEIGHT) as r:
        list(r.render_many(transforms[:3]))
        clock = _Clock()
        with open_sink(target, fps=FPS, width=WIDTH, height=HEIGHT) as sink:
            for frame in r.render_many(transforms):
                sink.write(frame)
                clock.tick()
    clock.report(f"end to end (render → {target.suffix})", "   [target ≥ 25 fps, aim 50]")


_FIRST_FRAME = textwrap.dedent(
    """
    import sys, time
    import numpy as np, moderngl, av
    import signtrans.render, signtrans.output, signtrans.character.kinematics
    import signtrans.character.cal3d
    sys.stderr.write(f"imports-done {time.time()!r}\\n"); sys.stderr.flush()
    from signtrans.character.cal3d import load_model
    from signtrans.character.kinematics import pose_transforms
    from signtrans.output import open_sink
    from signtrans.paths import default_model_cfg
    from signtrans.render import Renderer
    model = load_model(default_model_cfg())
    sys.stderr.write(f"model-loaded {time.time()!r}\\n"); sys.stderr.flush()
    with Renderer(model, 1280, 720) as r, open_sink("-", fps=25, width=1280, height=720) as s:
        s.write(r.render(pose_transforms(model.skeleton, {})))
    """
)


def bench_first_frame() -> None:
    """Time until a reader of the pipe holds the whole first frame."""
    frame_bytes = len(b"FRAME\n") + WIDTH * HEIGHT * 3 // 2
    proc = subprocess.Popen([sys.executable, "-c", _FIRST_FRAME], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    header = proc.stdout.readline()
    got = 0
    while got < frame_bytes:
        chunk = proc.stdout.read1(frame_bytes - got)
        if not chunk:
            break
        got += len(chunk)
    arrived = time.time()
    proc.stdout.read()
    err = proc.stderr.read().decode()
    proc.wait()
    marks = dict(line.split() for line in err.splitlines() if line.count(" ") == 1)
    if not header.startswith(b"YUV4MPEG2") or got < frame_bytes or "imports-done" not in marks:
        print(f"first frame on stdout: FAILED ({err.strip()[-300:]})")
        return
    after_imports = arrived - float(marks["imports-done"])
    after_model = arrived - float(marks["model-loaded"])
    print(f"first frame on stdout: {after_imports:.3f} s after imports "
          f"(of which model loading {after_imports - after_model:.3f} s; "
          f"{after_model:.3f} s renderer + sink + frame)   target < 0.5 s", flush=True)


def main() -> None:
    from signtrans.render.context import create_context

    ctx = create_context()
    print(f"GL: {ctx.info['GL_RENDERER']} / {ctx.info['GL_VERSION']}; "
          f"LP_NUM_THREADS={os.environ.get('LP_NUM_THREADS', 'default')}; "
          f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    ctx.release()
    model, transforms = _load()
    n_tri = sum(len(s.faces) for m in model.meshes for s in m.submeshes)
    print(f"avatar: {len(model.skeleton)} bones, {n_tri} triangles; {len(transforms)} frames "
          f"at {WIDTH}x{HEIGHT}")
    frames = bench_render(model, transforms)
    bench_stages(model, transforms[:STAGE_FRAMES], frames)
    bench_render(model, transforms, shadows=False)
    bench_render(model, transforms[:50], antialias="msaa", samples=4)
    with tempfile.TemporaryDirectory() as tmp:
        bench_encode(frames, Path(tmp) / "encode.mp4")
        del frames
        bench_end_to_end(model, transforms, Path(tmp) / "e2e.mp4")
    bench_first_frame()


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    main()
