"""Four-post rig: the car on four vertical pads, shaken in heave, pitch, roll and warp.

A virtual shaker rig, run as an event so it has the run folder, the sweeps and
the viewer of every other event. The chassis is free; each tire stands on a
level pad (:class:`~fst_drake.tires.road.PadRoad`) whose height follows the
mode's signal: heave (all four pads together), pitch (front against rear),
roll (left against right), warp (diagonals against each other). The modes run
one after the other, ``mode_duration_s`` each, after ``settle_s`` at rest.

The pads are what a real rig's are: vertical actuators under flat plates, on
which the tires stand with their friction. They do not move sideways, and a
standing tire holds its contact patch like a lateral spring of its carcass
stiffness (:mod:`fst_drake.tires.transient`). In roll the body therefore does
not turn about its CG, as the classic 9-DOF ride model has it, but about an
axis near its roll centres, and its CG sways sideways on the tires: a coupled
roll-sway mode (about 4.5 Hz on the FST 05e) where the 9-DOF model has a pure
roll mode. Heave and pitch hardly feel it (the wheels roll on the pads).

Signals (``signal``): ``sweep``, an exponential sine sweep from ``f_min_hz``
to ``f_max_hz`` at constant pad velocity amplitude ``velocity_mps`` (capped at
``max_amplitude_m`` of displacement at the low end, as a rig's actuators
are), or ``random``, band-limited random displacement over the same band with
the same constant-velocity spectrum (a road's slope -2), seeded, its FRF
averaged over Welch segments of ``segment_s``. Ends taper over ``TAPER_S``.

Frequency responses per mode (H1 over the mode's window; :mod:`fst_drake.events.frf`)
of the body's motion and of each tire load over the pad input, written to
``frf.csv`` (:func:`write_frf`, from the plots hook) and plotted. Inputs: heave
and warp in metres of pad travel; pitch in radians (rear pad minus front pad
over the wheelbase, nose down positive as ISO 8855's pitch), roll in radians
(left minus right over the track, right side down positive).

Results (``frequency_basis`` says so in the summary: these are what the rig
shows, the damped peaks of its FRFs, not the undamped natural frequencies
``fst-drake check`` gives): ``front_ride_frequency_hz`` and
``rear_ride_frequency_hz`` (peaks of the body's displacement above each axle
over the pads in heave, 0.5-8 Hz: the damped resonance a rig shows, which for
a car damped near critical, as FS cars are, lies well above the undamped
sqrt(ride rate / mass); the peak is a parabola fitted over its top, as broad
as the damping makes it, :func:`~fst_drake.events.frf.peak`),
``front_wheel_hop_frequency_hz`` and ``rear_wheel_hop_frequency_hz`` (where
the wheel centres' displacement lags the pads by 90 deg in heave, 8-30 Hz:
a wheel hop damped too much to show a peak still shows that phase at its
natural frequency),
``heave_damping_ratio`` (half-power bandwidth of the CG's heave response),
``pitch_frequency_hz`` and ``roll_frequency_hz`` (peaks of body pitch and roll
over the pads' pitch and roll).
"""

import dataclasses as dc
import math

import numpy as np

from fst_drake.errors import InputError
from fst_drake.events.base import Event, GroundLayout
from fst_drake.events.common import ch_at
from fst_drake.events.frf import frf_h1, half_power_damping, peak, quadrature_frequency
from fst_drake.events.initial import start_settled
from fst_drake.plant.geometry import wheelbase
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.yaml_io import optional, positive

MODES = ("heave", "pitch", "roll", "warp")
# Pad travel per unit of the mode's signal, by corner.
MODE_GAINS = {
    "heave": {"fl": 1.0, "fr": 1.0, "rl": 1.0, "rr": 1.0},
    "pitch": {"fl": -1.0, "fr": -1.0, "rl": 1.0, "rr": 1.0},
    "roll": {"fl": 1.0, "fr": -1.0, "rl": 1.0, "rr": -1.0},
    "warp": {"fl": 1.0, "fr": -1.0, "rl": -1.0, "rr": 1.0},
}
TAPER_S = 0.5
FREQUENCY_BASIS = (
    "damped FRF peaks, not undamped natural frequencies: ride, heave, pitch and roll where |body / pads| "
    "peaks; wheel hop where the wheel lags the pads by 90 deg"
)
RIDE_BAND_HZ = (0.5, 8.0)
HOP_BAND_HZ = (8.0, 30.0)


