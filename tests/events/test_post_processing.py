"""The run's post-processing on whole arrays against the per-sample formulas it replaced.

The channels of a real (short) run are rebuilt sample by sample the old way, through the
plant's own kinematics (Drake's body poses and velocities, its roll-pitch-yaw, the hub
frame's pose): the whole-array versions must give the same numbers to rounding. States
with the chassis yawed, rolled and pitched and the wheels steered are made by rotating the
run's states, so every angle is exercised.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RollPitchYaw, RotationMatrix

from fst_drake.events.channels import CHASSIS_CHANNELS, chassis_channels, link_channels, wheel_channels
from fst_drake.plant.geometry import wheel_angles
from fst_drake.plant.layout import CORNERS
from fst_drake.plant.link_forces import LinkForces
from tests.conftest import SCENARIOS


@pytest.fixture(scope="module")
def drop_run():
    """The car lowered onto the ground for 0.6 s: the links loaded and unloaded hard."""
    from fst_drake.events.runner import simulate
    from fst_drake.events.scenario import load_scenario
    from fst_drake.vehicle.vehicle import load_vehicle

    sc = load_scenario(
        SCENARIOS / "static.yaml", ["duration=0.6", "output.sample_rate_hz=200", "output.full_rate_loads=true"]
    )
    return simulate(sc, load_vehicle())


def _turned(run, n: int = 40, seed: int = 1) -> np.ndarray:
    """Rows of the run's full-rate states with every floating body turned by one random
    rotation about the world origin (so the car keeps its shape), the rack moved and the
    wheels spun: yaw, roll, pitch and steer all away from zero."""
    rng = np.random.default_rng(seed)
    lay = run.cd.car.layout
    rows = np.linspace(1, len(run.full_states) - 1, n).astype(int)
    out = run.full_states[rows].copy()
    starts = [lay.chassis_q[0]] + [lay.upright_q[c] for c in CORNERS]
    for i in range(n):
        R = RotationMatrix(RollPitchYaw(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-math.pi, math.pi)))
        for q0 in starts:
            q = out[i, q0 : q0 + 4]
            Rb = RotationMatrix(Quaternion(q / np.linalg.norm(q)))
            out[i, q0 : q0 + 4] = (R @ Rb).ToQuaternion().wxyz() * rng.uniform(0.98, 1.02)  # not quite unit
            out[i, q0 + 4 : q0 + 7] = R.multiply(out[i, q0 + 4 : q0 + 7])
        out[i, lay.rack_q] += rng.uniform(-0.02, 0.02)
    return out


def _old_tensions(lf: LinkForces, q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The per-sample constraint law as it was: each link's ends from the plant, one at a time."""
    plant, ctx = lf.plant, lf.plant.CreateDefaultContext()
    plant.SetPositions(ctx, q)
    plant.SetVelocities(ctx, v)
    out = np.empty(len(lf.links))
    for i, link in enumerate(lf.links):
        X_in = plant.EvalBodyPoseInWorld(ctx, link.body_in)
        X_out = plant.EvalBodyPoseInWorld(ctx, link.body_out)
        V_in = plant.EvalBodySpatialVelocityInWorld(ctx, link.body_in)
        V_out = plant.EvalBodySpatialVelocityInWorld(ctx, link.body_out)
        r_in = X_in.rotation().multiply(link.p_in)
        r_out = X_out.rotation().multiply(link.p_out)
        d = (X_out.translation() + r_out) - (X_in.translation() + r_in)
        u = d / np.linalg.norm(d)
        gdot = float(
            np.dot(
                u,
                (V_out.translational() + np.cross(V_out.rotational(), r_out))
                - (V_in.translational() + np.cross(V_in.rotational(), r_in)),
            )
        )
        out[i] = link.k * (np.linalg.norm(d) - link.length + lf.car.time_step * gdot) + link.c * gdot
    return out


def test_link_forces_on_whole_arrays_equal_the_per_sample_formula(drop_run):
    car = drop_run.cd.car
    nq = car.layout.nq
    xs = drop_run.full_states
    ks = np.arange(1, len(xs), 7)
    lf = LinkForces(car)
    new = lf.from_constraints_many(xs[ks - 1, :nq], xs[ks, nq:])
    old = np.array([_old_tensions(lf, xs[k - 1, :nq], xs[k, nq:]) for k in ks])
    assert np.ptp(old, axis=0).max() > 300.0  # the drop loads the links: a real test of the law
    np.testing.assert_allclose(new, old, rtol=1e-10, atol=1e-7)
    # The run's channels are the same numbers, at the sample instants.
    idx = np.maximum(np.searchsorted(drop_run.full_times, drop_run.times - 1e-9), 1)
    ch = link_channels(car, xs, idx)
    for j, name in enumerate(lf.names):
        np.testing.assert_allclose(ch[name], lf.from_constraints_many(xs[idx - 1, :nq], xs[idx, nq:])[:, j])
    # Turned states (a moving, yawed car): the same law, the same numbers.
    turned = _turned(drop_run)
    new = lf.from_constraints_many(turned[:-1, :nq], turned[1:, nq:])
    old = np.array([_old_tensions(lf, turned[i, :nq], turned[i + 1, nq:]) for i in range(len(turned) - 1)])
    np.testing.assert_allclose(new, old, rtol=1e-9, atol=1e-6)


