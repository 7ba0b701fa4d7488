"""The QSS lap as an event (``event: lapsim``, fst_drake/events/lapsim.py): run and swept like any scenario."""

from __future__ import annotations

import csv
import json

import pytest

from fst_drake.cli.main import main
from fst_drake.sweep.worker import run_point
from tests.conftest import SCENARIOS

LAPSIM = SCENARIOS / "lapsim.yaml"


def test_a_lapsim_point_is_the_lap_of_fst_drake_lapsim_and_more_grip_is_faster(tmp_path):
    from fst_drake.events.lap import TRACKS_DIR
    from fst_drake.lapsim.lap import plan_lap
    from fst_drake.tracks.readers import read_track
    from fst_drake.vehicle.vehicle import load_vehicle

    rows = {}
    for mu in (0.7, 1.0):
        rows[mu] = run_point(
            str(LAPSIM),
            None,
            str(tmp_path / f"mu{mu}"),
            ["output.plots=false", f"road.friction_scale={mu}"],
            f"mu{mu}",
            {"road.friction_scale": mu},
        )
        assert rows[mu]["status"] == "ok", rows[mu]
    # The same computation as `fst-drake lapsim` (plan_lap on the same track, car and road), to the digit.
    plan = plan_lap(read_track(TRACKS_DIR / "autocross.yaml"), load_vehicle(), 0.7)
    assert rows[0.7]["lap_time_s"] == plan.lap_time_s
    # Less grip: lower corner speeds, a longer lap; a friction-limited lap at most 1 / sqrt(0.7) slower
    # (every corner speed scales with sqrt(mu); the power-limited straights less than that).
    ratio = rows[0.7]["lap_time_s"] / rows[1.0]["lap_time_s"]
    assert 1.02 < ratio < 0.7**-0.5
    assert rows[0.7]["max_lateral_g"] < rows[1.0]["max_lateral_g"]
    # A run folder like any other: the profile as channels, no plant state, no plots when asked.
    folder = tmp_path / "mu1.0"
    s = json.loads((folder / "summary.json").read_text())
    assert s["event"] == "lapsim" and s["status"] == "ok"
    with open(folder / "timeseries.csv") as f:
        header = next(csv.reader(f))
    assert header[0] == "time_s" and "speed_mps" in header and "distance_m" in header
    assert not (folder / "plots").exists()


def test_a_bad_lapsim_start_is_one_line_naming_the_key(tmp_path, capsys):
    status = main(["run", str(LAPSIM), "--set", "lapsim.start=rolling", "--out", str(tmp_path / "r"), "--quiet"])
    assert status == 2
    assert "lapsim.start" in capsys.readouterr().err


@pytest.mark.slow
def test_a_lapsim_sweep_on_two_workers_varies_as_the_physics_says(tmp_path):
    out = tmp_path / "sweep"
    status = main(
        [
            "sweep",
            str(LAPSIM),
            "--vary",
            "road.friction_scale=0.7:1.0:3",
            "--vary",
            "vehicle.chassis.driver.mass=60:100:2",
            "--set",
            "output.plots=false",
            "--workers",
            "2",
            "--out",
            str(out),
            "--quiet",
            "--no-plots",
        ]
    )
    assert status == 0
    with open(out / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 6 and {r["status"] for r in rows} == {"ok"}
    lap = {
        (float(r["road.friction_scale"]), float(r["vehicle.chassis.driver.mass"])): float(r["lap_time_s"]) for r in rows
    }
    for m in (60.0, 100.0):  # more friction, a shorter lap
        assert lap[(0.7, m)] > lap[(0.85, m)] > lap[(1.0, m)]
    for mu in (0.7, 0.85, 1.0):  # 40 kg more on the same tires, motors and brakes: a longer lap
        assert lap[(mu, 100.0)] > lap[(mu, 60.0)]
