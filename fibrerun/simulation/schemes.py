"""The schemes: how each kind of kernel is keyed, compiled, fed and read.

A scheme owns its kernel key (what makes two compiled kernels differ), its compilation
(the vector width included), its arguments, its advance and the reading of each fibre's
outcome; ``fibrerun.simulation.driver`` is one loop over any of them, and the campaign's
kernel warm-up asks the schemes for their keys. Which scheme runs a scene is the plan's
``stepper`` (``fibrerun.scenes.resolve.Plan``), and which switches its kernel compiles the
plan's ``switches`` (``fibrerun.physics.capabilities``):

- ``thesis``: the explicit scheme (``fibrerun.kernels.thesis``), for one fibre or a block of
  ``LANE_BLOCK`` fibres of one N in lockstep;
- ``implicit``: li-euler and li-bdf2 (``fibrerun.kernels.implicit``), fixed or adaptive steps;
- ``rigid``: the chain's rigid limit, RK4 on the body state (``fibrerun.kernels.rigid``);
- ``thesis-3d``, ``implicit-3d`` and ``rigid-3d``: the same in three dimensions
  (``fibrerun.kernels.thesis3d``, ``implicit3d``, ``rigid3d``), one fibre at a time.

Every one-fibre scheme's kernel is one step in the one outer loop
(``fibrerun.kernels.advance.make_advance``), fed one fibre's records
(``fibrerun.simulation.arguments``); what a call takes and how each fibre is read back from
it is ``fibrerun.simulation.lanes``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from fibrerun._jit import HOT_LOOP_VECTOR_WIDTH, hot_loop_vectorisation
from fibrerun.kernels.advance import make_advance
from fibrerun.kernels.implicit import make_implicit_lanes_advance, make_implicit_step, system_size
from fibrerun.kernels.implicit3d import make_implicit_step_3d, system_size_3d
from fibrerun.kernels.layout import (
    BOND_ROW,
    COEF_ROW,
    DT_CROT,
    DT_CTR,
    INV_CROT,
    INV_CTR,
    KG,
    LANE_BLOCK,
    N_BODY,
    N_BODY_3D,
    N_COEF,
    N_LANE,
    N_ROWS,
    N_SPACE,
    N_STATE,
    PX,
    PY,
    PZ,
    QUARTERS,
    STATE_ROW,
    STOP_ANGLE,
    STOP_QUARTERS,
    T_SETTLED,
    X,
    Y,
)
from fibrerun.kernels.orientation import boundary_direction
from fibrerun.kernels.rigid import make_rigid_step
from fibrerun.kernels.rigid3d import make_rigid3d_step
from fibrerun.kernels.stepping import STOPPED, StepConstants
from fibrerun.kernels.thesis import make_thesis_advance
from fibrerun.kernels.thesis3d import N_REDUCED, make_thesis3d_step, reduced_size
from fibrerun.physics.capabilities import load_values
from fibrerun.physics.flows import FLOW_KINDS, LINEAR, OSCILLATING, SHEAR
from fibrerun.scenes.resolve import ResolvedScene
from fibrerun.simulation.arguments import FibreArrays, aligned_zeros, fibre_arrays, initial_state
from fibrerun.simulation.batching import BLOCK_MIN
from fibrerun.simulation.lanes import (
    PLANE_FRAME_ROWS,
    SPACE_FRAME_ROWS,
    FibreLanes,
    ImplicitLanes,
    ThesisLanes,
    stacked_records,
)


class Scheme:
    """What every scheme provides to the driver (see the module)."""

    name = ""
    block_min = BLOCK_MIN
    """Fewest fibres worth a block of its batched kernel (``fibrerun.simulation.batching``)."""

    def batch_key(self, resolved: ResolvedScene) -> tuple | None:
        """Scenes with equal keys can share one kernel call; None if the scene runs alone."""
        return None

    def kernel_key(self, resolved: ResolvedScene, batched: bool = False) -> tuple:
        """What tells the scheme's compiled kernels apart (``batched``: the block kernel)."""
        raise NotImplementedError

    def make(self, key: tuple):
        """The kernel of ``key``, compiled or not."""
        raise NotImplementedError

    def describe(self, key: tuple) -> str:
        """The kernel of ``key`` in words."""
        raise NotImplementedError

    interleave: int | None = None
    """Vectors a loop iteration takes (``hot_loop_vectorisation``); None: LLVM's choice."""

    def vectorisation(self, key: tuple) -> tuple[int, int | None, int | None]:
        """The vector width, full-unroll cap and interleave the kernel is compiled at
        (``hot_loop_vectorisation``)."""
        return HOT_LOOP_VECTOR_WIDTH, None, self.interleave

    def allocate(self, resolveds: list[ResolvedScene], lanes: int = 1) -> Any:
        """Fresh arguments for the fibres, in ``lanes`` lanes."""
        raise NotImplementedError

    def advance(self, kernel, args, n_steps: int, t_stop: float) -> None:
        """Advance every running fibre by ``n_steps`` steps (adaptive: to ``t_stop``), or until
        one ends."""
        raise NotImplementedError

    def kernel(self, resolved: ResolvedScene, batched: bool = False):
        """The scene's kernel, compiled (or loaded from the disk cache) by a call that takes no
        step, inside ``hot_loop_vectorisation`` whichever way it is first reached, so that the
        cache never holds a copy built with LLVM's defaults."""
        key = self.kernel_key(resolved, batched)
        kernel = self.make(key)
        if not kernel.signatures:
            with hot_loop_vectorisation(*self.vectorisation(key)):
                self.advance(kernel, self.allocate([resolved], LANE_BLOCK if batched else 1), 0, 0.0)
        return kernel


