"""The tridiagonal solver against scipy's banded LAPACK solver (the oracle)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signtrans.banded import solve_tridiagonal


def _system(rng, n: int, m: int):
    ab = rng.uniform(-1.0, 1.0, (3, n))
    # diagonally dominant, as the spline conditions are
    ab[1] = np.abs(ab[0]) + np.abs(np.roll(ab[2], 1)) + rng.uniform(0.1, 2.0, n)
    return ab, rng.normal(size=(n, m) if m else (n,))


@settings(max_examples=40, deadline=None)
@given(n=st.integers(1, 40), m=st.integers(0, 5), seed=st.integers(0, 2**32 - 1))
def test_matches_scipy_solve_banded(n, m, seed):
    from scipy.linalg import solve_banded

    ab, b = _system(np.random.default_rng(seed), n, m)
    got = solve_tridiagonal(ab, b)
    assert got.shape == b.shape
    assert np.allclose(got, solve_banded((1, 1), ab, b), rtol=1e-10, atol=1e-12)


def test_residual_of_a_long_system_is_tiny():
    ab, b = _system(np.random.default_rng(1), 400, 3)
    x = solve_tridiagonal(ab, b)
    a = np.diag(ab[1]) + np.diag(ab[0, 1:], 1) + np.diag(ab[2, :-1], -1)
    assert np.abs(a @ x - b).max() < 1e-10


def test_a_zero_pivot_is_refused():
    with pytest.raises(ValueError, match="singular"):
        solve_tridiagonal(np.array([[0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]), np.ones(2))


@pytest.mark.slow  # a fresh interpreter
def test_the_spline_fit_does_not_import_scipy():
    # scipy.linalg alone cost 0.5-2.5 s of every video's start-up.
    import subprocess
    import sys

    # The clearance stage (motion/clearance.py) queries the body's surface with
    # scipy.spatial's k-d tree, which does import scipy.linalg; the spline fit itself must not.
    code = ("import sys; import numpy as np; "
            "from signtrans.motion.interpolate import QuaternionSpline; "
            "from signtrans import rotation; "
            "keys = np.stack([rotation.identity(3)] * 4); "
            "keys[1:3, 1] = rotation.from_axis_angle(np.array([1.0, 0, 0]), 0.5); "
            "s = QuaternionSpline.fit(np.array([0.0, 0.3, 0.6, 1.0]), keys, "
            "stops=np.array([True, False, False, True])); "
            "assert s.duration > 0.9; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'scipy')[:3])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]"


@settings(max_examples=30, deadline=None)
@given(n=st.integers(1, 30), systems=st.integers(1, 6), m=st.integers(1, 4),
       seed=st.integers(0, 2**32 - 1))
def test_a_batch_solves_each_system_as_the_single_solver_does(n, systems, m, seed):
    # the spline's tangent solve runs one system per bone through the batch solver: each
    # system's solution must be the single solver's, to the bit (the timeline stays the same)
    from signtrans.banded import solve_tridiagonal_batch

    rng = np.random.default_rng(seed)
    pairs = [_system(rng, n, m) for _ in range(systems)]
    ab = np.stack([a for a, _ in pairs], axis=1)
    b = np.stack([r for _, r in pairs])
    got = solve_tridiagonal_batch(ab, b)
    assert got.shape == (systems, n, m)
    for j, (a, r) in enumerate(pairs):
        assert np.array_equal(got[j], solve_tridiagonal(a, r))


def test_a_zero_pivot_in_one_system_of_a_batch_is_refused():
    from signtrans.banded import solve_tridiagonal_batch

    good = np.array([[0.0, 1.0], [2.0, 2.0], [1.0, 0.0]])
    bad = np.array([[0.0, 1.0], [1.0, 1.0], [1.0, 0.0]])
    with pytest.raises(ValueError, match="singular"):
        solve_tridiagonal_batch(np.stack([good, bad], axis=1), np.ones((2, 2, 1)))



def test_a_batch_names_the_first_singular_row_and_warns_of_nothing():
    # the pivots are checked once after the elimination: the row named is still the first
    # bad one of any system, and the infinities after it are neither warned of nor returned
    import warnings

    from signtrans.banded import solve_tridiagonal_batch

    a, _ = _system(np.random.default_rng(3), 6, 1)
    late = a.copy()
    late[2, 3] = late[1, 4] = 0.0  # row 4's pivot: its diagonal less nothing, zero
    early = a.copy()
    c0 = a[0, 1] / a[1, 0]
    c1 = a[0, 2] / (a[1, 1] - a[2, 0] * c0)
    early[1, 2] = a[2, 1] * c1  # row 2's pivot cancels to exactly zero
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match=r"zero pivot in row 4\)"):
            solve_tridiagonal_batch(np.stack([a, late], axis=1), np.ones((2, 6, 1)))
        with pytest.raises(ValueError, match=r"zero pivot in row 2\)"):
            solve_tridiagonal_batch(np.stack([late, early, a], axis=1), np.ones((3, 6, 1)))
        with pytest.raises(ValueError, match=r"zero pivot in row 2\)"):
            solve_tridiagonal(early, np.ones(6))
