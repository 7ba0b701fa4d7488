"""``fst-drake lapsim``: the quasi-steady-state lap time of a car on a track; writes summary.json, lapsim.csv, plots."""

from __future__ import annotations

import time
from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser(
        "lapsim",
        help="quasi-steady-state point-mass lap time on a track (fast, for sweeps)",
        description="Plan the racing line (minimum curvature inside the edges, half the car's width plus "
        "0.5 m from each), compute the car's g-g-v envelope from its tires, aero, powertrain "
        "and brakes, and run the forward/backward passes: a flying lap on a closed track, a "
        "standing start on an open one. Writes summary.json (results.lap_time_s), lapsim.csv "
        "(distance, speed, ax, ay) and plots/ to a new folder.",
    )
    p.add_argument(
        "track",
        type=Path,
        help="track file (TUM CSV, FSDS/eufs cone CSV, fssim/PacSim YAML, USM-Lap JSON, fst-drake segments YAML)",
    )
    p.add_argument("--vehicle", type=Path, default=None, help="vehicle folder (default: the built-in FST 05e)")
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        help="folder to create (default: runs/lapsim-<track>-<time>); never overwritten",
    )
    p.add_argument(
        "--compare",
        type=Path,
        default=None,
        metavar="RUN",
        help="a multibody run folder of the same track: its speed against distance on the plot",
    )
    p.add_argument(
        "--standing-start",
        dest="standing",
        action="store_true",
        default=None,
        help="start from rest behind the start line (default: on open tracks only)",
    )
    p.add_argument("--flying", dest="standing", action="store_false", help="a flying lap")
    p.add_argument("--friction-scale", type=float, default=1.0, help="road friction relative to the tire fit")
    p.add_argument(
        "--no-plots", dest="plots", action="store_false", help="leave out plots/ (a quick lap, e.g. in a sweep)"
    )
    p.set_defaults(func=_run)


def _run(args) -> int:
    from fst_drake.cli.lapsim_folder import write_lapsim_folder
    from fst_drake.errors import InputError
    from fst_drake.lapsim.lap import plan_lap
    from fst_drake.tracks.readers import read_track
    from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle

    t0 = time.perf_counter()
    track = read_track(args.track)
    vehicle = load_vehicle(args.vehicle or DEFAULT_VEHICLE_DIR)
    if args.friction_scale <= 0:
        raise InputError(None, "--friction-scale", f"expected a positive number, got {args.friction_scale:g}")
    t1 = time.perf_counter()
    plan = plan_lap(track, vehicle, args.friction_scale, standing_start=args.standing)
    t2 = time.perf_counter()
    out = args.out or Path("runs") / f"lapsim-{Path(args.track).stem}-{time.strftime('%Y%m%d-%H%M%S')}"
    folder = write_lapsim_folder(
        plan,
        out,
        vehicle,
        compare=args.compare,
        timings={"read_s": t1 - t0, "plan_s": t2 - t1},
        draw_plots=args.plots,
    )
    start = "standing start" if plan.standing_start else "flying lap"
    print(
        f"{track.name}: {plan.lap_time_s:.3f} s ({start}, {plan.track.length:.1f} m of centre line, "
        f"racing line {plan.line.length:.1f} m, top speed {plan.profile.v.max() * 3.6:.1f} km/h)"
    )
    print(f"folder: {folder}")
    return 0
