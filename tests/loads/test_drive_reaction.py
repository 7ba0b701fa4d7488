"""Chassis-mounted motors: the drive torque reacts in the chassis, not in the upright."""

from __future__ import annotations

import numpy as np
import pytest

from fst_drake.events.runner import simulate
from fst_drake.events.scenario import load_scenario
from fst_drake.mechanics.free_body import upright_closure
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import SCENARIOS


@pytest.mark.slow
def test_launch_closes_only_with_the_driveshaft_torque_on_the_wheel():
    sc = load_scenario(SCENARIOS / "acceleration.yaml", ["duration=1.0", "output.full_rate_loads=true"])
    run = simulate(sc, load_vehicle())
    assert run.status == "ok" and run.full_drive_torques is not None
    t = run.full_times
    steps = np.nonzero((t >= 0.3) & (t <= 0.8))[0][::5]
    assert np.min(run.full_drive_torques[steps - 1]) > 100.0  # the launch: hundreds of N m per wheel
    args = (run.cd.car, t, run.full_states, run.full_tire_rows, run.tire_channel_names, steps)
    with_shaft = upright_closure(*args, drive_torques=run.full_drive_torques)
    assert with_shaft.max_residual_N < 2.0
    # Leaving the driveshaft's torque out of the upright's free body breaks it by
    # about T / (link lever arm): the torque really is not reacted by the upright.
    without = upright_closure(*args)
    assert without.max_residual_N > 100.0
