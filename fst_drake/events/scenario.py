"""Scenario files: what to simulate, loaded into typed dataclasses.

A scenario names its event and its settings. The settings every event shares
(the plant step, the duration, the road, the outputs, the driver) are the
fields of :class:`Scenario`; the event's own section, the mapping named after
the event, has the dataclass its event declares (``Event.settings``, see
:mod:`fst_drake.events.base`), and :func:`scenario_class` adds it as one more
field. ``--set KEY=VALUE`` on the command line overrides any key (dotted paths
into the file) before the file is checked.
"""

import dataclasses as dc
import functools
from pathlib import Path
from typing import Any

from fst_drake.driver.config import DriverDef
from fst_drake.driver.config import validate as validate_driver
from fst_drake.errors import InputError
from fst_drake.events.base import Event
from fst_drake.events.registry import UnknownEvent, get_event
from fst_drake.vehicle.yaml_io import apply_overrides, load_typed, number, optional, positive, read_yaml

# The plant step each event's results were shown converged at (README); a run
# with a coarser step is flagged (summary.json "warnings").
CONVERGED_TIME_STEP_S = 0.002


@dc.dataclass
class SurfaceDef:
    # flat | iso8608 (a generated ISO 8608 profile) | crg (an OpenCRG file).
    type: str = optional("flat")
    # ISO 8608 roughness class A-H (the file's key is `class`; `road_class` is read too).
    road_class: str = optional("C")
    # Random seed of the generated profile (the same seed gives the same road).
    seed: int = optional(1)
    # Length of the generated profile from x = 0, m (the car starts at x = 0).
    length_m: float = positive(500.0, unit="m", optional=True)
    # How the left and right tracks relate: correlated (isotropic road), independent, identical.
    left_right: str = optional("correlated")
    # The .crg file (relative to the scenario file); its reference line is laid along +x from x = 0.
    file: str = optional("")


@dc.dataclass
class ObstacleDef:
    # bump | kerb | pothole | step (fst_drake.tires.obstacles).
    type: str = "bump"
    x_m: float = number(0.0, unit="m")
    height_m: float = positive(0.03, unit="m")
    length_m: float = positive(0.5, unit="m", optional=True)
    side: str = optional("both")  # both | left (y > 0) | right (y < 0)


@dc.dataclass
class FrictionZoneDef:
    x_m: list[float] = dc.field(
        default_factory=lambda: [0.0, 0.0], metadata={"length": 2, "unit": "m", "what": "[x_start, x_end]"}
    )
    side: str = optional("both")
    scale: float = positive(1.0)


@dc.dataclass
class RoadDef:
    # Scale on the tires' friction (LMUX, LMUY): 1 dry, about 0.6-0.7 on a wet pad.
    friction_scale: float = positive(1.0, optional=True)
    surface: SurfaceDef = optional(SurfaceDef)
    obstacles: list[ObstacleDef] = optional(list)
    # Patches of other friction (split mu), on top of friction_scale.
    friction_zones: list[FrictionZoneDef] = optional(list)


@dc.dataclass
class OutputDef:
    # Rows per second in timeseries.csv (the plant is stepped at 1 / time_step).
    sample_rate_hz: float = positive(200.0, unit="Hz", optional=True)
    # Keep the tire channels and drive torques of every plant step in memory
    # (RunData.full_tire_rows, full_drive_torques) for free-body checks; always
    # on for a rigid-link run, whose link loads need them.
    full_rate_loads: bool = optional(False)
    # Draw the event's figures into plots/ (false: a quicker run, e.g. the points of a sweep).
    plots: bool = optional(True)


@dc.dataclass
class Scenario:
    """The settings every event shares; :func:`scenario_class` adds the event's own section."""

    event: str = ""
    description: str = optional("")
    time_step: float = positive(1e-3, unit="s")
    duration: float = positive(3.0, unit="s")
    compliant_links: bool = optional(True)
    road: RoadDef = optional(RoadDef)
    output: OutputDef = optional(OutputDef)
    # The driver's settings; each event fills in what it needs (its path,
    # its speed target) and keeps what the file sets.
    driver: DriverDef | None = optional(None)

    @property
    def settings(self) -> Any:
        """The event's own section (the dataclass its event declares)."""
        return getattr(self, self.event)


_CLASS_PREFIX = "Scenario_"


@functools.cache
def scenario_class(event: Event) -> type:
    """The scenario dataclass of ``event``: :class:`Scenario` plus its section, named after it.

    It is found again by name in this module (``Scenario_skidpad``), so a scenario pickles (the
    plot helper and the sweep's workers get theirs that way).
    """
    section = dc.field(default_factory=event.settings, metadata={"optional": True})
    cls = dc.make_dataclass(f"{_CLASS_PREFIX}{event.name}", [(event.name, event.settings, section)], bases=(Scenario,))
    cls.__module__ = __name__
    return cls


def __getattr__(name: str) -> type:
    # Module attribute lookup for the per-event scenario classes (pickle's way back to them).
    if name.startswith(_CLASS_PREFIX):
        try:
            return scenario_class(get_event(name[len(_CLASS_PREFIX) :]))
        except UnknownEvent:
            pass
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def make_scenario(event_name: str, **fields: Any) -> Scenario:
    """A scenario for ``event_name`` built in code (tests, the settle, the K&C rig)."""
    return scenario_class(get_event(event_name))(event=event_name, **fields)


