"""What runs where, in one table: every option of a scene that decides which kernel runs.

A row is an effect (``effects: [...]``) or an option (``space: 3d``, ``motion: rigid``,
``fibre.element_aspect`` > 1, ``integrator.tridiagonal: listing``, ``integrator.adaptive``).
It says which (scheme, space, motion) combinations implement it and what a scene with
another is told; its compile switch and the kernels that compile it; what it needs, excludes
or is required by; and the derived quantities it changes: the explicit scheme's stability
bounds, the cost of an element-step, the rigid chain's equivalent axis ratio r_e, the drag
relaxation time that sets the start-up transient, and what scratch its kernels need.

Everything that asks reads this table: the scene's validation (``conflict``), the plan and
its kernel switches (``switches``, ``kernel_switches``), the motion model ``auto`` picks, the
stability bounds and ``dt: auto`` (``fibrerun.physics.stability``), the cost of a campaign's
job (``cost_factor``), the derived r_e and relaxation time (``axis_ratio``,
``relaxation_time``), the applied loads' values (``load_values``), a row's own section of a
scene (``parameters``) and the documentation (``table``). Adding a force means a row here and
its kernel term (``fibrerun.kernels.loads``).

Units: t* = tG, lengths in a_o.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any, NamedTuple

from fibrerun.kernels.hydrodynamics import DENSE_SCRATCH, STRESSLET_SCRATCH
from fibrerun.kernels.layout import N_CONTACT
from fibrerun.kernels.loads import N_LOAD_VALUES
from fibrerun.physics.body_force import BodyForce
from fibrerun.physics.groups import ElementConstants, relaxation_times
from fibrerun.physics.jeffery import chain_axis_ratio
from fibrerun.physics.resistance import (
    HydrodynamicInteraction,
    rigid_chain_axis_ratio,
    slowest_relaxation_time,
)
from fibrerun.physics.suspension import Contacts, Suspension

SCHEMES = ("thesis", "li-euler", "li-bdf2")
"""The chain model's time integrators: the thesis's explicit scheme (Sec. 2.3.2) and the
linearly implicit ones (``fibrerun.kernels.implicit``)."""

IMPLICIT = ("li-euler", "li-bdf2")
SPACES = ("plane", "3d")
MOTIONS = ("chain", "rigid")
"""The bead chain, and its rigid limit (``fibrerun.kernels.rigid``)."""

STEPPERS = ("thesis", "implicit", "rigid", "thesis-3d", "implicit-3d", "rigid-3d")
"""The kinds of kernel: one per (scheme family, space, motion) (``stepper``)."""

Combo = tuple[str, str, str]
"""(scheme, space, motion)."""


def combos(schemes: Iterable[str] = SCHEMES, spaces: Iterable[str] = SPACES, motions: Iterable[str] = MOTIONS):
    """Every (scheme, space, motion) of the given ones."""
    return frozenset(itertools.product(schemes, spaces, motions))


EVERYWHERE = combos()
CHAIN = combos(motions=("chain",))
RIGID = combos(motions=("rigid",))


def stepper(scheme: str, space: str, motion: str) -> str:
    """The kind of kernel that advances a (scheme, space, motion): the rigid model's RK4
    whatever the integrator, the thesis scheme, or the implicit schemes; ``-3d`` in 3-D."""
    kind = "rigid" if motion == "rigid" else ("thesis" if scheme == "thesis" else "implicit")
    return kind if space == "plane" else kind + "-3d"


def steppers_of(where: frozenset[Combo]) -> tuple[str, ...]:
    """The kinds of kernel that run the combinations ``where``, in ``STEPPERS`` order."""
    kinds = {stepper(*combo) for combo in where}
    return tuple(s for s in STEPPERS if s in kinds)


def _spring_bound(c: ElementConstants) -> dict[str, float]:
    """dt < 2 (6 pi) / (4 k_s*): the drag-damped axial spring mode.

    Neighbours beat against each other with stiffness 4 k_s* against drag 6 pi."""
    return {"axial spring": 2.0 * 6.0 * c.pi / (4.0 * c.k_s)} if c.k_s > 0 else {}


def _bending_bound(c: ElementConstants) -> dict[str, float]:
    """dt < 2 (8 pi) / (4 k_b*): the same mode for bending against the rotational drag."""
    return {"bending": 2.0 * 8.0 * c.pi / (4.0 * c.k_b)} if c.k_b > 0 else {}


def _drag_bound(c: ElementConstants) -> dict[str, float]:
    """dt < 2 C_tr / 6 pi and 2 C_rot / 8 pi: explicit Euler on the drag relaxation of the inertia."""
    tau_tr, tau_rot = relaxation_times(c)
    return {"translational drag": 2.0 * tau_tr, "rotational drag": 2.0 * tau_rot}


def _interaction_cost(elements: int) -> float:
    """x(1 + N^2 / 20): the dense solve, O(N^3) a step against the block-tridiagonal O(N); measured
    x175 at N = 60 and x600 at N = 140 in the plane, against the banded solve the block one replaced (``benchmarks/bench_interaction.py``)."""
    return 1.0 + elements * elements / 20.0


def _rpy_axis_ratio(elements: int, aspect: float) -> float:
    """the rigid chain's own resistance with RPY at the force-torque level (``fibrerun.physics.resistance``)"""
    return rigid_chain_axis_ratio(elements, True, level="ft")


