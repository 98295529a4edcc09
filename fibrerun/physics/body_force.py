"""The ``body_force`` row's section: a uniform force on every element (sedimentation).

Units: forces in eta a_o^2 G.
"""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, model_validator

from fibrerun.kernels.loads import BODY_FORCE


class BodyForce(BaseModel):
    """A uniform force on every element (sedimentation): ``magnitude`` F along ``direction``
    [x, y, z] (any length but zero), F in eta a_o^2 G, the force on each element: a
    free-draining element settles at F / 6 pi in a_o G. In quiescent flow G is only the unit of
    time. The elasto-gravitational number of a fibre of N elements is B = N F L^2 / EI
    (``fibrerun.physics.bending.bending_stiffness`` gives EI)."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    direction: list[Annotated[float, Field(allow_inf_nan=False)]]
    magnitude: Annotated[float, Field(ge=0.0, allow_inf_nan=False)]

    @model_validator(mode="after")
    def _a_direction(self) -> BodyForce:
        if len(self.direction) != 3 or math.hypot(*self.direction) == 0.0:
            raise ValueError(f"direction is a vector [x, y, z] of some length, got {self.direction}")
        return self

    def out_of_plane(self) -> str:
        """What of it would take a fibre out of the x-y plane, in words ("" if nothing)."""
        return f"body_force.direction z = {self.direction[2]:g}" if self.direction[2] != 0.0 else ""

    def force(self) -> dict[int, float]:
        """The force per element, at the kernel term's slots (``fibrerun.kernels.loads``)."""
        norm = math.hypot(*self.direction)
        return {BODY_FORCE + k: self.magnitude * d / norm for k, d in enumerate(self.direction)}
