"""The 3-D chain's kernels against plain NumPy: bending torque, tangent basis, quaternion
turns, the block no-slip solve, and the no-slip condition after a step."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numba import njit

from fibrerun.kernels.bonds3d import SERIES_SIN_SQUARED, bending_torque_3d, bent_within_series, slip_3d, tangent_basis
from fibrerun.kernels.layout import (
    B_L11,
    B_L12,
    B_L21,
    B_L22,
    B_R1,
    B_R2,
    N_WORK_3D,
    PX,
    PZ,
    VX,
    WX,
)
from fibrerun.kernels.rotation import element_axis, half_turn_libm, quaternion_from_axis, turned
from fibrerun.kernels.thesis3d import N_REDUCED, reduced_size, solve_contacts
from fibrerun.scenes.resolve import load_scene
from fibrerun.simulation.driver import Stepper

unit = st.tuples(*[st.floats(-1.0, 1.0)] * 3).filter(lambda v: 0.1 < math.hypot(*v))


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


@njit
def _torque(kb, lv, rv):
    return bending_torque_3d(kb, lv[0], lv[1], lv[2], rv[0], rv[1], rv[2])


@njit
def _bent_within(lv, rv):
    return bent_within_series(lv[0], lv[1], lv[2], rv[0], rv[1], rv[2])


@njit
def _basis(n):
    return tangent_basis(n[0], n[1], n[2])


@njit
def _turn(q, a):
    cw, sinc = half_turn_libm(0.25 * (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]))
    w, x, y, z = turned(q[0], q[1], q[2], q[3], a[0], a[1], a[2], cw, sinc)
    return np.array(element_axis(w, x, y, z)), math.sqrt(w * w + x * x + y * y + z * z)


@njit
def _quaternion_axis(a):
    w, x, y, z = quaternion_from_axis(a[0], a[1], a[2])
    return np.array(element_axis(w, x, y, z))


@settings(max_examples=200, deadline=None)
@given(unit, unit, st.floats(1e-6, 1.0))
def test_bending_torque_is_k_b_angle_about_the_cross_product(left, right, scale):
    """Both branches (series and atan2): k_b angle (l x r)/|l x r|, angle = acos(l . r)."""
    lv = _unit(left)
    rv = _unit(lv + scale * (_unit(right) - lv))  # from nearly parallel to far apart
    cross = np.cross(lv, rv)
    angle = math.atan2(np.linalg.norm(cross), lv @ rv)
    expected = 2.5 * angle * cross / np.linalg.norm(cross) if np.linalg.norm(cross) > 0 else np.zeros(3)
    np.testing.assert_allclose(_torque(2.5, lv, rv), expected, rtol=1e-12, atol=1e-15)


@settings(max_examples=300, deadline=None)
@given(unit, st.floats(0.0, math.pi))
def test_the_series_is_chosen_by_the_sine_of_the_bending_angle(axis, angle):
    """The choice from the axes' dot product alone is the documented one, sin^2 < 0.01 below
    90 degrees, for unit axes at any angle off the bound."""
    lv = _unit(axis)
    other = _unit(np.cross(lv, [0.3, -0.5, 0.8]))
    rv = lv * math.cos(angle) + other * math.sin(angle)
    s2 = float(np.sum(np.cross(lv, rv) ** 2))
    assume(abs(s2 - SERIES_SIN_SQUARED) > 1e-12)
    assert _bent_within(lv, rv) == (lv @ rv > 0.0 and s2 < SERIES_SIN_SQUARED)


def test_bending_torque_in_the_plane_is_the_thesis_torque():
    """Axes (-sin theta, cos theta, 0): torque k_b (theta_r - theta_l) about z (Eq. 2.12)."""
    for tl, tr in ((0.1, 0.1003), (0.3, -0.2), (1.0, 2.5)):
        lv, rv = np.array([-math.sin(tl), math.cos(tl), 0.0]), np.array([-math.sin(tr), math.cos(tr), 0.0])
        np.testing.assert_allclose(_torque(3.0, lv, rv), [0.0, 0.0, 3.0 * (tr - tl)], rtol=1e-13, atol=1e-16)


@settings(max_examples=200, deadline=None)
@given(unit)
def test_tangent_basis_is_orthonormal_and_right_handed(n):
    nv = _unit(n)
    t1x, t1y, t1z, t2x, t2y, t2z = _basis(nv)
    frame = np.array([[t1x, t1y, t1z], [t2x, t2y, t2z], nv])
    np.testing.assert_allclose(frame @ frame.T, np.eye(3), atol=1e-14)
    np.testing.assert_allclose(np.cross(frame[0], frame[1]), nv, atol=1e-14)


@settings(max_examples=200, deadline=None)
@given(st.floats(-math.pi, math.pi))
def test_the_tangent_basis_of_a_bond_in_the_plane_keeps_the_plane_exactly(angle):
    """In the x-y plane t1 = (n_y, -n_x, 0) and t2 = -z with exact zeros, so that a planar
    fibre in 3-D meets no out-of-plane impulse at all (App. D's tangent)."""
    nx, ny = math.cos(angle), math.sin(angle)
    t1x, t1y, t1z, t2x, t2y, t2z = _basis(np.array([nx, ny, 0.0]))
    assert (t1x, t1y, t1z, t2x, t2y) == (ny, -nx, 0.0, 0.0, 0.0)
    assert t2z == pytest.approx(-1.0, abs=4e-16)


@settings(max_examples=100, deadline=None)
@given(unit, unit, st.floats(0.0, 0.5))
def test_a_turn_is_a_rotation_by_the_rotation_vector(axis, spin, angle):
    """The element axis after ``turned`` is Rodrigues' rotation of the axis before it."""
    a = _unit(axis)
    k = _unit(spin)
    q = np.array(quaternion_from_axis(*a))
    np.testing.assert_allclose(_quaternion_axis(a), a, atol=1e-14)
    after, norm = _turn(q, angle * k)
    rodrigues = a * math.cos(angle) + np.cross(k, a) * math.sin(angle) + k * (k @ a) * (1 - math.cos(angle))
    np.testing.assert_allclose(after, rodrigues, atol=1e-13)
    assert norm == pytest.approx(1.0, abs=1e-14)


@pytest.mark.parametrize("m", [*range(1, 13), 40, 41])
def test_block_solve_matches_a_dense_solve(m):
    """The no-slip system (diagonal d I, coupling blocks as large as they can be) against
    NumPy's dense solve; the kernel takes it divided by d."""
    rng = np.random.default_rng(m)
    work = np.zeros((N_WORK_3D, m + 2))
    d = -(2 / 0.7 + 2 / 0.4)
    dense = np.zeros((2 * m, 2 * m))
    for k in range(1, m + 1):
        dense[2 * k - 2 : 2 * k, 2 * k - 2 : 2 * k] = d * np.eye(2)
        if k >= 2:
            block = rng.uniform(-1, 1, (2, 2)) * (1 / 0.7 + 1 / 0.4) / 2
            work[[B_L11, B_L12, B_L21, B_L22], k] = block.ravel() / d
            dense[2 * k - 2 : 2 * k, 2 * k - 4 : 2 * k - 2] = block
            dense[2 * k - 4 : 2 * k - 2, 2 * k - 2 : 2 * k] = block.T
    rhs = rng.normal(size=2 * m)
    work[B_R1, 1 : m + 1], work[B_R2, 1 : m + 1] = rhs[0::2] / d, rhs[1::2] / d
    solve_contacts(work, np.zeros(reduced_size(m + 1)).reshape((N_REDUCED, -1)), m)
    solution = np.linalg.solve(dense, rhs)
    np.testing.assert_allclose(work[B_R1, 1 : m + 1], solution[0::2], rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(work[B_R2, 1 : m + 1], solution[1::2], rtol=1e-12, atol=1e-14)


@njit
def _slips(state):
    n = state.shape[1]
    out = np.zeros((n - 1, 3))
    for k in range(1, n):
        e = state[PX : PZ + 1, k] - state[PX : PZ + 1, k - 1]
        e = e / math.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])  # no np.dot: it needs scipy in Numba
        v, w = state[VX : VX + 3], state[WX : WX + 3]
        out[k - 1] = slip_3d(
            v[0, k - 1], v[1, k - 1], v[2, k - 1], w[0, k - 1], w[1, k - 1], w[2, k - 1],
            v[0, k], v[1, k], v[2, k], w[0, k], w[1, k], w[2, k], e[0], e[1], e[2],
        )  # fmt: skip
    return out


