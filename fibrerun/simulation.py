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
from fibrerun.kernels.guard import (
    BOND_STRAIN,
    DEFLECTION_MAX,
    N_EXTREMES,
    PROFILE_MAX,
    RELATIVE_SPEED_MAX,
    STRAIN_MAX,
    STRAIN_MIN,
)
from fibrerun.kernels.implicit import SINGULAR, make_implicit_advance, system_shape
from fibrerun.kernels.rigid import make_rigid_advance
from fibrerun.kernels.stepping import DIVERGED, STOPPED, StepConstants
from fibrerun.kernels.thesis import N_STATE, N_WORK, THETA, X, Y, make_thesis_advance
from fibrerun.stability import StabilityWarning
from fibrerun.observables.orientation import crossing_summary
from fibrerun.observables.translation import centroid_lag
from fibrerun.scenes.resolve import ResolvedScene

CHUNK_T = 1.0
"""t* advanced per kernel call when no frames are recorded (keeps Ctrl-C responsive)."""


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


def _advance_kernel(resolved: ResolvedScene):
    """The compiled kernel for the scene's scheme and effects."""
    e = resolved.effects
    scheme = resolved.scene.integrator.scheme
    if resolved.rigid:
        return make_rigid_advance("inertia" in e)
    if scheme == "thesis":
        return make_thesis_advance("drag" in e, "stretching" in e, "bending" in e, "no_slip" in e,
                                   "angular_correction" in e, resolved.scene.integrator.tridiagonal == "listing")
    return make_implicit_advance(scheme == "li-bdf2", "drag" in e, "inertia" in e, "stretching" in e,
                                 "inextensible" in e, "bending" in e, "no_slip" in e, resolved.adaptive)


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


def compile_kernel(resolved: ResolvedScene) -> float:
    """Compile (or load from the disk cache) the scene's kernel; returns the seconds taken."""
    tic = time.perf_counter()
    _advance_kernel(resolved)(*_kernel_args(resolved), 0, 0.0)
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
    system = np.zeros(system_shape(n, "inextensible" in resolved.effects) if implicit else (1, 1))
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


def run_scene(resolved: ResolvedScene) -> RunResult:
    """Simulate a resolved scene to its stop; a divergence is a result, not an exception.

    An explicit time step above the scheme's stability bound is warned about
    (``StabilityWarning``) before the run.
    """
    n = resolved.elements
    if resolved.stable_dt is not None and resolved.dt > resolved.stable_dt:
        warnings.warn(f"dt = {resolved.dt:.3g} is above the thesis scheme's stable step, about {resolved.stable_dt:.3g} "
                      f"(fibrerun.stability); expect a divergence", StabilityWarning, stacklevel=2)
    compile_s = compile_kernel(resolved)
    advance = _advance_kernel(resolved)
    args = _kernel_args(resolved)
    state, counters, extremes, failure = args.state, args.counters, args.extremes, args.failure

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

    steps = int(counters[0])
    instability = None
    if code == DIVERGED:
        quantity = {BOND_STRAIN: "bond strain", SINGULAR: "singular implicit system"}.get(failure[4], "non-finite state")
        instability = NumericalInstability(float(failure[0]), int(failure[1]), int(failure[2]), quantity, float(failure[3]))
    trajectory = None
    if record:
        stacked = np.stack(frames)
        trajectory = Trajectory(np.array(frames_t), stacked[:, 0], stacked[:, 1], stacked[:, 2])

    initial, _, _ = resolved.initial_state()
    summary: dict[str, Any] = {
        "status": "diverged" if instability else "ok",
        "error": str(instability) if instability else None,
        "stop_reason": "diverged" if instability else ("angle" if code == STOPPED else "t_end"),
        **crossing_summary(args.crossing_t, args.crossing_defl),
        "max_deflection": float(extremes[DEFLECTION_MAX]),
        "max_relative_speed": float(extremes[RELATIVE_SPEED_MAX]),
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
