"""The replay shows the run as it was: poses, link colours and arrows at the sampled instants.

Everything is read back from the exported HTML page itself (the commands and
the animation Meshcat wrote into it), and compared with the run folder's
states.npz and timeseries.csv.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.systems.framework import DiagramBuilder

from fst_drake.events.run_folder import RunFolder
from fst_drake.plant.builder import build_car
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.vehicle import load_vehicle
from fst_drake.viewer.colors import COMPRESSION_RGB, UNLOADED_RGB, force_rgb
from fst_drake.viewer.replay import CHASSIS_PATH, FOLLOW_ROOTS, plan_frames
from tests.viewer.fabricate import PUSHROD_N, SAMPLE_RATE_HZ, TIE_ROD_N
from tests.viewer.html_commands import animation, meshcat_commands


@pytest.fixture(scope="module")
def page(exported):
    html_path, size, plan, cg = exported
    commands = meshcat_commands(html_path.read_text(encoding="utf-8"))
    return commands, animation(commands), plan, cg


@pytest.fixture(scope="module")
def run(run_folder):
    return RunFolder(run_folder)


@pytest.fixture(scope="module")
def car(run):
    return build_car(DiagramBuilder(), load_vehicle(run.path / "vehicle"), visuals=False)


def _frames(plan) -> list[int]:
    return [0, 1, plan.n_frames // 2, plan.n_frames - 1]


def _pose(q7: np.ndarray) -> RigidTransform:
    """A floating body's pose from its [qw, qx, qy, qz, x, y, z]."""
    return RigidTransform(Quaternion(q7[:4] / np.linalg.norm(q7[:4])), q7[4:7])


def test_frames_are_whole_samples_at_about_30_fps(page, run):
    _, anim, plan, _ = page
    # 100 Hz samples -> every third one: 33.3 frames per second, 51 frames for 1.5 s.
    assert plan.fps == pytest.approx(SAMPLE_RATE_HZ / 3)
    assert anim.fps == pytest.approx(plan.fps)
    assert list(plan.sample_index) == list(range(0, len(run.time), 3))
    assert plan.n_frames == 51
    assert set(anim.tracks[CHASSIS_PATH][".position"]) == set(range(plan.n_frames))
    # Frame k plays at k / fps: the sample's own time.
    for k in _frames(plan):
        assert k / plan.fps == pytest.approx(run.time[plan.sample_index[k]], abs=1e-9)


def test_plan_frames_picks_the_nearest_whole_stride():
    assert plan_frames(np.arange(0, 1, 1 / 200), 30).fps == pytest.approx(200 / 7)
    assert plan_frames(np.arange(0, 1, 1 / 1000), 50).fps == pytest.approx(50)
    assert plan_frames(np.arange(0, 1, 1 / 20), 30).fps == pytest.approx(20)  # never more frames than samples


def test_chassis_pose_at_each_frame_is_the_saved_state(page, run, car):
    _, anim, plan, _ = page
    iq = car.layout.chassis_q
    for k in _frames(plan):
        i = plan.sample_index[k]
        q = run.states[i, iq]
        p = np.array(anim.value(CHASSIS_PATH, ".position", k))
        np.testing.assert_allclose(p, q[4:7], atol=1e-9)
        x, y, z, w = anim.value(CHASSIS_PATH, ".quaternion", k)  # three.js order
        sent = np.array([w, x, y, z])
        expected = q[:4] / np.linalg.norm(q[:4])
        assert min(np.linalg.norm(sent - expected), np.linalg.norm(sent + expected)) < 1e-9


def test_chassis_pose_matches_the_timeseries_channels(page, run):
    _, anim, plan, _ = page
    ch = run.channels
    moved = 0.0
    for k in _frames(plan):
        i = plan.sample_index[k]
        p = np.array(anim.value(CHASSIS_PATH, ".position", k))
        np.testing.assert_allclose(p, [ch["x_m"][i], ch["y_m"][i], ch["z_m"][i]], atol=1e-6)
        x, y, z, w = anim.value(CHASSIS_PATH, ".quaternion", k)
        rpy = RollPitchYaw(RotationMatrix(Quaternion(w, x, y, z)))
        # yaw_rad is unwrapped over the run; compare on the circle.
        d_yaw = math.remainder(rpy.yaw_angle() - ch["yaw_rad"][i], 2 * math.pi)
        assert abs(d_yaw) < 1e-6
        assert rpy.roll_angle() == pytest.approx(ch["roll_rad"][i], abs=1e-6)
        assert rpy.pitch_angle() == pytest.approx(ch["pitch_rad"][i], abs=1e-6)
        moved = max(moved, float(np.hypot(p[0] - ch["x_m"][0], p[1] - ch["y_m"][0])))
    assert moved > 5.0  # the car really drove (6 m/s for 1.5 s), so the check means something


