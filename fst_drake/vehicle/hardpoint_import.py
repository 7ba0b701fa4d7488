"""A team's hardpoint table (CSV) into a suspension file, with the file's comments kept.

The table is what a team keeps from CAD or a kinematics tool: one row per
point, ``name, x, y, z``, the unit stated in the header (``x_mm`` / ``x [mm]``
/ ``x (mm)`` or the same with ``m``), ``#`` lines ignored. Names are matched
after lower-casing and turning every run of other characters into one space,
against this project's own names and the aliases in :data:`NAME_MAP`
(documented in ``docs/your-car.md``). ``rocker_axis`` is a direction; a table
gives it as a second point on the rocker's axis (``rocker axis point``), and
the direction from the rocker pivot to it is written.

Points are the LEFT corner's (y > 0). A table of the right corner (every y
<= 0) is mirrored, and the caller is told. The suspension file is edited as
text: only the numbers inside each point's brackets change, so every comment,
the alignment and the rest of the file stay as they were.
"""

from __future__ import annotations

import csv
import dataclasses as dc
import math
import re
from pathlib import Path

from fst_drake.errors import InputError
from fst_drake.vehicle.suspension_def import Hardpoints

# Aliases (normalised: lower case, words separated by one space) -> hardpoint.
# Common spellings of CAD trees, OptimumKinematics, Lotus SHARK/Suspension
# Analyser style point lists and FS team spreadsheets (LCA/UCA = lower/upper
# control arm, wishbone = A-arm).
NAME_MAP: dict[str, str] = {}


def _alias(target: str, *names: str) -> None:
    for n in names:
        NAME_MAP[n] = target


_alias(
    "lower_front_inboard",
    "lca front",
    "lca fore",
    "lca front inboard",
    "lower wishbone front pivot",
    "lower wishbone front",
    "lower a arm front",
    "lower aarm front",
    "lower control arm front",
    "front lower inboard",
    "lower front pivot",
    "lower wishbone front inner",
)
_alias(
    "lower_rear_inboard",
    "lca rear",
    "lca aft",
    "lca rear inboard",
    "lower wishbone rear pivot",
    "lower wishbone rear",
    "lower a arm rear",
    "lower aarm rear",
    "lower control arm rear",
    "rear lower inboard",
    "lower rear pivot",
    "lower wishbone rear inner",
)
_alias(
    "lower_outboard",
    "lca outer",
    "lca outboard",
    "lca upright",
    "lower ball joint",
    "lower balljoint",
    "lower wishbone outer ball joint",
    "lower wishbone outboard",
    "lower a arm outer",
    "lower upright",
    "lower wishbone upright",
)
_alias(
    "upper_front_inboard",
    "uca front",
    "uca fore",
    "uca front inboard",
    "upper wishbone front pivot",
    "upper wishbone front",
    "upper a arm front",
    "upper aarm front",
    "upper control arm front",
    "front upper inboard",
    "upper front pivot",
    "upper wishbone front inner",
)
_alias(
    "upper_rear_inboard",
    "uca rear",
    "uca aft",
    "uca rear inboard",
    "upper wishbone rear pivot",
    "upper wishbone rear",
    "upper a arm rear",
    "upper aarm rear",
    "upper control arm rear",
    "rear upper inboard",
    "upper rear pivot",
    "upper wishbone rear inner",
)
_alias(
    "upper_outboard",
    "uca outer",
    "uca outboard",
    "uca upright",
    "upper ball joint",
    "upper balljoint",
    "upper wishbone outer ball joint",
    "upper wishbone outboard",
    "upper a arm outer",
    "upper upright",
    "upper wishbone upright",
)
_alias(
    "steer_inboard",
    "tie rod inner",
    "tie rod inboard",
    "tie rod inner ball joint",
    "tie rod rack",
    "track rod inner",
    "toe link inner",
    "toe link inboard",
    "toe rod inner",
    "toe rod inboard",
    "toe link chassis",
    "steering rack end",
)
_alias(
    "steer_outboard",
    "tie rod outer",
    "tie rod outboard",
    "tie rod outer ball joint",
    "tie rod upright",
    "track rod outer",
    "toe link outer",
    "toe link outboard",
    "toe rod outer",
    "toe rod outboard",
    "toe link upright",
    "steering arm",
)
_alias(
    "pushrod_outboard",
    "pushrod outer",
    "pushrod outboard",
    "push rod outer",
    "push rod outboard",
    "pushrod upright",
    "pushrod wishbone",
    "push rod outer ball joint",
    "pullrod outer",
    "pullrod outboard",
    "pull rod outer",
    "pullrod upright",
    "pullrod wishbone",
    "pull rod outer ball joint",
)
_alias(
    "pushrod_inboard",
    "pushrod inner",
    "pushrod inboard",
    "push rod inner",
    "push rod inboard",
    "pushrod rocker",
    "push rod inner ball joint",
    "pullrod inner",
    "pullrod inboard",
    "pull rod inner",
    "pullrod rocker",
    "pull rod inner ball joint",
    "rocker pushrod",
    "rocker pullrod",
    "bellcrank pushrod",
)
_alias(
    "rocker_pivot",
    "rocker pivot",
    "rocker centre",
    "rocker center",
    "bellcrank pivot",
    "bell crank pivot",
    "rocker pivot point",
    "rocker axis point 1",
)
_alias(
    "rocker_axis",
    "rocker axis point",
    "rocker axis point 2",
    "rocker axis 2",
    "rocker axis end",
    "bellcrank axis point",
)
_alias(
    "coilover_rocker",
    "damper rocker",
    "damper to rocker",
    "shock rocker",
    "spring rocker",
    "coilover rocker",
    "damper outer",
    "rocker damper",
    "bellcrank damper",
    "shock outboard",
    "damper inboard rocker",
)
_alias(
    "coilover_chassis",
    "damper chassis",
    "damper to chassis",
    "shock chassis",
    "spring chassis",
    "coilover chassis",
    "damper inner",
    "damper body",
    "shock inboard",
    "damper mount",
)
_alias(
    "arb_droplink_rocker",
    "arb rocker",
    "arb link rocker",
    "drop link rocker",
    "droplink rocker",
    "arb drop link to rocker",
    "anti roll bar link rocker",
    "rocker arb",
)
_alias(
    "arb_droplink_bar",
    "arb bar",
    "arb link bar",
    "drop link bar",
    "droplink bar",
    "arb drop link to bar",
    "anti roll bar link arm",
    "arb arm end",
    "arb lever end",
)
_alias(
    "arb_bar_pivot",
    "arb pivot",
    "arb axis",
    "arb bar pivot",
    "anti roll bar pivot",
    "arb centre",
    "arb center",
    "arb bearing",
)
_alias(
    "wheel_center",
    "wheel centre",
    "wheel center",
    "hub centre",
    "hub center",
    "wheel centre point",
    "spindle",
    "axle centre",
    "axle center",
)

