"""From a validated scene to what a run needs: its groups and element constants, its plan
(what runs, from the capability table), its time step, run length and derived quantities.
The kernels' arguments are built from it in the simulation layer
(``fibrerun.simulation.arguments``)."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import types
import typing
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from fibrerun.physics import (
    LISTING_PI,
    ElementConstants,
    Groups,
    Jeffery,
    becker_shelley_number,
    bending_numbers,
    drag_across_per_length,
    elasto_viscous_number,
    element_constants,
    groups_from_physical,
    k_el_at,
)
from fibrerun.physics import capabilities as table
from fibrerun.physics.capabilities import (
    WITH_PARAMETERS,
    Switches,
    chain_only,
    explicit_bounds,
    kernel_switches,
    rows_on,
    step_bounds,
    stepper,
)
from fibrerun.physics.flows import LinearFlow, linear_flow
from fibrerun.physics.stability import auto_dt, rigid_dt
from fibrerun.scenes.base import At
from fibrerun.scenes.schema import Scene
from fibrerun.scenes.yamlio import Located, SceneError, load_yaml_file, load_yaml_text
from fibrerun.version import MODEL_VERSION

RIGID_B_343 = 0.2
"""``motion: auto`` runs the rigid model at or above this bending number (Eq. 3.43).

The evidence is the bending series (Table 3.12, N = 10) and Series 3 (Table 3.13, N = 60),
as fibrerun reproduces them: at B = 0.25 (N = 10) and 0.234 (N = 60) the chain's TG is within
0.05 % of the rigid value; at B = 0.125 / 0.117 it is 0.1 % short, at B = 0.06 0.5 % (3(c)).
"""


def _model_at(path: tuple) -> type[BaseModel] | None:
    """The pydantic model that validates the mapping at ``path`` of a scene."""
    model: Any = Scene
    for part in path:
        if isinstance(part, int):
            continue
        if not (isinstance(model, type) and issubclass(model, BaseModel)) or part not in model.model_fields:
            return None
        model = model.model_fields[part].annotation
        while typing.get_origin(model) in (typing.Union, types.UnionType, list, typing.Annotated):
            args = [a for a in typing.get_args(model) if a is not type(None)]
            model = next((a for a in args if isinstance(a, type) and issubclass(a, BaseModel)), args[0])
    return model if isinstance(model, type) and issubclass(model, BaseModel) else None


def _data_path(data: Any, loc: tuple) -> tuple:
    """``loc`` without pydantic's union-member tags: the parts that are keys of the data
    (and a final missing key)."""
    path, node = [], data
    for i, part in enumerate(loc):
        if isinstance(node, dict) and part in node:
            node = node[part]
            path.append(part)
        elif isinstance(node, list) and isinstance(part, int) and part < len(node):
            node = node[part]
            path.append(part)
        elif i == len(loc) - 1 and isinstance(node, dict):
            path.append(part)
    return tuple(path)


def _located_error(located: Located, exc: ValidationError, prefix: tuple = ()) -> SceneError:
    err = exc.errors()[0]
    data = located.data
    for part in prefix:
        data = data[part]
    loc = prefix + _data_path(data, tuple(err["loc"]))
    error = err.get("ctx", {}).get("error")
    message = err["msg"].removeprefix("Value error, ")
    if isinstance(error, At):
        loc = loc + tuple(int(p) if p.isdigit() else p for p in error.key.split("."))
        message = str(error)
    elif err["type"] == "extra_forbidden":
        model = _model_at(loc[len(prefix) : -1])
        allowed = ", ".join(model.model_fields) if model else ""
        message = "unknown key" + (f" (allowed: {allowed})" if allowed else "")
    elif err["type"] == "missing":
        message = "missing: this key is required"
    elif not isinstance(err.get("input"), (dict, list)):
        message = f"{message}, got {err['input']!r}"
    return located.error(loc, message)


def validate_scene(located: Located, path: tuple = ()) -> Scene:
    """Validate the mapping at ``path`` of ``located`` as a Scene; errors name file:line: key."""
    data = located.data
    for part in path:
        data = data[part]
    if not isinstance(data, dict):
        raise located.error(path, f"a scene must be a mapping, got {type(data).__name__}")
    try:
        source = Path(located.source)
        base = source.parent if source.is_file() else Path.cwd()  # a validated scene's paths are absolute
        return Scene.model_validate(data, context={"base": base})
    except ValidationError as exc:
        raise _located_error(located, exc, path) from None


def scene_hash(scene: Scene, versioned: bool = True) -> str:
    """Job identity: sha256 of the canonical JSON of the validated scene and MODEL_VERSION.

    Canonical: numbers as validated floats (``1e-3`` is ``0.001``), sorted keys, and values
    equal to their defaults left out, so that a scene that writes a default out and one that
    omits it are the same job, and a new optional key does not change existing jobs; but a row's
    section that may be left out stands in full wherever its row is on, so that a change of its
    defaults (the interaction's level) makes new jobs. A
    centreline or placement file stands in it as the sha256 of its numbers, not as its name.
    ``versioned=False`` leaves MODEL_VERSION out: the scene's identity across model versions
    (what a replicate's seeds derive from, so replicates stay paired when the model changes).
    """
    dump = scene.model_dump(mode="json", exclude_defaults=True)
    for row in WITH_PARAMETERS:  # a section left to its defaults stands in full: a new default is a new job
        if row.section_optional and row.is_effect and row.name in scene.effects:
            dump[row.name] = scene.section(row.name).model_dump(mode="json")
    if scene.start.centreline is not None:
        dump["start"]["centreline"] = scene.start.centreline_sha256
    placement = scene.suspension.placement if scene.suspension is not None else None
    if placement is not None and not isinstance(placement, str):
        dump["suspension"]["placement"] = placement.sha256
    canonical = json.dumps(
        {"model_version": MODEL_VERSION, "scene": dump} if versioned else {"scene": dump},
        sort_keys=True,
        separators=(",", ":"),
    )
    return hashlib.sha256(canonical.encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Plan:
    """What runs, decided once from the scene and the capability table
    (``fibrerun.physics.capabilities``): everything else asks the plan.

    ``motion``: ``chain`` or ``rigid`` (and ``motion_reason``, why); ``scheme``: the
    integrator the scene names; ``space``: ``plane`` or ``3d`` (and ``space_reason``);
    ``stepper``: the kind of kernel that advances it (``capabilities.stepper``: ``thesis``,
    ``implicit`` (li-euler, li-bdf2) or ``rigid``, ending in ``-3d`` in 3-D); ``on``: the
    table's rows the scene turns on, and ``switches`` those the stepper's kernel compiles;
    ``flow``: the imposed flow as the kernels take it (its ``kind``: the thesis's shear,
    steady, oscillating).
    """

    motion: str
    motion_reason: str
    scheme: str
    stepper: str
    on: tuple[str, ...]
    switches: Switches
    flow: LinearFlow
    space: str
    space_reason: str

    @property
    def hydrodynamics(self) -> str:
        """The elements' hydrodynamics: ``rpy-fts`` or ``rpy-ft`` with the
        ``hydrodynamic_interaction`` row, at the stresslet level (the ``stresslets`` row) or the
        force-torque one (``fibrerun.kernels.hydrodynamics``), else ``free-draining`` (the thesis's)."""
        if "hydrodynamic_interaction" not in self.on:
            return "free-draining"
        return "rpy-fts" if "stresslets" in self.on else "rpy-ft"

    @property
    def adaptive(self) -> bool:
        """Error-controlled steps (the rigid model keeps its own fixed RK4 step)."""
        return self.switches.adaptive

    @property
    def solver(self) -> str:
        """The no-slip system's solver: ``exact``, or the printed ``listing`` routine."""
        return "listing" if self.switches.listing else "exact"


@dataclass(frozen=True)
class ResolvedScene:
    """A validated scene with everything derived from it that a run needs."""

    scene: Scene
    groups: Groups
    constants: ElementConstants
    kink_bonds: tuple[tuple[int, float], ...]
    hash: str

    @property
    def elements(self) -> int:
        return self.groups.elements

    @property
    def element_length(self) -> float:
        """l_o = 2 alpha, an element's length and the bonds' rest length (a_o)."""
        return 2.0 * self.groups.element_aspect

    @property
    def fibre_length(self) -> float:
        """L = 2 alpha N in units of a_o (2N for the thesis's elements)."""
        return self.element_length * self.groups.elements

    @property
    def is_suspension(self) -> bool:
        """Whether the scene is a box of fibres (the capability row ``suspension`` is on): it runs
        through ``fibrerun.simulation.suspension``, not the lone fibre's driver."""
        return "suspension" in self.plan.on

    @cached_property
    def fibres(self) -> int:
        """M: the fibres of a suspension's box, else 1."""
        section = self.scene.suspension
        return 1 if section is None else section.shape(self.fibre_length)[0]

    @cached_property
    def box(self) -> tuple[float, float, float] | None:
        """A suspension's periodic box (L_x, L_y, L_z) in a_o; None for a lone fibre."""
        section = self.scene.suspension
        return None if section is None else section.shape(self.fibre_length)[1]

    @property
    def effects(self) -> frozenset[str]:
        return frozenset(self.scene.effects)

    @cached_property
    def members(self) -> tuple[ResolvedScene, ...] | None:
        """A suspension with a ``population``: each fibre's own resolved scene, its drawn fibre
        keys set (``Suspension.population_draws``) and the rest of the scene this one's, at the
        box's step ``dt``; None otherwise (every fibre is this scene's)."""
        section = self.scene.suspension
        if section is None or not section.population:
            return None
        members = self._members(self.dt)
        if any(m.plan.switches != self.plan.switches for m in members):  # FIXED_IN_A_BOX should prevent it
            raise ValueError("suspension.population: a fibre's draws change which kernel runs")
        return members

    @cached_property
    def population_fibres(self) -> list:
        """The box's fibre sections, drawn once (``Suspension.population_fibres``)."""
        section = self.scene.suspension
        assert section is not None
        return section.population_fibres(self.scene.fibre, self.fibres)

    def _members(self, dt: float | None) -> tuple[ResolvedScene, ...]:
        """The population's fibres resolved at step ``dt`` (None: each at the scene's own
        ``integrator.dt``); fibres that drew the same values share one."""
        section = self.scene.suspension
        assert section is not None
        lone = section.model_copy(update={"population": None, "placement": "random"})
        integrator = self.scene.integrator if dt is None else self.scene.integrator.model_copy(update={"dt": dt})
        resolved: dict[str, ResolvedScene] = {}
        members = []
        for fibre in self.population_fibres:
            key = fibre.model_dump_json()
            if key not in resolved:
                update = {"fibre": fibre, "suspension": lone, "integrator": integrator}
                resolved[key] = resolve_scene(self.scene.model_copy(update=update))
            members.append(resolved[key])
        return tuple(members)

    @cached_property
    def plan(self) -> Plan:
        """What runs (``Plan``)."""
        space, space_reason = self._space()
        motion, reason = self._motion(space)
        scheme = self.scene.integrator.scheme
        on = rows_on(self.scene, space, motion)
        kind = stepper(scheme, space, motion)
        return Plan(
            motion=motion,
            motion_reason=reason,
            scheme=scheme,
            stepper=kind,
            on=on,
            switches=kernel_switches(table.switches(on), kind),
            flow=linear_flow(self.scene.flow.matrix, self.scene.flow.oscillation),
            space=space,
            space_reason=space_reason,
        )

    def _space(self) -> tuple[str, str]:
        """The kernels' space, ``plane`` or ``3d``, and why."""
        scene = self.scene
        if scene.space != "auto":
            return scene.space, "as the scene asks"
        if not scene.start.in_plane:
            return "3d", "auto: the start leaves the x-y plane"
        if scene.flow.out_of_plane:
            return "3d", "auto: the flow turns the fibre out of the x-y plane (" + ", ".join(
                scene.flow.out_of_plane
            ) + ")"
        if scene.sections_out_of_plane:
            return "3d", "auto: " + ", ".join(scene.sections_out_of_plane) + " takes the fibre out of the x-y plane"
        return "plane", "auto: start and flow keep the fibre in the x-y plane"

    def _motion(self, space: str) -> tuple[str, str]:
        """The motion model that runs in ``space``, ``chain`` or ``rigid``, and why."""
        wanted = self.scene.motion
        if wanted != "auto":
            return wanted, "as the scene asks"
        b = self.bending_numbers["B_343"]
        if self.kink_bonds:
            return "chain", "auto: a kinked fibre is never taken as rigid"
        if self.scene.start.shape != "straight" or self.scene.start.centreline is not None:
            return "chain", "auto: a bent start is never taken as rigid"
        row = chain_only(rows_on(self.scene, space, "chain"), self.scene.integrator.scheme, space)
        if row is not None:
            return "chain", f"auto: {row.words} acts only in the chain model"
        if b >= RIGID_B_343:
            return "rigid", f"auto: B (Eq. 3.43) = {b:.3g} >= {RIGID_B_343}"
        return "chain", f"auto: B (Eq. 3.43) = {b:.3g} < {RIGID_B_343}"

    @cached_property
    def dt(self) -> float:
        """The time step: as given, or the scheme's safe step for ``dt: auto`` (a box with a
        population: its fibres' smallest); the rigid model takes its own RK4 step
        (``fibrerun.physics.stability.rigid_dt``)."""
        if self.plan.motion == "rigid":
            return rigid_dt(self.constants, self.effects)
        dt = self.scene.integrator.dt
        if dt is None or dt == "auto":  # adaptive runs start from the automatic step
            section = self.scene.suspension
            if section is not None and section.population:  # the box steps at its most demanding fibre's
                return min(member.dt for member in self._members(None))
            bounds = step_bounds(self.plan.on, self.scene).values()
            return min([auto_dt(self.scene.integrator.scheme, self.constants, self.effects), *bounds])
        return float(dt)

    @property
    def adaptive_tol(self) -> float | None:
        """The local error per step of adaptive stepping (fibre lengths), None for fixed steps."""
        adaptive = self.scene.integrator.adaptive
        return float(adaptive.tol) if adaptive is not None and self.plan.adaptive else None

    @cached_property
    def stable_dt(self) -> float | None:
        """The explicit scheme's stability bound (None for the implicit schemes)."""
        if self.plan.stepper not in ("thesis", "thesis-3d"):
            return None
        return min(explicit_bounds(self.constants, self.scene.effects).values(), default=None)

    @property
    def t_end(self) -> float:
        """The run's last time: ``stop.t_end``, or the safety cap for an angle stop."""
        stop = self.scene.stop
        if stop.t_end is not None:
            return float(stop.t_end)
        assert stop.angle_deg is not None
        return 50.0 * self.elements * stop.angle_deg / 360.0 + 50.0

    @property
    def total_steps(self) -> int:
        return max(1, round(self.t_end / self.dt))

    @property
    def axis_ratio(self) -> float:
        """The rigid chain's equivalent r_e for what the scene turns on
        (``fibrerun.physics.capabilities.axis_ratio``): sqrt((N^2 + 1) / 2) free-draining
        (Sec. 3.2.1), else from its own resistance, with RPY or of cylinders longer than wide."""
        return table.axis_ratio(self.plan.on, self.elements, self.groups.element_aspect)

    @property
    def relaxation_time(self) -> float:
        """The slowest drag relaxation of the elements' inertia (t*) for what the scene turns
        on (``fibrerun.physics.capabilities.relaxation_time``). The start-up transient lasts
        ten of them."""
        return table.relaxation_time(self.plan.on, self.constants, self.elements)

    @property
    def estimated_steps(self) -> int:
        """Steps the run should take: to t_end, or to the stop angle at the rigid chain's
        Jeffery rate (flexible fibres turn faster, so this errs long)."""
        t = self.t_end
        angle = self.scene.stop.angle_deg
        if angle is not None:
            t = min(t, Jeffery(self.axis_ratio).period * angle / 360.0 + 1.0)
        return max(1, round(t / self.dt))

    @cached_property
    def bending_numbers(self) -> dict[str, float]:
        return bending_numbers(self.groups)

    def describe(self) -> dict[str, float | int | str | None]:
        """The dimensionless groups and constants, for summaries and result tables."""
        g, c = self.groups, self.constants
        return {
            "N": g.elements,
            "k_el": g.k_el,
            "Re_p": g.Re_p,
            "wall_ratio": g.wall_ratio,
            "density_ratio": g.density_ratio,
            "element_aspect": g.element_aspect,
            "C_tr": c.C_tr,
            "C_rot": c.C_rot,
            "k_s": c.k_s,
            "k_b": c.k_b,
            **self.bending_numbers,
            "mu_bar": elasto_viscous_number(g, drag_across_per_length(g.element_aspect)),
            "mu_bar_sbt": becker_shelley_number(g),
            "stable_dt": self.stable_dt,
        }


def resolve_scene(scene: Scene) -> ResolvedScene:
    """Resolve a validated scene (any form of fibre) to groups and constants."""
    fibre = scene.fibre
    if fibre.dimensional:
        outer_radius, wall_ratio, youngs_modulus = fibre.cylinder()
        assert scene.fluid is not None and fibre.wall_density is not None
        groups = groups_from_physical(
            elements=fibre.elements,
            outer_radius=outer_radius,
            wall_ratio=wall_ratio,
            wall_density=fibre.wall_density,
            youngs_modulus=youngs_modulus,
            viscosity=scene.fluid.viscosity,
            fluid_density=scene.fluid.density,
            shear_rate=scene.fluid.shear_rate,
            inertia=fibre.inertia,
        )
    else:
        assert (fibre.k_el is not None or fibre.mu_bar is not None) and fibre.Re_p is not None
        groups = Groups(
            elements=fibre.elements,
            k_el=fibre.k_el or 0.0,
            Re_p=fibre.Re_p,
            wall_ratio=fibre.wall_ratio,
            density_ratio=fibre.density_ratio or 1.0,
            inertia=fibre.inertia,
        )
    groups = dataclasses.replace(groups, element_aspect=fibre.element_aspect)
    if fibre.mu_bar is not None:
        drag = drag_across_per_length(fibre.element_aspect)
        groups = dataclasses.replace(groups, k_el=k_el_at(fibre.mu_bar, groups, drag))
    pi = LISTING_PI if scene.listing.pi == "listing" else math.pi
    constants = element_constants(groups, wall_mass_density=scene.listing.wall_mass_density, pi=pi)
    kinks: dict[int, float] = {}
    for kink in fibre.kinks:
        bond = round(kink.at * fibre.elements)
        kinks[bond] = kinks.get(bond, 1.0) * kink.factor
    return ResolvedScene(
        scene=scene,
        groups=groups,
        constants=constants,
        kink_bonds=tuple(sorted(kinks.items())),
        hash=scene_hash(scene),
    )


def load_scene(source: str | Path | dict, *, name: str = "<scene>") -> ResolvedScene:
    """Read (a path, YAML text, or a mapping), validate and resolve a scene."""
    if isinstance(source, dict):
        located = Located(data=source, source=name)
    elif isinstance(source, Path) or (
        isinstance(source, str) and "\n" not in source and source.endswith((".yaml", ".yml"))
    ):
        located = load_yaml_file(source)
    else:
        located = load_yaml_text(source, source=name)
    return resolve_scene(validate_scene(located))
