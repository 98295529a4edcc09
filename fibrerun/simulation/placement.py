"""Where a suspension's fibres start: random sequential addition of straight fibres in the
periodic box, without overlap.

Each new fibre takes a uniformly random centre and an axis from the orientation
distribution, and is kept if none of its elements comes closer than 2 + clearance (centre
to centre, a_o) to an element already placed, images included (at t* = 0 the Lees-Edwards
shift is zero: the box is simply periodic); otherwise it is drawn again, up to ``attempts``
times. Units: lengths in a_o.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from fibrerun.physics.suspension import Suspension


class PlacementError(ValueError):
    """The fibres did not fit: the box is too full for random sequential addition."""


def random_axis(rng: np.random.Generator, orientation: str) -> np.ndarray:
    """A unit axis: isotropic (``random``), uniform in the x-y plane (``planar``), or +x (``aligned``)."""
    if orientation == "aligned":
        return np.array([1.0, 0.0, 0.0])
    if orientation == "planar":
        phi = rng.uniform(0.0, 2.0 * math.pi)
        return np.array([math.cos(phi), math.sin(phi), 0.0])
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


class _Grid:
    """Placed element centres hashed into periodic cells at least ``reach`` wide."""

    def __init__(self, box: np.ndarray, reach: float):
        self.box = box
        self.count = np.maximum(1, (box // reach).astype(int))
        self.reach2 = reach * reach
        self.cells: dict[tuple[int, int, int], list[np.ndarray]] = {}

    def _key(self, p: np.ndarray) -> tuple[int, int, int]:
        k = np.floor(np.mod(p, self.box) / self.box * self.count).astype(int) % self.count
        return int(k[0]), int(k[1]), int(k[2])

    def clear_of(self, centres: np.ndarray) -> bool:
        for p in centres:
            k = self._key(p)
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for dz in (-1, 0, 1):
                        near = self.cells.get(
                            ((k[0] + dx) % self.count[0], (k[1] + dy) % self.count[1], (k[2] + dz) % self.count[2])
                        )
                        if not near:
                            continue
                        d = np.asarray(near) - p
                        d -= self.box * np.round(d / self.box)
                        if np.any(np.einsum("ij,ij->i", d, d) < self.reach2):
                            return False
        return True

    def add(self, centres: np.ndarray) -> None:
        for p in centres:
            self.cells.setdefault(self._key(p), []).append(p)


def place_fibres(suspension: Suspension, elements: int, counts: Sequence[int] | None = None) -> list[np.ndarray]:
    """The element centres (N_f, 3) of each of the section's fibres: its placement file's, or M
    straight fibres placed from its seed (element k of a fibre of N at centre + (2k - (N - 1))
    axis). M and the box follow from fibres of ``elements`` N; ``counts`` gives each fibre's own
    N where they differ (a population).

    Raises ``PlacementError`` with the highest density reached when a fibre finds no room."""
    given = suspension.given_positions
    if given is not None:
        return list(given)
    length = 2.0 * elements
    m, sides = suspension.shape(length)
    counts = [elements] * m if counts is None else list(counts)
    if len(counts) != m:
        raise ValueError(f"{len(counts)} fibre lengths for the box's {m} fibres")
    box = np.asarray(sides, dtype=float)
    rng = np.random.default_rng(suspension.seed)
    grid = _Grid(box, 2.0 + suspension.clearance)
    positions = []
    for f, n in enumerate(counts):
        along = 2.0 * np.arange(n) - (n - 1.0)
        for _ in range(suspension.attempts):
            centre = rng.uniform(0.0, 1.0, 3) * box
            axis = random_axis(rng, suspension.placement)  # type: ignore[arg-type]  # a file returned above
            elements_at = centre + np.outer(along, axis)
            if grid.clear_of(elements_at):
                break
        else:
            reached = f * length**3 / math.prod(sides)
            raise PlacementError(
                f"suspension: only {f} of {m} fibres fit by random sequential addition "
                f"({suspension.attempts} attempts for the next): the highest density reached is n L^3 = {reached:.4g} "
                f"({suspension.placement} orientations, clearance {suspension.clearance:g} a_o); "
                "lower nL3 or the clearance, or enlarge the box"
            )
        grid.add(elements_at)
        positions.append(elements_at)
    return positions
