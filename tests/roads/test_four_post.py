"""The four-post rig against independent linear models of the same car (tests/roads/ride_models.py):
the quarter car of each corner, the thesis's 9-DOF vibrational model and that model completed by the
car's lateral side; the random signal against the sine sweep; warp against a static calculation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.events.frf import frf_h1, peak, quadrature_frequency
from tests.conftest import SCENARIOS
from tests.roads import ride_models

pytestmark = pytest.mark.slow

# Sweeps of 4 s per mode (0.25 Hz resolution): the results are those of 8 s sweeps within 1.5 % (ride,
# pitch, roll) and 3.5 % (wheel hop), with the peaks fitted over their tops (fst_drake.events.frf.peak).
SWEEP = ["four_post.mode_duration_s=4", "duration=18"]
# Band-limited random heave, 8 s averaged over 2 s segments (7 at half overlap, 0.5 Hz resolution).
RANDOM = [
    "four_post.modes=[heave]",
    "four_post.signal=random",
    "four_post.mode_duration_s=8",
    "four_post.segment_s=2",
    "duration=10",
]
PADS = {
    "heave": np.array([1, 1, 1, 1.0]),
    "pitch": np.array([-1, -1, 1, 1.0]),
    "roll": np.array([1, -1, 1, -1.0]),
    "warp": np.array([1, -1, -1, 1.0]),
}


def _run(tmp_path_factory, name, overrides):
    from fst_drake.events import runner

    folder = tmp_path_factory.mktemp("four_post") / name
    folder, run = runner.run_scenario(SCENARIOS / "four_post.yaml", out=folder, overrides=overrides, progress=False)
    assert run.status == "ok", run.reason
    return folder, run


@pytest.fixture(scope="module")
def rig_run(tmp_path_factory):
    return _run(tmp_path_factory, "sweep", SWEEP)


@pytest.fixture(scope="module")
def random_run():
    """(None, run): simulated and its results computed, without the run folder's plots and files (the
    sweep's run tests those)."""
    from fst_drake.events import runner
    from fst_drake.events.four_post import EVENT
    from fst_drake.events.scenario import load_scenario
    from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle

    run = runner.simulate(load_scenario(SCENARIOS / "four_post.yaml", RANDOM), load_vehicle(DEFAULT_VEHICLE_DIR))
    assert run.status == "ok", run.reason
    run.results = EVENT.results(run)
    return None, run


def _smooth(h: np.ndarray, n: int = 5) -> np.ndarray:
    """|h| averaged over n bins (a sweep's single-record estimate ripples a few per cent bin to bin)."""
    return np.convolve(np.abs(h), np.ones(n) / n, "same")


def test_ride_and_wheel_hop_frequencies_against_the_quarter_car(rig_run):
    """The quarter car of each axle's corner (its sprung corner mass, unsprung mass, wheel rate, tire rate
    and damper rate), read by the rig's own rules: ride at the peak of the body's transmissibility (a
    damped peak, well above the undamped sqrt(k/m) with dampers near critical), wheel hop at the wheel's
    90 deg lag. Ride within 10 %, wheel hop within 15 %."""
    _, run = rig_run
    r = run.results
    assert "damped" in r["frequency_basis"] and "not undamped" in r["frequency_basis"]
    p = ride_models.parameters()
    f = np.arange(0.25, 30.0, 0.02)
    for axle, corner in (("front", "fl"), ("rear", "rl")):
        hs, hu = ride_models.quarter_car_frf(p, corner, f)
        ride = peak(f, hs, (0.5, 8.0))[0]
        hop = quadrature_frequency(f, hu, (8.0, 27.0))
        undamped = ride_models.quarter_car_undamped(p, corner)
        print(
            f"{axle}: rig ride {r[f'{axle}_ride_frequency_hz']:.2f} Hz, quarter car {ride:.2f} Hz "
            f"(undamped {undamped[0]:.2f}); rig hop {r[f'{axle}_wheel_hop_frequency_hz']:.1f} Hz, "
            f"quarter car {hop:.1f} Hz (undamped {undamped[1]:.1f})"
        )
        assert r[f"{axle}_ride_frequency_hz"] == pytest.approx(ride, rel=0.10)
        assert r[f"{axle}_wheel_hop_frequency_hz"] == pytest.approx(hop, rel=0.15)
        # Like with like: the damped quarter car's peak is not its undamped frequency.
        assert ride > 1.1 * undamped[0]
    assert 0.1 < r["heave_damping_ratio"] < 1.5


