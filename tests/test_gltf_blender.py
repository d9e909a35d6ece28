"""Blender imports the glb (its own glTF importer, headless): the joints, the animation's
length and the posed skeleton are the timeline's.

Slow (Blender starts in about 15 s). Skipped where Blender is not installed:
``scripts/system-deps.sh`` installs Debian's ``blender`` (3.4.1 on Debian 12) with
``python3-numpy``, which its importer needs.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.slow

SCRIPT = Path(__file__).resolve().parent / "blender" / "import_glb.py"


def test_blender_imports_the_joints_the_animation_length_and_the_pose(tmp_path):
    from signtrans.character.kinematics import joint_positions
    from signtrans.output.gltf import export_gltf
    from signtrans.pipeline import Pipeline

    blender = shutil.which("blender")
    if blender is None:
        pytest.skip("Blender is not installed (scripts/system-deps.sh installs Debian's "
                    "blender and python3-numpy)")
    with Pipeline() as pipe:
        timeline = pipe.timeline(pipe.plan("Jedu do Jihlavy"))
        skeleton = pipe.model.skeleton
        glb = tmp_path / "jedu.glb"
        export_gltf(timeline, pipe.model, glb)
    times = [0.5, 1.3, 2.7]
    out = tmp_path / "report.json"
    # Debian's Blender embeds the system Python 3.11 but finds its standard library through
    # the `python3` on PATH: a pyenv or venv Python first on PATH (as when pytest runs from
    # one) hides the system's numpy from it. Blender gets the system's PATH and no PYTHON*.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "PYENV", "VIRTUAL_ENV"))}
    env["PATH"] = "/usr/bin:/bin"
    run = subprocess.run(
        [blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python", str(SCRIPT),
         "--", str(glb), str(out), *map(str, times)],
        capture_output=True, text=True, timeout=300, check=False, env=env)
    assert run.returncode == 0 and out.is_file(), run.stdout[-3000:] + run.stderr[-3000:]
    report = json.loads(out.read_text(encoding="utf-8"))
    (arm,) = report["armatures"]
    assert sorted(arm["bones"]) == sorted(skeleton.names)
    (action,) = report["actions"]
    start, end = action["frame_range"]
    assert (end - start) / report["fps"] == pytest.approx(timeline.duration, abs=1e-3)
    (mesh,) = report["meshes"]
    assert len(mesh["materials"]) == len(pipe.model.materials)
    assert report["cameras"] == ["camera"]
    # Blender interpolates quaternion components linearly between keys (then normalises);
    # the keys are dense enough that this stays within 1 mm of the timeline as well
    worst = 0.0
    for t in times:
        ours = joint_positions(skeleton, timeline.pose_at(t))
        theirs = np.array([report["heads"][str(t)][n] for n in skeleton.names])
        worst = max(worst, float(np.linalg.norm(theirs - ours, axis=1).max()))
    print(f"Blender pose: worst joint {worst * 1000:.3f} mm off the timeline")
    assert worst < 0.001, f"Blender's pose is {worst * 1000:.2f} mm off the timeline"
