"""One step of the linearly implicit schemes (``li-euler``, ``li-bdf2``) for the chain in 3-D
(``fibrerun.kernels.implicit`` in the plane, whose loop, adaptive stepping and guard call it).

The same model and linearisation as in the plane, with the 3-D forces of
``fibrerun.kernels.bonds3d``: per element the unknowns are [w (3), V (3), f_1, f_2 (, f_n)],
the angular velocity, the velocity and the no-slip forces of the contact after it in the
tangent basis (t1, t2) (and the axial force of an inextensible bond), so the matrix is block
tridiagonal with S x S blocks (stride S = 8 or 9; ``fibrerun.kernels.blocks``): O(N S^3) work. For element i, with
``hh`` and ``gamma`` as in the plane and g the flow's gradient:

    (gamma C_tr / h + 6 pi) V_i - 6 pi hh g V_i - hh (J V)_i - (B f)_i = inertia + 6 pi g r*_i + F^s_i(r*)
    (gamma C_rot / h + 8 pi) w_i - hh (K w)_i - (B f)_w,i = inertia + 8 pi Omega + T^b_i(q*)
    t_a . (V_k - V_k-1) - (n x t_a) . (w_k + w_k-1) = 0, a = 1, 2 (no slip, Eq. 2.24)

K the bending Jacobian (``bending_jacobian_3d``). Positions follow as r = r* + hh V and
orientations as q = exp(hh w) q*, with r* = r_n or (4 r_n - r_n-1) / 3 and q* its rotation
analogue, ``exp(4/3 log(q_n q_n-1^-1)) q_n-1`` (in the plane, theta* = (4 theta_n -
theta_n-1) / 3 to rounding). The no-slip rows use the bond frames at the predicted end of
the step, as in the plane, and so does the mobility with ``hydrodynamic_interaction``.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from fibrerun._jit import inlined_kernel, kernel
from fibrerun.kernels.blocks import block_add, block_storage, block_system, identity_rows, make_block_solve
from fibrerun.kernels.bonds import spring_force, spring_stiffness
from fibrerun.kernels.bonds3d import bending_jacobian_3d, bending_torque_3d, tangent_basis
from fibrerun.kernels.contacts import C_DVV, C_DVW, C_DWW, C_FX, C_K, C_KU, C_TX, SYMMETRIC
from fibrerun.kernels.hydrodynamics import interaction_size, solve_interacting
from fibrerun.kernels.layout import (
    I3_CONTACT,
    I3_CX,
    I3_CY,
    I3_CZ,
    I3_DX,
    I3_DY,
    I3_DZ,
    I3_LEN,
    I3_NX,
    I3_NY,
    I3_NZ,
    I3_PX,
    I3_PY,
    I3_PZ,
    I3_QW,
    I3_QX,
    I3_QY,
    I3_QZ,
    I3_T1X,
    I3_T1Y,
    I3_T1Z,
    I3_T2X,
    I3_T2Y,
    I3_T2Z,
    I3_XS,
    I3_YS,
    I3_ZS,
    PX,
    QW,
    QX,
    QY,
    QZ,
    VX,
    WX,
)
from fibrerun.kernels.loads import loaded as is_loaded
from fibrerun.kernels.loads import make_element_load
from fibrerun.kernels.rotation import element_axis, half_turn_libm, turned
from fibrerun.kernels.stepping import copy_rows, flow_now_3d


def stride_3d(inextensible: bool) -> int:
    """Unknowns per element in 3-D: V, w, two tangential forces, and the axial one if constrained."""
    return 9 if inextensible else 8


def system_size_3d(elements: int, inextensible: bool, interaction: bool = False, stresslets: bool = False) -> int:
    """Length of the flat array holding the blocks, the right-hand side, and with
    ``interaction`` the dense solve's work, in 3-D."""
    s = stride_3d(inextensible)
    return block_storage(elements, s) + (interaction_size(s * elements, elements, stresslets) if interaction else 0)


@kernel
def _rotation_vector(qw, qx, qy, qz, pw, px, py, pz):
    """The rotation vector of q p^-1 (the turn from p to q), the shorter way round."""
    w = qw * pw + qx * px + qy * py + qz * pz
    x = -qw * px + qx * pw - qy * pz + qz * py
    y = -qw * py + qy * pw - qz * px + qx * pz
    z = -qw * pz + qz * pw - qx * py + qy * px
    if w < 0.0:
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    if s == 0.0:
        return 0.0, 0.0, 0.0
    f = 2.0 * math.atan2(s, w) / s
    return f * x, f * y, f * z


