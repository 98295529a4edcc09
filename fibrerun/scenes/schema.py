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

from typing import TYPE_CHECKING, Annotated, Any, Literal

from pydantic import (
    BeforeValidator,
    Field,
    create_model,
    model_validator,
)

from fibrerun.physics.body_force import BodyForce
from fibrerun.physics.capabilities import (
    BY_NAME,
    DEFAULT_EFFECTS,
    NAMES,
    SCHEMES,
    WITH_PARAMETERS,
    conflict,
    rows_on,
)
from fibrerun.physics.flows import OUT_OF_PLANE, PRESETS, trace
from fibrerun.physics.orbit_classes import STRAIGHT
from fibrerun.physics.pulp import FibreDimensions, PulpError, pulp_fibre_dimensions
from fibrerun.physics.resistance import HydrodynamicInteraction
from fibrerun.physics.suspension import Contacts, Suspension
from fibrerun.scenes.base import At, Finite, Positive, _Strict
from fibrerun.scenes.start import Start, _start_shorthand

EFFECTS = NAMES
"""Effects a scene may call for, from the one table of what runs where (``fibrerun.physics.capabilities``)."""


class Kink(_Strict):
    """A local weakness: bending constant of the bond at ``at`` scaled by ``factor``.

    ``at`` is the fraction of the length from element 1's end; bond j sits at j/N, and
    ``at`` is rounded to the nearest bond.
    """

    at: Annotated[float, Field(gt=0.0, lt=1.0)]
    factor: Positive


class Fibre(_Strict):
    """The fibre, in one of three forms that resolve to the same groups:

    - dimensional: ``outer_radius`` [m], ``wall_density`` [kg/m^3], ``youngs_modulus`` [Pa]
      (and ``wall_ratio`` a* for a hollow fibre), as Table 3.4;
    - by its groups: ``k_el`` (or the elasto-viscous number ``mu_bar`` for the chain's drag,
      ``fibrerun.physics.bending.elasto_viscous_number``), ``Re_p`` (and ``density_ratio`` for a
      hollow fibre);
    - as pulp data gives it (Sec. 3.5): ``bending_stiffness`` EI [N m^2], ``diameter`` [m],
      ``wall_density`` [kg/m^3], and ``wall_thickness`` [m] or ``coarseness`` [kg/m]
      (``fibrerun.physics.pulp``).

    The dimensional and pulp forms need a ``fluid`` section.
    """

    elements: Annotated[int, Field(ge=2, le=100_000)]
    wall_ratio: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.0
    inertia: Literal["cylinder", "sphere"] = "cylinder"
    element_aspect: Annotated[float, Field(ge=1.0, le=10.0)] = 1.0
    kinks: list[Kink] = []
    outer_radius: Positive | None = None
    wall_density: Positive | None = None
    youngs_modulus: Positive | None = None
    k_el: Positive | None = None
    mu_bar: Positive | None = None
    Re_p: Positive | None = None
    density_ratio: Positive | None = None
    bending_stiffness: Positive | None = None
    diameter: Positive | None = None
    wall_thickness: Positive | None = None
    coarseness: Positive | None = None

    @property
    def form(self) -> Literal["dimensional", "groups", "pulp"]:
        if any(getattr(self, k) is not None for k in FIBRE_FORMS["groups"]):
            return "groups"
        if any(getattr(self, k) is not None for k in FIBRE_FORMS["pulp"]):
            return "pulp"
        return "dimensional"

    @property
    def dimensional(self) -> bool:
        """Given in SI units (dimensional or pulp form), so that it needs a fluid."""
        return self.form != "groups"

    @model_validator(mode="after")
    def _one_form(self) -> Fibre:
        given = {form: [k for k in keys if getattr(self, k) is not None] for form, keys in FIBRE_FORMS.items()}
        forms = [form for form, keys in given.items() if keys]
        if len(forms) > 1:
            first, second = forms[:2]
            raise At(
                given[second][0],
                f"the fibre is given in two forms, {first} ({', '.join(given[first])}) and "
                f"{second} ({', '.join(given[second])}): give one (dimensional: outer_radius, wall_density, "
                "youngs_modulus; groups: k_el or mu_bar, Re_p; pulp: bending_stiffness, diameter, wall_density, "
                "wall_thickness or coarseness)",
            )
        form = self.form
        if self.k_el is not None and self.mu_bar is not None:
            raise At("mu_bar", "give k_el or mu_bar, not both: each sets the fibre's stiffness")
        needed = {
            "dimensional": ("outer_radius", "wall_density", "youngs_modulus"),
            "groups": ("mu_bar" if self.mu_bar is not None else "k_el", "Re_p"),
            "pulp": ("bending_stiffness", "diameter", "wall_density"),
        }[form]
        missing = [k for k in needed if getattr(self, k) is None]
        if missing:
            raise At(
                missing[0],
                "missing: the fibre needs "
                + ", ".join(missing)
                + (
                    " (k_el or mu_bar; or the dimensional outer_radius, wall_density, youngs_modulus)"
                    if form == "groups"
                    else ""
                ),
            )
        if form == "groups" and self.wall_ratio > 0.0 and self.density_ratio is None:
            raise At("density_ratio", "missing: a hollow fibre (wall_ratio > 0) given by its groups needs it")
        if form == "pulp":
            if self.wall_ratio != 0.0:
                raise At("wall_ratio", "a fibre given as pulp data has its wall as wall_thickness or coarseness")
            try:
                self.cylinder()
            except PulpError as exc:
                raise At(exc.key, str(exc)) from None
        return self

    def cylinder(self) -> FibreDimensions:
        """The hollow cylinder of a dimensional or pulp-form fibre: outer radius [m], a*, E [Pa]."""
        assert self.wall_density is not None
        if self.form == "pulp":
            assert self.bending_stiffness is not None and self.diameter is not None
            return pulp_fibre_dimensions(
                bending_stiffness=self.bending_stiffness,
                diameter=self.diameter,
                wall_density=self.wall_density,
                wall_thickness=self.wall_thickness,
                coarseness=self.coarseness,
            )
        assert self.outer_radius is not None and self.youngs_modulus is not None
        return FibreDimensions(self.outer_radius, self.wall_ratio, self.youngs_modulus)


