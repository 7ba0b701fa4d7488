"""The QSS lap as an event: ``fst-drake lapsim``'s lap time, run (and swept) like any scenario.

``event: lapsim`` (``scenarios/lapsim.yaml``) plans the racing line and runs the
quasi-steady-state point-mass lap of :mod:`fst_drake.lapsim.lap` on the car's own
g-g-v envelope, the same computation as ``fst-drake lapsim TRACK``, but through the
runner: so ``fst-drake run`` writes it as a run folder and ``fst-drake sweep`` varies
it with every key ``--set`` takes (``vehicle.PART.KEY``, ``road.friction_scale``,
``lapsim.track``, ...), about 0.4 s a point on a 1 km lap. It has no multibody car
(``multibody = False``): no diagram is built, the channels are the QSS profile
(``time_s``, ``distance_m`` along the centre line, ``line_s_m`` along the racing
line, ``speed_mps``, ``ax_mps2``, ``ay_mps2``, ``corner_limit_mps``) and
``states.npz`` holds no plant state (there is nothing to replay or to take loads
from). Results: ``lap_time_s``, ``standing_start``, ``track_length_m``,
``racing_line_length_m``, ``max_speed_kmh``, ``mean_speed_kmh``, ``max_lateral_g``.
"""

import dataclasses as dc

import numpy as np

from fst_drake.constants import G
from fst_drake.errors import InputError
from fst_drake.events import lap
from fst_drake.events.base import Event
from fst_drake.vehicle.yaml_io import nonnegative, optional

STARTS = ("auto", "standing", "flying")


@dc.dataclass
class LapsimDef:
    # Track file (any format fst_drake.tracks reads); empty: the shipped models/tracks/autocross.yaml.
    # Relative paths: against the scenario file's folder, then the working folder, then the repository.
    track: str = optional("")
    # auto: a standing start on an open track, a flying lap on a closed one (as fst-drake lapsim).
    start: str = optional("auto")
    # A standing start: the CG this far behind the start line (fst_drake.lapsim.lap.STAGING_M).
    staging_m: float = nonnegative(3.0, unit="m", optional=True)


def check_settings(st: LapsimDef, file: str) -> None:
    st.track = lap.resolve_track(st.track, "autocross.yaml", file)
    lap.track_of(st)  # a bad track file stops the run before it starts
    if st.start not in STARTS:
        raise InputError(file, "lapsim.start", f"expected one of {', '.join(STARTS)}, got {st.start!r}")


_LAST: dict = {}  # the last plan, by its inputs: results and plots ask again for the lap just computed


def plan(scenario, vehicle):
    """The QSS lap plan (:class:`fst_drake.lapsim.lap.LapPlan`) of the scenario's track and car."""
    from fst_drake.lapsim.lap import plan_lap

    st = scenario.lapsim
    standing = {"auto": None, "standing": True, "flying": False}[st.start]
    key = (
        st.track,
        standing,
        st.staging_m,
        scenario.road.friction_scale,
        lap.car_key(vehicle),
    )
    if key not in _LAST:
        _LAST.clear()  # one plan kept: a sweep's worker runs many cars
        _LAST[key] = plan_lap(
            lap.track_of(st), vehicle, scenario.road.friction_scale, standing_start=standing, staging_m=st.staging_m
        )
    return _LAST[key]


def channels(p) -> dict[str, np.ndarray]:
    """The QSS profile of plan ``p`` as channels, ``time_s`` first."""
    from fst_drake.lapsim.lap import centre_distance

    prof = p.profile
    return {
        "time_s": np.asarray(prof.t, float),
        "distance_m": centre_distance(p, prof.s),
        "line_s_m": np.asarray(prof.s, float),
        "speed_mps": np.asarray(prof.v, float),
        "ax_mps2": np.asarray(prof.ax, float),
        "ay_mps2": np.asarray(prof.ay, float),
        "corner_limit_mps": np.asarray(prof.v_corner, float),
    }


def qss_results(p) -> dict:
    """The lap's figures (``fst-drake lapsim``'s summary and this event's results alike)."""
    prof = p.profile
    driven = p.finish_line_s - p.start_line_s if not p.track.closed else p.line.length
    return {
        "lap_time_s": p.lap_time_s,
        "standing_start": p.standing_start,
        "track_length_m": p.track.length,
        "racing_line_length_m": p.line.length,
        "max_speed_kmh": float(np.max(prof.v) * 3.6),
        "mean_speed_kmh": float(driven / p.lap_time_s * 3.6),
        "max_lateral_g": float(np.max(np.abs(prof.ay)) / G),
    }


def qss_plots(p, folder, other=None, results: dict | None = None) -> None:
    """The track coloured by speed, speed against distance (``other``: a multibody run folder of the
    same track beside it), and the g-g diagram on the envelope, into ``folder``."""
    from fst_drake.lapsim import plots
    from fst_drake.lapsim.lap import centre_distance

    prof = p.profile
    d = centre_distance(p, prof.s)
    results = results or {}
    folder.mkdir(exist_ok=True)
    title = f"{p.track.name}: QSS lap {p.lap_time_s:.2f} s"
    xy = p.line.points
    v_pts = np.interp(p.line.s, prof.s, prof.v) if p.line.closed else np.interp(p.line.s, prof.s, prof.v, left=np.nan)
    plots.track_map(folder / "track_speed.png", p.track, xy, xy, np.nan_to_num(v_pts), title)
    curves = [("QSS point mass", d, prof.v)]
    if other is not None and results.get("compare_lap_s"):
        title += f", multibody {results['compare_lap_s']:.2f} s ({results['compare_ratio']:.3f} x)"
    if other is not None:
        ch = other.channels
        curves.append((f"multibody ({other.name})", ch["track_distance_m"], ch["speed_mps"]))
    plots.speed_distance(folder / "speed_distance.png", curves, title, limit=(d, prof.v_corner))
    plots.gg_envelope(folder / "gg_envelope.png", p.envelope, [("QSS lap", prof.ay, prof.ax)], title)


class Lapsim(Event):
    """The QSS lap (this module's functions, bound to the event contract)."""

    name = "lapsim"
    title = "QSS lap"
    settings = LapsimDef
    multibody = False
    check_settings = staticmethod(check_settings)

    def compute(self, scenario, vehicle) -> dict[str, np.ndarray]:
        return channels(plan(scenario, vehicle))

    def results(self, run) -> dict:
        return qss_results(plan(run.scenario, run.vehicle))

    def plots(self, run, folder) -> None:
        qss_plots(plan(run.scenario, run.vehicle), folder)

    def layout(self, settings):
        return lap.lap_layout(self.name, lap.track_of(settings), None)


EVENT = Lapsim()
