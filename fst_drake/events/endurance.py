"""FS endurance: flying laps of a closed track to a distance (22 km by the FS rules), with the energy used.

The car starts rolling ``run_in_m`` before the start line at the driver's
target speed there, on the racing line, and drives ``laps`` laps (default:
enough for ``distance_m``: ceil(22 km / the lap's centre-line length)). Each
lap is timed at the start line (the CG's distance along the centre line
passing it). The driver is :mod:`fst_drake.events.lap`'s. Results as the
autocross's, plus the energy figures when the car has a battery model
(``fst_drake.forces.battery``); the driver change and the FS rules' cooling
and efficiency scoring are not modelled.
"""

import copy
import dataclasses as dc

from fst_drake.errors import InputError
from fst_drake.events import lap
from fst_drake.events.base import Event
from fst_drake.vehicle.yaml_io import nonnegative, optional, positive


@dc.dataclass
class EnduranceDef:
    """Flying laps of a closed FS track to a distance."""

    # Track file (any format fst_drake.tracks reads, a closed one); empty: models/tracks/endurance.yaml.
    track: str = optional("")
    distance_m: float = positive(22000.0, unit="m", optional=True, doc="FS endurance: 22 km")
    laps: int = dc.field(default=0, metadata={"optional": True, "doc": "laps to drive; 0: from distance_m"})
    # An endurance pace, below the autocross's 0.90 (scenarios/endurance.yaml says why). Fractions of the
    # envelope the laps plan on: with the car's measured lateral limit (fst-drake measure-limit).
    lateral_margin: float = positive(0.87, optional=True, doc="fraction of the envelope's lateral limit")
    brake_margin: float = positive(0.80, optional=True, doc="fraction of the envelope's braking limit")
    preview_time_s: float = positive(0.15, unit="s", optional=True, doc="the speed target is looked up this far ahead")
    run_in_m: float = positive(30.0, unit="m", optional=True, doc="the flying start: this far before the line")
    run_out_m: float = positive(3.0, unit="m", optional=True, doc="simulated past the last lap's line")
    off_track_m: float = positive(6.0, unit="m", optional=True, doc="past the lane's half width: the run stops")
    staging_m: float = positive(3.0, unit="m", optional=True, doc="unused on a flying lap (the plans' key)")
    # The motors' traction control (powertrain.yaml's, as the autocross's launch control turns it on): the
    # lap driver asks for the power out of every corner, and the rear tires' slip is the controller's.
    traction_control: bool = optional(True)
    # The team's energy strategy: the accumulator's power limit for this event (0, or a figure above
    # the car's own powertrain.yaml limit, 80 kW by the FS rules: the car's own). The driver's plan knows it
    # (the envelope is made from the car as adjusted). scenarios/endurance.yaml says why it is set.
    power_limit_W: float = nonnegative(0.0, unit="W", optional=True, doc="accumulator power limit; 0: the car's")


def check_settings(st: EnduranceDef, file: str) -> None:
    lap.check_track(st, file, "endurance.yaml", "endurance")
    if st.laps < 0:
        raise InputError(file, "endurance.laps", f"expected 0 (from distance_m) or a positive count, got {st.laps}")
    if not lap.track_of(st).closed:
        raise InputError(file, "endurance.track", f"expected a closed track (a loop), got the open {st.track}")


def adjust_vehicle(scenario, vehicle):
    """Traction control on (or off) and the event's power limit, as the settings say."""
    if vehicle.powertrain is None:
        return vehicle
    st = scenario.endurance
    v = copy.copy(vehicle)
    v.powertrain = copy.deepcopy(vehicle.powertrain)
    v.powertrain.traction_control.enabled = bool(st.traction_control)
    acc = v.powertrain.accumulator
    if 0.0 < st.power_limit_W < acc.power_limit_W:
        acc.power_limit_W = float(st.power_limit_W)
    return v


def results(run) -> dict:
    st = run.scenario.endurance
    track = lap.track_of(st)
    qss, _ = lap.plans(st, run.vehicle, run.scenario.road.friction_scale, False)
    n = lap.lap_count(st, track)
    out = lap.lap_results(run, st, track, qss, [k * track.length for k in range(n + 1)], closed=True)
    out["laps"] = n
    return out


def plots(run, folder) -> None:
    st = run.scenario.endurance
    qss, drive = lap.plans(st, run.vehicle, run.scenario.road.friction_scale, False)
    lap.lap_plots(run, folder, "endurance", lap.track_of(st), qss, drive)


def layout(st):
    """The cones, the edges and the racing line (Meshcat and the plots draw them)."""
    return lap.lap_layout("endurance", lap.track_of(st), lap.layout_line(st))


class Endurance(Event):
    """FS endurance (this module's functions and lap.py's, bound to the event contract)."""

    name = "endurance"
    title = "endurance"
    settings = EnduranceDef
    check_settings = staticmethod(check_settings)
    adjust_vehicle = staticmethod(adjust_vehicle)
    make_driver = staticmethod(lap.make_lap_driver)
    initialize = staticmethod(lap.initialize_lap)
    make_stop_condition = staticmethod(lap.lap_stop_condition)
    results = staticmethod(results)
    plots = staticmethod(plots)
    layout = staticmethod(layout)


EVENT = Endurance()
