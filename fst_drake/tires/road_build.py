"""The road a scenario describes (its ``road:`` section), built for the tires, and its record in the run folder.

``build_road`` turns the scenario's road (a flat plane, a generated ISO 8608
profile or an OpenCRG file, plus obstacles and friction zones) into a
:class:`~fst_drake.tires.road.Road`. Every non-flat road is a
:class:`~fst_drake.tires.road.GridRoad` sampled every ``DX_M`` along x: the
surface as described (written to ``road_profile.csv``) and its enveloped,
effective version (what the tires feel; :mod:`fst_drake.tires.enveloping`).

Two-track roads (generated ones, and flat roads with obstacles) hold the left
track's profile for y >= ``TRACK_GAP_M`` and the right track's for
y <= -``TRACK_GAP_M``, so front and rear wheels of any track width run on the
same profile; between the two it is linear.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from fst_drake.errors import InputError
from fst_drake.tires.enveloping import effective_profile
from fst_drake.tires.iso8608 import two_track_profile
from fst_drake.tires.obstacles import Obstacle, obstacle_height
from fst_drake.tires.road import FlatRoad, FrictionZone, GridRoad, Road

__all__ = ["build_road", "tire_envelope_lengths", "write_road_profile", "DX_M", "PROFILE_FILE"]

DX_M = 0.01  # grid step along x: fine enough for a kerb's edge and for ISO 8608's 0.1 m waves
TRACK_GAP_M = 0.2  # half-width of the strip between the left and right tracks
LEAD_IN_M = 5.0  # a generated profile fades in over its first metres (the car starts settled on level ground)
MARGIN_M = 10.0  # level road kept before and after obstacles on a flat road
PROFILE_FILE = "road_profile.csv"


def tire_envelope_lengths(vehicle) -> tuple[float, float]:
    """Free radius and contact half-length of the car's tires (the larger of the axles), m.

    The half-length is that of a circle of the free radius pressed by the
    static deflection at the nominal load: a = sqrt(2 R d), d = FNOMIN / kz
    (both from the .tir file).
    """
    from fst_drake.tires.magic_formula import TireModel

    radius = half = 0.0
    for axle in ("front", "rear"):
        t = TireModel.from_file(vehicle.tire_path(axle), "left")
        r0 = float(t.c.R0)
        d = float(t.c.FNOMIN) / float(t.c.VERTICAL_STIFFNESS)
        radius = max(radius, r0)
        half = max(half, math.sqrt(2.0 * r0 * d))
    return radius, half


def build_road(
    road: Any, track_m: float = 1.2, tire_radius_m: float = 0.26, half_contact_m: float = 0.07, file: str = "scenario"
) -> Road:
    """The scenario's road (a :class:`~fst_drake.events.scenario.RoadDef`) as a :class:`Road`.

    ``track_m`` (the wheel tracks' distance, for the left/right coherence),
    ``tire_radius_m`` and ``half_contact_m`` (for the enveloping) come from
    the car; ``file`` names the scenario in error messages.
    """
    zones = [FrictionZone(z.x_m[0], z.x_m[1], z.side, z.scale) for z in road.friction_zones]
    obstacles = [Obstacle(o.type, o.x_m, o.height_m, o.length_m, o.side) for o in road.obstacles]
    s = road.surface
    if s.type == "flat" and not obstacles:
        return FlatRoad(zones=zones)
    if s.type == "crg":
        return _crg_road(s.file, obstacles, zones, tire_radius_m, half_contact_m, file)
    if s.type == "iso8608":
        x, zl, zr = two_track_profile(s.road_class, s.length_m, DX_M, s.seed, s.left_right, track_m)
        ramp = np.clip(x / LEAD_IN_M, 0.0, 1.0)
        ramp = 0.5 - 0.5 * np.cos(np.pi * ramp)
        zl, zr = zl * ramp, zr * ramp
    else:  # flat with obstacles: a level grid around them
        x0 = min(o.x_m for o in obstacles) - MARGIN_M
        x1 = max(o.x_end_m for o in obstacles) + MARGIN_M
        x = x0 + DX_M * np.arange(int(round((x1 - x0) / DX_M)) + 1)
        zl, zr = np.zeros_like(x), np.zeros_like(x)
    for o in obstacles:
        h = obstacle_height(o, x)
        if o.applies_to("left"):
            zl = zl + h
        if o.applies_to("right"):
            zr = zr + h
    raw = [zr, zl]  # columns in ascending y: right track, left track
    eff = [effective_profile(c, DX_M, tire_radius_m, half_contact_m) for c in raw]
    return GridRoad(float(x[0]), DX_M, [-TRACK_GAP_M, TRACK_GAP_M], eff, raw=raw, zones=zones)


def read_crg(path: str, file: str = "scenario"):
    """The OpenCRG file at ``path`` read by pyopencrg (which checks it); a bad file is an InputError."""
    try:
        import pyopencrg
    except ImportError:  # the package pins it; a bare checkout may lack it
        raise InputError(
            file,
            "road.surface.file",
            "expected the pyopencrg package to read .crg files (pip install pyopencrg==0.2.2)",
        ) from None
    import warnings

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # minor problems: the file is still usable
            return pyopencrg.read(path)
    except Exception as exc:  # the reader's own check error, a truncated or unreadable file
        lines = [l.strip() for l in str(exc).splitlines() if l.strip()]
        reasons = [l.lstrip("- ") for l in lines if l.startswith("-")]  # pyopencrg lists its findings so
        first = reasons[0] if reasons else (lines[0] if lines else type(exc).__name__)
        raise InputError(path, None, f"expected a valid OpenCRG file, got one that cannot be read ({first})") from None


def _crg_road(
    path: str, obstacles: list[Obstacle], zones: list[FrictionZone], radius: float, half: float, file: str
) -> GridRoad:
    """An OpenCRG file (read by pyopencrg) as a grid: u along +x from x = 0, v along y.

    The reference line is straightened (the car drives along it as along x):
    what a ride test over a measured road needs; a curved CRG's plan shape is
    not used.
    """
    crg = read_crg(path, file)
    u = np.asarray(crg.u, float)
    v = np.asarray(crg.v, float)
    uu = u[0] + DX_M * np.arange(int(math.floor((u[-1] - u[0]) / DX_M)) + 1)
    cols = []
    for vj in v:
        z = np.asarray(crg.uv_to_z(uu, np.full_like(uu, vj)), float)
        if not np.all(np.isfinite(z)):
            z = np.where(np.isfinite(z), z, np.nanmean(z) if np.any(np.isfinite(z)) else 0.0)
        cols.append(z)
    x = uu - u[0]
    for o in obstacles:
        if o.x_m < x[0] or o.x_end_m > x[-1]:
            raise InputError(
                file,
                "road.obstacles",
                f"expected obstacles on the CRG road (0 to {x[-1]:g} m), got one at {o.x_m:g} to {o.x_end_m:g} m",
            )
        h = obstacle_height(o, x)
        for j, vj in enumerate(v):
            if o.side == "both" or (o.side == "left" and vj > 0) or (o.side == "right" and vj < 0):
                cols[j] = cols[j] + h
    eff = [effective_profile(c, DX_M, radius, half) for c in cols]
    return GridRoad(0.0, DX_M, list(v), eff, raw=cols, zones=zones)


def write_road_profile(folder: Path, road: Road | None, track_m: float) -> Path | None:
    """``road_profile.csv`` (``x_m, z_left_m, z_right_m``: the surface as described, along the wheel
    tracks at y = +-track/2) for a grid road; nothing for a flat one."""
    if not isinstance(road, GridRoad):
        return None
    x = road.grid_x()
    zl = road.raw_track(0.5 * track_m)
    zr = road.raw_track(-0.5 * track_m)
    path = Path(folder) / PROFILE_FILE
    # The package's CSV format (9 significant digits), written row by row: numpy's text formatting
    # is several times slower for the 10^5 rows of a long road.
    with path.open("w", newline="") as f:
        f.write("x_m,z_left_m,z_right_m\n")
        f.write("\n".join(f"{a:.9g},{b:.9g},{c:.9g}" for a, b, c in zip(x, zl, zr)))
        f.write("\n")
    return path
