"""The README's results table holds: every figure it quotes for the built-in car, to the digits it quotes.

A regression guard, asked for when the code was reorganised ("every event result stays what it is"):
the figures were first checked against independent reasoning by the other event tests (plausibility
bands, the point-mass and circle kinematics, the halved time step); this test only says they have not
moved. A change that moves one must say why and update the README with it.
"""

from __future__ import annotations

import pytest

from tests.events.conftest import event_run

pytestmark = pytest.mark.slow


def _quoted(value: float, quoted: float, digits: int) -> None:
    """``value`` rounds to ``quoted`` at ``digits`` decimals (half a unit in the last quoted digit)."""
    assert value == pytest.approx(quoted, abs=0.5 * 10.0**-digits + 1e-12), f"{value} is not {quoted}"


def test_acceleration(acceleration):
    r = acceleration.results
    _quoted(r["time_s"], 3.74, 2)
    _quoted(r["speed_at_finish_kmh"], 120, 0)
    _quoted(r["time_0_100_kmh_s"], 2.97, 2)


def test_braking():
    r = event_run("braking").results
    _quoted(r["stopping_distance_m"], 30.6, 1)
    _quoted(r["stopping_time_s"], 2.18, 2)
    _quoted(r["mean_decel_g"], 1.29, 2)
    assert r["wheel_lock"] is None


def test_skidpad(skidpad):
    r = skidpad.results
    _quoted(r["mean_lap_s"], 5.16, 2)
    _quoted(r["rule_book_lateral_g"], 1.29, 2)
    _quoted(r["max_offset_m"], 1.28, 2)


def test_skidpad_rigid_links():
    _quoted(event_run("skidpad", "compliant_links=false").results["mean_lap_s"], 5.14, 2)


def test_constant_radius():
    r = event_run("constant_radius").results
    _quoted(r["road_wheel_understeer_gradient_deg_per_g"], 0.14, 2)
    _quoted(r["understeer_gradient_deg_per_g"], 0.31, 2)


def test_step_steer():
    r = event_run("step_steer").results
    _quoted(r["yaw_rate_rise_time_s"], 0.10, 2)
    _quoted(r["yaw_rate_overshoot_pct"], 0.5, 1)
