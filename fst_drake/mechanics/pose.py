"""A simulated instant seen from the chassis: where every hardpoint is and what acts there.

Given the plant state at a sample (``states.npz``) and that sample's channels
(``timeseries.csv``), :class:`PoseReader` poses the run's plant and returns,
per corner and in chassis (vehicle) coordinates:

- both ends of the six links and their directions (inboard -> outboard);
- the tire's force and moment at the contact point (its ISO-W channels turned
  into chassis axes by the lead's :func:`fst_drake.plant.tire_wrench.tire_wrenches`);
- the rocker: pivot, axis, the coilover's two ends and the anti-roll bar's drop
  link ends, with the coilover force (spring + damper + bump stop channels) and
  the drop link's axial force rebuilt from the bar's twist in the state.

That is what a free-body check of the upright needs, and what a finite
element model of an upright, wishbone or chassis pickup needs as loads.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RotationMatrix

from fst_drake.mechanics.upright_statics import LinkLines
from fst_drake.plant.geometry import LINK_NAMES
from fst_drake.plant.layout import CORNERS


@dc.dataclass(frozen=True)
class CornerPose:
    corner: str
    lines: LinkLines  # link ends at the pose, chassis coordinates, about the wheel centre
    wheel_centre: np.ndarray
    spin_axis: np.ndarray  # unit, pointing left
    R_wheel: np.ndarray  # the (non-spinning) hub frame's axes in chassis axes
    contact_point: np.ndarray
    tire_force: np.ndarray  # N, chassis axes, on the wheel
    tire_moment: np.ndarray  # N m about the contact point, chassis axes
    rocker_pivot: np.ndarray
    rocker_axis: np.ndarray
    coilover_rocker: np.ndarray
    coilover_chassis: np.ndarray
    coilover_force_N: float  # positive in compression (pushes its ends apart)
    droplink_rocker: np.ndarray
    droplink_bar: np.ndarray
    droplink_force_N: float  # positive in tension


@dc.dataclass(frozen=True)
class ChassisPose:
    R_WC: np.ndarray  # chassis axes in world
    p_WC: np.ndarray
    omega_C: np.ndarray  # angular velocity, chassis axes
    gravity_C: np.ndarray  # gravity (m/s^2) in chassis axes

    def to_chassis_point(self, p_W) -> np.ndarray:
        return self.R_WC.T @ (np.asarray(p_W, float) - self.p_WC)

    def to_chassis_vector(self, v_W) -> np.ndarray:
        return self.R_WC.T @ np.asarray(v_W, float)


class PoseReader:
    """Poses a run's car (a :class:`~fst_drake.plant.builder.CarModel`) at its states."""

    def __init__(self, car, road=None):
        self.car = car
        self.road = road  # the surface the run drove on (None: flat), for the tires' axes
        self.plant = car.plant
        self.context = self.plant.CreateDefaultContext()
        self.gravity_W = np.asarray(self.plant.gravity_field().gravity_vector(), float)

    def chassis(self, x: np.ndarray) -> ChassisPose:
        lay = self.car.layout
        q = x[lay.chassis_q[:4]]
        R = RotationMatrix(Quaternion(q / np.linalg.norm(q))).matrix()
        w_W = x[lay.chassis_v[0:3]]
        return ChassisPose(
            R_WC=R, p_WC=np.array(x[lay.chassis_q[4:7]]), omega_C=R.T @ w_W, gravity_C=R.T @ self.gravity_W
        )

    def _point(self, body, p_B) -> np.ndarray:
        return self.plant.EvalBodyPoseInWorld(self.context, body).multiply(np.asarray(p_B, float))

    def corners(self, x: np.ndarray, row: dict[str, float]) -> dict[str, CornerPose]:
        """Every corner at state ``x`` with the sample's channels ``row``."""
        from fst_drake.plant.tire_wrench import tire_wrenches

        car, plant, _lay = self.car, self.plant, self.car.layout
        ch = self.chassis(x)
        plant.SetPositionsAndVelocities(self.context, x)
        tires = tire_wrenches(car, x, row, self.road)
        out = {}
        for c in CORNERS:
            ci = car.corners[c]
            g = ci.geometry
            inb = np.array(
                [ch.to_chassis_point(self._point(ci.links[n].body_in, ci.links[n].p_in)) for n in LINK_NAMES]
            )
            outb = np.array(
                [ch.to_chassis_point(self._point(ci.links[n].body_out, ci.links[n].p_out)) for n in LINK_NAMES]
            )
            X_WU = plant.EvalBodyPoseInWorld(self.context, ci.upright)
            wc = ch.to_chassis_point(X_WU.translation())
            hub = ci.wheel_joint.frame_on_parent().CalcPoseInWorld(self.context)
            R_hub = ch.R_WC.T @ hub.rotation().matrix()
            spin = R_hub[:, 1]
            p_W, F_W, M_W = tires[c]
            # The rocker: pivot on the chassis, the coilover and drop link ends on the rocker body.
            pivot = np.asarray(g.points["rocker_pivot"], float)
            coil_r = ch.to_chassis_point(self._point(ci.rocker, g.points["coilover_rocker"] - pivot))
            drop_r = ch.to_chassis_point(self._point(ci.rocker, g.points["arb_droplink_rocker"] - pivot))
            coil_force = sum(row.get(f"{c}_{k}", 0.0) for k in ("spring_N", "damper_N", "bumpstop_N"))
            drop_bar = np.asarray(g.points["arb_droplink_bar"], float)
            out[c] = CornerPose(
                corner=c,
                lines=LinkLines(LINK_NAMES, inb, outb, wc),
                wheel_centre=wc,
                spin_axis=spin,
                R_wheel=R_hub,
                contact_point=ch.to_chassis_point(p_W),
                tire_force=ch.to_chassis_vector(F_W),
                tire_moment=ch.to_chassis_vector(M_W),
                rocker_pivot=pivot,
                rocker_axis=np.asarray(g.rocker_axis),
                coilover_rocker=coil_r,
                coilover_chassis=np.asarray(g.points["coilover_chassis"], float),
                coilover_force_N=float(coil_force),
                droplink_rocker=drop_r,
                droplink_bar=drop_bar,
                droplink_force_N=self._droplink_force(c, x, drop_r, drop_bar, pivot, np.asarray(g.rocker_axis)),
            )
        return out

    def _droplink_force(
        self, c: str, x: np.ndarray, D: np.ndarray, A: np.ndarray, pivot: np.ndarray, axis: np.ndarray
    ) -> float:
        """Axial force of the drop link from the bar torque the suspension system applies.

        :mod:`fst_drake.forces.suspension` puts ``-T r_L`` on the left rocker and
        ``+T r_R`` on the right, ``T = k (r_L theta_L - r_R theta_R)``; the drop link
        (from D on the rocker to A on the bar arm) must give the rocker that torque
        about its axis: ``f n . (axis x (D - pivot)) = tau``.
        """
        car, lay = self.car, self.car.layout
        axle = "front" if c[0] == "f" else "rear"
        k_bar = car.arb_rates[axle]
        if k_bar == 0.0:
            return 0.0
        l, r = ("fl", "fr") if axle == "front" else ("rl", "rr")
        rl, rr = car.corners[l].rocker_kin.arb_ratio, car.corners[r].rocker_kin.arb_ratio
        T = k_bar * (rl * x[lay.rocker_q[l]] - rr * x[lay.rocker_q[r]])
        tau = -T * rl if c == l else T * rr
        n = (A - D) / np.linalg.norm(A - D)
        lever = float(n @ np.cross(axis, D - pivot))
        return tau / lever if abs(lever) > 1e-9 else 0.0
