"""The thesis's published numbers (transcribed from Wherrett 1996), shipped with fibrerun."""

from __future__ import annotations

import functools
from importlib import resources
from typing import Any

from fibrerun.scenes.yamlio import load_yaml_text


@functools.cache
def thesis_reference() -> dict[str, Any]:
    """The published values: Tables 3.6, 3.7, 3.10, 3.12, 3.13, E.15 and the Series 3 data."""
    text = resources.files("fibrerun").joinpath("data/thesis-reference.yaml").read_text(encoding="utf-8")
    return load_yaml_text(text, source="thesis-reference.yaml").data
