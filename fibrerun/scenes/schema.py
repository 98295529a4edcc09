"""The scene file: one simulation of one fibre (keys in SI units where dimensional).

A fibre is given either dimensionally (the Table 3.4 parameters, with a ``fluid``
section) or by its dimensionless groups (``k_el``, ``Re_p``, and ``density_ratio`` for a
hollow fibre; no ``fluid`` section). Both resolve to the same internal scene
(``fibrerun.scenes.resolve``).

Example (Trial 1(b))::

    fibre: {elements: 10, outer_radius: 1.0e-4, wall_ratio: 0.0, wall_density: 1000.0,
            youngs_modulus: 100.0, inertia: sphere}
    fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 10.0}
    start: centred
    effects: [drag, inertia, stretching, bending, no_slip]
    integrator: {scheme: thesis, dt: 1.0e-5, tridiagonal: exact}
    stop: {angle_deg: 360}
    record: {every: 0.1}
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, model_validator

Positive = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]
Finite = Annotated[float, Field(allow_inf_nan=False)]

EFFECTS = ("drag", "inertia", "stretching", "inextensible", "bending", "no_slip", "angular_correction")
"""Effects a scene may call for:

- ``drag``: Stokes drag and torque of the fluid on each element (Eqs. 2.20, 2.21);
- ``inertia``: element mass and moment of inertia (C_tr, C_rot; Eqs. 2.22, 2.23);
- ``stretching``: the axial bond springs (Eq. 2.9);
- ``inextensible``: instead of springs, a constraint holding every bond at rest length
  (Sec. 3.5, Ch. 4), solved with the no-slip forces (implicit schemes);
