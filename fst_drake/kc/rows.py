"""One rig point as one CSV row: the columns every test shares.

Columns are ``{corner}_{quantity}_{unit}`` (corner in ``fl fr rl rr``) or
``{axle}_{quantity}_{unit}`` (axle in ``front rear``); SI units, angles in
degrees. Quantities a test does not measure are left out of its rows (empty
in the CSV).
"""

from __future__ import annotations

import math

import numpy as np

from fst_drake.plant.wheel_measures import WheelPose, camber_toe, kingpin_geometry, steer_angle

AXLES = {"front": ("fl", "fr"), "rear": ("rl", "rr")}


def wheel_columns(w: WheelPose, rocker_angle: float, coilover_length: float) -> dict[str, float]:
    """Where the wheel is and how it is aligned, with the kingpin geometry."""
    c = w.corner
    camber, toe = camber_toe(w)
    kp = kingpin_geometry(w)
    return {
        f"{c}_contact_x_m": float(w.contact[0]),
        f"{c}_contact_y_m": float(w.contact[1]),
        f"{c}_contact_z_m": float(w.contact[2]),
        f"{c}_centre_x_m": float(w.center[0]),
        f"{c}_centre_y_m": float(w.center[1]),
        f"{c}_centre_z_m": float(w.center[2]),
        f"{c}_camber_deg": math.degrees(camber),
        f"{c}_toe_deg": math.degrees(toe),
        f"{c}_steer_deg": math.degrees(steer_angle(w)),
        f"{c}_caster_deg": math.degrees(kp.caster),
        f"{c}_kpi_deg": math.degrees(kp.kpi),
        f"{c}_scrub_radius_m": kp.scrub_radius,
        f"{c}_mechanical_trail_m": kp.mechanical_trail,
        f"{c}_rocker_deg": math.degrees(rocker_angle),
        f"{c}_coilover_length_m": coilover_length,
    }


def axle_columns(axle: str, wheels: dict[str, WheelPose]) -> dict[str, float]:
    """Track and roll angle of an axle, from its contact points."""
    l, r = AXLES[axle]
    wl, wr = wheels[l], wheels[r]
    dy = wl.contact[1] - wr.contact[1]
    return {
        f"{axle}_track_m": float(dy),
        f"{axle}_roll_deg": math.degrees(math.atan2(wl.contact[2] - wr.contact[2], dy)),
    }


def roll_moment(axle: str, wheels: dict[str, WheelPose], pad_fz: dict[str, float]) -> float:
    """Moment about the x axis (N m) of an axle's vertical pad forces on its wheels."""
    return float(sum(wheels[c].contact[1] * pad_fz[c] for c in AXLES[axle]))


def columns_of(rows: list[dict], test: str) -> dict[str, np.ndarray]:
    """The rows of one test as arrays by column (NaN where a row lacks the column)."""
    sel = [r for r in rows if r.get("test") == test]
    names: list[str] = []
    for r in sel:
        for k in r:
            if k not in names:
                names.append(k)
    out = {}
    for k in names:
        values = [r.get(k, math.nan) for r in sel]
        text = any(isinstance(v, str) for v in values)
        out[k] = np.array(values, dtype=object if text else float)
    return out
