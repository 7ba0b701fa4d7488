"""The driver's settings as a scenario gives them under ``driver:``.

Each of the three driver inputs is a *channel* with its own mode, so open and
closed loop can be mixed (a scripted throttle with a path follower on the
steering, say):

- ``constant``: ``value`` all the time;
- ``time``: ``table`` of ``[t_s, value]`` pairs, piecewise linear, held at the ends;
- ``distance``: ``table`` of ``[distance_m, value]``, against distance travelled;
- ``closed_loop``: the steering follows ``path_follow``'s path; throttle and
  brake come from ``speed_control``'s PI on the speed error (a throttle in
  closed loop only ever drives, a brake only ever brakes, so with both in
  closed loop the pedals are never pressed together).

Values are in the channel's unit: steering-wheel angle in rad (positive turns
left), throttle pedal travel 0..1, brake pedal force in N.

Example::

    driver:
      steering: {mode: closed_loop}
      throttle: {mode: closed_loop}
      brake: {mode: closed_loop}
      speed_control: {target: {mode: constant, value_mps: 12.0}}
      path_follow:
        path:
          start: [0.0, 0.0, 0.0]
          segments: [{kind: line, length_m: 10.0}, {kind: arc, radius_m: 9.125, angle_rad: 6.2832}]

:func:`validate` raises :class:`~fst_drake.errors.InputError` naming the key.
"""

# No ``from __future__ import annotations`` in this module: Drake's
# yaml_load_typed reads the dataclass field types and needs real types, not
# the strings that import would turn them into.

import math
from dataclasses import dataclass, field
from typing import Any

from fst_drake.driver.path import Path
from fst_drake.errors import InputError
from fst_drake.vehicle.yaml_io import optional

CHANNEL_MODES = ("constant", "time", "distance", "closed_loop")
TARGET_MODES = ("constant", "time", "distance")
SEGMENT_KINDS = ("line", "arc")


def _pairs(unit: str) -> Any:
    """An optional list of [x, y] pairs with increasing x (a piecewise-linear table)."""
    return field(
        default_factory=list, metadata={"optional": True, "pairs": True, "unit": unit, "what": "a list of [x, y] pairs"}
    )


@dataclass
class InputChannelDef:
    """How one driver input is produced."""

    mode: str = "constant"
    value: float = optional(0.0)
    table: list[list[float]] = _pairs("[t_s or distance_m, value]")


@dataclass
class SpeedTargetDef:
    """The speed the speed controller follows."""

    mode: str = "constant"
    value_mps: float = optional(0.0, unit="m/s")
    table: list[list[float]] = _pairs("[t_s or distance_m, m/s]")


@dataclass
class SpeedControlDef:
    """A PI on the speed error driving throttle (command > 0) or brake (command < 0)."""

    target: SpeedTargetDef = optional(SpeedTargetDef)
    # Command (throttle travel, or -1 = full braking) per m/s of speed error.
    kp_per_mps: float = optional(0.5)
    # Command per m of integrated speed error (m/s x s).
    ki_per_m: float = optional(0.5)
    # Brake pedal force at a command of -1 (brakes.yaml: ~1.5 g at 800 N).
    brake_pedal_full_N: float = optional(1000.0, unit="N")
    # The integral only acts within this speed error (it trims drag and slopes;
    # big target changes are the proportional part's job).
    integral_band_mps: float = optional(1.0, unit="m/s")
    # At a target of (about) zero and below standstill_speed_mps the driver
    # just holds the car on the brake with this force.
    standstill_speed_mps: float = optional(0.5, unit="m/s")
    standstill_brake_N: float = optional(400.0, unit="N")


@dataclass
class SegmentDef:
    """One piece of a path built from lines and arcs."""

    kind: str = "line"
    length_m: float = optional(0.0, unit="m")  # line
    radius_m: float = optional(0.0, unit="m")  # arc
    angle_rad: float = optional(0.0, unit="rad")  # arc, positive = left turn


@dataclass
class PathDef:
    """A path: ``points`` ([[x, y], ...] in W), or ``start`` pose plus ``segments``."""

    points: list[list[float]] = optional(list)
    start: list[float] = optional(lambda: [0.0, 0.0, 0.0], unit="[x_m, y_m, heading_rad]")
    segments: list[SegmentDef] = optional(list)
    spacing_m: float = optional(0.25, unit="m")  # vertex spacing of lines and arcs


