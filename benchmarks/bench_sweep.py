"""Sweep throughput: the same points on N workers against 1 worker, for any scenario.

    python benchmarks/bench_sweep.py [--scenario scenarios/skidpad.yaml] [--points 4] [--workers 2]
                                     [--vary KEY=START:STOP] [--set KEY=VALUE ...] [--serial]
    python benchmarks/bench_sweep.py --lapsim [--points 40] [--workers 2]

The points are a grid of ``--points`` values over one key (default
``road.friction_scale=0.9:1.0``, which every event reads). Both runs go through
the same sweep machinery (``fst_drake.sweep.run.run_sweep`` on a local Dask
cluster), so both walls include starting the cluster and the workers' imports:
the throughput ratio (1-worker wall / N-worker wall) is what N workers buy. Each
worker process is held to one thread (``fst_drake.sweep.cluster.THREAD_LIMITS``).
``--serial`` adds the points run one after another in this process, imports
done (the best a plain loop can do). The results of both sweeps must be
identical (same code, same inputs, one thread each). ``--set duration=2`` makes
a quick run; the figures that matter are full runs. On a machine shared with
other work the ratio is bounded by the cores actually free: the load average
before and after is printed.

``--warm`` adds the same sweeps on clusters already started (their workers'
imports done, timed apart): the rate of a long sweep, which a short one's walls
understate by the start-up they share.

``--lapsim``: the QSS lap (``scenarios/lapsim.yaml``, the ``lapsim`` event: no
multibody car), 40 points by default with ``output.plots=false`` (a point is
about half a second of computing, so the per-task overhead of the sweep, the
scenario and car loaded and the run folder written, is part of what is
measured, as in a team's sweep of it).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def tree_hash() -> str:
    """Hash of the package's code and the built-in car: the serial and the swept points
    are only comparable if nobody edited either while the benchmark ran."""
    import hashlib

    h = hashlib.sha256()
    for p in sorted(
        [*(REPO / "fst_drake").rglob("*.py"), *(REPO / "models").rglob("*.*"), *(REPO / "scenarios").glob("*.yaml")]
    ):
        h.update(str(p).encode() + p.read_bytes())
    return h.hexdigest()


def differences(rows_a: dict, rows_b: dict) -> list[tuple]:
    """(point, key, a, b) wherever two sweeps' tables differ, but in the columns that time the run."""
    return [
        (p, k, rows_a[p].get(k), v)
        for p, row in rows_b.items()
        for k, v in row.items()
        if k not in ("point", "wall_time_s", "worker") and rows_a[p].get(k) != v
    ]


def warm_up(scenario: str) -> None:
    """In a worker: the imports a point needs (the runner, the scenario's event and what it imports)."""
    import fst_drake.events.runner  # noqa: F401
    from fst_drake.events.registry import get_event
    from fst_drake.vehicle.yaml_io import read_yaml

    get_event(read_yaml(Path(scenario))["event"])


