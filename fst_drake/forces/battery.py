"""The accumulator's equations as plain functions, and the energy figures of a run.

The pack is an open-circuit voltage ``E(soc)`` behind an internal resistance
``R`` (Thevenin model without the RC branches: the seconds-long relaxation of
a cell's voltage is left out). With the current ``I`` positive when
discharging, the terminals see

    V = E - I R,        P = V I = E I - R I^2,

so the current that delivers a terminal power ``P`` is the smaller root of
``R I^2 - E I + P = 0``,

    I = (E - sqrt(E^2 - 4 R P)) / (2 R) = 2 P / (E + sqrt(E^2 - 4 R P)),

(the second form has no 0/0 at R = 0 and holds for charging, P < 0, too). No
terminal power above ``E^2 / (4 R)`` exists (at I = E / 2R). The cells lose
``R I^2`` as heat; the state of charge falls by the charge taken out over the
capacity, ``d soc / dt = -I / Q`` (coulombic efficiency 1).

Sign convention everywhere: power and current positive out of the
accumulator (discharging), negative into it (regeneration).
"""

from __future__ import annotations

import math
from bisect import bisect_right
from typing import NamedTuple

import numpy as np

from fst_drake.vehicle.battery_def import BatteryDef

J_PER_KWH = 3.6e6
C_PER_AH = 3600.0

# ---------------------------------------------------------------------------
# One operating point.


def current_for_power(power_W: float, ocv_V: float, resistance_ohm: float) -> float:
    """Current (A, + discharging) that gives ``power_W`` at the terminals of ``E = ocv_V`` behind ``R``.

    Raises ValueError for a discharge power above the most the source can give, ``E^2 / (4 R)``.
    """
    disc = ocv_V * ocv_V - 4.0 * resistance_ohm * power_W
    if disc < 0.0:
        raise ValueError(
            f"{power_W:.0f} W is more than the {max_power_W(ocv_V, resistance_ohm):.0f} W "
            f"a {ocv_V:.1f} V source behind {resistance_ohm:.4f} ohm can deliver"
        )
    return 2.0 * power_W / (ocv_V + math.sqrt(disc))


def max_power_W(ocv_V: float, resistance_ohm: float) -> float:
    """The most power the terminals can deliver, ``E^2 / (4 R)`` (at half the open-circuit voltage)."""
    return math.inf if resistance_ohm == 0.0 else ocv_V * ocv_V / (4.0 * resistance_ohm)


def terminal_voltage(ocv_V: float, current_A: float, resistance_ohm: float) -> float:
    """Terminal voltage under load: ``E - I R`` (above E when charging)."""
    return ocv_V - current_A * resistance_ohm


def resistive_loss_W(current_A: float, resistance_ohm: float) -> float:
    """Heat in the cells and interconnects, ``I^2 R`` (W, either direction)."""
    return current_A * current_A * resistance_ohm


def discharge_power_limit(ocv_V: float, resistance_ohm: float, max_current_A: float, min_voltage_V: float) -> float:
    """Most terminal power (W, >= 0) without exceeding the current limit or sagging below ``min_voltage_V``.

    Power rises with current up to the maximum-power point ``I = E / 2R``, so the
    limit is the power at the smallest of the three currents.
    """
    if ocv_V <= min_voltage_V:
        return 0.0
    i = max_current_A
    if resistance_ohm > 0.0:
        i = min(i, (ocv_V - min_voltage_V) / resistance_ohm, ocv_V / (2.0 * resistance_ohm))
    return max(0.0, i * (ocv_V - i * resistance_ohm))


def charge_power_limit(ocv_V: float, resistance_ohm: float, max_current_A: float, max_voltage_V: float) -> float:
    """Most power (W, >= 0) the terminals can take without exceeding the charge current or ``max_voltage_V``.

    Charging at ``I`` (A, > 0 into the pack) needs ``(E + I R) I`` at the terminals.
    """
    i = max_current_A
    if resistance_ohm > 0.0:
        i = min(i, max(0.0, (max_voltage_V - ocv_V) / resistance_ohm))
    elif ocv_V >= max_voltage_V:
        i = 0.0
    return max(0.0, i * (ocv_V + i * resistance_ohm))


# ---------------------------------------------------------------------------
# The pack from its description.


class OperatingPoint(NamedTuple):
    """The pack at one instant: terminal voltage, current, heat (a tuple: made every plant step)."""

    voltage_V: float
    current_A: float
    loss_W: float


