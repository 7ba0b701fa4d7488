"""ISO 8608 road profiles: the standard's roughness classes and a seeded two-track generator.

ISO 8608 gives the displacement PSD of a road profile as
``Gd(n) = Gd(n0) (n / n0)^-w`` with ``n0 = 0.1`` cycle/m and ``w = 2``; the
class levels ``Gd(n0)`` are the geometric means of the class bands, 16e-6 m^3
for class A and four times more for each class after it (B 64e-6, ... H
262144e-6). A profile is a sum of cosines, one per FFT frequency in the band,
with the amplitude that PSD gives and random phases (seeded, reproducible).

The standard says nothing of how the left and right tracks relate. The
correlated tracks here use the coherence of a homogeneous, isotropic surface
with w = 2 (Dodds and Robson 1973, "The description of road surface
roughness", J. Sound Vib. 31(2)): the cross-spectral density of two parallel
tracks a distance ``B`` apart is ``Gd(n) * rho(n)`` with
``rho(n) = 2 pi n B K1(2 pi n B)`` (K1 the modified Bessel function of the
second kind): long waves are shared by both tracks, short ones independent.
"""

from __future__ import annotations

import numpy as np

__all__ = ["CLASS_LEVELS_M3", "N0_CYCLE_PER_M", "psd", "isotropic_coherence", "two_track_profile"]

N0_CYCLE_PER_M = 0.1
WAVINESS = 2.0
# ISO 8608 Table: Gd(n0) geometric mean of each class, m^3 (m^2 per cycle/m).
CLASS_LEVELS_M3 = {c: 16e-6 * 4.0**i for i, c in enumerate("ABCDEFGH")}
# The band generated: wavelengths 100 m down to 0.1 m (ISO 8608's range of n).
N_MIN_CYCLE_PER_M = 0.01
N_MAX_CYCLE_PER_M = 10.0


def psd(n: np.ndarray, road_class: str) -> np.ndarray:
    """The class's displacement PSD Gd(n), m^3, at spatial frequencies ``n`` (cycle/m)."""
    return CLASS_LEVELS_M3[road_class] * (np.asarray(n, float) / N0_CYCLE_PER_M) ** -WAVINESS


def _bessel_k1(x: np.ndarray) -> np.ndarray:
    """K1(x) for x > 0 from its integral K1(x) = int_0^inf exp(-x cosh t) cosh t dt (no scipy here)."""
    x = np.atleast_1d(np.asarray(x, float))
    t = np.linspace(0.0, 20.0, 1001)  # smooth integrand: the trapezoid rule converges fast; 20 reaches x ~ 1e-7
    ch = np.cosh(t)
    out = np.empty_like(x)
    for i0 in range(0, len(x), 2048):  # chunks keep the (n, t) table small
        xs = x[i0 : i0 + 2048, None]
        out[i0 : i0 + 2048] = np.trapezoid(np.exp(-xs * ch) * ch, t, axis=1)
    return out


def isotropic_coherence(n: np.ndarray, track_m: float) -> np.ndarray:
    """Normalised cross-spectrum of two tracks ``track_m`` apart on an isotropic w = 2 road (Dodds and Robson)."""
    z = 2.0 * np.pi * np.asarray(n, float) * track_m
    out = np.ones_like(z)
    out[z > 40.0] = 0.0  # z K1(z) ~ sqrt(pi z / 2) exp(-z): nothing left
    mid = (z > 1e-9) & (z <= 40.0)
    if np.count_nonzero(mid) > 400:  # smooth in log z: a table of 400 points, interpolated
        zt = np.geomspace(z[mid].min(), z[mid].max(), 400)
        out[mid] = np.interp(np.log(z[mid]), np.log(zt), zt * _bessel_k1(zt))
    else:
        out[mid] = z[mid] * _bessel_k1(z[mid])  # -> 1 as z -> 0
    return np.clip(out, 0.0, 1.0)


def two_track_profile(
    road_class: str, length_m: float, dx_m: float, seed: int, left_right: str, track_m: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Left and right track heights on ``x = 0, dx, ...`` up to ``length_m``: (x, z_left, z_right), m.

    ``left_right``: ``correlated`` (isotropic coherence over ``track_m``),
    ``independent`` or ``identical``.
    """
    n_pts = int(round(length_m / dx_m)) + 1
    n_fft = 1 << (n_pts - 1).bit_length()  # a power of two (fast), longer than the road: no repeat on it
    rng = np.random.default_rng(seed)
    k = np.arange(n_fft // 2 + 1)
    n = k / (n_fft * dx_m)
    band = (n >= N_MIN_CYCLE_PER_M) & (n <= N_MAX_CYCLE_PER_M)
    dn = 1.0 / (n_fft * dx_m)
    amp = np.zeros_like(n)
    amp[band] = np.sqrt(2.0 * psd(n[band], road_class) * dn)  # cosine amplitude of each component
    phase_l = rng.uniform(0.0, 2.0 * np.pi, len(n))
    phase_i = rng.uniform(0.0, 2.0 * np.pi, len(n))
    if left_right == "identical":
        rho = np.ones_like(n)
    elif left_right == "independent":
        rho = np.zeros_like(n)
    elif left_right == "correlated":
        rho = np.zeros_like(n)
        rho[band] = isotropic_coherence(n[band], track_m)
    else:
        raise ValueError(f"left_right must be correlated, independent or identical, got {left_right!r}")
    # irfft(c) = sum_k Re(c_k e^{i 2 pi k j / N}) * 2 / N for 0 < k < N/2: c_k = N/2 * A_k e^{i phi_k}.
    scale = 0.5 * n_fft
    c_left = scale * amp * np.exp(1j * phase_l)
    c_right = scale * amp * (rho * np.exp(1j * phase_l) + np.sqrt(1.0 - rho**2) * np.exp(1j * phase_i))
    z_left = np.fft.irfft(c_left, n=n_fft)[:n_pts]
    z_right = np.fft.irfft(c_right, n=n_fft)[:n_pts]
    x = np.arange(n_pts) * dx_m
    return x, z_left, z_right
