"""The ride event on real roads: the ride rms scales with the road's amplitude in the linear range,
the run folder keeps the road, and a bump under one wheel keeps every upright's free-body balance."""

from __future__ import annotations

import numpy as np
import pytest

from tests.conftest import SCENARIOS

pytestmark = pytest.mark.slow

# 30 km/h over 3 s: 25 m of road after the 5 m lead-in, past measure_from_m = 8 m about 17 m
# (the ride and wheel-hop modes, 3-20 Hz, are 0.4-2.8 m waves at this speed).
RIDE = ["duration=3.0", "ride.speed_kmh=30", "ride.measure_from_m=8", "road.surface.seed=4", "road.surface.length_m=60"]


@pytest.fixture(scope="module")
def ride_runs(tmp_path_factory):
    from fst_drake.events import runner

    out = {}
    for c in ("B", "C"):
        folder = tmp_path_factory.mktemp("ride") / f"ride_{c}"
        out[c] = runner.run_scenario(
            SCENARIOS / "ride.yaml", out=folder, overrides=RIDE + [f"road.surface.class={c}"], progress=False
        )
    return out


def test_ride_rms_doubles_from_class_b_to_c(ride_runs):
    """Same seed, one class up: the road's heights double (ISO 8608: x4 in PSD). With the bump stops
    clear and every tire on the ground the car is close to linear, so every ride figure doubles."""
    res = {c: run.results for c, (_, run) in ride_runs.items()}
    for c in "BC":
        assert ride_runs[c][1].status == "ok", ride_runs[c][1].reason
        assert res[c]["bump_stop_contact_s"] == 0.0
        assert min(res[c][f"{k}_fz_min_N"] for k in ("fl", "fr", "rl", "rr")) > 0.0
    ratio = res["C"]["sprung_accel_rms_mps2"] / res["B"]["sprung_accel_rms_mps2"]
    print(
        f"sprung rms B {res['B']['sprung_accel_rms_mps2']:.3f}, C {res['C']['sprung_accel_rms_mps2']:.3f} "
        f"m/s^2 (ratio {ratio:.3f}); Wk B {res['B']['sprung_accel_wk_rms_mps2']:.3f}, "
        f"C {res['C']['sprung_accel_wk_rms_mps2']:.3f}; fl Fz rms B {res['B']['fl_fz_variation_rms_pct']:.1f} %, "
        f"C {res['C']['fl_fz_variation_rms_pct']:.1f} %"
    )
    assert ratio == pytest.approx(2.0, rel=0.15)
    for k in ("sprung_accel_wk_rms_mps2", "fl_fz_variation_rms_pct", "rr_fz_variation_rms_pct"):
        assert res["C"][k] / res["B"][k] == pytest.approx(2.0, rel=0.15), k


def test_run_folder_keeps_the_road(ride_runs):
    from fst_drake.tires.road_build import PROFILE_FILE

    folder, run = ride_runs["C"]
    data = np.loadtxt(folder / PROFILE_FILE, delimiter=",", skiprows=1)
    assert data.shape[1] == 3 and data[-1, 0] == pytest.approx(60.0)
    road = run.cd.systems["road"]
    # The file's tracks are the road as described, at the front wheels' tracks (+-0.62 m).
    i = np.searchsorted(data[:, 0], 30.0)
    assert data[i, 1] == pytest.approx(road.raw_track(0.62)[i], abs=1e-8)
    assert np.std(data[data[:, 0] > 5, 1]) > 0.005  # class C: about 16 mm rms over 0.01-10 cycle/m


BUMP_X_M = 8.0
BUMP = [
    "duration=1.9",
    "ride.speed_kmh=30",
    "ride.measure_from_m=1",
    "road.surface.type=flat",
    "output.full_rate_loads=true",
    f"road.obstacles=[{{type: bump, x_m: {BUMP_X_M}, height_m: 0.03, length_m: 0.4, side: left}}]",
]


