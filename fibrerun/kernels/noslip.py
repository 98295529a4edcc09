"""The tangential no-slip impulse between neighbouring elements (Eq. 2.24, App. D).

At each contact k the velocities normal to the bond must agree:

    (u_k - u_k-1) ny_k - (v_k - v_k-1) nx_k + (w_k + w_k-1) = 0.

An unknown impulse f_k acts at contact k, equal and opposite on its two elements:

    u_i += (ny_i+1 f_i+1 - ny_i f_i) / C_tr
    v_i -= (nx_i+1 f_i+1 - nx_i f_i) / C_tr
    w_i -= (f_i+1 + f_i) / C_rot

Substituting gives the (N-1) tridiagonal system of App. D, solved every step.
"""

from __future__ import annotations

from fibrerun._jit import kernel


@kernel
def noslip_system(u, v, w, nx, ny, inv_ctr, inv_crot, sub, diag, sup, rhs):
    """Assemble the App. D system for bonds 1..N-1 into arrays of length N-1 (index k-1)."""
    m = u.size - 1
    for k in range(1, m + 1):
        j = k - 1
        rhs[j] = -((u[k] - u[k - 1]) * ny[k] - nx[k] * (v[k] - v[k - 1]) + (w[k] + w[k - 1]))
        diag[j] = -2.0 * (nx[k] * nx[k] + ny[k] * ny[k]) * inv_ctr - 2.0 * inv_crot
        sub[j] = (ny[k - 1] * ny[k] + nx[k] * nx[k - 1]) * inv_ctr - inv_crot
        sup[j] = (ny[k + 1] * ny[k] + nx[k] * nx[k + 1]) * inv_ctr - inv_crot


@kernel
def apply_tangential_impulse(u, v, w, nx, ny, ft, inv_ctr, inv_crot):
    """Add the velocities due to the contact impulses ``ft`` (padded, ends zero)."""
    for i in range(u.size):
        u[i] += (ny[i + 1] * ft[i + 1] - ny[i] * ft[i]) * inv_ctr
        v[i] -= (nx[i + 1] * ft[i + 1] - nx[i] * ft[i]) * inv_ctr
        w[i] -= (ft[i + 1] + ft[i]) * inv_crot


@kernel
def noslip_residual(u, v, w, nx, ny, out):
    """Tangential velocity mismatch at each contact, into ``out`` of length N-1."""
    for k in range(1, u.size):
        out[k - 1] = (u[k] - u[k - 1]) * ny[k] - nx[k] * (v[k] - v[k - 1]) + (w[k] + w[k - 1])
