"""A suspension's scene sections: the periodic box and its fibres (``suspension:``), and the
contact law between elements (``contacts:``), with the groups they set.

Units: lengths in a_o, t* = tG, forces in eta a_o^2 G. A fibre of N elements is L = 2N long
(the 3-D chain's elements are spheres); the number density n = M / V is given as n L^3, the
concentration the literature quotes (Kerekes's crowding number is (pi / 6) n L^3 for d << L).
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    PrivateAttr,
    Tag,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from fibrerun.io import from_scene_folder, read_placement
from fibrerun.kernels.contacts import ContactLaw
from fibrerun.physics.distributions import DistributionError, parse_distribution

Positive = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0.0, allow_inf_nan=False)]


class Contacts(BaseModel):
    """The contact law between elements of different fibres and non-neighbouring elements of
    one (``fibrerun.kernels.contacts``): the normal force F_n = A exp(-h / b) - C exp(-h / l) on
    the surface gap h, each term shifted to zero at ``cutoff`` and nothing beyond it; Coulomb
    friction ``friction`` mu_f against the slip at the contact point, viscous below
    ``slip_velocity`` v_s (a_o G).

    Defaults: A = 100 eta a_o^2 G (the drag on an element moving at 5 a_o G), decay length b =
    0.1 a_o, cut off at 10 b (where the unshifted repulsion is e^-10 A): fibres touch within a
    tenth of a radius and do not pass through each other at shear rates of order 1 in t*."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    repulsion: Positive = 100.0
    decay_length: Positive = 0.1
    cutoff: Positive | None = None
    friction: NonNegative = 0.0
    slip_velocity: Positive = 0.01
    attraction: NonNegative = 0.0
    attraction_range: Positive = 0.1

    @property
    def gap_cutoff(self) -> float:
        """h_c: the gap beyond which no force acts (10 decay lengths unless given)."""
        return self.cutoff if self.cutoff is not None else 10.0 * self.decay_length

    def law(self) -> ContactLaw:
        """The constants as the kernels take them."""
        return ContactLaw(
            repulsion=float(self.repulsion),
            decay=1.0 / self.decay_length,
            attraction=float(self.attraction),
            attraction_range=float(self.attraction_range),
            friction=float(self.friction),
            slip_velocity=float(self.slip_velocity),
            reach=2.0 + self.gap_cutoff,
        )

    def auto_dt(self) -> float:
        """The step ``dt: auto`` takes at most: ``step_limit`` at the largest relative speed
        the shear gives two elements within reach, G (2 + h_c) (t* = tG)."""
        return self.step_limit(2.0 + self.gap_cutoff)

    def step_limit(self, relative_speed: float) -> float:
        """The largest dt that keeps the linearised repulsion accurate: a pair closes at most a
        fifth of a decay length a step at ``relative_speed`` (a_o G). The semi-implicit coupling
        is stable for any dt (``fibrerun.kernels.contacts``); this bound is one of accuracy, and
        keeps fibres from stepping through each other."""
        return 0.2 * self.decay_length / relative_speed


BOND_TOLERANCE = 0.01
"""How far a placement file's neighbours may be from touching, relative to 2 a_o: the frames of
an inextensible run hold its bonds to about 1e-5 (the linearised constraint drifts)."""


class PlacementFile(BaseModel):
    """The fibres' element centres from a file (``fibrerun.io.read_placement``: columns fibre,
    element, x, y, z; a suspension's ``trajectory.parquet`` serves, its last frame taken),
    unwrapped or not, neighbours 2 a_o apart (to ``BOND_TOLERANCE``). A relative path is taken from the scene's (or
    campaign's) file; the numbers, not the name, enter the scene's hash."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    file: str
    _positions: bytes = PrivateAttr(default=b"")
    _shape: tuple[int, int] = PrivateAttr(default=(0, 0))

    @model_validator(mode="before")
    @classmethod
    def _from_the_scene_file(cls, data, info: ValidationInfo):
        return from_scene_folder(data, "file", info.context)

    @model_validator(mode="after")
    def _read(self) -> PlacementFile:
        try:
            positions = read_placement(self.file)
        except (OSError, ValueError) as exc:
            raise ValueError(f"cannot read the placement: {exc}") from None
        gaps = np.linalg.norm(np.diff(positions, axis=1), axis=2)
        bad = np.argwhere(np.abs(gaps - 2.0) > BOND_TOLERANCE * 2.0)
        if len(bad):
            f, k = bad[0]
            raise ValueError(
                f"elements {k + 1} and {k + 2} of fibre {f + 1} in {Path(self.file).name} are {gaps[f, k]:.6g} "
                "apart: touching elements are 2 apart (a_o)"
            )
        self._positions = np.ascontiguousarray(positions).tobytes()
        self._shape = positions.shape[:2]
        return self

    @property
    def positions(self) -> np.ndarray:
        """The element centres (M, N, 3), as read."""
        return np.frombuffer(self._positions).reshape(*self._shape, 3).copy()

    @property
    def sha256(self) -> str:
        """The positions' numbers as a hash (their identity in the scene's)."""
        return hashlib.sha256(self._positions).hexdigest()


FIXED_IN_A_BOX = ("element_aspect", "kinks", "inertia")
"""Fibre keys a population may not draw: they change which kernel runs (elongated elements,
kinks) or how the elements' inertia is taken, and the box runs one kernel for all its fibres."""

