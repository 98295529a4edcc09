"""Forces, the explicit update and the no-slip impulse against plain NumPy, and their invariants."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrerun.kernels.forces import bending_torques, explicit_velocity_update, spring_forces
from fibrerun.kernels.geometry import bond_frames
from fibrerun.kernels.noslip import apply_tangential_impulse, noslip_residual, noslip_system
from fibrerun.kernels.tridiagonal import solve_exact

C_TR, C_ROT = 0.63, 1.1


def random_chain(rng, n, wobble=0.3):
    """A bent, stretched chain with random velocities."""
    heading = np.cumsum(rng.uniform(-wobble, wobble, n - 1)) + rng.uniform(0, 2 * np.pi)
    lengths = 2.0 * (1.0 + rng.uniform(-0.05, 0.05, n - 1))
    x = np.concatenate([[0.0], np.cumsum(lengths * np.sin(heading))])
    y = np.concatenate([[0.0], np.cumsum(lengths * np.cos(heading))])
    theta, u, v, w = (rng.normal(size=n) for _ in range(4))
    return x, y, theta, u, v, w


def frames(x, y):
    n = x.size
    nx, ny, length = (np.zeros(n + 1) for _ in range(3))
    bond_frames(x, y, nx, ny, length)
    return nx, ny, length


def padded(values):
    return np.concatenate([[0.0], values, [0.0]])


@settings(max_examples=40, deadline=None)
@given(n=st.integers(2, 40), seed=st.integers(0, 2**32 - 1))
def test_bond_frames_forces_torques_match_numpy(n, seed):
    rng = np.random.default_rng(seed)
    x, y, theta, *_ = random_chain(rng, n)
    ks, kb = padded(rng.uniform(1, 10, n - 1)), padded(rng.uniform(1, 10, n - 1))
    nx, ny, length = frames(x, y)
    d = np.stack([np.diff(x), np.diff(y)])
    ell = np.hypot(*d)
    np.testing.assert_allclose(length[1:n], ell, rtol=1e-14)
    np.testing.assert_allclose(nx[1:n], d[0] / ell, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(ny[1:n], d[1] / ell, rtol=1e-13, atol=1e-15)
    fs, tb = np.zeros(n + 1), np.zeros(n + 1)
    spring_forces(length, ks, fs)
    bending_torques(theta, kb, tb)
    # l - 2 cancels near rest length: compare to k_s times a few ulps of l
    np.testing.assert_allclose(fs[1:n], -ks[1:n] * (ell - 2.0), rtol=1e-12, atol=1e-14 * ks.max())
    np.testing.assert_allclose(tb[1:n], kb[1:n] * np.diff(theta), rtol=1e-13)
    assert fs[0] == fs[n] == tb[0] == tb[n] == 0.0


@settings(max_examples=40, deadline=None)
@given(n=st.integers(2, 40), seed=st.integers(0, 2**32 - 1), drag=st.booleans())
def test_explicit_update_matches_numpy_and_springs_sum_to_zero(n, seed, drag):
    rng = np.random.default_rng(seed)
    x, y, theta, u, v, w = random_chain(rng, n)
    nx, ny, length = frames(x, y)
    fs, tb = padded(rng.normal(size=n - 1)), padded(rng.normal(size=n - 1))
    dt = 1e-3
    uu, vv, ww = u.copy(), v.copy(), w.copy()
    explicit_velocity_update(y, uu, vv, ww, nx, ny, fs, tb, 6 * np.pi, 8 * np.pi, np.full(n, dt / C_TR), np.full(n, dt / C_ROT), drag)
    spring_x = -(nx[1:] * fs[1:] - nx[:-1] * fs[:-1])
    spring_y = -(ny[1:] * fs[1:] - ny[:-1] * fs[:-1])
    hydro = drag * np.stack([-6 * np.pi * (u - y), -6 * np.pi * v, -8 * np.pi * (w + 0.5)])
    np.testing.assert_allclose(uu, u + dt / C_TR * (hydro[0] + spring_x), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(vv, v + dt / C_TR * (hydro[1] + spring_y), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(ww, w + dt / C_ROT * (hydro[2] + np.diff(tb)), rtol=1e-12, atol=1e-14)
    assert abs(spring_x.sum()) < 1e-12 * (1 + np.abs(fs).sum())
    assert abs(spring_y.sum()) < 1e-12 * (1 + np.abs(fs).sum())


def solve_noslip(x, y, u, v, w):
    n = x.size
    nx, ny, _ = frames(x, y)
    ft = np.zeros(n + 1)
    sub, diag, sup = (np.zeros(n - 1) for _ in range(3))
    noslip_system(u, v, w, nx, ny, np.full(n, 1 / C_TR), np.full(n, 1 / C_ROT), sub, diag, sup, ft[1:n])
    solve_exact(sub, diag, sup, ft[1:n])
    return nx, ny, ft


@settings(max_examples=60, deadline=None)
@given(n=st.integers(2, 60), seed=st.integers(0, 2**32 - 1))
def test_impulse_enforces_no_slip_and_conserves_momentum(n, seed):
    rng = np.random.default_rng(seed)
    x, y, _, u, v, w = random_chain(rng, n)
    u0, v0 = u.copy(), v.copy()
    nx, ny, ft = solve_noslip(x, y, u, v, w)
    apply_tangential_impulse(u, v, w, nx, ny, ft, np.full(u.size, 1 / C_TR), np.full(u.size, 1 / C_ROT))
    residual = np.zeros(n - 1)
    noslip_residual(u, v, w, nx, ny, residual)
    assert np.max(np.abs(residual)) < 1e-10
    # internal impulses: total linear momentum unchanged
    assert abs(np.sum(u - u0)) < 1e-11 * (1 + np.abs(ft).sum())
    assert abs(np.sum(v - v0)) < 1e-11 * (1 + np.abs(ft).sum())


def test_impulse_conserves_angular_momentum_at_rest_length():
    """At rest-length bonds both elements share the contact point, so the impulse pair
    exerts no net torque about the origin."""
    rng = np.random.default_rng(5)
    n = 9
    heading = np.cumsum(rng.uniform(-0.4, 0.4, n - 1))
    x = np.concatenate([[0.0], np.cumsum(2 * np.sin(heading))])
    y = np.concatenate([[0.0], np.cumsum(2 * np.cos(heading))])
    u, v, w = rng.normal(size=(3, n))
    before = C_TR * np.sum(x * v - y * u) + C_ROT * np.sum(w)
    nx, ny, ft = solve_noslip(x, y, u, v, w)
    apply_tangential_impulse(u, v, w, nx, ny, ft, np.full(u.size, 1 / C_TR), np.full(u.size, 1 / C_ROT))
    after = C_TR * np.sum(x * v - y * u) + C_ROT * np.sum(w)
    assert after == pytest.approx(before, abs=1e-10)


def test_kernels_agree_with_py_func():
    rng = np.random.default_rng(3)
    x, y, theta, u, v, w = random_chain(rng, 7)
    nx, ny, ft = solve_noslip(x, y, u.copy(), v.copy(), w.copy())
    pairs = []
    for fn in (apply_tangential_impulse, apply_tangential_impulse.py_func):
        uu, vv, ww = u.copy(), v.copy(), w.copy()
        fn(uu, vv, ww, nx, ny, ft, np.full(7, 1 / C_TR), np.full(7, 1 / C_ROT))
        pairs.append((uu, vv, ww))
    for a, b in zip(*pairs):
        np.testing.assert_array_equal(a, b)
    out = []
    for fn in (explicit_velocity_update, explicit_velocity_update.py_func):
        uu, vv, ww = u.copy(), v.copy(), w.copy()
        fn(y, uu, vv, ww, nx, ny, padded(np.ones(6)), padded(np.ones(6)), 18.8, 25.1, np.full(7, 1e-3), np.full(7, 2e-3), True)
        out.append(np.concatenate([uu, vv, ww]))
    np.testing.assert_array_equal(*out)
