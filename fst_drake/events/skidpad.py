"""The FS skid pad: the figure of eight, driven at the highest speed the car holds.

Layout (FS rules): two pairs of concentric circles, inner 15.25 m and outer
21.25 m in diameter, centres 18.25 m apart; the lane's centre line has a radius
of 9.125 m. The centres are at (0, +-9.125) in world coordinates, so the lanes
cross at the origin, where the start/finish line runs along y.

Run: enter along +x, one lap of the right circle, a timed right lap, one lap of
the left circle, a timed left lap, exit. The driver follows the lane's centre
line with the path follower and finds the limit on the untimed laps: the
target speed rises while the CG stays within ``max_offset_target_m`` of the
centre line and falls when it does not; it is held on the timed laps.
"""

import dataclasses as dc
import math

import numpy as np

from fst_drake.constants import G
from fst_drake.driver.config import SpeedTargetDef
from fst_drake.driver.path import Path as DriverPath
from fst_drake.driver.system import I_CROSS_TRACK, I_PATH_S, N_BASE_STATE, DriverSystem
from fst_drake.errors import InputError
from fst_drake.events import plots as event_plots
from fst_drake.events.base import BIG_CONE, CONE_BLUE, CONE_ORANGE, CONE_YELLOW, Band, Cone, Event, GroundLayout
from fst_drake.events.common import ch_at, channel, closed_loop, driver_def, make_driver_system
from fst_drake.events.footprint import cones_hit, contact_patches, outline
from fst_drake.events.initial import start_settled
from fst_drake.events.timing import segment_crossings, skidpad_lateral_g
from fst_drake.vehicle.yaml_io import nonnegative, optional, positive


@dc.dataclass
class SkidpadDef:
    """The FS figure of eight (FS rules / FSAE D.6)."""

    inner_diameter_m: float = positive(15.25, unit="m", optional=True)
    outer_diameter_m: float = positive(21.25, unit="m", optional=True)
    # The lanes' centre lines touch at the crossing: the centres are the lane's
    # centre diameter apart, (inner + outer) / 2 (18.25 m by the rules).
    centre_distance_m: float = positive(18.25, unit="m", optional=True)
    entry_length_m: float = positive(12.0, unit="m", optional=True)
    exit_length_m: float = positive(10.0, unit="m", optional=True)
    # Rule-book lateral acceleration from a lap time: a_y [g] = k D / t^2.
    rule_D_m: float = positive(17.10, unit="m", optional=True)
    rule_k: float = positive(2.012, optional=True)
    # The driver finds the limit on the untimed laps: the target speed rises
    # while the car stays within this distance of the lane's centre line.
    initial_speed_mps: float = positive(9.0, unit="m/s", optional=True)
    max_offset_target_m: float = positive(0.5, unit="m", optional=True)
    speed_gain_mps_per_s: float = positive(0.25, unit="m/s^2", optional=True)
    limit_margin_mps: float = positive(0.3, unit="m/s", optional=True, doc="below the last speed that held the line")
    # The end of the timed right lap is driven this much slower, over this
    # fraction of the lap, to make the crossover to the left circle in the lane.
    crossover_slowdown: float = positive(0.08, optional=True)
    crossover_fraction: float = positive(0.2, optional=True)
    # The cones (FSAE D.6: 16 around each inner circle, 13 around each outer one), standing
    # cone_offset_m off the lane; their bases about 0.23 m across (the usual small traffic
    # cone, an estimate). Each cone down or out adds cone_penalty_s to the time (the FSAE
    # skid pad penalty, 0.125 s).
    inner_cones: int = optional(16)
    outer_cones: int = optional(13)
    cone_offset_m: float = nonnegative(0.25, unit="m", optional=True)
    cone_base_radius_m: float = positive(0.115, unit="m", optional=True)
    cone_penalty_s: float = nonnegative(0.125, unit="s", optional=True)


