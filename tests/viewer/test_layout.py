"""The event's layout on the ground follows the rules' numbers and the scenario's own keys,
and is where the simulated car drives."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from fst_drake.errors import InputError
from fst_drake.events.registry import get_event
from fst_drake.events.scenario import parse_scenario
from fst_drake.plant.builder import build_car
from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle


def event_layout(mapping):
    """The layout of a scenario given as a mapping, as the viewer and the plots get it."""
    sc = parse_scenario({"time_step": 0.002, "duration": 1.0, **mapping}, "test.yaml")
    return get_event(sc.event).layout(sc.settings)


def _band(layout, name):
    return next(b for b in layout.bands if b.name == name)


def test_skidpad_circles_and_cones_follow_the_rules():
    lay = event_layout({"event": "skidpad"})
    for side, cy in (("left", 9.125), ("right", -9.125)):
        for ring, r in (("inner", 15.25 / 2), ("outer", 21.25 / 2)):
            pts = _band(lay, f"{side}_{ring}_circle").points
            np.testing.assert_allclose(np.hypot(pts[:, 0] - 0.0, pts[:, 1] - cy), r, atol=1e-9)
        inner = [c for c in lay.cones if c.name.startswith(f"{side}_inner")]
        assert len(inner) == 16  # FSAE D6: 16 inside each inner circle
        assert all(math.hypot(c.x, c.y - cy) < 15.25 / 2 for c in inner)
        outer = [c for c in lay.cones if c.name.startswith(f"{side}_outer")]
        assert 0 < len(outer) <= 13 and all(math.hypot(c.x, c.y - cy) > 21.25 / 2 for c in outer)
    # The lane between the circles is 3 m wide; no cone stands in it or in the entry/exit lane.
    assert lay.notes["lane_width"] == pytest.approx(3.0)
    for c in lay.cones:
        for cy in (9.125, -9.125):
            assert not (15.25 / 2 < math.hypot(c.x, c.y - cy) < 21.25 / 2)
    # Timing line across the crossing at the origin; the entry lane starts where the car does.
    np.testing.assert_allclose(_band(lay, "timing_line").points[:, 0], 0.0)
    assert _band(lay, "entry_lane_left").points[0, 0] == pytest.approx(-12.0)


def test_scenario_keys_override_the_defaults_and_unknown_keys_are_refused():
    lay = event_layout({"event": "skidpad", "skidpad": {"inner_diameter_m": 16.0, "centre_distance_m": 18.625}})
    assert lay.notes["inner_radius"] == pytest.approx(8.0)
    assert lay.notes["outer_radius"] == pytest.approx(21.25 / 2)
    with pytest.raises(InputError, match="skidpad.cone_colour: unknown key"):
        event_layout({"event": "skidpad", "skidpad": {"cone_colour": "red"}})


def test_the_drawn_skidpad_is_the_driven_one():
    """The driver's path lies on the drawn lane's centre line, for the rules' pad and a larger one;
    a centre distance that would not close the figure of eight is refused."""
    from fst_drake.events.skidpad import skidpad_path

    for settings in ({}, {"inner_diameter_m": 17.0, "outer_diameter_m": 23.0, "centre_distance_m": 20.0}):
        sc = parse_scenario({"event": "skidpad", "time_step": 0.002, "duration": 1.0, "skidpad": settings}, "t.yaml")
        lay = get_event("skidpad").layout(sc.settings)
        path = skidpad_path(sc.settings)
        xy, s = path.points, path.arc_lengths
        on_pad = xy[(s > sc.settings.entry_length_m + 0.5) & (s < s[-1] - sc.settings.exit_length_m - 31.0)]
        mid = 0.5 * (lay.notes["inner_radius"] + lay.notes["outer_radius"])
        r = np.minimum(
            np.hypot(on_pad[:, 0], on_pad[:, 1] - lay.notes["left_centre_y"]),
            np.hypot(on_pad[:, 0], on_pad[:, 1] - lay.notes["right_centre_y"]),
        )
        np.testing.assert_allclose(r, mid, atol=0.02)
    with pytest.raises(InputError, match="skidpad.centre_distance_m: expected"):
        event_layout({"event": "skidpad", "skidpad": {"centre_distance_m": 20.0}})


def test_acceleration_lane_is_75_m_from_the_start_line_at_the_origin():
    lay = event_layout({"event": "acceleration"})
    np.testing.assert_allclose(_band(lay, "start_line").points[:, 0], 0.0)
    np.testing.assert_allclose(_band(lay, "finish_line").points[:, 0], 75.0)
    left = _band(lay, "lane_left").points
    right = _band(lay, "lane_right").points
    assert left[0, 1] - right[0, 1] == pytest.approx(4.9)
    assert left[-1, 0] > 75.0
    longer = event_layout({"event": "acceleration", "acceleration": {"length_m": 100.0}})
    assert longer.notes["finish_line_x"] == 100.0


def test_other_events():
    for event in ("static", "step_steer"):
        lay = event_layout({"event": event})
        assert lay.bands == [] and lay.cones == []
    assert event_layout({"event": "braking"}).notes["length"] > 100 / 3.6 + (100 / 3.6) ** 2 / (2 * 9.80665)
    circle = _band(event_layout({"event": "constant_radius", "constant_radius": {"radius_m": 20.0}}), "circle")
    np.testing.assert_allclose(np.hypot(circle.points[:, 0], circle.points[:, 1] - 20.0), 20.0, atol=1e-9)


def test_drawn_nose_is_the_acceleration_timing_point():
    """The car's foremost drawn point is where the acceleration event times it, so the
    picture shows it staged 0.30 m behind the start line."""
    from pydrake.geometry import Box, Cylinder, Role, Sphere

    from fst_drake.events.acceleration import AccelerationDef

    car = build_car(DiagramBuilder(), load_vehicle(DEFAULT_VEHICLE_DIR), visuals=True)
    inspector = car.scene_graph.model_inspector()
    front = -math.inf
    for gid in inspector.GetGeometries(car.plant.GetBodyFrameIdOrThrow(car.chassis.index()), Role.kIllustration):
        shape, X = inspector.GetShape(gid), inspector.GetPoseInFrame(gid)
        if isinstance(shape, Box):
            half = 0.5 * np.array([shape.width(), shape.depth(), shape.height()])
        elif isinstance(shape, Cylinder):
            half = np.array([shape.radius(), shape.radius(), 0.5 * shape.length()])
        elif isinstance(shape, Sphere):
            half = np.full(3, shape.radius())
        else:
            continue
        corners = np.array([[a, b, c] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]) * half
        front = max(front, float(np.max(X.multiply(corners.T)[0])))
    assert front == pytest.approx(AccelerationDef().timing_point_x_m, abs=0.005)
