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

from __future__ import annotations

import math

import numpy as np

from fst_drake.driver.config import SpeedTargetDef
from fst_drake.driver.path import Path as DriverPath
from fst_drake.driver.system import DriverSystem
from fst_drake.events import plots as event_plots
from fst_drake.events.common import ch_at, channel, closed_loop, driver_def, make_driver_system
from fst_drake.events.footprint import cones_hit, contact_patches, outline
from fst_drake.events.initial import start_settled
from fst_drake.events.timing import G, segment_crossings, skidpad_lateral_g


def centre_radius(sp) -> float:
    return 0.25 * (sp.inner_diameter_m + sp.outer_diameter_m)


def lane_half_width(sp) -> float:
    return 0.25 * (sp.outer_diameter_m - sp.inner_diameter_m)


def skidpad_path(sp) -> DriverPath:
    R = centre_radius(sp)
    return DriverPath.from_segments((-sp.entry_length_m, 0.0), 0.0, [
        ("line", sp.entry_length_m),
        ("arc", R, -4.0 * math.pi),  # right circle, two laps, clockwise
        ("arc", R, 4.0 * math.pi),  # left circle, two laps
        ("line", sp.exit_length_m + 30.0),
    ], spacing_m=0.25)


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

    The adaptation lives in Python attributes updated at the driver's rate (it
    is a function of the run's history, reset at t = 0).
    """

    def __init__(self, *args, skidpad=None, start_speed_mps=None, **kwargs):
        super().__init__(*args, **kwargs)
        self._sp = skidpad
        self._v0 = skidpad.initial_speed_mps if start_speed_mps is None else start_speed_mps
        self._lap = 2.0 * math.pi * centre_radius(skidpad)
        self._target = self._adaptive_target
        self._reset()

    def _reset(self) -> None:
        self._v = self._v0
        self._v_good = self._v
        self._found = {0: False, 2: False}
        self._settled = {0: False, 2: False}
        self._on_line_s = 0.0
        self._phase_seen = -1
        self._last_t = 0.0
        self._last_cte = 0.0
        self._last_s = 0.0
        self.limits_mps: dict[str, float] = {}

    def _phase(self, s: float) -> tuple[int, float]:
        """(phase, fraction of the lap): -1 entry, 0 warm-up right, 1 timed right,
        2 warm-up left, 3 timed left, 4 exit."""
        if s < self._sp.entry_length_m:
            return -1, 0.0
        laps = (s - self._sp.entry_length_m) / self._lap
        return min(4, int(laps)), laps - int(laps)

    def _adaptive_target(self, t: float, distance: float) -> float:
        if t <= 0.0:
            self._reset()
        dt = max(0.0, t - self._last_t)
        self._last_t = t
        phase, frac = self._phase(self._last_s)
        if phase != self._phase_seen:
            self._phase_seen = phase
            self._on_line_s = 0.0
            if phase == 2:
                # The left circle starts a little under the right one's limit
                # (or where the right one's search ended).
                start = self.limits_mps.get("right", self._v + self._sp.limit_margin_mps)
                self._v = self._v_good = start - self._sp.limit_margin_mps
        off = abs(self._last_cte)
        limit = self._sp.max_offset_target_m
        if phase in (0, 2) and not self._settled[phase]:
            # Back on the line after the entry or the crossover: 1 s within half the offset.
            self._on_line_s = self._on_line_s + dt if off < 0.5 * limit else 0.0
            self._settled[phase] = self._on_line_s > 1.0
        if phase in (0, 2) and self._settled[phase] and not self._found[phase]:
            if off < 0.5 * limit:
                self._v_good = self._v
                self._v += self._sp.speed_gain_mps_per_s * dt
            elif off > limit:
                # Past the limit: back to a little under the last speed that held the line.
                self._found[phase] = True
                self._v = self._v_good - self._sp.limit_margin_mps
                self.limits_mps["right" if phase == 0 else "left"] = self._v_good
        if phase >= 0 and off > 3.0 * limit:
            # Running wide on any lap: lift, as a driver would, until the car is back.
            self._v -= 2.0 * self._sp.speed_gain_mps_per_s * dt
        elif phase in (1, 3) and off < 0.5 * limit:
            # Back on the line after a lift: return to the speed the search found.
            side = "right" if phase == 1 else "left"
            hold = self.limits_mps.get(side, self._v_good + self._sp.limit_margin_mps) - self._sp.limit_margin_mps
            if self._v < hold:
                self._v = min(hold, self._v + self._sp.speed_gain_mps_per_s * dt)
        if (phase == 1 and frac > 1.0 - self._sp.crossover_fraction) or (phase == 2 and not self._settled[2]):
            # Set up the crossover to the left circle: the yaw rate has to
            # reverse, which a car at its limit on the right circle cannot do
            # in the lane. Held until the car is settled on the left circle.
            return self._v * (1.0 - self._sp.crossover_slowdown)
        return self._v

    @property
    def path_progress_m(self) -> float:
        """Arc length along the figure of eight reached at the last update."""
        return self._last_s

    def compute(self, x, t, old, first=False):
        self._last_cte = float(old[5])
        self._last_s = float(old[4])
        return super().compute(x, t, old, first)


def start_speed(scenario) -> float:
    """The entry speed: ``initial_speed_mps`` for the dry pad, scaled with the
    square root of the road's friction (a = v^2 / R at the limit), so the driver
    starts the search under a wet pad's limit too."""
    return scenario.skidpad.initial_speed_mps * math.sqrt(min(1.0, scenario.road.friction_scale))


