"""Orientation phi of the end-to-end vector and the quarter-turn times t90, t180, ...

phi runs clockwise from +y (Fig. 1.5), unwrapped. The step-resolved crossing times come
from the integrator's tracker (``fibrerun.kernels.orientation``); ``Orientation`` gives
phi(t) on recorded frames, for plots and checks.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def _finite_or_none(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def crossing_summary(crossing_t: np.ndarray, crossing_defl: np.ndarray) -> dict[str, Any]:
    """Observables of the crossing times: t90 ... (always to t360), the quadrant times,
    TG = 2 (t360 - t180) (App. E) and the deflection at phi = 180 degrees."""
    out: dict[str, Any] = {}
    reached = np.flatnonzero(np.isfinite(crossing_t))
    last = max(4, int(reached[-1]) + 1 if reached.size else 0)
    for k in range(last):
        out[f"t{90 * (k + 1)}"] = _finite_or_none(crossing_t[k]) if k < crossing_t.size else None
    times = np.concatenate([[0.0], crossing_t[:last]])
    out["quadrant_times"] = [_finite_or_none(d) for d in np.diff(times)]
    tg = 2.0 * (crossing_t[3] - crossing_t[1]) if crossing_t.size >= 4 else math.nan
    out["TG"] = _finite_or_none(tg)
    out["deflection_at_180"] = _finite_or_none(crossing_defl[1]) if crossing_defl.size > 1 else None
    out["deflection_at_crossings"] = [_finite_or_none(d) for d in crossing_defl[:last]]
    return out


class Orientation:
    """phi(t) of recorded frames, in degrees, unwrapped from the first frame."""

    def compute(self, trajectory) -> Orientation:
        ex = trajectory.x[:, -1] - trajectory.x[:, 0]
        ey = trajectory.y[:, -1] - trajectory.y[:, 0]
        self.t = trajectory.t
        self.phi = np.degrees(np.unwrap(np.arctan2(ex, ey)))
        return self

    def fraction_within(self, degrees: float, t_from: float = 0.0, t_to: float = math.inf) -> float:
        """Share of frames (uniform in t) with phi within ``degrees`` of the flow direction."""
        sel = (self.t >= t_from) & (self.t <= t_to)
        off = np.abs(((self.phi[sel] - 90.0) + 90.0) % 180.0 - 90.0)
        return float(np.mean(off <= degrees))

    def plot(self, ax, **kwargs):
        ax.plot(self.t, self.phi, **kwargs)
        ax.set_xlabel("t* = tG")
        ax.set_ylabel("phi (deg)")
        return ax
