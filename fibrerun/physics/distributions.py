"""Distributions that populations of fibres are drawn from: a campaign's ``sample:`` (a job per
draw, ``fibrerun.campaigns.design``) and a suspension's ``population:`` (a fibre of the box per
draw, ``fibrerun.physics.suspension``).

A distribution is a one-key mapping::

    {uniform: [low, high]}
    {loguniform: [low, high]}          # both > 0: uniform in log
    {normal: [mean, standard deviation > 0]}
    {lognormal: [median > 0, sigma of the log > 0]}
    {choice: [v1, v2, ...]}            # one of the values, each as likely
    {table: {file: F, column: C}}      # one of a table's values (campaigns, which read the file)

Draws come from numpy's PCG64 (``numpy.random.Generator``): the same for the same seed. A
distribution over whole numbers only (a choice or table of them) gives whole numbers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

TWO_NUMBERS = {
    "uniform": "[low, high]",
    "loguniform": "[low, high], both > 0",
    "normal": "[mean, standard deviation > 0]",
    "lognormal": "[median > 0, sigma of the log > 0]",
}
"""The distributions of two numbers, and what each takes."""

VALUES = ("choice", "table")
"""The distributions over listed values (the table's, read from its file by the caller)."""

DISTRIBUTIONS = (*TWO_NUMBERS, *VALUES)


def is_number(value: Any) -> bool:
    """A finite int or float (not a bool)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


@dataclass(frozen=True)
class Distribution:
    """``kind`` (one of ``DISTRIBUTIONS``) and its ``args``: two numbers, or the listed values."""

    kind: str
    args: tuple[float, ...]

    @property
    def whole(self) -> bool:
        """Whether it gives whole numbers: listed values that are all whole."""
        return self.kind in VALUES and all(float(v).is_integer() for v in self.args)

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        a = self.args
        if self.kind == "uniform":
            return rng.uniform(a[0], a[1], n)
        if self.kind == "loguniform":
            return np.exp(rng.uniform(math.log(a[0]), math.log(a[1]), n))
        if self.kind == "normal":
            return rng.normal(a[0], a[1], n)
        if self.kind == "lognormal":
            return np.exp(rng.normal(math.log(a[0]), a[1], n))
        return np.asarray(a)[rng.integers(0, len(a), n)]

    def values(self, rng: np.random.Generator, n: int) -> list[int | float]:
        """``n`` draws as Python numbers (whole numbers as int where ``whole``)."""
        drawn = self.draw(rng, n)
        return [int(v) for v in drawn] if self.whole else [float(v) for v in drawn]


class DistributionError(ValueError):
    """A distribution written wrongly: ``message``, at ``path`` below its key (the kind, ...)."""

    def __init__(self, path: tuple[str, ...], message: str):
        super().__init__(message)
        self.path = path
        self.message = message


def parse_distribution(spec: Any, table: list[Any] | None = None) -> Distribution:
    """The distribution written as ``spec`` (see the module). A ``table``'s values are read by
    the caller and passed as ``table``; without them a table is refused."""
    if not (isinstance(spec, dict) and len(spec) == 1 and next(iter(spec)) in DISTRIBUTIONS):
        raise DistributionError((), f"expected one of {{{' | '.join(DISTRIBUTIONS)}: ...}}, got {spec!r}")
    kind, args = next(iter(spec.items()))
    if kind in VALUES:
        values = table if kind == "table" else args
        if kind == "table" and table is None:
            raise DistributionError((kind,), "a table is read from its file by a campaign: give choice: [...] here")
        if not (isinstance(values, list) and values and all(is_number(v) for v in values)):
            what = "the column must hold numbers, and at least one" if kind == "table" else "a list of numbers"
            raise DistributionError((kind,), f"{kind} takes {what}, got {args!r}")
        return Distribution(kind, tuple(float(v) for v in values))
    if not (isinstance(args, list) and len(args) == 2 and all(is_number(v) for v in args)):
        raise DistributionError((kind,), f"{kind} takes {TWO_NUMBERS[kind]}, got {args!r}")
    a, b = (float(v) for v in args)
    valid = {
        "uniform": a < b,
        "loguniform": 0.0 < a < b,
        "normal": b > 0.0,
        "lognormal": a > 0.0 and b > 0.0,
    }[kind]
    if not valid:
        raise DistributionError((kind,), f"{kind} takes {TWO_NUMBERS[kind]}, got {args!r}")
    return Distribution(kind, (a, b))
