"""PNG plots of every K&C curve (matplotlib, Agg backend, no display)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fst_drake.kc.rows import AXLES, columns_of  # noqa: E402
from fst_drake.output import save_figure  # noqa: E402
from fst_drake.plant.layout import CORNERS  # noqa: E402

_STYLE = {"fl": ("C0", "-"), "fr": ("C0", "--"), "rl": ("C3", "-"), "rr": ("C3", "--")}


def _corners(ax, x, cols, key, scale=1.0, corners=CORNERS) -> None:
    for c in corners:
        colour, ls = _STYLE[c]
        ax.plot(x, cols[f"{c}_{key}"] * scale, color=colour, ls=ls, marker=".", label=c)
    ax.legend(ncol=4, fontsize=8)


def _bump(b: dict, folder: Path) -> None:
    x = b["bump_input_m"] * 1000.0
    for name, key, label, scale in (
        ("bump_camber", "camber_deg", "camber [deg]", 1.0),
        ("bump_toe", "toe_deg", "toe (+ in) [deg]", 1.0),
        ("bump_pad_force", "pad_fz_N", "pad vertical force [N]", 1.0),
        ("bump_coilover", "coilover_length_m", "coilover length [mm]", 1000.0),
    ):
        fig, ax = plt.subplots(figsize=(7, 4.2))
        _corners(ax, x, b, key, scale)
        ax.set_xlabel("parallel wheel travel (+ bump) [mm]")
        ax.set_ylabel(label)
        save_figure(fig, folder / f"{name}.png", dpi=90)

    fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
    _corners(ax[0], x, b, "motion_ratio")
    ax[0].set_ylabel("motion ratio (spring / wheel)")
    for axle in AXLES:
        t = b[f"{axle}_track_m"]
        ax[1].plot(x, (t - t[np.argmin(np.abs(x))]) * 1000.0, marker=".", label=axle)
    ax[1].set_ylabel("track change [mm]")
    ax[1].legend()
    for a in ax:
        a.set_xlabel("parallel wheel travel [mm]")
    save_figure(fig, folder / "bump_motion_ratio_track.png", dpi=90)

    _kingpin_panels(
        x,
        b,
        ("kpi_deg", "kingpin inclination [deg]"),
        ("fl", "rl"),
        "parallel wheel travel [mm]",
        folder / "bump_kingpin.png",
    )

    fig, ax = plt.subplots(figsize=(7, 4.2))
    for axle in AXLES:
        ax.plot(x, b[f"{axle}_roll_centre_z_m"] * 1000.0, marker=".", label=axle)
    ax.set_xlabel("parallel wheel travel [mm]")
    ax.set_ylabel("roll centre height [mm]")
    ax.legend()
    save_figure(fig, folder / "bump_roll_centre.png", dpi=90)


def _kingpin_panels(x, cols: dict, second: tuple[str, str], corners, x_label: str, path: Path) -> None:
    """Caster, ``second`` (key, label), scrub radius and mechanical trail against ``x``, 2 x 2."""
    fig, ax = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    for a, key, label, scale in (
        (ax[0, 0], "caster_deg", "caster [deg]", 1.0),
        (ax[0, 1], second[0], second[1], 1.0),
        (ax[1, 0], "scrub_radius_m", "scrub radius [mm]", 1000.0),
        (ax[1, 1], "mechanical_trail_m", "mechanical trail [mm]", 1000.0),
    ):
        _corners(a, x, cols, key, scale, corners=corners)
        a.set_ylabel(label)
    for a in ax[1]:
        a.set_xlabel(x_label)
    save_figure(fig, path, dpi=90)


def _roll(r: dict, folder: Path) -> None:
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for i, axle in enumerate(AXLES):
        ax.plot(
            r[f"{axle}_roll_deg"], r[f"{axle}_roll_moment_Nm"], color=f"C{i}", marker=".", label=f"{axle}, with ARB"
        )
        ax.plot(
            r[f"{axle}_roll_deg"],
            r[f"{axle}_roll_moment_no_arb_Nm"],
            color=f"C{i}",
            ls="--",
            label=f"{axle}, without ARB",
        )
    ax.set_xlabel("roll angle (opposite wheel travel) [deg]")
    ax.set_ylabel("roll moment of the pad forces [N m]")
    ax.legend()
    save_figure(fig, folder / "roll_moment.png", dpi=90)

    fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
    for axle in AXLES:
        ax[0].plot(r["roll_input_deg"], r[f"{axle}_roll_centre_z_m"] * 1000.0, marker=".", label=axle)
        ax[1].plot(r["roll_input_deg"], r[f"{axle}_roll_centre_y_m"] * 1000.0, marker=".", label=axle)
    ax[0].set_ylabel("roll centre height [mm]")
    ax[1].set_ylabel("roll centre lateral position (+ left) [mm]")
    for a in ax:
        a.set_xlabel("roll angle [deg]")
        a.legend()
    save_figure(fig, folder / "roll_centre.png", dpi=90)

    fig, ax = plt.subplots(figsize=(7, 4.2))
    _corners(ax, r["roll_input_deg"], r, "camber_deg")
    ax.set_xlabel("roll angle (left wheels up) [deg]")
    ax.set_ylabel("camber to the chassis [deg]")
    save_figure(fig, folder / "roll_camber.png", dpi=90)


def _steer(s: dict, folder: Path) -> None:
    sw = s["steering_wheel_deg"]
    fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
    _corners(ax[0], sw, s, "steer_deg", corners=("fl", "fr"))
    ax[0].set_ylabel("wheel steer angle (+ left) [deg]")
    ax[1].plot(sw, s["ackermann_pct"], marker=".")
    ax[1].set_ylabel("Ackermann [%]")
    for a in ax:
        a.set_xlabel("steering-wheel angle [deg]")
    save_figure(fig, folder / "steer.png", dpi=90)

    _kingpin_panels(
        sw, s, ("camber_deg", "camber [deg]"), ("fl", "fr"), "steering-wheel angle [deg]", folder / "steer_geometry.png"
    )


def _compliance(cols: dict, test: str, x_key: str, x_label: str, folder: Path, x_scale: float = 1.0) -> None:
    if not cols:
        return
    x = cols[x_key] * x_scale
    fig, ax = plt.subplots(1, 3, figsize=(13, 4.2))
    _corners(ax[0], x, cols, "steer_change_deg")
    ax[0].set_ylabel("steer change (+ left) [deg]")
    _corners(ax[1], x, cols, "camber_change_deg")
    ax[1].set_ylabel("camber change [deg]")
    disp = "patch_disp_y_m" if test == "lateral" else "patch_disp_x_m"
    _corners(ax[2], x, cols, disp, 1000.0)
    ax[2].set_ylabel(("lateral" if test == "lateral" else "longitudinal") + " patch displacement [mm]")
    for a in ax:
        a.set_xlabel(x_label)
    save_figure(fig, folder / f"compliance_{test}.png", dpi=90)


def write_plots(rows: list[dict], folder: Path) -> list[Path]:
    """Write every curve's PNG into ``folder``; returns the files written."""
    folder.mkdir(parents=True, exist_ok=True)
    b, r, s = columns_of(rows, "bump"), columns_of(rows, "roll"), columns_of(rows, "steer")
    if b:
        _bump(b, folder)
    if r:
        _roll(r, folder)
    if s:
        _steer(s, folder)
    _compliance(
        columns_of(rows, "lateral"),
        "lateral",
        "fy_input_N",
        "lateral force at every contact patch (+ left) [kN]",
        folder,
        1e-3,
    )
    _compliance(
        columns_of(rows, "braking"),
        "braking",
        "braking_input_N",
        "braking force at every contact patch [kN]",
        folder,
        1e-3,
    )
    _compliance(
        columns_of(rows, "traction"),
        "traction",
        "traction_input_N",
        "tractive force at the rear wheel centres [kN]",
        folder,
        1e-3,
    )
    _compliance(
        columns_of(rows, "aligning"),
        "aligning",
        "mz_input_Nm",
        "aligning torque at every contact patch (+ left) [N m]",
        folder,
    )
    return sorted(folder.glob("*.png"))
