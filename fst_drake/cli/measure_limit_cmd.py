"""``fst-drake measure-limit``: the car's own lateral limit at a few radii, written into its vehicle folder."""

from __future__ import annotations

from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser(
        "measure-limit",
        help="measure the car's lateral limit with the multibody car (the envelope the laps plan on)",
        description="Drive the multibody car round fixed radii with the speed raised slowly until it can no "
        "longer hold the circle (the lateral_limit event: ISO 4138's steady-state circle taken to the limit) "
        "and write what it held, against the computed envelope, to the vehicle folder's lateral_limit.yaml. "
        "The lap events and fst-drake lapsim then plan on the computed envelope with its lateral limit "
        "scaled to the measured one (while the car's files are the ones measured). About 20 s of "
        "computing a radius.",
    )
    p.add_argument("--vehicle", type=Path, default=None, help="vehicle folder (default: the built-in FST 05e)")
    p.add_argument(
        "--radii",
        default=None,
        help="radii to measure on, m, comma-separated (default: 8,15,30,50)",
    )
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        help="folder for the runs, one per radius (default: runs/measure-limit-<time>); never overwritten",
    )
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a setting of scenarios/lateral_limit.yaml for every radius, e.g. lateral_limit.settle_s=6",
    )
    p.add_argument(
        "--write",
        type=Path,
        default=None,
        metavar="FILE",
        help="write the measured limit here instead of the vehicle folder's lateral_limit.yaml",
    )
    p.set_defaults(func=_run)


def _run(args) -> int:
    from fst_drake.errors import InputError
    from fst_drake.events.lateral_limit import DEFAULT_RADII_M, measure
    from fst_drake.vehicle.lateral_limit_def import FILE_NAME, render
    from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR

    radii = DEFAULT_RADII_M
    if args.radii:
        try:
            radii = tuple(float(r) for r in args.radii.split(","))
        except ValueError:
            raise InputError(None, "--radii", f"expected radii in m separated by commas, got {args.radii!r}") from None
        if not radii or any(not r > 0 for r in radii):
            raise InputError(None, "--radii", f"expected positive radii, got {args.radii!r}")
    vdir = args.vehicle or DEFAULT_VEHICLE_DIR
    if any(o.startswith("vehicle.") for o in args.overrides):
        raise InputError(None, "--set", "expected scenario settings: the car measured is the vehicle folder's as it is")
    ll, _folders = measure(vdir, radii, args.out, overrides=args.overrides)
    target = args.write or Path(vdir) / FILE_NAME
    header = (
        "The car's lateral limit measured by its own multibody simulation: written by\n"
        "`fst-drake measure-limit`; do not edit. Measure again after changing the car: a car\n"
        "whose files differ from the hash below plans on the computed envelope. How: `method`."
    )
    target.write_text(render(ll, header))
    for p in ll.points:
        print(
            f"radius {p.radius_m:g} m: {p.lateral_limit_mps2 / 9.80665:.3f} g at {p.speed_mps:.2f} m/s "
            f"({p.ratio:.3f} of the computed {p.computed_mps2 / 9.80665:.3f} g)"
        )
    print(f"written: {target}")
    return 0
