"""``fst-drake lapsim`` end to end on the project's endurance loop: the folder and its figures."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from fst_drake.cli.main import main
from fst_drake.output import read_columns

REPO = Path(__file__).resolve().parents[2]


def test_lapsim_writes_its_folder(tmp_path, capsys):
    out = tmp_path / "ls"
    assert main(["lapsim", str(REPO / "models" / "tracks" / "endurance.yaml"), "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    r = s["results"]
    assert not r["standing_start"]
    header, data = read_columns(out / "lapsim.csv")
    col = {h: data[:, i] for i, h in enumerate(header)}
    assert {"distance_m", "speed_mps", "ax_mps2", "ay_mps2"} <= set(col)
    # The lap time is the integral of ds / v along the racing line (closed: once round).
    s_line = np.append(col["line_s_m"], r["racing_line_length_m"])
    v = np.append(col["speed_mps"], col["speed_mps"][0])
    t = float(np.sum(np.diff(s_line) * 2.0 / (v[1:] + v[:-1])))
    assert r["lap_time_s"] == pytest.approx(t, rel=1e-6)
    # Nowhere faster than its corner limit; the lateral acceleration is v^2 kappa within the envelope.
    assert np.all(col["speed_mps"] <= col["corner_limit_mps"] + 1e-9)
    for p in ("track_speed.png", "speed_distance.png", "gg_envelope.png"):
        assert (out / "plots" / p).is_file()
    assert "computed from the vehicle files" in s["method"]["envelope"]
    # The built-in car has its measured lateral limit (models/fst05e/lateral_limit.yaml).
    assert s["method"]["envelope_lateral_limit"] == "measured" and "measured by the car" in s["method"]["envelope"]
    # Never overwritten.
    assert main(["lapsim", str(REPO / "models" / "tracks" / "endurance.yaml"), "--out", str(out)]) == 2


def test_lapsim_without_plots_writes_the_same_lap_and_no_figures(tmp_path):
    track = str(REPO / "models" / "tracks" / "endurance.yaml")
    assert main(["lapsim", track, "--out", str(tmp_path / "a")]) == 0
    assert main(["lapsim", track, "--no-plots", "--out", str(tmp_path / "b")]) == 0
    a = json.loads((tmp_path / "a" / "summary.json").read_text())["results"]
    b = json.loads((tmp_path / "b" / "summary.json").read_text())["results"]
    assert a == b
    assert (tmp_path / "a" / "lapsim.csv").read_text() == (tmp_path / "b" / "lapsim.csv").read_text()
    assert not (tmp_path / "b" / "plots").exists()