def test_after_a_step_the_contacts_roll_in_both_tangential_directions():
    """The impulses leave no tangential slip at any contact: both components, out of the plane too.
    The normals are those at the start of the step, as the thesis scheme takes them."""
    scene = {
        "fibre": {"elements": 12, "k_el": 2e3, "Re_p": 0.1},
        "flow": {"gradient": [[0.0, 1.0, 0.3], [0.0, 0.0, 0.0], [0.2, 0.0, 0.0]]},
        "start": {"direction": [0.3, 1.0, 0.6], "shape": "arc", "curvature": 0.2},
        "integrator": {"scheme": "thesis", "dt": 1e-4},
        "stop": {"t_end": 1.0},
    }
    stepper = Stepper(load_scene(scene))
    assert stepper.resolved.plan.stepper == "thesis-3d"
    stepper.advance(50)
    before = stepper.state.copy()
    stepper.advance(1)
    state = stepper.state.copy()
    state[PX : PZ + 1] = before[PX : PZ + 1]  # the normals the step used
    slip = _slips(state)
    normals = np.diff(before[PX : PZ + 1], axis=1).T
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    tangential = slip - (slip * normals).sum(axis=1)[:, None] * normals
    assert np.abs(tangential).max() < 1e-12
    assert np.abs(state[VX + 2]).max() > 1e-3  # the fibre does move out of the plane


@pytest.mark.parametrize("axis", [(0.0, -1.0, 0.0), (0.0, -0.1875, 5.96e-8), (1e-9, -1.0, -1e-9), (0.6, -0.8, 0.0)])
def test_the_start_quaternion_turns_y_onto_any_axis(axis):
    """Near -y too, where the shortest arc's formula loses its precision; in the plane, about z."""
    w, x, y, z = quaternion_from_axis(*axis)
    np.testing.assert_allclose(_quaternion_axis(np.array(axis)), _unit(axis), atol=1e-15)
    if axis[2] == 0.0:
        assert x == 0.0 and y == 0.0
