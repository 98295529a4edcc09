"""The banded solver against a dense NumPy solve, pivoting included."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrerun.kernels.banded import band_add, solve_banded


def random_band(rng, n, kl, ku, zero_diagonal_every=0):
    a = np.zeros((n, n))
    for i in range(n):
        for j in range(max(0, i - kl), min(n, i + ku + 1)):
            a[i, j] = rng.normal()
        if zero_diagonal_every and i % zero_diagonal_every == zero_diagonal_every - 1:
            a[i, i] = 0.0  # saddle-point rows: a zero pivot that needs a row swap
    return a


def to_band(a, kl, ku):
    n = a.shape[0]
    ab = np.zeros((n, 2 * kl + ku + 1))
    for i in range(n):
        for j in range(max(0, i - kl), min(n, i + ku + 1)):
            band_add(ab, kl, i, j, a[i, j])
    return ab


@settings(max_examples=80, deadline=None)
@given(
    n=st.integers(1, 60),
    kl=st.integers(0, 7),
    ku=st.integers(0, 7),
    seed=st.integers(0, 2**32 - 1),
    saddle=st.sampled_from([0, 4, 5]),
)
def test_matches_dense_solve(n, kl, ku, seed, saddle):
    rng = np.random.default_rng(seed)
    a = random_band(rng, n, kl, ku, saddle)
    if abs(np.linalg.det(a)) < 1e-8 or np.linalg.cond(a) > 1e8:
        return
    b = rng.normal(size=n)
    x = b.copy()
    assert solve_banded(to_band(a, kl, ku), x, kl, ku)
    np.testing.assert_allclose(a @ x, b, atol=1e-8 * np.linalg.cond(a))


def test_singular_is_reported():
    a = np.zeros((4, 4))
    assert not solve_banded(to_band(a, 1, 1), np.ones(4), 1, 1)


def test_agrees_with_py_func():
    rng = np.random.default_rng(0)
    a = random_band(rng, 30, 6, 6, 4)
    b = rng.normal(size=30)
    x1, x2 = b.copy(), b.copy()
    solve_banded(to_band(a, 6, 6), x1, 6, 6)
    solve_banded.py_func(to_band(a, 6, 6), x2, 6, 6)
    np.testing.assert_allclose(x1, x2, rtol=1e-13)
