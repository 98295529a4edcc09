"""Run one scene: drive the compiled kernel in chunks, record frames, build the summary.

The kernel does the stepping, the step-resolved crossings and the stability guard; this
module owns allocation, timing, recording and the conversion to observables.
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import pandas as pd
import pyarrow as pa

from fibrerun import __version__
from fibrerun._jit import HOT_LOOP_VECTOR_WIDTH, hot_loop_vectorisation
from fibrerun.kernels.guard import (
    BOND_STRAIN,
    DEFLECTION_MAX,
    N_EXTREMES,
    PROFILE_MAX,
    RELATIVE_SPEED_MAX,
    STRAIN_MAX,
    STRAIN_MIN,
    TIP_EDGE_SLIP_X_MAX,
)
from fibrerun.kernels.implicit import SINGULAR, make_implicit_advance, system_size
from fibrerun.kernels.orientation import boundary_direction
from fibrerun.kernels.rigid import make_rigid_advance
from fibrerun.kernels.stepping import DIVERGED, RUNNING, STOPPED, StepConstants
from fibrerun.kernels.thesis import (
    BOND_ROW,
    COEF_ROW,
    DT_CROT,
    DT_CTR,
    INV_CROT,
    INV_CTR,
    KG,
    LANE_BLOCK,
    N_COEF,
    N_LANE,
    N_ROWS,
    N_STATE,
    N_WORK,
    STATE_ROW,
    STOP_ANGLE,
    STOP_QUARTERS,
    T_SETTLED,
    THETA,
    X,
    Y,
    make_thesis_advance,
)
from fibrerun.stability import StabilityWarning
from fibrerun.observables.orientation import crossing_summary
from fibrerun.observables.translation import centroid_lag
from fibrerun.scenes.resolve import ResolvedScene

CHUNK_T = 1.0
"""t* advanced per kernel call when no frames are recorded (keeps Ctrl-C responsive)."""

MAX_LANES = 16
"""Most fibres of one lane key that ``run_scenes`` takes at a time (a campaign task's batch):
two blocks of ``LANE_BLOCK``."""

BLOCK_MIN = 3
"""Fewest fibres worth a block. The block kernel steps all ``LANE_BLOCK`` lanes, so a block
of k fibres costs 8/k of a full one per fibre: against k lone runs, a block of 3 takes 0.8
of the time at N = 10 and 1.3 at N = 60 (a block of 4: 0.6 and 1.0)."""


class NumericalInstability(RuntimeError):
    """A run left its stability bounds: bond strain too large, or a non-finite state."""

    def __init__(self, t: float, step: int, bond: int, quantity: str, value: float):
        self.t, self.step, self.bond, self.quantity, self.value = t, step, bond, quantity, value
        super().__init__(f"{quantity} = {value:.6g} at bond {bond}, t* = {t:.6g} (step {step})")


@dataclass
class Trajectory:
    """Recorded frames: times t (F,) and x, y, theta (F, N), lengths in a_o, t* = tG."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray

    def to_frame(self) -> pd.DataFrame:
        """Long table with columns t, element (1-based), x, y, theta."""
        frames, n = self.x.shape
        return pd.DataFrame(
            {
                "t": np.repeat(self.t, n),
                "element": np.tile(np.arange(1, n + 1, dtype=np.int32), frames),
                "x": self.x.ravel(),
                "y": self.y.ravel(),
                "theta": self.theta.ravel(),
            }
        )

    SCHEMA = pa.schema(
        [
            pa.field("t", pa.float64(), metadata={"unit": "t* = t G"}),
            pa.field("element", pa.int32(), metadata={"unit": "1 .. N from element 1"}),
            pa.field("x", pa.float64(), metadata={"unit": "a_o"}),
            pa.field("y", pa.float64(), metadata={"unit": "a_o"}),
            pa.field("theta", pa.float64(), metadata={"unit": "rad, counter-clockwise"}),
        ]
    )

    def to_table(self, metadata: dict[str, str] | None = None) -> pa.Table:
        """The long table as Arrow, units in the field metadata."""
        table = pa.Table.from_pandas(self.to_frame(), schema=self.SCHEMA, preserve_index=False)
        return table.replace_schema_metadata({k: str(v) for k, v in (metadata or {}).items()})

    @classmethod
    def from_frame(cls, df: pd.DataFrame) -> Trajectory:
        n = int(df["element"].max())
        t = df["t"].to_numpy()[::n]
        shape = (t.size, n)
        return cls(t, *(df[c].to_numpy().reshape(shape) for c in ("x", "y", "theta")))


@dataclass
class RunResult:
    """What one run produced: the summary (observables and run facts) and the frames."""

    resolved: ResolvedScene
    summary: dict[str, Any]
    trajectory: Trajectory | None
    final_state: np.ndarray
    instability: NumericalInstability | None = None

    @property
    def status(self) -> str:
        return self.summary["status"]


def uses_lanes(resolved: ResolvedScene) -> bool:
    """True if the scene runs on the thesis scheme's lane kernel (which can batch fibres)."""
    return resolved.scene.integrator.scheme == "thesis" and not resolved.rigid


def lane_key(resolved: ResolvedScene) -> tuple | None:
    """Scenes with equal keys can share one batched thesis-scheme kernel call; None if the
    scene cannot be batched. What may differ within a batch: fibre constants and kinks,
    fluid, start, stop."""
    if not uses_lanes(resolved):
        return None
    scene = resolved.scene
    return (resolved.elements, resolved.dt, resolved.effects, scene.integrator.tridiagonal,
            float(resolved.constants.pi), scene.guard.max_abs_strain, scene.record.every if scene.record else None)


def _thesis_kernel(resolved: ResolvedScene, batched: bool):
    """The thesis scheme's kernel for the scene's effects, compiled (see ``_compiled``): for
    one fibre, or (``batched``) for a block of ``LANE_BLOCK`` fibres of its N, at the vector
    width of ``block_vector_width``."""
    e = resolved.effects
    kernel = make_thesis_advance("drag" in e, "stretching" in e, "bending" in e, "no_slip" in e,
                                 "angular_correction" in e, resolved.scene.integrator.tridiagonal == "listing",
                                 resolved.elements if batched else 0)
    if not batched:
        return _compiled(kernel, lambda: (*_lane_args([resolved], 1), 0))
    return _compiled(kernel, lambda: (*_lane_args([resolved], LANE_BLOCK), 0), block_vector_width(resolved),
                     LANE_BLOCK - 1)


def block_vector_width(resolved: ResolvedScene) -> int:
    """Doubles per vector in a block kernel: one vector across the block's ``LANE_BLOCK``
    fibres (batch at N = 60: 4.8 -> 4.1 ns per element-step against 4 doubles), except with
    the angular correction, whose bond loop calls ``atan`` lane by lane and runs faster at the
    common width (10.4 against 12.7)."""
    return HOT_LOOP_VECTOR_WIDTH if "angular_correction" in resolved.effects else LANE_BLOCK


def _advance_kernel(resolved: ResolvedScene):
    """The compiled kernel for the scene's scheme and effects (the implicit and rigid
    schemes; the thesis scheme runs through ``run_scenes``)."""
    e = resolved.effects
    scheme = resolved.scene.integrator.scheme
    if resolved.rigid:
        kernel = make_rigid_advance("inertia" in e)
    elif scheme == "thesis":
        raise ValueError("the thesis scheme's kernel takes lane arguments: see _thesis_kernel, _lane_args")
    else:
        kernel = make_implicit_advance(scheme == "li-bdf2", "drag" in e, "inertia" in e, "stretching" in e,
                                       "inextensible" in e, "bending" in e, "no_slip" in e, resolved.adaptive)
    return _compiled(kernel, lambda: (*_kernel_args(resolved), 0, 0.0))


def _compiled(kernel, zero_step_args, width: int = HOT_LOOP_VECTOR_WIDTH, max_full_unroll: int | None = None):
    """``kernel`` compiled (or loaded from the disk cache) by a call that takes no step, inside
    ``hot_loop_vectorisation(width, max_full_unroll)`` whichever way the kernel is first
    reached, so that the cache never holds a copy built with LLVM's defaults."""
    if not kernel.signatures:
        with hot_loop_vectorisation(width, max_full_unroll):
            kernel(*zero_step_args())
    return kernel


class KernelArgs(NamedTuple):
    """The arguments of an advance kernel but ``n_steps``, in order (see ``make_thesis_advance``)."""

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


def compile_kernel(resolved: ResolvedScene, batched: bool = False) -> float:
    """Compile (or load from the disk cache) the scene's kernel; returns the seconds taken.

    ``batched`` asks for the thesis scheme's block kernel for the scene's N."""
    tic = time.perf_counter()
    if uses_lanes(resolved):
        _thesis_kernel(resolved, batched)
    else:
        _advance_kernel(resolved)
    return time.perf_counter() - tic


def _crossing_slots(resolved: ResolvedScene) -> int:
    """How many quarter-turn crossing times to keep (at least up to 360 degrees)."""
    stop = resolved.scene.stop
    by_angle = math.ceil(stop.angle_deg / 90.0) if stop.angle_deg else 0
    by_time = math.ceil(resolved.t_end / math.pi) + 4  # a quarter turn takes more than pi
    return max(4, by_angle if stop.t_end is None else max(by_angle, by_time))


def _kernel_args(resolved: ResolvedScene) -> KernelArgs:
    """Freshly allocated kernel arguments for one run from the scene's start."""
    n = resolved.elements
    state, alpha, npi = resolved.initial_state()
    ks, kb = resolved.bond_constants()
    orient = np.array([state[X, -1] - state[X, 0], state[Y, -1] - state[Y, 0], 0.0, resolved.dt])
    # steps, quarter turns, steps of history, rejected steps
    counters = np.array([0, math.floor(resolved.scene.start.tilt_deg / 90.0), 0, 0], dtype=np.int64)
    crossing_t = np.full(_crossing_slots(resolved), np.nan)
    extremes = np.zeros(N_EXTREMES)
    extremes[STRAIN_MIN], extremes[STRAIN_MAX] = math.inf, -math.inf
    implicit = resolved.scene.integrator.scheme != "thesis" and not resolved.rigid
    system = np.zeros(system_size(n, "inextensible" in resolved.effects) if implicit else 1)
    if resolved.rigid:  # the body state (x_c, y_c, phi, u_c, v_c, phi') and the start angle
        history = np.zeros((2, max(n, 6)))
        phi0 = math.radians(resolved.scene.start.tilt_deg)
        history[0, :3] = state[X].mean(), state[Y].mean(), phi0
        history[1, 0] = phi0
    else:
        history = np.zeros((N_STATE, n) if implicit else (1, 1))
    work = np.zeros((N_WORK, max(n + 1, 7)))
    return KernelArgs(state, history, ks, kb, alpha, npi, work, system, resolved.step_constants(),
                      orient, counters, crossing_t, np.full_like(crossing_t, np.nan), extremes, np.zeros(5))


class LaneArgs(NamedTuple):
    """The arguments of the thesis scheme's kernel but ``n_steps`` (see ``make_thesis_advance``):
    B fibres lane-minor in the arena, per-fibre rows first axis B."""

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
        return rows[STATE_ROW:STATE_ROW + N_STATE, :rows.shape[1] - self.lanes]

    def fibre(self, array: np.ndarray, b: int) -> np.ndarray:
        """Fibre b's part of a lane-minor array (rows kept), as a contiguous copy."""
        return np.ascontiguousarray(array.reshape(*array.shape[:-1], -1, self.lanes)[..., b])

    def alone(self, b: int) -> LaneArgs:
        """Fibre b's arguments for the one-fibre kernel, a copy that goes on where it is."""
        arena = _aligned_zeros(self.arena.size // self.lanes)
        arena[:] = self.fibre(self.rows, b).ravel()
        one = slice(b, b + 1)
        return LaneArgs(arena, self.consts, self.lane[one].copy(), self.ends[..., one].copy(),
                        self.compass[:, one].copy(), self.counters[one].copy(), self.crossing_t[one].copy(),
                        self.crossing_defl[one].copy(), self.extremes[one].copy(), self.failure[one].copy(),
                        self.status[one].copy())


def _aligned_zeros(count: int) -> np.ndarray:
    """``count`` zeroed float64 that start on a 64-byte cache line. With B a
    multiple of 8, every row and every lane-shifted view then starts on one too, so no
    vector load of a block straddles two lines (malloc aligns to 16 bytes only, which made
    the batch's speed differ from one process to the next by up to 25 %)."""
    buffer = np.zeros(count + 8)
    start = (-buffer.ctypes.data % 64) // 8
    return buffer[start:start + count]


def _lane_args(resolveds: list[ResolvedScene], lanes: int = 1) -> LaneArgs:
    """Freshly allocated thesis-kernel arguments for fibres of one lane key, from their
    starts, in ``lanes`` lanes: those beyond the fibres carry a copy of the first fibre,
    marked STOPPED, so that the kernel steps them but ignores them."""
    singles = [_kernel_args(r) for r in resolveds]
    fibres = singles + [singles[0]] * (lanes - len(singles))
    n = resolveds[0].elements
    arena = _aligned_zeros(N_ROWS * (n + 1) * lanes)
    rows = arena.reshape(N_ROWS, -1)

    def interleave(first_row: int, rows_of_fibre: list[np.ndarray]) -> None:
        count, length = rows_of_fibre[0].shape
        rows[first_row:first_row + count, :length * lanes] = np.stack(rows_of_fibre, axis=-1).reshape(count, -1)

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
    quarters = [int(a.counters[1]) for a in fibres]
    compass = np.array([[*boundary_direction(q + 1), *boundary_direction(q)] for q in quarters]).T
    status = np.zeros(lanes, dtype=np.int64)
    status[len(singles):] = STOPPED

    def padded(array):
        return np.concatenate([array, np.full(slots - array.size, np.nan)])

    return LaneArgs(
        arena, singles[0].consts, lane, ends, np.ascontiguousarray(compass), np.stack([a.counters for a in fibres]),
        np.stack([padded(a.crossing_t) for a in fibres]), np.stack([padded(a.crossing_defl) for a in fibres]),
        np.stack([a.extremes for a in fibres]), np.stack([a.failure for a in fibres]), status)


def _coefficients(c: StepConstants, n: int) -> np.ndarray:
    """The per-element coefficient rows (``N_COEF``, n) of a fibre of n elements."""
    rows = np.empty((N_COEF, n))
    rows[DT_CTR], rows[DT_CROT], rows[INV_CTR], rows[INV_CROT] = c.dt_ctr, c.dt_crot, c.inv_ctr, c.inv_crot
    rows[KG] = c.kg
    return rows


def _warn_unstable(resolved: ResolvedScene) -> None:
    if resolved.stable_dt is not None and resolved.dt > resolved.stable_dt:
        warnings.warn(f"dt = {resolved.dt:.3g} is above the thesis scheme's stable step, about {resolved.stable_dt:.3g} "
                      f"(fibrerun.stability); expect a divergence", StabilityWarning, stacklevel=3)


def lane_blocks(count: int, max_lanes: int = MAX_LANES) -> list[int]:
    """How ``run_scenes`` splits ``count`` fibres of one lane key: the sizes of consecutive
    blocks, as even as the width (``LANE_BLOCK``, or ``max_lanes`` if smaller) allows; which
    of them run in the block kernel says ``batched_block``."""
    width = max(1, min(max_lanes, LANE_BLOCK))
    size, extra = divmod(count, -(-count // width))
    return [size + (k < extra) for k in range(-(-count // width))]


def batched_block(size: int, max_lanes: int = MAX_LANES) -> bool:
    """Whether a block of ``size`` fibres from ``lane_blocks`` runs in the block kernel."""
    return size >= min(BLOCK_MIN, max_lanes) and size > 1


def run_scenes(resolveds: list[ResolvedScene], max_lanes: int = MAX_LANES) -> list[RunResult]:
    """Simulate several scenes, batching those the thesis scheme can advance together.

    Scenes with the same ``lane_key`` go through the block kernel, ``lane_blocks`` at a time
    (``max_lanes`` 1: each alone); the others run one by one. Each result equals
    ``run_scene`` of its scene, bit for bit; ``wall_s`` is then the fibre's share of its
    block's time, and ``lanes`` says how many fibres shared the block.
    """
    results: list[RunResult | None] = [None] * len(resolveds)
    groups: dict[tuple, list[int]] = {}
    for i, r in enumerate(resolveds):
        key = lane_key(r)
        if key is None:
            results[i] = run_scene(r)
        else:
            groups.setdefault(key, []).append(i)
    for members in groups.values():
        start = 0
        for size in lane_blocks(len(members), max_lanes):
            block = members[start:start + size]
            start += size
            runs = [block] if batched_block(size, max_lanes) else [[i] for i in block]
            for run in runs:
                for i, result in zip(run, _run_lanes([resolveds[i] for i in run])):
                    results[i] = result
    return results


def _run_lanes(resolveds: list[ResolvedScene]) -> list[RunResult]:
    """The thesis scheme for one fibre, or for a block of fibres of one lane key. A fibre that
    ends stays in its lane, stepped but ignored; once fewer than ``BLOCK_MIN`` run on (or than
    the block began with), each goes on alone: the block would cost them 8 lanes a step."""
    for r in resolveds:
        _warn_unstable(r)
    first = resolveds[0]
    batched = len(resolveds) > 1
    compile_s = [compile_kernel(first, batched)] * len(resolveds)
    args = _lane_args(resolveds, LANE_BLOCK if batched else 1)
    frames = [[args.fibre(args.state[[X, Y, THETA]], b)] for b in range(len(resolveds))]
    run = _LaneRun(resolveds, frames, [[0.0] for _ in resolveds], [0.0] * len(resolveds), compile_s,
                   [None] * len(resolveds))
    lanes = list(enumerate(range(len(resolveds))))
    remaining = run.advance(_thesis_kernel(first, batched), args, lanes, min(BLOCK_MIN, len(resolveds)))
    if remaining:
        compile_alone = compile_kernel(first)
        for b, i in remaining:
            run.compile_s[i] += compile_alone
            run.advance(_thesis_kernel(first, False), args.alone(b), [(0, i)], 1)
    return run.results


@dataclass
class _LaneRun:
    """What the fibres of one ``_run_lanes`` call gather, by fibre: frames, wall time, results."""

    resolveds: list[ResolvedScene]
    frames: list[list[np.ndarray]]
    frames_t: list[list[float]]
    wall: list[float]
    compile_s: list[float]
    results: list[RunResult | None]

    def advance(self, kernel, args: LaneArgs, lanes: list[tuple[int, int]], fewest: int) -> list[tuple[int, int]]:
        """Step the fibres (lane in ``args``, fibre) to their ends, recording frames and each
        result as its fibre ends, while at least ``fewest`` run; returns those still running."""
        first = self.resolveds[0]
        record = first.scene.record
        chunk = max(1, round(record.every / first.dt)) if record else max(1, round(CHUNK_T / first.dt))
        while len(lanes) >= fewest and lanes:
            step = int(args.counters[0, 0])
            target = min(min(self.resolveds[i].total_steps for _, i in lanes), (step // chunk + 1) * chunk)
            tic = time.perf_counter()
            kernel(*args, target - step)
            share = (time.perf_counter() - tic) / len(lanes)
            step = int(args.counters[0, 0])
            running_on = []
            for b, i in lanes:
                self.wall[i] += share
                running = args.status[b] == RUNNING
                if record and running and (step % chunk == 0 or step == self.resolveds[i].total_steps):
                    self.frames_t[i].append(step * first.dt)
                    self.frames[i].append(args.fibre(args.state[[X, Y, THETA]], b))
                if running and step < self.resolveds[i].total_steps:
                    running_on.append((b, i))
                    continue
                self.results[i] = _lane_result(self.resolveds[i], args, b, self.frames_t[i], self.frames[i],
                                               self.wall[i], self.compile_s[i], len(self.resolveds))
                if running:  # reached its t_end: ignored from now on
                    args.status[b] = STOPPED
            lanes = running_on
        return lanes


def _lane_result(resolved: ResolvedScene, args: LaneArgs, b: int, frames_t: list[float], frames: list[np.ndarray],
                 wall_s: float, compile_s: float, lanes: int) -> RunResult:
    state = args.fibre(args.state, b)
    slots = _crossing_slots(resolved)
    t_final = int(args.counters[b, 0]) * resolved.dt
    if resolved.scene.record and frames_t[-1] != t_final:
        frames_t.append(t_final)
        frames.append(state[[X, Y, THETA]].copy())
    return _result(resolved, int(args.status[b]), state, args.counters[b], args.crossing_t[b, :slots],
                   args.crossing_defl[b, :slots], args.extremes[b], args.failure[b], t_final, frames_t, frames,
                   wall_s, compile_s, lanes)


def run_scene(resolved: ResolvedScene) -> RunResult:
    """Simulate a resolved scene to its stop; a divergence is a result, not an exception.

    An explicit time step above the scheme's stability bound is warned about
    (``StabilityWarning``) before the run.
    """
    if uses_lanes(resolved):
        return _run_lanes([resolved])[0]
    _warn_unstable(resolved)
    compile_s = compile_kernel(resolved)
    advance = _advance_kernel(resolved)
    args = _kernel_args(resolved)
    state, counters = args.state, args.counters

    record = resolved.scene.record
    total = resolved.total_steps
    chunk = max(1, round(record.every / resolved.dt)) if record else max(1, round(CHUNK_T / resolved.dt))
    frames_t, frames = [0.0], [state[[X, Y, THETA]].copy()]
    code = 0
    tic = time.perf_counter()
    if resolved.adaptive:  # advance to each frame time; the kernel chooses the steps
        every = record.every if record else CHUNK_T
        k = 1
        while args.orient[2] < resolved.t_end * (1.0 - 1e-12):
            code = advance(*args, 0, min(k * every, resolved.t_end))
            k += 1
            if record and code == 0:
                frames_t.append(float(args.orient[2]))
                frames.append(state[[X, Y, THETA]].copy())
            if code != 0:
                break
    else:
        while counters[0] < total:
            code = advance(*args, min(chunk, total - counters[0]), 0.0)
            if record and code == 0:
                frames_t.append(counters[0] * resolved.dt)
                frames.append(state[[X, Y, THETA]].copy())
            if code != 0:
                break
    wall_s = time.perf_counter() - tic
    t_final = float(args.orient[2]) if resolved.adaptive else counters[0] * resolved.dt
    if record and frames_t[-1] != t_final:
        frames_t.append(t_final)
        frames.append(state[[X, Y, THETA]].copy())
    return _result(resolved, code, state, counters, args.crossing_t, args.crossing_defl, args.extremes, args.failure,
                   t_final, frames_t, frames, wall_s, compile_s, 1)


def _result(resolved: ResolvedScene, code: int, state: np.ndarray, counters: np.ndarray, crossing_t: np.ndarray,
            crossing_defl: np.ndarray, extremes: np.ndarray, failure: np.ndarray, t_final: float,
            frames_t: list[float], frames: list[np.ndarray], wall_s: float, compile_s: float, lanes: int) -> RunResult:
    """The summary of one run from what its kernel left behind."""
    n = resolved.elements
    steps = int(counters[0])
    instability = None
    if code == DIVERGED:
        quantity = {BOND_STRAIN: "bond strain", SINGULAR: "singular implicit system"}.get(failure[4], "non-finite state")
        instability = NumericalInstability(float(failure[0]), int(failure[1]), int(failure[2]), quantity, float(failure[3]))
    trajectory = None
    if resolved.scene.record:
        stacked = np.stack(frames)
        trajectory = Trajectory(np.array(frames_t), stacked[:, 0], stacked[:, 1], stacked[:, 2])

    initial, _, _ = resolved.initial_state()
    summary: dict[str, Any] = {
        "status": "diverged" if instability else "ok",
        "error": str(instability) if instability else None,
        "stop_reason": "diverged" if instability else ("angle" if code == STOPPED else "t_end"),
        **crossing_summary(crossing_t, crossing_defl),
        "max_deflection": float(extremes[DEFLECTION_MAX]),
        "max_relative_speed": float(extremes[RELATIVE_SPEED_MAX]),
        "max_tip_edge_slip_x": float(extremes[TIP_EDGE_SLIP_X_MAX]),
        "max_profile_pct": 100.0 * float(extremes[PROFILE_MAX]),
        "strain_min": float(extremes[STRAIN_MIN]) if math.isfinite(extremes[STRAIN_MIN]) else None,
        "strain_max": float(extremes[STRAIN_MAX]) if math.isfinite(extremes[STRAIN_MAX]) else None,
        "centroid_lag": centroid_lag(initial[X], initial[Y], state[X], t_final, resolved.fibre_length),
        "t_final": t_final,
        "steps": steps,
        "steps_rejected": int(counters[3]),
        "element_steps": steps * n,
        "wall_s": wall_s,
        "compile_s": compile_s,
        "lanes": lanes,
        "scheme": resolved.scene.integrator.scheme,
        "dt": None if resolved.adaptive else resolved.dt,
        "adaptive_tol": resolved.scene.integrator.adaptive.tol if resolved.adaptive else None,
        "motion_model": resolved.motion[0],
        "motion_reason": resolved.motion[1],
        "scene_hash": resolved.hash,
        "fibrerun_version": __version__,
        **resolved.describe(),
    }
    return RunResult(resolved, summary, trajectory, state, instability)
