"""signtrans.spatial: the nearest-neighbour tree answers as scipy's cKDTree does, without
importing scipy.spatial (about 1 s of every cold render) when pykdtree is installed."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

from signtrans import spatial
from signtrans.spatial import NearestTree

cKDTree = pytest.importorskip("scipy.spatial").cKDTree

ENGINES = ["scipy", pytest.param("pykdtree", marks=pytest.mark.skipif(
    spatial.engine() != "pykdtree", reason="pykdtree is not installed"))]


def _skin(n: int, seed: int) -> np.ndarray:
    """Points on a 10 cm sphere with every tenth one duplicated (as seam vertices are)."""
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(n, 3))
    p = 0.1 * p / np.linalg.norm(p, axis=1, keepdims=True)
    return np.concatenate([p, p[::10]])


def _same(tree, ref, x, k, bound) -> None:
    d, i = tree.query(x, k=k, distance_upper_bound=bound)
    d0, i0 = ref.query(x, k=k, distance_upper_bound=bound)
    assert np.asarray(d).dtype == np.float64 and np.shape(d) == np.shape(d0) == np.shape(i)
    np.testing.assert_array_equal(d, d0)  # to the bit, inf where missing
    i, i0 = np.asarray(i), np.asarray(i0)
    assert np.all((i == len(tree)) == (i0 == len(tree)))
    # Where distances tie exactly (duplicated points) each tree has its own order; the
    # points named are at the same distance all the same.
    xs = np.atleast_2d(x)
    i, i0 = i.reshape(len(xs), -1), i0.reshape(len(xs), -1)
    found = i0 < len(tree)
    rows = np.nonzero(found)[0]
    np.testing.assert_array_equal(np.linalg.norm(tree.data[i[found]] - xs[rows], axis=1),
                                  np.linalg.norm(tree.data[i0[found]] - xs[rows], axis=1))


@pytest.mark.parametrize("use", ENGINES)
@pytest.mark.parametrize("k, bound", [(1, np.inf), (3, np.inf), (3, 0.05), (3, 0.0), (1, 0.02)])
def test_random_queries_match_ckdtree(use, k, bound):
    data = _skin(2000, 1)
    x = np.random.default_rng(2).normal(size=(700, 3)) * 0.08
    _same(NearestTree(data, use=use), cKDTree(data), x, k, bound)


@pytest.mark.parametrize("use", ENGINES)
def test_shapes_and_missing_neighbours_match_ckdtree(use):
    data = np.array([[0.5, 0.0, 0.0], [0.0, 0.0, 0.25]])
    tree, ref = NearestTree(data, use=use), cKDTree(data)
    _same(tree, ref, np.zeros(3), 1, np.inf)                  # one point, k = 1: scalars
    _same(tree, ref, np.zeros(3), 3, np.inf)                  # more neighbours than points
    _same(tree, ref, np.zeros((4, 3)), 2, 0.5)                # the bound is strict
    d, i = tree.query(np.zeros((1, 3)), k=3)
    assert np.isinf(d[0, 2]) and i[0, 2] == 2


@pytest.mark.skipif(spatial.engine() != "pykdtree", reason="pykdtree is not installed")
def test_body_surface_does_not_import_scipy_spatial():
    code = ("import sys, numpy as np\n"
            "from signtrans.character.sites import BodySurface\n"
            "s = BodySurface([('r', 'b', np.random.default_rng(0).normal(size=(50, 3)),"
            " np.ones((50, 3)))])\n"
            "s._trees[0].query(np.zeros((4, 3)), k=3, distance_upper_bound=0.5)\n"
            "print(sorted(m for m in sys.modules if m.startswith('scipy.spatial')))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"


@pytest.mark.slow
@pytest.mark.parametrize("use", ENGINES)
def test_real_skin_and_hand_queries_match_ckdtree(use):
    """The avatar's body regions against its hands' skin in a raised pose, as BodySurface
    and the contact test ask (bound: the reach of a touch)."""
    from motion_support import skin_probe

    from signtrans.character.sites import REACH

    probe = skin_probe()
    surface = probe.surface
    rng = np.random.default_rng(3)
    for _name, _bone, points, _normals in surface.regions:
        x = points[rng.integers(len(points), size=400)] + rng.normal(size=(400, 3)) * 0.03
        _same(NearestTree(points, use=use), cKDTree(points), x, 3, REACH)
        _same(NearestTree(points, use=use), cKDTree(points), x, 1, np.inf)


@pytest.mark.slow
@pytest.mark.skipif(spatial.engine() != "pykdtree", reason="pykdtree is not installed")
def test_a_sentence_to_frames_imports_no_scipy():
    """The video path (plan, timeline with contact and clearance, poses, one frame's bone
    transforms) loads no part of scipy: neither scipy.spatial's k-d tree nor
    scipy.spatial.transform (rotation.py, anatomy.py)."""
    code = ("import sys\n"
            "from signtrans.pipeline import Pipeline\n"
            "from signtrans.character.kinematics import pose_transforms\n"
            "p = Pipeline()\n"
            "tl = p.timeline(p.plan('Jedu do Jihlavy'))\n"
            "pose_transforms(p.model.skeleton, tl.poses_at(tl.frame_times(25)))\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'scipy'))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip().splitlines()[-1]
    assert out == "[]"


@pytest.mark.skipif(spatial.engine() != "pykdtree" or not os.path.isdir("/proc/self/task"),
                    reason="needs pykdtree and Linux's /proc")
def test_pykdtree_queries_run_on_one_thread():
    # pykdtree's OpenMP team (a thread per core) cost 4-5x the CPU of a one-thread query of
    # a hand's skin sample, and spun on the shared cores; the process's OMP_NUM_THREADS (as
    # the user set it, or unset) is left as it was
    code = ("import os, numpy as np\n"
            "from signtrans.spatial import NearestTree\n"
            "p = np.random.default_rng(0).normal(size=(2000, 3))\n"
            "before = len(os.listdir('/proc/self/task'))\n"
            "NearestTree(p).query(p, k=3)\n"
            "print(len(os.listdir('/proc/self/task')) - before, "
            "os.environ.get('OMP_NUM_THREADS'))\n")
    for env_value in (None, "4"):
        env = {k: v for k, v in os.environ.items() if k != "OMP_NUM_THREADS"}
        if env_value is not None:
            env["OMP_NUM_THREADS"] = env_value
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             env=env, timeout=60)
        assert out.returncode == 0, out.stderr
        assert out.stdout.split() == ["0", str(env_value)]