FIBRE_FORMS = {
    "dimensional": ("outer_radius", "youngs_modulus"),
    "groups": ("k_el", "mu_bar", "Re_p", "density_ratio"),
    "pulp": ("bending_stiffness", "diameter", "wall_thickness", "coarseness"),
}
"""The keys that mark each form of fibre (``wall_density`` belongs to two)."""


class Fluid(_Strict):
    """The fluid and the Couette flow U = G y: viscosity [Pa s], density [kg/m^3], G [1/s]."""

    viscosity: Positive
    density: Positive
    shear_rate: Positive


class Oscillation(_Strict):
    """A flow modulated in time: the gradient times ``mean + amplitude cos(2 pi frequency t*)``."""

    amplitude: Finite
    frequency: Positive
    mean: Finite = 0.0


class Flow(_Strict):
    """The imposed linear flow U = g x, g in units of the rate G (``fibrerun.physics.flows``).

    ``preset``: ``simple_shear`` (the thesis, U = y; the default), ``planar_extension``,
    ``uniaxial_extension``, ``rotation``, ``quiescent``; or ``gradient``, the 3x3 matrix
    ``g_ij = dU_i / dx_j`` (traceless: the fluid is incompressible). In a scene, ``flow:
    planar_extension`` is the preset. The planar model takes flows that keep the fibre in the
    x-y plane (g_xz = g_yz = g_zx = g_zy = 0).
    """

    preset: Literal[tuple(PRESETS)] | None = "simple_shear"  # type: ignore[valid-type]
    gradient: list[list[Finite]] | None = None
    oscillation: Oscillation | None = None

    @model_validator(mode="before")
    @classmethod
    def _gradient_replaces_preset(cls, data):
        if isinstance(data, dict) and "gradient" in data and "preset" not in data:
            return {**data, "preset": None}
        return data

    @model_validator(mode="after")
    def _one_linear_flow(self) -> Flow:
        if (self.preset is None) == (self.gradient is None):
            raise At("gradient", "give a preset or a gradient, one of them")
        if self.gradient is not None:
            g = self.gradient
            if len(g) != 3 or any(len(row) != 3 for row in g):
                raise At("gradient", f"the gradient is a 3x3 matrix [[g_xx, g_xy, g_xz], ...], got {g}")
            scale = max(abs(v) for row in g for v in row)
            if abs(trace(g)) > 1e-12 * max(scale, 1.0):
                raise At("gradient", f"the gradient's trace is {trace(g):g}: an incompressible flow has none")
        return self

    @property
    def out_of_plane(self) -> list[str]:
        """The gradient's entries that would turn a fibre out of the x-y plane, in words."""
        g = self.matrix
        return [f"g_{'xyz'[i]}{'xyz'[j]} = {g[i][j]:g}" for i, j in OUT_OF_PLANE if g[i][j] != 0.0]

    @property
    def text(self) -> str:
        """The flow in words: its preset or gradient, and its modulation."""
        base = self.preset or "gradient " + str([[float(v) for v in row] for row in self.matrix])
        o = self.oscillation
        return base if o is None else f"{base} x ({o.mean:g} + {o.amplitude:g} cos(2 pi {o.frequency:g} t*))"

    @property
    def matrix(self) -> tuple[tuple[float, ...], ...]:
        """The gradient g_ij, units of G."""
        return PRESETS[self.preset] if self.preset is not None else tuple(map(tuple, self.gradient or ()))


