"""Powertrain physics without a plant: envelope, power cap, gearbox, split, TC, regen."""

from __future__ import annotations

import dataclasses as dc

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from fst_drake.forces.powertrain import (
    PowertrainSystem,
    apply_power_cap,
    electrical_power,
    motor_torque_limit,
    reference_yaw_rate,
    split_torque,
    wheel_torque,
)
from fst_drake.vehicle.powertrain_def import PowertrainDef
from tests.forces.forces_rigs import GEO, RPM, car_layout, car_state, powertrain_def


@pytest.fixture(scope="module")
def pt() -> PowertrainDef:
    return powertrain_def()


def envelope(w_motor: float, d: PowertrainDef) -> float:
    """Independent statement of the data-sheet envelope: peak torque, then constant power, 0 at max speed."""
    w = abs(w_motor)
    if w >= d.motor.max_speed_rpm * RPM:
        return 0.0
    return d.motor.peak_torque_Nm if w == 0.0 else min(d.motor.peak_torque_Nm, d.motor.peak_power_W / w)


def step(sys: PowertrainSystem, x, throttle=1.0, brake=0.0, sw=0.0, tv=0.0, tc=(0.0, 0.0), dt=0.0):
    out, tv, tc = sys.compute(x, throttle, brake, sw, tv, tc, dt)
    names = sys.channel_names()
    return dict(zip(["rl_wheel_Nm", "rr_wheel_Nm"] + names, out)), tv, tc


def test_envelope_and_power_cap_never_exceeded(pt):
    sys = PowertrainSystem(car_layout(), pt, GEO)
    n, eta_g, eta_m = pt.gearbox.ratio, pt.gearbox.efficiency, pt.motor.efficiency
    reached_peak = reached_cap = False
    for rpm in np.linspace(0.0, 7000.0, 71):
        w_wheel = rpm * RPM / n
        for thr in np.linspace(0.0, 1.0, 11):
            ch, _, _ = step(sys, car_state(vx=w_wheel * GEO.wheel_radius_m, spin={"rl": w_wheel, "rr": w_wheel}), thr)
            w_m = w_wheel * n
            for side in ("rl", "rr"):
                t_m = ch[f"{side}_motor_torque_Nm"]
                assert 0.0 <= t_m <= envelope(w_m, pt) + 1e-9
                # Torque at the wheel = motor torque x ratio x efficiency.
                assert ch[f"{side}_wheel_Nm"] == pytest.approx(t_m * n * eta_g, rel=1e-12, abs=1e-12)
                assert ch[f"{side}_motor_speed_rpm"] == pytest.approx(rpm)
            p_elec = (ch["rl_motor_torque_Nm"] + ch["rr_motor_torque_Nm"]) * w_m / eta_m
            assert ch["battery_power_W"] == pytest.approx(p_elec, rel=1e-9, abs=1e-9)
            assert p_elec <= pt.accumulator.power_limit_W * (1 + 1e-12)
            # Electrical power is at least the mechanical power.
            assert p_elec >= (ch["rl_motor_torque_Nm"] + ch["rr_motor_torque_Nm"]) * w_m
            if thr == 1.0 and rpm < 1000:
                reached_peak |= ch["rl_motor_torque_Nm"] == pytest.approx(pt.motor.peak_torque_Nm)
            if thr == 1.0 and 4000 < rpm < 6000:
                reached_cap |= p_elec == pytest.approx(pt.accumulator.power_limit_W)
    # The limits are really reached, so the bounds above are tight, not vacuous.
    assert reached_peak and reached_cap


def test_envelope_function_shape(pt):
    m = pt.motor
    assert motor_torque_limit(0.0, m) == m.peak_torque_Nm
    assert motor_torque_limit(m.base_speed_rpm * RPM * 0.99, m) == m.peak_torque_Nm
    w = 6000 * RPM
    assert motor_torque_limit(w, m) == pytest.approx(m.peak_power_W / w)
    assert motor_torque_limit(-w, m) == motor_torque_limit(w, m)
    assert motor_torque_limit(m.max_speed_rpm * RPM, m) == 0.0
    assert motor_torque_limit(m.max_speed_rpm * RPM * 1.1, m) == 0.0
    # Continuous through the fade band: no jump larger than the fade's own slope allows.
    ws = np.linspace(0, m.max_speed_rpm * RPM, 5001)
    ts = np.array([motor_torque_limit(x, m) for x in ws])
    w_fade = (m.max_speed_rpm - m.speed_limit_fade_rpm) * RPM
    # d/dw of (P / w) (w_max - w) / band at the band's start.
    slope = (m.peak_power_W / w_fade) * (1.0 / w_fade + 1.0 / (m.speed_limit_fade_rpm * RPM))
    assert np.max(np.abs(np.diff(ts))) < 1.01 * slope * (ws[1] - ws[0])


