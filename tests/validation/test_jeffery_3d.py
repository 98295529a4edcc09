"""Jeffery's orbits in three dimensions (``fibrerun.physics.jeffery``), the reference for the 3-D
chain: integrated from Jeffery's equation for the axis, phi turns as in the plane whatever the
orbit, and the orbit constant C holds."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrerun.physics import Jeffery, chain_axis_ratio


def axis(theta_deg, phi_deg):
    theta, phi = np.radians(theta_deg), np.radians(phi_deg)
    return np.array([np.sin(theta) * np.sin(phi), np.sin(theta) * np.cos(phi), np.cos(theta)])


def angles(p):
    return np.degrees(np.arccos(p[2])), np.degrees(np.arctan2(p[0], p[1]))


@settings(max_examples=20, deadline=None)
@given(r_e=st.floats(1.5, 12.0), theta0=st.floats(5.0, 85.0))
def test_jefferys_equation_keeps_the_orbit_constant_and_the_planar_phi(r_e, theta0):
    jeffery = Jeffery(r_e)
    p = axis(theta0, 0.0)
    c0 = jeffery.orbit_constant(theta0, 0.0)
    h, steps = jeffery.period / 4000, 4000  # one period, RK4
    for k in range(1, steps + 1):
        k1 = jeffery.axis_rate(p)
        k2 = jeffery.axis_rate(p + 0.5 * h * k1)
        k3 = jeffery.axis_rate(p + 0.5 * h * k2)
        k4 = jeffery.axis_rate(p + h * k3)
        p = p + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        p /= np.linalg.norm(p)
        if k % 500 == 0:
            theta, phi = angles(p)
            assert jeffery.orbit_constant(theta, phi) == pytest.approx(c0, rel=1e-7)
            expected = jeffery.phi(k * h)
            assert (phi - expected + 180.0) % 360.0 - 180.0 == pytest.approx(0.0, abs=1e-6)
            assert theta == pytest.approx(float(jeffery.theta(phi, c0)), abs=1e-6)


def test_the_orbit_constant_spans_vorticity_axis_to_shear_plane():
    jeffery = Jeffery(chain_axis_ratio(10))
    assert jeffery.orbit_constant(0.0, 30.0) == 0.0
    assert jeffery.orbit_constant(89.999999, 0.0) > 1e6
    c = jeffery.orbit_constant(40.0, 0.0)
    assert float(jeffery.theta(90.0, c)) > 40.0  # the orbit leans towards the flow direction
    assert float(jeffery.theta(0.0, c)) == pytest.approx(40.0, abs=1e-12)
