"""Scenario files: what to simulate, loaded into typed dataclasses.

A scenario names its event and its settings; ``--set KEY=VALUE`` on the command
line overrides any key (dotted paths into the file) before the file is checked.
"""

import dataclasses as dc
from pathlib import Path
from typing import Optional

from fst_drake.driver.config import DriverDef
from fst_drake.driver.config import validate as validate_driver
from fst_drake.errors import InputError
from fst_drake.vehicle.yaml_io import apply_overrides, load_typed, nonnegative, number, optional, positive, read_yaml

EVENTS = ("static", "acceleration", "braking", "skidpad", "constant_radius", "step_steer")


@dc.dataclass
class RoadDef:
    # Scale on the tires' friction (LMUX, LMUY): 1 dry, about 0.6-0.7 on a wet pad.
    friction_scale: float = positive(1.0, optional=True)


@dc.dataclass
class OutputDef:
    # Rows per second in timeseries.csv (the plant is stepped at 1 / time_step).
    sample_rate_hz: float = positive(200.0, unit="Hz", optional=True)
    # Keep the tire channels and drive torques of every plant step in memory
    # (RunData.full_tire_rows, full_drive_torques) for free-body checks; always
    # on for a rigid-link run, whose link loads need them.
    full_rate_loads: bool = optional(False)


@dc.dataclass
class StaticDef:
    # Settle until every velocity is below this, or until duration.
    settle_speed_tol: float = positive(1e-3, unit="m/s or rad/s", optional=True)
    min_time: float = positive(1.0, unit="s", optional=True)


@dc.dataclass
class AccelerationDef:
    """FS acceleration: 75 m from a standing start (FSAE D.10 / FS rules)."""

    length_m: float = positive(75.0, unit="m", optional=True)
    staging_m: float = positive(0.30, unit="m", doc="timing point behind the start line at rest", optional=True)
    # The point that trips the timing beams: the car's nose, this far ahead of
    # the front axle (typical FS overhang; a vehicle-specific number).
    timing_point_x_m: float = optional(0.75, unit="m")
    lane_width_m: float = positive(4.9, unit="m", optional=True)
    run_out_m: float = positive(3.0, unit="m", doc="simulated past the finish line", optional=True)
    launch_control: bool = optional(True)


@dc.dataclass
class BrakingDef:
    initial_speed_kmh: float = positive(100.0, unit="km/h", optional=True)
    pedal_force_N: float = positive(700.0, unit="N", optional=True)
    pedal_ramp_s: float = positive(0.15, unit="s", doc="pedal force rise time", optional=True)
    hold_s: float = positive(1.0, unit="s", doc="at speed before the brakes go on", optional=True)
    # A wheel counts as locked when it turns slower than this fraction of the
    # car's speed while the car still moves faster than 2 m/s.
    lock_fraction: float = positive(0.1, optional=True)


