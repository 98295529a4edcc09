"""Analytic limits: a rigid chain obeys Jeffery's equation; the centroid follows the fluid.

Rigid, inertialess, free-draining chain of N spheres (drag 6 pi, torque 8 pi, rolling
contacts): torque balance about the centroid gives

    dphi/dt = [6 pi S cos^2 phi + 4 pi N] / (6 pi S + 8 pi N),   S = sum s_i^2 = N (N^2 - 1) / 3,

which is Jeffery's Eq. 1.3 with r_e^2 = 1 + (N^2 - 1)/2, i.e. r_e = sqrt((N^2 + 1)/2).
"""

import math

import numpy as np
import pytest

from fibrerun import load_scene, run_scene
from fibrerun.observables import Orientation
from fibrerun.physics import Jeffery, chain_axis_ratio

from ..conftest import TRIAL_1B, merged


@pytest.mark.parametrize("n,k_el,dt", [(4, 1e4, 2e-5), (10, 1e4, 2e-5), (20, 1e5, 2e-5)])
def test_stiff_chain_period_is_jefferys(n, k_el, dt):
    scene = {
        "fibre": {"elements": n, "k_el": k_el, "Re_p": 0.005},
        "start": "centred",
        "integrator": {"dt": dt},
        "stop": {"angle_deg": 360.0},
        "record": {"every": 0.05},
    }
    result = run_scene(load_scene(scene))
    jeffery = Jeffery(chain_axis_ratio(n))
    assert result.summary["TG"] == pytest.approx(jeffery.period, rel=2e-3)
    # phi(t) follows Eq. 1.4 once the start-up (a few C_tr / 6 pi) is over
    orientation = Orientation().compute(result.trajectory)
    shift = result.summary["t180"] - jeffery.crossing_time(180.0)
    late = orientation.t > 1.0
    assert np.max(np.abs(orientation.phi[late] - jeffery.phi(orientation.t[late] - shift))) < 1.5


def test_chain_axis_ratio_reproduces_the_rigid_periods():
    """N = 10 gives Yamamoto and Matsuoka's 45.53; N = 60 the listing's 266.7 for Trial 3(a)."""
    assert Jeffery(chain_axis_ratio(10)).period == pytest.approx(45.53, abs=0.01)
    assert Jeffery(chain_axis_ratio(60)).period == pytest.approx(266.7, abs=0.1)


def test_fibre_at_rest_is_carried_by_the_fluid():
    """C_tr xc'' = 6 pi (yc - xc'), yc fixed: xc = yc (t - tau (1 - exp(-t/tau))), tau = C_tr / 6 pi."""
    scene = merged(
        TRIAL_1B,
        start="upward",
        fibre={"inertia": "cylinder", "wall_density": 5000.0},
        stop={"t_end": 3.0},
        record={"every": 0.01},
    )
    result = run_scene(load_scene(scene))
    tau = result.summary["C_tr"] / (6.0 * math.pi)
    t = result.trajectory.t
    xc = result.trajectory.x.mean(axis=1)
    yc = result.trajectory.y.mean(axis=1)
    np.testing.assert_allclose(yc, yc[0], atol=1e-10)
    # the explicit velocity update lags the exact solution by half a step: y_c dt / 2
    dt = result.summary["dt"]
    np.testing.assert_allclose(xc - xc[0], yc[0] * (t - tau * (1.0 - np.exp(-t / tau))), atol=0.51 * yc[0] * dt)


def test_stiffer_means_slower_tumbling():
    """Fig. 3.22 / Table 3.12: TG falls as k_el falls."""
    periods = [
        run_scene(
            load_scene(
                {
                    "fibre": {"elements": 10, "k_el": k, "Re_p": 0.1},
                    "integrator": {"dt": 1e-4},
                    "stop": {"angle_deg": 360.0},
                }
            )
        ).summary["TG"]
        for k in (1e4, 500, 100)
    ]
    assert periods[0] > periods[1] > periods[2]
