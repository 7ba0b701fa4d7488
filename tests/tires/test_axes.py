"""The contact frame: where the wheel meets the road, ISO-W axes, slip speeds, inclination."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix

from fst_drake.tires.axes import contact_frame, to_tire_axes, to_world_axes
from fst_drake.tires.road import FlatRoad, Road


def pose(yaw=0.0, lean=0.0, p=(1.0, 2.0, 0.25)):
    """Wheel pose: heading ``yaw``, then leaning by ``lean`` about its heading (top to the right for > 0)."""
    R = RotationMatrix.MakeZRotation(yaw) @ RotationMatrix.MakeXRotation(lean)
    return RigidTransform(R, p).GetAsMatrix34().tolist()


def test_upright_wheel():
    f = contact_frame(pose(), [0.0, 30.0, 0.0, 10.0, 0.5, -0.1], FlatRoad())
    assert f.point == pytest.approx((1.0, 2.0, 0.0))
    assert f.loaded_radius == pytest.approx(0.25)
    assert f.x == pytest.approx((1.0, 0.0, 0.0)) and f.y == pytest.approx((0.0, 1.0, 0.0))
    assert f.inclination == pytest.approx(0.0)
    # The spin does not move the contact centre; the wheel centre's velocity does.
    assert (f.vx, f.vy, f.vz, f.spin) == pytest.approx((10.0, 0.5, -0.1, 30.0))


def test_yawed_and_leaning_wheel():
    yaw, lean, h = 0.3, 0.05, 0.25
    f = contact_frame(pose(yaw, lean, (0.0, 0.0, h)), [0.0, 0.0, 0.0, 10.0, 0.0, 0.0], FlatRoad())
    assert f.x == pytest.approx((math.cos(yaw), math.sin(yaw), 0.0))
    # Leaning the top to the right (-y) is a positive inclination in ISO-W.
    assert f.inclination == pytest.approx(lean)
    assert f.loaded_radius == pytest.approx(h / math.cos(lean))
    # Moving along world x while heading at 0.3 rad: the contact centre slips to the right of the heading.
    assert f.vx == pytest.approx(10.0 * math.cos(yaw)) and f.vy == pytest.approx(-10.0 * math.sin(yaw))


def test_roll_rate_moves_the_contact_centre():
    h = 0.25
    f = contact_frame(pose(p=(0.0, 0.0, h)), [0.4, 5.0, 0.0, 0.0, 0.0, 0.0], FlatRoad())
    assert f.vy == pytest.approx(0.4 * h)  # omega_x cross (0, 0, -h)
    assert f.spin == pytest.approx(5.0)


def test_off_the_ground_and_round_trip():
    assert contact_frame(pose(p=(0.0, 0.0, -0.1)), [0.0] * 6, FlatRoad()) is None  # centre below the road
    f = contact_frame(pose(0.7, -0.04), [0.0] * 6, FlatRoad())
    v = (0.3, -1.2, 2.5)
    a, b, c = to_tire_axes(f.x, f.y, f.z, v)
    assert to_world_axes(f.x, f.y, f.z, a, b, c) == pytest.approx(v)
    assert f.to_tire(v) == pytest.approx((a, b, c))


class Banked(Road):
    """A plane banked by ``angle`` about x: z = y tan(angle)."""

    def __init__(self, angle):
        self.t = math.tan(angle)
        self.n = (0.0, -math.sin(angle), math.cos(angle))

    def height(self, x, y):
        return y * self.t

    def normal(self, x, y):
        return self.n


def test_banked_road_uses_its_normal():
    bank = 0.1
    # A wheel standing perpendicular to the banked road (its z axis along the normal), above the origin.
    n = np.array([0.0, -math.sin(bank), math.cos(bank)])
    p = 0.25 * n
    f = contact_frame(
        RigidTransform(RotationMatrix.MakeXRotation(bank), p).GetAsMatrix34().tolist(), [0.0] * 6, Banked(bank)
    )
    assert f.z == pytest.approx(tuple(n))
    assert f.inclination == pytest.approx(0.0, abs=1e-12)
    assert f.loaded_radius == pytest.approx(0.25)
    assert f.point == pytest.approx((0.0, 0.0, 0.0), abs=1e-9)
