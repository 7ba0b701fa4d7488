"""Tracks of the project's own making: a YAML list of lines, arcs and slaloms, with cones placed on the edges.

Format::

    name: fst-drake autocross
    closed: false            # a loop (endurance) or open (autocross)
    width_m: 4.0             # the lane, cone face to cone face
    start: [0.0, 0.0, 0.0]   # x_m, y_m, heading_deg where the centre line begins
    start_s_m: 6.0           # the start line, along the centre line (open tracks: the staging area before it)
    finish_s_m: 700.0        # the finish line (open tracks; default the end)
    segments:
      - {line: 40.0}                     # length_m
      - {arc: [15.0, 90.0]}              # radius_m, angle_deg (positive turns left)
      - {slalom: [5, 10.0, 9.0]}         # cones (odd), cone spacing_m, arc radius_m

A slalom of n cones d apart is the weaving lane of arcs +t, -2t, +2t, ..., +-t
of radius R with d = 2 R sin t: the lane's apexes are d apart, and with n odd
the chain is mirror symmetric, so it leaves on the line and heading it came
in on. A cone stands on the inside edge at each apex.

A closed track must close: the end within 0.05 m of the start and the heading
a whole number of turns (:func:`track_from_segments` refuses one that does
not, naming the key). Edge cones stand just outside the lane's edges, 5 m
apart on straights and 3 m in turns (typical FS practice); big orange cones
mark the start and finish lines.
"""

from __future__ import annotations

import math

import numpy as np

from fst_drake.errors import InputError
from fst_drake.tracks.centreline import CONE_RADIUS_M
from fst_drake.tracks.readers import integrate_arcs
from fst_drake.tracks.track import Track

CLOSE_TOLERANCE_M = 0.05
STRAIGHT_CONE_SPACING_M = 5.0
TURN_CONE_SPACING_M = 3.0
# Curvature above which an edge counts as a turn for the cone spacing, 1/m (R < 40 m).
TURN_CURVATURE = 1.0 / 40.0


def _num(v, file: str, key: str, positive: bool = True) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or (positive and v <= 0):
        raise InputError(file, key, f"expected a {'positive ' if positive else ''}number, got {v!r}")
    return float(v)


def slalom_arcs(n_cones: int, spacing_m: float, radius_m: float) -> list[tuple[float, float]]:
    """(length, curvature) arcs of a slalom (see the module docstring), starting with a left bend."""
    if n_cones < 1 or n_cones % 2 == 0:
        raise ValueError("a slalom needs an odd number of cones (it leaves on the line it came in on)")
    if spacing_m >= 2.0 * radius_m:
        raise ValueError("a slalom's cone spacing must be under twice its radius")
    t = math.asin(spacing_m / (2.0 * radius_m))
    k = 1.0 / radius_m
    arcs = [(radius_m * t, k)]
    sign = -1.0
    for _ in range(n_cones):
        arcs.append((2.0 * radius_m * t, sign * k))
        sign = -sign
    arcs.append((radius_m * t, sign * k))
    return arcs


def arcs_of(data: dict, file: str) -> list[tuple[float, float]]:
    """The (length, curvature) chain of a segments mapping."""
    segs = data.get("segments")
    if not isinstance(segs, list) or not segs:
        raise InputError(file, "segments", "expected a list of {line: L} / {arc: [R, deg]} / {slalom: [n, d, R]}")
    arcs: list[tuple[float, float]] = []
    for i, seg in enumerate(segs):
        key = f"segments[{i}]"
        if not isinstance(seg, dict) or len(seg) != 1:
            raise InputError(
                file, key, f"expected one of {{line: L}}, {{arc: [R, deg]}}, {{slalom: [n, d, R]}}, got {seg!r}"
            )
        kind, v = next(iter(seg.items()))
        if kind == "line":
            arcs.append((_num(v, file, f"{key}.line"), 0.0))
        elif kind == "arc":
            if not isinstance(v, list) or len(v) != 2:
                raise InputError(file, f"{key}.arc", f"expected [radius_m, angle_deg], got {v!r}")
            r = _num(v[0], file, f"{key}.arc[0]")
            a = math.radians(_num(v[1], file, f"{key}.arc[1]", positive=False))
            if a == 0.0:
                raise InputError(file, f"{key}.arc[1]", "expected a non-zero angle, got 0")
            arcs.append((r * abs(a), math.copysign(1.0 / r, a)))
        elif kind == "slalom":
            if not isinstance(v, list) or len(v) != 3:
                raise InputError(file, f"{key}.slalom", f"expected [cones, spacing_m, radius_m], got {v!r}")
            try:
                arcs += slalom_arcs(
                    int(v[0]), _num(v[1], file, f"{key}.slalom[1]"), _num(v[2], file, f"{key}.slalom[2]")
                )
            except ValueError as exc:
                raise InputError(file, f"{key}.slalom", f"expected {exc}, got {v!r}") from None
        else:
            raise InputError(file, key, f"expected a line, arc or slalom, got {kind!r}")
    return arcs


