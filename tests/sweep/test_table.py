"""Rows of sweep.csv: flattened results, the atomic table, which run folders count as done."""

from __future__ import annotations

import csv
import json
import math

from fst_drake.events.run_folder import FORMAT_VERSION
from fst_drake.sweep.rows import failed_row, flatten, read_finished_summary, row_from_summary
from fst_drake.sweep.table import SweepTable


def test_flatten_keeps_scalars_of_nested_results_and_drops_lists():
    flat = flatten(
        {
            "settled": False,
            "wheel_loads_N": {"fl_Fz_N": 683.4, "rr_Fz_N": 772.5},
            "line_crossings_s": [1.1, 9.8],
            "lateral_g": None,
            "bad": math.nan,
        }
    )
    assert flat == {
        "settled": False,
        "wheel_loads_N.fl_Fz_N": 683.4,
        "wheel_loads_N.rr_Fz_N": 772.5,
        "lateral_g": None,
        "bad": None,
    }


def test_a_result_named_like_a_base_column_is_prefixed():
    row = row_from_summary("p0001", {"duration": 0.3}, {"status": "ok", "results": {"status": 1, "x": 2}}, 1.0, "w")
    assert row["status"] == "ok" and row["results.status"] == 1 and row["x"] == 2


def test_table_is_rewritten_whole_with_columns_a_later_row_brings(tmp_path):
    t = SweepTable(tmp_path / "sweep.csv", ["road.friction_scale"])
    t.put(failed_row("p0001", {"road.friction_scale": 0.8}, "bad input\nsecond line"))
    t.put(
        row_from_summary(
            "p0000",
            {"road.friction_scale": 0.6},
            {"status": "diverged", "reason": "blew up", "results": {"a": 1.5}},
            2.0,
            "host:1",
        )
    )
    with open(tmp_path / "sweep.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["point"] for r in rows] == ["p0000", "p0001"]
    assert list(rows[0])[:7] == [
        "point",
        "status",
        "reason",
        "wall_time_s",
        "sim_time_s",
        "worker",
        "road.friction_scale",
    ]
    assert rows[0]["a"] == "1.5" and rows[1]["a"] == ""
    assert rows[1]["reason"] == "bad input"  # one line per cell
    assert set(SweepTable(tmp_path / "sweep.csv", []).read()) == {"p0000", "p0001"}
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_only_whole_uninterrupted_run_folders_count_as_done(tmp_path):
    def folder(name: str, status: str):
        d = tmp_path / name
        d.mkdir()
        (d / "summary.json").write_text(json.dumps({"format_version": FORMAT_VERSION, "status": status, "results": {}}))
        return d

    assert read_finished_summary(folder("p0000", "ok"))["status"] == "ok"
    assert read_finished_summary(folder("p0001", "diverged"))["status"] == "diverged"
    assert read_finished_summary(folder("p0002", "interrupted")) is None
    assert read_finished_summary(tmp_path / "p0003") is None
    (tmp_path / "p0004").mkdir()
    (tmp_path / "p0004" / "summary.json").write_text("{not json")
    assert read_finished_summary(tmp_path / "p0004") is None
