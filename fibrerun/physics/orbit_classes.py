"""Orbit classes of a fibre in shear, read from its shape (Sec. 1.2, Fig. 1.7; issue 16).

Forgacs, Robertson and Mason's classes, as the thesis describes them (Sec. 1.2):

- I rigid rotation: the fibre stays straight;
- II springy rotation: it bends in the compressional quadrant and straightens again;
- III flexible rotation: "one or both ends of the fibre bend inward", as a *loop turn* (both
  ends, an S-shape, point-symmetric) or a *snake turn* (one end leads, asymmetric);
- IV complex orbit: it goes on turning "without straightening at any point".

The thesis's own words for Series 3 split the loop turns by how far the fibre still stands
up across the flow (its profile, Fig. 3.23): 3(c) a loop turn, 3(d) a "more compact loop
turn", 3(e) "dominated by fibre deformation, almost no rigid body motion".

Becker and Shelley's buckling shapes, from the curvature of the most shortened shape: C (one
sign, the first mode), S (one sign change, the second), higher (more).

The evidence is what the kernels keep (``fibrerun.kernels.guard``): the largest chord
deflection, the chord deflection at each quarter-turn crossing, the profile, and the most
shortened shape of the run. Lengths in fibre lengths.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.polynomial import legendre

STRAIGHT = 0.02
"""A fibre is straight while no element centre lies farther than this from its chord (fibre lengths)."""

ENDS_IN_DEG = 45.0
"""An end has bent inward once its bond points more across the chord than along it."""

POINT_SYMMETRIC = 0.75
"""A turn is symmetric (a loop, not a snake) when at least this fraction of its curvature's
square is odd about the middle: 1 for a point-symmetric S, 1/2 for a bend at one end only
(whatever its form), 0 for a C."""

COMPACT_PROFILE_PCT = 50.0
"""A loop turn is compact when the fibre never spans half its length across the flow."""

DEFORMATION_PROFILE_PCT = 25.0
"""... and deformation dominated when it never spans a quarter: almost no rigid rotation."""

SIGNIFICANT_CURVATURE = 0.1
"""Curvature below this fraction of its largest is not counted for sign changes."""

STRAIGHT_TURN = 1e-12
"""Turning angles (radians) at or below this at every element: a straight shape, no curvature to read."""

LEGENDRE_DEGREE = 6

CLASSES = (
    "I rigid",
    "II springy",
    "III loop turn",
    "III compact loop",
    "III deformation dominated",
    "III snake turn",
    "IV complex",
)
BUCKLING_SHAPES = ("none", "C", "S", "higher")


@dataclass(frozen=True)
class ShapeEvidence:
    """What one shape says (its element centres, in any length unit)."""

    shortening: float  # 1 - end-to-end / contour
    end_turn_deg: float  # the larger angle between an end bond and the chord
    sign_changes: int  # of the significant curvature along the fibre
    mode: int  # the Legendre degree holding most of the curvature's square
    odd_fraction: float  # of the curvature's square, odd about the middle (1: an S, 0: a C)


def curvature(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Signed turning angles (radians) at the N - 2 interior elements, counter-clockwise
    positive, in the x-y plane (the shear plane; a 3-D shape is read in projection)."""
    bx, by = np.diff(x), np.diff(y)
    return np.arctan2(bx[:-1] * by[1:] - by[:-1] * bx[1:], bx[:-1] * bx[1:] + by[:-1] * by[1:])


def shape_evidence(x: np.ndarray, y: np.ndarray, z: np.ndarray | None = None) -> ShapeEvidence:
    """The evidence of one shape (centres of N >= 3 elements)."""
    r = np.stack([x, y, np.zeros_like(x) if z is None else z], axis=1)
    bonds = np.diff(r, axis=0)
    lengths = np.linalg.norm(bonds, axis=1)
    chord = r[-1] - r[0]
    chord_length = float(np.linalg.norm(chord))
    shortening = 1.0 - chord_length / float(lengths.sum())
    # the angle of each end bond from the chord, from its sine and cosine (acos loses it near 0)
    end_turn = math.degrees(
        max(math.atan2(float(np.linalg.norm(np.cross(e, chord))), float(e @ chord)) for e in (bonds[0], bonds[-1]))
    )
    kappa = curvature(x, y)
    largest = float(np.abs(kappa).max()) if kappa.size else 0.0
    if largest <= STRAIGHT_TURN:
        return ShapeEvidence(shortening, end_turn, 0, 0, 0.0)
    significant = kappa[np.abs(kappa) >= SIGNIFICANT_CURVATURE * largest]
    sign_changes = int(np.count_nonzero(np.diff(np.sign(significant))))
    odd = 0.5 * (kappa - kappa[::-1])
    s = np.cumsum(lengths)[:-1]
    s = 2.0 * (s - s[0]) / (s[-1] - s[0]) - 1.0 if s.size > 1 else np.zeros(1)
    degree = min(LEGENDRE_DEGREE, kappa.size - 1)
    coefficients = legendre.legfit(s, kappa, degree)
    power = coefficients**2 * 2.0 / (2.0 * np.arange(degree + 1) + 1.0)
    return ShapeEvidence(
        shortening, end_turn, sign_changes, int(np.argmax(power)), float(np.sum(odd**2) / np.sum(kappa**2))
    )


def buckling_shape(max_deflection: float, shape: ShapeEvidence) -> str:
    """Becker and Shelley's shape of the most shortened moment: none (straight), C, S, higher."""
    if max_deflection < STRAIGHT:
        return "none"
    return BUCKLING_SHAPES[1 + min(shape.sign_changes, 2)]


def orbit_class(
    max_deflection: float, crossing_deflections: list[float], profile_pct: float, shape: ShapeEvidence
) -> str | None:
    """The orbit class (``CLASSES``) of a run, from its largest chord deflection, its chord
    deflection at each quarter-turn crossing, its largest profile (% of its length across the
    flow) and its most shortened shape; None before two crossings (half a turn), too little
    to tell."""
    if len(crossing_deflections) < 2:
        return None
    if max_deflection < STRAIGHT:
        return "I rigid"
    if min(crossing_deflections) >= STRAIGHT:
        return "IV complex"
    if shape.end_turn_deg <= ENDS_IN_DEG:
        return "II springy"
    if shape.odd_fraction < POINT_SYMMETRIC:
        return "III snake turn"
    if profile_pct < DEFORMATION_PROFILE_PCT:
        return "III deformation dominated"
    if profile_pct < COMPACT_PROFILE_PCT:
        return "III compact loop"
    return "III loop turn"


def class_decided(turned_deg: float, deflection: float) -> bool:
    """Whether a run from a straight start has decided its orbit class: it has turned half a
    turn (through one whole compressional quadrant's worth of orientations) and is straight
    again (chord deflection below ``STRAIGHT``, fibre lengths).

    Why that decides it: the chain model and U = G y are unchanged by the half turn r -> -r,
    so a fibre straight again at orientation phi repeats, turned by 180 degrees, what it did
    from orientation phi - 180, where it was straight too (the start, or its first extensional
    quadrant); what follows repeats the evidence already gathered, to within ``STRAIGHT`` and
    the difference between starting from rest and from the steady tumble (a class boundary may
    fall between the two: 2 of 200 runs of the README's sweep). A fibre that never straightens
    (IV complex) is never decided early.
    """
    return turned_deg >= 180.0 and deflection < STRAIGHT
