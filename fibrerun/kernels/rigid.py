"""The rigid limit of the chain: N free-draining elements moving as one straight body.

Elements sit at r_i = r_c + s_i p, s_i = 2 i - (N - 1), p = (sin phi, cos phi), and roll
with the body (w_i = -phi', as the no-slip condition makes them). Summing the drag on the
elements (Eqs. 2.20, 2.21) and the internal forces away, in units of a_o and t* = tG:

    C_tr u_c' = -6 pi (u_c - y_c),      C_tr v_c' = -6 pi v_c
    (C_tr S + N C_rot) phi'' = -6 pi S (phi' - cos^2 phi) - 8 pi N (phi' - 1/2),   S = N (N^2 - 1) / 3

Without inertia, phi' = (6 pi S cos^2 phi + 4 pi N) / (6 pi S + 8 pi N): Jeffery's Eq. 1.3
with r_e = sqrt((N^2 + 1) / 2). In a linear flow U = g x (``fibrerun.physics.flows``) the
centre feels ``-6 pi N (u_c - g x_c)`` and the overdamped body turns as Jeffery's
``phi' = -Omega + lambda q.E.p`` (E the rate of strain, Omega the fluid's spin,
q = (cos phi, -sin phi)), with ``lambda = 6 pi S / (6 pi S + 8 pi N) = (N^2 - 1) / (N^2 + 3)``.
The body state (x_c, y_c, phi, u_c, v_c, phi') is 6
numbers instead of 6N; the kernel rebuilds the element positions after each step (RK4)
so that crossings, the guard and the frames are those of the chain model.
"""

from __future__ import annotations

import functools
import math

from fibrerun._jit import kernel
from fibrerun.kernels.bonds import fluid_at
from fibrerun.kernels.layout import PHI, QUARTERS, RATE, STEPS, UC, VC, XC, YC
from fibrerun.kernels.stepping import RUNNING, after_step, count_quiet_step, flow_now, quiet_step


@kernel
def body_rates(b, out, s_sum, n, c_tr, c_rot, drag_t, drag_r, inertia, linear, g):
    """Time derivative of the body state ``b`` into ``out``: in the thesis's U = y, or with
    ``linear`` in the flow ``g = (g_xx, g_xy, g_yx, g_yy, spin)``, where the drag on the
    elements sums to a force on the centre ``-6 pi N (u_c - g x_c)`` and a clockwise torque
    ``6 pi S ((g p).q - phi') - 8 pi N (phi' + spin)``, with p = (sin phi, cos phi) and
    q = (cos phi, -sin phi) the fibre's axis and its clockwise normal."""
    if linear:
        sp, cp = math.sin(b[PHI]), math.cos(b[PHI])
        stretch = g[0] * sp * cp + g[1] * cp * cp - g[2] * sp * sp - g[3] * sp * cp  # (g p).q
        uf, vf = g[0] * b[XC] + g[1] * b[YC], g[2] * b[XC] + g[3] * b[YC]
        if inertia:
            out[XC], out[YC], out[PHI] = b[UC], b[VC], b[RATE]
            out[UC] = -drag_t * (b[UC] - uf) / c_tr
            out[VC] = -drag_t * (b[VC] - vf) / c_tr
            out[RATE] = (drag_t * s_sum * (stretch - b[RATE]) - drag_r * n * (b[RATE] + g[4])) / (
                c_tr * s_sum + n * c_rot
            )
        else:
            out[XC], out[YC] = uf, vf
            out[PHI] = (drag_t * s_sum * stretch - drag_r * n * g[4]) / (drag_t * s_sum + drag_r * n)
            out[UC] = out[VC] = out[RATE] = 0.0
        return
    cos_phi = math.cos(b[PHI])
    if inertia:
        out[XC], out[YC], out[PHI] = b[UC], b[VC], b[RATE]
        out[UC] = -drag_t * (b[UC] - b[YC]) / c_tr
        out[VC] = -drag_t * b[VC] / c_tr
        out[RATE] = (-drag_t * s_sum * (b[RATE] - cos_phi * cos_phi) - drag_r * n * (b[RATE] - 0.5)) / (
            c_tr * s_sum + n * c_rot
        )
    else:
        rate = (drag_t * s_sum * cos_phi * cos_phi + 0.5 * drag_r * n) / (drag_t * s_sum + drag_r * n)
        out[XC], out[YC], out[PHI] = b[YC], 0.0, rate
        out[UC] = out[VC] = out[RATE] = 0.0


@kernel
def place_elements(b, x, y, theta, u, v, w, phi0, inertia, linear, g):
    """Element positions and velocities of the body state (element 1 at s = -(N-1)); an
    overdamped centre moves with the fluid there."""
    n = x.size
    sp, cp = math.sin(b[PHI]), math.cos(b[PHI])
    rate = b[RATE]
    if inertia:
        uc, vc = b[UC], b[VC]
    else:
        uc, vc, _ = fluid_at(b[XC], b[YC], linear, g)
    for i in range(n):
        s = 2.0 * i - (n - 1.0)
        x[i] = b[XC] + s * sp
        y[i] = b[YC] + s * cp
        theta[i] = -(b[PHI] - phi0)
        u[i] = uc + rate * s * cp
        v[i] = vc - rate * s * sp
        w[i] = -rate


@functools.cache
def make_rigid_advance(inertia: bool, linear_flow: bool, oscillating: bool):
    """RK4 on the body state, same signature and return codes as the chain kernels; the body
    state lives in ``history[0, :6]`` (the rate ``phi'`` of the overdamped body is recomputed).
    The flow as in ``make_implicit_advance``, at each stage's time."""

    @kernel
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
        x, y, theta, u, v, w = state[0], state[1], state[2], state[3], state[4], state[5]
        n = x.size
        s_sum = n * (n * n - 1.0) / 3.0
        b = history[0, :6]
        k1, k2, k3, k4, tmp = work[0, :6], work[1, :6], work[2, :6], work[3, :6], work[4, :6]
        phi0 = history[1, 0]
        h = c.dt
        for _ in range(n_steps):
            t0 = counters[STEPS] * h
            g = flow_now(c, t0, oscillating)
            body_rates(b, k1, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia, linear_flow, g)
            for j in range(6):
                tmp[j] = b[j] + 0.5 * h * k1[j]
            g = flow_now(c, t0 + 0.5 * h, oscillating)
            body_rates(tmp, k2, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia, linear_flow, g)
            for j in range(6):
                tmp[j] = b[j] + 0.5 * h * k2[j]
            body_rates(tmp, k3, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia, linear_flow, g)
            for j in range(6):
                tmp[j] = b[j] + h * k3[j]
            g = flow_now(c, t0 + h, oscillating)
            body_rates(tmp, k4, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia, linear_flow, g)
            for j in range(6):
                b[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            if not inertia:
                body_rates(b, k1, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia, linear_flow, g)
                b[RATE] = k1[PHI]
            place_elements(b, x, y, theta, u, v, w, phi0, inertia, linear_flow, g)
            ex, ey = x[n - 1] - x[0], y[n - 1] - y[0]
            if quiet_step(ex, ey, counters[STEPS], counters[QUARTERS], c):
                count_quiet_step(ex, ey, orient, counters)
                continue
            code = after_step(
                x,
                y,
                theta,
                u,
                v,
                w,
                (counters[STEPS] + 1) * h,
                h,
                c,
                orient,
                counters,
                crossing_t,
                crossing_defl,
                extremes,
                failure,
            )
            if code != RUNNING:
                return code
        return RUNNING

    return advance
