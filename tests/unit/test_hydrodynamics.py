"""The RPY mobility (issue 15) against a direct NumPy evaluation, its symmetry and positive
definiteness over random chain shapes with overlaps, the rigid chain's resistance, and the
implicit schemes' interacting solve against the resistance form solved by NumPy."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from fibrerun.analysis.multiblob import calibrated_chain, reference_chains
from fibrerun.kernels.blocks import block_add
from fibrerun.kernels.dense import solve_dense
from fibrerun.kernels.hydrodynamics import (
    STRESSLET_BASIS,
    interaction_size,
    rpy_mobility,
    rpy_stresslet_couplings,
    solve_interacting,
    strain_components,
)
from fibrerun.physics import chain_axis_ratio
from fibrerun.physics.resistance import (
    rigid_chain_axis_ratio,
    rigid_chain_friction,
    rigid_chain_turning_rate,
    slowest_relaxation_time,
)


def direct(centres: np.ndarray) -> np.ndarray:
    """The mobility written out pair by pair from Wajnryb et al. (2013), eqs. for equal spheres."""
    n = len(centres)
    m = np.zeros((6 * n, 6 * n))
    eye = np.eye(3)
    for i in range(n):
        for j in range(n):
            if i == j:
                m[6 * i : 6 * i + 3, 6 * j : 6 * j + 3] = eye / (6 * np.pi)
                m[6 * i + 3 : 6 * i + 6, 6 * j + 3 : 6 * j + 6] = eye / (8 * np.pi)
                continue
            d = centres[i] - centres[j]
            r = np.linalg.norm(d)
            ee = np.outer(d, d) / r**2
            if r >= 2:
                tt = ((1 + 2 / (3 * r**2)) * eye + (1 - 2 / r**2) * ee) / (8 * np.pi * r)
                rr = (3 * ee - eye) / (16 * np.pi * r**3)
                c = 1 / (8 * np.pi * r**2)
            else:
                tt = ((1 - 9 * r / 32) * eye + 3 * r / 32 * ee) / (6 * np.pi)
                rr = ((1 - 27 * r / 32 + 5 * r**3 / 64) * eye + (9 * r / 32 - 3 * r**3 / 64) * ee) / (8 * np.pi)
                c = r * (1 - 3 * r / 8) / (16 * np.pi)
            e = d / r
            # w_i = c F_j x e: the matrix of F -> F x e
            cross = np.array([np.cross(f, e) for f in eye]).T
            m[6 * i : 6 * i + 3, 6 * j : 6 * j + 3] = tt
            m[6 * i + 3 : 6 * i + 6, 6 * j + 3 : 6 * j + 6] = rr
            m[6 * i + 3 : 6 * i + 6, 6 * j : 6 * j + 3] = c * cross
            m[6 * i : 6 * i + 3, 6 * j + 3 : 6 * j + 6] = c * cross
    return m


def mobility(centres: np.ndarray) -> np.ndarray:
    out = np.zeros((6 * len(centres), 6 * len(centres)))
    rpy_mobility(*(np.ascontiguousarray(centres[:, k]) for k in range(3)), out)
    return out


chains = st.integers(2, 7).flatmap(
    lambda n: st.tuples(
        st.lists(st.floats(0.05, 3.0), min_size=n - 1, max_size=n - 1),  # bond lengths, overlaps included
        st.lists(st.tuples(st.floats(-math.pi, math.pi), st.floats(0.0, math.pi)), min_size=n - 1, max_size=n - 1),
    )
)


def _centres(chain, planar: bool = False) -> np.ndarray:
    lengths, angles = chain
    if planar:
        angles = [(p, math.pi / 2) for p, _ in angles]
    steps = [
        length * np.array([math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t)])
        for length, (p, t) in zip(lengths, angles)
    ]
    return np.vstack([np.zeros(3), np.cumsum(steps, axis=0)])


@settings(max_examples=150, deadline=None)
@given(chains)
def test_the_mobility_is_the_direct_evaluation_symmetric_and_positive_definite(chain):
    """Any chain of distinct centres, overlaps included (two centres in one place make M only
    semidefinite: ``test_coincident_centres_take_the_overlapping_forms_limit``)."""
    centres = _centres(chain)
    assume(min(np.linalg.norm(a - b) for i, a in enumerate(centres) for b in centres[:i]) > 0.01)
    m = mobility(centres)
    np.testing.assert_allclose(m, direct(centres), rtol=1e-12, atol=1e-15)
    np.testing.assert_array_equal(m, m.T)
    assert np.linalg.eigvalsh(m).min() > 0.0


def test_the_pair_terms_are_continuous_where_the_spheres_touch():
    inside = mobility(np.array([[0.0, 0.0, 0.0], [0.0, 2.0 - 1e-12, 0.0]]))
    outside = mobility(np.array([[0.0, 0.0, 0.0], [0.0, 2.0 + 1e-12, 0.0]]))
    np.testing.assert_allclose(inside, outside, atol=1e-11)
    # and the interaction is there: the pair's blocks are not zero
    assert np.abs(inside[:6, 6:]).max() > 0.01


def test_free_draining_the_rigid_chain_has_the_known_axis_ratio():
    for n in (10, 60):
        assert rigid_chain_axis_ratio(n, False) == pytest.approx(chain_axis_ratio(n), rel=1e-12)


@pytest.mark.parametrize("phi", [20.0, 45.0, 75.0, 130.0])
def test_with_interaction_the_rigid_chain_turns_with_jefferys_form_exactly(phi):
    re = rigid_chain_axis_ratio(10, True)
    c, s = math.cos(math.radians(phi)), math.sin(math.radians(phi))
    assert rigid_chain_turning_rate(10, phi, True) == pytest.approx((re**2 * c * c + s * s) / (re**2 + 1), rel=1e-12)


def test_each_level_against_the_exact_chain():
    """The rigid chain's r_e against the converged Stokes solution (the multiblob reference,
    ``fibrerun/data/multiblob-chains.yaml``): the stresslet level within 1 % from N = 10 on (0.8 %
    high at N = 10), the force-torque level 4 to 6 % low, free draining 14 % low at N = 10 and
    within 0.5 % at N = 60, where its errors cancel; so the force-torque level's agreement with
    Trevelyan & Mason's 39.8 (0.7 %) is its own error's."""
    exact = {row.elements: row.axis_ratio for row in reference_chains()}
    for n in (10, 60):
        assert abs(rigid_chain_axis_ratio(n, True, level="fts") / exact[n] - 1) < 0.01
        assert -0.06 < rigid_chain_axis_ratio(n, True, level="ft") / exact[n] - 1 < -0.04
    assert rigid_chain_axis_ratio(10, False) / exact[10] - 1 == pytest.approx(-0.143, abs=0.005)
    assert abs(rigid_chain_axis_ratio(60, False) / exact[60] - 1) < 0.005
    assert rigid_chain_axis_ratio(60, True, level="ft") == pytest.approx(39.8, rel=0.01)


def test_the_stored_reference_is_what_the_multiblob_solver_computes():
    """The stored samples (an hour of solves) against a fresh solve of the two cheapest."""
    doublet = next(row for row in reference_chains() if row.elements == 2)
    for m, stored in list(zip(doublet.m, doublet.samples))[:2]:
        assert calibrated_chain(2, m).axis_ratio() == pytest.approx(stored, rel=1e-7)


@settings(max_examples=25, deadline=None)
@given(chains, st.floats(0.0, 2.0), st.integers(0, 2**32 - 1), st.booleans())
def test_the_interacting_solve_is_the_resistance_form_solved_by_numpy(chain, hh, seed, stresslets):
    """``solve_interacting`` multiplies the momentum rows through by M; solving the resistance
    form ``(P + R (I - hh g)) x = r0 + R (U(r*) + u_s)`` with R = M^-1 by NumPy must give the
    same x. The block-tridiagonal system is random (well conditioned), with the planar
    unknowns [u, v, w, f] per element. At the stresslet level M and u_s are the grand mobility's reduction, built here
    from its blocks by NumPy."""
    centres = _centres(chain, planar=True)
    assume(min(np.linalg.norm(a - b) for i, a in enumerate(centres) for b in centres[:i]) > 0.05)
    n = len(centres)
    rng = np.random.default_rng(seed)
    stride = 4
    nu = stride * n
    dense = rng.normal(size=(nu, nu)) + 4.0 * nu * np.eye(nu)
    dense[np.abs(np.subtract.outer(np.arange(nu) // stride, np.arange(nu) // stride)) > 1] = 0.0
    ab = np.zeros((n, 3, stride, stride))
    for i in range(nu):
        for j in range(nu):
            if abs(i // stride - j // stride) <= 1:
                block_add(ab, stride, i, j, dense[i, j])
    rhs = rng.normal(size=nu)
    gradient = np.zeros((3, 3))
    gradient[:2, :2] = rng.normal(size=(2, 2))
    spin = np.array([0.0, 0.0, rng.normal()])
    xs, ys = centres[:, 0] + 0.1, centres[:, 1] - 0.2
    unknowns, components = np.array([0, 1, 2]), np.array([0, 1, 5])
    velocity_rows = (stride * np.arange(n)[:, None] + unknowns).ravel()
    centres3 = np.column_stack([centres[:, 0], centres[:, 1], np.zeros(n)])
    mob = mobility(centres3)
    disturbance = np.zeros(6 * n)
    if stresslets:
        b_, c_ = np.zeros((6 * n, 5 * n)), np.zeros((5 * n, 5 * n))
        rpy_stresslet_couplings(*(centres3[:, k].copy() for k in range(3)), STRESSLET_BASIS, b_, c_)
        mob = mob - b_ @ np.linalg.solve(c_, b_.T)
        disturbance = -b_ @ np.linalg.solve(c_, np.tile(strain_components(gradient), n))
    picked = (6 * np.arange(n)[:, None] + components).ravel()
    resistance = np.linalg.inv(mob[np.ix_(picked, picked)])
    flow = np.zeros((3 * n, nu))  # (I - hh g) on each element's u, v and w
    ambient = np.zeros(3 * n)
    for i in range(n):
        b = stride * i
        flow[3 * i : 3 * i + 2, b : b + 2] = np.eye(2) - hh * gradient[:2, :2]
        flow[3 * i + 2, b + 2] = 1.0
        ambient[3 * i : 3 * i + 3] = (
            gradient[0, 0] * xs[i] + gradient[0, 1] * ys[i],
            gradient[1, 0] * xs[i] + gradient[1, 1] * ys[i],
            spin[2],
        )
    ambient += disturbance[picked]
    expected_matrix, expected_rhs = dense.copy(), rhs.copy()
    expected_matrix[velocity_rows] += resistance @ flow
    expected_rhs[velocity_rows] += resistance @ ambient
    expected = np.linalg.solve(expected_matrix, expected_rhs)
    z = np.zeros(n)
    work = np.zeros(interaction_size(nu, n, stresslets))
    pi = math.pi
    ok = solve_interacting(
        ab,
        rhs,
        unknowns,
        components,
        centres[:, 0].copy(),
        centres[:, 1].copy(),
        z,
        pi,
        xs,
        ys,
        z,
        gradient,
        spin,
        hh,
        work,
        stresslets,
    )
    assert ok
    np.testing.assert_allclose(rhs, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())


def test_the_dense_solve_pivots_and_reports_a_singular_matrix():
    a = np.array([[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]])
    b = np.array([1.0, 2.0, 3.0])
    x = b.copy()
    assert solve_dense(a.copy(), x)
    np.testing.assert_allclose(a @ x, b, rtol=1e-14)
    assert not solve_dense(np.array([[1.0, 2.0], [2.0, 4.0]]), np.array([1.0, 1.0]))


def test_coincident_centres_take_the_overlapping_forms_limit():
    m = mobility(np.zeros((2, 3)))
    np.testing.assert_array_equal(m[:6, 6:], m[:6, :6])  # two spheres in one place move as one
    assert np.isfinite(m).all()


def test_the_slowest_relaxation_is_an_elements_alone_and_slower_when_shielded():
    c_tr, c_rot = 0.6, 0.36
    alone = max(c_tr / (6 * np.pi), c_rot / (8 * np.pi))
    assert slowest_relaxation_time(1, c_tr, c_rot) == pytest.approx(alone, rel=1e-14)
    # a straight chain moving as one is shielded: lengthwise its friction per element is
    # zeta_par / N, and its relaxation at least C_tr N / zeta_par
    zeta_par, _ = rigid_chain_friction(60, True)
    assert slowest_relaxation_time(60, c_tr, c_rot) >= c_tr * 60 / zeta_par * (1 - 1e-12)
    assert slowest_relaxation_time(60, c_tr, c_rot) > 5 * alone


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 40), st.integers(0, 2**32 - 1))
def test_the_dense_solve_is_numpys_for_any_size_and_pivoting(n, seed):
    """Odd and even sizes (the pivots go two columns at a time), rows that need swapping."""
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(n, n))
    a[0, 0] = 0.0  # the first pivot must be found below
    b = rng.normal(size=n)
    assume(np.linalg.cond(a) < 1e8)
    x = b.copy()
    assert solve_dense(a.copy(), x)
    np.testing.assert_allclose(x, np.linalg.solve(a, b), rtol=1e-7, atol=1e-7 * np.abs(x).max())