def _stresslet_axis_ratio(elements: int, aspect: float) -> float:
    """the rigid chain's own resistance with RPY at the stresslet level (``fibrerun.physics.resistance``)"""
    return rigid_chain_axis_ratio(elements, True, level="fts")


def _stresslet_cost(elements: int) -> float:
    """x(1 + 3 N / (N + 30)) over the force-torque level: the reduction's O(N^3) Cholesky and products beside
    the dense solve, measured x2.3 at N = 10, x3.4 at N = 60 and x4.1 at N = 200 in the plane, x2.0 to x3.4
    in 3-D (``benchmarks/bench_interaction.py --stresslets``)"""
    return 1.0 + 3.0 * elements / (elements + 30.0)


def _cylinder_axis_ratio(elements: int, aspect: float) -> float:
    """the rigid chain's own resistance, of cylinders with their friction (Tirado et al. 1984)"""
    return rigid_chain_axis_ratio(elements, False, aspect)


def _rpy_relaxation(c: ElementConstants, elements: int) -> float:
    """the straight chain's slowest collective mode with RPY (x6 the lone element's at N = 60)"""
    return slowest_relaxation_time(elements, float(c.C_tr), float(c.C_rot))


_FREE_DRAINING_BOX = (
    (
        "hydrodynamic_interaction",
        "a suspension runs free-draining: interaction in a periodic box needs the periodic (Ewald) mobility",
    ),
)
"""What the box's rows exclude, and why."""


class Refusal(NamedTuple):
    """What a scene is told when a row does not run on its combination: because of its motion
    model, of its scheme, or of its space (checked in that order)."""

    motion: str = ""
    scheme: str = ""
    space: str = ""


