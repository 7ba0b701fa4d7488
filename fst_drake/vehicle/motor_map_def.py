"""A motor-and-inverter efficiency map (``powertrain.yaml``: ``motor.efficiency_map``) and its checks.

Efficiency electrical -> mechanical (motoring) and mechanical -> electrical
(generating) of one motor with its inverter, on a grid of shaft torque
magnitude and shaft speed magnitude, as motor suppliers publish it. The map
is used for both directions of power flow (the usual assumption when only a
motoring map is published). Between grid points it is interpolated
bilinearly, outside them held at the edge. Without a map the powertrain uses
the constant ``motor.efficiency``, which is the map with one value everywhere.
"""

# No ``from __future__ import annotations`` in this module: Drake's
# yaml_load_typed reads the dataclass field types and needs real types.

import math
from dataclasses import dataclass, field

from fst_drake.errors import InputError


@dataclass
class EfficiencyMapDef:
    """Efficiency on a torque x speed grid: ``efficiency[i][j]`` at ``torque_Nm[i]``, ``speed_rpm[j]``."""

    torque_Nm: list[float] = field(default_factory=list, metadata={"unit": "N m", "nonnegative": True})
    speed_rpm: list[float] = field(default_factory=list, metadata={"unit": "rpm", "nonnegative": True})
    efficiency: list[list[float]] = field(default_factory=list, metadata={"unit": ""})


def validate(m: EfficiencyMapDef, file: str, key: str = "motor.efficiency_map") -> None:
    """Raise InputError for a map that is not a full grid of efficiencies in (0, 1]."""
    for name, axis in (("torque_Nm", m.torque_Nm), ("speed_rpm", m.speed_rpm)):
        if len(axis) < 2:
            raise InputError(file, f"{key}.{name}", f"expected at least 2 grid values, got {len(axis)}")
        if any(b <= a for a, b in zip(axis, axis[1:])):
            raise InputError(file, f"{key}.{name}", "expected grid values in increasing order")
    if len(m.efficiency) != len(m.torque_Nm):
        raise InputError(
            file,
            f"{key}.efficiency",
            f"expected one row per torque_Nm value ({len(m.torque_Nm)} rows), got {len(m.efficiency)}",
        )
    for i, row in enumerate(m.efficiency):
        if len(row) != len(m.speed_rpm):
            raise InputError(
                file,
                f"{key}.efficiency[{i}]",
                f"expected one value per speed_rpm value ({len(m.speed_rpm)}), got {len(row)}",
            )
        for j, eta in enumerate(row):
            if not (math.isfinite(eta) and 0.0 < eta <= 1.0):
                raise InputError(file, f"{key}.efficiency[{i}][{j}]", f"expected an efficiency in (0, 1], got {eta!r}")
