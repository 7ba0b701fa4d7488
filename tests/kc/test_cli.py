"""``fst-drake kc``: the folder it writes, and one line with exit status 2 for bad input."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

from fst_drake.cli.main import main
from tests.kc.cars import set_hardpoints

FIGURES = [
    f"{name}_{axle}_{unit}"
    for axle in ("front", "rear")
    for name, unit in (
        ("camber_gain", "deg_per_mm"),
        ("bump_steer", "deg_per_mm"),
        ("track_change", "mm_per_mm"),
        ("wheel_rate", "N_per_mm"),
        ("roll_centre_height", "m"),
        ("roll_stiffness", "Nm_per_deg"),
        ("roll_stiffness", "no_arb_Nm_per_deg"),
        ("caster", "deg"),
        ("kpi", "deg"),
        ("scrub_radius", "m"),
        ("mechanical_trail", "m"),
        ("compliance_steer", "deg_per_kN"),
        ("compliance_camber", "deg_per_kN"),
        ("lateral_stiffness", "N_per_mm"),
        ("braking_compliance_steer", "deg_per_kN"),
        ("longitudinal_stiffness", "N_per_mm"),
        ("aligning_compliance_steer", "deg_per_Nm"),
    )
]
FIGURES += [
    "motion_ratio_front",
    "motion_ratio_rear",
    "ackermann_pct",
    "steering_ratio",
    "anti_dive_front_pct",
    "anti_squat_rear_pct",
    "anti_lift_rear_pct",
    "traction_compliance_steer_rear_deg_per_kN",
]


@pytest.mark.slow
def test_kc_writes_csv_json_and_plots(car_dir, tmp_path, capsys):
    out = tmp_path / "kc"
    assert main(["kc", "--vehicle", str(car_dir), "--out", str(out)]) == 0
    assert "folder:" in capsys.readouterr().out

    summary = json.loads((out / "kc.json").read_text())
    for name in FIGURES:
        assert isinstance(summary[name], float) and math.isfinite(summary[name]), name
    # The rig's figures agree with what the vehicle files say by hand.
    assert summary["steering_ratio"] > 1.0 and summary["motion_ratio_front"] > 0.0
    assert summary["roll_stiffness_front_Nm_per_deg"] > summary["roll_stiffness_front_no_arb_Nm_per_deg"] > 0
    assert summary["assumptions"]["cg_height_m"] > 0

    with open(out / "kc.csv") as f:
        rows = list(csv.DictReader(f))
    tests = {r["test"] for r in rows}
    assert tests == {"bump", "roll", "steer", "lateral", "braking", "traction", "aligning"}
    header = rows[0].keys()
    for c in ("fl", "fr", "rl", "rr"):
        for col in ("camber_deg", "toe_deg", "steer_deg", "contact_y_m", "pad_fz_N", "coilover_length_m"):
            assert f"{c}_{col}" in header
    bump = np.array([float(r["bump_input_m"]) for r in rows if r["test"] == "bump"])
    roll = np.array([float(r["roll_input_deg"]) for r in rows if r["test"] == "roll"])
    lat = np.array([float(r["fy_input_N"]) for r in rows if r["test"] == "lateral"])
    assert bump.min() <= -0.030 and bump.max() >= 0.030
    assert roll.min() <= -2.0 and roll.max() >= 2.0
    assert lat.min() <= -1500.0 and lat.max() >= 1500.0

    plots = {p.name for p in (out / "plots").glob("*.png")}
    assert {
        "bump_camber.png",
        "bump_toe.png",
        "bump_pad_force.png",
        "roll_moment.png",
        "steer.png",
        "compliance_lateral.png",
        "compliance_braking.png",
        "compliance_aligning.png",
    } <= plots
    assert all((out / "plots" / p).stat().st_size > 5000 for p in plots)


def test_existing_out_folder_is_not_overwritten(car_dir, tmp_path, capsys):
    out = tmp_path / "taken"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    assert main(["kc", "--vehicle", str(car_dir), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "already exists" in err[0]
    assert [p.name for p in out.iterdir()] == ["keep.txt"]


def test_missing_vehicle_folder_is_one_line(tmp_path, capsys):
    assert main(["kc", "--vehicle", str(tmp_path / "nope"), "--out", str(tmp_path / "kc")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("fst-drake:") and "vehicle folder" in err[0]
    assert not (tmp_path / "kc").exists()


def test_a_corner_that_cannot_reach_full_bump_is_one_line(car_dir, tmp_path, capsys):
    # A 25 mm upper wishbone: its ball joint cannot rise 40 mm.
    u = [-0.010, 0.550, 0.345]
    set_hardpoints(
        car_dir,
        "front",
        {
            "upper_front_inboard": [u[0] + 0.02, u[1] - 0.015, u[2]],
            "upper_rear_inboard": [u[0] - 0.02, u[1] - 0.015, u[2]],
        },
    )
    assert main(["kc", "--vehicle", str(car_dir), "--out", str(tmp_path / "kc")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert "suspension_front.yaml: hardpoints: the rig cannot pose the front-left corner" in err[0]
    assert not (tmp_path / "kc").exists()
