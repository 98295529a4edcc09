"""The block-tridiagonal solver against a dense NumPy solve, pivoting included, and its lanes
against its lone solves, bit for bit."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrerun.kernels.blocks import block_add, make_block_solve, make_block_solve_lanes

SHAPES = [(4, 3), (5, 3), (8, 6), (9, 6)]  # (block size, coupled unknowns): the plane's and 3-D's


def saddle_blocks(rng, n, size, coupled):
    """A random system of the chain's structure: per block a velocity part and a zero
    constraint part on the diagonal (a zero pivot that needs a row swap), neighbours coupled
    from the velocity rows and into the velocity columns only, the last block's forces padding."""
    blocks = np.zeros((n, 3, size, size))
    for i in range(n):
        diagonal = rng.normal(size=(size, size))
        diagonal[coupled:, coupled:] = 0.0
        diagonal[:coupled, :coupled] += 4.0 * np.eye(coupled)
        blocks[i, 1] = diagonal
        if i > 0:
            blocks[i, 0, :coupled] = rng.normal(size=(coupled, size))
        if i < n - 1:
            blocks[i, 2, :, :coupled] = rng.normal(size=(size, coupled))
    blocks[n - 1, 1, coupled:, :] = 0.0
    blocks[n - 1, 1, :, coupled:] = 0.0
    blocks[n - 1, 1, coupled:, coupled:] = np.eye(size - coupled)
    return blocks


def dense(blocks):
    n, _, size, _ = blocks.shape
    a = np.zeros((n * size, n * size))
    for i in range(n * size):
        for j in range(n * size):
            if abs(i // size - j // size) <= 1:
                a[i, j] = blocks[i // size, j // size - i // size + 1, i % size, j % size]
    return a


def test_block_add_places_entries_as_documented():
    blocks = np.zeros((3, 3, 5, 5))
    block_add(blocks, 5, 7, 11, 2.0)  # row 7 is block 1's row 2; column 11 is block 2's column 1
    block_add(blocks, 5, 7, 11, 0.5)
    assert blocks[1, 2, 2, 1] == 2.5
    assert np.count_nonzero(blocks) == 1


@settings(max_examples=80, deadline=None)
@given(st.integers(1, 40), st.sampled_from(SHAPES), st.integers(0, 2**32 - 1), st.booleans())
def test_matches_dense_solve(n, shape, seed, sparse):
    size, coupled = shape
    rng = np.random.default_rng(seed)
    blocks = saddle_blocks(rng, n, size, coupled)
    a = dense(blocks)
    if np.linalg.cond(a) > 1e8:
        return
    b = rng.normal(size=n * size)
    x = b.copy()
    assert make_block_solve(size, coupled, sparse)(blocks.copy(), x)
    np.testing.assert_allclose(a @ x, b, atol=1e-9 * np.linalg.cond(a))


def test_singular_is_reported():
    assert not make_block_solve(5, 3)(np.zeros((2, 3, 5, 5)), np.ones(10))


@settings(max_examples=60, deadline=None)
@given(
    st.integers(1, 30),
    st.sampled_from(SHAPES),
    st.integers(1, 9),
    st.integers(0, 2**32 - 1),
    st.booleans(),
    st.booleans(),
)
def test_lane_solves_are_the_lone_solves_bit_for_bit(n, shape, lanes, seed, shared, singular):
    """Lanes of one system (every lane swaps the same rows) or of independent ones, perhaps
    one of them singular: each solved lane is its lone solve exactly."""
    size, coupled = shape
    rng = np.random.default_rng(seed)
    one = saddle_blocks(rng, n, size, coupled)
    systems = [one if shared else saddle_blocks(rng, n, size, coupled) for _ in range(lanes)]
    if singular:
        systems[rng.integers(lanes)] = np.zeros_like(one)
    rhs = rng.normal(size=(n * size, lanes))
    together, solved = rhs.copy(), np.ones(lanes, dtype=np.bool_)
    make_block_solve_lanes(size, coupled)(np.stack(systems, axis=-1), together, solved)
    for lane in range(lanes):
        alone = rhs[:, lane].copy()
        assert solved[lane] == make_block_solve(size, coupled)(systems[lane].copy(), alone)
        if solved[lane]:
            np.testing.assert_array_equal(together[:, lane], alone)


def test_lane_solves_refuse_mismatched_lanes():
    with pytest.raises(ValueError, match="same lanes"):
        make_block_solve_lanes(5, 3)(np.zeros((2, 3, 5, 5, 3)), np.zeros((10, 2)), np.ones(3, dtype=np.bool_))
