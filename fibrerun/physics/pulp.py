"""Fibres as published pulp data gives them (the thesis's recommendation, Sec. 3.5).

Pulp data usually states a fibre's bending stiffness EI, its outer diameter D, its wall
(thickness t, or the coarseness: wall mass per length) and the wall density rho_w. The model's
hollow cylinder (App. A, B) follows from them:

    a_o = D / 2,    a_i = a_o - t    or    a_i = sqrt(a_o^2 - coarseness / (pi rho_w)),
    E = EI / I,     I = pi/4 (a_o^4 - a_i^4)    (App. B),

so that ``k_el (1 - a*^4) = 4 EI / (pi a_o^4 eta G)``, and Eq. 3.43 depends on EI alone: the
thesis's example (Sec. 3.4, a_o = 25 um, G = 1000 /s, EI = 1e-12 N m^2, r_c = 100) has B = 0.058
whatever the wall.
"""

from __future__ import annotations

import math
from typing import NamedTuple


class PulpError(ValueError):
    """Pulp data that describe no hollow cylinder (``key`` names the value at fault)."""

    def __init__(self, key: str, message: str):
        super().__init__(message)
        self.key = key


class FibreDimensions(NamedTuple):
    """The model's hollow cylinder: outer radius [m], a* = a_i / a_o, Young's modulus [Pa]."""

    outer_radius: float
    wall_ratio: float
    youngs_modulus: float


def pulp_fibre_dimensions(
    *,
    bending_stiffness: float,
    diameter: float,
    wall_density: float,
    wall_thickness: float | None = None,
    coarseness: float | None = None,
) -> FibreDimensions:
    """The cylinder of pulp data: EI [N m^2], D [m], rho_w [kg/m^3], and the wall as a
    thickness t [m] or a coarseness [kg/m] (one of the two)."""
    a_o = 0.5 * diameter
    if (wall_thickness is None) == (coarseness is None):
        raise PulpError("wall_thickness", "give the wall as wall_thickness or as coarseness, one of them")
    if wall_thickness is not None:
        if wall_thickness > a_o:
            raise PulpError(
                "wall_thickness", f"a wall of {wall_thickness:g} m is thicker than the fibre's radius ({a_o:g} m)"
            )
        a_i = a_o - wall_thickness
    else:
        assert coarseness is not None
        hollow = a_o * a_o - coarseness / (math.pi * wall_density)
        if hollow < -1e-12 * a_o * a_o:  # a solid fibre's own coarseness, less round-off, is solid
            solid = math.pi * a_o * a_o * wall_density
            raise PulpError(
                "coarseness",
                f"{coarseness:g} kg/m is more than a solid fibre of this diameter and "
                f"wall density weighs ({solid:.4g} kg/m)",
            )
        a_i = math.sqrt(max(hollow, 0.0))
    second_moment = 0.25 * math.pi * (a_o**4 - a_i**4)
    return FibreDimensions(a_o, a_i / a_o, bending_stiffness / second_moment)
