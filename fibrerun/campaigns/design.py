"""Campaigns that explore: populations of fibres drawn from distributions (``sample:``) and
boundaries between outcomes found by refinement (``refine:``), issue 16.

```yaml
sample:                         # n fibres per trial and sweep point, drawn once from the seed
  n: 200
  seed: 1
  fibre.youngs_modulus: {lognormal: [2.0e10, 0.5]}    # median, sigma of the log
  fibre.outer_radius: {uniform: [1.0e-5, 2.0e-5]}     # low, high
  fibre.wall_ratio: {normal: [0.5, 0.05]}             # mean, standard deviation
  fluid.shear_rate: {loguniform: [10.0, 1000.0]}      # low, high (> 0)
  fibre.elements: {table: {file: lengths.csv, column: N}}   # a row's value, uniformly
  fibre.k_el: {choice: [1.0e3, 1.0e4]}                # one of the values, uniformly
max_jobs: 20000                 # the most jobs the file may expand to (default 100 000)
refine:                         # per trial, sweep point and sample: where `by` changes along `key`
  key: fibre.k_el
  range: [1.0e2, 1.0e6]
  points: 9                     # the first grid, then a midpoint between neighbours that differ
  scale: log                    # or linear: the grid, the midpoints and the tolerance
  by: orbit_class               # any summary key
  tolerance: 0.02               # stop when neighbours that differ are this close (relative in log)
  max_rounds: 20
```

The distributions are ``fibrerun.physics.distributions``'s. A draw is the same for the same seed (numpy's PCG64); each sample's values enter its jobs'
params beside ``sample`` (its index). Refinement is bisection along ``key`` wherever two
neighbouring runs' ``by`` differ (a run that failed counts as its status), so a boundary costs a
run per halving of its bracket and the rest of the range costs nothing more.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from fibrerun.physics.distributions import Distribution, DistributionError, is_number, parse_distribution
from fibrerun.scenes.schema import Scene
from fibrerun.scenes.yamlio import Located
from fibrerun.simulation.summary import KEYS

MAX_JOBS = 100_000
"""The most jobs a campaign file expands to unless it sets ``max_jobs``."""


def _distribution(located: Located, key: str, spec: Any, base: Path) -> Distribution:
    """``sample.<key>``'s distribution (``fibrerun.physics.distributions``), a table read from
    its file relative to the campaign's."""
    path: tuple[str, ...] = ("sample", key)
    table = None
    if isinstance(spec, dict) and len(spec) == 1 and "table" in spec:
        args = spec["table"]
        path += ("table",)
        if not (isinstance(args, dict) and set(args) == {"file", "column"}):
            raise located.error(path, f"a table is {{file: CSV or Parquet, column: NAME}}, got {args!r}")
        file = (base / str(args["file"])).resolve()
        try:
            frame = pd.read_parquet(file) if file.suffix == ".parquet" else pd.read_csv(file)
        except (OSError, ValueError) as exc:
            raise located.error(path + ("file",), f"cannot read the table: {exc}") from None
        if args["column"] not in frame.columns:
            raise located.error(path + ("column",), f"no column {args['column']!r} (has {', '.join(frame.columns)})")
        table = frame[args["column"]].dropna().to_numpy().tolist()  # Python numbers
        path += ("column",)
    try:
        return parse_distribution(spec, table)
    except DistributionError as exc:
        raise located.error(path if table is not None else path + exc.path, exc.message) from None


@dataclass(frozen=True)
class Sample:
    """``n`` fibres drawn from ``distributions`` (dotted scene key -> Distribution) with ``seed``."""

    n: int
    seed: int
    distributions: dict[str, Distribution]

    def draws(self) -> list[dict[str, Any]]:
        """Each sample's values, keyed as the scene's dotted keys, with its index as ``sample``.
        A distribution over whole numbers (a table of them) gives whole numbers."""
        rng = np.random.default_rng(self.seed)
        columns = {key: d.values(rng, self.n) for key, d in self.distributions.items()}
        return [{"sample": i, **{k: v[i] for k, v in columns.items()}} for i in range(self.n)]


def parse_sample(located: Located, spec: Any) -> Sample:
    if not isinstance(spec, dict):
        raise located.error(("sample",), f"expected {{n, seed, dotted key: distribution, ...}}, got {spec!r}")
    for key in ("n", "seed"):
        if key not in spec:
            raise located.error(("sample", key), "missing: this key is required")
        if not (
            isinstance(spec[key], int) and not isinstance(spec[key], bool) and spec[key] >= (1 if key == "n" else 0)
        ):
            raise located.error(
                ("sample", key), f"expected a whole number >= {1 if key == 'n' else 0}, got {spec[key]!r}"
            )
    base = Path(located.source).parent
    distributions = {str(k): _distribution(located, str(k), v, base) for k, v in spec.items() if k not in ("n", "seed")}
    if not distributions:
        raise located.error(("sample",), "no distribution: give at least one dotted key")
    return Sample(spec["n"], spec["seed"], distributions)


