"""run_point, the Dask task, called in this process with the runner replaced (no simulation)."""

from __future__ import annotations

import json

import pytest

import fst_drake.events.runner as runner
from fst_drake.errors import InputError, SimulationDiverged
from fst_drake.events.run_folder import FORMAT_VERSION
from fst_drake.sweep.worker import run_point

PARAMS = {"road.friction_scale": 0.8}


def _call(folder):
    return run_point("scenario.yaml", None, str(folder), ["road.friction_scale=0.8"], "p0003", PARAMS)


def _fake_run(status="ok"):
    calls = []

    def run_scenario(scenario, vehicle, out, overrides, progress):
        calls.append(out)
        partial = out.with_name(out.name + ".partial")
        partial.mkdir(parents=True)
        (partial / "summary.json").write_text(
            json.dumps(
                {
                    "format_version": FORMAT_VERSION,
                    "status": status,
                    "reason": "",
                    "sim_time_s": 0.3,
                    "wall_time_s": 0.2,
                    "results": {"a": {"b": 1.0}},
                }
            )
        )
        partial.rename(out)
        return out, None

    return run_scenario, calls


def test_a_point_runs_into_its_folder_and_returns_its_row(tmp_path, monkeypatch):
    fake, calls = _fake_run()
    monkeypatch.setattr(runner, "run_scenario", fake)
    row = _call(tmp_path / "p0003")
    assert calls == [tmp_path / "p0003"]
    assert row["status"] == "ok" and row["a.b"] == 1.0 and row["road.friction_scale"] == 0.8
    assert row["wall_time_s"] > 0 and ":" in row["worker"]


def test_a_point_already_whole_is_not_run_again_and_an_interrupted_one_is(tmp_path, monkeypatch):
    fake, calls = _fake_run()
    monkeypatch.setattr(runner, "run_scenario", fake)
    _call(tmp_path / "p0003")
    row = _call(tmp_path / "p0003")  # e.g. the worker died after the folder was whole
    assert len(calls) == 1 and row["status"] == "ok" and row["wall_time_s"] == 0.2
    (tmp_path / "p0003" / "summary.json").write_text(
        json.dumps({"format_version": FORMAT_VERSION, "status": "interrupted", "results": {}})
    )
    assert _call(tmp_path / "p0003")["status"] == "ok"
    assert len(calls) == 2


def test_bad_input_and_a_diverged_settle_are_rows_not_errors(tmp_path, monkeypatch):
    def bad(*args, **kwargs):
        raise InputError("brakes.yaml", "front.pistons_per_side", "expected a whole number, got 2.5")

    monkeypatch.setattr(runner, "run_scenario", bad)
    row = _call(tmp_path / "p0003")
    assert row["status"] == "failed" and "pistons_per_side" in row["reason"]

    def diverges(scenario, vehicle, out, *args, **kwargs):
        out.with_name(out.name + ".partial").mkdir()
        raise SimulationDiverged(0.4, "the solver failed")

    monkeypatch.setattr(runner, "run_scenario", diverges)
    row = _call(tmp_path / "p0003")
    assert row["status"] == "diverged" and "before the event" in row["reason"]
    assert not (tmp_path / "p0003.partial").exists()


def test_any_other_error_is_left_to_dask_retries(tmp_path, monkeypatch):
    def broken(*args, **kwargs):
        raise ZeroDivisionError("a bug")

    monkeypatch.setattr(runner, "run_scenario", broken)
    with pytest.raises(ZeroDivisionError):
        _call(tmp_path / "p0003")


@pytest.mark.slow
def test_a_lap_event_point_runs_and_its_row_carries_the_lap_results(tmp_path):
    """The Dask task on a real autocross point (2 s of it: the lap unfinished, the row still whole)."""
    from tests.conftest import SCENARIOS

    params = {"autocross.lateral_margin": 0.8}
    row = run_point(
        str(SCENARIOS / "autocross.yaml"),
        None,
        str(tmp_path / "p0000"),
        ["duration=2", "autocross.lateral_margin=0.8"],
        "p0000",
        params,
    )
    assert (tmp_path / "p0000" / "summary.json").is_file()
    assert row["point"] == "p0000" and row["autocross.lateral_margin"] == 0.8
    # The point's varied setting is the one its run used (the run folder's copy of its scenario).
    import yaml

    used = yaml.safe_load((tmp_path / "p0000" / "scenario.yaml").read_text())
    assert used["autocross"]["lateral_margin"] == 0.8
    # The lap's own results are columns of the row (none finished in 2 s: the timing says so).
    assert any(k.endswith("cones_hit") for k in row), sorted(row)
    assert any(k.endswith("qss_lap_s") for k in row), sorted(row)
