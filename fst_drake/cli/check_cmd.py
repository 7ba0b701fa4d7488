"""``fst-drake check --vehicle DIR``: validate a car and print what an engineer checks first."""

from __future__ import annotations

from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser(
        "check",
        help="validate a car and print its masses, rates, roll centres, links and warnings",
        description="Load a vehicle folder (every file's schema and physical checks) and measure it on a short "
        "K&C programme: masses and CG, axle loads, wheel rates and ride frequencies, roll stiffness "
        "distribution, roll centres, link stiffnesses and buckling loads, steering ratio. Values "
        "outside what FS cars use are listed as warnings. Exit status 0 even with warnings; 2 for a "
        "file that cannot be loaded.",
    )
    p.add_argument("--vehicle", type=Path, default=None, help="vehicle folder (default: the built-in FST 05e)")
    p.set_defaults(func=_run)


def _run(args) -> int:
    from fst_drake.kc.check import check_vehicle
    from fst_drake.vehicle.vehicle import load_vehicle

    report = check_vehicle(load_vehicle(args.vehicle))
    print("\n".join(report.lines()))
    return 0
