"""Ride: a straight run at constant speed over the scenario's road surface.

The car starts settled at x = 0 (the road's level lead-in), follows the line
y = 0 at ``speed_kmh`` and drives over whatever ``road:`` describes (an ISO
8608 profile, an OpenCRG file, obstacles). The results are measured from the
moment the front axle passes ``measure_from_m`` to the end of the run:

- ``sprung_accel_rms_mps2``: rms of the vertical acceleration (world z) at the
  sprung mass's CG (car body and driver), and ``sprung_accel_wk_rms_mps2``,
  the same ISO 2631-1 Wk-weighted (comfort; for an FS car mainly a figure to
  compare set-ups);
- ``{corner}_fz_variation_rms_pct``: the rms of the tire load's variation
  over its mean, percent (the grip engineer's figure: the larger, the less
  grip on average);
- ``{corner}_travel_range_m``: the wheel travel's range;
- ``bump_stop_contact_s``: the time any bump stop or top-out carries load;
- ``peak_link_loads_N``: every link's largest tension and compression.
"""

import dataclasses as dc

import numpy as np

from fst_drake.driver.config import SpeedTargetDef
from fst_drake.driver.path import Path as DriverPath
from fst_drake.errors import InputError
from fst_drake.events import plots as event_plots
from fst_drake.events.base import Event, GroundLayout
from fst_drake.events.common import ch_at, channel, closed_loop, driver_def, make_driver_system, straight_lane
from fst_drake.events.initial import start_settled
from fst_drake.events.iso2631 import weighted_rms
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.yaml_io import positive

# A bump stop counts as in contact above this force (N): the stops' own force law starts at zero.
BUMP_STOP_CONTACT_N = 1.0


@dc.dataclass
class RideDef:
    speed_kmh: float = positive(60.0, unit="km/h", optional=True)
    # Results from when the front axle passes here (after the lead-in and the start's transient), m.
    measure_from_m: float = positive(10.0, unit="m", optional=True)
    # Width of the lane drawn on the plots, m.
    lane_width_m: float = positive(3.0, unit="m", optional=True)


def check_settings(settings, file: str) -> None:
    if settings.speed_kmh > 200.0:
        raise InputError(file, "ride.speed_kmh", f"expected at most 200 km/h, got {settings.speed_kmh:g}")


def _end_x(scenario) -> float:
    s = scenario.road.surface
    if s.type == "iso8608":
        return s.length_m
    ends = [o.x_m + o.length_m for o in scenario.road.obstacles]
    return max([200.0] + [e + 50.0 for e in ends])


def make_driver(scenario, vehicle, car):
    r = scenario.ride
    d = driver_def(
        scenario, throttle=channel("closed_loop"), brake=channel("closed_loop"), steering=channel("closed_loop")
    )
    d = closed_loop(d, target=SpeedTargetDef(mode="constant", value_mps=r.speed_kmh / 3.6), path=True)
    path = DriverPath.line((-10.0, 0.0), (_end_x(scenario) + 100.0, 0.0), spacing_m=1.0)
    return make_driver_system(vehicle, car.layout, d, path=path)


def initialize(scenario, cd, context) -> None:
    start_settled(scenario, cd, context, speed=scenario.ride.speed_kmh / 3.6)


def sprung_cg(vehicle) -> np.ndarray:
    """The CG of the sprung body and the driver, in vehicle (chassis) coordinates, m."""
    s, d = vehicle.chassis.sprung, vehicle.chassis.driver
    return (s.mass * np.asarray(s.cg, float) + d.mass * np.asarray(d.cg, float)) / (s.mass + d.mass)


def sprung_vertical_velocity(states: np.ndarray, lay, r: np.ndarray) -> np.ndarray:
    """The world-z velocity of the point ``r`` (chassis coordinates) of the chassis, each row of ``states``, m/s."""
    from fst_drake.events.channels import chassis_rotation

    vz = np.empty(len(states))
    for i, x in enumerate(states):
        R = chassis_rotation(x, lay).matrix()
        w = x[lay.chassis_v[0:3]]
        v = x[lay.chassis_v[3:6]]
        vz[i] = v[2] + np.cross(w, R @ r)[2]
    return vz


def full_rate_channels(scenario, vehicle, layout):
    """The sprung CG's vertical velocity at every plant step (its acceleration is the result)."""
    r = sprung_cg(vehicle)
    return lambda states: {"sprung_vz_mps": sprung_vertical_velocity(states, layout, r)}


def cg_vertical_acceleration(run) -> tuple[np.ndarray, np.ndarray]:
    """(t, a_z) of the sprung CG in world z at every plant step, m/s^2 (no gravity)."""
    if "sprung_vz_mps" in run.full_rate:  # kept at every step by the runner (streamed or not)
        t, vz = run.full_rate["time_s"], run.full_rate["sprung_vz_mps"]
    else:
        t, vz = run.full_times, sprung_vertical_velocity(run.full_states, run.cd.car.layout, sprung_cg(run.vehicle))
    return t, np.gradient(vz, t)


