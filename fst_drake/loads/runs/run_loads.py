"""``fst-drake loads``: load cases from run folders, written as tables and plots.

Writes to the output folder:

- ``load_cases.csv``: per link its largest tension and largest compression, each
  with the run, the time, the car's speed and accelerations then, and the four
  tires' forces then (ISO-W tire axes, as the run records them);
- ``governing_cases.csv``: the few instants that envelope every link
  (:func:`~fst_drake.loads.runs.envelopes.governing_cases`), with the extremes each covers;
- ``case_<name>.csv`` per governing case: the force at every hardpoint in
  vehicle coordinates (:func:`~fst_drake.loads.reports.case_tables.hardpoint_rows`);
- ``deformation.csv`` and ``wheel_deflection.csv``: each governing case's link
  stretches, stresses and safety factors, and the camber/toe change they make;
- ``plots/envelope_<corner>.png``.

A run is read a chunk of samples at a time (:mod:`fst_drake.loads.runs.envelopes`), and
of its other channels and its plant states only the samples the tables need: a long run's
memory stays that of a chunk.
"""

from __future__ import annotations

import dataclasses as dc
import math
import tempfile
from pathlib import Path

import numpy as np

from fst_drake.events.road_setup import run_folder_road
from fst_drake.events.run_folder import RunFolder
from fst_drake.loads.reports.case_tables import deformation_rows, hardpoint_rows, wheel_rows
from fst_drake.loads.reports.plots import envelope_plot
from fst_drake.loads.runs.envelopes import (
    LINK_COLUMNS,
    STATE_COLUMNS,
    TIRE_COLUMNS,
    GoverningCase,
    governing_cases,
    instant_case,
    link_extremes,
    run_peaks,
    spool,
)
from fst_drake.mechanics.deformation import corner_stiffnesses
from fst_drake.mechanics.pose import PoseReader
from fst_drake.output import write_csv
from fst_drake.plant.geometry import LINK_NAMES, all_corners, link_columns
from fst_drake.plant.layout import CORNERS


@dc.dataclass
class RunLoadsResult:
    runs: list[RunFolder]
    extremes: dict
    cases: list[GoverningCase]
    deformation: list[dict]
    wheels: list[dict]
    min_buckling: tuple[float, str, str]  # (SF, link, case)
    times: dict[tuple[int, int], float] = dc.field(default_factory=dict)  # (run, sample) -> time_s, of the instants


def _state_at(run: RunFolder, row: dict, prefix: str) -> dict:
    out = {f"{prefix}_run": run.name, f"{prefix}_time_s": float(row["time_s"])}
    for col in STATE_COLUMNS + tuple(TIRE_COLUMNS):
        out[f"{prefix}_{col}"] = float(row[col]) if col in row else math.nan
    return out


