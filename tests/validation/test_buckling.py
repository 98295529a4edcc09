"""A flexible chain along the compressional axis of planar extension buckles above a threshold
(``fibrerun.physics.buckling``): the derived stability problem reproduces Young and Shelley's
slender-body 153.2, restated for the chain's isotropic drag it gives 123.5, and the chain's own
threshold, found by bisection, converges to that at second order in 1/N."""

import numpy as np
import pytest

from fibrerun import load_scene, run_scene
from fibrerun.kernels.geometry import chord_deflection
from fibrerun.kernels.layout import THETA, X, Y
from fibrerun.physics.buckling import buckling_threshold, chain_eta
from fibrerun.simulation import Stepper


def richardson(coarse: float, fine: float) -> float:
    return fine + (fine - coarse) / 3.0  # second-order differences


def test_the_slender_body_threshold_is_young_and_shelleys():
    assert richardson(buckling_threshold(0.5, 101), buckling_threshold(0.5, 201)) == pytest.approx(153.2, abs=0.05)


def isotropic_threshold() -> float:
    return richardson(buckling_threshold(1.0, 101), buckling_threshold(1.0, 201))


def test_isotropic_drag_buckles_earlier():
    assert isotropic_threshold() == pytest.approx(123.50, abs=0.02)


def growth_rate(elements: int, eta: float) -> float:
    """The chain's growth rate (units of the strain rate) of a slight symmetric bend, along the
    compressional axis, overdamped and inextensible, at elasto-viscous number eta."""
    k_el = 192.0 * elements**4 / eta  # eta = zeta L^4 / EI for a solid fibre
    scene = {
        "fibre": {"elements": elements, "k_el": k_el, "Re_p": 0.01},
        "flow": "planar_extension",
        "effects": ["drag", "inextensible", "bending", "no_slip"],
        "start": {"shape": "arc", "curvature": 1e-6 / elements, "anchor": "centred"},
        "integrator": {"scheme": "li-bdf2", "dt": 0.005},
        "stop": {"t_end": 6.0},
        "record": {"every": 0.1},
    }
    resolved = load_scene(scene)
    assert chain_eta(resolved.constants, elements) == pytest.approx(eta, rel=1e-12)
    traj = run_scene(resolved).trajectory
    deflection = np.array([chord_deflection(traj.x[i], traj.y[i]) for i in range(traj.t.size)])
    late = traj.t >= 3.0
    return float(np.polyfit(traj.t[late], np.log(deflection[late]), 1)[0])


def chain_threshold(elements: int, growth=growth_rate) -> float:
    low, high = 100.0, 160.0
    assert growth(elements, low) < 0 < growth(elements, high)
    while high - low > 0.05:
        middle = 0.5 * (low + high)
        low, high = (low, middle) if growth(elements, middle) > 0 else (middle, high)
    return 0.5 * (low + high)


def eigen_growth(elements: int, eta: float, h: float = 1e-7, eps: float = 1e-6) -> float:
    """The same chain's linear stability computed, not simulated: the growth rate of its least
    stable symmetric bending mode, an eigenvalue of the Jacobian of its velocities (one li-euler
    step of h, central differences of eps) about the straight state along the compressional axis.

    The chain's state (x, y, theta) also holds directions the dynamics never leave nor restore:
    bond lengths (held at 2) and the rolling invariants theta_k + theta_k-1 - 2 alpha_k (the no-slip
    condition keeps them; Eq. 2.25). The Jacobian is taken on the rest, the tangent space of
    inextensible rolling chains, where only the physical modes live."""
    n = elements
    scene = {
        "fibre": {"elements": n, "k_el": 192.0 * n**4 / eta, "Re_p": 0.01},
        "flow": "planar_extension",
        "effects": ["drag", "inextensible", "bending", "no_slip"],
        "start": {"anchor": "centred"},
        "integrator": {"scheme": "li-euler", "dt": h},
        "stop": {"t_end": 1.0},
    }
    resolved = load_scene(scene)
    start, _, _ = resolved.initial_state()
    q0 = start[[X, Y, THETA]].ravel()

    def velocity(q):
        stepper = Stepper(resolved)
        stepper.state[X], stepper.state[Y], stepper.state[THETA] = q[:n], q[n : 2 * n], q[2 * n :]
        stepper.advance(1)
        return (stepper.state[[X, Y, THETA]].ravel() - q) / h

    jacobian = np.column_stack([(velocity(q0 + eps * e) - velocity(q0 - eps * e)) / (2 * eps) for e in np.eye(3 * n)])
    # about the straight chain along y: a bond's length moves with dy, its angle alpha with -dx / 2
    constraints = np.zeros((2 * (n - 1), 3 * n))
    for k in range(1, n):
        constraints[k - 1, [n + k, n + k - 1]] = 1.0, -1.0  # length
        constraints[n - 2 + k, [2 * n + k, 2 * n + k - 1, k, k - 1]] = 1.0, 1.0, 1.0, -1.0  # rolling
    _, singular, vt = np.linalg.svd(constraints)
    tangent = vt[np.sum(singular > 1e-10) :].T
    assert np.linalg.norm(constraints @ jacobian @ tangent) < 1e-4 * np.linalg.norm(jacobian @ tangent)  # invariant
    values, vectors = np.linalg.eig(tangent.T @ jacobian @ tangent)
    growth = -np.inf
    for value, vector in zip(values, vectors.T):
        v = np.real(tangent @ vector)
        x = v[:n]
        transverse = np.linalg.norm(x) > 0.5 * np.linalg.norm(v)
        symmetric = np.linalg.norm(x - x[::-1]) < 1e-6 * np.linalg.norm(x)
        translation = np.linalg.norm(x - x.mean()) < 1e-6 * np.linalg.norm(x)
        if transverse and symmetric and not translation and abs(value.imag) < 1e-8 * max(1.0, abs(value)):
            growth = max(growth, value.real)
    return growth


def test_the_chain_buckles_at_the_restated_threshold_to_second_order_in_1_over_n():
    continuum = isotropic_threshold()
    errors = [chain_threshold(n) / continuum - 1.0 for n in (20, 40)]
    assert 0.0 < errors[1] < 0.006  # 123.9 at N = 40
    assert 3.0 < errors[0] / errors[1] < 5.5


@pytest.mark.parametrize("elements", [10, 20])
def test_the_chains_computed_stability_agrees_with_its_simulated_buckling(elements):
    computed, simulated = chain_threshold(elements, eigen_growth), chain_threshold(elements)
    assert computed == pytest.approx(simulated, rel=2e-3)
