"""The event contract: what every event gives the runner, the viewer, the sweep and the benchmarks.

An event is one module in :mod:`fst_drake.events` that defines a module-level
``EVENT``, an instance of a subclass of :class:`Event`. The module's name is
the event's name (``event: skidpad`` in a scenario file runs
``fst_drake/events/skidpad.py``). The registry (:mod:`fst_drake.events.registry`)
finds events by that rule, so adding one takes its module and its scenario
file, and nothing else (``docs/adding-an-event.md``).

What an event provides, in the order the runner asks for it:

1. ``settings``: the dataclass of its scenario section, the mapping named after
   the event (``skidpad: {inner_diameter_m: 15.25, ...}``). It is the single
   source of the event's geometry, for the simulation and for the drawing;
   :meth:`Event.check_settings` refuses values that do not fit together.
2. :meth:`Event.adjust_vehicle`: a change to the car the event itself implies
   (the acceleration event's launch control).
3. :meth:`Event.make_road` (optional): a road of the event's own making (the
   four-post rig's pads); by default the car drives on the scenario's ``road:``.
   :meth:`Event.make_driver`: the driver system (a :class:`~fst_drake.driver.system.DriverSystem`),
   or None for no driver (the static settle).
4. :meth:`Event.initialize`: the initial state in the simulator's context
   (the settled car placed on the track and brought to speed).
5. :meth:`Event.make_stop_condition`: a function ``(t, x, context) -> None | (status, reason)``
   of the time, the plant state [q, v] and the simulator's root context (to
   read a system's named output ports, e.g. the skid pad driver's
   ``path_progress_m``), checked every ``CHECK_PERIOD_S`` of simulated time.
6. :meth:`Event.results`: the event's results from the run's channels, a
   mapping of plain numbers, lists and mappings (``summary.json``'s ``results``).
7. :meth:`Event.plots`: figures into the run folder's ``plots/``.
8. :meth:`Event.layout`: what is drawn on the ground (lines, cones, the pad),
   used by the plots and by the Meshcat viewer alike.

An event that is not ``multibody`` (the QSS lap, ``lapsim``) replaces 2-5 by
:meth:`Event.compute`, its channels computed without the car's diagram.

Every method has a default but ``results``; an event overrides what it needs.
"""

from __future__ import annotations

import dataclasses as dc
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

if TYPE_CHECKING:  # for the annotations only: the events floor imports the assembly below it at run time
    from fst_drake.assembly.car_diagram import CarDiagram
    from fst_drake.events.runner import RunData
    from fst_drake.events.scenario import Scenario
    from fst_drake.vehicle.vehicle import Vehicle

# A stop condition (t, x, root context): the run ends when it returns (status, reason).
StopCondition = Callable[[float, np.ndarray, Any], tuple[str, str] | None]

# Colours of things on the ground, by name (the viewer and the plots map them
# to their own colour types).
LINE = "line"
CONE_BLUE = "blue"  # the left edge of a track (FS rules)
CONE_YELLOW = "yellow"  # the right edge
CONE_ORANGE = "orange"  # start, finish and timing

# FSG cone sizes (height, base diameter), m.
SMALL_CONE = (0.325, 0.228)
BIG_CONE = (0.505, 0.285)
LINE_WIDTH_M = 0.10


@dc.dataclass
class Band:
    """A painted line: a flat strip along a polyline (closed for circles)."""

    name: str
    points: np.ndarray  # (n, 2) x, y in the world frame, m
    closed: bool = False
    width: float = LINE_WIDTH_M
    colour: str = LINE


@dc.dataclass
class Cone:
    """A cone standing on the ground at (x, y), m."""

    name: str
    x: float
    y: float
    colour: str = CONE_ORANGE
    size: tuple[float, float] = SMALL_CONE  # height, base diameter, m


