"""The tangential no-slip impulse between neighbouring elements (Eq. 2.24, App. D).

At each contact k the velocities normal to the bond must agree:

    (u_k - u_k-1) ny_k - (v_k - v_k-1) nx_k + (w_k + w_k-1) = 0.

An unknown impulse f_k acts at contact k, equal and opposite on its two elements:

    u_i += (ny_i+1 f_i+1 - ny_i f_i) / C_tr
    v_i -= (nx_i+1 f_i+1 - nx_i f_i) / C_tr
    w_i -= (f_i+1 + f_i) / C_rot

Substituting gives the (N-1) tridiagonal system of App. D, solved every step. Arrays may
hold ``lanes`` fibres lane-minor (see ``fibrerun.kernels``).
"""

from __future__ import annotations

from fibrerun._jit import kernel


@kernel
def noslip_system(u, v, w, nx, ny, inv_ctr, inv_crot, sub, diag, sup, rhs, lanes=1):
    """Assemble the App. D system for bonds 1..N-1 into arrays of length (N-1) lanes.

    Unknown k-1 of fibre b is at ``(k-1) * lanes + b``; ``inv_ctr = 1/C_tr`` and
    ``inv_crot = 1/C_rot`` per element.
    """
    m = u.size - lanes
    ul, ur, vl, vr, wl, wr = u[:m], u[lanes:], v[:m], v[lanes:], w[:m], w[lanes:]
    nxb, nyb = nx[lanes:lanes + m], ny[lanes:lanes + m]
    nxp, nyp, nxn, nyn = nx[:m], ny[:m], nx[2 * lanes:2 * lanes + m], ny[2 * lanes:2 * lanes + m]
    ic, ir = inv_ctr[lanes:], inv_crot[lanes:]
    for j in range(m):
        rhs[j] = -((ur[j] - ul[j]) * nyb[j] - nxb[j] * (vr[j] - vl[j]) + (wr[j] + wl[j]))
        diag[j] = -2.0 * (nxb[j] * nxb[j] + nyb[j] * nyb[j]) * ic[j] - 2.0 * ir[j]
        sub[j] = (nyp[j] * nyb[j] + nxb[j] * nxp[j]) * ic[j] - ir[j]
        sup[j] = (nyn[j] * nyb[j] + nxb[j] * nxn[j]) * ic[j] - ir[j]


@kernel
def apply_tangential_impulse(u, v, w, nx, ny, ft, inv_ctr, inv_crot, lanes=1):
    """Add the velocities due to the contact impulses ``ft`` (padded, ends zero)."""
    n = u.size
    nxl, nxr, nyl, nyr, fl, fr = nx[:n], nx[lanes:], ny[:n], ny[lanes:], ft[:n], ft[lanes:]
    for i in range(n):
        u[i] += (nyr[i] * fr[i] - nyl[i] * fl[i]) * inv_ctr[i]
        v[i] -= (nxr[i] * fr[i] - nxl[i] * fl[i]) * inv_ctr[i]
        w[i] -= (fr[i] + fl[i]) * inv_crot[i]


@kernel
def noslip_residual(u, v, w, nx, ny, out):
    """Tangential velocity mismatch at each contact, into ``out`` of length N-1."""
    for k in range(1, u.size):
        out[k - 1] = (u[k] - u[k - 1]) * ny[k] - nx[k] * (v[k] - v[k - 1]) + (w[k] + w[k - 1])
