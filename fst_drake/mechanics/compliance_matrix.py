"""Compliance camber and toe per unit load at the contact patch, corner by corner.

The figure a K&C rig's compliance tests give, from the link stiffnesses alone:
a unit force (1 kN along the vehicle's x, y or z) or moment (100 N m about z)
at one wheel's design contact patch, the six link forces from the 6x6 statics,
their stretches, and the camber and toe the upright's resulting small motion
makes (:mod:`fst_drake.mechanics.deformation`). For a front wheel the toe is also
given with the steering column's twist (steering wheel held), which the
lone tie rod's pull on the rack causes. Springs, bars and tires are not in it:
it is the links' share only.

Two boundary conditions: the rocker held (the links' stretch alone), and the
contact patch held at its height while the suspension travels to keep it
there, which is what a K&C rig with re-levelled pads measures (its small
vertical give changes camber through the camber gain).
"""

from __future__ import annotations

import math

import numpy as np

from fst_drake.mechanics.contact import design_contact_point
from fst_drake.mechanics.deformation import corner_deflection, corner_stiffnesses, steering_twist
from fst_drake.mechanics.roll_stiffness import ride_motion
from fst_drake.mechanics.upright_statics import design_lines, link_tensions, point_motion, wrench_about
from fst_drake.plant.geometry import LINK_NAMES, all_corners
from fst_drake.plant.layout import CORNERS

UNIT_LOADS = {
    "Fx_1kN": (np.array([1000.0, 0.0, 0.0]), np.zeros(3)),
    "Fy_1kN": (np.array([0.0, 1000.0, 0.0]), np.zeros(3)),
    "Fz_1kN": (np.array([0.0, 0.0, 1000.0]), np.zeros(3)),
    "Mz_100Nm": (np.zeros(3), np.array([0.0, 0.0, 100.0])),
}


def compliance_rows(vehicle) -> list[dict]:
    """One row per corner and unit load: the link forces' camber and toe change."""
    geo = all_corners(vehicle)
    i_steer = LINK_NAMES.index("steer")
    rows = []
    for c in CORNERS:
        g = geo[c]
        lines = design_lines(g)
        k = np.array([corner_stiffnesses(vehicle, g)[n].total for n in LINK_NAMES])
        p = design_contact_point(vehicle, g)
        held = (p, ride_motion(vehicle, g)[0])
        for name, (F, M) in UNIT_LOADS.items():
            T = link_tensions(lines, wrench_about(lines.reference, F, p, M))
            d = corner_deflection(g, lines, T / k)
            h = corner_deflection(g, lines, T / k, hold_patch=held)
            row = {
                "corner": c,
                "load": name,
                "camber_change_deg": math.degrees(d.camber_change_rad),
                "toe_change_deg": math.degrees(d.toe_change_rad),
                "toe_change_with_column_deg": math.nan,
                "patch_dz_mm": float(point_motion(d.twist, lines.reference, p)[2]) * 1e3,
                "patch_held_camber_change_deg": math.degrees(h.camber_change_rad),
                "patch_held_toe_change_deg": math.degrees(h.toe_change_rad),
                "patch_held_toe_change_with_column_deg": math.nan,
            }
            if c[0] == "f":
                st = steering_twist(vehicle, {c: T[i_steer]}, {c: lines.directions[i_steer]})
                motion = np.zeros((6, 3))
                motion[i_steer, 1] = st.rack_m
                row["toe_change_with_column_deg"] = math.degrees(
                    corner_deflection(g, lines, T / k, motion).toe_change_rad
                )
                row["patch_held_toe_change_with_column_deg"] = math.degrees(
                    corner_deflection(g, lines, T / k, motion, hold_patch=held).toe_change_rad
                )
            rows.append(row)
    return rows
