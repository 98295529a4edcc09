"""Block-tridiagonal linear solves, for the implicit schemes' saddle-point systems.

The chain's step couples each element only with its neighbours. With the unknowns ordered
per element, its ``coupled`` velocity unknowns first (u, v, w in the plane; w, V in 3-D) and
then the forces of the bond after it, the matrix is block tridiagonal with ``size`` x
``size`` blocks, one block row per element. It is stored as ``blocks`` of shape
(n, 3, size, size): ``blocks[I, 0]`` couples block row I to block I - 1, ``blocks[I, 1]``
to itself, ``blocks[I, 2]`` to block I + 1, so entry (i, j) of the matrix sits at
``blocks[i // size, j // size - i // size + 1, i % size, j % size]``. The last element has
no bond after it: its force unknowns are padding, rows of the identity with a zero
right-hand side.

The structure the solve relies on, which the chain's system has: a block row reaches its
neighbours only from its velocity rows (the bond forces of block I - 1's bond act on element
I; block I's constraint rows read elements I and I + 1), and reaches them only in their
velocity columns, so ``blocks[I, 0]`` is nought below row ``coupled`` and ``blocks[I, 2]``
right of column ``coupled``.

The solve is block elimination down the chain (the block Thomas algorithm),

    D'_I = D_I - L_I D'_I-1^-1 U_I-1,   y_I = D'_I^-1 (b_I - L_I y_I-1),   x_I = y_I - D'_I^-1 U_I x_I+1,

with partial pivoting inside each diagonal block and none across blocks. That is all the
pivoting the structure needs. D'_I is a saddle-point block [[M'_I, G_I^T], [G_I, 0]], where
M'_I is element I's resistance with the elements before it condensed onto it through the
bonds between them. That condensation is the Hessian, over element I's velocity, of the
step's quadratic form minimised over the earlier elements under their constraints. It is
positive definite wherever the step's own form is: drag, inertia and the elastic
Jacobians, whose symmetric part is positive definite for the steps the schemes take. G_I,
the constraint rows of one bond on element I, has full rank. So D'_I is nonsingular, and
its only small pivots are the zeros of its constraint rows, which the row swaps within the
block take care of. The work is O(n size^3), in loops whose trip counts are compile-time
constants.

``make_block_solve_lanes`` solves B such systems at once, lane-minor, with each lane's
arithmetic that of the lone solve, so a lane's solution is its lone solve's bit for bit. Every
loop of both is an update of independent entries, never a sum within one loop, so no
vectoriser setting (``fibrerun._jit.hot_loop_vectorisation``) may reorder their arithmetic.
"""

from __future__ import annotations

import functools

import numpy as np

from fibrerun._jit import inlined_kernel, kernel


@inlined_kernel
def block_add(blocks, size, i, j, value):
    """A[i, j] += value, for the matrix held in ``blocks`` (module docstring)."""
    row, col = i // size, j // size
    blocks[row, col - row + 1, i - row * size, j - col * size] += value


@inlined_kernel
def _subtract(target, factor, source):
    """target -= factor source, lane by lane (rows of lanes)."""
    for lane in range(target.size):
        target[lane] -= factor[lane] * source[lane]


@inlined_kernel
def identity_rows(blocks, rhs, size, first, last):
    """Rows ``first`` to ``last - 1`` of a zeroed system made rows of the identity, with a zero
    right-hand side: the last element's bond-force padding, or an ended lane's whole system."""
    for i in range(first, last):
        block_add(blocks, size, i, i, 1.0)
        rhs[i] = 0.0


def block_storage(elements: int, size: int) -> int:
    """Length of the flat array for the blocks and the right-hand side of n elements (then,
    from there, whatever else the caller keeps in it)."""
    return elements * size * (3 * size + 1)


@inlined_kernel
def block_system(system, elements, size):
    """The blocks (n, 3, size, size) and the right-hand side (n size,) at the start of the flat
    ``system``, and the rest of it."""
    end = 3 * size * size * elements
    blocks = system[:end].reshape((elements, 3, size, size))
    return blocks, system[end : end + size * elements], system[end + size * elements :]


@inlined_kernel
def block_system_lanes(system, elements, size, lanes):
    """``block_system`` for ``lanes`` systems, lane-minor: blocks (n, 3, size, size, B) and
    right-hand sides (n size, B)."""
    end = 3 * size * size * elements * lanes
    blocks = system[:end].reshape((elements, 3, size, size, lanes))
    return blocks, system[end : end + size * elements * lanes].reshape((size * elements, lanes))