def _flow_switches(plan) -> tuple[bool, bool]:
    """The kernels' flow switches: a linear flow other than the thesis's U = y, and whether it oscillates."""
    return plan.flow.kind != SHEAR, plan.flow.kind == OSCILLATING


def _flow_text(linear: bool, oscillating: bool) -> str:
    return FLOW_KINDS[OSCILLATING if oscillating else (LINEAR if linear else SHEAR)]


def _switches_text(switches) -> str:
    return ", ".join(name for name, on in zip(switches._fields, switches) if on and name not in ("listing", "adaptive"))


def _coefficients(c: StepConstants, n: int) -> np.ndarray:
    """The per-element coefficient rows (``N_COEF``, n) of a fibre of n elements."""
    rows = np.empty((N_COEF, n))
    rows[DT_CTR], rows[DT_CROT], rows[INV_CTR], rows[INV_CROT] = c.dt_ctr, c.dt_crot, c.inv_ctr, c.inv_crot
    rows[KG] = c.kg
    return rows


class ThesisScheme(Scheme):
    """The thesis's explicit scheme; fibres of one N, dt and effects batch into blocks."""

    name = "thesis"

    def batch_key(self, resolved: ResolvedScene) -> tuple:
        """What must agree within a batch; fibre constants and kinks, fluid, start and stop may differ."""
        scene = resolved.scene
        return (
            resolved.elements,
            resolved.dt,
            resolved.plan.switches,
            load_values(resolved.plan.on, scene),  # the lanes share one StepConstants
            float(resolved.constants.pi),
            scene.guard.max_abs_strain,
            scene.record.every if scene.record else None,
        )

    def kernel_key(self, resolved: ResolvedScene, batched: bool = False) -> tuple:
        plan = resolved.plan
        return (self.name, plan.switches, *_flow_switches(plan), resolved.elements if batched else 0)

    def make(self, key: tuple):
        return make_thesis_advance(*key[1:])

    def describe(self, key: tuple) -> str:
        _, switches, linear, oscillating, elements = key
        return (
            f"thesis scheme, {f'a block of {LANE_BLOCK} fibres of N = {elements}' if elements else 'one fibre'}, "
            f"{'printed' if switches.listing else 'exact'} tridiagonal solve, {_flow_text(linear, oscillating)}; "
            f"{_switches_text(switches)}"
        )

    def vectorisation(self, key: tuple) -> tuple[int, int | None, int | None]:
        """One fibre: the common width. A block: one vector across its ``LANE_BLOCK`` fibres
        (batch at N = 60: 4.8 -> 4.1 ns per element-step against 4 doubles), loops kept as
        loops, except with the angular correction, whose bond loop calls ``atan`` lane by lane
        and runs faster at the common width (10.4 against 12.7)."""
        switches, block = key[1], key[-1] > 0
        if not block:
            return HOT_LOOP_VECTOR_WIDTH, None, None
        return (HOT_LOOP_VECTOR_WIDTH if switches.angular_correction else LANE_BLOCK), LANE_BLOCK - 1, None

    def allocate(self, resolveds: list[ResolvedScene], lanes: int = 1) -> ThesisLanes:
        """Fibres of one batch key from their starts, in ``lanes`` lanes: those beyond the
        fibres carry a copy of the first fibre, marked STOPPED, so that the kernel steps them
        but ignores them."""
        singles = [fibre_arrays(r) for r in resolveds]
        angles = [initial_state(r)[1:] for r in resolveds]  # the correction's bond angles and half turns
        fibres = singles + [singles[0]] * (lanes - len(singles))
        angles += [angles[0]] * (lanes - len(singles))
        n = resolveds[0].elements
        arena = aligned_zeros(N_ROWS * (n + 1) * lanes)
        rows = arena.reshape(N_ROWS, -1)

        def interleave(first_row: int, rows_of_fibre: list[np.ndarray]) -> None:
            count, length = rows_of_fibre[0].shape
            rows[first_row : first_row + count, : length * lanes] = np.stack(rows_of_fibre, axis=-1).reshape(count, -1)

        interleave(STATE_ROW, [a.motion.state for a in fibres])
        interleave(COEF_ROW, [_coefficients(a.consts, n) for a in fibres])
        interleave(
            BOND_ROW, [np.stack([a.bonds.ks, a.bonds.kb, alpha, npi]) for a, (alpha, npi) in zip(fibres, angles)]
        )
        lane = np.empty((lanes, N_LANE))
        for b, a in enumerate(fibres):
            c = a.consts
            lane[b, T_SETTLED], lane[b, STOP_ANGLE], lane[b, STOP_QUARTERS] = c.t_settled, c.stop_angle, c.stop_quarters
        logs = [a.log for a in fibres]
        slots = max(log.crossing_t.size for log in logs)
        ends = np.zeros((2, 2, lanes))
        ends[0] = np.array([log.orient[:2] for log in logs]).T
        quarters = [int(log.counters[QUARTERS]) for log in logs]
        compass = np.array([[*boundary_direction(q + 1), *boundary_direction(q)] for q in quarters]).T
        status = np.zeros(lanes, dtype=np.int64)
        status[len(singles) :] = STOPPED

        def padded(array):
            return np.concatenate([array, np.full(slots - array.size, np.nan)])

        return ThesisLanes(
            arena,
            singles[0].consts,
            lane,
            ends,
            np.ascontiguousarray(compass),
            np.stack([log.counters for log in logs]),
            np.stack([padded(log.crossing_t) for log in logs]),
            np.stack([padded(log.crossing_defl) for log in logs]),
            np.stack([log.extremes for log in logs]),
            np.stack([log.failure for log in logs]),
            status,
        )

    def advance(self, kernel, args: ThesisLanes, n_steps: int, t_stop: float) -> None:
        kernel(*args, n_steps)