@dataclass(frozen=True)
class Capability:
    """One row of the table.

    ``name``: the effect's name, or the option's; ``key``: where a scene turns it on (``effects``
    for an effect) and ``set_by(scene, space, motion)`` whether it does, given the space and
    motion model that run (an effect: listed in ``effects``); ``label``: how messages name it. ``runs_on``: the (scheme, space, motion)
    combinations that implement it, and ``refusal`` what the others are told. ``switch``:
    whether the kernels compile it as a switch (``Switches``), and ``compiled_in`` in which
    kinds of kernel (None: every kind it runs on); elsewhere it is accepted and changes nothing
    (springs, bending and no-slip are the rigid model's by construction). ``required_by``:
    schemes whose chain cannot run without it; ``excludes``: rows it cannot run beside, with why;
    ``needs``: effects it acts through. The derived quantities: ``explicit_bound``, its
    stability bounds on the thesis scheme's dt by mode; ``cost``, its factor on the cost of an
    element-step (``benchmarks/bench_effects.py``), or that factor as a function of N;
    ``axis_ratio(N, alpha)``, the rigid chain's r_e where it changes it; ``relaxation_time(c,
    N)``, the slowest drag relaxation of the inertia where it changes it; ``scratch``, what its
    kernels need beyond the scheme's own arrays. ``parameters``: the model of the row's own
    section in a scene (the key of its name), and ``values(section)`` what its kernel term reads
    from ``StepConstants.loads``, as {slot: value} (``fibrerun.kernels.loads``);
    ``out_of_plane(section)``, what of it takes a fibre out of the x-y plane, in words;
    ``check(section, scene)``, what else of the scene the row cannot take, as (key, why);
    ``step_bound(section)``, the largest dt its physics allows on any scheme (``dt: auto``
    takes no more). ``seed``: the dotted scene key of the seed its randomness is drawn from,
    which a campaign's ``replicates:`` sets (``seed_keys``).
    """

    name: str
    physics: str
    key: str = "effects"
    set_by: Callable[[Any, str, str], bool] | None = None
    label: str = ""
    runs_on: frozenset[Combo] = EVERYWHERE
    refusal: Refusal = Refusal()
    switch: bool = True
    compiled_in: tuple[str, ...] | None = None
    required_by: tuple[str, ...] = ()
    excludes: tuple[tuple[str, str], ...] = ()
    needs: tuple[str, ...] = ()
    explicit_bound: Callable[[ElementConstants], dict[str, float]] | None = None
    cost: float | Callable[[int], float] = 1.0
    axis_ratio: Callable[[int, float], float] | None = None
    relaxation_time: Callable[[ElementConstants, int], float] | None = None
    scratch: str = ""
    parameters: type | None = None
    values: Callable[[Any], dict[int, float]] | None = None
    out_of_plane: Callable[[Any], str] | None = None
    check: Callable[[Any, Any], tuple[str, str] | None] | None = None
    step_bound: Callable[[Any], float] | None = None
    seed: str = ""

    @property
    def is_effect(self) -> bool:
        return self.key == "effects"

    def on(self, scene: Any, space: str, motion: str) -> bool:
        """Whether a scene (``fibrerun.scenes.schema.Scene``) turns the row on, running in
        ``space`` with ``motion``."""
        return self.name in scene.effects if self.set_by is None else self.set_by(scene, space, motion)

    @property
    def section_optional(self) -> bool:
        """Whether the row's own section may be left out (every parameter has a default)."""
        return self.parameters is not None and not any(
            f.is_required()
            for f in self.parameters.model_fields.values()  # type: ignore[attr-defined]
        )

    @property
    def words(self) -> str:
        """The row in messages: its label, or the effect's name in words."""
        return self.label or self.name.replace("_", " ")

    @property
    def kernels(self) -> tuple[str, ...]:
        """The kinds of kernel that compile its switch."""
        if not self.switch:
            return ()
        return self.compiled_in if self.compiled_in is not None else steppers_of(self.runs_on)

    def refused(self, scheme: str, space: str, motion: str) -> str | None:
        """Why it does not run on (scheme, space, motion), or None if it does."""
        if (scheme, space, motion) in self.runs_on:
            return None
        if not any(m == motion for _, _, m in self.runs_on):
            return self.refusal.motion or (
                f"the rigid model has no {self.words} (it acts only in the chain model); drop one or the other"
            )
        if not any(s == scheme and m == motion for s, _, m in self.runs_on):
            return self.refusal.scheme
        return self.refusal.space


