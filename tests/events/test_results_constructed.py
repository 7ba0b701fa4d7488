"""Event results from constructed runs with known answers (no simulation)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from fst_drake.events import acceleration, braking, skidpad
from fst_drake.events.acceleration import AccelerationDef
from fst_drake.events.braking import BrakingDef
from fst_drake.events.scenario import OutputDef
from fst_drake.events.skidpad import SkidpadDef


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
    ch = {
        "time_s": t,
        "x_m": x0 + 0.5 * a * t**2,
        "y_m": np.zeros_like(t),
        "yaw_rad": np.zeros_like(t),
        "speed_mps": a * t,
        "ax_mps2": np.full_like(t, a),
    }
    res = acceleration.results(_run(ch, acceleration=ad, output=OutputDef(sample_rate_hz=500.0)))
    t0, t1 = math.sqrt(2 * ad.staging_m / a), math.sqrt(2 * (75.0 + ad.staging_m) / a)
    assert res["time_s"] == pytest.approx(t1 - t0, abs=1e-4)
    assert res["speed_at_finish_kmh"] == pytest.approx(a * t1 * 3.6, rel=1e-3)
    assert res["time_0_100_kmh_s"] == pytest.approx(100 / 3.6 / a, abs=1e-3)
    assert res["peak_ax_g"] == pytest.approx(a / 9.80665, rel=1e-6)


def _figure_of_eight(sp, lap_r, lap_l, wide_r=0.3, wide_l=0.0, untimed_speed_scale=1.0, dt=0.002):
    """A constructed skid pad: entry, two right laps (clockwise about (0, -R)), two left laps,
    exit; the radius swells outwards by ``wide_*`` sin^2(theta / 2) on each circle; the heading is the path's
    tangent; the lateral acceleration v^2 / r of a circle; the untimed laps' logged speed scaled."""
    R = skidpad.centre_radius(sp)
    t_entry = 1.0
    t = np.arange(0.0, t_entry + 2 * lap_r + 2 * lap_l + 1.0, dt)
    x, y = np.empty_like(t), np.empty_like(t)
    for i, ti in enumerate(t):
        if ti < t_entry:  # entry straight, 10 m/s
            x[i], y[i] = -10.0 * (t_entry - ti), 0.0
        elif ti < t_entry + 2 * lap_r:  # right circle, clockwise, centre (0, -R)
            th = 2 * math.pi * (ti - t_entry) / lap_r
            rr = R + wide_r * math.sin(th / 2) ** 2
            x[i], y[i] = rr * math.sin(th), -R + rr * math.cos(th)
        elif ti < t_entry + 2 * lap_r + 2 * lap_l:  # left circle, counter-clockwise, centre (0, R)
            th = 2 * math.pi * (ti - t_entry - 2 * lap_r) / lap_l
            rr = R + wide_l * math.sin(th / 2) ** 2
            x[i], y[i] = rr * math.sin(th), R - rr * math.cos(th)
        else:
            x[i], y[i] = 10.0 * (ti - t_entry - 2 * lap_r - 2 * lap_l), 0.0
    yaw = np.unwrap(np.arctan2(np.gradient(y, t), np.gradient(x, t)))
    v_r, v_l = 2 * math.pi * R / lap_r, 2 * math.pi * R / lap_l
    right = (t >= t_entry) & (t < t_entry + 2 * lap_r)
    left = (t >= t_entry + 2 * lap_r) & (t < t_entry + 2 * lap_r + 2 * lap_l)
    v = np.where(right, v_r, np.where(left, v_l, 10.0))
    untimed = ((t >= t_entry) & (t < t_entry + lap_r)) | (
        (t >= t_entry + 2 * lap_r) & (t < t_entry + 2 * lap_r + lap_l)
    )
    speed = np.where(untimed, untimed_speed_scale * v, v)
    ay = np.where(right, -v * v / R, np.where(left, v * v / R, 0.0))
    return {"time_s": t, "x_m": x, "y_m": y, "yaw_rad": yaw, "speed_mps": speed, "ay_mps2": ay}