def _window(run, t: np.ndarray) -> np.ndarray:
    x = ch_at(run, "x_m")
    ts = ch_at(run, "time_s")
    past = ts[x >= run.scenario.ride.measure_from_m]
    t0 = past[0] if len(past) else ts[-1]
    return t >= t0


def results(run) -> dict:
    ch = run.channels
    t = ch_at(run, "time_s")
    m = _window(run, t)
    if m.sum() < 10:
        raise ValueError("the run ended before the measured stretch (ride.measure_from_m)")
    tf, az = cg_vertical_acceleration(run)
    mf = _window(run, tf)
    a = az[mf]
    out = {
        "sprung_accel_rms_mps2": float(np.sqrt(np.mean((a - a.mean()) ** 2))),
        "sprung_accel_wk_rms_mps2": weighted_rms(a, float(np.median(np.diff(tf)))),
        "measured_distance_m": float(ch_at(run, "x_m")[m][-1] - ch_at(run, "x_m")[m][0]),
    }
    for c in CORNERS:
        fz = ch_at(run, f"{c}_Fz_N")[m]
        out[f"{c}_fz_variation_rms_pct"] = float(100.0 * np.std(fz) / np.mean(fz))
        out[f"{c}_fz_min_N"] = float(fz.min())
        travel = ch_at(run, f"{c}_wheel_travel_m")[m]
        out[f"{c}_travel_range_m"] = float(travel.max() - travel.min())
    stops = np.zeros(int(m.sum()), bool)
    for c in CORNERS:
        stops |= np.abs(ch_at(run, f"{c}_bumpstop_N")[m]) > BUMP_STOP_CONTACT_N
    out["bump_stop_contact_s"] = float(stops.sum() * np.median(np.diff(t)))
    links = [
        k
        for k in ch
        if k.endswith("_N") and any(k.startswith(c + "_") for c in CORNERS) and k.split("_", 1)[1][:-2] in _LINK_NAMES
    ]
    out["peak_link_loads_N"] = {
        k: {"tension": float(max(0.0, ch_at(run, k)[m].max())), "compression": float(min(0.0, ch_at(run, k)[m].min()))}
        for k in sorted(links)
    }
    return out


_LINK_NAMES = ("upper_front", "upper_rear", "lower_front", "lower_rear", "tie_rod", "toe_rod", "pushrod")


def plots(run, folder) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from fst_drake.output import save_figure

    event_plots.standard(run, folder)
    t = ch_at(run, "time_s")
    m = _window(run, t)
    res = run.results or {}
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    tf, az = cg_vertical_acceleration(run)
    axes[0].plot(tf, az, lw=0.6)
    rms = res.get("sprung_accel_rms_mps2")
    if rms is not None:
        axes[0].axhline(rms, color="r", ls="--", label=f"rms {rms:.2f} m/s^2")
        axes[0].axhline(-rms, color="r", ls="--")
        axes[0].legend(loc="upper right")
    axes[0].set_ylabel("CG vertical accel. [m/s^2]")
    axes[0].set_title(f"ride at {run.scenario.ride.speed_kmh:g} km/h")
    for c in CORNERS:
        fz = ch_at(run, f"{c}_Fz_N")
        pct = res.get(f"{c}_fz_variation_rms_pct")
        axes[1].plot(t, fz, lw=0.6, label=f"{c}" + (f" ({pct:.1f} % rms)" if pct is not None else ""))
    axes[1].axvline(t[m][0] if m.any() else t[0], color="k", ls=":", label="measured from")
    axes[1].set_ylabel("tire load Fz [N]")
    axes[1].set_xlabel("time [s]")
    axes[1].legend(loc="upper right", fontsize=7)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    save_figure(fig, folder / "ride.png")
    plt.close(fig)


def layout(settings) -> GroundLayout:
    lay = GroundLayout("ride")
    straight_lane(lay, 0.0, 200.0, settings.lane_width_m, spacing=20.0)
    lay.pad = (-10.0, 210.0, -5.0, 5.0)
    return lay


class Ride(Event):
    """The ride event (this module's functions, bound to the event contract)."""

    name = "ride"
    title = "ride"
    settings = RideDef
    check_settings = staticmethod(check_settings)
    make_driver = staticmethod(make_driver)
    initialize = staticmethod(initialize)
    full_rate_channels = staticmethod(full_rate_channels)
    results = staticmethod(results)
    plots = staticmethod(plots)
    layout = staticmethod(layout)


EVENT = Ride()
