"""Motor-and-inverter efficiency against torque and speed, and the accumulator power cap with it.

:class:`EfficiencyMap` evaluates a :class:`~fst_drake.vehicle.motor_map_def.EfficiencyMapDef`
bilinearly (held at the grid's edges, the same for motoring and generating).
With a map the electrical power is no longer proportional to the torque, so
:func:`apply_power_cap_mapped` finds the torque scale that meets a power limit
by a bracketing root search rather than the one division the constant
efficiency allows (:func:`fst_drake.forces.powertrain.apply_power_cap`, which
hands over to it when its efficiency is a map).
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Callable

from fst_drake.vehicle.motor_map_def import EfficiencyMapDef
from fst_drake.vehicle.powertrain_def import RPM_TO_RADPS

# The power-limit search stops when the drawn power is within this fraction of the limit (below it).
POWER_TOLERANCE = 1e-9


class EfficiencyMap:
    """``eta(torque_Nm, speed_radps)`` of one motor with its inverter, from a torque x speed grid."""

    def __init__(self, d: EfficiencyMapDef):
        self._t = [float(v) for v in d.torque_Nm]
        self._w = [float(v) * RPM_TO_RADPS for v in d.speed_rpm]
        self._eta = [[float(v) for v in row] for row in d.efficiency]

    @staticmethod
    def _cell(axis: list[float], x: float) -> tuple[int, float]:
        """Index of the grid interval holding x, and x's fraction across it (clamped to the grid)."""
        if x <= axis[0]:
            return 0, 0.0
        if x >= axis[-1]:
            return len(axis) - 2, 1.0
        i = bisect_right(axis, x) - 1
        return i, (x - axis[i]) / (axis[i + 1] - axis[i])

    def __call__(self, torque_Nm: float, speed_radps: float) -> float:
        i, u = self._cell(self._t, abs(torque_Nm))
        j, v = self._cell(self._w, abs(speed_radps))
        e = self._eta
        return (1.0 - u) * ((1.0 - v) * e[i][j] + v * e[i][j + 1]) + u * ((1.0 - v) * e[i + 1][j] + v * e[i + 1][j + 1])


def electrical_power_mapped(torque_Nm: float, speed_radps: float, eta: Callable[[float, float], float]) -> float:
    """Power (W) one motor draws from the accumulator at this efficiency; negative when generating."""
    p = torque_Nm * speed_radps
    return p / eta(torque_Nm, speed_radps) if p >= 0.0 else p * eta(torque_Nm, speed_radps)


def _scale_for(power_of_scale: Callable[[float], float], target: float) -> float:
    """The largest s in [0, 1] with ``power_of_scale(s) <= target``, for a power rising with s.

    Regula falsi with the Illinois step (it keeps a bracket, so it cannot
    diverge); the answer is the bracket's low end, so the power never exceeds
    the target.
    """
    lo, hi = 0.0, 1.0
    f_lo, f_hi = power_of_scale(lo) - target, power_of_scale(hi) - target
    if f_hi <= 0.0:
        return 1.0
    if f_lo >= 0.0:
        return 0.0
    tol = POWER_TOLERANCE * max(1.0, abs(target))
    side = 0
    for _ in range(60):
        s = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        f = power_of_scale(s) - target
        if f <= 0.0:
            lo, f_lo = s, f
            if -f <= tol:
                break
            if side == -1:
                f_hi *= 0.5
            side = -1
        else:
            hi, f_hi = s, f
            if side == 1:
                f_lo *= 0.5
            side = 1
    return lo


def apply_power_cap_mapped(
    t_left: float,
    t_right: float,
    w_left: float,
    w_right: float,
    eta: Callable[[float, float], float],
    limit_W: float,
    regen_limit_W: float,
) -> tuple[float, float, float, float]:
    """:func:`~fst_drake.forces.powertrain.apply_power_cap` for an efficiency map (two motors).

    Returns ``(t_left, t_right, battery_power_W, scale)``; see :func:`apply_power_cap_mapped_n`.
    """
    (t_l, t_r), p, scale = apply_power_cap_mapped_n([t_left, t_right], [w_left, w_right], eta, limit_W, regen_limit_W)
    return t_l, t_r, p, scale


def apply_power_cap_mapped_n(
    torques: list[float],
    speeds: list[float],
    eta: Callable[[float, float], float],
    limit_W: float,
    regen_limit_W: float,
) -> tuple[list[float], float, float]:
    """:func:`~fst_drake.forces.powertrain.apply_power_cap_n` for an efficiency map, any number of motors.

    The same rule: motoring torques share one scale so the net draw meets
    ``limit_W``; generating torques share one scale so the net feed meets
    ``regen_limit_W``. Returns ``(torques, battery_power_W, scale)``.
    """
    torques = list(torques)
    speeds = list(speeds)
    n = len(torques)
    powers = [electrical_power_mapped(t, w, eta) for t, w in zip(torques, speeds)]
    motoring = [p > 0.0 for p in powers]
    generating = [p < 0.0 for p in powers]
    p_draw = sum(p for p, m in zip(powers, motoring) if m)
    p_feed = sum(p for p, g in zip(powers, generating) if g)  # <= 0

    def scaled(mask: list[bool], s: float) -> float:
        return sum(electrical_power_mapped(s * t, w, eta) for t, w, m in zip(torques, speeds, mask) if m)

    scale = 1.0
    if p_draw + p_feed > limit_W and p_draw > 0.0:
        scale = _scale_for(lambda s: scaled(motoring, s), limit_W - p_feed)
        for i in range(n):
            if motoring[i]:
                torques[i] *= scale
                powers[i] = electrical_power_mapped(torques[i], speeds[i], eta)
        p_draw = scaled(motoring, 1.0)
    if p_draw + p_feed < -regen_limit_W and p_feed < 0.0:
        s_regen = _scale_for(lambda s: -scaled(generating, s), regen_limit_W + p_draw)
        for i in range(n):
            if generating[i]:
                torques[i] *= s_regen
                powers[i] = electrical_power_mapped(torques[i], speeds[i], eta)
    return torques, sum(powers), scale
