"""Result calculations on constructed trajectories with known answers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.events.timing import (
    first_crossing,
    segment_crossings,
    skidpad_lateral_g,
    step_response,
    understeer_gradient,
)


def test_acceleration_run_crossings_under_constant_acceleration():
    a = 9.0
    t = np.linspace(0, 5, 5001)
    s = 0.5 * a * t**2 - 0.3  # staged 0.3 m behind the start line
    t_start = first_crossing(t, s, 0.0)
    t_finish = first_crossing(t, s, 75.0)
    assert t_start == pytest.approx(math.sqrt(2 * 0.3 / a), abs=1e-5)
    assert t_finish - t_start == pytest.approx(math.sqrt(2 * 75.3 / a) - math.sqrt(0.6 / a), abs=1e-5)
    assert first_crossing(t, s, 500.0) is None


def test_laps_on_a_circle_are_its_period():
    R, omega = 9.125, 2 * math.pi / 5.0  # a 5 s lap
    t = np.linspace(0, 20, 8001)
    # Clockwise round the right circle (centre (0, -R)) starting at the origin heading +x.
    x = R * np.sin(omega * t)
    y = -R + R * np.cos(omega * t)
    crossings = segment_crossings(t, x, y, (0.0, 1.5), (0.0, -1.5))  # the start line at the crossing point
    laps = np.diff(crossings)
    assert len(laps) == 3
    np.testing.assert_allclose(laps, 5.0, atol=1e-3)


def test_rule_book_lateral_g():
    assert skidpad_lateral_g(5.0) == pytest.approx(1.376, abs=1e-3)  # "1.38 g at 5.0 s"


def test_step_response_first_and_second_order():
    t = np.linspace(0, 6, 60001)
    tau = 0.2
    y1 = np.where(t < 1.0, 0.0, 1.0 - np.exp(-(t - 1.0) / tau))
    r1 = step_response(t, y1, 1.0)
    assert r1["rise_time_s"] == pytest.approx(tau * math.log(9), rel=1e-3)
    assert r1["overshoot_pct"] == pytest.approx(0.0, abs=1e-6)
    zeta, wn = 0.4, 8.0
    wd = wn * math.sqrt(1 - zeta**2)
    tt = np.clip(t - 1.0, 0, None)
    y2 = np.where(
        t < 1.0, 0.0, 1 - np.exp(-zeta * wn * tt) * (np.cos(wd * tt) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * tt))
    )
    r2 = step_response(t, 3.0 * y2, 1.0)
    assert r2["overshoot_pct"] == pytest.approx(100 * math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2)), rel=1e-3)
    assert r2["steady_value"] == pytest.approx(3.0, rel=1e-4)


def test_understeer_gradient_recovers_a_known_slope():
    rng = np.random.default_rng(1)
    L, R, K = 1.575, 30.0, 1.3  # deg/g
    ay = np.linspace(0.05, 1.2, 200) * 9.80665
    delta = L / R + math.radians(K) * ay / 9.80665 + rng.normal(0, 1e-4, ay.size)
    out = understeer_gradient(ay, delta, L, R, ay_max_g=0.6)
    assert out["understeer_gradient_deg_per_g"] == pytest.approx(K, abs=0.02)
    assert out["fit_intercept_deg"] == pytest.approx(math.degrees(L / R), abs=0.01)
