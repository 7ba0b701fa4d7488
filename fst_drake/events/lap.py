"""What the lap events (autocross, endurance) share: the track, the lap plan, the driver, the lap results.

The driver follows the racing line (minimum curvature, half the car's width
plus 0.5 m inside each edge) with the path follower, and a speed target
against distance along the line: the QSS profile of the car's own envelope
(:func:`fst_drake.lapsim.envelope.lap_envelope`: computed from its tires, aero,
powertrain and brakes, with the lateral limit the multibody car measured on
its own where the vehicle folder has it) with the lateral and braking limits
scaled by the driver's margins (``lateral_margin``, ``brake_margin``), looked up
``preview_time_s`` ahead of the car. So the driver brakes before a corner
as late as the car's braking allows, keeps braking into it while the lateral
demand grows (trail braking: the target falls along the entry, and the friction
ellipse leaves less for braking as the turn tightens), and asks for full throttle
on the straights, where the motors' power limit (and the battery's 80 kW) decides
the speed. Nothing in it depends on the track: the same settings drive every
layout.

Timing uses the CG's distance along the centre line (its projection), the
same distance the lap-time simulator uses.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from fst_drake.driver.path import Path as DriverPath
from fst_drake.driver.system import _I_CTE_INT, _I_SPEED_INT, DriverSystem
from fst_drake.errors import InputError
from fst_drake.events.base import BIG_CONE, CONE_BLUE, CONE_ORANGE, CONE_YELLOW, Band, Cone, GroundLayout
from fst_drake.events.common import ch_at

REPO = Path(__file__).resolve().parents[2]
TRACKS_DIR = REPO / "models" / "tracks"
# The FS tire contact patch against a cone: a hit when a tire's centre line passes within half its
# width plus the cone's base radius of the cone's centre (FSG small cone: 228 mm base).
CONE_RADIUS_M = 0.114
_PLANS: dict = {}
# How long the throttle cap remembers a peak of lateral acceleration, s.
AY_HOLD_S = 0.4
# Time constant of the cross-track integral's leak, s (about a corner's duration at FS speeds).
CTE_LEAK_S = 1.0
# The lap driver's speed loop: the integral of the speed error against the plan (m/s^2 per m) trims
# what the plan leaves out (rolling resistance, the tires' slip).
SPEED_KI_PER_S2 = 0.5


def resolve_track(track: str, default: str, file: str) -> str:
    """A track path as given: absolute, or against the scenario file's folder, the working folder, or the
    repository (the shipped tracks); the default when empty. Returns the resolved path as text."""
    name = track or str(TRACKS_DIR / default)
    p = Path(name)
    candidates = [p] if p.is_absolute() else [Path(file).resolve().parent / p, Path.cwd() / p, REPO / p]
    for c in candidates:
        if c.is_file():
            return str(c.resolve())
    raise InputError(
        file,
        "track",
        f"expected a track file, got {track!r} (not found beside the scenario, "
        "in the working folder or in the repository)",
    )


def check_track(settings, file: str, default: str, key: str) -> None:
    """Resolve ``settings.track`` in place and read it (a bad track file stops the run before it starts)."""
    from fst_drake.tracks.readers import read_track

    settings.track = resolve_track(settings.track, default, file)
    read_track(settings.track)
    for name in ("lateral_margin", "brake_margin"):
        v = getattr(settings, name)
        if not 0.3 <= v <= 1.0:
            raise InputError(file, f"{key}.{name}", f"expected a fraction in [0.3, 1], got {v:g}")


def track_of(settings):
    from fst_drake.tracks.readers import read_track

    return read_track(settings.track)


def car_key(vehicle) -> str:
    """What of the car a lap plan depends on, as a cache key: its parts and its measured lateral limit."""
    parts = (vehicle.chassis, vehicle.front, vehicle.rear, vehicle.aero, vehicle.powertrain, vehicle.brakes)
    return repr(parts) + repr(getattr(vehicle, "lateral_limit", None))


def plans(settings, vehicle, friction_scale: float, standing_start: bool):
    """(the QSS lap plan on the car's own envelope, the driver's plan on the envelope less its margins),
    cached per track, car and road."""
    key = (
        settings.track,
        car_key(vehicle),
        friction_scale,
        standing_start,
        settings.lateral_margin,
        settings.brake_margin,
        settings.staging_m,
    )
    if key not in _PLANS:
        import copy

        from fst_drake.lapsim.lap import car_width, plan_lap, plan_on_line

        track = track_of(settings)
        width = car_width(vehicle)
        narrow = np.flatnonzero(track.width_left + track.width_right < width)
        if len(narrow):
            i = int(narrow[0])
            raise InputError(
                track.source,
                f"at {track.s[i]:.1f} m along the centre line",
                f"expected a lane wider than the car ({width:.2f} m), got "
                f"{track.width_left[i] + track.width_right[i]:.2f} m",
            )
        qss = plan_lap(track, vehicle, friction_scale, standing_start=standing_start, staging_m=settings.staging_m)
        env = copy.deepcopy(qss.envelope)
        env.ay_max = env.ay_max * settings.lateral_margin
        env.ax_brake_max = (env.ax_brake_max - env._drag) * settings.brake_margin + env._drag
        env.source = (
            qss.envelope.source + f"; the driver's target: lateral x {settings.lateral_margin:g}, "
            f"braking x {settings.brake_margin:g}"
        )
        drive = plan_on_line(track, qss.line, env, standing_start, settings.staging_m)
        _PLANS[key] = (qss, drive)
    return _PLANS[key]


class LapDriver(DriverSystem):
    """The lap driver: feed-forward steering and pedals from the lap plan, with feedback on what is left.

    The base system measures where the reference point (``rear_axle_x_m``; the lap events give the CG,
    the point the plan's speed profile and the timing are for) is along the path and across it; this
    driver then replaces the base's steering and pedals:

    - **steering**: the steady-state steer of the path's curvature ``feedforward_preview_s`` ahead
      (``atan(L kappa)`` plus the front less rear axle slip angle of the car's handling diagram at
      ``v^2 kappa``, :func:`fst_drake.lapsim.envelope.steer_table`), plus
      :func:`~fst_drake.driver.control.tracking_steer` on the point's offset and the course error
      (its velocity's direction against the path's: zero in a steady turn on the line, whatever the
      car's slip angle) and a leaky integral of the offset;
    - **pedals**: the profile's own acceleration ``a_x`` at the preview point plus the speed error over
      ``speed_time_constant_s`` (and a small integral for the rolling resistance), turned into motor
      torque (the throttle map inverted, the motors' limit from the envelope) or brake pedal force (the
      hydraulics' deceleration per newton of pedal); the throttle and the brake capped by the friction
      ellipse at the car's own recent peak lateral acceleration (trail braking, power out of a corner).

    ``s_offset`` is the racing line's arc length at the driver path's start; ``lap_length`` the line's
    length on a closed track (the profile repeats). ``profile`` is the speed plan, ``envelope`` the
    envelope it was planned on, ``steer`` a :class:`~fst_drake.lapsim.envelope.SteerTable`,
    ``mass_kg`` the car's, ``brake_mps2_per_N`` the deceleration per newton of pedal.
    """

    def __init__(
        self,
        *args,
        profile=None,
        s_offset: float = 0.0,
        lap_length: float | None = None,
        preview_time_s: float = 0.15,
        preview_distance_m: float = 0.5,
        envelope=None,
        limits=None,
        steer=None,
        brake_mps2_per_N: float = 0.0,
        throttle_map=((0.0, 0.0), (1.0, 1.0)),
        **kwargs,
    ):
        super().__init__(*args, **kwargs)
        self._env = envelope
        self._limits = limits if limits is not None else envelope
        self._steer_tab = steer
        self._ay_hold = 0.0
        self._prof_s = np.asarray(profile.s, float)
        self._prof_v = np.asarray(profile.v, float)
        self._prof_ax = np.asarray(profile.ax, float)
        self._s_offset = float(s_offset)
        self._lap = lap_length
        self._prev_t = float(preview_time_s)
        self._prev_d = float(preview_distance_m)
        self._brake_per_N = float(brake_mps2_per_N)
        tm = np.asarray(throttle_map, float)
        # Fraction of the motors' torque -> pedal travel (the map's rising part inverted).
        k = int(np.flatnonzero(tm[:, 1] <= tm[0, 1] + 1e-12)[-1])
        self._map_frac, self._map_pedal = tm[k:, 1], tm[k:, 0]
        # The path's heading and curvature against its arc length, smooth (the polyline's own heading
        # is constant along a segment and jumps at the vertices).
        p = self._path
        pts = p.points
        seg = np.diff(pts, axis=0)
        h = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
        s = p.arc_lengths
        self._hs = 0.5 * (s[:-1] + s[1:])
        self._h = h
        self._ks = s
        self._k = np.array([p.curvature_at(x) for x in s])
        self._last_s = 0.0
        self._last_cte = 0.0
        self._last_v = 0.0
        self._target = self._profile_target

    def _plan_at(self, s_line: float, table: np.ndarray) -> float:
        if self._lap:
            s_line = s_line % self._lap
        return float(np.interp(s_line, self._prof_s, table))

    def _profile_target(self, t: float, distance: float) -> float:
        s = self._last_s + self._s_offset + self._prev_d + self._prev_t * max(self._last_v, 0.0)
        return self._plan_at(s, self._prof_v)

    def compute(self, x, t, old, first=False):
        from fst_drake.driver.control import rate_limit, tracking_steer
        from fst_drake.plant.chassis_state import read_chassis

        self._last_s = float(old[4])
        self._last_cte = float(old[5])
        self._last_v = float(old[7])
        new = super().compute(x, t, old, first)
        d = self._d
        pf = d.path_follow
        dt = 0.0 if first else self.update_period_s
        ch = read_chassis(x, self._chassis)
        v = ch.forward_speed
        vp = max(v, 0.0)
        s_path, e = float(new[4]), float(new[5])
        # --- steering ---
        r = ch.yaw_rate
        xr = self._x_rear
        vx = ch.v[0] - r * xr * ch.ex[1]
        vy = ch.v[1] + r * xr * ch.ex[0]
        psi_path = float(np.interp(s_path, self._hs, self._h))
        course = math.atan2(vy, vx) if math.hypot(vx, vy) > 1.0 else ch.heading
        dchi = (course - psi_path + math.pi) % (2.0 * math.pi) - math.pi
        kappa = float(np.interp(s_path + vp * pf.feedforward_preview_s, self._ks, self._k))
        steer = math.atan(self._L * kappa)
        if self._steer_tab is not None:
            steer += self._steer_tab.at(vp, vp * vp * kappa)
        omega = min(vp / pf.tracking_length_m, pf.tracking_omega_max_radps)
        omega = max(omega, pf.tracking_omega_max_radps * 0.25)
        steer += tracking_steer(e, dchi, vp, self._L, omega, pf.tracking_damping)
        # Yaw damping: the yaw rate against the one the line asks for here, as road-wheel steer of a
        # kinematic bicycle (L / v per rad/s). It counter-steers a car that starts to oversteer (which
        # its course, still on the line, does not yet show) and adds steer to one slow to turn in.
        k_here = float(np.interp(s_path, self._ks, self._k))
        steer -= pf.yaw_damping * self._L / max(vp, 3.0) * (r - vp * k_here)
        cte_int = float(old[_I_CTE_INT])
        if not first:
            # The offset's integral leaks (CTE_LEAK_S): on a lap of short alternating corners an
            # integral held from the last corner would steer the car off the line down the next straight.
            if abs(e) < pf.cross_track_integral_band_m:
                cte_int += e * dt
            cte_int *= math.exp(-dt / CTE_LEAK_S)
        new[_I_CTE_INT] = cte_int
        steer -= pf.ki_cross_track_rad_per_m_s * cte_int
        desired = steer * self._ratio
        if first:
            new[0] = max(-d.max_steering_wheel_rad, min(d.max_steering_wheel_rad, desired))
        else:
            new[0] = rate_limit(float(old[0]), desired, d.max_steering_wheel_rate_radps, dt, d.max_steering_wheel_rad)
        # --- pedals ---
        env, lim = self._env, self._limits
        sc = d.speed_control
        ahead = self._prev_d + self._prev_t * vp
        v_t = self._plan_at(s_path + self._s_offset + ahead, self._prof_v)
        # The acceleration that brings the car from its speed to the plan's at the preview point: the
        # plan's own a_x when the car is on the plan, more when it is slower (a car late out of a corner
        # keeps accelerating until it meets the plan's braking curve), less when faster.
        a_t = (v_t * v_t - vp * vp) / (2.0 * max(ahead, 0.5))
        err = self._plan_at(s_path + self._s_offset, self._prof_v) - v
        integ = float(old[_I_SPEED_INT])
        if not first and abs(err) < sc.integral_band_mps:
            integ += err * dt
        elif abs(err) >= sc.integral_band_mps:
            integ = 0.0
        integ = max(-2.0, min(2.0, integ))
        new[_I_SPEED_INT] = integ
        a_des = a_t + SPEED_KI_PER_S2 * integ
        drag = float(np.interp(vp, env.v, env._drag))
        motor = float(np.interp(vp, env.v, env._motor))
        # The lateral acceleration's recent peak (decaying over AY_HOLD_S): through a slalom's change of
        # direction |ay| passes zero for an instant, which is no time to floor it.
        ay_now = abs(vp * r)
        self._ay_hold = ay_now if first else max(ay_now, self._ay_hold * math.exp(-dt / AY_HOLD_S))
        ay = self._ay_hold
        thr, brk = 0.0, 0.0
        if v_t < 0.05 and abs(v) < sc.standstill_speed_mps:
            brk = sc.standstill_brake_N
        elif a_des + drag >= 0.0:
            frac = (a_des + drag) / max(motor, 1e-6)
            frac = min(frac, max(0.0, (float(lim.ax_drive(vp, ay)) + drag) / max(motor, 1e-6)))
            thr = float(np.interp(min(max(frac, 0.0), 1.0), self._map_frac, self._map_pedal)) if frac > 0 else 0.0
        else:
            decel = -(a_des + drag)
            decel = min(decel, max(0.0, float(lim.ax_brake(vp, ay)) - drag))
            brk = min(decel / max(self._brake_per_N, 1e-9), sc.brake_pedal_full_N)
        new[1], new[2] = thr, brk
        new[6] = v_t
        return new


def line_path(line, s_from: float, laps: int, run_out_m: float = 40.0) -> DriverPath:
    """The racing line as the driver's path (with the line's own curvature): from ``s_from`` on, ``laps``
    more times round a closed line, then a straight run-out."""
    pts, k = line.points, line.curvature
    keep = line.s >= s_from
    if line.closed:
        p = np.vstack([pts[keep]] + [pts] * laps + [pts[:1]])
        kk = np.concatenate([k[keep]] + [k] * laps + [k[:1]])
    else:
        p, kk = pts[keep], k[keep]
    d = p[-1] - p[-2]
    d = d / np.linalg.norm(d)
    p = np.vstack([p, p[-1] + d * run_out_m])
    kk = np.append(kk, 0.0)
    return DriverPath(p, kk)


# --- results ----------------------------------------------------------------------------------


def centre_projection(track, xy: np.ndarray, closed: bool) -> tuple[np.ndarray, np.ndarray]:
    """Distance along the centre line (unwrapped over laps) and lateral offset (left positive) of points in
    driving order. Each point is searched near the last one (tracks may pass close to themselves)."""
    c = track.centre
    s = track.s
    L = track.length
    n = len(c)
    t = track.tangents()
    out_s = np.empty(len(xy))
    out_d = np.empty(len(xy))
    j = int(np.argmin(np.hypot(*(c - xy[0]).T)))
    laps = 0
    window = 60
    for k, p in enumerate(xy):
        idx = (
            (j + np.arange(-window // 3, window)) % n
            if closed
            else np.clip(j + np.arange(-window // 3, window), 0, n - 1)
        )
        d = np.hypot(c[idx, 0] - p[0], c[idx, 1] - p[1])
        jn = int(idx[int(np.argmin(d))])
        if closed and jn < j - n // 2:
            laps += 1
        elif closed and jn > j + n // 2:
            laps -= 1
        j = jn
        r = p - c[j]
        along = float(r @ t[j])
        out_s[k] = s[j] + along + laps * L
        out_d[k] = float(t[j, 0] * r[1] - t[j, 1] * r[0])
    return out_s, out_d


def cg_xy(run) -> tuple[np.ndarray, np.ndarray]:
    """The CG's path: the vehicle origin (x_m, y_m, the front axle) plus the CG's x rotated by the yaw."""
    from fst_drake.mechanics.weight_transfer import mass_properties

    x_cg = float(mass_properties(run.vehicle).cg[0])
    yaw = ch_at(run, "yaw_rad")
    return ch_at(run, "x_m") + x_cg * np.cos(yaw), ch_at(run, "y_m") + x_cg * np.sin(yaw)


def wheel_xy(run) -> dict[str, np.ndarray]:
    """Each wheel's centre on the ground at the samples, (n, 2) per corner (the contact patch's centre)."""
    lay = run.cd.car.layout
    st = run.sample_states()
    return {c: st[:, lay.upright_q[c] + 4 : lay.upright_q[c] + 6] for c in run.cd.car.corners}


def crossings(t: np.ndarray, s: np.ndarray, lines: list[float]) -> list[float]:
    """Times the distance ``s`` first passes each of ``lines`` (increasing), interpolated; stops at the first missed."""
    out = []
    for line in lines:
        i = np.flatnonzero((s[:-1] < line) & (s[1:] >= line))
        if not len(i):
            break
        k = int(i[0])
        f = (line - s[k]) / max(s[k + 1] - s[k], 1e-12)
        out.append(float(t[k] + f * (t[k + 1] - t[k])))
    return out


def cones_hit(track, wheels: dict[str, np.ndarray], tire_half_width: float) -> int:
    """Cones within half a tire's width plus a cone's radius of any contact patch's centre at any sample."""
    cones = np.vstack([track.cones_left, track.cones_right, track.cones_timing])
    if not len(cones):
        return 0
    hit = np.zeros(len(cones), bool)
    r = tire_half_width + CONE_RADIUS_M
    for xy in wheels.values():
        for k in range(0, len(xy), 2000):
            seg = xy[k : k + 2000]
            d = np.hypot(seg[:, None, 0] - cones[None, :, 0], seg[:, None, 1] - cones[None, :, 1])
            hit |= (d < r).any(axis=0)
    return int(hit.sum())


def off_course(track, wheels: dict[str, np.ndarray], closed: bool) -> tuple[int, np.ndarray]:
    """Excursions with all four wheels outside the edges (counted as runs of samples) and the per-sample flag."""
    outside = None
    for xy in wheels.values():
        s, d = centre_projection(track, xy, closed)
        sl = np.mod(s, track.length) if closed else np.clip(s, 0, track.s[-1])
        wl = np.interp(sl, track.s, track.width_left)
        wr = np.interp(sl, track.s, track.width_right)
        out = (d > wl) | (d < -wr)
        outside = out if outside is None else outside & out
    if outside is None or not len(outside):
        return 0, np.zeros(0, bool)
    starts = np.flatnonzero(outside & ~np.concatenate([[False], outside[:-1]]))
    return int(len(starts)), outside


def energy(run) -> dict:
    """The battery's energy figures when the run has its channels (fst_drake.forces.battery), else None."""
    keys = ("energy_used_kWh", "energy_regen_kWh", "max_battery_power_kW", "final_soc")
    if "battery_power_W" not in run.channels:
        return {k: None for k in keys}
    try:
        from fst_drake.forces.battery import energy_summary
    except ImportError:
        return {k: None for k in keys}
    out = energy_summary(run.channels)
    return {k: out.get(k) for k in keys}


def lap_results(run, settings, track, qss, lines: list[float], closed: bool) -> dict:
    """The lap events' results, and the channels track_distance_m / track_offset_m added to the run."""
    if qss.envelope.lateral != "measured":
        # The margins' defaults are fractions of the measured limit; the computed one is 7-10 % above
        # what the FST 05e holds.
        run.warnings.append(
            "the lap was planned on the computed envelope (no measured lateral limit of this car: "
            "fst-drake measure-limit); the driver's margins are meant for the measured one"
        )
    t = ch_at(run, "time_s")
    x, y = cg_xy(run)
    s, d = centre_projection(track, np.column_stack([x, y]), closed)
    if closed and len(s) and s[0] > 0.5 * track.length:
        s = s - track.length  # a flying start in the lap before the start line
    run.channels["track_distance_m"] = s
    run.channels["track_offset_m"] = d
    cross = crossings(t, s, lines)
    laps = [b - a for a, b in zip(cross[:-1], cross[1:])]
    wheels = wheel_xy(run)
    from fst_drake.tires.magic_formula import TireModel

    half_w = 0.5 * float(getattr(TireModel(run.vehicle.tire_path("front")).c, "WIDTH", 0.2) or 0.2)
    hit = cones_hit(track, wheels, half_w)
    n_off, _ = off_course(track, wheels, closed)
    total = (cross[-1] - cross[0]) if len(cross) >= 2 else None
    done = len(cross) == len(lines)
    dist = float(s[-1] - s[0]) if len(s) else 0.0
    timed = (lines[-1] - lines[0]) if done else None
    out = {
        "lap_times_s": laps,
        "best_lap_s": min(laps) if laps else None,
        "total_time_s": total if done else None,
        "distance_m": timed if timed is not None else dist,
        "mean_speed_kmh": (timed / total * 3.6) if (done and total) else None,
        "cones_hit": hit,
        "off_course": n_off,
        "penalised_time_s": (total + 2.0 * hit) if (done and total) else None,
        "completed": done,
        "qss_lap_s": qss.lap_time_s,
        "lap_vs_qss": (min(laps) / qss.lap_time_s) if laps else None,
        "max_abs_track_offset_m": float(np.max(np.abs(d))) if len(d) else None,
        "envelope": qss.envelope.source,
        "envelope_lateral_limit": qss.envelope.lateral,
        "racing_line": qss.line.method,
    }
    out.update(energy(run))
    return out


# Without a plan in this process (the viewer replaying a run): the line at a typical FS car's margin,
# half of 1.45 m plus the 0.5 m clearance.
DEFAULT_LINE_MARGIN_M = 1.2
_LINES: dict = {}


def layout_line(settings) -> np.ndarray:
    """The racing line to draw: the plan's if one was made in this process, else one at the default margin."""
    for key, (qss, _) in _PLANS.items():
        if key[0] == settings.track:
            return qss.line.points
    if settings.track not in _LINES:
        from fst_drake.tracks.racing_line import minimum_curvature

        _LINES[settings.track] = minimum_curvature(track_of(settings), DEFAULT_LINE_MARGIN_M).points
    return _LINES[settings.track]


def lap_layout(name: str, track, line_points: np.ndarray | None) -> GroundLayout:
    """Cones (blue left, yellow right, big orange timing) and the racing line and edges as bands."""
    lay = GroundLayout(name)
    left, right = track.edges()
    lay.bands.append(Band("edge_left", left, closed=track.closed, width=0.05))
    lay.bands.append(Band("edge_right", right, closed=track.closed, width=0.05))
    if line_points is not None:
        lay.bands.append(Band("racing_line", line_points, closed=track.closed, width=0.10))
    lay.cones += [Cone(f"left_{i:03d}", float(p[0]), float(p[1]), CONE_BLUE) for i, p in enumerate(track.cones_left)]
    lay.cones += [
        Cone(f"right_{i:03d}", float(p[0]), float(p[1]), CONE_YELLOW) for i, p in enumerate(track.cones_right)
    ]
    lay.cones += [
        Cone(f"timing_{i:02d}", float(p[0]), float(p[1]), CONE_ORANGE, BIG_CONE)
        for i, p in enumerate(track.cones_timing)
    ]
    allp = np.vstack([left, right])
    lo, hi = allp.min(axis=0) - 5.0, allp.max(axis=0) + 5.0
    lay.pad = (float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1]))
    lay.notes = {"track_length_m": track.length}
    return lay


