"""The ``thesis`` integrator in three dimensions: Wherrett's explicit scheme (Sec. 2.3.2,
App. F) for a chain of elements with 3-D centres and quaternion orientations
(``fibrerun.kernels.bonds3d`` gives the forces and the no-slip system).

One step of length dt, in the listing's order:

1. bond normals and lengths; spring force vectors (Eq. 2.9); bending torques from the angles
   between neighbouring element axes (2.12);
2. explicit Euler velocity update of V and w from drag, springs and bending (2.27-2.29, 2.39),
   the flow and its spin at each element centre;
3. the tangential no-slip impulses (2.24): both tangential components at each contact, from a
   symmetric block-tridiagonal system of 2 x 2 blocks, in O(N): one step of odd-even
   reduction, then twisted block elimination of the half-length rest (``solve_contacts``);
4. trapezoidal update of positions and orientations (2.40): ``r += (V_old + V_new) dt / 2``,
   q turned by ``(w_old + w_new) dt / 2`` (``fibrerun.kernels.rotation``).

The angular correction (2.26) is defined in the plane only, by the bond angle alpha; the
thesis's printed tridiagonal routine too: the 3-D scheme takes neither. A fibre whose start
and flow keep it in the x-y plane stays in it to the last bit (every out-of-plane term is a
product with a zero), and its motion is the planar kernel's to rounding. One fibre of any N.

Per element-step it costs 1.8 to 2.0 times the planar kernel while the VM runs at its usual
speed (``benchmarks/bench_space.py``; its no-slip part 1.6 to 2.0 times the planar one's, the
rest 2.0 to 2.5 times), and 2.0 to 2.4 times in the VM's slow phases (the planar step at 13
to 20 ns instead of 10). The step does three to four times the planar step's arithmetic (six
degrees of freedom, 2 x 2 blocks, quaternions); what brings the ratio down: no reference
counting of a quiet step (``stepping.quiet_step``), the reduced solve, divided by its
diagonal, with its substitution from kept ``P^-1 z`` and ``P^-1 C^T`` forming the even
contacts as it goes, bending without divisions and its series chosen from a dot product, a
tangent basis without a square root, the impulses formed where they act, the thesis's shear
as its own code (as in the plane), fused multiply-adds, one vector per loop iteration
(``Thesis3DScheme.vectorisation``), and arrays and rows that start on a cache line.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from fibrerun._jit import fused_kernel, inlined_kernel
from fibrerun.kernels.bonds import element_drag, fluid_and_spin_3d, spring_force
from fibrerun.kernels.bonds3d import (
    bending_torque_3d,
    bending_torque_series,
    bent_within_series,
    contact_coupling,
    impulse_3d,
    slip_3d,
    tangent_basis,
)
from fibrerun.kernels.layout import (
    B_FX,
    B_FY,
    B_FZ,
    B_L11,
    B_L12,
    B_L21,
    B_L22,
    B_NX,
    B_NY,
    B_NZ,
    B_R1,
    B_R2,
    B_T1X,
    B_T1Y,
    B_T1Z,
    B_T2X,
    B_T2Y,
    B_T2Z,
    B_TX,
    B_TY,
    B_TZ,
    E_DX,
    E_DY,
    E_DZ,
    E_VX0,
    E_VY0,
    E_VZ0,
    E_WX0,
    E_WY0,
    E_WZ0,
    PX,
    PY,
    PZ,
    QUARTERS,
    QW,
    QX,
    QY,
    QZ,
    STEPS,
    VX,
    VY,
    VZ,
    WX,
    WY,
    WZ,
    line_padded,
)
from fibrerun.kernels.rotation import SERIES_HALF_ANGLE_SQUARED, element_axis, half_turn, half_turn_libm, turned
from fibrerun.kernels.stepping import RUNNING, after_step, count_quiet_step, flow_now_3d, quiet_step

# the reduced system's rows in the scratch: its diagonal D (then the inverted pivots E),
# coupling C to the row before, and right-hand side y (then the solution)
RD11, RD12, RD22, RC11, RC12, RC21, RC22, RY1, RY2 = range(9)
N_REDUCED = 9


def reduced_size(elements: int) -> int:
    """Length of ``solve_contacts``'s scratch for a chain of ``elements`` (m = N - 1 contacts):
    ``N_REDUCED`` rows of N + 1 entries by contact (entries 0 and m + 1 stay zero), each row
    padded to whole cache lines (``layout.line_padded``)."""
    return N_REDUCED * line_padded(elements + 1)


@inlined_kernel
def _less_neighbours(s1, s2, a11, a12, a21, a22, e11, e12, e21, e22, q1, q2, t1, t2):
    """``s - A q - E^T t``: a contact's right-hand side s less its couplings A = A_k to the
    contact before, at q, and E = A_k+1 to the one after, at t."""
    return (
        s1 - (a11 * q1 + a12 * q2 + e11 * t1 + e21 * t2),
        s2 - (a21 * q1 + a22 * q2 + e12 * t1 + e22 * t2),
    )


@inlined_kernel
def _reduced_row(a11, a12, a21, a22, e11, e12, e21, e22, g11, g12, g21, g22, q1, q2, s1, s2, t1, t2):
    """Odd contact k's row once its even neighbours are eliminated (``solve_contacts``), from
    the blocks a = A_k, e = A_k+1, g = A_k-1 and the right-hand sides q = b_k-1, s = b_k,
    t = b_k+1: the diagonal ``D = I - A_k A_k^T - A_k+1^T A_k+1`` (symmetric), the coupling
    ``C = -A_k A_k-1`` to odd contact k - 2 and the right-hand side
    ``b_k - A_k b_k-1 - A_k+1^T b_k+1``."""
    y1, y2 = _less_neighbours(s1, s2, a11, a12, a21, a22, e11, e12, e21, e22, q1, q2, t1, t2)
    return (
        1.0 - (a11 * a11 + a12 * a12 + e11 * e11 + e21 * e21),
        -(a11 * a21 + a12 * a22 + e11 * e12 + e21 * e22),
        1.0 - (a21 * a21 + a22 * a22 + e12 * e12 + e22 * e22),
        -(a11 * g11 + a12 * g21),
        -(a11 * g12 + a12 * g22),
        -(a21 * g11 + a22 * g21),
        -(a21 * g12 + a22 * g22),
        y1,
        y2,
    )


@inlined_kernel
def _eliminated(d11, d12, d22, y1, y2, c11, c12, c21, c22, p11, p12, p22, inv, z1, z2):
    """Row (D, y) with its neighbour eliminated: that row's pivot P, 1 / det(P) and its y = z,
    coupled by C: the new pivot ``D - C adj(P) C^T / det(P)``, its 1 / det and
    ``y - C P^-1 z``; and for the neighbour's back substitution ``f = w - G f_this``, its
    ``w = P^-1 z`` and ``G = P^-1 C^T``. The pivot waits on one division, not on an inverse
    and two block products after it."""
    g11 = c11 * p22 - c12 * p12  # C adj(P)
    g12 = c12 * p11 - c11 * p12
    g21 = c21 * p22 - c22 * p12
    g22 = c22 * p11 - c21 * p12
    n11 = d11 - (g11 * c11 + g12 * c12) * inv
    n12 = d12 - (g11 * c21 + g12 * c22) * inv
    n22 = d22 - (g21 * c21 + g22 * c22) * inv
    w1 = (p22 * z1 - p12 * z2) * inv
    w2 = (p11 * z2 - p12 * z1) * inv
    new_inv = 1.0 / (n11 * n22 - n12 * n12)
    return (
        n11, n12, n22, new_inv, y1 - (c11 * w1 + c12 * w2), y2 - (c21 * w1 + c22 * w2),
        w1, w2, g11 * inv, g21 * inv, g12 * inv, g22 * inv,
    )  # fmt: skip


@inlined_kernel
def _eliminated_downwards(reduced, k, p11, p12, p22, inv, z1, z2):
    """``_eliminated`` of row k, coupled to the pivot before it by its own C."""
    return _eliminated(
        reduced[RD11, k], reduced[RD12, k], reduced[RD22, k], reduced[RY1, k], reduced[RY2, k],
        reduced[RC11, k], reduced[RC12, k], reduced[RC21, k], reduced[RC22, k],
        p11, p12, p22, inv, z1, z2,
    )  # fmt: skip


@inlined_kernel
def _keep_for_substitution(reduced, k, w1, w2, g11, g12, g21, g22):
    """Keep a row's ``w`` and ``G`` (``_eliminated``) where its y and coupling were."""
    reduced[RY1, k], reduced[RY2, k] = w1, w2
    reduced[RC11, k], reduced[RC12, k], reduced[RC21, k], reduced[RC22, k] = g11, g12, g21, g22


