"""The QSS solver against analytic point-mass laps, and the car's envelope against free-body limits."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.constants import G
from fst_drake.lapsim.envelope import point_mass_envelope
from fst_drake.lapsim.qss import corner_limit, solve


@pytest.mark.parametrize("R, mu", [(9.125, 1.4), (20.0, 1.0), (50.0, 1.6)])
def test_circle_flying_lap(R, mu):
    n = 400
    L = 2 * math.pi * R
    s = np.linspace(0, L, n, endpoint=False)
    env = point_mass_envelope(mu)
    p = solve(s, np.full(n, 1.0 / R), env, closed=True, lap_length=L)
    v = math.sqrt(mu * G * R)  # a = v^2 / R = mu g
    assert np.allclose(p.v, v, rtol=1e-3)
    assert p.lap_time == pytest.approx(L / v, rel=1e-3)


def test_straight_accelerate_then_brake():
    a, b, L = 8.0, 12.0, 200.0
    s = np.linspace(0, L, 2001)
    env = point_mass_envelope(2.0, ax_drive=a, ax_brake=b)
    p = solve(s, np.zeros_like(s), env, closed=False, v_start=0.0, v_end=0.0)
    # Peak where accelerating from rest meets braking to rest: v^2 = 2 a x = 2 b (L - x).
    vp = math.sqrt(2 * L * a * b / (a + b))
    t = vp / a + vp / b
    assert p.v.max() == pytest.approx(vp, rel=2e-3)
    assert p.lap_time == pytest.approx(t, rel=2e-3)
    assert p.ax.max() == pytest.approx(a, rel=1e-2)
    assert p.ax.min() == pytest.approx(-b, rel=1e-2)


def test_corner_limit_with_speed_dependent_grip():
    # a_y,max = mu g + c v^2 (downforce): v^2 (k - c) = mu g.
    env = point_mass_envelope(1.5)
    c = 0.01
    env.ay_max = 1.5 * G + c * env.v**2
    k = np.array([1 / 10.0, 1 / 30.0])
    vc = corner_limit(k, env)
    expect = np.sqrt(1.5 * G / (k - c))
    assert vc == pytest.approx(expect, rel=5e-3)


def test_hairpin_between_straights_slower_than_its_radius_allows_nowhere():
    # A flying lap of a stadium: nowhere above the corner limit, apexes at it.
    R, Ls = 15.0, 80.0
    ds = 0.5
    lengths = [Ls, math.pi * R, Ls, math.pi * R]
    kap = [0.0, 1 / R, 0.0, 1 / R]
    s_parts, k_parts, s0 = [], [], 0.0
    for L, k in zip(lengths, kap):
        m = int(L / ds)
        s_parts.append(s0 + np.arange(m) * (L / m))
        k_parts.append(np.full(m, k))
        s0 += L
    s, k = np.concatenate(s_parts), np.concatenate(k_parts)
    env = point_mass_envelope(1.5, ax_drive=6.0, ax_brake=14.0)
    p = solve(s, k, env, closed=True, lap_length=s0)
    v_apex = math.sqrt(1.5 * G * R)
    assert np.all(p.v <= p.v_corner + 1e-9)
    assert p.v[k > 0].min() == pytest.approx(v_apex, rel=1e-3)
    # Straight: accelerate from the apex speed over 80 m (with the ellipse at zero ay: full a).
    v_top = math.sqrt(v_apex**2 + 2 * 6.0 * Ls * 14.0 / (6.0 + 14.0))
    assert p.v.max() == pytest.approx(v_top, rel=0.01)
