"""A racing line inside a track's edges: minimum curvature, with a margin for the car's width.

The line is the centre line moved along its normals by offsets ``alpha``
(positive to the left), each within the lane less ``margin_m`` on either side
(half the car's width plus a clearance). To first order in ``alpha`` the
offset line's curvature is ``k0 + k0^2 alpha + alpha''`` (``k0`` the
reference's curvature, the prime its arc length): linear in ``alpha``, so
the sum of its squares is a quadratic program with box constraints, which
Drake's MathematicalProgram solves (Clarabel, an interior-point solver: the
problem's terms span 1/du^4 and k0^4, too wide for OSQP's default tolerances). Two more passes, each about the
previous line with the bounds carried over, take out most of what the first
order leaves (the minimum-curvature method of Braghin et al. 2008 and
Heilmeier et al. 2019, here on points rather than splines).
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.tracks.centreline import resample, smooth
from fst_drake.tracks.track import Track

SPACING_M = 1.0  # the line's point spacing


@dc.dataclass
class RacingLine:
    """The line the car drives: points, arc length, curvature (left positive), and where it is on the track."""

    points: np.ndarray  # (n, 2), m
    s: np.ndarray  # (n,) arc length along the line, m
    curvature: np.ndarray  # (n,) 1/m
    closed: bool
    centre_s: np.ndarray  # (n,) the centre line's arc length at each point, m
    offset: np.ndarray  # (n,) lateral offset from the centre line, m (left positive)
    method: str = "minimum curvature"

    @property
    def length(self) -> float:
        """Length of the line, m (round the loop for a closed line)."""
        if self.closed:
            return float(self.s[-1] + np.hypot(*(self.points[0] - self.points[-1])))
        return float(self.s[-1])


def _normals(c: np.ndarray, closed: bool) -> np.ndarray:
    d = (np.roll(c, -1, axis=0) - np.roll(c, 1, axis=0)) if closed else np.gradient(c, axis=0)
    t = d / np.linalg.norm(d, axis=1, keepdims=True)
    return np.column_stack([-t[:, 1], t[:, 0]])


def _arc_length(p: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p, axis=0).T))])


def curvature(p: np.ndarray, closed: bool, sigma_m: float = 2.0, spacing: float = SPACING_M) -> np.ndarray:
    """Curvature of evenly spaced points from the turning of the heading, smoothed over ``sigma_m`` (1/m):
    at 1 m spacing a millimetre of noise in the points is 0.002 1/m of curvature."""
    q = np.vstack([p[-1:], p, p[:1]]) if closed else np.vstack([2 * p[0] - p[1], p, 2 * p[-1] - p[-2]])
    d = np.diff(q, axis=0)
    h = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
    seg = np.hypot(d[:, 0], d[:, 1])
    k = np.diff(h) / (0.5 * (seg[:-1] + seg[1:]))
    return smooth(k[:, None], sigma_m / spacing, closed)[:, 0]


def _project_s(points: np.ndarray, centre: np.ndarray, s_centre: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Arc length of each point's nearest centre vertex and its distance. Both run in driving order, so
    point i is searched near centre vertex i n_centre / n_points (a line that passes close to another part
    of the track is not matched to it)."""
    n, m = len(points), len(centre)
    guess = np.round(np.arange(n) * (m / n)).astype(int)
    win = np.arange(-60, 61)
    cand = (guess[:, None] + win[None, :]) % m
    d = np.hypot(points[:, None, 0] - centre[cand, 0], points[:, None, 1] - centre[cand, 1])
    k = np.argmin(d, axis=1)
    j = cand[np.arange(n), k]
    return s_centre[j], d[np.arange(n), k]