def _flow_shorthand(value):
    if isinstance(value, str):
        return {"preset": value}
    return value


class Adaptive(_Strict):
    """Error-controlled steps: the local error of each step below ``tol`` fibre lengths."""

    tol: Annotated[float, Field(gt=0.0, lt=1.0)]


class Integrator(_Strict):
    """Time stepping.

    ``thesis`` is the listing's explicit scheme (``tridiagonal``: an exact Thomas solve or
    the printed, inexact subroutine); ``li-euler`` and ``li-bdf2`` are linearly implicit,
    first and second order, with the no-slip condition exact. ``dt: auto`` picks a safe
    step (``fibrerun.physics.stability``); ``adaptive: {tol: 1.0e-6}`` in place of dt controls the
    step by its error, by step doubling (li-euler; li-bdf2 in the plane, variable-step BDF2).
    Which schemes take the printed routine and adaptive steps says the capability table
    (``fibrerun.physics.capabilities``).
    """

    scheme: Literal[SCHEMES] = "thesis"  # type: ignore[valid-type]
    dt: Annotated[float, Field(gt=0.0, le=1.0)] | Literal["auto"] | None = None
    adaptive: Adaptive | None = None
    tridiagonal: Literal["exact", "listing"] = "exact"

    @model_validator(mode="after")
    def _consistent(self) -> Integrator:
        if (self.dt is None) == (self.adaptive is None):
            raise At("dt", "give dt (a number or auto) or adaptive: {tol: ...}, one of them")
        return self


class Stop(_Strict):
    """Stop once phi has passed ``angle_deg`` or at ``t_end`` (t* = tG), whichever first.

    With only an angle, ``t_end`` defaults to a safety cap of 50 N (angle/360) + 50.

    ``classified: true`` stops earlier, once the run's orbit class is decided
    (``fibrerun.physics.orbit_classes.class_decided``: half a turn done and the fibre straight
    again); TG and the crossings past that point are then not measured. It needs a start the
    classes count as straight (``STRAIGHT``) and an unkinked fibre.
    """

    angle_deg: Positive | None = None
    t_end: Positive | None = None
    classified: bool = False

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


DEFAULT_SCHEMES = ("li-bdf2", "thesis")
"""The schemes a scene without an integrator runs, the first whose effects allow it."""


def _chain_runs(row, scheme: str) -> bool:
    """Whether the chain model runs ``row`` on ``scheme``, in some space."""
    return any(s == scheme and m == "chain" for s, _, m in row.runs_on)


def default_integrator(effects: list[str]) -> dict:
    """The integrator of a scene that names none: li-bdf2 (no stability bound) at ``dt:
    auto``, or the thesis scheme where an effect needs it (the angular correction)."""
    known = [e for e in effects if e in BY_NAME]
    scheme = next((s for s in DEFAULT_SCHEMES if all(_chain_runs(BY_NAME[e], s) for e in known)), DEFAULT_SCHEMES[0])
    return {"scheme": scheme, "dt": "auto"}


