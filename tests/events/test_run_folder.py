"""The one run-folder module: what it writes is what it reads, and what is not its own gets one line."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest

from fst_drake.errors import InputError
from fst_drake.events import run_folder
from fst_drake.events.run_folder import FORMAT_VERSION, RunFolder
from fst_drake.output import read_columns, write_columns


def _summary(folder, **extra):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "summary.json").write_text(
        json.dumps({"status": "ok", "event": "static", "time_step_s": 0.002, "compliant_links": True, **extra})
    )


def test_an_old_folder_gets_one_line_naming_the_version(tmp_path):
    _summary(tmp_path / "old")  # no format_version: written before versions
    with pytest.raises(InputError, match="format_version: expected 2, got none"):
        RunFolder(tmp_path / "old")
    _summary(tmp_path / "new", format_version=FORMAT_VERSION + 1)
    with pytest.raises(InputError, match=f"expected {FORMAT_VERSION}, got {FORMAT_VERSION + 1}"):
        RunFolder(tmp_path / "new")


def test_what_is_not_a_run_folder_is_refused(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(InputError, match="summary.json: missing"):
        RunFolder(tmp_path / "empty")
    (tmp_path / "x.partial").mkdir()
    with pytest.raises(InputError, match="still being written"):
        RunFolder(tmp_path / "x.partial")
    with pytest.raises(InputError, match="expected a run folder"):
        RunFolder(tmp_path / "nowhere")
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "summary.json").write_text("{not json")
    with pytest.raises(InputError, match="cannot be read as JSON"):
        RunFolder(tmp_path / "bad")


def test_incomplete_runs_are_refused_unless_asked(tmp_path):
    (tmp_path / "r").mkdir()
    run_folder.write_summary(
        tmp_path / "r",
        {
            "status": "diverged",
            "reason": "diverged at t = 1.2 s: boom",
            "event": "static",
            "time_step_s": 0.002,
            "compliant_links": True,
        },
    )
    run = RunFolder(tmp_path / "r")
    assert not run.complete
    with pytest.raises(InputError, match="the run is diverged .*--allow-incomplete"):
        run.require_complete()
    run.require_complete(allow_incomplete=True)


def test_the_writer_refuses_an_existing_or_unwritable_out(tmp_path):
    (tmp_path / "done").mkdir()
    with pytest.raises(InputError, match="already exists"):
        run_folder.check_can_create(tmp_path / "done")
    (tmp_path / "cut.interrupted").mkdir()
    with pytest.raises(InputError, match="cut.interrupted: already exists"):
        run_folder.check_can_create(tmp_path / "cut")
    (tmp_path / "a_file").write_text("")
    with pytest.raises(InputError, match="a_file, which is not a folder"):
        run_folder.check_can_create(tmp_path / "a_file" / "runs" / "x")
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        if os.access(ro, os.W_OK):  # root ignores the mode bits
            pytest.skip("running as a user who can write anywhere (root): no read-only folder to test")
        with pytest.raises(InputError, match="expected a location that can be written"):
            run_folder.check_can_create(ro / "runs" / "x")
    finally:
        ro.chmod(0o700)


def test_columns_round_trip_with_nan_and_infinity(tmp_path):
    cols = {
        "time_s": np.array([0.0, 0.01, 0.02]),
        "a_N": np.array([1.0, np.nan, -2.5e-7]),
        "sf": np.array([np.inf, 3.0, -np.inf]),
    }
    write_columns(tmp_path / "t.csv", cols)
    text = (tmp_path / "t.csv").read_text().splitlines()
    assert text[0] == "time_s,a_N,sf" and text[1] == "0,1,inf" and text[2] == "0.01,,3"
    header, data = read_columns(tmp_path / "t.csv")
    assert header == list(cols)
    np.testing.assert_array_equal(data[:, 0], cols["time_s"])
    np.testing.assert_array_equal(np.isnan(data[:, 1]), [False, True, False])
    np.testing.assert_array_equal(data[:, 2], cols["sf"])


def test_columns_written_in_blocks_are_the_same_file(tmp_path, monkeypatch):
    """A long run's table is formatted a block of rows at a time: the file is the same as one block."""
    import fst_drake.output as output

    rng = np.random.default_rng(3)
    x = rng.normal(size=(7, 3)) * 10.0 ** rng.integers(-8, 8, size=(7, 3))
    x[2, 1], x[5, 0], x[6, 2] = np.nan, np.inf, -np.inf
    cols = {f"c{j}_m": x[:, j] for j in range(3)}
    write_columns(tmp_path / "one.csv", cols)
    monkeypatch.setattr(output, "_ROWS_PER_BLOCK", 3)
    write_columns(tmp_path / "blocks.csv", cols)
    assert (tmp_path / "blocks.csv").read_bytes() == (tmp_path / "one.csv").read_bytes()
    assert len((tmp_path / "one.csv").read_text().splitlines()) == 8


def test_a_step_coarser_than_the_converged_one_is_flagged():
    """--set time_step=0.02 on the step steer gave 119 % overshoot with status ok: it must say so."""
    from fst_drake.events.scenario import CONVERGED_TIME_STEP_S, make_scenario, time_step_warnings

    assert time_step_warnings(make_scenario("step_steer", time_step=CONVERGED_TIME_STEP_S, duration=1.0)) == []
    assert time_step_warnings(make_scenario("step_steer", time_step=0.001, duration=1.0)) == []
    (w,) = time_step_warnings(make_scenario("step_steer", time_step=0.02, duration=1.0))
    assert "0.02 s is coarser than the 0.002 s" in w


def test_a_lapsim_run_is_refused_by_what_needs_the_car(tmp_path, capsys):
    """A run of the QSS lap (no multibody car) gets one line and exit 2 from the replay, the link
    loads and the comparison, naming the folder and why, and the refused analysis leaves no folder."""
    from fst_drake.cli.main import main
    from tests.conftest import SCENARIOS

    run = tmp_path / "lap"
    assert main(["run", str(SCENARIOS / "lapsim.yaml"), "--out", str(run), "--set", "output.plots=false"]) == 0
    capsys.readouterr()
    for argv in (
        ["view", str(run), "--html", str(tmp_path / "lap.html")],
        ["loads", str(run), "--out", str(tmp_path / "loads")],
        ["compare", str(run), str(run), "--out", str(tmp_path / "cmp")],
    ):
        assert main(argv) == 2, argv
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and str(run) in err[0] and "without the multibody car" in err[0], err
    assert not any((tmp_path / name).exists() for name in ("lap.html", "loads", "cmp"))