def check_settings(sp: SkidpadDef, file: str) -> None:
    """The figure of eight only closes when the centre lines touch at the crossing."""
    if sp.outer_diameter_m <= sp.inner_diameter_m:
        raise InputError(
            file,
            "skidpad.outer_diameter_m",
            f"expected more than inner_diameter_m ({sp.inner_diameter_m:g} m), got {sp.outer_diameter_m:g}",
        )
    want = 2.0 * centre_radius(sp)
    if abs(sp.centre_distance_m - want) > 1e-3:
        raise InputError(
            file,
            "skidpad.centre_distance_m",
            f"expected (inner + outer diameter) / 2 = {want:g} m, so the lanes touch at the crossing, "
            f"got {sp.centre_distance_m:g}",
        )


def centre_radius(sp) -> float:
    return 0.25 * (sp.inner_diameter_m + sp.outer_diameter_m)


def lane_half_width(sp) -> float:
    return 0.25 * (sp.outer_diameter_m - sp.inner_diameter_m)


def skidpad_path(sp) -> DriverPath:
    R = centre_radius(sp)
    return DriverPath.from_segments(
        (-sp.entry_length_m, 0.0),
        0.0,
        [
            ("line", sp.entry_length_m),
            ("arc", R, -4.0 * math.pi),  # right circle, two laps, clockwise
            ("arc", R, 4.0 * math.pi),  # left circle, two laps
            ("line", sp.exit_length_m + 30.0),
        ],
        spacing_m=0.25,
    )


# The skid pad driver's search state, after the base driver's state in the
# context (fst_drake.driver.system.N_BASE_STATE on): the speed target, the last
# speed that held the line, per circle whether the limit was found and whether
# the car has settled on the line, the time on the line, the phase last seen,
# the time of the last update, and the limit found on each circle (NaN: none).
_SEARCH = (
    "v_mps",
    "v_good_mps",
    "found_right",
    "found_left",
    "settled_right",
    "settled_left",
    "on_line_s",
    "phase_seen",
    "last_t_s",
    "limit_right_mps",
    "limit_left_mps",
)
_S = {name: i for i, name in enumerate(_SEARCH)}


