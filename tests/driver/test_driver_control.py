"""The driver's control laws on their own: speed PI anti-windup, pure pursuit geometry, rate limit."""

import math

import pytest

from fst_drake.driver.control import pure_pursuit, rate_limit, speed_pi


def test_speed_pi_proportional_integral_and_limits():
    u, i = speed_pi(0.5, 0.0, 0.01, kp=0.4, ki=0.5, lo=-1.0, hi=1.0, band_mps=1.0)
    assert i == pytest.approx(0.005)
    assert u == pytest.approx(0.4 * 0.5 + 0.5 * 0.005)
    # Outside the band: pure proportional, integral reset.
    u, i = speed_pi(-10.0, 0.3, 0.01, kp=0.4, ki=0.5, lo=-1.0, hi=1.0, band_mps=1.0)
    assert (u, i) == (-1.0, 0.0)
    # Saturated in the error's direction: frozen.
    u, i = speed_pi(0.9, 1.9, 0.01, kp=0.4, ki=0.5, lo=-1.0, hi=1.0, band_mps=1.0)
    assert u == 1.0 and i == 1.9
    # Throttle-only controller never brakes.
    u, _ = speed_pi(-0.5, 0.0, 0.01, kp=0.4, ki=0.5, lo=0.0, hi=1.0, band_mps=1.0)
    assert u == 0.0


def test_pure_pursuit_arc_through_the_target():
    # Target on a circle of radius R through the rear axle, tangent to the heading.
    r, L = 9.125, 1.55
    ang = 0.4
    tx, ty = r * math.sin(ang), r * (1 - math.cos(ang))
    steer, kappa = pure_pursuit(0.0, 0.0, 0.0, tx, ty, L)
    assert kappa == pytest.approx(1.0 / r)
    assert steer == pytest.approx(math.atan(L / r))
    steer_r, _ = pure_pursuit(0.0, 0.0, 0.0, tx, -ty, L)
    assert steer_r == pytest.approx(-steer)
    assert pure_pursuit(0.0, 0.0, 0.0, 5.0, 0.0, L) == (0.0, 0.0)


def test_rate_limit():
    assert rate_limit(0.0, 1.0, 8.0, 0.005, 2.5) == pytest.approx(0.04)
    assert rate_limit(0.0, 0.01, 8.0, 0.005, 2.5) == pytest.approx(0.01)
    assert rate_limit(2.49, 3.0, 8.0, 0.005, 2.5) == 2.5


def test_tracking_steer_returns_a_bicycle_to_its_line_as_a_critically_damped_oscillator():
    """A kinematic bicycle (rear-axle reference, so its course is its heading) 0.3 m beside a straight
    line, steered only by tracking_steer: small-angle theory gives y'' + 2 zeta omega y' + omega^2 y = 0,
    so with zeta = 1 the offset is y0 (1 + omega t) exp(-omega t), with no overshoot."""
    import math

    from fst_drake.driver.control import tracking_steer

    L, v, omega, zeta, y0 = 1.53, 10.0, 2.0, 1.0, 0.3
    x, y, psi, dt = 0.0, y0, 0.0, 1e-4
    worst = 0.0
    for k in range(int(3.0 / dt)):
        t = k * dt
        worst = max(worst, abs(y - y0 * (1.0 + omega * t) * math.exp(-omega * t)))
        assert y > -1e-3  # never across the line
        delta = tracking_steer(y, psi, v, L, omega, zeta)
        x += v * math.cos(psi) * dt
        y += v * math.sin(psi) * dt
        psi += v * math.tan(delta) / L * dt
    assert worst < 0.02 * y0
    assert abs(y) < 0.02 * y0 and abs(psi) < 1e-3
