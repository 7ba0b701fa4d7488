"""The compliance tests: loads at the contact patch on the compliant car, settled to rest.

All four pads are held at their design heights (the wheels' contact points at
design ride height, the pad re-levelled once at every point so the pad's own
spring does not let the wheel sink) and loaded in phase, as in a corner or a
stop:

- ``lateral``: a lateral force at every contact patch (+y is to the car's left,
  as the tire forces in a left-hand corner);
- ``braking``: a rearward force at every contact patch with the wheel locked to
  the upright: outboard brakes, the upright reacts the brake torque;
- ``traction``: a forward force at the rear wheel centres only: the rear
  motors are inboard on the chassis and drive through driveshafts, so the
  upright carries the force at the hub and none of the torque; the front is
  not driven;
- ``aligning``: a torque about the vertical at every contact patch.

The steering wheel is held at centre by the steering robot, so the column's
torsional compliance and the rack's coupler are part of the front's answer, as
on a real K&C machine.
"""

from __future__ import annotations

import dataclasses as dc
import math

from fst_drake.kc.rows import AXLES, axle_columns, roll_moment, wheel_columns
from fst_drake.kc.sim_rig import NotSettled, SimulatedRig
from fst_drake.plant.layout import CORNERS
from fst_drake.plant.wheel_measures import camber_toe, steer_angle


@dc.dataclass(frozen=True)
class ComplianceProgramme:
    """Loads of the compliance tests (the zero-load reference is measured once and shared)."""

    lateral_N: tuple[float, ...] = (500.0, 1000.0, 1500.0, -500.0, -1000.0, -1500.0)
    braking_N: tuple[float, ...] = (500.0, 1000.0, 1500.0)  # braking force, applied rearward
    traction_N: tuple[float, ...] = (500.0, 1000.0, 1500.0)  # rear tractive force, forward
    aligning_Nm: tuple[float, ...] = (25.0, 50.0, -25.0, -50.0)
    tests: tuple[str, ...] = ("lateral", "braking", "traction", "aligning")


def _loads(test: str, value: float) -> dict[str, dict[str, float]]:
    """Pad load commands (without heights) of one test point."""
    if test == "lateral":
        return {c: {"fy_patch": value} for c in CORNERS}
    if test == "braking":
        return {c: {"fx_patch": -value} for c in CORNERS}
    if test == "traction":
        return {c: {"fx_centre": value} for c in ("rl", "rr")}
    if test == "aligning":
        return {c: {"mz": value} for c in CORNERS}
    raise ValueError(f"unknown compliance test {test!r}")


# Pad re-levelling: the contact point is held to this height error, in at most
# this many settles (each correction shrinks the error by the ratio of the
# wheel rate to the pad stiffness, about 1/10).
_LEVEL_TOL_M = 2e-6
_MAX_RELEVEL = 6

_INPUT_COLUMN = {
    "lateral": "fy_input_N",
    "braking": "braking_input_N",
    "traction": "traction_input_N",
    "aligning": "mz_input_Nm",
}


