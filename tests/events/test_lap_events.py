"""The lap events (autocross, endurance): settings, track resolution, layout, results on constructed paths,
and (slow) the driver holding the car inside the edges of the project's autocross."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fst_drake.errors import InputError
from fst_drake.events import lap
from fst_drake.events.registry import get_event
from fst_drake.events.scenario import load_scenario
from fst_drake.tracks.readers import read_track
from fst_drake.vehicle.vehicle import load_vehicle

REPO = Path(__file__).resolve().parents[2]


def test_scenarios_load_and_resolve_the_shipped_tracks():
    for name in ("autocross", "endurance"):
        sc = load_scenario(REPO / "scenarios" / f"{name}.yaml")
        assert Path(sc.settings.track) == (REPO / "models" / "tracks" / f"{name}.yaml").resolve()


def test_track_relative_to_the_scenario_file(tmp_path):
    (tmp_path / "t").mkdir()
    (tmp_path / "t" / "oval.yaml").write_text(
        "closed: true\nwidth_m: 4.0\nsegments:\n- {line: 40.0}\n- {arc: [15.0, 180.0]}\n- {line: 40.0}\n"
        "- {arc: [15.0, 180.0]}\n"
    )
    sc_file = tmp_path / "e.yaml"
    sc_file.write_text("event: endurance\ntime_step: 0.002\nduration: 10\nendurance: {track: t/oval.yaml, laps: 2}\n")
    sc = load_scenario(sc_file)
    assert Path(sc.endurance.track) == (tmp_path / "t" / "oval.yaml").resolve()
    tr = read_track(sc.endurance.track)
    assert tr.length == pytest.approx(80.0 + 2 * math.pi * 15.0, rel=1e-3)
    assert lap.lap_count(sc.endurance, tr) == 2
    sc.endurance.laps = 0
    assert lap.lap_count(sc.endurance, tr) == math.ceil(22000.0 / tr.length)


def test_missing_track_is_one_line_exit_2(tmp_path):
    sc_file = tmp_path / "a.yaml"
    sc_file.write_text("event: autocross\ntime_step: 0.002\nduration: 10\nautocross: {track: nowhere.csv}\n")
    r = subprocess.run(
        [sys.executable, "-m", "fst_drake.cli.main", "run", str(sc_file), "--out", str(tmp_path / "run")],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"},
    )
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "autocross.track" not in lines[0] and "track: expected a track file" in lines[0]
    assert not (tmp_path / "run").exists()


def test_endurance_refuses_an_open_track(tmp_path):
    sc_file = tmp_path / "e.yaml"
    sc_file.write_text(
        f"event: endurance\ntime_step: 0.002\nduration: 10\n"
        f"endurance: {{track: {REPO / 'models' / 'tracks' / 'autocross.yaml'}}}\n"
    )
    with pytest.raises(InputError, match="closed track"):
        load_scenario(sc_file)


def test_layout_has_cones_and_racing_line():
    sc = load_scenario(REPO / "scenarios" / "autocross.yaml")
    lay = get_event("autocross").layout(sc.autocross)
    names = {b.name for b in lay.bands}
    assert {"edge_left", "edge_right", "racing_line"} <= names
    tr = read_track(sc.autocross.track)
    assert len(lay.cones) == len(tr.cones_left) + len(tr.cones_right) + len(tr.cones_timing)
    line = next(b for b in lay.bands if b.name == "racing_line").points
    # The line stays inside the lane, at least the default margin from each edge (to 5 cm).
    s, d = lap.centre_projection(tr, line, tr.closed)
    wl = np.interp(s, tr.s, tr.width_left)
    assert np.all(d <= wl - lap.DEFAULT_LINE_MARGIN_M + 0.05)
    assert np.all(d >= -(wl - lap.DEFAULT_LINE_MARGIN_M) - 0.05)


def test_centre_projection_unwraps_laps():
    tr = read_track(REPO / "models" / "tracks" / "endurance.yaml")
    pts = np.vstack([tr.centre, tr.centre, tr.centre[:10]])
    s, d = lap.centre_projection(tr, pts, True)
    assert np.all(np.diff(s) > 0)
    assert s[-1] - s[0] == pytest.approx(2 * tr.length + tr.s[9], rel=1e-3)
    assert np.max(np.abs(d)) < 1e-6


def test_crossings_and_cones_hit_on_constructed_paths():
    t = np.linspace(0, 10, 1001)
    s = 5.0 * t  # 5 m/s
    assert lap.crossings(t, s, [10.0, 40.0]) == pytest.approx([2.0, 8.0])
    tr = read_track(REPO / "models" / "tracks" / "autocross.yaml")
    # A wheel along the centre line hits no cone; one along the left cones hits each it passes.
    centre = {"fl": tr.centre}
    assert lap.cones_hit(tr, centre, 0.09) == 0
    left = {"fl": tr.cones_left[:10] + np.array([0.05, 0.0])}
    assert lap.cones_hit(tr, left, 0.09) >= 10
    # All four wheels outside the right edge over one stretch: one excursion.
    t_ = tr.tangents()
    n = np.column_stack([-t_[:, 1], t_[:, 0]])
    off = tr.centre - n * 0.0
    off[100:150] = tr.centre[100:150] - n[100:150] * (tr.width_right[100:150, None] + 1.0)
    count, flag = lap.off_course(tr, {c: off for c in ("fl", "fr", "rl", "rr")}, False)
    assert count == 1 and flag.sum() == 50


def test_energy_keys_none_without_a_battery():
    class Run:
        channels = {"time_s": np.zeros(3)}

    e = lap.energy(Run())
    assert e == {"energy_used_kWh": None, "energy_regen_kWh": None, "max_battery_power_kW": None, "final_soc": None}


def test_the_endurance_power_limit_is_the_cars_and_the_plans():
    """``endurance.power_limit_W`` (a team's energy strategy) lowers the accumulator's limit of the car
    the event runs, and so of the plan made from it: at a speed where both are power-limited the
    motors' acceleration (drag added back) scales with the power at the battery (the same drivetrain
    efficiency chain: within a few per cent, the efficiency map moves with torque). Above the car's
    own limit, or 0, the car's own stays."""
    from fst_drake.lapsim.envelope import car_envelope

    ev = get_event("endurance")
    vehicle = load_vehicle()
    own = vehicle.powertrain.accumulator.power_limit_W
    sc = load_scenario(REPO / "scenarios" / "endurance.yaml", ["endurance.power_limit_W=30000"])
    capped = ev.adjust_vehicle(sc, vehicle)
    assert capped.powertrain.accumulator.power_limit_W == 30000.0
    assert vehicle.powertrain.accumulator.power_limit_W == own  # the loaded car untouched
    for value in ("0", "90000"):
        sc_own = load_scenario(REPO / "scenarios" / "endurance.yaml", [f"endurance.power_limit_W={value}"])
        assert ev.adjust_vehicle(sc_own, vehicle).powertrain.accumulator.power_limit_W == own
    full, low = car_envelope(ev.adjust_vehicle(sc_own, vehicle)), car_envelope(capped)
    v = 25.0  # m/s: power-limited at 30 kW and at 80 kW (base speed ~ 5000 rpm is ~14 m/s)
    motor_full = float(np.interp(v, full.v, full._motor))
    motor_low = float(np.interp(v, low.v, low._motor))
    assert motor_low / motor_full == pytest.approx(30000.0 / own, rel=0.05)


