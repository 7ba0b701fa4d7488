"""Energy on the whole car: the acceleration run at full power and a braking run with regeneration.

The balances are independent of the battery code: the state of charge
against the charge out over the capacity, the cells' chemical energy (the
area under the open-circuit voltage table) against the terminal energy plus
the heat, the FS 80 kW limit at the terminals, and the kinetic energy the car
gains against the energy the motors and gearboxes pass on.
"""

from __future__ import annotations

import numpy as np
import pytest

from fst_drake.events.lap import BATTERY_CHECK_S, BATTERY_EMPTY_W
from fst_drake.events.registry import get_event
from fst_drake.events.runner import simulate
from fst_drake.events.scenario import load_scenario
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import SCENARIOS

pytestmark = pytest.mark.slow


def _run(event: str, scenario_overrides=(), vehicle_overrides=()):
    sc = load_scenario(SCENARIOS / f"{event}.yaml", list(scenario_overrides))
    vehicle = load_vehicle(overrides=list(vehicle_overrides))
    run = simulate(sc, vehicle)
    run.results = get_event(event).results(run)
    return run, vehicle


@pytest.fixture(scope="module")
def acceleration():
    try:  # where the event tests share one run of each scenario per session, use it
        from tests.events.conftest import event_run
    except ImportError:
        return _run("acceleration")
    return event_run("acceleration"), load_vehicle()


@pytest.fixture(scope="module")
def braking_regen():
    # Regeneration on, the pack at 60 %: room to take charge back.
    return _run(
        "braking",
        ["braking.hold_s=0.5"],
        ["vehicle.powertrain.regen.enabled=true", "vehicle.powertrain.accumulator.battery.initial_soc=0.6"],
    )


def _pack(vehicle):
    b = vehicle.powertrain.accumulator.battery
    q_C = b.cell_capacity_Ah * b.cells_in_parallel * 3600.0
    r = b.cell_resistance_ohm * b.cells_in_series / b.cells_in_parallel + b.interconnect_resistance_ohm
    table = np.array(b.cell_ocv_V)
    return b, q_C, r, lambda soc: np.interp(soc, table[:, 0], table[:, 1]) * b.cells_in_series


def _chemical_J(vehicle, soc_from, soc_to):
    _, q_C, _, ocv = _pack(vehicle)
    s = np.linspace(soc_to, soc_from, 2001)
    return q_C * float(np.trapezoid(ocv(s), s))


def test_terminal_power_never_exceeds_the_fs_limit(acceleration):
    run, vehicle = acceleration
    p = run.channels["battery_power_W"]
    limit = vehicle.powertrain.accumulator.power_limit_W
    assert limit == 80e3
    assert np.max(p) <= limit * (1 + 1e-9)
    # Full throttle: the limit is reached, so the bound is tight.
    assert np.max(p) >= limit * (1 - 1e-6)
    assert run.results["max_battery_power_kW"] == pytest.approx(80.0, rel=1e-6)


def test_acceleration_soc_drop_is_charge_out_over_capacity(acceleration):
    run, vehicle = acceleration
    ch = run.channels
    _, q_C, _, _ = _pack(vehicle)
    charge_out = float(np.trapezoid(ch["battery_current_A"], ch["time_s"]))
    drop = run.results["initial_soc"] - run.results["final_soc"]
    assert run.results["initial_soc"] == pytest.approx(1.0)
    # The channels are sampled at 200 Hz over 2 ms plant steps: within 0.5 %.
    assert drop == pytest.approx(charge_out / q_C, rel=5e-3)


def test_acceleration_energy_used_is_the_integral_of_battery_power(acceleration):
    run, vehicle = acceleration
    ch = run.channels
    e_used_J = run.results["energy_used_kWh"] * 3.6e6
    # By the rectangle rule on the samples instead of the summary's trapezoid.
    dt = np.diff(ch["time_s"])
    assert e_used_J == pytest.approx(float(np.sum(np.maximum(ch["battery_power_W"][:-1], 0.0) * dt)), rel=5e-3)
    assert run.results["energy_regen_kWh"] == 0.0
    # The cells' chemical energy is the terminal energy plus the heat.
    heat_J = float(np.trapezoid(ch["battery_loss_W"], ch["time_s"]))
    chem = _chemical_J(vehicle, run.results["initial_soc"], run.results["final_soc"])
    assert chem == pytest.approx(e_used_J + heat_J, rel=5e-3)


def test_acceleration_battery_sags_by_its_resistance(acceleration):
    run, vehicle = acceleration
    ch = run.channels
    b, _, r, ocv = _pack(vehicle)
    v, i, p = ch["battery_voltage_V"], ch["battery_current_A"], ch["battery_power_W"]
    assert v * i == pytest.approx(p, rel=1e-9, abs=1e-6)
    loaded = i > 10.0
    assert (ocv(ch["battery_soc"][loaded]) - v[loaded]) / i[loaded] == pytest.approx(r, rel=1e-9)
    # Within the cells' limits throughout.
    assert np.max(i) <= b.cell_max_discharge_current_A * b.cells_in_parallel
    assert np.min(v) >= b.cell_min_voltage_V * b.cells_in_series


