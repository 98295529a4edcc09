"""The tridiagonal kernels against a dense NumPy solve and a NumPy transcription of the listing."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrerun.kernels.tridiagonal import solve_exact, solve_listing


def random_system(rng, n):
    sub = rng.uniform(-1.0, 1.0, n)
    sup = rng.uniform(-1.0, 1.0, n)
    diag = -(np.abs(sub) + np.abs(sup) + rng.uniform(0.5, 2.0, n))  # dominant, negative as App. D
    rhs = rng.normal(size=n)
    return sub, diag, sup, rhs


def dense(sub, diag, sup):
    n = diag.size
    a = np.diag(diag)
    a[np.arange(1, n), np.arange(n - 1)] = sub[1:]
    a[np.arange(n - 1), np.arange(1, n)] = sup[:-1]
    return a


def listing_transcription(sub, diag, sup, rhs):
    """Appendix F's ``tridiagonal`` line by line: REAL r, no diagonal update."""
    cc = rhs.copy()
    n = cc.size
    for i in range(1, n):
        r = np.float32(sub[i] / diag[i - 1])
        cc[i] = cc[i] - np.float64(r) * cc[i - 1]
    cc[n - 1] = cc[n - 1] / diag[n - 1]
    for i in range(1, n):
        j = n - 1 - i
        cc[j] = (cc[j] - sup[j] * cc[j + 1]) / diag[j]
    return cc


@settings(max_examples=60, deadline=None)
@given(n=st.integers(1, 80), seed=st.integers(0, 2**32 - 1))
def test_exact_matches_dense_solve(n, seed):
    sub, diag, sup, rhs = random_system(np.random.default_rng(seed), n)
    expected = np.linalg.solve(dense(sub, diag, sup), rhs)
    got = rhs.copy()
    solve_exact(sub.copy(), diag.copy(), sup.copy(), got)
    np.testing.assert_allclose(got, expected, rtol=1e-10, atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(n=st.integers(1, 80), seed=st.integers(0, 2**32 - 1))
def test_listing_matches_transcription_bit_for_bit(n, seed):
    sub, diag, sup, rhs = random_system(np.random.default_rng(seed), n)
    got = rhs.copy()
    solve_listing(sub, diag.copy(), sup, got)
    np.testing.assert_array_equal(got, listing_transcription(sub, diag, sup, rhs))


def test_listing_is_not_an_exact_solve():
    sub, diag, sup, rhs = random_system(np.random.default_rng(1), 9)
    got = rhs.copy()
    solve_listing(sub, diag.copy(), sup, got)
    exact = np.linalg.solve(dense(sub, diag, sup), rhs)
    assert np.max(np.abs(got - exact)) > 1e-3


def test_kernels_agree_with_py_func():
    sub, diag, sup, rhs = random_system(np.random.default_rng(2), 12)
    for kernel in (solve_exact, solve_listing):
        a, b = rhs.copy(), rhs.copy()
        kernel(sub.copy(), diag.copy(), sup.copy(), a)
        kernel.py_func(sub.copy(), diag.copy(), sup.copy(), b)
        np.testing.assert_array_equal(a, b)