class SkidpadDriver(DriverSystem):
    """The path-following driver with a speed target that finds the limit.

    On each circle's untimed lap the target speed ramps up while the car stays
    close to the centre line (|offset| < half of ``max_offset_target_m``),
    remembering the last speed at which it did. When the offset passes
    ``max_offset_target_m`` the limit is found: the target drops to
    ``limit_margin_mps`` under that last good speed and stays there for the
    timed lap. Each circle's search starts once the car is back on the line
    after the entry or the crossover; the left circle starts from the right
    circle's limit. The last part of the timed right lap is driven a little
    slower to set up the crossover. On any lap, running wide by three times the offset makes the
    driver lift until the car is back.

    The search is discrete state in the context (``_SEARCH``), updated with
    the driver at its rate from the previous update's path position and
    offset; the ``search`` output port shows it and ``path_progress_m`` is the
    arc length reached along the figure of eight.
    """

    def __init__(self, *args, skidpad=None, start_speed_mps=None, **kwargs):
        v0 = skidpad.initial_speed_mps if start_speed_mps is None else start_speed_mps
        search = np.zeros(len(_SEARCH))
        search[[_S["v_mps"], _S["v_good_mps"]]] = v0
        search[_S["phase_seen"]] = -1.0
        search[[_S["limit_right_mps"], _S["limit_left_mps"]]] = np.nan
        super().__init__(*args, extra_state=search, **kwargs)
        self._sp = skidpad
        self._lap = 2.0 * math.pi * centre_radius(skidpad)
        n0 = N_BASE_STATE
        self.DeclareVectorOutputPort(
            "search", len(_SEARCH), self._slice_calc(n0, n0 + len(_SEARCH)), prerequisites_of_calc={self.xd_ticket()}
        )
        self.DeclareVectorOutputPort(
            "path_progress_m", 1, self._slice_calc(I_PATH_S, I_PATH_S + 1), prerequisites_of_calc={self.xd_ticket()}
        )

    @staticmethod
    def search_names() -> list[str]:
        """Names of the ``search`` output's entries."""
        return list(_SEARCH)

    def _phase(self, s: float) -> tuple[int, float]:
        """(phase, fraction of the lap): -1 entry, 0 warm-up right, 1 timed right,
        2 warm-up left, 3 timed left, 4 exit."""
        if s < self._sp.entry_length_m:
            return -1, 0.0
        laps = (s - self._sp.entry_length_m) / self._lap
        return min(4, int(laps)), laps - int(laps)

    def _search(self, t: float, off: float, s_path: float, st: list[float]) -> float:
        """One step of the limit search: updates the search state ``st`` in place, returns the target speed."""
        sp = self._sp
        dt = max(0.0, t - st[_S["last_t_s"]])
        st[_S["last_t_s"]] = t
        phase, frac = self._phase(s_path)
        side = "right" if phase in (0, 1) else "left"
        if phase != st[_S["phase_seen"]]:
            st[_S["phase_seen"]] = phase
            st[_S["on_line_s"]] = 0.0
            if phase == 2:
                # The left circle starts a little under the right one's limit
                # (or where the right one's search ended).
                right = st[_S["limit_right_mps"]]
                start = right if math.isfinite(right) else st[_S["v_mps"]] + sp.limit_margin_mps
                st[_S["v_mps"]] = st[_S["v_good_mps"]] = start - sp.limit_margin_mps
        limit = sp.max_offset_target_m
        found, settled = _S[f"found_{side}"], _S[f"settled_{side}"]
        if phase in (0, 2) and not st[settled]:
            # Back on the line after the entry or the crossover: 1 s within half the offset.
            st[_S["on_line_s"]] = st[_S["on_line_s"]] + dt if off < 0.5 * limit else 0.0
            st[settled] = float(st[_S["on_line_s"]] > 1.0)
        if phase in (0, 2) and st[settled] and not st[found]:
            if off < 0.5 * limit:
                st[_S["v_good_mps"]] = st[_S["v_mps"]]
                st[_S["v_mps"]] += sp.speed_gain_mps_per_s * dt
            elif off > limit:
                # Past the limit: back to a little under the last speed that held the line.
                st[found] = 1.0
                st[_S["v_mps"]] = st[_S["v_good_mps"]] - sp.limit_margin_mps
                st[_S[f"limit_{side}_mps"]] = st[_S["v_good_mps"]]
        if phase >= 0 and off > 3.0 * limit:
            # Running wide on any lap: lift, as a driver would, until the car is back.
            st[_S["v_mps"]] -= 2.0 * sp.speed_gain_mps_per_s * dt
        elif phase in (1, 3) and off < 0.5 * limit:
            # Back on the line after a lift: return to the speed the search found.
            found_v = st[_S[f"limit_{side}_mps"]]
            found_v = found_v if math.isfinite(found_v) else st[_S["v_good_mps"]] + sp.limit_margin_mps
            hold = found_v - sp.limit_margin_mps
            if st[_S["v_mps"]] < hold:
                st[_S["v_mps"]] = min(hold, st[_S["v_mps"]] + sp.speed_gain_mps_per_s * dt)
        v = st[_S["v_mps"]]
        if (phase == 1 and frac > 1.0 - sp.crossover_fraction) or (phase == 2 and not st[_S["settled_left"]]):
            # Set up the crossover to the left circle: the yaw rate has to
            # reverse, which a car at its limit on the right circle cannot do
            # in the lane. Held until the car is settled on the left circle.
            return v * (1.0 - sp.crossover_slowdown)
        return v

    def compute(self, x, t, old, first=False, target_mps=None):
        # The search reads the previous update's offset and path position.
        st = old[N_BASE_STATE:].tolist()  # plain floats (numpy scalars cost more than the search)
        target = self._search(t, abs(float(old[I_CROSS_TRACK])), float(old[I_PATH_S]), st)
        new = super().compute(x, t, old, first, target_mps=target)
        new[N_BASE_STATE:] = st
        return new