@pytest.fixture(scope="module")
def vehicle():
    from fst_drake.vehicle.vehicle import load_vehicle

    return load_vehicle()


def test_skidpad_results_for_two_circles_at_constant_speed(vehicle):
    """Laps, the rule book's and the measured lateral g, the timed laps' speed only (issue 13
    item 3: the untimed laps here are logged 20 % faster and must not count)."""
    sp = SkidpadDef()
    R = skidpad.centre_radius(sp)
    lap_r, lap_l = 5.0, 5.4
    ch = _figure_of_eight(sp, lap_r, lap_l, wide_r=0.3, untimed_speed_scale=1.2)
    res = skidpad.results(SimpleNamespace(channels=ch, scenario=SimpleNamespace(skidpad=sp), vehicle=vehicle))
    mean = 0.5 * (lap_r + lap_l)
    assert res["right_lap_s"] == pytest.approx(lap_r, abs=0.01)
    assert res["left_lap_s"] == pytest.approx(lap_l, abs=0.01)
    assert res["mean_lap_s"] == pytest.approx(mean, abs=0.01)
    assert res["rule_book_lateral_g"] == pytest.approx(2.012 * 17.10 / mean**2, rel=1e-3)
    v_r, v_l = 2 * math.pi * R / lap_r, 2 * math.pi * R / lap_l
    assert res["measured_lateral_g"] == pytest.approx(0.5 * (v_r**2 + v_l**2) / R / 9.80665, rel=0.01)
    # Mean over the timed samples: the two laps weighted by their durations.
    assert res["timed_speed_mps"] == pytest.approx((v_r * lap_r + v_l * lap_l) / (lap_r + lap_l), rel=0.002)
    assert res["max_offset_m"] == pytest.approx(0.3, abs=0.01)
    # The outer rear tire: half a track outside the rear axle's centre, which runs a wheelbase
    # behind the vehicle origin (on the front axle) along the tangent: still in the lane.
    half_track = abs(vehicle.rear.hardpoints.wheel_center[1])
    L = vehicle.front.hardpoints.wheel_center[0] - vehicle.rear.hardpoints.wheel_center[0]
    assert res["max_patch_offset_m"] == pytest.approx(math.hypot(R + 0.3 + half_track, L) - R, abs=0.03)
    assert res["in_lane"]
    assert res["cones_hit"] == 0
    assert res["penalised_mean_lap_s"] == pytest.approx(res["mean_lap_s"], abs=1e-12)


def test_skidpad_lane_is_judged_from_the_contact_patches_and_cones_cost_time(vehicle):
    """Issue 13 item 3: the vehicle origin 1.0 m wide stays in the 1.5 m half lane, its outer
    tires do not, and the car's outline knocks the outer cones it passes."""
    sp = SkidpadDef()
    ch = _figure_of_eight(sp, 5.0, 5.0, wide_r=1.0)
    res = skidpad.results(SimpleNamespace(channels=ch, scenario=SimpleNamespace(skidpad=sp), vehicle=vehicle))
    assert res["max_offset_m"] == pytest.approx(1.0, abs=0.01) and res["max_offset_m"] < 1.5
    assert res["max_patch_offset_m"] > 1.5
    assert not res["in_lane"]
    assert res["cones_hit"] > 0
    assert res["penalised_mean_lap_s"] == pytest.approx(res["mean_lap_s"] + 0.125 * res["cones_hit"], abs=1e-12)
    # Every cone counted is an outer cone of the right circle within reach of the outline.
    R = skidpad.centre_radius(sp)
    for cx, cy in res["cones_hit_xy_m"]:
        assert math.hypot(cx, cy + R) == pytest.approx(sp.outer_diameter_m / 2 + sp.cone_offset_m, abs=1e-9)


