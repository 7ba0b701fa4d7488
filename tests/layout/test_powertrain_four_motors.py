"""Four motors in the controller, without a plant: power cap, load split, torque vectoring, TC, regen."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from fst_drake.forces.powertrain import DriveGeometry, PowertrainSystem
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import REPO
from tests.forces.forces_rigs import car_layout, car_state

CORNERS = ("fl", "fr", "rl", "rr")
R = 0.255
# Static front share 0.48, CG 0.25 m high, 1.575 m wheelbase: the ev4wd's.
GEO = DriveGeometry(R, 1.575, 1.21, 5.6, front_track_m=1.25, static_front_share=0.48, cg_height_m=0.25)


@pytest.fixture(scope="module")
def pt():
    return load_vehicle(REPO / "models" / "ev4wd").powertrain


def _run(sys, x, throttle=1.0, brake=0.0, sw=0.0, ax_state=(0.0, 0.0), dt=0.0, tv=0.0):
    out, tv, tc = sys.compute(x, throttle, brake, sw, tv, (0.0,) * 4, dt, ax_state=ax_state)
    return dict(zip([f"{c}_wheel_Nm" for c in CORNERS] + sys.channel_names(), out))


def test_four_channels_and_the_accumulator_limit(pt):
    sys = PowertrainSystem(car_layout(), pt, GEO)
    assert sys.driven_corners == CORNERS
    assert sys.channel_names()[:4] == [f"{c}_motor_speed_rpm" for c in CORNERS]
    v = 30.0
    w = v / R
    ch = _run(sys, car_state(vx=v, spin={c: w for c in CORNERS}))
    p = sum(ch[f"{c}_motor_torque_Nm"] for c in CORNERS) * w * pt.gearbox.ratio / pt.motor.efficiency
    assert p == pytest.approx(pt.accumulator.power_limit_W, rel=1e-9)
    assert ch["battery_power_W"] == pytest.approx(p, rel=1e-9)


@pytest.mark.parametrize("ax_mps2", [0.0, 6.0])
def test_part_throttle_splits_by_the_estimated_axle_loads(pt, ax_mps2):
    sys = PowertrainSystem(car_layout(), pt, GEO, control_period_s=1e-3)
    v = 8.0
    w = v / R
    # The filter's state says the car has been accelerating at ax: its estimate is ax itself.
    ch = _run(
        sys,
        car_state(vx=v, spin={c: w for c in CORNERS}),
        throttle=0.3,
        ax_state=(v - ax_mps2 * 1e-3, ax_mps2),
        dt=1e-3,
    )
    front = ch["fl_wheel_Nm"] + ch["fr_wheel_Nm"]
    total = front + ch["rl_wheel_Nm"] + ch["rr_wheel_Nm"]
    # By hand: static share less the longitudinal weight transfer a h / (g L).
    want = 0.48 - ax_mps2 * 0.25 / (9.80665 * 1.575)
    assert front / total == pytest.approx(want, abs=1e-9)
    # The split moves torque between axles, it does not add any: the total is
    # the throttle's 30 % of four motors' torque (through the pedal map).
    frac = np.interp(0.3, *np.array(pt.throttle_map).T)
    t_max = min(pt.motor.peak_torque_Nm, pt.motor.peak_power_W / (w * pt.gearbox.ratio))
    assert total == pytest.approx(4 * frac * t_max * pt.gearbox.ratio * pt.gearbox.efficiency, rel=1e-9)


def test_torque_vectoring_moves_torque_side_to_side_on_both_axles(pt):
    sys = PowertrainSystem(car_layout(), pt, GEO)
    v = 12.0
    w = v / R
    x = car_state(vx=v, spin={c: w for c in CORNERS}, yaw_rate=0.0)
    # A left turn asked for, the car not yet yawing: more torque on the right.
    # At 60 % pedal no side reaches its motor's envelope and no axle runs out of
    # torque to move (either would cut the moment, on purpose: split_torque).
    ch = _run(sys, x, throttle=0.6, sw=math.radians(60.0))
    assert ch["tv_yaw_moment_Nm"] > 100.0
    for l, r in (("fl", "fr"), ("rl", "rr")):
        assert ch[f"{r}_wheel_Nm"] > ch[f"{l}_wheel_Nm"]
    straight = _run(sys, x, throttle=0.6)
    total = sum(ch[f"{c}_wheel_Nm"] for c in CORNERS)
    assert total == pytest.approx(sum(straight[f"{c}_wheel_Nm"] for c in CORNERS), rel=1e-9)
    # The yaw moment the wheels make: sum of Fx * (+-track/2) over both axles.
    mz = sum(
        (ch[f"{r}_wheel_Nm"] - ch[f"{l}_wheel_Nm"]) / R * t / 2.0
        for (l, r), t in ((("fl", "fr"), 1.25), (("rl", "rr"), 1.21))
    )
    assert mz == pytest.approx(ch["tv_yaw_moment_Nm"], rel=1e-9)


def test_traction_control_and_regen_act_on_every_wheel(pt):
    d = copy.deepcopy(pt)
    d.traction_control.enabled = True
    sys = PowertrainSystem(car_layout(), d, GEO, control_period_s=1e-3)
    v = 10.0
    spin = {c: v / R for c in CORNERS}
    spin["fl"] = spin["rr"] = 1.5 * v / R  # two wheels spinning up, one on each axle
    ch = _run(sys, car_state(vx=v, spin=spin), dt=1e-3)
    assert ch["fl_wheel_Nm"] < ch["fr_wheel_Nm"] and ch["rr_wheel_Nm"] < ch["rl_wheel_Nm"]
    assert ch["fl_slip_ratio_nd"] == pytest.approx(0.5)
    # Regen on the brake pedal: every motor generates, the accumulator takes at most its limit.
    w = 20.0 / R
    ch = _run(sys, car_state(vx=20.0, spin={c: w for c in CORNERS}), throttle=0.0, brake=600.0)
    for c in CORNERS:
        assert ch[f"{c}_motor_torque_Nm"] < 0.0
    assert ch["battery_power_W"] == pytest.approx(-pt.accumulator.regen_power_limit_W, rel=1e-9)
