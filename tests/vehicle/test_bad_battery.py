"""Bad battery and efficiency-map input: one line naming powertrain.yaml and the key, exit status 2."""

from __future__ import annotations

import shutil

import pytest

from fst_drake.cli.main import main
from fst_drake.errors import InputError
from fst_drake.vehicle.powertrain_def import PowertrainDef, validate
from fst_drake.vehicle.yaml_io import load_typed
from tests.conftest import CAR, SCENARIOS, edit

PT = "powertrain.yaml"
KEY = "accumulator.battery"

# (old text, new text, what the message must contain)
CASES = {
    "too many cells for 600 V": (
        "cells_in_series: 140",
        "cells_in_series: 150",
        [f"{KEY}.cells_in_series: expected at most 600 V", "630 V"],
    ),
    "half a cell": (
        "cells_in_parallel: 5",
        "cells_in_parallel: 2.5",
        [f"{KEY}.cells_in_parallel: expected a whole number, got 2.5"],
    ),
    "no resistance": (
        "cell_resistance_ohm: 0.018",
        "cell_resistance_ohm: 0",
        [f"{KEY}.cell_resistance_ohm: expected a positive number"],
    ),
    "resistance in milliohm": (
        "cell_resistance_ohm: 0.018",
        "cell_resistance_ohm: 18",
        [f"{KEY}.cell_resistance_ohm: expected ohm"],
    ),
    "OCV table not from empty": (
        "- [0.00, 3.00]",
        "- [0.02, 3.00]",
        [f"{KEY}.cell_ocv_V: expected states of charge from 0 to 1"],
    ),
    "OCV falling": (
        "- [0.50, 3.75]",
        "- [0.50, 3.50]",
        [f"{KEY}.cell_ocv_V: expected an open-circuit voltage that never falls"],
    ),
    "SOC out of order": (
        "- [0.50, 3.75]",
        "- [0.35, 3.75]",
        [f"{KEY}.cell_ocv_V: expected x values in increasing order"],
    ),
    "cut-off above empty OCV": (
        "cell_min_voltage_V: 2.5",
        "cell_min_voltage_V: 3.1",
        [f"{KEY}.cell_min_voltage_V: expected below the empty cell's open-circuit voltage"],
    ),
    "initial SOC in percent": (
        "initial_soc: 1.0",
        "initial_soc: 95",
        [f"{KEY}.initial_soc: expected a state of charge from 0 to 1, got 95"],
    ),
    "missing capacity": ("    cell_capacity_Ah: 2.6\n", "", [f"{KEY}.cell_capacity_Ah: missing key"]),
    "unknown battery key": (
        "    initial_soc: 1.0\n",
        "    initial_soc: 1.0\n    chemistry: nmc\n",
        [f"{KEY}.chemistry: unknown key"],
    ),
}

MAP_CASES = {
    "row too short": (
        "efficiency: [[0.8, 0.9], [0.85]]",
        ["motor.efficiency_map.efficiency[1]: expected one value per speed_rpm value (2), got 1"],
    ),
    "efficiency above 1": (
        "efficiency: [[0.8, 0.9], [0.85, 1.2]]",
        ["motor.efficiency_map.efficiency[1][1]: expected an efficiency in (0, 1], got 1.2"],
    ),
    "missing row": ("efficiency: [[0.8, 0.9]]", ["motor.efficiency_map.efficiency: expected one row per torque_Nm"]),
}


def load_powertrain(path):
    """The powertrain file loaded and checked as load_vehicle does it (without the rest of the car)."""
    d = load_typed(path, PowertrainDef, display=str(path))
    validate(d, str(path))
    return d


@pytest.fixture
def pt_copy(tmp_path):
    dst = tmp_path / PT
    shutil.copy(CAR / PT, dst)
    return dst


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_battery(case, pt_copy):
    old, new, expected = CASES[case]
    edit(pt_copy, old, new)
    with pytest.raises(InputError) as err:
        load_powertrain(pt_copy)
    line = str(err.value)
    assert f"{PT}: {expected[0]}" in line, line
    for text in expected:
        assert text in line, line


@pytest.mark.parametrize("case", sorted(MAP_CASES))
def test_bad_efficiency_map(case, pt_copy):
    rows, expected = MAP_CASES[case]
    edit(
        pt_copy,
        "  efficiency: 0.92\n",
        f"  efficiency: 0.92\n  efficiency_map:\n    torque_Nm: [0.0, 115.0]\n    speed_rpm: [0.0, 6500.0]\n"
        f"    {rows}\n",
    )
    with pytest.raises(InputError) as err:
        load_powertrain(pt_copy)
    for text in expected:
        assert f"{PT}: {text}" in str(err.value), str(err.value)


def test_a_good_map_loads(pt_copy):
    edit(
        pt_copy,
        "  efficiency: 0.92\n",
        "  efficiency: 0.92\n  efficiency_map:\n    torque_Nm: [0.0, 115.0]\n    speed_rpm: [0.0, 6500.0]\n"
        "    efficiency: [[0.8, 0.9], [0.85, 0.95]]\n",
    )
    assert load_powertrain(pt_copy).motor.efficiency_map.efficiency[1][1] == 0.95


@pytest.mark.slow  # the command's start-up alone takes several seconds on this machine
def test_bad_battery_on_the_command_line(car_copy, tmp_path, capsys):
    edit(car_copy / PT, "cells_in_series: 140", "cells_in_series: 150")
    out = tmp_path / "run"
    status = main(["run", str(SCENARIOS / "static.yaml"), "--vehicle", str(car_copy), "--out", str(out), "--quiet"])
    err = capsys.readouterr().err
    lines = [l for l in err.splitlines() if l.strip()]
    assert status == 2 and len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].startswith("fst-drake: ") and f"{PT}: {KEY}.cells_in_series: expected at most 600 V" in lines[0]
    assert not out.exists() and not out.with_name("run.partial").exists()
