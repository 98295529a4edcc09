"""Linearly implicit schemes: ``li-euler`` and ``li-bdf2`` (the same model as the thesis).

Each step solves one block-tridiagonal saddle-point system for the new velocities V and the contact
forces: drag, springs and bending are taken implicitly, linearised about the predicted
positions r* (Newton's first iterate), and the tangential no-slip condition (Eq. 2.24) is
imposed exactly on the new velocities. With the ``inextensible`` effect the bond springs
are replaced by a constraint holding every bond at length 2 (Sec. 3.5, Ch. 4), solved in
the same system. Without ``inertia`` the scheme integrates the overdamped limit.

For element i (dimensionless, Eqs. 2.27-2.29), with ``hh`` the position coupling and
``gamma`` the inertia weight (li-euler: h, 1; li-bdf2: 2h/3, 3/2):

    (gamma C_tr / h + 6 pi) u_i - 6 pi hh v_i - hh (J V)_x,i - (B f)_x,i = inertia + 6 pi y*_i + F^s_x,i(r*)
    (gamma C_tr / h + 6 pi) v_i           - hh (J V)_y,i - (B f)_y,i = inertia + F^s_y,i(r*)
    (gamma C_rot / h + 8 pi) w_i          - hh (K w)_i   - (B f)_w,i = inertia - 4 pi + T^b_i(theta*)
    G V = 0 (no slip), and with inextensible bonds n . (V_k - V_k-1) = (2 - l*_k) / hh

J is the spring Jacobian, K the bending one, B the contact force map and G = -B^T; the
applied loads (``fibrerun.kernels.loads``) join the right-hand side at r*. With
``hydrodynamic_interaction`` the drag terms are left out of the blocks and the momentum rows
are multiplied through by the RPY mobility (``fibrerun.kernels.hydrodynamics.interacting_system``),
taken at the positions the no-slip frames use; the system is then dense, O(N^3) a step.
Unknowns are ordered per element, [u, v, w, f_t (, f_n)], the forces those of the bond after
the element, so the matrix is block tridiagonal with S x S blocks (stride S = 4, or 5 with the
axial constraint), solved by block elimination down the chain (``fibrerun.kernels.blocks``,
which says why pivoting within each block suffices): O(N S^3) work.
Positions follow as r = r* + hh V, with r* = r_n (li-euler) or (4 r_n - r_n-1) / 3 (li-bdf2,
whose first step is li-euler). The no-slip condition and its force map use the bond normals
at the predicted end-of-step positions, r_n (li-euler) or 2 r_n - r_n-1 (li-bdf2): normals
taken at r* would be O(h) off the end of the step and cost li-bdf2 its second order.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from fibrerun._jit import inlined_kernel, kernel
from fibrerun.kernels.advance import record_singular
from fibrerun.kernels.blocks import (
    block_add,
    block_storage,
    block_system,
    block_system_lanes,
    identity_rows,
    make_block_solve,
    make_block_solve_lanes,
)
from fibrerun.kernels.bonds import (
    bending_torque,
    contact_row,
    cylinder_drag_rows,
    spring_force,
    spring_stiffness,
    strain_spin,
)
from fibrerun.kernels.geometry import bond_frames
from fibrerun.kernels.hydrodynamics import interaction_size, solve_interacting
from fibrerun.kernels.layout import (
    HISTORY_STEPS,
    LI_CLEN,
    LI_CX,
    LI_CY,
    LI_LENGTH,
    LI_NX,
    LI_NY,
    LI_PX,
    LI_PY,
    LI_THS,
    LI_XS,
    LI_YS,
    QUARTERS,
    STEPS,
)
from fibrerun.kernels.loads import loaded as is_loaded
from fibrerun.kernels.loads import make_element_load
from fibrerun.kernels.stepping import (
    DIVERGED,
    RUNNING,
    after_step,
    copy_rows,
    count_quiet_step,
    flow_now,
    quiet_step,
)


def stride(inextensible: bool) -> int:
    """Unknowns per element: u, v, w, the tangential force, and the axial one if constrained."""
    return 5 if inextensible else 4


def system_size(elements: int, inextensible: bool, interaction: bool = False, stresslets: bool = False) -> int:
    """Length of the flat array holding the blocks (``fibrerun.kernels.blocks``), the
    right-hand side, and with ``interaction`` the dense solve's work."""
    s = stride(inextensible)
    return block_storage(elements, s) + (interaction_size(s * elements, elements, stresslets) if interaction else 0)


