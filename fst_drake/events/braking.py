"""Straight-line braking from a set speed (100 km/h by default) to standstill.

The car runs at speed for ``hold_s`` (the speed controller holding it, so the
suspension is in its running state), then the brake pedal force rises to its
set value in ``pedal_ramp_s`` and is held. Distance and time are measured from
the moment the pedal starts to move; a wheel is locked when it turns slower
than ``lock_fraction`` of the car's speed while the car moves faster than 2 m/s.
"""

import dataclasses as dc

import numpy as np

from fst_drake.constants import G
from fst_drake.driver.config import SpeedTargetDef
from fst_drake.driver.path import Path as DriverPath
from fst_drake.events import energy_plots
from fst_drake.events import plots as event_plots
from fst_drake.events.base import Event, GroundLayout
from fst_drake.events.common import ch_at, channel, closed_loop, driver_def, make_driver_system, straight_lane
from fst_drake.events.initial import start_settled
from fst_drake.forces.battery import energy_summary
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.yaml_io import positive

# The CG this far outside the lane's edge puts the tires past the edge cones: off the track.
OFF_LANE_M = 0.55


@dc.dataclass
class BrakingDef:
    initial_speed_kmh: float = positive(100.0, unit="km/h", optional=True)
    pedal_force_N: float = positive(700.0, unit="N", optional=True)
    pedal_ramp_s: float = positive(0.15, unit="s", doc="pedal force rise time", optional=True)
    hold_s: float = positive(1.0, unit="s", doc="at speed before the brakes go on", optional=True)
    # A wheel counts as locked when it turns slower than this fraction of the
    # car's speed while the car still moves faster than 2 m/s.
    lock_fraction: float = positive(0.1, optional=True)
    lane_width_m: float = positive(4.9, unit="m", optional=True)


def make_driver(scenario, vehicle, car):
    b = scenario.braking
    v0 = b.initial_speed_kmh / 3.6
    t_on = b.hold_s
    # Throttle holds the speed until the brakes go on, then lifts.
    d = driver_def(
        scenario,
        throttle=channel("closed_loop"),
        brake=channel("time", table=[[0.0, 0.0], [t_on, 0.0], [t_on + b.pedal_ramp_s, b.pedal_force_N]]),
        steering=channel("closed_loop"),
    )
    d = closed_loop(d, target=SpeedTargetDef(mode="time", table=[[0.0, v0], [t_on, v0], [t_on + 0.01, 0.0]]), path=True)
    path = DriverPath.line((-10.0, 0.0), (v0 * (t_on + 10.0) + 50.0, 0.0), spacing_m=1.0)
    return make_driver_system(vehicle, car.layout, d, path=path)


def initialize(scenario, cd, context) -> None:
    start_settled(scenario, cd, context, speed=scenario.braking.initial_speed_kmh / 3.6)


def make_stop_condition(scenario, cd):
    b = scenario.braking
    lay = cd.car.layout

    def stop(t, x, context):
        v = float(np.hypot(*x[lay.chassis_v[3:5]]))
        if t > b.hold_s + b.pedal_ramp_s and v < 0.05:
            return ("ok", f"stopped at t = {t:.2f} s")
        if abs(x[lay.chassis_q[5]]) > b.lane_width_m / 2.0 + OFF_LANE_M:
            return ("off_track", f"left the lane at t = {t:.2f} s")
        return None

    return stop


def results(run) -> dict:
    b = run.scenario.braking
    t = ch_at(run, "time_s")
    v = ch_at(run, "speed_mps")
    x = ch_at(run, "x_m")
    t_on = b.hold_s
    i_on = int(np.searchsorted(t, t_on))
    x_on = float(np.interp(t_on, t, x))
    v_on = float(np.interp(t_on, t, v))
    # Standstill: the first sample below 0.1 m/s after the brakes went on (the
    # run itself stops at 0.05 m/s, between two samples).
    stopped = np.nonzero((t > t_on) & (v < 0.1))[0]
    if len(stopped):
        i_stop = int(stopped[0])
        t_stop = float(np.interp(0.1, [v[i_stop], v[i_stop - 1]], [t[i_stop], t[i_stop - 1]])) - t_on
        dist = float(np.interp(t_stop + t_on, t, x)) - x_on
    else:
        t_stop, dist = None, None
    lock = None
    moving = (t >= t_on) & (v > 2.0)
    for c in CORNERS:
        w = np.abs(ch_at(run, f"{c}_wheel_speed_radps")) * ch_at(run, f"{c}_effective_radius_m")
        locked = moving & (w < b.lock_fraction * v)
        if np.any(locked):
            when = float(t[np.argmax(locked)])
            if lock is None or when < lock["time_s"]:
                lock = {"wheel": c, "time_s": when}
    return {
        "stopping_distance_m": dist,
        "stopping_time_s": t_stop,
        "mean_decel_g": None if not t_stop else v_on / t_stop / G,
        "speed_at_brake_on_kmh": v_on * 3.6,
        "wheel_lock": lock,
        "peak_decel_g": float(-np.min(ch_at(run, "ax_mps2")[i_on:])) / G if i_on < len(t) else None,
        # The whole run's energy: holding the speed, then what regeneration (if on) feeds back.
        **energy_summary(run.channels),
    }


def plots(run, folder) -> None:
    res = run.results if getattr(run, "results", None) else results(run)
    t_on = run.scenario.braking.hold_s
    windows = (
        [
            (
                t_on,
                t_on + res["stopping_time_s"],
                f"stop: {res['stopping_distance_m']:.1f} m, {res['mean_decel_g']:.2f} g mean",
            )
        ]
        if res.get("stopping_time_s")
        else []
    )
    event_plots.standard(run, folder, windows=windows, title="braking")
    energy_plots.battery(run, folder, title="braking")


def runway_length_m(b: BrakingDef) -> float:
    """At speed for ``hold_s``, then a stop at 1 g: a generous runway (FS cars brake harder)."""
    v0 = b.initial_speed_kmh / 3.6
    return v0 * b.hold_s + v0 * v0 / (2.0 * G) + 20.0


def layout(b: BrakingDef) -> GroundLayout:
    """A straight lane long enough to stop in."""
    lay = GroundLayout("braking")
    length = runway_length_m(b)
    straight_lane(lay, -10.0, length, b.lane_width_m)
    lay.pad = (-15.0, length + 5.0, -b.lane_width_m / 2.0 - 4.0, b.lane_width_m / 2.0 + 4.0)
    lay.notes = {"length": length}
    return lay


class Braking(Event):
    """Straight-line braking (this module's functions, bound to the event contract)."""

    name = "braking"
    title = "braking"
    settings = BrakingDef
    make_driver = staticmethod(make_driver)
    initialize = staticmethod(initialize)
    make_stop_condition = staticmethod(make_stop_condition)
    results = staticmethod(results)
    plots = staticmethod(plots)
    layout = staticmethod(layout)


EVENT = Braking()
