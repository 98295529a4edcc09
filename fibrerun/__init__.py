"""fibrerun: flexible fibres tumbling in shear flow (Wherrett 1996), from one scene to campaigns.

Units: lengths in the element radius a_o, time t* = t G; a fibre of N elements is 2N long.
"""

__version__ = "0.1.0"

MODEL_VERSION = "3"
"""Salt of every scene hash: bump it when a change alters the numbers a scene produces."""

from fibrerun.scenes import SceneError, load_scene, resolve_scene  # noqa: E402
from fibrerun.simulation import NumericalInstability, RunResult, run_scene  # noqa: E402
from fibrerun.stability import StabilityWarning  # noqa: E402

__all__ = [
    "MODEL_VERSION",
    "NumericalInstability",
    "RunResult",
    "SceneError",
    "StabilityWarning",
    "__version__",
    "load_scene",
    "resolve_scene",
    "run_scene",
]
