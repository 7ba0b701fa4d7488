"""The K&C machine's four wheel pads, as forces on the uprights of the simulated plant.

Each pad holds its wheel's contact point at a commanded height with a stiff
vertical spring-damper, and applies commanded horizontal loads; horizontally it
floats (as a real pad on its low-friction table), so the suspension alone
decides where the wheel goes. The loads act on the upright, which carries the
wheel on its spin joint:

- ``fx_patch``, ``fy_patch`` act at the contact point. A longitudinal force
  there with the wheel locked to the upright is braking with outboard brakes:
  the upright reacts the brake torque, as on this car front and rear;
- ``fx_centre`` acts at the wheel centre: a tractive force whose drive torque
  the chassis reacts through the driveshaft (inboard, chassis-mounted motors,
  as on this car's rear axle), so the upright sees only the force at the hub;
- ``mz`` is an aligning torque about the vertical axis.

The pad also damps the upright's motion (viscous, linear and angular) so that
the rig comes to rest quickly; at rest these terms vanish and the static loads
are exactly the commanded ones. Drake applies the spatial-force input port
explicitly, so the gains respect the explicit-integration limits for the
upright's mass at the plant's step (see ``pad_gains``).
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialForce, SpatialVelocity
from pydrake.multibody.plant import ExternallyAppliedSpatialForce_
from pydrake.systems.framework import LeafSystem

from fst_drake.plant.layout import CORNERS
from fst_drake.plant.wheel_measures import contact_point, loaded_radius

# Command per corner, in this order (corner-major in the input vector).
COMMAND_FIELDS = ("pad_z", "fx_patch", "fy_patch", "fx_centre", "mz")


@dc.dataclass(frozen=True)
class PadGains:
    """Pad spring and damping; chosen from the upright's mass and the step by :func:`pad_gains`."""

    k_vertical: float  # N/m, at the contact point
    c_vertical: float  # N s/m, at the contact point
    c_horizontal: float  # N s/m, float damping at the wheel centre (no static force)
    c_angular: float  # N m s/rad on the upright's rotation (no static torque)


def pad_gains(mass: float, upright_inertia: float, time_step: float) -> PadGains:
    """Gains stable as explicit forces at ``time_step``.

    ``mass`` is the upright and wheel; ``upright_inertia`` the upright's
    smallest moment of inertia alone (the wheel turns freely on its spin joint,
    so it adds nothing to the upright's pitch). Explicit integration of a
    spring-damper on mass m is stable for k dt^2 / m + 2 c dt / m < 4 and
    c dt / m < 2; the constraints only add effective mass, so the free upright
    is the worst case, and the gains keep a factor of four or more from it:
    k dt^2 / m = 1/16 with critical damping (c dt / m = 1/2) vertically,
    c dt / m = 1/4 for the float and angular dampers. The horizontal damper
    acts at the wheel centre: at the contact point it would also pitch the
    light upright through the wheel's radius. The vertical stiffness only sets
    how far the wheel sits from the pad (the rig measures the wheel, not the
    pad).
    """
    k = mass / time_step**2 / 16.0
    c = 2.0 * float(np.sqrt(k * mass))
    return PadGains(
        k_vertical=k, c_vertical=c, c_horizontal=0.25 * mass / time_step, c_angular=0.25 * upright_inertia / time_step
    )


class WheelPads(LeafSystem):
    """Pad forces on the four uprights.

    Inputs: ``body_poses`` and ``body_spatial_velocities`` (the plant's outputs)
    and ``command`` (4 x :data:`COMMAND_FIELDS`, corner-major). Output
    ``spatial_forces`` for the plant's applied-spatial-force port.
    """

    def __init__(self, car, gains: PadGains):
        super().__init__()
        self.gains = gains
        self._corners = []
        for c in CORNERS:
            ci = car.corners[c]
            X_UH = ci.wheel_joint.frame_on_parent().GetFixedPoseInBodyFrame()
            self._corners.append((c, ci.upright.index(), X_UH, loaded_radius(car.vehicle, c)))
        # Typed like the plant's outputs (std::vector of RigidTransform / SpatialVelocity).
        self._poses = self.DeclareAbstractInputPort("body_poses", AbstractValue.Make([RigidTransform()]))
        self._vels = self.DeclareAbstractInputPort("body_spatial_velocities", AbstractValue.Make([SpatialVelocity()]))
        self._command = self.DeclareVectorInputPort("command", len(CORNERS) * len(COMMAND_FIELDS))
        self.DeclareAbstractOutputPort(
            "spatial_forces", lambda: AbstractValue.Make([ExternallyAppliedSpatialForce_[float]()]), self._calc
        )

    @staticmethod
    def command_vector(commands: dict[str, dict[str, float]]) -> np.ndarray:
        """The input vector for per-corner commands (missing fields are 0)."""
        out = []
        for c in CORNERS:
            cmd = commands.get(c, {})
            out += [float(cmd.get(f, 0.0)) for f in COMMAND_FIELDS]
        return np.array(out)

    def corner_loads(self, poses, velocities, command: np.ndarray) -> dict[str, dict]:
        """Per corner: the pad's force at the contact point and the force at the centre (world axes)."""
        n = len(COMMAND_FIELDS)
        g = self.gains
        out = {}
        for i, (c, body, X_UH, radius) in enumerate(self._corners):
            z_pad, fx_p, fy_p, fx_c, mz = command[i * n : (i + 1) * n]
            X_WU = poses[int(body)]
            V = velocities[int(body)]
            X_WH = X_WU.multiply(X_UH)
            center = X_WH.translation()
            axis = X_WH.rotation().matrix()[:, 1]
            p = contact_point(center, axis, radius)
            w, v_o = V.rotational(), V.translational()
            v_p = v_o + np.cross(w, p - X_WU.translation())
            v_c = v_o + np.cross(w, center - X_WU.translation())
            f_patch = np.array([fx_p, fy_p, g.k_vertical * (z_pad - p[2]) - g.c_vertical * v_p[2]])
            f_centre = np.array([fx_c - g.c_horizontal * v_c[0], -g.c_horizontal * v_c[1], 0.0])
            torque = np.array([0.0, 0.0, mz]) - g.c_angular * w
            out[c] = {
                "X_WU": X_WU,
                "contact": p,
                "center": center,
                "f_patch": f_patch,
                "torque": torque,
                "f_centre": f_centre,
                "body": body,
            }
        return out

    def _calc(self, context, output) -> None:
        loads = self.corner_loads(self._poses.Eval(context), self._vels.Eval(context), self._command.Eval(context))
        forces = []
        for _c, L in loads.items():
            R_UW = L["X_WU"].rotation().inverse()
            o = L["X_WU"].translation()
            for point, f, tau in ((L["contact"], L["f_patch"], L["torque"]), (L["center"], L["f_centre"], np.zeros(3))):
                F = ExternallyAppliedSpatialForce_[float]()
                F.body_index = L["body"]
                F.p_BoBq_B = R_UW.multiply(point - o)
                F.F_Bq_W = SpatialForce(tau, f)
                forces.append(F)
        output.set_value(forces)
