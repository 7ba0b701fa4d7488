"""A planar path as a polyline: arc length, projection, curvature, and constructors.

The driver's path follower and the events (the skid pad's figure of eight,
the acceleration straight) describe where the car should go with a
:class:`Path`: points (x, y) in the world frame W (ISO 8855 ground axes,
metres) joined by straight segments, with the curvature stored per vertex
(exact for paths built from lines and arcs, estimated from the turning angle
for raw point lists).

Paths may cross themselves (a figure of eight does), so :meth:`Path.project`
takes an arc-length hint and only searches a window around it; the path
follower keeps the last projection as the hint.

Signs: curvature and arc angles are positive for a left turn
(counter-clockwise seen from above); a lateral offset is positive to the left
of the path's direction.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np


class Projection(NamedTuple):
    """The closest point of a path to a query point (a tuple: the driver makes one every update)."""

    s: float  # arc length of the closest point, m (may extend past the ends)
    lateral: float  # signed distance, m, positive = query point left of the path
    heading: float  # direction of the path there, rad
    index: int  # segment index


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def _nearest_numpy(pts, seg, seg_len2, px, py, i0, i1, n_seg):
    """The segment of ``i0 .. i1 - 1`` nearest to (px, py): (index, its parameter t clamped to the
    segment, the point from the segment's start). The first and last segments of the path extend
    past its ends. Ties go to the first segment."""
    a = pts[i0:i1]
    d = seg[i0:i1]
    rx = px - a[:, 0]
    ry = py - a[:, 1]
    t = (rx * d[:, 0] + ry * d[:, 1]) / seg_len2[i0:i1]
    lo = np.zeros_like(t)
    hi = np.ones_like(t)
    if i0 == 0:
        lo[0] = -np.inf  # extend the first segment backwards
    if i1 == n_seg:
        hi[-1] = np.inf  # and the last one forwards
    t = np.minimum(np.maximum(t, lo), hi)
    ex = rx - t * d[:, 0]
    ey = ry - t * d[:, 1]
    j = int(np.argmin(ex * ex + ey * ey))
    return i0 + j, float(t[j]), float(rx[j]), float(ry[j])


def _nearest_loop(pts, seg, seg_len2, px, py, i0, i1, n_seg):
    """:func:`_nearest_numpy` as a loop, the same operations in the same order, for numba to compile
    (a driver update searches ~50 segments: numpy's per-call overhead was half the driver's time)."""
    best_i, best_t, best_rx, best_ry = i0, 0.0, 0.0, 0.0
    best = math.inf
    for i in range(i0, i1):
        rx = px - pts[i, 0]
        ry = py - pts[i, 1]
        t = (rx * seg[i, 0] + ry * seg[i, 1]) / seg_len2[i]
        lo = -math.inf if (i == 0 and i0 == 0) else 0.0
        hi = math.inf if (i == i1 - 1 and i1 == n_seg) else 1.0
        t = min(max(t, lo), hi)
        ex = rx - t * seg[i, 0]
        ey = ry - t * seg[i, 1]
        e2 = ex * ex + ey * ey
        if e2 < best or i == i0:  # strict: the first of equal distances, as argmin
            best, best_i, best_t, best_rx, best_ry = e2, i, t, rx, ry
    return best_i, best_t, best_rx, best_ry


_NEAREST = []  # [the compiled _nearest_loop or None], decided on first use


def _nearest_compiled():
    """The compiled nearest-segment search, or None without numba (``FST_DRAKE_NUMBA=0``)."""
    if not _NEAREST:
        from fst_drake.tires.compiled import numba_available

        if numba_available():
            from numba import njit

            _NEAREST.append(njit(cache=True)(_nearest_loop))
        else:
            _NEAREST.append(None)
    return _NEAREST[0]


class Path:
    """A polyline path with cumulative arc length and per-vertex curvature."""

    def __init__(
        self, points: Sequence[Sequence[float]] | np.ndarray, curvature: Sequence[float] | np.ndarray | None = None
    ):
        """Build from (x, y) points; ``curvature`` (1/m, one per point) if known exactly.

        Consecutive duplicate points are dropped. Raises ValueError for fewer
        than two distinct points.
        """
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        kappa = None if curvature is None else np.asarray(curvature, dtype=float).reshape(-1)
        if kappa is not None and kappa.shape[0] != pts.shape[0]:
            raise ValueError("curvature needs one value per point")
        if pts.shape[0] >= 2:
            keep = np.concatenate(([True], np.hypot(*np.diff(pts, axis=0).T) > 1e-9))
            pts = pts[keep]
            kappa = None if kappa is None else kappa[keep]
        if pts.shape[0] < 2:
            raise ValueError("a path needs at least two distinct points")
        self._pts = pts
        self._seg = np.diff(pts, axis=0)
        self._seg_len = np.hypot(self._seg[:, 0], self._seg[:, 1])
        self._seg_len2 = self._seg_len**2
        self._s = np.concatenate(([0.0], np.cumsum(self._seg_len)))
        self._s_list = self._s.tolist()  # for bisect: a tenth of np.searchsorted's cost per call, the same index
        self._pts_list = self._pts.tolist()  # plain floats for point_at, called every driver update
        self._seg_list = self._seg.tolist()
        self._seg_len_list = self._seg_len.tolist()
        self._seg_heading = np.arctan2(self._seg[:, 1], self._seg[:, 0])
        self._kappa = kappa if kappa is not None else self._estimate_curvature()

    # -- constructors -------------------------------------------------------

    @staticmethod
    def line(start: Sequence[float], end: Sequence[float], spacing_m: float = 0.5) -> Path:
        """A straight line from ``start`` to ``end`` (x, y), points about ``spacing_m`` apart."""
        a, b = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
        n = max(1, int(math.ceil(float(np.hypot(*(b - a))) / spacing_m)))
        t = np.linspace(0.0, 1.0, n + 1)[:, None]
        return Path(a + t * (b - a), np.zeros(n + 1))

    @staticmethod
    def arc(
        start: Sequence[float], heading_rad: float, radius_m: float, angle_rad: float, spacing_m: float = 0.25
    ) -> Path:
        """A circular arc from pose (``start``, ``heading_rad``), turning ``angle_rad``.

        Positive angles turn left (counter-clockwise), negative right;
        ``abs(angle_rad)`` may exceed 2 pi (several laps).
        """
        if radius_m <= 0.0 or angle_rad == 0.0:
            raise ValueError("an arc needs a positive radius and a non-zero angle")
        x0, y0 = float(start[0]), float(start[1])
        side = 1.0 if angle_rad > 0.0 else -1.0
        cx = x0 - side * radius_m * math.sin(heading_rad)
        cy = y0 + side * radius_m * math.cos(heading_rad)
        n = max(2, int(math.ceil(abs(angle_rad) * radius_m / spacing_m)))
        psi = heading_rad + np.linspace(0.0, angle_rad, n + 1)
        pts = np.column_stack((cx + side * radius_m * np.sin(psi), cy - side * radius_m * np.cos(psi)))
        return Path(pts, np.full(n + 1, side / radius_m))

    @staticmethod
    def circle(
        center: Sequence[float],
        radius_m: float,
        start_angle_rad: float = -0.5 * math.pi,
        turn: str = "left",
        laps: float = 1.0,
        spacing_m: float = 0.25,
    ) -> Path:
        """``laps`` turns around ``center``, starting at polar angle ``start_angle_rad``.

        ``turn`` is "left" (counter-clockwise) or "right" (clockwise). The
        default start (angle -pi/2) is the circle's bottom point, heading +x
        for a left turn.
        """
        if turn not in ("left", "right"):
            raise ValueError('turn must be "left" or "right"')
        side = 1.0 if turn == "left" else -1.0
        start = (center[0] + radius_m * math.cos(start_angle_rad), center[1] + radius_m * math.sin(start_angle_rad))
        return Path.arc(start, start_angle_rad + side * 0.5 * math.pi, radius_m, side * 2.0 * math.pi * laps, spacing_m)

    @staticmethod
    def from_segments(
        start: Sequence[float], heading_rad: float, segments: Sequence[tuple], spacing_m: float = 0.25
    ) -> Path:
        """Lines and arcs joined end to end from a start pose.

        Each segment is ``("line", length_m)`` or ``("arc", radius_m, angle_rad)``
        (positive angle = left turn).
        """
        x, y, psi = float(start[0]), float(start[1]), float(heading_rad)
        parts: list[Path] = []
        for seg in segments:
            if seg[0] == "line":
                length = float(seg[1])
                if length <= 0.0:
                    raise ValueError("a line needs a positive length")
                end = (x + length * math.cos(psi), y + length * math.sin(psi))
                parts.append(Path.line((x, y), end, spacing_m))
            elif seg[0] == "arc":
                part = Path.arc((x, y), psi, float(seg[1]), float(seg[2]), spacing_m)
                parts.append(part)
                psi += float(seg[2])
            else:
                raise ValueError(f"unknown segment kind {seg[0]!r} (line or arc)")
            x, y = parts[-1]._pts[-1]
        if not parts:
            raise ValueError("a path needs at least one segment")
        return Path.concat(parts)

    @staticmethod
    def concat(paths: Sequence[Path]) -> Path:
        """Join paths end to end (each should start where the previous ends).

        A shared junction point keeps the curvature of the *following* path.
        """
        pts = [paths[0]._pts]
        kap = [paths[0]._kappa]
        for p in paths[1:]:
            if np.hypot(*(p._pts[0] - pts[-1][-1])) < 1e-9:
                pts[-1] = pts[-1][:-1]
                kap[-1] = kap[-1][:-1]
            pts.append(p._pts)
            kap.append(p._kappa)
        return Path(np.vstack(pts), np.concatenate(kap))

    # -- queries --------------------------------------------------------------

    @property
    def points(self) -> np.ndarray:
        """The vertices, shape (N, 2), m (a copy)."""
        return self._pts.copy()

    @property
    def length(self) -> float:
        """Total arc length, m."""
        return float(self._s[-1])

    @property
    def arc_lengths(self) -> np.ndarray:
        """Arc length at each vertex, m (a copy)."""
        return self._s.copy()

    def _segment(self, s: float) -> int:
        i = bisect.bisect_right(self._s_list, s) - 1
        return min(max(i, 0), len(self._seg_len) - 1)

    def point_at(self, s: float) -> tuple[float, float]:
        """The point at arc length ``s``; beyond the ends the end segments are extended."""
        i = self._segment(s)
        t = (s - self._s_list[i]) / self._seg_len_list[i]
        (px, py), (dx, dy) = self._pts_list[i], self._seg_list[i]
        return px + t * dx, py + t * dy

    def heading_at(self, s: float) -> float:
        """Direction of the path at arc length ``s``, rad (that of the segment there)."""
        return float(self._seg_heading[self._segment(s)])

    def curvature_at(self, s: float) -> float:
        """Curvature at arc length ``s``, 1/m, interpolated between vertices."""
        return float(np.interp(s, self._s, self._kappa))

    def project(
        self, point: Sequence[float], s_hint: float | None = None, behind_m: float = 2.0, ahead_m: float = 10.0
    ) -> Projection:
        """Closest point of the path to ``point`` (x, y).

        With ``s_hint`` only the part of the path from ``s_hint - behind_m`` to
        ``s_hint + ahead_m`` is searched (needed where the path crosses itself);
        without it the whole path is. Before the start and after the end the
        end segments are extended, so ``s`` can be negative or above
        :attr:`length`.
        """
        n_seg = len(self._seg_len)
        if s_hint is None:
            i0, i1 = 0, n_seg
        else:
            # A hint past the end (a car driven on beyond its path) searches the last segment, which
            # extends forwards: the window is never empty and never past the end.
            i0 = min(max(0, bisect.bisect_right(self._s_list, s_hint - behind_m) - 1), n_seg - 1)
            i1 = min(n_seg, bisect.bisect_left(self._s_list, s_hint + ahead_m) + 1)
            i1 = max(i1, i0 + 1)
        px, py = float(point[0]), float(point[1])
        nearest = _nearest_compiled()
        if nearest is not None:
            i, t_i, rx_i, ry_i = nearest(self._pts, self._seg, self._seg_len2, px, py, i0, i1, n_seg)
        else:
            i, t_i, rx_i, ry_i = _nearest_numpy(self._pts, self._seg, self._seg_len2, px, py, i0, i1, n_seg)
        length = self._seg_len[i]
        lateral = (self._seg[i, 0] * ry_i - self._seg[i, 1] * rx_i) / length
        return Projection(
            s=float(self._s[i] + t_i * length), lateral=float(lateral), heading=float(self._seg_heading[i]), index=i
        )

    # -- internals ----------------------------------------------------------

    def _estimate_curvature(self) -> np.ndarray:
        kappa = np.zeros(self._pts.shape[0])
        if len(self._seg_len) >= 2:
            turn = np.array([_wrap(b - a) for a, b in zip(self._seg_heading[:-1], self._seg_heading[1:])])
            kappa[1:-1] = turn / (0.5 * (self._seg_len[:-1] + self._seg_len[1:]))
            kappa[0], kappa[-1] = kappa[1], kappa[-2]
        return kappa
