"""Plots every event writes to its run folder's ``plots/`` (matplotlib, no display).

Figures are made directly on the Agg canvas (no pyplot, no window machinery) and
drawn once, when saved: the margins are fixed in inches instead of a layout
engine, which would draw each figure a second time to measure its labels.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fst_drake.events.timing import G
from fst_drake.plant.layout import CORNERS

# Fixed margins (inches): room for tick labels and an axis label at matplotlib's
# default 10 pt, and for a title on top.
_LEFT_IN, _RIGHT_IN, _BOTTOM_IN, _TOP_IN, _GAP_IN = 0.85, 0.2, 0.6, 0.4, 0.25


def figure(width_in: float, height_in: float, nrows: int = 1, sharex: bool = False):
    """A figure on the Agg canvas and its axes (one, or an array of ``nrows`` stacked)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width_in, height_in))
    FigureCanvasAgg(fig)
    ax = fig.subplots(nrows, 1, sharex=sharex)
    plot_h = (height_in - _BOTTOM_IN - _TOP_IN - (nrows - 1) * _GAP_IN) / nrows
    fig.subplots_adjust(left=_LEFT_IN / width_in, right=1.0 - _RIGHT_IN / width_in, bottom=_BOTTOM_IN / height_in,
                        top=1.0 - _TOP_IN / height_in, hspace=_GAP_IN / plot_h)
    return fig, ax


def save(fig, path: Path) -> None:
    """Draw and write the figure (the only time it is drawn)."""
    fig.savefig(path, dpi=110)


def speed_and_acceleration(run, folder: Path) -> None:
    ch = run.channels
    t = ch["time_s"]
    fig, ax = figure(8, 6, nrows=2, sharex=True)
    ax[0].plot(t, ch["speed_mps"] * 3.6)
    ax[0].set_ylabel("speed [km/h]")
    ax[1].plot(t, ch["ax_mps2"] / G, label="longitudinal")
    ax[1].plot(t, ch["ay_mps2"] / G, label="lateral")
    ax[1].set_ylabel("acceleration [g]")
    ax[1].set_xlabel("time [s]")
    ax[1].legend()
    for a in ax:
        a.grid(True, alpha=0.3)
    save(fig, folder / "speed_acceleration.png")


def gg_diagram(run, folder: Path) -> None:
    ch = run.channels
    fig, ax = figure(5.5, 5.5)
    ax.plot(ch["ay_mps2"] / G, ch["ax_mps2"] / G, ".", ms=2)
    ax.set_xlabel("lateral acceleration [g]")
    ax.set_ylabel("longitudinal acceleration [g]")
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    save(fig, folder / "gg_diagram.png")


def tire_loads(run, folder: Path) -> None:
    ch = run.channels
    t = ch["time_s"]
    fig, ax = figure(8, 4)
    for c in CORNERS:
        ax.plot(t, ch[f"{c}_Fz_N"], label=c)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("vertical tire load [N]")
    ax.legend(ncol=4)
    ax.grid(True, alpha=0.3)
    save(fig, folder / "tire_loads.png")


def track(run, folder: Path, lines=(), cones=None, title: str = "") -> None:
    """The CG's path over the event's layout: ``lines`` are (xs, ys) polylines,
    ``cones`` an (n, 2) array."""
    ch = run.channels
    fig, ax = figure(8, 6)
    for xs, ys in lines:
        ax.plot(xs, ys, color="0.6", lw=1)
    if cones is not None and len(cones):
        cones = np.asarray(cones)
        ax.plot(cones[:, 0], cones[:, 1], "^", color="orange", ms=4, label="cones")
    ax.plot(ch["x_m"], ch["y_m"], color="C3", lw=1.5, label="CG path")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title)
    ax.legend()
    ax.grid(True, alpha=0.3)
    save(fig, folder / "track.png")


def standard(run, folder: Path) -> None:
    speed_and_acceleration(run, folder)
    gg_diagram(run, folder)
    tire_loads(run, folder)
