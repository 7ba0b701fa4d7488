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

A long run is read a chunk of samples at a time, never whole: the extremes are
running maxima, and each round of the greedy cover scans the runs' link forces
chunk by chunk for its best instant (the first of the largest score, as over the
whole arrays at once: the same cases). :func:`spool` keeps those forces, 24
numbers a sample, in a scratch file for the rounds to read again.
"""

from __future__ import annotations

import dataclasses as dc
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from fst_drake.events.run_folder import RunFolder
from fst_drake.loads.reports.case_tables import CaseLoads, CornerCase, ExtraForce
from fst_drake.mechanics.pose import PoseReader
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


# Samples of link forces per chunk read from the scratch file (24 numbers each: about 1 MB).
CHUNK_ROWS = 5000


class RunForces:
    """A run's link forces, (n, 24) in LINK_COLUMNS order, a chunk of samples at a time: read from its
    ``timeseries.csv`` each time asked, or once and kept in a scratch file (:func:`spool`)."""

    def __init__(self, run: RunFolder, rows: int = CHUNK_ROWS):
        self.run = run
        self.rows = rows
        self.file: Path | None = None

    def chunks(self) -> Iterator[np.ndarray]:
        if self.file is not None:
            with self.file.open("rb") as f:
                while len(F := np.fromfile(f, "<f8", self.rows * len(LINK_COLUMNS))):
                    yield F.reshape(-1, len(LINK_COLUMNS))
            return
        missing = [c for c in LINK_COLUMNS if not self.run.has(c)]
        if missing:
            from fst_drake.errors import InputError

            raise InputError(self.run.path / "timeseries.csv", None, f"no link force channels ({missing[0]} ...)")
        for ch in self.run.iter_columns(LINK_COLUMNS):  # the text a few hundred rows at a time: parsing it costs
            yield np.column_stack([ch[c] for c in LINK_COLUMNS])


def spool(runs: list[RunFolder], folder: Path, rows: int = CHUNK_ROWS) -> list[RunForces]:
    """Each run's link forces read once from its ``timeseries.csv`` into ``folder`` (raw float64), to be
    scanned again by every round of the cover without parsing the text again."""
    out = []
    for r, run in enumerate(runs):
        src = RunForces(run, rows)
        path = Path(folder) / f"link_forces_{r}.f64"
        with path.open("wb") as f:
            for F in src.chunks():
                np.ascontiguousarray(F, "<f8").tofile(f)
        src.file = path
        out.append(src)
    return out


def _sources(runs, forces: list[RunForces] | None) -> list[RunForces]:
    return forces if forces is not None else [RunForces(run) for run in runs]


def run_peaks(src: RunForces) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """One run's every link's first largest and first smallest force and their samples, in one pass over
    its chunks: ``(hi, k_hi, lo, k_lo, finite)`` in LINK_COLUMNS order (NaN and -1 for a link always NaN;
    ``finite``: the link has a finite force somewhere)."""
    nl = len(LINK_COLUMNS)
    hi, lo = np.full(nl, np.nan), np.full(nl, np.nan)
    k_hi, k_lo = np.full(nl, -1), np.full(nl, -1)
    finite = np.zeros(nl, bool)
    base = 0
    for F in src.chunks():
        finite |= np.isfinite(F).any(axis=0)
        for j in range(nl):
            col = F[:, j]
            if np.isnan(col).all():
                continue
            k_max, k_min = int(np.nanargmax(col)), int(np.nanargmin(col))
            if k_hi[j] < 0 or col[k_max] > hi[j]:
                hi[j], k_hi[j] = col[k_max], base + k_max
            if k_lo[j] < 0 or col[k_min] < lo[j]:
                lo[j], k_lo[j] = col[k_min], base + k_min
        base += len(F)
    return hi, k_hi, lo, k_lo, finite


def link_extremes(
    runs: list[RunFolder], forces: list[RunForces] | None = None, peaks: list[tuple] | None = None
) -> dict[str, dict[str, Extreme | None]]:
    """``{channel: {"tension": Extreme|None, "compression": Extreme|None}}`` over all runs (``peaks``: the
    runs' :func:`run_peaks`, when taken already)."""
    out: dict[str, dict[str, Extreme | None]] = {c: {"tension": None, "compression": None} for c in LINK_COLUMNS}
    if peaks is None:
        peaks = [run_peaks(src) for src in _sources(runs, forces)]
    for r, (hi, k_hi, lo, k_lo, finite) in enumerate(peaks):
        for j, ch in enumerate(LINK_COLUMNS):
            if not finite[j]:
                continue
            f_max, k_max, f_min, k_min = float(hi[j]), int(k_hi[j]), float(lo[j]), int(k_lo[j])
            t, cpr = out[ch]["tension"], out[ch]["compression"]
            if f_max > 0.0 and (t is None or f_max > t.force_N):
                out[ch]["tension"] = Extreme(ch, "tension", f_max, r, k_max)
            if f_min < 0.0 and (cpr is None or f_min < cpr.force_N):
                out[ch]["compression"] = Extreme(ch, "compression", f_min, r, k_min)
    return out


def governing_cases(
    runs: list[RunFolder],
    extremes: dict[str, dict[str, Extreme | None]],
    cover: float = 0.95,
    min_force_N: float = 100.0,
    forces: list[RunForces] | None = None,
) -> list[GoverningCase]:
    """The greedy set cover of the extremes by instants (see the module)."""
    targets = [e for d in extremes.values() for e in d.values() if e is not None and abs(e.force_N) >= min_force_N]
    sources = _sources(runs, forces)
    col = {ch: j for j, ch in enumerate(LINK_COLUMNS)}
    remaining = np.ones(len(targets), dtype=bool)
    cases: list[GoverningCase] = []
    while remaining.any():
        best = None
        for r, src in enumerate(sources):
            base = 0
            for F in src.chunks():
                # u: (samples, targets) force over extreme (same sign: positive); covered from it unclipped.
                u = np.zeros((len(F), len(targets)))
                for i, e in enumerate(targets):
                    u[:, i] = np.nan_to_num(F[:, col[e.link]] / e.force_N, nan=0.0)
                m = u >= cover
                u = np.clip(u, 0.0, 1.0)
                # The count decides; ties go to the instant nearest the remaining extremes
                # (the summed utilisation, scaled below one so it never outweighs a count).
                score = (m & remaining).sum(axis=1) + (u * remaining).sum(axis=1) / (len(targets) + 1.0)
                k = int(np.argmax(score))
                if best is None or score[k] > best[0]:  # the first of the largest, over runs and chunks
                    best = (float(score[k]), r, base + k, m[k].copy())
                base += len(F)
        if best is None or best[0] < 1.0:
            break  # cannot happen: every extreme covers itself
        _, r, k, m_k = best
        hit = m_k & remaining
        remaining &= ~hit
        cases.append(
            GoverningCase(
                name=f"G{len(cases) + 1:02d}", run=r, sample=k, covers=tuple(e for e, h in zip(targets, hit) if h)
            )
        )
    return cases


def instant_case(
    run: RunFolder, reader: PoseReader, k: int, name: str, row: dict | None = None, state: np.ndarray | None = None
) -> CaseLoads:
    """A run's sample as a load case: link forces and every hardpoint at the pose, chassis axes.
    ``row`` and ``state``: the sample's channels and plant state, when read already (a long run's are
    read for the few samples asked, not all)."""
    row = run.row(k) if row is None else row
    poses = reader.corners(run.states[k] if state is None else state, row)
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
        on_rocker = [
            (p.lines.inboard[i_push], T[i_push] * u_p),
            (p.coilover_rocker, p.coilover_force_N * n),
            (p.droplink_rocker, p.droplink_force_N * d),
        ]
        F_r = sum(f for _, f in on_rocker)
        M_r = sum(np.cross(q - p.rocker_pivot, f) for q, f in on_rocker)
        # On the chassis at the pivot: the rocker's loads pass through; the moment about the
        # rocker axis is what the rocker's inertia and joint damping took (should be small).
        extras.append(ExtraForce("rocker", "pivot", "chassis", p.rocker_pivot, F_r, M_r))
        corners[c] = CornerCase(
            corner=c,
            lines=p.lines,
            tensions=T,
            tire_point=p.contact_point,
            tire_force=p.tire_force,
            tire_moment=p.tire_moment,
            R_wheel=p.R_wheel,
            extras=tuple(extras),
        )
    return CaseLoads(name=name, corners=corners)
