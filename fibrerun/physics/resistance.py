"""The rigid chain's resistance, free-draining or with hydrodynamic interaction (issue 15): how
a straight, rigid chain of N elements turns in simple shear, and its equivalent axis ratio.

Elements at r_i = s_i p (s_i = 2 i - (N - 1)) move with the body, ``V_i = V_c + W x r_i`` and
``w_i = W`` (rolling contacts). With the mobility M (``fibrerun.kernels.hydrodynamics``, or
the free-draining diagonal ``I / (6 pi)``, ``I / (8 pi)``), the forces and torques the elements
exert on the fluid are ``R (K q - u)``, R = M^-1, q = (V_c, W), K the rigid-body map and u the
imposed flow and its spin at each element; a free body has ``K^T R (K q - u) = 0``. Any
axisymmetric body then turns as Jeffery's ellipsoid (Bretherton 1962),
``phi' = (r_e^2 cos^2 phi + sin^2 phi) / (r_e^2 + 1)``, so r_e^2 = phi'(0) / phi'(90 deg).

At the stresslet level (``level="fts"``, issue 29) M is the grand mobility's force-torque
Schur complement and u gains the strain's disturbance u_s (``fibrerun.kernels.hydrodynamics``).

Plain NumPy on the mobility kernel, evaluated once per scene where a row of the capability
table asks for it (``fibrerun.physics.capabilities.axis_ratio``, ``relaxation_time``), never
in a step.
"""

from __future__ import annotations

import functools
import math
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict

from fibrerun.kernels.dense import cholesky_solve
from fibrerun.kernels.hydrodynamics import (
    ALL_COMPONENTS,
    STRESSLET_BASIS,
    fts_mobility,
    rpy_mobility,
    strain_components,
)
from fibrerun.physics.groups import cylinder_axis_ratio, cylinder_friction
from fibrerun.physics.jeffery import Jeffery

INTERACTION_LEVELS = ("ft", "fts")
"""The levels of the RPY interaction: forces and torques, and with the stresslets."""
DEFAULT_INTERACTION_LEVEL = "fts"
"""The level a scene's ``hydrodynamic_interaction`` runs at unless it says otherwise, and these
functions' default: the stresslet level, validated against Faxen's laws, the exact Stokes
doublet and the multiblob reference (issue 29)."""

SIMPLE_SHEAR = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
"""U = (y, 0, 0): the velocity gradient of every problem here that has a flow."""


