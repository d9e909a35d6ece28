"""Nearest neighbours among a few thousand 3-D points: one tree, two possible engines.

The body surface, the contact test and the hands' gap ask for the k nearest skin vertices
within a bound (``cKDTree(data).query(x, k, distance_upper_bound=…)``). Importing
``scipy.spatial`` for that pulls in ``scipy.sparse`` and, through scipy's array-API layer,
``numpy.f2py``: about 1 s of CPU in every cold render on the 2-core machine, more than all
the queries of a sentence. `pykdtree <https://github.com/storpipfugl/pykdtree>`_ (a small C
extension, imported in 3 ms; a dependency, LGPL-3.0 like the FFmpeg inside PyAV) answers the
same queries as fast, so it is used; where it is missing, scipy's cKDTree is.

A pure numpy k-d tree was tried first and answered the timeline's queries correctly but 15–25×
slower than cKDTree (4.5 s more CPU for "Jedu do Jihlavy" against 1 s saved on the import):
most query points lie centimetres from the skin, where a vectorised walk visits many nodes.

Both engines give cKDTree's results: float64 distances that agree to the bit (squared
differences summed, then the square root), neighbours strictly nearer than the bound,
missing ones as ``inf`` with index ``len(data)``. Among points at exactly the same distance
(vertices duplicated at a mesh's seams) the order is each tree's own.
"""

from __future__ import annotations

import os

import numpy as np

__all__ = ["NearestTree", "engine"]


def engine() -> str:
    """``"pykdtree"`` when it is installed, else ``"scipy"``: the engine trees use."""
    try:
        _import_pykdtree()
    except ImportError:
        return "scipy"
    return "pykdtree"


def _import_pykdtree():
    """``pykdtree.kdtree``, its OpenMP runtime started with one thread.

    pykdtree splits every query over an OpenMP team of one thread per core. Our queries are
    a few hundred points (a hand's skin sample): the team's start and its threads spinning
    after each query cost far more than the query, more so on shared cores (an 800-point
    query of an 800-point tree: 3.7 ms of CPU with two threads against 0.8 ms with one, on
    the 2-core machine; the longest PUD sentence's timeline spent 3.2 of 16.4 CPU seconds
    there). The wheel carries its own libgomp, which reads ``OMP_NUM_THREADS`` once, when
    it is loaded: that is set to 1 for the import only and put back after, so no other
    library and no child process sees the change. The answers do not depend on the number
    of threads (each query point is searched on its own)."""
    import sys

    if "pykdtree.kdtree" in sys.modules:
        return sys.modules["pykdtree.kdtree"]
    before = os.environ.get("OMP_NUM_THREADS")
    os.environ["OMP_NUM_THREADS"] = "1"
    try:
        import pykdtree.kdtree
    finally:
        if before is None:
            del os.environ["OMP_NUM_THREADS"]
        else:
            os.environ["OMP_NUM_THREADS"] = before
    return pykdtree.kdtree


class NearestTree:
    """k-nearest-neighbour queries over fixed ``(n, 3)`` points, as ``cKDTree`` answers them.

    Args:
        data: ``(n, 3)`` points (n ≥ 1).
        use: ``"pykdtree"``, ``"scipy"`` or None for :func:`engine`'s choice.
    """

    def __init__(self, data, use: str | None = None) -> None:
        self.data = np.ascontiguousarray(np.asarray(data, dtype=np.float64).reshape(-1, 3))
        self.engine = use or engine()
        if self.engine == "pykdtree":
            self._tree = _import_pykdtree().KDTree(self.data)
        elif self.engine == "scipy":
            from scipy.spatial import cKDTree

            self._tree = cKDTree(self.data)
        else:
            raise ValueError(f"nearest-neighbour engine {use!r}: use 'pykdtree' or 'scipy'")

    def __len__(self) -> int:
        return len(self.data)

    def query(self, x, k: int = 1, distance_upper_bound: float = np.inf):
        """``(distances, indices)`` of the ``k`` nearest points to each of ``x`` (``(m, 3)``
        or one ``(3,)`` point), only those strictly nearer than ``distance_upper_bound``.

        Returns ``(m,)`` arrays for ``k == 1``, ``(m, k)`` for more, nearest first (scalars
        and ``(k,)`` for one point); float64 distances, intp indices; a missing neighbour has
        distance ``inf`` and index ``len(data)``.
        """
        if self.engine == "scipy":
            return self._tree.query(x, k=k, distance_upper_bound=distance_upper_bound)
        q = np.asarray(x, dtype=np.float64)
        single = q.ndim == 1
        q = np.ascontiguousarray(q.reshape(-1, 3))
        bound = float(distance_upper_bound)
        d, i = self._tree.query(q, k=k, distance_upper_bound=bound if np.isfinite(bound) else None)
        d = np.asarray(d, dtype=np.float64).reshape(len(q), k)
        i = np.asarray(i).astype(np.intp).reshape(len(q), k)
        # pykdtree marks the slots beyond the last point (k > n) with a huge distance and
        # index 2**32 - 1, and slots beyond the bound with inf and n: cKDTree's inf and n.
        missing = (i >= len(self.data)) | (i < 0) | ~(d < bound)
        d[missing] = np.inf
        i[missing] = len(self.data)
        if k == 1:
            d, i = d[:, 0], i[:, 0]
        if single:
            return d[0], i[0]
        return d, i