def test_link_directions_on_whole_arrays_match_the_plant(drop_run):
    car = drop_run.cd.car
    lf = LinkForces(car)
    plant, ctx = car.plant, car.plant.CreateDefaultContext()
    q = _turned(drop_run, n=5)[:, : car.layout.nq]
    dirs = lf.directions_many(q)
    for i in range(len(q)):
        plant.SetPositions(ctx, q[i])
        for j, link in enumerate(lf.links):
            a = plant.CalcPointsPositions(ctx, link.body_in.body_frame(), link.p_in, plant.world_frame())[:, 0]
            b = plant.CalcPointsPositions(ctx, link.body_out.body_frame(), link.p_out, plant.world_frame())[:, 0]
            np.testing.assert_allclose(dirs[i, j], (b - a) / np.linalg.norm(b - a), atol=1e-12)


def test_chassis_channels_on_whole_arrays_equal_drakes_rotations(drop_run):
    lay = drop_run.cd.car.layout
    xs = _turned(drop_run)
    times = np.arange(len(xs)) * 0.01
    ch = chassis_channels(xs, times, lay, xs, times)
    a_W = np.gradient(xs[:, lay.chassis_v[3:6]], times, axis=0)
    yaw = []
    for i, x in enumerate(xs):
        q = x[lay.chassis_q[:4]]
        R = RotationMatrix(Quaternion(q / np.linalg.norm(q)))
        rpy = RollPitchYaw(R)
        Rt = R.inverse()
        want = dict(
            zip(
                CHASSIS_CHANNELS,
                [
                    *x[lay.chassis_q[4:7]],
                    rpy.roll_angle(),
                    rpy.pitch_angle(),
                    rpy.yaw_angle(),
                    *Rt.multiply(x[lay.chassis_v[3:6]]),
                    *Rt.multiply(x[lay.chassis_v[0:3]]),
                    *Rt.multiply(a_W[i]),
                    float(np.linalg.norm(x[lay.chassis_v[3:5]])),
                ],
            )
        )
        yaw.append(want.pop("yaw_rad"))
        for k, v in want.items():
            assert ch[k][i] == pytest.approx(v, abs=1e-11), k
    np.testing.assert_allclose(ch["yaw_rad"], np.unwrap(yaw), atol=1e-11)
    assert np.ptp(ch["roll_rad"]) > 0.2 and np.ptp(ch["pitch_rad"]) > 0.2


def test_wheel_channels_on_whole_arrays_equal_the_plants_hub_frames(drop_run):
    car = drop_run.cd.car
    lay = car.layout
    xs = _turned(drop_run)
    ch = wheel_channels(car, xs)
    plant, ctx = car.plant, car.plant.CreateDefaultContext()
    for i, x in enumerate(xs):
        plant.SetPositions(ctx, x[: lay.nq])
        X_WC = plant.EvalBodyPoseInWorld(ctx, car.chassis)
        for c in CORNERS:
            ci = car.corners[c]
            X_WH = ci.wheel_joint.frame_on_parent().CalcPoseInWorld(ctx)
            R = (X_WC.rotation().inverse() @ X_WH.rotation()).matrix()
            camber, toe = wheel_angles(R, ci.geometry.left)
            p_C = X_WC.inverse().multiply(X_WH.translation())
            want = {
                "camber_rad": camber,
                "toe_rad": toe,
                "steer_rad": math.atan2(R[1, 0], R[0, 0]),
                "wheel_speed_radps": x[lay.wheel_spin_v[c]],
                "wheel_center_z_m": X_WH.translation()[2],
                "wheel_travel_m": p_C[2] - ci.geometry.wheel_center[2],
            }
            for k, v in want.items():
                assert ch[f"{c}_{k}"][i] == pytest.approx(v, abs=1e-11), (c, k)
        assert ch["rack_m"][i] == x[lay.rack_q] and ch["pinion_rad"][i] == x[lay.pinion_q]


def test_the_uprights_balance_on_whole_arrays_closes_on_the_constraint_law(drop_run):
    """Free-body closure of every upright (links, tire, gravity against its inertia) at every
    fifth step of the drop, all steps in one solve: the batched balance gives the tensions
    the constraint law gives, independently (the tests/loads skid pad check, on a drop)."""
    from fst_drake.mechanics.free_body import force_residuals, upright_closure

    car = drop_run.cd.car
    steps = np.arange(1, len(drop_run.full_states) - 1, 5)
    res = upright_closure(
        car, drop_run.full_times, drop_run.full_states, drop_run.full_tire_rows, drop_run.tire_channel_names, steps
    )
    assert res.max_force_N > 300.0
    assert res.max_residual_N < 2.0, res.max_residual_N
    hand = force_residuals(
        car, drop_run.full_states, drop_run.full_tire_rows, drop_run.tire_channel_names, res.steps, res.from_constraints
    )
    assert np.abs(hand).max() < 2.0
    # One row at a time (the single-sample method) gives the same numbers as the batch.
    from fst_drake.plant.tire_wrench import tire_wrenches

    lf = LinkForces(car)
    for i, k in enumerate(res.steps[::10]):
        w = tire_wrenches(
            car, drop_run.full_states[k - 1], dict(zip(drop_run.tire_channel_names, drop_run.full_tire_rows[k - 1]))
        )
        one = lf.from_upright_balance(drop_run.full_states[k - 1], drop_run.full_states[k], w)
        np.testing.assert_allclose(one, res.from_balance[10 * i], rtol=1e-9, atol=1e-6)


def test_the_driveshaft_moments_on_whole_arrays_equal_the_per_sample_ones(drop_run):
    from fst_drake.forces.drive_reaction import reaction_moments, reaction_moments_many

    car = drop_run.cd.car
    xs = _turned(drop_run, n=12)
    torques = np.random.default_rng(3).uniform(-300.0, 300.0, (len(xs), 2))
    many = reaction_moments_many(car, xs, torques)
    for i in range(len(xs)):
        for c, m in reaction_moments(car, xs[i], torques[i]).items():
            np.testing.assert_allclose(many[c][i], m, rtol=1e-12, atol=1e-9)
