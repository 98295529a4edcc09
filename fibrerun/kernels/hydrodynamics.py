"""Hydrodynamic interaction between elements: the Rotne-Prager-Yamakawa mobility (issue 15).

For N spheres of radius a_o = 1 in a fluid of viscosity 1 (the units of App. C, in which an
element's drag is 6 pi and its torque 8 pi), the mobility M (6N, 6N) gives each element's
velocity and angular velocity relative to the imposed flow, ``(V_i - U(r_i), w_i - Omega)``,
from the forces and torques ``(F_j, T_j)`` the elements exert on the fluid, element by
element in the order [V_i (3), w_i (3)] and [F_j (3), T_j (3)]. Self terms ``I / (6 pi)`` and
``I / (8 pi)``; for a pair with r = r_i - r_j, r = |r|, rhat = r / r (Rotne & Prager 1969,
Yamakawa 1970; for r < 2 the overlapping forms of Wajnryb, Mizerski, Zuk & Szymczak 2013,
JFM 731 R3, which keep M positive definite for any configuration of distinct centres; two
coincident centres make it semidefinite):

- translation:  r >= 2: ``[(1 + 2/(3 r^2)) I + (1 - 2/r^2) rhat rhat] / (8 pi r)``;
  r < 2: ``[(1 - 9 r/32) I + (3 r/32) rhat rhat] / (6 pi)``;
- rotation: r >= 2: ``(3 rhat rhat - I) / (16 pi r^3)``;
  r < 2: ``[(1 - 27 r/32 + 5 r^3/64) I + (9 r/32 - 3 r^3/64) rhat rhat] / (8 pi)``;
- rotation from force (and translation from torque): ``w_i = c (F_j x rhat)``, ``V_i = c (T_j x rhat)``,
  c = 1 / (8 pi r^2) for r >= 2, ``r (1 - 3 r/8) / (16 pi)`` for r < 2.

All three are continuous at r = 2 (tested). The formulas as read in RigidMultiblobsWall's
``mobility/mobility_numba.py`` (stochasticHydroTools), which agrees with Wajnryb et al.

That is the force-torque level (``level: ft``). The stresslet level (``level: fts``, issue 29)
adds each element's stresslet S (the symmetric force dipole it exerts on the fluid, a
symmetric traceless 3 x 3 held as 5 components on the orthonormal basis ``STRESSLET_BASIS``,
so that S : E is the dot product of the components). The grand mobility

    (V - U, w - Omega, E - E_inf) = [[M, B], [B^T, C]] (F, T, S)

gives each element's rate of strain E as well (Wajnryb et al. 2013, eqs. 23-26 and their shear
disturbance tensors). A rigid element has E = 0, so ``S = -C^-1 (E_inf + B^T (F, T))`` and,
eliminated, ``V - U - u_s = (M - B C^-1 B^T) (F, T)``, ``u_s = -B C^-1 E_inf``: the same
force-torque problem with the Schur complement as its mobility (symmetric positive definite
as the grand one is) and the strain's disturbance u_s added to the imposed flow
(``fts_mobility``). One sphere in a strain then carries S = -(20/3) pi E_inf (C's self term
3 / (20 pi)), exerted on the fluid, the sign of F here; Batchelor's particle stresslet is -S.

For r >= 2 the couplings are Faxen's laws applied to the Oseen tensor G (derived for this
module; ``tests/unit/test_stresslets.py`` checks them against finite differences of G):
B's velocity block ``-d_c (1 + (4/15) lap) G_ab S_bc``, so V = alpha (S rhat) + beta rhat
(rhat . S rhat), alpha = 2 / (5 r^4), beta = (3 r^2 - 8) / (8 r^4), over pi; its rotation block
``-(1/2) curl d_c G S``, so w = c_rd (S rhat) x rhat, c_rd = 3 / (8 r^3), over pi; and C
``-sym d_a d_c (1 + lap/5) G``, on the three projections of a strain about rhat (``_strain_about``)
with d0 = 3 (12 - 5 r^2) / (20 r^5), d1 = 3 (5 r^2 - 16) / (40 r^5), d2 = 3 / (10 r^5), over pi.
For r < 2 Wajnryb et al.'s overlapping forms for equal spheres, continuous at r = 2 (tested):
alpha = r (12 - 5 r) / 160, beta = r^2 / 128, c_rd = 3 r (6 - r^2) / 256, d0 = 3 (64 - 60 r +
5 r^3) / 1280, d1 = 3 (64 - 50 r + 5 r^3) / 1280, d2 = 3 (128 - 80 r + 5 r^3) / 2560, over pi.
At r = 0 they are the self terms (B = 0, C = 3 / (20 pi)).

The implicit schemes take the interaction (the ``hydrodynamic_interaction`` effect) through
``solve_interacting``: their block-tridiagonal system, assembled without drag, becomes a dense one whose
momentum rows are multiplied by M (see there).
"""