class ComplianceRig:
    """The simulated rig run through the compliance tests."""

    def __init__(self, vehicle, design_pad_z: dict[str, float], compliant: bool = True):
        self.rig = SimulatedRig(vehicle, compliant=compliant)
        self.target = dict(design_pad_z)
        self.pad_cmd = dict(design_pad_z)
        self.links = "compliant" if compliant else "rigid"
        self.reference: dict | None = None
        self._gain = {c: 1.0 for c in CORNERS}  # pad motion per wheel motion, learnt

    def hold(self, loads: dict[str, dict[str, float]]) -> None:
        """Settle, then re-level the pads until every contact point is at its target height.

        The pad is a stiff spring, so under load the wheel sits a little below
        it; a K&C machine holds the pad height in closed loop, and a point of a
        geometry with large bump steer would otherwise mix its kinematics in.
        Raising a pad raises its wheel by a little less (the pad spring and the
        suspension share the step), so each correction is scaled by the
        observed ratio of pad to wheel motion (a secant update kept from point
        to point): after the first point one correction usually suffices.
        """
        z_prev: dict[str, float] = {}
        for _ in range(_MAX_RELEVEL):
            cmds = {c: dict(loads.get(c, {}), pad_z=self.pad_cmd[c]) for c in CORNERS}
            self.rig.command(cmds)
            self.rig.settle()
            z = {c: float(self.rig.wheel(c).contact[2]) for c in CORNERS}
            for c, (dz_pad, z0) in z_prev.items():
                moved = z[c] - z0
                if abs(dz_pad) > 1e-7 and moved * dz_pad > 0:
                    self._gain[c] = min(2.0, max(1.0, dz_pad / moved))
            errors = {c: self.target[c] - z[c] for c in CORNERS}
            if max(abs(e) for e in errors.values()) < _LEVEL_TOL_M:
                return
            z_prev = {}
            for c in CORNERS:
                step = errors[c] * self._gain[c]
                self.pad_cmd[c] += step
                z_prev[c] = (step, z[c])
        raise NotSettled(
            f"the pads could not hold the wheels at their heights (error {max(map(abs, errors.values())):.1e} m)"
        )

    def _measure(self, test: str) -> dict:
        rig = self.rig
        row: dict = {
            "test": test,
            "links": self.links,
            "steering_wheel_deg": 0.0,
            "rack_m": float(rig.car.rack_joint.get_translation(rig.plant_context)),
        }
        loads = rig.pad_loads()
        wheels, fz = {}, {}
        for c in CORNERS:
            ci = rig.car.corners[c]
            w = rig.wheel(c)
            wheels[c] = w
            theta = float(ci.rocker_joint.get_angle(rig.plant_context))
            length, _ = ci.rocker_kin.coilover_length(theta)
            L = loads[c]
            row[f"{c}_pad_z_m"] = self.target[c]
            row[f"{c}_travel_m"] = float(w.contact[2] - self.target[c])
            row.update(wheel_columns(w, theta, length))
            fz[c] = float(L["f_patch"][2])
            row[f"{c}_pad_fx_N"] = float(L["f_patch"][0])
            row[f"{c}_pad_fy_N"] = float(L["f_patch"][1])
            row[f"{c}_pad_fz_N"] = fz[c]
            row[f"{c}_pad_mz_Nm"] = float(L["torque"][2])
            row[f"{c}_hub_fx_N"] = float(L["f_centre"][0])
            if self.reference is not None:
                ref = self.reference[c]
                X_WU = rig.upright_pose(c)
                d = X_WU.multiply(ref["p_U"]) - ref["contact"]
                row[f"{c}_patch_disp_x_m"], row[f"{c}_patch_disp_y_m"], row[f"{c}_patch_disp_z_m"] = map(float, d)
                camber, toe = camber_toe(w)
                row[f"{c}_camber_change_deg"] = math.degrees(camber - ref["camber"])
                row[f"{c}_toe_change_deg"] = math.degrees(toe - ref["toe"])
                row[f"{c}_steer_change_deg"] = math.degrees(steer_angle(w) - ref["steer"])
        for axle in AXLES:
            row.update(axle_columns(axle, wheels))
            row[f"{axle}_roll_moment_Nm"] = roll_moment(axle, wheels, fz)
        return row

    def _set_reference(self) -> None:
        self.reference = {}
        for c in CORNERS:
            w = self.rig.wheel(c)
            camber, toe = camber_toe(w)
            X_WU = self.rig.upright_pose(c)
            self.reference[c] = {
                "contact": w.contact.copy(),
                "p_U": X_WU.inverse().multiply(w.contact),
                "camber": camber,
                "toe": toe,
                "steer": steer_angle(w),
            }

    def run(self, programme: ComplianceProgramme | None = None) -> list[dict]:
        """All compliance tests; each test's rows start with the shared zero-load point."""
        p = programme or ComplianceProgramme()
        self.hold({})
        self._set_reference()
        zero = self._measure("reference")
        rows = []
        values = {"lateral": p.lateral_N, "braking": p.braking_N, "traction": p.traction_N, "aligning": p.aligning_Nm}
        for test in p.tests:
            points = [(0.0, dict(zero, test=test))]
            for value in values[test]:
                self.hold(_loads(test, value))
                points.append((value, self._measure(test)))
            points.sort(key=lambda vr: vr[0])
            for i, (value, row) in enumerate(points):
                row[_INPUT_COLUMN[test]] = value
                row["point"] = i
                rows.append(row)
        return rows
