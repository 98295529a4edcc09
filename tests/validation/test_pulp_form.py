"""Fibres given as pulp data (Sec. 3.5's recommendation) resolve to the groups of the
equivalent hollow cylinder, and reproduce the thesis's worked bending number (Sec. 3.4)."""

import math

import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from fibrerun import SceneError, load_scene
from fibrerun.reports.reference import thesis_reference

WATER = {"viscosity": 1.0e-3, "density": 1000.0, "shear_rate": 10.0}


def pulp(**fibre):
    return {"fibre": {"elements": 10, "wall_density": 1500.0, **fibre}, "fluid": WATER, "stop": {"angle_deg": 90.0}}


def test_the_thesis_worked_bending_number_whatever_the_wall():
    """Sec. 3.4: a_o = 25 um, G = 1000 /s, EI = 1e-12 N m^2, r_c = 100 give B = 0.058 (Eq. 3.43),
    which depends on EI only."""
    case = thesis_reference()["practical_application"]["bending"]
    fluid = {**WATER, "shear_rate": case["G"]}
    for wall in ({"wall_thickness": 5e-6}, {"wall_thickness": case["a_o"]}, {"coarseness": 1.5e-7}):
        scene = {**pulp(bending_stiffness=case["EI"], diameter=2 * case["a_o"], **wall), "fluid": fluid}
        scene["fibre"]["elements"] = case["r_c"]
        b = load_scene(scene).bending_numbers["B_343"]
        assert round(b, 3) == case["B_343"]
        # closed form: 4 EI / (pi a_o^4 eta G) (ln 2 r_c - 1.75) / (2 r_c^4)
        stiffness = 4 * case["EI"] / (math.pi * case["a_o"] ** 4 * 1e-3 * case["G"])
        assert b == pytest.approx(stiffness * (math.log(2 * case["r_c"]) - 1.75) / (2 * case["r_c"] ** 4), rel=1e-12)


@given(a_o=st.floats(5e-6, 3e-5), share=st.floats(0.05, 1.0), e=st.floats(1e8, 5e10), rho=st.floats(1000.0, 1600.0))
@example(a_o=2.5548846524476215e-05, share=1.0, e=1e8, rho=1115.8763847236596)  # solid: round-off below zero
def test_pulp_data_give_the_groups_of_the_dimensional_cylinder(a_o, share, e, rho):
    """The same cylinder three ways: dimensional, pulp with wall thickness, pulp with coarseness."""
    a_i = a_o * (1.0 - share)
    ei = e * math.pi / 4 * (a_o**4 - a_i**4)
    coarseness = rho * math.pi * (a_o**2 - a_i**2)
    physical = load_scene(pulp(outer_radius=a_o, wall_ratio=a_i / a_o, wall_density=rho, youngs_modulus=e))
    by_thickness = load_scene(pulp(bending_stiffness=ei, diameter=2 * a_o, wall_thickness=a_o - a_i, wall_density=rho))
    by_coarseness = load_scene(pulp(bending_stiffness=ei, diameter=2 * a_o, coarseness=coarseness, wall_density=rho))
    for other in (by_thickness, by_coarseness):
        for key in ("k_el", "Re_p", "density_ratio"):
            assert getattr(other.groups, key) == pytest.approx(getattr(physical.groups, key), rel=1e-10), key
        # a* enters as a*^2 and a*^4; near a solid wall a_i = sqrt(a_o^2 - coarseness / (pi rho)) cancels
        # to sqrt(round-off), about 1e-8 a_o, which those powers do not see
        assert other.groups.wall_ratio**2 == pytest.approx(physical.groups.wall_ratio**2, rel=1e-10, abs=1e-14)
        for key in ("C_tr", "C_rot", "k_s", "k_b"):
            assert getattr(other.constants, key) == pytest.approx(getattr(physical.constants, key), rel=1e-10), key


@pytest.mark.parametrize(
    "fibre,key,words",
    [
        ({"bending_stiffness": 1e-12, "diameter": 4e-5}, "fibre.wall_thickness", "wall_thickness or as coarseness"),
        (
            {"bending_stiffness": 1e-12, "diameter": 4e-5, "wall_thickness": 3e-5},
            "fibre.wall_thickness",
            "thicker than the fibre's radius",
        ),
        ({"bending_stiffness": 1e-12, "diameter": 4e-5, "coarseness": 1e-5}, "fibre.coarseness", "solid fibre"),
        (
            {"bending_stiffness": 1e-12, "diameter": 4e-5, "wall_thickness": 5e-6, "wall_ratio": 0.5},
            "fibre.wall_ratio",
            "wall_thickness or coarseness",
        ),
        (
            {"bending_stiffness": 1e-12, "diameter": 4e-5, "wall_thickness": 5e-6, "youngs_modulus": 1e9},
            "fibre.bending_stiffness",
            "two forms",
        ),
    ],
)
def test_bad_pulp_data_name_the_key(fibre, key, words):
    with pytest.raises(SceneError) as info:
        load_scene(pulp(**fibre))
    assert info.value.key == key and words in info.value.message, str(info.value)
