"""What the K&C rig measures on one wheel, from the plant's state.

Every quantity is read in the chassis frame, which the rig holds at the world
origin (so chassis and world axes coincide: ISO 8855, x forward, y left, z up).

Two "contact patch" points are used, for two different jobs:

- the **geometric contact point**: the lowest point of the wheel's circle of
  radius ``R`` (the loaded radius). This is where the pad holds the wheel
  vertically and where positions (track, patch height) are read;
- the **patch material point**: the point fixed in the upright that coincides
  with the contact point at the state being measured. A force applied by a pad
  to the tire moves with the tire tread, so this point's motion is what gives
  the lines of action of the roll centre and of the anti-dive/anti-lift
  geometry. To first order both points move alike vertically.

Sign conventions (per wheel, the same number on the left and the right by
mirror symmetry): camber negative with the top of the wheel inboard; toe
positive toe-in; steer the wheel's heading angle, positive to the left (ISO
8855 yaw); caster positive with the kingpin's top rearward; kingpin
inclination (KPI) positive with its top inboard; scrub radius positive when
the kingpin axis meets the ground inboard of the contact point; mechanical
trail positive when it meets the ground ahead of the contact point.
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np

from fst_drake.plant.geometry import wheel_angles

_EZ = np.array([0.0, 0.0, 1.0])


@dc.dataclass(frozen=True)
class WheelPose:
    """Where one wheel is: its hub frame and the points the rig needs, in chassis axes."""

    corner: str
    left: bool
    R_hub: np.ndarray  # hub (wheel) frame axes in chassis axes; y is the spin axis
    center: np.ndarray  # wheel centre
    contact: np.ndarray  # geometric contact point (lowest point of the loaded-radius circle)
    upper_ball: np.ndarray  # upper ball joint (upper_outboard)
    lower_ball: np.ndarray  # lower ball joint (lower_outboard)

    @property
    def spin_axis(self) -> np.ndarray:
        return self.R_hub[:, 1]

    @property
    def side(self) -> float:
        """+1 on the left, -1 on the right: multiplies y to give 'outboard'."""
        return 1.0 if self.left else -1.0


def loaded_radius(vehicle, corner: str) -> float:
    """The wheel's loaded radius: the design wheel-centre height (design ride height is the loaded state)."""
    return float(vehicle.axle(corner).hardpoints.wheel_center[2])


def read_wheel(car, context, corner: str) -> WheelPose:
    """The :class:`WheelPose` of ``corner`` in a plant ``context`` of the built car."""
    plant = car.plant
    ci = car.corners[corner]
    X_hub = ci.wheel_joint.frame_on_parent().CalcPoseInWorld(context)
    R = X_hub.rotation().matrix()
    center = X_hub.translation()
    X_U = plant.EvalBodyPoseInWorld(context, ci.upright)
    return WheelPose(
        corner=corner,
        left=ci.geometry.left,
        R_hub=R,
        center=center,
        contact=contact_point(center, R[:, 1], loaded_radius(car.vehicle, corner)),
        upper_ball=X_U.multiply(ci.links["upper_front"].p_out),
        lower_ball=X_U.multiply(ci.links["lower_front"].p_out),
    )


def contact_point(center: np.ndarray, spin_axis: np.ndarray, radius: float) -> np.ndarray:
    """Lowest point of the circle of ``radius`` about ``center`` square to ``spin_axis``."""
    a = spin_axis / np.linalg.norm(spin_axis)
    down = -_EZ - np.dot(-_EZ, a) * a  # straight down, projected into the wheel plane
    n = np.linalg.norm(down)
    if n < 1e-9:  # the wheel lies flat: no meaningful contact point
        raise ValueError("the wheel's spin axis is vertical")
    return center + radius * down / n


def camber_toe(w: WheelPose) -> tuple[float, float]:
    """(camber, toe) in radians; see the module's sign conventions."""
    return wheel_angles(w.R_hub, w.left)


def steer_angle(w: WheelPose) -> float:
    """The wheel's heading angle in radians, positive to the left (ISO 8855 yaw)."""
    _, toe = camber_toe(w)
    # Toe-in turns a left wheel to the right and a right wheel to the left.
    return -toe if w.left else toe


@dc.dataclass(frozen=True)
class KingpinGeometry:
    """The virtual kingpin through the two ball joints, at one instant (radians, metres)."""

    caster: float
    kpi: float
    scrub_radius: float
    mechanical_trail: float
    ground_point: np.ndarray  # where the axis meets the ground plane through the contact point


def kingpin_geometry(w: WheelPose) -> KingpinGeometry:
    """Caster, KPI, scrub radius and mechanical trail of the axis lower ball -> upper ball.

    In a six-link corner the kingpin is virtual; the upper and lower ball
    joints are each one point shared by the two legs of a wishbone, so the line
    through them is the steering axis. Angles are in the chassis' x-z (caster)
    and y-z (KPI) planes; offsets are measured in the ground plane through the
    contact point, along the wheel's own heading and lateral directions (so they
    stay meaningful on a steered wheel).
    """
    d = w.upper_ball - w.lower_ball
    if d[2] <= 0.0:
        raise ValueError("the upper ball joint is not above the lower one")
    caster = math.atan2(-d[0], d[2])
    kpi = math.atan2(-w.side * d[1], d[2])
    t = (w.contact[2] - w.lower_ball[2]) / d[2]
    g = w.lower_ball + t * d
    heading = w.R_hub[:, 0].copy()
    heading[2] = 0.0
    heading /= np.linalg.norm(heading)
    outward = w.side * np.array([-heading[1], heading[0], 0.0])  # heading turned 90 deg to the outside
    scrub = float(np.dot(w.contact - g, outward))
    trail = float(np.dot(g - w.contact, heading))
    return KingpinGeometry(caster=caster, kpi=kpi, scrub_radius=scrub, mechanical_trail=trail, ground_point=g)


