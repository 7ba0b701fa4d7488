"""The car's measured limits against independent readings of the same runs.

- The lateral_limit event's limit is the lateral acceleration the car held: the chassis's own
  accelerometer over the same window, and the forward speed squared over the CG's distance from the
  circle's centre, agree with it; past it the car leaves the circle.
- The envelope's drive (its power chain, fst_drake/lapsim/drive.py) against the acceleration run:
  the multibody car's a_x on the power-limited part of the run.
"""

from __future__ import annotations

import numpy as np
import pytest

from fst_drake.constants import G
from fst_drake.events import lateral_limit
from tests.events.conftest import event_run


@pytest.fixture(scope="module")
def run15():
    return event_run("lateral_limit", "lateral_limit.radius_m=15.0")


def test_event_settings_are_the_defaults_of_the_scenario():
    from fst_drake.events.scenario import load_scenario
    from tests.conftest import SCENARIOS

    sc = load_scenario(SCENARIOS / "lateral_limit.yaml")
    assert sc.lateral_limit == lateral_limit.LateralLimitDef()


def test_the_speed_ramp_raises_v2_over_r_at_the_set_rate():
    st = lateral_limit.LateralLimitDef(radius_m=10.0, start_fraction=0.5, end_fraction=1.0, ay_rate_mps2_per_s=0.5)
    tab = np.array(lateral_limit.speed_table(st, ay_computed=14.0))
    ay = tab[:, 1] ** 2 / st.radius_m
    assert ay[0] == pytest.approx(7.0) and ay[-1] == pytest.approx(14.0)
    ramp = tab[:, 0] >= st.settle_s
    np.testing.assert_allclose(np.diff(ay[ramp]) / np.diff(tab[ramp, 0]), 0.5, rtol=1e-9)


@pytest.mark.slow
def test_the_limit_is_what_the_car_held(run15):
    r = run15.results
    assert run15.status == "ok" and r["limit_reached"], run15.reason
    a = r["lateral_limit_mps2"]
    ch = run15.channels
    t = ch["time_s"]
    st = run15.scenario.lateral_limit
    window = np.abs(t - r["time_at_limit_s"]) <= 0.5 * st.window_s
    # The chassis accelerometer (body-frame a_y at the CG, a different reading of the same motion).
    assert np.mean(ch["ay_mps2"][window]) == pytest.approx(a, rel=0.02)
    # The forward speed squared over the CG's radius (the CG's sideslip makes v_x a little less than v).
    h = lateral_limit.held(run15)
    v_x = ch["speed_mps"][window]
    assert np.mean(v_x**2 / h["r"][window]) == pytest.approx(a, rel=0.02)
    # On the radius while it held it, off it after: the best it held is the limit, not a transient.
    assert np.max(np.abs(h["r"][window] - h["r0"])) <= st.hold_m
    assert np.max(np.abs(h["r"] - h["r0"])[t > r["time_at_limit_s"]]) > st.hold_m
    # Short of the computed envelope (peak friction at every tire, no camber, no transient) but near it.
    assert 0.8 < r["measured_over_computed"] < 1.0
    # The rule of thumb of an FS car on slicks with a wing: 1.3-1.8 g.
    assert 1.3 < a / G < 1.8


@pytest.mark.slow
def test_the_envelopes_drive_is_the_acceleration_runs(acceleration):
    """On the power-limited part of the acceleration run (20-33 m/s, the battery's 80 kW) the car's
    a_x and the envelope's a_x,drive at its speed agree within 2 %; the envelope without the losses
    after the gearbox (the hub power over the speed, less drag) is more than 5 % above the car."""
    from fst_drake.lapsim.envelope import _axle_loads, car_envelope
    from fst_drake.mechanics.weight_transfer import mass_properties

    ch = acceleration.channels
    v, ax = ch["speed_mps"], ch["ax_mps2"]
    sel = (v > 22.0) & (v < 33.0)
    assert sel.sum() > 50
    assert np.all(ch["battery_power_W"][sel] > 0.99 * 80e3)
    env = car_envelope(acceleration.vehicle)
    ratio = ax[sel] / env.ax_drive(v[sel])
    assert np.all(np.abs(ratio - 1.0) < 0.02), (ratio.min(), ratio.max())
    pt = acceleration.vehicle.powertrain
    m = mass_properties(acceleration.vehicle).mass
    drag = _axle_loads(acceleration.vehicle, v[sel])[7]
    lossless = (80e3 * pt.motor.efficiency * pt.gearbox.efficiency / v[sel] - drag) / m
    assert np.all(lossless > 1.05 * ax[sel])


@pytest.mark.slow
def test_measure_limit_writes_the_file_the_laps_then_plan_on(tmp_path):
    """``fst-drake measure-limit`` on one radius of a copy of the car: the file it writes holds what the
    run found, and ``fst-drake lapsim`` on that car then says its lateral limit is measured."""
    import json
    import shutil

    from fst_drake.cli.main import main
    from fst_drake.vehicle import lateral_limit_def as ld
    from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle

    car = tmp_path / "car"
    shutil.copytree(DEFAULT_VEHICLE_DIR, car)
    (car / ld.FILE_NAME).unlink()
    assert main(["measure-limit", "--vehicle", str(car), "--radii", "15", "--out", str(tmp_path / "runs")]) == 0
    ll = ld.read(car)
    assert ll.vehicle_hash == ld.vehicle_hash(load_vehicle(car))
    (p,) = ll.points
    res = json.loads((tmp_path / "runs" / "radius_15m" / "summary.json").read_text())["results"]
    assert p.radius_m == 15.0
    assert p.lateral_limit_mps2 == pytest.approx(res["lateral_limit_mps2"], rel=1e-5)
    assert p.speed_mps == pytest.approx(res["speed_at_limit_mps"], rel=1e-5)
    from tests.conftest import SCENARIOS

    track = str(SCENARIOS.parent / "models" / "tracks" / "autocross.yaml")
    assert main(["lapsim", track, "--vehicle", str(car), "--no-plots", "--out", str(tmp_path / "l1")]) == 0
    s = json.loads((tmp_path / "l1" / "summary.json").read_text())
    assert s["method"]["envelope_lateral_limit"] == "measured"
    # Bad radii: one line, exit 2.
    assert main(["measure-limit", "--vehicle", str(car), "--radii", "15,x"]) == 2


@pytest.mark.slow
def test_a_radius_the_car_does_not_settle_onto_is_measured_again_with_a_longer_settle(tmp_path):
    """The ev4wd leaves the 50 m circle from its straight start before its limit: the first run at
    that radius does not reach the limit, the second (a longer settle from a lower start) does, and
    the measured point is the second run's, with the file's method saying so."""
    import json
    from pathlib import Path

    repo = Path(__file__).resolve().parents[2]
    ll, folders = lateral_limit.measure(repo / "models" / "ev4wd", (50.0,), tmp_path / "m")
    first, second = (json.loads((Path(f) / "summary.json").read_text())["results"] for f in folders)
    assert not (first.get("lateral_limit_mps2") and first.get("limit_reached"))
    assert second["limit_reached"] and second["lateral_limit_mps2"] == ll.points[0].lateral_limit_mps2
    assert "measured again" in ll.method and "settle_s=6" in ll.method
