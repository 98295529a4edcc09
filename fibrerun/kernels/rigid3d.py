"""The rigid limit of the chain in three dimensions: N free-draining elements moving as one
straight body of axis p (``fibrerun.kernels.rigid`` in the plane).

Elements sit at r_i = r_c + s_i p, s_i = 2 i - (N - 1), and roll with the body: each spins at
the body's angular velocity w (across p; twist-free elements take the fluid's spin about
p). Summing the drag on the elements in a linear flow U = g x, with the fluid's spin Omega
and S = sum s_i^2 = N (N^2 - 1) / 3, in units of a_o and t* = tG:

    N C_tr r_c'' = -6 pi N (r_c' - g r_c)
    (C_tr S + N C_rot) w' = -6 pi S (w - p x g p) - 8 pi N (w - Omega_perp),    p' = w x p

with Omega_perp the fluid's spin across p. Without inertia ``w = (6 pi S p x g p + 8 pi N
Omega_perp) / (6 pi S + 8 pi N)`` and p' = w x p is Jeffery's equation (Eq. 1.3 in 3-D),
``p' = Omega x p + lambda (E p - (p.E p) p)``, ``lambda = (N^2 - 1) / (N^2 + 3)``, the planar
model's. RK4 on the body state (12 numbers), p renormalised and w kept across p after each
step; the element positions are rebuilt after each step for crossings, guard and frames.
"""

from __future__ import annotations

import functools
import math

from fibrerun._jit import kernel
from fibrerun.kernels.bonds import fluid_at_3d
from fibrerun.kernels.layout import (
    BOX,
    BOY,
    BOZ,
    BPX,
    BPY,
    BPZ,
    BUC,
    BVC,
    BWC,
    BXC,
    BYC,
    BZC,
    N_BODY_3D,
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
)
from fibrerun.kernels.rotation import quaternion_from_axis
from fibrerun.kernels.stepping import RUNNING, after_step, count_quiet_step, flow_now_3d, quiet_step


@kernel
def body_angular_velocity(b, s_sum, n, drag_t, drag_r, inertia, g):
    """The body's angular velocity w (its state's, or without inertia the overdamped one),
    the fluid's spin across p, and the fluid's spin along p."""
    px, py, pz = b[BPX], b[BPY], b[BPZ]
    gpx, gpy, gpz = fluid_at_3d(px, py, pz, g)  # g p
    sx, sy, sz = py * gpz - pz * gpy, pz * gpx - px * gpz, px * gpy - py * gpx  # p x g p
    along = g[9] * px + g[10] * py + g[11] * pz
    ox, oy, oz = g[9] - along * px, g[10] - along * py, g[11] - along * pz
    if inertia:
        return b[BOX], b[BOY], b[BOZ], sx, sy, sz, ox, oy, oz, along
    a = drag_t * s_sum
    r = drag_r * n
    inv = 1.0 / (a + r)
    return (a * sx + r * ox) * inv, (a * sy + r * oy) * inv, (a * sz + r * oz) * inv, sx, sy, sz, ox, oy, oz, along


@kernel
def body_rates_3d(b, out, s_sum, n, c_tr, c_rot, drag_t, drag_r, inertia, g):
    """Time derivative of the 3-D body state ``b`` into ``out`` (see the module)."""
    wx, wy, wz, sx, sy, sz, ox, oy, oz, _ = body_angular_velocity(b, s_sum, n, drag_t, drag_r, inertia, g)
    ux, uy, uz = fluid_at_3d(b[BXC], b[BYC], b[BZC], g)
    px, py, pz = b[BPX], b[BPY], b[BPZ]
    out[BPX], out[BPY], out[BPZ] = wy * pz - wz * py, wz * px - wx * pz, wx * py - wy * px
    if inertia:
        out[BXC], out[BYC], out[BZC] = b[BUC], b[BVC], b[BWC]
        out[BUC] = -drag_t * (b[BUC] - ux) / c_tr
        out[BVC] = -drag_t * (b[BVC] - uy) / c_tr
        out[BWC] = -drag_t * (b[BWC] - uz) / c_tr
        a = drag_t * s_sum
        r = drag_r * n
        inv = 1.0 / (c_tr * s_sum + n * c_rot)
        out[BOX] = (-a * (wx - sx) - r * (wx - ox)) * inv
        out[BOY] = (-a * (wy - sy) - r * (wy - oy)) * inv
        out[BOZ] = (-a * (wz - sz) - r * (wz - oz)) * inv
    else:
        out[BXC], out[BYC], out[BZC] = ux, uy, uz
        for j in range(BUC, N_BODY_3D):
            out[j] = 0.0


