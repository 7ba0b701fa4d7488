"""The figures the built-in car's comments quote are the car's own (issue 13 item 5).

A comment that explains a value by another figure of the car (the static front
weight, an installation ratio) goes stale when that figure changes; these check
the quoted figure against the car's mass data and the K&C rig.
"""

from __future__ import annotations

import re

import pytest

from fst_drake.loads.mechanics.weight_transfer import WeightTransfer
from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


def _quoted(file: str, pattern: str) -> list[float]:
    text = (DEFAULT_VEHICLE_DIR / file).read_text()
    found = [float(m) for m in re.findall(pattern, text)]
    assert found, f"{file}: no figure matching {pattern!r}"
    return found


def test_quoted_static_front_weight_is_the_cars(vehicle):
    m = WeightTransfer(vehicle).mass
    L = vehicle.front.hardpoints.wheel_center[0] - vehicle.rear.hardpoints.wheel_center[0]
    share_pct = 100.0 * (1.0 - (vehicle.front.hardpoints.wheel_center[0] - m.cg[0]) / L)
    for file in ("brakes.yaml", "aero.yaml"):
        for q in _quoted(file, r"~?(\d+(?:\.\d+)?) %\s+(?:#\s*)?static front weight"):
            assert q == pytest.approx(share_pct, abs=0.05), file


def test_quoted_installation_ratios_are_the_rigs(vehicle):
    from fst_drake.kc.kinematic_tests import KinematicRig
    from fst_drake.kc.run import rigid_car

    rig = KinematicRig(rigid_car(vehicle))
    row = rig.point("bump", dict(rig.z0))
    for file, corner in (("suspension_front.yaml", "fl"), ("suspension_rear.yaml", "rl")):
        for q in _quoted(file, r"installation ratio of (\d\.\d+)"):
            assert q == pytest.approx(row[f"{corner}_motion_ratio"], abs=6e-4), file  # quoted to 3 places