def test_frequency_response_matches_the_linear_models_below_15_hz(rig_run):
    """Body heave, pitch and roll over the pads' heave, pitch and roll, 1-15 Hz.

    The thesis's 9-DOF model matches heave and pitch (within 5 %) but not roll: its body rolls about
    its CG, which on pads that hold the tires sideways (a standing tire is a lateral spring of its carcass
    stiffness, 90 kN/m) would push the contact patches sideways. The multibody body rolls about an axis
    near its roll centres and sways: a coupled roll-sway mode near 4.5 Hz. The 9-DOF model completed by
    the body's lateral and yaw motion, the tires' lateral stiffness and damping and the suspension's
    kinematic lateral rates (ride_models.complete_matrices) matches all three within 10 %, and the
    body's sway itself (its CG's lateral motion over the pads' roll) within 10 %."""
    from fst_drake.events.common import ch_at
    from fst_drake.events.four_post import mode_responses, mode_signal

    folder, run = rig_run
    resp = mode_responses(run)
    p = ride_models.parameters()
    L = p.xy["fl"][0] - p.xy["rl"][0]
    track = 2 * p.xy["fl"][1]
    nine = ride_models.nine_dof_matrices(p)
    complete = ride_models.complete_matrices(p)
    cases = {"heave": (0, 1.0), "pitch": (1, 2.0 / L), "roll": (2, 2.0 / track)}  # q index, input per signal
    for mode, (q, gain) in cases.items():
        r = resp[mode]
        f = r["f_hz"]
        band = (f >= 1.0) & (f <= 15.0)
        rig = r["body"][band]
        for name, mats, tol in (("9-DOF", nine, 0.10), ("complete", complete, 0.10)):
            model = ride_models.frf(mats, f[band], PADS[mode])[q] / gain
            ratio = (_smooth(rig) / _smooth(model))[2:-2]
            f_model, f_rig = peak(f[band], model, (1.0, 8.0))[0], peak(f[band], rig, (1.0, 8.0))[0]
            print(
                f"{mode} against {name}: |rig / model| {ratio.min():.3f}-{ratio.max():.3f} over 1-15 Hz; "
                f"peak rig {f_rig:.2f} Hz, model {f_model:.2f} Hz"
            )
            if mode == "roll" and name == "9-DOF":
                # What the 9-DOF model lacks: it is off by more than half above the sway mode.
                assert ratio.min() < 0.6
                continue
            assert np.all(np.abs(ratio - 1.0) < tol), (mode, name, ratio.min(), ratio.max())
            assert f_rig == pytest.approx(f_model, rel=0.05)
    assert run.results["roll_frequency_hz"] == pytest.approx(
        peak(resp["roll"]["f_hz"], resp["roll"]["body"], (0.5, 8))[0]
    )
    # The sway: the CG's lateral motion, from the chassis channels (small angles), over the pads' roll.
    s = run.scenario.four_post
    t = ch_at(run, "time_s")
    sig, k = mode_signal(s, t)
    sel = k == s.modes.index("roll")
    y_cg = ch_at(run, "y_m") + p.cg[0] * ch_at(run, "yaw_rad") - p.cg[2] * ch_at(run, "roll_rad")
    f, h, _ = frf_h1(2.0 * sig[sel] / track, y_cg[sel], float(np.median(np.diff(t))))
    band = (f >= 1.0) & (f <= 12.0)
    model = ride_models.frf(complete, f[band], PADS["roll"])[7] / (2.0 / track)
    ratio = (_smooth(h[band]) / _smooth(model))[2:-2]
    print(f"sway |rig / model| {ratio.min():.3f}-{ratio.max():.3f} over 1-12 Hz, peak {np.abs(model).max():.2f} m/rad")
    assert np.all(np.abs(ratio - 1.0) < 0.10)
    # The run folder holds frf.csv and a plot per mode.
    assert (folder / "frf.csv").is_file()
    for mode in PADS:
        assert (folder / "plots" / f"frf_{mode}.png").is_file()


def test_random_excitation_gives_the_sweeps_frequency_response(rig_run, random_run):
    """The band-limited random heave's H1 estimate (Welch over 7 segments of 2 s) against the sine sweep's:
    the body's heave and the tire loads within 10 % over 2-25 Hz, where the random signal excites the car
    well (coherence above 0.9); the ride frequencies read off it within 5 %."""
    from fst_drake.events.four_post import mode_responses

    sweep = mode_responses(rig_run[1])["heave"]
    rnd = mode_responses(random_run[1])["heave"]
    f = rnd["f_hz"]
    band = (f >= 2.0) & (f <= 25.0)
    assert np.all(rnd["coherence"][band] > 0.9), rnd["coherence"][band].min()
    for key in ("body", "z_front", "z_rear", "fl_fz", "rl_fz"):
        sel = band & (f >= (3.0 if key.endswith("_fz") else 2.0))
        ref = np.interp(f[sel], sweep["f_hz"], _smooth(sweep[key]))
        ratio = np.abs(rnd[key][sel]) / ref
        print(f"random / sweep, {key}: {ratio.min():.3f}-{ratio.max():.3f}")
        assert np.all(np.abs(ratio - 1.0) < 0.10), (key, ratio.min(), ratio.max())
    for key in ("front_ride_frequency_hz", "rear_ride_frequency_hz", "heave_frequency_hz"):
        assert random_run[1].results[key] == pytest.approx(rig_run[1].results[key], rel=0.05)


