"""A short skid pad run shared by the dynamic load tests: its run folder and its full-rate logs."""

from __future__ import annotations

import pytest

from tests.conftest import SCENARIOS

# Entry (~1.1 s), the turn-in onto the right circle, and a few seconds on it: enough for
# a dynamic window and for steady samples. About 5-10 s of wall time on one core.
SKIDPAD_SECONDS = 9.0


@pytest.fixture(scope="session")
def skidpad_run(tmp_path_factory):
    """(run folder, RunData, full-rate tire rows, tire channel names) of a short skid pad."""
    from fst_drake.events import runner

    out = tmp_path_factory.mktemp("skidpad") / "skidpad"
    folder, run = runner.run_scenario(
        SCENARIOS / "skidpad.yaml",
        out=out,
        overrides=[f"duration={SKIDPAD_SECONDS}", "output.full_rate_loads=true"],
        progress=False,
    )
    return folder, run, run.full_tire_rows, run.tire_channel_names