def lap_plots(run, folder, title: str, track, qss, drive) -> None:
    from fst_drake.events import plots as event_plots
    from fst_drake.lapsim import plots
    from fst_drake.lapsim.lap import centre_distance

    event_plots.standard(run, folder)
    r = run.results
    x, y = cg_xy(run)
    best = r.get("best_lap_s")
    note = (
        (
            f"best lap {best:.2f} s (QSS {qss.lap_time_s:.2f} s), cones hit {r.get('cones_hit')}, "
            f"off course {r.get('off_course')}"
        )
        if best
        else "no complete lap"
    )
    plots.track_map(
        folder / "track_speed.png",
        track,
        qss.line.points,
        np.column_stack([x, y]),
        ch_at(run, "speed_mps"),
        f"{title}: the car's path coloured by speed",
        note,
    )
    d = run.channels.get("track_distance_m")
    curves = [
        ("multibody car", d, ch_at(run, "speed_mps")),
        ("QSS on the car's envelope", centre_distance(qss, qss.profile.s), qss.profile.v),
        ("driver's target profile", centre_distance(drive, drive.profile.s), drive.profile.v),
    ]
    if track.closed and len(d):
        # Laps after the first: the QSS curves repeated.
        n_laps = int(np.ceil((d.max() - d.min()) / track.length)) + 1
        base = curves[1:]
        curves = curves[:1]
        for label, dd, vv in base:
            curves.append(
                (label, np.concatenate([dd + k * track.length for k in range(-1, n_laps)]), np.tile(vv, n_laps + 1))
            )
    plots.speed_distance(folder / "speed_distance.png", curves, title, note=note)
    plots.gg_envelope(
        folder / "gg_envelope.png",
        qss.envelope,
        [("multibody car", ch_at(run, "ay_mps2"), ch_at(run, "ax_mps2"))],
        title,
    )
    plots.lap_times(folder / "lap_times.png", list(r.get("lap_times_s") or []), f"{title}: lap times", qss.lap_time_s)