@pytest.fixture(scope="module")
def bump_run(tmp_path_factory):
    from fst_drake.events import runner

    folder = tmp_path_factory.mktemp("bump") / "bump"
    return runner.run_scenario(SCENARIOS / "ride.yaml", out=folder, overrides=BUMP, progress=False)


def test_bump_under_one_wheel_closes_the_free_body_balance(bump_run):
    """A 30 mm bump under the left wheels: the link forces (constraint law), the tire wrench on the
    sloped road, gravity and each upright's inertia balance at every plant step over it."""
    from fst_drake.constants import G
    from fst_drake.mechanics.free_body import force_residuals, upright_closure

    _, run = bump_run
    assert run.status == "ok", run.reason
    t = run.full_times
    x_front = run.channels["x_m"]
    # From just before the front wheel meets the bump until the rear wheel has left it.
    t_on = np.interp(BUMP_X_M - 0.3, x_front, run.channels["time_s"])
    t_off = np.interp(BUMP_X_M + 0.4 + 1.575 + 0.3, x_front, run.channels["time_s"])
    steps = np.nonzero((t >= t_on) & (t <= t_off))[0][::2]
    road = run.cd.systems["road"]
    res = upright_closure(
        run.cd.car,
        t,
        run.full_states,
        run.full_tire_rows,
        run.tire_channel_names,
        steps,
        drive_torques=run.full_drive_torques,
        road=road,
    )
    # The bump really loads the left wheels and not the right ones.
    fz = run.channels["fl_Fz_N"]
    static = (run.vehicle.chassis.sprung.mass + run.vehicle.chassis.driver.mass) * G / 4
    sel = (run.channels["time_s"] >= t_on) & (run.channels["time_s"] <= t_off)
    assert fz[sel].max() > 1.3 * fz[run.channels["time_s"] < t_on].mean()
    assert np.ptp(run.channels["fr_Fz_N"][sel]) < 0.5 * np.ptp(fz[sel])
    assert static > 0
    print(f"fl Fz peak {fz[sel].max():.0f} N; free-body residual {res.max_residual_N:.3g} N")
    assert res.max_residual_N < 2.0, f"free-body residual {res.max_residual_N:.3g} N"
    hand = force_residuals(
        run.cd.car,
        run.full_states,
        run.full_tire_rows,
        run.tire_channel_names,
        res.steps,
        res.from_constraints,
        road=road,
    )
    assert np.abs(hand).max() < 2.0
    # On the flat-road assumption the same balance does not close over the bump's slopes: the test
    # can tell (the road's normal is used, not assumed).
    flat = upright_closure(
        run.cd.car,
        t,
        run.full_states,
        run.full_tire_rows,
        run.tire_channel_names,
        steps,
        drive_torques=run.full_drive_torques,
    )
    assert flat.max_residual_N > 5.0 * max(res.max_residual_N, 0.2)


def test_loads_pick_up_the_bump_strike(bump_run, tmp_path):
    """``fst-drake loads`` on the bump run: the left front pushrod's largest compression is the bump
    strike (the front wheel on the bump), not the run's start or end, and its governing case poses
    the car on the bump's road."""
    from fst_drake.events.run_folder import RunFolder
    from fst_drake.loads.runs.run_loads import analyse_runs

    folder, run = bump_run
    rf = RunFolder(folder)
    res = analyse_runs([rf], tmp_path / "loads", min_force_N=100.0, plots=False)
    e = res.extremes["fl_pushrod_N"]["compression"]
    x_at = float(rf.channels["x_m"][e.sample])
    assert BUMP_X_M - 0.2 < x_at < BUMP_X_M + 0.6, x_at  # the front axle over the 0.4 m bump
    static = float(np.median(rf.channels["fl_pushrod_N"][rf.channels["x_m"] < BUMP_X_M - 1.0]))
    print(f"fl pushrod: static {static:.0f} N, bump strike {e.force_N:.0f} N ({e.force_N / static:.2f} x static)")
    assert e.force_N < 1.5 * static  # compression: more negative than the static load
    assert (tmp_path / "loads" / "load_cases.csv").is_file()
