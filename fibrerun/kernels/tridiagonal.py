"""Tridiagonal solvers for the (N-1) no-slip equations (App. D).

The system is ``sub[i] f[i-1] + diag[i] f[i] + sup[i] f[i+1] = rhs[i]``; ``sub[0]`` and
``sup[n-1]`` are ignored. Both solvers overwrite ``rhs`` with the solution.
"""

from __future__ import annotations

import numpy as np

from fibrerun._jit import kernel


@kernel
def solve_exact(sub, diag, sup, rhs):
    """Thomas algorithm (LU without pivoting); overwrites ``diag`` and ``rhs``.

    Stable here: the no-slip matrix is strictly diagonally dominant
    (|diag| = 2/C_tr + 2/C_rot > |sub| + |sup|).
    """
    n = rhs.size
    for i in range(1, n):
        r = sub[i] / diag[i - 1]
        diag[i] -= r * sup[i - 1]
        rhs[i] -= r * rhs[i - 1]
    rhs[n - 1] /= diag[n - 1]
    for i in range(n - 2, -1, -1):
        rhs[i] = (rhs[i] - sup[i] * rhs[i + 1]) / diag[i]


@kernel
def solve_listing(sub, diag, sup, rhs):
    """The ``tridiagonal`` subroutine exactly as printed in Appendix F.

    Its forward sweep never updates the diagonal (``dd(i) = dd(i) - r*aa(i-1)`` is
    missing) and its multiplier ``r`` is implicitly REAL, i.e. single precision. It does
    not solve the system exactly; with the angular correction on it is the solver that
    reproduces Trial 1(a). Leaves ``diag`` unchanged; overwrites ``rhs``.
    """
    n = rhs.size
    for i in range(1, n):
        r = np.float64(np.float32(sub[i] / diag[i - 1]))
        rhs[i] -= r * rhs[i - 1]
    rhs[n - 1] /= diag[n - 1]
    for i in range(n - 2, -1, -1):
        rhs[i] = (rhs[i] - sup[i] * rhs[i + 1]) / diag[i]