@dataclass
class PathFollowDef:
    """Pure pursuit from the rear axle with preview, plus a cross-track integral."""

    # None: the event builds the path in code and hands it to the DriverSystem.
    path: PathDef | None = optional(None)
    # Look-ahead distance = preview_distance_m + preview_time_s x speed.
    preview_distance_m: float = optional(2.5, unit="m")
    preview_time_s: float = optional(0.15, unit="s")
    # Road-wheel steer per metre-second of integrated cross-track error: removes
    # the steady offset an understeering car leaves under pure pursuit.
    ki_cross_track_rad_per_m_s: float = optional(0.1)
    # The integral only runs while the car is this close to the path, so a big
    # transient (a lane change, the start) does not wind it up.
    cross_track_integral_band_m: float = optional(0.5, unit="m")
    # Feed-forward K v^2 kappa on top of the geometric steer (rad per m/s^2).
    understeer_gradient_rad_per_mps2: float = optional(0.0)
    # The lap driver's law (fst_drake.events.lap.LapDriver; the pure pursuit above ignores these): the
    # path's curvature this far ahead is the steering feed-forward (the steering and the yaw's lag) ...
    feedforward_preview_s: float = optional(0.1, unit="s")
    # ... and the offset and course error die out as a second-order system of natural frequency
    # v / tracking_length_m (at most tracking_omega_max_radps, at least a quarter of it) and this damping.
    tracking_length_m: float = optional(4.0, unit="m")
    tracking_omega_max_radps: float = optional(3.0, unit="rad/s")
    tracking_damping: float = optional(1.0)
    # Yaw-rate feedback (the yaw rate less speed x the line's curvature), as a share of a kinematic
    # bicycle's steer for that yaw rate.
    yaw_damping: float = optional(0.5)


@dataclass
class DriverDef:
    """The driver: three input channels and the closed-loop controllers they may use."""

    update_rate_Hz: float = optional(200.0, unit="Hz")
    steering: InputChannelDef = optional(InputChannelDef)
    throttle: InputChannelDef = optional(InputChannelDef)
    brake: InputChannelDef = optional(InputChannelDef)
    speed_control: SpeedControlDef | None = optional(None)
    path_follow: PathFollowDef | None = optional(None)
    # What a driver's hands can do (the rack's own limit is the plant's).
    max_steering_wheel_rad: float = optional(2.5, unit="rad")
    max_steering_wheel_rate_radps: float = optional(8.0, unit="rad/s")


def _check_channel(ch: InputChannelDef, key: str, file: str, lo: float, hi: float) -> None:
    if ch.mode not in CHANNEL_MODES:
        raise InputError(file, f"{key}.mode", f"expected one of {', '.join(CHANNEL_MODES)}, got {ch.mode!r}")
    if ch.mode in ("time", "distance") and not ch.table:
        raise InputError(file, f"{key}.table", f"expected [x, value] pairs for mode {ch.mode}, got none")
    values = [ch.value] if ch.mode == "constant" else [p[1] for p in ch.table] if ch.mode != "closed_loop" else []
    for v in values:
        if not lo <= v <= hi:
            raise InputError(
                file,
                f"{key}.{'value' if ch.mode == 'constant' else 'table'}",
                f"expected values in [{lo:g}, {hi:g}], got {v!r}",
            )
    if ch.mode == "distance" and ch.table and ch.table[0][0] < 0.0:
        raise InputError(file, f"{key}.table", "expected distances from 0 up")


