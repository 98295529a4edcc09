"""The banded solver against a dense NumPy solve, pivoting included."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrerun.kernels.banded import band_add, solve_banded, solve_banded_lanes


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


@settings(max_examples=60, deadline=None)
@given(
    n=st.integers(1, 40),
    lanes=st.integers(1, 9),
    seed=st.integers(0, 2**32 - 1),
    saddle=st.sampled_from([0, 4, 5]),
    shared=st.booleans(),
    singular=st.booleans(),
)
def test_lane_solves_are_the_lone_solves_bit_for_bit(n, lanes, seed, saddle, shared, singular):
    """Lanes of one band (every lane swaps the same rows) or of independent bands, perhaps one
    of them singular: each solved lane is its lone solve exactly."""
    rng = np.random.default_rng(seed)
    kl = ku = 6
    one = random_band(rng, n, kl, ku, saddle)
    bands = [to_band(one if shared else random_band(rng, n, kl, ku, saddle), kl, ku) for _ in range(lanes)]
    if singular:
        bands[rng.integers(lanes)][:] = 0.0
    rhs = rng.normal(size=(n, lanes))
    ab = np.stack(bands, axis=-1)
    together, solved = rhs.copy(), np.ones(lanes, dtype=np.bool_)
    solve_banded_lanes(ab, together, kl, ku, solved)
    for b in range(lanes):
        alone = rhs[:, b].copy()
        assert solved[b] == solve_banded(bands[b].copy(), alone, kl, ku)
        if solved[b]:
            np.testing.assert_array_equal(together[:, b], alone)


def test_lane_solves_refuse_mismatched_lanes():
    with pytest.raises(ValueError, match="same lanes"):
        solve_banded_lanes(np.zeros((4, 19, 3)), np.zeros((4, 2)), 6, 6, np.ones(3, dtype=np.bool_))
