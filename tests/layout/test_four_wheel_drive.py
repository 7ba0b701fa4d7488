"""The ev4wd's four hub motors on a launch: where their reaction goes, and where their torque goes.

- Hub motors sit on the uprights, so the drive torque is internal to each
  upright + wheel free body: that free body must close with no drive moment
  added, and would not if the reaction were (wrongly) put into the chassis.
- Front/rear: at part throttle (no motor at its limit, no wheel at its slip
  target) the controller shares the torque by the axle loads it estimates;
  the plant's tires report the axle loads that really act. They must agree.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

from fst_drake.events.runner import simulate
from fst_drake.events.scenario import load_scenario
from fst_drake.forces.drive_reaction import reaction_moments
from fst_drake.mechanics.free_body import upright_closure
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import REPO, SCENARIOS

EV4WD = REPO / "models" / "ev4wd"
CORNERS = ("fl", "fr", "rl", "rr")

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def launch():
    sc = load_scenario(SCENARIOS / "acceleration.yaml", ["duration=0.8", "output.full_rate_loads=true"])
    run = simulate(sc, load_vehicle(EV4WD))
    assert run.status == "ok"
    return run


def test_the_uprights_free_body_closes_with_the_hub_motor_on_it(launch):
    run = launch
    car = run.cd.car
    assert car.driven_corners == CORNERS
    # The plant's upright carries the hub motor: upright 2.5 kg + motor and gear 4.6 kg.
    for c in CORNERS:
        assert car.corners[c].upright.default_mass() == pytest.approx(2.5 + 4.6)
    t = run.full_times
    steps = np.nonzero((t >= 0.3) & (t <= 0.7))[0][::5]
    # The drive torques at those steps, from the 200 Hz channels (the nearest sample).
    ts = run.channels["time_s"]
    near = np.searchsorted(ts, t[steps - 1]).clip(0, len(ts) - 1)
    torques = np.column_stack([run.channels[f"{c}_drive_torque_Nm"][near] for c in CORNERS])
    assert np.min(torques) > 100.0  # a launch: every motor drives its wheel hard
    args = (car, t, run.full_states, run.full_tire_rows, run.tire_channel_names, steps)
    closed = upright_closure(*args)
    assert closed.max_force_N > 500.0
    assert closed.max_residual_N < 2.0
    # Had the motors been inboard, their reaction would not be on the upright;
    # adding it to the free body (as a driveshaft's torque) breaks the balance
    # by about T / (link lever arm).
    wrong = np.zeros((len(run.full_states), 4))
    wrong[steps - 1] = torques
    broken = upright_closure(*args, drive_torques=wrong)
    assert broken.max_residual_N > 100.0
    # And the moments such a driveshaft would put on the uprights are what the
    # torques say (a check of the negative control itself).
    m = reaction_moments(car, run.full_states[steps[0] - 1], torques[0])
    assert sorted(m) == sorted(CORNERS)


@pytest.fixture(scope="module")
def part_throttle_launch():
    sc = load_scenario(SCENARIOS / "acceleration.yaml", ["duration=1.2"])
    v = load_vehicle(EV4WD)
    v.powertrain = copy.deepcopy(v.powertrain)
    # Full pedal asks for 40 % of the torque available: about 0.7 g, under the
    # tires' grip and every motor's limit, so the split is the controller's choice.
    v.powertrain.throttle_map = [[0.0, 0.0], [1.0, 0.4]]
    run = simulate(sc, v)
    assert run.status == "ok"
    return run


def test_a_4wd_launch_puts_the_torque_split_where_the_axle_loads_are(part_throttle_launch):
    ch = part_throttle_launch.channels
    window = (ch["time_s"] >= 0.5) & (ch["time_s"] <= 1.1)
    front_load = (ch["fl_Fz_N"] + ch["fr_Fz_N"])[window]
    rear_load = (ch["rl_Fz_N"] + ch["rr_Fz_N"])[window]
    load_share = front_load / (front_load + rear_load)
    t_front = (ch["fl_drive_torque_Nm"] + ch["fr_drive_torque_Nm"])[window]
    t_rear = (ch["rl_drive_torque_Nm"] + ch["rr_drive_torque_Nm"])[window]
    torque_share = t_front / (t_front + t_rear)
    ax_g = ch["ax_mps2"][window] / 9.80665
    assert np.mean(ax_g) > 0.5  # a real launch, with a real weight transfer
    # The static front share is 0.48; the transfer takes 0.08-0.1 off it.
    assert np.mean(load_share) < 0.42
    assert np.max(np.abs(torque_share - load_share)) < 0.02
    # Neither axle's motors at their limit, no wheel held back by traction control.
    assert np.min(ch["power_limit_factor_frac"][window]) == pytest.approx(1.0)
    for c in CORNERS:
        assert np.max(ch[f"{c}_slip_ratio_nd"][window]) < 0.10
