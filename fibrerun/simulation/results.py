"""What a run produces: its frames (``Trajectory``), its result, and the instability that
ends a diverged run."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import pyarrow as pa

from fibrerun.scenes.resolve import ResolvedScene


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
    """What one run produced: the summary (``fibrerun.simulation.summary.SUMMARY``) and the frames."""

    resolved: ResolvedScene
    summary: dict[str, Any]
    trajectory: Trajectory | None
    final_state: np.ndarray
    instability: NumericalInstability | None = None

    @property
    def status(self) -> str:
        return self.summary["status"]