_POINT_NAMES = [f.name for f in dc.fields(Hardpoints)]
for _n in _POINT_NAMES:
    NAME_MAP.setdefault(_n.replace("_", " "), _n)

_UNIT = re.compile(r"^\s*([xyz])\s*(?:[_\s]*|\s*[\[(]\s*)(mm|m)\s*[\])]?\s*$", re.IGNORECASE)
_SCALE = {"mm": 1e-3, "m": 1.0}


def normalise(name: str) -> str:
    """Lower case, every run of non-alphanumerics one space, trimmed."""
    return re.sub(r"[^a-z0-9]+", " ", name.lower()).strip()


@dc.dataclass
class HardpointTable:
    """The points of a table, in metres, by hardpoint name (``rocker_axis`` a unit direction)."""

    points: dict[str, list[float]]
    unit: str
    mirrored: bool
    missing: list[str]


def read_table(path: Path) -> HardpointTable:
    """Read and map a hardpoint CSV (see the module docstring)."""
    path = Path(path)
    file = str(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise InputError(file, None, f"cannot be read ({exc.strerror})") from None
    rows = [
        r for r in csv.reader(line for line in text.splitlines() if line.strip() and not line.lstrip().startswith("#"))
    ]
    if not rows:
        raise InputError(file, None, "expected a header row (name, x_mm, y_mm, z_mm) and one row per point")
    header = [h.strip() for h in rows[0]]
    if len(header) < 4:
        raise InputError(
            file, "header", f"expected name, x, y, z columns with their unit (x_mm or x [m]), got {header}"
        )
    units = []
    for h in header[1:4]:
        m = _UNIT.match(h)
        if not m:
            raise InputError(
                file, "header", f"expected x, y, z columns with their unit stated (x_mm, x [mm], x_m, x (m)), got {h!r}"
            )
        units.append(m.group(2).lower())
    if len(set(units)) != 1:
        raise InputError(file, "header", f"expected one unit for x, y and z, got {units}")
    scale = _SCALE[units[0]]
    raw: dict[str, list[float]] = {}
    for i, row in enumerate(rows[1:], start=2):
        if len(row) < 4:
            raise InputError(file, f"row {i}", f"expected name, x, y, z, got {row}")
        key = normalise(row[0])
        target = NAME_MAP.get(key)
        if target is None:
            raise InputError(file, f"row {i}", f"unknown point name {row[0]!r} (see the name map in docs/your-car.md)")
        try:
            p = [float(v) * scale for v in row[1:4]]
        except ValueError:
            raise InputError(file, f"row {i}", f"expected three numbers in {units[0]}, got {row[1:4]}") from None
        if not all(math.isfinite(v) for v in p):
            raise InputError(file, f"row {i}", "expected finite numbers")
        if target in raw:
            raise InputError(file, f"row {i}", f"{row[0]!r} is {target}, which an earlier row already gave")
        raw[target] = p
    pts = list(raw.values())
    if len(pts) >= 3:
        # A corner's points span about 0.3-2 m (wishbone pivots to wheel centre;
        # the rear axle sits a wheelbase behind the origin): a unit slip shows here.
        span = max(math.dist(a, b) for a in pts for b in pts)
        if not 0.1 <= span <= 5.0:
            raise InputError(
                file,
                "header",
                f"expected the points of one corner (spanning 0.1-5 m), but they span "
                f"{span:.4g} m read as {units[0]}: is the unit in the header right?",
            )
    ys = [p[1] for k, p in raw.items() if k not in ("arb_bar_pivot",)]
    mirrored = bool(ys) and all(y <= 0.0 for y in ys)
    if mirrored:
        raw = {k: [p[0], -p[1], p[2]] for k, p in raw.items()}
    if "rocker_axis" in raw:
        if "rocker_pivot" not in raw:
            raise InputError(file, "rocker axis point", "expected the rocker pivot too (the axis runs from it)")
        d = [a - b for a, b in zip(raw["rocker_axis"], raw["rocker_pivot"])]
        n = math.sqrt(sum(v * v for v in d))
        if n < 1e-6:
            raise InputError(file, "rocker axis point", "coincides with the rocker pivot")
        raw["rocker_axis"] = [v / n for v in d]
    missing = [n for n in _POINT_NAMES if n not in raw]
    return HardpointTable(points=raw, unit=units[0], mirrored=mirrored, missing=missing)


def _number(v: float, min_decimals: int) -> str:
    """The shortest fixed-point text (at least ``min_decimals``) that gives v back to 1e-9."""
    for d in range(min_decimals, 10):
        if abs(round(v, d) - v) < 1e-9:
            break
    text = f"{v:.{d}f}"
    return "0." + "0" * d if text in ("-0." + "0" * d,) else text


def format_point(p: list[float], min_decimals: int = 3) -> str:
    """``[ x, y, z]`` in the suspension files' style (the first number sign-padded)."""
    first = _number(p[0], min_decimals)
    first = first if first.startswith("-") else " " + first
    return "[" + ", ".join([first] + [_number(v, min_decimals) for v in p[1:]]) + "]"


_LINE = re.compile(r"^(?P<lead>\s+)(?P<key>[a-z_]+):(?P<gap>\s*)\[(?P<nums>[^\]]*)\](?P<tail>.*)$")


def render_into(text: str, table: HardpointTable, file: str) -> tuple[str, list[str]]:
    """``text`` of a suspension file with the table's points written into its
    ``hardpoints:`` block; returns (new text, keys written)."""
    lines = text.splitlines(keepends=True)
    written = []
    inside = False
    for i, line in enumerate(lines):
        if re.match(r"^hardpoints:\s*(#.*)?$", line):
            inside = True
            continue
        if inside and line.strip() and not line[0].isspace() and not line.lstrip().startswith("#"):
            inside = False
        if not inside:
            continue
        body = line.rstrip("\r\n")
        m = _LINE.match(body)
        if m and m.group("key") in table.points:
            key = m.group("key")
            digits = 1 if key == "rocker_axis" else 3
            lines[i] = (
                f"{m.group('lead')}{key}:{m.group('gap')}{format_point(table.points[key], digits)}"
                f"{m.group('tail')}{line[len(body) :]}"
            )
            written.append(key)
    absent = sorted(set(table.points) - set(written))
    if absent:
        raise InputError(file, "hardpoints", f"has no line for {', '.join(absent)} to write the table's value into")
    return "".join(lines), written


def import_hardpoints(table_path: Path, vehicle_dir: Path, axle: str) -> tuple[HardpointTable, list[str], Path]:
    """Write the table into the vehicle's ``axle`` suspension file, if the car still loads.

    The edited car is loaded (every check of :func:`load_vehicle`) from a
    scratch copy first; only then is the file replaced, so a table that breaks
    the car leaves the file as it was. Returns (table, keys written, file).
    """
    import shutil
    import tempfile

    from fst_drake.vehicle.vehicle import VehicleFiles, load_vehicle
    from fst_drake.vehicle.yaml_io import load_typed

    if axle not in ("front", "rear"):
        raise InputError("--axle", None, f"expected front or rear, got {axle!r}")
    vehicle_dir = Path(vehicle_dir)
    top = vehicle_dir / "vehicle.yaml"
    if not top.is_file():
        raise InputError(str(vehicle_dir), None, "expected a vehicle folder containing vehicle.yaml")
    files = load_typed(top, VehicleFiles)
    target = vehicle_dir / getattr(files, axle)
    table = read_table(table_path)
    text, written = render_into(target.read_text(encoding="utf-8"), table, str(target))
    with tempfile.TemporaryDirectory() as tmp:
        scratch = Path(tmp) / "car"
        shutil.copytree(vehicle_dir, scratch)
        (scratch / getattr(files, axle)).write_text(text, encoding="utf-8")
        try:
            load_vehicle(scratch)
        except InputError as exc:
            raise InputError(str(target), exc.key, f"with {Path(table_path).name}'s points: {exc.message}") from None
    partial = target.with_name(target.name + ".partial")
    partial.write_text(text, encoding="utf-8")
    partial.replace(target)
    return table, written, target