@inlined_kernel
def _odd_solved(work, reduced, k, f1, f2):
    """Odd contact k's impulse f: kept for its neighbours' substitution, and given out."""
    reduced[RY1, k], reduced[RY2, k] = f1, f2
    work[B_R1, k], work[B_R2, k] = f1, f2


@inlined_kernel
def _substituted(work, reduced, k, j):
    """Odd contact k's impulse from its neighbour j's: ``f_k = w_k - G_k f_j`` (w_k and G_k
    kept by ``_keep_for_substitution``)."""
    _odd_solved(
        work, reduced, k,
        reduced[RY1, k] - (reduced[RC11, k] * reduced[RY1, j] + reduced[RC12, k] * reduced[RY2, j]),
        reduced[RY2, k] - (reduced[RC21, k] * reduced[RY1, j] + reduced[RC22, k] * reduced[RY2, j]),
    )  # fmt: skip


@inlined_kernel
def _even_solved(work, reduced, k):
    """Even contact k's impulse from its odd neighbours': ``f_k = b_k - A_k f_k-1 - A_k+1^T
    f_k+1`` (``solve_contacts``, step 1)."""
    work[B_R1, k], work[B_R2, k] = _less_neighbours(
        work[B_R1, k], work[B_R2, k],
        work[B_L11, k], work[B_L12, k], work[B_L21, k], work[B_L22, k],
        work[B_L11, k + 1], work[B_L12, k + 1], work[B_L21, k + 1], work[B_L22, k + 1],
        reduced[RY1, k - 1], reduced[RY2, k - 1], reduced[RY1, k + 1], reduced[RY2, k + 1],
    )  # fmt: skip


