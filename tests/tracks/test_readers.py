"""The track readers on every public track file in ../shared/reference/tracks, and on bad files."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fst_drake.errors import InputError
from fst_drake.tracks.readers import detect, read_track
from fst_drake.tracks.segments import chain_end, slalom_arcs
from tests.conftest import REPO, SHARED

TRACKS = SHARED / "reference" / "tracks" if (SHARED / "reference" / "tracks").is_dir() else None
FILES = sorted(p for p in TRACKS.rglob("*") if p.suffix in (".csv", ".yaml", ".json")) if TRACKS else []
# Files that are not one lane round a lap (refused with one line each, tested below).
NOT_A_LAP = {"skidpad.yaml", "competition_FSG_2012.json", "competition_FSG_2025.json"}


def _polyline_length(p: np.ndarray, closed: bool) -> float:
    q = np.vstack([p, p[:1]]) if closed else p
    return float(np.hypot(*np.diff(q, axis=0).T).sum())


@pytest.mark.skipif(
    TRACKS is None, reason="needs the reference data in ../shared beside the checkout: reference/tracks not found"
)
@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_reader_on_public_tracks(path, capsys):
    if path.name in NOT_A_LAP:
        with pytest.raises(InputError):
            read_track(path)
        return
    tr = read_track(path)
    assert len(tr.centre) > 10
    assert np.all(tr.width_left > 0) and np.all(tr.width_right > 0)
    if len(tr.cones_left):
        # Cone maps: the centre line within 2 % of the mean of the two edges' lengths.
        edges = 0.5 * (_polyline_length(tr.cones_left, tr.closed) + _polyline_length(tr.cones_right, tr.closed))
        assert tr.length == pytest.approx(edges, rel=0.02)
    elif path.suffix == ".csv":
        # TUM: the file's own points, closed.
        rows = np.loadtxt(path, delimiter=",", comments="#")
        assert tr.length == pytest.approx(_polyline_length(rows[:, :2], True), rel=1e-9)
    else:
        # USM-Lap arcs: the sum of the arc lengths.
        import json

        total = sum(a["length"] for a in json.loads(path.read_text())["shape"])
        assert tr.length == pytest.approx(total, rel=0.01)


@pytest.mark.skipif(
    TRACKS is None, reason="needs the reference data in ../shared beside the checkout: reference/tracks not found"
)
def test_unknown_colours_counted_on_stderr(capsys):
    read_track(TRACKS / "pacsim" / "FSG24.yaml")
    err = capsys.readouterr().err
    assert "184 unknown" in err and "FSG24.yaml" in err


def test_detect_formats():
    p = Path("x")
    assert detect(p, "# x_m,y_m,w_tr_right_m,w_tr_left_m\n1,2,3,4\n")[0] == "tum"
    assert detect(p, "tag,x,y,direction,x_variance,y_variance,xy_covariance\n")[0] == "cone_csv"
    assert detect(p, "blue,1,2,0,0,0,0\n")[0] == "cone_csv"
    assert detect(p, "cones_left: [[0, 1]]\ncones_right: [[0, -1]]\n")[0] == "fssim"
    assert detect(p, "track:\n  left: []\n")[0] == "pacsim"
    assert detect(p, '{"shape": []}')[0] == "usm_arcs"
    with pytest.raises(InputError):
        detect(p, "hello: world\n")


def test_bad_row_one_line_exit_2(tmp_path):
    f = tmp_path / "bad.csv"
    f.write_text("tag,x,y,direction,x_variance,y_variance,xy_covariance\nblue,1.0,oops,0,0,0,0\n")
    r = subprocess.run(
        [sys.executable, "-m", "fst_drake.cli.main", "lapsim", str(f)], capture_output=True, text=True, cwd=REPO
    )
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == [
        f"fst-drake: {f}: row 2: expected tag,x,y,... with numbers for x and y, got 'blue,1.0,oops,0,0,0,0'"
    ]


def test_slalom_leaves_on_its_line():
    end, turn = chain_end(slalom_arcs(5, 10.0, 9.0))
    assert turn == pytest.approx(0.0, abs=1e-12)
    assert end[1] == pytest.approx(0.0, abs=1e-9)
    # Apexes 10 m apart: 5 of them plus the run in and out, each half a spacing.
    assert end[0] == pytest.approx(10.0 * 5 + 2 * 0.5 * 10.0 * 0.0 + 10.0 * (5 - 4), rel=0.2)


@pytest.mark.parametrize("name", ["autocross.yaml", "endurance.yaml"])
def test_project_tracks(name):
    tr = read_track(REPO / "models" / "tracks" / name)
    assert np.all(tr.width_left + tr.width_right >= 3.0)
    left, right = tr.edges()
    # Cones stand outside the lane: every cone at least its radius from the centre line's lane.
    for cones in (tr.cones_left, tr.cones_right):
        d = np.min(np.hypot(*(cones[:, None] - tr.centre[None]).transpose(2, 0, 1)), axis=1)
        assert np.all(d > 0.5 * (tr.width_left[0] + tr.width_right[0]) - 0.05)
