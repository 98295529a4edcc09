"""The schemes: how each kind of kernel is keyed, compiled, fed and read.

A scheme owns its kernel key (what makes two compiled kernels differ), its compilation
(the vector width included), its arguments, its advance and the reading of each fibre's
outcome; ``fibrerun.simulation.driver`` is one loop over any of them, and the campaign's
kernel warm-up asks the schemes for their keys. Which scheme runs a scene is the plan's
``stepper`` (``fibrerun.scenes.resolve.Plan``):

- ``thesis``: the explicit scheme (``fibrerun.kernels.thesis``), for one fibre or a block of
  ``LANE_BLOCK`` fibres of one N in lockstep;
- ``implicit``: li-euler and li-bdf2 (``fibrerun.kernels.implicit``), fixed or adaptive steps;
- ``rigid``: the chain's rigid limit, RK4 on the body state (``fibrerun.kernels.rigid``);
- ``thesis-3d``, ``implicit-3d`` and ``rigid-3d``: the same in three dimensions
  (``fibrerun.kernels.thesis3d``, ``implicit3d``, ``rigid3d``), one fibre at a time.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from fibrerun._jit import HOT_LOOP_VECTOR_WIDTH, hot_loop_vectorisation
from fibrerun.kernels.guard import SHORTENING_MAX, STRAIN_MAX, STRAIN_MIN, extremes_size
from fibrerun.kernels.implicit import (
    make_implicit_advance,
    make_implicit_lanes_advance,
    system_size,
)
from fibrerun.kernels.implicit3d import system_size_3d
from fibrerun.kernels.layout import (
    BOND_ROW,
    COEF_ROW,
    DT_CROT,
    DT_CTR,
    INV_CROT,
    INV_CTR,
    KG,
    LANE_BLOCK,
    LINE,
    N_BODY,
    N_BODY_3D,
    N_COEF,
    N_COUNTERS,
    N_FAILURE,
    N_LANE,
    N_ROWS,
    N_SPACE,
    N_STATE,
    N_WORK,
    N_WORK_3D,
    ORIENT_T,
    PX,
    PY,
    PZ,
    QUARTERS,
    QW,
    QX,
    QY,
    QZ,
    STATE_ROW,
    STEPS,
    STOP_ANGLE,
    STOP_QUARTERS,
    T_SETTLED,
    THETA,
    X,
    Y,
    line_padded,
)
from fibrerun.kernels.orientation import boundary_direction
from fibrerun.kernels.rigid import make_rigid_advance
from fibrerun.kernels.rigid3d import make_rigid3d_advance
from fibrerun.kernels.stepping import STOPPED, StepConstants
from fibrerun.kernels.thesis import make_thesis_advance
from fibrerun.kernels.thesis3d import make_thesis3d_advance, reduced_size
from fibrerun.physics.flows import FLOW_KINDS, LINEAR, OSCILLATING, SHEAR
from fibrerun.scenes.resolve import ResolvedScene
from fibrerun.simulation.batching import BLOCK_MIN
from fibrerun.simulation.summary import KernelOutcome


class FibreArrays(NamedTuple):
    """One fibre's kernel arguments but the step counts, in the order of the implicit and
    rigid kernels (``make_implicit_advance``); the thesis scheme interleaves them into lanes."""

    state: np.ndarray
    history: np.ndarray
    ks: np.ndarray
    kb: np.ndarray
    alpha: np.ndarray
    npi: np.ndarray
    work: np.ndarray
    system: np.ndarray
    consts: StepConstants
    orient: np.ndarray
    counters: np.ndarray
    crossing_t: np.ndarray
    crossing_defl: np.ndarray
    extremes: np.ndarray
    failure: np.ndarray


def crossing_slots(resolved: ResolvedScene) -> int:
    """How many quarter-turn crossing times to keep (at least up to 360 degrees)."""
    stop = resolved.scene.stop
    by_angle = math.ceil(stop.angle_deg / 90.0) if stop.angle_deg else 0
    by_time = math.ceil(resolved.t_end / math.pi) + 4  # a quarter turn takes more than pi
    return max(4, by_angle if stop.t_end is None else max(by_angle, by_time))


def fibre_arrays(
    resolved: ResolvedScene, history: np.ndarray | None = None, system: np.ndarray | None = None
) -> FibreArrays:
    """Freshly allocated arguments for one run from the scene's start, with the scheme's
    own ``history`` and ``system`` (placeholders where it has none)."""
    n = resolved.elements
    state, alpha, npi = resolved.initial_state()
    state = _aligned(state)
    ks, kb = resolved.bond_constants()
    width = line_padded(max(n + 1, N_BODY_3D + 1))  # each work row starts on a cache line
    orient = np.array([state[X, -1] - state[X, 0], state[Y, -1] - state[Y, 0], 0.0, resolved.dt, resolved.dt])
    counters = np.zeros(N_COUNTERS, dtype=np.int64)
    counters[QUARTERS] = math.floor(resolved.scene.start.tilt / 90.0)
    crossing_t = np.full(crossing_slots(resolved), np.nan)
    extremes = np.zeros(extremes_size(n))
    extremes[STRAIN_MIN], extremes[STRAIN_MAX], extremes[SHORTENING_MAX] = math.inf, -math.inf, -math.inf
    return FibreArrays(
        state,
        np.zeros((1, 1)) if history is None else history,
        ks,
        kb,
        alpha,
        npi,
        _aligned_zeros(max(N_WORK, N_WORK_3D) * width).reshape(-1, width),
        np.zeros(1) if system is None else _aligned(system),
        resolved.step_constants(),
        orient,
        counters,
        crossing_t,
        np.full_like(crossing_t, np.nan),
        extremes,
        np.zeros(N_FAILURE),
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


def _effects_text(effects) -> str:
    return ", ".join(name for name, on in zip(effects._fields, effects) if on)


class ThesisLanes(NamedTuple):
    """The thesis kernel's arguments but ``n_steps`` (see ``make_thesis_advance``): B fibres
    lane-minor in the arena, per-fibre rows first axis B."""

    arena: np.ndarray
    consts: StepConstants
    lane: np.ndarray
    ends: np.ndarray
    compass: np.ndarray
    counters: np.ndarray
    crossing_t: np.ndarray
    crossing_defl: np.ndarray
    extremes: np.ndarray
    failure: np.ndarray
    status: np.ndarray

    @property
    def lanes(self) -> int:
        return self.status.size

    @property
    def rows(self) -> np.ndarray:
        """The arena as its rows (N_ROWS, (N + 1) B), a view."""
        return self.arena.reshape(N_ROWS, -1)

    @property
    def state(self) -> np.ndarray:
        """The state rows (N_STATE, N B), a view into the arena."""
        rows = self.rows
        return rows[STATE_ROW : STATE_ROW + N_STATE, : rows.shape[1] - self.lanes]

    def fibre(self, array: np.ndarray, b: int) -> np.ndarray:
        """Fibre b's part of a lane-minor array (rows kept), as a contiguous copy."""
        return np.ascontiguousarray(array.reshape(*array.shape[:-1], -1, self.lanes)[..., b])

    def steps(self, b: int) -> int:
        return int(self.counters[b, STEPS])

    def quarters(self, b: int) -> int:
        return int(self.counters[b, QUARTERS])

    def time(self, b: int) -> float:
        return self.steps(b) * self.consts.dt

    def positions(self, b: int) -> np.ndarray:
        """Fibre b's x, y, theta (3, N)."""
        return self.fibre(self.state[[X, Y, THETA]], b)

    def outcome(self, b: int, resolved: ResolvedScene) -> KernelOutcome:
        return _lane_outcome(self, self.status, b, resolved, self.fibre(self.state, b), self.time(b))

    def alone(self, b: int) -> ThesisLanes:
        """Fibre b's arguments for the one-fibre kernel, a copy that goes on where it is."""
        arena = _aligned_zeros(self.arena.size // self.lanes)
        arena[:] = self.fibre(self.rows, b).ravel()
        one = slice(b, b + 1)
        return ThesisLanes(
            arena,
            self.consts,
            self.lane[one].copy(),
            self.ends[..., one].copy(),
            self.compass[:, one].copy(),
            self.counters[one].copy(),
            self.crossing_t[one].copy(),
            self.crossing_defl[one].copy(),
            self.extremes[one].copy(),
            self.failure[one].copy(),
            self.status[one].copy(),
        )


def _lane_outcome(rows, status: np.ndarray, b: int, resolved: ResolvedScene, state, t: float) -> KernelOutcome:
    """Fibre b's outcome from a batch's per-fibre ``rows`` (``counters``, ``crossing_t``, ...,
    first axis B), its ``state`` (6, N) as the batch keeps it, and the time it reached."""
    slots = crossing_slots(resolved)
    return KernelOutcome(
        int(status[b]),
        state,
        rows.counters[b],
        rows.crossing_t[b, :slots],
        rows.crossing_defl[b, :slots],
        rows.extremes[b],
        rows.failure[b],
        t,
    )


def _aligned_zeros(count: int) -> np.ndarray:
    """``count`` zeroed float64 that start on a 64-byte cache line. With B a multiple of 8,
    every row and every lane-shifted view then starts on one too, so no vector load of a
    block straddles two lines (malloc aligns to 16 bytes only, which made the batch's speed
    differ from one process to the next by up to 25 %)."""
    buffer = np.zeros(count + LINE)
    start = (-buffer.ctypes.data % (8 * LINE)) // 8
    return buffer[start : start + count]


def _aligned(array: np.ndarray) -> np.ndarray:
    """A copy of ``array`` that starts on a 64-byte cache line (``_aligned_zeros``): a
    one-fibre kernel's rows then sit alike from one run to the next (the 3-D thesis step's
    speed varied by up to 5 % with where malloc put them; aligned, it runs at the fast end)."""
    aligned = _aligned_zeros(array.size).reshape(array.shape)
    aligned[...] = array
    return aligned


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
            resolved.plan.effects,
            resolved.plan.solver,
            float(resolved.constants.pi),
            scene.guard.max_abs_strain,
            scene.record.every if scene.record else None,
        )

    def kernel_key(self, resolved: ResolvedScene, batched: bool = False) -> tuple:
        plan = resolved.plan
        return (
            self.name,
            plan.effects,
            *_flow_switches(plan),
            plan.solver == "listing",
            resolved.elements if batched else 0,
        )

    def make(self, key: tuple):
        return make_thesis_advance(*key[1:])

    def describe(self, key: tuple) -> str:
        _, effects, linear, oscillating, listing, elements = key
        return (
            f"thesis scheme, {f'a block of {LANE_BLOCK} fibres of N = {elements}' if elements else 'one fibre'}, "
            f"{'printed' if listing else 'exact'} tridiagonal solve, {_flow_text(linear, oscillating)}; "
            f"{_effects_text(effects)}"
        )

    def vectorisation(self, key: tuple) -> tuple[int, int | None, int | None]:
        """One fibre: the common width. A block: one vector across its ``LANE_BLOCK`` fibres
        (batch at N = 60: 4.8 -> 4.1 ns per element-step against 4 doubles), loops kept as
        loops, except with the angular correction, whose bond loop calls ``atan`` lane by lane
        and runs faster at the common width (10.4 against 12.7)."""
        effects, block = key[1], key[-1] > 0
        if not block:
            return HOT_LOOP_VECTOR_WIDTH, None, None
        return (HOT_LOOP_VECTOR_WIDTH if effects.angular_correction else LANE_BLOCK), LANE_BLOCK - 1, None

    def allocate(self, resolveds: list[ResolvedScene], lanes: int = 1) -> ThesisLanes:
        """Fibres of one batch key from their starts, in ``lanes`` lanes: those beyond the
        fibres carry a copy of the first fibre, marked STOPPED, so that the kernel steps them
        but ignores them."""
        singles = [fibre_arrays(r) for r in resolveds]
        fibres = singles + [singles[0]] * (lanes - len(singles))
        n = resolveds[0].elements
        arena = _aligned_zeros(N_ROWS * (n + 1) * lanes)
        rows = arena.reshape(N_ROWS, -1)

        def interleave(first_row: int, rows_of_fibre: list[np.ndarray]) -> None:
            count, length = rows_of_fibre[0].shape
            rows[first_row : first_row + count, : length * lanes] = np.stack(rows_of_fibre, axis=-1).reshape(count, -1)

        interleave(STATE_ROW, [a.state for a in fibres])
        interleave(COEF_ROW, [_coefficients(a.consts, n) for a in fibres])
        interleave(BOND_ROW, [np.stack([a.ks, a.kb, a.alpha, a.npi]) for a in fibres])
        lane = np.empty((lanes, N_LANE))
        for b, a in enumerate(fibres):
            c = a.consts
            lane[b, T_SETTLED], lane[b, STOP_ANGLE], lane[b, STOP_QUARTERS] = c.t_settled, c.stop_angle, c.stop_quarters
        slots = max(a.crossing_t.size for a in fibres)
        ends = np.zeros((2, 2, lanes))
        ends[0] = np.array([a.orient[:2] for a in fibres]).T
        quarters = [int(a.counters[QUARTERS]) for a in fibres]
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
            np.stack([a.counters for a in fibres]),
            np.stack([padded(a.crossing_t) for a in fibres]),
            np.stack([padded(a.crossing_defl) for a in fibres]),
            np.stack([a.extremes for a in fibres]),
            np.stack([a.failure for a in fibres]),
            status,
        )

    def advance(self, kernel, args: ThesisLanes, n_steps: int, t_stop: float) -> None:
        kernel(*args, n_steps)