@functools.cache
def make_block_solve(size: int, coupled: int, sparse: bool = False):
    """Compile the solve of the block-tridiagonal system ``blocks`` (n, 3, size, size) with
    right-hand side ``rhs`` (n size,) for one block size and number of coupled unknowns:
    ``solve(blocks, rhs)``, in place (``rhs`` becomes x; ``blocks`` is destroyed); False if a
    diagonal block is singular to working precision. With ``sparse`` it skips each row update
    whose factor is nought (the couplings' structural zeros): in 3-D that saves a quarter of the
    step; in the plane it saves less than the lanes (``make_block_solve_lanes``, the arithmetic
    of the solve without ``sparse``) gain by it."""
    S, M, SPARSE = size, coupled, sparse

    @kernel
    def solve(blocks, rhs):
        n = blocks.shape[0]
        for block in range(n):
            d, u, r = blocks[block, 1], blocks[block, 2], rhs[block * S : block * S + S]
            if block > 0:  # D'_I = D_I - L_I X_I-1, b_I - L_I y_I-1: only the velocity rows and columns
                low, x, y = blocks[block, 0], blocks[block - 1, 2], rhs[block * S - S : block * S]
                for i in range(M):
                    for k in range(S):
                        f = low[i, k]
                        if f != 0.0 or not SPARSE:  # the couplings' structural zeros
                            for j in range(M):
                                d[i, j] -= f * x[k, j]
                            r[i] -= f * y[k]
            for k in range(S):  # elimination, pivoting within the block
                p = k
                big = abs(d[k, k])
                for i in range(k + 1, S):
                    v = abs(d[i, k])
                    if v > big:
                        big = v
                        p = i
                if big == 0.0:
                    return False
                if p != k:
                    for j in range(k, S):
                        d[k, j], d[p, j] = d[p, j], d[k, j]
                    for j in range(M):
                        u[k, j], u[p, j] = u[p, j], u[k, j]
                    r[k], r[p] = r[p], r[k]
                inv = 1.0 / d[k, k]
                for i in range(k + 1, S):
                    f = d[i, k] * inv
                    if f != 0.0 or not SPARSE:
                        for j in range(k + 1, S):
                            d[i, j] -= f * d[k, j]
                        for j in range(M):
                            u[i, j] -= f * u[k, j]
                        r[i] -= f * r[k]
            for k in range(S - 1, -1, -1):  # back substitution: X_I = D'_I^-1 U_I, y_I = D'_I^-1 (...)
                inv = 1.0 / d[k, k]
                for j in range(M):
                    u[k, j] *= inv
                r[k] *= inv
                for i in range(k):
                    f = d[i, k]
                    if f != 0.0 or not SPARSE:
                        for j in range(M):
                            u[i, j] -= f * u[k, j]
                        r[i] -= f * r[k]
        for block in range(n - 2, -1, -1):  # x_I = y_I - X_I x_I+1
            x, r, after = blocks[block, 2], rhs[block * S : block * S + S], rhs[block * S + S : block * S + S + M]
            for j in range(M):
                f = after[j]
                for i in range(S):
                    r[i] -= x[i, j] * f
        return True

    return solve


@functools.cache
def make_block_solve_lanes(size: int, coupled: int):
    """Compile ``make_block_solve``'s solve for B systems at once, lane-minor: ``solve(blocks,
    rhs, solved)`` with ``blocks`` (n, 3, size, size, B) and ``rhs`` (n size, B), each lane's
    arithmetic that of the lone solve (without ``sparse``), so a lane's solution equals its lone solve's bit for
    bit. ``solved[l]`` is set False where lane l is singular (its numbers are then not
    finite, and the other lanes are unaffected)."""
    S, M = size, coupled

    @kernel
    def solve(blocks, rhs, solved):
        n, lanes = blocks.shape[0], blocks.shape[4]
        if rhs.shape[0] != n * S or rhs.shape[1] != lanes or solved.size != lanes:
            raise ValueError("blocks, rhs and solved must hold the same lanes")
        pivot = np.empty(lanes, dtype=np.int64)
        big = np.empty(lanes)
        s = np.empty(lanes)
        solved[:] = True
        for block in range(n):
            d, u, r = blocks[block, 1], blocks[block, 2], rhs[block * S : block * S + S]
            if block > 0:
                low, x, y = blocks[block, 0], blocks[block - 1, 2], rhs[block * S - S : block * S]
                for i in range(M):
                    for k in range(S):
                        for j in range(M):
                            _subtract(d[i, j], low[i, k], x[k, j])
                        _subtract(r[i], low[i, k], y[k])
            for k in range(S):
                for lane in range(lanes):
                    pivot[lane] = k
                    big[lane] = abs(d[k, k, lane])
                for i in range(k + 1, S):
                    for lane in range(lanes):
                        better = abs(d[i, k, lane]) > big[lane]
                        big[lane] = abs(d[i, k, lane]) if better else big[lane]
                        pivot[lane] = i if better else pivot[lane]
                for lane in range(lanes):
                    p = pivot[lane]
                    if big[lane] == 0.0:
                        solved[lane] = False
                    if p != k:
                        for j in range(k, S):
                            d[k, j, lane], d[p, j, lane] = d[p, j, lane], d[k, j, lane]
                        for j in range(M):
                            u[k, j, lane], u[p, j, lane] = u[p, j, lane], u[k, j, lane]
                        r[k, lane], r[p, lane] = r[p, lane], r[k, lane]
                for lane in range(lanes):
                    s[lane] = 1.0 / d[k, k, lane]
                for i in range(k + 1, S):
                    for lane in range(lanes):
                        big[lane] = d[i, k, lane] * s[lane]  # the row's factor
                    for j in range(k + 1, S):
                        _subtract(d[i, j], big, d[k, j])
                    for j in range(M):
                        _subtract(u[i, j], big, u[k, j])
                    _subtract(r[i], big, r[k])
            for k in range(S - 1, -1, -1):
                for lane in range(lanes):
                    s[lane] = 1.0 / d[k, k, lane]
                for j in range(M):
                    for lane in range(lanes):
                        u[k, j, lane] *= s[lane]
                for lane in range(lanes):
                    r[k, lane] *= s[lane]
                for i in range(k):
                    for j in range(M):
                        _subtract(u[i, j], d[i, k], u[k, j])
                    _subtract(r[i], d[i, k], r[k])
        for block in range(n - 2, -1, -1):
            x, r, after = blocks[block, 2], rhs[block * S : block * S + S], rhs[block * S + S : block * S + S + M]
            for j in range(M):
                for i in range(S):
                    _subtract(r[i], x[i, j], after[j])

    return solve
