"""A suspension's run: M fibres placed in the periodic box (``fibrerun.simulation.placement``),
each with the lone fibre's records and kernel, stepped together by the suspension's loop
(``fibrerun.kernels.suspension``) with their contacts, and read at every frame: all element
centres and orientations, the particle stress and the contacts.

Units: t* = tG, lengths in a_o, stresses in eta G.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numba
import numpy as np
import pandas as pd
import pyarrow as pa
from numba.typed import List

from fibrerun.kernels.contacts import N_VIRIAL, Box, ContactLaw, cells_of, contact_loads, sort_into_cells
from fibrerun.kernels.layout import N_CONTACT, N_WORK_3D_CONTACTS, PX, PZ, QW, QZ, STEPS, VX, VZ
from fibrerun.kernels.rotation import quaternion_from_axis
from fibrerun.kernels.stepping import DIVERGED, RUNNING
from fibrerun.kernels.suspension import make_suspension_advance
from fibrerun.physics.stress import StressSample, particle_stress
from fibrerun.scenes.resolve import ResolvedScene
from fibrerun.simulation.arguments import aligned_zeros, centreline_tangents, fibre_arrays, fresh_log, line_padded
from fibrerun.simulation.placement import place_fibres
from fibrerun.simulation.schemes import ImplicitScheme, scheme_of
from fibrerun.simulation.summary import (
    BY_KEY,
    FLOATS,
    GROUP_KEYS,
    INT,
    F,
    Field,
    KernelOutcome,
    S,
    checked,
    finite_or_none,
    instability,
)
from fibrerun.version import __version__

FRAMES = 100
"""Frames of a run whose scene records none: every t_end / FRAMES."""

BLOCKS = 8
"""Blocks of the samples after the transient, for the averages' standard errors."""

AVERAGED = {"eta_sp": "eta_sp", "N1": "n1", "N2": "n2", "contacts_per_fibre": "contacts_per_fibre"}
"""The sampled quantities the summary averages (summary key: ``stress`` column), each with
its standard error (``_err``)."""

A2 = ("a2xx", "a2xy", "a2xz", "a2xy", "a2yy", "a2yz", "a2xz", "a2yz", "a2zz")
"""The orientation tensor's columns of ``stress`` in the row-major order of its nine entries."""


def _averaged(name: str, unit: str, doc: str) -> tuple[Field, Field]:
    return (
        Field(name, F, unit, f"{doc}, averaged after the transient"),
        Field(name + "_err", F, unit, f"the standard error of {name} (``block_average``)"),
    )


SUSPENSION_SUMMARY: tuple[Field, ...] = (
    Field("status", S, None, "ok, diverged (a fibre's guard fired: see error) or stopped"),
    Field("error", S, None, "why a run diverged: the first fibre that did, and its instability"),
    Field("fibres", INT, "fibres", "M, the fibres in the box"),
    Field("box", FLOATS, "a_o", "the box's sides [L_x, L_y, L_z]"),
    Field("nL3", F, "1", "the number density n = M / V in fibre lengths, n L^3"),
    Field("t_final", F, "t*", "where the run ended"),
    Field("steps", INT, "steps", "time steps taken"),
    Field("element_steps", INT, "element-steps", "steps times the box's elements M N, the unit of cost"),
    Field("dt", F, "t*", "the step"),
    Field("averaged_from", F, "t*", "the transient left out of the averages (suspension.transient)"),
    *_averaged("eta_sp", "1", "the specific viscosity sigma^p_xy / (eta G) (``fibrerun.physics.stress``)"),
    *_averaged("N1", "eta G", "the first normal stress difference sigma^p_xx - sigma^p_yy"),
    *_averaged("N2", "eta G", "the second normal stress difference sigma^p_yy - sigma^p_zz"),
    *_averaged("contacts_per_fibre", "1", "element pairs of different fibres in contact, per fibre"),
    Field("A2", FLOATS, "1", "the orientation tensor <p p> (row-major, 9 entries), averaged after the transient"),
    Field("A2_err", FLOATS, "1", "the standard errors of A2's entries"),
    Field("scheme", S, None, "the integrator: li-euler or li-bdf2"),
    Field("flow", S, None, "the imposed flow"),
    Field("wall_s", F, "s", "the run's time, placement and compiling left out"),
    Field("compile_s", F, "s", "compiling or loading the fibre kernel and the suspension's loop"),
    Field("placement_s", F, "s", "placing the fibres"),
    Field("scene_hash", S, None, "the scene's identity (``fibrerun.scenes.resolve.scene_hash``)"),
    Field("fibrerun_version", S),
    *(BY_KEY[key] for key in GROUP_KEYS),
)
"""The keys of a suspension run's summary, in order: its outcome, its size, the averages after
the transient with their standard errors, what ran, its timings, and the fibres' groups."""
SUSPENSION_KEYS = tuple(f.name for f in SUSPENSION_SUMMARY)

