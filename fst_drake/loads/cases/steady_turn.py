"""The steady turn: the car posed on the K&C rig's plant with its steer, its tires' forces and moments
in the wheels' own axes, and the whole car in balance (the ``steady_turn`` method of ``fst-drake loadcase``).
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.loads.cases.numerics import newton
from fst_drake.mechanics.upright_statics import LinkLines, corner_wrench, link_tensions
from fst_drake.mechanics.weight_transfer import ContactLoads, G, WeightTransfer
from fst_drake.plant.geometry import LINK_NAMES, all_corners
from fst_drake.plant.layout import CORNERS

# A steady turn counts as balanced when the whole car's worst force or moment imbalance is
# under this fraction of its weight (about 3 N here).
RESIDUAL_FRACTION = 1e-3


@dc.dataclass(frozen=True)
class TurnTire:
    """One tire in the steady turn (chassis/vehicle axes; the moment is about the contact point)."""

    corner: str
    point: np.ndarray
    force: np.ndarray
    moment: np.ndarray
    slip_angle_rad: float
    slip_ratio: float
    inclination_rad: float
    steer_rad: float  # the wheel's heading angle, + left
    drive_torque_Nm: float  # driveshaft torque on the wheel about the spin axis (chassis-mounted motors)
    spin_axis: np.ndarray
    spin_rate_radps: float
    wheel_centre: np.ndarray


@dc.dataclass(frozen=True)
class SteadyTurn:
    radius_m: float
    yaw_rate_radps: float
    body_slip_rad: float  # at the CG
    steering_wheel_rad: float
    longitudinal_N: float  # the tires' longitudinal effort (drive > 0, brakes < 0)
    travel_m: dict[str, float]  # contact-point rise from design, chassis held
    tires: dict[str, TurnTire]
    lines: dict[str, LinkLines]
    residual_N: float  # the whole car's worst force/moment imbalance left
    R_road: np.ndarray  # road axes from chassis axes (roll and pitch of the chassis on the road)

    @property
    def front_steer_deg(self) -> float:
        return float(np.degrees(0.5 * (self.tires["fl"].steer_rad + self.tires["fr"].steer_rad)))


class SteadyTurnModel:
    """The car in a steady turn on the K&C rig's plant, posed exactly.

    - The turn: yaw rate ``r = v / R`` (``R`` the case's ``radius_m``, or ``v^2 / |ay|``), the CG
      moving at the case's speed with a body slip angle ``beta``.
    - The tires: each wheel's contact frame at its pose (ISO-W axes of the steered, cambered
      wheel), its slip velocity from the car's motion, and the .tir Magic Formula (mounted
      side as the simulation mounts it) for Fx, Fy and the moments at the contact frame's
      slips, with the vertical loads of the weight transfer.
    - Unknowns: steering-wheel angle, body slip, the longitudinal effort and each tire's slip
      ratio; equations: the whole car's force and yaw balances (``sum F = m a + drag``, no yaw
      moment about the CG, aligning moments included), the rear drive split equally between
      the rear tires (brakes by their balance when the effort is negative) and free-rolling
      front wheels (no moment about the spin axis).
    - The pose and the vertical loads, solved with the rest: the chassis held, the road plane
      under it (heave, roll, pitch) from the whole car's vertical, roll and pitch balances (tire
      forces and moments where the patches are, aero along the chassis axes, gravity, ``m a``,
      the spinning wheels' ``Omega x H``), each pad at the height where the corner's free motion
      is in equilibrium (virtual work: springs, bars, gravity, the tire force and moment at the
      patch, the unsprung inertia and gyroscopic moment, the rear driveshaft torque), each tire's
      load from its deflection on that plane (the simulation's vertical model). The lateral
      transfer (elastic, geometric, overturning moments, gyroscopic) is the suspension's own;
      the weight transfer's loads are only the first guess. Link lines read at that pose.
    - The compliance (``compliant``, on by default; the plant's links are compliant): the rig
      poses the rigid mechanism, then each upright is moved by its links' stretch under the solved
      link loads (``T / k``, the plant's link stiffnesses) and, at the front, by the rack's travel
      under the tie rods' pull against the steering column (c-factor, column stiffness), and the
      whole problem is solved again with the tires there until loads and deflections agree. This
      is the compliance steer and camber (~0.06-0.09 deg of rear toe, ~0.1 deg of camber on the
      skid pad); the steering wheel then maps to the road wheels as on the compliant car.
    """

    def __init__(self, vehicle, transfer: WeightTransfer):
        from fst_drake.forces.suspension import SuspensionForces
        from fst_drake.plant.mechanism import MechanismSolver, rigid_car
        from fst_drake.tires.magic_formula import TireModel
        from fst_drake.tires.tire_system import corner_side

        self.vehicle = vehicle
        self.transfer = transfer
        self.car = rigid_car(vehicle)
        self.solver = MechanismSolver(self.car)
        self.solver.reset()
        self.plant = self.car.plant
        self._springs = SuspensionForces(self.car)
        self._springs_ctx = self._springs.CreateDefaultContext()
        self.z0 = {c: float(self.solver.wheel_pose(c).contact[2]) for c in CORNERS}
        self.tires = {}
        for c in CORNERS:
            t = TireModel.from_file(vehicle.tire_path("front" if c[0] == "f" else "rear"))
            self.tires[c] = t.variant(mount_side=corner_side(c, t.mount_side))
        self.mass = transfer.mass
        u = {c: vehicle.axle(c).unsprung for c in CORNERS}
        self.m_u = {c: vehicle.unsprung_mass(c) for c in CORNERS}
        self.i_spin = {c: u[c].wheel_inertia[1] for c in CORNERS}
        self._pose_key = None
        self._at_pose = {}
        self.plane = np.zeros(3)
        from fst_drake.tires.vertical import VerticalModel

        self.vertical = {c: VerticalModel(self.tires[c].c, self.tires[c].tir) for c in CORNERS}
        self._wc0 = {c: self.solver.wheel_pose(c).center.copy() for c in CORNERS}
        self.R_rc = np.eye(3)  # road axes from chassis axes (the chassis rolled and pitched on the road)
        self.o_road = np.zeros(3)  # a point of the road plane, chassis coordinates
        # The links' compliance (the plant's compliant links and steering column): each upright's
        # small motion under the solved link loads, applied to the rigidly posed wheel.
        from fst_drake.mechanics.deformation import corner_stiffnesses

        geo = all_corners(vehicle)
        self.link_k = {c: np.array([corner_stiffnesses(vehicle, geo[c])[n].total for n in LINK_NAMES]) for c in CORNERS}
        self.compliant = True
        self.twists = {c: np.zeros(6) for c in CORNERS}  # [v (m); w (rad)] about the wheel centre, chassis axes

    def road_plane(self, Fz: dict[str, float], spin: float) -> None:
        """The road plane seen from the held chassis: through each wheel's lowest point at the
        tire's own loaded radius under its load (the rig's pads are at the design radius)."""
        pts = []
        for c in CORNERS:
            wp = self.solver.wheel_pose(c)
            d = self.vertical[c].loaded_radius(max(Fz[c], 0.0), spin) - float(wp.center[2] - wp.contact[2])
            pts.append(wp.contact - np.array([0.0, 0.0, d]))
        pts = np.array(pts)
        A = np.column_stack([np.ones(4), pts[:, 0], pts[:, 1]])
        self.set_plane(np.linalg.lstsq(A, pts[:, 2], rcond=None)[0])

    def set_plane(self, plane) -> None:
        """The road plane ``z = a + b x + c y`` in chassis coordinates (``plane = (a, b, c)``): the
        chassis's heave, pitch and roll on the road."""
        a, b, cc = (float(v) for v in plane)
        self.plane = np.array([a, b, cc])
        n = np.array([-b, -cc, 1.0]) / np.linalg.norm([-b, -cc, 1.0])
        ez = np.array([0.0, 0.0, 1.0])
        k = np.cross(n, ez)
        s_, c_ = np.linalg.norm(k), float(n @ ez)
        if s_ < 1e-15:
            self.R_rc = np.eye(3)
        else:
            k = k / s_
            K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
            self.R_rc = np.eye(3) + s_ * K + (1 - c_) * K @ K
        self.o_road = np.array([0.0, 0.0, a])

    # -- the mechanism ----------------------------------------------------------------
    def pose(self, steering_wheel: float, pads: dict[str, float]) -> None:
        key = (float(steering_wheel), tuple(float(pads[c]) for c in CORNERS))
        if key != self._pose_key:
            self.solver.solve(dict(pads), steering_wheel)
            self._pose_key = key
            self._at_pose = {}

    def _cached(self, name: str, make):
        """A quantity of the current pose, computed once per pose."""
        if name not in self._at_pose:
            self._at_pose[name] = make()
        return self._at_pose[name]

    def _wheel(self, c: str):
        return self._cached(("wheel", c), lambda: self.solver.wheel_pose(c))

    def _deflected(self, c: str):
        """The wheel at the pose moved by its upright's compliance twist (links stretched, rack
        moved by the column's twist): what the tire sees."""
        wp = self._wheel(c)
        tw = self.twists[c]
        if not np.any(tw):
            return wp
        from fst_drake.mechanics.deformation import rotation_of
        from fst_drake.plant.wheel_measures import contact_point

        R = rotation_of(tw[3:]) @ wp.R_hub
        centre = wp.center + tw[:3]
        radius = float(np.linalg.norm(wp.contact - wp.center))
        return dc.replace(wp, R_hub=R, center=centre, contact=contact_point(centre, R[:, 1], radius))

    def _motion(self, c: str):
        return self._cached(("motion", c), lambda: self.solver.motion(c))

    def _lines(self, c: str) -> LinkLines:
        from fst_drake.plant.geometry import LINK_NAMES

        ci = self.car.corners[c]
        ctx = self.solver.ctx
        ev = self.plant.EvalBodyPoseInWorld
        inb = np.array([ev(ctx, ci.links[n].body_in).multiply(ci.links[n].p_in) for n in LINK_NAMES])
        outb = np.array([ev(ctx, ci.links[n].body_out).multiply(ci.links[n].p_out) for n in LINK_NAMES])
        return LinkLines(LINK_NAMES, inb, outb, ev(ctx, ci.upright).translation().copy())

    def _tau(self, az_g: float) -> np.ndarray:
        """Springs, bars and gravity (scaled by the load factor) on the held car, at rest."""

        def make():
            q = self.plant.GetPositions(self.solver.ctx)
            x = np.concatenate([q, np.zeros(self.plant.num_velocities())])
            self._springs.GetInputPort("plant_state").FixValue(self._springs_ctx, x)
            tau = np.asarray(self._springs.GetOutputPort("generalized_force").Eval(self._springs_ctx)).copy()
            return tau + az_g * self.plant.CalcGravityGeneralizedForces(self.solver.ctx)

        return self._cached(("tau", float(az_g)), make)

    # -- the tires at the current pose -------------------------------------------------
    def _tires(
        self,
        Fz: dict[str, float] | None,
        kappa: np.ndarray,
        beta: float,
        v: float,
        r: float,
    ) -> dict[str, TurnTire]:
        """The four tires at the current pose and road plane. ``Fz`` None: each tire's vertical
        load from its deflection on the road plane (the vertical model the simulation uses)."""
        from fst_drake.plant.wheel_measures import steer_angle
        from fst_drake.tires.axes import contact_frame
        from fst_drake.tires.road import FlatRoad

        Rr, o = self.R_rc, self.o_road
        cg = Rr @ (self.mass.cg - o)  # road coordinates
        v_cg = v * np.array([np.cos(beta), np.sin(beta), 0.0])
        w = np.array([0.0, 0.0, r])
        out = {}
        for i, c in enumerate(CORNERS):
            wp = self._deflected(c)
            centre = Rr @ (wp.center - o)
            X = np.hstack([Rr @ wp.R_hub, centre.reshape(3, 1)])
            vc = v_cg + np.cross(w, centre - cg)
            cf = contact_frame([list(row) for row in X], list(w) + list(vc), FlatRoad())
            vert = self.vertical[c]
            roll = abs(cf.vx) * (1.0 + float(kappa[i]))  # the wheel's spin times its effective radius
            if Fz is None:
                # Steady: no deflection rate; the spin from the effective rolling radius (two passes).
                fz, _, re = vert.load(cf.loaded_radius, 0.0, roll / cf.loaded_radius, 0.0, 0.0)
                if re > 0.0:
                    fz, _, re = vert.load(cf.loaded_radius, 0.0, roll / re, 0.0, 0.0)
            else:
                fz = max(float(Fz[c]), 0.0)
                re = vert.effective_radius(fz, roll / cf.loaded_radius)
            alpha = float(np.arctan2(cf.vy, abs(cf.vx)))
            mf = self.tires[c].evaluate(fz, kappa[i], alpha, cf.inclination, Vx=abs(cf.vx))
            fx, fy, mz, mx, my = (float(np.asarray(a).reshape(-1)[0]) for a in (mf.Fx, mf.Fy, mf.Mz, mf.Mx, mf.My))
            if fz <= 0.0:
                fx = fy = mz = mx = my = 0.0
            F = Rr.T @ np.array(cf.to_world(fx, fy, fz))
            M = Rr.T @ np.array(cf.to_world(mx, my, mz))
            p = Rr.T @ np.array(cf.point) + o
            spin = wp.spin_axis
            # The wheel's spin balance: what the driveshaft must give (zero on a free-rolling wheel).
            T = -float(spin @ (np.cross(p - wp.center, F) + M))
            out[c] = TurnTire(
                corner=c,
                point=p,
                force=F,
                moment=M,
                slip_angle_rad=alpha,
                slip_ratio=float(kappa[i]),
                inclination_rad=float(cf.inclination),
                steer_rad=float(steer_angle(wp)),
                drive_torque_Nm=T,
                spin_axis=spin.copy(),
                spin_rate_radps=float(roll / re) if re > 0.0 else float(abs(cf.vx) / cf.loaded_radius),
                wheel_centre=wp.center.copy(),
            )
        return out

    # -- the whole car's balance ------------------------------------------------------------
    def _car_balance(
        self, tt: dict[str, TurnTire], v: float, beta: float, r: float, a_cg: np.ndarray, az: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """The whole car's (force, moment about its CG) imbalance, road axes: tires, aero (drag
        along -x and downforce along -z of the chassis, as the plant applies it), gravity, the
        d'Alembert force ``-m a`` and the spinning wheels' ``dH/dt = Omega x H``."""
        from fst_drake.mechanics.weight_transfer import aero_forces

        Rr, o = self.R_rc, self.o_road
        m = self.mass.mass
        # The CG at the pose: the unsprung masses move with their corners.
        cg_c = self.mass.cg + sum(self.m_u[c] * (tt[c].wheel_centre - self._wc0[c]) for c in CORNERS) / m
        cg = Rr @ (cg_c - o)
        w = np.array([0.0, 0.0, r])
        # Airspeed along the chassis x axis at the chassis origin (the plant's definition).
        v_cg = v * np.array([np.cos(beta), np.sin(beta), 0.0])
        u = float((Rr.T @ (v_cg + np.cross(w, Rr @ (np.zeros(3) - o) - cg)))[0])
        D, L, pa = aero_forces(self.vehicle, u)
        f_aero = Rr @ np.array([-np.sign(u) * D, 0.0, -L])
        F = sum(Rr @ t.force for t in tt.values()) + f_aero + np.array([0.0, 0.0, -m * G * az]) - m * a_cg
        M = np.cross(Rr @ (pa - o) - cg, f_aero) if self.vehicle.aero is not None else np.zeros(3)
        for c, t in tt.items():
            M = M + np.cross(Rr @ (t.point - o) - cg, Rr @ t.force) + Rr @ t.moment
            M = M - np.cross(w, self.i_spin[c] * t.spin_rate_radps * (Rr @ t.spin_axis))
        return F, M

    def _corner_work(self, tt: dict[str, TurnTire], a_cg: np.ndarray, r: float, az: float) -> np.ndarray:
        """Each corner's virtual work per metre of its free motion, chassis held at the pose (N):
        springs, bars, gravity, the tire's force and moment at its contact point, the upright and
        wheel's inertia and gyroscopic moment, and the driveshaft's torque on a rear wheel."""
        from fst_drake.plant.wheel_measures import point_velocity

        RT = self.R_rc.T
        cg = self.mass.cg
        w = RT @ np.array([0.0, 0.0, r])
        a_c = RT @ a_cg
        # Gravity in chassis axes, against the rig's (-z) that _tau has.
        dg = RT @ np.array([0.0, 0.0, -G * az]) - np.array([0.0, 0.0, -G * az])
        tau = self._tau(az)
        out = []
        for c in CORNERS:
            mo = self._motion(c)
            wp = self._wheel(c)
            t = tt[c]
            v_patch = point_velocity(mo.omega, mo.v_center, wp.center, t.point)
            a_u = a_c + np.cross(w, np.cross(w, wp.center - cg))
            dH = np.cross(w, self.i_spin[c] * t.spin_rate_radps * t.spin_axis)
            work = (
                tau @ mo.dv
                + t.force @ v_patch
                + t.moment @ mo.omega
                + self.m_u[c] * (dg - a_u) @ mo.v_center
                - dH @ mo.omega
            )
            if c[0] == "r":
                work += t.drive_torque_Nm * float(t.spin_axis @ mo.omega)
            out.append(float(work))
        return np.array(out)

    def _compliance(self, tt: dict[str, TurnTire], a_cg: np.ndarray, r: float, az: float) -> dict[str, np.ndarray]:
        """Each upright's small motion (about its wheel centre) under the link loads of the tires
        ``tt``: the links stretched by ``T / k`` (the plant's link stiffnesses), and at the front
        the rack moved by the tie rods' pull through the c-factor against the steering column's
        stiffness (steering wheel held). The same loads as :meth:`QuasiStaticCar.solve_turn`."""
        from fst_drake.mechanics.deformation import steering_twist
        from fst_drake.mechanics.upright_statics import point_motion, upright_twist

        RT = self.R_rc.T
        cg = self.mass.cg
        w = RT @ np.array([0.0, 0.0, r])
        g = RT @ np.array([0.0, 0.0, -G * az])
        lines, T = {}, {}
        for c in CORNERS:
            t = tt[c]
            lines[c] = L = self._lines(c)
            a_u = RT @ a_cg + np.cross(w, np.cross(w, t.wheel_centre - cg))
            dH = np.cross(w, self.i_spin[c] * t.spin_rate_radps * t.spin_axis)
            torque = t.drive_torque_Nm if c[0] == "r" else 0.0
            W = corner_wrench(L, t.force, t.point, t.moment, self.m_u[c], g, a_u, t.spin_axis, torque, dH)
            T[c] = link_tensions(L, W)
        i = LINK_NAMES.index("steer")
        st = steering_twist(
            self.vehicle, {c: T[c][i] for c in ("fl", "fr")}, {c: lines[c].directions[i] for c in ("fl", "fr")}
        )
        out = {}
        for c in CORNERS:
            L = lines[c]
            dL = T[c] / self.link_k[c]
            if c[0] == "f":
                dL[i] += float(L.directions[i][1]) * st.rack_m  # the tie rod's inboard end moves with the rack
            tw = upright_twist(L, dL)
            out[c] = np.concatenate([point_motion(tw, L.reference, self._wheel(c).center), tw[3:]])
        return out

    def _deflected_lines(self, c: str) -> LinkLines:
        """The link lines at the pose with the outboard ends moved by the upright's compliance."""
        from fst_drake.mechanics.upright_statics import point_motion

        L = self._lines(c)
        tw, centre = self.twists[c], self._wheel(c).center
        out = np.array([p + point_motion(tw, centre, p) for p in L.outboard])
        return LinkLines(L.names, L.inboard, out, L.reference + point_motion(tw, centre, L.reference))

    # -- the solve ------------------------------------------------------------------------
    def solve(
        self,
        contacts: ContactLoads,
        radius_m: float | None = None,
        steer_deg: float | None = None,
        brake_share: float = 0.5,
        steering_wheel_deg: float | None = None,
    ) -> SteadyTurn:
        """The steady turn at the contacts' accelerations and speed.

        ``steer_deg`` (mean front road-wheel steer) holds the steer and drops the yaw balance.
        ``steering_wheel_deg`` (a measured steering-wheel angle) is only the Newton starting
        point: the equations are unchanged, it picks the root. Given ax, ay, v and R the turn
        can have two (a front axle before or past its peak lateral force at the same Fy); the
        default start (kinematic steer plus a little) finds the pre-peak one.
        """
        v, ax, ay, az = contacts.speed_mps, contacts.ax_mps2, contacts.ay_mps2, contacts.az_g
        if v <= 0.5 or ay == 0.0:
            raise ValueError("a steady turn needs a speed (> 0.5 m/s) and a lateral acceleration")
        R = float(radius_m) if radius_m else v * v / abs(ay)
        r = np.sign(ay) * v / R
        m = self.mass.mass
        D = contacts.drag_N
        Fz0 = {c: float(contacts.tires[c].force[2]) for c in CORNERS}
        a_cg = np.array([ax, ay, 0.0])
        pads = dict(self.z0)
        L = self.vehicle.wheelbase_m
        # Every solve starts from the same state (design pose, flat road plane, no compliance
        # twist), so a case's answer does not depend on the cases solved before it: the first
        # guess's steering ratio below is read with the tires where the twists put them.
        self.solver.reset()
        self.set_plane(np.zeros(3))
        self._pose_key = None
        self.twists = {c: np.zeros(6) for c in CORNERS}
        # The on-centre steering ratio from the rig, for the first guess.
        self.pose(0.05, pads)
        ratio = 0.05 / np.mean([self._tires(Fz0, np.zeros(4), 0.0, v, r)[c].steer_rad for c in ("fl", "fr")])
        x = np.array([np.sign(ay) * (L / R + 0.05) * ratio, 0.0, m * ax + D, 0.0, 0.0, 0.0, 0.0])
        if steer_deg is not None:
            x[0] = np.radians(steer_deg) * ratio
        elif steering_wheel_deg is not None:
            x[0] = np.radians(steering_wheel_deg)
        braking = (m * ax + D) < 0.0

        def balance(xx, Fz=None):
            """Residuals: the car's x, y forces and yaw moment, the four slip conditions; with
            ``Fz`` None also its vertical force, roll and pitch moments and the four corners'
            virtual work (``xx`` then carries the road plane and the pads)."""
            theta, beta, F_L = xx[0], xx[1], xx[2]
            if Fz is None:
                self.pose(theta, {c: float(xx[10 + i]) for i, c in enumerate(CORNERS)})
                self.set_plane(xx[7:10])
            else:
                self.pose(theta, pads)
            tt = self._tires(Fz, xx[3:7], beta, v, r)
            F, M = self._car_balance(tt, v, beta, r, a_cg, az)
            res = [F[0], F[1], M[2]]
            for c in CORNERS:
                fx_w = float(
                    tt[c].force
                    @ np.cross(tt[c].spin_axis, [0.0, 0.0, 1.0])
                    / np.linalg.norm(np.cross(tt[c].spin_axis, [0.0, 0.0, 1.0]))
                )
                if braking:
                    share = brake_share if c[0] == "f" else 1.0 - brake_share
                    res.append(fx_w - 0.5 * share * F_L)
                elif c[0] == "f":
                    res.append(tt[c].drive_torque_Nm / 0.2)  # free rolling: no torque about the spin axis
                else:
                    res.append(fx_w - 0.5 * F_L)
            if Fz is None:
                res += [F[2], M[0], M[1]]
                res += list(self._corner_work(tt, a_cg, r, az))
            return np.array(res), tt

        # A solve stalled above the balance bar (no root: beyond the tires' grip) stops there;
        # below it the solver iterates on to its tolerance.
        bar = RESIDUAL_FRACTION * m * G
        stall = {"stall_iter": 6, "stall_floor": bar}
        steps = np.array([1e-4, 1e-6, 1e-2, 1e-6, 1e-6, 1e-6, 1e-6])
        cap = np.array([0.3, 0.05, 500.0, 0.05, 0.05, 0.05, 0.05])
        if steer_deg is None and steering_wheel_deg is not None:
            # The branch: the rest solved with the steering wheel held where it was measured (the
            # yaw balance left out), then released below with every equation in: Newton stays on
            # the root next to it (past the front tires' peak, if the measured angle is).
            held = lambda y: balance(np.concatenate([[x[0]], y]), Fz0)[0][[0, 1, 3, 4, 5, 6]]
            y, _ = newton(held, x[1:], steps[1:], tol=1e-3, max_step=cap[1:], **stall)
            x = np.concatenate([[x[0]], y])
        # 1. A first guess: the weight transfer's vertical loads, pads where each corner is in
        #    equilibrium under them, the road plane through the loaded tires.
        for _ in range(3):
            if steer_deg is None:
                x, res = newton(lambda xx: balance(xx, Fz0)[0], x, steps, tol=1e-3, max_step=cap, **stall)
            else:
                sub = lambda y: balance(np.concatenate([[x[0]], y]), Fz0)[0][[0, 1, 3, 4, 5, 6]]
                y, _ = newton(sub, x[1:], steps[1:], tol=1e-3, max_step=cap[1:], **stall)
                x = np.concatenate([[x[0]], y])
            res, tt = balance(x, Fz0)
            self.road_plane(Fz0, v / 0.2)
            new = self._pads(tt, pads, a_cg, r, az)
            moved = max(abs(new[c] - pads[c]) for c in CORNERS)
            pads = new
            if moved < 1e-5:
                break
        # 2. The whole problem: the vertical loads from the tires' deflections on the road plane,
        #    the plane (the chassis's heave, roll and pitch) from the car's vertical, roll and pitch
        #    balances, the pads from the corners' equilibrium with the chassis held. The load
        #    transfer is then the suspension's own: roll centres, jacking, the tires' overturning
        #    moments, the gyroscopic moments, where the patches are.
        X = np.concatenate([x, self.plane, [pads[c] for c in CORNERS]])
        steps_f = np.concatenate([steps, [1e-6, 1e-6, 1e-6], np.full(4, 1e-6)])
        cap_f = np.concatenate([cap, [0.01, 0.01, 0.01], np.full(4, 0.01)])

        def whole(X):
            if steer_deg is None:
                X, _ = newton(lambda xx: balance(xx)[0], X, steps_f, tol=1e-3, max_step=cap_f, max_iter=40, **stall)
                return X
            keep = [i for i in range(14) if i != 2]
            sub = lambda y: balance(np.concatenate([[X[0]], y]))[0][keep]
            y, _ = newton(sub, X[1:], steps_f[1:], tol=1e-3, max_step=cap_f[1:], max_iter=40, **stall)
            return np.concatenate([[X[0]], y])

        X = whole(X)
        # 3. The compliance: each upright moved by its links' stretch (and the front by the rack's
        #    travel under the column's twist) under the solved loads, the whole problem solved again
        #    with the wheels there, until the loads and the deflections agree (a few passes: the
        #    twist is small and linear in the loads).
        # A turn the rigid car cannot balance (beyond the tires' grip) is no answer the compliance
        # passes would mend: they would only repeat the stalled solve (minutes a case).
        balanced = float(np.max(np.abs(balance(X)[0]))) <= bar
        if self.compliant and balanced:
            for _ in range(8):
                res, tt = balance(X)
                new = self._compliance(tt, a_cg, r, az)
                change = max(float(np.max(np.abs(new[c] - self.twists[c]))) for c in CORNERS)
                self.twists = new
                X = whole(X)
                if change < 1e-7:
                    break
        res, tt = balance(X)
        lines = {c: self._deflected_lines(c) for c in CORNERS}
        travel = {c: float(self._wheel(c).contact[2] - self.z0[c]) for c in CORNERS}
        return SteadyTurn(
            radius_m=R,
            yaw_rate_radps=float(r),
            body_slip_rad=float(X[1]),
            steering_wheel_rad=float(X[0]),
            longitudinal_N=float(X[2]),
            travel_m=travel,
            tires=tt,
            lines=lines,
            residual_N=float(np.max(np.abs(res))),
            R_road=self.R_rc.copy(),
        )

    def _pads(
        self, tt: dict[str, TurnTire], pads: dict[str, float], a_cg: np.ndarray, r: float, az: float
    ) -> dict[str, float]:
        """Pads where each corner's free motion is in equilibrium under the tire forces ``tt``."""
        theta = self._pose_key[0]

        def work(z):
            self.pose(theta, {c: float(z[i]) for i, c in enumerate(CORNERS)})
            return self._corner_work(tt, a_cg, r, az)

        z0 = np.array([pads[c] for c in CORNERS])
        z, _ = newton(work, z0, np.full(4, 1e-5), tol=1e-2, max_step=np.full(4, 0.01))
        return {c: float(z[i]) for i, c in enumerate(CORNERS)}
