"""A cone map becomes a centre line with widths.

The steps (each a function below):

1. order each edge's cones in driving order, if the file did not (a
   nearest-neighbour walk that prefers cones ahead of its heading and stops at a
   gap of more than four times the median cone spacing; from the cone nearest
   the timing cones, both ways, so an open track found from its middle is whole);
2. decide closed or open (both edges' last cones back within that gap of their
   first), and the driving direction: the blue (left) edge on the left;
3. a first centre line from the midpoints between the left edge and the
   nearest point of the right edge, resampled every ``spacing_m``, lightly
   smoothed;
4. two corrections: cast each centre point's normal to both edges and move the
   point to the middle of the two hits; the hit distances are the widths
   (less a small cone's base radius: the widths run to the cones' inner faces);
5. the start (and for an open track the finish) from the timing cones.

Bad maps raise :class:`~fst_drake.errors.InputError` naming the file and the
cone's row: too few cones, edges that cross, a track with no width.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.errors import InputError
from fst_drake.tracks.track import Track

MIN_CONES_PER_EDGE = 3
# The edge polylines run through the cones' centres; the widths to the inner faces.
CONE_RADIUS_M = 0.114  # FSG small cone, 228 mm base (fst_drake.events.base.SMALL_CONE)
# A walk prefers cones within this angle of its heading (not a jump to a parallel leg).
WALK_CONE_ANGLE_DEG = 80.0
GAP_FACTOR = 4.0
# Largest relative difference between the centre line's length and the edges' mean.
EDGE_LENGTH_MISMATCH = 0.10


@dc.dataclass
class ConeMap:
    """Cones of a track file: the two edges (with the labels an error names them by) and the timing cones."""

    file: str
    left: np.ndarray  # (k, 2) blue
    right: np.ndarray  # (k, 2) yellow
    timing: np.ndarray = dc.field(default_factory=lambda: np.zeros((0, 2)))
    left_labels: list[str] = dc.field(default_factory=list)
    right_labels: list[str] = dc.field(default_factory=list)
    ordered: bool = False  # the file lists each edge in driving order
    closed: bool | None = None  # the file says so; None: find out
    start_xy: tuple[float, float] | None = None  # a start pose, if the file has one

    def __post_init__(self) -> None:
        self.left = np.asarray(self.left, float).reshape(-1, 2)
        self.right = np.asarray(self.right, float).reshape(-1, 2)
        self.timing = np.asarray(self.timing, float).reshape(-1, 2)
        if not self.left_labels:
            self.left_labels = [f"left cone {i + 1}" for i in range(len(self.left))]
        if not self.right_labels:
            self.right_labels = [f"right cone {i + 1}" for i in range(len(self.right))]


def _dedupe(p: np.ndarray, labels: list[str]) -> tuple[np.ndarray, list[str], bool]:
    """Drop exact repeats (FSSIM repeats the first cone at the end to close the loop); True if the last was the first."""
    repeat_first = len(p) > 2 and np.hypot(*(p[-1] - p[0])) < 1e-6
    keep, seen = [], set()
    for i, q in enumerate(p):
        key = (round(float(q[0]), 6), round(float(q[1]), 6))
        if key not in seen:
            seen.add(key)
            keep.append(i)
    return p[keep], [labels[i] for i in keep], repeat_first


def _median_spacing(p: np.ndarray) -> float:
    d = np.hypot(p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1])
    np.fill_diagonal(d, np.inf)
    return float(np.median(d.min(axis=1)))


def _walk(p: np.ndarray, start: int, heading: np.ndarray | None, gap: float, visited: np.ndarray) -> list[int]:
    """Nearest-neighbour walk from ``start``; cones within WALK_CONE_ANGLE_DEG of the heading first."""
    order = [start]
    visited[start] = True
    cos_lim = np.cos(np.radians(WALK_CONE_ANGLE_DEG))
    while not visited.all():
        cur = p[order[-1]]
        d = p - cur
        dist = np.hypot(d[:, 0], d[:, 1])
        dist[visited] = np.inf
        if heading is not None:
            ahead = (d @ heading) >= cos_lim * np.maximum(dist, 1e-12)
            cand = np.where(ahead, dist, np.inf)
            if np.isfinite(cand).any() and cand.min() <= gap:
                dist = cand
        j = int(np.argmin(dist))
        if dist[j] > gap:
            break
        heading = d[j] / dist[j]
        order.append(j)
        visited[j] = True
    return order


def order_edge(p: np.ndarray, start_near: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cones of one edge in a walking order, from the cone nearest ``start_near``; returns (order, unused)."""
    gap = GAP_FACTOR * _median_spacing(p)
    start = int(np.argmin(np.hypot(*(p - start_near).T)))
    visited = np.zeros(len(p), bool)
    fwd = _walk(p, start, None, gap, visited)
    back: list[int] = []
    if not visited.all() and len(fwd) >= 2:
        h = p[fwd[0]] - p[fwd[1]]
        visited[start] = False
        back = _walk(p, start, h / np.linalg.norm(h), gap, visited)[1:]
    order = np.array(back[::-1] + fwd)
    return order, np.flatnonzero(~visited)