POPULATION_STREAM = 1
"""The population's draws come from streams of the seed of their own, one per key
(``population_rng``), apart from the placement's (``default_rng(seed)``): a key's draws do not
depend on the other keys drawn or their order, and drawing only fibre keys that leave the fibre's
length alone (k_el, ...) leaves the placement as it is without a population."""


def population_rng(seed: int, key: str) -> np.random.Generator:
    """The generator of a population key's draws: the seed's stream ``(POPULATION_STREAM, the
    key's first 32 bits of SHA-256)``, spawned by numpy's SeedSequence apart from the seed's own."""
    word = int.from_bytes(hashlib.sha256(key.encode()).digest()[:4], "big")
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(POPULATION_STREAM, word)))


class Suspension(BaseModel):
    """M fibres in a periodic box L_x x L_y x L_z (a_o), Lees-Edwards in simple shear.

    Two of ``fibres`` M, ``box`` [L_x, L_y, L_z] and ``nL3`` n L^3 (n = M / V) give the third:
    M = nL3 V / L^3 (rounded, at least 1) in the given box, or a cube of side L (M / nL3)^(1/3)
    for M fibres. They are placed by random sequential addition from ``seed``: straight fibres at
    random centres, each kept if no element comes within ``clearance`` (a surface gap, a_o) of a
    placed one, with axes from ``placement``: ``random`` (isotropic), ``planar`` (in the shear
    plane x-y) or ``aligned`` (along the flow, x). Or ``placement: {file: F}`` gives every
    element's centre (``PlacementFile``), and M with it. The summary's averages leave out the
    first ``transient`` t* (a fifth of the run unless given).

    The fibres may differ: ``population`` maps fibre keys (``fibre.elements``, ``fibre.k_el``,
    ...) to distributions (``fibrerun.physics.distributions``), and each fibre takes a draw of
    each from the seed (``population_draws``), the rest of its keys the ``fibre`` section's. With a
    population, n L^3 counts the fibres in lengths of the ``fibre`` section's fibre, and the
    summary's groups are that fibre's."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    fibres: Annotated[int, Field(ge=1)] | None = None
    box: list[Positive] | None = None
    nL3: Positive | None = None
    placement: Annotated[
        Annotated[Literal["random", "planar", "aligned"], Tag("distribution")] | Annotated[PlacementFile, Tag("file")],
        Discriminator(lambda v: "distribution" if isinstance(v, str) else "file"),
    ] = "random"
    seed: Annotated[int, Field(ge=0)] = 0
    clearance: NonNegative = 0.1
    attempts: Annotated[int, Field(ge=1)] = 1000
    transient: NonNegative | None = None
    population: dict[str, Any] | None = None

    @field_validator("population")
    @classmethod
    def _distributions(cls, population: dict[str, Any] | None) -> dict[str, Any] | None:
        """Each key checked and its distribution written canonically (``{kind: [floats]}``, keys
        sorted), so that the same population is the same scene however its numbers are written."""
        if population is None:
            return None
        if not population:
            raise ValueError("the population draws no key: give fibre keys and their distributions, or leave it out")
        canonical = {}
        for key, spec in sorted(population.items()):
            name = key.removeprefix("fibre.")
            if not key.startswith("fibre.") or not name:
                raise ValueError(f"{key}: a population draws fibre keys (fibre.elements, fibre.k_el, ...)")
            if name in FIXED_IN_A_BOX:
                raise ValueError(f"{key}: every fibre of a box has the same {name} (the box runs one kernel)")
            try:
                distribution = parse_distribution(spec)
            except DistributionError as exc:
                raise ValueError(f"{'.'.join((key, *exc.path))}: {exc.message}") from None
            canonical[key] = {distribution.kind: list(distribution.args)}
        return canonical

    def population_draws(self, fibres: int) -> list[dict[str, int | float]]:
        """Each of ``fibres`` fibres' drawn values, by fibre key (``elements``, ``k_el``, ...):
        empty without a population."""
        if not self.population:
            return [{} for _ in range(fibres)]
        columns = {
            key.removeprefix("fibre."): parse_distribution(spec).values(population_rng(self.seed, key), fibres)
            for key, spec in self.population.items()
        }
        return [{key: values[f] for key, values in columns.items()} for f in range(fibres)]

    def population_fibres(self, fibre: BaseModel, fibres: int) -> list[BaseModel]:
        """Each of ``fibres`` fibres of the box: the scene's ``fibre`` section (a validated
        ``fibrerun.scenes.schema.Fibre``) with its draws set, validated as a fibre (pydantic's
        ValidationError if a draw makes none); without a population, ``fibre`` for all."""
        written = fibre.model_dump(exclude_defaults=True)
        return [
            type(fibre).model_validate({**written, **draw}) if draw else fibre for draw in self.population_draws(fibres)
        ]

    @model_validator(mode="after")
    def _two_of_three(self) -> Suspension:
        if self.box is not None and len(self.box) != 3:
            raise ValueError(f"box is [L_x, L_y, L_z] in a_o, got {self.box}")
        if isinstance(self.placement, PlacementFile):
            held = self.placement.positions.shape[0]
            if self.fibres is not None and self.fibres != held:
                raise ValueError(f"fibres is {self.fibres}, but the placement file holds {held} fibres")
            if (self.box is None) == (self.nL3 is None):
                raise ValueError("with a placement file (which gives M), give one of box and nL3")
            return self
        given = [k for k in ("fibres", "box", "nL3") if getattr(self, k) is not None]
        if len(given) != 2:
            raise ValueError(f"give two of fibres, box and nL3, which set the third (got {given or 'none'})")
        return self

    @property
    def given_positions(self) -> np.ndarray | None:
        """The placement file's element centres (M, N, 3), or None for random placement."""
        return self.placement.positions if isinstance(self.placement, PlacementFile) else None

    def shape(self, fibre_length: float) -> tuple[int, tuple[float, float, float]]:
        """M and the box's sides (a_o), for fibres ``fibre_length`` long (a_o)."""
        given = self.given_positions
        fibres = self.fibres if given is None else len(given)
        if self.box is None:
            assert fibres is not None and self.nL3 is not None
            side = fibre_length * (fibres / self.nL3) ** (1.0 / 3.0)
            return fibres, (side, side, side)
        lx, ly, lz = self.box
        if fibres is None:
            assert self.nL3 is not None
            return max(1, round(self.nL3 * lx * ly * lz / fibre_length**3)), (lx, ly, lz)
        return fibres, (lx, ly, lz)

    def refusal(self, scene) -> tuple[str, str] | None:
        """What of a scene (``fibrerun.scenes.schema.Scene``) the box cannot hold, as (key,
        why): a placement file of fibres with another N, a box shorter than a fibre (its images would touch it) or than three contact
        reaches (the cell lists' 27 cells), and a flow other than simple shear or rest; with a
        population, a fibre whose drawn keys do not make a fibre, or a drawn N beside a placement
        file (which fixes each fibre's N)."""
        length = 2.0 * scene.fibre.elements
        given = self.given_positions
        if given is not None and given.shape[1] != scene.fibre.elements:
            assert isinstance(self.placement, PlacementFile)
            return "suspension.placement", (
                f"{self.placement.file} holds fibres of {given.shape[1]} elements, the fibre has {scene.fibre.elements}"
            )
        fibres, box = self.shape(length)
        longest = length
        if self.population:
            if given is not None and "fibre.elements" in self.population:
                return "suspension.population", "a placement file fixes each fibre's N: do not draw fibre.elements"
            try:
                members = self.population_fibres(scene.fibre, fibres)
            except ValidationError as exc:
                why = "; ".join(f"{'.'.join(['fibre', *map(str, e['loc'])])}: {e['msg']}" for e in exc.errors())
                return "suspension.population", f"a fibre's draws make no fibre: {why}"
            longest = max(2.0 * member.elements for member in members)  # type: ignore[attr-defined]
        key = "suspension.box" if self.box is not None else "suspension.nL3"
        for axis, side in zip("xyz", box):
            if side < longest:
                return key, (
                    f"L_{axis} = {side:g} a_o is shorter than a fibre ({longest:g} a_o): its images would touch it"
                )
        if scene.contacts is not None:
            reach = scene.contacts.law().reach
            for axis, side in zip("xyz", box):
                if side < 3.0 * reach:
                    return key, (
                        f"L_{axis} = {side:g} a_o: the cell lists need three contact reaches ({3.0 * reach:g} a_o) a side"
                    )
        g = scene.flow.matrix
        shear = all(g[r][c] == 0.0 for r in range(3) for c in range(3) if (r, c) != (0, 1))
        if not shear or scene.flow.oscillation is not None:
            return "flow", (
                "a periodic box holds simple shear (Lees-Edwards images, U_x = g_xy y) or a fluid at rest; "
                f"{scene.flow.text} would need a box that deforms with the flow (Kraynik-Reinelt for planar "
                "extension), which is not built"
            )
        return None
