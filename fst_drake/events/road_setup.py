"""The road a run drives on: built from the scenario's ``road:`` section (or by the event), and recorded.

The runner asks :func:`scenario_road` for the road before it builds the car's
diagram and :func:`write_profile` for the run folder's ``road_profile.csv``
once the run is done. An event that makes its own road (the four-post rig's
moving pads) returns it from ``Event.make_road``; every other
event drives on the scenario's road, with its obstacles and friction zones.
"""

from __future__ import annotations

from pathlib import Path

from fst_drake.tires.road import Road
from fst_drake.tires.road_build import build_road, tire_envelope_lengths, write_road_profile

__all__ = ["scenario_road", "write_profile", "run_folder_road"]


def _front_track(vehicle) -> float:
    """The front wheel centres' distance across, m (the wheel tracks of road_profile.csv)."""
    return 2.0 * abs(float(vehicle.front.hardpoints.wheel_center[1]))


def scenario_road(event, scenario, vehicle, file: str = "scenario") -> Road:
    """The road of this run: the event's own (``event.make_road``), else the scenario's."""
    own = event.make_road(scenario, vehicle)
    if own is not None:
        return own
    s = scenario.road
    if s.surface.type == "flat" and not s.obstacles:
        return build_road(s, file=file)  # no tire data needed for a level road
    radius, half = tire_envelope_lengths(vehicle)
    return build_road(s, track_m=_front_track(vehicle), tire_radius_m=radius, half_contact_m=half, file=file)


def write_profile(folder: Path, run) -> Path | None:
    """``road_profile.csv`` in the run folder for a generated or measured road (nothing for a flat one)."""
    return write_road_profile(folder, run.cd.systems.get("road"), _front_track(run.vehicle))


def run_folder_road(run) -> Road | None:
    """The road a finished run drove on, rebuilt from its folder's scenario and car (None if flat):
    the tire channels are in axes on that road's normal."""
    from fst_drake.events.registry import get_event

    sc = run.scenario
    event = get_event(run.event)
    own = event.make_road(sc, run.vehicle)
    if own is not None:
        return own
    if sc.road.surface.type == "flat" and not sc.road.obstacles:
        return None
    return scenario_road(event, sc, run.vehicle)
