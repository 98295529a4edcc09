"""Dimensionless groups and element constants against the thesis (Tables 3.5, 3.9; App. A, C)."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from fibrerun.physics import (
    Groups,
    Jeffery,
    bending_number_342,
    bending_number_343,
    element_constants,
    groups_from_physical,
)

SERIES1 = dict(
    elements=10,
    outer_radius=1e-4,
    wall_ratio=0.0,
    wall_density=1000.0,
    youngs_modulus=100.0,
    viscosity=1e-3,
    fluid_density=1000.0,
    shear_rate=10.0,
)


def test_series1_groups():
    g = groups_from_physical(**SERIES1)
    assert g.Re_p == pytest.approx(0.1) and g.k_el == pytest.approx(1e4)
    assert element_constants(g).k_b == pytest.approx(3927, rel=1e-3)  # "k_b of 3930" (Sec. 3.2.1)


@pytest.mark.parametrize(
    "k_el,k_b,k_s",
    [(2e6, 7.85e5, 3.14e6), (1e6, 3.93e5, 1.57e6), (5e5, 1.96e5, 7.85e5), (1e5, 3.93e4, 1.57e5), (1e4, 3.93e3, 1.57e4)],
)
def test_table_3_9_constants(k_el, k_b, k_s):
    c = element_constants(Groups(elements=60, k_el=k_el, Re_p=0.15))
    assert c.k_b == pytest.approx(k_b, rel=3e-3) and c.k_s == pytest.approx(k_s, rel=3e-3)


def test_sphere_against_cylinder_ratios_of_sec_3_2_1():
    """C_tr grows by 50 % and C_rot to 218 % from sphere to cylinder at equal Re_p."""
    cyl = element_constants(Groups(elements=10, k_el=1e4, Re_p=0.1, inertia="cylinder"))
    sph = element_constants(Groups(elements=10, k_el=1e4, Re_p=0.1, inertia="sphere"))
    assert cyl.C_tr / sph.C_tr == pytest.approx(1.5)
    assert cyl.C_rot / sph.C_rot == pytest.approx(2.1875)


@given(a=st.floats(0.0, 0.95), s_fw=st.floats(0.01, 10.0), radius=st.floats(1e-6, 1e-3), g=st.floats(1.0, 1e4))
def test_dimensional_and_dimensionless_forms_agree_with_appendix_a(a, s_fw, radius, g):
    eta, rho_f, e = 1e-3, 1000.0, 500.0
    groups = groups_from_physical(
        elements=12,
        outer_radius=radius,
        wall_ratio=a,
        wall_density=s_fw * rho_f,
        youngs_modulus=e,
        viscosity=eta,
        fluid_density=rho_f,
        shear_rate=g,
    )
    c = element_constants(groups)
    # Appendix A directly, in SI units
    m_fw = 2 * math.pi * radius**3 * (1 - a**2) * s_fw * rho_f
    m_f = 2 * math.pi * radius * (a * radius) ** 2 * rho_f
    inertia = m_fw / 12 * (3 * (a * radius) ** 2 + 7 * radius**2) + m_f / 12 * (3 * (a * radius) ** 2 + 4 * radius**2)
    assert c.C_rot == pytest.approx(inertia * g / (radius**3 * eta), rel=1e-10)
    assert c.C_tr == pytest.approx((m_fw + m_f) * g / (radius * eta), rel=1e-10)
    again = element_constants(Groups(elements=12, k_el=groups.k_el, Re_p=groups.Re_p, wall_ratio=a, density_ratio=s_fw))
    assert again.C_rot == pytest.approx(c.C_rot, rel=1e-12) and again.C_tr == pytest.approx(c.C_tr, rel=1e-12)


def test_listing_wall_mass_slip_changes_only_c_rot():
    g = Groups(elements=10, k_el=1e4, Re_p=1.0, density_ratio=10.0)
    right, slip = element_constants(g), element_constants(g, wall_mass_density="fluid")
    assert slip.C_tr == right.C_tr and slip.C_rot == pytest.approx(right.C_rot / 10.0)


TABLE_3_12 = [
    (50, 6.25e-3, 3.11e-3),
    (100, 1.25e-2, 6.23e-3),
    (200, 2.50e-2, 1.25e-2),
    (500, 6.25e-2, 3.11e-2),
    (1000, 0.125, 6.23e-2),
    (2000, 0.250, 0.125),
    (4000, 0.500, 0.250),
    (10000, 1.25, 0.623),
]
TABLE_3_13 = [
    (1e4, 5.79e-3, 1.17e-3),
    (1e5, 5.79e-2, 1.17e-2),
    (5e5, 0.289, 5.86e-2),
    (1e6, 0.579, 0.117),
    (2e6, 1.16, 0.234),
]


@pytest.mark.parametrize("n,row", [(10, r) for r in TABLE_3_12] + [(60, r) for r in TABLE_3_13])
def test_bending_numbers_match_tables_3_12_and_3_13(n, row):
    k_el, b342, b343 = row
    g = Groups(elements=n, k_el=k_el, Re_p=0.1)
    assert bending_number_342(g) == pytest.approx(b342, rel=5e-3)
    assert bending_number_343(g) == pytest.approx(b343, rel=5e-3)


def test_practical_example_bending_number():
    """Sec. 3.4: a_o 25 um, G 1000, EI 1e-12, r_c 100 gives B(3.43) = 0.058."""
    a_o, eta, g_rate, ei = 25e-6, 1e-3, 1000.0, 1e-12
    e = ei / (math.pi / 4 * a_o**4)
    assert bending_number_343(Groups(elements=100, k_el=e / (eta * g_rate), Re_p=0.1)) == pytest.approx(0.058, rel=0.02)


@pytest.mark.parametrize("r_e,period,quarter", [(7.76, 49.57, 12.39), (39.8, 250.23, 62.56)])
def test_jeffery_period_and_crossings(r_e, period, quarter):
    j = Jeffery(r_e)
    assert j.period == pytest.approx(period, abs=0.01)
    for k in range(1, 5):
        assert j.crossing_time(90.0 * k) == pytest.approx(k * j.period / 4)
        assert j.phi(j.crossing_time(90.0 * k)) == pytest.approx(90.0 * k, abs=1e-6)
    assert j.crossing_time(90.0) == pytest.approx(quarter, abs=0.01)


def test_jeffery_phi_solves_its_rate_equation():
    j = Jeffery(7.76)
    t = [0.3, 5.0, 12.0, 24.0, 40.0]
    h = 1e-5
    rates = [(j.phi(ti + h) - j.phi(ti - h)) / (2 * h) for ti in t]
    assert rates == pytest.approx([math.degrees(j.rate(j.phi(ti))) for ti in t], rel=1e-6)
    assert j.crossing_time(45.0) < j.crossing_time(90.0) / 2  # fast through the vertical
