"""Runs that do not end well: diverged and interrupted runs keep what they computed."""

from __future__ import annotations

import json

import numpy as np

import fst_drake.events.runner as runner
from fst_drake.cli.main import main
from tests.conftest import SCENARIOS

# A rigid, gapless rear bump stop (1e13 N/m, explicit) cannot be integrated at
# the plant step: the run must stop with "diverged", saying when.
BAD_STOP = [
    "--set",
    "vehicle.rear.coilover.bump_stop.stiffness=1e13",
    "--set",
    "vehicle.rear.coilover.bump_stop.gap=0.0",
    "--set",
    "vehicle.rear.coilover.bump_stop.exponent=1.0",
]


def test_a_diverging_run_says_when_and_keeps_its_data(tmp_path, capsys):
    out = tmp_path / "div"
    status = main(["run", str(SCENARIOS / "static.yaml"), "--out", str(out), "--quiet", *BAD_STOP])
    assert status == 1
    assert "diverged" in capsys.readouterr().err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "diverged" and "t = " in summary["reason"]
    data = np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True)
    assert data["time_s"].size >= 1 and data["time_s"][-1] <= summary["sim_time_s"] + 1e-9
    assert not (tmp_path / "div.partial").exists()


def test_an_interrupted_run_is_kept_and_marked(tmp_path, monkeypatch, capsys):
    real = runner._check_sane

    def interrupt_later(t, x, cd):
        real(t, x, cd)
        if t > 0.3:
            raise KeyboardInterrupt

    monkeypatch.setattr(runner, "_check_sane", interrupt_later)
    out = tmp_path / "int"
    status = main(["run", str(SCENARIOS / "static.yaml"), "--out", str(out), "--quiet"])
    assert status == 130
    # Kept under a name that says so, never under the name of a whole run.
    assert not out.exists() and not (tmp_path / "int.partial").exists()
    kept = tmp_path / "int.interrupted"
    summary = json.loads((kept / "summary.json").read_text())
    assert summary["status"] == "interrupted"
    assert 0.3 < summary["sim_time_s"] < 0.5
    data = np.genfromtxt(kept / "timeseries.csv", delimiter=",", names=True)
    assert data["time_s"][-1] > 0.25
    assert not (kept / "plots").exists()  # no time spent on figures after Ctrl-C
    capsys.readouterr()
    # The analyses refuse it unless asked.
    assert main(["loads", str(kept), "--out", str(tmp_path / "loads"), "--no-plots"]) == 2
    assert "interrupted" in capsys.readouterr().err
    assert main(["loads", str(kept), "--out", str(tmp_path / "loads"), "--no-plots", "--allow-incomplete"]) == 0
    # A new run to the same --out is refused while the interrupted one is there.
    assert main(["run", str(SCENARIOS / "static.yaml"), "--out", str(out), "--quiet"]) == 2
