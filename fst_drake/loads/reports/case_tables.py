"""One load case (a quasi-static case or a governing instant of a run) as tables.

A :class:`CaseLoads` holds, per corner, the link lines, the six link tensions
and the tire's force, in chassis (vehicle) coordinates. From it:

- :func:`hardpoint_rows`: the force vector every hardpoint receives (each link's
  two ends, the tire's contact point, and for a run the coilover, anti-roll
  bar drop link and rocker pivot), ready for a finite element model of an
  upright, a wishbone or a chassis pickup;
- :func:`deformation_rows`: each link's stretch, stress, strain and safety
  factors (:mod:`fst_drake.mechanics.deformation`);
- :func:`wheel_rows`: the camber and toe change per corner from those
  stretches, without and with the steering column's twist.
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np

from fst_drake.mechanics.deformation import (
    corner_deflection,
    corner_stiffnesses,
    link_deformation,
    steering_twist,
)
from fst_drake.mechanics.upright_statics import LinkLines
from fst_drake.plant.geometry import LINK_NAMES, all_corners, link_label
from fst_drake.plant.layout import CORNERS


@dc.dataclass(frozen=True)
class ExtraForce:
    """A force on a body at a point that is not a link end (coilover, drop link, pivot)."""

    part: str
    point_name: str
    body: str  # the body that receives it: chassis, rocker, bar
    point: np.ndarray
    force: np.ndarray
    moment: np.ndarray = dc.field(default_factory=lambda: np.zeros(3))


@dc.dataclass(frozen=True)
class CornerCase:
    corner: str
    lines: LinkLines
    tensions: np.ndarray  # N, LINK_NAMES order
    tire_point: np.ndarray
    tire_force: np.ndarray
    tire_moment: np.ndarray
    R_wheel: np.ndarray | None = None  # wheel axes at the lines' pose (None: design)
    extras: tuple[ExtraForce, ...] = ()


@dc.dataclass(frozen=True)
class CaseLoads:
    name: str
    corners: dict[str, CornerCase]


# Which body each link's inboard end is on.
def _inboard_body(corner: str, link: str) -> str:
    if link == "pushrod":
        return "rocker"
    if link == "steer" and corner[0] == "f":
        return "rack"
    return "chassis"


def hardpoint_rows(case: CaseLoads) -> list[dict]:
    """The force each hardpoint receives, chassis axes (a link in tension pulls its ends together)."""
    rows = []

    def add(corner, part, point_name, body, p, F, M=None, axial=math.nan):
        M = np.zeros(3) if M is None else M
        rows.append(
            {
                "corner": corner,
                "part": part,
                "point": point_name,
                "body": body,
                "x_m": p[0],
                "y_m": p[1],
                "z_m": p[2],
                "Fx_N": F[0],
                "Fy_N": F[1],
                "Fz_N": F[2],
                "Mx_Nm": M[0],
                "My_Nm": M[1],
                "Mz_Nm": M[2],
                "axial_force_N": axial,
            }
        )

    for c in CORNERS:
        cc = case.corners[c]
        u = cc.lines.directions
        for j, n in enumerate(LINK_NAMES):
            T = float(cc.tensions[j])
            label = link_label(c, n)
            add(c, label, "inboard", _inboard_body(c, n), cc.lines.inboard[j], T * u[j], axial=T)
            add(c, label, "outboard", "upright", cc.lines.outboard[j], -T * u[j], axial=T)
        add(c, "tire", "contact", "wheel", cc.tire_point, cc.tire_force, cc.tire_moment)
        for e in cc.extras:
            add(c, e.part, e.point_name, e.body, e.point, e.force, e.moment)
    return rows


def deformation_rows(vehicle, case: CaseLoads) -> list[dict]:
    """Per link: force, stretch, stress, strain, bond shear, Euler load, safety factors."""
    geo = all_corners(vehicle)
    rows = []
    for c in CORNERS:
        ks = corner_stiffnesses(vehicle, geo[c])
        axle = vehicle.axle(c)
        for j, n in enumerate(LINK_NAMES):
            ldef = getattr(axle.links, n)
            d = link_deformation(case.corners[c].tensions[j], ks[n], ldef, vehicle.materials[ldef.material])
            rows.append(
                {
                    "case": case.name,
                    "corner": c,
                    "link": link_label(c, n),
                    "material": ldef.material,
                    "force_N": d.force_N,
                    "stiffness_N_per_m": ks[n].total,
                    "stretch_mm": d.stretch_m * 1e3,
                    "tube_stretch_mm": d.tube_stretch_m * 1e3,
                    "stress_MPa": d.stress_Pa * 1e-6,
                    "strain_ue": d.strain * 1e6,
                    "bond_shear_MPa": d.bond_shear_Pa * 1e-6,
                    "euler_load_N": d.euler_load_N,
                    "buckling_sf": d.buckling_safety_factor,
                    "strength_MPa": d.strength_Pa * 1e-6,
                    "strength_sf": d.strength_safety_factor,
                }
            )
    return rows


def wheel_rows(vehicle, case: CaseLoads) -> list[dict]:
    """Per corner: camber and toe change from the link stretches (inboard ends held), and with
    the rack moved by the steering column's twist (front)."""
    geo = all_corners(vehicle)
    stretches = {}
    for c in CORNERS:
        ks = corner_stiffnesses(vehicle, geo[c])
        stretches[c] = np.array([case.corners[c].tensions[j] / ks[n].total for j, n in enumerate(LINK_NAMES)])
    i_steer = LINK_NAMES.index("steer")
    st = steering_twist(
        vehicle,
        {c: case.corners[c].tensions[i_steer] for c in ("fl", "fr")},
        {c: case.corners[c].lines.directions[i_steer] for c in ("fl", "fr")},
    )
    rows = []
    for c in CORNERS:
        cc = case.corners[c]
        d0 = corner_deflection(geo[c], cc.lines, stretches[c], R_wheel=cc.R_wheel)
        if c[0] == "f":
            motion = np.zeros((6, 3))
            motion[i_steer, 1] = st.rack_m
            d1 = corner_deflection(geo[c], cc.lines, stretches[c], motion, R_wheel=cc.R_wheel)
        else:
            d1 = d0
        rows.append(
            {
                "case": case.name,
                "corner": c,
                "camber_change_deg": math.degrees(d0.camber_change_rad),
                "toe_change_deg": math.degrees(d0.toe_change_rad),
                "toe_change_with_column_deg": math.degrees(d1.toe_change_rad),
                "wheel_centre_dx_mm": d0.wheel_centre_m[0] * 1e3,
                "wheel_centre_dy_mm": d0.wheel_centre_m[1] * 1e3,
                "wheel_centre_dz_mm": d0.wheel_centre_m[2] * 1e3,
                "rack_force_N": st.rack_force_N if c[0] == "f" else math.nan,
                "pinion_torque_Nm": st.pinion_torque_Nm if c[0] == "f" else math.nan,
                "shaft_twist_deg": math.degrees(st.shaft_twist_rad) if c[0] == "f" else math.nan,
                "column_twist_deg": math.degrees(st.column_twist_rad) if c[0] == "f" else math.nan,
                "rack_travel_mm": st.rack_m * 1e3 if c[0] == "f" else math.nan,
            }
        )
    return rows
