"""The accumulator's equations against hand calculations, and the energy figures of constructed runs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.forces.battery import (
    Battery,
    charge_power_limit,
    current_for_power,
    discharge_power_limit,
    energy_summary,
    max_power_W,
    resistive_loss_W,
    terminal_voltage,
)
from fst_drake.vehicle.battery_def import BatteryDef


def flat_pack(ocv_cell=3.7, series=100, parallel=2, r_cell=0.01, ah=5.0, **kw) -> BatteryDef:
    """100s2p cells of a flat 3.7 V curve, 0.01 ohm each: E = 370 V, R = 0.5 ohm, Q = 10 A h."""
    return BatteryDef(
        cells_in_series=series,
        cells_in_parallel=parallel,
        cell_capacity_Ah=ah,
        cell_resistance_ohm=r_cell,
        cell_ocv_V=[[0.0, ocv_cell], [1.0, ocv_cell]],
        **kw,
    )


def test_operating_point_by_hand_discharging():
    # E = 400 V, R = 0.5 ohm, P = 50 kW: 0.5 I^2 - 400 I + 50000 = 0, the smaller root
    # I = (400 - sqrt(400^2 - 4 0.5 50000)) / (2 0.5) = 400 - sqrt(60000) = 155.0510 A.
    i = current_for_power(50e3, 400.0, 0.5)
    assert i == pytest.approx(400.0 - math.sqrt(60000.0), rel=1e-12)
    assert i == pytest.approx(155.0510257, abs=1e-6)
    v = terminal_voltage(400.0, i, 0.5)
    assert v == pytest.approx(322.4744871, abs=1e-6)  # 400 - 0.5 x 155.051
    assert v * i == pytest.approx(50e3, rel=1e-12)
    assert resistive_loss_W(i, 0.5) == pytest.approx(0.5 * 155.0510257**2, rel=1e-9)  # 12 020 W


def test_operating_point_by_hand_charging():
    # P = -20 kW into E = 400 V behind 0.5 ohm: I = 400 - sqrt(400^2 + 40000) = -47.2136 A.
    i = current_for_power(-20e3, 400.0, 0.5)
    assert i == pytest.approx(400.0 - math.sqrt(200000.0), rel=1e-12)
    assert terminal_voltage(400.0, i, 0.5) == pytest.approx(423.6067977, abs=1e-6)


def test_no_resistance_and_too_much_power():
    assert current_for_power(40e3, 400.0, 0.0) == pytest.approx(100.0)
    # The most a 400 V source behind 0.5 ohm can give: 400^2 / 2 = 80 kW, at 400 A and 200 V.
    assert max_power_W(400.0, 0.5) == pytest.approx(80e3)
    assert current_for_power(80e3, 400.0, 0.5) == pytest.approx(400.0)
    with pytest.raises(ValueError):
        current_for_power(80.1e3, 400.0, 0.5)


def test_power_limits_by_hand():
    # Current limit binds: 150 A (the 250 V floor would allow 300 A): 150 x (400 - 75) = 48 750 W.
    assert discharge_power_limit(400.0, 0.5, 150.0, 250.0) == pytest.approx(48750.0)
    # Voltage floor binds: (400 - 350) / 0.5 = 100 A at 350 V = 35 kW.
    assert discharge_power_limit(400.0, 0.5, 150.0, 350.0) == pytest.approx(35000.0)
    # Neither binds before the maximum-power point: 400 A at 200 V.
    assert discharge_power_limit(400.0, 0.5, 1e6, 10.0) == pytest.approx(80e3)
    assert discharge_power_limit(300.0, 0.5, 150.0, 320.0) == 0.0
    # Charging: 40 A reach 420 V exactly ((420 - 400) / 0.5 = 40): 40 x 420 = 16.8 kW; a 410 V
    # ceiling allows 20 A, 20 x 410 = 8.2 kW; at the ceiling nothing.
    assert charge_power_limit(400.0, 0.5, 40.0, 420.0) == pytest.approx(16800.0)
    assert charge_power_limit(400.0, 0.5, 40.0, 410.0) == pytest.approx(8200.0)
    assert charge_power_limit(400.0, 0.5, 40.0, 400.0) == 0.0


def test_pack_from_its_cells():
    b = Battery(flat_pack(interconnect_resistance_ohm=0.1))
    assert b.resistance_ohm == pytest.approx(100 * 0.01 / 2 + 0.1)  # series add, parallel divide
    assert b.capacity_C == pytest.approx(2 * 5.0 * 3600.0)
    assert b.ocv(0.3) == pytest.approx(370.0)
    assert b.nominal_energy_kWh() == pytest.approx(10.0 * 370.0 / 1000.0)  # 10 A h x 370 V
    op = b.operating_point(0.5, 50e3)
    i = (370.0 - math.sqrt(370.0**2 - 4 * 0.6 * 50e3)) / (2 * 0.6)
    assert op.current_A == pytest.approx(i, rel=1e-12)
    assert op.voltage_V == pytest.approx(370.0 - 0.6 * i, rel=1e-12)
    # 100 A for 36 s out of 10 A h = 36 000 C: the state of charge falls by 0.1.
    assert b.soc_after(0.8, 100.0, 36.0) == pytest.approx(0.7)


def test_pack_limits_follow_the_cells_and_the_state_of_charge():
    d = flat_pack(
        cell_max_discharge_current_A=50.0,
        cell_max_charge_current_A=10.0,
        cell_min_voltage_V=3.0,
        cell_max_voltage_V=3.8,
        regen_max_soc=0.95,
    )
    b = Battery(d)
    dis, chg = b.power_limits(0.5)
    # 2 x 50 A = 100 A at 370 - 0.5 x 100 = 320 V; charging 2 x 10 = 20 A (the 380 V ceiling allows
    # (380 - 370) / 0.5 = 20 A too) at 370 + 10 = 380 V.
    assert dis == pytest.approx(100.0 * 320.0)
    assert chg == pytest.approx(20.0 * 380.0)
    assert b.power_limits(0.95)[1] == 0.0  # the BMS allows no regeneration this full
    assert b.power_limits(0.0)[0] == 0.0  # nor any discharge when empty


def test_open_circuit_voltage_is_the_table_scaled_by_the_series_count():
    d = BatteryDef(
        cells_in_series=10,
        cells_in_parallel=1,
        cell_capacity_Ah=1.0,
        cell_resistance_ohm=0.01,
        cell_ocv_V=[[0.0, 3.0], [0.5, 3.6], [1.0, 4.2]],
    )
    b = Battery(d)
    assert b.ocv(0.25) == pytest.approx(33.0)
    assert b.ocv(0.75) == pytest.approx(39.0)
    assert b.ocv(1.2) == pytest.approx(42.0)  # held at the ends


def test_energy_summary_of_a_sine_of_power():
    # P = A sin(2 pi t / T) over one period: out A T / pi, back the same.
    a, period = 60e3, 4.0
    t = np.linspace(0.0, period, 40001)
    p = a * np.sin(2 * np.pi * t / period)
    soc = 0.9 - 0.1 * t / period
    res = energy_summary(
        {"time_s": t, "battery_power_W": p, "battery_soc": soc, "battery_voltage_V": 500.0 - 0.001 * p}
    )
    assert res["energy_used_kWh"] == pytest.approx(a * period / np.pi / 3.6e6, rel=1e-6)
    assert res["energy_regen_kWh"] == pytest.approx(a * period / np.pi / 3.6e6, rel=1e-6)
    assert res["max_battery_power_kW"] == pytest.approx(60.0, rel=1e-6)
    assert res["final_soc"] == pytest.approx(0.8)
    assert res["initial_soc"] == pytest.approx(0.9)
    assert res["min_battery_voltage_V"] == pytest.approx(440.0, rel=1e-6)


def test_energy_summary_without_a_battery_or_a_powertrain():
    t = np.linspace(0.0, 1.0, 11)
    res = energy_summary({"time_s": t, "battery_power_W": np.full(11, 1000.0)})
    assert res["energy_used_kWh"] == pytest.approx(1000.0 / 3.6e6)
    assert res["energy_regen_kWh"] == 0.0 and res["final_soc"] is None
    assert all(v is None for v in energy_summary({"time_s": t}).values())
