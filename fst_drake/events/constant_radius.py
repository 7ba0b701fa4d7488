"""Constant-radius test: speed ramped slowly on a fixed circle, giving the understeer gradient.

The path follower holds the car on a left-hand circle of ``radius_m`` while
the speed target rises linearly from ``speed_start_mps`` to ``speed_end_mps``
over ``ramp_s`` (quasi-steady). The understeer gradient is the slope of the
mean front road-wheel steer against lateral acceleration (delta = L/R + K a_y,
ISO 4138 / SAE J266), fitted up to ``fit_max_g``.
"""

from __future__ import annotations

import math

import numpy as np

from fst_drake.driver.config import SpeedTargetDef
from fst_drake.driver.path import Path as DriverPath
from fst_drake.events import plots as event_plots
from fst_drake.events.common import ch_at, channel, closed_loop, driver_def, make_driver_system, wheelbase
from fst_drake.events.initial import start_settled
from fst_drake.events.timing import G, understeer_gradient


def make_driver(scenario, vehicle, car):
    cr = scenario.constant_radius
    d = driver_def(scenario, throttle=channel("closed_loop"), brake=channel("closed_loop"),
                   steering=channel("closed_loop"))
    target = SpeedTargetDef(mode="time", table=[[0.0, cr.speed_start_mps], [2.0, cr.speed_start_mps],
                                                [2.0 + cr.ramp_s, cr.speed_end_mps]])
    d = closed_loop(d, target=target, path=True)
    laps = (cr.speed_end_mps * (cr.ramp_s + 5.0)) / (2 * math.pi * cr.radius_m) + 1.0
    path = DriverPath.from_segments((0.0, 0.0), 0.0, [("arc", cr.radius_m, 2.0 * math.pi * laps)], spacing_m=0.5)
    return make_driver_system(vehicle, car.layout, d, path=path)


def initialize(scenario, cd, context) -> None:
    start_settled(scenario, cd, context, speed=scenario.constant_radius.speed_start_mps)


def make_stop_condition(scenario, cd):
    cr = scenario.constant_radius
    lay = cd.car.layout

    def stop(t, x):
        px, py = x[lay.chassis_q[4]], x[lay.chassis_q[5]]
        off = abs(math.hypot(px, py - cr.radius_m) - cr.radius_m)
        if off > 3.0:
            # Past the limit the car runs wide: the end of the test, not a failure.
            return ("ok", f"ran wide at t = {t:.2f} s (limit reached)")
        return None

    return stop


def results(run) -> dict:
    cr = run.scenario.constant_radius
    t = ch_at(run, "time_s")
    steer = 0.5 * (ch_at(run, "fl_steer_rad") + ch_at(run, "fr_steer_rad"))
    # Lateral acceleration of the path: v^2 / R, steadier than the chassis
    # accelerometer and what ISO 4138 uses for a constant-radius test.
    v = ch_at(run, "speed_mps")
    ay = v * v / cr.radius_m
    ramp = t >= 2.5
    out = understeer_gradient(ay[ramp], steer[ramp], wheelbase(run.vehicle), cr.radius_m, cr.fit_max_g)
    out["max_lateral_g"] = float(np.max(np.abs(ch_at(run, "ay_mps2")))) / G
    return out


def plots(run, folder) -> None:
    event_plots.standard(run, folder)
    cr = run.scenario.constant_radius
    v = ch_at(run, "speed_mps")
    steer = 0.5 * (ch_at(run, "fl_steer_rad") + ch_at(run, "fr_steer_rad"))
    fig, ax = event_plots.figure(6, 4)
    ax.plot(v * v / cr.radius_m / G, np.degrees(steer), ".", ms=2)
    ax.axhline(math.degrees(wheelbase(run.vehicle) / cr.radius_m), color="k", lw=0.8, label="Ackermann L/R")
    ax.set_xlabel("lateral acceleration v^2/R [g]")
    ax.set_ylabel("mean front road-wheel steer [deg]")
    ax.legend()
    ax.grid(True, alpha=0.3)
    event_plots.save(fig, folder / "steer_vs_lateral_acceleration.png")
