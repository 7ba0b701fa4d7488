"""Quasi-static link loads: each upright in equilibrium under its tire force and its own inertia.

The free body is the upright with its wheel (the masses the plant gives the
upright and wheel bodies). It carries

- the tire's force (and moment, if known) at the contact patch;
- its weight and d'Alembert inertia, ``m_u (g - a)``, at the wheel centre;
- for a driven wheel whose motor is on the chassis (the FST 05e's inboard
  motors) the driveshaft's torque about the spin axis, which makes the
  tractive force act on the upright as if at the hub. ``drive_reaction="upright"``
  leaves it out, which is what the plant does today (its motor torque acts
  between wheel and upright, like a hub motor);
- the six link forces, from ``J^T T = W`` (:mod:`fst_drake.mechanics.upright_statics`)
  with the link lines at design.

The brake torque of an outboard caliper is internal to this free body.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.loads.cases.load_case_file import LoadCaseDef
from fst_drake.loads.cases.steady_turn import RESIDUAL_FRACTION, SteadyTurn, SteadyTurnModel
from fst_drake.mechanics.upright_statics import LinkLines, corner_wrench, design_lines, link_tensions
from fst_drake.mechanics.weight_transfer import ContactLoads, G, WeightTransfer
from fst_drake.plant.geometry import all_corners
from fst_drake.plant.layout import CORNERS

DRIVE_REACTIONS = ("chassis", "upright")


@dc.dataclass(frozen=True)
class CornerLoads:
    corner: str
    lines: LinkLines
    wrench: np.ndarray  # external, about the wheel centre
    tensions: np.ndarray  # N, LINK_NAMES order


@dc.dataclass(frozen=True)
class QuasiStaticCase:
    name: str
    case: LoadCaseDef
    contacts: ContactLoads
    corners: dict[str, CornerLoads]
    turn: SteadyTurn | None = None  # the steady-turn solve (steer, pose, tires), when used
    note: str = ""  # why the method used is not the one asked for, if so


class QuasiStaticCar:
    """Quasi-static load cases on one vehicle."""

    def __init__(
        self,
        vehicle,
        front_roll_share: float | None = None,
        brake_share: float | None = None,
        drive_reaction: str = "chassis",
        method: str = "steady_turn",
    ):
        if method not in ("steady_turn", "design"):
            raise ValueError(f"method must be 'steady_turn' or 'design', got {method!r}")
        self.method = method
        self._turn_model = None
        if drive_reaction not in DRIVE_REACTIONS:
            raise ValueError(f"drive_reaction must be one of {DRIVE_REACTIONS}, got {drive_reaction!r}")
        self.vehicle = vehicle
        self.transfer = WeightTransfer(vehicle, front_roll_share=front_roll_share, brake_share=brake_share)
        self.geometry = all_corners(vehicle)
        self.lines = {c: design_lines(self.geometry[c]) for c in CORNERS}
        self.drive_reaction = drive_reaction

    def unsprung_mass(self, corner: str) -> float:
        return self.vehicle.unsprung_mass(corner)

    def corner_loads(
        self,
        corner: str,
        force: np.ndarray,
        point: np.ndarray,
        moment: np.ndarray | None,
        accel: np.ndarray,
        az_g: float = 1.0,
        drive_torque: float = 0.0,
        yaw_rate: float = 0.0,
        speed: float = 0.0,
    ) -> CornerLoads:
        """Link tensions of one corner; ``yaw_rate`` and ``speed`` give the spinning wheel's
        gyroscopic moment in a steady turn (``Omega z x I_spin (v / R) spin_axis``)."""
        lines = self.lines[corner]
        g = self.geometry[corner]
        spin = g.R_wheel[:, 1]
        torque = drive_torque if self.drive_reaction == "chassis" else 0.0
        i_spin = self.vehicle.axle(corner).unsprung.wheel_inertia[1]
        H = i_spin * (speed / g.wheel_center[2]) * spin
        dH = np.cross(np.array([0.0, 0.0, yaw_rate]), H)
        W = corner_wrench(
            lines,
            force,
            point,
            moment,
            self.unsprung_mass(corner),
            np.array([0.0, 0.0, -G * az_g]),
            accel,
            spin,
            torque,
            dH,
        )
        return CornerLoads(corner=corner, lines=lines, wrench=W, tensions=link_tensions(lines, W))

    @property
    def turn_model(self) -> SteadyTurnModel:
        if self._turn_model is None:
            self._turn_model = SteadyTurnModel(self.vehicle, self.transfer)
        return self._turn_model

    def solve(self, name: str, case: LoadCaseDef) -> QuasiStaticCase:
        contacts = self.transfer.solve(case.ax_g, case.ay_g, case.az_g, case.speed_mps, case.tire_limit)
        radius = getattr(case, "radius_m", 0.0) or None
        steer = getattr(case, "steer_deg", None)
        wheel = getattr(case, "steering_wheel_deg", None)
        if (
            self.method == "steady_turn"
            and case.speed_mps > 0.5
            and case.ay_g != 0.0
            and not contacts.limited
            and not contacts.wheel_lift
        ):
            result = self.solve_turn(name, case, contacts, radius, steer, wheel)
            # A steady turn the full model cannot balance (beyond the tires' grip
            # at the solved loads) is no answer: use the classic method, and say so.
            limit = RESIDUAL_FRACTION * self.transfer.mass.mass * G
            if result.turn is None or result.turn.residual_N <= limit:
                return result
            design = self._solve_design(name, case, contacts)
            return dc.replace(
                design,
                note=f"the steady turn did not balance (residual {result.turn.residual_N:.0f} N "
                f"> {limit:.0f} N, beyond the tires' grip?): lines at design used",
            )
        return self._solve_design(name, case, contacts)

    def solve_turn(
        self,
        name: str,
        case: LoadCaseDef,
        contacts: ContactLoads,
        radius_m: float | None = None,
        steer_deg: float | None = None,
        steering_wheel_deg: float | None = None,
    ) -> QuasiStaticCase:
        """The steady turn (:class:`SteadyTurnModel`): steered, posed corners, tire forces and moments in
        each wheel's axes, rear drive reacted by the chassis-mounted motors. ``steering_wheel_deg``
        (measured, optional) picks the root of the same equations (:meth:`SteadyTurnModel.solve`)."""
        tm = self.turn_model
        turn = tm.solve(
            contacts,
            radius_m=radius_m,
            steer_deg=steer_deg,
            brake_share=self.transfer.brake_share,
            steering_wheel_deg=steering_wheel_deg,
        )
        RT = turn.R_road.T
        w = RT @ np.array([0.0, 0.0, turn.yaw_rate_radps])
        a_cg = np.array([contacts.ax_mps2, contacts.ay_mps2, 0.0])
        cg = self.transfer.mass.cg
        corners, tires = {}, {}
        for c in CORNERS:
            t = turn.tires[c]
            a_u = RT @ a_cg + np.cross(w, np.cross(w, t.wheel_centre - cg))
            dH = np.cross(w, tm.i_spin[c] * t.spin_rate_radps * t.spin_axis)
            torque = t.drive_torque_Nm if (self.drive_reaction == "chassis" and c[0] == "r") else 0.0
            lines = turn.lines[c]
            W = corner_wrench(
                lines,
                t.force,
                t.point,
                t.moment,
                self.unsprung_mass(c),
                RT @ np.array([0, 0, -G * case.az_g]),
                a_u,
                t.spin_axis,
                torque,
                dH,
            )
            corners[c] = CornerLoads(corner=c, lines=lines, wrench=W, tensions=link_tensions(lines, W))
            old = contacts.tires[c]
            tires[c] = dc.replace(old, point=t.point, force=t.force, drive_torque_Nm=t.drive_torque_Nm)
        contacts = dc.replace(contacts, tires=tires)
        return QuasiStaticCase(name=name, case=case, contacts=contacts, corners=corners, turn=turn)

    def _solve_design(self, name: str, case: LoadCaseDef, contacts: ContactLoads) -> QuasiStaticCase:
        accel = np.array([contacts.ax_mps2, contacts.ay_mps2, 0.0])
        # A steady turn at this speed: yaw rate a_y / v.
        yaw_rate = contacts.ay_mps2 / case.speed_mps if case.speed_mps > 0.5 else 0.0
        corners = {}
        for c in CORNERS:
            t = contacts.tires[c]
            corners[c] = self.corner_loads(
                c, t.force, t.point, None, accel, case.az_g, t.drive_torque_Nm, yaw_rate, case.speed_mps
            )
        return QuasiStaticCase(name=name, case=case, contacts=contacts, corners=corners)


METHODS = ("steady_turn", "design")
