"""The four-post rig against independent linear models of the same car (tests/roads/ride_models.py):
the quarter car of each corner and the thesis's 9-DOF vibrational model."""

from __future__ import annotations

import numpy as np
import pytest

from fst_drake.events.frf import peak, quadrature_frequency
from tests.conftest import SCENARIOS
from tests.roads import ride_models

pytestmark = pytest.mark.slow

# Sweeps of 8 s per mode (0.125 Hz resolution): heave, pitch, roll.
RIG = ["four_post.modes=[heave, pitch, roll]", "four_post.mode_duration_s=8", "duration=26"]


@pytest.fixture(scope="module")
def rig_run(tmp_path_factory):
    from fst_drake.events import runner

    folder = tmp_path_factory.mktemp("four_post") / "rig"
    folder, run = runner.run_scenario(SCENARIOS / "four_post.yaml", out=folder, overrides=RIG, progress=False)
    assert run.status == "ok", run.reason
    return folder, run


def test_ride_and_wheel_hop_frequencies_against_the_quarter_car(rig_run):
    """The quarter car of each axle's corner (its sprung corner mass, unsprung mass, wheel rate, tire rate
    and damper rate), read by the same rules: the peak of the body's transmissibility, the wheel's 90 deg
    lag. Ride within 10 %, wheel hop within 15 %."""
    _, run = rig_run
    r = run.results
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
    assert 0.1 < r["heave_damping_ratio"] < 1.5


def test_frequency_response_matches_the_nine_dof_model_below_15_hz(rig_run, tmp_path):
    """Body heave over pad heave and body pitch over the pads' pitch: the rig's FRF magnitudes against
    the linear 9-DOF model's within 25 % over 1-15 Hz (they agree within about 5 %), and their peaks
    within 10 %. Roll only up to 2.5 Hz: above it the multibody car's body sways sideways on the
    tires' lateral compliance about its roll centres (a roll-sway mode near 4.5 Hz, the body moving
    ~0.5 m sideways per metre of pad), a degree of freedom the 9-DOF model does not have."""
    from fst_drake.events.four_post import mode_responses

    folder, run = rig_run
    resp = mode_responses(run)
    p = ride_models.parameters()
    L = p.xy["fl"][0] - p.xy["rl"][0]
    track = 2 * p.xy["fl"][1]
    cases = {  # mode: (pad pattern per unit signal, model output from q, input per unit signal)
        "heave": (np.array([1, 1, 1, 1.0]), lambda H: H[0], 1.0),
        "pitch": (np.array([-1, -1, 1, 1.0]), lambda H: H[1], 2.0 / L),
        "roll": (np.array([1, -1, 1, -1.0]), lambda H: H[2], 2.0 / track),
    }
    for mode, (pads, out, gain) in cases.items():
        r = resp[mode]
        f = r["f_hz"]
        band = (f >= 1.0) & (f <= (2.5 if mode == "roll" else 15.0))
        model = out(ride_models.nine_dof_frf(p, f[band], pads)) / gain
        rig = r["body"][band]
        # Smoothed over 0.5 Hz: the sweep's single-record estimate is noisy bin to bin.
        k = np.ones(5) / 5
        ratio = np.convolve(np.abs(rig), k, "same")[2:-2] / np.convolve(np.abs(model), k, "same")[2:-2]
        f_model = peak(f[band], model, (1.0, 8.0))[0]
        f_rig = peak(f[band], rig, (1.0, 8.0))[0]
        print(
            f"{mode}: |rig / 9-DOF| {ratio.min():.2f}-{ratio.max():.2f} over 1-{f[band][-1]:.1f} Hz; "
            f"peak rig {f_rig:.2f} Hz, 9-DOF {f_model:.2f} Hz"
        )
        if mode == "roll":
            assert np.all(np.abs(ratio - 1.0) < 0.10), (mode, ratio.min(), ratio.max())
            continue
        assert np.all(np.abs(ratio - 1.0) < 0.25), (mode, ratio.min(), ratio.max())
        assert f_rig == pytest.approx(f_model, rel=0.10)
    assert run.results["pitch_frequency_hz"] == pytest.approx(
        peak(resp["pitch"]["f_hz"], resp["pitch"]["body"], (0.5, 8.0))[0]
    )
    # The run folder holds frf.csv and a plot per mode.
    assert (folder / "frf.csv").is_file()
    for mode in cases:
        assert (folder / "plots" / f"frf_{mode}.png").is_file()