@dc.dataclass
class SkidpadDef:
    """The FS figure of eight (FS rules / FSAE D.6)."""

    inner_diameter_m: float = positive(15.25, unit="m", optional=True)
    outer_diameter_m: float = positive(21.25, unit="m", optional=True)
    centre_distance_m: float = positive(18.25, unit="m", optional=True)
    entry_length_m: float = positive(12.0, unit="m", optional=True)
    exit_length_m: float = positive(10.0, unit="m", optional=True)
    # Rule-book lateral acceleration from a lap time: a_y [g] = k D / t^2.
    rule_D_m: float = positive(17.10, unit="m", optional=True)
    rule_k: float = positive(2.012, optional=True)
    # The driver finds the limit on the untimed laps: the target speed rises
    # while the car stays within this distance of the lane's centre line.
    initial_speed_mps: float = positive(9.0, unit="m/s", optional=True)
    max_offset_target_m: float = positive(0.5, unit="m", optional=True)
    speed_gain_mps_per_s: float = positive(0.25, unit="m/s^2", optional=True)
    limit_margin_mps: float = positive(0.3, unit="m/s", optional=True, doc="below the last speed that held the line")
    # The end of the timed right lap is driven this much slower, over this
    # fraction of the lap, to make the crossover to the left circle in the lane.
    crossover_slowdown: float = positive(0.08, optional=True)
    crossover_fraction: float = positive(0.2, optional=True)
    # The cones (FSAE D.6: 16 around each inner circle, 13 around each outer one), standing
    # just off the lane as the viewer draws them (fst_drake/viewer/layout.py); their bases
    # about 0.23 m across (the usual small traffic cone, an estimate). Each cone down or out
    # adds cone_penalty_s to the time (the FSAE skid pad penalty, 0.125 s).
    inner_cones: int = optional(16)
    outer_cones: int = optional(13)
    cone_offset_m: float = nonnegative(0.25, unit="m", optional=True)
    cone_base_radius_m: float = positive(0.115, unit="m", optional=True)
    cone_penalty_s: float = nonnegative(0.125, unit="s", optional=True)


@dc.dataclass
class ConstantRadiusDef:
    radius_m: float = positive(30.0, unit="m", optional=True)
    speed_start_mps: float = positive(6.0, unit="m/s", optional=True)
    speed_end_mps: float = positive(18.0, unit="m/s", optional=True)
    ramp_s: float = positive(40.0, unit="s", optional=True)
    fit_max_g: float = positive(0.6, unit="g", doc="upper end of the linear range for the fit", optional=True)


@dc.dataclass
class StepSteerDef:
    speed_kmh: float = positive(60.0, unit="km/h", optional=True)
    steering_wheel_deg: float = number(30.0, unit="deg", optional=True)
    step_time_s: float = positive(1.0, unit="s", optional=True)
    step_duration_s: float = positive(0.1, unit="s", doc="ramp time of the step (ISO 7401: < 0.15 s)")


@dc.dataclass
class Scenario:
    event: str = ""
    description: str = optional("")
    time_step: float = positive(1e-3, unit="s")
    duration: float = positive(3.0, unit="s")
    compliant_links: bool = optional(True)
    road: RoadDef = optional(RoadDef)
    output: OutputDef = optional(OutputDef)
    static: Optional[StaticDef] = optional(None)
    acceleration: Optional[AccelerationDef] = optional(None)
    braking: Optional[BrakingDef] = optional(None)
    skidpad: Optional[SkidpadDef] = optional(None)
    constant_radius: Optional[ConstantRadiusDef] = optional(None)
    step_steer: Optional[StepSteerDef] = optional(None)
    # The driver's settings; each event fills in what it needs (its path,
    # its speed target) and keeps what the file sets.
    driver: Optional[DriverDef] = optional(None)


def load_scenario(path: Path, overrides: Optional[list[str]] = None) -> Scenario:
    path = Path(path)
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise InputError(path, None, "expected a mapping of scenario fields")
    data = apply_overrides(data, [o for o in overrides or [] if not o.startswith("vehicle.")], str(path))
    scenario = load_typed(path, Scenario, data=data, display=str(path))
    if scenario.event not in EVENTS:
        raise InputError(path, "event", f"expected one of {', '.join(EVENTS)}, got {scenario.event!r}")
    if scenario.output.sample_rate_hz * scenario.time_step > 1.0 + 1e-9:
        raise InputError(path, "output.sample_rate_hz", "expected no more than one row per plant step")
    defaults = {"static": StaticDef, "acceleration": AccelerationDef, "braking": BrakingDef,
                "skidpad": SkidpadDef, "constant_radius": ConstantRadiusDef, "step_steer": StepSteerDef}
    if getattr(scenario, scenario.event) is None:
        setattr(scenario, scenario.event, defaults[scenario.event]())
    if scenario.driver is not None:
        validate_driver(scenario.driver, str(path))
    return scenario