from __future__ import annotations

import math

import numpy as np

from fibrerun._jit import inlined_kernel, kernel
from fibrerun.kernels.dense import cholesky_factor, cholesky_solve, solve_dense


@kernel
def rpy_mobility(x, y, z, out):
    """The RPY mobility (6N, 6N) of elements at (x, y, z) into ``out`` (see the module)."""
    n = x.size
    pi = math.pi
    for i in range(n):
        for j in range(n):
            bi, bj = 6 * i, 6 * j
            for r_ in range(6):
                for c_ in range(6):
                    out[bi + r_, bj + c_] = 0.0
            if i == j:
                for k in range(3):
                    out[bi + k, bj + k] = 1.0 / (6.0 * pi)
                    out[bi + 3 + k, bj + 3 + k] = 1.0 / (8.0 * pi)
                continue
            d = (x[i] - x[j], y[i] - y[j], z[i] - z[j])
            r = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
            # coincident centres: the overlapping forms' limit, where no term needs rhat
            e = (d[0] / r, d[1] / r, d[2] / r) if r > 0.0 else (0.0, 0.0, 0.0)
            if r >= 2.0:
                tt_i = (1.0 + 2.0 / (3.0 * r * r)) / (8.0 * pi * r)
                tt_e = (1.0 - 2.0 / (r * r)) / (8.0 * pi * r)
                rr_i = -1.0 / (16.0 * pi * r**3)
                rr_e = 3.0 / (16.0 * pi * r**3)
                rt = 1.0 / (8.0 * pi * r * r)
            else:
                tt_i = (1.0 - 9.0 * r / 32.0) / (6.0 * pi)
                tt_e = (3.0 * r / 32.0) / (6.0 * pi)
                rr_i = (1.0 - 27.0 * r / 32.0 + 5.0 * r**3 / 64.0) / (8.0 * pi)
                rr_e = (9.0 * r / 32.0 - 3.0 * r**3 / 64.0) / (8.0 * pi)
                rt = r * (1.0 - 3.0 * r / 8.0) / (16.0 * pi)
            for a in range(3):
                for b in range(3):
                    eye = 1.0 if a == b else 0.0
                    ee = e[a] * e[b]  # one product, so that M is symmetric to the last bit
                    out[bi + a, bj + b] = tt_i * eye + tt_e * ee
                    out[bi + 3 + a, bj + 3 + b] = rr_i * eye + rr_e * ee
            # F x rhat = -[rhat]x F: the block -c [rhat]x, in both off-diagonal places
            cross = ((0.0, e[2], -e[1]), (-e[2], 0.0, e[0]), (e[1], -e[0], 0.0))
            for a in range(3):
                for b in range(3):
                    out[bi + 3 + a, bj + b] = rt * cross[a][b]
                    out[bi + a, bj + 3 + b] = rt * cross[a][b]


_R2, _R6 = 1.0 / math.sqrt(2.0), 1.0 / math.sqrt(6.0)
STRESSLET_BASIS = np.array(
    [
        [[0.0, _R2, 0.0], [_R2, 0.0, 0.0], [0.0, 0.0, 0.0]],  # xy
        [[0.0, 0.0, _R2], [0.0, 0.0, 0.0], [_R2, 0.0, 0.0]],  # xz
        [[0.0, 0.0, 0.0], [0.0, 0.0, _R2], [0.0, _R2, 0.0]],  # yz
        [[_R2, 0.0, 0.0], [0.0, -_R2, 0.0], [0.0, 0.0, 0.0]],  # xx - yy
        [[-_R6, 0.0, 0.0], [0.0, -_R6, 0.0], [0.0, 0.0, 2.0 * _R6]],  # 2 zz - xx - yy
    ]
)
"""The orthonormal basis Y_k (Y_k : Y_l = delta_kl) of symmetric traceless 3 x 3 tensors on
which stresslets and strains are held as five components: S = sum_k s_k Y_k."""
PLANE_STRESSLET_BASIS = np.ascontiguousarray(STRESSLET_BASIS[[0, 3, 4]])
"""The modes even under the z mirror, all a planar chain in a planar flow excites."""
ALL_COMPONENTS = np.arange(6, dtype=np.int64)