def main() -> int:
    from fst_drake.sweep.design import point_name, point_overrides
    from fst_drake.sweep.run import run_sweep
    from fst_drake.sweep.spec import SweepDefinition
    from fst_drake.sweep.table import SweepTable
    from fst_drake.sweep.worker import run_point

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", type=Path, default=None, help="default scenarios/skidpad.yaml")
    ap.add_argument("--points", type=int, default=None, help="default 4 (--lapsim: 40)")
    ap.add_argument("--lapsim", action="store_true", help="the QSS lap event, scenarios/lapsim.yaml, plots off")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--vary", default="road.friction_scale=0.9:1.0", metavar="KEY=START:STOP")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--serial", action="store_true", help="also run the points one after another in this process")
    ap.add_argument(
        "--warm",
        action="store_true",
        help="also time the sweeps on clusters already started, their workers' imports done (a long sweep's rate)",
    )
    args = ap.parse_args()
    if args.scenario is None:
        args.scenario = REPO / "scenarios" / ("lapsim.yaml" if args.lapsim else "skidpad.yaml")
    if args.points is None:
        args.points = 40 if args.lapsim else 4
    if args.lapsim and not any(o.startswith("output.plots=") for o in args.overrides):
        args.overrides.append("output.plots=false")

    definition = SweepDefinition.build(args.scenario, None, [f"{args.vary}:{args.points}"], None, 0, args.overrides)
    from fst_drake.sweep.design import points as design_points

    pts = design_points(definition)
    print(f"scenario {args.scenario.name}, {len(pts)} points of {args.vary}, --set {' '.join(args.overrides) or '-'}")
    print(
        f"cores available: {len(os.sched_getaffinity(0))}, load average before: "
        f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}"
    )
    code_before = tree_hash()
    walls: dict[str, float] = {}
    tables: dict[str, dict] = {}
    started: dict[str, float] = {}
    client_cpu: dict[str, float] = {}  # this process's CPU in a warm sweep: the scheduler, the table
    with tempfile.TemporaryDirectory(prefix="bench-sweep-") as tmp:
        if args.serial:
            import fst_drake.events.runner  # noqa: F401  imports done before the clock starts

            t0 = time.perf_counter()
            rows = {}
            for i, params in enumerate(pts):
                name = point_name(i, len(pts))
                rows[name] = run_point(
                    definition.scenario,
                    definition.vehicle,
                    str(Path(tmp) / "serial" / name),
                    definition.overrides + point_overrides(params),
                    name,
                    params,
                )
            walls["one after another, this process"] = time.perf_counter() - t0
            bad = [r for r in rows.values() if r["status"] == "failed"]
            if bad:  # bad input: no point timing a sweep of it
                print(f"bench_sweep: {bad[0]['point']} failed: {bad[0]['reason']}", file=sys.stderr)
                return 2
        for n in (1, args.workers):
            label = f"sweep, {n} worker{'s' if n > 1 else ''}"
            t0 = time.perf_counter()
            outcome = run_sweep(definition, Path(tmp) / f"sweep{n}", workers=n, plots=False, progress=False)
            walls[label] = time.perf_counter() - t0
            tables[label] = SweepTable(Path(tmp) / f"sweep{n}" / "sweep.csv", definition.keys).read()
            if outcome.total != len(pts):
                print(f"bench_sweep: {label}: {outcome.total} of {len(pts)} points finished", file=sys.stderr)
                return 1
        if args.warm:
            from fst_drake.sweep.cluster import dask_client

            for n in (1, args.workers):
                label = f"warm workers, {n}"
                start_label = f"{n} worker{'s' if n > 1 else ''}"
                with dask_client(n) as client:
                    t0 = time.perf_counter()
                    client.run(warm_up, str(definition.scenario))  # every worker: its imports done
                    started[start_label] = time.perf_counter() - t0
                    t0, c0 = time.perf_counter(), time.process_time()
                    run_sweep(definition, Path(tmp) / f"warm{n}", client=client, plots=False, progress=False)
                    walls[label] = time.perf_counter() - t0
                    client_cpu[label] = time.process_time() - c0
                tables[label] = SweepTable(Path(tmp) / f"warm{n}" / "sweep.csv", definition.keys).read()

    if tree_hash() != code_before:
        print(
            "WARNING: fst_drake/, models/ or scenarios/ changed during the benchmark: the runs used "
            "different code; run it again"
        )
    (one, one_rows), (many, many_rows) = list(tables.items())[:2]
    differ = differences(one_rows, many_rows)
    for p, k, a, b in differ[:5]:
        print(f"  differs: {p} {k}: 1 worker {a!r}, {args.workers} workers {b!r}")
    statuses = sorted({r["status"] for r in one_rows.values()})
    print(
        f"statuses: {', '.join(statuses)}; results on {args.workers} workers identical to 1 worker: "
        f"{'yes' if not differ else 'NO'}"
    )
    print(f"{'':<34} {'wall [s]':>9} {'points/min':>11} {'per point [s]':>14}")
    for label, wall in walls.items():
        rows = tables.get(label)
        per_point = (sum(float(r["wall_time_s"]) for r in rows.values()) / len(pts)) if rows else wall / len(pts)
        print(f"{label:<34} {wall:9.1f} {60 * len(pts) / wall:11.2f} {per_point:14.2f}")
    print(
        f"throughput, {args.workers} workers / 1 worker: {walls[one] / walls[many]:.2f}x "
        f"(ideal {min(args.workers, len(pts))}x; each wall includes starting the cluster and the workers' imports)"
    )
    if args.warm:
        w1, wn = walls["warm workers, 1"], walls[f"warm workers, {args.workers}"]
        same = not differences(tables["warm workers, 1"], tables[f"warm workers, {args.workers}"])
        print(
            f"throughput on warm workers (cluster started and imports done first, in "
            f"{', '.join(f'{k} {v:.1f} s' for k, v in started.items())}), {args.workers} / 1: {w1 / wn:.2f}x; "
            f"results identical: {'yes' if same else 'NO'}"
        )
        print(
            "CPU of this process (client, scheduler, sweep.csv) in the warm sweeps: "
            + ", ".join(f"{k} {v:.1f} s ({1e3 * v / len(pts):.0f} ms a point)" for k, v in client_cpu.items())
        )
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return 0


if __name__ == "__main__":  # the local cluster's worker processes import this file: keep main guarded
    sys.exit(main())