def _warp_static(p) -> dict:
    """Static warp, per metre of the fl pad's rise: the tire loads' change with and without the anti-roll
    bars, and the body's roll.

    Each axle is a roll spring between its pads and the body: the suspension's roll stiffness at the
    pads (the K&C rig's roll test on the rigid car: pad loads by virtual work, d moment / d roll at
    design) in series with the tires' (k_t t^2 / 2). The pads roll the front by 2/t_f and the rear by
    -2/t_r per metre; the free body rolls until the two axles' moments cancel, so each carries
    K_f K_r (2/t_f + 2/t_r) / (K_f + K_r) and a tire's load changes by that over its track."""
    from fst_drake.kc.kinematic_tests import KinematicRig
    from fst_drake.kc.run import rigid_car
    from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle

    rig = KinematicRig(rigid_car(load_vehicle(DEFAULT_VEHICLE_DIR)))
    lo, hi = rig.roll([-0.25, 0.25])
    out = {}
    for arb, col in (("with_arb", "roll_moment_Nm"), ("no_arb", "roll_moment_no_arb_Nm")):
        K = {}
        for axle, corner in (("front", "fl"), ("rear", "rl")):
            k_susp = (hi[f"{axle}_{col}"] - lo[f"{axle}_{col}"]) / math.radians(0.5)
            t = rig.design_track[axle]
            k_tire = 0.5 * p.k_t[corner] * t * t
            K[axle] = 1.0 / (1.0 / k_susp + 1.0 / k_tire)
        tf, tr = rig.design_track["front"], rig.design_track["rear"]
        moment = K["front"] * K["rear"] * (2.0 / tf + 2.0 / tr) / (K["front"] + K["rear"])
        out[arb] = {"fl": moment / tf, "fr": -moment / tf, "rl": -moment / tr, "rr": moment / tr}
    return out


def test_warp_moves_the_diagonals_and_loads_them_as_the_static_calculation_says(rig_run):
    """Warp: diagonal pads in phase (fl with rr, against fr and rl). By the car's left-right symmetry
    the CG neither heaves nor pitches (under 5 % of the heave mode's response below 1.5 Hz; 2.6 % and
    0.3 % measured). At low frequency (0.5-1.5 Hz, well below every mode the warp excites) the tire
    loads are the static warp's: with the anti-roll bars within 5 % (without them the figure is 17 % lower: the bars carry
    a share of the warp the test sees), in phase along the diagonals, rear over front as t_f / t_r."""
    from fst_drake.events.four_post import mode_responses, pad_heights

    _, run = rig_run
    s = run.scenario.four_post
    t = np.arange(s.settle_s, s.settle_s + len(s.modes) * s.mode_duration_s, 0.01)
    z = pad_heights(s, t)
    w = (t >= s.settle_s + s.modes.index("warp") * s.mode_duration_s) & (
        t < s.settle_s + (s.modes.index("warp") + 1) * s.mode_duration_s
    )
    assert np.abs(z["fl"][w]).max() > 1e-3
    np.testing.assert_allclose(z["rr"][w], z["fl"][w])
    np.testing.assert_allclose(z["fr"][w], -z["fl"][w])
    np.testing.assert_allclose(z["rl"][w], -z["fl"][w])

    resp = mode_responses(run)
    warp, heave = resp["warp"], resp["heave"]
    f = warp["f_hz"]
    low = (f >= 0.5) & (f <= 1.5)
    cg = np.abs(warp["z_cg"][low]) / np.abs(heave["z_cg"][low])
    pitch = np.abs(warp["z_front"][low] - warp["z_rear"][low]) / np.abs(heave["z_front"][low])
    print(f"warp / heave at the CG below 1.5 Hz: heave {cg.max():.4f}, pitch {pitch.max():.4f}")
    assert cg.max() < 0.05 and pitch.max() < 0.05
    static = _warp_static(ride_models.parameters())
    for c in ("fl", "fr", "rl", "rr"):
        rig = np.median(np.abs(warp[f"{c}_fz"][low]))
        print(
            f"{c}: |dFz / warp| {rig:.0f} N/m, static {abs(static['with_arb'][c]):.0f} N/m "
            f"(no bars {abs(static['no_arb'][c]):.0f})"
        )
        assert rig == pytest.approx(abs(static["with_arb"][c]), rel=0.05)
        assert abs(rig / abs(static["no_arb"][c]) - 1.0) > 0.10
        phase = np.angle(warp[f"{c}_fz"][low] / warp["fl_fz"][low])
        expected = 0.0 if static["with_arb"][c] * static["with_arb"]["fl"] > 0 else np.pi
        assert np.all(np.abs(np.angle(np.exp(1j * (phase - expected)))) < math.radians(5.0))
    ratio = np.median(np.abs(warp["rr_fz"][low] / warp["fl_fz"][low]))
    assert ratio == pytest.approx(abs(static["with_arb"]["rr"] / static["with_arb"]["fl"]), rel=0.02)
