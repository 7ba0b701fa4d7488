"""Event runs shared by the event tests: each (event, overrides) simulated once per session."""

from __future__ import annotations

import pytest

from fst_drake.events.registry import get_event
from fst_drake.events.runner import simulate
from fst_drake.events.scenario import load_scenario
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import SCENARIOS

_RUNS: dict[tuple, object] = {}


def event_run(event: str, *overrides: str):
    """The built-in car's run of ``scenarios/<event>.yaml`` with ``overrides``, with its results."""
    key = (event, overrides)
    if key not in _RUNS:
        sc = load_scenario(SCENARIOS / f"{event}.yaml", list(overrides))
        run = simulate(sc, load_vehicle())
        run.results = get_event(event).results(run)
        _RUNS[key] = run
    return _RUNS[key]


@pytest.fixture(scope="session")
def acceleration():
    return event_run("acceleration")


@pytest.fixture(scope="session")
def skidpad():
    return event_run("skidpad")
