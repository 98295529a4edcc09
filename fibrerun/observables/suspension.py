"""Readings of a suspension's frames (``fibrerun.simulation.suspension.SuspensionResult.frames``):
the fibres' axes, orbit constants, periods and deflections, and how evenly the elements fill
the box.

**Each fibre's period** TG is read, as a lone fibre's is, from the angle phi of its end-to-end
vector in the x-y plane (clockwise from +y, unwrapped): Jeffery's phi(t) turns half a turn in
TG / 2 whatever the orbit constant, so TG is twice the mean time between the moments phi passes
a multiple of 180 deg, each interpolated linearly between frames. A fibre that passes fewer than
two has none.

Units: lengths in a_o, t* = tG.

**The floc index** at a cell size l: the box cut into n^3 cells (n = floor(L_box / l) a side,
as many as fit), the elements of every fibre counted in each (their images in the box, at
the frame's Lees-Edwards shift), and I(l) = Var(count) / mean(count). Elements placed at
random (a Poisson field) give I = 1 at every l; clusters raise it at the sizes they span. The
index follows the variance-to-mean measures of concentration heterogeneity in fibre
suspensions (for example the crowding analyses after Kerekes & Schell, J. Pulp Pap. Sci. 18,
1992); here the elements of one fibre, being a chain, already raise it at cells shorter than a
fibre, so comparisons go between runs at the same l and N.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from fibrerun.physics.jeffery import Jeffery, axis_angles


def fibre_axes(frame: pd.DataFrame) -> np.ndarray:
    """Each fibre's unit end-to-end vector (M, 3) in one frame, fibres in order."""
    ordered = frame.sort_values(["fibre", "element"])
    first = ordered.groupby("fibre")[["x", "y", "z"]].first().to_numpy()
    last = ordered.groupby("fibre")[["x", "y", "z"]].last().to_numpy()
    p = last - first
    return p / np.linalg.norm(p, axis=1, keepdims=True)


def _chains(frames: pd.DataFrame) -> tuple[np.ndarray, list[np.ndarray]]:
    """The frames' times (T) and each fibre's element centres (T, N_f, 3), fibres and elements
    in order (the fibres of a population differ in N)."""
    ordered = frames.sort_values(["fibre", "t", "element"])
    times = np.unique(ordered["t"].to_numpy())
    return times, [
        fibre[["x", "y", "z"]].to_numpy().reshape(len(times), -1, 3) for _, fibre in ordered.groupby("fibre", sort=True)
    ]


def fibre_periods(frames: pd.DataFrame) -> np.ndarray:
    """Each fibre's period TG (t*, see the module), NaN for a fibre that passed fewer than two
    multiples of 180 deg."""
    times, chains = _chains(frames)
    p = np.stack([chain[:, -1] - chain[:, 0] for chain in chains], axis=1)  # (T, M, 3)
    turns = np.unwrap(np.arctan2(p[..., 0], p[..., 1]), axis=0) / np.pi  # half turns, (T, M)
    periods = np.full(turns.shape[1], np.nan)
    for f in range(turns.shape[1]):
        h = turns[:, f]
        passed = []
        for k in range(len(h) - 1):
            for level in range(int(np.ceil(min(h[k], h[k + 1]))), int(np.floor(max(h[k], h[k + 1]))) + 1):
                if h[k] != h[k + 1] and level != h[k + 1]:
                    passed.append(times[k] + (level - h[k]) / (h[k + 1] - h[k]) * (times[k + 1] - times[k]))
        if len(passed) >= 2:
            periods[f] = 2.0 * (passed[-1] - passed[0]) / (len(passed) - 1)
    return periods


def fibre_deflections(frames: pd.DataFrame, element_length: float = 2.0) -> np.ndarray:
    """Each fibre's chord deflection at each frame (T, M): the largest distance of an element
    centre from the line through its end elements, in its own length N l_o (``element_length``
    l_o in a_o)."""
    _, chains = _chains(frames)
    deflections = []
    for chain in chains:
        chord = chain[:, -1:] - chain[:, :1]
        away = np.linalg.norm(np.cross(chain - chain[:, :1], chord), axis=-1) / np.linalg.norm(chord, axis=-1)
        deflections.append(away.max(axis=-1) / (element_length * chain.shape[1]))
    return np.stack(deflections, axis=1)


def orbit_constants(frame: pd.DataFrame, axis_ratio: float | Sequence[float]) -> np.ndarray:
    """Each fibre's Jeffery orbit constant C in one frame, for the rigid chain's r_e, one for
    all fibres or each fibre's own (0 along the vorticity axis z, infinite in the shear plane)."""
    p = fibre_axes(frame)
    theta, phi = axis_angles(p[:, 0], p[:, 1], p[:, 2])
    ratios = np.broadcast_to(np.asarray(axis_ratio, dtype=float), theta.shape)
    c = np.empty_like(theta)
    for r_e in np.unique(ratios):
        fibres = ratios == r_e
        c[fibres] = Jeffery(float(r_e)).orbit_constant(theta[fibres], phi[fibres])
    return c


def floc_index(frame: pd.DataFrame, box: tuple[float, float, float], cell: float, shear: float = 1.0) -> float:
    """The floc index I(l) of one frame (see the module) in the box (L_x, L_y, L_z) sheared at
    g_xy = ``shear``, cells about ``cell`` a_o a side."""
    lx, ly, lz = box
    t = float(frame["t"].iloc[0])
    x, y, z = (frame[c].to_numpy() for c in ("x", "y", "z"))
    k = np.floor(y / ly)
    y = y - k * ly
    x = np.mod(x - k * shear * ly * t, lx)
    z = np.mod(z, lz)
    counts = [max(1, int(side // cell)) for side in box]
    index = [np.minimum((v / side * n).astype(int), n - 1) for v, side, n in zip((x, y, z), box, counts)]
    per_cell = np.bincount(np.ravel_multi_index(index, counts), minlength=int(np.prod(counts)))
    return float(per_cell.var() / per_cell.mean())
