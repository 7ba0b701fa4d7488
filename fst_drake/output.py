"""Writing results: where they go, JSON, CSV and figures, each one way for the whole package.

Every command that writes checks its output location with :func:`check_writable`
before it starts its work, so an unwritable ``--out`` is one line and exit status 2
at once, not a traceback after the work. Default outputs go under ``runs/`` in the
working directory (:func:`default_output`), never into the package or its models.

Numbers are written with 9 significant digits. In CSV a NaN (not measured) is
an empty cell and an infinity is ``inf`` / ``-inf`` (a buckling safety factor
of a link in tension is infinite, not missing); JSON has neither, so both are
``null`` there.
"""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
import tempfile
import time
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np

from fst_drake.errors import InputError


def jsonable(obj: Any) -> Any:
    """``obj`` with numpy scalars and arrays as plain numbers and lists, paths as text,
    and non-finite floats as None."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (float, np.floating)):
        f = float(obj)
        return f if math.isfinite(f) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist())
    if isinstance(obj, Path):
        return str(obj)
    return obj


def write_json(path: Path, obj: Any) -> None:
    """``obj`` as indented JSON (through :func:`jsonable`), written whole or not at all."""
    _atomic_write_text(Path(path), json.dumps(jsonable(obj), indent=2) + "\n")


def format_cell(v: Any) -> str:
    """One CSV cell: 9 significant digits, booleans as true/false, NaN empty, infinities as inf."""
    if v is None:
        return ""
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating, int, np.integer)):
        f = float(v)
        if math.isnan(f):
            return ""
        if math.isinf(f):
            return "inf" if f > 0 else "-inf"
        return str(int(v)) if isinstance(v, (int, np.integer)) else f"{f:.9g}"
    return str(v)


def write_csv(path: Path, rows: Iterable[dict], columns: list[str] | None = None) -> None:
    """Rows of mappings as CSV with a header row; ``columns`` default to the union of the rows' keys."""
    rows = list(rows)
    if columns is None:
        columns = []
        for r in rows:
            columns += [k for k in r if k not in columns]
    path = Path(path)
    with path.open("w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(columns)
        for r in rows:
            w.writerow([format_cell(r.get(k)) for k in columns])


def write_columns(path: Path, columns: dict[str, np.ndarray]) -> None:
    """Equal-length numeric columns as CSV (``timeseries.csv``): header row, 9 significant digits,
    NaN as empty cells, infinities as inf."""
    names = list(columns)
    n = min((len(v) for v in columns.values()), default=0)
    cols = [np.asarray(columns[k], float) for k in names]
    with Path(path).open("w", newline="") as f:
        f.write(",".join(names) + "\n")
        # In blocks of rows: the text of a whole long run (a 22 km endurance) would take several
        # hundred MB at once (fixed-width strings), and a table of it a few tens more.
        for k in range(0, n, _ROWS_PER_BLOCK):
            block = np.column_stack([c[k : min(k + _ROWS_PER_BLOCK, n)] for c in cols])
            text = np.char.mod("%.9g", block)  # gives inf / -inf for infinities
            text[np.isnan(block)] = ""
            f.write("\n".join(",".join(row) for row in text) + "\n")


_ROWS_PER_BLOCK = 2000


def read_columns(path: Path) -> tuple[list[str], np.ndarray]:
    """A CSV written by :func:`write_columns`: its header and an (n, columns) array (empty cells NaN)."""
    path = Path(path)
    with path.open() as f:
        header = f.readline().strip().split(",")
        data = np.genfromtxt(f, delimiter=",", ndmin=2, dtype=float, missing_values="", filling_values=np.nan)
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return header, data


# Fixed figure margins (inches): room for tick labels and an axis label at
# matplotlib's default 10 pt, and for a title on top.
_LEFT_IN, _RIGHT_IN, _BOTTOM_IN, _TOP_IN, _GAP_IN = 0.85, 0.2, 0.6, 0.4, 0.25


def figure(width_in: float, height_in: float, nrows: int = 1, sharex: bool = False):
    """A figure on the Agg canvas and its axes (one, or an array of ``nrows`` stacked).

    No pyplot (no window machinery, nothing to close) and fixed margins instead
    of a layout engine, which would draw each figure a second time to measure it.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width_in, height_in))
    FigureCanvasAgg(fig)
    ax = fig.subplots(nrows, 1, sharex=sharex)
    plot_h = (height_in - _BOTTOM_IN - _TOP_IN - (nrows - 1) * _GAP_IN) / nrows
    fig.subplots_adjust(
        left=_LEFT_IN / width_in,
        right=1.0 - _RIGHT_IN / width_in,
        bottom=_BOTTOM_IN / height_in,
        top=1.0 - _TOP_IN / height_in,
        hspace=_GAP_IN / plot_h,
    )
    return fig, ax


def save_figure(fig, path: Path, dpi: int = 110) -> None:
    """Save a figure with a light grid on every axis; a pyplot figure is laid out first and closed after."""
    import sys

    for ax in fig.axes:
        ax.grid(True, alpha=0.3)
    plt = sys.modules.get("matplotlib.pyplot")
    managed = plt is not None and plt.fignum_exists(getattr(fig, "number", -1))
    if managed:
        fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    if managed:
        plt.close(fig)


def _atomic_write_text(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


RUNS_DIR = Path("runs")


def default_output(kind: str) -> Path:
    """``runs/<kind>-<date>-<time>`` in the working directory."""
    return RUNS_DIR / f"{kind}-{time.strftime('%Y%m%d-%H%M%S')}"


def check_writable(path: Path, option: str = "--out") -> Path:
    """Refuse ``path`` (a folder or file to create) if it cannot be written.

    The nearest folder that exists on the way to ``path`` must be a folder and
    take a new file: that is tried (a temporary file, removed at once), so a
    read-only file system or a folder without write permission is caught
    whoever runs the command. Nothing is created otherwise.
    """
    path = Path(path)
    base = path.parent if not path.exists() else path
    while not base.exists() and base != base.parent:
        base = base.parent
    base = base if str(base) else Path(".")
    if not base.is_dir():
        raise InputError(path, option, f"expected a location that can be written, got {base}, which is not a folder")
    try:
        fd, probe = tempfile.mkstemp(prefix=".fst-drake-write-check-", dir=base)
    except OSError as exc:
        raise InputError(
            path, option, f"expected a location that can be written, got {base} ({exc.strerror or exc})"
        ) from None
    os.close(fd)
    os.unlink(probe)
    return path


def begin_folder(out: Path, what: str = "folder", option: str = "--out") -> Path:
    """Start writing the folder ``out`` as ``out.partial`` (a stale one removed) and return that.

    ``out`` must not exist (results are never overwritten) and must be writable;
    the caller renames the partial folder to ``out`` when it is complete, so a
    folder under its plain name is always whole. ``what`` and ``option`` (where the
    user named it) are for the message.
    """
    out = Path(out)
    if out.exists():
        raise InputError(out, None, f"already exists; choose another {option} (a {what} is never overwritten)")
    check_writable(out, option)
    partial = out.with_name(out.name + ".partial")
    if partial.exists():
        shutil.rmtree(partial)
    partial.mkdir(parents=True)
    return partial
