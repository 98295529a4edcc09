"""Simulation: the schemes that drive the kernels, one driver, the results and their summary.

``run_scene`` runs one resolved scene, ``run_scenes`` several (batching those a scheme can),
``Stepper`` steps one fibre by hand; ``fibrerun.simulation.summary.SUMMARY`` is the schema of
every summary.
"""

from fibrerun.simulation.batching import MAX_LANES, batched_block, lane_blocks
from fibrerun.simulation.driver import (
    Stepper,
    batch_key,
    block_min,
    compile_kernel,
    kernel_key,
    run_scene,
    run_scenes,
)
from fibrerun.simulation.results import NumericalInstability, RunResult, Trajectory
from fibrerun.simulation.summary import SUMMARY, format_summary

__all__ = [
    "MAX_LANES",
    "SUMMARY",
    "NumericalInstability",
    "RunResult",
    "Stepper",
    "Trajectory",
    "batch_key",
    "batched_block",
    "block_min",
    "compile_kernel",
    "format_summary",
    "kernel_key",
    "lane_blocks",
    "run_scene",
    "run_scenes",
]