def validate(d: DriverDef, file: str, key: str = "driver") -> None:
    """Raise InputError for inconsistent or meaningless driver settings."""
    if not 1.0 <= d.update_rate_Hz <= 10000.0:
        raise InputError(file, f"{key}.update_rate_Hz", f"expected 1-10000 Hz, got {d.update_rate_Hz!r}")
    big = d.max_steering_wheel_rad
    if not 0.0 < big <= 2.0 * math.pi:
        raise InputError(file, f"{key}.max_steering_wheel_rad", f"expected (0, 2 pi] rad, got {big!r}")
    if not d.max_steering_wheel_rate_radps > 0.0:
        raise InputError(
            file,
            f"{key}.max_steering_wheel_rate_radps",
            f"expected a positive rate, got {d.max_steering_wheel_rate_radps!r}",
        )
    _check_channel(d.steering, f"{key}.steering", file, -big, big)
    _check_channel(d.throttle, f"{key}.throttle", file, 0.0, 1.0)
    _check_channel(d.brake, f"{key}.brake", file, 0.0, 5000.0)

    if d.steering.mode == "closed_loop" and d.path_follow is None:
        raise InputError(file, f"{key}.path_follow", "missing key (steering is closed_loop)")
    if "closed_loop" in (d.throttle.mode, d.brake.mode) and d.speed_control is None:
        raise InputError(file, f"{key}.speed_control", "missing key (throttle or brake is closed_loop)")

    if d.speed_control is not None:
        sc, k = d.speed_control, f"{key}.speed_control"
        if sc.target.mode not in TARGET_MODES:
            raise InputError(
                file, f"{k}.target.mode", f"expected one of {', '.join(TARGET_MODES)}, got {sc.target.mode!r}"
            )
        if sc.target.mode != "constant" and not sc.target.table:
            raise InputError(
                file, f"{k}.target.table", f"expected [x, speed] pairs for mode {sc.target.mode}, got none"
            )
        speeds = [sc.target.value_mps] if sc.target.mode == "constant" else [p[1] for p in sc.target.table]
        if any(v < 0.0 for v in speeds):
            raise InputError(file, f"{k}.target", "expected forward speeds (>= 0 m/s)")
        for name in ("kp_per_mps", "ki_per_m"):
            if getattr(sc, name) < 0.0:
                raise InputError(file, f"{k}.{name}", f"expected a gain >= 0, got {getattr(sc, name)!r}")
        for name in ("brake_pedal_full_N", "integral_band_mps", "standstill_speed_mps"):
            if not getattr(sc, name) > 0.0:
                raise InputError(file, f"{k}.{name}", f"expected a positive value, got {getattr(sc, name)!r}")
        if sc.standstill_brake_N < 0.0:
            raise InputError(file, f"{k}.standstill_brake_N", f"expected a force >= 0, got {sc.standstill_brake_N!r}")

    if d.path_follow is not None:
        pf, k = d.path_follow, f"{key}.path_follow"
        if pf.preview_distance_m <= 0.0 or pf.preview_time_s < 0.0:
            raise InputError(
                file, f"{k}.preview_distance_m", "expected a positive preview distance and a preview time >= 0"
            )
        if pf.ki_cross_track_rad_per_m_s < 0.0:
            raise InputError(file, f"{k}.ki_cross_track_rad_per_m_s", "expected a gain >= 0")
        for name in ("tracking_length_m", "tracking_omega_max_radps", "tracking_damping"):
            if not getattr(pf, name) > 0.0:
                raise InputError(file, f"{k}.{name}", f"expected a positive value, got {getattr(pf, name)!r}")
        if pf.yaw_damping < 0.0:
            raise InputError(file, f"{k}.yaw_damping", "expected a gain >= 0")
        if pf.feedforward_preview_s < 0.0:
            raise InputError(file, f"{k}.feedforward_preview_s", "expected a time >= 0")
        if not pf.cross_track_integral_band_m > 0.0:
            raise InputError(file, f"{k}.cross_track_integral_band_m", "expected a positive distance")
        if pf.path is not None:
            validate_path(pf.path, file, f"{k}.path")


def validate_path(p: PathDef, file: str, key: str) -> None:
    """Raise InputError unless the path is either points or start + segments, well formed."""
    if bool(p.points) == bool(p.segments):
        raise InputError(file, key, "expected either points or segments (exactly one)")
    if p.spacing_m <= 0.0:
        raise InputError(file, f"{key}.spacing_m", f"expected a positive spacing, got {p.spacing_m!r}")
    if p.points:
        if len(p.points) < 2:
            raise InputError(file, f"{key}.points", "expected at least 2 points")
        for i, pt in enumerate(p.points):
            if len(pt) != 2:
                raise InputError(file, f"{key}.points[{i}]", f"expected [x, y], got {len(pt)} numbers")
        return
    if len(p.start) != 3:
        raise InputError(file, f"{key}.start", f"expected [x, y, heading_rad], got {len(p.start)} numbers")
    for i, s in enumerate(p.segments):
        sk = f"{key}.segments[{i}]"
        if s.kind not in SEGMENT_KINDS:
            raise InputError(file, f"{sk}.kind", f"expected line or arc, got {s.kind!r}")
        if s.kind == "line" and not s.length_m > 0.0:
            raise InputError(file, f"{sk}.length_m", f"expected a positive length, got {s.length_m!r}")
        if s.kind == "arc":
            if not s.radius_m > 0.0:
                raise InputError(file, f"{sk}.radius_m", f"expected a positive radius, got {s.radius_m!r}")
            if s.angle_rad == 0.0:
                raise InputError(file, f"{sk}.angle_rad", "expected a non-zero angle (positive = left)")


def build_path(p: PathDef) -> Path:
    """The :class:`~fst_drake.driver.path.Path` a validated PathDef describes."""
    if p.points:
        return Path(p.points)
    segs = [("line", s.length_m) if s.kind == "line" else ("arc", s.radius_m, s.angle_rad) for s in p.segments]
    return Path.from_segments(p.start[:2], p.start[2], segs, p.spacing_m)