def load_scenario(path: Path, overrides: list[str] | None = None) -> Scenario:
    """Load and check a scenario file with the ``--set`` overrides applied (``vehicle.*`` ones are skipped)."""
    path = Path(path)
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise InputError(path, None, "expected a mapping of scenario fields")
    data = apply_overrides(data, [o for o in overrides or [] if not o.startswith("vehicle.")], str(path))
    return parse_scenario(data, str(path))


def parse_scenario(data: Any, file: str) -> Scenario:
    """A scenario from its parsed mapping (a file's, or a run folder's ``scenario.yaml``), checked."""
    if not isinstance(data, dict):
        raise InputError(file, None, "expected a mapping of scenario fields")
    if "event" not in data:
        raise InputError(file, "event", "missing key")
    try:
        event = get_event(data["event"])
    except UnknownEvent as exc:
        raise InputError(file, "event", str(exc)) from None
    _road_class_key(data, file)
    scenario = load_typed(Path(file), scenario_class(event), data=data, display=file)
    check_road(scenario.road, file)
    if scenario.output.sample_rate_hz * scenario.time_step > 1.0 + 1e-9:
        raise InputError(file, "output.sample_rate_hz", "expected no more than one row per plant step")
    event.check_settings(scenario.settings, file)
    if scenario.driver is not None:
        validate_driver(scenario.driver, file)
    return scenario


def _road_class_key(data: dict, file: str) -> None:
    """Read the surface's ``class`` key (a Python keyword, so the field is ``road_class``)."""
    surface = (data.get("road") or {}).get("surface") if isinstance(data.get("road"), dict) else None
    if isinstance(surface, dict) and "class" in surface:
        if "road_class" in surface:
            raise InputError(file, "road.surface.class", "expected class or road_class, not both")
        surface["road_class"] = surface.pop("class")


def check_road(road: RoadDef, file: str) -> None:
    """Refuse a road that cannot be built: unknown surface, class or side, a missing .crg, obstacles off it.

    A relative ``.crg`` path is made absolute (from the scenario file's folder)
    so the run folder's copy of the scenario still finds it.
    """
    from fst_drake.tires.iso8608 import CLASS_LEVELS_M3
    from fst_drake.tires.obstacles import OBSTACLE_TYPES, SIDES

    s = road.surface
    if s.type not in ("flat", "iso8608", "crg"):
        raise InputError(file, "road.surface.type", f"expected flat, iso8608 or crg, got {s.type!r}")
    if s.type == "iso8608":
        if s.road_class not in CLASS_LEVELS_M3:
            raise InputError(file, "road.surface.class", f"expected an ISO 8608 class A-H, got {s.road_class!r}")
        if s.left_right not in ("correlated", "independent", "identical"):
            raise InputError(
                file, "road.surface.left_right", f"expected correlated, independent or identical, got {s.left_right!r}"
            )
        if s.length_m > 20000.0:
            raise InputError(file, "road.surface.length_m", f"expected at most 20000 m, got {s.length_m:g}")
    if s.type == "crg":
        if not s.file:
            raise InputError(file, "road.surface.file", "expected the path of a .crg file, got nothing")
        path = Path(s.file)
        if not path.is_absolute():
            path = (Path(file).parent / path).resolve()
        if not path.is_file():
            raise InputError(file, "road.surface.file", f"expected a .crg file, got {s.file!r} (not found)")
        s.file = str(path)
        from fst_drake.tires.road_build import read_crg

        read_crg(s.file, file)  # a malformed file is refused before any run folder is begun
    x_end = s.length_m if s.type == "iso8608" else None
    for i, ob in enumerate(road.obstacles):
        key = f"road.obstacles[{i}]"
        if ob.type not in OBSTACLE_TYPES:
            raise InputError(file, f"{key}.type", f"expected one of {', '.join(OBSTACLE_TYPES)}, got {ob.type!r}")
        if ob.side not in SIDES:
            raise InputError(file, f"{key}.side", f"expected one of {', '.join(SIDES)}, got {ob.side!r}")
        if ob.height_m > 0.3:
            raise InputError(file, f"{key}.height_m", f"expected at most 0.3 m, got {ob.height_m:g}")
        end = ob.x_m + (0.0 if ob.type == "step" else ob.length_m)
        if x_end is not None and (ob.x_m < 0.0 or end > x_end):
            raise InputError(
                file, f"{key}.x_m", f"expected the obstacle on the road (0 to {x_end:g} m), got {ob.x_m:g} to {end:g} m"
            )
        if x_end is None and abs(ob.x_m) > 20000.0:
            raise InputError(file, f"{key}.x_m", f"expected within 20000 m of the start, got {ob.x_m:g}")
    for i, z in enumerate(road.friction_zones):
        key = f"road.friction_zones[{i}]"
        if not z.x_m[1] > z.x_m[0]:
            raise InputError(file, f"{key}.x_m", f"expected [x_start, x_end] with x_end > x_start, got {z.x_m}")
        if z.side not in SIDES:
            raise InputError(file, f"{key}.side", f"expected one of {', '.join(SIDES)}, got {z.side!r}")


def time_step_warnings(scenario: Scenario) -> list[str]:
    """Warnings for settings the results were not shown converged at."""
    if scenario.time_step > CONVERGED_TIME_STEP_S * (1 + 1e-9):
        return [
            f"time_step {scenario.time_step:g} s is coarser than the {CONVERGED_TIME_STEP_S:g} s the events "
            "were shown converged at: the results may be off (halve it and compare)"
        ]
    return []