def make_driver(scenario, vehicle, car):
    sp = scenario.skidpad
    d = driver_def(scenario, throttle=channel("closed_loop"), brake=channel("closed_loop"),
                   steering=channel("closed_loop"))
    d = closed_loop(d, target=SpeedTargetDef(mode="constant", value_mps=start_speed(scenario)), path=True)
    if scenario.driver is None or scenario.driver.path_follow is None:
        # At the limit an understeering car sits well outside pure pursuit's
        # line: a wider, stronger cross-track integral pulls it back in.
        d.path_follow.ki_cross_track_rad_per_m_s = 0.08
        d.path_follow.cross_track_integral_band_m = 1.5
        # A longer preview starts the crossover's steering reversal earlier.
        d.path_follow.preview_time_s = 0.25
    return make_driver_system(vehicle, car.layout, d, path=skidpad_path(sp), cls=SkidpadDriver, skidpad=sp,
                              start_speed_mps=start_speed(scenario))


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

    def stop(t, x):
        progress = cd.systems["driver"].path_progress_m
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
    _, cones = layout(sp)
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
        out.update({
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
        })
    else:
        out.update({"right_lap_s": None, "left_lap_s": None, "mean_lap_s": None, "penalised_mean_lap_s": None,
                    "rule_book_lateral_g": None, "measured_lateral_g": None, "max_offset_m": None,
                    "max_patch_offset_m": None, "in_lane": False})
    return out


def layout(sp):
    """Circles (as polylines) and cones of the figure of eight.

    The cones as the viewer places them (``fst_drake/viewer/layout.py``): half a step off the
    axes, ``cone_offset_m`` inside the inner circles and outside the outer ones, no outer cone in
    the entry/exit lane or inside the other pair of circles (where the figure of eight crosses).
    """
    R = centre_radius(sp)
    w = lane_half_width(sp)
    r_in, r_out = sp.inner_diameter_m / 2, sp.outer_diameter_m / 2
    th = np.linspace(0, 2 * np.pi, 181)
    lines = []
    cones = []
    for cy in (R, -R):
        for r in (r_in, r_out):
            lines.append((r * np.cos(th), cy + r * np.sin(th)))
        for r, n, outer in ((r_in - sp.cone_offset_m, sp.inner_cones, False),
                            (r_out + sp.cone_offset_m, sp.outer_cones, True)):
            a = (np.arange(n) + 0.5) * (2.0 * np.pi / n)
            ring = np.column_stack([r * np.cos(a), cy + r * np.sin(a)])
            if outer:
                keep = (np.abs(ring[:, 1]) >= w + 0.5) & (np.hypot(ring[:, 0], ring[:, 1] + cy) >= r_out)
                ring = ring[keep]
            cones.append(ring)
    return lines, np.vstack(cones)


def plots(run, folder) -> None:
    lines, cones = layout(run.scenario.skidpad)
    res = run.results if getattr(run, "results", None) else results(run)
    cr = res.get("line_crossings_s") or []
    windows = [(cr[1], cr[2], "timed right lap"), (cr[3], cr[4], "timed left lap")] if len(cr) >= 5 else []
    event_plots.standard(run, folder, windows=windows, title="skid pad")
    hit = np.array(res.get("cones_hit_xy_m") or np.zeros((0, 2)), float).reshape(-1, 2)
    t = ch_at(run, "time_s")
    timed = timed_mask(t, cr) if len(cr) >= 5 else None
    patches = contact_patches(run.vehicle, ch_at(run, "x_m"), ch_at(run, "y_m"), ch_at(run, "yaw_rad"))
    note = (f"mean lap {res['mean_lap_s']:.3f} s, {res['cones_hit']} cones hit: {res['penalised_mean_lap_s']:.3f} s"
            if res.get("mean_lap_s") is not None else "no complete timed laps")
    event_plots.track(run, folder, lines, cones, title=f"skid pad: {note}", timed=timed, hit_cones=hit,
                      patches=patches)
