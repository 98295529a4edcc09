"""The chain's forces in three dimensions (``fibrerun.kernels.bonds`` in the plane), written
once for the 3-D kernels. Dimensionless (App. C): lengths in a_o, t* = tG.

- Springs act along the bond normal n as in the plane (Eq. 2.9, ``bonds.spring_force``).
- Bending (Eq. 2.12) turns on the angle between neighbouring element axes d (body +y,
  ``fibrerun.kernels.rotation``): the torque ``k_b* angle (d_l x d_r) / |d_l x d_r|`` acts on
  the element before the bond, its opposite on the one after. In the plane the angle is
  theta_r - theta_l and this is the thesis's torque.
- Elements are twist-free: nothing resists the spin of one element about its own axis
  relative to its neighbours but its drag (``-8 pi (w - Omega)``), and the no-slip condition
  does not involve the spin about the bond normal.
- No slip (Eq. 2.24) at contact k between spheres l and r of radius 1: the surfaces' velocity
  mismatch ``s = V_r - V_l - (w_r + w_l) x n`` has no component across n. The unknown
  impulse J (tangential) turns the velocities by ``V_l += J / C_tr``, ``V_r -= J / C_tr``,
  ``w_l, w_r += (n x J) / C_rot``. In a basis (t1, t2) of the tangent plane the conditions
  form a symmetric block-tridiagonal system of 2 x 2 blocks: ``-(2/C_tr + 2/C_rot) I`` on the
  diagonal and ``M / C_tr - K / C_rot`` between contacts k-1 and k, with
  ``M_ab = t_a(k) . t_b(k-1)`` and K the same products of ``n x t``, which turns (t1, t2) into
  (t2, -t1). In the plane t1 = (n_y, -n_x, 0) and this is App. D's tridiagonal system.
"""

from __future__ import annotations

import math

from fibrerun._jit import inlined_kernel

SERIES_SIN_SQUARED = 1.0e-2
"""Below this sin^2 of a bending angle (below 90 degrees), ``angle / sin(angle)`` comes from
the series of asin(s) / s to s^16 (the next term is below 1e-20 relative); above it, from
atan2."""

SERIES_COS = math.sqrt(1.0 - SERIES_SIN_SQUARED)
"""The same bound on the cosine of the angle between two unit axes: sin^2 = 1 - cos^2."""


@inlined_kernel
def _cross_dot(lx, ly, lz, rx, ry, rz):
    return ly * rz - lz * ry, lz * rx - lx * rz, lx * ry - ly * rx, lx * rx + ly * ry + lz * rz


@inlined_kernel
def bent_within_series(lx, ly, lz, rx, ry, rz):
    """Whether a bond's bending angle is small enough for ``bending_torque_series``, from the
    dot product of its unit axes alone (``SERIES_COS``): 3 operations, not the cross
    product's 12. Near the bound it and sin^2 < 0.01 differ at rounding, where both formulas
    hold to it."""
    return lx * rx + ly * ry + lz * rz > SERIES_COS


@inlined_kernel
def bending_torque_series(kb, lx, ly, lz, rx, ry, rz):
    """``bending_torque_3d`` of a bond ``bent_within_series``, without a branch or a division
    (a loop of them vectorises): angle / sin(angle) = asin(s) / s, s = |l x r|, from its series
    in s^2 to s^16, coefficients (2k)! / (4^k (k!)^2 (2k + 1))."""
    cx, cy, cz, _ = _cross_dot(lx, ly, lz, rx, ry, rz)
    s2 = cx * cx + cy * cy + cz * cz
    series = 231.0 / 13312.0 + s2 * (143.0 / 10240.0 + s2 * (6435.0 / 557056.0))
    series = 35.0 / 1152.0 + s2 * (63.0 / 2816.0 + s2 * series)
    series = 3.0 / 40.0 + s2 * (5.0 / 112.0 + s2 * series)
    f = kb * (1.0 + s2 * (1.0 / 6.0 + s2 * series))
    return f * cx, f * cy, f * cz


@inlined_kernel
def bending_torque_3d(kb, lx, ly, lz, rx, ry, rz):
    """The bending torque vector of a bond on the element before it (minus that on the one
    after), from the axes l and r of its two elements: ``k_b* angle (l x r) / |l x r|``."""
    if bent_within_series(lx, ly, lz, rx, ry, rz):
        return bending_torque_series(kb, lx, ly, lz, rx, ry, rz)
    cx, cy, cz, co = _cross_dot(lx, ly, lz, rx, ry, rz)
    s2 = cx * cx + cy * cy + cz * cz
    factor = 0.0
    if s2 > 0.0:
        s = math.sqrt(s2)
        factor = math.atan2(s, co) / s
    f = kb * factor
    return f * cx, f * cy, f * cz


