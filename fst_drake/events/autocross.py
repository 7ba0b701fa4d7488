"""FS autocross: one lap of an open track from a standing start, timed from the start line to the finish.

The car stands still with its CG ``staging_m`` behind the start line, on the
racing line; the time runs while its CG's distance along the centre line
goes from the start line to the finish line (the track file's timing cones,
or the shipped layout's). The driver is :mod:`fst_drake.events.lap`'s: the
racing line and the car's own QSS speed profile, with its margins. Results:
the lap time, the cones hit (2 s each, FS rules), the excursions with all
four wheels outside the edges, the QSS lap on the same line for comparison,
and the energy figures when the car has a battery model.
"""

import copy
import dataclasses as dc

from fst_drake.events import lap
from fst_drake.events.base import Event
from fst_drake.vehicle.yaml_io import optional, positive


@dc.dataclass
class AutocrossDef:
    """One timed lap of an open FS track from a standing start."""

    # Track file (any format fst_drake.tracks reads); empty: the shipped models/tracks/autocross.yaml.
    # Relative paths: against the scenario file's folder, then the working folder, then the repository.
    track: str = optional("")
    # The driver's share of the car's envelope: the lateral limit and the braking limit it plans with.
    # Fractions of the envelope with the car's measured lateral limit (fst-drake measure-limit): the
    # multibody car at 0.94 of its steady-state limit spun in the project autocross's slalom (transients
    # a steady turn has not); 0.90-0.93 drove it clean within 0.4 % of one another.
    lateral_margin: float = positive(0.90, optional=True, doc="fraction of the envelope's lateral limit")
    brake_margin: float = positive(0.85, optional=True, doc="fraction of the envelope's braking limit")
    preview_time_s: float = positive(0.15, unit="s", optional=True, doc="the speed target is looked up this far ahead")
    staging_m: float = positive(3.0, unit="m", optional=True, doc="CG behind the start line at rest")
    run_out_m: float = positive(3.0, unit="m", optional=True, doc="simulated past the finish line")
    off_track_m: float = positive(6.0, unit="m", optional=True, doc="past the lane's half width: the run stops")
    launch_control: bool = optional(True)


def check_settings(st: AutocrossDef, file: str) -> None:
    lap.check_track(st, file, "autocross.yaml", "autocross")


def adjust_vehicle(scenario, vehicle):
    """Launch and traction control for the standing start, as in the acceleration event."""
    if vehicle.powertrain is None:
        return vehicle
    v = copy.copy(vehicle)
    v.powertrain = copy.deepcopy(vehicle.powertrain)
    v.powertrain.traction_control.enabled = bool(scenario.autocross.launch_control)
    return v


def results(run) -> dict:
    st = run.scenario.autocross
    track = lap.track_of(st)
    qss, _ = lap.plans(st, run.vehicle, run.scenario.road.friction_scale, True)
    return lap.lap_results(run, st, track, qss, [track.start_s, track.finish], closed=False)


def plots(run, folder) -> None:
    st = run.scenario.autocross
    qss, drive = lap.plans(st, run.vehicle, run.scenario.road.friction_scale, True)
    lap.lap_plots(run, folder, "autocross", lap.track_of(st), qss, drive)


def layout(st):
    """The cones, the edges and the racing line (Meshcat and the plots draw them)."""
    return lap.lap_layout("autocross", lap.track_of(st), lap.layout_line(st))


class Autocross(Event):
    """FS autocross (this module's functions and lap.py's, bound to the event contract)."""

    name = "autocross"
    title = "autocross"
    settings = AutocrossDef
    check_settings = staticmethod(check_settings)
    adjust_vehicle = staticmethod(adjust_vehicle)
    make_driver = staticmethod(lap.make_lap_driver)
    initialize = staticmethod(lap.initialize_lap)
    make_stop_condition = staticmethod(lap.lap_stop_condition)
    results = staticmethod(results)
    plots = staticmethod(plots)
    layout = staticmethod(layout)


EVENT = Autocross()
