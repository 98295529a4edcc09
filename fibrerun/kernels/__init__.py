"""Numba kernels: small, pure, array-in/array-out pieces of the bead-chain model.

Conventions shared by all kernels (thesis Ch. 2, App. D, listing App. F):

- a fibre of N elements has positions ``x, y``, element angles ``theta`` (counter-clockwise),
  velocities ``u, v`` and angular velocities ``w``, each of length N, in units of a_o,
  t* = tG;
- per-bond quantities live in *padded* arrays of length N + 1: bond k (k = 1 .. N-1) joins
  elements k-1 and k (zero-based), and entries 0 and N stay zero, so element i always sees
  the bond before it at index i and the bond after it at index i + 1 (the listing's
  ``0:m`` arrays);
- kernels write into preallocated output arrays and allocate nothing.
"""
