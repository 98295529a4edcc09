"""Banded linear solves with partial pivoting, for the implicit schemes' saddle-point systems.

A matrix with ``kl`` sub- and ``ku`` super-diagonals is stored by rows in ``ab`` of shape
(n, 2 kl + ku + 1): entry (i, j) sits at ``ab[i, j - i + kl]``, so row i holds columns
i - kl ... i + kl + ku (the extra kl columns take the fill that row swaps bring). This is
LAPACK's gbsv arrangement, by rows, factorising and solving one right-hand side in one pass.
Column offsets are formed as unsigned integers (``j + kl - i`` is never negative), so the
indexing needs no negative-index handling and a row update is a plain, vectorisable loop.
"""

from __future__ import annotations

from numba import uint64

from fibrerun._jit import inlined_kernel, kernel


@inlined_kernel
def band_add(ab, kl, i, j, value):
    """A[i, j] += value."""
    ab[i, uint64(j + kl - i)] += value


@kernel
def solve_banded(ab, rhs, kl, ku):
    """Solve A x = rhs in place (``rhs`` becomes x; ``ab`` is destroyed). Returns False if
    A is singular to working precision. ``ab`` is best C-contiguous (rows of the band)."""
    n = rhs.size
    reach = kl + ku  # furthest column a pivot row can hold after swaps
    for k in range(n):
        last = min(n - 1, k + kl)
        p = k
        big = abs(ab[k, kl])
        for r in range(k + 1, last + 1):
            v = abs(ab[r, uint64(k + kl - r)])
            if v > big:
                big = v
                p = r
        if big == 0.0:
            return False
        top = min(n - 1, k + reach)
        if p != k:
            for j in range(k, top + 1):
                a = ab[k, uint64(j + kl - k)]
                ab[k, uint64(j + kl - k)] = ab[p, uint64(j + kl - p)]
                ab[p, uint64(j + kl - p)] = a
            t = rhs[k]
            rhs[k] = rhs[p]
            rhs[p] = t
        inv = 1.0 / ab[k, kl]
        for r in range(k + 1, last + 1):
            factor = ab[r, uint64(k + kl - r)] * inv
            if factor != 0.0:
                ab[r, uint64(k + kl - r)] = 0.0
                for j in range(k + 1, top + 1):
                    ab[r, uint64(j + kl - r)] -= factor * ab[k, uint64(j + kl - k)]
                rhs[r] -= factor * rhs[k]
    for k in range(n - 1, -1, -1):
        s = rhs[k]
        for j in range(k + 1, min(n - 1, k + reach) + 1):
            s -= ab[k, uint64(j + kl - k)] * rhs[j]
        rhs[k] = s / ab[k, kl]
    return True
