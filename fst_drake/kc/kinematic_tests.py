"""The kinematic tests: parallel bump, opposite (roll) travel, steering sweep, on the rigid car.

Each rig point poses the rigid mechanism (:class:`~fst_drake.plant.mechanism.MechanismSolver`)
and records, per corner, the wheel's position and alignment, the kingpin
geometry, the rocker and coilover, the pad load by virtual work (with and
without the anti-roll bars), and the instantaneous rates of the corner's free
motion per metre of pad rise: camber and toe rates, motion ratio, the patch
material point's and the wheel centre's velocities (which give the roll-centre
and anti-dive/squat force lines) and the front- and side-view instant centres.

The roll centre is geometric: the front-view line through each contact patch
square to its motion (through the front-view instant centre) is the line along
which a lateral tire force does no work on the suspension; where the left and
right lines cross is the roll centre.
"""

from __future__ import annotations

import dataclasses as dc
import math

from fst_drake.kc.rows import AXLES, axle_columns, roll_moment, wheel_columns
from fst_drake.kc.static_forces import StaticForces, pad_force
from fst_drake.plant.layout import CORNERS
from fst_drake.plant.mechanism import AssemblyError, MechanismSolver
from fst_drake.plant.wheel_measures import (
    ackermann_percent,
    angle_rates,
    front_view_instant_centre,
    intersect_force_lines,
    point_velocity,
    side_view_instant_centre,
    steer_angle,
)


@dc.dataclass(frozen=True)
class KinematicProgramme:
    """Inputs of the kinematic tests."""

    bump_m: tuple[float, ...] = tuple(round(0.0025 * i, 6) for i in range(-16, 17))  # -40 ... +40 mm
    roll_deg: tuple[float, ...] = tuple(round(0.25 * i, 6) for i in range(-8, 9))  # -2 ... +2 deg
    steer_points: int = 12  # steering-wheel angles per side, centre to lock
    steer_centre_step_deg: float = 0.5  # for the on-centre steering ratio