class _OneFibreScheme(Scheme):
    """Schemes whose kernels take one fibre's records (``make_advance``)."""

    frame_rows: tuple[int, ...] = PLANE_FRAME_ROWS

    def history(self, resolved: ResolvedScene) -> np.ndarray | None:
        return None

    def system(self, resolved: ResolvedScene) -> np.ndarray | None:
        return None

    def allocate(self, resolveds: list[ResolvedScene], lanes: int = 1) -> FibreLanes:
        if len(resolveds) != 1 or lanes != 1:
            raise ValueError(f"the {self.name} scheme advances one fibre at a time")
        r = resolveds[0]
        return FibreLanes(
            fibre_arrays(r, self.history(r), self.system(r)),
            np.zeros(1, dtype=np.int64),
            r.plan.adaptive,
            self.frame_rows,
        )

    def advance(self, kernel, lanes: FibreLanes, n_steps: int, t_stop: float) -> None:
        lanes.status[0] = kernel(*lanes.args, n_steps, t_stop)


class ImplicitScheme(_OneFibreScheme):
    """li-euler and li-bdf2: one block-tridiagonal saddle-point solve a step, fixed or adaptive steps;
    planar fibres at fixed steps batch into blocks of ``LANE_BLOCK`` (one solve for all)."""

    name = "implicit"
    space3d = False
    block_min = LANE_BLOCK - 1
    """A block solves all its lanes whoever still runs. With the banded solve a block of 8 took
    0.85 of the lone runs' time at N = 20 and 0.91 at N = 60 (of 6, 1.10 and 1.18); with the
    block-tridiagonal solve, whose lone runs take 0.51 to 0.59 of the banded ones', it takes
    0.83 to 0.90 of them (``benchmarks/bench_implicit.py``): a fibre in a block steps in 0.53 to
    0.64 of the time it did in a banded block."""

    def batch_key(self, resolved: ResolvedScene) -> tuple | None:
        """What must agree within a batch: the kernel, N, dt and the frames; the fibre, fluid,
        start and stop may differ. Adaptive steps (each fibre its own h), 3-D chains and
        hydrodynamic interaction (a dense solve) run alone."""
        plan = resolved.plan
        if self.space3d or plan.adaptive or plan.switches.hydrodynamic_interaction:
            return None
        record = resolved.scene.record
        return (self.kernel_key(resolved), resolved.elements, resolved.dt, record and record.every)

    def kernel_key(self, resolved: ResolvedScene, batched: bool = False) -> tuple:
        plan = resolved.plan
        linear, oscillating = _flow_switches(plan)
        return (self.name, plan.scheme == "li-bdf2", plan.switches, linear or self.space3d, oscillating, batched)

    def make(self, key: tuple):
        _, bdf2, switches, linear, oscillating, batched = key
        if batched:
            return make_implicit_lanes_advance(bdf2, switches, linear, oscillating)
        if self.space3d:
            step = make_implicit_step_3d(bdf2, switches, oscillating)
        else:
            step = make_implicit_step(bdf2, switches, linear, oscillating)
        return make_advance(step, self.space3d, switches.adaptive, bdf2)

    def describe(self, key: tuple) -> str:
        _, bdf2, switches, linear, oscillating, batched = key
        return (
            f"{'li-bdf2' if bdf2 else 'li-euler'}{' in 3-D' if self.space3d else ''}"
            f"{', adaptive' if switches.adaptive else ''}{', cylinder elements' if switches.elongated else ''}"
            f"{f', a block of {LANE_BLOCK} fibres' if batched else ''}, "
            f"{_flow_text(linear, oscillating)}; {_switches_text(switches)}"
        )

    def allocate(self, resolveds: list[ResolvedScene], lanes: int = 1) -> FibreLanes | ImplicitLanes:  # type: ignore[override]
        """One fibre (``FibreLanes``), or fibres of one batch key in ``lanes`` lanes: those
        beyond the fibres carry a copy of the first, marked STOPPED, stepped as the identity."""
        if lanes == 1:
            return super().allocate(resolveds)
        singles = [fibre_arrays(r, self.history(r), np.zeros(0)) for r in resolveds]
        fibres = singles + [singles[0]] * (lanes - len(singles))
        slots = max(a.log.crossing_t.size for a in fibres)

        def padded(array):
            return np.concatenate([array, np.full(slots - array.size, np.nan)])

        logs = [
            a.log._replace(crossing_t=padded(a.log.crossing_t), crossing_defl=padded(a.log.crossing_defl))
            for a in fibres
        ]
        status = np.zeros(lanes, dtype=np.int64)
        status[len(singles) :] = STOPPED
        stacked = FibreArrays(
            stacked_records([a.motion for a in fibres], {}),
            stacked_records([a.bonds for a in fibres], {}),
            stacked_records([a.scratch for a in fibres], {"system": np.zeros(self.system(resolveds[0]).size * lanes)}),
            tuple(a.consts for a in fibres),  # type: ignore[arg-type]
            stacked_records(logs, {}),
        )
        return ImplicitLanes(stacked, status)

    def advance(self, kernel, lanes: FibreLanes | ImplicitLanes, n_steps: int, t_stop: float) -> None:  # type: ignore[override]
        if isinstance(lanes, ImplicitLanes):
            kernel(*lanes.fibres, lanes.status, n_steps)
        else:
            super().advance(kernel, lanes, n_steps, t_stop)

    def history(self, resolved: ResolvedScene) -> np.ndarray:
        return np.zeros((N_SPACE if self.space3d else N_STATE, resolved.elements))

    def system(self, resolved: ResolvedScene) -> np.ndarray:
        """The band, its right-hand side and what the switched effects need besides
        (``system_size``, ``system_size_3d``)."""
        size = system_size_3d if self.space3d else system_size
        switches = resolved.plan.switches
        return np.zeros(
            size(resolved.elements, switches.inextensible, switches.hydrodynamic_interaction, switches.stresslets)
        )


