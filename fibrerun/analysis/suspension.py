"""A suspension run read as a whole: the simulation's summary (``fibrerun.simulation.suspension``)
with what its frames and orientation tensor say: Folgar & Tucker's C_I, the floc index, the
orbit constants, each fibre's period and deflection, and the centreline crossings. The CLI's
summary and a campaign's row are this.

Units: lengths in a_o, t* = tG.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from fibrerun.analysis.folgar_tucker import fit_interaction_coefficient
from fibrerun.observables.crossings import count_crossings
from fibrerun.observables.suspension import fibre_deflections, fibre_periods, floc_index, orbit_constants
from fibrerun.physics.jeffery import Jeffery
from fibrerun.scenes.resolve import ResolvedScene
from fibrerun.simulation.summary import FLOATS, INT, F, Field, checked, format_number
from fibrerun.simulation.suspension import A2, SUSPENSION_SUMMARY, SuspensionResult, run_suspension

READINGS: tuple[Field, ...] = (
    Field(
        "C_I",
        F,
        "1",
        "Folgar & Tucker's interaction coefficient fitted to A2(t) over the run, with the hybrid closure and "
        "the rigid chain's shape factor (``fibrerun.analysis.folgar_tucker``); None where the best fit is at an "
        "end of the search, 1e-6 or 0.1 (the model fits no C_I), and in a fluid at rest",
    ),
    Field(
        "floc_index",
        F,
        "1",
        "Var / mean of the element counts in cells half a fibre long (1 for elements at random), averaged over "
        "the frames after the transient (``fibrerun.observables.suspension``); None for fewer than two cells a side",
    ),
    Field(
        "orbit_constant_median",
        F,
        "1",
        "the median over fibres and frames after the transient of Stover et al.'s C_b = C / (1 + C) "
        "(0 along the vorticity, 1 in the shear plane), C from each fibre's end-to-end vector and the chain's r_e",
    ),
    Field(
        "orbit_constant_distribution",
        FLOATS,
        "1",
        "the fractions of those C_b in ten equal bins of [0, 1], as Stover, Koch & Cohen (JFM 238, 1992) "
        "plotted their measured orbit distributions",
    ),
    Field(
        "TG_median",
        F,
        "t*",
        "the median over fibres of each fibre's period, read from its half turns between frames "
        "(``fibrerun.observables.suspension.fibre_periods``); None if no fibre made two half turns",
    ),
    Field("TG_fibres", INT, "fibres", "the fibres that made the two half turns a period needs"),
    Field(
        "deflection_median",
        F,
        "fibre lengths",
        "the median over fibres and the frames after the transient of the chord deflection",
    ),
    Field("deflection_max", F, "fibre lengths", "the largest chord deflection of any fibre in any frame"),
    Field(
        "crossings",
        INT,
        "crossings",
        "centreline segments passing through each other between consecutive frames (``fibrerun.observables."
        "crossings``): 0 for contacts that work; None for frames more than 0.05 t* apart, where a pair's turn "
        "between frames can read as a crossing",
    ),
)
"""The readings a suspension's summary gains from its frames, after ``SUSPENSION_SUMMARY``."""

SUSPENSION_ROW: tuple[Field, ...] = (*SUSPENSION_SUMMARY, *READINGS)
"""The keys of a suspension run's full summary: the simulation's, then the readings."""

FLOC_CELL = 0.5
"""The floc index's cell side, in fibre lengths."""

C_I_BOUNDS = (1e-6, 0.1)
"""Where the fit of C_I searches."""

ORBIT_BINS = 10
"""The bins of the orbit-constant distribution."""

CROSSING_FRAMES = 0.05
"""The longest time between frames (t*) at which the crossings are counted."""


def _frames_after(result: SuspensionResult) -> list:
    """The frames after the transient (``averaged_from``), one table each."""
    after = result.frames[result.frames.t >= result.summary["averaged_from"]]
    return [frame for _, frame in after.groupby("t")]


def _shear(resolved: ResolvedScene) -> float:
    return float(resolved.scene.flow.matrix[0][1])


def interaction_coefficient(result: SuspensionResult) -> float | None:
    """C_I fitted to the run's A2(t) from its first sample, in the scene's flow; None where the
    best fit lies at an end of the search (``C_I_BOUNDS``), the model then fitting no C_I, and
    in a fluid at rest, where the model's every term vanishes."""
    g = np.array(result.resolved.scene.flow.matrix, dtype=float)
    if not g.any():  # the model's every term scales with the flow: nothing to fit
        return None
    stress = result.stress
    times = stress["t"].to_numpy()
    a2 = stress[list(A2)].to_numpy().reshape(-1, 3, 3)
    r_e = result.resolved.axis_ratio
    c_i = fit_interaction_coefficient(a2, times - times[0], g, Jeffery(r_e).shape_factor, C_I_BOUNDS)
    return None if not C_I_BOUNDS[0] * 1.01 < c_i < C_I_BOUNDS[1] / 1.01 else c_i