def _polyline(p: np.ndarray, closed: bool) -> np.ndarray:
    return np.vstack([p, p[:1]]) if closed else p


def resample(p: np.ndarray, spacing: float, closed: bool) -> np.ndarray:
    """Points ``spacing`` apart (about) along the polyline (closed: round the loop, last != first)."""
    q = _polyline(p, closed)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(q, axis=0).T))])
    n = max(int(round(s[-1] / spacing)), 3)
    t = np.linspace(0.0, s[-1], n + (0 if closed else 1), endpoint=not closed)
    return np.column_stack([np.interp(t, s, q[:, 0]), np.interp(t, s, q[:, 1])])


def smooth(p: np.ndarray, sigma_pts: float, closed: bool) -> np.ndarray:
    """Gaussian smoothing of the points along the line (wrapping on a loop, end points held on an open line)."""
    if sigma_pts <= 0:
        return p.copy()
    half = int(np.ceil(3 * sigma_pts))
    k = np.exp(-0.5 * (np.arange(-half, half + 1) / sigma_pts) ** 2)
    k /= k.sum()
    if closed:
        ext = np.vstack([p[-half:], p, p[:half]])
    else:
        # Reflect through the end points, so a straight end stays straight.
        ext = np.vstack([2 * p[0] - p[half:0:-1], p, 2 * p[-1] - p[-2 : -half - 2 : -1]])
    out = np.column_stack([np.convolve(ext[:, i], k, mode="valid") for i in range(p.shape[1])])
    return out


def _nearest_on_polyline(pts: np.ndarray, line: np.ndarray) -> np.ndarray:
    a = line[:-1]
    d = np.diff(line, axis=0)
    L2 = np.maximum((d * d).sum(axis=1), 1e-12)
    r = pts[:, None, :] - a[None, :, :]
    t = np.clip((r * d[None]).sum(axis=2) / L2[None], 0.0, 1.0)
    foot = a[None] + t[..., None] * d[None]
    dist = np.hypot(*(pts[:, None, :] - foot).transpose(2, 0, 1))
    j = np.argmin(dist, axis=1)
    return foot[np.arange(len(pts)), j]


def _ray_hits(origin: np.ndarray, direction: np.ndarray, line: np.ndarray, max_dist: float) -> np.ndarray:
    """Distance along each ray (origin + u direction, u >= 0) to its first hit on the polyline; nan if none."""
    a = line[:-1]
    d = np.diff(line, axis=0)
    # origin + u dir = a + t d  ->  [dir, -d] [u, t]^T = a - origin
    ox, oy = origin[:, 0][:, None], origin[:, 1][:, None]
    rx, ry = direction[:, 0][:, None], direction[:, 1][:, None]
    dx, dy = d[:, 0][None], d[:, 1][None]
    det = rx * (-dy) - ry * (-dx)
    bx, by = a[:, 0][None] - ox, a[:, 1][None] - oy
    with np.errstate(divide="ignore", invalid="ignore"):
        u = (bx * (-dy) - by * (-dx)) / det
        t = (rx * by - ry * bx) / det
    ok = (np.abs(det) > 1e-12) & (u >= 0) & (u <= max_dist) & (t >= 0) & (t <= 1)
    u = np.where(ok, u, np.inf)
    out = u.min(axis=1)
    out[~np.isfinite(out)] = np.nan
    return out


def _normals(c: np.ndarray, closed: bool) -> np.ndarray:
    d = (np.roll(c, -1, axis=0) - np.roll(c, 1, axis=0)) if closed else np.gradient(c, axis=0)
    t = d / np.linalg.norm(d, axis=1, keepdims=True)
    return np.column_stack([-t[:, 1], t[:, 0]])


