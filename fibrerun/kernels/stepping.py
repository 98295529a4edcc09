"""What every integrator does after a step: crossings, the stop angle, the stability guard.

Also the step constants shared by all integrators, and their return codes.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from fibrerun._jit import inlined_kernel, kernel
from fibrerun.kernels.geometry import chord_deflection
from fibrerun.kernels.guard import check_and_record
from fibrerun.kernels.orientation import quarter_passed, track_quarters, unwrapped_orientation

# Return codes of an advance kernel.
RUNNING = 0
STOPPED = 1
DIVERGED = 2


@kernel
def copy_rows(target, source):
    """``target[:, :] = source`` for two arrays of one shape, as loops. Numba compiles a slice
    assignment between arrays with a shape check whose error message it formats in compiled
    code, a second or more of compile time at every site of every kernel that inlines it; this
    kernel is compiled once."""
    for r in range(target.shape[0]):
        for i in range(target.shape[1]):
            target[r, i] = source[r, i]


class StepConstants(NamedTuple):
    """Scalars of one run, cast to float64/int64 so each kernel compiles once; ``loads``, the
    applied loads' values (``fibrerun.kernels.loads``)."""

    dt: float
    c_tr: float
    c_rot: float
    inv_ctr: float
    inv_crot: float
    dt_ctr: float
    dt_crot: float
    drag_t: float  # 6 pi
    drag_r: float  # 8 pi
    kg: float  # k_b1 / C_rot, the gain of the angular correction (Eq. 2.26), k_b1 the unkinked k_b*
    pi: float
    max_abs_strain: float
    t_settled: float  # end of the start-up transient (10 relaxation times)
    stop_angle: float  # degrees; inf for none
    stop_quarters: int  # floor(stop_angle / 90)
    monitor_every: int  # steps between guard checks
    tol: float  # adaptive stepping: local error per step, in fibre lengths
    gxx: float  # the flow's in-plane gradient, units of G (fibrerun.physics.flows)
    gxy: float
    gyx: float
    gyy: float
    spin: float  # the fluid's angular velocity about z, counter-clockwise
    osc_mean: float  # the flow is the gradient times osc_mean + osc_amplitude cos(osc_omega t*)
    osc_amplitude: float
    osc_omega: float
    gxz: float  # the out-of-plane entries and spin, which the 3-D kernels take
    gyz: float
    gzx: float
    gzy: float
    gzz: float
    spin_x: float
    spin_y: float
    drag_parallel: float  # an element's friction along its axis and across it: 6 pi for a sphere
    drag_perpendicular: float
    aspect: float  # alpha: an element's half length, the contact's lever arm (1 for a sphere)
    strain_coupling: float  # an element's own Jeffery lambda (0 for a sphere)
    loads: tuple[float, ...]  # N_LOAD_VALUES, at each load's slots


@inlined_kernel
def flow_now(c, t, oscillating):
    """The flow at t* as ``(g_xx, g_xy, g_yx, g_yy, spin)``; steady unless ``oscillating``
    (a steady flow's constants have mean 1 and amplitude 0, so either gives its bits)."""
    f = c.osc_mean + c.osc_amplitude * math.cos(c.osc_omega * t) if oscillating else 1.0
    return c.gxx * f, c.gxy * f, c.gyx * f, c.gyy * f, c.spin * f


@inlined_kernel
def flow_now_3d(c, t, oscillating):
    """The flow at t* as the 3-D kernels take it: ``(g_xx, g_xy, g_xz, g_yx, g_yy, g_yz, g_zx,
    g_zy, g_zz, Omega_x, Omega_y, Omega_z)``, Omega the fluid's spin (``curl(U) / 2``)."""
    f = c.osc_mean + c.osc_amplitude * math.cos(c.osc_omega * t) if oscillating else 1.0
    return (
        c.gxx * f,
        c.gxy * f,
        c.gxz * f,
        c.gyx * f,
        c.gyy * f,
        c.gyz * f,
        c.gzx * f,
        c.gzy * f,
        c.gzz * f,
        c.spin_x * f,
        c.spin_y * f,
        c.spin * f,
    )


@inlined_kernel
def quiet_step(ex, ey, steps, quarters, c):
    """Whether the step that brings the end-to-end vector to (ex, ey), after ``steps`` steps
    and ``quarters`` quarter turns, leaves ``after_step`` nothing to do but count it
    (``count_quiet_step``): it passes no quarter boundary either way, the stop's quarter is
    not reached and no guard check is due.

    A kernel calls ``after_step`` only when this is False. ``after_step`` takes 15 arrays, and
    for each array an inlined call takes, Numba counts a reference up and down unless the
    body is simple enough to prove the pair useless: about 200 ns a step, as much as stepping
    a 3-D chain of 10 elements. This takes scalars only."""
    return quarter_passed(ex, ey, quarters) == 0 and quarters < c.stop_quarters and (steps + 1) % c.monitor_every != 0


@inlined_kernel
def count_quiet_step(ex, ey, orient, counters):
    """``after_step`` of a ``quiet_step``: one step more, and the vector kept for the next."""
    counters[0] += 1
    orient[0] = ex
    orient[1] = ey


@kernel
def after_step(
    x,
    y,
    theta,
    u,
    v,
    w,
    t,
    h,
    c,
    orient,
    counters,
    crossing_t,
    crossing_defl,
    extremes,
    failure,
    z=None,
    vz=None,
    wy=None,
):
    """Count the step of size h that ended at t, record crossings, check the stop angle and
    (every few steps) the guard. A 3-D chain adds its z, z velocities and spins about y
    (``guard.check_and_record``); its orientation phi is that of the end-to-end vector's
    projection on the x-y plane, as Jeffery's.

    A compiled call, not inlined: a call costs about 150 ns whatever its body (13 arrays go in),
    but its callers make it only on the steps that ``quiet_step`` does not skip (a quarter turn
    passed, the stop's quarter reached, a guard check due: one step in ``monitor_every`` or
    fewer), and compiled once it is not compiled again into every kernel (inlined, it took a
    second of each kernel's compile time). The thesis scheme does the same per fibre of a
    batch, with a first pass that skips the fibres far from any event
    (``fibrerun.kernels.thesis``).
    """
    n = x.size
    counters[0] += 1
    ex = x[n - 1] - x[0]
    ey = y[n - 1] - y[0]
    first = track_quarters(ex, ey, t, h, orient, counters, crossing_t)
    if first > 0:
        crossing_defl[first - 1] = chord_deflection(x, y, z, c.aspect)
    if counters[1] >= c.stop_quarters and unwrapped_orientation(ex, ey, counters[1]) >= c.stop_angle:
        return STOPPED
    if counters[0] % c.monitor_every == 0:
        step, settled, aligned = counters[0], c.t_settled, counters[1] >= 1
        if z is None:
            flow = flow_now(c, t, True)
            bad = check_and_record(
                x,
                y,
                theta,
                u,
                v,
                w,
                t,
                step,
                c.max_abs_strain,
                settled,
                aligned,
                flow,
                extremes,
                failure,
                c.aspect,
            )
        else:
            flow3 = flow_now_3d(c, t, True)
            bad = check_and_record(
                x, y, theta, u, v, w, t, step, c.max_abs_strain, settled, aligned, flow3, extremes, failure, c.aspect,
                z, vz, wy,
            )  # fmt: skip
        if bad:
            return DIVERGED
    return RUNNING