@kernel
def _turn(qw, qx, qy, qz, ax, ay, az):
    """q turned by the rotation vector a, of any size."""
    cw, sinc = half_turn_libm(0.25 * (ax * ax + ay * ay + az * az))
    return turned(qw, qx, qy, qz, ax, ay, az, cw, sinc)


@inlined_kernel
def add_contact_loads(ab, rhs, size, b, work, i, hh):
    """Element i's contact loads (``work`` rows from I3_CONTACT, ``fibrerun.kernels.contacts``)
    in its rows of the system, unknowns [w, V] from b: the force, hh k n n v_j (the partners'
    motion) and the torque on the right, and on the left hh k n n (r = r* + hh V) and the
    friction's damping [[D_VV, -[a]x], [[a]x, D_ww]]."""
    for r in range(3):
        rhs[b + 3 + r] += work[I3_CONTACT + C_FX + r, i] + hh * work[I3_CONTACT + C_KU + r, i]
        rhs[b + r] += work[I3_CONTACT + C_TX + r, i]
    for q in range(6):
        r, col = SYMMETRIC[q]
        kv = hh * work[I3_CONTACT + C_K + q, i] + work[I3_CONTACT + C_DVV + q, i]
        kw = work[I3_CONTACT + C_DWW + q, i]
        block_add(ab, size, b + 3 + r, b + 3 + col, kv)
        block_add(ab, size, b + r, b + col, kw)
        if r != col:
            block_add(ab, size, b + 3 + col, b + 3 + r, kv)
            block_add(ab, size, b + col, b + r, kw)
    ax, ay, az = work[I3_CONTACT + C_DVW, i], work[I3_CONTACT + C_DVW + 1, i], work[I3_CONTACT + C_DVW + 2, i]
    for r, col, value in ((0, 1, -az), (0, 2, ay), (1, 0, az), (1, 2, -ax), (2, 0, -ay), (2, 1, ax)):
        block_add(ab, size, b + 3 + r, b + col, -value)
        block_add(ab, size, b + r, b + 3 + col, value)


