"""The thesis's figures regenerated from campaign results (Figs. 3.16-3.25, E.26, a GIF).

Each function takes results (pandas rows keyed by trial) and trajectories, writes one file
and returns a ``Plotted`` with its path and the number of data points drawn, so a test can
check that a figure holds data. Lengths are in fibre lengths, time in t* = tG.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import animation  # noqa: E402

from fibrerun.observables import Jeffery, Orientation, TipOrbits, chain_axis_ratio  # noqa: E402
from fibrerun.simulation import Trajectory  # noqa: E402

THESIS_COLOUR, OURS_COLOUR = "#c44e52", "#1f4e79"


@dataclass
class Plotted:
    path: Path
    points: int


def _points(fig) -> int:
    count = 0
    for ax in fig.axes:
        for line in ax.get_lines():
            count += len(line.get_xdata())
        for coll in ax.collections:
            count += len(coll.get_offsets())
    return count


def _save(fig, path: Path) -> Plotted:
    path.parent.mkdir(parents=True, exist_ok=True)
    points = _points(fig)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return Plotted(path, points)


def _moving_frame(traj: Trajectory, i: int) -> tuple[np.ndarray, np.ndarray]:
    """Frame i in fibre lengths, seen from a point moving with the fluid at the start
    centroid (the thesis's viewpoint for orbits and tumbles)."""
    length = 2.0 * traj.x.shape[1]
    xc0, yc0 = traj.x[0].mean(), traj.y[0].mean()
    return (traj.x[i] - xc0 - yc0 * traj.t[i]) / length, (traj.y[i] - yc0) / length


def _nearest(traj: Trajectory, t: float) -> int:
    return int(np.argmin(np.abs(traj.t - t)))


def orientation_against_jeffery(trajs: dict[str, Trajectory], r_e_thesis: float, n: int, path: Path,
                                title: str) -> Plotted:
    """Figs. 3.16 and 3.18: phi(t*) against Jeffery's equation (Eq. 1.4)."""
    fig, ax = plt.subplots(figsize=(7, 4))
    t_max = 0.0
    for label, traj in trajs.items():
        Orientation().compute(traj).plot(ax, label=f"fibrerun {label}")
        t_max = max(t_max, traj.t[-1])
    t = np.linspace(0.0, t_max, 2000)
    ax.plot(t, Jeffery(r_e_thesis).phi(t), "--", color=THESIS_COLOUR, label=f"Jeffery, r_e* = {r_e_thesis} (thesis)")
    r_chain = chain_axis_ratio(n)
    ax.plot(t, Jeffery(r_chain).phi(t), ":", color="k", label=f"Jeffery, r_e = {r_chain:.2f} (rigid chain)")
    ax.set_yticks(np.arange(0, 451, 90))
    ax.set_title(title)
    ax.legend(fontsize=8)
    return _save(fig, path)


def draw_centrelines(ax, traj: Trajectory, times: list[float], title: str, *, moving: bool = False,
                     spread: float = 0.0, kink_bond: int | None = None) -> None:
    """The fibre's centreline at chosen times, into ``ax`` (Figs. 3.17, 3.20, 3.21, 3.24)."""
    length = 2.0 * traj.x.shape[1]
    for k, t in enumerate(times):
        i = _nearest(traj, t)
        x, y = _moving_frame(traj, i) if moving else (traj.x[i] / length, traj.y[i] / length)
        x = x + k * spread
        ax.plot(x, y, "-", lw=1.2, color=plt.cm.viridis(k / max(1, len(times) - 1)))
        if kink_bond is not None:
            ax.plot(x[kink_bond - 1 : kink_bond + 1].mean(), y[kink_bond - 1 : kink_bond + 1].mean(), "v", color=THESIS_COLOUR, ms=4)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("x / L")
    ax.set_ylabel("y / L")


def centrelines(traj: Trajectory, times: list[float], path: Path, title: str, **kwargs) -> Plotted:
    """One figure of centrelines (``draw_centrelines``), written to ``path``."""
    fig, ax = plt.subplots(figsize=(7, 4))
    draw_centrelines(ax, traj, times, title, **kwargs)
    return _save(fig, path)


def shapes_at(trajs: dict[str, Trajectory], times: dict[str, float], path: Path, title: str) -> Plotted:
    """Fig. 3.19: deflected shapes at phi = 180 deg, centred, in fibre lengths."""
    fig, axes = plt.subplots(1, len(trajs), figsize=(3.2 * len(trajs), 3.6), squeeze=False)
    for ax, (label, traj) in zip(axes[0], trajs.items()):
        i = _nearest(traj, times[label])
        length = 2.0 * traj.x.shape[1]
        x, y = (traj.x[i] - traj.x[i].mean()) / length, (traj.y[i] - traj.y[i].mean()) / length
        ax.plot(x, y, "o-", ms=2, color=OURS_COLOUR)
        ax.set_title(f"{label}: t* = {traj.t[i]:.1f}", fontsize=9)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x / L")
    axes[0][0].set_ylabel("y / L")
    fig.suptitle(title, fontsize=10)
    return _save(fig, path)


def tip_orbits(trajs: dict[str, Trajectory], path: Path, title: str) -> Plotted:
    """Fig. 3.23: orbits of both tips seen from the point moving with the fluid."""
    fig, axes = plt.subplots(1, len(trajs), figsize=(2.6 * len(trajs), 3.0), squeeze=False, sharey=True)
    for ax, (label, traj) in zip(axes[0], trajs.items()):
        orbits = TipOrbits().compute(traj)
        orbits.plot(ax, lw=0.8, color=OURS_COLOUR)
        ax.set_title(f"{label}: max profile {orbits.max_profile_pct:.0f} %", fontsize=8)
    fig.suptitle(title, fontsize=10)
    return _save(fig, path)


def against(x_ours, y_ours, x_thesis, y_thesis, path: Path, title: str, xlabel: str, ylabel: str, *,
            logx: bool = False, extra: dict[str, tuple] | None = None) -> Plotted:
    """Figs. 3.22 and E.26: one quantity against another, ours beside the thesis's."""
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(x_thesis, y_thesis, "s", mfc="none", color=THESIS_COLOUR, label="thesis")
    ax.plot(x_ours, y_ours, "o-", color=OURS_COLOUR, label="fibrerun")
    for label, (x, y, style) in (extra or {}).items():
        ax.plot(x, y, style, label=label)
    if logx:
        ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    return _save(fig, path)


def period_ratio_against_bending(series: dict[str, tuple], path: Path) -> Plotted:
    """Fig. 3.25: TG / TG_rigid against B by Eq. 3.42 (a) and Eq. 3.43 (b)."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, key, name in zip(axes, ("B_342", "B_343"), ("a) B by Eq. 3.42", "b) B by Eq. 3.43")):
        for label, (b_ours, r_ours, b_thesis, r_thesis, marker) in series.items():
            ax.plot(b_ours[key], r_ours, marker + "-", color=OURS_COLOUR, label=f"fibrerun {label}")
            ax.plot(b_thesis[key], r_thesis, marker, mfc="none", color=THESIS_COLOUR, label=f"thesis {label}")
        ax.set_xscale("log")
        ax.set_xlabel("B")
        ax.set_title(name)
    axes[0].set_ylabel("TG / TG_rigid")
    axes[0].legend(fontsize=8)
    return _save(fig, path)


def tumble_animation(traj: Trajectory, t_from: float, t_to: float, path: Path, title: str, frames: int = 80) -> Plotted:
    """An animated GIF of a tumble, in the frame moving with the fluid."""
    idx = [_nearest(traj, t) for t in np.linspace(t_from, t_to, frames)]
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    line, = ax.plot([], [], "o-", ms=2, color=OURS_COLOUR)
    label = ax.text(0.02, 0.95, "", transform=ax.transAxes)
    ax.set_xlim(-0.7, 0.7)
    ax.set_ylim(-0.1, 1.1)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=9)

    def draw(k):
        x, y = _moving_frame(traj, idx[k])
        line.set_data(x, y + 0.5)
        label.set_text(f"t* = {traj.t[idx[k]]:.1f}")
        return line, label

    path.parent.mkdir(parents=True, exist_ok=True)
    animation.FuncAnimation(fig, draw, frames=len(idx), blit=True).save(path, writer=animation.PillowWriter(fps=12))
    plt.close(fig)
    return Plotted(path, len(idx) * traj.x.shape[1])

