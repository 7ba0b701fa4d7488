"""The battery system on a Drake rig: a known power profile in, state of charge and energy out.

A scripted source stands in for the powertrain's channels (motor speed and
torque, terminal power). The checks are balances that do not use the
system's own formulas: charge out over capacity against the state of charge,
and the cells' chemical energy (capacity x the area under the open-circuit
voltage curve between the two states of charge) against the terminal energy
plus the resistive heat.
"""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import LogVectorOutput, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from fst_drake.forces.battery import Battery, energy_summary
from fst_drake.forces.battery_system import BatterySystem
from fst_drake.vehicle.powertrain_def import PowertrainDef, validate
from fst_drake.vehicle.yaml_io import load_typed
from tests.forces.forces_rigs import MODELS

DT = 0.01
NAMES = ["rl_motor_speed_rpm", "rl_motor_torque_Nm", "battery_power_W"]
# (start time s, motor rpm, motor torque N m, terminal power W): drive, regenerate, drive hard, coast.
PROFILE = [
    (0.0, 5000.0, 100.0, 60e3),
    (40.0, 4000.0, -40.0, -15e3),
    (50.0, 5500.0, 115.0, 78e3),
    (110.0, 3000.0, 0.0, 0.0),
]
END_S = 120.0


@pytest.fixture(scope="module")
def battery_def():
    d = load_typed(MODELS / "powertrain.yaml", PowertrainDef)
    validate(d, "powertrain.yaml")
    b = d.accumulator.battery
    b.initial_soc = 0.9  # room to regenerate
    return b


@pytest.fixture(scope="module")
def rig(battery_def):
    builder = DiagramBuilder()
    times = [p[0] for p in PROFILE] + [END_S]
    values = np.array([p[1:] for p in PROFILE] + [PROFILE[-1][1:]]).T
    src = builder.AddSystem(TrajectorySource(PiecewisePolynomial.ZeroOrderHold(times, values)))
    bat = builder.AddSystem(BatterySystem(battery_def, NAMES, DT))
    builder.Connect(src.get_output_port(), bat.GetInputPort("powertrain_channels"))
    log_ch = LogVectorOutput(bat.GetOutputPort("channels"), builder, publish_period=DT)
    log_in = LogVectorOutput(src.get_output_port(), builder, publish_period=DT)
    log_lim = LogVectorOutput(bat.GetOutputPort("limits_W"), builder, publish_period=DT)
    diagram = builder.Build()
    sim = Simulator(diagram)
    sim.AdvanceTo(END_S)
    ctx = sim.get_context()
    ch = {n: v for n, v in zip(bat.channel_names(), log_ch.FindLog(ctx).data())}
    ch["battery_power_W"] = log_in.FindLog(ctx).data()[2]
    ch["time_s"] = log_ch.FindLog(ctx).sample_times()
    ch["limits"] = log_lim.FindLog(ctx).data()
    final_soc = float(bat.GetMyContextFromRoot(ctx).get_discrete_state(0).GetAtIndex(0))
    return ch, final_soc


def test_soc_drop_is_charge_out_over_capacity(rig, battery_def):
    ch, final_soc = rig
    q_C = battery_def.cell_capacity_Ah * battery_def.cells_in_parallel * 3600.0  # 13 A h
    # Every logged sample holds its current for one step (the source is piecewise constant).
    charge_out = float(np.sum(ch["battery_current_A"][:-1]) * DT)
    assert battery_def.initial_soc - final_soc == pytest.approx(charge_out / q_C, rel=1e-9)
    assert ch["battery_soc"][0] == pytest.approx(0.9)
    # The regeneration phase raised the state of charge.
    t = ch["time_s"]
    soc = ch["battery_soc"]
    assert np.interp(49.9, t, soc) > np.interp(40.1, t, soc)


def test_chemical_energy_is_terminal_energy_plus_heat(rig, battery_def):
    ch, final_soc = rig
    q_C = battery_def.cell_capacity_Ah * battery_def.cells_in_parallel * 3600.0
    table = np.array(battery_def.cell_ocv_V)
    s = np.linspace(final_soc, battery_def.initial_soc, 2001)
    ocv = np.interp(s, table[:, 0], table[:, 1]) * battery_def.cells_in_series
    chemical_J = q_C * float(np.trapezoid(ocv, s))
    terminal_J = float(np.sum(ch["battery_power_W"][:-1]) * DT)
    heat_J = float(np.sum(ch["battery_loss_W"][:-1]) * DT)
    assert chemical_J == pytest.approx(terminal_J + heat_J, rel=5e-5)
    # The heat is what I^2 R says, with the pack's resistance from its cells.
    r = 140 * 0.018 / 5 + 0.03
    assert ch["battery_loss_W"] == pytest.approx(ch["battery_current_A"] ** 2 * r, rel=1e-9)


def test_energy_used_is_the_integral_of_battery_power(rig):
    ch, _ = rig
    res = energy_summary(ch)
    # The profile by hand: 60 kW x 40 s + 78 kW x 60 s out, 15 kW x 10 s back.
    assert res["energy_used_kWh"] == pytest.approx((60e3 * 40 + 78e3 * 60) / 3.6e6, rel=1e-3)
    assert res["energy_regen_kWh"] == pytest.approx(15e3 * 10 / 3.6e6, rel=5e-3)
    assert res["max_battery_power_kW"] == pytest.approx(78.0)


def test_terminal_values_and_losses_are_consistent(rig, battery_def):
    ch, _ = rig
    p = ch["battery_power_W"]
    assert ch["battery_voltage_V"] * ch["battery_current_A"] == pytest.approx(p, rel=1e-9, abs=1e-6)
    # Motor and inverter loss: terminal minus shaft power (5000 rpm x 100 N m = 52.4 kW at 60 kW drawn).
    first = ch["time_s"] < 39.0
    assert ch["motor_inverter_loss_W"][first] == pytest.approx(60e3 - 5000 * np.pi / 30 * 100, rel=1e-9)
    # Sag: the voltage falls under load and rises when charging, against the open-circuit voltage.
    b = Battery(battery_def)
    ocv = np.array([b.ocv(s) for s in ch["battery_soc"]])
    assert np.all(ch["battery_voltage_V"][p > 0] < ocv[p > 0])
    assert np.all(ch["battery_voltage_V"][p < 0] > ocv[p < 0])
    # The limits shrink as the pack empties (lower OCV, same current limit).
    dis = ch["limits"][0]
    assert dis[-1] < dis[0]
