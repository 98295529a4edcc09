"""Tridiagonal solvers for the (N-1) no-slip equations (App. D).

The system is ``sub[i] f[i-1] + diag[i] f[i] + sup[i] f[i+1] = rhs[i]``; ``sub[0]`` and
``sup[n-1]`` are ignored. Both solvers overwrite ``rhs`` with the solution. With ``lanes``
independent systems stored lane-minor (row i of system b at ``i * lanes + b``), each sweep's
inner loop runs across the systems: the recurrence's latency is paid once per row for all
of them, and the loop vectorises. Each system gets exactly the operations of a lone solve.
"""

from __future__ import annotations

import numpy as np

from fibrerun._jit import kernel


@kernel
def solve_exact(sub, diag, sup, rhs, lanes=1):
    """Thomas algorithm (LU without pivoting); overwrites ``diag`` and ``rhs``.

    Stable here: the no-slip matrix is strictly diagonally dominant
    (|diag| = 2/C_tr + 2/C_rot > |sub| + |sup|).
    """
    n = rhs.size // lanes
    if lanes == 1:  # the same operations without the per-row views, which cost 4 ns a row
        for i in range(1, n):
            r = sub[i] / diag[i - 1]
            diag[i] -= r * sup[i - 1]
            rhs[i] -= r * rhs[i - 1]
        rhs[n - 1] /= diag[n - 1]
        for i in range(n - 2, -1, -1):
            rhs[i] = (rhs[i] - sup[i] * rhs[i + 1]) / diag[i]
        return
    for i in range(1, n):
        o = i * lanes
        s, d, dp, pp = sub[o:o + lanes], diag[o:o + lanes], diag[o - lanes:o], sup[o - lanes:o]
        r_, rp = rhs[o:o + lanes], rhs[o - lanes:o]
        for b in range(lanes):
            r = s[b] / dp[b]
            d[b] -= r * pp[b]
            r_[b] -= r * rp[b]
    o = (n - 1) * lanes
    d, r_ = diag[o:o + lanes], rhs[o:o + lanes]
    for b in range(lanes):
        r_[b] /= d[b]
    for i in range(n - 2, -1, -1):
        o = i * lanes
        d, p, r_, rn = diag[o:o + lanes], sup[o:o + lanes], rhs[o:o + lanes], rhs[o + lanes:o + 2 * lanes]
        for b in range(lanes):
            r_[b] = (r_[b] - p[b] * rn[b]) / d[b]


@kernel
def solve_listing(sub, diag, sup, rhs, lanes=1):
    """The ``tridiagonal`` subroutine exactly as printed in Appendix F.

    Its forward sweep never updates the diagonal (``dd(i) = dd(i) - r*aa(i-1)`` is
    missing) and its multiplier ``r`` is implicitly REAL, i.e. single precision. It does
    not solve the system exactly; with the angular correction on it is the solver that
    reproduces Trial 1(a). Leaves ``diag`` unchanged; overwrites ``rhs``.
    """
    n = rhs.size // lanes
    if lanes == 1:  # as in solve_exact
        for i in range(1, n):
            r = np.float64(np.float32(sub[i] / diag[i - 1]))
            rhs[i] -= r * rhs[i - 1]
        rhs[n - 1] /= diag[n - 1]
        for i in range(n - 2, -1, -1):
            rhs[i] = (rhs[i] - sup[i] * rhs[i + 1]) / diag[i]
        return
    for i in range(1, n):
        o = i * lanes
        s, dp, r_, rp = sub[o:o + lanes], diag[o - lanes:o], rhs[o:o + lanes], rhs[o - lanes:o]
        for b in range(lanes):
            r = np.float64(np.float32(s[b] / dp[b]))
            r_[b] -= r * rp[b]
    o = (n - 1) * lanes
    d, r_ = diag[o:o + lanes], rhs[o:o + lanes]
    for b in range(lanes):
        r_[b] /= d[b]
    for i in range(n - 2, -1, -1):
        o = i * lanes
        d, p, r_, rn = diag[o:o + lanes], sup[o:o + lanes], rhs[o:o + lanes], rhs[o + lanes:o + 2 * lanes]
        for b in range(lanes):
            r_[b] = (r_[b] - p[b] * rn[b]) / d[b]
