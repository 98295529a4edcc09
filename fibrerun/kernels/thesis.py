"""The ``thesis`` integrator: Wherrett's explicit scheme (Sec. 2.3.2, listing App. F).

One step of length dt, in the listing's order:

1. bond normals and lengths (Eq. 2.10); spring forces (2.9); bending torques (2.12);
2. explicit Euler velocity update from drag, springs and bending (2.27-2.29, 2.39);
3. tangential no-slip impulse from the (N-1) tridiagonal system (2.24, App. D);
4. optional angular-correction torque (2.26);
5. trapezoidal position update ``x += (u_old + u_new) dt / 2`` (2.40).

Linear stability needs dt below about 6/k_el (the drag-damped axial spring mode; C_tr
cancels), so Trial 3(a), k_el = 2e6, blows up above dt = 3e-6.

The kernel advances B fibres of the same N at once ("lanes"), stored lane-minor: element e
of fibre b at ``e * B + b``. Every element loop then runs over B N contiguous entries and
the tridiagonal sweeps run across the fibres, so the step vectorises and the solve's
recurrence is paid once for all B. Fibres may differ in everything but N, dt and the
effects (constants are per element); each gets exactly the operations of a lone run, so
a fibre's numbers do not depend on its batch.

``make_thesis_advance`` returns a kernel compiled for exactly the effects a scene calls
for: the switches are closure constants, so Numba removes the code of an effect that is
off, and the on-disk cache keeps one entry per combination. ``batched=False`` fixes B = 1
at compile time (one fibre, no lane loops left).
"""

from __future__ import annotations

import functools

import numpy as np

from fibrerun._jit import kernel
from fibrerun.kernels.correction import correction_spin, correction_torques
from fibrerun.kernels.forces import bond_forces, explicit_velocity_update
from fibrerun.kernels.geometry import chord_deflection
from fibrerun.kernels.guard import check_and_record
from fibrerun.kernels.noslip import noslip_system, tangential_impulse
from fibrerun.kernels.orientation import boundary_direction, track_quarters, unwrapped_orientation
from fibrerun.kernels.stepping import DIVERGED, RUNNING, STOPPED
from fibrerun.kernels.tridiagonal import solve_exact, solve_listing

# Rows of the state array (6, N B).
X, Y, THETA, U, V, W = range(6)
N_STATE = 6

# Rows of the work array (N_WORK, (N + 1) B): padded bond arrays, then solver and old-velocity rows
# (LENGTH serves the implicit schemes).
NX, NY, LENGTH, FX, FY, TB, FT, TG, SUB, DIAG, U0, V0, W0 = range(13)
N_WORK = 13

# Rows of the per-element coefficient array (N_COEF, N B): dt/C_tr, dt/C_rot, 1/C_tr, 1/C_rot,
# and the correction's gain k_b1/C_rot (Eq. 2.26).
DT_CTR, DT_CROT, INV_CTR, INV_CROT, KG = range(5)
N_COEF = 5

# Columns of the per-fibre array ``lane`` (B, N_LANE).
T_SETTLED, STOP_ANGLE, STOP_QUARTERS = range(3)
N_LANE = 3

# Rows of ``compass`` (4, B): the directions of the next quarter boundary and the last one passed.
NEXT_X, NEXT_Y, BACK_X, BACK_Y = range(4)


