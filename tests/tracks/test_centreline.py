"""Cone maps to centre lines on synthetic layouts of known length and radius (independent geometry)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.errors import InputError
from fst_drake.tracks.centreline import ConeMap, centre_line


def _circle_map(R=15.0, w=3.5, spacing=3.0, shuffle=False, timing=True) -> ConeMap:
    def ring(r):
        n = int(round(2 * math.pi * r / spacing))
        a = np.linspace(0, 2 * math.pi, n, endpoint=False)
        return np.column_stack([r * np.cos(a), r * np.sin(a)])

    # Counter-clockwise: the left (blue) edge is the inner circle.
    left, right = ring(R - w / 2), ring(R + w / 2)
    if shuffle:
        rng = np.random.default_rng(1)
        left, right = left[rng.permutation(len(left))], right[rng.permutation(len(right))]
    t = np.array([[R - w / 2 - 0.5, 0.0], [R + w / 2 + 0.5, 0.0]]) if timing else np.zeros((0, 2))
    return ConeMap("circle.csv", left, right, t)


@pytest.mark.parametrize("shuffle", [False, True])
def test_circle_length_radius_width(shuffle):
    R, w = 15.0, 3.5
    tr = centre_line(_circle_map(R, w, shuffle=shuffle))
    assert tr.closed
    assert tr.length == pytest.approx(2 * math.pi * R, rel=0.01)
    r = np.hypot(*tr.centre.T)
    assert np.all(np.abs(r - R) < 0.01 * R)
    # Widths to the cones' inner faces: the lane less a cone's base diameter, up to the
    # sagitta of the chords between cones (spacing^2 / 8 r, the edges being polylines).
    sagitta = 3.0**2 / (8 * (R - w / 2))
    assert np.all(np.abs(tr.width_left + tr.width_right - (w - 0.228)) < sagitta + 0.01)
    # Driving direction: blue on the left means counter-clockwise.
    z = np.cross(np.append(tr.centre[1] - tr.centre[0], 0), np.append(-tr.centre[0], 0))[2]
    assert z > 0
    # The start at the timing cones (on the +x axis).
    assert np.hypot(*(tr.centre[0] - [R, 0.0])) < 1.5


def test_clockwise_when_blue_outside():
    cm = _circle_map()
    tr = centre_line(ConeMap("cw.csv", cm.right, cm.left, cm.timing))
    z = np.cross(np.append(tr.centre[1] - tr.centre[0], 0), np.append(-tr.centre[0], 0))[2]
    assert z < 0


def _oval(R=10.0, L=60.0, n=400) -> tuple[np.ndarray, float]:
    """A stadium: two straights of L and two half circles of R, counter-clockwise; its length."""
    s = np.linspace(0, 2 * L + 2 * math.pi * R, n, endpoint=False)
    pts = []
    for u in s:
        if u < L:
            pts.append((u, -R))
        elif u < L + math.pi * R:
            a = (u - L) / R - math.pi / 2
            pts.append((L + R * math.cos(a), R * math.sin(a)))
        elif u < 2 * L + math.pi * R:
            pts.append((L - (u - L - math.pi * R), R))
        else:
            a = (u - 2 * L - math.pi * R) / R + math.pi / 2
            pts.append((R * math.cos(a), R * math.sin(a)))
    return np.array(pts), 2 * L + 2 * math.pi * R


def _offset(pts: np.ndarray, d: float) -> np.ndarray:
    t = np.roll(pts, -1, axis=0) - np.roll(pts, 1, axis=0)
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    return pts + d * np.column_stack([-t[:, 1], t[:, 0]])


def test_oval_length():
    R, L, w = 12.0, 60.0, 4.0
    c, length = _oval(R, L, 600)
    left, right = _offset(c, w / 2)[::9], _offset(c, -w / 2)[::9]  # cones about 3 m apart
    tr = centre_line(ConeMap("oval.csv", left, right))
    assert tr.length == pytest.approx(length, rel=0.01)
    # The bends: the centre line's points past the straights lie R from the bends' centres, within 1 %.
    for cx, sel in ((L, tr.centre[:, 0] > L + 0.5), (0.0, tr.centre[:, 0] < -0.5)):
        r = np.hypot(tr.centre[sel, 0] - cx, tr.centre[sel, 1])
        assert np.all(np.abs(r - R) < 0.01 * R)


def test_open_straight_with_timing():
    x = np.arange(0.0, 80.1, 5.0)
    left = np.column_stack([x, np.full_like(x, 2.0)])
    right = np.column_stack([x, np.full_like(x, -2.0)])
    timing = [[10.0, 2.5], [10.0, -2.5], [70.0, 2.5], [70.0, -2.5]]
    tr = centre_line(ConeMap("lane.csv", left, right, timing))
    assert not tr.closed
    assert tr.length == pytest.approx(80.0, rel=0.01)
    assert tr.start_s == pytest.approx(10.0, abs=1.0)
    assert tr.finish == pytest.approx(70.0, abs=1.0)


def test_too_few_cones():
    with pytest.raises(InputError, match="at least 3 cones on the left"):
        centre_line(ConeMap("few.csv", [[0, 1], [5, 1]], [[0, -1], [5, -1], [10, -1]]))


def test_crossing_edges_named_by_row():
    x = np.arange(0.0, 40.1, 5.0)
    left = np.column_stack([x, np.where(x > 20, -3.0, 2.0)])
    right = np.column_stack([x, np.full_like(x, -2.0)])
    with pytest.raises(InputError, match="row|cone") as exc:
        centre_line(ConeMap("x.csv", left, right, ordered=True, left_labels=[f"row {i + 2}" for i in range(len(x))]))
    assert "cross" in str(exc.value)
