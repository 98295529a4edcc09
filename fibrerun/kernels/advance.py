"""The one outer loop of every one-fibre scheme: a compiled step, advanced by fixed or
adaptive steps, with the crossings, the stop rules and the guard after each.

A scheme provides one step, ``step(state, history, ks, kb, work, system, c, h, t_start,
t_end, second_order, ratio)``, the arrays of the records (``fibrerun.kernels.records``): it
moves the fibre by one step of size h from t_start to t_end in place and returns False if it
could not (a singular system). ``second_order`` and ``ratio`` concern multistep schemes
(li-bdf2: whether the state before is there, and the step's size over the last one); the
others ignore them. ``make_advance`` compiles the loop around it once per (step, space,
adaptivity).

A step that Numba inlines indexes its 2-D arrays by row (``state[PX, i]``) and makes no views:
an inlined call counts a reference up and down for every array it makes, unless its body is
simple enough to prove the pair useless, and the 3-D thesis step with its 40 row views ran
1.2 to 1.8 times slower than with none.
"""

from __future__ import annotations

import functools

import numpy as np

from fibrerun._jit import fused_kernel, inlined_kernel, kernel
from fibrerun.kernels.layout import (
    HISTORY_STEPS,
    ORIENT_H,
    ORIENT_H_LAST,
    ORIENT_T,
    PZ,
    QUARTERS,
    QW,
    QZ,
    REJECTED,
    STEPS,
    VX,
    VY,
    VZ,
    WY,
    WZ,
)
from fibrerun.kernels.stepping import DIVERGED, RUNNING, after_step, copy_rows, count_quiet_step, quiet_step

SINGULAR = 3.0  # failure quantity: the step could not be taken (a singular linear system)


@inlined_kernel
def record_singular(failure, t, step):
    """A divergence's record (``failure``) for a step that could not be taken."""
    failure[0] = t
    failure[1] = step
    failure[2] = 0.0
    failure[3] = 0.0
    failure[4] = SINGULAR