REFINE_KEYS = ("key", "range", "points", "scale", "by", "tolerance", "max_rounds")


@dataclass(frozen=True)
class Refine:
    """Bisection along ``key`` in [low, high] wherever neighbouring runs' ``by`` differ."""

    key: str
    low: float
    high: float
    points: int = 9
    scale: str = "log"
    by: str = "orbit_class"
    tolerance: float = 0.02
    max_rounds: int = 20
    whole: bool = False  # the key takes whole numbers (elements): values rounded, done when neighbours are

    def _value(self, v: float) -> float | int:
        return int(round(v)) if self.whole else float(v)

    def grid(self) -> list[float | int]:
        space = np.geomspace if self.scale == "log" else np.linspace
        return list(dict.fromkeys(self._value(v) for v in space(self.low, self.high, self.points)))

    def _close(self, a: float, b: float) -> bool:
        if self.whole and b - a <= 1:
            return True
        if self.scale == "log":
            return b / a - 1.0 <= self.tolerance
        return b - a <= self.tolerance * (self.high - self.low)

    def _middle(self, a: float, b: float) -> float | int:
        return self._value(math.sqrt(a * b) if self.scale == "log" else 0.5 * (a + b))

    def next_values(self, outcomes: list[tuple[float, Any]]) -> list[float]:
        """Midpoints of the neighbouring (value, outcome) pairs whose outcomes differ and that
        are not yet within the tolerance."""
        ordered = sorted(outcomes, key=lambda vo: vo[0])
        return [
            self._middle(a, b) for (a, oa), (b, ob) in zip(ordered, ordered[1:]) if oa != ob and not self._close(a, b)
        ]

    def boundaries(self, outcomes: list[tuple[float, Any]]) -> list[tuple[float, float, Any, Any]]:
        """Each change of outcome along the key: (below, above, outcome below, outcome above)."""
        ordered = sorted(outcomes, key=lambda vo: vo[0])
        return [(a, b, oa, ob) for (a, oa), (b, ob) in zip(ordered, ordered[1:]) if oa != ob]


def _get_dotted(scene: dict, key: str) -> Any:
    node: Any = scene
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def _whole_number_key(key: str) -> bool:
    """Whether the scene schema types the dotted key as an int (``fibre.elements``)."""
    model: Any = Scene
    for part in key.split("."):
        fields = getattr(model, "model_fields", {})
        if part not in fields:
            return False
        model = fields[part].annotation
    return model is int


def parse_refine(located: Located, spec: Any, base: dict) -> Refine:
    """A ``refine:`` block; the refined key's value in the ``base`` scene, if it is set there,
    must be a number."""
    if not isinstance(spec, dict):
        raise located.error(("refine",), f"expected {{key, range, ...}}, got {spec!r}")
    for key in spec:
        if key not in REFINE_KEYS:
            raise located.error(("refine", key), f"unknown key (allowed: {', '.join(REFINE_KEYS)})")
    for key in ("key", "range"):
        if key not in spec:
            raise located.error(("refine", key), "missing: this key is required")
    key = spec["key"]
    if not isinstance(key, str):
        raise located.error(("refine", "key"), f"expected a dotted scene key, got {key!r}")
    base_value = _get_dotted(base, key)
    if base_value is not None and not is_number(base_value):
        raise located.error(("refine", "key"), f"{key} is not numeric (it is {base_value!r}): refine bisects a number")
    bounds = spec["range"]
    scale = spec.get("scale", "log")
    if scale not in ("log", "linear"):
        raise located.error(("refine", "scale"), f"expected log or linear, got {scale!r}")
    if not (
        isinstance(bounds, list) and len(bounds) == 2 and all(is_number(v) for v in bounds) and bounds[0] < bounds[1]
    ):
        raise located.error(("refine", "range"), f"expected [low, high] with low < high, got {bounds!r}")
    if scale == "log" and bounds[0] <= 0:
        raise located.error(("refine", "range"), f"a log scale needs low > 0, got {bounds!r}")
    by = spec.get("by", "orbit_class")
    if by not in KEYS:
        raise located.error(("refine", "by"), f"{by!r} is not a summary key (see fibrerun.simulation.summary)")
    whole = {"points": 2, "max_rounds": 0}
    for name, least in whole.items():
        value = spec.get(name, Refine.__dataclass_fields__[name].default)
        if not (isinstance(value, int) and not isinstance(value, bool) and value >= least):
            raise located.error(("refine", name), f"expected a whole number >= {least}, got {value!r}")
    tolerance = spec.get("tolerance", Refine.tolerance)
    if not (is_number(tolerance) and tolerance > 0):
        raise located.error(("refine", "tolerance"), f"expected a number > 0, got {tolerance!r}")
    return Refine(
        key,
        float(bounds[0]),
        float(bounds[1]),
        spec.get("points", Refine.points),
        scale,
        by,
        float(tolerance),
        spec.get("max_rounds", Refine.max_rounds),
        _whole_number_key(key),
    )
