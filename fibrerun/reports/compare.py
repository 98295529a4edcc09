"""Published numbers against fibrerun's: as the thesis's program computed them, and converged.

A thesis trial (``3c``) runs as the thesis's program did: its explicit scheme at its time
step with the listing's printed tridiagonal routine. Its campaign carries companions named
``<trial>/model/dt=<step>`` (the model with the exact no-slip solve at several steps) and
``<trial>/printed/dt=<step>`` (the printed routine at smaller steps). ``Ladder`` gathers them;
the converged value is the Richardson extrapolation of the model's finest two steps with the
scheme's nominal order (2 for li-bdf2, 1 for the thesis scheme), its observed order from the
finest three, and its uncertainty the size of the correction.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

COMPANION = re.compile(r"^(?P<trial>[^/]+)/(?P<kind>model|printed)/dt=(?P<dt>[0-9.e+-]+)$")
NOMINAL_ORDER = {"li-bdf2": 2.0, "li-euler": 1.0, "thesis": 1.0}


def rel(ours, reference) -> float:
    """(ours - reference) / reference; nan where either is missing."""
    if ours is None or reference is None or not math.isfinite(ours) or not math.isfinite(reference):
        return math.nan
    return (ours - reference) / reference


def pct(x: float, digits: int = 2) -> str:
    return "-" if x is None or math.isnan(x) else f"{100 * x:+.{digits}f} %"


def num(x, digits: int = 4) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.{digits}g}"


def printed_precision(value: float) -> float:
    """Half a unit in the last digit the thesis printed (47.4 -> 0.05, 210.0 -> 0.5)."""
    text = repr(float(value))
    if "e" in text:
        mantissa, exponent = text.split("e")
        decimals = len(mantissa.split(".")[1].rstrip("0")) if "." in mantissa else 0
        return 0.5 * 10.0 ** (int(exponent) - decimals)
    decimals = len(text.split(".")[1].rstrip("0"))
    return 0.5 * 10.0 ** (-decimals)


def richardson(coarse: float, fine: float, order: float) -> float:
    """Extrapolation to dt -> 0 of values at dt and dt/2 for a scheme of ``order``."""
    return fine + (fine - coarse) / (2.0**order - 1.0)


def three_step_order(v1: float, v2: float, v4: float) -> float:
    """log2 of the ratio of successive differences at dt, dt/2, dt/4 (nan if they change sign)."""
    d1, d2 = v1 - v2, v2 - v4
    return math.log2(d1 / d2) if d1 * d2 > 0 else math.nan


@dataclass
class Ladder:
    """A thesis trial's companion runs, each list sorted from the largest step down."""

    trial: str
    model: list[tuple[float, dict]] = field(default_factory=list)
    printed: list[tuple[float, dict]] = field(default_factory=list)

    @property
    def scheme(self) -> str:
        return self.model[0][1]["scheme"] if self.model else ""

    def converged(self, key: str) -> tuple[float, float, float]:
        """(extrapolated value, observed order, uncertainty) of ``key``; nan where the model
        runs are missing, did not reach it, or do not converge (``settles``)."""
        values = [math.nan if row.get(key) is None else float(row[key]) for _, row in self.model]
        if len(values) < 2 or not all(math.isfinite(v) for v in values[-2:]) or not self.settles(key):
            return math.nan, math.nan, math.nan
        value = richardson(values[-2], values[-1], NOMINAL_ORDER[self.scheme])
        order = three_step_order(*values[-3:]) if len(values) >= 3 else math.nan
        return value, order, abs(value - values[-1])

    def settles(self, key: str) -> bool:
        """False when halving the step changes ``key`` more each time (beyond round-off):
        the model then has no limit as dt -> 0 at these steps."""
        values = [math.nan if row.get(key) is None else float(row[key]) for _, row in self.model][-3:]
        if len(values) < 3 or not all(math.isfinite(v) for v in values):
            return True
        d1, d2 = abs(values[0] - values[1]), abs(values[1] - values[2])
        return d2 < d1 or d2 <= 1e-9 * abs(values[2])


def ladders(rows: dict[str, dict]) -> dict[str, Ladder]:
    """The companions of every trial in a campaign's rows (by trial name), by thesis trial."""
    out: dict[str, Ladder] = {}
    for name, row in rows.items():
        m = COMPANION.match(name)
        if m and row.get("status") == "ok":
            ladder = out.setdefault(m["trial"], Ladder(m["trial"]))
            (ladder.model if m["kind"] == "model" else ladder.printed).append((float(m["dt"]), row))
    for ladder in out.values():
        ladder.model.sort(key=lambda item: -item[0])
        ladder.printed.sort(key=lambda item: -item[0])
    return out


@dataclass
class Flags:
    """Differences from the thesis over the tolerance, and what the report says of each."""

    items: list[tuple[str, float, str | None]] = field(default_factory=list)

    def check(self, label: str, ours, thesis, tolerance: float = 0.01, why: str | None = None) -> str:
        d = rel(ours, thesis)
        mark = ""
        if not math.isnan(d) and abs(d) > tolerance:
            self.items.append((label, d, why))
            mark = " (see below)" if why else " (not explained)"
        return pct(d) + mark


@dataclass
class Comparison:
    """One published number beside fibrerun's: as the thesis computed it, and converged.

    ``gap_share`` is the part of the thesis's difference from the converged model that the
    printed routine's time-step error accounts for: (as computed - converged) / (thesis -
    converged), given only where the thesis value stands clear of the converged one by more
    than half a unit of its last printed digit (``tolerance`` adds a plot-reading error).
    """

    label: str
    thesis: float
    as_computed: float
    converged: float = math.nan
    tolerance: float = 0.0

    @property
    def gap_share(self) -> float:
        gap = self.thesis - self.converged
        if not math.isfinite(gap) or abs(gap) <= printed_precision(self.thesis) + self.tolerance:
            return math.nan
        return (self.as_computed - self.converged) / gap

    def cells(self, flags: Flags, digits: int = 2, limit: float = 0.01, why: str | None = None) -> list[str]:
        """thesis, as computed, difference, converged, printed-routine error, share of the gap."""
        share = self.gap_share
        gap_text = (
            "within the printing"
            if math.isnan(share) and math.isfinite(self.converged)
            else ("-" if math.isnan(share) else f"{100 * share:.0f} %")
        )
        return [
            num(self.thesis, 5),
            f"{self.as_computed:.{digits}f}" if self.as_computed is not None else "-",
            flags.check(self.label, self.as_computed, self.thesis, limit, why),
            f"{self.converged:.{digits + 1}f}" if math.isfinite(self.converged) else "-",
            pct(rel(self.as_computed, self.converged), 3),
            gap_text,
        ]


COMPARISON_HEADER = [
    "thesis",
    "as computed",
    "difference",
    "converged model",
    "printed-routine error",
    "share of the gap",
]
