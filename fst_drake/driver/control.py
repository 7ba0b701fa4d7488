"""The driver's control laws as plain functions (no Drake): speed PI, pure pursuit, limits.

:class:`~fst_drake.driver.system.DriverSystem` calls these once per driver
update; tests drive them directly on a kinematic bicycle.
"""

from __future__ import annotations

import math


def speed_pi(
    error_mps: float, integral_m: float, dt_s: float, kp: float, ki: float, lo: float, hi: float, band_mps: float
) -> tuple[float, float]:
    """One PI step on the speed error: returns (command, new integral).

    The command is in [lo, hi]: positive = throttle travel, negative = braking
    (-1 = full). Two anti-windup rules keep the integral to its job of
    trimming a steady error (drag, a slope):

    - it only runs while ``|error| < band_mps``, and is reset outside it, so a
      large change of target (full throttle, full braking) leaves nothing
      behind to unwind when the new target is reached;
    - inside the band it is frozen while the command is saturated in the
      direction the error pushes it, and its share of the command is kept in
      [lo, hi].
    """
    if abs(error_mps) >= band_mps:
        integral_m = 0.0
    else:
        u = kp * error_mps + ki * integral_m
        if not ((u >= hi and error_mps > 0.0) or (u <= lo and error_mps < 0.0)):
            integral_m += error_mps * dt_s
        if ki > 0.0:
            integral_m = max(lo / ki, min(hi / ki, integral_m))
    u = kp * error_mps + ki * integral_m
    return max(lo, min(hi, u)), integral_m


def pure_pursuit(
    rear_x: float, rear_y: float, heading_rad: float, target_x: float, target_y: float, wheelbase_m: float
) -> tuple[float, float]:
    """Road-wheel steer (rad) of a kinematic bicycle that arcs from its rear axle to the target.

    Returns ``(steer, curvature)``: the arc through the rear axle, tangent to
    the heading, that passes through the target has curvature
    ``2 sin(alpha) / d`` (alpha the target's bearing from the heading, d its
    distance); a bicycle drives it with ``atan(L kappa)``.
    """
    dx, dy = target_x - rear_x, target_y - rear_y
    d = math.hypot(dx, dy)
    if d < 1e-6:
        return 0.0, 0.0
    alpha = math.atan2(dy, dx) - heading_rad
    kappa = 2.0 * math.sin(alpha) / d
    return math.atan(wheelbase_m * kappa), kappa


def rate_limit(previous: float, desired: float, max_rate: float, dt_s: float, max_abs: float) -> float:
    """``desired`` moved towards from ``previous`` by at most ``max_rate * dt_s``, within +-max_abs."""
    step = max_rate * dt_s
    value = previous + max(-step, min(step, desired - previous))
    return max(-max_abs, min(max_abs, value))


def tracking_steer(
    lateral_m: float,
    course_error_rad: float,
    speed_mps: float,
    wheelbase_m: float,
    omega_radps: float,
    damping_ratio: float,
    min_speed_mps: float = 3.0,
) -> float:
    """Road-wheel steer (rad) that brings a point of the car back onto a path, on top of a feed-forward.

    ``lateral_m`` is the point's offset from the path (left positive), ``course_error_rad`` the
    direction of its velocity less the path's. For a kinematic bicycle steered by ``delta`` on top of
    the path's own steer, ``e'' = v^2 delta / L`` (small angles), so
    ``delta = -(L / v^2) (omega^2 e + 2 zeta omega v sin(course error))`` gives the error the dynamics
    ``e'' + 2 zeta omega e' + omega^2 e = 0``. On the path, moving along it, it asks for nothing: the
    course (not the heading, which differs from it by the car's slip angle in a turn) is compared.
    """
    v = max(abs(speed_mps), min_speed_mps)
    return -(wheelbase_m / (v * v)) * (
        omega_radps * omega_radps * lateral_m + 2.0 * damping_ratio * omega_radps * v * math.sin(course_error_rad)
    )
