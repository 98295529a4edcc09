"""Tridiagonal solvers for the (N-1) no-slip equations (App. D).

The system is ``sub[i] f[i-1] + diag[i] f[i] + sup[i] f[i+1] = rhs[i]``; ``sub[0]`` and
``sup[n-1]`` are ignored. Both solvers overwrite ``rhs`` with the solution. With ``lanes``
independent systems stored lane-minor (row i of system b at ``i * lanes + b``), each sweep's
inner loop runs across the systems: the recurrence's latency is paid once per row for all
of them, and the loop vectorises. Each system gets exactly the operations of a lone solve.
"""

from __future__ import annotations

import numpy as np
from numba import uint64

from fibrerun._jit import inlined_kernel


@inlined_kernel
def _rows(row, other, lanes):
    """(lanes, offset of ``row``, offset of ``other``) as unsigned integers: indexing with
    them needs no negative-index handling, so the loops across the lanes vectorise."""
    width = uint64(lanes)
    return width, uint64(row) * width, uint64(other) * width


@inlined_kernel
def _eliminate(s, d, r, p, row, prev, lanes):
    """Row ``row`` eliminated with row ``prev``, across the lanes: ``d <- 1 / (d - s p_prev /
    d_prev)``, ``r -= (s / d_prev) r_prev``, the pivots kept as reciprocals (``s p_prev`` does
    not wait on the pivot, so the recurrence is one multiply, one subtraction and the
    division)."""
    width, here, there = _rows(row, prev, lanes)
    for b in range(width):
        j = here + b
        k = there + b
        d[j] = 1.0 / (d[j] - (s[j] * p[k]) * d[k])
        r[j] -= (s[j] * d[k]) * r[k]


@inlined_kernel
def _substitute(r, c, d, row, nxt, lanes):
    """Row ``row`` of the solution from row ``nxt``, across the lanes: ``r = (r - c r_nxt) / d``
    as ``r inv - (c inv) r_nxt`` with ``d`` holding ``inv = 1 / d`` (only the last multiply and
    the subtraction wait on ``r_nxt``)."""
    width, here, there = _rows(row, nxt, lanes)
    for b in range(width):
        j = here + b
        k = there + b
        r[j] = r[j] * d[j] - (c[j] * d[j]) * r[k]


@inlined_kernel
def solve_exact(sub, diag, sup, rhs, lanes=1):
    """Twisted (two-sided) Gaussian elimination; overwrites ``diag`` and ``rhs``.

    Rows above the middle row p are eliminated downwards and rows below it upwards, in one
    loop, then p is solved and the solution substituted outwards both ways: two independent
    recurrences of half the length, where the Thomas algorithm has one, every row waiting
    on the one before. Pivots are kept as reciprocals, so a row costs one division and the
    substitution none, and each row's products that do not wait on the previous row are
    formed apart from the recurrence. No pivoting: the no-slip matrix is strictly diagonally dominant
    (|diag| = 2/C_tr + 2/C_rot > |sub| + |sup|). ``diag`` is left holding reciprocal pivots.
    """
    m = rhs.size // lanes
    p = (m - 1) // 2
    for i in (0, m - 1):
        if (i < p) or (i > p):
            for b in range(i * lanes, (i + 1) * lanes):
                diag[b] = 1.0 / diag[b]
    for k in range(1, m - 1 - p):
        i = k
        if i < p:
            _eliminate(sub, diag, rhs, sup, i, i - 1, lanes)
        j = m - 1 - k
        _eliminate(sup, diag, rhs, sub, j, j + 1, lanes)
    for b in range(lanes):
        i = p * lanes + b
        dp = diag[i]
        rp = rhs[i]
        if p >= 1:
            q = sub[i] * diag[i - lanes]
            dp -= q * sup[i - lanes]
            rp -= q * rhs[i - lanes]
        if p + 1 < m:
            q = sup[i] * diag[i + lanes]
            dp -= q * sub[i + lanes]
            rp -= q * rhs[i + lanes]
        rhs[i] = rp / dp
    for k in range(1, m - p):
        i = p - k
        if i >= 0:
            _substitute(rhs, sup, diag, i, i + 1, lanes)
        j = p + k
        _substitute(rhs, sub, diag, j, j - 1, lanes)


@inlined_kernel
def solve_listing(sub, diag, sup, rhs, lanes=1):
    """The ``tridiagonal`` subroutine exactly as printed in Appendix F.

    Its forward sweep never updates the diagonal (``dd(i) = dd(i) - r*aa(i-1)`` is
    missing) and its multiplier ``r`` is implicitly REAL, i.e. single precision. It does
    not solve the system exactly; with the angular correction on it is the solver that
    reproduces Trial 1(a). Leaves ``diag`` unchanged; overwrites ``rhs``.
    """
    n = rhs.size // lanes
    for i in range(1, n):
        width, here, there = _rows(i, i - 1, lanes)
        for b in range(width):
            r = np.float64(np.float32(sub[here + b] / diag[there + b]))
            rhs[here + b] -= r * rhs[there + b]
    width, last, _ = _rows(n - 1, n - 1, lanes)
    for b in range(width):
        rhs[last + b] /= diag[last + b]
    for i in range(n - 2, -1, -1):
        width, here, there = _rows(i, i + 1, lanes)
        for b in range(width):
            rhs[here + b] = (rhs[here + b] - sup[here + b] * rhs[there + b]) / diag[here + b]
