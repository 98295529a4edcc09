"""Spring, bending and drag terms and the explicit velocity update (Eqs. 2.9-2.29, 2.39).

Dimensionless, per element i (App. C):

    du/dt = [-6 pi (u - y) - sum n_ij F^s_ij] / C_tr          drag (2.20) + springs (2.9)
    dv/dt = [-6 pi v       - sum n_ij F^s_ij] / C_tr
    dw/dt = [-8 pi (w + 1/2) + T^b_i,i+1 - T^b_i-1,i] / C_rot   drag torque (2.21) + bending (2.12)

with ``F^s = -k_s (l - 2)`` and ``T^b = k_b (theta_j - theta_i)`` per bond, so a kink is a
per-bond factor on k_b. The tangential no-slip force is added afterwards
(``fibrerun.kernels.noslip``). Arrays may hold ``lanes`` fibres lane-minor (see
``fibrerun.kernels``); per-element coefficients are arrays so that fibres may differ.
"""

from __future__ import annotations

from fibrerun._jit import kernel


@kernel
def spring_forces(length, ks, fs, lanes=1):
    """Bond spring force magnitudes ``F^s = -k_s (l - 2)`` (Eq. 2.9), padded arrays."""
    m = length.size - 2 * lanes
    lb, kb_, fb = length[lanes:lanes + m], ks[lanes:lanes + m], fs[lanes:lanes + m]
    for j in range(m):
        fb[j] = -kb_[j] * (lb[j] - 2.0)


@kernel
def bending_torques(theta, kb, tb, lanes=1):
    """Bond bending torques ``k_b (theta_k - theta_k-1)`` (Eq. 2.12), padded arrays."""
    m = theta.size - lanes
    tl, tr, kbb, tbb = theta[:m], theta[lanes:], kb[lanes:lanes + m], tb[lanes:lanes + m]
    for j in range(m):
        tbb[j] = kbb[j] * (tr[j] - tl[j])


@kernel
def explicit_velocity_update(y, u, v, w, nx, ny, fs, tb, drag_t, drag_r, dt_ctr, dt_crot, drag, lanes=1):
    """Advance u, v, w by one explicit Euler step of the accelerations above (Eq. 2.39).

    ``drag_t = 6 pi``, ``drag_r = 8 pi``; ``dt_ctr = dt / C_tr`` and ``dt_crot = dt / C_rot``
    per element. ``fs`` and ``tb`` are zero where stretching or bending is off; ``drag``
    switches the fluid's force and torque. Uses the positions at the start of the step.
    """
    n = y.size
    nxl, nxr, nyl, nyr = nx[:n], nx[lanes:], ny[:n], ny[lanes:]
    fl, fr, tl, tr = fs[:n], fs[lanes:], tb[:n], tb[lanes:]
    for i in range(n):
        ax = -(nxr[i] * fr[i] - nxl[i] * fl[i])
        ay = -(nyr[i] * fr[i] - nyl[i] * fl[i])
        aw = tr[i] - tl[i]
        if drag:
            ax -= drag_t * (u[i] - y[i])
            ay -= drag_t * v[i]
            aw -= drag_r * (w[i] + 0.5)
        u[i] += ax * dt_ctr[i]
        v[i] += ay * dt_ctr[i]
        w[i] += aw * dt_crot[i]
