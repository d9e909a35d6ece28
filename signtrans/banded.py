"""Tridiagonal linear systems in numpy, for the spline's tangent solve.

Importing ``scipy.linalg`` costs 0.5–2.5 s (it pulls in numpy.f2py, numpy.testing, unittest,
email, socket …), more than the rest of a short video's start-up, and the timeline only needs
the one tridiagonal solve that the Thomas algorithm does in O(n).
"""

from __future__ import annotations

import numpy as np

__all__ = ["solve_tridiagonal", "solve_tridiagonal_batch"]


def solve_tridiagonal(ab: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Solve ``A x = b`` for a tridiagonal ``A`` in LAPACK's banded storage.

    The storage is scipy's ``solve_banded((1, 1), ab, b)``: ``ab`` is ``(3, n)``: row 0 the
    super-diagonal (``ab[0, j] = A[j - 1, j]``, ``ab[0, 0]`` unused), row 1 the diagonal,
    row 2 the sub-diagonal (``ab[2, j] = A[j + 1, j]``, ``ab[2, -1]`` unused). ``b`` is
    ``(n,)`` or ``(n, m)``: one or ``m`` right-hand sides; the result has its shape.

    Thomas algorithm without pivoting: exact for the diagonally dominant systems of the
    spline conditions (every diagonal at least the sum of its row's other entries).

    Raises:
        ValueError: a zero (or non-finite) pivot: a singular system, which the spline's
            conditions never give (an internal error, not the user's).
    """
    ab = np.asarray(ab, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    n = ab.shape[1]
    if ab.shape[0] != 3 or b.shape[0] != n:
        raise ValueError(f"ab must be (3, n) and b (n, ...), not {ab.shape} and {b.shape}")
    sup, diag, sub = ab[0].tolist(), ab[1].tolist(), ab[2].tolist()
    # The scalar recurrence in Python floats; only the right-hand sides are arrays.
    c = [0.0] * n
    d = np.empty_like(b)
    pivot = diag[0]
    if pivot == 0.0 or not np.isfinite(pivot):
        raise ValueError("the tridiagonal system is singular (zero pivot in row 0)")
    c[0] = sup[1] / pivot if n > 1 else 0.0
    d[0] = b[0] / pivot
    for i in range(1, n):
        a = sub[i - 1]
        pivot = diag[i] - a * c[i - 1]
        if pivot == 0.0 or not np.isfinite(pivot):
            raise ValueError(f"the tridiagonal system is singular (zero pivot in row {i})")
        if i + 1 < n:
            c[i] = sup[i + 1] / pivot
        d[i] = (b[i] - a * d[i - 1]) / pivot
    for i in range(n - 2, -1, -1):
        d[i] -= c[i] * d[i + 1]
    return d


def solve_tridiagonal_batch(ab: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Solve ``B`` independent tridiagonal systems of the same size at once.

    ``ab`` is ``(3, B, n)``: system ``j``'s banded storage as for :func:`solve_tridiagonal`
    in ``ab[:, j]``; ``b`` is ``(B, n, m)``: its ``m`` right-hand sides. Returns ``(B, n, m)``.

    The same Thomas recurrence as :func:`solve_tridiagonal`, stepped over the ``n`` rows with
    every system's row in one array operation: the spline solves one system per bone (about
    100) of a few hundred rows, and the Python loop over rows then runs ``n`` times instead
    of ``B × n`` (one sentence's timeline spent most of its tangent solve in that loop). The
    arithmetic of each element is the one :func:`solve_tridiagonal` does, so the results are
    the same to the last bit.

    Raises:
        ValueError: a zero (or non-finite) pivot in any of the systems.
    """
    ab = np.asarray(ab, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if ab.ndim != 3 or ab.shape[0] != 3 or b.ndim != 3 or b.shape[:2] != ab.shape[1:]:
        raise ValueError(f"ab must be (3, B, n) and b (B, n, m), not {ab.shape} and {b.shape}")
    n = ab.shape[2]
    # rows first, so that each step reads and writes contiguous (B, m) slices
    sup = np.ascontiguousarray(ab[0].T)  # (n, B)
    diag = np.ascontiguousarray(ab[1].T)
    sub = np.ascontiguousarray(ab[2].T)
    rhs = np.ascontiguousarray(b.transpose(1, 0, 2))  # (n, B, m)
    c = np.zeros_like(diag)
    d = np.empty_like(rhs)
    # every row's pivots, checked once after the elimination: a check per row was a third
    # of the loop's array operations. A bad pivot only makes the rows after it inf or NaN,
    # which the check then rejects as a whole, naming the first bad row
    pivots = np.empty_like(diag)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        pivot = pivots[0] = diag[0]
        if n > 1:
            c[0] = sup[1] / pivot
        d[0] = rhs[0] / pivot[:, None]
        for i in range(1, n):
            a = sub[i - 1]
            pivot = pivots[i] = diag[i] - a * c[i - 1]
            if i + 1 < n:
                c[i] = sup[i + 1] / pivot
            d[i] = (rhs[i] - a[:, None] * d[i - 1]) / pivot[:, None]
    bad = ~(np.isfinite(pivots) & (pivots != 0.0)).all(axis=1)
    if bad.any():
        raise ValueError("the tridiagonal system is singular (zero pivot in row "
                         f"{int(np.argmax(bad))})")
    for i in range(n - 2, -1, -1):
        d[i] -= c[i][:, None] * d[i + 1]
    return d.transpose(1, 0, 2)
