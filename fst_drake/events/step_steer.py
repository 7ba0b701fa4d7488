"""Step steer (ISO 7401): a steering-wheel step at constant speed.

The car runs straight at ``speed_kmh`` with the speed controller on, then the
steering wheel is turned by ``steering_wheel_deg`` within ``step_duration_s``
at ``step_time_s`` and held. The yaw rate's 10-90 % rise time and overshoot
are measured from the moment the step is half done.
"""

import dataclasses as dc
import math

import numpy as np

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
    d = driver_def(
        scenario,
        throttle=channel("closed_loop"),
        brake=channel("closed_loop"),
        steering=channel("time", table=[[0.0, 0.0], [t0, 0.0], [t0 + s.step_duration_s, a]]),
    )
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
    """The steering-wheel input and the yaw-rate response, with the 10-90 % rise window, the
    steady value and the overshoot's peak marked."""
    from fst_drake.events.timing import first_crossing

    s = run.scenario.step_steer
    event_plots.standard(run, folder, title="step steer")
    res = run.results if getattr(run, "results", None) else results(run)
    t, r = ch_at(run, "time_s"), ch_at(run, "yaw_rate_radps")
    t_mid = s.step_time_s + 0.5 * s.step_duration_s
    fig, (ax0, ax1) = figure(8, 6, nrows=2, sharex=True)
    ax0.plot(t, np.degrees(ch_at(run, "steering_wheel_rad")), color="C1")
    ax0.axvline(t_mid, color="k", lw=0.8, ls=":", label="step half done")
    ax0.set_ylabel("steering wheel [deg]")
    ax0.set_title(
        f"step steer {s.steering_wheel_deg:g} deg at {s.speed_kmh:g} km/h: rise "
        + (f"{res['yaw_rate_rise_time_s']:.3f} s" if res.get("yaw_rate_rise_time_s") is not None else "n/a")
        + ", overshoot "
        + (f"{res['yaw_rate_overshoot_pct']:.1f} %" if res.get("yaw_rate_overshoot_pct") is not None else "n/a")
    )
    ax0.legend(fontsize=8)
    ax1.plot(t, r, label="yaw rate")
    y_ss = res.get("steady_yaw_rate_radps")
    if y_ss is not None:
        y0 = float(np.interp(t_mid, t, r))
        ax1.axhline(y_ss, color="k", lw=0.8, ls="--", label=f"steady {y_ss:.3f} rad/s")
        after = t >= t_mid
        ya = (r[after] - y0) / (y_ss - y0) if y_ss != y0 else None
        if ya is not None:
            t10 = first_crossing(t[after], ya, 0.1)
            t90 = first_crossing(t[after], ya, 0.9)
            if t10 is not None and t90 is not None:
                ax1.axvspan(t10, t90, color="C2", alpha=0.2, label=f"10-90 % rise {t90 - t10:.3f} s")
            i = int(np.argmax(ya))
            ax1.plot(t[after][i], r[after][i], "v", color="C3", label="peak")
    ax1.axvline(t_mid, color="k", lw=0.8, ls=":")
    ax1.set_xlabel("time [s]")
    ax1.set_ylabel("yaw rate [rad/s]")
    ax1.legend(fontsize=8)
    for a in (ax0, ax1):
        a.grid(True, alpha=0.3)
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
