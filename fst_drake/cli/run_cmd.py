"""``fst-drake run SCENARIO``: simulate one event and write its run folder."""

from __future__ import annotations

import sys
from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser(
        "run",
        help="simulate a scenario and write a run folder",
        description="Simulate a scenario (an event file in scenarios/) on a vehicle and write "
        "timeseries.csv, summary.json, plots and the resolved inputs to a run folder.",
    )
    p.add_argument("scenario", type=Path, help="scenario YAML file, e.g. scenarios/static.yaml")
    p.add_argument("--vehicle", type=Path, default=None, help="vehicle folder (default: the built-in FST 05e)")
    p.add_argument("--out", type=Path, default=None, help="run folder to create (default: runs/<scenario>-<time>)")
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a scenario key, e.g. --set road.friction_scale=0.7, or a vehicle key as "
        "vehicle.PART.KEY=VALUE with PART one of front, rear, chassis, steering, materials, aero, "
        "powertrain, brakes, e.g. --set vehicle.front.anti_roll_bar.rate=200 or "
        "--set 'vehicle.rear.hardpoints.lower_outboard[2]=0.15' (repeatable)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument(
        "--graphviz",
        type=Path,
        default=None,
        metavar="FILE",
        help="also write the car's Drake diagram (systems and their named ports) as Graphviz DOT",
    )
    from fst_drake.viewer.options import add_view_arguments  # --view, --host, --port (no Drake import)

    add_view_arguments(p)
    p.set_defaults(func=_run)


def _print_times(run) -> None:
    """Where the command's time went (summary.json: command_time_s, time_split_s)."""
    s = run.settle
    if s is not None:
        where = {
            "disk": f"from the settle cache ({s.path})",
            "memory": "from this process's settle",
            "computed": f"computed in {s.seconds:.1f} s" + (f", cached in {s.path}" if s.path else ""),
        }
        print(f"settled car: {where.get(s.source, s.source)}")
    t = run.timings
    split = ", ".join(
        f"{k.replace('_', ' ')} {t.get(k, 0.0):.1f}"
        for k in ("startup", "settle", "channels_and_link_forces", "plots", "writing")
    )
    total = f"{run.command_time:.1f} s" if run.command_time is not None else "?"
    print(f"time: whole command {total}, simulation {run.wall_time:.1f} s (the rest in s: {split})")


def _run(args) -> int:
    from fst_drake.events.runner import run_scenario
    from fst_drake.output import RUNS_DIR, check_writable

    check_writable(args.out if args.out is not None else RUNS_DIR / "x")

    meshcat = extra = None
    if args.view:  # the car live in Meshcat while it is simulated (fst_drake.viewer.live)
        from fst_drake.viewer.live import open_live_view
        from fst_drake.viewer.live_overlay import live_overlay_extra

        meshcat = open_live_view(args.scenario, args.overrides, args.host, args.port)
        extra = live_overlay_extra(meshcat)  # links, coilovers, tire arrows and the CG trail, live
    folder, run = run_scenario(
        args.scenario,
        args.vehicle,
        args.out,
        args.overrides,
        progress=not args.quiet,
        meshcat=meshcat,
        extra=extra,
        started_at=getattr(args, "started_at", None),
        plot_helper=True,
    )
    if args.graphviz is not None:
        args.graphviz.write_text(run.cd.diagram.GetGraphvizString(max_depth=1))
        print(f"diagram: {args.graphviz}")
    from fst_drake.events.run_folder import RunFolder

    summary = RunFolder(folder).summary
    print(f"{summary['event']}: {summary['status']}" + (f" ({summary['reason']})" if summary["reason"] else ""))
    print(f"run folder: {folder}")
    print(
        f"simulated {summary['sim_time_s']:.2f} s in {summary['wall_time_s']:.1f} s "
        f"(real-time factor {summary['real_time_factor'] or 0:.2f}); the whole command "
        f"{summary['command_time_s']:.1f} s"
    )
    for w in summary.get("warnings", []):
        print(f"warning: {w}", file=sys.stderr)
    from fst_drake.events.result_format import result_lines

    for line in result_lines(summary.get("results", {})):
        print(line)
    _print_times(run)
    if meshcat is not None:  # the page turns into the run's replay, served until Ctrl-C
        from fst_drake.viewer.live import show_finished_run

        show_finished_run(meshcat, folder)
    if summary["status"] in ("diverged",):
        print(f"fst-drake: the run diverged: {summary['reason']}", file=sys.stderr)
        return 1
    if summary["status"] == "interrupted":
        return 130
    return 0
