"""The motor-and-inverter efficiency map: its interpolation, its power cap, and the constant as its special case."""

from __future__ import annotations

import dataclasses as dc

import numpy as np
import pytest

from fst_drake.forces.motor_efficiency import EfficiencyMap, apply_power_cap_mapped
from fst_drake.forces.powertrain import PowertrainSystem, apply_power_cap, electrical_power
from fst_drake.vehicle.motor_map_def import EfficiencyMapDef
from fst_drake.vehicle.powertrain_def import PowertrainDef
from tests.forces.forces_rigs import GEO, RPM, car_layout, car_state, powertrain_def


@pytest.fixture(scope="module")
def pt() -> PowertrainDef:
    return powertrain_def()


def constant_map(eta: float) -> EfficiencyMapDef:
    return EfficiencyMapDef(
        torque_Nm=[0.0, 60.0, 120.0], speed_rpm=[0.0, 3000.0, 7000.0], efficiency=[[eta] * 3 for _ in range(3)]
    )


# A map of the usual shape: poor at low torque and low speed, best in the middle.
SHAPED = EfficiencyMapDef(
    torque_Nm=[0.0, 40.0, 120.0],
    speed_rpm=[0.0, 2000.0, 7000.0],
    efficiency=[[0.60, 0.80, 0.85], [0.75, 0.94, 0.95], [0.70, 0.90, 0.92]],
)


def test_bilinear_interpolation_by_hand():
    m = EfficiencyMap(SHAPED)
    assert m(40.0, 2000 * RPM) == pytest.approx(0.94)  # a grid point
    # Half-way in both directions of the upper-right cell: the mean of its four corners.
    assert m(80.0, 4500 * RPM) == pytest.approx((0.94 + 0.95 + 0.90 + 0.92) / 4.0)
    # Along an edge, linear: a quarter of the way from 2000 to 7000 rpm at 120 N m.
    assert m(120.0, 3250 * RPM) == pytest.approx(0.90 + 0.25 * (0.92 - 0.90))
    # Held at the grid's edges; the same for either sign of torque and speed (generating).
    assert m(500.0, 9000 * RPM) == pytest.approx(0.92)
    assert m(-80.0, -4500 * RPM) == pytest.approx(m(80.0, 4500 * RPM))


def test_constant_map_is_the_constant_efficiency_in_the_power_cap():
    eta = 0.92
    m = EfficiencyMap(constant_map(eta))
    rng = np.random.default_rng(3)
    for _ in range(300):
        t_l, t_r = rng.uniform(-115, 115, 2)
        w_l, w_r = rng.uniform(0, 680, 2)
        lim, rlim = rng.uniform(10e3, 90e3), rng.uniform(0.0, 25e3)
        a = apply_power_cap(t_l, t_r, w_l, w_r, eta, lim, rlim)
        b = apply_power_cap(t_l, t_r, w_l, w_r, m, lim, rlim)
        assert b == pytest.approx(a, rel=1e-7, abs=1e-6)


def test_constant_map_gives_the_powertrain_of_the_constant_efficiency(pt):
    mapped = dc.replace(pt, motor=dc.replace(pt.motor, efficiency_map=constant_map(pt.motor.efficiency)))
    regen_on = dc.replace(pt, regen=dc.replace(pt.regen, enabled=True))
    regen_mapped = dc.replace(mapped, regen=dc.replace(mapped.regen, enabled=True))
    for const, mp in ((pt, mapped), (regen_on, regen_mapped)):
        a_sys = PowertrainSystem(car_layout(), const, GEO)
        b_sys = PowertrainSystem(car_layout(), mp, GEO)
        n = pt.gearbox.ratio
        for rpm in np.linspace(0.0, 6400.0, 33):
            w = rpm * RPM / n
            x = car_state(vx=w * GEO.wheel_radius_m, spin={"rl": w, "rr": w})
            for thr, brake in ((1.0, 0.0), (0.5, 0.0), (0.0, 600.0)):
                a, _, _ = a_sys.compute(x, thr, brake, 0.0, 0.0, (0.0, 0.0), 0.0)
                b, _, _ = b_sys.compute(x, thr, brake, 0.0, 0.0, (0.0, 0.0), 0.0)
                assert b == pytest.approx(a, rel=1e-7, abs=1e-6)


def test_mapped_power_cap_meets_the_limit_from_below():
    m = EfficiencyMap(SHAPED)
    w = 5500 * RPM
    t_l, t_r, p, scale = apply_power_cap_mapped(115.0, 100.0, w, w, m, 80e3, 20e3)
    # The power recomputed independently from the map at the capped torques.
    p_check = t_l * w / m(t_l, w) + t_r * w / m(t_r, w)
    assert p == pytest.approx(p_check, rel=1e-12)
    assert 80e3 * (1 - 1e-8) <= p <= 80e3
    assert 0.0 < scale < 1.0
    assert t_l / t_r == pytest.approx(115.0 / 100.0, rel=1e-12)  # one common scale keeps the split


def test_mapped_regen_is_limited_as_set():
    m = EfficiencyMap(SHAPED)
    w = 4000 * RPM
    t_l, t_r, p, _ = apply_power_cap_mapped(-60.0, -60.0, w, w, m, 80e3, 12e3)
    assert p == pytest.approx(-12e3, rel=1e-8) and p >= -12e3
    # Generating: the battery gets the shaft power times the efficiency.
    assert p == pytest.approx(2 * t_l * w * m(t_l, w), rel=1e-12)
    # Under the limit nothing is cut.
    t_l2, _, p2, _ = apply_power_cap_mapped(-10.0, -10.0, w, w, m, 80e3, 12e3)
    assert t_l2 == -10.0 and p2 == pytest.approx(2 * electrical_power(-10.0, w, m))


def test_regen_and_drive_limited_by_the_battery_limits(pt):
    """The battery's (discharge, charge) limits cut the accumulator's own limits."""
    sys = PowertrainSystem(car_layout(), dc.replace(pt, regen=dc.replace(pt.regen, enabled=True)), GEO)
    w = 4500 * RPM / pt.gearbox.ratio
    x = car_state(vx=w * GEO.wheel_radius_m, spin={"rl": w, "rr": w})
    i_p = 2 + sys.channel_names().index("battery_power_W")
    full, _, _ = sys.compute(x, 0.0, 800.0, 0.0, 0.0, (0.0, 0.0), 0.0)
    assert full[i_p] == pytest.approx(-pt.accumulator.regen_power_limit_W)  # 2 x 60 N m x 471 rad/s > 20 kW
    cut, _, _ = sys.compute(x, 0.0, 800.0, 0.0, 0.0, (0.0, 0.0), 0.0, power_limits_W=(80e3, 5e3))
    assert cut[i_p] == pytest.approx(-5e3)
    none, _, _ = sys.compute(x, 0.0, 800.0, 0.0, 0.0, (0.0, 0.0), 0.0, power_limits_W=(80e3, 0.0))
    assert none[i_p] == 0.0 and none[0] == 0.0 and none[1] == 0.0
    drive, _, _ = sys.compute(x, 1.0, 0.0, 0.0, 0.0, (0.0, 0.0), 0.0, power_limits_W=(50e3, 0.0))
    assert drive[i_p] == pytest.approx(50e3)