_NO_CONTACTS = ContactLaw(0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 2.0)
"""A law that touches nothing (reach 2: spheres that overlap), for a box without contacts."""


@dataclass
class SuspensionResult:
    """A suspension run: its summary, its frames (a row per element and frame: t, fibre,
    element, x, y, z, qw, qx, qy, qz; positions unwrapped, each fibre whole), the stress and
    contacts at each frame (``fibrerun.physics.stress.StressSample`` columns), and the
    fibres' final states."""

    resolved: ResolvedScene
    summary: dict[str, Any]
    frames: pd.DataFrame
    stress: pd.DataFrame
    final_states: list[np.ndarray]

    @property
    def status(self) -> str:
        return self.summary["status"]

    def frames_table(self, metadata: dict[str, str] | None = None) -> pa.Table:
        """The frames as Arrow, with ``metadata`` on the table."""
        table = pa.Table.from_pandas(self.frames, preserve_index=False)
        return table.replace_schema_metadata({k: str(v) for k, v in (metadata or {}).items()})


class _Box:
    """The suspension's kernel arguments: the fibres' records in a typed list, the element
    arrays and the cell lists' scratch."""

    def __init__(self, resolved: ResolvedScene):
        section = resolved.scene.suspension
        contacts = resolved.scene.contacts
        scheme = scheme_of(resolved)
        assert isinstance(scheme, ImplicitScheme) and section is not None  # the capability rows' rule
        assert resolved.box is not None
        self.resolved = resolved
        self.law = contacts.law() if contacts is not None else _NO_CONTACTS
        lx, ly, lz = resolved.box
        self.box = Box(lx, ly, lz, *cells_of(lx, ly, lz, max(self.law.reach, 2.0)))
        members = resolved.members or (resolved,) * resolved.fibres
        positions = place_fibres(section, resolved.elements, [member.elements for member in members])
        self.m = len(positions)
        self.fibres = List()
        self.states = []
        for member, centres in zip(members, positions):
            arrays = fibre_arrays(member, scheme.history(member), scheme.system(member))
            state = arrays.motion.state
            state[PX : PZ + 1] = centres.T
            for i, tangent in enumerate(centreline_tangents(centres)):
                state[QW : QZ + 1, i] = quaternion_from_axis(*tangent)
            width = line_padded(member.elements + 1)
            work = aligned_zeros(N_WORK_3D_CONTACTS * width).reshape(-1, width)
            self.fibres.append(
                (
                    arrays.motion,
                    arrays.bonds,
                    arrays.scratch._replace(work=work),
                    arrays.consts,
                    fresh_log(member, state),
                )
            )
            self.states.append(state)
        self.counts = np.array([len(centres) for centres in positions], dtype=np.int64)
        e = int(self.counts.sum())
        self.offsets = np.concatenate([[0], np.cumsum(self.counts)]).astype(np.int64)
        self.member_fibre = np.repeat(np.arange(self.m, dtype=np.int64), self.counts)
        self.member = np.concatenate([np.arange(n, dtype=np.int64) for n in self.counts])
        self.g = np.array(resolved.scene.flow.matrix, dtype=float)
        cells = self.box.nx * self.box.ny * self.box.nz
        self.scratch = (
            np.zeros((e, 3)),
            np.zeros((e, 6)),
            np.zeros((e, 3)),
            np.zeros(cells + 1, dtype=np.int64),
            np.zeros(e, dtype=np.int64),
            np.zeros((e, N_CONTACT)),
            np.zeros((0, N_VIRIAL)),
            np.zeros(e, dtype=np.int64),
        )
        self.codes = np.zeros(self.m, dtype=np.int64)

    @property
    def steps(self) -> int:
        return int(self.fibres[0][4].counters[STEPS])

    def sample(self, t: float) -> StressSample:
        """The stress and contacts at the current state (``particle_stress``)."""
        pos = np.concatenate([s[PX : PZ + 1].T for s in self.states])
        vel = np.concatenate([s[VX : VZ + 4].T for s in self.states])
        wrapped, start, order = np.empty_like(pos), np.zeros_like(self.scratch[3]), np.empty_like(self.scratch[4])
        loads, virial = np.empty((len(pos), N_CONTACT)), np.empty((len(pos), N_VIRIAL))
        touching = np.empty_like(self.scratch[7])
        shift = self.g[0, 1] * self.box.ly * t
        sort_into_cells(pos, self.box, shift, wrapped, start, order)
        contact_loads(
            pos, vel, self.member_fibre, self.member, self.law, self.box, shift, self.g, wrapped, start, order,
            loads, virial, touching,
        )  # fmt: skip
        c = self.resolved.constants
        return particle_stress(
            t, pos, vel, self.offsets, self.g, virial, touching, math.prod(self.box[:3]), 6.0 * float(c.pi)
        )

    def orientation(self) -> dict[str, float]:
        """The orientation tensor A2 = <p p> over the fibres, p each fibre's unit end-to-end vector."""
        p = np.array([s[PX : PZ + 1, -1] - s[PX : PZ + 1, 0] for s in self.states])
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        a2 = p.T @ p / len(p)
        return {
            "a2xx": a2[0, 0],
            "a2yy": a2[1, 1],
            "a2zz": a2[2, 2],
            "a2xy": a2[0, 1],
            "a2xz": a2[0, 2],
            "a2yz": a2[1, 2],
        }

    def frame(self, t: float) -> pd.DataFrame:
        rows = np.concatenate([np.vstack([s[PX : PZ + 1], s[QW : QZ + 1]]).T for s in self.states])
        return pd.DataFrame(
            {
                "t": np.full(len(rows), t),
                "fibre": (self.member_fibre + 1).astype(np.int32),
                "element": (self.member + 1).astype(np.int32),
                **{name: rows[:, k] for k, name in enumerate(("x", "y", "z", "qw", "qx", "qy", "qz"))},
            }
        )