def chain_mobility(
    n: int,
    phi_deg: float,
    interaction: bool,
    aspect: float = 1.0,
    level: str = DEFAULT_INTERACTION_LEVEL,
    g: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The mobility (6N, 6N), element centres (N, 3) and the imposed strain's disturbance u_s
    (6N: each element's velocity and spin, nought but at the stresslet level) of a straight
    chain at phi (clockwise from +y) in the flow of gradient ``g`` (none: fluid at rest);
    interaction at ``level`` ft or fts (``fibrerun.kernels.hydrodynamics``). Elements of
    ``aspect`` > 1 (free-draining) are cylinders with
    ``fibrerun.physics.cylinder_friction``'s drag along and across their axis (the chain's),
    and its end-over-end friction for any rotation (a spin about the axis moves nothing in
    these problems). ``rigid_chain_turning_rate`` adds such an element's own turn in the
    strain (``cylinder_axis_ratio``'s lambda), as the chain kernels do."""
    phi = math.radians(phi_deg)
    s = aspect * (2.0 * np.arange(n) - (n - 1.0))
    axis = np.array([math.sin(phi), math.cos(phi), 0.0])
    centres = np.outer(s, axis)
    mobility = np.zeros((6 * n, 6 * n))
    disturbance = np.zeros(6 * n)
    if interaction:
        assert aspect == 1.0, "the RPY mobility is the spheres'"
        mobility, disturbance, _, _ = _interacting(centres, np.zeros((3, 3)) if g is None else g, level)
        return mobility, centres, disturbance
    if aspect == 1.0:
        translation, rotation = np.eye(3) / (6.0 * math.pi), np.eye(3) / (8.0 * math.pi)
    else:
        parallel, perpendicular, end_over_end = cylinder_friction(aspect)
        along = np.outer(axis, axis)
        translation = along / parallel + (np.eye(3) - along) / perpendicular
        rotation = np.eye(3) / end_over_end
    for i in range(n):
        mobility[6 * i : 6 * i + 3, 6 * i : 6 * i + 3] = translation
        mobility[6 * i + 3 : 6 * i + 6, 6 * i + 3 : 6 * i + 6] = rotation
    return mobility, centres, disturbance


def _rigid_map(centres: np.ndarray) -> np.ndarray:
    """K (6N, 6): the elements' velocities and spins of a rigid body moving with q = (V_c, W)."""
    n = len(centres)
    rigid = np.zeros((6 * n, 6))
    for i, r in enumerate(centres):
        rigid[6 * i : 6 * i + 3, :3] = np.eye(3)
        rigid[6 * i : 6 * i + 3, 3:] = -np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
        rigid[6 * i + 3 : 6 * i + 6, 3:] = np.eye(3)
    return rigid


def rigid_chain_turning_rate(
    n: int, phi_deg: float, interaction: bool, aspect: float = 1.0, level: str = DEFAULT_INTERACTION_LEVEL
) -> float:
    """phi' (clockwise, units of G) of the free rigid chain at phi in U = (y, 0, 0)."""
    mobility, centres, disturbance = chain_mobility(n, phi_deg, interaction, aspect, level, SIMPLE_SHEAR)
    rigid = _rigid_map(centres)
    ambient = disturbance.copy()
    ambient[0::6] += centres[:, 1]  # U = y
    ambient[5::6] -= 0.5  # the fluid's spin about z
    if aspect != 1.0:  # and a cylinder's own turn in the strain: lambda (p x E p)_z, E p = (cos, sin) / 2
        lam = Jeffery(cylinder_axis_ratio(aspect)).shape_factor
        ambient[5::6] -= 0.5 * lam * math.cos(2.0 * math.radians(phi_deg))
    return float(-_free_body(mobility, rigid, ambient)[0][5])


def _free_body(mobility: np.ndarray, rigid: np.ndarray, ambient: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The force- and torque-free rigid body's motion q (6) in the ambient velocities and spins
    ``ambient`` (6N), and the forces and torques its elements exert on the fluid (6N):
    ``F = R (K q - u)``, ``K^T F = 0``."""
    resistance_k = np.linalg.solve(mobility, rigid)  # R K
    q = np.linalg.solve(rigid.T @ resistance_k, resistance_k.T @ ambient)
    return q, np.linalg.solve(mobility, rigid @ q - ambient)


def _interacting(
    centres: np.ndarray, g: np.ndarray, level: str
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The RPY mobility (6N, 6N) of unit spheres at ``centres`` at ``level`` ft or fts, the
    imposed strain's disturbance u_s (6N; nought at ft) in the flow of gradient ``g``, and at
    fts the couplings B (6N, 5N) and the Cholesky factor of C (``fts_mobility``)."""
    n = len(centres)
    xyz = [np.ascontiguousarray(centres[:, k]) for k in range(3)]
    mobility, disturbance = np.zeros((6 * n, 6 * n)), np.zeros(6 * n)
    b, factor = np.zeros((6 * n, 5 * n)), np.zeros((5 * n, 5 * n))
    if level == "ft":
        rpy_mobility(*xyz, mobility)
    else:
        work = np.zeros((5 * n, 6 * n + 1))
        assert fts_mobility(
            *xyz, STRESSLET_BASIS, strain_components(g), ALL_COMPONENTS, mobility, disturbance, b, factor, work
        )
    return mobility, disturbance, b, factor


def rigid_body_in_flow(centres: np.ndarray, g: np.ndarray, level: str) -> tuple[np.ndarray, np.ndarray]:
    """A free rigid body of touching or overlapping unit spheres at ``centres`` (N, 3) in the
    linear flow U = g r, with RPY interaction at ``level`` ft or fts: its velocity at the
    origin and angular velocity (6), and each element's stresslet (N, 5 components on
    ``STRESSLET_BASIS``; nought at ft), ``S = -C^-1 (E_inf + B^T (F, T))``, exerted on the fluid."""
    n = len(centres)
    mobility, ambient, b, factor = _interacting(centres, g, level)
    spin = 0.5 * np.array([g[2, 1] - g[1, 2], g[0, 2] - g[2, 0], g[1, 0] - g[0, 1]])
    for i, r in enumerate(centres):
        ambient[6 * i : 6 * i + 3] += g @ r
        ambient[6 * i + 3 : 6 * i + 6] += spin
    q, loads = _free_body(mobility, _rigid_map(centres), ambient)
    if level == "ft":
        return q, np.zeros((n, 5))
    stresslets = (np.tile(strain_components(g), n) + b.T @ loads)[:, None]
    cholesky_solve(factor, stresslets)
    return q, -stresslets.reshape(n, 5)


def rigid_chain_settling(
    n: int, phi_deg: float, interaction: bool, force=(0.0, -1.0, 0.0), level: str = DEFAULT_INTERACTION_LEVEL
) -> tuple[np.ndarray, np.ndarray]:
    """The free rigid chain at phi (clockwise from +y) in quiescent fluid under the same force
    on each element (a body force, ``force`` per element): its centre's velocity and angular
    velocity (6), ``q = (K^T R K)^-1 K^T F``, and the net force on each element (N, 3), the body
    force less the fluid's ``R K q``, which sums to nought. Free-draining, every orientation
    settles at F / 6 pi, each element's net force nought; with RPY a chain oblique to the force
    drifts sideways and, fore-aft symmetric, does not turn, and its ends, less shielded, take
    more of the drag than its middle."""
    mobility, centres, _ = chain_mobility(n, phi_deg, interaction, level=level)
    rigid = _rigid_map(centres)
    load = np.zeros(6 * n)
    for k in range(3):
        load[k::6] = force[k]
    resistance_k = np.linalg.solve(mobility, rigid)  # R K
    q = np.linalg.solve(rigid.T @ resistance_k, rigid.T @ load)
    net = load - resistance_k @ q
    return q, np.stack([net[k::6] for k in range(3)], axis=1)


@functools.cache
def rigid_chain_axis_ratio(
    n: int, interaction: bool, aspect: float = 1.0, level: str = DEFAULT_INTERACTION_LEVEL
) -> float:
    """The rigid chain's equivalent r_e from its own resistance: sqrt(phi'(0) / phi'(90 deg))."""
    return math.sqrt(
        rigid_chain_turning_rate(n, 0.0, interaction, aspect, level)
        / rigid_chain_turning_rate(n, 90.0, interaction, aspect, level)
    )


def rigid_chain_friction(n: int, interaction: bool, level: str = DEFAULT_INTERACTION_LEVEL) -> tuple[float, float]:
    """The straight rigid chain's translational friction along its axis and across it, in
    units of eta a_o (a body translating at V feels ``-zeta V``): the diagonal of ``K^T R K``."""
    mobility, centres, _ = chain_mobility(n, 0.0, interaction, level=level)  # the axis along y
    rigid = _rigid_map(centres)
    body = rigid.T @ np.linalg.solve(mobility, rigid)
    return float(body[1, 1]), float(body[0, 0])


@functools.cache
def slowest_relaxation_time(n: int, c_tr: float, c_rot: float) -> float:
    """The straight chain's slowest drag relaxation of its inertia with interaction (t*): the
    largest eigenvalue of ``D^1/2 M D^1/2``, D the elements' masses and moments (C_tr, C_rot),
    for elements free of their contacts (an upper bound for the chain, whose constraints only
    remove modes). Free-draining it is max(C_tr / 6 pi, C_rot / 8 pi); shielded, the elements
    moving together relax several times slower (x6 at N = 60). At the force-torque level: the
    stresslets only lower the mobility (its reduction subtracts B C^-1 B^T >= 0), so this bounds
    the stresslet level's too."""
    mobility, _, _ = chain_mobility(n, 0.0, True, level="ft")
    root = np.sqrt(np.tile([c_tr] * 3 + [c_rot] * 3, n))
    return float(np.linalg.eigvalsh(root[:, None] * mobility * root[None, :]).max())


class HydrodynamicInteraction(BaseModel):
    """The interaction's level (issue 29): ``ft``, forces and torques (the RPY mobility of
    spheres), or ``fts``, with each element's stresslet solved so that the rigid element does
    not strain (``fibrerun.kernels.hydrodynamics``). The section may be left out: its defaults
    hold."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    level: Literal[INTERACTION_LEVELS] = DEFAULT_INTERACTION_LEVEL  # type: ignore[valid-type]
