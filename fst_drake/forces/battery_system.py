"""The accumulator as a Drake system: state of charge, terminal voltage and current, power limits.

:class:`BatterySystem` reads the powertrain's ``channels`` output (its
``battery_power_W``, the power at the accumulator's terminals, and the motors'
torques and speeds) and keeps the state of charge as discrete state, updated
from the battery current every control period (the powertrain's). Back to the
powertrain it gives the power the pack can give and take at its present state
of charge (``limits_W``), so the cells' current and voltage limits and the
state-of-charge limit on regeneration act on the torques.

Timing: Drake runs every periodic update of one instant on the same old
state, so the update at ``t_k`` reads the torque command the plant applies
over ``[t_k, t_k+1]`` (the powertrain's state from the update before) and
integrates its current over that step: every plant step's charge is counted
once. The equations are in :mod:`fst_drake.forces.battery`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from fst_drake.forces.battery import Battery
from fst_drake.vehicle.battery_def import BatteryDef
from fst_drake.vehicle.powertrain_def import RPM_TO_RADPS

if TYPE_CHECKING:
    from fst_drake.forces.powertrain import PowertrainSystem

# The ``channels`` output: terminal voltage and current (+ discharging), state
# of charge (0..1), heat in the cells (I^2 R), the motors' and inverters'
# loss (electrical minus shaft power, >= 0 both ways), and the power limits
# the pack sets at this state of charge.
CHANNELS = (
    "battery_voltage_V",
    "battery_current_A",
    "battery_soc",
    "battery_loss_W",
    "motor_inverter_loss_W",
    "battery_discharge_limit_W",
    "battery_charge_limit_W",
)
POWER_CHANNEL = "battery_power_W"


class BatterySystem(LeafSystem):
    """The accumulator's cells behind the powertrain.

    Input ports:
      - ``powertrain_channels``: the powertrain's ``channels`` output.
    Output ports:
      - ``limits_W``: [discharge, charge] power limits at the terminals, W (from
        the state of charge alone: no feedthrough, so no algebraic loop).
      - ``channels``: see :meth:`channel_names`.
    Discrete state: the state of charge; the power limits at it.
    """

    def __init__(self, battery: BatteryDef, powertrain_channel_names: list[str], control_period_s: float):
        super().__init__()
        self._battery = Battery(battery)
        self._dt = float(control_period_s)
        names = list(powertrain_channel_names)
        if POWER_CHANNEL not in names:
            raise ValueError(f"the powertrain's channels have no {POWER_CHANNEL!r}")
        self._i_power = names.index(POWER_CHANNEL)
        # Every motor's shaft torque and speed, whatever the number of motors.
        self._motors = [
            (names.index(n), names.index(n.replace("_motor_torque_Nm", "_motor_speed_rpm")))
            for n in names
            if n.endswith("_motor_torque_Nm") and n.replace("_motor_torque_Nm", "_motor_speed_rpm") in names
        ]
        self._in = self.DeclareVectorInputPort("powertrain_channels", len(names))
        # Two state groups: the state of charge, and the limits at it. The
        # limits are kept in the state (set with the charge) so the powertrain
        # reads them straight from the context every step, with no Python call.
        soc0 = self._battery.initial_soc
        self._soc_group = self.DeclareDiscreteState(np.array([soc0]))
        self._lim_group = self.DeclareDiscreteState(np.array(self._battery.power_limits(soc0)))
        self.DeclareStateOutputPort("limits_W", self._lim_group)
        self.DeclareVectorOutputPort("channels", len(CHANNELS), self._calc_channels)
        self.DeclarePeriodicDiscreteUpdateEvent(self._dt, 0.0, self._update)

    @property
    def battery(self) -> Battery:
        return self._battery

    @staticmethod
    def channel_names() -> list[str]:
        """Names of the ``channels`` output entries."""
        return list(CHANNELS)

    def step(self, soc: float, powertrain_channels) -> tuple[float, tuple[float, float]]:
        """The state of charge after one control period drawing the powertrain's ``battery_power_W``
        (from ``powertrain_channels``), and the power limits at it (no Drake: the whole-car force
        system runs it too)."""
        b = self._battery
        p = float(powertrain_channels[self._i_power])
        soc_new = b.soc_after(soc, b.operating_point(soc, p).current_A, self._dt)
        return soc_new, b.power_limits(soc_new)

    def channels(self, soc: float, powertrain_channels, limits) -> list[float]:
        """The ``channels`` entries at state of charge ``soc`` with the powertrain's channels and the limits."""
        ch = powertrain_channels
        p = float(ch[self._i_power])
        op = self._battery.operating_point(soc, p)
        shaft = sum(float(ch[it]) * float(ch[iw]) * RPM_TO_RADPS for it, iw in self._motors)
        dis, chg = limits
        return [op.voltage_V, op.current_A, soc, op.loss_W, p - shaft, dis, chg]

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        soc = context.get_discrete_state(self._soc_group).GetAtIndex(0)
        soc_new, limits = self.step(soc, self._in.Eval(context))
        discrete_state.get_mutable_vector(self._soc_group).SetAtIndex(0, soc_new)
        discrete_state.get_mutable_vector(self._lim_group).SetFromVector(limits)

    def _calc_channels(self, context: Context, output: BasicVector) -> None:
        soc = context.get_discrete_state(self._soc_group).GetAtIndex(0)
        limits = context.get_discrete_state(self._lim_group).value()
        output.SetFromVector(self.channels(soc, self._in.Eval(context), limits))


def make_battery_system(powertrain: PowertrainSystem, car) -> BatterySystem | None:
    """The car's battery (``accumulator.battery`` in its powertrain file), or None if it has none.

    It runs at the powertrain's control period, the car's plant step.
    """
    pt = car.vehicle.powertrain
    if pt is None or pt.accumulator.battery is None:
        return None
    system = BatterySystem(pt.accumulator.battery, powertrain.channel_names(), car.time_step)
    system.set_name("battery")
    return system
