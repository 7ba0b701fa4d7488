"""Corner geometry in vehicle coordinates: mirroring, wheel axes, link ends.

Everything the plant builder, the K&C rig and the load analysis need to know
about where a corner's parts are at design, computed once from an
:class:`~fst_drake.vehicle.suspension_def.AxleDef`.
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np

from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.suspension_def import LINK_ENDS, LINK_NAMES, AxleDef  # noqa: F401 (LINK_* re-exported)


def link_label(corner: str, link: str) -> str:
    """The public name of a link: tie_rod at the front, toe_rod at the rear."""
    if link == "steer":
        return "tie_rod" if corner[0] == "f" else "toe_rod"
    return link


def mirror(p) -> np.ndarray:
    """Mirror a point or direction in the car's x-z plane (left <-> right)."""
    p = np.array(p, dtype=float)
    p[..., 1] *= -1.0
    return p


def wheel_rotation(camber_deg: float, toe_deg: float, left: bool) -> np.ndarray:
    """R_CW: the wheel frame's axes in vehicle axes at design.

    The wheel frame's y axis is the spin axis pointing to the car's left on
    both sides. Negative camber tips the top of the wheel inboard; positive toe
    turns the front of the wheel inboard (toe-in).
    """
    g, t = math.radians(camber_deg), math.radians(toe_deg)
    # Outward spin axis of the LEFT wheel: toe-in turns it forward, negative
    # camber tips it up.
    out_left = np.array([math.sin(t) * math.cos(g), math.cos(t) * math.cos(g), -math.sin(g)])
    y = out_left if left else np.array([-out_left[0], out_left[1], -out_left[2]])
    x = np.cross(y, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    z = np.cross(x, y)
    return np.column_stack([x, y, z])


@dc.dataclass
class CornerGeometry:
    """One corner at design, in vehicle coordinates (the right one mirrored)."""

    corner: str
    left: bool
    points: dict[str, np.ndarray]
    rocker_axis: np.ndarray  # unit
    R_wheel: np.ndarray  # R_CW at design

    @property
    def wheel_center(self) -> np.ndarray:
        return self.points["wheel_center"]

    def link_points(self, link: str) -> tuple[np.ndarray, np.ndarray]:
        a, b = LINK_ENDS[link]
        return self.points[a], self.points[b]

    def link_length(self, link: str) -> float:
        a, b = self.link_points(link)
        return float(np.linalg.norm(b - a))


def corner_geometry(axle: AxleDef, corner: str) -> CornerGeometry:
    left = corner[1] == "l"
    hp = axle.hardpoints
    pts = {}
    for f in dc.fields(hp):
        if f.name == "rocker_axis":
            continue
        p = np.array(getattr(hp, f.name), float)
        pts[f.name] = p if left else mirror(p)
    axis = np.array(hp.rocker_axis, float)
    axis /= np.linalg.norm(axis)
    if not left:
        axis = mirror(axis)
    return CornerGeometry(
        corner=corner,
        left=left,
        points=pts,
        rocker_axis=axis,
        R_wheel=wheel_rotation(axle.static_camber_deg, axle.static_toe_deg, left),
    )


def all_corners(vehicle) -> dict[str, CornerGeometry]:
    return {c: corner_geometry(vehicle.axle(c), c) for c in CORNERS}


def rotate_about(axis: np.ndarray, angle: float, v: np.ndarray) -> np.ndarray:
    """Rodrigues rotation of vector ``v`` about unit ``axis``."""
    c, s = math.cos(angle), math.sin(angle)
    return v * c + np.cross(axis, v) * s + axis * np.dot(axis, v) * (1.0 - c)


@dc.dataclass(frozen=True)
class RockerKinematics:
    """Coilover and ARB drop-link motion against the rocker angle theta.

    The coilover length follows exactly from theta; the ARB arm angle phi (about
    the car's y axis, the bar's axis) is linear in theta with the ratio at design,
    found from the drop link's closure (a good approximation for the small rocker
    angles of a FS suspension).
    """

    pivot: np.ndarray
    axis: np.ndarray
    coil_rocker_rel: np.ndarray  # coilover rocker end, relative to the pivot, at theta = 0
    coil_chassis: np.ndarray
    design_length: float
    arb_ratio: float  # d phi / d theta at design
    # length^2 = c0 + c1 cos(theta) + c2 sin(theta): the rocker end turns on a
    # circle, so this is exact, and cheap enough to evaluate every step.
    c0: float = 0.0
    c1: float = 0.0
    c2: float = 0.0

    def coilover_length(self, theta: float) -> tuple[float, float]:
        """Coilover length and d(length)/d(theta)."""
        c, s = math.cos(theta), math.sin(theta)
        length = math.sqrt(self.c0 + self.c1 * c + self.c2 * s)
        return length, (self.c2 * c - self.c1 * s) / (2.0 * length)


def rocker_kinematics(g: CornerGeometry) -> RockerKinematics:
    p = g.points
    pivot = p["rocker_pivot"]
    axis = g.rocker_axis
    coil_rel = p["coilover_rocker"] - pivot
    design_length = float(np.linalg.norm(p["coilover_rocker"] - p["coilover_chassis"]))
    # ARB: g(theta, phi) = |A(phi) - D(theta)|^2 = const, A on the bar arm
    # turning about +y through arb_bar_pivot, D on the rocker.
    D = p["arb_droplink_rocker"]
    A = p["arb_droplink_bar"]
    bar_axis = np.array([0.0, 1.0, 0.0])
    dg_dtheta = -2.0 * np.dot(A - D, np.cross(axis, D - pivot))
    dg_dphi = 2.0 * np.dot(A - D, np.cross(bar_axis, A - p["arb_bar_pivot"]))
    ratio = 0.0 if abs(dg_dphi) < 1e-12 else float(-dg_dtheta / dg_dphi)
    # r(theta) = r0 cos + (a x r0) sin + a (a . r0)(1 - cos); with d0 = pivot - B,
    # |d0 + r|^2 = |d0|^2 + |r0|^2 + 2 d0 . r(theta).
    d0 = pivot - p["coilover_chassis"]
    along = axis * float(np.dot(axis, coil_rel))
    c0 = float(d0 @ d0 + coil_rel @ coil_rel + 2.0 * d0 @ along)
    c1 = float(2.0 * d0 @ (coil_rel - along))
    c2 = float(2.0 * d0 @ np.cross(axis, coil_rel))
    return RockerKinematics(
        pivot=pivot,
        axis=axis,
        coil_rocker_rel=coil_rel,
        coil_chassis=p["coilover_chassis"],
        design_length=design_length,
        arb_ratio=ratio,
        c0=c0,
        c1=c1,
        c2=c2,
    )


def wheel_angles(R_CW: np.ndarray, left: bool) -> tuple[float, float]:
    """(camber, toe) in radians of a wheel whose frame is ``R_CW`` in chassis axes.

    The inverse of :func:`wheel_rotation`: negative camber is the top of the
    wheel inboard, positive toe is toe-in, on both sides.
    """
    a = R_CW[:, 1]  # spin axis, pointing left
    out = a if left else np.array([-a[0], a[1], -a[2]])  # the left-equivalent outward axis
    camber = -math.asin(max(-1.0, min(1.0, out[2])))
    toe = math.atan2(out[0], out[1])
    return camber, toe


def wheelbase(vehicle) -> float:
    return vehicle.wheelbase_m


def steering_ratio_estimate(vehicle) -> float:
    """Overall steering ratio (steering-wheel angle / road-wheel angle) from geometry.

    The rack moves c / 2 pi per radian of steering wheel; the road wheel turns
    by the rack travel over the steering arm (the tie rod's outboard point's
    distance ahead of or behind the kingpin axis at its height). The driver
    uses it as its feed-forward gain; the K&C rig measures the exact figure.
    """
    g = corner_geometry(vehicle.front, "fl")
    lo, up = g.points["lower_outboard"], g.points["upper_outboard"]
    tro = g.points["steer_outboard"]
    f = (tro[2] - lo[2]) / (up[2] - lo[2])
    kingpin_x = lo[0] + f * (up[0] - lo[0])
    arm = abs(tro[0] - kingpin_x)
    return 2.0 * math.pi * arm / vehicle.steering.c_factor


def link_columns(corner: str) -> list[str]:
    """A run's channel names of a corner's six link forces, in LINK_NAMES order."""
    return [f"{corner}_{link_label(corner, n)}_N" for n in LINK_NAMES]


# The upright's ball joints: the points where the wishbones and the tie (toe) rod meet it.
BALL_JOINTS = ("upper_outboard", "lower_outboard", "steer_outboard")


def check_ball_joints_in_wheel(vehicle) -> None:
    """Refuse an upright whose ball joints cannot be where they are: outboard of the rim's outer
    edge, or inside the rim's width but further from the wheel's axis than the rim's radius
    (in the tire). Checked at design, the spin axis along y (static camber and toe, a degree
    or two, move a point by a few millimetres). The rim from the axle's .tir ``[DIMENSION]``
    (``RIM_RADIUS``, ``RIM_WIDTH``; ``WIDTH`` if no rim width is given)."""
    from fst_drake.errors import InputError
    from fst_drake.tires.tir_file import read_tir

    for part in ("front", "rear"):
        axle = getattr(vehicle, part)
        hp = axle.hardpoints
        tir = read_tir(vehicle.tire_path(part))
        rim_r = tir.number("DIMENSION", "RIM_RADIUS")
        width = tir.number("DIMENSION", "RIM_WIDTH") or tir.number("DIMENSION", "WIDTH")
        if not width:
            continue
        wc = np.asarray(hp.wheel_center, float)
        for key in BALL_JOINTS:
            p = np.asarray(getattr(hp, key), float)
            out = float(p[1] - wc[1])  # + outboard of the wheel centre plane (left corner)
            radial = float(math.hypot(p[0] - wc[0], p[2] - wc[2]))
            if out > 0.5 * width:
                raise InputError(
                    vehicle.file_of(part),
                    f"hardpoints.{key}",
                    f"expected a ball joint inside the wheel (at most {500 * width:.0f} mm outboard of "
                    f"the wheel centre, the rim's outer edge), got {1000 * out:.0f} mm outboard",
                )
            if rim_r and abs(out) <= 0.5 * width and radial > rim_r:
                raise InputError(
                    vehicle.file_of(part),
                    f"hardpoints.{key}",
                    f"expected a ball joint within the rim ({1000 * rim_r:.0f} mm from the wheel's axis), "
                    f"got {1000 * radial:.0f} mm (inside the tire)",
                )