PLANE_FRAME_ROWS = (X, Y, THETA)
SPACE_FRAME_ROWS = (PX, PY, PZ, QW, QX, QY, QZ)
"""The state rows a frame keeps: x, y, theta in the plane; centres and quaternions in 3-D
(``fibrerun.simulation.results.Trajectory``)."""


class FibreLanes(NamedTuple):
    """One fibre of an implicit or rigid scheme: its arguments, and its status (one lane)."""

    args: FibreArrays
    status: np.ndarray
    adaptive: bool
    frame_rows: tuple[int, ...] = PLANE_FRAME_ROWS

    @property
    def state(self) -> np.ndarray:
        return self.args.state

    def steps(self, b: int = 0) -> int:
        return int(self.args.counters[STEPS])

    def quarters(self, b: int = 0) -> int:
        return int(self.args.counters[QUARTERS])

    def time(self, b: int = 0) -> float:
        return float(self.args.orient[ORIENT_T]) if self.adaptive else self.steps() * self.args.consts.dt

    def positions(self, b: int = 0) -> np.ndarray:
        return self.args.state[list(self.frame_rows)].copy()

    def outcome(self, b: int, resolved: ResolvedScene) -> KernelOutcome:
        a = self.args
        return KernelOutcome(
            int(self.status[0]), a.state, a.counters, a.crossing_t, a.crossing_defl, a.extremes, a.failure, self.time()
        )


