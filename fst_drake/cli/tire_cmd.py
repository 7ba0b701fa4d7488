"""``fst-drake tire``: evaluate, plot and summarise a .tir file.

- ``tire eval FILE.tir --input POINTS.csv --output OUT.csv [--tan-alpha]``:
  steady-state combined-slip forces and moments at the points of a CSV file
  (columns ``Fz_N, kappa, alpha_rad, gamma_rad, Vx_mps`` and optionally
  ``P_Pa``), in the file's own ISO-W axes. The output repeats the input columns
  and adds ``Fx_N, Fy_N, Mz_Nm, Mx_Nm, My_Nm``.
- ``tire plot FILE.tir [--out DIR]``: PNG curves.
- ``tire info FILE.tir``: format, dimensions, nominal load, peak friction.

Bad input (a malformed .tir, a CSV with a missing column or a bad number) is an
:class:`~fst_drake.errors.InputError`: one line naming the file, where, and
what is wrong; exit status 2.
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

import numpy as np

from fst_drake.errors import InputError

__all__ = ["register", "read_points", "write_points", "info_lines", "INPUT_COLUMNS", "OUTPUT_COLUMNS"]

INPUT_COLUMNS = ("Fz_N", "kappa", "alpha_rad", "gamma_rad", "Vx_mps")
OPTIONAL_COLUMNS = ("P_Pa",)
OUTPUT_COLUMNS = ("Fx_N", "Fy_N", "Mz_Nm", "Mx_Nm", "My_Nm")


def register(subparsers) -> None:
    """Add the ``tire`` sub-command and its ``eval``, ``plot`` and ``info`` actions."""
    parser = subparsers.add_parser(
        "tire",
        help="evaluate, plot and summarise .tir tire files",
        description="Magic Formula tire files (.tir): evaluate, plot, summarise.",
    )
    actions = parser.add_subparsers(dest="tire_action", metavar="ACTION")
    actions.required = True

    p_eval = actions.add_parser("eval", help="forces and moments at the points of a CSV file")
    p_eval.add_argument("tir", help=".tir file")
    p_eval.add_argument("--input", required=True, help="CSV with columns " + ", ".join(INPUT_COLUMNS) + " [, P_Pa]")
    p_eval.add_argument("--output", required=True, help="CSV to write")
    p_eval.add_argument(
        "--tan-alpha",
        action="store_true",
        help="use alpha* = tan(alpha), gamma* = sin(gamma) (use mode 121) instead of alpha, gamma",
    )
    p_eval.set_defaults(func=_cmd_eval)

    p_plot = actions.add_parser("plot", help="PNG curves of the tire")
    p_plot.add_argument("tir", help=".tir file")
    p_plot.add_argument("--out", default=None, help="output folder (default: runs/tire-<file stem>-<time>)")
    p_plot.set_defaults(func=_cmd_plot)

    p_info = actions.add_parser("info", help="format, dimensions, nominal load, peak friction")
    p_info.add_argument("tir", help=".tir file")
    p_info.set_defaults(func=_cmd_info)


# -- CSV in and out -----------------------------------------------------------------------------
def read_points(path: str | Path) -> dict[str, np.ndarray]:
    """Read an operating-point CSV; returns column name -> array (``P_Pa`` only if present)."""
    name = str(path)
    try:
        with open(path, newline="", encoding="utf-8-sig") as handle:
            rows = list(csv.reader(handle))
    except OSError as exc:
        raise InputError(name, None, f"cannot read the file: {exc.strerror or exc}") from None
    except UnicodeDecodeError:
        raise InputError(name, None, "not a text (UTF-8) CSV file") from None
    # Skip blank lines but remember line numbers for messages.
    numbered = [(i + 1, [c.strip() for c in r]) for i, r in enumerate(rows) if any(c.strip() for c in r)]
    if not numbered:
        raise InputError(name, "line 1", "empty file, expected a header " + ", ".join(INPUT_COLUMNS))
    header_line, header = numbered[0]
    missing = [c for c in INPUT_COLUMNS if c not in header]
    if missing:
        raise InputError(
            name,
            f"line {header_line}",
            f"missing column{'s' if len(missing) > 1 else ''} {', '.join(missing)} "
            f"(need {', '.join(INPUT_COLUMNS)} and optionally P_Pa)",
        )
    for col in header:
        if header.count(col) > 1:
            raise InputError(name, f"line {header_line}", f"column {col} appears twice")
    wanted = [c for c in INPUT_COLUMNS + OPTIONAL_COLUMNS if c in header]
    index = {c: header.index(c) for c in wanted}
    data: dict[str, list[float]] = {c: [] for c in wanted}
    if len(numbered) == 1:
        raise InputError(name, f"line {header_line}", "no data rows after the header")
    for row_no, (line, row) in enumerate(numbered[1:], start=1):
        if len(row) != len(header):
            raise InputError(name, f"row {row_no} (line {line})", f"expected {len(header)} values, got {len(row)}")
        for col in wanted:
            text = row[index[col]]
            try:
                value = float(text)
            except ValueError:
                raise InputError(
                    name, f"row {row_no} (line {line}), column {col}", f"expected a number, got {text!r}"
                ) from None
            if not math.isfinite(value):
                raise InputError(
                    name, f"row {row_no} (line {line}), column {col}", f"expected a finite number, got {text!r}"
                )
            if col == "Fz_N" and value < 0.0:
                raise InputError(
                    name,
                    f"row {row_no} (line {line}), column {col}",
                    f"expected a load >= 0 (N, compression positive), got {value:g}",
                )
            if col == "P_Pa" and value <= 0.0:
                raise InputError(
                    name, f"row {row_no} (line {line}), column {col}", f"expected a pressure > 0 Pa, got {value:g}"
                )
            data[col].append(value)
    return {c: np.array(v) for c, v in data.items()}


def write_points(path: str | Path, columns: dict[str, np.ndarray]) -> None:
    """Write columns (name -> array, in order) as a CSV with 12 significant digits."""
    names = list(columns)
    n = len(next(iter(columns.values())))
    try:
        with open(path, "w", newline="", encoding="utf-8") as handle:
            writer = csv.writer(handle)
            writer.writerow(names)
            for i in range(n):
                writer.writerow([f"{float(columns[c][i]):.12g}" for c in names])
    except OSError as exc:
        raise InputError(str(path), None, f"cannot write the file: {exc.strerror or exc}") from None


# -- the actions ------------------------------------------------------------------------------------
def _cmd_eval(args: argparse.Namespace) -> int:
    from fst_drake.tires.magic_formula import TireModel

    model = TireModel(args.tir, tan_alpha=args.tan_alpha)
    points = read_points(args.input)
    pressure = points.get("P_Pa", np.full_like(points["Fz_N"], model.pressure_Pa))
    out = model.evaluate(
        points["Fz_N"], points["kappa"], points["alpha_rad"], points["gamma_rad"], points["Vx_mps"], pressure
    )
    columns = {c: points[c] for c in INPUT_COLUMNS}
    columns["P_Pa"] = pressure
    columns.update({"Fx_N": out.Fx, "Fy_N": out.Fy, "Mz_Nm": out.Mz, "Mx_Nm": out.Mx, "My_Nm": out.My})
    write_points(args.output, columns)
    print(
        f"wrote {len(pressure)} points to {args.output} ({model.version}, "
        f"{'alpha* = tan(alpha), gamma* = sin(gamma)' if args.tan_alpha else 'alpha and gamma used directly'})"
    )
    return 0


def _cmd_plot(args: argparse.Namespace) -> int:
    from fst_drake.output import check_writable, default_output
    from fst_drake.tires.magic_formula import TireModel
    from fst_drake.tires.plots import plot_tire

    # Default under runs/ in the working directory: never next to the .tir, which may be in the package.
    out_dir = Path(args.out) if args.out else default_output(f"tire-{Path(args.tir).stem}")
    check_writable(out_dir)
    model = TireModel(args.tir)
    try:
        files = plot_tire(model, out_dir)
    except OSError as exc:
        raise InputError(str(out_dir), None, f"cannot write the plots: {exc.strerror or exc}") from None
    for f in files:
        print(f)
    return 0


def info_lines(path: str | Path) -> list[str]:
    """The ``tire info`` summary of a .tir file, as lines of text."""
    from fst_drake.tires.magic_formula import TireModel
    from fst_drake.tires.transient import SlipDynamics
    from fst_drake.tires.vertical import VerticalModel

    model = TireModel(path)
    c = model.c
    fz0 = c.FNOMIN
    peak = model.peak_friction(fz0)
    kya = float(model.cornering_stiffness(fz0))
    kxk = float(model.slip_stiffness(fz0))
    lines = [
        f"file:              {path}",
        f"format:            {model.version} (FITTYP {c.FITTYP}), fitted for the {c.tyreside} side",
        f"dimensions:        unloaded radius {c.R0:.4f} m, width {c.WIDTH:.4f} m, aspect ratio {c.ASPECT_RATIO:g}, "
        f"rim radius {c.RIM_RADIUS:.4f} m, rim width {c.RIM_WIDTH:.4f} m",
        f"nominal load:      FNOMIN = {fz0:g} N",
    ]
    if c.has_pressure:
        lines.append(f"pressure:          nominal {c.NOMPRES:g} Pa, inflation {c.INFLPRES:g} Pa")
    else:
        lines.append("pressure:          no pressure terms (MF 5.2 or no NOMPRES)")
    lines += [
        f"peak friction:     mu_x = {peak.mu_x:.3f} at kappa = {peak.kappa_at_peak:+.3f}, "
        f"mu_y = {peak.mu_y:.3f} at alpha = {math.degrees(peak.alpha_at_peak_rad):+.2f} deg (at FNOMIN, gamma = 0)",
        f"stiffness at Fz0:  slip Kxk = {kxk:.0f} N, cornering Kya = {kya:.0f} N/rad ({kya * math.pi / 180:.1f} N/deg)",
        f"speeds:            LONGVL = {c.LONGVL:g} m/s, VXLOW = {c.VXLOW:g} m/s",
    ]
    if c.VERTICAL_STIFFNESS > 0.0:
        vertical = VerticalModel(c, model.tir, model.pressure_Pa)
        slip = SlipDynamics(c, 1e-3, spin_inertia=1.0, mass=1.0, Kxk_nominal=kxk, Kya_nominal=kya)
        sk, sa, _, _ = slip.relaxation_lengths(fz0, kxk, kya)
        lines += [
            f"vertical:          stiffness {c.VERTICAL_STIFFNESS:g} N/m, loaded radius {vertical.loaded_radius(fz0):.4f} m "
            f"and effective rolling radius {vertical.effective_radius(fz0):.4f} m at FNOMIN",
            f"relaxation:        sigma_kappa = {sk:.3f} m, sigma_alpha = {sa:.3f} m at FNOMIN "
            f"({'from ' + slip.kind_x if slip.kind_x != 'fallback' else 'no data in the file: 0.4 R0'}, "
            f"{'from ' + slip.kind_y if slip.kind_y != 'fallback' else 'no data in the file: R0'})",
        ]
    else:
        lines.append("vertical:          no VERTICAL_STIFFNESS: the file can be evaluated but not simulated")
    ranges = c.range_text()
    if ranges:
        lines.append("ranges:            " + ", ".join(f"{k} {lo:g}..{hi:g}" for k, (lo, hi) in ranges.items()))
    return lines


def _cmd_info(args: argparse.Namespace) -> int:
    for line in info_lines(args.tir):
        print(line)
    return 0
