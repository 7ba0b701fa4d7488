"""The driver: section of a scenario loads into DriverDef and refuses inconsistent settings.

No ``from __future__ import annotations`` here: Drake's yaml_load_typed needs real
types, not strings, in the annotations of the dataclasses it fills.
"""

import dataclasses as dc
import math

import pytest
import yaml

from fst_drake.driver.config import DriverDef, PathDef, build_path, validate
from fst_drake.errors import InputError
from fst_drake.vehicle.yaml_io import load_typed

SKIDPAD = """
update_rate_Hz: 100
steering: {mode: closed_loop}
throttle: {mode: closed_loop}
brake: {mode: closed_loop}
speed_control:
  target: {mode: distance, table: [[0.0, 5.0], [20.0, 12.0]]}
  kp_per_mps: 0.4
path_follow:
  preview_distance_m: 3.0
  path:
    start: [0.0, 0.0, 0.0]
    segments:
      - {kind: line, length_m: 15.0}
      - {kind: arc, radius_m: 9.125, angle_rad: -6.283185307179586}
"""


def load(text: str) -> DriverDef:
    @dc.dataclass
    class Scenario:  # how a scenario file embeds the driver
        driver: DriverDef = dc.field(default_factory=DriverDef)

    s = load_typed("scenario.yaml", Scenario, data=yaml.safe_load(text))
    validate(s.driver, "scenario.yaml")
    return s.driver


def test_closed_loop_skidpad_entry_loads():
    d = load("driver:\n" + "\n".join("  " + line for line in SKIDPAD.splitlines()))
    assert d.update_rate_Hz == 100.0
    assert d.speed_control.target.table[1] == [20.0, 12.0]
    assert d.speed_control.ki_per_m == 0.5  # default kept
    p = build_path(d.path_follow.path)
    assert p.length == pytest.approx(15.0 + 2 * math.pi * 9.125, rel=1e-4)
    assert p.curvature_at(30.0) == pytest.approx(-1.0 / 9.125)


def test_open_loop_tables_and_defaults():
    d = load("""
driver:
  throttle: {mode: time, table: [[0.0, 0.0], [0.5, 1.0]]}
  brake: {mode: distance, table: [[0.0, 0.0], [75.0, 0.0], [76.0, 800.0]]}
""")
    assert d.steering.mode == "constant" and d.steering.value == 0.0
    assert d.speed_control is None and d.path_follow is None


@pytest.mark.parametrize(
    "text, key",
    [
        ("driver: {steering: {mode: closed_loop}}", "driver.path_follow"),
        ("driver: {throttle: {mode: closed_loop}}", "driver.speed_control"),
        ("driver: {throttle: {mode: sometimes}}", "driver.throttle.mode"),
        ("driver: {throttle: {mode: time}}", "driver.throttle.table"),
        ("driver: {throttle: {mode: constant, value: 1.5}}", "driver.throttle.value"),
        ("driver: {brake: {mode: time, table: [[0, 0], [1, -10]]}}", "driver.brake.table"),
        ("driver: {throttle: {mode: time, table: [[1, 0], [0, 1]]}}", "driver.throttle.table"),
        ("driver: {update_rate_Hz: 0}", "driver.update_rate_Hz"),
        (
            "driver: {steering: {mode: closed_loop}, path_follow: {path: {points: [[0, 0]]}}}",
            "driver.path_follow.path.points",
        ),
        ("driver: {steering: {mode: closed_loop}, path_follow: {path: {}}}", "driver.path_follow.path"),
        (
            "driver: {steering: {mode: closed_loop}, path_follow: {path: {segments: [{kind: arc, radius_m: 0}]}}}",
            "driver.path_follow.path.segments[0].radius_m",
        ),
        (
            "driver: {throttle: {mode: closed_loop}, speed_control: {target: {mode: constant, value_mps: -3}}}",
            "driver.speed_control.target",
        ),
        ("driver: {stearing: {mode: constant}}", "driver.stearing"),
    ],
)
def test_bad_settings_name_the_key(text, key):
    with pytest.raises(InputError) as err:
        load(text)
    assert err.value.key == key, err.value.line()


def test_points_path():
    p = build_path(PathDef(points=[[0.0, 0.0], [3.0, 4.0]]))
    assert p.length == pytest.approx(5.0)
