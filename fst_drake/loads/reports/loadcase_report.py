"""``fst-drake loadcase``: quasi-static load cases from accelerations, written as tables and plots.

Writes to the output folder:

- ``contact_forces.csv``: per case and corner the contact-patch force (vehicle
  axes), the tire's peak mu and how much of its friction ellipse is used;
- ``link_loads.csv``: per case and link the axial force (positive tension);
- ``case_<name>.csv``: the force at every hardpoint (link ends, contact patch)
  at design, vehicle coordinates;
- ``deformation.csv``, ``wheel_deflection.csv``: link stretches, stresses,
  safety factors and the camber/toe change they make;
- ``compliance_per_unit_load.csv``: each corner's camber and toe change per
  1 kN (x, y, z) or 100 N m (about z) at its patch, from the links alone;
- ``assumptions.txt``: roll stiffness split (and where it came from), brake
  balance, mass, CG, drive-torque reaction;
- ``plots/link_loads.png``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from fst_drake.loads.cases.load_case_file import LoadCaseDef
from fst_drake.loads.cases.quasi_static import QuasiStaticCar, QuasiStaticCase
from fst_drake.loads.reports.case_tables import CaseLoads, CornerCase, deformation_rows, hardpoint_rows, wheel_rows
from fst_drake.loads.reports.plots import case_bars
from fst_drake.mechanics.compliance_matrix import compliance_rows
from fst_drake.output import write_csv
from fst_drake.plant.geometry import LINK_NAMES, link_label
from fst_drake.plant.layout import CORNERS


def case_loads(qc: QuasiStaticCase) -> CaseLoads:
    corners = {}
    for c in CORNERS:
        t = qc.contacts.tires[c]
        cl = qc.corners[c]
        corners[c] = CornerCase(
            corner=c,
            lines=cl.lines,
            tensions=cl.tensions,
            tire_point=t.point,
            tire_force=t.force,
            tire_moment=np.zeros(3) if qc.turn is None else qc.turn.tires[c].moment,
        )
    return CaseLoads(name=qc.name, corners=corners)


def run_cases(
    vehicle,
    cases: dict[str, LoadCaseDef],
    out: Path,
    front_roll_share: float | None = None,
    drive_reaction: str = "chassis",
    plots: bool = True,
    method: str = "steady_turn",
) -> tuple[QuasiStaticCar, list[QuasiStaticCase], list[dict], list[dict]]:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    qs = QuasiStaticCar(vehicle, front_roll_share=front_roll_share, drive_reaction=drive_reaction, method=method)
    results = [qs.solve(name, case) for name, case in cases.items()]
    contact_rows, link_rows, deform, wheels = [], [], [], []
    for qc in results:
        for c in CORNERS:
            t = qc.contacts.tires[c]
            contact_rows.append(
                {
                    "case": qc.name,
                    "corner": c,
                    "x_m": t.point[0],
                    "y_m": t.point[1],
                    "z_m": t.point[2],
                    "Fx_N": t.force[0],
                    "Fy_N": t.force[1],
                    "Fz_N": t.force[2],
                    "mu_x": t.mu_x,
                    "mu_y": t.mu_y,
                    "friction_use": t.utilisation,
                    "tire_limited": t.limited,
                    "drive_torque_Nm": t.drive_torque_Nm,
                }
            )
            for j, n in enumerate(LINK_NAMES):
                link_rows.append(
                    {"case": qc.name, "corner": c, "link": link_label(c, n), "force_N": qc.corners[c].tensions[j]}
                )
        cl = case_loads(qc)
        write_csv(out / f"case_{qc.name}.csv", hardpoint_rows(cl))
        deform += deformation_rows(vehicle, cl)
        wheels += wheel_rows(vehicle, cl)
    write_csv(out / "contact_forces.csv", contact_rows)
    write_csv(out / "link_loads.csv", link_rows)
    write_csv(out / "deformation.csv", deform)
    write_csv(out / "wheel_deflection.csv", wheels)
    write_csv(out / "compliance_per_unit_load.csv", compliance_rows(vehicle))
    (out / "assumptions.txt").write_text("\n".join(assumption_lines(qs, front_roll_share)) + "\n")
    if plots:
        pdir = out / "plots"
        pdir.mkdir(exist_ok=True)
        case_bars(
            pdir / "link_loads.png",
            [qc.name for qc in results],
            {qc.name: {c: qc.corners[c].tensions for c in CORNERS} for qc in results},
            "quasi-static link loads",
        )
    return qs, results, deform, wheels


def assumption_lines(qs: QuasiStaticCar, given_share: float | None) -> list[str]:
    t = qs.transfer
    src = (
        "given (--front-roll-share)"
        if given_share is not None
        else "from the car: springs x installation ratio^2 + ARB, tires in series (loads/roll_stiffness.py)"
    )
    return [
        f"mass {t.mass.mass:.1f} kg, CG x = {t.mass.cg[0]:.3f} m, z = {t.mass.cg[2]:.3f} m (vehicle coordinates)",
        f"front roll stiffness share {t.front_roll_share:.3f}, {src}",
        f"front braking share {t.brake_share:.3f} (brakes.yaml hydraulics)",
        "lateral force split between the axles for no yaw moment about the CG; within an axle by load",
        "traction on the rear axle, equal left/right; the driveshaft torque reacted by "
        + ("the chassis (inboard motors)" if qs.drive_reaction == "chassis" else "the upright (as the plant does)"),
        "tire horizontal force capped at the friction ellipse of the .tir peak mu at each tire's load",
        (
            "turns (speed and ay, within the tires' grip): steer, body slip and drive solved from the tire model's "
            "balance, corners posed on the K&C rig's plant at that steer and travel, tire forces and moments in each "
            "wheel's axes; other cases: "
            if qs.method == "steady_turn"
            else ""
        )
        + "aligning and overturning moments not estimated (zero); link lines at design (no steer, no travel)",
    ]


def summary_lines(results: list[QuasiStaticCase], deform: list[dict], wheels: list[dict]) -> list[str]:
    lines = [
        f"{'case':<18} {'ax g':>6} {'ay g':>6} {'az g':>5} {'v m/s':>6}  {'max T N':>8}  {'max C N':>8}  "
        f"{'min buckling SF':>15}  limited"
    ]
    for qc in results:
        T = np.concatenate([qc.corners[c].tensions for c in CORNERS])
        sf = min((r["buckling_sf"] for r in deform if r["case"] == qc.name), default=math.inf)
        lines.append(
            f"{qc.name:<18} {qc.case.ax_g:6.2f} {qc.case.ay_g:6.2f} {qc.case.az_g:5.2f} "
            f"{qc.case.speed_mps:6.1f}  {T.max():8.0f}  {T.min():8.0f}  {sf:15.2f}  "
            f"{'yes' if qc.contacts.limited else 'no'}"
        )
    return lines
