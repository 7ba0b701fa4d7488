"""Sweeps on a real local Dask cluster (two worker processes, shut down by each sweep).

Short static settles (duration 0.3 s, about a second each) keep these quick;
the simulation is deterministic, so a point run by a worker and the same point
run here give the same numbers.
"""

from __future__ import annotations

import csv
import json
import shutil
import time
from pathlib import Path

import pytest

from fst_drake.cli.main import main
from fst_drake.sweep.rows import BASE_COLUMNS, flatten
from fst_drake.sweep.worker import TEST_KILL_ENV
from tests.conftest import SCENARIOS

pytestmark = pytest.mark.slow

STATIC = SCENARIOS / "static.yaml"
VARY = ["--vary", "vehicle.front.coilover.spring.rate=50000:70000:2", "--vary", "vehicle.chassis.driver.mass=65:85:2"]
# A short static run as the cheapest simulation: the loose tolerance ends it "settled" at 0.3 s (a
# static run still moving at its end is diverged, issue 13 item 8), which is not what these tests test.
FIXED = ["--set", "duration=0.3", "--set", "static.min_time=0.3", "--set", "static.settle_speed_tol=1000"]


def sweep(out: Path, *extra: str, vary=VARY) -> int:
    return main(["sweep", str(STATIC), *vary, *FIXED, "--out", str(out), "--quiet", *extra])


def table(out: Path) -> dict[str, dict[str, str]]:
    with open(out / "sweep.csv", newline="") as f:
        return {r["point"]: r for r in csv.DictReader(f)}


