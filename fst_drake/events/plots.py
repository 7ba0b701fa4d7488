"""Plots every event writes to its run folder's ``plots/`` (matplotlib, no display).

Figures are made directly on the Agg canvas (:func:`fst_drake.output.figure`: no
pyplot, no window machinery, margins fixed so each is drawn once, when saved).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fst_drake.constants import G
from fst_drake.output import figure, save_figure
from fst_drake.plant.layout import CORNERS


def _mark_windows(ax, windows) -> None:
    """Shade the timed windows ``(t0, t1, label)`` on a time axis."""
    for i, (t0, t1, label) in enumerate(windows):
        ax.axvspan(t0, t1, color=f"C{2 + i}", alpha=0.12, label=label)


def speed_and_acceleration(run, folder: Path, windows=(), title: str = "") -> None:
    """Speed and accelerations against time, the event's timed windows shaded."""
    ch = run.channels
    t = ch["time_s"]
    fig, ax = figure(8, 6, nrows=2, sharex=True)
    ax[0].plot(t, ch["speed_mps"] * 3.6, label="speed")
    ax[0].set_ylabel("speed [km/h]")
    ax[0].set_title(f"{title}: speed and acceleration" if title else "speed and acceleration")
    ax[1].plot(t, ch["ax_mps2"] / G, label="longitudinal")
    ax[1].plot(t, ch["ay_mps2"] / G, label="lateral")
    ax[1].set_ylabel("acceleration [g]")
    ax[1].set_xlabel("time [s]")
    for a in ax:
        _mark_windows(a, windows)
        a.grid(True, alpha=0.3)
    ax[0].legend(fontsize=8)
    ax[1].legend(fontsize=8)
    save_figure(fig, folder / "speed_acceleration.png")


def gg_diagram(run, folder: Path, title: str = "") -> None:
    ch = run.channels
    fig, ax = figure(5.5, 5.5)
    ax.plot(ch["ay_mps2"] / G, ch["ax_mps2"] / G, ".", ms=2)
    ax.set_title(f"{title}: g-g diagram" if title else "g-g diagram")
    ax.set_xlabel("lateral acceleration [g]")
    ax.set_ylabel("longitudinal acceleration [g]")
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    save_figure(fig, folder / "gg_diagram.png")


def tire_loads(run, folder: Path, windows=(), title: str = "") -> None:
    ch = run.channels
    t = ch["time_s"]
    fig, ax = figure(8, 4)
    for c in CORNERS:
        ax.plot(t, ch[f"{c}_Fz_N"], label=c)
    _mark_windows(ax, windows)
    ax.set_title(f"{title}: vertical tire loads" if title else "vertical tire loads")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("vertical tire load [N]")
    ax.legend(ncol=4, fontsize=8)
    ax.grid(True, alpha=0.3)
    save_figure(fig, folder / "tire_loads.png")


# Plot colours of the layout's named colours (fst_drake.events.base).
_CONE_COLOURS = {"blue": "tab:blue", "yellow": "gold", "orange": "darkorange"}


def track(run, folder: Path, layout, title: str = "", timed=None, hit_cones=None, patches=None) -> None:
    """The vehicle origin's path over the event's ground layout (a :class:`~fst_drake.events.base.GroundLayout`):
    ``timed`` (a sample mask) draws the timed part of the path heavier, ``hit_cones`` (m, 2) are
    circled, ``patches`` (corner -> (n, 2)) are the tires' tracks."""
    ch = run.channels
    fig, ax = figure(8, 6)
    for band in layout.bands:
        p = np.asarray(band.points, float)
        if band.closed:
            p = np.vstack([p, p[:1]])
        ax.plot(p[:, 0], p[:, 1], color="0.6", lw=1)
    by_colour: dict[str, list] = {}
    for cone in layout.cones:
        by_colour.setdefault(cone.colour, []).append((cone.x, cone.y))
    for colour, xy in by_colour.items():
        xy = np.asarray(xy)
        ax.plot(xy[:, 0], xy[:, 1], "^", color=_CONE_COLOURS.get(colour, "0.3"), ms=4, label=f"{colour} cones")
    if patches:
        for i, (_c, p) in enumerate(patches.items()):
            ax.plot(p[:, 0], p[:, 1], color="0.3", lw=0.5, alpha=0.6, label="contact patches" if i == 0 else None)
    x, y = np.asarray(ch["x_m"]), np.asarray(ch["y_m"])
    ax.plot(x, y, color="C3", lw=1.0, label="vehicle origin path")
    if timed is not None and np.any(timed):
        ax.plot(np.where(timed, x, np.nan), np.where(timed, y, np.nan), color="C2", lw=2.0, label="timed laps")
    if hit_cones is not None and len(hit_cones):
        hc = np.asarray(hit_cones)
        ax.plot(hc[:, 0], hc[:, 1], "o", mfc="none", mec="red", ms=10, mew=1.5, label=f"cones hit ({len(hc)})")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    save_figure(fig, folder / "track.png")


def standard(run, folder: Path, windows=(), title: str = "") -> None:
    """The plots every dynamic event writes; ``windows`` (t0, t1, label) are the timed parts."""
    speed_and_acceleration(run, folder, windows, title)
    gg_diagram(run, folder, title)
    tire_loads(run, folder, windows, title)
