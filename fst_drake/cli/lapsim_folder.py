"""``fst-drake lapsim``'s output folder: summary.json, lapsim.csv, plots/ (written as NAME.partial, then renamed)."""

from __future__ import annotations

import time
from pathlib import Path

from fst_drake.events import run_folder
from fst_drake.events.lapsim import qss_plots, qss_results
from fst_drake.lapsim.lap import LapPlan, centre_distance
from fst_drake.output import write_columns, write_json


def write_lapsim_folder(
    plan: LapPlan,
    out: Path,
    vehicle,
    compare: Path | None = None,
    timings: dict | None = None,
    draw_plots: bool = True,
) -> Path:
    """Write the folder; ``compare`` a multibody run of the same track (its speed against distance on the plot).
    ``draw_plots=False`` leaves out plots/ (and matplotlib: a sweep's quick lap)."""
    other = None
    if compare is not None:
        other = run_folder.RunFolder(compare)
        other.require_complete()
        if not other.has("track_distance_m"):
            from fst_drake.errors import InputError

            raise InputError(
                compare, "timeseries.csv", "expected a lap event's run (a track_distance_m channel), got none"
            )
    partial = run_folder.begin(Path(out))
    p = plan.profile
    d = centre_distance(plan, p.s)
    write_columns(
        partial / "lapsim.csv",
        {
            "distance_m": d,
            "line_s_m": p.s,
            "speed_mps": p.v,
            "ax_mps2": p.ax,
            "ay_mps2": p.ay,
            "time_s": p.t,
            "corner_limit_mps": p.v_corner,
        },
    )
    results = qss_results(plan)
    if other is not None:
        mb = other.results
        mb_lap = mb.get("best_lap_s")
        results["compare_run"] = str(compare)
        results["compare_lap_s"] = mb_lap
        results["compare_ratio"] = (mb_lap / plan.lap_time_s) if mb_lap else None
    summary = {
        "command": "lapsim",
        "track": plan.track.source,
        "track_name": plan.track.name,
        "vehicle": str(vehicle.folder),
        "results": results,
        "method": {
            "racing_line": plan.line.method,
            "envelope": plan.envelope.source,
            "envelope_lateral_limit": plan.envelope.lateral,
            "solver": "quasi-steady-state point mass, forward/backward passes",
        },
        "time_split_s": timings or {},
        "written": time.strftime("%Y-%m-%dT%H:%M:%S"),
    }
    if draw_plots:
        qss_plots(plan, partial / "plots", other, results)
    write_json(partial / "summary.json", summary)
    return run_folder.finish(partial, Path(out), "ok")
