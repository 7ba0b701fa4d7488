"""The FS acceleration event: 75 m from a standing start.

The car is staged with its timing point (the nose) 0.30 m behind the start
line at world x = 0 and launched at full throttle, with the path follower
holding it on the lane's centre line (y = 0). The time runs from the start
line to the finish line, as the timing beams see the nose cross them.
"""

import copy
import dataclasses as dc
import math

import numpy as np

from fst_drake.driver.path import Path as DriverPath
from fst_drake.events import energy_plots
from fst_drake.events import plots as event_plots
from fst_drake.events.base import BIG_CONE, CONE_ORANGE, Band, Cone, Event, GroundLayout
from fst_drake.events.common import ch_at, channel, closed_loop, driver_def, make_driver_system, straight_lane
from fst_drake.events.initial import start_settled
from fst_drake.events.timing import G, first_crossing
from fst_drake.forces.battery import energy_summary
from fst_drake.vehicle.yaml_io import optional, positive

# The braking zone drawn past the run-out (not simulated), m.
BRAKING_ZONE_M = 30.0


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


def _origin_x(a) -> float:
    """World x of the vehicle origin (front axle) at the start."""
    return -a.staging_m - a.timing_point_x_m


def adjust_vehicle(scenario, vehicle):
    """The launch and traction control is the acceleration event's setting."""
    if vehicle.powertrain is None:
        return vehicle
    v = copy.copy(vehicle)
    v.powertrain = copy.deepcopy(vehicle.powertrain)
    v.powertrain.traction_control.enabled = bool(scenario.acceleration.launch_control)
    return v


def make_driver(scenario, vehicle, car):
    a = scenario.acceleration
    d = driver_def(
        scenario,
        throttle=channel("time", table=[[0.0, 0.0], [0.05, 1.0]]),
        brake=channel("constant", 0.0),
        steering=channel("closed_loop"),
    )
    d = closed_loop(d, path=True)
    path = DriverPath.line((_origin_x(a) - 5.0, 0.0), (a.length_m + a.run_out_m + 60.0, 0.0), spacing_m=1.0)
    return make_driver_system(vehicle, car.layout, d, path=path)


def initialize(scenario, cd, context) -> None:
    start_settled(scenario, cd, context, position_xy=(_origin_x(scenario.acceleration), 0.0))


def _timing_x(x_cg, yaw, a):
    return x_cg + a.timing_point_x_m * np.cos(yaw)


def make_stop_condition(scenario, cd):
    a = scenario.acceleration
    lay = cd.car.layout

    def stop(t, x, context):
        q = x[lay.chassis_q]
        yaw = math.atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] ** 2 + q[3] ** 2))
        px, py = q[4], q[5]
        if abs(py) > a.lane_width_m / 2:
            return ("off_track", f"left the {a.lane_width_m} m lane at t = {t:.2f} s (y = {py:.2f} m)")
        if px + a.timing_point_x_m * math.cos(yaw) > a.length_m + a.run_out_m:
            return ("ok", "past the finish line")
        return None

    return stop


def results(run) -> dict:
    a = run.scenario.acceleration
    t = ch_at(run, "time_s")
    s = _timing_x(ch_at(run, "x_m"), ch_at(run, "yaw_rad"), a)
    v = ch_at(run, "speed_mps")
    t0 = first_crossing(t, s, 0.0)
    t1 = first_crossing(t, s, a.length_m)
    t100 = first_crossing(t, v, 100.0 / 3.6)
    # Peak acceleration over a 50 ms moving mean: the raw signal carries the
    # suspension's and the tires' high-frequency motion.
    ax = ch_at(run, "ax_mps2")
    n = max(1, int(round(0.05 * run.scenario.output.sample_rate_hz)))
    ax_smooth = np.convolve(ax, np.ones(n) / n, mode="same") if len(ax) >= n else ax
    return {
        "time_s": None if t0 is None or t1 is None else t1 - t0,
        "speed_at_finish_kmh": None if t1 is None else float(np.interp(t1, t, v)) * 3.6,
        "time_0_100_kmh_s": t100,
        "peak_ax_g": float(np.max(ax_smooth)) / G if len(ax) else None,
        "start_line_time_s": t0,
        "finish_line_time_s": t1,
        "max_lateral_offset_m": float(np.max(np.abs(ch_at(run, "y_m")))),
        # The whole run's energy, from the standing start to the end of the run-out.
        **energy_summary(run.channels),
    }


def layout(a: AccelerationDef) -> GroundLayout:
    """The lane, the start line at x = 0 and the finish line ``length_m`` on, with their timing cones."""
    lay = GroundLayout("acceleration")
    straight_lane(lay, -5.0, a.length_m + a.run_out_m + BRAKING_ZONE_M, a.lane_width_m)
    w2 = a.lane_width_m / 2.0
    for name, x in (("start", 0.0), ("finish", a.length_m)):
        lay.bands.append(Band(f"{name}_line", np.array([[x, -w2], [x, w2]]), width=0.15))
        lay.cones += [
            Cone(f"{name}_left", x, w2 + 0.6, CONE_ORANGE, BIG_CONE),
            Cone(f"{name}_right", x, -w2 - 0.6, CONE_ORANGE, BIG_CONE),
        ]
    lay.pad = (-10.0, a.length_m + a.run_out_m + BRAKING_ZONE_M + 5.0, -w2 - 4.0, w2 + 4.0)
    lay.notes = {"start_line_x": 0.0, "finish_line_x": a.length_m}
    return lay


def plots(run, folder) -> None:
    res = run.results if getattr(run, "results", None) else results(run)
    t0, t1 = res.get("start_line_time_s"), res.get("finish_line_time_s")
    windows = [(t0, t1, f"timed 75 m: {res['time_s']:.3f} s")] if t0 is not None and t1 is not None else []
    event_plots.standard(run, folder, windows=windows, title="acceleration")
    title = f"acceleration: {res['time_s']:.3f} s" if res.get("time_s") is not None else "acceleration"
    event_plots.track(run, folder, layout(run.scenario.acceleration), title=title)
    energy_plots.battery(run, folder, title="acceleration")


class Acceleration(Event):
    """FS acceleration (this module's functions, bound to the event contract)."""

    name = "acceleration"
    title = "acceleration"
    settings = AccelerationDef
    adjust_vehicle = staticmethod(adjust_vehicle)
    make_driver = staticmethod(make_driver)
    initialize = staticmethod(initialize)
    make_stop_condition = staticmethod(make_stop_condition)
    results = staticmethod(results)
    plots = staticmethod(plots)
    layout = staticmethod(layout)


EVENT = Acceleration()
