"""The one conversion between the world (vehicle) axes and a tire's ISO-W axes.

The tire code works in the .tir file's own axes, ISO-W (TYDEX W): origin at the
contact point C, z along the road normal (up), x along the line where the wheel
plane meets the road (forward), y = z cross x (left). Everything the model
needs from the multibody world (slip velocities, inclination, deflection) goes
into those axes through :func:`contact_frame` (which uses :func:`to_tire_axes`),
and every force and moment comes back through :func:`to_world_axes`
(:meth:`ContactFrame.to_world`). No other module converts between the two.

Inputs are the wheel body's pose and spatial velocity in the world frame W
(z up, the layout of :mod:`fst_drake.plant.layout`): origin at the wheel
centre, body y axis along the spin axis pointing to the car's left on both
sides, positive spin rolling forward. Plain floats and tuples, because this
runs for four wheels every millisecond.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from fst_drake.tires.road import Road, Vec3

__all__ = ["ContactFrame", "contact_frame", "to_tire_axes", "to_world_axes"]


@dataclass(slots=True)
class ContactFrame:
    """ISO-W axes at the contact point of one wheel, and the wheel's motion in them."""

    point: Vec3  # contact point C in W, m
    x: Vec3  # ISO-W x (forward, in the road plane), unit, in W
    y: Vec3  # ISO-W y (left, in the road plane), unit, in W
    z: Vec3  # road normal (up), unit, in W
    r_wc: Vec3  # from the wheel centre to C, in W, m
    loaded_radius: float  # |C - wheel centre|, m
    inclination: float  # gamma, rad: positive with the wheel top leaning to -y (right)
    vx: float  # forward speed of the contact centre, m/s
    vy: float  # lateral speed of the contact centre (= lateral slip speed), m/s
    vz: float  # speed of the contact centre along the normal (negative: compressing), m/s
    spin: float  # wheel spin rate about its axis, rad/s (positive rolls forward)

    def to_tire(self, v: Vec3) -> Vec3:
        """A vector given in W, as components in these ISO-W axes."""
        return to_tire_axes(self.x, self.y, self.z, v)

    def to_world(self, a: float, b: float, c: float) -> Vec3:
        """ISO-W components (a along x, b along y, c along z) as a vector in W."""
        return to_world_axes(self.x, self.y, self.z, a, b, c)


def to_tire_axes(x: Vec3, y: Vec3, z: Vec3, v: Vec3) -> Vec3:
    """World -> tire: the components of ``v`` (in W) along the ISO-W axes ``x, y, z`` (unit vectors in W)."""
    v0, v1, v2 = v
    return (x[0] * v0 + x[1] * v1 + x[2] * v2, y[0] * v0 + y[1] * v1 + y[2] * v2, z[0] * v0 + z[1] * v1 + z[2] * v2)


def to_world_axes(x: Vec3, y: Vec3, z: Vec3, a: float, b: float, c: float) -> Vec3:
    """Tire -> world: the vector (in W) with components ``a, b, c`` along the ISO-W axes ``x, y, z``."""
    return (a * x[0] + b * y[0] + c * z[0], a * x[1] + b * y[1] + c * z[1], a * x[2] + b * y[2] + c * z[2])


def contact_frame(X_WB: list, V_WB: list, road: Road) -> ContactFrame | None:
    """The contact frame of a wheel, or ``None`` if the wheel plane does not reach the road.

    ``X_WB`` is the wheel pose as the rows of its 3x4 matrix ``[R | p]`` (W),
    ``V_WB`` its spatial velocity ``[wx, wy, wz, vx, vy, vz]`` (angular, then the
    wheel centre's translational velocity, both in W).
    """
    r0, r1, r2 = X_WB
    a0, a1, a2 = r0[1], r1[1], r2[1]  # spin axis (body y) in W
    p0, p1, p2 = r0[3], r1[3], r2[3]
    flat = road.flat_height
    if flat is not None:
        # Flat road (the usual case): normal straight up, closed-form intersection.
        n0, n1, n2 = 0.0, 0.0, 1.0
        an = a2
        dx, dy, dz = an * a0, an * a1, an * a2 - 1.0
        dn = math.sqrt(dx * dx + dy * dy + dz * dz)
        if dn < 1e-9 or dz >= -1e-9 * dn:
            return None  # wheel lying flat on its side
        t = (flat - p2) * dn / dz
        if t < 0.0:
            return None
        c = (p0 + t * dx / dn, p1 + t * dy / dn, flat)
    else:
        n0, n1, n2 = road.normal(p0, p1)
        an = a0 * n0 + a1 * n1 + a2 * n2
        # Downward direction in the wheel plane: -n with its spin-axis component removed.
        dx, dy, dz = an * a0 - n0, an * a1 - n1, an * a2 - n2
        dn = math.sqrt(dx * dx + dy * dy + dz * dz)
        if dn < 1e-9:
            return None  # wheel lying flat on its side
        hit = road.contact((p0, p1, p2), (dx / dn, dy / dn, dz / dn))
        if hit is None:
            return None
        c, n = hit
        n0, n1, n2 = n
        an = a0 * n0 + a1 * n1 + a2 * n2
    # ISO-W axes: x = spin axis x normal (forward), y = normal x x (left).
    xx, xy, xz = a1 * n2 - a2 * n1, a2 * n0 - a0 * n2, a0 * n1 - a1 * n0
    xn = math.sqrt(xx * xx + xy * xy + xz * xz)
    xx, xy, xz = xx / xn, xy / xn, xz / xn
    yx, yy, yz = n1 * xz - n2 * xy, n2 * xx - n0 * xz, n0 * xy - n1 * xx
    rx, ry, rz = c[0] - p0, c[1] - p1, c[2] - p2
    w0, w1, w2 = V_WB[0], V_WB[1], V_WB[2]
    spin = w0 * a0 + w1 * a1 + w2 * a2
    # Velocity of the contact centre: it moves with the wheel carrier, not with the
    # spinning tire, so only the angular velocity across the spin axis carries it.
    w0, w1, w2 = w0 - spin * a0, w1 - spin * a1, w2 - spin * a2
    vc = (V_WB[3] + w1 * rz - w2 * ry, V_WB[4] + w2 * rx - w0 * rz, V_WB[5] + w0 * ry - w1 * rx)
    x, y, n = (xx, xy, xz), (yx, yy, yz), (n0, n1, n2)
    vx, vy, vz = to_tire_axes(x, y, n, vc)
    return ContactFrame(
        c,
        x,
        y,
        n,
        (rx, ry, rz),
        math.sqrt(rx * rx + ry * ry + rz * rz),
        math.asin(an if -1.0 < an < 1.0 else (1.0 if an > 0.0 else -1.0)),
        vx,
        vy,
        vz,
        spin,
    )
