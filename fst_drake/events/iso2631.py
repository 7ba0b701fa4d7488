"""ISO 2631-1:1997 frequency weighting Wk (vertical whole-body vibration, seated) and weighted rms.

Wk is the product of the standard's band limiting (high pass at f1 = 0.4 Hz,
low pass at f2 = 100 Hz, both second-order Butterworth), the
acceleration-velocity transition (f3 = f4 = 12.5 Hz, Q4 = 0.63) and the upward
step (f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91): ISO 2631-1 Annex A,
Table A.2. It is applied in the frequency domain (the rms only needs the
magnitude, but the whole complex response is used).
"""

from __future__ import annotations

import numpy as np

__all__ = ["wk_response", "weighted_rms"]

_F1, _F2 = 0.4, 100.0
_F3, _F4, _Q4 = 12.5, 12.5, 0.63
_F5, _Q5, _F6, _Q6 = 2.37, 0.91, 3.35, 0.91
_Q1 = 1.0 / np.sqrt(2.0)


def wk_response(f_hz: np.ndarray) -> np.ndarray:
    """The complex weighting Wk at frequencies ``f_hz`` (Hz)."""
    p = 2j * np.pi * np.asarray(f_hz, float)
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * f for f in (_F1, _F2, _F3, _F4, _F5, _F6))
    hh = p * p / (p * p + p * w1 / _Q1 + w1 * w1)
    hl = w2 * w2 / (p * p + p * w2 / _Q1 + w2 * w2)
    ht = (1.0 + p / w3) / (1.0 + p / (_Q4 * w4) + (p / w4) ** 2)
    # Upward step: gain (f5 / f6)^2 = 0.5 below f5 rising to 1 above f6 (Table A.3: Wk(1 Hz) = 0.482).
    hs = (p * p + p * w5 / _Q5 + w5 * w5) / (p * p + p * w6 / _Q6 + w6 * w6)
    return hh * hl * ht * hs


def weighted_rms(a: np.ndarray, dt_s: float) -> float:
    """The Wk-weighted rms of acceleration ``a`` (m/s^2) sampled every ``dt_s`` (mean removed)."""
    a = np.asarray(a, float) - float(np.mean(a))
    spec = np.fft.rfft(a)
    f = np.fft.rfftfreq(len(a), dt_s)
    aw = np.fft.irfft(spec * wk_response(f), n=len(a))
    return float(np.sqrt(np.mean(aw * aw)))
