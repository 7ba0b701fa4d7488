"""check, new-car, import-hardpoints: a team's own car into the simulator."""

from __future__ import annotations

import re
import shutil

import pytest

from fst_drake.cli.main import main
from fst_drake.vehicle.hardpoint_import import format_point, normalise, read_table
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import CAR, REPO

EXAMPLES = REPO / "docs" / "examples"


@pytest.mark.parametrize("axle", ["front", "rear"])
def test_importing_the_fst05es_own_table_reproduces_its_files(tmp_path, axle, capsys):
    car = tmp_path / "car"
    shutil.copytree(CAR, car)
    name = f"suspension_{axle}.yaml"
    original = (CAR / name).read_text()
    # Scramble every point first (every number in a bracket 10 mm off), so the
    # import really writes each of them.
    head, rest = original.split("\nhardpoints:\n", 1)
    block, tail = rest.split("\nstatic_camber_deg", 1)
    block = re.sub(
        r"(?m)^(  [a-z_]+: +\[)([^\]]*)\]",
        lambda m: m.group(1) + ", ".join(f"{float(v) + 0.01:.3f}" for v in m.group(2).split(",")) + "]",
        block,
    )
    scrambled = head + "\nhardpoints:\n" + block + "\nstatic_camber_deg" + tail
    assert scrambled.count("\n") == original.count("\n") and scrambled != original
    (car / name).write_text(scrambled)
    status = main(
        ["import-hardpoints", str(EXAMPLES / f"fst05e_hardpoints_{axle}.csv"), "--vehicle", str(car), "--axle", axle]
    )
    assert status == 0
    assert (car / name).read_text() == original  # every number, comment and space
    assert "18 points written" in capsys.readouterr().out


def test_a_right_corner_table_in_metres_is_mirrored(tmp_path):
    src = (EXAMPLES / "fst05e_hardpoints_front.csv").read_text().splitlines()
    rows = ["name, x [m], y [m], z [m]"]
    for line in src[3:]:
        n, x, y, z = line.split(",")
        rows.append(f"{n},{float(x) / 1000},{-float(y) / 1000},{float(z) / 1000}")
    path = tmp_path / "right.csv"
    path.write_text("\n".join(rows) + "\n")
    table = read_table(path)
    assert table.mirrored and table.unit == "m" and not table.missing
    v = load_vehicle(CAR)
    for key, p in table.points.items():
        assert p == pytest.approx(list(getattr(v.front.hardpoints, key)), abs=1e-12)


def test_bad_tables_get_one_line_and_status_2(tmp_path, capsys):
    car = tmp_path / "car"
    shutil.copytree(CAR, car)
    before = (car / "suspension_front.yaml").read_text()
    cases = {
        "no_unit.csv": ("name,x,y,z\nLCA front,200,205,135\n", "expected x, y, z columns with their unit"),
        "unknown.csv": ("name,x_mm,y_mm,z_mm\nMystery point,1,2,3\n", "unknown point name 'Mystery point'"),
        "words.csv": ("name,x_mm,y_mm,z_mm\nLCA front,a,b,c\n", "expected three numbers in mm"),
        # Metres read as millimetres would make a car 1000 times too small.
        "tiny.csv": (
            "name,x_mm,y_mm,z_mm\nWheel centre,0,0.62,0.255\nLCA front,0.2,0.205,0.135\nUCA front,0.18,0.265,0.306\n",
            "is the unit in the header right?",
        ),
        # A point the car's own checks refuse: nothing is written.
        "crossed.csv": (
            "name,x_mm,y_mm,z_mm\nLCA front,200,205,135\nLCA rear,-180,215,145\nLCA outer,200,205,135\n",
            "with crossed.csv's points",
        ),
    }
    for fname, (text, message) in cases.items():
        path = tmp_path / fname
        path.write_text(text)
        status = main(["import-hardpoints", str(path), "--vehicle", str(car), "--axle", "front"])
        err = capsys.readouterr().err
        assert status == 2, fname
        assert err.startswith("fst-drake: ") and message in err and len(err.strip().splitlines()) == 1, err
    assert (car / "suspension_front.yaml").read_text() == before  # nothing half-written


def test_name_map_and_number_format():
    assert normalise("  Lower Wishbone - Front Pivot ") == "lower wishbone front pivot"
    assert format_point([0.2, 0.205, 0.135]) == "[ 0.200, 0.205, 0.135]"
    assert format_point([-1.575, 0.2463, -0.0001]) == "[-1.575, 0.2463, -0.0001]"
    assert format_point([1.0, 0.0, 0.0], 1) == "[ 1.0, 0.0, 0.0]"


def test_new_car_copies_every_comment_and_refuses_to_overwrite(tmp_path, capsys):
    dst = tmp_path / "my_car"
    assert main(["new-car", str(dst), "--from", "ev4wd"]) == 0
    src = REPO / "models" / "ev4wd"
    for f in src.rglob("*"):
        if f.is_file() and f.name != "vehicle.yaml":
            assert (dst / f.relative_to(src)).read_bytes() == f.read_bytes()
    top_src, top_dst = (src / "vehicle.yaml").read_text().splitlines(), (dst / "vehicle.yaml").read_text().splitlines()
    changed = [(a, b) for a, b in zip(top_src, top_dst) if a != b]
    assert len(top_src) == len(top_dst) and changed == [(changed[0][0], 'name: "my_car (from ev4wd)"')]
    assert load_vehicle(dst).powertrain.mount == "hub"
    capsys.readouterr()
    assert main(["new-car", str(dst)]) == 2
    assert "already exists" in capsys.readouterr().err


@pytest.mark.slow  # the K&C rig's kinematic programme on a whole car
def test_check_prints_the_first_figures_and_flags_a_bad_value(tmp_path, capsys):
    car = tmp_path / "car"
    shutil.copytree(CAR, car)
    assert main(["check", "--vehicle", str(car)]) == 0
    out = capsys.readouterr().out
    for key in (
        "total_mass_with_driver_kg",
        "front_weight_share",
        "wheel_rate_front_N_per_mm",
        "ride_frequency_rear_Hz",
        "roll_stiffness_front_share",
        "roll_centre_height_front_m",
        "steering_ratio",
        "buckles at",
    ):
        assert key in out
    assert "warnings: none" in out
    # A driver entered in grams would be caught by no schema check, but by the ranges.
    text = (car / "chassis.yaml").read_text().replace("  mass: 75.0", "  mass: 750.0")
    (car / "chassis.yaml").write_text(text)
    assert main(["check", "--vehicle", str(car)]) == 0
    out = capsys.readouterr().out
    assert "total_mass_with_driver_kg = 970 is outside 200-360" in out  # 295 kg + 675 kg
    assert main(["check", "--vehicle", str(tmp_path / "nowhere")]) == 2