class _SceneKeys(_Strict):
    """One simulation: fibre, fluid, flow, start, effects, integrator, stop, what to record.

    ``motion``: ``chain`` (the bead-chain model), ``rigid`` (its rigid limit, 6 numbers of
    state, ``fibrerun.kernels.rigid``) or ``auto`` (rigid when the bending number is high
    enough, ``fibrerun.scenes.resolve.RIGID_B_343``).

    Without an ``integrator`` section a scene runs ``default_integrator``: li-bdf2 (no
    stability bound) at ``dt: auto``, or the thesis scheme at ``dt: auto`` where its effects
    need it (the angular correction).

    A row of the capability table with parameters (``fibrerun.physics.capabilities``) adds a
    section of its own, keyed by its name (``Scene``).
    """

    fibre: Fibre
    motion: Literal["chain", "rigid", "auto"] = "chain"
    space: Literal["plane", "3d", "auto"] = "auto"
    fluid: Fluid | None = None
    flow: Annotated[Flow, BeforeValidator(_flow_shorthand)] = Flow()
    start: Annotated[Start, BeforeValidator(_start_shorthand)] = Start()
    effects: list[Literal[EFFECTS]] = list(DEFAULT_EFFECTS)  # type: ignore[valid-type]
    integrator: Integrator
    stop: Stop
    record: Record | None = None
    guard: Guard = Guard()
    listing: Listing = Listing()
    if TYPE_CHECKING:  # the rows' own sections, added by ``Scene`` below
        body_force: BodyForce | None
        contacts: Contacts | None
        hydrodynamic_interaction: HydrodynamicInteraction | None
        suspension: Suspension | None

    @model_validator(mode="before")
    @classmethod
    def _default_integrator(cls, data):
        if isinstance(data, dict) and "integrator" not in data:
            effects = data.get("effects", list(DEFAULT_EFFECTS))
            return {**data, "integrator": default_integrator(effects if isinstance(effects, list) else [])}
        return data

    def section(self, name: str) -> Any:
        """The section of the row ``name``: as given, or its defaults where it may be left out."""
        given = getattr(self, name)
        return BY_NAME[name].parameters() if given is None and BY_NAME[name].section_optional else given  # type: ignore[misc]

    @property
    def planar(self) -> bool:
        """Whether the start, the flow and the rows' sections keep the fibre in the x-y plane."""
        return self.start.in_plane and not self.flow.out_of_plane and not self.sections_out_of_plane

    @property
    def sections_out_of_plane(self) -> list[str]:
        """What of the rows' own sections would take the fibre out of the x-y plane, in words."""
        out = []
        for row in WITH_PARAMETERS:
            section = getattr(self, row.name)
            if section is not None and row.out_of_plane is not None and row.out_of_plane(section):
                out.append(row.out_of_plane(section))
        return out

    @property
    def space_kind(self) -> str:
        """The space its kernels run in, ``plane`` or ``3d`` (``auto``: 3d unless start and flow
        keep the fibre in the x-y plane)."""
        if self.space != "auto":
            return self.space
        return "plane" if self.planar else "3d"

    def _elongated_elements(self) -> None:
        """What elements longer than wide (``fibre.element_aspect`` alpha > 1) start from and
        weigh: the cylinder's friction is fitted from alpha = 2, their inertia is the
        cylinder's, and the start's shape must fit them. Where they run says the capability
        table."""
        alpha = self.fibre.element_aspect
        if alpha == 1.0:
            return
        if alpha < 2.0:
            raise At(
                "fibre.element_aspect",
                f"{alpha:g}: 1 is the thesis's sphere, and the cylinder's friction (Tirado et al. 1984) is fitted "
                "from aspect 2 on; use 1, or 2 to 10",
            )
        if self.fibre.inertia != "cylinder":
            raise At("fibre.inertia", "elements longer than wide take cylinder inertia")
        if self.start.element_angles != "along":
            raise At("start.element_angles", "a longer element's axis is its orientation: along")
        if self.start.centreline is not None:
            raise At("start.centreline", "centreline files hold touching spheres (2 a_o apart); use element_aspect 1")
        if abs(self.start.curvature) * alpha >= 1.0:
            raise At(
                "start.curvature",
                f"elements 2 x {alpha:g} a_o long need |curvature| < {1.0 / alpha:.4g} to close no circle",
            )

    def _capabilities(self) -> None:
        """What the scene calls for can run on its scheme, space and motion model (``motion:
        auto`` as the chain, which it falls back to): the capability table's ``conflict``."""
        space, motion = self.space_kind, "rigid" if self.motion == "rigid" else "chain"
        found = conflict(rows_on(self, space, motion), self.integrator.scheme, space, motion)
        if found is None:
            return
        row, why = found
        rigid_refusal = row.is_effect and motion == "rigid" and row.refused(self.integrator.scheme, space, motion)
        raise At("motion" if rigid_refusal else row.key, why)

    def _sections(self) -> None:
        """A row's own section is given exactly when the row is on."""
        on = set(rows_on(self, self.space_kind, "rigid" if self.motion == "rigid" else "chain"))
        for row in WITH_PARAMETERS:
            given = getattr(self, row.name) is not None
            if row.name in on and not given and not row.section_optional:
                raise At(row.name, f"missing: {row.words} takes its parameters here")
            if given and row.name not in on:
                where = f"list {row.name} in effects" if row.is_effect else f"set {row.key}"
                raise At(row.name, f"{row.words} is not on: {where}, or drop this section")
            found = row.check(getattr(self, row.name), self) if given and row.check is not None else None
            if found is not None:
                raise At(*found)

    @model_validator(mode="after")
    def _consistent(self) -> _SceneKeys:
        if len(set(self.effects)) != len(self.effects):
            raise At("effects", "an effect is listed twice")
        if self.fibre.dimensional and self.fluid is None:
            raise At("fluid", "missing: a dimensional fibre needs a fluid section (viscosity, density, shear_rate)")
        if not self.fibre.dimensional and self.fluid is not None:
            raise At("fluid", "a fibre given by its groups (k_el, Re_p) takes no fluid section")
        if "inertia" not in self.effects and "drag" not in self.effects:
            raise At("effects", "without inertia and drag nothing sets the velocities")
        self._capabilities()
        self._sections()
        if self.space == "plane":
            if self.flow.out_of_plane:
                raise At(
                    "flow.gradient",
                    "space: plane keeps the fibre in the x-y plane; "
                    + ", ".join(self.flow.out_of_plane)
                    + " would turn it out of it (space: 3d or auto)",
                )
            if not self.start.in_plane:
                raise At("start", f"space: plane, but the start's axis {self.start.axis} leaves the x-y plane")
            for row in WITH_PARAMETERS:
                section = getattr(self, row.name)
                why = row.out_of_plane(section) if section is not None and row.out_of_plane is not None else ""
                if why:
                    raise At(row.name, f"space: plane, but {why} leaves the x-y plane (space: 3d or auto)")
        if self.space_kind == "3d" and self.start.element_angles == "zero":
            raise At("start.element_angles", "zero is the listing's planar convention; in 3-D use along")
        self._elongated_elements()
        if self.motion == "rigid" and self.start.shape != "straight":
            raise At("start.shape", "the rigid model is straight; a bent start needs motion: chain")
        centres = self.start.centres
        if centres is not None:
            if len(centres) != self.fibre.elements:
                raise At(
                    "start.centreline",
                    f"{self.start.centreline} holds {len(centres)} element centres, the fibre has "
                    f"{self.fibre.elements} elements",
                )
            if self.motion == "rigid":
                raise At("start.centreline", "the rigid model is straight; a centreline start needs motion: chain")
        if self.stop.classified:
            bend = self.start.chord_deflection(self.fibre.elements, self.fibre.element_aspect)
            if bend >= STRAIGHT or self.fibre.kinks:
                raise At(
                    "stop.classified",
                    "the class is decided by the fibre's return to its straight start: it needs a start that counts "
                    f"as straight (chord deflection below {STRAIGHT} fibre lengths; this one {bend:.3g}) and a "
                    "fibre without kinks",
                )
        for i, kink in enumerate(self.fibre.kinks):
            bond = round(kink.at * self.fibre.elements)
            if not 1 <= bond <= self.fibre.elements - 1:
                raise At(
                    f"fibre.kinks.{i}.at",
                    f"{kink.at} lies on no bond of a {self.fibre.elements}-element fibre "
                    f"(bonds sit at j/N, j = 1 .. N-1)",
                )
        return self


if TYPE_CHECKING:
    Scene = _SceneKeys
else:
    Scene = create_model(
        "Scene",
        __base__=_SceneKeys,
        __module__=__name__,
        __doc__=_SceneKeys.__doc__,
        **{row.name: (row.parameters | None, None) for row in WITH_PARAMETERS},
    )