@inlined_kernel
def tangent_basis(nx, ny, nz):
    """A right-handed orthonormal (t1, t2) across the unit bond normal n (t1 x t2 = n),
    rational in n: the images of (-s y, -z) under the rotation that takes s x onto n, with
    s = sign(n_x), ``R = c I + [k]_x + k k^T / (1 + c)``, ``k = s x X n``, ``c = |n_x|``. One
    division and no square root; ``1 + c >= 1``, so it holds its precision for any n. In the
    plane (n_z = 0) t1 = (n_y, -n_x, 0) and t2 = (0, 0, -1) (to rounding), with exact zeros."""
    s = 1.0 if nx >= 0.0 else -1.0  # a select, no branch: a loop of these vectorises
    c = s * nx
    h = 1.0 / (1.0 + c)
    return ny, -s * (c + nz * nz * h), s * ny * nz * h, s * nz, ny * nz * h, -(c + ny * ny * h)


@inlined_kernel
def slip_3d(vlx, vly, vlz, wlx, wly, wlz, vrx, vry, vrz, wrx, wry, wrz, nx, ny, nz):
    """The surfaces' velocity mismatch at a contact, ``V_r - V_l - (w_r + w_l) x n``."""
    sx, sy, sz = wlx + wrx, wly + wry, wlz + wrz
    return (
        vrx - vlx - (sy * nz - sz * ny),
        vry - vly - (sz * nx - sx * nz),
        vrz - vlz - (sx * ny - sy * nx),
    )


@inlined_kernel
def impulse_3d(f1, f2, t1x, t1y, t1z, t2x, t2y, t2z):
    """A contact's impulse J = f1 t1 + f2 t2 from its components in the tangent basis, and
    ``n x J = f1 t2 - f2 t1`` (t1 x t2 = n): per C_tr and C_rot, what it adds to the
    velocities and spins of its elements (see the module)."""
    return (
        f1 * t1x + f2 * t2x, f1 * t1y + f2 * t2y, f1 * t1z + f2 * t2z,
        f1 * t2x - f2 * t1x, f1 * t2y - f2 * t1y, f1 * t2z - f2 * t1z,
    )  # fmt: skip


@inlined_kernel
def contact_coupling(a1x, a1y, a1z, a2x, a2y, a2z, b1x, b1y, b1z, b2x, b2y, b2z, inv_ctr, inv_crot):
    """The no-slip system's block between contact k (tangents a) and contact k-1 (tangents
    b): ``M / C_tr - K / C_rot`` (see the module), as (B11, B12, B21, B22); with
    ``inv_ctr = 1 / (C_tr d)`` and ``inv_crot = 1 / (C_rot d)``, the block divided by d."""
    m11 = a1x * b1x + a1y * b1y + a1z * b1z
    m12 = a1x * b2x + a1y * b2y + a1z * b2z
    m21 = a2x * b1x + a2y * b1y + a2z * b1z
    m22 = a2x * b2x + a2y * b2y + a2z * b2z
    return (
        m11 * inv_ctr - m22 * inv_crot,
        m12 * inv_ctr + m21 * inv_crot,
        m21 * inv_ctr + m12 * inv_crot,
        m22 * inv_ctr - m11 * inv_crot,
    )


@inlined_kernel
def bending_jacobian_3d(kb, lx, ly, lz, rx, ry, rz, out):
    """How a bond's bending torque T (``bending_torque_3d``) changes as its elements turn:
    ``dT = B_l dphi_l + B_r dphi_r`` for small rotation vectors dphi, into ``out`` (2, 3, 3).

    With c = l x r, s = |c|, co = l . r, angle theta and f = theta / s (turns keep |l| = |r| = 1):
    ``dT = k_b* [Q dc - c dco]``, ``Q = f I + h c c^T``, ``h = (co - f) / s^2``, and
    ``dc = A_l dphi_l + A_r dphi_r`` with ``A_l = l r^T - co I``, ``A_r = co I - r l^T``,
    ``dco = c . (dphi_l - dphi_r)``. So ``B_l = k_b* (f A_l - (h co + 1) c c^T)`` and
    ``B_r = k_b* (f A_r + (h co + 1) c c^T)``.
    In the plane this is ``-+k_b*`` about z, the planar Jacobian."""
    cx, cy, cz, co = _cross_dot(lx, ly, lz, rx, ry, rz)
    s2 = cx * cx + cy * cy + cz * cz
    if s2 < 1.0e-6 and co > 0.0:
        x2 = s2 / (co * co)
        f = 1.0 + x2 * (1.0 / 6.0 - x2 * (11.0 / 120.0))  # theta / sin(theta) in tan^2
        h = -2.0 / 3.0 - x2 / 5.0
    else:
        s = math.sqrt(s2)
        f = math.atan2(s, co) / s
        h = (co - f) / s2
    # c . A_l = -co c and c . A_r = co c (c is normal to l and r), so Q A = f A -+ h co c c^T
    g = h * co + 1.0
    c = (cx, cy, cz)
    left = (lx, ly, lz)
    right = (rx, ry, rz)
    for i in range(3):
        for j in range(3):
            eye = co if i == j else 0.0
            cc = g * c[i] * c[j]
            out[0, i, j] = kb * (f * (left[i] * right[j] - eye) - cc)
            out[1, i, j] = kb * (f * (eye - right[i] * left[j]) + cc)
