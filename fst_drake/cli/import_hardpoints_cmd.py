"""``fst-drake import-hardpoints TABLE.csv --vehicle DIR --axle front|rear``: a team's table into the car."""

from __future__ import annotations

from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser(
        "import-hardpoints",
        help="write a hardpoint table (CSV from CAD or a kinematics tool) into a car",
        description="Read TABLE.csv (one row per point: name, x, y, z; the unit in the header as x_mm / x [mm] "
        "or x_m / x [m]; '#' lines ignored; names from CAD and kinematics tools mapped as "
        "docs/your-car.md lists) and write its points into the axle's suspension file of the vehicle "
        "folder, keeping every comment. The car must still load with the new points, or nothing is "
        "written. A right-corner table (every y <= 0) is mirrored to the left.",
    )
    p.add_argument(
        "table",
        type=Path,
        metavar="TABLE.csv",
        help="hardpoint table: name, x, y, z per row, the unit in the header (x_mm or x [m])",
    )
    p.add_argument("--vehicle", type=Path, required=True, help="vehicle folder to write into")
    p.add_argument(
        "--axle",
        choices=("front", "rear"),
        required=True,
        help="which axle's suspension file the table's points go into",
    )
    p.set_defaults(func=_run)


def _run(args) -> int:
    from fst_drake.vehicle.hardpoint_import import import_hardpoints

    table, written, target = import_hardpoints(args.table, args.vehicle, args.axle)
    note = " (a right-corner table, mirrored to the left)" if table.mirrored else ""
    print(f"{target}: {len(written)} points written from {args.table} in {table.unit}{note}")
    if table.missing:
        print(f"  kept as they were (not in the table): {', '.join(table.missing)}")
    return 0
