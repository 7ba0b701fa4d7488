"""Read the chassis pose and velocity out of the plant's state vector.

The driver and the force systems (powertrain, aero) all need the same few
chassis quantities every step. They read them from the full plant state ``x``
through a :class:`~fst_drake.plant.layout.CarLayout` with plain arithmetic, so
the cost is a handful of float operations and no plant query.

Conventions are those of ``fst_drake.plant.layout``: the chassis positions are
``[qw, qx, qy, qz, x, y, z]`` (frame C in W) and its velocities are
``[wx, wy, wz, vx, vy, vz]`` (angular and translational velocity of C's origin,
both expressed in W).

This module has no Drake dependency and belongs next to ``CarLayout``; it lives
here only because the driver package was the first user.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fst_drake.plant.layout import CarLayout


class ChassisIndex:
    """The 13 chassis entries of x (7 positions, 6 velocities), resolved once from a layout."""

    def __init__(self, q: list[int], v: list[int]):
        if len(q) != 7 or len(v) != 6:
            raise ValueError("CarLayout.chassis_q must have 7 and chassis_v 6 indices")
        # One fancy-index gather per step is the cheapest way to get them out.
        self.indices = np.array([int(i) for i in q] + [int(i) for i in v], dtype=np.intp)

    @staticmethod
    def from_layout(layout: CarLayout) -> ChassisIndex:
        """Resolve the chassis indices; raises ValueError if the layout lacks them."""
        return ChassisIndex(layout.chassis_q, layout.chassis_v)


@dataclass(slots=True)
class ChassisState:
    """Chassis pose and velocity at one instant (all SI, world frame W unless noted).

    ``ex``, ``ey``, ``ez`` are the chassis axes x_C, y_C, z_C expressed in W
    (the columns of R_WC).
    """

    p: tuple[float, float, float]
    ex: tuple[float, float, float]
    ey: tuple[float, float, float]
    ez: tuple[float, float, float]
    w: tuple[float, float, float]
    v: tuple[float, float, float]

    @property
    def forward_speed(self) -> float:
        """Velocity of C's origin along the chassis x axis, m/s."""
        return self.ex[0] * self.v[0] + self.ex[1] * self.v[1] + self.ex[2] * self.v[2]

    @property
    def yaw_rate(self) -> float:
        """Angular velocity about the chassis z axis, rad/s (positive = turning left)."""
        return self.ez[0] * self.w[0] + self.ez[1] * self.w[1] + self.ez[2] * self.w[2]

    @property
    def heading(self) -> float:
        """Yaw angle of the chassis x axis projected on the ground plane, rad."""
        return math.atan2(self.ex[1], self.ex[0])

    @property
    def pitch(self) -> float:
        """Pitch angle, rad, positive nose down (rotation about +y, ISO 8855)."""
        return math.asin(max(-1.0, min(1.0, -self.ex[2])))

    @property
    def ground_speed(self) -> float:
        """Horizontal speed of C's origin, m/s (always >= 0)."""
        return math.hypot(self.v[0], self.v[1])

    def point_in_world(self, p_C: tuple[float, float, float]) -> tuple[float, float, float]:
        """Position in W of a point given in chassis (vehicle) coordinates."""
        x, y, z = p_C
        return (
            self.p[0] + self.ex[0] * x + self.ey[0] * y + self.ez[0] * z,
            self.p[1] + self.ex[1] * x + self.ey[1] * y + self.ez[1] * z,
            self.p[2] + self.ex[2] * x + self.ey[2] * y + self.ez[2] * z,
        )

    def to_chassis(self, a_W: tuple[float, float, float]) -> tuple[float, float, float]:
        """Express a world-frame vector in chassis coordinates (R_WC^T a)."""
        return (
            self.ex[0] * a_W[0] + self.ex[1] * a_W[1] + self.ex[2] * a_W[2],
            self.ey[0] * a_W[0] + self.ey[1] * a_W[1] + self.ey[2] * a_W[2],
            self.ez[0] * a_W[0] + self.ez[1] * a_W[1] + self.ez[2] * a_W[2],
        )


def read_chassis(x: np.ndarray, idx: ChassisIndex) -> ChassisState:
    """The chassis state from the plant state vector ``x``.

    The quaternion is normalised here because the plant only keeps it
    approximately unit between steps.
    """
    qw, qx, qy, qz, px, py, pz, omx, omy, omz, vx, vy, vz = x[idx.indices].tolist()
    n2 = qw * qw + qx * qx + qy * qy + qz * qz
    s = 2.0 / n2 if n2 > 0.0 else 0.0
    xx, yy, zz = qx * qx * s, qy * qy * s, qz * qz * s
    xy, xz, yz = qx * qy * s, qx * qz * s, qy * qz * s
    wx, wy, wz = qw * qx * s, qw * qy * s, qw * qz * s
    ex = (1.0 - yy - zz, xy + wz, xz - wy)
    ey = (xy - wz, 1.0 - xx - zz, yz + wx)
    ez = (xz + wy, yz - wx, 1.0 - xx - yy)
    return ChassisState(p=(px, py, pz), ex=ex, ey=ey, ez=ez, w=(omx, omy, omz), v=(vx, vy, vz))