@inlined_kernel
def solve_contacts(work, reduced, m):
    """Solve the no-slip system of m >= 1 contacts divided by its diagonal blocks d I
    (entries 1 .. m of the work rows): unit diagonal, coupling blocks A_k = L_k / d
    (B_L11 .. B_L22; contact k to k-1, k >= 2; zero at entries 0, 1 and m + 1) and
    right-hand sides b = R / d (B_R1, B_R2; zero at 0 and m + 1); the impulses overwrite b.
    ``reduced`` is scratch, (N_REDUCED, >= m + 2) (``reduced_size``).

    One step of odd-even reduction, then twisted block elimination:

    1. The even contacts' rows give ``f_j = b_j - A_j f_j-1 - A_j+1^T f_j+1``. Put into the
       odd contacts' rows they leave a block-tridiagonal system half as long
       (``_reduced_row``). The loop forms that row for every contact
       (the even ones' go unused), so that it runs contiguous and vectorises.
    2. That system by twisted elimination, as the planar solver
       (``fibrerun.kernels.tridiagonal``): rows above its middle row eliminated downwards,
       rows below upwards, in one loop; then the middle solved and the solution substituted
       outwards both ways. The pivots stay in registers; each waits on one division
       (``_eliminated``). Each eliminated row keeps ``P^-1 z`` and ``P^-1 C^T``, so that a
       step of the substitution waits on two multiply-adds, not on four. As it reaches
       each odd contact, it forms the even contact it closes off (step 1's f_j), in the
       time that substitution's steps wait on each other anyway; the last contact, if
       even, after it.

    The serial part is half as long as the whole system's elimination. No pivoting: the
    system is block diagonally dominant (each coupling block's norm at most
    (1/C_tr + 1/C_rot) / |d| = 1/2), and the reduction keeps it so.

    It takes two arrays and indexes them, making no views: an inlined call counts a
    reference up and down for each array it takes or makes, unless its body is simple
    enough to prove the pair useless (``stepping.quiet_step``)."""
    # every contact's row as if its neighbours were eliminated: twice the arithmetic needed,
    # in a loop that vectorises (only the odd contacts' are used)
    for k in range(1, m + 1):
        (
            reduced[RD11, k], reduced[RD12, k], reduced[RD22, k],
            reduced[RC11, k], reduced[RC12, k], reduced[RC21, k], reduced[RC22, k],
            reduced[RY1, k], reduced[RY2, k],
        ) = _reduced_row(
            work[B_L11, k], work[B_L12, k], work[B_L21, k], work[B_L22, k],
            work[B_L11, k + 1], work[B_L12, k + 1], work[B_L21, k + 1], work[B_L22, k + 1],
            work[B_L11, k - 1], work[B_L12, k - 1], work[B_L21, k - 1], work[B_L22, k - 1],
            work[B_R1, k - 1], work[B_R2, k - 1], work[B_R1, k], work[B_R2, k], work[B_R1, k + 1], work[B_R2, k + 1],
        )  # fmt: skip
    h = (m + 1) // 2  # the reduced system's row r is contact 2 r - 1
    p = (h + 1) // 2
    # each sweep's last pivot P, 1 / det(P) and y; before its first row, a pivot I coupled by
    # C = 0 (contact 1 has no A_1, and row h no row below)
    dp11, dp12, dp22, dinv, dy1, dy2 = 1.0, 0.0, 1.0, 1.0, 0.0, 0.0
    up11, up12, up22, uinv, uy1, uy2 = 1.0, 0.0, 1.0, 1.0, 0.0, 0.0
    uc11, uc12, uc21, uc22 = 0.0, 0.0, 0.0, 0.0
    for j in range(1, h - p + 1):
        k = 2 * j - 1
        if j < p:  # downwards: coupled to the row before by its C
            dp11, dp12, dp22, dinv, dy1, dy2, w1, w2, g11, g12, g21, g22 = _eliminated_downwards(
                reduced, k, dp11, dp12, dp22, dinv, dy1, dy2
            )
            if j > 1:
                _keep_for_substitution(reduced, k - 2, w1, w2, g11, g12, g21, g22)
        k = 2 * (h + 1 - j) - 1  # upwards: coupled to the row after by that row's C^T
        up11, up12, up22, uinv, uy1, uy2, w1, w2, g11, g12, g21, g22 = _eliminated(
            reduced[RD11, k], reduced[RD12, k], reduced[RD22, k], reduced[RY1, k], reduced[RY2, k],
            uc11, uc21, uc12, uc22, up11, up12, up22, uinv, uy1, uy2,
        )  # fmt: skip
        uc11, uc12, uc21, uc22 = reduced[RC11, k], reduced[RC12, k], reduced[RC21, k], reduced[RC22, k]
        if j > 1:
            _keep_for_substitution(reduced, k + 2, w1, w2, g11, g12, g21, g22)
    # the middle row, both neighbours eliminated (either may be the pivot before the first)
    k = 2 * p - 1
    q11, q12, q22, _, s1, s2, w1, w2, g11, g12, g21, g22 = _eliminated_downwards(
        reduced, k, dp11, dp12, dp22, dinv, dy1, dy2
    )
    if p > 1:
        _keep_for_substitution(reduced, k - 2, w1, w2, g11, g12, g21, g22)
    q11, q12, q22, inv, s1, s2, w1, w2, g11, g12, g21, g22 = _eliminated(
        q11, q12, q22, s1, s2, uc11, uc21, uc12, uc22, up11, up12, up22, uinv, uy1, uy2
    )
    if p < h:
        _keep_for_substitution(reduced, k + 2, w1, w2, g11, g12, g21, g22)
    _odd_solved(work, reduced, k, (q22 * s1 - q12 * s2) * inv, (q11 * s2 - q12 * s1) * inv)
    # outwards both ways: each odd contact, then the even one it closes off
    for j in range(1, h - p + 1):
        k = 2 * (p - j) - 1
        if k >= 1:
            _substituted(work, reduced, k, k + 2)
            _even_solved(work, reduced, k + 1)
        k = 2 * (p + j) - 1
        _substituted(work, reduced, k, k - 2)
        _even_solved(work, reduced, k - 1)
    if m % 2 == 0:  # the last contact is even, and its neighbour after it is none
        _even_solved(work, reduced, m)