def start_speed(scenario) -> float:
    """The entry speed: ``initial_speed_mps`` for the dry pad, scaled with the
    square root of the road's friction (a = v^2 / R at the limit), so the driver
    starts the search under a wet pad's limit too."""
    return scenario.skidpad.initial_speed_mps * math.sqrt(min(1.0, scenario.road.friction_scale))


def make_driver(scenario, vehicle, car):
    sp = scenario.skidpad
    d = driver_def(
        scenario, throttle=channel("closed_loop"), brake=channel("closed_loop"), steering=channel("closed_loop")
    )
    d = closed_loop(d, target=SpeedTargetDef(mode="constant", value_mps=start_speed(scenario)), path=True)
    if scenario.driver is None or scenario.driver.path_follow is None:
        # At the limit an understeering car sits well outside pure pursuit's
        # line: a wider, stronger cross-track integral pulls it back in.
        d.path_follow.ki_cross_track_rad_per_m_s = 0.08
        d.path_follow.cross_track_integral_band_m = 1.5
        # A longer preview starts the crossover's steering reversal earlier.
        d.path_follow.preview_time_s = 0.25
    return make_driver_system(
        vehicle,
        car.layout,
        d,
        path=skidpad_path(sp),
        cls=SkidpadDriver,
        skidpad=sp,
        start_speed_mps=start_speed(scenario),
    )


def initialize(scenario, cd, context) -> None:
    sp = scenario.skidpad
    # Vehicle origin (front axle) placed so the CG starts on the entry line.
    start_settled(scenario, cd, context, position_xy=(-sp.entry_length_m + 1.0, 0.0), speed=start_speed(scenario))


def make_stop_condition(scenario, cd):
    sp = scenario.skidpad
    lay = cd.car.layout
    R = centre_radius(sp)
    pad_end = sp.entry_length_m + 8.0 * math.pi * R  # the end of the timed left lap
    exit_end = pad_end + sp.exit_length_m

    driver = cd.systems["driver"]

    def stop(t, x, context):
        progress = float(driver.GetOutputPort("path_progress_m").Eval(driver.GetMyContextFromRoot(context))[0])
        if progress > exit_end:
            return ("ok", "exited the skid pad")
        px, py = x[lay.chassis_q[4]], x[lay.chassis_q[5]]
        if progress < pad_end and px > -sp.entry_length_m / 2:
            off = _offset(np.array([px]), np.array([py]), R)[0]
            if off > 3.0 * lane_half_width(sp):
                return ("off_track", f"left the lane at t = {t:.2f} s ({off:.1f} m from the centre line)")
        return None

    return stop


def _offset(x, y, R) -> np.ndarray:
    """Distance of points from the nearer of the two lane centre circles."""
    d_right = np.abs(np.hypot(x, y + R) - R)
    d_left = np.abs(np.hypot(x, y - R) - R)
    return np.minimum(d_right, d_left)


def timed_mask(t: np.ndarray, crossings: list[float]) -> np.ndarray:
    """The samples of the two timed laps: crossings 1-2 (right) and 3-4 (left)."""
    return ((t >= crossings[1]) & (t <= crossings[2])) | ((t >= crossings[3]) & (t <= crossings[4]))