def strain_components(g) -> np.ndarray:
    """The five components of the rate of strain of the linear flow U = g r (``g`` 3 x 3)."""
    e = 0.5 * (np.asarray(g, dtype=float) + np.asarray(g, dtype=float).T)
    return np.einsum("kab,ab->k", STRESSLET_BASIS, e)


@inlined_kernel
def _strain_about(s, e, d0, d1, d2, out):
    """``out`` = (d0 D0 + d1 D1 + d2 D2) : s, the three projections of a symmetric traceless
    s about the unit vector e: D0 s = (3/2) (e e - I/3) (e . s e), D1 s = e (s e) + (s e) e -
    2 (e . s e) e e, D2 = 1 - D0 - D1."""
    se = (s[0, 0] * e[0] + s[0, 1] * e[1] + s[0, 2] * e[2],
          s[1, 0] * e[0] + s[1, 1] * e[1] + s[1, 2] * e[2],
          s[2, 0] * e[0] + s[2, 1] * e[1] + s[2, 2] * e[2])  # fmt: skip
    ese = e[0] * se[0] + e[1] * se[1] + e[2] * se[2]
    for a in range(3):
        for b in range(3):
            eye = 1.0 if a == b else 0.0
            p0 = 1.5 * (e[a] * e[b] - eye / 3.0) * ese
            p1 = e[a] * se[b] + se[a] * e[b] - 2.0 * ese * e[a] * e[b]
            out[a, b] = d0 * p0 + d1 * p1 + d2 * (s[a, b] - p0 - p1)


@kernel
def rpy_stresslet_couplings(x, y, z, basis, b, c):
    """The stresslet level's couplings of elements at (x, y, z) (see the module): ``b``
    (6N, kN), each element's velocity and spin [V_i, w_i] from the stresslets S_j, and ``c``
    (kN, kN), each element's rate of strain from them, both on the k modes of ``basis``
    (``STRESSLET_BASIS``, or a part of it). The strain from the forces and torques is ``b``'s
    transpose."""
    n = x.size
    modes = basis.shape[0]
    pi = math.pi
    b[:, :] = 0.0
    c[:, :] = 0.0
    strain = np.empty((3, 3))
    for i in range(n):
        for k in range(modes):
            c[modes * i + k, modes * i + k] = 3.0 / (20.0 * pi)
        for j in range(n):
            if i == j:
                continue
            d = (x[i] - x[j], y[i] - y[j], z[i] - z[j])
            r = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
            if r == 0.0:  # coincident centres: the overlapping forms at r = 0
                for k in range(modes):
                    c[modes * i + k, modes * j + k] = 3.0 / (20.0 * pi)
                continue
            e = (d[0] / r, d[1] / r, d[2] / r)
            if r >= 2.0:
                alpha = 2.0 / (5.0 * r**4)
                beta = (3.0 * r * r - 8.0) / (8.0 * r**4)
                c_rd = 3.0 / (8.0 * r**3)
                d0 = 3.0 * (12.0 - 5.0 * r * r) / (20.0 * r**5)
                d1 = 3.0 * (5.0 * r * r - 16.0) / (40.0 * r**5)
                d2 = 3.0 / (10.0 * r**5)
            else:
                alpha = r * (12.0 - 5.0 * r) / 160.0
                beta = r * r / 128.0
                c_rd = 3.0 * r * (6.0 - r * r) / 256.0
                d0 = 3.0 * (64.0 - 60.0 * r + 5.0 * r**3) / 1280.0
                d1 = 3.0 * (64.0 - 50.0 * r + 5.0 * r**3) / 1280.0
                d2 = 3.0 * (128.0 - 80.0 * r + 5.0 * r**3) / 2560.0
            for m in range(modes):
                s = basis[m]
                se = (s[0, 0] * e[0] + s[0, 1] * e[1] + s[0, 2] * e[2],
                      s[1, 0] * e[0] + s[1, 1] * e[1] + s[1, 2] * e[2],
                      s[2, 0] * e[0] + s[2, 1] * e[1] + s[2, 2] * e[2])  # fmt: skip
                ese = e[0] * se[0] + e[1] * se[1] + e[2] * se[2]
                col = modes * j + m
                for a in range(3):
                    b[6 * i + a, col] = (alpha * se[a] + beta * ese * e[a]) / pi
                b[6 * i + 3, col] = c_rd * (se[1] * e[2] - se[2] * e[1]) / pi
                b[6 * i + 4, col] = c_rd * (se[2] * e[0] - se[0] * e[2]) / pi
                b[6 * i + 5, col] = c_rd * (se[0] * e[1] - se[1] * e[0]) / pi
                _strain_about(s, e, d0, d1, d2, strain)
                for k in range(modes):
                    yk = basis[k]
                    total = 0.0
                    for a_ in range(3):
                        for b_ in range(3):
                            total += yk[a_, b_] * strain[a_, b_]
                    c[modes * i + k, col] = total / pi