class Battery:
    """The pack of a :class:`~fst_drake.vehicle.battery_def.BatteryDef`: its OCV curve, resistance and limits."""

    def __init__(self, d: BatteryDef):
        self.definition = d
        # Plain lists: evaluated every plant step, where a bisection beats np.interp on a scalar.
        self._soc = [float(s) for s, _ in d.cell_ocv_V]
        self._ocv = [float(v) * d.cells_in_series for _, v in d.cell_ocv_V]  # pack OCV, V
        self.resistance_ohm = d.resistance_ohm
        self.capacity_C = d.capacity_Ah * C_PER_AH
        self.max_discharge_current_A = d.cell_max_discharge_current_A * d.cells_in_parallel
        self.max_charge_current_A = d.cell_max_charge_current_A * d.cells_in_parallel
        self.min_voltage_V = d.cell_min_voltage_V * d.cells_in_series
        self.max_voltage_V = d.cell_max_voltage_V * d.cells_in_series

    @property
    def initial_soc(self) -> float:
        return self.definition.initial_soc

    def ocv(self, soc: float) -> float:
        """The pack's open-circuit voltage (V) at this state of charge (held at the table's ends)."""
        s, e = self._soc, self._ocv
        if soc <= s[0]:
            return e[0]
        if soc >= s[-1]:
            return e[-1]
        i = bisect_right(s, soc) - 1
        return e[i] + (e[i + 1] - e[i]) * (soc - s[i]) / (s[i + 1] - s[i])

    def nominal_energy_kWh(self) -> float:
        """Charge times the mean open-circuit voltage from empty to full: the pack's energy, kWh."""
        return self.capacity_C * float(np.trapezoid(self._ocv, self._soc)) / J_PER_KWH

    def operating_point(self, soc: float, power_W: float) -> OperatingPoint:
        """Voltage, current and heat for a terminal power (W, + discharging) at this state of charge.

        A power beyond the most the pack can give is held at the maximum-power
        point (the limits keep the powertrain below it).
        """
        e, r = self.ocv(soc), self.resistance_ohm
        try:
            i = current_for_power(power_W, e, r)
        except ValueError:
            i = e / (2.0 * r)
        return OperatingPoint(terminal_voltage(e, i, r), i, resistive_loss_W(i, r))

    def power_limits(self, soc: float) -> tuple[float, float]:
        """(discharge, charge) power limits at the terminals (W, both >= 0) at this state of charge.

        Discharge: the cells' current limit and minimum voltage, none when empty.
        Charge (regeneration): the cells' charge-current limit and maximum voltage,
        none at or above ``regen_max_soc``.
        """
        e, r = self.ocv(soc), self.resistance_ohm
        dis = 0.0 if soc <= 0.0 else discharge_power_limit(e, r, self.max_discharge_current_A, self.min_voltage_V)
        chg = (
            0.0
            if soc >= self.definition.regen_max_soc
            else charge_power_limit(e, r, self.max_charge_current_A, self.max_voltage_V)
        )
        return dis, chg

    def soc_after(self, soc: float, current_A: float, dt_s: float) -> float:
        """State of charge after ``dt_s`` at ``current_A``: ``soc - I dt / Q``."""
        return soc - current_A * dt_s / self.capacity_C


# ---------------------------------------------------------------------------
# A run's energy figures.


def energy_summary(channels: dict[str, np.ndarray]) -> dict:
    """Energy figures of a run from its channels (``time_s``, ``battery_power_W``, ``battery_soc``).

    - ``energy_used_kWh``: the integral of the positive battery power (out of the accumulator);
    - ``energy_regen_kWh``: the integral of the negative battery power, as a positive number;
    - ``max_battery_power_kW``: the largest power out of the accumulator;
    - ``final_soc``, ``initial_soc``, ``min_battery_voltage_V``: from the battery channels
      (None for a car without a battery model);
    all None when the run has no ``battery_power_W`` (no powertrain). The
    integrals are trapezoidal over the sampled channels.
    """
    out: dict = {
        "energy_used_kWh": None,
        "energy_regen_kWh": None,
        "max_battery_power_kW": None,
        "final_soc": None,
        "initial_soc": None,
        "min_battery_voltage_V": None,
    }
    if "battery_power_W" not in channels or len(channels["battery_power_W"]) == 0:
        return out
    t = np.asarray(channels["time_s"], float)
    p = np.asarray(channels["battery_power_W"], float)
    out["energy_used_kWh"] = float(np.trapezoid(np.maximum(p, 0.0), t)) / J_PER_KWH
    out["energy_regen_kWh"] = float(np.trapezoid(np.maximum(-p, 0.0), t)) / J_PER_KWH
    out["max_battery_power_kW"] = float(np.max(p)) / 1000.0
    if "battery_soc" in channels and len(channels["battery_soc"]):
        soc = np.asarray(channels["battery_soc"], float)
        out["final_soc"] = float(soc[-1])
        out["initial_soc"] = float(soc[0])
    if "battery_voltage_V" in channels and len(channels["battery_voltage_V"]):
        out["min_battery_voltage_V"] = float(np.min(channels["battery_voltage_V"]))
    return out
