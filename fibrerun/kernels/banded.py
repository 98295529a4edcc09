"""Banded linear solves with partial pivoting, for the implicit schemes' saddle-point systems.

A matrix with ``kl`` sub- and ``ku`` super-diagonals is stored by rows in ``ab`` of shape
(n, 2 kl + ku + 1): entry (i, j) sits at ``ab[i, j - i + kl]``, so row i holds columns
i - kl ... i + kl + ku (the extra kl columns take the fill that row swaps bring). This is
LAPACK's gbsv arrangement, by rows, factorising and solving one right-hand side in one pass.
"""

from __future__ import annotations

from fibrerun._jit import inlined_kernel, kernel


@inlined_kernel
def band_add(ab, kl, i, j, value):
    """A[i, j] += value."""
    ab[i, j - i + kl] += value


@kernel
def solve_banded(ab, rhs, kl, ku):
    """Solve A x = rhs in place (``rhs`` becomes x; ``ab`` is destroyed). Returns False if
    A is singular to working precision."""
    n = rhs.size
    reach = kl + ku  # furthest column a pivot row can hold after swaps
    for k in range(n):
        last = min(n - 1, k + kl)
        p = k
        big = abs(ab[k, kl])
        for r in range(k + 1, last + 1):
            v = abs(ab[r, k - r + kl])
            if v > big:
                big = v
                p = r
        if big == 0.0:
            return False
        top = min(n - 1, k + reach)
        if p != k:
            for j in range(k, top + 1):
                a = ab[k, j - k + kl]
                ab[k, j - k + kl] = ab[p, j - p + kl]
                ab[p, j - p + kl] = a
            t = rhs[k]
            rhs[k] = rhs[p]
            rhs[p] = t
        inv = 1.0 / ab[k, kl]
        for r in range(k + 1, last + 1):
            factor = ab[r, k - r + kl] * inv
            if factor != 0.0:
                ab[r, k - r + kl] = 0.0
                for j in range(k + 1, top + 1):
                    ab[r, j - r + kl] -= factor * ab[k, j - k + kl]
                rhs[r] -= factor * rhs[k]
    for k in range(n - 1, -1, -1):
        s = rhs[k]
        for j in range(k + 1, min(n - 1, k + reach) + 1):
            s -= ab[k, j - k + kl] * rhs[j]
        rhs[k] = s / ab[k, kl]
    return True