@kernel
def settle_body(b, s_sum, n, drag_t, drag_r, inertia, g):
    """After a step: p back to unit length, w back across p (the overdamped w recomputed)."""
    px, py, pz = b[BPX], b[BPY], b[BPZ]
    inv = 1.0 / math.sqrt(px * px + py * py + pz * pz)
    b[BPX], b[BPY], b[BPZ] = px * inv, py * inv, pz * inv
    wx, wy, wz = body_angular_velocity(b, s_sum, n, drag_t, drag_r, inertia, g)[:3]
    along = wx * b[BPX] + wy * b[BPY] + wz * b[BPZ]
    b[BOX], b[BOY], b[BOZ] = wx - along * b[BPX], wy - along * b[BPY], wz - along * b[BPZ]
    if not inertia:
        b[BUC], b[BVC], b[BWC] = fluid_at_3d(b[BXC], b[BYC], b[BZC], g)


@kernel
def place_elements_3d(b, state, g):
    """Element positions, orientations and velocities of the body state (element 1 at
    s = -(N-1)); each element spins at w plus the fluid's spin about p."""
    n = state.shape[1]
    px, py, pz = b[BPX], b[BPY], b[BPZ]
    wx, wy, wz = b[BOX], b[BOY], b[BOZ]
    along = g[9] * px + g[10] * py + g[11] * pz
    qw, qx, qy, qz = quaternion_from_axis(px, py, pz)
    cx, cy, cz = wy * pz - wz * py, wz * px - wx * pz, wx * py - wy * px  # w x p
    for i in range(n):
        s = 2.0 * i - (n - 1.0)
        state[PX, i], state[PY, i], state[PZ, i] = b[BXC] + s * px, b[BYC] + s * py, b[BZC] + s * pz
        state[QW, i], state[QX, i], state[QY, i], state[QZ, i] = qw, qx, qy, qz
        state[VX, i], state[VY, i], state[VZ, i] = b[BUC] + s * cx, b[BVC] + s * cy, b[BWC] + s * cz
        state[WX, i], state[WY, i], state[WZ, i] = wx + along * px, wy + along * py, wz + along * pz


@functools.cache
def make_rigid3d_advance(inertia: bool, oscillating: bool):
    """RK4 on the 3-D body state in ``history[0, :N_BODY_3D]``; the signature and return codes
    of the chain kernels (``make_implicit_advance``), the flow at each stage's time."""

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
        n = state.shape[1]
        s_sum = n * (n * n - 1.0) / 3.0
        b = history[0, :N_BODY_3D]
        k1, k2, k3, k4 = work[0, :N_BODY_3D], work[1, :N_BODY_3D], work[2, :N_BODY_3D], work[3, :N_BODY_3D]
        tmp = work[4, :N_BODY_3D]
        x, y, z, qw = state[PX], state[PY], state[PZ], state[QW]
        u, v, vz, wy, wz = state[VX], state[VY], state[VZ], state[WY], state[WZ]
        h = c.dt
        for _ in range(n_steps):
            t0 = counters[STEPS] * h
            g = flow_now_3d(c, t0, oscillating)
            body_rates_3d(b, k1, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia, g)
            for j in range(N_BODY_3D):
                tmp[j] = b[j] + 0.5 * h * k1[j]
            g = flow_now_3d(c, t0 + 0.5 * h, oscillating)
            body_rates_3d(tmp, k2, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia, g)
            for j in range(N_BODY_3D):
                tmp[j] = b[j] + 0.5 * h * k2[j]
            body_rates_3d(tmp, k3, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia, g)
            for j in range(N_BODY_3D):
                tmp[j] = b[j] + h * k3[j]
            g = flow_now_3d(c, t0 + h, oscillating)
            body_rates_3d(tmp, k4, s_sum, n, c.c_tr, c.c_rot, c.drag_t, c.drag_r, inertia, g)
            for j in range(N_BODY_3D):
                b[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            settle_body(b, s_sum, n, c.drag_t, c.drag_r, inertia, g)
            place_elements_3d(b, state, g)
            ex, ey = x[n - 1] - x[0], y[n - 1] - y[0]
            if quiet_step(ex, ey, counters[STEPS], counters[QUARTERS], c):
                count_quiet_step(ex, ey, orient, counters)
                continue
            code = after_step(
                x, y, qw, u, v, wz, (counters[STEPS] + 1) * h, h, c, orient, counters, crossing_t, crossing_defl,
                extremes, failure, z, vz, wy,
            )  # fmt: skip
            if code != RUNNING:
                return code
        return RUNNING

    return advance