class Implicit3DScheme(ImplicitScheme):
    """li-euler and li-bdf2 in 3-D."""

    name = "implicit-3d"
    space3d = True
    frame_rows = SPACE_FRAME_ROWS
    interleave = 1
    """The banded solve's rows (20 to 30 entries in 3-D) ran one vector iteration of 16 and a
    scalar rest; li-bdf2 at N = 40, 735 -> 673 ns per element-step (``bench_space.py``). The
    block solve that replaced it is a kernel of its own; with it, interleaved runs with and
    without this setting differed by less than the VM's drift."""


class RigidScheme(_OneFibreScheme):
    """The rigid limit: RK4 on the 6-number body state in ``history``."""

    name = "rigid"

    def kernel_key(self, resolved: ResolvedScene, batched: bool = False) -> tuple:
        return (self.name, resolved.plan.switches, *_flow_switches(resolved.plan))

    def make(self, key: tuple):
        return make_advance(make_rigid_step(*key[1:]), False)

    def describe(self, key: tuple) -> str:
        _, switches, linear, oscillating = key
        return (
            f"rigid body (RK4), {'with' if switches.inertia else 'without'} inertia, {_flow_text(linear, oscillating)}"
        )

    def history(self, resolved: ResolvedScene) -> np.ndarray:
        """The body state (x_c, y_c, phi, u_c, v_c, phi') of the straight start, and its angle."""
        state, _, _ = initial_state(resolved)
        history = np.zeros((2, max(resolved.elements, N_BODY)))
        phi0 = math.radians(resolved.scene.start.tilt)
        history[0, :3] = state[X].mean(), state[Y].mean(), phi0
        history[1, 0] = phi0
        return history


