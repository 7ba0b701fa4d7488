"""Frequency-response estimates from sampled input and output, and the peaks read off them.

:func:`frf_h1` is the H1 estimate ``G_xy / G_xx`` averaged over segments
(Welch, Hann window, half overlap) with the ordinary coherence; one segment
with no window suits a sine sweep that starts and ends at rest inside the
record. :func:`peak` finds the largest magnitude in a band and refines its
frequency by a parabola fitted to |H| over the peak's top (the three samples
around it at least);
:func:`half_power_damping` reads a damping ratio off the peak's half-power
bandwidth, zeta = (f2 - f1) / (2 f_n), which is exact in the limit of light
damping of a single mode.
"""

from __future__ import annotations

import numpy as np

__all__ = ["frf_h1", "peak", "half_power_damping", "quadrature_frequency"]

PEAK_TOP = 0.10  # peak: the fit spans the samples within this fraction of the peak


def frf_h1(
    x: np.ndarray, y: np.ndarray, dt_s: float, segment_s: float | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(f_hz, H, coherence) of output ``y`` over input ``x``, both sampled every ``dt_s``.

    ``segment_s`` None: the whole record as one segment, no window (a sweep).
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    n = len(x)
    if segment_s is None:
        seg, step, w = n, n, np.ones(n)
    else:
        seg = min(n, int(round(segment_s / dt_s)))
        step, w = max(1, seg // 2), np.hanning(seg)
    gxx = gyy = gxy = 0.0
    count = 0
    for i in range(0, n - seg + 1, step):
        xs = x[i : i + seg]
        ys = y[i : i + seg]
        fx = np.fft.rfft((xs - xs.mean()) * w)
        fy = np.fft.rfft((ys - ys.mean()) * w)
        gxx = gxx + np.abs(fx) ** 2
        gyy = gyy + np.abs(fy) ** 2
        gxy = gxy + np.conj(fx) * fy
        count += 1
    f = np.fft.rfftfreq(seg, dt_s)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = gxy / gxx
        coh = np.abs(gxy) ** 2 / (gxx * gyy)
    return f, h, coh


def peak(f: np.ndarray, h: np.ndarray, band: tuple[float, float], top: float = PEAK_TOP) -> tuple[float, float]:
    """(frequency, |H|) of the largest |H| with ``band[0] <= f <= band[1]``, refined by a parabola.

    The peak is found on |H|'s 5-sample running mean, and the parabola is a least-squares fit to |H|
    over the contiguous samples around it where that mean stays within ``top`` (10 %) of its value
    there, and at least the three samples around it. A sharp peak is then about the classic three-point
    refinement; a broad one (a mode damped near critical, as a car's ride is) is fitted over its whole
    top, so a few per cent of noise in the estimate (a sine sweep's single record) moves it by a
    fraction of a bin, not by a bin or two. On a base-excited oscillator damped at 0.5 the fit's own
    bias is 0.5 %.
    """
    m = np.abs(h)
    ok = (f >= band[0]) & (f <= band[1]) & np.isfinite(m)
    idx = np.flatnonzero(ok)
    if not len(idx):
        return float("nan"), float("nan")
    # The running mean of the band's samples only (the band's edges average what they have: a DC bin
    # or a poorly excited end outside the band does not leak in).
    mean = np.convolve(np.where(ok, m, 0.0), np.ones(5), "same")
    count = np.convolve(ok.astype(float), np.ones(5), "same")
    with np.errstate(divide="ignore", invalid="ignore"):
        mean = np.where(ok & (count > 0), mean / count, np.nan)
    i = int(idx[np.nanargmax(mean[idx])])
    first, last = int(idx[0]), int(idx[-1])
    if not (first < i < last):
        return float(f[i]), float(m[i])  # at the band's edge: no peak inside it to refine
    level = (1.0 - top) * mean[i]
    lo = i
    while lo - 1 >= first and mean[lo - 1] >= level:
        lo -= 1
    hi = i
    while hi + 1 <= last and mean[hi + 1] >= level:
        hi += 1
    lo, hi = min(lo, i - 1), max(hi, i + 1)
    x = f[lo : hi + 1] - f[i]
    y = m[lo : hi + 1]
    sel = np.isfinite(y)
    if sel.sum() < 3:
        return float(f[i]), float(m[i])
    a, b, c = np.polyfit(x[sel], y[sel], 2)
    if not a < 0.0:
        return float(f[i]), float(m[i])
    d = float(np.clip(-b / (2.0 * a), x[0], x[-1]))
    return float(f[i] + d), float(c + d * (b + a * d))


def half_power_damping(f: np.ndarray, h: np.ndarray, band: tuple[float, float]) -> float:
    """zeta = (f2 - f1) / (2 f_n) from where |H| falls to peak / sqrt(2) either side of the band's peak."""
    fn, hp = peak(f, h, band)
    if not np.isfinite(fn):
        return float("nan")
    m = np.abs(h)
    level = hp / np.sqrt(2.0)
    i = int(np.argmin(np.abs(f - fn)))
    lo = i
    while lo > 0 and m[lo] > level:
        lo -= 1
    hi = i
    while hi < len(f) - 1 and m[hi] > level:
        hi += 1
    if lo == 0 or hi == len(f) - 1:
        return float("nan")
    # Linear interpolation of the crossings.
    f1 = f[lo] + (level - m[lo]) * (f[lo + 1] - f[lo]) / (m[lo + 1] - m[lo])
    f2 = f[hi - 1] + (level - m[hi - 1]) * (f[hi] - f[hi - 1]) / (m[hi] - m[hi - 1])
    return float((f2 - f1) / (2.0 * fn))


def quadrature_frequency(f: np.ndarray, h: np.ndarray, band: tuple[float, float], smooth_hz: float = 1.0) -> float:
    """The first frequency in ``band`` where the response lags the input by 90 deg (Re H falls through 0
    with Im H < 0), from H smoothed over ``smooth_hz``.

    For a mass on a spring driven through that spring (a wheel on its tire with the body still) the lag is
    90 deg at the undamped natural frequency whatever the damping: the figure for a wheel hop too damped
    to show a peak.
    """
    df = float(f[1] - f[0]) if len(f) > 1 else 1.0
    w = max(1, int(round(smooth_hz / df)) | 1)
    hs = np.convolve(np.nan_to_num(h), np.ones(w) / w, mode="same") if w > 1 else h
    idx = np.flatnonzero((f >= band[0]) & (f <= band[1]))
    for i in idx[:-1]:
        a, b = hs[i].real, hs[i + 1].real
        if a > 0.0 >= b and hs[i].imag < 0.0:
            return float(f[i] + a / (a - b) * (f[i + 1] - f[i]))
    return float("nan")