# --- the event steps both lap events share ---------------------------------------------------


def _settings(scenario):
    return scenario.settings


def lap_count(settings, track) -> int:
    """Laps to drive: ``laps`` if set, else enough for ``distance_m`` (open tracks: one)."""
    if not track.closed:
        return 1
    if getattr(settings, "laps", 0):
        return int(settings.laps)
    return int(math.ceil(getattr(settings, "distance_m", 0.0) / track.length - 1e-9))


def _setup(scenario, vehicle):
    st = _settings(scenario)
    track = track_of(st)
    standing = not track.closed
    qss, drive = plans(st, vehicle, scenario.road.friction_scale, standing)
    L = qss.line.length
    if track.closed:
        s_from = (qss.start_line_s - st.run_in_m - 5.0) % L
    else:
        s_from = max(qss.stage_s - 5.0, 0.0)
    return st, track, qss, drive, s_from, L


def make_lap_driver(scenario, vehicle, car):
    from fst_drake.events.common import channel, closed_loop, driver_def

    st, track, qss, drive, s_from, L = _setup(scenario, vehicle)
    d = driver_def(
        scenario, throttle=channel("closed_loop"), brake=channel("closed_loop"), steering=channel("closed_loop")
    )
    from fst_drake.driver.config import SpeedTargetDef

    d = closed_loop(d, target=SpeedTargetDef(mode="constant", value_mps=0.0), path=True)
    from fst_drake.events.common import steering_ratio_estimate, wheelbase
    from fst_drake.forces.brakes import torque_capacities
    from fst_drake.mechanics.weight_transfer import mass_properties

    path = line_path(qss.line, s_from, lap_count(st, track) + 1)
    mp = mass_properties(vehicle)
    r_w = float(vehicle.rear.hardpoints.wheel_center[2])
    per_N = 0.0
    if vehicle.brakes is not None:
        t_f, t_r = torque_capacities(1000.0, vehicle.brakes)
        per_N = 2.0 * (t_f + t_r) / r_w / mp.mass / 1000.0
    pt = vehicle.powertrain
    tmap = pt.throttle_map if pt is not None and pt.throttle_map else [[0.0, 0.0], [1.0, 1.0]]
    return LapDriver(
        car.layout,
        d,
        wheelbase(vehicle),
        steering_ratio_estimate(vehicle),
        # The point whose offset and distance along the line the driver measures: the CG (the plan's).
        rear_axle_x_m=float(mp.cg[0]),
        path=path,
        profile=drive.profile,
        s_offset=s_from,
        lap_length=L if track.closed else None,
        preview_time_s=st.preview_time_s,
        envelope=drive.envelope,
        # The pedals' friction-ellipse cap: the envelope the plan is on (the car's measured lateral
        # limit). On the tires' (computed) peaks instead the project autocross was 28.42 s with 3 cones
        # against 28.14 s with none; FSG 2023 23.12 s, 1 cone, against 23.24 s, 2 cones, one excursion.
        # A floor on the brakes' cap at the plan's own lateral limit (a car over its plan in a corner
        # braking as the plan would there) took FSG 2023 to 23.11 s clean but the autocross to 28.48 s.
        limits=qss.envelope,
        steer=steer_of(vehicle, scenario.road.friction_scale),
        brake_mps2_per_N=per_N,
        throttle_map=tmap,
    )


