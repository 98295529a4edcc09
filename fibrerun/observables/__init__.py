"""Observables: what a run is measured by (orientation, periods, deflection, orbits, ...).

Each is a small compute object (parameters in, ``.compute(trajectory)``, results as
attributes) or a pure function, shared by the driver, the tests and the reports.
"""

from fibrerun.observables.bending import bending_numbers, forgacs_mason_bending_number
from fibrerun.observables.jeffery import Jeffery, chain_axis_ratio
from fibrerun.observables.orientation import Orientation, crossing_summary
from fibrerun.observables.shape import Deflection, TipOrbits
from fibrerun.observables.translation import CentroidDrift, centroid_lag

__all__ = [
    "CentroidDrift",
    "Deflection",
    "Jeffery",
    "Orientation",
    "TipOrbits",
    "bending_numbers",
    "chain_axis_ratio",
    "centroid_lag",
    "crossing_summary",
    "forgacs_mason_bending_number",
]
