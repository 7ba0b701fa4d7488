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
from typing import Any, Optional

from fst_drake.driver.config import DriverDef
from fst_drake.driver.config import validate as validate_driver
from fst_drake.errors import InputError
from fst_drake.events.base import Event
from fst_drake.events.registry import UnknownEvent, get_event
from fst_drake.vehicle.yaml_io import apply_overrides, load_typed, optional, positive, read_yaml

# The plant step each event's results were shown converged at (README); a run
# with a coarser step is flagged (summary.json "warnings").
CONVERGED_TIME_STEP_S = 0.002


@dc.dataclass
class RoadDef:
    # Scale on the tires' friction (LMUX, LMUY): 1 dry, about 0.6-0.7 on a wet pad.
    friction_scale: float = positive(1.0, optional=True)


@dc.dataclass
class OutputDef:
    # Rows per second in timeseries.csv (the plant is stepped at 1 / time_step).
    sample_rate_hz: float = positive(200.0, unit="Hz", optional=True)
    # Keep the tire channels and drive torques of every plant step in memory
    # (RunData.full_tire_rows, full_drive_torques) for free-body checks; always
    # on for a rigid-link run, whose link loads need them.
    full_rate_loads: bool = optional(False)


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
    driver: Optional[DriverDef] = optional(None)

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
    cls = dc.make_dataclass(f"{_CLASS_PREFIX}{event.name}", [(event.name, event.settings, section)],
                            bases=(Scenario,))
    cls.__module__ = __name__
    return cls


def __getattr__(name: str) -> type:
    # Module attribute lookup for the per-event scenario classes (pickle's way back to them).
    if name.startswith(_CLASS_PREFIX):
        try:
            return scenario_class(get_event(name[len(_CLASS_PREFIX):]))
        except UnknownEvent:
            pass
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def make_scenario(event_name: str, **fields: Any) -> Scenario:
    """A scenario for ``event_name`` built in code (tests, the settle, the K&C rig)."""
    return scenario_class(get_event(event_name))(event=event_name, **fields)


def load_scenario(path: Path, overrides: Optional[list[str]] = None) -> Scenario:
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
    scenario = load_typed(Path(file), scenario_class(event), data=data, display=file)
    if scenario.output.sample_rate_hz * scenario.time_step > 1.0 + 1e-9:
        raise InputError(file, "output.sample_rate_hz", "expected no more than one row per plant step")
    event.check_settings(scenario.settings, file)
    if scenario.driver is not None:
        validate_driver(scenario.driver, file)
    return scenario


def time_step_warnings(scenario: Scenario) -> list[str]:
    """Warnings for settings the results were not shown converged at."""
    if scenario.time_step > CONVERGED_TIME_STEP_S * (1 + 1e-9):
        return [f"time_step {scenario.time_step:g} s is coarser than the {CONVERGED_TIME_STEP_S:g} s the events "
                "were shown converged at: the results may be off (halve it and compare)"]
    return []