def drop_row(out: Path, point: str) -> None:
    with open(out / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    with open(out / "sweep.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(r for r in rows if r["point"] != point)


@pytest.fixture(scope="module")
def swept(tmp_path_factory) -> Path:
    """A 2 x 2 grid on two workers, with plots."""
    out = tmp_path_factory.mktemp("sweep") / "grid"
    assert sweep(out, "--workers", "2") == 0
    return out


def test_two_workers_give_the_results_of_the_points_run_one_by_one(swept, tmp_path):
    from fst_drake.events.runner import run_scenario

    rows = table(swept)
    points = json.loads((swept / "sweep.json").read_text())["points"]
    assert sorted(rows) == [p["point"] for p in points] == ["p0000", "p0001", "p0002", "p0003"]
    assert len({rows[p]["worker"] for p in rows}) == 2  # both workers took points
    for p in points:
        row = rows[p["point"]]
        overrides = [FIXED[i] for i in range(1, len(FIXED), 2)] + [f"{k}={v:g}" for k, v in p["params"].items()]
        folder, run = run_scenario(STATIC, None, tmp_path / p["point"], overrides, progress=False)
        assert row["status"] == run.status == "ok"
        expected = flatten(json.loads((folder / "summary.json").read_text())["results"])
        got = {k: v for k, v in row.items() if k not in BASE_COLUMNS and k not in p["params"]}
        assert set(got) == set(expected)
        for k, v in expected.items():
            assert got[k] == str(v), k  # same numbers to the last digit
    assert (swept / "plots" / "total_load_N.png").is_file()
    # Parameters that matter: a heavier driver loads the wheels more.
    assert float(rows["p0001"]["total_load_N"]) > float(rows["p0000"]["total_load_N"])


def test_a_resumed_sweep_runs_only_the_points_not_done(swept, tmp_path, capsys):
    out = tmp_path / "grid"
    shutil.copytree(swept, out)
    before = table(out)
    mtime = {p: (out / "points" / p / "summary.json").stat().st_mtime_ns for p in before}
    shutil.rmtree(out / "points" / "p0002")  # deleted: run again
    drop_row(out, "p0002")
    (out / "points" / "p0001").rename(out / "points" / "p0001.partial")  # half-written: run again
    drop_row(out, "p0001")
    drop_row(out, "p0003")  # row lost, folder whole: rebuilt
    capsys.readouterr()
    t0 = time.time_ns()
    assert sweep(out, "--workers", "2", "--no-plots") == 0
    assert "2 run now, 2 already done" in capsys.readouterr().out
    after = table(out)
    assert sorted(after) == sorted(before)
    for p in ("p0000", "p0003"):
        assert (out / "points" / p / "summary.json").stat().st_mtime_ns == mtime[p]
    for p in ("p0001", "p0002"):
        assert (out / "points" / p / "summary.json").stat().st_mtime_ns > t0
    assert not (out / "points" / "p0001.partial").exists()
    assert after["p0000"] == before["p0000"]
    for p in before:
        assert after[p]["total_load_N"] == before[p]["total_load_N"]
    # Nothing left to do: no cluster, nothing run.
    assert sweep(out, "--no-plots") == 0
    assert "0 run now, 4 already done" in capsys.readouterr().out


def test_a_worker_killed_mid_point_is_run_again_and_nothing_is_lost(tmp_path, monkeypatch):
    out = tmp_path / "killed"
    # Test-only hook (fst_drake.sweep.worker): the worker running p0001 dies
    # with os._exit(1) half-way through that point, once.
    monkeypatch.setenv(TEST_KILL_ENV, "1")
    assert sweep(out, "--workers", "2", "--no-plots", vary=["--vary", "vehicle.chassis.driver.mass=65:85:3"]) == 0
    assert (out / "points" / "p0001.test-killed").exists()  # it did die
    rows = table(out)
    assert sorted(rows) == ["p0000", "p0001", "p0002"]
    assert {r["status"] for r in rows.values()} == {"ok"}
    assert not list((out / "points").glob("*.partial"))


def test_a_point_that_kills_every_worker_is_recorded_failed_then_rerun_on_restart(tmp_path, monkeypatch, capsys):
    import dask

    out = tmp_path / "always"
    vary = ["--vary", "vehicle.chassis.driver.mass=65:85:2"]
    monkeypatch.setenv(TEST_KILL_ENV, "1:always")
    # No second chance for a task whose worker died: one death is a KilledWorker.
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        assert sweep(out, "--workers", "2", "--no-plots", vary=vary) == 1
    rows = table(out)
    assert rows["p0000"]["status"] == "ok"
    assert rows["p0001"]["status"] == "failed"
    assert "worker process died" in rows["p0001"]["reason"]
    assert "point p0001 failed: the worker process died" in capsys.readouterr().err
    assert (out / "points" / "p0001.partial").is_dir()  # it died mid-run, leaving a half-written folder
    monkeypatch.delenv(TEST_KILL_ENV)
    assert sweep(out, "--workers", "2", "--no-plots", vary=vary) == 0
    assert "1 run now, 1 already done" in capsys.readouterr().out
    assert table(out)["p0001"]["status"] == "ok"
    assert not (out / "points" / "p0001.partial").exists()


def test_a_latin_hypercube_on_an_existing_cluster_by_its_scheduler_address(tmp_path):
    import logging

    from distributed import Client, LocalCluster

    out = tmp_path / "lhs"
    with LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
        scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
        silence_logs=logging.ERROR,
    ) as cluster:
        assert (
            sweep(
                out,
                "--scheduler",
                cluster.scheduler_address,
                "--sample",
                "3",
                "--no-plots",
                vary=["--vary", "vehicle.chassis.driver.mass=65:85"],
            )
            == 0
        )
        with Client(cluster) as c:  # someone else's cluster: still up after the sweep
            assert len(c.scheduler_info()["workers"]) == 2
    rows = table(out)
    assert [r["status"] for r in rows.values()] == ["ok"] * 3
    masses = sorted(float(r["vehicle.chassis.driver.mass"]) for r in rows.values())
    assert [int((m - 65) / (20 / 3)) for m in masses] == [0, 1, 2]  # one sample per stratum
    definition = json.loads((out / "sweep.json").read_text())["definition"]
    assert definition["sample"] == 3 and definition["seed"] == 0
