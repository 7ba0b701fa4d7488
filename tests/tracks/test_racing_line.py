"""The minimum-curvature racing line against what geometry says it must be."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.tracks.racing_line import minimum_curvature
from fst_drake.tracks.track import Track


def _circle_track(R: float, w: float, n: int = 300) -> Track:
    a = np.linspace(0, 2 * math.pi, n, endpoint=False)
    c = np.column_stack([R * np.cos(a), R * np.sin(a)])
    return Track("circle", c, w / 2, w / 2, closed=True)


def test_circle_line_runs_on_the_outer_bound():
    # A closed circle's total squared curvature is 2 pi / r: least at the largest radius allowed.
    R, w, margin = 20.0, 6.0, 1.0
    rl = minimum_curvature(_circle_track(R, w), margin)
    r = np.hypot(*rl.points.T)
    assert np.allclose(r, R + w / 2 - margin, atol=0.02)
    assert np.allclose(rl.curvature, 1.0 / (R + w / 2 - margin), rtol=0.02)
    assert rl.length == pytest.approx(2 * math.pi * (R + w / 2 - margin), rel=0.005)


def test_corner_outside_inside_outside():
    # A 90 deg left corner of radius 15 m between two 60 m straights, 8 m wide: the line cuts it.
    pts, R = [], 15.0
    for x in np.arange(-60.0, 0.0, 0.5):
        pts.append((x, 0.0))
    for a in np.arange(0.0, math.pi / 2, 0.5 / R):
        pts.append((R * math.sin(a), R - R * math.cos(a)))
    for y in np.arange(R, R + 60.0, 0.5):
        pts.append((R, y))
    tr = Track("corner", np.array(pts), 4.0, 4.0, closed=False)
    rl = minimum_curvature(tr, 1.0)
    # Apex: at the middle of the bend the line is on the inside (left) bound.
    mid = np.argmin(
        np.hypot(rl.points[:, 0] - R * math.sin(math.pi / 4), rl.points[:, 1] - R * (1 - math.cos(math.pi / 4)))
        - 0.0
        + 0.0 * rl.s
    )
    k = int(np.argmin(np.abs(rl.centre_s - (60.0 + R * math.pi / 4))))
    assert rl.offset[k] == pytest.approx(3.0, abs=0.1)
    # Its curvature there is below the centre line's 1/R: a larger radius than the bend's.
    assert abs(rl.curvature[k]) < 1.0 / R
    # Everywhere inside the bounds.
    assert np.all(np.abs(rl.offset) <= 3.0 + 1e-6)
    del mid