@functools.cache
def make_thesis3d_advance(effects, linear_flow: bool, oscillating: bool):
    """Compile the 3-D thesis-scheme advance kernel for one combination of ``effects`` (an
    ``EffectFlags``: drag, stretching, bending and no_slip act here) and flow (the thesis's
    U = y, or with ``linear_flow`` any linear flow, modulated in time if ``oscillating``).
    Same signature and return codes as ``make_implicit_advance``; the state is (N_SPACE, N)
    (``fibrerun.kernels.layout``), and ``system`` the solve's scratch (``reduced_size``).

    Products and sums may fuse (``fibrerun._jit.fused_kernel``): 10 % faster here, and a
    test finds the same motion as without, to rounding."""
    drag, stretching, bending, no_slip = effects.drag, effects.stretching, effects.bending, effects.no_slip

    def advance(
        state,
        history,
        ks,
        kb,
        alpha,
        npi,
        work,
        system,
        c,
        orient,
        counters,
        crossing_t,
        crossing_defl,
        extremes,
        failure,
        n_steps,
        t_stop,
    ):
        x, y, z = state[PX], state[PY], state[PZ]
        qw, qx, qy, qz = state[QW], state[QX], state[QY], state[QZ]
        u, v, vz = state[VX], state[VY], state[VZ]
        wx, wy, wz = state[WX], state[WY], state[WZ]
        n = x.size
        nx, ny, nz = work[B_NX], work[B_NY], work[B_NZ]
        fx, fy, fz = work[B_FX], work[B_FY], work[B_FZ]
        tx, ty, tz = work[B_TX], work[B_TY], work[B_TZ]
        t1x, t1y, t1z = work[B_T1X], work[B_T1Y], work[B_T1Z]
        t2x, t2y, t2z = work[B_T2X], work[B_T2Y], work[B_T2Z]
        l11, l12, l21, l22 = work[B_L11], work[B_L12], work[B_L21], work[B_L22]
        r1, r2 = work[B_R1], work[B_R2]
        dx, dy, dz = work[E_DX], work[E_DY], work[E_DZ]
        reduced = system.reshape((N_REDUCED, system.size // N_REDUCED))
        u0, v0, vz0 = work[E_VX0], work[E_VY0], work[E_VZ0]
        wx0, wy0, wz0 = work[E_WX0], work[E_WY0], work[E_WZ0]
        dt = c.dt
        half_dt = 0.5 * dt
        inv_d = 1.0 / (-2.0 * c.inv_ctr - 2.0 * c.inv_crot)  # 1 / d, d the no-slip system's diagonal
        a_tr, a_rot = c.inv_ctr * inv_d, c.inv_crot * inv_d
        for _ in range(n_steps):
            g = flow_now_3d(c, counters[STEPS] * dt, oscillating)
            if bending:
                for i in range(n):
                    dx[i], dy[i], dz[i] = element_axis(qw[i], qx[i], qy[i], qz[i])
            for k in range(1, n):
                ex, ey, ez = x[k] - x[k - 1], y[k] - y[k - 1], z[k] - z[k - 1]
                length = math.sqrt(ex * ex + ey * ey + ez * ez)
                inv = 1.0 / length
                bx, by, bz = ex * inv, ey * inv, ez * inv
                nx[k], ny[k], nz[k] = bx, by, bz
                if stretching:
                    f = spring_force(ks[k], length)
                    fx[k], fy[k], fz[k] = f * bx, f * by, f * bz
            if bending:
                wide = 0  # bonds bent beyond the series
                for k in range(1, n):
                    wide += np.int64(not bent_within_series(dx[k - 1], dy[k - 1], dz[k - 1], dx[k], dy[k], dz[k]))
                if wide == 0:
                    for k in range(1, n):
                        tx[k], ty[k], tz[k] = bending_torque_series(
                            kb[k], dx[k - 1], dy[k - 1], dz[k - 1], dx[k], dy[k], dz[k]
                        )
                else:
                    for k in range(1, n):
                        tx[k], ty[k], tz[k] = bending_torque_3d(
                            kb[k], dx[k - 1], dy[k - 1], dz[k - 1], dx[k], dy[k], dz[k]
                        )
            if no_slip:
                for k in range(1, n):
                    t1x[k], t1y[k], t1z[k], t2x[k], t2y[k], t2z[k] = tangent_basis(nx[k], ny[k], nz[k])
            for i in range(n):
                u0[i], v0[i], vz0[i] = u[i], v[i], vz[i]
                wx0[i], wy0[i], wz0[i] = wx[i], wy[i], wz[i]
                # the bond before element i is entry i, the one after i + 1 (padded with zeros)
                ax, ay, az = fx[i] - fx[i + 1], fy[i] - fy[i + 1], fz[i] - fz[i + 1]
                bx, by, bz = tx[i + 1] - tx[i], ty[i + 1] - ty[i], tz[i + 1] - tz[i]
                if drag:
                    uf, vf, wf, spin_x, spin_y, spin_z = fluid_and_spin_3d(x[i], y[i], z[i], linear_flow, g)
                    drx, dry, drz = element_drag(u[i], v[i], vz[i], uf, vf, wf, c.drag_t, c.drag_t)
                    ox, oy, oz = element_drag(wx[i], wy[i], wz[i], spin_x, spin_y, spin_z, c.drag_r, c.drag_r)
                    ax, ay, az = ax + drx, ay + dry, az + drz
                    bx, by, bz = bx + ox, by + oy, bz + oz
                u[i] += ax * c.dt_ctr
                v[i] += ay * c.dt_ctr
                vz[i] += az * c.dt_ctr
                wx[i] += bx * c.dt_crot
                wy[i] += by * c.dt_crot
                wz[i] += bz * c.dt_crot
            if no_slip:
                for k in range(1, n):
                    sx, sy, sz = slip_3d(
                        u[k - 1], v[k - 1], vz[k - 1], wx[k - 1], wy[k - 1], wz[k - 1],
                        u[k], v[k], vz[k], wx[k], wy[k], wz[k], nx[k], ny[k], nz[k],
                    )  # fmt: skip
                    # the system divided by d (solve_contacts): b = R / d and A = L / d, L to
                    # the contact before; contact 1's is 0, as its basis row 0 holds zeros
                    r1[k] = -(t1x[k] * sx + t1y[k] * sy + t1z[k] * sz) * inv_d
                    r2[k] = -(t2x[k] * sx + t2y[k] * sy + t2z[k] * sz) * inv_d
                    l11[k], l12[k], l21[k], l22[k] = contact_coupling(
                        t1x[k], t1y[k], t1z[k], t2x[k], t2y[k], t2z[k],
                        t1x[k - 1], t1y[k - 1], t1z[k - 1], t2x[k - 1], t2y[k - 1], t2z[k - 1],
                        a_tr, a_rot,
                    )  # fmt: skip
                solve_contacts(work, reduced, n - 1)
            large = 0  # elements whose half turn this step is beyond the series
            for i in range(n):
                if no_slip:  # the impulses of the contacts before (0) and after (1) the element
                    j0x, j0y, j0z, m0x, m0y, m0z = impulse_3d(
                        r1[i], r2[i], t1x[i], t1y[i], t1z[i], t2x[i], t2y[i], t2z[i]
                    )
                    j1x, j1y, j1z, m1x, m1y, m1z = impulse_3d(
                        r1[i + 1], r2[i + 1], t1x[i + 1], t1y[i + 1], t1z[i + 1], t2x[i + 1], t2y[i + 1], t2z[i + 1]
                    )
                    u[i] += (j1x - j0x) * c.inv_ctr
                    v[i] += (j1y - j0y) * c.inv_ctr
                    vz[i] += (j1z - j0z) * c.inv_ctr
                    wx[i] += (m0x + m1x) * c.inv_crot
                    wy[i] += (m0y + m1y) * c.inv_crot
                    wz[i] += (m0z + m1z) * c.inv_crot
                x[i] += (u0[i] + u[i]) * half_dt
                y[i] += (v0[i] + v[i]) * half_dt
                z[i] += (vz0[i] + vz[i]) * half_dt
                wx0[i] = (wx0[i] + wx[i]) * half_dt
                wy0[i] = (wy0[i] + wy[i]) * half_dt
                wz0[i] = (wz0[i] + wz[i]) * half_dt
                h2 = 0.25 * (wx0[i] * wx0[i] + wy0[i] * wy0[i] + wz0[i] * wz0[i])
                large += np.int64(h2 > SERIES_HALF_ANGLE_SQUARED)  # an integer sum vectorises
            if large == 0:
                for i in range(n):
                    cw, sinc = half_turn(0.25 * (wx0[i] * wx0[i] + wy0[i] * wy0[i] + wz0[i] * wz0[i]))
                    qw[i], qx[i], qy[i], qz[i] = turned(qw[i], qx[i], qy[i], qz[i], wx0[i], wy0[i], wz0[i], cw, sinc)
            else:
                for i in range(n):
                    cw, sinc = half_turn_libm(0.25 * (wx0[i] * wx0[i] + wy0[i] * wy0[i] + wz0[i] * wz0[i]))
                    qw[i], qx[i], qy[i], qz[i] = turned(qw[i], qx[i], qy[i], qz[i], wx0[i], wy0[i], wz0[i], cw, sinc)
            ex, ey = x[n - 1] - x[0], y[n - 1] - y[0]
            if quiet_step(ex, ey, counters[STEPS], counters[QUARTERS], c):
                count_quiet_step(ex, ey, orient, counters)
                continue
            code = after_step(
                x, y, qw, u, v, wz, (counters[STEPS] + 1) * dt, dt, c, orient, counters, crossing_t, crossing_defl,
                extremes, failure, z, vz, wy,
            )  # fmt: skip
            if code != RUNNING:
                return code
        return RUNNING

    return fused_kernel(advance)
