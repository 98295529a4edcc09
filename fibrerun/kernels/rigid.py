"""The rigid limit of the chain: N free-draining elements moving as one straight body.

Elements sit at r_i = r_c + s_i p, s_i = 2 i - (N - 1), p = (sin phi, cos phi), and roll
with the body (w_i = -phi', as the no-slip condition makes them). Summing the drag on the
elements (Eqs. 2.20, 2.21) and the internal forces away, in units of a_o and t* = tG:

    C_tr u_c' = -6 pi (u_c - y_c),      C_tr v_c' = -6 pi v_c
    (C_tr S + N C_rot) phi'' = -6 pi S (phi' - cos^2 phi) - 8 pi N (phi' - 1/2),   S = N (N^2 - 1) / 3

Without inertia, phi' = (6 pi S cos^2 phi + 4 pi N) / (6 pi S + 8 pi N): Jeffery's Eq. 1.3
with r_e = sqrt((N^2 + 1) / 2). The body state (x_c, y_c, phi, u_c, v_c, phi') is 6
numbers instead of 6N; the kernel rebuilds the element positions after each step (RK4)
so that crossings, the guard and the frames are those of the chain model.
"""

from __future__ import annotations

import functools
import math

from fibrerun._jit import kernel
from fibrerun.kernels.layout import PHI, RATE, STEPS, UC, VC, XC, YC
from fibrerun.kernels.stepping import RUNNING, after_step


@kernel
def body_rates(b, out, s_sum, n, c_tr, c_rot, drag_t, drag_r, inertia):
    """Time derivative of the body state ``b`` into ``out``."""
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
def place_elements(b, x, y, theta, u, v, w, phi0, inertia):
    """Element positions and velocities of the body state (element 1 at s = -(N-1))."""
    n = x.size
    sp, cp = math.sin(b[PHI]), math.cos(b[PHI])
    rate = b[RATE]
    uc, vc = (b[UC], b[VC]) if inertia else (b[YC], 0.0)
    for i in range(n):
        s = 2.0 * i - (n - 1.0)
        x[i] = b[XC] + s * sp
        y[i] = b[YC] + s * cp
        theta[i] = -(b[PHI] - phi0)
        u[i] = uc + rate * s * cp
        v[i] = vc - rate * s * sp
        w[i] = -rate


@functools.cache
def make_rigid_advance(inertia: bool):
    """RK4 on the body state, same signature and return codes as the chain kernels; the body
    state lives in ``history[0, :6]`` (the rate ``phi'`` of the overdamped body is recomputed)."""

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
            body_rates(b, k1, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia)
            for j in range(6):
                tmp[j] = b[j] + 0.5 * h * k1[j]
            body_rates(tmp, k2, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia)
            for j in range(6):
                tmp[j] = b[j] + 0.5 * h * k2[j]
            body_rates(tmp, k3, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia)
            for j in range(6):
                tmp[j] = b[j] + h * k3[j]
            body_rates(tmp, k4, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia)
            for j in range(6):
                b[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            if not inertia:
                body_rates(b, k1, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia)
                b[RATE] = k1[PHI]
            place_elements(b, x, y, theta, u, v, w, phi0, inertia)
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