class SuspensionStepper:
    """A suspension's compiled loop and arguments, to step by hand (benchmarks, notebooks):
    ``advance(n)`` takes n steps of every fibre (fewer if one ends); ``box`` holds the fibres'
    records and states. ``compile_s``: the seconds the fibre kernel and the loop took to
    compile or load, ``placement_s`` those of the placement."""

    def __init__(self, resolved: ResolvedScene):
        tic = time.perf_counter()
        kernel = scheme_of(resolved).kernel(resolved)
        self.loop = make_suspension_advance(kernel, resolved.plan.scheme == "li-bdf2")
        placing = time.perf_counter()
        self.box = _Box(resolved)
        placed_at = time.perf_counter()
        self.advance(0)
        self.compile_s = (placing - tic) + (time.perf_counter() - placed_at)
        self.placement_s = placed_at - placing

    def advance(self, n_steps: int) -> None:
        box = self.box
        self.loop(
            box.fibres, box.offsets, box.member_fibre, box.member, box.law, box.box, box.g, box.scratch, box.codes,
            n_steps,
        )  # fmt: skip


def run_suspension(resolved: ResolvedScene, threads: int | None = None) -> SuspensionResult:
    """Simulate a suspension scene to ``stop.t_end`` (``threads``: Numba's threads, all by
    default; the numbers are the same for any count)."""
    stepper = SuspensionStepper(resolved)
    box = stepper.box
    record = resolved.scene.record
    dt = resolved.dt
    every = max(1, round((record.every if record else resolved.t_end / FRAMES) / dt))
    total = max(1, round(resolved.t_end / dt))
    frames, samples = [box.frame(0.0)], [{**box.sample(0.0)._asdict(), **box.orientation()}]
    previous = numba.get_num_threads()
    run_tic = time.perf_counter()
    try:
        if threads is not None:
            numba.set_num_threads(threads)
        while box.steps < total and not box.codes.any():
            stepper.advance(min(every, total - box.steps))
            t = box.steps * dt
            frames.append(box.frame(t))
            samples.append({**box.sample(t)._asdict(), **box.orientation()})
    finally:
        numba.set_num_threads(previous)
    wall = time.perf_counter() - run_tic
    stress = pd.DataFrame(samples)
    summary = _summary(resolved, box, stress, wall, stepper.placement_s, stepper.compile_s)
    return SuspensionResult(resolved, summary, pd.concat(frames, ignore_index=True), stress, box.states)