@functools.cache
def make_implicit_step_3d(bdf2: bool, switches, oscillating: bool):
    """Compile one step of the 3-D linearly implicit schemes for one combination of
    ``switches`` (``fibrerun.physics.capabilities.Switches``; all effects but the angular
    correction act here) and flow, in the form ``fibrerun.kernels.advance.make_advance``
    loops over.

    ``step(state, history, ks, kb, work, system, c, h, t_start, t_end, second_order, ratio)``
    takes one step of size h ending at t_end in place (li-bdf2's when ``second_order``;
    ``history`` then holds the state before), and returns False if the system is singular."""
    drag, inertia, stretching = switches.drag, switches.inertia, switches.stretching
    inextensible, bending, no_slip = switches.inextensible, switches.bending, switches.no_slip
    interaction, stresslets = switches.hydrodynamic_interaction, switches.stresslets
    contacts = switches.contacts
    loaded, load = is_loaded(switches), make_element_load(switches)
    S = stride_3d(inextensible)
    solve = make_block_solve(S, 6, sparse=True)
    UNKNOWNS = np.arange(6, dtype=np.int64)  # w, V
    COMPONENTS = np.array([3, 4, 5, 0, 1, 2], dtype=np.int64)  # their places in the mobility

    @kernel
    def step(state, history, ks, kb, work, system, c, h, t_start, t_end, second_order, ratio):
        n = state.shape[1]
        rest = 2.0 * c.aspect  # the bonds' rest length
        ab, rhs, dense_work = block_system(system, n, S)
        g = flow_now_3d(c, t_end, oscillating)
        hh = 2.0 * h / 3.0 if second_order else h
        gamma = 1.5 if second_order else 1.0
        mt = gamma * c.c_tr / h if inertia else 0.0
        mr = gamma * c.c_rot / h if inertia else 0.0
        dt_ = c.drag_t if drag and not interaction else 0.0
        dr_ = c.drag_r if drag and not interaction else 0.0
        jac = np.empty((2, 3, 3))
        for i in range(n):
            if second_order:
                for r in range(3):
                    work[I3_XS + r, i] = (4.0 * state[PX + r, i] - history[PX + r, i]) / 3.0
                    work[I3_PX + r, i] = 2.0 * state[PX + r, i] - history[PX + r, i]
                ax, ay, az = _rotation_vector(
                    state[QW, i], state[QX, i], state[QY, i], state[QZ, i],
                    history[QW, i], history[QX, i], history[QY, i], history[QZ, i],
                )  # fmt: skip
                f = 4.0 / 3.0
                qs = _turn(history[QW, i], history[QX, i], history[QY, i], history[QZ, i], f * ax, f * ay, f * az)
            else:
                for r in range(3):
                    work[I3_XS + r, i] = state[PX + r, i]
                    work[I3_PX + r, i] = state[PX + r, i]
                qs = (state[QW, i], state[QX, i], state[QY, i], state[QZ, i])
            work[I3_QW, i], work[I3_QX, i], work[I3_QY, i], work[I3_QZ, i] = qs
            work[I3_DX, i], work[I3_DY, i], work[I3_DZ, i] = element_axis(qs[0], qs[1], qs[2], qs[3])
        for k in range(1, n):
            ex = work[I3_XS, k] - work[I3_XS, k - 1]
            ey = work[I3_YS, k] - work[I3_YS, k - 1]
            ez = work[I3_ZS, k] - work[I3_ZS, k - 1]
            length = math.sqrt(ex * ex + ey * ey + ez * ez)
            work[I3_NX, k], work[I3_NY, k], work[I3_NZ, k], work[I3_LEN, k] = (
                ex / length, ey / length, ez / length, length,
            )  # fmt: skip
            ex = work[I3_PX, k] - work[I3_PX, k - 1]
            ey = work[I3_PY, k] - work[I3_PY, k - 1]
            ez = work[I3_PZ, k] - work[I3_PZ, k - 1]
            length = math.sqrt(ex * ex + ey * ey + ez * ez)
            cx, cy, cz = ex / length, ey / length, ez / length
            work[I3_CX, k], work[I3_CY, k], work[I3_CZ, k] = cx, cy, cz
            (
                work[I3_T1X, k], work[I3_T1Y, k], work[I3_T1Z, k], work[I3_T2X, k], work[I3_T2Y, k], work[I3_T2Z, k],
            ) = tangent_basis(cx, cy, cz)  # fmt: skip
        ab[:, :, :, :] = 0.0
        identity_rows(ab, rhs, S, S * n - S + 6, S * n)  # the last element's bond-force padding
        for i in range(n):
            b = S * i
            for r in range(3):
                for col in range(3):
                    value = -dt_ * hh * g[3 * r + col]
                    if r == col:
                        value += mt + dt_
                    if value != 0.0:
                        block_add(ab, S, b + 3 + r, b + 3 + col, value)
                block_add(ab, S, b + r, b + r, mr + dr_)
                if inertia:
                    if second_order:
                        rhs[b + 3 + r] = c.c_tr / (2.0 * h) * (4.0 * state[VX + r, i] - history[VX + r, i])
                        rhs[b + r] = c.c_rot / (2.0 * h) * (4.0 * state[WX + r, i] - history[WX + r, i])
                    else:
                        rhs[b + 3 + r] = c.c_tr / h * state[VX + r, i]
                        rhs[b + r] = c.c_rot / h * state[WX + r, i]
                else:
                    rhs[b + r] = 0.0
                    rhs[b + 3 + r] = 0.0
                rhs[b + 3 + r] += dt_ * (
                    g[3 * r] * work[I3_XS, i] + g[3 * r + 1] * work[I3_YS, i] + g[3 * r + 2] * work[I3_ZS, i]
                )
                rhs[b + r] += dr_ * g[9 + r]
            if loaded:  # at r*, explicitly
                load_force = load(c, work[I3_XS, i], work[I3_YS, i], work[I3_ZS, i])
                for r in range(3):
                    rhs[b + 3 + r] += load_force[r]
            if contacts:  # the partners' share explicit, the element's own implicit (kernels.contacts)
                add_contact_loads(ab, rhs, S, b, work, i, hh)
        for k in range(1, n):
            a = S * (k - 1)
            bb = S * k
            nvec = (work[I3_NX, k], work[I3_NY, k], work[I3_NZ, k])
            if stretching:
                ell = work[I3_LEN, k]
                fs = spring_force(ks[k], ell, rest)  # on element k along n; minus that on k-1
                s_nn, s_tt = spring_stiffness(ks[k], ell, rest)
                for r in range(3):
                    rhs[bb + 3 + r] += fs * nvec[r]
                    rhs[a + 3 + r] -= fs * nvec[r]
                    for col in range(3):
                        stiff = hh * ((s_nn - s_tt) * nvec[r] * nvec[col] + (s_tt if r == col else 0.0))
                        block_add(ab, S, a + 3 + r, a + 3 + col, stiff)
                        block_add(ab, S, a + 3 + r, bb + 3 + col, -stiff)
                        block_add(ab, S, bb + 3 + r, a + 3 + col, -stiff)
                        block_add(ab, S, bb + 3 + r, bb + 3 + col, stiff)
            if bending:
                lx, ly, lz = work[I3_DX, k - 1], work[I3_DY, k - 1], work[I3_DZ, k - 1]
                rx, ry, rz = work[I3_DX, k], work[I3_DY, k], work[I3_DZ, k]
                tq = bending_torque_3d(kb[k], lx, ly, lz, rx, ry, rz)
                bending_jacobian_3d(kb[k], lx, ly, lz, rx, ry, rz, jac)
                for r in range(3):
                    rhs[a + r] += tq[r]
                    rhs[bb + r] -= tq[r]
                    for col in range(3):
                        block_add(ab, S, a + r, a + col, -hh * jac[0, r, col])
                        block_add(ab, S, a + r, bb + col, -hh * jac[1, r, col])
                        block_add(ab, S, bb + r, a + col, hh * jac[0, r, col])
                        block_add(ab, S, bb + r, bb + col, hh * jac[1, r, col])
            for m in range(2):
                f = a + 6 + m
                if no_slip:
                    # t . (V_r - V_l) - (n x t) . (w_r + w_l), with n x t1 = t2 and n x t2 = -t1
                    t = (work[I3_T1X, k], work[I3_T1Y, k], work[I3_T1Z, k])
                    u = (work[I3_T2X, k], work[I3_T2Y, k], work[I3_T2Z, k])
                    if m == 1:
                        t, u = u, (-t[0], -t[1], -t[2])
                    for r in range(3):
                        for col, value in ((a + 3 + r, -t[r]), (a + r, -u[r]), (bb + 3 + r, t[r]), (bb + r, -u[r])):
                            block_add(ab, S, col, f, value)
                            block_add(ab, S, f, col, value)
                else:
                    block_add(ab, S, f, f, 1.0)
                rhs[f] = 0.0
            if inextensible:
                f = a + 8
                for r in range(3):
                    for col, value in ((a + 3 + r, -nvec[r]), (bb + 3 + r, nvec[r])):
                        block_add(ab, S, col, f, value)
                        block_add(ab, S, f, col, value)
                rhs[f] = (rest - work[I3_LEN, k]) / hh
        if interaction:
            gradient = np.empty((3, 3))
            spin = np.empty(3)
            for r in range(3):
                spin[r] = g[9 + r]
                for col in range(3):
                    gradient[r, col] = g[3 * r + col]
            if not solve_interacting(
                ab, rhs, UNKNOWNS, COMPONENTS, work[I3_PX, :n], work[I3_PY, :n], work[I3_PZ, :n], c.pi,
                work[I3_XS, :n], work[I3_YS, :n], work[I3_ZS, :n], gradient, spin, hh, dense_work,
                stresslets,
            ):  # fmt: skip
                return False
        elif not solve(ab, rhs):
            return False
        if bdf2:
            copy_rows(history, state)
        for i in range(n):
            b = S * i
            for r in range(3):
                state[WX + r, i] = rhs[b + r]
                state[VX + r, i] = rhs[b + 3 + r]
                state[PX + r, i] = work[I3_XS + r, i] + hh * rhs[b + 3 + r]
            state[QW, i], state[QX, i], state[QY, i], state[QZ, i] = _turn(
                work[I3_QW, i], work[I3_QX, i], work[I3_QY, i], work[I3_QZ, i],
                hh * rhs[b], hh * rhs[b + 1], hh * rhs[b + 2],
            )  # fmt: skip
        return True

    return step
