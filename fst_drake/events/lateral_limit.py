"""The car's own lateral limit on a fixed radius: ISO 4138's steady-state circular test, to the limit.

ISO 4138 (passenger cars, steady-state circular driving, the constant-radius
method) drives a circle of fixed radius at speeds raised slowly enough that
every instant is a steady turn, and reads the lateral acceleration the car
holds. This event raises the speed target until the car can no longer hold
the circle and keeps the most it held:

- the path follower (the constant-radius event's) holds the rear axle on a
  left-hand circle of ``radius_m``; the speed target starts at the speed where
  ``v^2 / R`` is ``start_fraction`` of the computed envelope's lateral limit on
  that radius (:func:`fst_drake.lapsim.envelope.car_envelope`) and rises so that
  ``v^2 / R`` grows by ``ay_rate_mps2_per_s`` (quasi-steady: 0.2 m/s^2 a second,
  so the tires' relaxation and the car's yaw response, tenths of a second,
  follow it; at half the rate the FST 05e's limit on 15 m is 0.5 % lower) up to ``end_fraction``
  of it;
- the run ends when the CG is ``run_wide_m`` off its circle after the ``settle_s``
  at the start speed (the car ran wide or spun: the limit is behind it);
- **the limit**, ``lateral_limit_mps2``: the largest mean over ``window_s`` of
  the CG's centripetal acceleration ``v^2 / r`` (``v`` the CG's speed over the
  ground, ``r`` its distance from the circle's centre, from the CG's track: the
  acceleration the car held, not one its accelerometer saw for an instant) over
  the samples where the CG is within ``hold_m`` of the radius it started on;
  its speed and time beside it, and the computed envelope's limit at that
  speed for the ratio ``measured / computed``.

``fst-drake measure-limit`` runs it at a few radii and writes the car's
measured lateral limit (:mod:`fst_drake.vehicle.lateral_limit_def`), which
the lap events and ``fst-drake lapsim`` then plan on.
"""

import dataclasses as dc
import math

import numpy as np

from fst_drake.constants import G
from fst_drake.driver.config import SpeedTargetDef
from fst_drake.driver.path import Path as DriverPath
from fst_drake.events import plots as event_plots
from fst_drake.events.base import Event, GroundLayout
from fst_drake.events.common import ch_at, channel, closed_loop, driver_def, make_driver_system
from fst_drake.events.constant_radius import circle_layout
from fst_drake.events.initial import start_settled
from fst_drake.output import figure, save_figure
from fst_drake.vehicle.yaml_io import positive


@dc.dataclass
class LateralLimitDef:
    radius_m: float = positive(15.0, unit="m", optional=True, doc="the circle the rear axle follows")
    start_fraction: float = positive(0.7, optional=True, doc="v^2/R at the start, of the computed limit")
    end_fraction: float = positive(1.05, optional=True, doc="v^2/R at the ramp's end, of the computed limit")
    ay_rate_mps2_per_s: float = positive(0.2, unit="m/s^2 per s", optional=True, doc="rise of v^2/R")
    settle_s: float = positive(3.0, unit="s", optional=True, doc="at the start speed before the ramp")
    window_s: float = positive(1.0, unit="s", optional=True, doc="the limit is the best mean over this")
    hold_m: float = positive(0.5, unit="m", optional=True, doc="off the radius: no longer holding it")
    run_wide_m: float = positive(2.0, unit="m", optional=True, doc="off the radius: the run ends")


_ENVELOPES: dict = {}  # the computed envelope of the last car: the driver, the start and the results ask


def _computed_envelope(vehicle, friction_scale: float):
    """:func:`fst_drake.lapsim.envelope.car_envelope`, once per car and road (a quarter second)."""
    from fst_drake.events.lap import car_key
    from fst_drake.lapsim.envelope import car_envelope

    key = (car_key(vehicle), friction_scale)
    if key not in _ENVELOPES:
        _ENVELOPES.clear()  # one kept: measure-limit runs one car at several radii
        _ENVELOPES[key] = car_envelope(vehicle, friction_scale)
    return _ENVELOPES[key]