- ``bending``: bending torques between neighbours (Eq. 2.12);
- ``no_slip``: the tangential no-slip impulse at each contact (Eq. 2.24, App. D);
- ``angular_correction``: the rolling-contact correction torque (Eq. 2.26).
"""
DEFAULT_EFFECTS = ["drag", "inertia", "stretching", "bending", "no_slip"]


class At(ValueError):
    """A validation problem of one key inside the model being validated."""

    def __init__(self, key: str, message: str):
        super().__init__(message)
        self.key = key


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


class Kink(_Strict):
    """A local weakness: bending constant of the bond at ``at`` scaled by ``factor``.

    ``at`` is the fraction of the length from element 1's end; bond j sits at j/N, and
    ``at`` is rounded to the nearest bond.
    """

    at: Annotated[float, Field(gt=0.0, lt=1.0)]
    factor: Positive


class Fibre(_Strict):
    """The fibre: dimensional (``outer_radius``, ``wall_density``, ``youngs_modulus``)
    or dimensionless (``k_el``, ``Re_p``, ``density_ratio``)."""

    elements: Annotated[int, Field(ge=2, le=100_000)]
    wall_ratio: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.0
    inertia: Literal["cylinder", "sphere"] = "cylinder"
    kinks: list[Kink] = []
    outer_radius: Positive | None = None
    wall_density: Positive | None = None
    youngs_modulus: Positive | None = None
    k_el: Positive | None = None
    Re_p: Positive | None = None
    density_ratio: Positive | None = None

    @property
    def dimensional(self) -> bool:
        return self.k_el is None and self.Re_p is None and self.density_ratio is None

    @model_validator(mode="after")
    def _one_form(self) -> Fibre:
        physical = {"outer_radius": self.outer_radius, "wall_density": self.wall_density, "youngs_modulus": self.youngs_modulus}
        groups = {"k_el": self.k_el, "Re_p": self.Re_p}
        given_physical = [k for k, v in physical.items() if v is not None]
        given_groups = [k for k, v in groups.items() if v is not None] + (["density_ratio"] if self.density_ratio else [])
        if given_physical and given_groups:
            raise At(
                given_groups[0],
                f"give the fibre dimensionally ({', '.join(physical)}) or by its groups "
                f"(k_el, Re_p, density_ratio), not both",
            )
        missing = [k for k, v in (physical if given_physical else groups).items() if v is None]
        if missing:
            raise At(missing[0], "missing: the fibre needs " + ", ".join(missing)
                     + ("" if given_physical else " (or the dimensional outer_radius, wall_density, youngs_modulus)"))
        if given_groups and self.wall_ratio > 0.0 and self.density_ratio is None:
            raise At("density_ratio", "missing: a hollow fibre (wall_ratio > 0) given by its groups needs it")
        return self


class Fluid(_Strict):
    """The fluid and the Couette flow U = G y: viscosity [Pa s], density [kg/m^3], G [1/s]."""

    viscosity: Positive
    density: Positive
    shear_rate: Positive


class Start(_Strict):
    """A straight fibre at rest, tilted clockwise from +y by ``tilt_deg``.

    ``anchor: upward`` puts element 1's end at the origin (element 1 at y = 1 when
    upright, as the listing and Trial 1(c) on); ``centred`` centres the fibre on the
    origin (Trial 1(a)). In a scene, ``start: upward`` and ``start: centred`` are the
    upright fibre.

    ``element_angles: along`` turns each element with the fibre (theta = -tilt, so every
    bond starts in rolling contact, Eq. 2.25); ``zero`` leaves theta = 0 whatever the tilt,
    as the listing initialises it (App. F): the rolling condition is then off by twice the
    tilt at every bond, which the angular correction (Eq. 2.26) acts on at once.
    """

    tilt_deg: Annotated[float, Field(ge=-180.0, le=180.0)] = 0.0
    anchor: Literal["upward", "centred"] = "upward"
    element_angles: Literal["along", "zero"] = "along"


def _start_shorthand(value):
    if isinstance(value, str):
        if value not in ("upward", "centred"):
            raise ValueError(f"expected upward, centred or {{tilt_deg: ..., anchor: ...}}, got {value!r}")
        return {"tilt_deg": 0.0, "anchor": value}
    return value


class Adaptive(_Strict):
    """Error-controlled steps: the local error of each step below ``tol`` fibre lengths."""

    tol: Annotated[float, Field(gt=0.0, lt=1.0)]


class Integrator(_Strict):
    """Time stepping.

    ``thesis`` is the listing's explicit scheme (``tridiagonal``: an exact Thomas solve or
    the printed, inexact subroutine); ``li-euler`` and ``li-bdf2`` are linearly implicit,
    first and second order, with the no-slip condition exact. ``dt: auto`` picks a safe
    step (``fibrerun.stability``); ``adaptive: {tol: 1.0e-6}`` in place of dt controls the
    step by its error (li-euler with step doubling).
    """

    scheme: Literal["thesis", "li-euler", "li-bdf2"] = "thesis"
    dt: Annotated[float, Field(gt=0.0, le=1.0)] | Literal["auto"] | None = None
    adaptive: Adaptive | None = None
    tridiagonal: Literal["exact", "listing"] = "exact"

    @model_validator(mode="after")
    def _consistent(self) -> Integrator:
        if self.tridiagonal == "listing" and self.scheme != "thesis":
            raise At("tridiagonal", "the listing's tridiagonal routine belongs to the thesis scheme")
        if (self.dt is None) == (self.adaptive is None):
            raise At("dt", "give dt (a number or auto) or adaptive: {tol: ...}, one of them")
        if self.adaptive is not None and self.scheme != "li-euler":
            raise At("adaptive", "adaptive stepping (step doubling) is implemented for li-euler")
        return self


class Stop(_Strict):
    """Stop once phi has passed ``angle_deg`` or at ``t_end`` (t* = tG), whichever first.

    With only an angle, ``t_end`` defaults to a safety cap of 50 N (angle/360) + 50.
    """

    angle_deg: Positive | None = None
    t_end: Positive | None = None

    @model_validator(mode="after")
    def _something(self) -> Stop:
        if self.angle_deg is None and self.t_end is None:
            raise At("angle_deg", "missing: give angle_deg, t_end, or both")
        return self


class Record(_Strict):
    """Save a frame (x, y, theta of every element) every ``every`` units of t*."""

    every: Positive


class Guard(_Strict):
    """Stability bounds: a run stops as diverged once |bond strain| exceeds this."""

    max_abs_strain: Positive = 4.0


class Listing(_Strict):
    """Reproduce slips of the Appendix F listing (defaults: the corrected model).

    ``wall_mass_density: fluid`` takes the wall mass inside C_rot with the fluid density
    (``amp ... rhof``; Table E.15 is reproduced only with ``wall``); ``pi: listing`` uses
    3.14159.
    """

    wall_mass_density: Literal["wall", "fluid"] = "wall"
    pi: Literal["exact", "listing"] = "exact"


def default_integrator(effects: list[str]) -> dict:
    """The integrator of a scene that names none: a stable scheme at a safe step."""
    return {"scheme": "thesis" if "angular_correction" in effects else "li-bdf2", "dt": "auto"}


class Scene(_Strict):
    """One simulation: fibre, fluid, start, effects, integrator, stop, what to record.

    ``motion``: ``chain`` (the bead-chain model), ``rigid`` (its rigid limit, 6 numbers of
    state, ``fibrerun.kernels.rigid``) or ``auto`` (rigid when the bending number is high
    enough, ``fibrerun.scenes.resolve.RIGID_B_343``).

    Without an ``integrator`` section a scene runs ``default_integrator``: li-bdf2 (no
    stability bound) at ``dt: auto``, or the thesis scheme at ``dt: auto`` where its effects
    need it (the angular correction).
    """

    fibre: Fibre
    motion: Literal["chain", "rigid", "auto"] = "chain"
    fluid: Fluid | None = None
    start: Annotated[Start, BeforeValidator(_start_shorthand)] = Start()
    effects: list[Literal[EFFECTS]] = DEFAULT_EFFECTS  # type: ignore[valid-type]
    integrator: Integrator
    stop: Stop
    record: Record | None = None
    guard: Guard = Guard()
    listing: Listing = Listing()

    @model_validator(mode="before")
    @classmethod
    def _default_integrator(cls, data):
        if isinstance(data, dict) and "integrator" not in data:
            effects = data.get("effects", DEFAULT_EFFECTS)
            return {**data, "integrator": default_integrator(effects if isinstance(effects, list) else [])}
        return data

    @model_validator(mode="after")
    def _consistent(self) -> Scene:
        if len(set(self.effects)) != len(self.effects):
            raise At("effects", "an effect is listed twice")
        if self.fibre.dimensional and self.fluid is None:
            raise At("fluid", "missing: a dimensional fibre needs a fluid section (viscosity, density, shear_rate)")
        if not self.fibre.dimensional and self.fluid is not None:
            raise At("fluid", "a fibre given by its groups (k_el, Re_p) takes no fluid section")
        explicit = self.integrator.scheme == "thesis"
        if explicit and "inertia" not in self.effects:
            raise At("effects", "the thesis scheme integrates inertia explicitly and needs the inertia effect "
                                "(the overdamped limit runs with li-euler or li-bdf2)")
        if "inertia" not in self.effects and "drag" not in self.effects:
            raise At("effects", "without inertia and drag nothing sets the velocities")
        if "inextensible" in self.effects and "stretching" in self.effects:
            raise At("effects", "bonds are springs (stretching) or constrained (inextensible), not both")
        if "angular_correction" in self.effects and not explicit:
            raise At("effects", "the angular correction is the listing's velocity kick after the no-slip impulse of "
                                "the thesis scheme; the implicit schemes keep rolling by the exact no-slip condition")
        if "inextensible" in self.effects and explicit:
            raise At("effects", "inextensible bonds need an implicit scheme (li-euler or li-bdf2)")
        if self.motion == "rigid" and "angular_correction" in self.effects:
            raise At("motion", "the rigid body has no angular correction to apply; drop one or the other")
        if self.motion == "rigid" and "drag" not in self.effects:
            raise At("motion", "a rigid fibre without drag never moves")
        for i, kink in enumerate(self.fibre.kinks):
            bond = round(kink.at * self.fibre.elements)
            if not 1 <= bond <= self.fibre.elements - 1:
                raise At(f"fibre.kinks.{i}.at", f"{kink.at} lies on no bond of a {self.fibre.elements}-element fibre "
                         f"(bonds sit at j/N, j = 1 .. N-1)")
        return self