_STEER: dict = {}


def steer_of(vehicle, friction_scale: float):
    """The car's steady-state steer table (:func:`fst_drake.lapsim.envelope.steer_table`), cached."""
    key = (repr((vehicle.chassis, vehicle.front, vehicle.rear, vehicle.aero)), friction_scale)
    if key not in _STEER:
        from fst_drake.lapsim.envelope import steer_table

        _STEER[key] = steer_table(vehicle, friction_scale)
    return _STEER[key]


def start_pose(qss, line_s: float, x_cg: float) -> tuple[tuple[float, float], float]:
    """Vehicle origin (front axle) and yaw that put the CG on the racing line at ``line_s``, heading along it."""
    p = np.array([np.interp(line_s, qss.line.s, qss.line.points[:, i]) for i in range(2)])
    q = np.array([np.interp(line_s + 0.5, qss.line.s, qss.line.points[:, i]) for i in range(2)])
    yaw = math.atan2(*(q - p)[::-1])
    return (float(p[0] - x_cg * math.cos(yaw)), float(p[1] - x_cg * math.sin(yaw))), yaw


def initialize_lap(scenario, cd, context) -> None:
    from fst_drake.events.initial import start_settled
    from fst_drake.mechanics.weight_transfer import mass_properties

    st, track, qss, drive, s_from, L = _setup(scenario, cd.car.vehicle)
    x_cg = float(mass_properties(cd.car.vehicle).cg[0])
    if track.closed:
        s0 = (qss.start_line_s - st.run_in_m) % L
        v0 = float(np.interp(s0, drive.profile.s, drive.profile.v))
    else:
        s0, v0 = qss.stage_s, 0.0
    xy, yaw = start_pose(qss, s0, x_cg)
    start_settled(scenario, cd, context, position_xy=xy, yaw=yaw, speed=v0)


