"""fibrerun: flexible fibres tumbling in shear flow (Wherrett 1996), from one scene to campaigns.

Units: lengths in the element radius a_o, time t* = t G; a fibre of N elements is 2N long.

Layers, each importing only those before it: ``physics`` (theory, the effects table) and
``kernels`` (Numba), ``scenes``, ``simulation``, ``observables``, ``campaigns``, ``reports``.
"""

from fibrerun.physics.stability import StabilityWarning
from fibrerun.scenes import SceneError, load_scene, resolve_scene
from fibrerun.simulation import NumericalInstability, RunResult, run_scene
from fibrerun.version import MODEL_VERSION, __version__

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