class KinematicRig:
    """The rigid car on the rig, with its spring forces for the pad loads."""

    def __init__(self, car):
        self.car = car
        self.solver = MechanismSolver(car)
        self.forces = StaticForces(car, anti_roll_bars=True)
        self.forces_no_arb = StaticForces(car, anti_roll_bars=False)
        self.solver.reset()
        # Design pad heights: the contact points of the car as designed.
        self.z0 = {c: float(self.solver.wheel_pose(c).contact[2]) for c in CORNERS}
        w = {c: self.solver.wheel_pose(c) for c in CORNERS}
        self.design_track = {a: float(w[l].contact[1] - w[r].contact[1]) for a, (l, r) in AXLES.items()}
        # Straight-ahead steer angles (the static toe): Ackermann is about the steer added to them.
        self.design_steer = {c: steer_angle(w[c]) for c in ("fl", "fr")}

    # -- one rig point --------------------------------------------------------
    def point(
        self, test: str, pad_z: dict[str, float], steering_wheel: float = 0.0, inputs: dict[str, float] | None = None
    ) -> dict:
        """Pose the car and measure everything; returns one row."""
        s = self.solver
        try:
            s.solve(pad_z, steering_wheel)
        except AssemblyError as exc:
            where = ", ".join(f"{k} = {v:.4g}" for k, v in (inputs or {}).items())
            where = where or f"steering wheel at {math.degrees(steering_wheel):.1f} deg"
            raise AssemblyError(exc.corner, f"in the {test} test at {where}: {exc.detail}") from None
        row: dict = {"test": test, "links": "rigid"}
        row.update(inputs or {})
        row["steering_wheel_deg"] = math.degrees(steering_wheel)
        row["rack_m"] = float(self.car.rack_joint.get_translation(s.ctx))
        tau = self.forces.generalized(s.ctx)
        tau0 = self.forces_no_arb.generalized(s.ctx)
        wheels, fz, fz0, lines = {}, {}, {}, {}
        for c in CORNERS:
            ci = self.car.corners[c]
            w = s.wheel_pose(c)
            wheels[c] = w
            theta = s.rocker_angle(c)
            length, dl = ci.rocker_kin.coilover_length(theta)
            m = s.motion(c)
            row[f"{c}_pad_z_m"] = pad_z[c]
            row[f"{c}_travel_m"] = float(w.contact[2] - self.z0[c])
            row.update(wheel_columns(w, theta, length))
            fz[c] = pad_force(tau, m)
            fz0[c] = pad_force(tau0, m)
            row[f"{c}_pad_fz_N"] = fz[c]
            row[f"{c}_pad_fz_no_arb_N"] = fz0[c]
            # Rates per metre of pad rise.
            dcamber, dtoe = angle_rates(w, m.omega)
            row[f"{c}_camber_rate_deg_per_m"] = math.degrees(dcamber)
            row[f"{c}_toe_rate_deg_per_m"] = math.degrees(dtoe)
            row[f"{c}_motion_ratio"] = float(-dl * m.rocker_rate)  # coilover compression per wheel rise
            v_patch = point_velocity(m.omega, m.v_center, w.center, w.contact)
            lines[c] = (w.contact, v_patch)
            row[f"{c}_patch_dx_per_dz"] = float(v_patch[0])
            row[f"{c}_patch_dy_per_dz"] = float(v_patch[1])
            row[f"{c}_centre_dx_per_dz"] = float(m.v_center[0])
            row[f"{c}_centre_dy_per_dz"] = float(m.v_center[1])
            fy, fzic = front_view_instant_centre(m.omega, m.v_center, w.center, float(w.contact[0]))
            sx, szic = side_view_instant_centre(m.omega, m.v_center, w.center, float(w.contact[1]))
            row[f"{c}_fvic_y_m"], row[f"{c}_fvic_z_m"] = fy, fzic
            row[f"{c}_svic_x_m"], row[f"{c}_svic_z_m"] = sx, szic
        for axle, (l, r) in AXLES.items():
            row.update(axle_columns(axle, wheels))
            row[f"{axle}_roll_moment_Nm"] = roll_moment(axle, wheels, fz)
            row[f"{axle}_roll_moment_no_arb_Nm"] = roll_moment(axle, wheels, fz0)
            y, z = intersect_force_lines(*lines[l], *lines[r])
            row[f"{axle}_roll_centre_y_m"], row[f"{axle}_roll_centre_z_m"] = y, z
        if test == "steer":
            row["ackermann_pct"] = ackermann_percent(
                steer_angle(wheels["fl"]) - self.design_steer["fl"],
                steer_angle(wheels["fr"]) - self.design_steer["fr"],
                self.wheelbase,
                self.design_track["front"],
            )
        return row

    @property
    def wheelbase(self) -> float:
        v = self.car.vehicle
        return v.wheelbase_m

    # -- the tests ------------------------------------------------------------
    def _sweep(self, values, make_point) -> list[dict]:
        """Rows for ``values`` in ascending order, solved from the design pose outward both
        ways so that Newton always starts next to the answer."""
        values = sorted(values)
        up = [v for v in values if v >= 0.0]
        down = [v for v in values if v < 0.0][::-1]
        found = {}
        for branch in (up, down):
            self.solver.reset()
            for v in branch:
                found[v] = make_point(v)
        rows = [found[v] for v in values]
        for i, r in enumerate(rows):
            r["point"] = i
        return rows

    def bump(self, travels_m) -> list[dict]:
        """Parallel bump and rebound: all four pads up by the same travel."""
        return self._sweep(
            travels_m, lambda dz: self.point("bump", {c: self.z0[c] + dz for c in CORNERS}, inputs={"bump_input_m": dz})
        )

    def roll(self, angles_deg) -> list[dict]:
        """Opposite travel: the left pads up and the right ones down by (track/2) tan(angle)."""

        def make(phi):
            pads = {}
            for axle, (l, r) in AXLES.items():
                h = 0.5 * self.design_track[axle] * math.tan(math.radians(phi))
                pads[l], pads[r] = self.z0[l] + h, self.z0[r] - h
            return self.point("roll", pads, inputs={"roll_input_deg": phi})

        return self._sweep(angles_deg, make)

    def steer(self, points: int) -> list[dict]:
        """Steering sweep lock to lock, pads held at their design heights.

        Lock is the steering wheel's range or the rack's end stop, whichever
        comes first (the solver itself does not stop the rack).
        """
        st = self.car.vehicle.steering
        lock = min(float(st.steering_wheel_range), float(st.rack_travel_limit) / abs(self.car.rack_ratio))
        angles = [lock * i / points for i in range(-points, points + 1)]
        return self._sweep(angles, lambda theta: self.point("steer", dict(self.z0), steering_wheel=theta))

    def steering_ratio(self, step_deg: float) -> float:
        """Steering-wheel angle per mean front-wheel steer angle, on centre (central difference)."""
        mean = []
        for theta in (step_deg, -step_deg):
            self.solver.reset()
            row = self.point("steer", dict(self.z0), steering_wheel=math.radians(theta))
            mean.append(0.5 * (row["fl_steer_deg"] + row["fr_steer_deg"]))
        return 2.0 * step_deg / (mean[0] - mean[1])


def run_kinematics(car, programme: KinematicProgramme | None = None) -> tuple[list[dict], dict]:
    """All kinematic tests on a rigid car. Returns (rows, extras) with extras the on-centre steering ratio."""
    p = programme or KinematicProgramme()
    rig = KinematicRig(car)
    rows = rig.bump(p.bump_m) + rig.roll(p.roll_deg) + rig.steer(p.steer_points)
    extras = {
        "steering_ratio": rig.steering_ratio(p.steer_centre_step_deg),
        "design_pad_z": dict(rig.z0),
        "design_track": dict(rig.design_track),
        "wheelbase": rig.wheelbase,
    }
    return rows, extras
