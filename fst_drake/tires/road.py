"""The road under the tires: a height field with a normal.

The tire system asks a :class:`Road` for the point where the wheel plane meets
the road below the wheel centre (:meth:`Road.contact`), and for the friction
there (:meth:`Road.friction_scale`). :class:`FlatRoad` is the plane z = const;
:class:`GridRoad` a height field sampled on a regular grid (generated ISO 8608
tracks, an OpenCRG file, obstacles), and :class:`PadRoad` the four moving pads
of a shaker rig. Every query the tires make goes through these methods, so a
faster contact structure can replace their insides without touching callers.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod

__all__ = ["Road", "FlatRoad", "GridRoad", "PadRoad", "FrictionZone", "Vec3"]

Vec3 = tuple[float, float, float]


class Road(ABC):
    """A road surface given as a height z = h(x, y) in the world frame (m)."""

    # Height of a flat, level road; None for any other road. Lets the contact search take its
    # closed form without a method call (it runs for every wheel every step).
    flat_height: float | None = None
    # True for a road that moves (the rig's pads): the tire system calls set_time() before its queries.
    time_varying: bool = False
    # True when some patch has a friction scale other than 1 (the tire system then asks friction_scale()).
    has_friction_zones: bool = False

    def set_time(self, t: float) -> None:
        """Move a time-varying road to time ``t`` (s); a fixed road ignores it."""

    def friction_scale(self, x: float, y: float) -> float:
        """Friction at (x, y) relative to the road's own (``road.friction_scale``); 1 by default."""
        return 1.0

    @abstractmethod
    def height(self, x: float, y: float) -> float:
        """Road height at (x, y), m."""

    @abstractmethod
    def normal(self, x: float, y: float) -> Vec3:
        """Unit normal of the road at (x, y), pointing up (out of the road)."""

    def contact(self, p: Vec3, d: Vec3) -> tuple[Vec3, Vec3] | None:
        """Where the ray from ``p`` along the unit vector ``d`` meets the road.

        ``p`` is the wheel centre and ``d`` the downward direction in the wheel
        plane. Returns ``(point, normal)`` or ``None`` if the ray does not reach
        the road going down. The general version does a few secant steps on the
        local tangent plane, enough for road profiles that are smooth on the
        scale of the contact patch; :class:`FlatRoad` answers in closed form.
        """
        px, py, pz = p
        dx, dy, dz = d
        t = 0.0
        point = (px, py, pz)
        normal = self.normal(px, py)
        for _ in range(4):
            h = self.height(point[0], point[1])
            nx, ny, nz = self.normal(point[0], point[1])
            # Signed distance of the estimate from the tangent plane through (x, y, h(x, y)).
            gap = (point[2] - h) * nz
            rate = dx * nx + dy * ny + dz * nz
            if rate >= -1e-9:
                return None
            step = -gap / rate
            t += step
            point = (px + t * dx, py + t * dy, pz + t * dz)
            normal = (nx, ny, nz)
            if abs(step) < 1e-9:
                break
        if t < 0.0:
            return None
        return point, normal


class FrictionZone:
    """A patch ``x0 <= x <= x1`` on one side (``left``: y > 0, ``right``: y < 0, or ``both``) with friction scaled."""

    def __init__(self, x0: float, x1: float, side: str, scale: float):
        self.x0, self.x1, self.side, self.scale = float(x0), float(x1), side, float(scale)

    def contains(self, x: float, y: float) -> bool:
        if not (self.x0 <= x <= self.x1):
            return False
        return self.side == "both" or (y > 0.0) == (self.side == "left")


class _ZonedFriction:
    """Friction zones for any road (the first zone that holds the point wins)."""

    def _set_zones(self, zones: list[FrictionZone] | None) -> None:
        self._zones = list(zones or [])
        self.has_friction_zones = bool(self._zones)

    def friction_scale(self, x: float, y: float) -> float:
        for z in self._zones:
            if z.contains(x, y):
                return z.scale
        return 1.0