def results(run) -> dict:
    """Lap times, the rule book's and the measured lateral acceleration, the lane judged from
    the tires' contact patches, cones hit by the car's outline and the penalised time.

    - ``timed_speed_mps``: the mean speed on the two timed laps only;
    - ``rule_book_lateral_g``: k D / t^2 of the mean lap (FS rules' formula);
    - ``measured_lateral_g``: the mean of the chassis's lateral acceleration on the timed laps;
    - ``max_offset_m``: the vehicle origin's (front axle on the ground) furthest distance from
      the lane's centre line on the pad; ``max_patch_offset_m`` the furthest contact patch's;
    - ``in_lane``: every contact patch inside the lane's edges all the way round the pad;
    - ``cones_hit``: cones whose base the car's outline touched (each once, whole run);
      ``penalised_mean_lap_s`` adds ``cone_penalty_s`` per cone to the mean lap.
    """
    sp = run.scenario.skidpad
    R = centre_radius(sp)
    t = ch_at(run, "time_s")
    x = ch_at(run, "x_m")
    y = ch_at(run, "y_m")
    yaw = ch_at(run, "yaw_rad")
    w = lane_half_width(sp)
    crossings = segment_crossings(t, x, y, (0.0, -w), (0.0, w))
    out: dict = {"line_crossings_s": crossings}
    cones = layout(sp).cone_xy()
    hit = cones_hit(outline(run.vehicle), x, y, yaw, cones, sp.cone_base_radius_m)
    out["cones_hit"] = int(len(hit))
    out["cones_hit_xy_m"] = [[float(c[0]), float(c[1])] for c in cones[hit]]
    if len(crossings) >= 5:
        right = crossings[2] - crossings[1]
        left = crossings[4] - crossings[3]
        mean = 0.5 * (right + left)
        on_pad = (t >= crossings[0]) & (t <= crossings[4])
        timed = timed_mask(t, crossings)
        offset = float(np.max(_offset(x[on_pad], y[on_pad], R)))
        patches = contact_patches(run.vehicle, x[on_pad], y[on_pad], yaw[on_pad])
        patch_offset = float(max(np.max(_offset(p[:, 0], p[:, 1], R)) for p in patches.values()))
        out.update(
            {
                "right_lap_s": right,
                "left_lap_s": left,
                "mean_lap_s": mean,
                "penalised_mean_lap_s": mean + sp.cone_penalty_s * len(hit),
                "rule_book_lateral_g": skidpad_lateral_g(mean, sp.rule_D_m, sp.rule_k),
                "measured_lateral_g": float(np.mean(np.abs(ch_at(run, "ay_mps2")[timed]))) / G,
                "max_offset_m": offset,
                "max_patch_offset_m": patch_offset,
                "in_lane": patch_offset <= w,
                "timed_speed_mps": float(np.mean(ch_at(run, "speed_mps")[timed])),
            }
        )
    else:
        out.update(
            {
                "right_lap_s": None,
                "left_lap_s": None,
                "mean_lap_s": None,
                "penalised_mean_lap_s": None,
                "rule_book_lateral_g": None,
                "measured_lateral_g": None,
                "max_offset_m": None,
                "max_patch_offset_m": None,
                "in_lane": False,
            }
        )
    return out