@functools.cache
def make_plane_step(bdf2: bool, switches, linear_flow: bool, oscillating: bool, variable=False):
    """The planar step of ``make_implicit_step`` in the two parts that one fibre, or each
    lane of a batch (``make_implicit_lanes_advance``), does around its linear solve:
    ``assemble(state, history, ks, kb, work, c, h, second_order, t_new, ab, rhs)`` writes the
    step's block-tridiagonal system (Eqs. 2.27-2.29 linearised, the no-slip rows, the module's)
    into zeroed blocks ``ab`` (``fibrerun.kernels.blocks``) and ``rhs`` (a fibre's own, or views of one lane of a batch's) and
    returns hh; ``take(state, history, work, rhs, hh)`` moves the fibre to the solution. One
    source for both, so a lane's numbers are a lone fibre's, bit for bit.

    With ``variable`` (adaptive li-bdf2) a second-order step takes the variable-step BDF2
    weights for ``ratio`` w = h / h_prev: r* = ((1 + w)^2 r_n - w^2 r_n-1) / (1 + 2w),
    hh = h (1 + w) / (1 + 2w), the predicted end r_n + w (r_n - r_n-1); w = 1 is the fixed
    step's scheme (whose arithmetic the fixed-step kernels keep, ``variable`` False)."""
    drag, inertia, stretching = switches.drag, switches.inertia, switches.stretching
    inextensible, bending, no_slip = switches.inextensible, switches.bending, switches.no_slip
    interaction, elongated = switches.hydrodynamic_interaction, switches.elongated
    loaded, load = is_loaded(switches), make_element_load(switches)
    S = stride(inextensible)

    @inlined_kernel
    def assemble(state, history, ks, kb, work, c, h, second_order, t_new, ab, rhs, ratio=1.0):
        """Write the step of size h ending at t_new into the zeroed blocks ``ab`` and ``rhs``;
        returns the position coupling hh (r = r* + hh V)."""
        x, y, theta, u, v, w = state[0], state[1], state[2], state[3], state[4], state[5]
        n = x.size
        nx, ny, length = work[LI_NX], work[LI_NY], work[LI_LENGTH]
        xs, ys, ths = work[LI_XS], work[LI_YS], work[LI_THS]
        px, py = work[LI_PX], work[LI_PY]
        cx, cy, clen = work[LI_CX], work[LI_CY], work[LI_CLEN]
        dt_ = c.drag_t if drag and not interaction else 0.0
        dr_ = c.drag_r if drag and not interaction else 0.0
        rest = 2.0 * c.aspect  # the bonds' rest length
        g = flow_now(c, t_new, oscillating)
        hh = 2.0 * h / 3.0 if second_order else h
        gamma = 1.5 if second_order else 1.0
        now = before = 0.0  # the variable-step weights of r_n and r_n-1
        if variable and second_order:
            now = (1.0 + ratio) ** 2 / (1.0 + 2.0 * ratio)
            before = ratio * ratio / (1.0 + 2.0 * ratio)
            hh = h * (1.0 + ratio) / (1.0 + 2.0 * ratio)
            gamma = (1.0 + 2.0 * ratio) / (1.0 + ratio)
        mt = gamma * c.c_tr / h if inertia else 0.0
        mr = gamma * c.c_rot / h if inertia else 0.0
        for i in range(n):
            if variable and second_order:
                xs[i] = now * x[i] - before * history[0, i]
                ys[i] = now * y[i] - before * history[1, i]
                ths[i] = now * theta[i] - before * history[2, i]
            elif second_order:
                xs[i] = (4.0 * x[i] - history[0, i]) / 3.0
                ys[i] = (4.0 * y[i] - history[1, i]) / 3.0
                ths[i] = (4.0 * theta[i] - history[2, i]) / 3.0
            else:
                xs[i], ys[i], ths[i] = x[i], y[i], theta[i]
        bond_frames(xs[:n], ys[:n], nx, ny, length)
        if second_order:  # the predicted end of the step, for the no-slip frames
            for i in range(n):
                if variable:
                    px[i] = x[i] + ratio * (x[i] - history[0, i])
                    py[i] = y[i] + ratio * (y[i] - history[1, i])
                else:
                    px[i] = 2.0 * x[i] - history[0, i]
                    py[i] = 2.0 * y[i] - history[1, i]
            bond_frames(px[:n], py[:n], cx, cy, clen)
        else:
            bond_frames(x, y, cx, cy, clen)
        ge = g if linear_flow else (0.0, 1.0, 0.0, 0.0, -0.5)
        for i in range(n):
            b = S * i
            ax = ay = z00 = z01 = z11 = 0.0  # a longer element's axis and friction
            if elongated:
                th = 2.0 * theta[i] - history[2, i] if second_order else theta[i]
                if variable and second_order:
                    th = theta[i] + ratio * (theta[i] - history[2, i])
                ax, ay = -math.sin(th), math.cos(th)
                z00, z01, z11, a00, a01, a10, a11 = cylinder_drag_rows(
                    ax, ay, c.drag_parallel, c.drag_perpendicular, ge[0], ge[1], ge[2], ge[3], hh
                )
                block_add(ab, S, b, b, mt + a00)
                block_add(ab, S, b, b + 1, a01)
                block_add(ab, S, b + 1, b, a10)
                block_add(ab, S, b + 1, b + 1, mt + a11)
            elif linear_flow:
                block_add(ab, S, b, b, mt + dt_ - dt_ * hh * g[0])
                block_add(ab, S, b, b + 1, -dt_ * hh * g[1])
                block_add(ab, S, b + 1, b, -dt_ * hh * g[2])
                block_add(ab, S, b + 1, b + 1, mt + dt_ - dt_ * hh * g[3])
            else:
                block_add(ab, S, b, b, mt + dt_)
                block_add(ab, S, b, b + 1, -dt_ * hh)
                block_add(ab, S, b + 1, b + 1, mt + dt_)
            block_add(ab, S, b + 2, b + 2, mr + dr_)
            if inertia:
                if variable and second_order:  # C (V - V*) / hh, V* weighted as r*
                    rhs[b] = c.c_tr / hh * (now * u[i] - before * history[3, i])
                    rhs[b + 1] = c.c_tr / hh * (now * v[i] - before * history[4, i])
                    rhs[b + 2] = c.c_rot / hh * (now * w[i] - before * history[5, i])
                elif second_order:
                    rhs[b] = c.c_tr / (2.0 * h) * (4.0 * u[i] - history[3, i])
                    rhs[b + 1] = c.c_tr / (2.0 * h) * (4.0 * v[i] - history[4, i])
                    rhs[b + 2] = c.c_rot / (2.0 * h) * (4.0 * w[i] - history[5, i])
                else:
                    rhs[b] = c.c_tr / h * u[i]
                    rhs[b + 1] = c.c_tr / h * v[i]
                    rhs[b + 2] = c.c_rot / h * w[i]
            else:
                rhs[b] = 0.0
                rhs[b + 1] = 0.0
                rhs[b + 2] = 0.0
            if elongated:
                ux, uy = ge[0] * xs[i] + ge[1] * ys[i], ge[2] * xs[i] + ge[3] * ys[i]
                rhs[b] += z00 * ux + z01 * uy
                rhs[b + 1] += z01 * ux + z11 * uy
                rhs[b + 2] += dr_ * (ge[4] + c.strain_coupling * strain_spin(ax, ay, ge[0], ge[1], ge[2], ge[3]))
            elif linear_flow:
                rhs[b] += dt_ * (g[0] * xs[i] + g[1] * ys[i])
                rhs[b + 1] += dt_ * (g[2] * xs[i] + g[3] * ys[i])
                rhs[b + 2] += dr_ * g[4]
            else:
                rhs[b] += dt_ * ys[i]
                rhs[b + 2] -= 0.5 * dr_
            if loaded:  # at r*, explicitly
                lx, ly, _ = load(c, xs[i], ys[i], 0.0)
                rhs[b] += lx
                rhs[b + 1] += ly
        for k in range(1, n):
            a = S * (k - 1)
            bb = S * k
            ex, ey = nx[k], ny[k]
            if stretching:
                ell = length[k]
                fs = spring_force(ks[k], ell, rest)  # on element k along n; minus that on k-1
                rhs[bb] += fs * ex
                rhs[bb + 1] += fs * ey
                rhs[a] -= fs * ex
                rhs[a + 1] -= fs * ey
                s_nn, s_tt = spring_stiffness(ks[k], ell, rest)
                sxx = hh * (s_tt + (s_nn - s_tt) * ex * ex)
                sxy = hh * (s_nn - s_tt) * ex * ey
                syy = hh * (s_tt + (s_nn - s_tt) * ey * ey)
                for r0, sign in ((a, 1.0), (bb, -1.0)):
                    block_add(ab, S, r0, a, sign * sxx)
                    block_add(ab, S, r0, a + 1, sign * sxy)
                    block_add(ab, S, r0 + 1, a, sign * sxy)
                    block_add(ab, S, r0 + 1, a + 1, sign * syy)
                    block_add(ab, S, r0, bb, -sign * sxx)
                    block_add(ab, S, r0, bb + 1, -sign * sxy)
                    block_add(ab, S, r0 + 1, bb, -sign * sxy)
                    block_add(ab, S, r0 + 1, bb + 1, -sign * syy)
            if bending:
                tq = bending_torque(kb[k], ths[k - 1], ths[k])
                rhs[a + 2] += tq
                rhs[bb + 2] -= tq
                g = hh * kb[k]
                block_add(ab, S, a + 2, a + 2, g)
                block_add(ab, S, a + 2, bb + 2, -g)
                block_add(ab, S, bb + 2, a + 2, -g)
                block_add(ab, S, bb + 2, bb + 2, g)
            f = a + 3
            if no_slip:
                g0, g1, g2, g3, g4, g5 = contact_row(cx[k], cy[k], c.aspect)
                for col, val in ((a, g0), (a + 1, g1), (a + 2, g2), (bb, g3), (bb + 1, g4), (bb + 2, g5)):
                    block_add(ab, S, col, f, val)
                    block_add(ab, S, f, col, val)
                rhs[f] = 0.0
            else:
                block_add(ab, S, f, f, 1.0)
                rhs[f] = 0.0
            if inextensible:
                g_ = a + 4
                for col, val in ((a, -ex), (a + 1, -ey), (bb, ex), (bb + 1, ey)):
                    block_add(ab, S, col, g_, val)
                    block_add(ab, S, g_, col, val)
                rhs[g_] = (rest - length[k]) / hh
        identity_rows(ab, rhs, S, S * n - S + 3, S * n)  # the last element's bond-force padding
        return hh

    @inlined_kernel
    def take(state, history, work, rhs, hh):
        """Move the fibre to the solved velocities: r = r* + hh V (and keep r_n for li-bdf2)."""
        x, y, theta, u, v, w = state[0], state[1], state[2], state[3], state[4], state[5]
        xs, ys, ths = work[LI_XS], work[LI_YS], work[LI_THS]
        if bdf2:
            copy_rows(history, state)
        for i in range(x.size):
            b = S * i
            u[i], v[i], w[i] = rhs[b], rhs[b + 1], rhs[b + 2]
            x[i] = xs[i] + hh * u[i]
            y[i] = ys[i] + hh * v[i]
            theta[i] = ths[i] + hh * w[i]

    return assemble, take


