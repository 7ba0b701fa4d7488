"""The car's rigid mechanism posed by the rig: pads at given heights, steering wheel at an angle.

The K&C rig's kinematic tests ask where the uprights go when the chassis is
held and the wheel pads are moved: a position problem of the plant that
:func:`fst_drake.plant.builder.build_car` built, with its links rigid. This
module solves exactly that problem on that plant, with Drake's kinematics
(body poses and Jacobians of the MultibodyPlant), so the answer is the same
mechanism the simulations use, not a separate kinematic model:

- unknowns per corner: the upright's six floating-body velocities' worth of
  motion and the rocker angle (seven);
- equations per corner: the six links' distance constraints (the lengths
  ``build_car`` gave them, between the same attachment points) and the pad:
  the wheel's lowest point, at the loaded radius, at the pad's height;
- the steering wheel sets the pinion, and the coupler sets the rack
  (``rack = rack_ratio * pinion``, as the plant's coupler constraint);
- the wheel spin joint plays no part (the pad acts on the upright).

Newton's method on these seven equations converges quadratically, to metres
at the 1e-12 level: kinematic figures are small differences of positions and
need that. At the solved pose the corner has one degree of freedom (its six
links), whose direction, scaled to one metre of pad travel, gives every rate
(camber gain, bump steer, motion ratio, instant centres) exactly, and, by
virtual work with the plant's spring and gravity forces, the pad forces.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable

from fst_drake.plant.builder import CarModel
from fst_drake.plant.geometry import LINK_NAMES
from fst_drake.plant.layout import CORNERS
from fst_drake.plant.wheel_measures import WheelPose, read_wheel

_TOL_M = 1e-12
_MAX_ITER = 30


def rigid_car(vehicle) -> CarModel:
    """The car with rigid links and the chassis held at its design pose (for posing the mechanism)."""
    from pydrake.systems.framework import DiagramBuilder

    from fst_drake.plant.builder import build_car

    return build_car(DiagramBuilder(), vehicle, compliant=False, visuals=False, fixed_chassis=True)


class AssemblyError(RuntimeError):
    """The mechanism cannot reach the asked pose (links bind or the solve diverged)."""

    def __init__(self, corner: str, detail: str):
        self.corner = corner
        self.detail = detail
        super().__init__(f"{corner}: {detail}")


@dc.dataclass
class CornerMotion:
    """A corner's one-degree-of-freedom motion at a pose, per metre of pad travel."""

    corner: str
    dv: np.ndarray  # generalized velocity (size nv) per metre of pad rise
    omega: np.ndarray  # upright angular velocity per metre (rad/m)
    v_center: np.ndarray  # wheel-centre velocity per metre (m/m)
    rocker_rate: float  # rocker angle per metre (rad/m)