# ----------------------------------------------------------------------------
# Instantaneous motion of the upright (a twist per metre of pad travel).


def point_velocity(omega: np.ndarray, v_origin: np.ndarray, origin: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Velocity of point ``p`` fixed in a body with twist (omega, v_origin at origin)."""
    return v_origin + np.cross(omega, p - origin)


def front_view_instant_centre(omega, v_origin, origin, x_plane: float) -> tuple[float, float]:
    """(y, z) of the point in the plane x = x_plane whose y and z velocities vanish.

    NaN when the upright does not turn about x (the instant centre is at
    infinity, as for parallel equal-length wishbones).
    """
    wx, wy, wz = omega
    if abs(wx) < 1e-12 * max(1.0, float(np.linalg.norm(v_origin))):
        return math.nan, math.nan
    rx = x_plane - origin[0]
    rz = (v_origin[1] + wz * rx) / wx
    ry = (wy * rx - v_origin[2]) / wx
    return float(origin[1] + ry), float(origin[2] + rz)


def side_view_instant_centre(omega, v_origin, origin, y_plane: float) -> tuple[float, float]:
    """(x, z) of the point in the plane y = y_plane whose x and z velocities vanish (NaN at infinity)."""
    wx, wy, wz = omega
    if abs(wy) < 1e-12 * max(1.0, float(np.linalg.norm(v_origin))):
        return math.nan, math.nan
    ry = y_plane - origin[1]
    rz = (wz * ry - v_origin[0]) / wy
    rx = (v_origin[2] + wx * ry) / wy
    return float(origin[0] + rx), float(origin[2] + rz)


def angle_rates(w: WheelPose, omega: np.ndarray) -> tuple[float, float]:
    """d(camber)/ds and d(toe)/ds (rad per unit of s) of a wheel turning at ``omega`` per unit s."""
    a = w.spin_axis
    da = np.cross(omega, a)
    # The "left-equivalent outward" axis of wheel_angles: mirrored on the right.
    m = np.array([1.0, 1.0, 1.0]) if w.left else np.array([-1.0, 1.0, -1.0])
    out, dout = m * a, m * da
    dcamber = -dout[2] / math.sqrt(max(1e-30, 1.0 - out[2] ** 2))
    dtoe = (out[1] * dout[0] - out[0] * dout[1]) / (out[0] ** 2 + out[1] ** 2)
    return float(dcamber), float(dtoe)


# ----------------------------------------------------------------------------
# Axle-level geometry.


def force_line_height(p: np.ndarray, v: np.ndarray, y_at: float = 0.0) -> float:
    """Height at y = y_at of the front-view line through ``p`` square to its velocity ``v``.

    For a wheel moving up by dz the patch point moves sideways by dy; a lateral
    force at the patch along this line does no work on the suspension's
    vertical motion (no jacking of the springs), so the line passes through the
    front-view instant centre and, at the car's centre line, the roll centre.
    """
    vy, vz = v[1], v[2]
    return float(p[2] + (p[1] - y_at) * vy / vz)


def intersect_force_lines(p_l, v_l, p_r, v_r) -> tuple[float, float]:
    """(y, z) where the left and right front-view force lines cross (the roll centre in roll).

    Parallel lines that coincide (parallel equal-length wishbones at design:
    both lines on the ground) put the roll centre on that line at the centre
    line; parallel distinct lines have none (NaN).
    """
    # Line i: points p + t * (vz, -vy) in the y-z plane.
    d_l = np.array([v_l[2], -v_l[1]])
    d_r = np.array([v_r[2], -v_r[1]])
    A = np.column_stack([d_l, -d_r])
    b = np.array([p_r[1] - p_l[1], p_r[2] - p_l[2]])
    if abs(np.linalg.det(A)) < 1e-12 * np.linalg.norm(d_l) * np.linalg.norm(d_r):
        z_l, z_r = force_line_height(p_l, v_l), force_line_height(p_r, v_r)
        return (0.0, 0.5 * (z_l + z_r)) if abs(z_l - z_r) < 1e-9 else (math.nan, math.nan)
    t = np.linalg.solve(A, b)
    y, z = np.array([p_l[1], p_l[2]]) + t[0] * d_l
    return float(y), float(z)


def ideal_ackermann_inner(outer: float, wheelbase: float, track: float) -> float:
    """Inner-wheel steer (rad) that puts both front wheels' axes through the rear axle's centre."""
    if abs(outer) < 1e-9:
        return 0.0
    s = math.copysign(1.0, outer)
    return s * math.atan(wheelbase / (wheelbase / math.tan(abs(outer)) - track))


def ackermann_percent(left: float, right: float, wheelbase: float, track: float) -> float:
    """Ackermann percentage at one steer: (inner - outer) / (ideal inner - outer) x 100.

    ``left`` and ``right`` are the wheels' steer angles (rad, positive left).
    100 % is true Ackermann, 0 % parallel steer, negative anti-Ackermann.
    """
    if abs(left) < 1e-9 and abs(right) < 1e-9:
        return math.nan
    # Turning left (positive) the left wheel is the inner one.
    inner, outer = (left, right) if left + right > 0 else (right, left)
    ideal = ideal_ackermann_inner(outer, wheelbase, track)
    if abs(ideal - outer) < 1e-12:
        return math.nan
    return 100.0 * (inner - outer) / (ideal - outer)
