"""Reading an aero map: bilinear interpolation in front and rear ride height.

Pure functions on :class:`~fst_drake.vehicle.aero_def.AeroMapDef`, used by the
aero force system and by the checks of the aero file.
"""

from __future__ import annotations

import bisect


def _cell(axis: list[float], x: float) -> tuple[int, float]:
    """Index of the grid cell holding ``x`` and the fraction across it (held at the edges)."""
    if x <= axis[0]:
        return 0, 0.0
    if x >= axis[-1]:
        return len(axis) - 2, 1.0
    i = min(bisect.bisect_right(axis, x) - 1, len(axis) - 2)
    return i, (x - axis[i]) / (axis[i + 1] - axis[i])


def bilinear(xs: list[float], ys: list[float], table: list[list[float]], x: float, y: float) -> float:
    """``table[i][j]`` at (xs[i], ys[j]), interpolated at (x, y); held outside the grid."""
    i, tx = _cell(xs, x)
    j, ty = _cell(ys, y)
    a = table[i][j] + ty * (table[i][j + 1] - table[i][j])
    b = table[i + 1][j] + ty * (table[i + 1][j + 1] - table[i + 1][j])
    return a + tx * (b - a)


def map_coefficients(m, front_ride_height_m: float, rear_ride_height_m: float) -> tuple[float, float, float]:
    """(CL A, CD A, front share of downforce) at these ride heights (m)."""
    xs, ys = m.front_ride_height_m, m.rear_ride_height_m
    return (
        bilinear(xs, ys, m.cla_m2, front_ride_height_m, rear_ride_height_m),
        bilinear(xs, ys, m.cda_m2, front_ride_height_m, rear_ride_height_m),
        bilinear(xs, ys, m.front_share, front_ride_height_m, rear_ride_height_m),
    )