def block_average(values: np.ndarray, blocks: int = BLOCKS) -> tuple[float, float]:
    """The mean of a correlated time series and its standard error from ``blocks`` block means
    (Flyvbjerg & Petersen, J. Chem. Phys. 91, 1989): blocks much longer than the correlation
    time are independent, and their means' spread gives the error. NaN error for fewer samples
    than blocks."""
    values = np.asarray(values, dtype=float)
    if len(values) < blocks:
        return float(values.mean()) if len(values) else math.nan, math.nan
    means = np.array([part.mean() for part in np.array_split(values, blocks)])
    return float(values.mean()), float(means.std(ddof=1) / math.sqrt(blocks))


def _summary(resolved, box: _Box, stress: pd.DataFrame, wall: float, setup_s: float, compile_s: float) -> dict:
    failed = [f for f in range(box.m) if box.codes[f] == DIVERGED]
    reason = None
    if failed:
        motion, _, _, _, log = box.fibres[failed[0]]
        outcome = KernelOutcome(DIVERGED, motion.state, *log)
        reason = f"fibre {failed[0] + 1}: {instability(outcome)}"
    section = resolved.scene.suspension
    t_final = box.steps * resolved.dt
    start = section.transient if section.transient is not None else t_final / 5.0
    after = stress[stress.t >= start]
    averages: dict[str, float | list[float] | None] = {}
    for name, column in AVERAGED.items():
        averages[name], averages[name + "_err"] = map(finite_or_none, block_average(after[column].to_numpy()))
    a2 = [block_average(after[column].to_numpy()) for column in A2]
    averages["A2"] = [mean for mean, _ in a2]
    averages["A2_err"] = None if any(math.isnan(err) for _, err in a2) else [err for _, err in a2]
    groups = resolved.describe()
    summary = {
        "status": "diverged" if failed else ("ok" if (box.codes == RUNNING).all() else "stopped"),
        "error": reason,
        "fibres": box.m,
        "box": list(resolved.box),
        "nL3": box.m * resolved.fibre_length**3 / math.prod(resolved.box),
        "t_final": t_final,
        "steps": box.steps,
        "element_steps": box.steps * int(box.counts.sum()),
        "dt": resolved.dt,
        "averaged_from": float(start),
        **averages,
        "scheme": resolved.plan.scheme,
        "flow": resolved.scene.flow.text,
        "wall_s": wall,
        "compile_s": compile_s,
        "placement_s": setup_s,
        "scene_hash": resolved.hash,
        "fibrerun_version": __version__,
        **{key: groups[key] for key in GROUP_KEYS},
    }
    return checked(summary, SUSPENSION_KEYS)
