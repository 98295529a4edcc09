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

from fibrerun._jit import kernel
from fibrerun.kernels.correction import angular_correction
from fibrerun.kernels.forces import bending_torques, explicit_velocity_update, spring_forces
from fibrerun.kernels.geometry import bond_frames, chord_deflection
from fibrerun.kernels.guard import check_and_record
from fibrerun.kernels.noslip import apply_tangential_impulse, noslip_system
from fibrerun.kernels.orientation import track_quarters, unwrapped_orientation
from fibrerun.kernels.stepping import DIVERGED, RUNNING, STOPPED
from fibrerun.kernels.tridiagonal import solve_exact, solve_listing

# Rows of the state array (6, N B).
X, Y, THETA, U, V, W = range(6)
N_STATE = 6

# Rows of the work array (N_WORK, (N + 1) B): padded bond arrays, then solver and old-velocity rows.
NX, NY, LENGTH, FS, TB, FT, TG, SUB, DIAG, SUP, U0, V0, W0 = range(13)
N_WORK = 13

# Rows of the per-element coefficient array (N_COEF, N B): dt/C_tr, dt/C_rot, 1/C_tr, 1/C_rot,
# and the correction's gain k_b1/C_rot (Eq. 2.26).
DT_CTR, DT_CROT, INV_CTR, INV_CROT, KG = range(5)
N_COEF = 5

# Columns of the per-fibre array ``lane`` (B, N_LANE).
T_SETTLED, STOP_ANGLE, STOP_QUARTERS = range(3)
N_LANE = 3


@functools.cache
def make_thesis_advance(drag: bool, stretching: bool, bending: bool, no_slip: bool, correction: bool,
                        listing_solver: bool, batched: bool = False):
    """Compile the thesis-scheme advance kernel for one combination of effects.

    ``advance(state, coef, ks, kb, alpha, npi, work, c, lane, orient, counters, crossing_t,
    crossing_defl, extremes, failure, status, n_steps)`` takes at most ``n_steps`` steps of
    every fibre. Per-fibre rows (one per lane): ``lane`` (end of the start-up transient,
    stop angle, its quarter turns), ``orient`` (previous end-to-end vector), ``counters``
    (steps, quarter turns, ...), crossing times and deflections, extremes, ``failure`` and
    ``status`` (RUNNING, STOPPED: phi reached the stop angle, DIVERGED: the guard fired).
    Returns RUNNING after ``n_steps``, or the step's largest code as soon as any fibre ends;
    the caller retires ended fibres before calling again. ``ks``, ``kb``, ``alpha``,
    ``npi`` are padded per-bond arrays.
    """

    @kernel
    def advance(state, coef, ks, kb, alpha, npi, work, c, lane, orient, counters, crossing_t, crossing_defl,
                extremes, failure, status, n_steps):
        lanes = status.size if batched else 1
        x = state[X]
        y = state[Y]
        theta = state[THETA]
        u = state[U]
        v = state[V]
        w = state[W]
        size = x.size
        n = size // lanes
        m = size - lanes
        nx = work[NX]
        ny = work[NY]
        length = work[LENGTH]
        fs = work[FS]
        tb = work[TB]
        ft = work[FT]
        tg = work[TG]
        sub = work[SUB][:m]
        diag = work[DIAG][:m]
        sup = work[SUP][:m]
        rhs = ft[lanes:size]
        u0 = work[U0][:size]
        v0 = work[V0][:size]
        w0 = work[W0][:size]
        dt_ctr = coef[DT_CTR]
        dt_crot = coef[DT_CROT]
        inv_ctr = coef[INV_CTR]
        inv_crot = coef[INV_CROT]
        kg = coef[KG]
        half_dt = 0.5 * c.dt
        last = size - lanes
        for _ in range(n_steps):
            bond_frames(x, y, nx, ny, length, lanes)
            if stretching:
                spring_forces(length, ks, fs, lanes)
            if bending:
                bending_torques(theta, kb, tb, lanes)
            for i in range(size):
                u0[i] = u[i]
                v0[i] = v[i]
                w0[i] = w[i]
            explicit_velocity_update(y, u, v, w, nx, ny, fs, tb, c.drag_t, c.drag_r, dt_ctr, dt_crot, drag, lanes)
            if no_slip:
                noslip_system(u, v, w, nx, ny, inv_ctr, inv_crot, sub, diag, sup, rhs, lanes)
                if listing_solver:
                    solve_listing(sub, diag, sup, rhs, lanes)
                else:
                    solve_exact(sub, diag, sup, rhs, lanes)
                apply_tangential_impulse(u, v, w, nx, ny, ft, inv_ctr, inv_crot, lanes)
            if correction:
                angular_correction(x, y, theta, w, alpha, npi, tg, kg, c.dt, c.pi, lanes)
            for i in range(size):
                x[i] += (u0[i] + u[i]) * half_dt
                y[i] += (v0[i] + v[i]) * half_dt
                theta[i] += (w0[i] + w[i]) * half_dt
            # per fibre: the step count, crossings, the stop angle, every few steps the guard
            # (stepping.after_step written out: as a call it costs 150 ns a step)
            ended = RUNNING
            for b in range(lanes):
                count = counters[b]
                count[0] += 1
                t = count[0] * c.dt
                ex = x[last + b] - x[b]
                ey = y[last + b] - y[b]
                first = track_quarters(ex, ey, t, c.dt, orient[b], count, crossing_t[b])
                if first > 0:
                    crossing_defl[b, first - 1] = chord_deflection(x[b::lanes], y[b::lanes])
                if count[1] >= lane[b, STOP_QUARTERS] and unwrapped_orientation(ex, ey, count[1]) >= lane[b, STOP_ANGLE]:
                    status[b] = STOPPED
                elif count[0] % c.monitor_every == 0:
                    if check_and_record(x[b::lanes], y[b::lanes], theta[b::lanes], u[b::lanes], v[b::lanes],
                                        w[b::lanes], t, count[0], c.max_abs_strain, lane[b, T_SETTLED], count[1] >= 1,
                                        extremes[b], failure[b]):
                        status[b] = DIVERGED
                ended = max(ended, status[b])
            if ended != RUNNING:
                return ended
        return RUNNING

    return advance