def lap_stop_condition(scenario, cd):
    st, track, qss, drive, s_from, L = _setup(scenario, cd.car.vehicle)
    if track.closed:
        # Unwrapped line distance: the path starts in the lap before the start line.
        end = (L if s_from > qss.start_line_s else 0.0) + qss.start_line_s + lap_count(st, track) * L
    else:
        end = qss.finish_line_s
    end += st.run_out_m
    limit = st.off_track_m + 0.5 * float(np.max(track.width_left + track.width_right))
    battery = next((src for src in cd.channel_sources if "battery_soc" in src.names), None)
    soc_i = battery.names.index("battery_soc") if battery else 0
    dis_i = battery.names.index("battery_discharge_limit_W") if battery else 0
    next_check = [0.0]

    def stop(t, x, context):
        drv = cd.systems["driver"]
        if drv._last_s + s_from > end:
            return ("ok", "past the finish line")
        if abs(drv._last_cte) > limit:
            return ("off_track", f"{abs(drv._last_cte):.1f} m off the racing line at t = {t:.2f} s")
        if battery is not None and t >= next_check[0]:
            # An empty pack ends the run (the car would coast to a stop and sit there until the
            # duration's cap): no charge left, or less than BATTERY_EMPTY_W it can deliver.
            next_check[0] = t + BATTERY_CHECK_S
            ch = battery.port.Eval(battery.system.GetMyContextFromRoot(context))
            if ch[soc_i] <= 0.0 or ch[dis_i] < BATTERY_EMPTY_W:
                return (
                    "battery_empty",
                    f"the battery is empty at t = {t:.2f} s, {drv._last_s + s_from:.0f} m along the line "
                    f"(state of charge {ch[soc_i]:.3f}, {ch[dis_i] / 1000:.1f} kW available)",
                )
        return None

    return stop


# Below this the pack cannot drive the car on (about the drag power at 50 km/h): the run ends.
BATTERY_EMPTY_W = 2000.0
# How often (simulated time) the stop condition reads the pack: often enough to end a run within
# a few metres of running flat, rarely enough to cost nothing per step.
BATTERY_CHECK_S = 0.5