def computed_limit(vehicle, radius_m: float, friction_scale: float) -> tuple[float, float]:
    """(speed, lateral acceleration) at the computed envelope's limit on ``radius_m``."""
    from fst_drake.lapsim.qss import corner_limit

    env = _computed_envelope(vehicle, friction_scale)
    v = float(corner_limit(np.array([1.0 / radius_m]), env)[0])
    return v, v * v / radius_m


def speed_table(st: LateralLimitDef, ay_computed: float) -> list[list[float]]:
    """The speed target against time: held at the start, then ``v = sqrt(R a_y(t))`` with ``a_y`` rising
    at the set rate (a table of 0.5 s steps)."""
    a0, a1 = st.start_fraction * ay_computed, st.end_fraction * ay_computed
    ramp = (a1 - a0) / st.ay_rate_mps2_per_s
    rows = [[0.0, math.sqrt(a0 * st.radius_m)]]
    for t in np.arange(0.0, ramp + 1e-9, 0.5):
        rows.append([st.settle_s + float(t), math.sqrt((a0 + st.ay_rate_mps2_per_s * t) * st.radius_m)])
    return rows


def _start(scenario, vehicle):
    st = scenario.lateral_limit
    _v, ay = computed_limit(vehicle, st.radius_m, scenario.road.friction_scale)
    return st, speed_table(st, ay)


def make_driver(scenario, vehicle, car):
    st, table = _start(scenario, vehicle)
    d = driver_def(
        scenario, throttle=channel("closed_loop"), brake=channel("closed_loop"), steering=channel("closed_loop")
    )
    d = closed_loop(d, target=SpeedTargetDef(mode="time", table=table), path=True)
    laps = table[-1][1] * (table[-1][0] + 10.0) / (2 * math.pi * st.radius_m) + 1.0
    path = DriverPath.from_segments((0.0, 0.0), 0.0, [("arc", st.radius_m, 2.0 * math.pi * laps)], spacing_m=0.5)
    return make_driver_system(vehicle, car.layout, d, path=path)


def initialize(scenario, cd, context) -> None:
    _st, table = _start(scenario, cd.car.vehicle)
    start_settled(scenario, cd, context, speed=table[0][1])


def _cg_offset_m(vehicle) -> float:
    from fst_drake.mechanics.weight_transfer import mass_properties

    return float(mass_properties(vehicle).cg[0])


def make_stop_condition(scenario, cd):
    st = scenario.lateral_limit
    lay = cd.car.layout
    x_cg = _cg_offset_m(cd.car.vehicle)
    r_start = math.hypot(st.radius_m, x_cg - float(cd.car.vehicle.rear.hardpoints.wheel_center[0]))

    def stop(t, x, context):
        # The CG from the vehicle origin (the front axle) and the yaw.
        qw, qx, qy, qz = (x[lay.chassis_q[i]] for i in range(4))
        yaw = math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
        px = x[lay.chassis_q[4]] + x_cg * math.cos(yaw)
        py = x[lay.chassis_q[5]] + x_cg * math.sin(yaw)
        # Not while it settles onto the circle from its straight start (a big radius's start speed is a
        # step steer at 1.2 g and more).
        if t > st.settle_s and abs(math.hypot(px, py - st.radius_m) - r_start) > st.run_wide_m:
            return ("ok", f"left the circle at t = {t:.2f} s (past the limit)")
        return None

    return stop


