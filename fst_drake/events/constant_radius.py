"""Constant-radius test: speed ramped slowly on a fixed circle, giving the understeer gradient.

The path follower holds the car on a left-hand circle of ``radius_m`` while
the speed target rises linearly from ``speed_start_mps`` to ``speed_end_mps``
over ``ramp_s`` (quasi-steady). The understeer gradient is the slope of the
mean front road-wheel steer against lateral acceleration (delta = L/R + K a_y,
ISO 4138 / SAE J266), fitted up to ``fit_max_g``.
"""


import math

import numpy as np

import dataclasses as dc

from fst_drake.constants import G
from fst_drake.driver.config import SpeedTargetDef
from fst_drake.driver.path import Path as DriverPath
from fst_drake.events import plots as event_plots
from fst_drake.events.base import Band, Event, GroundLayout
from fst_drake.events.common import ch_at, channel, closed_loop, driver_def, make_driver_system, wheelbase
from fst_drake.events.initial import start_settled
from fst_drake.events.timing import understeer_gradient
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

    def stop(t, x, context):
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
    import matplotlib.pyplot as plt

    event_plots.standard(run, folder)
    cr = run.scenario.constant_radius
    v = ch_at(run, "speed_mps")
    steer = 0.5 * (ch_at(run, "fl_steer_rad") + ch_at(run, "fr_steer_rad"))
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(v * v / cr.radius_m / G, np.degrees(steer), ".", ms=2)
    ax.axhline(math.degrees(wheelbase(run.vehicle) / cr.radius_m), color="k", lw=0.8, label="Ackermann L/R")
    ax.set_xlabel("lateral acceleration v^2/R [g]")
    ax.set_ylabel("mean front road-wheel steer [deg]")
    ax.legend()
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(folder / "steer_vs_lateral_acceleration.png", dpi=110)
    plt.close(fig)


def layout(cr: ConstantRadiusDef) -> GroundLayout:
    """The left-hand circle of ``radius_m`` the car drives, centred at (0, radius_m)."""
    lay = GroundLayout("constant_radius")
    r = cr.radius_m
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
