"""``fst-drake loads``, ``loadcase`` and ``compare``: suspension load cases and link deformation.

- ``loads RUN [RUN ...]``: link load envelopes of run folders, the governing
  instants and their hardpoint forces (:mod:`fst_drake.loads.runs.run_loads`);
- ``loadcase``: quasi-static cases from accelerations, one on the command line
  or a file of named cases (:mod:`fst_drake.loads.reports.loadcase_report`);
- ``compare RUN_A RUN_B``: two runs side by side (:mod:`fst_drake.loads.runs.compare`).

Output folders are never overwritten (as run folders).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser(
        "loads",
        help="link load envelopes and governing load cases from run folders",
        description="Largest tension and compression of every link over the runs, the few instants "
        "that envelope them (greedy set cover), each as hardpoint force vectors in "
        "vehicle coordinates, the links' deformation and safety factors, and plots.",
    )
    p.add_argument("runs", type=Path, nargs="+", metavar="RUN_FOLDER", help="run folders written by fst-drake run")
    p.add_argument("--out", type=Path, default=None, help="output folder (default: runs/loads-<time>)")
    p.add_argument(
        "--cover",
        type=float,
        default=0.95,
        help="an instant covers a link's extreme at this fraction of it (default 0.95; 1 = exact)",
    )
    p.add_argument("--min-force", type=float, default=100.0, help="extremes below this (N) need no case (default 100)")
    p.add_argument(
        "--allow-incomplete",
        action="store_true",
        help="use runs that diverged or were interrupted (their last loads are not a result)",
    )
    p.add_argument("--no-plots", action="store_true", help="write the tables only, no plots/")
    p.set_defaults(func=_loads)

    q = sub.add_parser(
        "loadcase",
        help="quasi-static suspension load cases from accelerations",
        description="Contact-patch forces from weight transfer, aero and tire limits, then every link "
        "force from each upright's 6x6 statics at design, the links' stretch, stress and "
        "buckling, and the camber/toe change they make.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="examples:\n"
        "  fst-drake loadcase --cases models/fst05e/load_cases.yaml --out runs/design-loads\n"
        "      every named case of the file (static, bump, cornering, braking, ...)\n"
        "  fst-drake loadcase --ax -1.5 --speed 20 --name braking_1g5\n"
        "      one case: 1.5 g braking at 20 m/s (aero included)\n"
        "  fst-drake loadcase --ay 1.4 --speed 15 --az 1.0 --name left_1g4\n"
        "      a steady left-hand turn at 1.4 g, solved for steer and pose",
    )
    q.add_argument(
        "--cases", type=Path, default=None, help="YAML file of named cases (e.g. models/fst05e/load_cases.yaml)"
    )
    q.add_argument("--ax", type=float, default=0.0, help="longitudinal acceleration, g, + forward (braking < 0)")
    q.add_argument("--ay", type=float, default=0.0, help="lateral acceleration, g, + left")
    q.add_argument(
        "--az", type=float, default=1.0, help="vertical load factor, g: 1 = the car's weight, 3 = a 3 g bump"
    )
    q.add_argument("--speed", type=float, default=0.0, help="speed for the aero, m/s")
    q.add_argument("--name", default="case", help="name of the command-line case (default: case)")
    q.add_argument("--no-tire-limit", action="store_true", help="do not cap tire forces at the friction ellipse")
    q.add_argument("--vehicle", type=Path, default=None, help="vehicle folder (default: the built-in FST 05e)")
    q.add_argument(
        "--front-roll-share",
        type=float,
        default=None,
        help="front share of the roll stiffness (default: from the car's springs, bars and tires)",
    )
    q.add_argument(
        "--drive-reaction",
        choices=("chassis", "upright"),
        default="chassis",
        help="who reacts the rear driveshaft torque: chassis (inboard motors, default) or upright",
    )
    q.add_argument(
        "--radius", type=float, default=None, help="turn radius of the command-line case, m (default: v^2 / |ay|)"
    )
    q.add_argument(
        "--steering-wheel-deg",
        type=float,
        default=None,
        help="steering-wheel angle of the command-line case, deg, + left (measured, optional): the steady "
        "turn's starting point, which picks its solution (before or past the front tires' peak)",
    )
    q.add_argument(
        "--method",
        choices=("steady_turn", "design"),
        default="steady_turn",
        help="steady_turn (default): turns solved for steer, pose and the tires' forces in the wheels' "
        "axes; design: the classic method, lines at design, forces in vehicle axes",
    )
    q.add_argument("--out", type=Path, default=None, help="output folder (default: runs/loadcase-<time>)")
    q.add_argument("--no-plots", action="store_true", help="write the tables only, no plots/")
    q.set_defaults(func=_loadcase)

    c = sub.add_parser(
        "compare",
        help="two runs side by side (e.g. rigid against compliant links)",
        description="Event results and the differences in camber, toe, tire forces and link loads, "
        "B interpolated onto A's time (or distance travelled), as CSV tables and plots.",
    )
    c.add_argument(
        "run_a",
        type=Path,
        metavar="RUN_A",
        help="the reference run folder (written by fst-drake run); differences are B - A, on A's samples",
    )
    c.add_argument(
        "run_b",
        type=Path,
        metavar="RUN_B",
        help="the run folder compared with it, e.g. the same scenario with --set compliant_links=false",
    )
    c.add_argument("--by", choices=("time", "distance"), default="time", help="common base (default: time)")
    c.add_argument(
        "--window",
        type=float,
        nargs=2,
        default=None,
        metavar=("T0", "T1"),
        help="summarise over A's time window only (e.g. a steady part of the event)",
    )
    c.add_argument("--out", type=Path, default=None, help="output folder (default: runs/compare-<time>)")
    c.add_argument("--allow-incomplete", action="store_true", help="compare runs that diverged or were interrupted")
    c.add_argument("--no-plots", action="store_true", help="write the tables only, no plots/")
    c.set_defaults(func=_compare)


def _out_folder(out: Path | None, kind: str) -> Path:
    """The output folder (default ``runs/<kind>-<time>``), checked before any work: new and writable."""
    from fst_drake.errors import InputError
    from fst_drake.output import check_writable, default_output

    out = Path(out) if out is not None else default_output(kind)
    if out.exists():
        raise InputError(out, None, "already exists; choose another --out (results are never overwritten)")
    return check_writable(out)


def _loads(args) -> int:
    import sys

    from fst_drake.errors import InputError
    from fst_drake.events.run_folder import RunFolder
    from fst_drake.loads.runs.run_loads import analyse_runs, summary_lines

    if not 0.0 < args.cover <= 1.0:
        raise InputError("--cover", None, f"expected a fraction in (0, 1], got {args.cover}")
    out = _out_folder(args.out, "loads")
    runs = []
    for path in args.runs:
        run = RunFolder(path)
        run.require_car("give link loads")
        run.require_complete(args.allow_incomplete)
        status = run.status
        if status != "ok":
            print(f"fst-drake: note: {path} ended '{status}' ({run.summary.get('reason', '')})", file=sys.stderr)
        runs.append(run)
    if not runs:
        raise InputError(args.runs[0], None, "no usable run folder")
    res = analyse_runs(runs, out, cover=args.cover, min_force_N=args.min_force, plots=not args.no_plots)
    for line in summary_lines(res):
        print(line)
    print(f"written to {out}")
    return 0


def _loadcase(args) -> int:
    from fst_drake.errors import InputError
    from fst_drake.loads.cases.load_case_file import LoadCaseDef, load_cases
    from fst_drake.loads.reports.loadcase_report import run_cases, summary_lines
    from fst_drake.vehicle.vehicle import load_vehicle

    out = _out_folder(args.out, "loadcase")
    if args.cases is not None:
        cases = load_cases(args.cases)
        if args.no_tire_limit:
            for c in cases.values():
                c.tire_limit = False
    else:
        if not args.az > 0.0:
            raise InputError("--az", None, f"expected a vertical load factor > 0 (1 = the car's weight), got {args.az}")
        if args.speed < 0.0:
            raise InputError("--speed", None, f"expected a speed >= 0 in m/s, got {args.speed}")
        cases = {
            args.name: LoadCaseDef(
                ax_g=args.ax,
                ay_g=args.ay,
                az_g=args.az,
                speed_mps=args.speed,
                tire_limit=not args.no_tire_limit,
                radius_m=args.radius or 0.0,
                steering_wheel_deg=args.steering_wheel_deg,
            )
        }
    if args.front_roll_share is not None and not 0.0 < args.front_roll_share < 1.0:
        raise InputError("--front-roll-share", None, f"expected a fraction in (0, 1), got {args.front_roll_share}")
    vehicle = load_vehicle(args.vehicle)
    qs, results, deform, wheels = run_cases(
        vehicle, cases, out, args.front_roll_share, args.drive_reaction, plots=not args.no_plots, method=args.method
    )
    for line in summary_lines(results, deform, wheels):
        print(line)
    for r in results:
        if getattr(r, "note", ""):
            print(f"fst-drake: note: case {r.name}: {r.note}", file=sys.stderr)
    print(f"front roll stiffness share {qs.transfer.front_roll_share:.3f}; written to {out}")
    return 0


def _compare(args) -> int:
    from fst_drake.events.run_folder import RunFolder
    from fst_drake.loads.runs.compare import compare_runs, summary_lines, write_comparison

    out = _out_folder(args.out, "compare")
    a, b = RunFolder(args.run_a), RunFolder(args.run_b)
    for run in (a, b):
        run.require_car("compare")
        run.require_complete(args.allow_incomplete)
    from fst_drake.loads.runs.compare import event_mismatch

    warning = event_mismatch(a, b)
    if warning:
        print(f"fst-drake: warning: {warning}", file=sys.stderr)
    cmp = compare_runs(a, b, by=args.by)
    summary = write_comparison(cmp, out, tuple(args.window) if args.window else None, plots=not args.no_plots)
    for line in summary_lines(cmp, summary):
        print(line)
    print(f"written to {out}")
    return 0
