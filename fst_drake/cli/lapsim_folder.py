"""``fst-drake lapsim``'s output folder: summary.json, lapsim.csv, plots/ (written as NAME.partial, then renamed)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from fst_drake.events import run_folder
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
    results = {
        "lap_time_s": plan.lap_time_s,
        "standing_start": plan.standing_start,
        "track_length_m": plan.track.length,
        "racing_line_length_m": plan.line.length,
        "max_speed_kmh": float(np.max(p.v) * 3.6),
        "mean_speed_kmh": float(
            (plan.finish_line_s - plan.start_line_s if not plan.track.closed else plan.line.length)
            / plan.lap_time_s
            * 3.6
        ),
        "max_lateral_g": float(np.max(np.abs(p.ay)) / 9.80665),
    }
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
        _plots(plan, partial / "plots", other, results, d)
    write_json(partial / "summary.json", summary)
    return run_folder.finish(partial, Path(out), "ok")


def _plots(plan: LapPlan, pl: Path, other, results: dict, d: np.ndarray) -> None:
    from fst_drake.lapsim import plots

    p = plan.profile
    pl.mkdir()
    title = f"{plan.track.name}: QSS lap {plan.lap_time_s:.2f} s"
    xy = plan.line.points
    if plan.line.closed:
        v_pts = np.interp(plan.line.s, p.s, p.v)
    else:
        v_pts = np.interp(plan.line.s, p.s, p.v, left=np.nan)
    plots.track_map(pl / "track_speed.png", plan.track, xy, xy, np.nan_to_num(v_pts), title)
    curves = [("QSS point mass", d, p.v)]
    if other is not None and results.get("compare_lap_s"):
        title += f", multibody {results['compare_lap_s']:.2f} s ({results['compare_ratio']:.3f} x)"
    if other is not None:
        ch = other.channels
        curves.append((f"multibody ({other.name})", ch["track_distance_m"], ch["speed_mps"]))
    plots.speed_distance(pl / "speed_distance.png", curves, title, limit=(d, p.v_corner))
    plots.gg_envelope(pl / "gg_envelope.png", plan.envelope, [("QSS lap", p.ay, p.ax)], title)