@functools.cache
def make_implicit_step(bdf2: bool, switches, linear_flow: bool, oscillating: bool):
    """Compile one planar step of li-euler or li-bdf2 (``bdf2``) for one combination of
    ``switches`` (a ``fibrerun.physics.capabilities.Switches``; all effects but the angular
    correction act here) and flow (the thesis's U = y, or with ``linear_flow`` the scene's
    linear flow ``g``, modulated in time if ``oscillating``, taken at the end of the step: drag
    ``-6 pi (u - g r)`` with r = r* + hh V enters the matrix as ``6 pi (1 - hh g)`` and the
    right-hand side as ``6 pi g r*``), in the form ``fibrerun.kernels.advance.make_advance``
    loops over: ``step(state, history, ks, kb, work, system, c, h, t_start, t_end,
    second_order, ratio)``. ``system`` holds the blocks, the right-hand side and with
    hydrodynamic interaction the dense solve's work (``system_size``); False if it is singular.

    With ``switches.adaptive`` li-bdf2 takes variable-step weights (``make_plane_step``).
    With ``switches.elongated`` the elements are cylinders of aspect alpha = ``c.aspect``
    (issue 15): their drag is ``Z (V - U)`` with Z anisotropic about the element's axis p
    (``bonds.cylinder_drag_rows``, taken at the orientation the no-slip frames use), their
    rotation ``-zeta_r (w - Omega - lambda (p x E p)_z)`` with the element's own Jeffery
    lambda (``c.strain_coupling``), and bonds, contacts and the guard read lengths in alpha.
    """
    assemble, take = make_plane_step(bdf2, switches, linear_flow, oscillating, switches.adaptive and bdf2)
    interaction, stresslets = switches.hydrodynamic_interaction, switches.stresslets
    S = stride(switches.inextensible)
    solve = make_block_solve(S, 3)
    UNKNOWNS = np.array([0, 1, 2], dtype=np.int64)  # u, v, w
    COMPONENTS = np.array([0, 1, 5], dtype=np.int64)  # V_x, V_y, w_z of the mobility

    @inlined_kernel
    def step(state, history, ks, kb, work, system, c, h, t_start, t_end, second_order, ratio):
        n = state.shape[1]
        ab, rhs, dense_work = block_system(system, n, S)
        ab[:, :, :, :] = 0.0
        hh = assemble(state, history, ks, kb, work, c, h, second_order, t_end, ab, rhs, ratio)
        if interaction:
            gradient = np.zeros((3, 3))
            spin = np.zeros(3)
            zeros = np.zeros(n)
            gr = flow_now(c, t_end, oscillating) if linear_flow else (0.0, 1.0, 0.0, 0.0, -0.5)
            gradient[0, 0], gradient[0, 1], gradient[1, 0], gradient[1, 1], spin[2] = gr
            mx, my = (work[LI_PX], work[LI_PY]) if second_order else (state[0], state[1])
            if not solve_interacting(
                ab, rhs, UNKNOWNS, COMPONENTS, mx[:n], my[:n], zeros, c.pi, work[LI_XS, :n], work[LI_YS, :n],
                zeros, gradient, spin, hh, dense_work, stresslets,
            ):  # fmt: skip
                return False
        elif not solve(ab, rhs):
            return False
        take(state, history, work, rhs, hh)
        return True

    return step


