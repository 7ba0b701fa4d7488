"""The FS acceleration event: 75 m from a standing start.

The car is staged with its timing point (the nose) 0.30 m behind the start
line at world x = 0 and launched at full throttle, with the path follower
holding it on the lane's centre line (y = 0). The time runs from the start
line to the finish line, as the timing beams see the nose cross them.
"""

from __future__ import annotations

import copy
import math

import numpy as np

from fst_drake.driver.path import Path as DriverPath
from fst_drake.events import plots as event_plots
from fst_drake.events.common import ch_at, channel, closed_loop, driver_def, make_driver_system
from fst_drake.events.initial import start_settled
from fst_drake.events.timing import G, first_crossing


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
    d = driver_def(scenario,
                   throttle=channel("time", table=[[0.0, 0.0], [0.05, 1.0]]),
                   brake=channel("constant", 0.0),
                   steering=channel("closed_loop"))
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

    def stop(t, x):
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
    }


def plots_layout(a):
    w = a.lane_width_m / 2
    x0, x1 = -5.0, a.length_m + 10.0
    lines = [([x0, x1], [w, w]), ([x0, x1], [-w, -w]), ([0, 0], [-w, w]), ([a.length_m, a.length_m], [-w, w])]
    xs = np.arange(0.0, a.length_m + 0.1, 5.0)
    cones = np.concatenate([np.column_stack([xs, np.full_like(xs, w)]), np.column_stack([xs, np.full_like(xs, -w)])])
    return lines, cones


def plots(run, folder) -> None:
    res = run.results if getattr(run, "results", None) else results(run)
    t0, t1 = res.get("start_line_time_s"), res.get("finish_line_time_s")
    windows = [(t0, t1, f"timed 75 m: {res['time_s']:.3f} s")] if t0 is not None and t1 is not None else []
    event_plots.standard(run, folder, windows=windows, title="acceleration")
    lines, cones = plots_layout(run.scenario.acceleration)
    event_plots.track(run, folder, lines, cones, title="acceleration")
