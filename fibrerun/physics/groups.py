"""The model's dimensionless groups, element constants and relaxation times (thesis Sec. 2.3.1, App. A-C).

Units throughout fibrerun: lengths in the element radius a_o, time t* = t G, velocities in
a_o G, forces in a_o^2 eta G, torques in a_o^3 eta G. A fibre of N elements has length
L = 2 N a_o, so "fibre lengths" are lengths divided by 2N.

A scene fixes five groups (Table 2.3 plus the wall density):

- ``N``: number of elements, the cylindrical aspect ratio r_c;
- ``k_el = E / (eta G)`` (Eq. 2.34), elastic over hydrodynamic force;
- ``Re_p = a_o^2 rho_e G / eta``, the particle Reynolds number, with the element density
  rho_e = rho_fw - a*^2 (rho_fw - rho_f) of a water-filled hollow cylinder (App. A);
- ``a* = a_i / a_o`` (Eq. 2.33), the wall-thickness ratio;
- ``S_fw = rho_fw / rho_f``, the wall-to-fluid density ratio (needed only for hollow fibres).

From them follow C_tr and C_rot (Eqs. 2.30-2.31; the inertia over the drag of an element),
k_s* (Eq. 2.35) and k_b* (Eq. 2.37).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

LISTING_PI = 3.14159
"""The value of pi in the Appendix F listing (relative error about 8.4e-7)."""

Inertia = Literal["cylinder", "sphere"]
WallMassDensity = Literal["wall", "fluid"]


@dataclass(frozen=True)
class Groups:
    """The dimensionless groups that define a fibre in shear flow (Table 2.3)."""

    elements: int
    k_el: float
    Re_p: float
    wall_ratio: float = 0.0
    density_ratio: float = 1.0
    inertia: Inertia = "cylinder"


@dataclass(frozen=True)
class ElementConstants:
    """Per-element constants of the dimensionless equations of motion (Eqs. 2.27-2.29)."""

    C_tr: float
    C_rot: float
    k_s: float
    k_b: float
    pi: float


def groups_from_physical(
    *,
    elements: int,
    outer_radius: float,
    wall_ratio: float,
    wall_density: float,
    youngs_modulus: float,
    viscosity: float,
    fluid_density: float,
    shear_rate: float,
    inertia: Inertia = "cylinder",
) -> Groups:
    """Dimensionless groups from SI parameters (Table 3.4; Eqs. 2.33, 2.34; App. A)."""
    element_density = wall_density - wall_ratio**2 * (wall_density - fluid_density)
    return Groups(
        elements=elements,
        k_el=youngs_modulus / (viscosity * shear_rate),
        Re_p=outer_radius**2 * element_density * shear_rate / viscosity,
        wall_ratio=wall_ratio,
        density_ratio=wall_density / fluid_density,
        inertia=inertia,
    )


def element_constants(
    groups: Groups, *, wall_mass_density: WallMassDensity = "wall", pi: float = math.pi
) -> ElementConstants:
    """C_tr, C_rot, k_s*, k_b* of one element.

    ``C_tr = m_e G / (a_o eta)`` and ``C_rot = I_e G / (a_o^3 eta)`` (Eqs. 2.30, 2.31).
    For the water-filled hollow cylinder of App. A, ``C_tr = 2 pi Re_p`` and
    ``I_e = m_fw/12 (3 a_i^2 + 7 a_o^2) + m_f/12 (3 a_i^2 + 4 a_o^2)`` (Eq. 2.32).
    For the Yamamoto-Matsuoka sphere of Trials 1(a), 1(b), ``m = 4/3 pi a^3 rho`` and
    ``I = 2/5 m a^2`` (a hollow sphere is a shell of wall density around a fluid core).

    ``wall_mass_density="fluid"`` reproduces the listing's slip ``amp = 2 pi a_o^3
    (1 - a*^2) rho_f``: the wall mass inside C_rot taken with the fluid density.
    ``pi`` is ``LISTING_PI`` to reproduce the listing's 3.14159.

    ``k_s* = pi/2 k_el (1 - a*^2)`` (App. C, Eq. 2.35), ``k_b* = pi/8 k_el (1 - a*^4)``
    (Eq. 2.37).
    """
    a = groups.wall_ratio
    s_wall = groups.density_ratio
    s_rot = s_wall if wall_mass_density == "wall" else 1.0
    # a_o^2 rho_f G / eta: the Reynolds number the fluid density alone would give.
    element_gravity = s_wall * (1.0 - a**2) + a**2
    re_fluid = groups.Re_p / element_gravity
    if groups.inertia == "cylinder":
        c_tr = 2.0 * pi * groups.Re_p
        c_rot = (pi / 6.0) * re_fluid * ((1.0 - a**2) * s_rot * (7.0 + 3.0 * a**2) + a**2 * (4.0 + 3.0 * a**2))
    else:
        c_tr = (4.0 * pi / 3.0) * re_fluid * (s_wall * (1.0 - a**3) + a**3)
        c_rot = (8.0 * pi / 15.0) * re_fluid * (s_rot * (1.0 - a**5) + a**5)
    return ElementConstants(
        C_tr=c_tr,
        C_rot=c_rot,
        k_s=0.5 * pi * groups.k_el * (1.0 - a**2),
        k_b=0.125 * pi * groups.k_el * (1.0 - a**4),
        pi=pi,
    )


def relaxation_times(constants: ElementConstants) -> tuple[float, float]:
    """The drag relaxation times of an element's inertia, translational ``C_tr / 6 pi`` and
    rotational ``C_rot / 8 pi`` (t*; Eqs. 2.27-2.29 with the drag of Eqs. 2.20, 2.21)."""
    return constants.C_tr / (6.0 * constants.pi), constants.C_rot / (8.0 * constants.pi)
