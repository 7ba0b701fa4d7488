"""Each axle's roll stiffness from the car's parts, for the lateral load transfer split.

The calculation a K&C rig does in roll, done on the linearised mechanism at design:

1. **Installation ratio.** A corner's upright and rocker together have one free
   motion. With the five chassis-mounted links held (``J_i dX = 0``) and the
   pushrod joining the upright to the turning rocker
   (``u_p . (dX at p_out - dtheta a x (p_in - pivot)) = 0``), the null space of
   those six equations in ``[dX; dtheta]`` is that motion. Scaled to a unit rise
   of the contact patch it gives ``dtheta/dz`` and, through the rocker's
   geometry, the coilover's ``dl/dz`` (the installation ratio).
2. **Wheel rate** ``k_w = k_spring (dl/dz)^2`` (virtual work).
3. **Anti-roll bar.** The bar twists by ``r_L theta_L - r_R theta_R`` (``r`` the
   drop-link ratio ``dphi/dtheta``, as :mod:`fst_drake.forces.suspension` uses
   it); in a roll ``phi`` with the patches at ``+-t/2 phi`` its energy
   ``k_bar twist^2 / 2`` gives ``K_bar = k_bar (twist / phi)^2``.
4. **Axle roll stiffness** ``K = k_w t^2 / 2 + K_bar``, with the two tires'
   vertical stiffness (``k_t t^2 / 2``) in series: the roll stiffness at the road.

The front share ``K_f / (K_f + K_r)`` splits the elastic lateral load transfer.
Dampers, bump stops, the link compliance and the tires' lateral stiffness are
left out (steady state, small roll).
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np

from fst_drake.mechanics.contact import design_contact_point
from fst_drake.mechanics.upright_statics import design_lines, point_motion
from fst_drake.plant.geometry import CornerGeometry, all_corners, rocker_kinematics
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.vehicle import arb_rate


@dc.dataclass(frozen=True)
class CornerRide:
    """A corner's ride motion, per metre of contact-patch rise."""

    corner: str
    dtheta_dz: float  # rocker turn, rad/m
    installation_ratio: float  # coilover shortening per patch rise, m/m
    wheel_rate: float  # N/m at the patch
    arb_ratio: float  # bar arm turn per rocker turn


def ride_motion(vehicle, g: CornerGeometry) -> tuple[np.ndarray, float]:
    """The corner's one free motion at design, per metre of contact-patch rise:
    (upright twist [v_o; w] about the wheel centre, rocker turn dtheta)."""
    lines = design_lines(g)
    J = lines.pluecker()
    rk = rocker_kinematics(g)
    i_push = lines.index("pushrod")
    u_p = lines.directions[i_push]
    r_in = g.points["pushrod_inboard"] - g.points["rocker_pivot"]
    A = np.zeros((6, 7))
    A[:, :6] = J
    A[i_push, 6] = -float(u_p @ np.cross(rk.axis, r_in))
    # The one free motion: the right singular vector of the smallest singular value.
    _, _, vt = np.linalg.svd(A)
    m = vt[-1]
    patch = design_contact_point(vehicle, g)
    m = m / point_motion(m[:6], lines.reference, patch)[2]
    return m[:6], float(m[6])


def corner_ride(vehicle, g: CornerGeometry) -> CornerRide:
    """Installation ratio and wheel rate of a corner at design (see the module)."""
    rk = rocker_kinematics(g)
    _, dtheta = ride_motion(vehicle, g)
    _, dl_dtheta = rk.coilover_length(0.0)
    ir = -dl_dtheta * dtheta  # coilover shortens in bump
    k_s = vehicle.axle(g.corner).coilover.spring.rate
    return CornerRide(
        corner=g.corner, dtheta_dz=dtheta, installation_ratio=ir, wheel_rate=k_s * ir * ir, arb_ratio=rk.arb_ratio
    )


@dc.dataclass(frozen=True)
class AxleRoll:
    axle: str
    track_m: float
    springs_Nm_per_rad: float
    arb_Nm_per_rad: float
    tires_Nm_per_rad: float
    total_Nm_per_rad: float  # springs + bar, tires in series


@dc.dataclass(frozen=True)
class RollStiffness:
    front: AxleRoll
    rear: AxleRoll
    corners: dict[str, CornerRide]

    @property
    def front_share(self) -> float:
        return self.front.total_Nm_per_rad / (self.front.total_Nm_per_rad + self.rear.total_Nm_per_rad)


def tire_vertical_stiffness(vehicle, axle: str) -> float:
    """The .tir file's vertical stiffness at the inflation pressure (N/m)."""
    from fst_drake.tires.magic_formula import TireModel
    from fst_drake.tires.vertical import VerticalModel

    tm = TireModel.from_file(vehicle.tire_path(axle))
    return float(VerticalModel(tm.c, tm.tir, tm.pressure_Pa).Cz)


def roll_stiffness(vehicle, include_tires: bool = True) -> RollStiffness:
    """Both axles' roll stiffness from springs, installation ratios, bars (and tires)."""
    geo = all_corners(vehicle)
    rides = {c: corner_ride(vehicle, geo[c]) for c in CORNERS}
    axles = {}
    for axle, (l, r) in (("front", ("fl", "fr")), ("rear", ("rl", "rr"))):
        t = float(design_contact_point(vehicle, geo[l])[1] - design_contact_point(vehicle, geo[r])[1])
        springs = 0.5 * (rides[l].wheel_rate + rides[r].wheel_rate) * t * t / 2.0
        a = getattr(vehicle, axle)
        k_bar = arb_rate(a) if a.anti_roll_bar.enabled else 0.0
        # Roll phi: left patch up t/2 phi, right patch down t/2 phi.
        twist_per_phi = (
            rides[l].arb_ratio * rides[l].dtheta_dz * t / 2.0 + rides[r].arb_ratio * rides[r].dtheta_dz * t / 2.0
        )
        bar = k_bar * twist_per_phi**2
        k_t = tire_vertical_stiffness(vehicle, axle) if include_tires else math.inf
        tires = k_t * t * t / 2.0
        susp = springs + bar
        total = 1.0 / (1.0 / susp + 1.0 / tires) if math.isfinite(tires) else susp
        axles[axle] = AxleRoll(
            axle=axle,
            track_m=t,
            springs_Nm_per_rad=springs,
            arb_Nm_per_rad=bar,
            tires_Nm_per_rad=tires,
            total_Nm_per_rad=total,
        )
    return RollStiffness(front=axles["front"], rear=axles["rear"], corners=rides)
