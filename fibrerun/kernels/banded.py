"""Banded linear solves with partial pivoting, for the implicit schemes' saddle-point systems.

A matrix with ``kl`` sub- and ``ku`` super-diagonals is stored by rows in ``ab`` of shape
(n, 2 kl + ku + 1): entry (i, j) sits at ``ab[i, j - i + kl]``, so row i holds columns
i - kl ... i + kl + ku (the extra kl columns take the fill that row swaps bring). This is
LAPACK's gbsv arrangement, by rows, factorising and solving one right-hand side in one pass.
Column offsets are formed as unsigned integers (``j + kl - i`` is never negative), so the
indexing needs no negative-index handling and a row update is a plain, vectorisable loop.
"""

from __future__ import annotations

import numpy as np
from numba import uint64

from fibrerun._jit import inlined_kernel, kernel


@inlined_kernel
def band_add(ab, kl, i, j, value):
    """A[i, j] += value."""
    ab[i, uint64(j + kl - i)] += value


@inlined_kernel
def _banded_lu(ab, rhs, kl, ku):
    """``solve_banded``'s elimination and substitution."""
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


@kernel
def solve_banded_lanes(ab, rhs, kl, ku, solved):
    """``solve_banded`` of B systems at once, lane-minor: ``ab`` (n, 2 kl + ku + 1, B), ``rhs``
    (n, B), each lane's arithmetic that of ``solve_banded`` on its own, so a lane's solution
    equals a lone solve's bit for bit. ``solved[l]`` is set False where lane l is singular (its
    numbers are then not finite, and the other lanes are unaffected).

    Where ``solve_banded`` skips a row whose factor is zero, a lane whose neighbours have work
    in that row subtracts 0 x entry, which leaves each entry as it was: a band assembled from
    +0 by additions holds no -0 (only -0 - +0 would keep its sign) and, unless singular, no
    inf. Rows where no lane has a factor are skipped, as lone."""
    n, _, lanes = ab.shape
    if rhs.shape[0] != n or rhs.shape[1] != lanes or solved.size != lanes:
        raise ValueError("ab, rhs and solved must hold the same lanes")
    reach = kl + ku
    pivot = np.empty(lanes, dtype=np.int64)
    big = np.empty(lanes)
    inv = np.empty(lanes)
    factor = np.empty(lanes)
    solved[:] = True
    for k in range(n):
        last = min(n - 1, k + kl)
        top = min(n - 1, k + reach)
        for lane in range(lanes):
            pivot[lane] = k
            big[lane] = abs(ab[k, kl, lane])
        for r in range(k + 1, last + 1):
            col = uint64(k + kl - r)
            for lane in range(lanes):
                v = abs(ab[r, col, lane])
                better = v > big[lane]
                big[lane] = v if better else big[lane]
                pivot[lane] = r if better else pivot[lane]
        common = pivot[0]
        for lane in range(lanes):
            if big[lane] == 0.0:
                solved[lane] = False
            if pivot[lane] != common:
                common = -1
        if common > k:  # every lane swaps the same two rows: whole entries at a time
            for j in range(k, top + 1):
                upper = ab[k, uint64(j + kl - k)]
                lower = ab[common, uint64(j + kl - common)]
                for lane in range(lanes):
                    a = upper[lane]
                    upper[lane] = lower[lane]
                    lower[lane] = a
            for lane in range(lanes):
                t = rhs[k, lane]
                rhs[k, lane] = rhs[common, lane]
                rhs[common, lane] = t
        elif common < 0:
            for lane in range(lanes):
                p = pivot[lane]
                if p != k:
                    for j in range(k, top + 1):
                        a = ab[k, uint64(j + kl - k), lane]
                        ab[k, uint64(j + kl - k), lane] = ab[p, uint64(j + kl - p), lane]
                        ab[p, uint64(j + kl - p), lane] = a
                    t = rhs[k, lane]
                    rhs[k, lane] = rhs[p, lane]
                    rhs[p, lane] = t
        for lane in range(lanes):
            inv[lane] = 1.0 / ab[k, kl, lane]
        for r in range(k + 1, last + 1):
            col = uint64(k + kl - r)
            live = False
            for lane in range(lanes):
                factor[lane] = ab[r, col, lane] * inv[lane]
                if factor[lane] != 0.0:
                    ab[r, col, lane] = 0.0
                    live = True
            if not live:  # the band's structural zeros: no lane has anything to eliminate
                continue
            for j in range(k + 1, top + 1):
                target = ab[r, uint64(j + kl - r)]  # the lanes of one entry, contiguous
                source = ab[k, uint64(j + kl - k)]
                for lane in range(lanes):  # a zero factor leaves the entry as it was (see above)
                    target[lane] -= factor[lane] * source[lane]
            for lane in range(lanes):
                if factor[lane] != 0.0:
                    rhs[r, lane] -= factor[lane] * rhs[k, lane]
    for k in range(n - 1, -1, -1):
        for lane in range(lanes):
            factor[lane] = rhs[k, lane]
        for j in range(k + 1, min(n - 1, k + reach) + 1):
            col = uint64(j + kl - k)
            for lane in range(lanes):
                factor[lane] -= ab[k, col, lane] * rhs[j, lane]
        for lane in range(lanes):
            rhs[k, lane] = factor[lane] / ab[k, kl, lane]


@kernel
def solve_banded(ab, rhs, kl, ku):
    """Solve A x = rhs in place (``rhs`` becomes x; ``ab`` is destroyed). Returns False if
    A is singular to working precision. ``ab`` is best C-contiguous (rows of the band)."""
    return _banded_lu(ab, rhs, kl, ku)


@inlined_kernel
def solve_banded_inlined(ab, rhs, kl, ku):
    """``solve_banded`` compiled into its caller, at the caller's vectorisation: the 3-D
    implicit step's (``Implicit3DScheme.vectorisation``). The planar kernels call
    ``solve_banded``, compiled once for all of them."""
    return _banded_lu(ab, rhs, kl, ku)
