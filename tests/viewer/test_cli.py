"""The command line: ``fst-drake view`` (replay, HTML export) and ``fst-drake run --view``."""

from __future__ import annotations

import gc
import shutil

import numpy as np
import pytest

from fst_drake.cli.main import build_parser, main
from tests.conftest import SCENARIOS
from tests.viewer.html_commands import animation, meshcat_commands


def test_view_html_writes_one_page_and_exits(run_folder, tmp_path, capsys):
    out = tmp_path / "mail" / "replay.html"
    assert main(["view", str(run_folder), "--html", str(out), "--fps", "20"]) == 0
    said = capsys.readouterr()
    assert f"wrote {out}" in said.out and "MB" in said.out
    assert "Meshcat listening" not in said.err  # a recorder only: no URL to tell
    assert 2e6 < out.stat().st_size < 8e6
    assert not out.with_name("replay.html.partial").exists()
    assert animation(meshcat_commands(out.read_text(encoding="utf-8"))).fps == pytest.approx(20.0)


def test_view_rejects_what_is_not_a_run_folder(tmp_path, capsys, run_folder):
    assert main(["view", str(tmp_path / "nowhere"), "--html", str(tmp_path / "x.html")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("fst-drake: ") and "expected a run folder" in err and "\n" not in err

    broken = tmp_path / "no_states"
    shutil.copytree(run_folder, broken)
    (broken / "states.npz").unlink()
    assert main(["view", str(broken), "--html", str(tmp_path / "y.html")]) == 2
    assert "states.npz: missing" in capsys.readouterr().err
    assert not (tmp_path / "y.html").exists()

    assert main(["view", str(run_folder), "--html", str(tmp_path / "z.html"), "--fps", "0"]) == 2


def test_run_and_view_take_meshcat_options():
    parser = build_parser()
    args = parser.parse_args(["run", "scenarios/static.yaml", "--view", "--host", "0.0.0.0", "--port", "7123"])
    assert (args.view, args.host, args.port) == (True, "0.0.0.0", 7123)
    args = parser.parse_args(["run", "scenarios/static.yaml"])
    assert (args.view, args.host, args.port) == (False, "localhost", None)
    args = parser.parse_args(["view", "runs/x"])
    assert (args.html, args.host, args.port, args.fixed_camera) == (None, "localhost", None, False)


def test_live_view_draws_the_layout_then_the_replay(run_folder, tmp_path, capsys):
    from fst_drake.viewer.live import open_live_view, show_finished_run

    scenario = tmp_path / "accel.yaml"
    scenario.write_text("event: acceleration\ntime_step: 0.002\nduration: 1.0\n")
    meshcat = open_live_view(scenario, [], wait_s=0.0)
    replay = None
    try:
        assert capsys.readouterr().out.startswith("meshcat: http://localhost:")
        assert meshcat.HasPath("/fst/layout/lines/start_line")
        assert meshcat.HasPath("/fst/layout/lines/finish_line")
        replay = show_finished_run(meshcat, run_folder, serve=False)
        assert meshcat.HasPath("/fst/car/links/fl/pushrod")
        assert meshcat.HasPath("/drake/visualizer/car/chassis")
        # The replay's layout is the run's event (a skid pad), not the live one.
        assert meshcat.HasPath("/fst/layout/lines/left_inner_circle")
        assert not meshcat.HasPath("/fst/layout/lines/start_line")
    finally:
        del replay, meshcat
        gc.collect()


@pytest.mark.slow
def test_run_view_then_replay_a_real_run(tmp_path, monkeypatch, capsys):
    """End to end: a short static settle simulated with --view, then its HTML replay."""
    import fst_drake.viewer.live as live

    served = []
    monkeypatch.setattr(live, "serve_until_interrupted", lambda meshcat: served.append(meshcat.web_url()))
    out = tmp_path / "static"
    status = main(
        [
            "run",
            str(SCENARIOS / "static.yaml"),
            "--out",
            str(out),
            "--quiet",
            "--view",
            "--set",
            "duration=0.3",
            "--set",
            "static.min_time=0.2",
            "--set",
            "static.settle_speed_tol=1000",
        ]
    )  # a short run, not a settle (issue 13 item 8)
    said = capsys.readouterr().out
    assert status == 0, said
    assert said.startswith("meshcat: http://localhost:")
    assert served and served[0].startswith("http://localhost:")
    gc.collect()

    html = tmp_path / "static.html"
    assert main(["view", str(out), "--html", str(html)]) == 0
    anim = animation(meshcat_commands(html.read_text(encoding="utf-8")))
    from fst_drake.events.run_folder import RunFolder
    from fst_drake.viewer.replay import CHASSIS_PATH

    run = RunFolder(out)
    last = max(anim.tracks[CHASSIS_PATH][".position"])
    from fst_drake.viewer.replay import plan_frames

    i = plan_frames(run.time).sample_index[last]
    np.testing.assert_allclose(
        anim.value(CHASSIS_PATH, ".position", last), [run.channels[k][i] for k in ("x_m", "y_m", "z_m")], atol=1e-6
    )


def test_live_overlay_places_links_and_arrows_while_simulating():
    """The live overlay system, in a diagram with the plant, draws what the plant and the tires have."""
    from pydrake.common.value import AbstractValue
    from pydrake.multibody.math import SpatialForce
    from pydrake.multibody.plant import ExternallyAppliedSpatialForce
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import ConstantValueSource

    from fst_drake.plant.builder import build_car
    from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle
    from fst_drake.viewer.live_overlay import live_overlay_extra
    from fst_drake.viewer.server import start_meshcat

    meshcat = start_meshcat(quiet=True)
    builder = DiagramBuilder()
    car = build_car(builder, load_vehicle(DEFAULT_VEHICLE_DIR), visuals=False)
    car.plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, -1.0])
    # A stand-in for the tire system: 700 N straight up at the front-left wheel's contact point.
    force = ExternallyAppliedSpatialForce()
    force.body_index = car.corners["fl"].wheel.index()
    force.p_BoBq_B = np.array([0.0, 0.0, -0.25])
    force.F_Bq_W = SpatialForce(np.zeros(3), np.array([0.0, 0.0, 700.0]))
    tires = builder.AddSystem(ConstantValueSource(AbstractValue.Make([force])))
    tires.set_name("tires")
    assert live_overlay_extra(meshcat)(builder, car, [tires.get_output_port()]) == []
    diagram = builder.Build()
    sim = Simulator(diagram)
    sim.AdvanceTo(0.5)
    pctx = car.plant.GetMyContextFromRoot(sim.get_context())
    try:
        commands = meshcat_commands(meshcat.StaticHtml())
        poses = {
            c["path"]: np.array(c["matrix"]).reshape(4, 4, order="F") for c in commands if c["type"] == "set_transform"
        }
        info = car.corners["fl"].links["lower_front"]
        a = car.plant.EvalBodyPoseInWorld(pctx, info.body_in).multiply(info.p_in)
        b = car.plant.EvalBodyPoseInWorld(pctx, info.body_out).multiply(info.p_out)
        # The last publish is at t = 0.5 s (period 1/32 s): the car has fallen 0.125 m by then.
        mid = 0.5 * (a + b)
        np.testing.assert_allclose(poses["/fst/car/links/fl/lower_front"][:3, 3], mid, atol=1e-6)
        assert mid[2] < 0.1325 - 0.1
        arrow = poses["/fst/car/tire_forces/fl"]
        np.testing.assert_allclose(arrow[:3, 2], [0.0, 0.0, 1.0], atol=1e-9)  # pointing up, along the force
        X_WB = car.plant.EvalBodyPoseInWorld(pctx, car.corners["fl"].wheel)
        point = X_WB.multiply(force.p_BoBq_B)
        assert arrow[2, 3] == pytest.approx(point[2], abs=1e-9)  # at the force's point...
        assert arrow[1, 3] > point[1] + 0.1  # ...moved outboard, beside the left tire
        # Falling straight down draws no trail.
        assert not any(str(c.get("path")).startswith("/fst/cg_trail/piece_") for c in commands)
    finally:
        del sim, diagram, meshcat
        gc.collect()