CAPABILITIES: tuple[Capability, ...] = (
    Capability(
        "drag", "Stokes drag and torque of the fluid on each element (Eqs. 2.20, 2.21)", explicit_bound=_drag_bound
    ),
    Capability(
        "inertia",
        "element mass and moment of inertia, C_tr and C_rot (Eqs. 2.22, 2.23, 2.30, 2.31)",
        required_by=("thesis",),
    ),
    Capability(
        "stretching",
        "the axial bond springs, F = -k_s* (l - l_o) (Eq. 2.9), l_o the element's length",
        explicit_bound=_spring_bound,
        compiled_in=("thesis", "implicit", "thesis-3d", "implicit-3d"),
    ),
    Capability(
        "inextensible",
        "instead of springs, a constraint holding every bond at rest length (Sec. 3.5, Ch. 4), "
        "solved with the no-slip forces",
        runs_on=combos(IMPLICIT, motions=("chain",)) | RIGID,
        refusal=Refusal(scheme="inextensible bonds need an implicit scheme (li-euler or li-bdf2)"),
        excludes=(("stretching", ""),),
        cost=1.27,
        scratch="one more unknown per element in the block-tridiagonal system (the axial force)",
    ),
    Capability(
        "bending",
        "bending torques between neighbours, k_b* (theta_j - theta_i) (Eq. 2.12); in 3-D on the "
        "angle between neighbouring element axes (``fibrerun.kernels.bonds3d``)",
        explicit_bound=_bending_bound,
        compiled_in=("thesis", "implicit", "thesis-3d", "implicit-3d"),
    ),
    Capability(
        "no_slip",
        "the tangential no-slip impulse at each contact (Eq. 2.24, App. D)",
        compiled_in=("thesis", "implicit", "thesis-3d", "implicit-3d"),
    ),
    Capability(
        "angular_correction",
        "the rolling-contact correction torque (Eq. 2.26)",
        runs_on=combos(("thesis",), ("plane",), ("chain",)),
        refusal=Refusal(
            scheme="the angular correction is the listing's velocity kick after the no-slip impulse of the thesis "
            "scheme; the implicit schemes keep rolling by the exact no-slip condition",
            space="the angular correction is defined in the plane only: Eq. 2.26 turns on the bond angle alpha; "
            "this scene moves in 3-D",
        ),
        cost=2.10,
    ),
    Capability(
        "hydrodynamic_interaction",
        "the Rotne-Prager-Yamakawa mobility between the elements, with its overlapping forms closer than "
        "2 a_o (``fibrerun.kernels.hydrodynamics``), instead of free draining (Sec. 2.1, 3.3.1)",
        runs_on=combos(IMPLICIT, motions=("chain",)),
        refusal=Refusal(
            scheme="hydrodynamic interaction runs in the schemes li-euler and li-bdf2, in the plane and in 3-D, "
            "where each step solves the dense mobility with the implicit system; the thesis scheme would need "
            "the resistance M^-1 at each of its explicit steps"
        ),
        needs=("drag",),
        cost=_interaction_cost,
        axis_ratio=_rpy_axis_ratio,
        relaxation_time=_rpy_relaxation,
        scratch=DENSE_SCRATCH,
        parameters=HydrodynamicInteraction,
    ),
    Capability(
        "stresslets",
        "the interaction at the stresslet level: each rigid element's stresslet against the imposed strain and its "
        "neighbours' disturbances, eliminated into the force-torque mobility (Wajnryb et al. 2013, issue 29)",
        key="hydrodynamic_interaction.level",
        set_by=lambda scene, space, motion: (
            "hydrodynamic_interaction" in scene.effects and scene.section("hydrodynamic_interaction").level == "fts"
        ),
        label="the stresslet level",
        runs_on=combos(IMPLICIT, motions=("chain",)),
        refusal=Refusal(scheme="the stresslet level runs where hydrodynamic interaction does, on li-euler and li-bdf2"),
        needs=("hydrodynamic_interaction",),
        compiled_in=("implicit", "implicit-3d"),
        cost=_stresslet_cost,
        axis_ratio=_stresslet_axis_ratio,
        scratch=STRESSLET_SCRATCH,
    ),
    Capability(
        "body_force",
        "a uniform force on every element, F along a direction (sedimentation): through the drag, or the "
        "mobility with hydrodynamic interaction; on a rigid body its mean force and torque",
        parameters=BodyForce,
        values=BodyForce.force,
        out_of_plane=BodyForce.out_of_plane,
    ),
    Capability(
        "contacts",
        "contacts between elements of different fibres and non-neighbouring elements of one: an exponential "
        "repulsion on the surface gap, Coulomb friction at the contact point, an optional attraction "
        "(``fibrerun.kernels.contacts``), each fibre's share implicit in its own step",
        runs_on=combos(IMPLICIT, ("3d",), ("chain",)),
        refusal=Refusal(
            motion="contacts act between the elements of bead chains (motion: chain)",
            scheme="contacts run on li-euler and li-bdf2, whose implicit step takes the repulsion's stiffness and the "
            "friction's damping; the thesis scheme's explicit step would need dt below the repulsion's relaxation",
            space="contacts run in 3-D (space: 3d): fibres in a box pass over and under each other",
        ),
        needs=("drag", "suspension"),
        excludes=_FREE_DRAINING_BOX,
        compiled_in=("implicit-3d",),
        scratch=f"{N_CONTACT} work rows per element: the contact loads (force, torque, stiffness and damping "
        "blocks, the stiffness times the partners' velocities)",
        cost=1.75,  # a box's fibre-step on one thread over a lone fibre's (benchmarks/bench_suspension.py)
        parameters=Contacts,
        step_bound=Contacts.auto_dt,
    ),
    Capability(
        "suspension",
        "M fibres in a periodic box, Lees-Edwards in simple shear, placed by random sequential addition "
        "(``fibrerun.simulation.suspension``); each fibre steps with its own block-tridiagonal implicit solve",
        key="suspension",
        set_by=lambda scene, space, motion: scene.suspension is not None,
        label="a suspension",
        runs_on=combos(IMPLICIT, ("3d",), ("chain",)),
        refusal=Refusal(
            motion="a suspension's fibres are bead chains (motion: chain)",
            scheme="a suspension runs on li-euler and li-bdf2",
            space="a suspension runs in 3-D (space: 3d)",
        ),
        excludes=_FREE_DRAINING_BOX,
        switch=False,
        parameters=Suspension,
        check=lambda section, scene: section.refusal(scene),
        seed="suspension.seed",
    ),
    Capability(
        "elongated",
        "elements longer than wide: cylinders of aspect alpha with the anisotropic friction of a finite "
        "cylinder (Tirado et al. 1984) and their own Jeffery turn (issue 15)",
        key="fibre.element_aspect",
        set_by=lambda scene, space, motion: scene.fibre.element_aspect != 1.0,
        label="an element longer than wide",
        runs_on=combos(IMPLICIT, ("plane",), ("chain",)),
        refusal=Refusal(
            motion="elements longer than wide run in the chain model (motion: chain or auto)",
            scheme="elements longer than wide run on li-euler and li-bdf2",
            space="elements longer than wide run in the x-y plane only (their spin about the axis is not modelled)",
        ),
        excludes=(
            (
                "hydrodynamic_interaction",
                "the RPY mobility is that of spheres: elements longer than wide are free-draining",
            ),
        ),
        axis_ratio=_cylinder_axis_ratio,
    ),
    Capability(
        "listing",
        "the printed, inexact tridiagonal routine of the listing for the no-slip system (App. F)",
        key="integrator.tridiagonal",
        set_by=lambda scene, space, motion: scene.integrator.tridiagonal == "listing",
        label="the listing's tridiagonal routine",
        runs_on=combos(("thesis",), ("plane",)),
        refusal=Refusal(
            scheme="the listing's tridiagonal routine belongs to the thesis scheme",
            space="the printed tridiagonal routine solves the planar system only",
        ),
        compiled_in=("thesis",),
    ),
    Capability(
        "adaptive",
        "error-controlled steps by step doubling (li-euler extrapolated; li-bdf2 with variable-step weights); "
        "the rigid model keeps its own RK4 step",
        key="integrator.adaptive",
        set_by=lambda scene, space, motion: scene.integrator.adaptive is not None,
        label="adaptive stepping",
        runs_on=combos(("li-euler",), motions=("chain",)) | combos(("li-bdf2",), ("plane",), ("chain",)) | RIGID,
        refusal=Refusal(
            scheme="adaptive stepping (step doubling) is implemented for li-euler and li-bdf2",
            space="adaptive li-bdf2 runs in the x-y plane; in 3-D use li-euler",
        ),
        compiled_in=("implicit", "implicit-3d"),
    ),
    Capability(
        "space_3d",
        "the 3-D chain: element centres and orientation quaternions (``fibrerun.kernels.thesis3d``, "
        "``implicit3d``, ``rigid3d``)",
        key="space",
        set_by=lambda scene, space, motion: space == "3d",
        label="the 3-D chain",
        switch=False,
    ),
    Capability(
        "rigid",
        "the chain's rigid limit: 6 (12 in 3-D) numbers of body state by RK4 (``fibrerun.kernels.rigid``)",
        key="motion",
        set_by=lambda scene, space, motion: motion == "rigid",
        label="a rigid fibre",
        switch=False,
        needs=("drag",),
    ),
)