class Thesis3DScheme(_OneFibreScheme):
    """The thesis's explicit scheme in 3-D, one fibre at a time."""

    name = "thesis-3d"
    frame_rows = SPACE_FRAME_ROWS
    interleave = 1
    """At N = 20 and 40, 2.5 ns per element-step less than LLVM's four vectors (about 10 %;
    the same at N = 80; ``bench_space.py``)."""

    def kernel_key(self, resolved: ResolvedScene, batched: bool = False) -> tuple:
        plan = resolved.plan
        return (self.name, plan.switches, *_flow_switches(plan))

    def make(self, key: tuple):
        return make_advance(make_thesis3d_step(*key[1:]), True, fused=True)

    def system(self, resolved: ResolvedScene) -> np.ndarray:
        """Scratch for the no-slip solve (``thesis3d.solve_contacts``), by row."""
        return np.zeros(reduced_size(resolved.elements)).reshape(N_REDUCED, -1)

    def describe(self, key: tuple) -> str:
        _, switches, linear, oscillating = key
        return f"thesis scheme in 3-D, one fibre, {_flow_text(linear, oscillating)}; {_switches_text(switches)}"


class Rigid3DScheme(_OneFibreScheme):
    """The rigid limit in 3-D: RK4 on the 12-number body state in ``history``."""

    name = "rigid-3d"
    frame_rows = SPACE_FRAME_ROWS

    def kernel_key(self, resolved: ResolvedScene, batched: bool = False) -> tuple:
        return (self.name, resolved.plan.switches, _flow_switches(resolved.plan)[1])

    def make(self, key: tuple):
        return make_advance(make_rigid3d_step(*key[1:]), True)

    def describe(self, key: tuple) -> str:
        _, switches, oscillating = key
        return (
            f"rigid body in 3-D (RK4), {'with' if switches.inertia else 'without'} inertia, "
            f"{_flow_text(True, oscillating)}"
        )

    def history(self, resolved: ResolvedScene) -> np.ndarray:
        """The body state of the straight start: centre and axis, at rest."""
        state, _, _ = initial_state(resolved)
        history = np.zeros((1, max(resolved.elements, N_BODY_3D)))
        history[0, :3] = state[[PX, PY, PZ]].mean(axis=1)
        history[0, 3:6] = resolved.scene.start.axis
        return history


SCHEMES: dict[str, Scheme] = {
    s.name: s
    for s in (ThesisScheme(), ImplicitScheme(), RigidScheme(), Thesis3DScheme(), Implicit3DScheme(), Rigid3DScheme())
}
"""The schemes by the plan's ``stepper``."""


def scheme_of(resolved: ResolvedScene) -> Scheme:
    """The scheme that advances the scene."""
    return SCHEMES[resolved.plan.stepper]