def analyse_runs(
    runs: list[RunFolder], out: Path, cover: float = 0.95, min_force_N: float = 100.0, plots: bool = True
) -> RunLoadsResult:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="fst-drake-loads-") as tmp:
        forces = spool(runs, Path(tmp))
        peaks = [run_peaks(src) for src in forces]  # one pass: the extremes and the plots' ranges
        extremes = link_extremes(runs, peaks=peaks)
        cases = governing_cases(runs, extremes, cover=cover, min_force_N=min_force_N, forces=forces)
    ranges = [(hi, lo) for hi, _, lo, _, _ in peaks]  # per run, every link's largest and smallest
    vehicle = runs[0].vehicle
    # The channels at the instants the tables name (the extremes and the cases), and the cases' states.
    wanted: dict[int, set[int]] = {}
    for d in extremes.values():
        for e in d.values():
            if e is not None:
                wanted.setdefault(e.run, set()).add(e.sample)
    for gc in cases:
        wanted.setdefault(gc.run, set()).add(gc.sample)
    rows_at = {r: runs[r].rows_at(ks) for r, ks in wanted.items()}
    states_at = {r: runs[r].states_at([gc.sample for gc in cases if gc.run == r]) for r in {gc.run for gc in cases}}
    times = {(r, k): row["time_s"] for r, rr in rows_at.items() for k, row in rr.items()}

    # load_cases.csv: one row per link.
    rows = []
    for ch in LINK_COLUMNS:
        corner, label = ch[:2], ch[3:-2]
        r = {"link": ch, "corner": corner, "name": label}
        for kind in ("tension", "compression"):
            e = extremes[ch][kind]
            r[f"{kind}_N"] = e.force_N if e is not None else 0.0
            if e is not None:
                r.update(_state_at(runs[e.run], rows_at[e.run][e.sample], kind))
        rows.append(r)
    cols = ["link", "corner", "name"]
    for kind in ("tension", "compression"):
        cols += [f"{kind}_N", f"{kind}_run", f"{kind}_time_s"] + [
            f"{kind}_{c}" for c in STATE_COLUMNS + tuple(TIRE_COLUMNS)
        ]
    write_csv(out / "load_cases.csv", rows, cols)

    # Governing instants.
    readers: dict[int, PoseReader] = {}
    grows, deform, wheels = [], [], []
    for gc in cases:
        run = runs[gc.run]
        if gc.run not in readers:
            readers[gc.run] = PoseReader(run.car, run_folder_road(run))
        row = rows_at[gc.run][gc.sample]
        cl = instant_case(run, readers[gc.run], gc.sample, gc.name, row=row, state=states_at[gc.run][gc.sample])
        write_csv(out / f"case_{gc.name}.csv", hardpoint_rows(cl))
        d = deformation_rows(run.vehicle, cl)
        w = wheel_rows(run.vehicle, cl)
        deform += d
        wheels += w
        g = {"case": gc.name, "run": run.name, "time_s": float(row["time_s"])}
        for col in STATE_COLUMNS + tuple(TIRE_COLUMNS):
            g[col] = float(row[col]) if col in row else math.nan
        g["covers"] = " ".join(f"{e.link[:-2]}:{'T' if e.kind == 'tension' else 'C'}" for e in gc.covers)
        g["min_buckling_sf"] = min((r["buckling_sf"] for r in d), default=math.inf)
        grows.append(g)
    write_csv(
        out / "governing_cases.csv",
        grows,
        ["case", "run", "time_s"] + list(STATE_COLUMNS) + TIRE_COLUMNS + ["min_buckling_sf", "covers"],
    )
    write_csv(out / "deformation.csv", deform)
    write_csv(out / "wheel_deflection.csv", wheels)

    # Buckling over the envelope (the worst compression of each link, not only the cases').
    geo = all_corners(vehicle)
    worst = (math.inf, "", "")
    euler = {}
    for c in CORNERS:
        ks = corner_stiffnesses(vehicle, geo[c])
        euler[c] = np.array([ks[n].euler_load() for n in LINK_NAMES])
        for j, ch in enumerate(link_columns(c)):
            e = extremes[ch]["compression"]
            if e is not None:
                sf = euler[c][j] / -e.force_N
                if sf < worst[0]:
                    worst = (sf, ch[:-2], f"{runs[e.run].name} t = {times[(e.run, e.sample)]:.2f} s")
    if plots:
        pdir = out / "plots"
        pdir.mkdir(exist_ok=True)
        for c in CORNERS:
            j = [LINK_COLUMNS.index(ch) for ch in link_columns(c)]
            per_run = [(run.name, hi[j], lo[j]) for run, (hi, lo) in zip(runs, ranges)]
            envelope_plot(pdir / f"envelope_{c}.png", c, per_run, euler[c])
    return RunLoadsResult(
        runs=runs,
        extremes=extremes,
        cases=cases,
        deformation=deform,
        wheels=wheels,
        min_buckling=worst,
        times=times,
    )


def summary_lines(res: RunLoadsResult) -> list[str]:
    """A short printed summary: the largest loads, the governing cases, the buckling margin."""
    lines = [f"{len(res.runs)} run(s): " + ", ".join(r.name for r in res.runs)]
    tens = [(e.force_N, ch) for ch, d in res.extremes.items() if (e := d["tension"]) is not None]
    comp = [(e.force_N, ch) for ch, d in res.extremes.items() if (e := d["compression"]) is not None]
    if tens:
        f, ch = max(tens)
        lines.append(f"largest tension:     {f:8.0f} N  {ch[:-2]}")
    if comp:
        f, ch = min(comp)
        lines.append(f"largest compression: {f:8.0f} N  {ch[:-2]}")
    lines.append(f"{len(res.cases)} governing case(s):")
    for gc in res.cases:
        run = res.runs[gc.run]
        t = res.times[(gc.run, gc.sample)] if (gc.run, gc.sample) in res.times else run.time[gc.sample]
        lines.append(f"  {gc.name}: {run.name} t = {t:.2f} s, covers {len(gc.covers)} extreme(s)")
    sf, link, where = res.min_buckling
    if math.isfinite(sf):
        lines.append(f"lowest buckling safety factor: {sf:.2f} ({link}, {where})")
    return lines
