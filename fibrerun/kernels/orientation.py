"""Orientation of the end-to-end vector and its quarter-turn crossings, step by step.

phi is the angle of the vector from element 1 to element N, clockwise from +y (Fig. 1.5),
unwrapped. Rather than an ``atan2`` every step, the tracker counts quarter turns: the
vector crosses the boundary at phi = 90 k degrees when its cross product with that
boundary's direction changes sign. The crossing time is interpolated linearly inside the
step, so t90, t180, ... are resolved to the time step, not to the recording interval.
"""

from __future__ import annotations

import math

from fibrerun._jit import inlined_kernel


@inlined_kernel
def boundary_direction(k):
    """Unit vector at phi = 90 k degrees (clockwise from +y), for any integer k."""
    r = k % 4
    if r == 0:
        return 0.0, 1.0
    if r == 1:
        return 1.0, 0.0
    if r == 2:
        return 0.0, -1.0
    return -1.0, 0.0


@inlined_kernel
def unwrapped_orientation(ex, ey, quarters):
    """phi in degrees of the vector (ex, ey), given that it has made ``quarters`` turns."""
    bx, by = boundary_direction(quarters)
    past = math.atan2(by * ex - bx * ey, bx * ex + by * ey)
    return 90.0 * quarters + math.degrees(past)


@inlined_kernel
def quarter_passed(ex, ey, q):
    """+1 when the vector (ex, ey), q quarter turns on, has reached the boundary at
    phi = 90 (q + 1) degrees; -1 when it is back behind the one at 90 q; else 0."""
    bx, by = boundary_direction(q + 1)
    if bx * ey - by * ex <= 0.0 and bx * ex + by * ey > 0.0:
        return 1
    bx, by = boundary_direction(q)
    if bx * ey - by * ex > 0.0 and bx * ex + by * ey > 0.0:
        return -1
    return 0


@inlined_kernel
def track_quarters(ex, ey, t, dt, orient, counters, crossing_t):
    """Update the quarter count for the new end-to-end vector (ex, ey) at time t.

    ``orient`` holds the previous vector, ``counters[1]`` the quarter count, and
    ``crossing_t[k-1]`` the first time phi reached 90 k degrees (NaN until then). Returns
    k when this step first reached 90 k degrees, else 0. A backward passage lowers the
    count, so a fibre that turns back is not counted twice.
    """
    q = counters[1]
    first = 0
    passed = quarter_passed(ex, ey, q)
    if passed > 0:
        bx, by = boundary_direction(q + 1)
        s_now = bx * ey - by * ex
        s_prev = bx * orient[1] - by * orient[0]
        frac = s_prev / (s_prev - s_now) if s_prev > s_now else 1.0
        q += 1
        if 1 <= q <= crossing_t.size and math.isnan(crossing_t[q - 1]):
            crossing_t[q - 1] = t - dt + frac * dt
            first = q
    elif passed < 0:
        q -= 1
    counters[1] = q
    orient[0] = ex
    orient[1] = ey
    return first