BY_NAME: dict[str, Capability] = {c.name: c for c in CAPABILITIES}
EFFECTS: tuple[Capability, ...] = tuple(c for c in CAPABILITIES if c.is_effect)
NAMES: tuple[str, ...] = tuple(c.name for c in EFFECTS)
"""The effects a scene may call for."""
DEFAULT_EFFECTS = ("drag", "inertia", "stretching", "bending", "no_slip")


class Switches(NamedTuple):
    """A kernel's compile-time switches, one per row with ``switch``: Numba removes the code of
    one that is off, and the disk cache keeps one entry per combination."""

    drag: bool = False
    inertia: bool = False
    stretching: bool = False
    inextensible: bool = False
    bending: bool = False
    no_slip: bool = False
    angular_correction: bool = False
    hydrodynamic_interaction: bool = False
    stresslets: bool = False
    body_force: bool = False
    contacts: bool = False
    elongated: bool = False
    listing: bool = False
    adaptive: bool = False


assert Switches._fields == tuple(c.name for c in CAPABILITIES if c.switch), "one switch per switched row, in order"


def switches(on: Iterable[str]) -> Switches:
    """The switches of the rows ``on``."""
    names = set(on)
    return Switches(*(name in names for name in Switches._fields))


def kernel_switches(all_on: Switches, kind: str) -> Switches:
    """The switches a kind of kernel compiles for (the rest off, so that scenes differing only
    in them share one kernel)."""
    return Switches(*(on and kind in BY_NAME[name].kernels for name, on in zip(Switches._fields, all_on)))


