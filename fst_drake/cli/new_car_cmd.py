"""``fst-drake new-car DIR [--from fst05e|ev4wd]``: a copy of a built-in car, comments kept, to edit."""

from __future__ import annotations

from pathlib import Path


def register(sub) -> None:
    from fst_drake.vehicle.new_car import BUILT_IN

    p = sub.add_parser(
        "new-car",
        help="start a car of your own from a copy of a built-in one",
        description="Copy a built-in car's folder (every file with its comments: the sources and reasoning "
        "behind each number) to DIR, ready to edit; its name in vehicle.yaml becomes DIR's. "
        "DIR must not exist.",
    )
    p.add_argument("dir", type=Path, metavar="DIR", help="folder to create")
    p.add_argument(
        "--from",
        dest="source",
        choices=sorted(BUILT_IN),
        default="fst05e",
        help="the car to start from: fst05e (RWD, inboard motors, pushrods) or ev4wd (4WD hub motors, "
        "pullrod rear, heave spring, aero map); default fst05e",
    )
    p.set_defaults(func=_run)


def _run(args) -> int:
    from fst_drake.vehicle.new_car import new_car

    folder = new_car(args.dir, args.source)
    print(f"new car: {folder} (a copy of {args.source}); edit its files, then: fst-drake check --vehicle {folder}")
    return 0
