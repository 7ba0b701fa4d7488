"""Step steer (ISO 7401): a steering-wheel step at constant speed.

The car runs straight at ``speed_kmh`` with the speed controller on, then the
steering wheel is turned by ``steering_wheel_deg`` within ``step_duration_s``
at ``step_time_s`` and held. The yaw rate's 10-90 % rise time and overshoot
are measured from the moment the step is half done.
"""


import math

import numpy as np

import dataclasses as dc

from fst_drake.constants import G
from fst_drake.driver.config import SpeedTargetDef
from fst_drake.events import plots as event_plots
from fst_drake.events.base import Event
from fst_drake.events.common import ch_at, channel, closed_loop, driver_def, make_driver_system
from fst_drake.events.initial import start_settled
from fst_drake.events.timing import step_response
from fst_drake.output import figure, save_figure
from fst_drake.vehicle.yaml_io import number, positive


@dc.dataclass
class StepSteerDef:
    speed_kmh: float = positive(60.0, unit="km/h", optional=True)
    steering_wheel_deg: float = number(30.0, unit="deg", optional=True)
    step_time_s: float = positive(1.0, unit="s", optional=True)
    step_duration_s: float = positive(0.1, unit="s", doc="ramp time of the step (ISO 7401: < 0.15 s)")


def make_driver(scenario, vehicle, car):
    s = scenario.step_steer
    a = math.radians(s.steering_wheel_deg)
    t0 = s.step_time_s
    d = driver_def(scenario, throttle=channel("closed_loop"), brake=channel("closed_loop"),
                   steering=channel("time", table=[[0.0, 0.0], [t0, 0.0], [t0 + s.step_duration_s, a]]))
    d = closed_loop(d, target=SpeedTargetDef(mode="constant", value_mps=s.speed_kmh / 3.6))
    return make_driver_system(vehicle, car.layout, d)


def initialize(scenario, cd, context) -> None:
    start_settled(scenario, cd, context, speed=scenario.step_steer.speed_kmh / 3.6)


def results(run) -> dict:
    s = run.scenario.step_steer
    t = ch_at(run, "time_s")
    r = ch_at(run, "yaw_rate_radps")
    t_mid = s.step_time_s + 0.5 * s.step_duration_s
    resp = step_response(t, r, t_mid, settle_window_s=min(1.0, 0.3 * (t[-1] - t_mid)))
    return {
        "yaw_rate_rise_time_s": resp["rise_time_s"],
        "yaw_rate_overshoot_pct": resp["overshoot_pct"],
        "steady_yaw_rate_radps": resp["steady_value"],
        "steady_lateral_g": float(np.mean(ch_at(run, "ay_mps2")[t >= t[-1] - 0.5])) / G,
    }


def plots(run, folder) -> None:
    event_plots.standard(run, folder)
    fig, ax = figure(7, 4)
    ax.plot(ch_at(run, "time_s"), ch_at(run, "yaw_rate_radps"))
    ax.set_xlabel("time [s]")
    ax.set_ylabel("yaw rate [rad/s]")
    ax.grid(True, alpha=0.3)
    save_figure(fig, folder / "yaw_rate.png")


class StepSteer(Event):
    """The ISO 7401 step steer (this module's functions, bound to the event contract)."""

    name = "step_steer"
    title = "step steer"
    settings = StepSteerDef
    make_driver = staticmethod(make_driver)
    initialize = staticmethod(initialize)
    results = staticmethod(results)
    plots = staticmethod(plots)


EVENT = StepSteer()