@dc.dataclass
class GroundLayout:
    """Everything on the ground for one event, in the run's world frame."""

    event: str
    bands: list[Band] = dc.field(default_factory=list)
    cones: list[Cone] = dc.field(default_factory=list)
    pad: tuple[float, float, float, float] = (-10.0, 10.0, -10.0, 10.0)  # xmin, xmax, ymin, ymax, m
    notes: dict[str, float] = dc.field(default_factory=dict)  # key numbers, for tests and captions

    def cone_xy(self) -> np.ndarray:
        """The cones' positions, (n, 2)."""
        return np.array([[c.x, c.y] for c in self.cones], float).reshape(-1, 2)


@dc.dataclass
class NoSettings:
    """The scenario section of an event that has no settings of its own."""


class Event:
    """The contract every event implements; see the module's docstring for the order of the calls.

    Subclasses set ``name`` (the module's name), ``title`` (for plots and
    messages) and ``settings`` (the dataclass of the scenario section named
    after the event), and override the methods they need.
    """

    name: ClassVar[str] = ""
    title: ClassVar[str] = ""
    settings: ClassVar[type] = NoSettings
    # Stream the channels to the run folder in chunks while simulating (fst_drake.events.stream): the
    # loggers hold a chunk at a time, so memory is bounded whatever the simulated time. The results
    # then see the sample-rate data only (and full_rate_channels' series): an event whose results need
    # every plant step's whole state sets this False.
    streams: ClassVar[bool] = True
    # False: an event computed without the multibody car (the QSS lap, fst_drake/events/lapsim.py). The
    # runner builds no diagram: compute() gives the channels, then results and plots as for any event.
    multibody: ClassVar[bool] = True

    def compute(self, scenario: Scenario, vehicle: Vehicle) -> dict[str, np.ndarray]:
        """The channels (``time_s`` first) of an event that is not ``multibody``."""
        raise NotImplementedError(f"event {self.name!r} is simulated (multibody), not computed")

    def full_rate_channels(self, scenario: Scenario, vehicle: Vehicle, layout) -> Any:
        """A function ``states (n, nq + nv) -> {name: (n,) array}`` for series the results need at every
        plant step (the ride's sprung-mass vertical velocity, for its acceleration), row by row; the
        runner keeps them in ``run.full_rate`` with ``time_s`` (a few numbers a step, not the state).
        Default None: none."""
        return None

    def check_settings(self, settings: Any, file: str) -> None:
        """Refuse settings that are inconsistent together (an InputError naming ``file`` and the key)."""

    def adjust_vehicle(self, scenario: Scenario, vehicle: Vehicle) -> Vehicle:
        """The car as the event runs it (default: as described)."""
        return vehicle

    def make_road(self, scenario: Scenario, vehicle: Vehicle) -> Any:
        """The road the car drives on when the event makes its own (the four-post rig's moving pads,
        a :class:`~fst_drake.tires.road.Road`); None (default): the scenario's ``road:`` section."""
        return None

    def make_driver(self, scenario: Scenario, vehicle: Vehicle, car) -> Any:
        """The driver system for ``car`` (a :class:`~fst_drake.plant.builder.CarModel`), or None."""
        return None

    def initialize(self, scenario: Scenario, cd: CarDiagram, context) -> None:
        """Set the initial state in the root ``context`` (default: the plant's default state)."""

    def make_stop_condition(self, scenario: Scenario, cd: CarDiagram) -> StopCondition | None:
        """The condition that ends the run early (default: none; it runs for ``duration``)."""
        return None

    def results(self, run: RunData) -> dict[str, Any]:
        """The event's results from ``run.channels`` (every channel against ``time_s``)."""
        raise NotImplementedError(f"event {self.name!r} defines no results")

    def plots(self, run: RunData, folder: Path) -> None:
        """Figures into ``folder`` (default: the standard set and the track map)."""
        from fst_drake.events import plots

        plots.standard(run, folder)
        plots.track(run, folder, self.layout(run.scenario.settings), title=self.title or self.name)

    def layout(self, settings: Any) -> GroundLayout:
        """What is on the ground (default: a plain pad under the car)."""
        return GroundLayout(self.name)