def chain_end(arcs: list[tuple[float, float]]) -> tuple[np.ndarray, float]:
    """End point and heading of a chain from (0, 0) heading +x, exactly (arc by arc)."""
    p = np.zeros(2)
    psi = 0.0
    for L, k in arcs:
        d = k * L
        chord = L * (math.sin(0.5 * d) / (0.5 * d) if abs(d) > 1e-12 else 1.0)
        p = p + chord * np.array([math.cos(psi + 0.5 * d), math.sin(psi + 0.5 * d)])
        psi += d
    return p, psi


def track_from_segments(data, file: str) -> Track:
    """The :class:`Track` of a segments mapping, with its cones (see the module docstring)."""
    if not isinstance(data, dict):
        raise InputError(file, None, "expected a mapping with segments")
    closed = bool(data.get("closed", False))
    width = _num(data.get("width_m", 3.0), file, "width_m")
    start = data.get("start", [0.0, 0.0, 0.0])
    if not isinstance(start, list) or len(start) != 3:
        raise InputError(file, "start", f"expected [x_m, y_m, heading_deg], got {start!r}")
    x0, y0, h0 = (_num(c, file, "start", positive=False) for c in start)
    arcs = arcs_of(data, file)
    end, turn = chain_end(arcs)
    if closed:
        turns = turn / (2 * math.pi)
        if abs(turns - round(turns)) > 1e-6 or round(turns) == 0 or np.hypot(*end) > CLOSE_TOLERANCE_M:
            raise InputError(
                file,
                "segments",
                f"expected a closed track to end where it starts, got an end "
                f"{np.hypot(*end):.3f} m away turned {math.degrees(turn):.2f} deg",
            )
    pts, _ = integrate_arcs(np.array(arcs), closed=False, spacing_m=0.5)
    if closed:
        pts = pts[:-1]
    c, s_ = math.cos(math.radians(h0)), math.sin(math.radians(h0))
    pts = pts @ np.array([[c, s_], [-s_, c]]) + np.array([x0, y0])
    w = 0.5 * width
    track = Track(name=str(data.get("name", "")), centre=pts, width_left=w, width_right=w, closed=closed, source=file)
    if not closed:
        track.start_s = _num(data.get("start_s_m", 0.0), file, "start_s_m", positive=False)
        if "finish_s_m" in data:
            track.finish_s = _num(data["finish_s_m"], file, "finish_s_m")
            if not track.start_s < track.finish_s <= track.length + 1e-6:
                raise InputError(
                    file,
                    "finish_s_m",
                    f"expected a finish between the start line "
                    f"({track.start_s:g} m) and the end ({track.length:.1f} m), got {track.finish_s:g}",
                )
    _check_clearance(track, file)
    _place_cones(track)
    return track


def _check_clearance(track: Track, file: str) -> None:
    """No two parts of the lane closer than its width plus 2 m (a layout that crosses or touches itself)."""
    c = track.centre[::4]
    s = track.s[::4]
    d = np.hypot(c[:, None, 0] - c[None, :, 0], c[:, None, 1] - c[None, :, 1])
    ds = np.abs(s[:, None] - s[None, :])
    if track.closed:
        ds = np.minimum(ds, track.length - ds)
    w = float(np.max(track.width_left + track.width_right))
    near = (d < w + 2.0) & (ds > 4.0 * (w + 2.0))
    if near.any():
        i, j = np.argwhere(near)[0]
        raise InputError(
            file,
            "segments",
            f"expected the lane not to touch itself, got {d[i, j]:.1f} m between "
            f"the centre line at {s[i]:.0f} m and at {s[j]:.0f} m",
        )


def _place_cones(track: Track) -> None:
    left, right = track.edges()
    t = track.tangents()
    n = np.column_stack([-t[:, 1], t[:, 0]])
    # The cones' centres just outside the lane's edges.
    out_l = left + n * CONE_RADIUS_M
    out_r = right - n * CONE_RADIUS_M
    s = track.s
    heading = np.unwrap(np.arctan2(t[:, 1], t[:, 0]))
    kappa = np.gradient(heading, s)
    for attr, edge in (("cones_left", out_l), ("cones_right", out_r)):
        es = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(edge, axis=0).T))])
        picks, _last = [0], 0.0
        for i in range(1, len(edge)):
            gap = TURN_CONE_SPACING_M if abs(kappa[i]) > TURN_CURVATURE else STRAIGHT_CONE_SPACING_M
            if es[i] - es[picks[-1]] >= gap:
                picks.append(i)
        if track.closed and es[-1] - es[picks[-1]] < 0.5 * STRAIGHT_CONE_SPACING_M:
            picks.pop()
        setattr(track, attr, edge[picks])
    track.labels_left = [f"left cone {i + 1}" for i in range(len(track.cones_left))]
    track.labels_right = [f"right cone {i + 1}" for i in range(len(track.cones_right))]
    timing = []
    for sl in {track.start_s, track.finish}:
        i = int(np.argmin(np.abs(s - sl)))
        timing += [left[i] + n[i] * 0.5, right[i] - n[i] * 0.5]
    track.cones_timing = np.array(timing)
