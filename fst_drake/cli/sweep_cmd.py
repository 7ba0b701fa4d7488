"""``fst-drake sweep SCENARIO --vary KEY=START:STOP:N ...``: a design study on Dask."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

EPILOG = """\
examples:
  fst-drake sweep scenarios/skidpad.yaml --vary vehicle.front.anti_roll_bar.rate=200:600:5 \\
      --vary vehicle.brakes.balance_front=0.55:0.7:4 --out runs/arb-x-balance
  fst-drake sweep scenarios/skidpad.yaml --sample 20 --vary road.friction_scale=0.6:1.0 \\
      --vary vehicle.rear.hardpoints.lower_outboard[2]=0.14:0.16 --workers 2
  fst-drake sweep scenarios/static.yaml --vary vehicle.powertrain.gearbox.ratio=3.5:4.5:3 \\
      --scheduler tcp://127.0.0.1:8786
  fst-drake sweep scenarios/lapsim.yaml --vary road.friction_scale=0.6:1.0:5 \\
      --vary vehicle.aero.cla_m2=1.5:3.5:5 --set output.plots=false
      the QSS lap (no multibody car, ~0.4 s a point); output.plots=false: no figures per point

Run the same command again with the same --out to continue a stopped sweep:
finished points are not run again. Each point is a run folder DIR/points/pNNNN;
DIR/sweep.csv has one row per point (parameters, status, flattened results).
"""


def register(sub) -> None:
    p = sub.add_parser(
        "sweep",
        help="run a parameter sweep (grid or Latin hypercube) on Dask",
        description="Run a scenario over a grid of --vary values (full factorial) or --sample N points\n"
        "of a Latin hypercube over their ranges, on a local Dask cluster or an existing one.\n"
        "Any key that --set accepts can be varied.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("scenario", type=Path, help="scenario YAML file, e.g. scenarios/skidpad.yaml")
    p.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="KEY=START:STOP:N",
        help="a varied key and its range: N values from START to STOP for a grid; with --sample, "
        "KEY=START:STOP (repeatable)",
    )
    p.add_argument(
        "--sample",
        type=int,
        default=None,
        metavar="N",
        help="N points of a Latin hypercube over the --vary ranges instead of a grid",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the Latin hypercube (default 0)")
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        metavar="DIR",
        help="sweep folder (default: runs/sweep-<scenario>-<time>); the same folder continues a sweep",
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--workers",
        type=int,
        default=None,
        metavar="N",
        help="worker processes of the local cluster (default: one per core)",
    )
    where.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="an existing Dask cluster's scheduler, e.g. tcp://127.0.0.1:8786 (its workers need "
        "fst-drake installed and the sweep folder at the same path)",
    )
    p.add_argument(
        "--vehicle", type=Path, default=None, metavar="DIR", help="vehicle folder (default: the built-in FST 05e)"
    )
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a fixed override for every point, as for fst-drake run (repeatable)",
    )
    p.add_argument(
        "--retries",
        type=int,
        default=None,
        metavar="N",
        help="extra attempts for a point whose task raised an error (default 2)",
    )
    p.add_argument("--no-plots", action="store_true", help="do not draw DIR/plots")
    p.add_argument(
        "--dashboard",
        action="store_true",
        help="serve the Dask dashboard of the local cluster on 127.0.0.1 (needs bokeh)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_run)


def _default_out(scenario: Path) -> Path:
    import time

    return Path("runs") / f"sweep-{scenario.stem}-{time.strftime('%Y%m%d-%H%M%S')}"


def _run(args) -> int:
    from fst_drake.errors import InputError
    from fst_drake.output import check_writable
    from fst_drake.sweep.run import DEFAULT_RETRIES, run_sweep
    from fst_drake.sweep.spec import SweepDefinition

    if args.retries is not None and args.retries < 0:
        raise InputError("--retries", str(args.retries), "expected 0 or more")
    if args.out is not None:
        check_writable(args.out)
    definition = SweepDefinition.build(args.scenario, args.vehicle, args.vary, args.sample, args.seed, args.overrides)
    out = check_writable(args.out if args.out is not None else _default_out(args.scenario))

    def log(msg: str) -> None:
        print(f"fst-drake sweep: {msg}", file=sys.stderr)

    outcome = run_sweep(
        definition,
        out,
        workers=args.workers,
        scheduler=args.scheduler,
        retries=DEFAULT_RETRIES if args.retries is None else args.retries,
        plots=not args.no_plots,
        progress=not args.quiet,
        dashboard=args.dashboard,
        log=log,
    )
    counts = ", ".join(f"{n} {s}" for s, n in sorted(outcome.statuses.items()))
    print(f"sweep: {outcome.total} points ({counts}); {outcome.ran} run now, {outcome.skipped} already done")
    print(f"sweep folder: {outcome.folder}")
    print(f"table: {outcome.folder / 'sweep.csv'}")
    if outcome.plots:
        print(f"plots: {outcome.folder / 'plots'} ({len(outcome.plots)} files)")
    for point, reason in outcome.failed[:10]:
        print(f"fst-drake: point {point} failed: {reason}", file=sys.stderr)
    if len(outcome.failed) > 10:
        print(f"fst-drake: ... and {len(outcome.failed) - 10} more failed points (see sweep.csv)", file=sys.stderr)
    return 1 if outcome.failed else 0