@pytest.mark.slow
def test_autocross_driver_holds_the_car_inside_the_edges(tmp_path):
    from fst_drake.events.run_folder import RunFolder
    from fst_drake.events.runner import run_scenario

    folder, run = run_scenario(REPO / "scenarios" / "autocross.yaml", out=tmp_path / "ac", progress=False)
    r = RunFolder(folder).results
    assert run.status == "ok", run.reason
    assert r["completed"]
    assert r["off_course"] == 0
    tr = read_track(run.scenario.autocross.track)
    # Never off course (FS rules: all four wheels outside the edges): at every sample at least one
    # wheel's contact centre is inside the lane, checked here wheel by wheel, independently of
    # lap.off_course.
    inside = None
    for xy in lap.wheel_xy(run).values():
        s, d = lap.centre_projection(tr, xy, False)
        sl = np.clip(s, 0, tr.s[-1])
        ok = (d < np.interp(sl, tr.s, tr.width_left)) & (d > -np.interp(sl, tr.s, tr.width_right))
        inside = ok if inside is None else inside | ok
    assert inside.all()
    # No faster than the QSS lap of the car's own envelope (a point mass at the limit everywhere).
    assert r["best_lap_s"] > r["qss_lap_s"]
    # Within 5 % of the QSS lap of the car's own envelope (issue 14): the envelope with the lateral
    # limit the multibody car measured on its own (the vehicle folder's lateral_limit.yaml, of this
    # car) and the power chain it has, no driver's margins; made here from the lap-time simulator's
    # parts, and the lap timed here from the CG's own crossings of the start and finish lines.
    from fst_drake.lapsim.envelope import lap_envelope
    from fst_drake.lapsim.lap import car_width, plan_on_line
    from fst_drake.mechanics.weight_transfer import mass_properties
    from fst_drake.tracks.racing_line import minimum_curvature

    st = run.scenario.autocross
    env = lap_envelope(run.vehicle, run.scenario.road.friction_scale)
    assert env.lateral == "measured" and r["envelope_lateral_limit"] == "measured"
    line = minimum_curvature(tr, 0.5 * car_width(run.vehicle) + 0.5)
    qss = plan_on_line(tr, line, env, True, st.staging_m).lap_time_s
    assert qss == pytest.approx(r["qss_lap_s"], rel=1e-6)
    x_cg = float(mass_properties(run.vehicle).cg[0])
    ch = run.channels
    cg = np.column_stack([ch["x_m"] + x_cg * np.cos(ch["yaw_rad"]), ch["y_m"] + x_cg * np.sin(ch["yaw_rad"])])
    tan = tr.tangents()
    js = [int(np.argmin(np.hypot(*(tr.centre - p).T))) for p in cg]
    along = np.array([tr.s[j] + (p - tr.centre[j]) @ tan[j] for j, p in zip(js, cg)])
    t = ch["time_s"]
    lap_s = t[np.argmax(along >= tr.finish)] - t[np.argmax(along >= tr.start_s)]
    assert abs(lap_s - r["best_lap_s"]) < 0.05
    assert lap_s < 1.05 * qss, (lap_s, qss)
    # Streamed to the run folder as it went; the complete folder holds the usual files only.
    assert not list(folder.glob("stream*"))