@dc.dataclass
class FourPostDef:
    modes: list[str] = optional(lambda: list(MODES))
    signal: str = optional("sweep")  # sweep | random
    f_min_hz: float = positive(0.5, unit="Hz", optional=True)
    f_max_hz: float = positive(30.0, unit="Hz", optional=True)
    # Pad velocity amplitude (sweep) or rms (random): small enough that dampers stay on their
    # low-speed slope and the bump stops clear, m/s.
    velocity_mps: float = positive(0.02, unit="m/s", optional=True)
    max_amplitude_m: float = positive(0.004, unit="m", optional=True)
    mode_duration_s: float = positive(20.0, unit="s", optional=True)
    settle_s: float = positive(1.0, unit="s", optional=True)
    seed: int = optional(1)
    # Welch segments of the random signal's FRF estimate: 8 s is 0.125 Hz resolution; shorter segments
    # average more of them (a mode of 20 s has 4 of 8 s at half overlap, 19 of 2 s).
    segment_s: float = positive(8.0, unit="s", optional=True)


def check_settings(s, file: str) -> None:
    for i, m in enumerate(s.modes):
        if m not in MODES:
            raise InputError(file, f"four_post.modes[{i}]", f"expected one of {', '.join(MODES)}, got {m!r}")
    if not s.modes:
        raise InputError(file, "four_post.modes", "expected at least one mode")
    if s.signal not in ("sweep", "random"):
        raise InputError(file, "four_post.signal", f"expected sweep or random, got {s.signal!r}")
    if not s.f_max_hz > s.f_min_hz:
        raise InputError(
            file, "four_post.f_max_hz", f"expected more than f_min_hz ({s.f_min_hz:g}), got {s.f_max_hz:g}"
        )
    if s.mode_duration_s < 4.0 * TAPER_S:
        raise InputError(
            file, "four_post.mode_duration_s", f"expected at least {4 * TAPER_S:g} s, got {s.mode_duration_s:g}"
        )


# -- the pad signals ----------------------------------------------------------------------------------


def _taper(tau: np.ndarray, T: float) -> np.ndarray:
    r = np.clip(np.minimum(tau, T - tau) / TAPER_S, 0.0, 1.0)
    return 0.5 - 0.5 * np.cos(np.pi * r)


def _sweep(s: FourPostDef, tau: np.ndarray) -> np.ndarray:
    T, f0, f1 = s.mode_duration_s, s.f_min_hz, s.f_max_hz
    k = math.log(f1 / f0) / T
    f = f0 * np.exp(k * tau)
    phase = 2.0 * np.pi * f0 * (np.exp(k * tau) - 1.0) / k
    amp = np.minimum(s.max_amplitude_m, s.velocity_mps / (2.0 * np.pi * f))
    return amp * np.sin(phase)


def _random(s: FourPostDef, mode_index: int, tau: np.ndarray) -> np.ndarray:
    dt = 1e-3
    n = int(math.ceil(s.mode_duration_s / dt)) + 2
    rng = np.random.default_rng([s.seed, mode_index])
    f = np.fft.rfftfreq(n, dt)
    band = (f >= s.f_min_hz) & (f <= s.f_max_hz)
    amp = np.zeros_like(f)
    amp[band] = 1.0 / f[band]  # displacement ~ 1/f: constant velocity spectrum
    spec = amp * np.exp(1j * rng.uniform(0, 2 * np.pi, len(f)))
    z = np.fft.irfft(spec, n=n)
    v = np.gradient(z, dt)
    z *= s.velocity_mps / np.std(v)
    z = np.clip(z, -3.0 * s.max_amplitude_m, 3.0 * s.max_amplitude_m)
    return np.interp(tau, np.arange(n) * dt, z)