@kernel
def fts_mobility(x, y, z, basis, strain_inf, components, mobility, ambient, b, c, work):
    """The stresslet level reduced to forces and torques (see the module), on the mobility
    components each element uses (``components``, of 0-5: V_x, V_y, V_z, w_x, w_y, w_z) and the
    stresslet modes of ``basis`` (k of them): those entries of ``mobility`` (6N, 6N) become
    ``M - B C^-1 B^T`` and of ``ambient`` (6N) ``u_s = -B C^-1 E_inf``, ``strain_inf`` the
    imposed strain's k components at every element. ``b`` (6N, kN) and ``c`` (kN, kN) hold B
    and the Cholesky factor of C, ``work`` (at least kN, 3N + 1 per component) C^-1 [B^T, E_inf].
    In the plane three modes (xy, xx - yy, 2 zz - xx - yy: ``PLANE_STRESSLET_BASIS``) and the
    components V_x, V_y, w_z are exact: by the z mirror C does not couple them to xz and yz, nor
    B those to the in-plane motions. False if C is not positive definite."""
    n = x.size
    k = basis.shape[0]
    per = components.size
    rpy_mobility(x, y, z, mobility)
    rpy_stresslet_couplings(x, y, z, basis, b, c)
    if not cholesky_factor(c):
        return False
    solved = work[: k * n, : per * n + 1]
    for q in range(k * n):
        for e in range(n):
            for m in range(per):
                solved[q, per * e + m] = b[6 * e + components[m], q]
        solved[q, per * n] = strain_inf[q % k]
    cholesky_solve(c, solved)
    for i in range(per * n):
        p = 6 * (i // per) + components[i % per]
        row = b[p]
        total = 0.0
        for q in range(k * n):
            total += row[q] * solved[q, per * n]
        ambient[p] = -total
        for j in range(i, per * n):
            p2 = 6 * (j // per) + components[j % per]
            total = 0.0
            for q in range(k * n):
                total += row[q] * solved[q, j]
            mobility[p, p2] -= total
            if p2 != p:
                mobility[p2, p] = mobility[p, p2]
    return True


DENSE_SCRATCH = "the dense system and its right-hand side, and the mobility (6N)^2 (``interaction_size``)"
"""What the interaction's solve needs beyond the block-tridiagonal system, in words."""

STRESSLET_SCRATCH = "B (6N x 5N), C (5N)^2 and C^-1 [B^T, E_inf] (3 modes in the plane, 5 in 3-D; ``interaction_size``)"
"""What the stresslet level needs beyond the force-torque level's solve, in words."""


def interaction_size(unknowns: int, elements: int, stresslets: bool = False) -> int:
    """Length of the work the dense solve needs after the block-tridiagonal system: the dense matrix
    and right-hand side, the mobility (6N, 6N) and the ambient disturbance u_s (6N); with
    ``stresslets`` the reduction's B, C and C^-1 [B^T, E_inf] (``fts_mobility``)."""
    n = elements
    extra = 30 * n * n + 25 * n * n + 5 * n * (6 * n + 1) if stresslets else 0
    return unknowns * unknowns + unknowns + 36 * n * n + 6 * n + extra


@kernel
def interacting_system(ab, rhs, unknowns, components, mobility, ambient, scale, xs, ys, zs, g, spin, hh, a, b):
    """The implicit step's dense system ``a x = b`` with hydrodynamic interaction, from its
    block-tridiagonal form ``ab``, ``rhs`` (unfactorised, ``fibrerun.kernels.blocks``)
    assembled without drag.

    Element i's velocity unknowns sit at ``stride i + unknowns[k]`` and are the mobility's
    components ``components[k]`` (0-2: V_x, V_y, V_z; 3-5: w_x, w_y, w_z). Without drag each
    such row reads ``(P x - r0)_i = F_i``, the fluid's force (or torque) on the element: P the
    inertia, the elastic Jacobians and the contact forces, r0 the inertia and the elastic forces
    at r*. The fluid's force is ``-R (V - U(r))``, R = M^-1 (``scale`` M the mobility for the
    run's pi), with U(r) = g r and Omega = ``spin`` at the end of the step, r = r* + hh V, and
    the stresslet level's disturbance u_s (``ambient``; nought at ft), so that the row becomes
    ``(V - hh g V) + M (P x) = g r* + u_s + M r0`` (``w + M (P x) = Omega + u_s + M r0`` for
    rotation): the resistance form multiplied through by M, which needs no inverse.
    The constraint rows (no slip, inextensible bonds) are kept as they are."""
    n, stride = xs.size, ab.shape[2]
    per = unknowns.size
    a[:, :] = 0.0
    for ei in range(n):
        for near in range(max(0, ei - 1), min(n, ei + 2)):
            a[stride * ei : stride * ei + stride, stride * near : stride * near + stride] = ab[ei, near - ei + 1]
    b[:] = rhs
    for ei in range(n):
        for k in range(per):
            row = stride * ei + unknowns[k]
            ck = 6 * ei + components[k]
            a[row, :] = 0.0
            total = 0.0
            for ej in range(n):
                for m in range(per):
                    src = stride * ej + unknowns[m]
                    mk = scale * mobility[ck, 6 * ej + components[m]]
                    for near in range(max(0, ej - 1), min(n, ej + 2)):
                        source = ab[ej, near - ej + 1, unknowns[m]]
                        for q in range(stride):
                            a[row, stride * near + q] += mk * source[q]
                    total += mk * rhs[src]
            a[row, row] += 1.0
            total += ambient[ck]
            comp = components[k]
            if comp < 3:
                total += g[comp, 0] * xs[ei] + g[comp, 1] * ys[ei] + g[comp, 2] * zs[ei]
                for m in range(per):
                    if components[m] < 3:
                        a[row, stride * ei + unknowns[m]] -= hh * g[comp, components[m]]
            else:
                total += spin[comp - 3]
            b[row] = total


@inlined_kernel
def solve_interacting(ab, rhs, unknowns, components, x, y, z, pi, xs, ys, zs, g, spin, hh, work, stresslets):
    """Solve the implicit step with hydrodynamic interaction: the mobility at the elements
    (x, y, z), at the force-torque level or, with ``stresslets`` (a compile-time switch), the
    stresslet level's reduction (``fts_mobility``, in the imposed strain of ``g``); the dense
    system of ``interacting_system`` in ``work`` (``interaction_size`` long), its solution into
    ``rhs``. False if the system is singular."""
    nu = rhs.size
    n = xs.size
    a = work[: nu * nu].reshape((nu, nu))
    b = work[nu * nu : nu * nu + nu]
    at = nu * nu + nu
    mobility = work[at : at + 36 * n * n].reshape((6 * n, 6 * n))
    ambient = work[at + 36 * n * n : at + 36 * n * n + 6 * n]
    if stresslets:
        basis = PLANE_STRESSLET_BASIS if components.size == 3 else STRESSLET_BASIS
        modes = basis.shape[0]
        at += 36 * n * n + 6 * n
        couplings = work[at : at + 6 * modes * n * n].reshape((6 * n, modes * n))
        at += 6 * modes * n * n
        factor = work[at : at + modes * modes * n * n].reshape((modes * n, modes * n))
        at += modes * modes * n * n
        solved = work[at : at + modes * n * (6 * n + 1)].reshape((modes * n, 6 * n + 1))
        strain = np.zeros(modes)
        for k in range(modes):
            for r in range(3):
                for col in range(3):
                    strain[k] += basis[k, r, col] * 0.5 * (g[r, col] + g[col, r])
        if not fts_mobility(x, y, z, basis, strain, components, mobility, ambient, couplings, factor, solved):
            return False
    else:
        rpy_mobility(x, y, z, mobility)
        ambient[:] = 0.0
    interacting_system(ab, rhs, unknowns, components, mobility, ambient, math.pi / pi, xs, ys, zs, g, spin, hh, a, b)
    if not solve_dense(a, b):
        return False
    for i in range(rhs.size):  # a loop: a slice copy compiles a shape check and its message
        rhs[i] = b[i]
    return True