def test_links_are_rods_between_their_hardpoints(page, run, car):
    _, anim, plan, _ = page
    lay = car.layout
    for k in _frames(plan):
        x = run.states[plan.sample_index[k]]
        X_WC = _pose(x[lay.chassis_q])
        for c in CORNERS:
            X_WU = _pose(x[lay.upright_q[c] : lay.upright_q[c] + 7])
            for name, info in car.corners[c].links.items():
                if info.body_in is not car.chassis:
                    continue  # on the rack or a rocker: checked through the plant elsewhere
                a = X_WC.multiply(info.p_in)
                b = X_WU.multiply(info.p_out)
                path = f"/fst/car/links/{c}/{name}"
                np.testing.assert_allclose(anim.value(path, ".position", k), 0.5 * (a + b), atol=1e-9)
                qx, qy, qz, qw = anim.value(path, ".quaternion", k)
                axis = RotationMatrix(Quaternion(qw, qx, qy, qz)).matrix()[:, 2]
                np.testing.assert_allclose(axis, (b - a) / np.linalg.norm(b - a), atol=1e-9)


def test_links_are_coloured_by_axial_force(page, run):
    _, anim, plan, _ = page
    k = plan.n_frames // 2
    color = lambda path: np.array(anim.value(f"/fst/car/links/{path}/<object>", ".material.color", k))  # noqa: E731
    # The pushrods carry the run's largest |force| (compression): full blue.
    np.testing.assert_allclose(color("fl/pushrod"), COMPRESSION_RGB, atol=1e-9)
    # The tie rods are in tension at 800 of 1500 N: part way from grey to red.
    tie = color("fl/steer")
    np.testing.assert_allclose(tie, force_rgb(TIE_ROD_N, abs(PUSHROD_N)), atol=1e-9)
    assert tie[0] > UNLOADED_RGB[0] and tie[1] < UNLOADED_RGB[1] and tie[2] < UNLOADED_RGB[2]
    # A swinging wishbone leg follows its channel frame by frame.
    i = plan.sample_index[k]
    np.testing.assert_allclose(
        color("rl/lower_rear"), force_rgb(run.channels["rl_lower_rear_N"][i], abs(PUSHROD_N)), atol=1e-9
    )


def test_tire_force_arrows_point_along_the_force(page, run):
    _, anim, plan, _ = page
    for k in _frames(plan):
        i = plan.sample_index[k]
        for c in CORNERS:
            path = f"/fst/car/tire_forces/{c}"
            assert anim.value(path, ".visible", k) is True
            qx, qy, qz, qw = anim.value(path, ".quaternion", k)
            axis = RotationMatrix(Quaternion(qw, qx, qy, qz)).matrix()[:, 2]
            f = np.array([run.channels[f"{c}_{n}_N"][i] for n in ("Fx", "Fy", "Fz")])
            # The ISO-W z axis is the road normal: the arrow's rise is Fz / |F|.
            assert axis[2] == pytest.approx(f[2] / np.linalg.norm(f), abs=1e-6)
            # It stands on the ground beside the contact patch.
            assert anim.value(path, ".position", k)[2] == pytest.approx(0.0, abs=1e-9)
            length = anim.value(f"{path}/shaft", ".scale", k)[2] + 0.08
            assert length == pytest.approx(np.linalg.norm(f) * 5e-4, rel=1e-6)


def test_camera_follows_by_sliding_the_scene(page):
    _, anim, plan, cg = page
    for k in _frames(plan):
        for root in FOLLOW_ROOTS:
            np.testing.assert_allclose(
                anim.value(root, ".position", k), [cg[0, 0] - cg[k, 0], cg[0, 1] - cg[k, 1], 0.0], atol=1e-9
            )


def test_cg_trail_grows_behind_the_car(page):
    commands, anim, plan, _ = page
    pieces = sorted(p for p in anim.tracks if p.startswith("/fst/cg_trail/piece_"))
    assert len(pieces) >= 5
    first_shown = [min(f for f, v in anim.tracks[p][".visible"].items() if v) for p in pieces]
    assert first_shown == sorted(first_shown)
    assert all(anim.tracks[p][".visible"][0] is False for p in pieces)
    assert first_shown[-1] <= plan.n_frames - 1


def test_page_plays_with_the_animation_controls(page, exported):
    commands, anim, _, _ = page
    assert anim.options["play"] is True  # starts playing; the panel has play, pause, reset, time, speed
    types = {c["type"] for c in commands}
    assert {"set_object", "set_transform", "set_animation"} <= types
    html_path, size, _, _ = exported
    # One page: the viewer's script inline and no address to fetch anything from.
    html = html_path.read_text(encoding="utf-8")
    assert "<script src=" not in html and "ws://" not in html.split("</script>")[-1]
    assert 2e6 < size < 8e6
