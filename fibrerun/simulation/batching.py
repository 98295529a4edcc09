"""How many fibres of one batch key share a kernel call: the batching policy of the block
kernels (the thesis scheme's, ``fibrerun.kernels.thesis``, and the implicit schemes',
``make_implicit_lanes_advance``), read by the driver and by the campaign's task planner and
kernel warm-up; the fewest fibres worth a block is each scheme's ``block_min``."""

from __future__ import annotations

from fibrerun.kernels.layout import LANE_BLOCK

MAX_LANES = 16
"""Most fibres of one batch key that ``run_scenes`` takes at a time (a campaign task's batch):
two blocks of ``LANE_BLOCK``."""

BLOCK_MIN = 3
"""Fewest fibres worth a thesis-scheme block. The block kernel steps all ``LANE_BLOCK``
lanes, so a block of k fibres costs 8/k of a full one per fibre: against k lone runs, a block
of 3 takes 0.8 of the time at N = 10 and 1.3 at N = 60 (a block of 4: 0.6 and 1.0)."""


def lane_blocks(count: int, max_lanes: int = MAX_LANES) -> list[int]:
    """How ``run_scenes`` splits ``count`` fibres of one batch key: the sizes of consecutive
    blocks, as even as the width (``LANE_BLOCK``, or ``max_lanes`` if smaller) allows; which
    of them run in the block kernel says ``batched_block``."""
    width = max(1, min(max_lanes, LANE_BLOCK))
    size, extra = divmod(count, -(-count // width))
    return [size + (k < extra) for k in range(-(-count // width))]


def batched_block(size: int, max_lanes: int = MAX_LANES, block_min: int = BLOCK_MIN) -> bool:
    """Whether a block of ``size`` fibres from ``lane_blocks`` runs in the block kernel, for
    a scheme whose blocks pay from ``block_min`` fibres on."""
    return size >= min(block_min, max_lanes) and size > 1
