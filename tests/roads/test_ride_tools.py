"""The ride tools on known answers: ISO 2631-1's Wk weighting against the standard's table, the FRF
estimates on a single-degree-of-freedom oscillator, the four-post pads."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.events.frf import frf_h1, half_power_damping, peak, quadrature_frequency
from fst_drake.events.iso2631 import weighted_rms, wk_response
from fst_drake.tires.road import PadRoad

# ISO 2631-1:1997 Table A.3, Wk (x 1000) at some one-third-octave centre frequencies.
WK_TABLE = {0.5: 418, 1.0: 482, 2.0: 531, 4.0: 967, 5.0: 1039, 8.0: 1036, 10.0: 988, 16.0: 768, 31.5: 405}


@pytest.mark.parametrize("f, w", sorted(WK_TABLE.items()))
def test_wk_weighting_against_the_standard_table(f, w):
    assert abs(wk_response(f)) == pytest.approx(w / 1000.0, rel=0.02)


def test_weighted_rms_of_a_sine():
    dt = 1e-3
    t = np.arange(0, 20.0, dt)
    a = 2.0 * np.sin(2 * np.pi * 5.0 * t)  # 5 Hz, rms sqrt(2)
    assert weighted_rms(a, dt) == pytest.approx(math.sqrt(2.0) * 1.039, rel=0.02)


def sdof_response(fn, zeta, x, dt):
    """Base-excited mass on spring + damper, integrated exactly enough (RK4, dt small)."""
    wn = 2 * np.pi * fn
    z = v = 0.0
    xd = np.gradient(x, dt)
    out = np.empty_like(x)
    for i in range(len(x)):
        out[i] = z
        acc = lambda zz, vv: -2 * zeta * wn * (vv - xd[i]) - wn * wn * (zz - x[i])  # noqa: E731
        k1z, k1v = v, acc(z, v)
        k2z, k2v = v + 0.5 * dt * k1v, acc(z + 0.5 * dt * k1z, v + 0.5 * dt * k1v)
        k3z, k3v = v + 0.5 * dt * k2v, acc(z + 0.5 * dt * k2z, v + 0.5 * dt * k2v)
        k4z, k4v = v + dt * k3v, acc(z + dt * k3z, v + dt * k3v)
        z += dt / 6 * (k1z + 2 * k2z + 2 * k3z + k4z)
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
    return out


def test_frf_of_a_lightly_damped_oscillator():
    dt = 2e-3
    rng = np.random.default_rng(0)
    x = np.convolve(rng.standard_normal(100_000), np.ones(5) / 5, "same")
    fn, zeta = 3.0, 0.08
    y = sdof_response(fn, zeta, x, dt)
    f, h, coh = frf_h1(x, y, dt, segment_s=20.0)
    # Base excitation: |H| peaks near fn sqrt(1 - 2 zeta^2)-ish; with light damping within 1 %.
    assert peak(f, h, (1.0, 6.0))[0] == pytest.approx(fn, rel=0.01)
    assert half_power_damping(f, h, (1.0, 6.0)) == pytest.approx(zeta, rel=0.2)
    # Relative displacement (y - x) / x = w^2 / (wn^2 - w^2 + 2 i zeta wn w): 90 deg lag at wn exactly.
    _, hr, _ = frf_h1(x, y - x, dt, segment_s=20.0)
    assert quadrature_frequency(f, hr, (1.0, 6.0), smooth_hz=0.2) == pytest.approx(fn, rel=0.01)
    assert np.median(coh[(f > 1) & (f < 6)]) > 0.95


def test_pad_road_moves_each_quadrant():
    road = PadRoad(-0.8, {"fl": lambda t: 0.01 * t, "fr": lambda t: -0.01, "rl": lambda t: 0.0, "rr": lambda t: 0.02})
    road.set_time(2.0)
    assert road.height(0.0, 0.6) == pytest.approx(0.02)
    assert road.height(0.0, -0.6) == pytest.approx(-0.01)
    assert road.height(-1.5, 0.6) == 0.0
    assert road.height(-1.5, -0.6) == pytest.approx(0.02)
    (c, n) = road.contact((0.0, 0.6, 0.3), (0.0, 0.0, -1.0))
    assert c[2] == pytest.approx(0.02) and n == (0.0, 0.0, 1.0)


def test_peak_of_a_broad_rippled_response():
    """A base-excited oscillator damped at 0.5 (a car's ride) sampled every 0.2 Hz, with 2 % noise bin to
    bin (a short sweep's single-record estimate): the peak fitted over its top lands within 2.5 % rms
    and 8 % at worst of the clean curve's (the largest sample refined by three points: 6 % rms)."""
    fn, zeta = 3.2, 0.5
    f = np.arange(0.2, 10.0, 0.2)
    r = f / fn
    clean = np.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r * r) ** 2 + (2 * zeta * r) ** 2))
    fine = np.arange(0.2, 10.0, 1e-4)
    rf = fine / fn
    true_peak = fine[np.argmax((1 + (2 * zeta * rf) ** 2) / ((1 - rf * rf) ** 2 + (2 * zeta * rf) ** 2))]
    assert peak(f, clean, (0.5, 8.0))[0] == pytest.approx(true_peak, rel=0.01)
    rng = np.random.default_rng(3)
    found = np.array([peak(f, clean * (1.0 + 0.02 * rng.standard_normal(len(f))), (0.5, 8.0))[0] for _ in range(300)])
    err = found / true_peak - 1.0
    assert np.sqrt(np.mean(err**2)) < 0.025 and np.abs(err).max() < 0.08
    # A sharp peak is still refined as by three points: exact for a parabola.
    g = np.arange(0.0, 10.0, 0.25)
    assert peak(g, 50.0 - (g - 4.1) ** 2, (1.0, 8.0))[0] == pytest.approx(4.1, abs=1e-9)


def test_four_post_pads_move_as_each_mode_says():
    """Heave: all four together; pitch: front against rear; roll: left against right; warp: the
    diagonals in phase (fl with rr), against each other."""
    from fst_drake.events.four_post import FourPostDef, pad_heights

    s = FourPostDef(mode_duration_s=3.0, settle_s=0.5)
    t = np.arange(0.0, s.settle_s + 4 * s.mode_duration_s, 0.005)
    z = pad_heights(s, t)
    expected = {"heave": (1, 1, 1, 1), "pitch": (-1, -1, 1, 1), "roll": (1, -1, 1, -1), "warp": (1, -1, -1, 1)}
    for i, mode in enumerate(s.modes):
        sel = (t >= s.settle_s + i * s.mode_duration_s) & (t < s.settle_s + (i + 1) * s.mode_duration_s)
        assert np.abs(z["fl"][sel]).max() > 1e-3
        signal = expected[mode][0] * z["fl"][sel]
        for c, sign in zip(("fl", "fr", "rl", "rr"), expected[mode]):
            np.testing.assert_allclose(z[c][sel], sign * signal, atol=1e-15)
    assert np.all(z["fl"][t < s.settle_s] == 0.0)
