"""The angular-correction torque (Eqs. 2.25, 2.26), with the listing's branch tracking.

Rolling contact requires ``theta_i + theta_j = 2 alpha_ij`` (Eq. 2.25), alpha the bond's
angle counter-clockwise from +y. The listing adds the torque

    t^g_k = k_b1 / C_rot (theta_k + theta_k-1 - 2 alpha_k)            (Eq. 2.26, k_g = k_b)

with the *unkinked* k_b1, and subtracts ``(t^g_i + t^g_i+1) dt`` from w_i. alpha comes
from ``atan(dy/dx)`` and is kept continuous by counting half turns in ``npi``: a jump of
more than 2 pi/3 between steps is taken as a clockwise passage through the vertical. A
bond turning counter-clockwise through the vertical is mis-tracked, as in the listing.
"""

from __future__ import annotations

import math

from fibrerun._jit import inlined_kernel, kernel


@inlined_kernel
def tracked_bond_angle(dx, dy, previous, turns, pi):
    """The listing's alpha of one bond from its (dx, dy), kept continuous with the previous
    value: returns (alpha, half turns). Scalars only, so it inlines into the loop below."""
    if abs(dx) < 1.0e-10:
        a = -turns * pi
    else:
        a = -(0.5 * pi - math.atan(dy / dx)) - turns * pi
    if abs(a - previous) > pi * 2.0 / 3.0:
        a -= pi
        turns += 1
    return a, turns


@inlined_kernel
def correction_torques(xl, xr, yl, yr, tl, tr, alpha, npi, tg, kg, pi):
    """The listing's correction torque of each bond (aligned arrays): ``tg = kg (theta_r +
    theta_l - 2 alpha)`` with gain ``kg = k_b1 / C_rot`` (Eq. 2.26), alpha tracked as above.
    Element i then spins down by ``(t^g before + t^g after) dt`` (``correction_spin``).

    Uses the positions and angles at the start of the step, as the listing.
    """
    for j in range(xl.size):
        alpha[j], npi[j] = tracked_bond_angle(xr[j] - xl[j], yr[j] - yl[j], alpha[j], npi[j], pi)
        tg[j] = kg[j] * (tr[j] + tl[j] - 2.0 * alpha[j])


@inlined_kernel
def correction_spin(tgl, tgr, dt):
    """The change of one element's w from the correction torques of the bonds before and
    after it: ``w -= (t^g_l + t^g_r) dt``."""
    return (tgl + tgr) * dt


@kernel
def bond_angle_branch(x, y, alpha, npi, pi):
    """Initialise alpha (= -phi of each bond) and its half-turn count for any start."""
    for k in range(1, x.size):
        dx = x[k] - x[k - 1]
        dy = y[k] - y[k - 1]
        a = -math.atan2(dx, dy)
        if abs(dx) < 1.0e-10:
            raw = 0.0
        else:
            raw = -(0.5 * pi - math.atan(dy / dx))
        turns = round((raw - a) / pi)
        npi[k] = turns
        alpha[k] = raw - turns * pi
