"""Event result calculations on sampled trajectories: line crossings, laps, responses.

Pure functions of arrays, so each is tested on constructed trajectories with
known answers. Crossing times are interpolated linearly between samples.
"""

from __future__ import annotations

import math

import numpy as np

from fst_drake.constants import G  # noqa: F401 (re-exported: results quoted in g)


def first_crossing(t: np.ndarray, s: np.ndarray, level: float, start: int = 0) -> float | None:
    """The first time at or after sample ``start`` when ``s`` rises through ``level``."""
    t = np.asarray(t, float)
    s = np.asarray(s, float)
    for i in range(max(start, 1), len(s)):
        if s[i - 1] < level <= s[i]:
            f = (level - s[i - 1]) / (s[i] - s[i - 1])
            return float(t[i - 1] + f * (t[i] - t[i - 1]))
    return None


def segment_crossings(t, x, y, a, b) -> list[float]:
    """Times at which the path (x(t), y(t)) crosses the segment a-b (either way)."""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    d = b - a
    n = np.array([-d[1], d[0]])
    side = (np.asarray(x) - a[0]) * n[0] + (np.asarray(y) - a[1]) * n[1]
    out = []
    for i in range(1, len(side)):
        if side[i - 1] == 0.0 or side[i - 1] * side[i] < 0.0:
            f = side[i - 1] / (side[i - 1] - side[i]) if side[i - 1] != side[i] else 0.0
            px = x[i - 1] + f * (x[i] - x[i - 1])
            py = y[i - 1] + f * (y[i] - y[i - 1])
            u = ((px - a[0]) * d[0] + (py - a[1]) * d[1]) / float(d @ d)
            if 0.0 <= u <= 1.0:
                out.append(float(t[i - 1] + f * (t[i] - t[i - 1])))
    return out


def skidpad_lateral_g(lap_time_s: float, D_m: float = 17.10, k: float = 2.012) -> float:
    """The rule book's lateral acceleration from a skid pad lap time: k D / t^2 (in g)."""
    return k * D_m / lap_time_s**2


def step_response(t: np.ndarray, y: np.ndarray, t_step: float, settle_window_s: float = 0.5) -> dict:
    """Rise time (10-90 %), overshoot (%) and steady value of a step response.

    The steady value is the mean over the last ``settle_window_s`` of the record;
    the response is measured from its value at ``t_step``.
    """
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    y0 = float(np.interp(t_step, t, y))
    tail = t >= t[-1] - settle_window_s
    y_ss = float(np.mean(y[tail]))
    dy = y_ss - y0
    if abs(dy) < 1e-12:
        return {"rise_time_s": None, "overshoot_pct": None, "steady_value": y_ss}
    after = t >= t_step
    ta, ya = t[after], (y[after] - y0) / dy
    t10 = first_crossing(ta, ya, 0.1)
    t90 = first_crossing(ta, ya, 0.9)
    rise = None if t10 is None or t90 is None else t90 - t10
    overshoot = max(0.0, (float(np.max(ya)) - 1.0) * 100.0)
    return {"rise_time_s": rise, "overshoot_pct": overshoot, "steady_value": y_ss}


def understeer_gradient(
    ay_mps2: np.ndarray, steer_rad: np.ndarray, wheelbase_m: float, radius_m: float, ay_max_g: float = 0.5
) -> dict:
    """Understeer gradient (deg/g) from a constant-radius test.

    delta = L / R + K a_y (SAE J266 / ISO 4138 constant radius): the slope of a
    steer angle against lateral acceleration, fitted in the linear range
    |a_y| <= ay_max_g. By ISO 4138 ``steer_rad`` is the steering-wheel angle over
    the overall steering ratio (it includes the compliance steer and the column's
    twist); the mean front road-wheel angle gives the road-wheel figure, which
    leaves them out. On a constant radius the Ackermann angle L / R is a
    constant, so subtracting it moves only the intercept: ``fit_intercept_deg``
    is the steer at a_y = 0 (L / R for a linear car), ``fit_range_g`` the a_y
    range actually fitted.
    """
    ay_g = np.asarray(ay_mps2, float) / G
    delta = np.asarray(steer_rad, float)
    m = np.abs(ay_g) <= ay_max_g
    if np.count_nonzero(m) < 5:
        return {"understeer_gradient_deg_per_g": None}
    K, c = np.polyfit(ay_g[m], np.degrees(delta[m]), 1)
    return {
        "understeer_gradient_deg_per_g": float(K),
        "ackermann_steer_deg": float(math.degrees(wheelbase_m / radius_m)),
        "fit_intercept_deg": float(c),
        "fit_range_g": [float(np.min(ay_g[m])), float(np.max(ay_g[m]))],
    }
