"""The kinematic rig against geometries whose answers are known by hand.

- parallel, equal-length wishbones: the upright translates, so camber and toe
  do not change in bump, the roll centre is on the ground and there is no
  anti-dive;
- a swing axle: both wishbones and the tie rod pivot on one line, so the
  upright turns about it: camber and roll centre follow from the pivot;
- a vertical kingpin with a steering arm along x and a tie rod along y: the
  steer angle follows from the rack travel c * theta / 2 pi by the circle
  geometry of the arm and the tie rod.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.kc.compliance_tests import ComplianceProgramme
from fst_drake.kc.kinematic_tests import KinematicProgramme
from fst_drake.kc.rows import columns_of
from fst_drake.kc.run import run_rig
from fst_drake.plant.geometry import wheel_rotation
from fst_drake.plant.wheel_measures import ackermann_percent, contact_point, ideal_ackermann_inner
from fst_drake.vehicle.vehicle import load_vehicle
from tests.kc.cars import set_hardpoints, set_values

KINEMATICS_ONLY = ComplianceProgramme(tests=())
SWEEP = KinematicProgramme(
    bump_m=tuple(0.005 * i for i in range(-8, 9)), roll_deg=(-1.0, -0.5, 0.0, 0.5, 1.0), steer_points=6
)


def _rig(folder):
    vehicle = load_vehicle(folder)
    return vehicle, run_rig(vehicle, SWEEP, KINEMATICS_ONLY)


def _parallel_equal(folder) -> None:
    """Both axles: horizontal wishbone axes along x, equal arms; tie/toe rod parallel and equal too."""
    for axle, x0, y_out, y_in, z_lo, z_up, steer_out in (
        ("front", 0.0, 0.57, 0.20, 0.15, 0.345, [0.07, 0.56, 0.18]),
        ("rear", -1.575, 0.55, 0.215, 0.145, 0.34, [-1.65, 0.535, 0.335]),
    ):
        arm = y_out - y_in
        set_hardpoints(
            folder,
            axle,
            {
                "lower_outboard": [x0, y_out, z_lo],
                "upper_outboard": [x0, y_out, z_up],
                "lower_front_inboard": [x0 + 0.2, y_in, z_lo],
                "lower_rear_inboard": [x0 - 0.18, y_in, z_lo],
                "upper_front_inboard": [x0 + 0.18, y_in, z_up],
                "upper_rear_inboard": [x0 - 0.18, y_in, z_up],
                "steer_outboard": steer_out,
                "steer_inboard": [steer_out[0], steer_out[1] - arm, steer_out[2]],
            },
        )


def test_parallel_equal_wishbones_keep_camber_and_put_the_roll_centre_on_the_ground(car_dir):
    _parallel_equal(car_dir)
    vehicle, res = _rig(car_dir)
    s = res.summary
    b = columns_of(res.rows, "bump")
    for axle in ("front", "rear"):
        assert abs(s[f"camber_gain_{axle}_deg_per_mm"]) < 1e-9
        assert abs(s[f"bump_steer_{axle}_deg_per_mm"]) < 1e-9
        assert abs(s[f"roll_centre_height_{axle}_m"]) < 1e-9
        assert abs(s[f"track_change_{axle}_mm_per_mm"]) < 1e-6  # the arc is level at design
        assert abs(s[f"caster_{axle}_deg"]) < 1e-9 and abs(s[f"kpi_{axle}_deg"]) < 1e-9
    for c in ("fl", "fr", "rl", "rr"):
        # The whole +-40 mm: the upright translates, the wheel never tilts or steers.
        assert np.ptp(b[f"{c}_camber_deg"]) < 1e-8
        assert np.ptp(b[f"{c}_toe_deg"]) < 1e-8
    # No side-view motion of the patch or the hub: no anti-dive, anti-lift or anti-squat.
    for key in ("anti_dive_front_pct", "anti_lift_rear_pct", "anti_squat_rear_pct"):
        assert abs(s[key]) < 1e-6
    # Off design the arc tilts: the roll centre leaves the ground, as hand reasoning says
    # (z_rc = y_patch * dy/dz with dy/dz = -z / sqrt(r^2 - z^2) on an arm of r = 0.37 m).
    r = 0.37
    for i in (int(np.argmax(b["bump_input_m"])), int(np.argmin(b["bump_input_m"]))):
        rise = b["fl_centre_z_m"][i] - vehicle.front.hardpoints.wheel_center[2]
        dy_dz = -rise / math.sqrt(r * r - rise * rise)
        expected = b["fl_contact_z_m"][i] + b["fl_contact_y_m"][i] * dy_dz
        assert abs(rise) > 0.035
        assert b["front_roll_centre_z_m"][i] == pytest.approx(expected, abs=1e-9)


def test_swing_axle_turns_about_its_pivot(car_dir):
    y_p, z_p = 0.05, 0.20  # the pivot line, parallel to x
    set_hardpoints(
        car_dir,
        "front",
        {
            "lower_front_inboard": [0.20, y_p, z_p],
            "lower_rear_inboard": [-0.18, y_p, z_p],
            "upper_front_inboard": [0.18, y_p, z_p],
            "upper_rear_inboard": [-0.16, y_p, z_p],
            "steer_inboard": [0.07, y_p, z_p],
        },
    )
    vehicle, res = _rig(car_dir)
    axle = vehicle.front
    wc0 = np.array(axle.hardpoints.wheel_center)
    R = wc0[2]
    R0 = wheel_rotation(axle.static_camber_deg, axle.static_toe_deg, True)
    p0 = contact_point(wc0, R0[:, 1], R)

    # At design: the patch turns about the pivot, so the force line runs through it.
    s = res.summary
    # A toed wheel turning about x by d alpha cambers by cos(toe) d alpha.
    toe = math.radians(axle.static_toe_deg)
    gain = -math.cos(toe) / (p0[1] - y_p)  # rad per metre of patch rise
    assert s["camber_gain_front_deg_per_mm"] == pytest.approx(math.degrees(gain) / 1000, rel=1e-7)
    rc_height = (z_p - p0[2]) * p0[1] / (p0[1] - y_p)  # above the ground at the contact points
    assert s["roll_centre_height_front_m"] == pytest.approx(rc_height, abs=1e-9)
    assert s["front_view_ic_y_front_m"] == pytest.approx(y_p, abs=1e-9)
    assert s["front_view_ic_z_front_m"] == pytest.approx(z_p, abs=1e-9)

    # Along the sweep: turn the design wheel about the pivot until its lowest
    # point is at the pad, then read its camber.
    def turned(alpha):
        c, sn = math.cos(alpha), math.sin(alpha)
        Rx = np.array([[1, 0, 0], [0, c, -sn], [0, sn, c]])
        pivot = np.array([wc0[0], y_p, z_p])
        return pivot + Rx @ (wc0 - pivot), Rx @ R0

    b = columns_of(res.rows, "bump")
    for dz, camber in zip(b["bump_input_m"], b["fl_camber_deg"]):
        lo, hi = -0.2, 0.2
        for _ in range(80):  # bisection: the lowest point rises with alpha
            mid = 0.5 * (lo + hi)
            wc, Rw = turned(mid)
            lo, hi = (mid, hi) if contact_point(wc, Rw[:, 1], R)[2] < p0[2] + dz else (lo, mid)
        _, Rw = turned(0.5 * (lo + hi))
        assert camber == pytest.approx(-math.degrees(math.asin(Rw[2, 1])), abs=1e-7)


def test_rack_c_factor_and_steering_arm_give_the_steer_angle(car_dir):
    a, y_k, z_s, c_factor = 0.07, 0.57, 0.18, 0.09
    y_in = 0.215
    set_hardpoints(
        car_dir,
        "front",
        {
            "lower_outboard": [0.0, y_k, 0.15],
            "upper_outboard": [0.0, y_k, 0.345],  # vertical kingpin
            "steer_outboard": [a, y_k, z_s],
            "steer_inboard": [a, y_in, z_s],  # arm along x, tie rod along y
        },
    )
    set_values(car_dir, "steering.yaml", {"c_factor": c_factor})
    vehicle, res = _rig(car_dir)
    tie_rod = y_k - y_in

    def steer(rack, side):
        """Arm angle that keeps the tie rod's length, the arm turning about the vertical kingpin."""
        lo, hi = -0.8, 0.8
        for _ in range(80):
            d = 0.5 * (lo + hi)
            o = np.array([a * math.cos(d), side * y_k + a * math.sin(d)])
            i = np.array([a, side * y_in + rack])
            # The left tie rod lengthens with d, the right one shortens.
            too_long = (np.linalg.norm(o - i) - tie_rod) * side > 0
            lo, hi = (lo, d) if too_long else (d, hi)
        return 0.5 * (lo + hi)

    st = columns_of(res.rows, "steer")
    i0 = int(np.argmin(np.abs(st["steering_wheel_deg"])))
    checked = 0
    for theta_deg, fl, fr in zip(st["steering_wheel_deg"], st["fl_steer_deg"], st["fr_steer_deg"]):
        rack = c_factor * math.radians(theta_deg) / (2 * math.pi)
        assert fl - st["fl_steer_deg"][i0] == pytest.approx(math.degrees(steer(rack, 1.0)), abs=1e-6)
        assert fr - st["fr_steer_deg"][i0] == pytest.approx(math.degrees(steer(rack, -1.0)), abs=1e-6)
        checked += 1
    assert checked == 2 * SWEEP.steer_points + 1
    # On centre: rack travel c theta / 2 pi over the arm length.
    assert res.summary["steering_ratio"] == pytest.approx(2 * math.pi * a / c_factor, rel=1e-4)
    assert abs(res.summary["caster_front_deg"]) < 1e-9 and abs(res.summary["kpi_front_deg"]) < 1e-9


def test_ackermann_percentage_of_true_and_parallel_steer():
    L, t = 1.575, 1.25
    outer = math.radians(15.0)
    inner = ideal_ackermann_inner(outer, L, t)
    # The ideal inner wheel's axis meets the outer one's on the rear axle line.
    assert L / math.tan(inner) == pytest.approx(L / math.tan(outer) - t)
    assert ackermann_percent(inner, outer, L, t) == pytest.approx(100.0)  # turning left: left is inner
    assert ackermann_percent(-outer, -inner, L, t) == pytest.approx(100.0)  # turning right
    assert ackermann_percent(outer, outer, L, t) == pytest.approx(0.0)