def rows_on(scene: Any, space: str, motion: str) -> tuple[str, ...]:
    """The names of the rows a scene turns on, in table order, running in ``space`` with ``motion``."""
    return tuple(row.name for row in CAPABILITIES if row.on(scene, space, motion))


def conflict(on: Iterable[str], scheme: str, space: str, motion: str) -> tuple[Capability, str] | None:
    """The first row of ``on`` (table order) that cannot run on (scheme, space, motion), or
    that lacks what it needs or meets what it excludes, and why; or a row a scheme needs that
    is not on; None if all can run."""
    names = set(on)
    for row in CAPABILITIES:
        if row.name not in names:
            continue
        why = row.refused(scheme, space, motion)
        if why:
            return row, why
        for other, reason in row.excludes:
            if other in names:
                return row, reason or f"{row.name} replaces {other}: not both"
        for other in row.needs:
            if other not in names and not BY_NAME[other].is_effect:
                return row, f"{row.words} act within {BY_NAME[other].words}: add its {BY_NAME[other].key} section"
            if other not in names:
                return row, f"{row.words} acts through {other}: add it" if row.is_effect else (
                    f"{row.words} without {other} never moves"
                )
    for row in CAPABILITIES:
        if motion == "chain" and scheme in row.required_by and row.name not in names:
            return row, (
                f"the {scheme} scheme integrates {row.name} explicitly and needs that effect "
                "(the overdamped limit runs with li-euler or li-bdf2)"
            )
    return None


def chain_only(on: Iterable[str], scheme: str, space: str) -> Capability | None:
    """The first row of ``on`` the rigid model does not take on (scheme, space), if any:
    ``motion: auto`` then runs the chain."""
    names = set(on)
    return next(
        (r for r in CAPABILITIES if r.name in names and r.name != "rigid" and r.refused(scheme, space, "rigid")),
        None,
    )


WITH_PARAMETERS: tuple[Capability, ...] = tuple(c for c in CAPABILITIES if c.parameters is not None)
"""The rows with a section of their own in a scene."""


def load_values(on: Iterable[str], scene: Any) -> tuple[float, ...]:
    """``StepConstants.loads`` of a scene: each row on with ``values`` at its slots, from its
    section (``fibrerun.kernels.loads``)."""
    values = [0.0] * N_LOAD_VALUES
    names = set(on)
    for row in CAPABILITIES:
        if row.name in names and row.values is not None:
            for slot, value in row.values(getattr(scene, row.name)).items():
                values[slot] = float(value)
    return tuple(values)


