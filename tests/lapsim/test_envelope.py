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


def _bisect(f, lo, hi, n=80):
    """The root of f between lo and hi (f(lo) and f(hi) of opposite signs)."""
    f_lo = f(lo)
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        if (f(mid) > 0.0) == (f_lo > 0.0):
            lo, f_lo = mid, f(mid)
        else:
            hi = mid
    return 0.5 * (lo + hi)


def test_power_limit_against_a_hand_balance(car):
    """At 30 m/s the car is power-limited: the battery's 80 kW through the motor/inverter (0.92) and the
    gearbox (0.95) reach the rear hubs; there each wheel's torque balance is T = F_x r_l + |M_y| + I a /
    R_e at the spin w = v (1 + kappa) / R_e its slip asks for, the front wheels only roll and spin up, and
    m a = sum F_x - D. Solved here point by point with the .tir file's curves and radii (nested
    bisections), not with the envelope's tables and fixed point."""
    from fst_drake.lapsim.envelope import _axle_loads
    from fst_drake.tires.vertical import VerticalModel

    vehicle, env = car
    pt = vehicle.powertrain
    v = 30.0
    m, h, l, *_rest, drag, fz_f0, fz_r0 = _axle_loads(vehicle, __import__("numpy").array([v]))
    drag, fz_f0, fz_r0 = float(drag[0]), float(fz_f0[0]), float(fz_r0[0])
    p_hub = pt.accumulator.power_limit_W * pt.motor.efficiency * pt.gearbox.efficiency
    assert p_hub < 2 * pt.motor.peak_power_W * pt.gearbox.efficiency  # the battery's limit, not the motors'
    tire = {ax: TireModel(vehicle.tire_path(ax)) for ax in ("front", "rear")}
    vert = {ax: VerticalModel(t.c, t.tir) for ax, t in tire.items()}
    spin = {
        "front": vehicle.front.unsprung.wheel_inertia[1],
        "rear": vehicle.rear.unsprung.wheel_inertia[1] + pt.motor.rotor_inertia_kgm2 * pt.gearbox.ratio**2,
    }

    def wheel_fx(ax, fz, a, torque_of_spin):
        r0 = tire[ax].c.R0
        re, rl = vert[ax].effective_radius(fz, v / r0), vert[ax].loaded_radius(fz, v / r0)

        def residual(kappa):
            r = tire[ax].evaluate(fz, kappa, 0.0, 0.0, Vx=v)
            w = v * (1.0 + kappa) / re
            return float(r.Fx) - (torque_of_spin(w) - abs(float(r.My)) - spin[ax] * a / re) / rl

        kappa = _bisect(residual, -0.05, 0.15)
        return float(tire[ax].evaluate(fz, kappa, 0.0, 0.0, Vx=v).Fx), kappa

    def excess(a):
        fz_f = 0.5 * (fz_f0 - m * a * h / l)
        fz_r = 0.5 * (fz_r0 + m * a * h / l)
        fx_r, _ = wheel_fx("rear", fz_r, a, lambda w: 0.5 * p_hub / w)
        fx_f, _ = wheel_fx("front", fz_f, a, lambda w: 0.0)
        return 2.0 * fx_r + 2.0 * fx_f - drag - m * a

    a_hand = _bisect(excess, 0.0, 15.0)
    assert float(env.ax_drive(v)) == pytest.approx(a_hand, rel=0.003)
    # The chain's losses matter: the hub power over the speed, less drag, is more than 5 % above it.
    assert (p_hub / v - drag) / m > 1.05 * a_hand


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


def test_a_flat_efficiency_map_drives_as_its_constant_efficiency(car):
    """The power chain with an efficiency map (the motor controller's own mapped power cap) against the
    constant efficiency the map is flat at: the same drive at every speed, power-limited or not."""
    import copy

    import numpy as np

    from fst_drake.lapsim.envelope import car_envelope
    from fst_drake.vehicle.motor_map_def import EfficiencyMapDef

    vehicle, env = car
    mapped = copy.deepcopy(vehicle)
    eta = mapped.powertrain.motor.efficiency
    mapped.powertrain.motor.efficiency_map = EfficiencyMapDef(
        torque_Nm=[0.0, 1000.0], speed_rpm=[0.0, 30000.0], efficiency=[[eta, eta], [eta, eta]]
    )
    flat = car_envelope(mapped)
    assert np.any(env._motor < 0.99 * np.max(env._motor))  # some speeds power-limited
    np.testing.assert_allclose(flat._motor, env._motor, rtol=1e-6)
