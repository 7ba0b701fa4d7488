"""fst-drake sweep refuses bad input with one line and exit 2, before any cluster starts."""

from __future__ import annotations

import json

from fst_drake.cli.main import main
from tests.conftest import SCENARIOS

STATIC = str(SCENARIOS / "static.yaml")


def _one_line_exit_2(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("fst-drake: ") and "\n" not in err
    return err


def test_a_restart_with_another_definition_is_refused(tmp_path, capsys):
    from fst_drake.sweep.design import points
    from fst_drake.sweep.folder import SweepFolder
    from fst_drake.sweep.spec import SweepDefinition

    out = tmp_path / "sweep"
    d = SweepDefinition.build(
        SCENARIOS / "static.yaml", None, ["road.friction_scale=0.6:1.0:3"], None, 0, ["duration=0.3"]
    )
    SweepFolder(out).create(d, points(d))
    before = (out / "sweep.json").read_text()
    err = _one_line_exit_2(
        capsys, ["sweep", STATIC, "--vary", "road.friction_scale=0.6:1.0:4", "--set", "duration=0.3", "--out", str(out)]
    )
    assert "sweep.json: holds a different sweep" in err and "road.friction_scale=0.6:1:4" in err
    err = _one_line_exit_2(
        capsys, ["sweep", STATIC, "--vary", "road.friction_scale=0.6:1.0:3", "--set", "duration=0.5", "--out", str(out)]
    )
    assert "--set duration=0.5 here, duration=0.3 there" in err
    assert (out / "sweep.json").read_text() == before
    assert json.loads(before)["points"][2]["params"] == {"road.friction_scale": 1.0}


def test_an_unknown_key_is_refused_before_anything_is_written(tmp_path, capsys):
    out = tmp_path / "sweep"
    err = _one_line_exit_2(
        capsys, ["sweep", STATIC, "--vary", "vehicle.front.anti_roll_bar.rat=200:400:2", "--out", str(out)]
    )
    assert "anti_roll_bar.rat: unknown key" in err
    assert not out.exists()


def test_a_folder_that_is_not_a_sweep_is_refused(tmp_path, capsys):
    (tmp_path / "notes.txt").write_text("mine")
    err = _one_line_exit_2(capsys, ["sweep", STATIC, "--vary", "road.friction_scale=0.6:1.0:2", "--out", str(tmp_path)])
    assert "is not a sweep folder" in err