def step_bounds(on: Iterable[str], scene: Any) -> dict[str, float]:
    """The largest dt of each row on that bounds it whatever the scheme, from its section."""
    names = set(on)
    return {
        row.name: row.step_bound(getattr(scene, row.name))
        for row in CAPABILITIES
        if row.name in names and row.step_bound is not None
    }


def seed_keys(on: Iterable[str]) -> tuple[str, ...]:
    """The dotted scene keys of the seeds the rows ``on`` draw from, in table order (none: the
    scene has nothing random, and every run of it gives the same numbers)."""
    names = set(on)
    return tuple(row.seed for row in CAPABILITIES if row.name in names and row.seed)


def explicit_bounds(constants: ElementConstants, on: Iterable[str]) -> dict[str, float]:
    """The thesis scheme's stability bounds on dt, by mode, from the rows that have one."""
    bounds: dict[str, float] = {}
    for name in on:
        bound = BY_NAME[name].explicit_bound
        if bound is not None:
            bounds.update(bound(constants))
    return bounds


def cost_factor(on: Iterable[str], elements: int) -> float:
    """The rows' factor on the cost of an element-step, for a fibre of ``elements``."""
    factor = 1.0
    for name in on:
        cost = BY_NAME[name].cost
        factor *= cost(elements) if callable(cost) else cost
    return factor


def axis_ratio(on: Iterable[str], elements: int, aspect: float) -> float:
    """The rigid chain's equivalent r_e: of the last row on that changes it (a row refining
    another comes after it: the stresslet level after the interaction), else the free-draining
    chain's sqrt((N^2 + 1) / 2) (Sec. 3.2.1)."""
    names = set(on)
    row = next((r for r in reversed(CAPABILITIES) if r.name in names and r.axis_ratio is not None), None)
    return chain_axis_ratio(elements) if row is None else row.axis_ratio(elements, aspect)  # type: ignore[misc]


def relaxation_time(on: Iterable[str], constants: ElementConstants, elements: int) -> float:
    """The slowest drag relaxation of the elements' inertia (t*): of the first row on that
    changes it, else the lone element's, max(C_tr / 6 pi, C_rot / 8 pi). The start-up
    transient lasts ten of them."""
    names = set(on)
    row = next((r for r in CAPABILITIES if r.name in names and r.relaxation_time is not None), None)
    return max(relaxation_times(constants)) if row is None else row.relaxation_time(constants, elements)  # type: ignore[misc]


def _cost_text(cost: float | Callable[[int], float]) -> str:
    if callable(cost):
        return (cost.__doc__ or "").split(":")[0]
    return f"x{cost:.2f}" if cost != 1.0 else "base"


def _where(row: Capability) -> str:
    """The combinations a row runs on, in words."""
    parts = []
    for motion in MOTIONS:
        for space in SPACES:
            schemes = [s for s in SCHEMES if (s, space, motion) in row.runs_on]
            if schemes:
                parts.append(f"{'/'.join(schemes)} {space}{' rigid' if motion == 'rigid' else ''}")
    return "; ".join(parts)


def table() -> list[dict[str, str]]:
    """The table as text rows, for the generated reference (``docs/gen_reference.py``)."""
    return [
        {
            "row": row.name,
            "set by": row.key if not row.is_effect else f"effects: [{row.name}]",
            "physics": row.physics,
            "runs on": _where(row),
            "compile switch": ", ".join(row.kernels) or "-",
            "needs": ", ".join(row.needs) or "-",
            "excludes": ", ".join(other for other, _ in row.excludes) or "-",
            "required by": ", ".join(row.required_by) or "-",
            "explicit stability bound": (row.explicit_bound.__doc__ or "").split("\n")[0]
            if row.explicit_bound
            else "-",
            "cost": _cost_text(row.cost),
            "r_e": (row.axis_ratio.__doc__ or "") if row.axis_ratio else "-",
            "relaxation time": (row.relaxation_time.__doc__ or "") if row.relaxation_time else "-",
            "scratch": row.scratch or "-",
            "seed": row.seed or "-",
        }
        for row in CAPABILITIES
    ]