def resolved_crossings(result: SuspensionResult) -> int | None:
    """The centreline crossings between consecutive frames, or None where frames lie more than
    ``CROSSING_FRAMES`` apart: there a pair's turn between frames can read as a crossing (two
    in 40 t* of a 100-fibre box at frames 0.5 apart, none in the same run at 0.05)."""
    if np.diff(np.unique(result.frames["t"].to_numpy())).max(initial=0.0) > CROSSING_FRAMES * (1.0 + 1e-9):
        return None
    assert result.resolved.box is not None
    return count_crossings(result.frames, result.resolved.box, _shear(result.resolved))


def mean_floc_index(result: SuspensionResult) -> float | None:
    """The floc index at cells ``FLOC_CELL`` fibre lengths a side, averaged over the frames
    after the transient; None if the box holds fewer than two such cells a side."""
    box = result.resolved.box
    assert box is not None
    cell = FLOC_CELL * result.resolved.fibre_length
    if min(box) < 2.0 * cell:
        return None
    return float(np.mean([floc_index(frame, box, cell, _shear(result.resolved)) for frame in _frames_after(result)]))


def orbit_readings(result: SuspensionResult) -> dict[str, float | list[float]]:
    """Stover et al.'s C_b = C / (1 + C) over fibres and the frames after the transient (each
    fibre's C for its own r_e): its median, and the fractions in ``ORBIT_BINS`` equal bins of [0, 1]."""
    members = result.resolved.members
    ratios = [m.axis_ratio for m in members] if members else result.resolved.axis_ratio
    c = np.concatenate([orbit_constants(frame, ratios) for frame in _frames_after(result)])
    c_b = np.where(np.isinf(c), 1.0, c / (1.0 + c))
    counts, _ = np.histogram(c_b, bins=ORBIT_BINS, range=(0.0, 1.0))
    return {"orbit_constant_median": float(np.median(c_b)), "orbit_constant_distribution": list(counts / c_b.size)}


def shape_readings(result: SuspensionResult) -> dict[str, float | int | None]:
    """The fibres' periods and deflections (the ``TG_*`` and ``deflection_*`` keys)."""
    periods = fibre_periods(result.frames)
    deflections = fibre_deflections(result.frames, result.resolved.element_length)
    after = np.unique(result.frames["t"].to_numpy()) >= result.summary["averaged_from"]
    made = periods[np.isfinite(periods)]
    return {
        "TG_median": float(np.median(made)) if made.size else None,
        "TG_fibres": int(made.size),
        "deflection_median": float(np.median(deflections[after])),
        "deflection_max": float(deflections.max()),
    }


def read_suspension(result: SuspensionResult) -> SuspensionResult:
    """The run with its summary completed by the readings (``SUSPENSION_ROW``); a run that
    diverged has none (its frames hold the blow-up)."""
    readings: dict[str, float | int | list[float] | None] = dict.fromkeys(f.name for f in READINGS)
    if result.status != "diverged":
        readings.update(
            C_I=interaction_coefficient(result),
            floc_index=mean_floc_index(result),
            **orbit_readings(result),
            **shape_readings(result),
            crossings=resolved_crossings(result),
        )
    summary = checked({**result.summary, **readings}, (f.name for f in SUSPENSION_ROW))
    return dataclasses.replace(result, summary={f.name: summary[f.name] for f in SUSPENSION_ROW})


def _text(value) -> str:
    if isinstance(value, list):
        if len(value) == 9:  # a 3 x 3 tensor, row by row
            return "  ".join("[" + ", ".join(_text(v) for v in value[r : r + 3]) + "]" for r in (0, 3, 6))
        return "[" + ", ".join(_text(v) for v in value) + "]"
    return format_number(value, 4) if isinstance(value, float) else str(value)


def population_text(resolved: ResolvedScene) -> str:
    """A box's population in words: the range of each drawn key over its fibres ("" for none)."""
    section = resolved.scene.suspension
    if section is None or not section.population:
        return ""
    ranges = []
    for key in (key.removeprefix("fibre.") for key in section.population):
        values = [getattr(f, key) for f in resolved.population_fibres]
        ranges.append(f"{key} {format_number(min(values), 4)} to {format_number(max(values), 4)}")
    return "a population: " + ", ".join(ranges) + " (the groups below are the fibre section's)"


def format_suspension(summary: dict, source: str, resolved: ResolvedScene | None = None) -> str:
    """The readable summary of a suspension run: every key of ``SUSPENSION_ROW`` with its unit,
    after the box's population where it has one."""
    width = max(len(f.name) for f in SUSPENSION_ROW)
    lines = [f"{source}: a suspension of {summary['fibres']} fibres"]
    population = population_text(resolved) if resolved is not None else ""
    if population:
        lines.append(f"  {population}")
    for f in SUSPENSION_ROW:
        unit = "" if f.unit in ("1", None) else f"  {f.unit}"
        lines.append(f"  {f.name.ljust(width)}  {_text(summary[f.name])}{unit}")
    return "\n".join(lines)


def simulate_suspension(resolved: ResolvedScene, threads: int | None = None) -> SuspensionResult:
    """Run a suspension scene (``run_suspension``) and read it (``read_suspension``)."""
    return read_suspension(run_suspension(resolved, threads))
