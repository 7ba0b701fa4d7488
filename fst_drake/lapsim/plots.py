"""Lap plots shared by the lap-time simulator and the lap events: track map by speed, speed against distance,
g-g against the envelope, lap times (matplotlib, no display)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fst_drake.constants import G  # noqa: E402
from fst_drake.output import save_figure  # noqa: E402


def track_map(
    path: Path, track, line_xy: np.ndarray, xy: np.ndarray, speed_mps: np.ndarray, title: str, note: str = ""
) -> None:
    """The track's edges and cones, the racing line, and a path coloured by speed."""
    fig, ax = plt.subplots(figsize=(8, 7))
    left, right = track.edges()
    for e in (left, right):
        q = np.vstack([e, e[:1]]) if track.closed else e
        ax.plot(q[:, 0], q[:, 1], color="0.6", lw=0.8)
    if len(track.cones_left):
        ax.plot(*track.cones_left.T, "^", color="tab:blue", ms=3, label="blue cones")
    if len(track.cones_right):
        ax.plot(*track.cones_right.T, "^", color="gold", ms=3, label="yellow cones")
    if len(track.cones_timing):
        ax.plot(*track.cones_timing.T, "o", color="darkorange", ms=4, label="timing cones")
    ax.plot(line_xy[:, 0], line_xy[:, 1], "--", color="k", lw=0.7, label="racing line")
    sc = ax.scatter(xy[:, 0], xy[:, 1], c=speed_mps * 3.6, s=3, cmap="viridis", zorder=3)
    fig.colorbar(sc, ax=ax, label="speed [km/h]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title + (f"\n{note}" if note else ""))
    ax.legend(fontsize=8, loc="best")
    save_figure(fig, path)


def speed_distance(
    path: Path,
    curves: list[tuple[str, np.ndarray, np.ndarray]],
    title: str,
    limit: tuple[np.ndarray, np.ndarray] | None = None,
    note: str = "",
) -> None:
    """Speed against distance along the centre line, one curve per (label, distance_m, speed_mps)."""
    fig, ax = plt.subplots(figsize=(10, 4.5))
    if limit is not None:
        ax.plot(limit[0], np.minimum(limit[1], 200.0) * 3.6, ":", color="0.5", lw=0.8, label="corner limit")
    for label, d, v in curves:
        ax.plot(d, v * 3.6, lw=1.2, label=label)
    ax.set_xlabel("distance along the centre line [m]")
    ax.set_ylabel("speed [km/h]")
    top = max(float(np.max(v)) for _, _, v in curves) * 3.6
    ax.set_ylim(0, top * 1.15)
    ax.set_title(title + (f"\n{note}" if note else ""))
    ax.legend(fontsize=8)
    save_figure(fig, path)


def gg_envelope(
    path: Path, env, points: list[tuple[str, np.ndarray, np.ndarray]], title: str, speeds_mps=(10.0, 20.0, 30.0)
) -> None:
    """Measured or planned (ay, ax) points against the envelope's friction ellipses at a few speeds."""
    fig, ax = plt.subplots(figsize=(6.5, 6))
    for v in speeds_mps:
        ay = float(env.ay(v))
        a = np.linspace(-1.0, 1.0, 201) * ay
        ax.plot(a / G, env.ax_drive(v, a) / G, lw=0.8, label=f"envelope {v * 3.6:.0f} km/h")
        ax.plot(a / G, -env.ax_brake(v, a) / G, lw=0.8, color=ax.lines[-1].get_color())
    for label, ay, axl in points:
        ax.plot(ay / G, axl / G, ".", ms=2, label=label)
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_xlabel("lateral acceleration [g]")
    ax.set_ylabel("longitudinal acceleration [g]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(title + f"\nenvelope: {env.source[:70]}", fontsize=9)
    ax.legend(fontsize=7)
    save_figure(fig, path)


def lap_times(path: Path, times_s: list[float], title: str, qss_s: float | None = None) -> None:
    fig, ax = plt.subplots(figsize=(7, 4))
    n = np.arange(1, len(times_s) + 1)
    ax.bar(n, times_s, color="C0", label="laps")
    if qss_s is not None:
        ax.axhline(qss_s, color="C3", ls="--", label=f"QSS lap {qss_s:.2f} s")
    if times_s:
        best = int(np.argmin(times_s))
        ax.annotate(f"best {times_s[best]:.2f} s", (n[best], times_s[best]), ha="center", va="bottom")
        ax.set_ylim(0, max(times_s) * 1.15)
    ax.set_xlabel("lap")
    ax.set_ylabel("lap time [s]")
    ax.set_title(title)
    ax.legend(fontsize=8)
    save_figure(fig, path)
