"""Sweep plots: each result against each parameter, and a heat map when two parameters vary.

One PNG per result column that changes over the sweep (a result constant to
rounding is left out), ``plots/<column>.png``, its axes labelled with the
names' units: a panel per parameter
(result against that parameter, every point; runs that ended other than ok
are drawn as crosses, since a diverged run's numbers are where it stopped, not
a converged answer), plus, for two parameters, a heat map of the result over
both (cells for a grid, coloured dots for a Latin hypercube).
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fst_drake.sweep.rows import BASE_COLUMNS, FAILED, INTERRUPTED  # noqa: E402


def as_number(value: Any) -> float | None:
    """A cell as a number: floats, ints, booleans (1/0, also as CSV text); None otherwise."""
    if value is None or value == "":
        return None
    if isinstance(value, bool):
        return float(value)
    if isinstance(value, (int, float)):
        f = float(value)
        return f if math.isfinite(f) else None
    text = str(value).strip()
    if text in ("True", "true"):
        return 1.0
    if text in ("False", "false"):
        return 0.0
    try:
        f = float(text)
    except ValueError:
        return None
    return f if math.isfinite(f) else None


def numeric_result_columns(rows: list[dict[str, Any]], keys: list[str]) -> list[str]:
    """Result columns whose every filled cell is a number (text columns such as ``error`` are skipped)."""
    skip = set(BASE_COLUMNS) | set(keys)
    cols: list[str] = []
    for r in rows:
        for k in r:
            if k not in skip and k not in cols:
                cols.append(k)
    out = []
    for c in cols:
        cells = [r.get(c) for r in rows if r.get(c) not in (None, "")]
        if cells and all(as_number(v) is not None for v in cells):
            out.append(c)
    return out


# Name suffixes and the units they stand for (the project's key names carry their unit).
_UNITS = (
    ("_deg_per_g", "deg/g"),
    ("_N_per_mm", "N/mm"),
    ("_Nm_per_deg", "N m/deg"),
    ("_deg_per_mm", "deg/mm"),
    ("_mps2", "m/s^2"),
    ("_radps", "rad/s"),
    ("_kmh", "km/h"),
    ("_mps", "m/s"),
    ("_Nm", "N m"),
    ("_rad", "rad"),
    ("_deg", "deg"),
    ("_pct", "%"),
    ("_frac", "fraction"),
    ("_s", "s"),
    ("_m", "m"),
    ("_N", "N"),
    ("_g", "g"),
    ("_W", "W"),
    ("_Pa", "Pa"),
    ("_kg", "kg"),
)


def label(name: str) -> str:
    """A column or parameter name as an axis label with its unit: ``mean_lap_s`` -> ``mean lap [s]``;
    a dotted key (a ``--vary`` parameter) keeps its path, e.g. ``vehicle.front.anti_roll_bar.rate``."""
    head, _, last = name.rpartition(".")
    for suffix, unit in _UNITS:
        if last.endswith(suffix) and len(last) > len(suffix):
            words = last[: -len(suffix)].replace("_", " ")
            return f"{head + '.' if head else ''}{words} [{unit}]"
    return name if head else name.replace("_", " ")


def near_constant(y: np.ndarray) -> bool:
    """True for a result that does not change over the sweep beyond rounding: a range under 1e-9 of
    its size, or of one SI unit for a result near zero (a load 1e-14 N off zero). Nothing to plot."""
    finite = y[np.isfinite(y)]
    if len(finite) < 2:
        return True
    return float(np.ptp(finite)) <= 1e-9 * max(float(np.max(np.abs(finite))), 1.0)


def _file_name(column: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", column) + ".png"


def _edges(values: np.ndarray) -> np.ndarray:
    """Cell edges half-way between sorted grid values (the outer cells as wide as their neighbours)."""
    mid = 0.5 * (values[1:] + values[:-1])
    return np.concatenate([[2 * values[0] - mid[0]], mid, [2 * values[-1] - mid[-1]]])


def plot_sweep(rows: list[dict[str, Any]], keys: list[str], plots_dir: Path, is_grid: bool) -> list[Path]:
    """Draw every numeric result; returns the files written.

    A static-event sweep has some sixty result columns, so the figure is built
    once and only its data change from one column to the next: rebuilding axes
    and laying them out again cost ~0.2 s a file, updating them ~0.05 s.
    """
    rows = [r for r in rows if r.get("status") not in (FAILED, INTERRUPTED)]
    columns = numeric_result_columns(rows, keys)
    if not columns:
        return []
    plots_dir.mkdir(parents=True, exist_ok=True)
    params = {k: np.array([np.nan if (v := as_number(r.get(k))) is None else v for r in rows]) for k in keys}
    ok = np.array([r.get("status") == "ok" for r in rows])
    heat = len(keys) == 2
    n_panels = len(keys) + (1 if heat else 0)
    fig = plt.figure(figsize=(5.5 * n_panels + (0.8 if heat else 0.0), 4.4))
    fig.subplots_adjust(left=0.14 / n_panels**0.5, right=0.97 if not heat else 0.92, bottom=0.14, top=0.88, wspace=0.35)
    axes = fig.subplots(1, n_panels, squeeze=False)[0]
    title = fig.suptitle("", fontsize=11)
    lines = []
    for ax, k in zip(axes, keys):
        (good,) = ax.plot([], [], "o", color="C0", ms=5, label="ok")
        (bad,) = ax.plot([], [], "x", color="C3", ms=6, label="diverged / off track")
        lines.append((ax, params[k], good, bad))
        if (~ok).any():
            ax.legend(fontsize=8, loc="best")
        ax.set_xlabel(label(k), fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
    heat_map = _HeatMap(fig, axes[-1], params[keys[0]], params[keys[1]], keys, is_grid) if heat else None
    written = []
    try:
        for col in columns:
            y = np.array([np.nan if (v := as_number(r.get(col))) is None else v for r in rows])
            if near_constant(y):
                continue
            title.set_text(f"{label(col)} over the sweep ({col})")
            for ax, x, good, bad in lines:
                ax.set_ylabel(label(col), fontsize=9)
                good.set_data(x[ok], y[ok])
                bad.set_data(x[~ok], y[~ok])
                ax.relim()
                ax.autoscale_view()
            if heat_map is not None:
                heat_map.show(y)
                heat_map.set_label(label(col))
            path = plots_dir / _file_name(col)
            fig.savefig(path, dpi=110)
            written.append(path)
    finally:
        plt.close(fig)
    return written


class _HeatMap:
    """The result over both parameters: grid cells, or coloured dots for scattered samples."""

    def __init__(self, fig, ax, x: np.ndarray, y: np.ndarray, keys: list[str], is_grid: bool):
        xs, ys = np.unique(x[np.isfinite(x)]), np.unique(y[np.isfinite(y)])
        self.cells = is_grid and len(xs) >= 2 and len(ys) >= 2
        if self.cells:
            self.shape = (len(ys), len(xs))
            self.at = (np.searchsorted(ys, y), np.searchsorted(xs, x))
            self.mappable = ax.pcolormesh(
                _edges(xs), _edges(ys), np.ma.masked_all(self.shape), cmap="viridis", shading="flat"
            )
        else:
            self.mappable = ax.scatter(x, y, c=np.zeros(len(x)), cmap="viridis", s=40, edgecolors="k", linewidths=0.3)
        self.colorbar = fig.colorbar(self.mappable, ax=ax)
        self.colorbar.ax.tick_params(labelsize=8)
        ax.set_xlabel(label(keys[0]), fontsize=9)
        ax.set_ylabel(label(keys[1]), fontsize=9)
        ax.tick_params(labelsize=8)

    def set_label(self, text: str) -> None:
        """The colour bar's label: the result shown."""
        self.colorbar.set_label(text, fontsize=9)

    def show(self, z: np.ndarray) -> None:
        if self.cells:
            grid = np.full(self.shape, np.nan)
            grid[self.at] = z
            self.mappable.set_array(np.ma.masked_invalid(grid))
        else:
            self.mappable.set_array(np.ma.masked_invalid(z))
        finite = z[np.isfinite(z)]
        lo, hi = (float(finite.min()), float(finite.max())) if len(finite) else (0.0, 1.0)
        if hi <= lo:  # a constant result: a visible, centred colour range
            lo, hi = lo - 0.5 * (abs(lo) or 1.0), hi + 0.5 * (abs(hi) or 1.0)
        self.mappable.set_clim(lo, hi)