def test_power_cap_function():
    # Both motoring: scaled together to exactly the limit.
    tl, tr, p, s = apply_power_cap(100.0, 50.0, 500.0, 500.0, 0.9, 40000.0, 20000.0)
    assert p == pytest.approx(40000.0)
    assert tl / tr == pytest.approx(2.0)
    assert s == pytest.approx(40000.0 / (150.0 * 500.0 / 0.9))
    # One generating: its feedback counts against the draw.
    tl, tr, p, _ = apply_power_cap(100.0, -20.0, 500.0, 500.0, 0.9, 40000.0, 20000.0)
    assert p == pytest.approx(40000.0)
    assert tr == -20.0
    # Regeneration above its limit is scaled.
    tl, tr, p, _ = apply_power_cap(-100.0, -100.0, 500.0, 500.0, 0.9, 40000.0, 20000.0)
    assert p == pytest.approx(-20000.0)
    assert electrical_power(10.0, 100.0, 0.9) == pytest.approx(1000.0 / 0.9)
    assert electrical_power(-10.0, 100.0, 0.9) == pytest.approx(-900.0)


def test_gearbox_loss_direction():
    assert wheel_torque(100.0, 300.0, 4.0, 0.9) == pytest.approx(360.0)  # motoring: wheel gets less
    assert wheel_torque(-100.0, 300.0, 4.0, 0.9) == pytest.approx(-400.0 / 0.9)  # generating: wheel gives more
    assert wheel_torque(100.0, 0.0, 4.0, 0.9) == pytest.approx(360.0)  # launch


def test_split_moves_torque_without_adding():
    tl, tr = split_torque(50.0, 40.0, 100.0, 100.0)
    assert (tl, tr) == pytest.approx((30.0, 70.0))
    # Upper limit on the right: both shifted, difference kept.
    tl, tr = split_torque(90.0, 40.0, 100.0, 100.0)
    assert (tl, tr) == pytest.approx((60.0, 100.0))
    # Mean too small for the difference: never more than the driver asked for in total.
    tl, tr = split_torque(10.0, 100.0, 100.0, 100.0)
    assert tl + tr <= 20.0 + 1e-12 and tl >= 0.0
    assert split_torque(0.0, 30.0, 100.0, 100.0) == (0.0, 0.0)


def test_reference_yaw_rate():
    v, delta, L, K = 15.0, 0.05, 1.55, 0.001
    assert reference_yaw_rate(v, delta, L, K, 100.0) == pytest.approx(v * delta / (L + K * v * v))
    assert reference_yaw_rate(v, 1.0, L, 0.0, 15.0) == pytest.approx(15.0 / v)  # capped by a_max / v


def test_torque_vectoring_yaws_the_car_towards_the_turn(pt):
    d = dc.replace(pt, torque_split="torque_vectoring")
    sys = PowertrainSystem(car_layout(), d, GEO)
    v = 15.0
    w = v / GEO.wheel_radius_m
    x = car_state(vx=v, spin={"rl": w, "rr": w}, yaw_rate=0.0)
    ch, _, _ = step(sys, x, throttle=0.5, sw=0.3)  # left turn asked, not yawing yet
    assert ch["tv_yaw_rate_target_radps"] > 0.0
    assert ch["rr_motor_torque_Nm"] > ch["rl_motor_torque_Nm"]  # outer (right) wheel pushes more
    # Yawing more than the reference: torque moves to the left.
    r_ref = ch["tv_yaw_rate_target_radps"]
    ch2, _, _ = step(sys, car_state(vx=v, spin={"rl": w, "rr": w}, yaw_rate=r_ref + 0.5), throttle=0.5, sw=0.3)
    assert ch2["rl_motor_torque_Nm"] > ch2["rr_motor_torque_Nm"]
    # Equal split does not move torque.
    sys_eq = PowertrainSystem(car_layout(), pt, GEO)
    ch3, _, _ = step(sys_eq, x, throttle=0.5, sw=0.3)
    assert ch3["rl_motor_torque_Nm"] == ch3["rr_motor_torque_Nm"]
    assert ch["rl_motor_torque_Nm"] + ch["rr_motor_torque_Nm"] <= 2 * ch3["rl_motor_torque_Nm"] + 1e-9