@functools.cache
def make_advance(step, space3d: bool, adaptive: bool = False, multistep: bool = False, fused: bool = False):
    """Compile the advance kernel of ``step`` (see the module): ``advance(motion, bonds,
    scratch, c, log, n_steps, t_stop)`` takes at most ``n_steps`` steps of ``c.dt`` and
    returns RUNNING, or the code of the step that ended the run (``stepping``: STOPPED once
    phi passes the stop angle, DIVERGED when the guard fires or a step fails). A state
    (N_SPACE, N) with ``space3d``, else (N_STATE, N). ``fused``: compiled with fused
    multiply-adds (``fibrerun._jit.fused_kernel``), for a step a test shows them harmless in.

    With ``adaptive`` the step size is controlled by step doubling: one step of h against two
    of h/2; the difference estimates the local error of the finer result, which is accepted
    when the difference in positions is below ``c.tol`` fibre lengths: a one-step scheme's
    result extrapolated (2 fine - coarse, one order up), a ``multistep`` scheme's (li-bdf2,
    variable steps) as it is. The kernel then advances to ``t_stop``; ``counters[REJECTED]``
    counts rejected steps and ``orient[ORIENT_T]``, ``orient[ORIENT_H]`` hold t and the next h.
    """

    def advance(motion, bonds, scratch, c, log, n_steps, t_stop):
        state, history = motion.state, motion.history
        ks, kb = bonds.ks, bonds.kb
        work, system = scratch.work, scratch.system
        orient, counters, crossing_t, crossing_defl, extremes, failure = log
        x, y = state[0], state[1]
        n = x.size

        def one_step(h, second_order, t_start, t_end, ratio):
            if not step(state, history, ks, kb, work, system, c, h, t_start, t_end, second_order, ratio):
                return False
            counters[HISTORY_STEPS] += 1
            return True

        def after(t, h):
            """``after_step`` of the step that ended at t, in the plane or in 3-D (its rows:
            the z rows, one quaternion row for the angle)."""
            ex, ey = x[n - 1] - x[0], y[n - 1] - y[0]
            if quiet_step(ex, ey, counters[STEPS], counters[QUARTERS], c):
                count_quiet_step(ex, ey, orient, counters)
                return RUNNING
            if space3d:
                return after_step(
                    x, y, state[QW], state[VX], state[VY], state[WZ], t, h, c, orient, counters, crossing_t,
                    crossing_defl, extremes, failure, state[PZ], state[VZ], state[WY],
                )  # fmt: skip
            return after_step(
                x, y, state[2], state[3], state[4], state[5], t, h, c, orient, counters, crossing_t, crossing_defl,
                extremes, failure,
            )  # fmt: skip

        def growth(err):
            """The step's factor (with a margin of 0.9) for an error estimate err (1: at the
            tolerance), before its bounds: one step against two halves differs by O(h^2) for
            li-euler (then extrapolated to second order), by O(h^3) for li-bdf2 (whose finer
            result is kept)."""
            return 0.9 * err ** (-1.0 / 3.0) if multistep else 0.9 / np.sqrt(err)

        def fail_singular(t):
            record_singular(failure, t, counters[STEPS] + 1)
            return DIVERGED

        if not adaptive:
            for _ in range(n_steps):
                steps = counters[STEPS]
                t_end = (steps + 1) * c.dt
                if not one_step(c.dt, multistep and counters[HISTORY_STEPS] > 0, steps * c.dt, t_end, 1.0):
                    return fail_singular(t_end)
                code = after(t_end, c.dt)
                if code != RUNNING:
                    return code
            return RUNNING

        start = np.empty_like(state)
        coarse = np.empty_like(state)
        history0 = np.empty_like(history)
        t = orient[ORIENT_T]
        h = orient[ORIENT_H]
        scale = 1.0 / (c.tol * 2.0 * c.aspect * n)
        while t < t_stop - 1e-12 * max(1.0, t_stop):
            h = min(h, t_stop - t)
            copy_rows(start, state)
            copy_rows(history0, history)
            second = multistep and counters[HISTORY_STEPS] > 0
            last = orient[ORIENT_H_LAST]
            # one step of h, then two of h/2 from the same start, through one call site: Numba
            # inlines the step at each site, and three copies took half again the compile time
            for part in range(3):
                if part == 0:
                    size, bdf2, t0, t1, ratio = h, second, t, t + h, h / last
                elif part == 1:
                    size, bdf2, t0, t1, ratio = 0.5 * h, second, t, t + 0.5 * h, 0.5 * h / last
                else:
                    size, bdf2, t0, t1, ratio = 0.5 * h, multistep, t + 0.5 * h, t + h, 1.0
                if not one_step(size, bdf2, t0, t1, ratio):
                    return fail_singular(t + h)
                if part == 0:
                    copy_rows(coarse, state)
                    copy_rows(state, start)
                    copy_rows(history, history0)
            err = 0.0
            for i in range(n):
                err = max(err, abs(x[i] - coarse[0, i]), abs(y[i] - coarse[1, i]))
                if space3d:
                    err = max(err, abs(state[PZ, i] - coarse[PZ, i]))
            err *= scale
            if err <= 1.0:
                for r in range(state.shape[0] if not multistep else 0):
                    for i in range(n):
                        state[r, i] = 2.0 * state[r, i] - coarse[r, i]
                orient[ORIENT_H_LAST] = 0.5 * h
                if space3d and not multistep:  # the extrapolated quaternions back to unit length
                    for i in range(n):
                        norm = np.sqrt(np.sum(state[QW : QZ + 1, i] ** 2))
                        for r in range(QW, QZ + 1):
                            state[r, i] /= norm
                t += h
                orient[ORIENT_T] = t
                code = after(t, h)
                h *= min(2.0 if multistep else 4.0, growth(max(err, 1e-16)))  # li-bdf2: ratios below 1 + sqrt 2
                orient[ORIENT_H] = h
                if code != RUNNING:
                    return code
            else:
                copy_rows(state, start)
                copy_rows(history, history0)
                counters[REJECTED] += 1
                h *= max(0.2, growth(err))
                orient[ORIENT_H] = h
                if h < 1e-12:
                    return fail_singular(t)
        return RUNNING

    return (fused_kernel if fused else kernel)(advance)