def held(run) -> dict:
    """The CG's track and the acceleration it held: time, ``r`` from the centre, speed, ``v^2 / r``, its
    running mean over the window, and which samples hold the radius."""
    st = run.scenario.lateral_limit
    t = ch_at(run, "time_s")
    x_cg = _cg_offset_m(run.vehicle)
    yaw = ch_at(run, "yaw_rad")
    x = ch_at(run, "x_m") + x_cg * np.cos(yaw)
    y = ch_at(run, "y_m") + x_cg * np.sin(yaw)
    r = np.hypot(x, y - st.radius_m)
    v = np.hypot(np.gradient(x, t), np.gradient(y, t))
    a = v * v / r
    dt = float(np.median(np.diff(t)))
    n = max(int(round(st.window_s / dt)), 1)
    kernel = np.ones(n) / n
    mean = np.convolve(a, kernel, mode="same")
    # Holding the radius: the CG within hold_m of where it settled, over the whole window.
    r0 = float(np.median(r[(t > 1.0) & (t < st.settle_s)])) if np.any((t > 1.0) & (t < st.settle_s)) else r[0]
    on = np.abs(r - r0) <= st.hold_m
    on_window = np.convolve(on.astype(float), kernel, mode="same") >= 1.0 - 1e-9
    # The first and last half windows have no full window around them.
    on_window[: n // 2 + 1] = False
    on_window[len(t) - n // 2 - 1 :] = False
    on_window &= t >= st.settle_s
    return {"t": t, "r": r, "v": v, "a": a, "mean": mean, "on": on_window, "r0": r0, "n": n}


def results(run) -> dict:
    st = run.scenario.lateral_limit
    h = held(run)
    out = {
        "radius_m": st.radius_m,
        "cg_radius_m": h["r0"],
        "lateral_limit_mps2": None,
        "lateral_limit_g": None,
        "speed_at_limit_mps": None,
        "time_at_limit_s": None,
        "computed_limit_mps2": None,
        "measured_over_computed": None,
        "limit_reached": run.status == "ok" and "left the circle" in (run.reason or ""),
    }
    if not h["on"].any():
        return out
    i = int(np.flatnonzero(h["on"])[np.argmax(h["mean"][h["on"]])])
    lo, hi = max(i - h["n"] // 2, 0), i + (h["n"] - h["n"] // 2)
    v = float(np.mean(h["v"][lo:hi]))
    ay_c = float(_computed_envelope(run.vehicle, run.scenario.road.friction_scale).ay(v))
    a = float(h["mean"][i])
    out.update(
        lateral_limit_mps2=a,
        lateral_limit_g=a / G,
        speed_at_limit_mps=v,
        time_at_limit_s=float(h["t"][i]),
        computed_limit_mps2=ay_c,
        measured_over_computed=a / ay_c,
    )
    return out


def plots(run, folder) -> None:
    event_plots.standard(run, folder)
    h = held(run)
    r = run.results
    fig, ax = figure(7, 4.5)
    ax.plot(h["t"], h["a"] / G, lw=0.6, color="0.6", label="v^2 / r of the CG")
    ax.plot(h["t"], h["mean"] / G, lw=1.2, color="C0", label=f"its mean over {run.scenario.lateral_limit.window_s:g} s")
    ax.plot(h["t"], ch_at(run, "ay_mps2") / G, lw=0.6, color="C1", alpha=0.7, label="chassis a_y")
    if r.get("lateral_limit_mps2"):
        ax.plot(
            [r["time_at_limit_s"]], [r["lateral_limit_g"]], "o", color="C3", label=f"limit {r['lateral_limit_g']:.3f} g"
        )
        ax.axhline(r["computed_limit_mps2"] / G, color="k", lw=0.8, ls="--", label="computed envelope at that speed")
    ax.set_title(f"lateral limit on a {run.scenario.lateral_limit.radius_m:g} m radius")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("lateral acceleration [g]")
    ax.set_ylim(bottom=0.0)
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    save_figure(fig, folder / "lateral_limit.png")


def layout(st: LateralLimitDef) -> GroundLayout:
    """The left-hand circle of ``radius_m`` the rear axle follows, centred at (0, radius_m)."""
    return circle_layout("lateral_limit", st.radius_m)


# The radii fst-drake measure-limit drives by default, m: the skid pad's size to an autocross's fast
# sweeper (corner speeds about 10-27 m/s on the FST 05e, the range of the FS tracks' corners).
DEFAULT_RADII_M = (8.0, 15.0, 30.0, 50.0)


# The second attempt's settings at a radius the car did not settle onto (see :func:`measure`).
RETRY_SETTINGS = ("lateral_limit.settle_s", "lateral_limit.start_fraction")
RETRY_OVERRIDES = ("lateral_limit.settle_s=6", "lateral_limit.start_fraction=0.5")


def measure(vehicle_dir, radii_m=DEFAULT_RADII_M, out=None, scenario_path=None, overrides=()):
    """Run the event at each radius (one run folder each under ``out``) and return the car's measured
    lateral limit (:class:`fst_drake.vehicle.lateral_limit_def.LateralLimit`) and the run folders."""
    import datetime
    import platform
    from pathlib import Path

    from fst_drake.events.runner import run_scenario
    from fst_drake.vehicle.lateral_limit_def import LateralLimit, LimitPoint, vehicle_hash
    from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle

    repo = Path(__file__).resolve().parents[2]
    scenario_path = Path(scenario_path) if scenario_path else repo / "scenarios" / "lateral_limit.yaml"
    vehicle_dir = Path(vehicle_dir) if vehicle_dir else DEFAULT_VEHICLE_DIR
    vehicle = load_vehicle(vehicle_dir)
    out = Path(out) if out else Path("runs") / f"measure-limit-{datetime.datetime.now():%Y%m%d-%H%M%S}"
    out.mkdir(parents=True, exist_ok=False)
    points, folders, retried = [], [], []
    # A car that does not settle onto a big radius from its straight start (it leaves the circle
    # before its limit) gets a second run with a longer settle from a lower start, unless those are
    # the user's own settings already.
    own = any(o.startswith(tuple(f"{k}=" for k in RETRY_SETTINGS)) for o in overrides)
    for r in radii_m:
        attempts = [list(overrides)] + ([] if own else [[*overrides, *RETRY_OVERRIDES]])
        for k, extra in enumerate(attempts):
            folder, run = run_scenario(
                scenario_path,
                vehicle_dir,
                out / (f"radius_{r:g}m" + ("_settled" if k else "")),
                [*extra, f"lateral_limit.radius_m={r}"],
                progress=False,
            )
            folders.append(folder)
            res = run.results
            reached = bool(res.get("lateral_limit_mps2")) and bool(res.get("limit_reached"))
            if reached:
                break
        if not reached:
            from fst_drake.errors import InputError

            tried = "" if own else f" (also with {' '.join(RETRY_OVERRIDES)})"
            raise InputError(
                folder,
                "results",
                f"the car did not reach its limit on the {r:g} m radius{tried} ({run.reason}); for a car that "
                "does not settle onto a big radius from its straight start: a longer lateral_limit.settle_s "
                "and a lower lateral_limit.start_fraction",
            )
        if k:
            retried.append(r)
        points.append(
            LimitPoint(
                radius_m=float(r),
                speed_mps=float(res["speed_at_limit_mps"]),
                lateral_limit_mps2=float(res["lateral_limit_mps2"]),
                computed_mps2=float(res["computed_limit_mps2"]),
            )
        )
    try:
        import importlib.metadata as md

        version = md.version("fst-drake")
    except Exception:  # noqa: BLE001 (a source tree without metadata)
        version = "?"
    sc = run.scenario.lateral_limit
    ll = LateralLimit(
        vehicle_hash=vehicle_hash(vehicle),
        points=sorted(points, key=lambda p: p.speed_mps),
        method=(
            f"fst-drake measure-limit: the lateral_limit event (ISO 4138 steady-state circle, the speed raised "
            f"until the car leaves it; v^2/r of the CG, best {sc.window_s:g} s mean within {sc.hold_m:g} m of "
            f"the radius; v^2/R rising {sc.ay_rate_mps2_per_s:g} m/s^2 a second; time step {run.scenario.time_step:g} s, "
            f"compliant links {run.scenario.compliant_links}, friction scale {run.scenario.road.friction_scale:g})"
            + (
                f"; at {', '.join(f'{r:g}' for r in retried)} m the car left the circle before its limit and "
                f"was measured again with {' '.join(RETRY_OVERRIDES)}"
                if retried
                else ""
            )
        ),
        measured=(
            f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC, fst-drake {version}, "
            f"{platform.machine()}"
        ),
    )
    return ll, folders


class LateralLimit(Event):
    """The lateral-limit test (this module's functions, bound to the event contract)."""

    name = "lateral_limit"
    title = "lateral limit"
    settings = LateralLimitDef
    make_driver = staticmethod(make_driver)
    initialize = staticmethod(initialize)
    make_stop_condition = staticmethod(make_stop_condition)
    results = staticmethod(results)
    plots = staticmethod(plots)
    layout = staticmethod(layout)


EVENT = LateralLimit()
