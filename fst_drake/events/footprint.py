"""Where the car touches and covers the ground: its tires' contact patches and its plan outline.

Used to judge a lane (the contact patches against its edges) and cones hit (the
car's outline against the cones' bases). Both come from the logged chassis
pose in the ground plane (``x_m``, ``y_m`` of the vehicle origin and
``yaw_rad``) and the car's design geometry: the patches at the wheel centres'
x and y, the outline the rectangle that spans the four tires (from the rear
tires' rear edges to the front tires' front edges, out to the outer sidewalls).
An FS car's body lies inside that rectangle apart from its nose and front
wing, which are left out; roll, pitch, steer and wheel travel move the patches
by a few centimetres and are left out too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fst_drake.plant.layout import CORNERS
from fst_drake.tires.tir_file import read_tir


@dataclass(frozen=True)
class Outline:
    """The car's plan rectangle in vehicle axes (m): ``x_min`` to ``x_max``, ``|y| <= half_width``."""

    x_min: float
    x_max: float
    half_width: float


def _tire_size(vehicle, axle: str) -> tuple[float, float]:
    """(unloaded radius, section width) in metres from the axle's .tir file."""
    tir = read_tir(vehicle.tire_path(axle))
    return float(tir.number("DIMENSION", "UNLOADED_RADIUS")), float(tir.number("DIMENSION", "WIDTH"))


def patch_points(vehicle) -> dict[str, np.ndarray]:
    """Each tire's contact-patch centre (x, y) in vehicle axes, at design."""
    out = {}
    for c in CORNERS:
        wc = vehicle.axle(c).hardpoints.wheel_center
        y = abs(float(wc[1]))
        out[c] = np.array([float(wc[0]), y if c[1] == "l" else -y])
    return out


def outline(vehicle) -> Outline:
    """The rectangle spanning the four tires (see the module's note on what it leaves out)."""
    r_f, w_f = _tire_size(vehicle, "front")
    r_r, w_r = _tire_size(vehicle, "rear")
    xf = float(vehicle.front.hardpoints.wheel_center[0])
    xr = float(vehicle.rear.hardpoints.wheel_center[0])
    yf = abs(float(vehicle.front.hardpoints.wheel_center[1])) + 0.5 * w_f
    yr = abs(float(vehicle.rear.hardpoints.wheel_center[1])) + 0.5 * w_r
    return Outline(x_min=min(xf - r_f, xr - r_r), x_max=max(xf + r_f, xr + r_r), half_width=max(yf, yr))


def to_world(x: np.ndarray, y: np.ndarray, yaw: np.ndarray, p: np.ndarray) -> np.ndarray:
    """The vehicle-axes ground point ``p`` (x, y) in world at every sample: (n, 2)."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.column_stack([x + c * p[0] - s * p[1], y + s * p[0] + c * p[1]])


def contact_patches(vehicle, x, y, yaw) -> dict[str, np.ndarray]:
    """Each tire's contact-patch centre in world (n, 2) along the logged pose."""
    x, y, yaw = (np.asarray(a, float) for a in (x, y, yaw))
    return {c: to_world(x, y, yaw, p) for c, p in patch_points(vehicle).items()}


def cones_hit(box: Outline, x, y, yaw, cones: np.ndarray, cone_radius_m: float) -> np.ndarray:
    """Indices of the cones whose base (a disc of ``cone_radius_m``) the car's outline touches
    at any sample of the pose (x, y, yaw); each cone counted once."""
    x, y, yaw = (np.asarray(a, float) for a in (x, y, yaw))
    cones = np.asarray(cones, float).reshape(-1, 2)
    if len(cones) == 0 or len(x) == 0:
        return np.zeros(0, int)
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    dx = cones[None, :, 0] - x[:, None]
    dy = cones[None, :, 1] - y[:, None]
    u = c * dx + s * dy  # the cone's centre in vehicle axes, at each sample
    v = -s * dx + c * dy
    # Distance from the rectangle (zero inside it).
    gx = np.maximum(np.maximum(box.x_min - u, u - box.x_max), 0.0)
    gy = np.maximum(np.abs(v) - box.half_width, 0.0)
    touched = np.any(np.hypot(gx, gy) <= cone_radius_m, axis=0)
    return np.flatnonzero(touched)
