"""Event results from constructed runs with known answers (no simulation)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from fst_drake.events import acceleration, braking, skidpad
from fst_drake.events.scenario import AccelerationDef, BrakingDef, OutputDef, SkidpadDef


def _run(channels, **scenario):
    return SimpleNamespace(channels=channels, scenario=SimpleNamespace(**scenario))


def test_braking_results_for_a_constant_deceleration_and_a_locked_wheel():
    b = BrakingDef()
    t = np.arange(0.0, 4.0, 0.005)
    v0, a = 27.0, 12.0
    tb = np.clip(t - b.hold_s, 0.0, None)
    v = np.clip(v0 - a * tb, 0.0, None)
    x = v0 * np.minimum(t, b.hold_s) + np.where(tb < v0 / a, v0 * tb - 0.5 * a * tb**2, v0**2 / (2 * a))
    r = 0.25
    ch = {"time_s": t, "speed_mps": v, "x_m": x, "ax_mps2": np.where((tb > 0) & (v > 0), -a, 0.0)}
    for c in ("fl", "fr", "rl", "rr"):
        ch[f"{c}_wheel_speed_radps"] = v / r
        ch[f"{c}_effective_radius_m"] = np.full_like(t, r)
    # The rear-left wheel stops turning 0.5 s after the brakes go on.
    ch["rl_wheel_speed_radps"] = np.where(tb > 0.5, 0.0, v / r)
    res = braking.results(_run(ch, braking=b))
    assert res["stopping_time_s"] == pytest.approx((v0 - 0.1) / a, abs=0.01)
    assert res["stopping_distance_m"] == pytest.approx(v0**2 / (2 * a), abs=0.05)
    assert res["mean_decel_g"] == pytest.approx(v0 / (v0 / a) / 9.80665, rel=0.01)
    assert res["wheel_lock"]["wheel"] == "rl"
    assert res["wheel_lock"]["time_s"] == pytest.approx(b.hold_s + 0.5, abs=0.01)


def test_acceleration_results_for_a_constant_acceleration():
    ad = AccelerationDef()
    a = 10.0
    t = np.arange(0.0, 5.0, 0.002)
    x0 = -ad.staging_m - ad.timing_point_x_m  # the vehicle origin staged behind the line
    ch = {"time_s": t, "x_m": x0 + 0.5 * a * t**2, "y_m": np.zeros_like(t), "yaw_rad": np.zeros_like(t),
          "speed_mps": a * t, "ax_mps2": np.full_like(t, a)}
    res = acceleration.results(_run(ch, acceleration=ad, output=OutputDef(sample_rate_hz=500.0)))
    t0, t1 = math.sqrt(2 * ad.staging_m / a), math.sqrt(2 * (75.0 + ad.staging_m) / a)
    assert res["time_s"] == pytest.approx(t1 - t0, abs=1e-4)
    assert res["speed_at_finish_kmh"] == pytest.approx(a * t1 * 3.6, rel=1e-3)
    assert res["time_0_100_kmh_s"] == pytest.approx(100 / 3.6 / a, abs=1e-3)
    assert res["peak_ax_g"] == pytest.approx(a / 9.80665, rel=1e-6)


def test_skidpad_results_for_two_circles_at_constant_speed():
    sp = SkidpadDef()
    R = skidpad.centre_radius(sp)
    lap_r, lap_l = 5.0, 5.4
    t_entry = 1.0
    t = np.arange(0.0, t_entry + 2 * lap_r + 2 * lap_l + 1.0, 0.002)
    x = np.empty_like(t)
    y = np.empty_like(t)
    for i, ti in enumerate(t):
        if ti < t_entry:  # entry straight, 10 m/s
            x[i], y[i] = -10.0 * (t_entry - ti), 0.0
        elif ti < t_entry + 2 * lap_r:  # right circle, clockwise, centre (0, -R), slightly wide
            th = 2 * math.pi * (ti - t_entry) / lap_r
            rr = R + 0.3 * math.sin(th)
            x[i], y[i] = rr * math.sin(th), -R + rr * math.cos(th)
        elif ti < t_entry + 2 * lap_r + 2 * lap_l:  # left circle, counter-clockwise, centre (0, R)
            th = 2 * math.pi * (ti - t_entry - 2 * lap_r) / lap_l
            x[i], y[i] = R * math.sin(th), R - R * math.cos(th)
        else:
            x[i], y[i] = 10.0 * (ti - t_entry - 2 * lap_r - 2 * lap_l), 0.0
    ch = {"time_s": t, "x_m": x, "y_m": y, "speed_mps": np.full_like(t, 11.0)}
    res = skidpad.results(_run(ch, skidpad=sp))
    assert res["right_lap_s"] == pytest.approx(lap_r, abs=0.01)
    assert res["left_lap_s"] == pytest.approx(lap_l, abs=0.01)
    assert res["mean_lap_s"] == pytest.approx(0.5 * (lap_r + lap_l), abs=0.01)
    assert res["lateral_g"] == pytest.approx(2.012 * 17.10 / (0.5 * (lap_r + lap_l)) ** 2, rel=1e-3)
    assert res["max_offset_m"] == pytest.approx(0.3, abs=0.01)
    assert res["in_lane"]


def test_constant_radius_reports_the_iso_4138_gradient_from_the_steering_wheel():
    """Issue 13 item 2: ISO 4138 takes the steering-wheel angle over the overall steering ratio
    (which carries the compliance steer and the column's twist), less L/R; the road wheels'
    own slope is a different, named figure."""
    from fst_drake.events import constant_radius
    from fst_drake.events.scenario import ConstantRadiusDef
    from fst_drake.plant.geometry import steering_ratio_estimate, wheelbase
    from fst_drake.vehicle.vehicle import load_vehicle

    vehicle = load_vehicle()
    cr = ConstantRadiusDef()
    L, R, ratio = wheelbase(vehicle), cr.radius_m, steering_ratio_estimate(vehicle)
    K_iso, K_road = 0.31, 0.14  # deg/g
    t = np.arange(0.0, 45.0, 0.02)
    v = np.interp(t, [0.0, 2.0, 42.0], [6.0, 6.0, 18.0])
    ay_g = v * v / R / 9.80665
    road = L / R + np.radians(K_road) * ay_g
    ch = {"time_s": t, "speed_mps": v, "ay_mps2": ay_g * 9.80665, "fl_steer_rad": road + 0.003,
          "fr_steer_rad": road - 0.003, "steering_wheel_rad": ratio * (L / R + np.radians(K_iso) * ay_g)}
    run = SimpleNamespace(channels=ch, scenario=SimpleNamespace(constant_radius=cr), vehicle=vehicle)
    res = constant_radius.results(run)
    assert res["understeer_gradient_deg_per_g"] == pytest.approx(K_iso, abs=1e-6)
    assert res["road_wheel_understeer_gradient_deg_per_g"] == pytest.approx(K_road, abs=1e-6)
    assert res["steering_wheel_gradient_deg_per_g"] == pytest.approx(K_iso * ratio, abs=1e-5)
    assert res["fit_intercept_deg"] == pytest.approx(math.degrees(L / R), abs=1e-6)
    lo, hi = res["fit_range_g"]
    assert lo == pytest.approx(ay_g[t >= 2.5].min(), rel=1e-9) and hi <= cr.fit_max_g


def test_the_geometric_steering_ratio_is_the_kc_rigs_on_centre_ratio():
    """The overall steering ratio the ISO gradient divides by: the geometry's estimate against the
    K&C rig's rigid mechanism (steering wheel per mean front road-wheel angle, on centre)."""
    from fst_drake.kc.kinematic_tests import KinematicRig
    from fst_drake.kc.run import rigid_car
    from fst_drake.plant.geometry import steering_ratio_estimate
    from fst_drake.vehicle.vehicle import load_vehicle

    vehicle = load_vehicle()
    rig = KinematicRig(rigid_car(vehicle))
    assert steering_ratio_estimate(vehicle) == pytest.approx(rig.steering_ratio(0.5), rel=0.005)
