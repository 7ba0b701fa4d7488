"""A lap planned for a car on a track: the racing line, the car's envelope, the QSS speed profile, the timing.

The lap-time simulator (``fst-drake lapsim``) reports it; the autocross and
endurance events drive it (their speed target is this profile, scaled).
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.lapsim.envelope import Envelope, lap_envelope
from fst_drake.lapsim.qss import Profile, solve
from fst_drake.tracks.racing_line import RacingLine, minimum_curvature
from fst_drake.tracks.track import Track

# Clearance between the car's widest point and a cone's face on the racing line, m.
EDGE_CLEARANCE_M = 0.5
# A standing start: the CG stands this far behind the start line (FS autocross stages the car just
# behind the timing line; an engineering choice, a scenario setting in the events).
STAGING_M = 3.0


@dc.dataclass
class LapPlan:
    track: Track
    line: RacingLine
    envelope: Envelope
    profile: Profile
    standing_start: bool
    start_line_s: float  # on the racing line, m
    finish_line_s: float
    stage_s: float  # where a standing start stands, on the racing line, m
    lap_time_s: float  # start line to finish line (closed: once round, flying)

    def line_s_of_centre(self, centre_s):
        """Arc length on the racing line at the centre line's arc length."""
        return np.interp(centre_s, np.maximum.accumulate(self.line.centre_s), self.line.s)


def car_width(vehicle) -> float:
    """The car's overall width at the tires, m: the wider track plus a tire's width (from its .tir file)."""
    from fst_drake.tires.magic_formula import TireModel

    w = 0.0
    for axle, a in (("front", vehicle.front), ("rear", vehicle.rear)):
        t = TireModel(vehicle.tire_path(axle))
        width = float(getattr(t.c, "WIDTH", 0.2) or 0.2)
        w = max(w, 2.0 * abs(float(a.hardpoints.wheel_center[1])) + width)
    return w


def plan_lap(
    track: Track,
    vehicle,
    friction_scale: float = 1.0,
    standing_start: bool | None = None,
    margin_m: float | None = None,
    staging_m: float = STAGING_M,
    envelope: Envelope | None = None,
) -> LapPlan:
    """The racing line (minimum curvature, half the car's width plus EDGE_CLEARANCE_M inside each edge),
    the car's envelope (:func:`~fst_drake.lapsim.envelope.lap_envelope`: its measured lateral limit
    where it has one) and the QSS lap. ``standing_start`` defaults to an open track's."""
    if standing_start is None:
        standing_start = not track.closed
    if margin_m is None:
        margin_m = 0.5 * car_width(vehicle) + EDGE_CLEARANCE_M
    line = minimum_curvature(track, margin_m)
    env = envelope if envelope is not None else lap_envelope(vehicle, friction_scale)
    return plan_on_line(track, line, env, standing_start, staging_m)


def plan_on_line(
    track: Track, line: RacingLine, env: Envelope, standing_start: bool, staging_m: float = STAGING_M
) -> LapPlan:
    """The QSS lap on a given line and envelope."""
    cs = np.maximum.accumulate(line.centre_s)
    start = float(np.interp(track.start_s, cs, line.s))
    finish = float(np.interp(track.finish, cs, line.s)) if not track.closed else start
    if track.closed and not standing_start:
        prof = solve(line.s, line.curvature, env, True, lap_length=line.length)
        lap = prof.lap_time
        stage = start
    else:
        stage = max(start - staging_m, 0.0) if standing_start else 0.0
        keep = line.s >= stage - 1e-9
        s = line.s[keep]
        prof = solve(s, line.curvature[keep], env, False, v_start=0.0 if standing_start else None)
        if track.closed:
            finish = start + line.length  # once round, from the start line back to it
            prof = solve(
                np.concatenate([s, line.s + line.length]),
                np.concatenate([line.curvature[keep], line.curvature]),
                env,
                False,
                v_start=0.0 if standing_start else None,
            )
        lap = prof.time_between(start, finish)
    return LapPlan(
        track=track,
        line=line,
        envelope=env,
        profile=prof,
        standing_start=standing_start,
        start_line_s=start,
        finish_line_s=finish,
        stage_s=stage,
        lap_time_s=float(lap),
    )


def centre_distance(plan: LapPlan, line_s: np.ndarray) -> np.ndarray:
    """Distance along the centre line at arc lengths of the racing line (past one lap: laps added)."""
    L = plan.line.length
    lap = np.floor(line_s / L) if plan.line.closed else np.zeros_like(line_s)
    cs = np.interp(line_s - lap * L, plan.line.s, np.maximum.accumulate(plan.line.centre_s))
    return cs + lap * plan.track.length
