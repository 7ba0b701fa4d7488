"""Link load envelopes over a set of runs, and the few instants that govern them.

Every run records the axial force of all 24 links at its sample rate. For each
link the envelope is its largest tension and its largest compression over all
the runs, each with the instant (run, time) it happened.

The governing cases are a small set of instants that together cover every
extreme: an instant *covers* a link's extreme when that link's force then is
at least ``cover`` (default 95 %) of the extreme, with the same sign. A greedy
set cover (take the instant covering the most uncovered extremes, repeat) finds
a near-smallest set; ``cover = 1`` asks for the exact extremes (then it picks
each extreme's own instant, merged where several links peak together).
Extremes smaller than ``min_force_N`` (a link that is never really in
compression, say) are not worth a case and are left out.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.loads.reports.case_tables import CaseLoads, CornerCase, ExtraForce
from fst_drake.loads.mechanics.pose import PoseReader
from fst_drake.events.run_folder import RunFolder
from fst_drake.plant.geometry import link_columns
from fst_drake.plant.layout import CORNERS

LINK_COLUMNS = [name for c in CORNERS for name in link_columns(c)]
STATE_COLUMNS = ("speed_mps", "ax_mps2", "ay_mps2")
TIRE_COLUMNS = [f"{c}_{f}_N" for c in CORNERS for f in ("Fx", "Fy", "Fz")]


@dc.dataclass(frozen=True)
class Extreme:
    link: str  # channel, e.g. fl_lower_front_N
    kind: str  # "tension" or "compression"
    force_N: float
    run: int  # index into the runs
    sample: int


@dc.dataclass(frozen=True)
class GoverningCase:
    name: str
    run: int
    sample: int
    covers: tuple[Extreme, ...]


def _forces(run: RunFolder) -> np.ndarray:
    """(n, 24) link forces of a run, NaN rows dropped to zero weight later."""
    missing = [c for c in LINK_COLUMNS if not run.has(c)]
    if missing:
        from fst_drake.errors import InputError

        raise InputError(run.path / "timeseries.csv", None, f"no link force channels ({missing[0]} ...)")
    return np.column_stack([run.channels[c] for c in LINK_COLUMNS])


def link_extremes(runs: list[RunFolder]) -> dict[str, dict[str, Extreme | None]]:
    """``{channel: {"tension": Extreme|None, "compression": Extreme|None}}`` over all runs."""
    out: dict[str, dict[str, Extreme | None]] = {c: {"tension": None, "compression": None} for c in LINK_COLUMNS}
    for r, run in enumerate(runs):
        F = _forces(run)
        for j, ch in enumerate(LINK_COLUMNS):
            col = F[:, j]
            if not np.any(np.isfinite(col)):
                continue
            k_max = int(np.nanargmax(col))
            k_min = int(np.nanargmin(col))
            t, cpr = out[ch]["tension"], out[ch]["compression"]
            if col[k_max] > 0.0 and (t is None or col[k_max] > t.force_N):
                out[ch]["tension"] = Extreme(ch, "tension", float(col[k_max]), r, k_max)
            if col[k_min] < 0.0 and (cpr is None or col[k_min] < cpr.force_N):
                out[ch]["compression"] = Extreme(ch, "compression", float(col[k_min]), r, k_min)
    return out


def governing_cases(runs: list[RunFolder], extremes: dict[str, dict[str, Extreme | None]], cover: float = 0.95,
                    min_force_N: float = 100.0) -> list[GoverningCase]:
    """The greedy set cover of the extremes by instants (see the module)."""
    targets = [e for d in extremes.values() for e in d.values() if e is not None and abs(e.force_N) >= min_force_N]
    forces = [_forces(run) for run in runs]
    col = {ch: j for j, ch in enumerate(LINK_COLUMNS)}
    # util[r]: (n_samples, n_targets) force over extreme (same sign: positive).
    utils, covered = [], []
    for F in forces:
        u = np.zeros((len(F), len(targets)))
        for i, e in enumerate(targets):
            u[:, i] = np.nan_to_num(F[:, col[e.link]] / e.force_N, nan=0.0)
        utils.append(np.clip(u, 0.0, 1.0))
        covered.append(u >= cover)
    remaining = np.ones(len(targets), dtype=bool)
    cases: list[GoverningCase] = []
    while remaining.any():
        best = None
        for r, (m, u) in enumerate(zip(covered, utils)):
            if len(m) == 0:
                continue
            # The count decides; ties go to the instant nearest the remaining extremes
            # (the summed utilisation, scaled below one so it never outweighs a count).
            score = (m & remaining).sum(axis=1) + (u * remaining).sum(axis=1) / (len(targets) + 1.0)
            k = int(np.argmax(score))
            if best is None or score[k] > best[0]:
                best = (float(score[k]), r, k)
        if best is None or best[0] < 1.0:
            break  # cannot happen: every extreme covers itself
        _, r, k = best
        hit = covered[r][k] & remaining
        remaining &= ~hit
        cases.append(GoverningCase(name=f"G{len(cases) + 1:02d}", run=r, sample=k,
                                   covers=tuple(e for e, h in zip(targets, hit) if h)))
    return cases


def instant_case(run: RunFolder, reader: PoseReader, k: int, name: str) -> CaseLoads:
    """A run's sample as a load case: link forces and every hardpoint at the pose, chassis axes."""
    row = run.row(k)
    poses = reader.corners(run.states[k], row)
    corners = {}
    for c in CORNERS:
        p = poses[c]
        T = np.array([row[ch] for ch in link_columns(c)])
        extras = []
        # Coilover: compression pushes its ends apart.
        n = p.coilover_rocker - p.coilover_chassis
        n = n / np.linalg.norm(n)
        extras.append(ExtraForce("coilover", "rocker_end", "rocker", p.coilover_rocker, p.coilover_force_N * n))
        extras.append(ExtraForce("coilover", "chassis_end", "chassis", p.coilover_chassis, -p.coilover_force_N * n))
        # Drop link (rocker end D to bar end A), tension pulls its ends together.
        d = p.droplink_bar - p.droplink_rocker
        d = d / np.linalg.norm(d)
        extras.append(ExtraForce("arb_droplink", "rocker_end", "rocker", p.droplink_rocker, p.droplink_force_N * d))
        extras.append(ExtraForce("arb_droplink", "bar_end", "bar", p.droplink_bar, -p.droplink_force_N * d))
        # The rocker pivot carries what is left of the rocker's loads (its inertia neglected):
        # the pushrod's pull on it, the coilover and the drop link.
        i_push = p.lines.index("pushrod")
        u_p = p.lines.directions[i_push]
        on_rocker = [(p.lines.inboard[i_push], T[i_push] * u_p), (p.coilover_rocker, p.coilover_force_N * n),
                     (p.droplink_rocker, p.droplink_force_N * d)]
        F_r = sum(f for _, f in on_rocker)
        M_r = sum(np.cross(q - p.rocker_pivot, f) for q, f in on_rocker)
        # On the chassis at the pivot: the rocker's loads pass through; the moment about the
        # rocker axis is what the rocker's inertia and joint damping took (should be small).
        extras.append(ExtraForce("rocker", "pivot", "chassis", p.rocker_pivot, F_r, M_r))
        corners[c] = CornerCase(corner=c, lines=p.lines, tensions=T, tire_point=p.contact_point,
                                tire_force=p.tire_force, tire_moment=p.tire_moment, R_wheel=p.R_wheel,
                                extras=tuple(extras))
    return CaseLoads(name=name, corners=corners)