def segments_cross(a: np.ndarray, b: np.ndarray) -> tuple[int, int] | None:
    """The first (i, j) with segment i of polyline ``a`` crossing segment j of ``b``, or None."""
    p, r = a[:-1], np.diff(a, axis=0)
    q, s = b[:-1], np.diff(b, axis=0)
    rxs = r[:, None, 0] * s[None, :, 1] - r[:, None, 1] * s[None, :, 0]
    qp = q[None] - p[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (qp[..., 0] * s[None, :, 1] - qp[..., 1] * s[None, :, 0]) / rxs
        u = (qp[..., 0] * r[:, None, 1] - qp[..., 1] * r[:, None, 0]) / rxs
    hit = (np.abs(rxs) > 1e-12) & (t > 0) & (t < 1) & (u > 0) & (u < 1)
    if not hit.any():
        return None
    i, j = np.argwhere(hit)[0]
    return int(i), int(j)


def centre_line(cm: ConeMap, spacing_m: float = 1.0, name: str = "") -> Track:
    """The :class:`Track` of a cone map (see the module's docstring for the method)."""
    left, llab, lrep = _dedupe(cm.left, cm.left_labels)
    right, rlab, rrep = _dedupe(cm.right, cm.right_labels)
    for side, p in (("left (blue)", left), ("right (yellow)", right)):
        if len(p) < MIN_CONES_PER_EDGE:
            raise InputError(
                cm.file, None, f"expected at least {MIN_CONES_PER_EDGE} cones on the {side} edge, got {len(p)}"
            )
    ref = (
        cm.timing.mean(axis=0)
        if len(cm.timing)
        else np.asarray(cm.start_xy, float)
        if cm.start_xy is not None
        else left[0]
    )
    if not cm.ordered:
        lo, _ = order_edge(left, ref)
        ro, _ = order_edge(right, ref)
        left, llab = left[lo], [llab[i] for i in lo]
        right, rlab = right[ro], [rlab[i] for i in ro]
    closed = cm.closed
    if closed is None:
        if lrep or rrep:
            closed = True
        else:
            closed = all(
                np.hypot(*(p[-1] - p[0])) < GAP_FACTOR * _median_spacing(p) and len(p) > 4 for p in (left, right)
            )
    # Driving direction: the right edge lies to the right of the left edge.
    tl = np.gradient(left, axis=0)
    near = _nearest_on_polyline(right, _polyline(left, closed))
    j = np.argmin(np.hypot(*(right[:, None] - left[None]).transpose(2, 0, 1)), axis=1)
    side = np.sign(tl[j, 0] * (right - near)[:, 1] - tl[j, 1] * (right - near)[:, 0])
    if side.sum() > 0:
        left, llab = left[::-1], llab[::-1]
        tl = -np.gradient(left, axis=0)
    tl = np.gradient(left, axis=0)
    tr = np.gradient(right, axis=0)
    jr = np.argmin(np.hypot(*(right[:, None] - left[None]).transpose(2, 0, 1)), axis=1)
    if (tr * tl[jr]).sum() < 0:
        right, rlab = right[::-1], rlab[::-1]
    L, R = _polyline(left, closed), _polyline(right, closed)
    hit = segments_cross(L, R)
    if hit is not None:
        raise InputError(
            cm.file,
            llab[hit[0] % len(llab)],
            f"expected the left and right edges not to cross, got a crossing with {rlab[hit[1] % len(rlab)]}",
        )

    # First centre line: midpoints of the left edge and the nearest right-edge point.
    ls = resample(left, 0.5 * spacing_m, closed)
    rs = resample(right, 0.5 * spacing_m, closed)
    mid = 0.5 * (ls + _nearest_on_polyline(ls, R))
    mid2 = 0.5 * (rs + _nearest_on_polyline(rs, L))
    # Both ways, merged in the order of their projection on the first (bunching on the inside of a bend evens out).
    c = resample(smooth(resample(mid, spacing_m, closed), 2.0, closed), spacing_m, closed)
    c = _merge(c, mid2, closed, spacing_m)
    span = 4.0 * max(np.hypot(*(left[:, None] - right[None]).transpose(2, 0, 1)).min(axis=1).max(), 1.0)
    wl = wr = np.zeros(len(c))
    for _ in range(3):
        n = _normals(c, closed)
        wl = _ray_hits(c, n, L, span)
        wr = _ray_hits(c, -n, R, span)
        # No hit (an edge ends before the centre line, a gap between cones): the nearest edge point.
        wl = np.where(np.isnan(wl), np.hypot(*(c - _nearest_on_polyline(c, L)).T), wl)
        wr = np.where(np.isnan(wr), np.hypot(*(c - _nearest_on_polyline(c, R)).T), wr)
        # The shift smoothed, not the points (smoothing points shrinks arcs by exp(-sigma^2 / 2 R^2)).
        shift = smooth((0.5 * (wl - wr))[:, None], 1.5, closed)[:, 0]
        c = resample(c + n * shift[:, None], spacing_m, closed)
    n = _normals(c, closed)
    wl = _ray_hits(c, n, L, span)
    wr = _ray_hits(c, -n, R, span)
    wl = np.where(np.isnan(wl), np.hypot(*(c - _nearest_on_polyline(c, L)).T), wl)
    wr = np.where(np.isnan(wr), np.hypot(*(c - _nearest_on_polyline(c, R)).T), wr)
    wl = np.maximum(wl - CONE_RADIUS_M, 0.0)
    wr = np.maximum(wr - CONE_RADIUS_M, 0.0)
    if np.min(wl + wr) <= 0.0:
        i = int(np.argmin(wl + wr))
        k = int(np.argmin(np.hypot(*(left - c[i]).T)))
        raise InputError(cm.file, llab[k], "expected room between the edges' cones, got none")
    len_e = 0.5 * sum(float(np.hypot(*np.diff(q, axis=0).T).sum()) for q in (L, R))
    len_c = float(np.hypot(*np.diff(_polyline(c, closed), axis=0).T).sum())
    if abs(len_c - len_e) > EDGE_LENGTH_MISMATCH * len_e:
        # A lane's centre line is about as long as the mean of its edges; a
        # figure of eight (a skid pad) or edges that do not face each other are not.
        raise InputError(
            cm.file,
            None,
            f"expected the edges to face each other along one lane, got a centre line "
            f"of {len_c:.1f} m between edges of {len_e:.1f} m mean length (a skid pad's figure of eight "
            "is no lap)",
        )
    track = Track(
        name=name,
        centre=c,
        width_left=wl,
        width_right=wr,
        closed=bool(closed),
        cones_left=left,
        cones_right=right,
        cones_timing=cm.timing,
        source=cm.file,
    )
    track.labels_left, track.labels_right = llab, rlab
    _place_timing(track, cm)
    return track


def _merge(c: np.ndarray, extra: np.ndarray, closed: bool, spacing: float) -> np.ndarray:
    """The mean of the first centre line and the right edge's midpoints, both on the first's arc length."""
    q = _polyline(c, closed)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(q, axis=0).T))])
    a, d = q[:-1], np.diff(q, axis=0)
    L2 = np.maximum((d * d).sum(axis=1), 1e-12)
    r = extra[:, None] - a[None]
    t = np.clip((r * d[None]).sum(axis=2) / L2[None], 0, 1)
    dist = np.hypot(*(r - t[..., None] * d[None]).transpose(2, 0, 1))
    j = np.argmin(dist, axis=1)
    se = s[j] + t[np.arange(len(extra)), j] * np.sqrt(L2[j])
    o = np.argsort(se)
    se, extra = se[o], extra[o]
    sc = s[:-1] if closed else s
    period = s[-1] if closed else None
    ex = np.column_stack([np.interp(sc, se, extra[:, i], period=period) for i in range(2)])
    return resample(smooth(0.5 * (c + ex), 2.0, closed), spacing, closed)


def _place_timing(track: Track, cm: ConeMap) -> None:
    """Start line (and an open track's finish) from the timing cones; a closed track starts at s = 0."""
    if not len(cm.timing):
        if cm.start_xy is not None:
            _roll_to(track, np.asarray(cm.start_xy, float))
        return
    c = track.centre
    s = track.s
    idx = np.argmin(np.hypot(*(cm.timing[:, None] - c[None]).transpose(2, 0, 1)), axis=1)
    st = np.sort(s[idx])
    groups = np.split(st, np.flatnonzero(np.diff(st) > 5.0) + 1)
    if track.closed:
        _roll_to(track, c[idx[np.argmin(np.abs(s[idx] - groups[0].mean()))]])
    else:
        track.start_s = float(groups[0].mean())
        if len(groups) > 1:
            track.finish_s = float(groups[-1].mean())


def _roll_to(track: Track, xy: np.ndarray) -> None:
    i = int(np.argmin(np.hypot(*(track.centre - xy).T)))
    if track.closed:
        track.centre = np.roll(track.centre, -i, axis=0)
        track.width_left = np.roll(track.width_left, -i)
        track.width_right = np.roll(track.width_right, -i)
    else:
        track.start_s = float(track.s[i])
