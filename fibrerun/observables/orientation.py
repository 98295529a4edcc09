"""Orientation phi of the end-to-end vector and the quarter-turn times t90, t180, ...

phi runs clockwise from +y (Fig. 1.5), unwrapped. The step-resolved crossing times come
from the integrator's tracker (``fibrerun.kernels.orientation``) into the run's summary
(``fibrerun.simulation.summary.crossing_summary``); ``Orientation`` gives phi(t) on recorded
frames, for plots and checks.
"""

from __future__ import annotations

import math

import numpy as np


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
