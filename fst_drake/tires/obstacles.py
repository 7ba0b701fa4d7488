"""Discrete obstacles on a road: bumps, kerbs, potholes and steps, as height profiles along x.

Each obstacle spans the road across (``side: both``) or the half on one side
of the centre line (``left``: y > 0, ``right``: y < 0), from ``x_m`` over
``length_m`` along x:

- ``bump``: a (1 - cos) hump of ``height_m`` (a speed bump, a swell);
- ``kerb``: a raised block of ``height_m`` with vertical edges (the sharp case
  the enveloping model is there for);
- ``pothole``: a sunken block of depth ``height_m`` with vertical edges;
- ``step``: the road rises by ``height_m`` at ``x_m`` and stays up
  (``length_m`` unused).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Obstacle", "OBSTACLE_TYPES", "SIDES", "obstacle_height"]

OBSTACLE_TYPES = ("bump", "kerb", "pothole", "step")
SIDES = ("both", "left", "right")


@dataclass(frozen=True)
class Obstacle:
    """One obstacle; see the module docstring for the shapes."""

    type: str
    x_m: float
    height_m: float
    length_m: float
    side: str = "both"

    @property
    def x_end_m(self) -> float:
        """Where it ends along x (a step: where it starts)."""
        return self.x_m if self.type == "step" else self.x_m + self.length_m

    def applies_to(self, side: str) -> bool:
        """Whether it lies on the track of ``side`` (``left`` / ``right``)."""
        return self.side == "both" or self.side == side


def obstacle_height(ob: Obstacle, x: np.ndarray) -> np.ndarray:
    """The height the obstacle adds at ``x`` (m)."""
    x = np.asarray(x, float)
    s = x - ob.x_m
    if ob.type == "step":
        return np.where(s >= 0.0, ob.height_m, 0.0)
    inside = (s >= 0.0) & (s < ob.length_m)
    if ob.type == "bump":
        return np.where(inside, 0.5 * ob.height_m * (1.0 - np.cos(2.0 * np.pi * s / ob.length_m)), 0.0)
    if ob.type == "kerb":
        return np.where(inside, ob.height_m, 0.0)
    if ob.type == "pothole":
        return np.where(inside, -ob.height_m, 0.0)
    raise ValueError(f"unknown obstacle type {ob.type!r}")
