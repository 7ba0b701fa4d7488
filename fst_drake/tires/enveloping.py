"""The effective road a tire feels over a short obstacle: a basic-function enveloping filter.

A real tire does not follow a road's short features point by point: it rolls
over a sharp kerb edge with a finite rise, because the tread wraps around the
edge and the contact patch averages the road over its length. Taking the road
height at one point under the wheel centre would turn a step into a force
spike. The effective road here is that of Schmeitz's enveloping model in its
simplest form ("a basic function over the contact length", Schmeitz, Besselink
and Jansen, Vehicle System Dynamics 42, 2004, and Pacejka, *Tire and Vehicle
Dynamics*, 3rd ed., section 10.2):

1. the rigid-ring envelope: the height of the lowest point of a circle of the
   tire's free radius ``R`` that rolls over the profile touching it from
   above, ``h_c(x) = max over |s| <= R of [z(x + s) + sqrt(R^2 - s^2)] - R``
   (a step of height ``h`` becomes a rise over ``sqrt(2 R h)``);
2. averaged over the contact patch length ``2 a`` (a moving mean), which is
   the flexible tread's share.

On a road smooth on the scale of the patch both steps leave the profile as it
is. The effective slope is the gradient of the effective height.
"""

from __future__ import annotations

import numpy as np

__all__ = ["effective_profile"]


def effective_profile(z: np.ndarray, dx_m: float, radius_m: float, half_contact_m: float) -> np.ndarray:
    """The effective height of profile ``z`` (sampled every ``dx_m``) for a tire of free radius ``radius_m``
    and contact half-length ``half_contact_m``; the ends are held level."""
    z = np.asarray(z, float)
    m = int(np.ceil(radius_m / dx_m))
    pad = np.concatenate([np.full(m, z[0]), z, np.full(m, z[-1])])
    env = np.full(len(z), -np.inf)
    for j in range(-m, m + 1):
        s = j * dx_m
        if abs(s) > radius_m:
            continue
        lift = np.sqrt(radius_m * radius_m - s * s) - radius_m
        np.maximum(env, pad[m + j : m + j + len(z)] + lift, out=env)
    w = max(1, int(round(2.0 * half_contact_m / dx_m)) | 1)  # odd window, centred
    if w > 1:
        h = w // 2
        padded = np.concatenate([np.full(h, env[0]), env, np.full(h, env[-1])])
        c = np.cumsum(np.concatenate([[0.0], padded]))
        env = (c[w:] - c[:-w]) / w
    return env
