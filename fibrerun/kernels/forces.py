"""Spring, bending and drag terms and the explicit velocity update (Eqs. 2.9-2.29, 2.39).

Dimensionless, per element i (App. C):

    du/dt = [-6 pi (u - y) - sum n_ij F^s_ij] / C_tr          drag (2.20) + springs (2.9)
    dv/dt = [-6 pi v       - sum n_ij F^s_ij] / C_tr
    dw/dt = [-8 pi (w + 1/2) + T^b_i,i+1 - T^b_i-1,i] / C_rot   drag torque (2.21) + bending (2.12)

with ``F^s = -k_s (l - 2)`` and ``T^b = k_b (theta_j - theta_i)`` per bond, so a kink is a
per-bond factor on k_b. The tangential no-slip force is added afterwards
(``fibrerun.kernels.noslip``).
"""

from __future__ import annotations

from fibrerun._jit import kernel


@kernel
def spring_forces(length, ks, fs):
    """Bond spring force magnitudes ``F^s = -k_s (l - 2)`` (Eq. 2.9), padded arrays."""
    for k in range(1, length.size - 1):
        fs[k] = -ks[k] * (length[k] - 2.0)


@kernel
def bending_torques(theta, kb, tb):
    """Bond bending torques ``k_b (theta_k - theta_k-1)`` (Eq. 2.12), padded arrays."""
    for k in range(1, theta.size):
        tb[k] = kb[k] * (theta[k] - theta[k - 1])


@kernel
def explicit_velocity_update(y, u, v, w, nx, ny, fs, tb, drag_t, drag_r, dt_ctr, dt_crot, drag):
    """Advance u, v, w by one explicit Euler step of the accelerations above (Eq. 2.39).

    ``drag_t = 6 pi``, ``drag_r = 8 pi``, ``dt_ctr = dt / C_tr``, ``dt_crot = dt / C_rot``.
    ``fs`` and ``tb`` are zero where stretching or bending is off; ``drag`` switches the
    fluid's force and torque. Uses the positions at the start of the step.
    """
    for i in range(y.size):
        ax = -(nx[i + 1] * fs[i + 1] - nx[i] * fs[i])
        ay = -(ny[i + 1] * fs[i + 1] - ny[i] * fs[i])
        aw = tb[i + 1] - tb[i]
        if drag:
            ax -= drag_t * (u[i] - y[i])
            ay -= drag_t * v[i]
            aw -= drag_r * (w[i] + 0.5)
        u[i] += ax * dt_ctr
        v[i] += ay * dt_ctr
        w[i] += aw * dt_crot
