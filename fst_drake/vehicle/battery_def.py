"""The accumulator's cells (``powertrain.yaml``: ``accumulator.battery``) and their checks.

A pack of identical cells, ``cells_in_series`` x ``cells_in_parallel``, each an
open-circuit voltage source (a table against state of charge) behind an
internal resistance; the pack adds the resistance of its interconnects
(busbars, fuses, contactors). The cell limits (current, voltage, state of
charge) become the pack's limits on discharge and on regeneration; the
equations are in :mod:`fst_drake.forces.battery`.

:func:`validate` rejects values that make no physical sense with an
:class:`~fst_drake.errors.InputError` naming the file and the key.
"""

# No ``from __future__ import annotations`` in this module: Drake's
# yaml_load_typed reads the dataclass field types and needs real types.

from dataclasses import dataclass

from fst_drake.errors import InputError
from fst_drake.vehicle.yaml_io import nonnegative, positive, table

# FS rules (EV 4.1.1 / FSAE EV.4.1.1 in the 2020s): no more than 600 V DC anywhere in the tractive system.
FS_MAX_VOLTAGE_V = 600.0


@dataclass
class BatteryDef:
    """The accumulator as cells in series and parallel with an internal resistance."""

    cells_in_series: int = positive(140, "", "cells (or parallel groups) in series")
    cells_in_parallel: int = positive(5, "", "cells in parallel in each group")
    cell_capacity_Ah: float = positive(2.6, "A h", "one cell's usable charge from full to empty")
    cell_resistance_ohm: float = positive(0.015, "ohm", "one cell's DC internal resistance")
    interconnect_resistance_ohm: float = nonnegative(0.0, "ohm", "busbars, fuses, contactors, in series", optional=True)
    # [state of charge 0..1, cell open-circuit voltage V], SOC increasing.
    cell_ocv_V: list[list[float]] = table("V", "state of charge -> cell open-circuit voltage")
    cell_min_voltage_V: float = positive(2.5, "V", "discharge stops at this cell terminal voltage")
    cell_max_voltage_V: float = positive(4.2, "V", "charging (regen) stops at this cell terminal voltage")
    cell_max_discharge_current_A: float = positive(35.0, "A", "one cell's discharge current limit")
    cell_max_charge_current_A: float = nonnegative(10.0, "A", "one cell's charge current limit (regen)")
    initial_soc: float = nonnegative(1.0, "", "state of charge at the start of the run, 0..1", optional=True)
    # The battery management system allows no regeneration above this state of charge.
    regen_max_soc: float = nonnegative(1.0, "", "no regeneration at or above this state of charge", optional=True)

    @property
    def capacity_Ah(self) -> float:
        """The pack's charge from full to empty, A h (parallel cells add)."""
        return self.cell_capacity_Ah * self.cells_in_parallel

    @property
    def resistance_ohm(self) -> float:
        """The pack's internal resistance: series cells add, parallel cells divide, plus the interconnects."""
        return (
            self.cell_resistance_ohm * self.cells_in_series / self.cells_in_parallel + self.interconnect_resistance_ohm
        )


def validate(b: BatteryDef, file: str, key: str = "accumulator.battery") -> None:
    """Raise InputError for battery values that make no physical sense together."""

    def fail(sub: str, message: str) -> None:
        raise InputError(file, f"{key}.{sub}", message)

    table_ = b.cell_ocv_V
    if len(table_) < 2:
        fail("cell_ocv_V", f"expected at least 2 [soc, V] pairs, got {len(table_)}")
    if table_[0][0] != 0.0 or table_[-1][0] != 1.0:
        fail(
            "cell_ocv_V",
            f"expected states of charge from 0 to 1 (first 0, last 1), got {table_[0][0]!r} to {table_[-1][0]!r}",
        )
    for i, (_, v) in enumerate(table_):
        if not v > 0.0:
            fail(f"cell_ocv_V[{i}]", f"expected a positive voltage, got {v!r}")
    if any(b2[1] < a[1] for a, b2 in zip(table_, table_[1:])):
        fail("cell_ocv_V", "expected an open-circuit voltage that never falls as the state of charge rises")
    v_lo, v_hi = table_[0][1], table_[-1][1]
    if not b.cell_min_voltage_V < v_lo:
        fail(
            "cell_min_voltage_V",
            f"expected below the empty cell's open-circuit voltage ({v_lo!r} V), got {b.cell_min_voltage_V!r}",
        )
    if not b.cell_max_voltage_V >= v_hi:
        fail(
            "cell_max_voltage_V",
            f"expected at least the full cell's open-circuit voltage ({v_hi!r} V), got {b.cell_max_voltage_V!r}",
        )
    pack_max = b.cell_max_voltage_V * b.cells_in_series
    if pack_max > FS_MAX_VOLTAGE_V:
        fail(
            "cells_in_series",
            f"expected at most {FS_MAX_VOLTAGE_V:g} V for the pack (FS rules), got "
            f"{b.cells_in_series} x {b.cell_max_voltage_V:g} V = {pack_max:g} V",
        )
    if not 0.0 <= b.initial_soc <= 1.0:
        fail("initial_soc", f"expected a state of charge from 0 to 1, got {b.initial_soc!r}")
    if not 0.0 <= b.regen_max_soc <= 1.0:
        fail("regen_max_soc", f"expected a state of charge from 0 to 1, got {b.regen_max_soc!r}")
    if b.cell_resistance_ohm > 1.0:
        fail("cell_resistance_ohm", f"expected ohm (a Li-ion cell is ~0.002-0.1), got {b.cell_resistance_ohm!r}")
