"""A flexible chain along the compressional axis of planar extension buckles above a threshold
(``fibrerun.physics.buckling``): the derived stability problem reproduces Young and Shelley's
slender-body 153.2, restated for the chain's isotropic drag it gives 123.5, and the chain's own
threshold, found by bisection, converges to that at second order in 1/N."""

import numpy as np
import pytest

from fibrerun import load_scene, run_scene
from fibrerun.kernels.geometry import chord_deflection
from fibrerun.physics.buckling import buckling_threshold, chain_eta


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


def chain_threshold(elements: int) -> float:
    low, high = 100.0, 160.0
    assert growth_rate(elements, low) < 0 < growth_rate(elements, high)
    while high - low > 0.05:
        middle = 0.5 * (low + high)
        low, high = (low, middle) if growth_rate(elements, middle) > 0 else (middle, high)
    return 0.5 * (low + high)


def test_the_chain_buckles_at_the_restated_threshold_to_second_order_in_1_over_n():
    continuum = isotropic_threshold()
    errors = [chain_threshold(n) / continuum - 1.0 for n in (20, 40)]
    assert 0.0 < errors[1] < 0.006  # 123.9 at N = 40
    assert 3.0 < errors[0] / errors[1] < 5.5
