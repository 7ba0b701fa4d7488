"""The car's g-g-v envelope against free-body limits of the same car."""

from __future__ import annotations

import pytest

from fst_drake.constants import G
from fst_drake.lapsim.envelope import car_envelope
from fst_drake.mechanics.weight_transfer import mass_properties
from fst_drake.tires.magic_formula import TireModel
from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle


@pytest.fixture(scope="module")
def car():
    v = load_vehicle(DEFAULT_VEHICLE_DIR)
    return v, car_envelope(v)


def test_bounds_from_the_tires(car):
    vehicle, env = car
    m = mass_properties(vehicle).mass
    # At walking pace no aero: a_y cannot exceed the best mu_y at the lightest static corner load,
    # nor fall under the mu_y at the heaviest corner with the whole weight on it.
    t = TireModel(vehicle.tire_path("rear"))
    mu_light = t.peak_friction(200.0).mu_y
    mu_heavy = t.peak_friction(m * G / 2).mu_y
    assert mu_heavy * G < env.ay(0.0) < mu_light * G


def test_downforce_adds_grip_and_drag_takes_acceleration(car):
    vehicle, env = car
    assert env.ay(30.0) > env.ay(10.0)
    assert env.ax_brake(30.0) > env.ax_brake(10.0)
    # Above the base speed the power limit: a_x falls with speed; top speed where drive = 0.
    assert env.ax_drive(35.0) < env.ax_drive(15.0)
    assert env.ax_drive(env.v_max + 0.5) <= 0.0


def test_power_limit(car):
    vehicle, env = car
    m = mass_properties(vehicle).mass
    pt = vehicle.powertrain
    v = 30.0
    a = vehicle.aero
    drag = 0.5 * a.air_density_kgpm3 * v * v * a.cda_m2
    p_wheels = (
        min(pt.accumulator.power_limit_W * pt.motor.efficiency, 2 * pt.motor.peak_power_W) * pt.gearbox.efficiency
    )
    # Power-limited at 30 m/s on this car (the tires could give more).
    assert env.ax_drive(v) == pytest.approx((p_wheels / v - drag) / m, rel=0.02)


def test_steer_table_starts_with_the_linear_bicycles_understeer_gradient():
    """At small lateral acceleration the front less rear slip angle is K a_y, with the linear bicycle's
    K = m_f / C_f - m_r / C_r (each axle's share of the mass over its two tires' cornering stiffness at
    their static loads, from the .tir file by a finite difference here); zero in a straight line."""
    import numpy as np

    from fst_drake.lapsim.envelope import steer_table
    from fst_drake.plant.geometry import all_corners

    car = load_vehicle(DEFAULT_VEHICLE_DIR)
    tab = steer_table(car, v_grid=np.array([0.0, 2.5]))  # no aero load to speak of
    mp = mass_properties(car)
    geo = all_corners(car)
    x_f, x_r = float(geo["fl"].wheel_center[0]), float(geo["rl"].wheel_center[0])
    share_f = (float(mp.cg[0]) - x_r) / (x_f - x_r)
    K = 0.0
    for axle, share, sign in (("front", share_f, 1.0), ("rear", 1.0 - share_f, -1.0)):
        t = TireModel(car.tire_path(axle))
        fz = 0.5 * share * mp.mass * G
        a = 1e-3
        c = abs(float(t.evaluate(fz, 0.0, a, 0.0).Fy) - float(t.evaluate(fz, 0.0, -a, 0.0).Fy)) / (2 * a)
        K += sign * share * mp.mass / (2.0 * c)
    ay = 0.05 * tab.ay_max[0]
    assert tab.at(0.0, 0.0) == 0.0
    assert tab.at(0.0, ay) == pytest.approx(K * ay, rel=0.15, abs=2e-5)
    assert tab.at(0.0, -ay) == pytest.approx(-tab.at(0.0, ay))
