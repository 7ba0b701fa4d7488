"""--set on vehicle keys, and the run folder's copy of the car as it was used."""

from __future__ import annotations

import pytest

from fst_drake.cli.main import main
from fst_drake.vehicle.vehicle import load_vehicle, write_resolved_vehicle
from tests.conftest import SCENARIOS


def test_vehicle_overrides_reach_the_dataclasses():
    v = load_vehicle(
        None,
        [
            "vehicle.front.anti_roll_bar.rate=222",
            "vehicle.rear.hardpoints.lower_outboard[2]=0.15",
            "vehicle.brakes.balance_front=0.55",
        ],
    )
    assert v.front.anti_roll_bar.rate == 222.0
    assert v.rear.hardpoints.lower_outboard[2] == 0.15
    assert v.brakes.balance_front == 0.55


def test_resolved_vehicle_round_trips(tmp_path):
    v = load_vehicle(None, ["vehicle.front.coilover.spring.rate=65000"])
    write_resolved_vehicle(v, tmp_path / "veh")
    w = load_vehicle(tmp_path / "veh")
    for part in ("chassis", "front", "rear", "steering", "aero", "powertrain", "brakes"):
        assert repr(getattr(w, part)) == repr(getattr(v, part)), part
    assert w.materials == v.materials
    assert w.front.coilover.spring.rate == 65000.0


@pytest.mark.parametrize(
    "item,expected",
    [
        ("vehicle.front.anti_roll_bar.rat=1", "anti_roll_bar.rat: unknown key"),
        ("vehicle.wings.cl=3", "unknown vehicle part 'wings'"),
        ("vehicle.front.hardpoints.lower_outboard[5]=1", "has no item 5"),
        ("vehicle.front.coilover.spring.rate=-1", "coilover.spring.rate: expected a positive number"),
    ],
)
def test_bad_vehicle_override_is_one_line(item, expected, tmp_path, capsys):
    status = main(["run", str(SCENARIOS / "static.yaml"), "--set", item, "--out", str(tmp_path / "r"), "--quiet"])
    err = capsys.readouterr().err
    assert status == 2 and expected in err and len(err.strip().splitlines()) == 1, err