class ImplicitLanes(NamedTuple):
    """The batched implicit kernel's arguments but ``n_steps`` (``make_implicit_lanes_advance``):
    B fibres' ``FibreArrays`` with each array stacked on a first axis, the constants a tuple
    of B and the system one lane-minor band; then the statuses."""

    fibres: FibreArrays
    status: np.ndarray

    def steps(self, b: int) -> int:
        return int(self.fibres.counters[b, STEPS])

    def quarters(self, b: int) -> int:
        return int(self.fibres.counters[b, QUARTERS])

    @property
    def consts(self) -> tuple[StepConstants, ...]:
        """The fibres' constants (the stacked ``FibreArrays.consts``)."""
        return self.fibres.consts  # type: ignore[return-value]

    def time(self, b: int) -> float:
        return self.steps(b) * self.consts[b].dt

    def positions(self, b: int) -> np.ndarray:
        return self.fibres.state[b, list(PLANE_FRAME_ROWS)].copy()

    def outcome(self, b: int, resolved: ResolvedScene) -> KernelOutcome:
        return _lane_outcome(self.fibres, self.status, b, resolved, self.fibres.state[b], self.time(b))

    def alone(self, b: int) -> FibreLanes:
        """Fibre b's arguments for the one-fibre kernel, a copy that goes on where it is."""
        own = {"consts": self.consts[b], "system": np.zeros(self.fibres.system.size // self.status.size)}
        columns: list[Any] = list(self.fibres)
        one = FibreArrays._make(
            own[name] if name in own else column[b].copy() for name, column in zip(FibreArrays._fields, columns)
        )
        return FibreLanes(one, self.status[b : b + 1].copy(), False)


class _OneFibreScheme(Scheme):
    """Schemes whose kernels take one fibre's ``FibreArrays``."""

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
    """li-euler and li-bdf2: one banded saddle-point solve a step, fixed or adaptive steps;
    planar fibres at fixed steps batch into blocks of ``LANE_BLOCK`` (one solve for all)."""

    name = "implicit"
    space3d = False
    block_min = LANE_BLOCK - 1
    """A block solves all its lanes whoever still runs: against lone runs, a block of 8 takes
    0.85 of the time a fibre at N = 20 and 0.91 at N = 60, of 6 already 1.10 and 1.18
    (``benchmarks/bench_regimes.py``)."""

    def batch_key(self, resolved: ResolvedScene) -> tuple | None:
        """What must agree within a batch: the kernel, N, dt and the frames; the fibre, fluid,
        start and stop may differ. Adaptive steps (each fibre its own h), 3-D chains and
        hydrodynamic interaction (a dense solve) run alone."""
        plan = resolved.plan
        if self.space3d or plan.adaptive or plan.effects.hydrodynamic_interaction:
            return None
        record = resolved.scene.record
        return (self.kernel_key(resolved), resolved.elements, resolved.dt, record and record.every)

    def kernel_key(self, resolved: ResolvedScene, batched: bool = False) -> tuple:
        plan = resolved.plan
        linear, oscillating = _flow_switches(plan)
        return (
            self.name,
            plan.scheme == "li-bdf2",
            plan.effects,
            linear or self.space3d,
            oscillating,
            plan.adaptive,
            plan.elongated,
            batched,
        )

    def make(self, key: tuple):
        _, bdf2, effects, linear, oscillating, adaptive, elongated, batched = key
        if batched:
            return make_implicit_lanes_advance(bdf2, effects, linear, oscillating, elongated)
        return make_implicit_advance(bdf2, effects, linear, oscillating, adaptive, self.space3d, elongated)

    def describe(self, key: tuple) -> str:
        _, bdf2, effects, linear, oscillating, adaptive, elongated, batched = key
        return (
            f"{'li-bdf2' if bdf2 else 'li-euler'}{' in 3-D' if self.space3d else ''}{', adaptive' if adaptive else ''}"
            f"{', cylinder elements' if elongated else ''}{f', a block of {LANE_BLOCK} fibres' if batched else ''}, "
            f"{_flow_text(linear, oscillating)}; {_effects_text(effects)}"
        )

    def allocate(self, resolveds: list[ResolvedScene], lanes: int = 1) -> FibreLanes | ImplicitLanes:  # type: ignore[override]
        """One fibre (``FibreLanes``), or fibres of one batch key in ``lanes`` lanes: those
        beyond the fibres carry a copy of the first, marked STOPPED, stepped as the identity."""
        if lanes == 1:
            return super().allocate(resolveds)
        singles = [fibre_arrays(r, self.history(r), np.zeros(0)) for r in resolveds]
        fibres = singles + [singles[0]] * (lanes - len(singles))
        slots = max(a.crossing_t.size for a in fibres)

        def stacked(name: str, column: tuple) -> Any:
            if name == "consts":
                return column
            if name == "system":
                return np.zeros(self.system(resolveds[0]).size * lanes)
            if name in ("crossing_t", "crossing_defl"):
                column = tuple(np.concatenate([a, np.full(slots - a.size, np.nan)]) for a in column)
            return np.stack(column)

        status = np.zeros(lanes, dtype=np.int64)
        status[len(singles) :] = STOPPED
        columns = zip(FibreArrays._fields, zip(*fibres))
        return ImplicitLanes(FibreArrays._make(stacked(name, column) for name, column in columns), status)

    def advance(self, kernel, lanes: FibreLanes | ImplicitLanes, n_steps: int, t_stop: float) -> None:  # type: ignore[override]
        if isinstance(lanes, ImplicitLanes):
            kernel(*lanes.fibres, lanes.status, n_steps)
        else:
            super().advance(kernel, lanes, n_steps, t_stop)

    def history(self, resolved: ResolvedScene) -> np.ndarray:
        return np.zeros((N_SPACE if self.space3d else N_STATE, resolved.elements))

    def system(self, resolved: ResolvedScene) -> np.ndarray:
        size = system_size_3d if self.space3d else system_size
        effects = resolved.plan.effects
        return np.zeros(size(resolved.elements, effects.inextensible, effects.hydrodynamic_interaction))


class Implicit3DScheme(ImplicitScheme):
    """li-euler and li-bdf2 in 3-D."""

    name = "implicit-3d"
    space3d = True
    frame_rows = SPACE_FRAME_ROWS
    interleave = 1
    """The banded solve's rows (20 to 30 entries in 3-D) ran one vector iteration of 16 and a
    scalar rest; li-bdf2 at N = 40, 735 -> 673 ns per element-step (``bench_space.py``)."""


class RigidScheme(_OneFibreScheme):
    """The rigid limit: RK4 on the 6-number body state in ``history``."""

    name = "rigid"

    def kernel_key(self, resolved: ResolvedScene, batched: bool = False) -> tuple:
        return (self.name, resolved.plan.effects.inertia, *_flow_switches(resolved.plan))

    def make(self, key: tuple):
        return make_rigid_advance(*key[1:])

    def describe(self, key: tuple) -> str:
        _, inertia, linear, oscillating = key
        return f"rigid body (RK4), {'with' if inertia else 'without'} inertia, {_flow_text(linear, oscillating)}"

    def history(self, resolved: ResolvedScene) -> np.ndarray:
        """The body state (x_c, y_c, phi, u_c, v_c, phi') of the straight start, and its angle."""
        state, _, _ = resolved.initial_state()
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
        return (self.name, plan.effects, *_flow_switches(plan))

    def make(self, key: tuple):
        return make_thesis3d_advance(*key[1:])

    def system(self, resolved: ResolvedScene) -> np.ndarray:
        """Scratch for the no-slip solve (``thesis3d.solve_contacts``)."""
        return np.zeros(reduced_size(resolved.elements))

    def describe(self, key: tuple) -> str:
        _, effects, linear, oscillating = key
        return f"thesis scheme in 3-D, one fibre, {_flow_text(linear, oscillating)}; {_effects_text(effects)}"


class Rigid3DScheme(_OneFibreScheme):
    """The rigid limit in 3-D: RK4 on the 12-number body state in ``history``."""

    name = "rigid-3d"
    frame_rows = SPACE_FRAME_ROWS

    def kernel_key(self, resolved: ResolvedScene, batched: bool = False) -> tuple:
        return (self.name, resolved.plan.effects.inertia, _flow_switches(resolved.plan)[1])

    def make(self, key: tuple):
        return make_rigid3d_advance(*key[1:])

    def describe(self, key: tuple) -> str:
        _, inertia, oscillating = key
        return f"rigid body in 3-D (RK4), {'with' if inertia else 'without'} inertia, {_flow_text(True, oscillating)}"

    def history(self, resolved: ResolvedScene) -> np.ndarray:
        """The body state of the straight start: centre and axis, at rest."""
        state, _, _ = resolved.initial_state()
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
