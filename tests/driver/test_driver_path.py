"""Polyline paths: arc length, projection, curvature, constructors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.driver.path import Path


def test_line_length_projection_and_extension():
    p = Path.line((0.0, 0.0), (10.0, 0.0), spacing_m=0.7)
    assert p.length == pytest.approx(10.0)
    pr = p.project((3.3, 0.4))
    assert (pr.s, pr.lateral, pr.heading) == pytest.approx((3.3, 0.4, 0.0))
    assert p.project((4.0, -1.0)).lateral == pytest.approx(-1.0)  # right of the path is negative
    # Beyond the ends the line is extended.
    assert p.project((12.0, 0.5)).s == pytest.approx(12.0)
    assert p.project((-1.0, 0.0)).s == pytest.approx(-1.0)
    assert p.point_at(11.0) == pytest.approx((11.0, 0.0))
    assert p.curvature_at(5.0) == 0.0


@pytest.mark.parametrize("turn, sign", [("left", 1.0), ("right", -1.0)])
def test_circle_geometry(turn, sign):
    r, spacing = 9.125, 0.25
    c = Path.circle((0.0, sign * r), r, start_angle_rad=-sign * 0.5 * math.pi, turn=turn, spacing_m=spacing)
    # Starts at the origin heading +x, either way round.
    assert c.point_at(0.0) == pytest.approx((0.0, 0.0), abs=1e-12)
    assert c.heading_at(0.0) == pytest.approx(sign * 0.5 * (2 * math.pi / len(c.points[1:])), abs=1e-12)
    n = len(c.points) - 1
    assert c.length == pytest.approx(n * 2 * r * math.sin(math.pi / n))  # the inscribed polygon
    assert c.length == pytest.approx(2 * math.pi * r, rel=1e-4)
    assert c.curvature_at(10.0) == pytest.approx(sign / r)
    # A point 0.3 m outside the circle is on the outer side: right of a left turn.
    ang = 1.0
    pt = (1.0 * (r + 0.3) * math.sin(ang), sign * (r - (r + 0.3) * math.cos(ang)))
    pr = c.project(pt)
    assert pr.lateral == pytest.approx(-sign * 0.3, abs=spacing**2 / (8 * r) + 1e-9)
    assert pr.s == pytest.approx(r * ang, abs=1e-3)


def test_estimated_curvature_of_a_point_list_matches_the_circle():
    r = 5.0
    ang = np.linspace(0.0, math.pi, 200)
    p = Path(np.column_stack((r * np.cos(ang), r * np.sin(ang))))
    assert p.curvature_at(p.length / 2) == pytest.approx(1.0 / r, rel=1e-3)


def test_segments_and_figure_of_eight_projection_uses_the_hint():
    r = 9.125
    # Skid-pad-like: a right circle then a left circle, both through the origin heading +x.
    eight = Path.from_segments((0.0, 0.0), 0.0, [("arc", r, -2 * math.pi), ("arc", r, 2 * math.pi)])
    assert eight.length == pytest.approx(4 * math.pi * r, rel=1e-4)
    assert eight.point_at(eight.length) == pytest.approx((0.0, 0.0), abs=1e-9)
    assert eight.curvature_at(0.25 * eight.length) == pytest.approx(-1.0 / r)
    assert eight.curvature_at(0.75 * eight.length) == pytest.approx(1.0 / r)
    # At the crossing the hint decides which lobe the car is on.
    half = 0.5 * eight.length  # the polyline's own arc length at the crossing
    near_end_of_right = eight.project((-0.05, 0.0), s_hint=half - 0.5)
    assert near_end_of_right.s == pytest.approx(half - 0.05, abs=1e-3)
    start_of_right = eight.project((0.05, 0.0), s_hint=0.0)
    assert start_of_right.s == pytest.approx(0.05, abs=1e-3)
    start_of_left = eight.project((0.05, 0.0), s_hint=half)
    assert start_of_left.s == pytest.approx(half + 0.05, abs=1e-3)
    assert eight.curvature_at(start_of_left.s) == pytest.approx(1.0 / r)
    # Line then arc: continuous, with the line's curvature zero.
    p = Path.from_segments((0.0, 0.0), 0.5 * math.pi, [("line", 5.0), ("arc", 2.0, 0.5 * math.pi)])
    assert p.point_at(5.0) == pytest.approx((0.0, 5.0), abs=1e-12)
    assert p.point_at(p.length) == pytest.approx((-2.0, 7.0), abs=1e-9)
    assert p.curvature_at(2.0) == 0.0


def test_bad_paths_are_refused():
    with pytest.raises(ValueError):
        Path([(0.0, 0.0), (0.0, 0.0)])
    with pytest.raises(ValueError):
        Path.arc((0.0, 0.0), 0.0, -1.0, 1.0)
    with pytest.raises(ValueError):
        Path.from_segments((0.0, 0.0), 0.0, [("spiral", 1.0)])


def test_compiled_nearest_segment_equals_numpy():
    """The compiled nearest-segment loop the projection uses gives numpy's answer bit for bit:
    random polylines, points and search windows, whole paths (extended ends) included."""
    from fst_drake.driver import path as path_module
    from fst_drake.tires.compiled import numba_available

    if not numba_available():
        pytest.skip("numba is not installed, or FST_DRAKE_NUMBA=0: the numpy search is the only one")

    compiled = path_module._nearest_compiled()
    assert compiled is not None
    rng = np.random.default_rng(11)
    p = Path(np.cumsum(rng.normal(size=(200, 2)), axis=0))
    n = len(p._seg_len)
    lo, hi = p._pts.min(axis=0) - 5.0, p._pts.max(axis=0) + 5.0
    for k in range(3000):
        q = rng.uniform(lo, hi)
        i0 = int(rng.integers(0, n))
        i1 = int(rng.integers(i0 + 1, n + 1))
        if k % 4 == 0:
            i0, i1 = 0, n
        args = (p._pts, p._seg, p._seg_len2, float(q[0]), float(q[1]), i0, i1, n)
        assert tuple(compiled(*args)) == path_module._nearest_numpy(*args)


def test_a_hint_past_the_end_projects_onto_the_extended_last_segment():
    """A car driven on past its path's end (a constant-radius run longer than its ramp): the search
    window stays on the path and the last segment extends forwards (it was an empty window)."""
    p = Path.line((0.0, 0.0), (10.0, 0.0), spacing_m=1.0)
    proj = p.project((25.0, 1.5), s_hint=40.0)
    assert proj.s == pytest.approx(25.0) and proj.lateral == pytest.approx(1.5)
    assert proj.index == len(p.arc_lengths) - 2
