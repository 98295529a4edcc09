"""The ``thesis`` integrator: Wherrett's explicit scheme (Sec. 2.3.2, listing App. F).

One step of length dt, in the listing's order:

1. bond normals and lengths (Eq. 2.10); spring forces (2.9); bending torques (2.12);
2. explicit Euler velocity update from drag, springs and bending (2.27-2.29, 2.39);
3. tangential no-slip impulse from the (N-1) tridiagonal system (2.24, App. D);
4. optional angular-correction torque (2.26);
5. trapezoidal position update ``x += (u_old + u_new) dt / 2`` (2.40).

Linear stability needs dt below about 6/k_el (the drag-damped axial spring mode; C_tr
cancels), so Trial 3(a), k_el = 2e6, blows up above dt = 3e-6.

``make_thesis_advance`` returns a kernel compiled for exactly the effects a scene calls
for: the switches are closure constants, so Numba removes the code of an effect that is
off, and the on-disk cache keeps one entry per combination.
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

# Rows of the state array (6, N).
X, Y, THETA, U, V, W = range(6)
N_STATE = 6

# Rows of the work array (N_WORK, N + 1): padded bond arrays, then solver and old-velocity rows.
NX, NY, LENGTH, FS, TB, FT, TG, SUB, DIAG, SUP, U0, V0, W0 = range(13)
N_WORK = 13


@functools.cache
def make_thesis_advance(
    drag: bool, stretching: bool, bending: bool, no_slip: bool, correction: bool, listing_solver: bool
):
    """Compile the thesis-scheme advance kernel for one combination of effects.

    The kernel ``advance(state, history, ks, kb, alpha, npi, work, system, c, orient, counters,
    crossing_t, crossing_defl, extremes, failure, n_steps, t_stop)`` takes at most ``n_steps`` steps
    and returns RUNNING, STOPPED (phi reached ``c.stop_angle``) or DIVERGED (the guard
    fired). ``ks``, ``kb``, ``alpha``, ``npi`` are padded per-bond arrays; ``counters`` is
    ``[step, quarter turns, steps of history]``. ``history`` and ``system`` serve the
    implicit schemes and are not used here.
    """

    @kernel
    def advance(state, history, ks, kb, alpha, npi, work, system, c, orient, counters, crossing_t, crossing_defl,
                extremes, failure, n_steps, t_stop):
        x = state[X]
        y = state[Y]
        theta = state[THETA]
        u = state[U]
        v = state[V]
        w = state[W]
        n = x.size
        nx = work[NX]
        ny = work[NY]
        length = work[LENGTH]
        fs = work[FS]
        tb = work[TB]
        ft = work[FT]
        tg = work[TG]
        sub = work[SUB][: n - 1]
        diag = work[DIAG][: n - 1]
        sup = work[SUP][: n - 1]
        rhs = ft[1:n]
        u0 = work[U0]
        v0 = work[V0]
        w0 = work[W0]
        half_dt = 0.5 * c.dt
        for _ in range(n_steps):
            bond_frames(x, y, nx, ny, length)
            if stretching:
                spring_forces(length, ks, fs)
            if bending:
                bending_torques(theta, kb, tb)
            for i in range(n):
                u0[i] = u[i]
                v0[i] = v[i]
                w0[i] = w[i]
            explicit_velocity_update(y, u, v, w, nx, ny, fs, tb, c.drag_t, c.drag_r, c.dt_ctr, c.dt_crot, drag)
            if no_slip:
                noslip_system(u, v, w, nx, ny, c.inv_ctr, c.inv_crot, sub, diag, sup, rhs)
                if listing_solver:
                    solve_listing(sub, diag, sup, rhs)
                else:
                    solve_exact(sub, diag, sup, rhs)
                apply_tangential_impulse(u, v, w, nx, ny, ft, c.inv_ctr, c.inv_crot)
            if correction:
                angular_correction(x, y, theta, w, alpha, npi, tg, c.kg, c.dt, c.pi)
            for i in range(n):
                x[i] += (u0[i] + u[i]) * half_dt
                y[i] += (v0[i] + v[i]) * half_dt
                theta[i] += (w0[i] + w[i]) * half_dt
            # stepping.after_step written out: as a call it costs 150 ns a step, half a step at N = 10
            counters[0] += 1
            t = counters[0] * c.dt
            ex = x[n - 1] - x[0]
            ey = y[n - 1] - y[0]
            first = track_quarters(ex, ey, t, c.dt, orient, counters, crossing_t)
            if first > 0:
                crossing_defl[first - 1] = chord_deflection(x, y)
            if counters[1] >= c.stop_quarters and unwrapped_orientation(ex, ey, counters[1]) >= c.stop_angle:
                return STOPPED
            if counters[0] % c.monitor_every == 0:
                if check_and_record(x, y, theta, u, v, w, t, counters[0], c.max_abs_strain, c.t_settled, counters[1] >= 1,
                                    extremes, failure):
                    return DIVERGED
        return RUNNING

    return advance