@functools.cache
def make_thesis_advance(drag: bool, stretching: bool, bending: bool, no_slip: bool, correction: bool,
                        listing_solver: bool, batched: bool = False):
    """Compile the thesis-scheme advance kernel for one combination of effects.

    ``advance(state, coef, ks, kb, alpha, npi, work, c, lane, ends, compass, counters,
    crossing_t, crossing_defl, extremes, failure, status, n_steps)`` takes at most
    ``n_steps`` steps of every fibre. Per fibre (lanes on the last axis): ``ends`` (2, 2, B),
    the end-to-end vector after even and odd steps; ``compass`` (4, B), the quarter
    boundaries around it. Per fibre (one row each): ``lane`` (end of the start-up transient,
    stop angle, its quarter turns), ``counters`` (steps, quarter turns, ...), crossing times
    and deflections, extremes, ``failure`` and ``status`` (RUNNING, STOPPED: phi reached
    the stop angle, DIVERGED: the guard fired). The fibres' step counts are equal.
    Returns RUNNING after ``n_steps``, or the step's largest code as soon as any fibre ends;
    the caller retires ended fibres before calling again. ``ks``, ``kb``, ``alpha``,
    ``npi`` are padded per-bond arrays.
    """

    @kernel
    def advance(state, coef, ks, kb, alpha, npi, work, c, lane, ends, compass, counters, crossing_t, crossing_defl,
                extremes, failure, status, n_steps):
        lanes = status.size if batched else 1
        x = state[X]
        y = state[Y]
        theta = state[THETA]
        u = state[U]
        v = state[V]
        w = state[W]
        size = x.size  # N B element entries; bonds are entries lanes .. size - 1 of padded arrays
        m = size - lanes
        last = size - lanes
        nx = work[NX]
        ny = work[NY]
        fx = work[FX]
        fy = work[FY]
        tb = work[TB]
        ft = work[FT]
        tg = work[TG]
        # aligned views, made once per call: l/r the elements before/after a bond or the bonds
        # before/after an element, b a bond itself, p/n its neighbouring bonds
        xl, xr, yl, yr, tl, tr = x[:m], x[lanes:], y[:m], y[lanes:], theta[:m], theta[lanes:]
        ul, ur, vl, vr, wl, wr = u[:m], u[lanes:], v[:m], v[lanes:], w[:m], w[lanes:]
        nxb, nyb, fxb, fyb = nx[lanes:size], ny[lanes:size], fx[lanes:size], fy[lanes:size]
        tbb, tgb, nxp, nyp = tb[lanes:size], tg[lanes:size], nx[:m], ny[:m]
        nxl, nxr, nyl, nyr = nx[:size], nx[lanes:], ny[:size], ny[lanes:]
        fxl, fxr, fyl, fyr = fx[:size], fx[lanes:], fy[:size], fy[lanes:]
        tbl, tbr, ftl, ftr, tgl, tgr = tb[:size], tb[lanes:], ft[:size], ft[lanes:], tg[:size], tg[lanes:]
        ksb, kbb, alphab, npib = ks[lanes:size], kb[lanes:size], alpha[lanes:size], npi[lanes:size]
        sub = work[SUB][:m]
        sup = work[SUB][lanes:size]  # the matrix is symmetric: row j's super-diagonal is row j+1's sub
        diag = work[DIAG][:m]
        rhs = ft[lanes:size]
        u0 = work[U0][:size]
        v0 = work[V0][:size]
        w0 = work[W0][:size]
        dt_ctr = coef[DT_CTR]
        dt_crot = coef[DT_CROT]
        inv_ctr = coef[INV_CTR]
        inv_crot = coef[INV_CROT]
        icb, irb, kgb = inv_ctr[lanes:], inv_crot[lanes:], coef[KG][lanes:]
        half_dt = 0.5 * c.dt
        step = counters[0, 0]  # fibres step in lockstep
        to_monitor = c.monitor_every - step % c.monitor_every
        event = np.zeros(lanes, dtype=np.bool_)
        for _ in range(n_steps):
            bond_forces(xl, xr, yl, yr, tl, tr, ksb, kbb, nxb, nyb, fxb, fyb, tbb, stretching, bending)
            explicit_velocity_update(y, u, v, w, u0, v0, w0, fxl, fxr, fyl, fyr, tbl, tbr, c.drag_t, c.drag_r,
                                     dt_ctr, dt_crot, drag)
            if no_slip:
                noslip_system(ul, ur, vl, vr, wl, wr, nxp, nxb, nyp, nyb, icb, irb, sub, diag, rhs)
                if listing_solver:
                    solve_listing(sub, diag, sup, rhs, lanes)
                else:
                    solve_exact(sub, diag, sup, rhs, lanes)
            if correction:
                correction_torques(xl, xr, yl, yr, tl, tr, alphab, npib, tgb, kgb, c.pi)
            # per element, in one pass: the no-slip impulse, the correction's spin, then the
            # trapezoidal positions
            for i in range(size):
                if no_slip:
                    du, dv, dw = tangential_impulse(nxl[i], nxr[i], nyl[i], nyr[i], ftl[i], ftr[i], inv_ctr[i],
                                                    inv_crot[i])
                    u[i] += du
                    v[i] -= dv
                    w[i] -= dw
                if correction:
                    w[i] -= correction_spin(tgl[i], tgr[i], c.dt)
                x[i] += (u0[i] + u[i]) * half_dt
                y[i] += (v0[i] + v[i]) * half_dt
                theta[i] += (w0[i] + w[i]) * half_dt
            # per fibre: crossings, the stop angle, every few steps the guard. A first pass over
            # the fibres (it vectorises) finds the few that need more: past a quarter boundary
            # either way, or in the stop angle's quarter (stepping.after_step does the same
            # for the one fibre of an implicit or rigid step)
            step += 1
            t = step * c.dt
            now, before = ends[step % 2], ends[(step - 1) % 2]
            to_monitor -= 1
            monitor = to_monitor == 0
            busy = monitor
            for b in range(lanes):
                ex = x[last + b] - x[b]
                ey = y[last + b] - y[b]
                now[0, b] = ex
                now[1, b] = ey
                ahead = compass[NEXT_X, b] * ey - compass[NEXT_Y, b] * ex  # > 0 until the next boundary
                behind = compass[BACK_X, b] * ey - compass[BACK_Y, b] * ex  # <= 0 once past the last one
                event[b] = (ahead <= 0.0) | (behind > 0.0) | (counters[b, 1] >= lane[b, STOP_QUARTERS])
                busy |= event[b]
            if not busy:
                continue
            if monitor:
                to_monitor = c.monitor_every
            ended = RUNNING
            for b in range(lanes):
                if not (event[b] or monitor):
                    continue
                count = counters[b]
                ex = now[0, b]
                ey = now[1, b]
                quarters = count[1]
                first = track_quarters(ex, ey, t, c.dt, before[:, b], count, crossing_t[b])
                if count[1] != quarters:
                    compass[NEXT_X, b], compass[NEXT_Y, b] = boundary_direction(count[1] + 1)
                    compass[BACK_X, b], compass[BACK_Y, b] = boundary_direction(count[1])
                if first > 0:
                    crossing_defl[b, first - 1] = chord_deflection(x[b::lanes], y[b::lanes])
                if count[1] >= lane[b, STOP_QUARTERS] and unwrapped_orientation(ex, ey, count[1]) >= lane[b, STOP_ANGLE]:
                    status[b] = STOPPED
                elif monitor:
                    if check_and_record(x[b::lanes], y[b::lanes], theta[b::lanes], u[b::lanes], v[b::lanes],
                                        w[b::lanes], t, step, c.max_abs_strain, lane[b, T_SETTLED], count[1] >= 1,
                                        extremes[b], failure[b]):
                        status[b] = DIVERGED
                ended = max(ended, status[b])
            if ended != RUNNING:
                counters[:, 0] = step
                return ended
        counters[:, 0] = step
        return RUNNING

    return advance