class MechanismSolver:
    """Poses the rigid car on the rig: the chassis held, pads and steering wheel set."""

    def __init__(self, car: CarModel):
        self.car = car
        self.plant = car.plant
        self.ctx = self.plant.CreateDefaultContext()
        self._world = self.plant.world_frame()
        self.nv = self.plant.num_velocities()
        self._dofs: dict[str, np.ndarray] = {}
        for c in CORNERS:
            ci = car.corners[c]
            v0 = ci.upright.floating_velocities_start_in_v()
            self._dofs[c] = np.array(list(range(v0, v0 + 6)) + [ci.rocker_joint.velocity_start()])
        self._design_q = self.plant.GetPositions(self.ctx).copy()

    # -- the state ------------------------------------------------------------
    def reset(self) -> None:
        """Back to the design pose (every corner as built)."""
        self.plant.SetPositions(self.ctx, self._design_q)

    def set_steering(self, steering_wheel: float) -> None:
        """Steering wheel at ``steering_wheel`` rad; a rigid column turns the pinion as much."""
        self.car.pinion_joint.set_angle(self.ctx, steering_wheel)
        self.car.rack_joint.set_translation(self.ctx, self.car.rack_ratio * steering_wheel)

    def positions(self) -> np.ndarray:
        return self.plant.GetPositions(self.ctx).copy()

    def set_positions(self, q: np.ndarray) -> None:
        self.plant.SetPositions(self.ctx, q)

    # -- reading the pose -------------------------------------------------------
    def wheel_pose(self, corner: str) -> WheelPose:
        return read_wheel(self.car, self.ctx, corner)

    def rocker_angle(self, corner: str) -> float:
        return float(self.car.corners[corner].rocker_joint.get_angle(self.ctx))

    # -- the equations ----------------------------------------------------------
    def _residuals(self, corner: str, pad_z: float) -> tuple[np.ndarray, np.ndarray]:
        """Seven residuals (six link stretches, pad height error) and their Jacobian (7 x 7)."""
        ci = self.car.corners[corner]
        cols = self._dofs[corner]
        g = np.empty(7)
        J = np.empty((7, 7))
        U = ci.upright.body_frame()
        for i, name in enumerate(LINK_NAMES):
            link = ci.links[name]
            X_in = self.plant.EvalBodyPoseInWorld(self.ctx, link.body_in)
            X_out = self.plant.EvalBodyPoseInWorld(self.ctx, link.body_out)
            d = X_out.multiply(link.p_out) - X_in.multiply(link.p_in)
            length = np.linalg.norm(d)
            u = d / length
            g[i] = length - link.length
            J_out = self.plant.CalcJacobianTranslationalVelocity(
                self.ctx, JacobianWrtVariable.kV, U, link.p_out, self._world, self._world
            )
            row = u @ J_out
            if link.body_in is ci.rocker:
                J_in = self.plant.CalcJacobianTranslationalVelocity(
                    self.ctx, JacobianWrtVariable.kV, ci.rocker.body_frame(), link.p_in, self._world, self._world
                )
                row = row - u @ J_in
            J[i] = row[cols]
        w = self.wheel_pose(corner)
        g[6] = w.contact[2] - pad_z
        # The lowest point is stationary on the wheel's circle, so its height
        # moves (to first order) as the upright-fixed point under it.
        X_U = self.plant.EvalBodyPoseInWorld(self.ctx, ci.upright)
        p_U = X_U.inverse().multiply(w.contact)
        J_c = self.plant.CalcJacobianTranslationalVelocity(
            self.ctx, JacobianWrtVariable.kV, U, p_U, self._world, self._world
        )
        J[6] = J_c[2, cols]
        return g, J

    def _step(self, corner: str, dx: np.ndarray) -> None:
        """Move the corner's unknowns by ``dx`` (velocity-space increments)."""
        v = np.zeros(self.nv)
        v[self._dofs[corner]] = dx
        qdot = self.plant.MapVelocityToQDot(self.ctx, v)
        q = self.plant.GetPositions(self.ctx) + qdot
        ci = self.car.corners[corner]
        i = ci.upright.floating_positions_start()
        q[i : i + 4] /= np.linalg.norm(q[i : i + 4])  # keep the quaternion a rotation
        self.plant.SetPositions(self.ctx, q)

    def solve_corner(self, corner: str, pad_z: float) -> None:
        """Newton's method from the current pose to the pose with the pad at ``pad_z``."""
        for _ in range(_MAX_ITER):
            g, J = self._residuals(corner, pad_z)
            if np.max(np.abs(g)) < _TOL_M:
                return
            try:
                dx = np.linalg.solve(J, -g)
            except np.linalg.LinAlgError:
                raise AssemblyError(corner, "the links lock up (singular Jacobian)") from None
            # Damp very large steps: they only occur far from the solution.
            n = np.linalg.norm(dx)
            if n > 0.05:
                dx *= 0.05 / n
            self._step(corner, dx)
        raise AssemblyError(
            corner, f"no pose with the pad at z = {pad_z:.4f} m (links bind); residual {np.max(np.abs(g)):.2e} m"
        )

    def solve(self, pad_z: dict[str, float], steering_wheel: float = 0.0) -> None:
        """Pose every corner in ``pad_z`` (corner -> pad height, m) with the steering wheel at an angle."""
        self.set_steering(steering_wheel)
        for c, z in pad_z.items():
            self.solve_corner(c, z)

    # -- the motion at the pose -----------------------------------------------
    def motion(self, corner: str) -> CornerMotion:
        """The corner's free motion at the current pose, per metre of pad (contact point) rise."""
        g, J = self._residuals(corner, 0.0)
        links = J[:6]
        # The one direction the six links allow: the null space of their rows.
        _, s, vt = np.linalg.svd(links)  # vt is 7 x 7: its last row spans the null space
        if s[-1] < 1e-9 * s[0]:
            raise AssemblyError(corner, "the six links leave the upright more than one free motion")
        n = vt[-1]
        rise = J[6] @ n
        if abs(rise) < 1e-12:
            raise AssemblyError(corner, "the free motion does not move the wheel vertically")
        n = n / rise
        dv = np.zeros(self.nv)
        dv[self._dofs[corner]] = n
        ci = self.car.corners[corner]
        J_U = self.plant.CalcJacobianSpatialVelocity(
            self.ctx, JacobianWrtVariable.kV, ci.upright.body_frame(), np.zeros(3), self._world, self._world
        )
        V = J_U @ dv
        # The upright's origin is the wheel centre (build_car), so V's
        # translational part is the wheel centre's velocity.
        return CornerMotion(corner=corner, dv=dv, omega=V[:3].copy(), v_center=V[3:].copy(), rocker_rate=float(n[6]))