class FlatRoad(_ZonedFriction, Road):
    """The plane z = ``z0`` with the normal straight up (the default road)."""

    def __init__(self, z0: float = 0.0, zones: list[FrictionZone] | None = None):
        self.z0 = float(z0)
        self.flat_height = self.z0
        self._set_zones(zones)

    def height(self, x: float, y: float) -> float:
        """Constant height ``z0``."""
        return self.z0

    def normal(self, x: float, y: float) -> Vec3:
        """Straight up."""
        return (0.0, 0.0, 1.0)

    def contact(self, p: Vec3, d: Vec3) -> tuple[Vec3, Vec3] | None:
        """Closed-form intersection of the ray with the plane."""
        dz = d[2]
        if dz >= -1e-9:
            return None
        t = (self.z0 - p[2]) / dz
        if t < 0.0:
            return None
        return (p[0] + t * d[0], p[1] + t * d[1], self.z0), (0.0, 0.0, 1.0)


class GridRoad(_ZonedFriction, Road):
    """A height field on a regular grid along x and given columns across y, interpolated bilinearly.

    ``z[j]`` is the column at ``y = ys[j]`` (ascending), sampled at
    ``x = x0 + i * dx``. Outside the grid the nearest edge value holds (the
    road runs on level past its ends and sides). ``z`` is the surface the
    tires feel (the effective, enveloped road of :mod:`fst_drake.tires.enveloping`);
    ``raw`` the surface as described, kept for the run folder.
    """

    def __init__(
        self,
        x0: float,
        dx: float,
        ys: list[float],
        z: list,
        raw: list | None = None,
        zones: list[FrictionZone] | None = None,
    ):
        if len(ys) < 2 or any(b <= a for a, b in zip(ys, ys[1:])):
            raise ValueError("GridRoad needs two or more ascending y columns")
        self.x0, self.dx = float(x0), float(dx)
        self.ys = [float(y) for y in ys]
        self._cols = [list(map(float, c)) for c in z]
        self.n = len(self._cols[0])
        self.raw = [list(map(float, c)) for c in (raw if raw is not None else z)]
        self._set_zones(zones)

    @property
    def x_end(self) -> float:
        """The last grid x, m."""
        return self.x0 + (self.n - 1) * self.dx

    def _cell(self, x: float, y: float):
        """Grid cell (i, fx) along x and (j, fy) across y, clamped to the grid."""
        u = (x - self.x0) / self.dx
        n = self.n
        if u <= 0.0:
            i, fx = 0, 0.0
        elif u >= n - 1:
            i, fx = n - 2, 1.0
        else:
            i = int(u)
            fx = u - i
        ys = self.ys
        if y <= ys[0]:
            j, fy = 0, 0.0
        elif y >= ys[-1]:
            j, fy = len(ys) - 2, 1.0
        else:
            j = 0
            while ys[j + 1] < y:
                j += 1
            fy = (y - ys[j]) / (ys[j + 1] - ys[j])
        return i, fx, j, fy

    def height(self, x: float, y: float) -> float:
        """Bilinear height at (x, y), m."""
        i, fx, j, fy = self._cell(x, y)
        a, b = self._cols[j], self._cols[j + 1]
        za = a[i] + fx * (a[i + 1] - a[i])
        zb = b[i] + fx * (b[i + 1] - b[i])
        return za + fy * (zb - za)

    def normal(self, x: float, y: float) -> Vec3:
        """Up normal from the cell's slopes (zero slope past the grid's ends)."""
        i, fx, j, fy = self._cell(x, y)
        a, b = self._cols[j], self._cols[j + 1]
        inside_x = self.x0 < x < self.x_end
        dza = (a[i + 1] - a[i]) / self.dx if inside_x else 0.0
        dzb = (b[i + 1] - b[i]) / self.dx if inside_x else 0.0
        gx = dza + fy * (dzb - dza)
        if self.ys[0] < y < self.ys[-1]:
            za = a[i] + fx * (a[i + 1] - a[i])
            zb = b[i] + fx * (b[i + 1] - b[i])
            gy = (zb - za) / (self.ys[j + 1] - self.ys[j])
        else:
            gy = 0.0
        s = 1.0 / math.sqrt(1.0 + gx * gx + gy * gy)
        return (-gx * s, -gy * s, s)

    def contact(self, p: Vec3, d: Vec3) -> tuple[Vec3, Vec3] | None:
        """Where the ray from ``p`` along ``d`` meets the grid surface: Newton steps on the local
        tangent plane, each from one cell lookup (height and slopes together)."""
        px, py, pz = p
        dx, dy, dz = d
        t = 0.0
        x, y, z = px, py, pz
        n = (0.0, 0.0, 1.0)
        for _ in range(4):
            h, gx, gy = self._height_slopes(x, y)
            # Plane through (x, y, h) with slopes gx, gy; ray point p + t d: z - h - gx (x' - x) - gy (y' - y) = 0.
            rate = dz - gx * dx - gy * dy
            if rate >= -1e-9:
                return None
            step = -(z - h) / rate
            t += step
            x, y, z = px + t * dx, py + t * dy, pz + t * dz
            if abs(step) < 1e-7:
                break
        if t < 0.0:
            return None
        s = 1.0 / math.sqrt(1.0 + gx * gx + gy * gy)
        n = (-gx * s, -gy * s, s)
        return (x, y, z), n

    def _height_slopes(self, x: float, y: float) -> tuple[float, float, float]:
        """Height and its slopes dz/dx, dz/dy at (x, y) from one cell lookup."""
        i, fx, j, fy = self._cell(x, y)
        a, b = self._cols[j], self._cols[j + 1]
        a0, a1, b0, b1 = a[i], a[i + 1], b[i], b[i + 1]
        za = a0 + fx * (a1 - a0)
        zb = b0 + fx * (b1 - b0)
        if self.x0 < x < self.x_end:
            gx = ((a1 - a0) + fy * ((b1 - b0) - (a1 - a0))) / self.dx
        else:
            gx = 0.0
        gy = (zb - za) / (self.ys[j + 1] - self.ys[j]) if self.ys[0] < y < self.ys[-1] else 0.0
        return za + fy * (zb - za), gx, gy

    def raw_track(self, y: float) -> list[float]:
        """The described (not enveloped) height along x at lateral position ``y``, one value per grid x."""
        _, _, j, fy = self._cell(self.x0, y)
        a, b = self.raw[j], self.raw[j + 1]
        return [p + fy * (q - p) for p, q in zip(a, b)]

    def grid_x(self) -> list[float]:
        """The grid's x values, m."""
        return [self.x0 + i * self.dx for i in range(self.n)]


