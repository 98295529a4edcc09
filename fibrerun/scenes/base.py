"""What every section model of a scene shares: strict validation, the number types, and the
error that names one key inside a section."""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field

Positive = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]
Finite = Annotated[float, Field(allow_inf_nan=False)]


class At(ValueError):
    """A validation problem of one key inside the model being validated."""

    def __init__(self, key: str, message: str):
        super().__init__(message)
        self.key = key


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


__all__ = ["At", "Finite", "Positive", "_Strict"]
