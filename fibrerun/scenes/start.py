"""The scene's ``start:`` section: where and in what shape the fibre starts (lengths in a_o,
angles in degrees)."""

from __future__ import annotations

import hashlib
import math
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, PrivateAttr, ValidationInfo, model_validator

from fibrerun.io import from_scene_folder, read_centres
from fibrerun.scenes.base import At, Finite, _Strict


class Start(_Strict):
    """A fibre at rest, its end-to-end axis tilted clockwise from +y by ``tilt_deg`` (Jeffery's
    phi) and raised out of the x-y plane towards +z by ``azimuth_deg``, or along ``direction:
    [x, y, z]``.

    ``anchor: upward`` puts element 1's end at the origin (element 1 at y = 1 when
    upright, as the listing and Trial 1(c) on); ``centred`` centres the fibre on the
    origin (Trial 1(a)). In a scene, ``start: upward`` and ``start: centred`` are the
    upright fibre.

    ``shape: arc`` bends it, at rest and stressed, into a circular arc of ``curvature``
    (1/a_o, |curvature| < 1) about that axis, neighbouring elements touching (centres 2
    apart): positive curvature bulges its middle to the right of the axis (clockwise
    from it, in the plane of the axis and z x axis' normal), each element turned with the
    arc's tangent.

    ``centreline: FILE`` starts from given element centres (a CSV or Parquet file with columns
    x, y and optionally z, one row per element, in a_o; neighbours 2 apart), each element
    turned with the local tangent; a relative path is taken from the scene's (or campaign's)
    file. The file's numbers, not its name, enter the scene's hash.

    ``element_angles: along`` turns each element with the fibre (theta = -tilt, so every
    bond starts in rolling contact, Eq. 2.25); ``zero`` leaves theta = 0 whatever the tilt,
    as the listing initialises it (App. F): the rolling condition is then off by twice the
    tilt at every bond, which the angular correction (Eq. 2.26) acts on at once. ``zero`` is
    a planar convention; in 3-D each element's axis starts along the fibre.
    """

    tilt_deg: Annotated[float, Field(ge=-180.0, le=180.0)] = 0.0
    azimuth_deg: Annotated[float, Field(ge=-90.0, le=90.0)] = 0.0
    direction: list[Finite] | None = None
    anchor: Literal["upward", "centred"] = "upward"
    element_angles: Literal["along", "zero"] = "along"
    shape: Literal["straight", "arc"] = "straight"
    curvature: Annotated[float, Field(gt=-1.0, lt=1.0)] = 0.0
    centreline: str | None = None
    _centres: tuple[tuple[float, float, float], ...] | None = PrivateAttr(default=None)  # comparable, hashable

    @model_validator(mode="before")
    @classmethod
    def _centreline_from_the_scene_file(cls, data, info: ValidationInfo):
        """A relative centreline path is taken from the scene's file (``from_scene_folder``)."""
        return from_scene_folder(data, "centreline", info.context)

    @model_validator(mode="after")
    def _read_centreline(self) -> Start:
        if self.centreline is None:
            return self
        path = Path(self.centreline)
        try:
            centres = read_centres(path)
        except (OSError, ValueError) as exc:
            raise At("centreline", f"cannot read the centreline: {exc}") from None
        gaps = np.linalg.norm(np.diff(centres, axis=0), axis=1)
        for k, gap in enumerate(gaps, start=1):
            if abs(gap - 2.0) > 1e-6 * 2.0:
                raise At(
                    "centreline",
                    f"elements {k} and {k + 1} of {path.name} are {gap:.6g} apart: touching elements are 2 apart (a_o)",
                )
        if self.shape != "straight" or self.direction is not None or self.tilt_deg or self.azimuth_deg:
            raise At("centreline", "a centreline gives the whole shape: no shape, direction, tilt or azimuth with it")
        self._centres = tuple(tuple(float(v) for v in row) for row in centres)  # type: ignore[misc]
        return self

    @property
    def centres(self) -> np.ndarray | None:
        """The centreline's element centres (N, 3), as read."""
        return None if self._centres is None else np.array(self._centres)

    @property
    def centreline_sha256(self) -> str | None:
        """The centreline's numbers as a hash (its identity in the scene's)."""
        centres = self.centres
        return None if centres is None else hashlib.sha256(np.ascontiguousarray(centres).tobytes()).hexdigest()

    @model_validator(mode="after")
    def _axis(self) -> Start:
        if self.direction is not None:
            d = self.direction
            if len(d) != 3:
                raise At("direction", f"a direction is [x, y, z], got {d}")
            if math.hypot(*d) == 0.0:
                raise At("direction", "a start direction of zero length points nowhere")
            if self.tilt_deg != 0.0 or self.azimuth_deg != 0.0:
                raise At("direction", "give tilt_deg (and azimuth_deg) or direction, not both")
        if self.shape == "straight" and self.curvature != 0.0:
            raise At("curvature", "a curvature bends the fibre only with shape: arc")
        return self

    def chord_deflection(self, elements: int, aspect: float = 1.0) -> float:
        """The start's largest distance of an element centre from its end-to-end chord, in
        fibre lengths (an arc's sagitta, a bound for an even N)."""
        centres = self.centres
        if centres is not None:
            chord = centres[-1] - centres[0]
            off = np.linalg.norm(np.cross(centres - centres[0], chord), axis=1) / np.linalg.norm(chord)
            return float(off.max() / (2.0 * elements))
        if self.shape == "arc" and self.curvature != 0.0:
            k = abs(self.curvature)
            half_angle = (elements - 1) * math.asin(k * aspect)  # neighbours 2 aspect apart on radius 1/k
            return (1.0 - math.cos(half_angle)) / k / (2.0 * elements * aspect)
        return 0.0

    @property
    def axis(self) -> tuple[float, float, float]:
        """The end-to-end axis, a unit vector."""
        centres = self.centres
        if centres is not None:
            e = centres[-1] - centres[0]
            return tuple(float(v) for v in e / np.linalg.norm(e))  # type: ignore[return-value]
        if self.direction is not None:
            norm = math.sqrt(sum(v * v for v in self.direction))
            return tuple(float(v) / norm for v in self.direction)  # type: ignore[return-value]
        phi, up = math.radians(self.tilt_deg), math.radians(self.azimuth_deg)
        return (math.sin(phi) * math.cos(up), math.cos(phi) * math.cos(up), math.sin(up))

    @property
    def in_plane(self) -> bool:
        """Whether the fibre starts in the x-y plane."""
        if self._centres is not None:
            return all(row[2] == 0.0 for row in self._centres)
        return self.axis[2] == 0.0

    @property
    def tilt(self) -> float:
        """The end-to-end axis's projection on the x-y plane, degrees clockwise from +y."""
        ax, ay, _ = self.axis
        if (self.direction is None and self._centres is None) or (ax == 0.0 and ay == 0.0):
            return self.tilt_deg
        return math.degrees(math.atan2(ax, ay))


def _start_shorthand(value):
    if isinstance(value, str):
        if value not in ("upward", "centred"):
            raise ValueError(f"expected upward, centred or {{tilt_deg: ..., anchor: ...}}, got {value!r}")
        return {"tilt_deg": 0.0, "anchor": value}
    return value
