"""The standard events end to end: plausible results, converged in the time step.

Plausibility bands are those of the issue (a 2013-class RWD electric FS car)
and the rule book's numbers; convergence is the change when the plant step is
halved.
"""

from __future__ import annotations

import json

import pytest

from fst_drake.cli.main import main
from fst_drake.events.registry import get_event
from fst_drake.events.runner import simulate
from fst_drake.events.scenario import load_scenario
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import SCENARIOS


def _run(event: str, *overrides: str):
    sc = load_scenario(SCENARIOS / f"{event}.yaml", list(overrides))
    run = simulate(sc, load_vehicle())
    run.results = get_event(event).results(run)
    return run


@pytest.fixture(scope="module")
def acceleration():
    return _run("acceleration")


@pytest.fixture(scope="module")
def skidpad():
    return _run("skidpad")


def test_acceleration_is_plausible(acceleration):
    r = acceleration.results
    assert acceleration.status == "ok"
    assert 3.6 <= r["time_s"] <= 4.6
    # The peak acceleration is above the mean between the lines, (v_finish - v_start) / t.
    import numpy as np

    ch = acceleration.channels
    v_start = float(np.interp(r["start_line_time_s"], ch["time_s"], ch["speed_mps"]))
    mean_ax = (r["speed_at_finish_kmh"] / 3.6 - v_start) / r["time_s"] / 9.81
    assert r["peak_ax_g"] > mean_ax > 0.5
    assert r["time_0_100_kmh_s"] < r["time_s"]
    assert r["speed_at_finish_kmh"] > 100.0
    assert r["max_lateral_offset_m"] < 0.5


def test_skidpad_is_plausible_and_in_the_lane(skidpad):
    r = skidpad.results
    assert skidpad.status == "ok", skidpad.reason
    assert 4.6 <= r["mean_lap_s"] <= 5.8
    assert r["in_lane"] and r["max_offset_m"] <= 1.5
    # The rule-book lateral acceleration from the lap time, and the speed it implies.
    assert r["lateral_g"] == pytest.approx(2.012 * 17.10 / r["mean_lap_s"] ** 2, rel=1e-9)
    # The lap is a circle of 9.125 m: the mean speed over the timed laps gives the lap time.
    assert r["mean_lap_s"] == pytest.approx(2 * 3.14159265 * 9.125 / r["timed_speed_mps"], rel=0.05)


def test_braking_from_100_without_a_locked_wheel():
    run = _run("braking")
    r = run.results
    assert run.status == "ok"
    assert r["wheel_lock"] is None
    v0 = r["speed_at_brake_on_kmh"] / 3.6
    # Stopping distance and time agree with the mean deceleration: s = v0^2 / (2 a), t = v0 / a.
    a = r["mean_decel_g"] * 9.81
    assert r["stopping_distance_m"] == pytest.approx(v0**2 / (2 * a), rel=0.08)
    assert 1.0 < r["mean_decel_g"] < 1.8


def test_halving_the_time_step_changes_the_results_little(acceleration, skidpad):
    acc_fine = _run("acceleration", "time_step=0.001")
    assert acc_fine.results["time_s"] == pytest.approx(acceleration.results["time_s"], rel=0.005)
    skid_fine = _run("skidpad", "time_step=0.001")
    assert skid_fine.results["mean_lap_s"] == pytest.approx(skidpad.results["mean_lap_s"], rel=0.005)


def test_acceleration_command_line_writes_plots(tmp_path, capsys):
    out = tmp_path / "acc"
    assert main(["run", str(SCENARIOS / "acceleration.yaml"), "--out", str(out), "--quiet"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "ok" and summary["real_time_factor"] > 0
    for png in ("speed_acceleration.png", "gg_diagram.png", "tire_loads.png", "track.png", "battery.png"):
        assert (out / "plots" / png).stat().st_size > 1000
    header = (out / "timeseries.csv").read_text().splitlines()[0].split(",")
    for col in ("time_s", "vx_mps", "ax_mps2", "fl_Fx_N", "rr_Fz_N", "rl_slip_ratio", "fl_steer_rad",
                "rl_motor_torque_Nm", "fl_brake_torque_Nm", "fl_tie_rod_N", "rr_toe_rod_N", "fl_spring_N",
                "front_arb_torque_Nm", "aero_drag_N", "steering_wheel_rad", "throttle_frac", "brake_pedal_N",
                "battery_power_W", "battery_voltage_V", "battery_current_A", "battery_soc"):
        assert col in header, col