def mode_signal(s: FourPostDef, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(signal, mode index or -1) at times ``t``: the active mode's pad signal, m."""
    t = np.atleast_1d(np.asarray(t, float))
    k = np.floor((t - s.settle_s) / s.mode_duration_s).astype(int)
    active = (t >= s.settle_s) & (k < len(s.modes))
    k = np.where(active, k, -1)
    tau = t - s.settle_s - np.maximum(k, 0) * s.mode_duration_s
    out = np.zeros_like(t)
    for i in range(len(s.modes)):
        sel = k == i
        if sel.any():
            raw = _sweep(s, tau[sel]) if s.signal == "sweep" else _random(s, i, tau[sel])
            out[sel] = raw * _taper(tau[sel], s.mode_duration_s)
    return out, k


def pad_heights(s: FourPostDef, t: np.ndarray) -> dict[str, np.ndarray]:
    """Each corner's pad height at times ``t``, m."""
    sig, k = mode_signal(s, t)
    out = {c: np.zeros_like(sig) for c in CORNERS}
    for i, m in enumerate(s.modes):
        sel = k == i
        for c in CORNERS:
            out[c][sel] = MODE_GAINS[m][c] * sig[sel]
    return out


class _PadSignal:
    """One corner's pad height as a function of time (a table at 1 ms, linearly interpolated)."""

    def __init__(self, s: FourPostDef, corner: str):
        end = s.settle_s + len(s.modes) * s.mode_duration_s + 1.0
        self.t = np.arange(0.0, end, 5e-4)
        self.z = pad_heights(s, self.t)[corner]
        self.dt = 5e-4

    def __call__(self, t: float) -> float:
        i = int(t / self.dt)
        if i < 0 or i >= len(self.z) - 1:
            return 0.0
        f = t / self.dt - i
        return float(self.z[i] + f * (self.z[i + 1] - self.z[i]))


def make_road(scenario, vehicle):
    from fst_drake.tires.road import PadRoad

    s = scenario.four_post
    return PadRoad(-0.5 * wheelbase(vehicle), {c: _PadSignal(s, c) for c in CORNERS})


def initialize(scenario, cd, context) -> None:
    start_settled(scenario, cd, context)


def make_stop_condition(scenario, cd):
    s = scenario.four_post
    end = s.settle_s + len(s.modes) * s.mode_duration_s

    def stop(t, x, context):
        return ("ok", "every mode run") if t >= end - 1e-9 else None

    return stop


# -- responses ----------------------------------------------------------------------------------------


def _geometry(vehicle) -> dict:
    from fst_drake.events.ride import sprung_cg

    L = wheelbase(vehicle)
    track = 2.0 * abs(float(vehicle.front.hardpoints.wheel_center[1]))
    return {
        "L": L,
        "track": track,
        "x_front": float(vehicle.front.hardpoints.wheel_center[0]),
        "x_rear": float(vehicle.rear.hardpoints.wheel_center[0]),
        "cg": sprung_cg(vehicle),
    }


def mode_responses(run) -> dict[str, dict]:
    """Per mode run: f_hz and the complex FRFs of the body and the tire loads over the mode's input."""
    s = run.scenario.four_post
    g = _geometry(run.vehicle)
    t = ch_at(run, "time_s")
    dt = float(np.median(np.diff(t)))
    sig, k = mode_signal(s, t)
    z0 = ch_at(run, "z_m")
    pitch = ch_at(run, "pitch_rad")
    roll = ch_at(run, "roll_rad")
    out: dict[str, dict] = {}
    for i, mode in enumerate(s.modes):
        sel = k == i
        if sel.sum() < 0.9 * s.mode_duration_s / dt:
            continue  # the run stopped before this mode was done
        seg = None if s.signal == "sweep" else min(s.segment_s, s.mode_duration_s)
        x = sig[sel]
        # Body displacement at a point (x_p, y_p) of the chassis: z0 - x_p pitch + y_p roll (small angles).
        z_front = z0[sel] - g["x_front"] * pitch[sel]
        z_rear = z0[sel] - g["x_rear"] * pitch[sel]
        z_cg = z0[sel] - g["cg"][0] * pitch[sel] + g["cg"][1] * roll[sel]
        if mode == "heave":
            x_in, body = x, z_cg
        elif mode == "pitch":
            x_in, body = 2.0 * x / g["L"], pitch[sel]
        elif mode == "roll":
            x_in, body = 2.0 * x / g["track"], roll[sel]
        else:  # warp: the body should hardly move; its roll is the figure
            x_in, body = x, roll[sel]
        f, h_body, coh = frf_h1(x_in, body, dt, seg)
        r = {"f_hz": f, "body": h_body, "coherence": coh, "input": x_in}
        r["z_front"] = frf_h1(x, z_front, dt, seg)[1]
        r["z_rear"] = frf_h1(x, z_rear, dt, seg)[1]
        r["z_cg"] = frf_h1(x, z_cg, dt, seg)[1]
        for c in CORNERS:
            r[f"{c}_fz"] = frf_h1(x, ch_at(run, f"{c}_Fz_N")[sel], dt, seg)[1]
            r[f"{c}_wheel"] = frf_h1(x, ch_at(run, f"{c}_wheel_center_z_m")[sel], dt, seg)[1]
        out[mode] = r
    return out


def results(run) -> dict:
    resp = mode_responses(run)
    out: dict = {"modes_run": list(resp), "frequency_basis": FREQUENCY_BASIS}
    if "heave" in resp:
        r = resp["heave"]
        f = r["f_hz"]
        out["front_ride_frequency_hz"] = peak(f, r["z_front"], RIDE_BAND_HZ)[0]
        out["rear_ride_frequency_hz"] = peak(f, r["z_rear"], RIDE_BAND_HZ)[0]
        hop = (HOP_BAND_HZ[0], min(HOP_BAND_HZ[1], 0.9 * run.scenario.four_post.f_max_hz))
        out["front_wheel_hop_frequency_hz"] = quadrature_frequency(f, 0.5 * (r["fl_wheel"] + r["fr_wheel"]), hop)
        out["rear_wheel_hop_frequency_hz"] = quadrature_frequency(f, 0.5 * (r["rl_wheel"] + r["rr_wheel"]), hop)
        out["heave_frequency_hz"], out["heave_transmissibility_peak"] = peak(f, r["body"], RIDE_BAND_HZ)
        out["heave_damping_ratio"] = half_power_damping(f, r["body"], RIDE_BAND_HZ)
    if "pitch" in resp:
        out["pitch_frequency_hz"] = peak(resp["pitch"]["f_hz"], resp["pitch"]["body"], RIDE_BAND_HZ)[0]
    if "roll" in resp:
        out["roll_frequency_hz"] = peak(resp["roll"]["f_hz"], resp["roll"]["body"], RIDE_BAND_HZ)[0]
    return out


def write_frf(run, path) -> None:
    """``frf.csv``: per mode, |body acceleration / input| (1/s^2), its phase, |tire load / pad| (N/m)."""
    from fst_drake.output import write_columns

    resp = mode_responses(run)
    if not resp:
        return
    s = run.scenario.four_post
    first = next(iter(resp.values()))
    f = first["f_hz"]
    band = (f >= s.f_min_hz) & (f <= s.f_max_hz)
    cols = {"frequency_hz": f[band]}
    w2 = (2.0 * np.pi * f[band]) ** 2
    for mode, r in resp.items():
        cols[f"{mode}_body_accel_per_input_1ps2"] = np.abs(r["body"][band]) * w2
        cols[f"{mode}_body_phase_rad"] = np.angle(r["body"][band])
        cols[f"{mode}_coherence"] = r["coherence"][band]
        for c in CORNERS:
            cols[f"{mode}_{c}_fz_per_pad_N_per_m"] = np.abs(r[f"{c}_fz"][band])
    write_columns(path, cols)


def plots(run, folder) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from fst_drake.output import save_figure

    write_frf(run, folder.parent / "frf.csv")
    resp = mode_responses(run)
    res = run.results or {}
    s = run.scenario.four_post
    marks = {
        "heave": res.get("heave_frequency_hz"),
        "pitch": res.get("pitch_frequency_hz"),
        "roll": res.get("roll_frequency_hz"),
        "warp": None,
    }
    units = {"heave": "(m/s^2)/m", "pitch": "(rad/s^2)/rad", "roll": "(rad/s^2)/rad", "warp": "(rad/s^2)/m"}
    for mode, r in resp.items():
        f = r["f_hz"]
        band = (f >= s.f_min_hz) & (f <= s.f_max_hz)
        fig, axes = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
        axes[0].loglog(f[band], np.abs(r["body"][band]) * (2 * np.pi * f[band]) ** 2)
        axes[0].set_ylabel(f"body accel. / input [{units[mode]}]")
        axes[0].set_title(f"four-post {mode} ({s.signal}): body acceleration and tire loads over the pads")
        if marks.get(mode):
            axes[0].axvline(marks[mode], color="r", ls="--", label=f"peak {marks[mode]:.2f} Hz")
            axes[0].legend()
        for c in CORNERS:
            axes[1].loglog(f[band], np.abs(r[f"{c}_fz"][band]), label=c)
        for key in ("front_wheel_hop_frequency_hz", "rear_wheel_hop_frequency_hz"):
            if mode == "heave" and res.get(key):
                axes[1].axvline(res[key], ls=":", color="k", label=f"{key.split('_')[0]} hop {res[key]:.1f} Hz")
        axes[1].set_ylabel("tire load / pad [N/m]")
        axes[1].set_xlabel("frequency [Hz]")
        axes[1].legend(fontsize=7)
        save_figure(fig, folder / f"frf_{mode}.png")


def layout(settings) -> GroundLayout:
    lay = GroundLayout("four_post")
    lay.pad = (-3.0, 1.5, -1.5, 1.5)
    return lay


class FourPost(Event):
    """The four-post rig (this module's functions, bound to the event contract, plus its own road)."""

    name = "four_post"
    title = "four-post rig"
    settings = FourPostDef
    check_settings = staticmethod(check_settings)
    make_road = staticmethod(make_road)
    initialize = staticmethod(initialize)
    make_stop_condition = staticmethod(make_stop_condition)
    results = staticmethod(results)
    plots = staticmethod(plots)
    layout = staticmethod(layout)


EVENT = FourPost()