def test_traction_control_cuts_spinning_wheel(pt):
    d = dc.replace(pt, traction_control=dc.replace(pt.traction_control, enabled=True))
    sys = PowertrainSystem(car_layout(), d, GEO, control_period_s=1e-3)
    v = 5.0
    w_ok = v * 1.05 / GEO.wheel_radius_m  # 5 % slip: below target
    w_spin = v * 1.5 / GEO.wheel_radius_m  # 50 % slip: spinning
    x = car_state(vx=v, spin={"rl": w_spin, "rr": w_ok})
    ch, tv, tc = step(sys, x, dt=1e-3)
    assert ch["rl_motor_torque_Nm"] < ch["rr_motor_torque_Nm"]
    assert ch["rr_motor_torque_Nm"] == pytest.approx(pt.motor.peak_torque_Nm)
    assert ch["rl_slip_ratio_nd"] == pytest.approx(0.5)
    first = ch["rl_motor_torque_Nm"]
    for _ in range(20):  # the integral keeps cutting while the wheel still spins
        ch, tv, tc = step(sys, x, tv=tv, tc=tc, dt=1e-3)
    assert ch["rl_motor_torque_Nm"] < first
    assert tc[1] == 0.0  # the gripping wheel's integral never winds up


def test_regen_on_brake_pedal(pt):
    d = dc.replace(pt, regen=dc.replace(pt.regen, enabled=True))
    sys = PowertrainSystem(car_layout(), d, GEO)
    n, eta = pt.gearbox.ratio, pt.gearbox.efficiency
    v = 10.0
    w = v / GEO.wheel_radius_m
    ch, _, _ = step(sys, car_state(vx=v, spin={"rl": w, "rr": w}), throttle=0.0, brake=pt.regen.pedal_force_for_max_N)
    t_m = ch["rl_motor_torque_Nm"]
    assert t_m < 0.0
    assert ch["battery_power_W"] < 0.0
    assert -ch["battery_power_W"] <= pt.accumulator.regen_power_limit_W * (1 + 1e-12)
    assert ch["rl_wheel_Nm"] == pytest.approx(t_m * n / eta)
    # Not below 5 km/h (FSAE EV.3.3.3).
    v = 1.0
    w = v / GEO.wheel_radius_m
    ch, _, _ = step(sys, car_state(vx=v, spin={"rl": w, "rr": w}), throttle=0.0, brake=400.0)
    assert ch["rl_motor_torque_Nm"] == 0.0


def test_drake_ports_and_initial_output(pt):
    sys = PowertrainSystem(car_layout(), pt, GEO)
    assert sys.rotor_inertia == pt.motor.rotor_inertia_kgm2
    assert sys.gear_ratio == pt.gearbox.ratio
    ctx = sys.CreateDefaultContext()
    sys.GetInputPort("plant_state").FixValue(ctx, car_state(vx=1.0, spin={"rl": 4.0, "rr": 4.0}))
    sys.GetInputPort("throttle").FixValue(ctx, [1.0])
    sys.GetInputPort("brake_pedal_N").FixValue(ctx, [0.0])
    sys.GetInputPort("steering_wheel_rad").FixValue(ctx, [0.0])
    sim = Simulator(sys, ctx)
    sim.Initialize()  # the initialization event fills the outputs
    tw = sys.GetOutputPort("wheel_torques").Eval(ctx)
    expected = pt.motor.peak_torque_Nm * pt.gearbox.ratio * pt.gearbox.efficiency
    assert tw == pytest.approx([expected, expected])
    chans = sys.GetOutputPort("channels").Eval(ctx)
    assert len(chans) == len(sys.channel_names())
    sim.AdvanceTo(0.01)
    assert sys.GetOutputPort("wheel_torques").Eval(ctx) == pytest.approx([expected, expected])