class PadRoad(Road):
    """The four pads of a shaker rig: level plates whose heights move with time.

    The plane is split into four quadrants, front (x > ``x_split``) or rear and
    left (y > 0) or right; each quadrant's height is ``signals[corner](t)``
    for corner ``fl``, ``fr``, ``rl``, ``rr``. The tire system calls
    :meth:`set_time` with the time of the state it evaluates.
    """

    time_varying = True

    def __init__(self, x_split: float, signals: dict):
        self.x_split = float(x_split)
        self.signals = dict(signals)
        self.z = {c: 0.0 for c in ("fl", "fr", "rl", "rr")}
        self.set_time(0.0)

    def set_time(self, t: float) -> None:
        for c, f in self.signals.items():
            self.z[c] = float(f(t))

    def corner_at(self, x: float, y: float) -> str:
        return ("f" if x > self.x_split else "r") + ("l" if y > 0.0 else "r")

    def height(self, x: float, y: float) -> float:
        return self.z[self.corner_at(x, y)]

    def normal(self, x: float, y: float) -> Vec3:
        return (0.0, 0.0, 1.0)

    def contact(self, p: Vec3, d: Vec3) -> tuple[Vec3, Vec3] | None:
        """The ray meets the level pad under the wheel centre."""
        dz = d[2]
        if dz >= -1e-9:
            return None
        h = self.height(p[0], p[1])
        t = (h - p[2]) / dz
        if t < 0.0:
            return None
        return (p[0] + t * d[0], p[1] + t * d[1], h), (0.0, 0.0, 1.0)
