"""The standard events end to end: plausible results, converged in the time step.

Plausibility bands are those of the issue (a 2013-class RWD electric FS car)
and the rule book's numbers; convergence is the change when the plant step is
halved.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from fst_drake.cli.main import main
from fst_drake.constants import G
from tests.conftest import SCENARIOS
from tests.events.conftest import event_run

_run = event_run


@pytest.mark.slow
def test_acceleration_is_plausible(acceleration):
    r = acceleration.results
    assert acceleration.status == "ok"
    assert 3.6 <= r["time_s"] <= 4.6
    # The peak acceleration is above the mean between the lines, (v_finish - v_start) / t.
    ch = acceleration.channels
    v_start = float(np.interp(r["start_line_time_s"], ch["time_s"], ch["speed_mps"]))
    mean_ax = (r["speed_at_finish_kmh"] / 3.6 - v_start) / r["time_s"] / G
    assert r["peak_ax_g"] > mean_ax > 0.5
    assert r["time_0_100_kmh_s"] < r["time_s"]
    assert r["speed_at_finish_kmh"] > 100.0
    assert r["max_lateral_offset_m"] < 0.5


@pytest.mark.slow
def test_skidpad_is_plausible_and_judged_by_its_tires(skidpad):
    r = skidpad.results
    assert skidpad.status == "ok", skidpad.reason
    assert 4.6 <= r["mean_lap_s"] <= 5.8
    assert r["max_offset_m"] <= 1.5
    # The lane is judged from the contact patches, which run wider than the vehicle origin;
    # each cone the outline touches costs 0.125 s.
    assert r["max_patch_offset_m"] > r["max_offset_m"]
    assert r["in_lane"] == (r["max_patch_offset_m"] <= 1.5)
    assert r["penalised_mean_lap_s"] == pytest.approx(r["mean_lap_s"] + 0.125 * r["cones_hit"], abs=1e-12)
    # The rule book's lateral acceleration is the centripetal acceleration of a circle of
    # diameter D = 17.10 m lapped in the mean time: (2 pi / t)^2 (D / 2) / g (its 2.012 is 2 pi^2 / g).
    t = r["mean_lap_s"]
    assert r["rule_book_lateral_g"] == pytest.approx((2 * math.pi / t) ** 2 * (17.10 / 2) / G, rel=2e-3)
    # The measured one near v^2 / R of the timed speed on the lane's centre line.
    assert r["measured_lateral_g"] == pytest.approx(r["timed_speed_mps"] ** 2 / 9.125 / G, rel=0.1)
    # The lap is a circle of 9.125 m: the mean speed over the timed laps gives the lap time.
    assert t == pytest.approx(2 * math.pi * 9.125 / r["timed_speed_mps"], rel=0.05)


@pytest.mark.slow
def test_braking_from_100_without_a_locked_wheel():
    run = _run("braking")
    r = run.results
    assert run.status == "ok"
    assert r["wheel_lock"] is None
    v0 = r["speed_at_brake_on_kmh"] / 3.6
    # Stopping distance and time agree with the mean deceleration: s = v0^2 / (2 a), t = v0 / a.
    a = r["mean_decel_g"] * G
    assert r["stopping_distance_m"] == pytest.approx(v0**2 / (2 * a), rel=0.08)
    assert 1.0 < r["mean_decel_g"] < 1.8


@pytest.mark.slow
def test_halving_the_time_step_changes_the_results_little(acceleration, skidpad):
    acc_fine = _run("acceleration", "time_step=0.001")
    assert acc_fine.results["time_s"] == pytest.approx(acceleration.results["time_s"], rel=0.005)
    skid_fine = _run("skidpad", "time_step=0.001")
    assert skid_fine.results["mean_lap_s"] == pytest.approx(skidpad.results["mean_lap_s"], rel=0.005)


@pytest.mark.slow
def test_acceleration_command_line_writes_plots(tmp_path, capsys):
    out = tmp_path / "acc"
    assert main(["run", str(SCENARIOS / "acceleration.yaml"), "--out", str(out), "--quiet"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "ok" and summary["real_time_factor"] > 0
    for png in ("speed_acceleration.png", "gg_diagram.png", "tire_loads.png", "track.png", "battery.png"):
        assert (out / "plots" / png).stat().st_size > 1000
    header = (out / "timeseries.csv").read_text().splitlines()[0].split(",")
    for col in (
        "time_s",
        "vx_mps",
        "ax_mps2",
        "fl_Fx_N",
        "rr_Fz_N",
        "rl_slip_ratio",
        "fl_steer_rad",
        "rl_motor_torque_Nm",
        "fl_brake_torque_Nm",
        "fl_tie_rod_N",
        "rr_toe_rod_N",
        "fl_spring_N",
        "front_arb_torque_Nm",
        "aero_drag_N",
        "steering_wheel_rad",
        "throttle_frac",
        "brake_pedal_N",
        "battery_power_W",
        "battery_voltage_V",
        "battery_current_A",
        "battery_soc",
    ):
        assert col in header, col
