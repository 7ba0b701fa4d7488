"""Plots every event writes to its run folder's ``plots/`` (matplotlib, no display)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fst_drake.events.timing import G  # noqa: E402
from fst_drake.plant.layout import CORNERS  # noqa: E402
from fst_drake.output import save_figure  # noqa: E402




def speed_and_acceleration(run, folder: Path) -> None:
    ch = run.channels
    t = ch["time_s"]
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].plot(t, ch["speed_mps"] * 3.6)
    ax[0].set_ylabel("speed [km/h]")
    ax[1].plot(t, ch["ax_mps2"] / G, label="longitudinal")
    ax[1].plot(t, ch["ay_mps2"] / G, label="lateral")
    ax[1].set_ylabel("acceleration [g]")
    ax[1].set_xlabel("time [s]")
    ax[1].legend()
    for a in ax:
        a.grid(True, alpha=0.3)
    save_figure(fig, folder / "speed_acceleration.png")


def gg_diagram(run, folder: Path) -> None:
    ch = run.channels
    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    ax.plot(ch["ay_mps2"] / G, ch["ax_mps2"] / G, ".", ms=2)
    ax.set_xlabel("lateral acceleration [g]")
    ax.set_ylabel("longitudinal acceleration [g]")
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    save_figure(fig, folder / "gg_diagram.png")


def tire_loads(run, folder: Path) -> None:
    ch = run.channels
    t = ch["time_s"]
    fig, ax = plt.subplots(figsize=(8, 4))
    for c in CORNERS:
        ax.plot(t, ch[f"{c}_Fz_N"], label=c)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("vertical tire load [N]")
    ax.legend(ncol=4)
    ax.grid(True, alpha=0.3)
    save_figure(fig, folder / "tire_loads.png")


# Plot colours of the layout's named colours (fst_drake.events.base).
_CONE_COLOURS = {"blue": "tab:blue", "yellow": "gold", "orange": "darkorange"}


def track(run, folder: Path, layout, title: str = "") -> None:
    """The CG's path over the event's ground layout (a :class:`~fst_drake.events.base.GroundLayout`)."""
    ch = run.channels
    fig, ax = plt.subplots(figsize=(8, 6))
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
    ax.plot(ch["x_m"], ch["y_m"], color="C3", lw=1.5, label="CG path")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    save_figure(fig, folder / "track.png")


def standard(run, folder: Path) -> None:
    speed_and_acceleration(run, folder)
    gg_diagram(run, folder)
    tire_loads(run, folder)
