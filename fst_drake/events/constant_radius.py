"""Constant-radius test: speed ramped slowly on a fixed circle, giving the understeer gradient.

The path follower holds the car on a left-hand circle of ``radius_m`` while
the speed target rises linearly from ``speed_start_mps`` to ``speed_end_mps``
over ``ramp_s`` (quasi-steady). The understeer gradient (ISO 4138) is the slope
of the steering-wheel angle over the overall steering ratio, less the Ackermann
angle L/R, against lateral acceleration, fitted up to ``fit_max_g``; the slope
of the mean front road-wheel angle (which leaves out the compliance steer and
the column's twist) is reported beside it as the road-wheel figure.
"""

import dataclasses as dc
import math

import numpy as np

from fst_drake.constants import G
from fst_drake.driver.config import SpeedTargetDef
from fst_drake.driver.path import Path as DriverPath
from fst_drake.events import plots as event_plots
from fst_drake.events.base import Band, Event, GroundLayout
from fst_drake.events.common import (
    ch_at,
    channel,
    closed_loop,
    driver_def,
    make_driver_system,
    steering_ratio_estimate,
    wheelbase,
)
from fst_drake.events.initial import start_settled
from fst_drake.events.timing import understeer_gradient
from fst_drake.output import figure, save_figure
from fst_drake.vehicle.yaml_io import positive


@dc.dataclass
class ConstantRadiusDef:
    radius_m: float = positive(30.0, unit="m", optional=True)
    speed_start_mps: float = positive(6.0, unit="m/s", optional=True)
    speed_end_mps: float = positive(18.0, unit="m/s", optional=True)
    ramp_s: float = positive(40.0, unit="s", optional=True)
    fit_max_g: float = positive(0.6, unit="g", doc="upper end of the linear range for the fit", optional=True)


def make_driver(scenario, vehicle, car):
    cr = scenario.constant_radius
    d = driver_def(
        scenario, throttle=channel("closed_loop"), brake=channel("closed_loop"), steering=channel("closed_loop")
    )
    target = SpeedTargetDef(
        mode="time", table=[[0.0, cr.speed_start_mps], [2.0, cr.speed_start_mps], [2.0 + cr.ramp_s, cr.speed_end_mps]]
    )
    d = closed_loop(d, target=target, path=True)
    laps = (cr.speed_end_mps * (cr.ramp_s + 5.0)) / (2 * math.pi * cr.radius_m) + 1.0
    path = DriverPath.from_segments((0.0, 0.0), 0.0, [("arc", cr.radius_m, 2.0 * math.pi * laps)], spacing_m=0.5)
    return make_driver_system(vehicle, car.layout, d, path=path)


def initialize(scenario, cd, context) -> None:
    start_settled(scenario, cd, context, speed=scenario.constant_radius.speed_start_mps)


def make_stop_condition(scenario, cd):
    cr = scenario.constant_radius
    lay = cd.car.layout

    def stop(t, x, context):
        px, py = x[lay.chassis_q[4]], x[lay.chassis_q[5]]
        off = abs(math.hypot(px, py - cr.radius_m) - cr.radius_m)
        if off > 3.0:
            # Past the limit the car runs wide: the end of the test, not a failure.
            return ("ok", f"ran wide at t = {t:.2f} s (limit reached)")
        return None

    return stop


def results(run) -> dict:
    """The understeer gradient by ISO 4138 (the steering-wheel angle over the overall steering
    ratio, less the Ackermann angle, against a_y) as ``understeer_gradient_deg_per_g``; the
    same fit of the mean front road-wheel angle (no compliance steer, no column twist) as
    ``road_wheel_understeer_gradient_deg_per_g``."""
    cr = run.scenario.constant_radius
    fit = _fits(run)
    iso, road = fit["iso"], fit["road"]
    out = dict(iso)
    out["steering_wheel_gradient_deg_per_g"] = (
        None if iso["understeer_gradient_deg_per_g"] is None else iso["understeer_gradient_deg_per_g"] * fit["ratio"]
    )
    out["overall_steering_ratio"] = fit["ratio"]
    out["road_wheel_understeer_gradient_deg_per_g"] = road["understeer_gradient_deg_per_g"]
    out["road_wheel_fit_intercept_deg"] = road.get("fit_intercept_deg")
    out["fit_max_g"] = cr.fit_max_g
    out["max_lateral_g"] = float(np.max(np.abs(ch_at(run, "ay_mps2")))) / G
    return out