def test_cones_hit_by_the_outline_against_cones_placed_by_hand(vehicle):
    """A car driving along +x at y = 0 past cones just inside and just outside reach."""
    from fst_drake.events.footprint import cones_hit, outline

    box = outline(vehicle)
    r = 0.115
    t = np.linspace(0.0, 1.0, 501)
    x, y, yaw = -5.0 + 10.0 * t, np.zeros_like(t), np.zeros_like(t)
    reach = box.half_width + r
    cones = np.array(
        [
            [0.0, reach - 0.01],
            [0.0, -(reach - 0.01)],
            [0.0, reach + 0.01],
            [-5.0 + box.x_min - r - 0.01, 0.0],
            [5.0 + box.x_max + r - 0.01, 0.0],
        ]
    )
    assert list(cones_hit(box, x, y, yaw, cones, r)) == [0, 1, 4]
    # The outline spans the tires: wheelbase plus a tire diameter, track plus a tire width.
    L = vehicle.front.hardpoints.wheel_center[0] - vehicle.rear.hardpoints.wheel_center[0]
    assert box.x_max - box.x_min == pytest.approx(L + 2 * 0.260, abs=1e-9)
    assert box.half_width == pytest.approx(abs(vehicle.rear.hardpoints.wheel_center[1]) + 0.178 / 2, abs=0.05)


def test_constant_radius_reports_the_iso_4138_gradient_from_the_steering_wheel():
    """Issue 13 item 2: ISO 4138 takes the steering-wheel angle over the overall steering ratio
    (which carries the compliance steer and the column's twist), less L/R; the road wheels'
    own slope is a different, named figure."""
    from fst_drake.events import constant_radius
    from fst_drake.events.constant_radius import ConstantRadiusDef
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
    ch = {
        "time_s": t,
        "speed_mps": v,
        "ay_mps2": ay_g * 9.80665,
        "fl_steer_rad": road + 0.003,
        "fr_steer_rad": road - 0.003,
        "steering_wheel_rad": ratio * (L / R + np.radians(K_iso) * ay_g),
    }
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


def _standard_channels(t):
    ch = {
        "time_s": t,
        "speed_mps": np.full_like(t, 16.7),
        "ax_mps2": np.zeros_like(t),
        "ay_mps2": np.zeros_like(t),
        "x_m": 16.7 * t,
        "y_m": np.zeros_like(t),
        "z_m": -0.01 * (1 - np.exp(-5 * t)),
        "yaw_rad": np.zeros_like(t),
    }
    for c in ("fl", "fr", "rl", "rr"):
        ch[f"{c}_Fz_N"] = np.full_like(t, 700.0 if c[0] == "f" else 750.0)
    return ch


def test_the_static_run_writes_its_plots(tmp_path):
    """Issue 13 item 14: the static run wrote no plots."""
    from fst_drake.events import static

    t = np.arange(0.0, 2.0, 0.01)
    ch = _standard_channels(t)
    res = {
        "settled": True,
        "wheel_loads_N": {f"{c}_Fz_N": 700.0 if c[0] == "f" else 750.0 for c in ("fl", "fr", "rl", "rr")},
        "total_load_N": 2900.0,
        "front_share": 1400.0 / 2900.0,
    }
    static.plots(SimpleNamespace(channels=ch, results=res), tmp_path)
    assert (tmp_path / "settle.png").stat().st_size > 1000 and (tmp_path / "wheel_loads.png").stat().st_size > 1000


def test_the_step_steer_plot_shows_the_input_and_the_rise(tmp_path):
    from fst_drake.events import step_steer
    from fst_drake.events.step_steer import StepSteerDef

    s = StepSteerDef()
    t = np.arange(0.0, 4.0, 0.005)
    t_mid = s.step_time_s + 0.5 * s.step_duration_s
    ch = _standard_channels(t)
    ch["steering_wheel_rad"] = np.radians(s.steering_wheel_deg) * np.clip((t - s.step_time_s) / s.step_duration_s, 0, 1)
    ch["yaw_rate_radps"] = 0.4 * np.clip(1 - np.exp(-(t - t_mid) / 0.05), 0, None)
    run = SimpleNamespace(channels=ch, scenario=SimpleNamespace(step_steer=s), results=None)
    run.results = step_steer.results(run)
    assert run.results["yaw_rate_rise_time_s"] == pytest.approx(0.05 * math.log(9), abs=0.006)  # first order
    step_steer.plots(run, tmp_path)
    assert (tmp_path / "yaw_rate.png").stat().st_size > 1000