def layout(sp: SkidpadDef) -> GroundLayout:
    """The figure of eight as the car drives it: circles, lanes, cones and the timing line."""
    lay = GroundLayout("skidpad")
    r_in, r_out = sp.inner_diameter_m / 2.0, sp.outer_diameter_m / 2.0
    half = sp.centre_distance_m / 2.0
    w2 = lane_half_width(sp)  # the entry and exit lanes are as wide as the circles' lane
    for side, cy in (("left", half), ("right", -half)):
        lay.bands.append(Band(f"{side}_inner_circle", _circle(0.0, cy, r_in), closed=True))
        lay.bands.append(Band(f"{side}_outer_circle", _circle(0.0, cy, r_out), closed=True))
        # Cones stand just off the lane: inside the inner circle, outside the outer.
        lay.cones += _ring_cones(f"{side}_inner", 0.0, cy, r_in - sp.cone_offset_m, sp.inner_cones, CONE_BLUE)
        # Outer cones only where the pad is not open: not in the entry/exit lane
        # and not inside the other pair of circles, where the figure of eight crosses.
        for cone in _ring_cones(f"{side}_outer", 0.0, cy, r_out + sp.cone_offset_m, sp.outer_cones, CONE_YELLOW):
            in_lane = abs(cone.y) < w2 + 0.5
            in_other = math.hypot(cone.x, cone.y + cy) < r_out
            if not (in_lane or in_other):
                lay.cones.append(cone)
    # Entry and exit lane edges: from where each edge leaves the outer circles.
    x_cross = math.sqrt(max(r_out**2 - (half - w2) ** 2, 0.0))
    for name, x0, x1 in (
        ("entry", -max(sp.entry_length_m, x_cross + 1.0), -x_cross),
        ("exit", x_cross, max(sp.exit_length_m, x_cross + 1.0)),
    ):
        for y, edge in ((w2, "left"), (-w2, "right")):
            lay.bands.append(Band(f"{name}_lane_{edge}", np.array([[x0, y], [x1, y]])))
    # Timing line across the crossing, big orange cones at its ends.
    lay.bands.append(Band("timing_line", np.array([[0.0, -w2], [0.0, w2]])))
    lay.cones += [
        Cone("timing_left", 0.0, w2 + 0.3, CONE_ORANGE, BIG_CONE),
        Cone("timing_right", 0.0, -w2 - 0.3, CONE_ORANGE, BIG_CONE),
    ]
    ext = half + r_out + 2.0
    lay.pad = (-max(sp.entry_length_m, r_out) - 3.0, max(sp.exit_length_m, r_out) + 3.0, -ext, ext)
    lay.notes = {
        "inner_radius": r_in,
        "outer_radius": r_out,
        "left_centre_y": half,
        "right_centre_y": -half,
        "lane_width": 2.0 * w2,
    }
    return lay


def _circle(cx: float, cy: float, r: float, n: int = 160) -> np.ndarray:
    a = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])


def _ring_cones(prefix: str, cx: float, cy: float, r: float, n: int, colour: str) -> list[Cone]:
    # Half a step off the axes, so no cone stands on the timing line.
    a = (np.arange(n) + 0.5) * (2.0 * math.pi / n)
    return [Cone(f"{prefix}_{i:02d}", cx + r * math.cos(t), cy + r * math.sin(t), colour) for i, t in enumerate(a)]


def plots(run, folder) -> None:
    res = run.results if getattr(run, "results", None) else results(run)
    cr = res.get("line_crossings_s") or []
    windows = [(cr[1], cr[2], "timed right lap"), (cr[3], cr[4], "timed left lap")] if len(cr) >= 5 else []
    event_plots.standard(run, folder, windows=windows, title="skid pad")
    hit = np.array(res.get("cones_hit_xy_m") or np.zeros((0, 2)), float).reshape(-1, 2)
    t = ch_at(run, "time_s")
    timed = timed_mask(t, cr) if len(cr) >= 5 else None
    patches = contact_patches(run.vehicle, ch_at(run, "x_m"), ch_at(run, "y_m"), ch_at(run, "yaw_rad"))
    note = (
        f"mean lap {res['mean_lap_s']:.3f} s, {res['cones_hit']} cones hit: {res['penalised_mean_lap_s']:.3f} s"
        if res.get("mean_lap_s") is not None
        else "no complete timed laps"
    )
    event_plots.track(
        run,
        folder,
        layout(run.scenario.skidpad),
        title=f"skid pad: {note}",
        timed=timed,
        hit_cones=hit,
        patches=patches,
    )


class Skidpad(Event):
    """The FS skid pad (this module's functions, bound to the event contract)."""

    name = "skidpad"
    title = "skid pad"
    settings = SkidpadDef
    check_settings = staticmethod(check_settings)
    make_driver = staticmethod(make_driver)
    initialize = staticmethod(initialize)
    make_stop_condition = staticmethod(make_stop_condition)
    results = staticmethod(results)
    plots = staticmethod(plots)
    layout = staticmethod(layout)


EVENT = Skidpad()