def minimum_curvature(
    track: Track, margin_m: float, passes: int = 3, spacing_m: float = SPACING_M, qp_spacing_m: float = 2.0
) -> RacingLine:
    """The minimum-curvature line of ``track`` at least ``margin_m`` inside each edge (see the module docstring).

    The program is solved on points ``qp_spacing_m`` apart (FS corners are 9 m across and more) and the
    line resampled every ``spacing_m``. Where the lane is narrower than twice the margin the line keeps
    to the middle.
    """
    from pydrake.solvers import ClarabelSolver, MathematicalProgram

    closed = track.closed
    c0 = resample(track.centre, qp_spacing_m, closed)
    s_tr = track.s
    s0 = _arc_length(np.vstack([c0, c0[:1]]) if closed else c0)[: len(c0)]
    # Widths on the resampled centre line (the centre's own arc length).
    wl = np.interp(s0, s_tr, track.width_left)
    wr = np.interp(s0, s_tr, track.width_right)
    lo = np.minimum(-(wr - margin_m), 0.5 * (wl - wr))
    hi = np.maximum(wl - margin_m, 0.5 * (wl - wr))
    n = len(c0)
    ref = c0.copy()
    total = np.zeros(n)
    nrm0 = _normals(c0, closed)
    for _ in range(passes):
        nrm = _normals(ref, closed)
        # Second differences: rows of [i-1, i, i+1] weights.
        idx = np.arange(n) if closed else np.arange(1, n - 1)
        # Curvature of the offset line to first order in alpha (alpha along the left normal of a
        # reference of curvature k0, arc length u): k = k0 + k0^2 alpha + alpha''. Least squares of k
        # over the points: r = k0 + M alpha with M = diag(k0^2) + D2 / du^2 (a banded H = M'M).
        du = float(np.mean(np.hypot(*np.diff(ref, axis=0).T)))
        k0 = curvature(ref, closed, spacing=du)
        # Row r of M: w / du^2 at columns idx-1, idx, idx+1 (plus k0^2 on idx); H = M'M built band by
        # band (np.add.at), never the dense product.
        cols = [(idx - 1) % n, idx, (idx + 1) % n]
        vals = [np.full(len(idx), 1.0 / du**2), -2.0 / du**2 + k0[idx] ** 2, np.full(len(idx), 1.0 / du**2)]
        H = np.zeros((n, n))
        g = np.zeros(n)
        for ca, va in zip(cols, vals):
            np.add.at(g, ca, va * k0[idx])
            for cb, vb in zip(cols, vals):
                np.add.at(H, (ca, cb), va * vb)
        prog = MathematicalProgram()
        a = prog.NewContinuousVariables(n, "alpha")
        # Offsets from ref: the bounds about the centre line less what ref already moved.
        shift = np.einsum("ij,ij->i", ref - c0, nrm0)
        prog.AddBoundingBoxConstraint(lo - shift, hi - shift, a)
        H[np.diag_indices(n)] += 1e-9  # strictly convex where the line is straight
        prog.AddQuadraticCost(2.0 * H, 2.0 * g, a, is_convex=True)
        res = ClarabelSolver().Solve(prog)
        if not res.is_success():
            break
        alpha = res.GetSolution(a)
        ref = ref + nrm * alpha[:, None]
        total = np.einsum("ij,ij->i", ref - c0, nrm0)
        # Keep the points on the centre line's normals, so the bounds stay exact.
        ref = c0 + nrm0 * np.clip(total, lo, hi)[:, None]
    # The offsets carried to a centre line resampled every spacing_m (points on its normals, not on
    # the chords between the program's points).
    c1 = resample(track.centre, spacing_m, closed)
    s1 = _arc_length(np.vstack([c1, c1[:1]]) if closed else c1)[: len(c1)]
    off = np.interp(
        s1 * (s0[-1] / s1[-1]) if not closed else s1,
        s0,
        np.clip(total, lo, hi),
        period=(s0[-1] + float(np.hypot(*(c0[0] - c0[-1])))) if closed else None,
    )
    pts = c1 + _normals(c1, closed) * off[:, None]
    s = _arc_length(pts)
    k = curvature(pts, closed, spacing=float(np.mean(np.diff(s))))
    cs = s1
    return RacingLine(points=pts, s=s, curvature=k, closed=closed, centre_s=cs, offset=off)


def centre_as_line(track: Track, spacing_m: float = SPACING_M) -> RacingLine:
    """The centre line itself as the line to drive (no optimisation)."""
    c = resample(track.centre, spacing_m, track.closed)
    s = _arc_length(c)
    return RacingLine(
        points=c,
        s=s,
        curvature=curvature(c, track.closed, spacing=float(np.mean(np.diff(s)))),
        closed=track.closed,
        centre_s=s.copy(),
        offset=np.zeros(len(c)),
        method="centre line",
    )