def test_acceleration_kinetic_energy_within_the_energy_at_the_wheels(acceleration):
    run, vehicle = acceleration
    ch = run.channels
    pt = vehicle.powertrain
    t = ch["time_s"]
    wheel_J = float(
        np.trapezoid(sum(ch[f"{c}_drive_torque_Nm"] * ch[f"{c}_wheel_speed_radps"] for c in ("rl", "rr")), t)
    )
    e_used_J = run.results["energy_used_kWh"] * 3.6e6
    # Motoring throughout at constant efficiencies: the wheels get eta_motor x eta_gear of it.
    assert wheel_J == pytest.approx(pt.motor.efficiency * pt.gearbox.efficiency * e_used_J, rel=1e-2)
    ke_J = 0.5 * vehicle.total_mass * float(ch["speed_mps"][-1]) ** 2
    drag_J = float(np.trapezoid(ch["aero_drag_N"] * ch["speed_mps"], t))
    # The car cannot gain more than the wheels give; the rest is the wheels' and rotors' spin
    # energy (~4 %) and tire slip (the launch control's 12 % target at most), so at least 80 %.
    assert ke_J + drag_J <= wheel_J
    assert ke_J + drag_J >= 0.8 * wheel_J


def test_regeneration_is_limited_and_charges_the_pack(braking_regen):
    run, vehicle = braking_regen
    ch = run.channels
    r = run.results
    p = ch["battery_power_W"]
    regen_limit = vehicle.powertrain.accumulator.regen_power_limit_W
    assert run.status == "ok"
    assert np.min(p) >= -regen_limit * (1 + 1e-9)
    # 2 x 60 N m at ~430 rad/s is ~50 kW of shaft power: the 20 kW limit binds.
    assert np.min(p) <= -regen_limit * (1 - 1e-6)
    assert r["energy_regen_kWh"] > 0.0
    # Charge in raises the state of charge by charge over capacity.
    _, q_C, _, _ = _pack(vehicle)
    net_charge = float(np.trapezoid(ch["battery_current_A"], ch["time_s"]))
    assert r["final_soc"] - r["initial_soc"] == pytest.approx(-net_charge / q_C, rel=2e-2, abs=1e-7)
    # Charging lifts the terminal voltage above the open-circuit voltage.
    charging = (ch["time_s"] > 0.5 + 0.15) & (p < -1e3)
    assert np.any(charging)
    assert np.all(ch["battery_voltage_V"][charging] > _pack(vehicle)[3](ch["battery_soc"][charging]))
    assert r["stopping_distance_m"] is not None


def test_an_empty_battery_ends_an_endurance_and_says_where():
    """A pack charged to 0.4 % (about 27 Wh: a few seconds at 80 kW) ends the endurance with
    ``battery_empty``, long before its laps; up to then the energy balance holds: the chemical
    energy it gave (the OCV table's area between the two states of charge) is what reached the
    terminals plus the cells' heat, and the pack ends empty (to within two plant steps' charge)."""
    soc0 = 0.004
    over = [f"vehicle.powertrain.accumulator.battery.initial_soc={soc0}"]
    run, vehicle = _run("endurance", ["endurance.laps=1", "output.sample_rate_hz=50"], over)
    assert run.status == "battery_empty", (run.status, run.reason)
    assert "the battery is empty" in run.reason
    ch = run.channels
    t, soc, dis = ch["time_s"], ch["battery_soc"], ch["battery_discharge_limit_W"]
    # Stopped within one check period of the pack going flat, not before.
    flat = np.nonzero((soc <= 0.0) | (dis < BATTERY_EMPTY_W))[0]
    assert len(flat) and t[-1] - t[flat[0]] <= BATTERY_CHECK_S + 0.05
    assert np.all(dis[t < t[flat[0]] - 0.05] >= BATTERY_EMPTY_W)
    terminal_J = np.trapezoid(ch["battery_power_W"], t)
    heat_J = np.trapezoid(ch["battery_loss_W"], t)
    chem_J = _chemical_J(vehicle, soc0, float(soc[-1]))
    assert terminal_J + heat_J == pytest.approx(chem_J, rel=0.03)
    # Not more than was in it, but for the last steps' charge: the step that starts above empty
    # draws its current for the whole step, and the power limits the pack sets act from the next
    # update on (held in the state), so at most two plant steps at the pack's current limit.
    b, q_C, _, _ = _pack(vehicle)
    two_steps = 2 * b.cell_max_discharge_current_A * b.cells_in_parallel * run.scenario.time_step / q_C
    assert -two_steps <= soc[-1] <= 1e-3