@functools.cache
def make_implicit_lanes_advance(bdf2: bool, switches, linear_flow: bool, oscillating: bool):
    """Compile the fixed-step planar advance of ``make_implicit_step`` for a batch of B
    fibres of one N and one time step (stiffness, inertia and stops may differ), as the
    thesis scheme batches its fibres: each step assembles every running fibre's system
    (``make_plane_step``) into lane l of one lane-minor set of blocks, solves all B at once
    (``make_block_solve_lanes``, a vector across the fibres) and moves each fibre on. A fibre's
    numbers are those of its lone run, bit for bit.

    It takes ``(motion, bonds, scratch, consts, log, status, n_steps)``: the lone kernel's
    records (``fibrerun.kernels.records``) with every array stacked on a first axis B,
    ``consts`` a tuple of the B fibres' ``StepConstants``, ``scratch.system`` the blocks
    (N, 3, S, S, B) then the right-hand sides (N S, B) flat, and ``status`` (B,) the fibres'
    codes. It steps the fibres whose status is RUNNING, at most ``n_steps`` times, and returns
    once one of them ends.
    """
    assemble, take = make_plane_step(bdf2, switches, linear_flow, oscillating)
    S = stride(switches.inextensible)
    solve = make_block_solve_lanes(S, 3)

    @kernel
    def advance(motion, bonds, scratch, consts, log, status, n_steps):
        state, history, ks, kb, work, system = (
            motion.state,
            motion.history,
            bonds.ks,
            bonds.kb,
            scratch.work,
            scratch.system,
        )
        orient, counters, crossing_t, crossing_defl, extremes, failure = log
        lanes, _, n = state.shape
        ab, rhs = block_system_lanes(system, n, S, lanes)
        hh = np.zeros(lanes)
        solved = np.ones(lanes, dtype=np.bool_)
        for _ in range(n_steps):
            ab[:, :, :, :, :] = 0.0
            for lane in range(lanes):
                if status[lane] == RUNNING:
                    c = consts[lane]
                    step = counters[lane, STEPS] + 1
                    second_order = bdf2 and counters[lane, HISTORY_STEPS] > 0
                    hh[lane] = assemble(
                        state[lane], history[lane], ks[lane], kb[lane], work[lane], c, c.dt, second_order,
                        step * c.dt, ab[:, :, :, :, lane], rhs[:, lane],
                    )  # fmt: skip
                else:  # an ended fibre's lane solves the identity: finite, and ignored
                    identity_rows(ab[:, :, :, :, lane], rhs[:, lane], S, 0, S * n)
            solve(ab, rhs, solved)
            ended = False
            for lane in range(lanes):
                if status[lane] != RUNNING:
                    continue
                c = consts[lane]
                t = (counters[lane, STEPS] + 1) * c.dt
                if not solved[lane]:
                    record_singular(failure[lane], t, counters[lane, STEPS] + 1)
                    status[lane] = DIVERGED
                    ended = True
                    continue
                fibre = state[lane]
                take(fibre, history[lane], work[lane], rhs[:, lane], hh[lane])
                counters[lane, HISTORY_STEPS] += 1
                x, y = fibre[0], fibre[1]
                ex, ey = x[x.size - 1] - x[0], y[y.size - 1] - y[0]
                if quiet_step(ex, ey, counters[lane, STEPS], counters[lane, QUARTERS], c):
                    count_quiet_step(ex, ey, orient[lane], counters[lane])
                    continue
                code = after_step(
                    x, y, fibre[2], fibre[3], fibre[4], fibre[5], t, c.dt, c, orient[lane],
                    counters[lane], crossing_t[lane], crossing_defl[lane], extremes[lane], failure[lane],
                )  # fmt: skip
                if code != RUNNING:
                    status[lane] = code
                    ended = True
            if ended:
                return

    return advance