def _fits(run) -> dict:
    """The samples and both fits: ``iso`` of steering wheel / ratio, ``road`` of the road wheels."""
    cr = run.scenario.constant_radius
    t = ch_at(run, "time_s")
    steer = 0.5 * (ch_at(run, "fl_steer_rad") + ch_at(run, "fr_steer_rad"))
    # The overall steering ratio (steering wheel per mean front road wheel, on centre, from the
    # geometry: within 0.3 % of the K&C rig's, tests/events/test_results_constructed.py).
    ratio = steering_ratio_estimate(run.vehicle)
    wheel = ch_at(run, "steering_wheel_rad") / ratio
    # Lateral acceleration of the path: v^2 / R, steadier than the chassis
    # accelerometer and what ISO 4138 uses for a constant-radius test.
    v = ch_at(run, "speed_mps")
    ay = v * v / cr.radius_m
    ramp = t >= 2.5
    L = wheelbase(run.vehicle)
    return {
        "ratio": ratio,
        "ay_mps2": ay[ramp],
        "wheel_rad": wheel[ramp],
        "road_rad": steer[ramp],
        "iso": understeer_gradient(ay[ramp], wheel[ramp], L, cr.radius_m, cr.fit_max_g),
        "road": understeer_gradient(ay[ramp], steer[ramp], L, cr.radius_m, cr.fit_max_g),
    }


def plots(run, folder) -> None:
    event_plots.standard(run, folder)
    cr = run.scenario.constant_radius
    fit = _fits(run)
    ay_g = fit["ay_mps2"] / G
    fig, ax = figure(7, 4.5)
    ax.plot(
        ay_g,
        np.degrees(fit["wheel_rad"]),
        ".",
        ms=2,
        color="C0",
        label=f"steering wheel / overall ratio {fit['ratio']:.2f}",
    )
    ax.plot(ay_g, np.degrees(fit["road_rad"]), ".", ms=2, color="C1", label="mean front road wheel")
    for key, color, name in (("iso", "navy", "ISO 4138"), ("road", "darkred", "road wheel")):
        f = fit[key]
        if f["understeer_gradient_deg_per_g"] is None:
            continue
        lo, hi = f["fit_range_g"]
        xs = np.array([lo, hi])
        ax.plot(
            xs,
            f["fit_intercept_deg"] + f["understeer_gradient_deg_per_g"] * xs,
            "--",
            color=color,
            lw=2.0,
            zorder=3,
            label=f"{name} fit: K = {f['understeer_gradient_deg_per_g']:.3f} deg/g",
        )
    iso = fit["iso"]
    if iso["understeer_gradient_deg_per_g"] is not None:
        ax.axvspan(*iso["fit_range_g"], color="0.85", alpha=0.5, zorder=0, label="fit range")
    ax.axhline(math.degrees(wheelbase(run.vehicle) / cr.radius_m), color="k", lw=0.8, label="Ackermann L/R")
    ax.set_title(f"constant radius {cr.radius_m:g} m: understeer gradient")
    ax.set_xlabel("lateral acceleration v^2/R [g]")
    ax.set_ylabel("steer angle [deg]")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    save_figure(fig, folder / "steer_vs_lateral_acceleration.png")


def layout(cr: ConstantRadiusDef) -> GroundLayout:
    """The left-hand circle of ``radius_m`` the car drives, centred at (0, radius_m)."""
    return circle_layout("constant_radius", cr.radius_m)


def circle_layout(name: str, r: float) -> GroundLayout:
    """A left-hand circle of radius ``r`` (m) centred at (0, r), for the circle events' drawing."""
    lay = GroundLayout(name)
    n = max(160, int(8 * r))
    a = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    lay.bands.append(Band("circle", np.column_stack([r * np.cos(a), r + r * np.sin(a)]), closed=True))
    lay.pad = (-r - 5.0, r + 5.0, -5.0, 2.0 * r + 5.0)
    lay.notes = {"radius": r, "centre_y": r}
    return lay


class ConstantRadius(Event):
    """The constant-radius test (this module's functions, bound to the event contract)."""

    name = "constant_radius"
    title = "constant radius"
    settings = ConstantRadiusDef
    make_driver = staticmethod(make_driver)
    initialize = staticmethod(initialize)
    make_stop_condition = staticmethod(make_stop_condition)
    results = staticmethod(results)
    plots = staticmethod(plots)
    layout = staticmethod(layout)


EVENT = ConstantRadius()
