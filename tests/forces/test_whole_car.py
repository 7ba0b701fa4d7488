"""The whole-car force system gives the same forces, channels and motion as the separate force systems.

Independent reference: the separate systems (TireSystem's spatial forces on the
wheel bodies from the plant's body poses, AeroSystem's spatial force on the
chassis, SuspensionForces, BrakeSystem, PowertrainSystem, DriveshaftReaction,
BatterySystem), each on its own ports, with the spatial forces mapped to
generalized forces by Drake itself (``MultibodyPlant.CalcGeneralizedForces``,
i.e. J^T F). Both diagrams start from the same state with every velocity
disturbed (slip in every direction, wheels braking and driven, the rockers
moving), under the same constant controls, for both built-in cars (FST 05e:
inboard rear motors, no heave spring, no aero map; ev4wd: four hub motors, a
heave spring, an aero map).
"""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.multibody.tree import MultibodyForces
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import LeafSystem

from fst_drake.assembly.car_diagram import build_car_diagram
from fst_drake.events.initial import place, settled_state
from fst_drake.vehicle.vehicle import load_vehicle

DT = 0.002
STEER, THROTTLE, PEDAL = 0.3, 0.6, 150.0
STEPS = 60  # 0.12 s: deflections, anchors, integrals and the battery all move


class _Controls(LeafSystem):
    """Constant driver outputs on the driver's three ports (no ``discrete_state``: multiplexed)."""

    def __init__(self):
        super().__init__()
        for name, value in (("steering_wheel_rad", STEER), ("throttle", THROTTLE), ("brake_pedal_N", PEDAL)):
            self.DeclareVectorOutputPort(
                name, 1, lambda ctx, out, v=value: out.SetFromVector([v]), prerequisites_of_calc={self.nothing_ticket()}
            )


def _start(vehicle, separate: bool):
    cd = build_car_diagram(vehicle, time_step=DT, driver=_Controls(), separate_force_systems=separate)
    sim = Simulator(cd.diagram)
    ctx = sim.get_mutable_context()
    pctx = cd.plant.GetMyContextFromRoot(ctx)
    x = place(settled_state(vehicle, True, DT), cd.car, speed=12.0)
    x[cd.car.layout.nq :] += np.random.default_rng(1).normal(0.0, 0.3, cd.car.layout.nv)
    cd.plant.SetPositionsAndVelocities(pctx, x)
    sim.Initialize()
    return cd, sim, ctx, pctx, x


def _generalized_force(cd, ctx, pctx) -> np.ndarray:
    """Everything the plant gets at this state, as generalized forces (spatial forces through J^T)."""
    plant = cd.plant
    tau = plant.get_applied_generalized_force_input_port().Eval(pctx).copy()
    port = plant.get_applied_spatial_force_input_port()
    if port.HasValue(pctx):
        mbf = MultibodyForces(plant)
        for f in port.Eval(pctx):
            body = plant.get_body(f.body_index)
            R = plant.EvalBodyPoseInWorld(pctx, body).rotation().matrix()
            body.AddInForce(pctx, R @ np.asarray(f.p_BoBq_B), f.F_Bq_W, plant.world_frame(), mbf)
        tau = tau + plant.CalcGeneralizedForces(pctx, mbf)
    return tau


def _channels(cd, ctx) -> dict:
    out = {}
    for src in cd.channel_sources:
        values = src.port.Eval(src.system.GetMyContextFromRoot(ctx))
        out.update(zip(src.names, values))
    return out


@pytest.fixture(scope="module", params=["fst05e", "ev4wd"])
def pair(request):
    from pathlib import Path

    folder = Path(__file__).resolve().parents[2] / "models" / request.param
    vehicle = load_vehicle(folder)
    return request.param, _start(vehicle, True), _start(vehicle, False)


def test_generalized_forces_and_channels_match_at_the_start(pair):
    name, (cd_s, _, ctx_s, pctx_s, _), (cd_w, _, ctx_w, pctx_w, _) = pair
    tau_s = _generalized_force(cd_s, ctx_s, pctx_s)
    tau_w = _generalized_force(cd_w, ctx_w, pctx_w)
    assert np.max(np.abs(tau_s)) > 100.0  # a real load case, not zeros
    np.testing.assert_allclose(tau_w, tau_s, rtol=0.0, atol=1e-8 * np.max(np.abs(tau_s)))
    act_s = cd_s.plant.get_actuation_input_port(cd_s.car.car_instance).Eval(pctx_s)
    act_w = cd_w.plant.get_actuation_input_port(cd_w.car.car_instance).Eval(pctx_w)
    assert np.max(np.abs(act_s)) > 1.0  # the motors drive
    np.testing.assert_allclose(act_w, act_s, rtol=1e-12, atol=1e-9)
    ch_s, ch_w = _channels(cd_s, ctx_s), _channels(cd_w, ctx_w)
    assert list(ch_w) == list(ch_s)  # the same channels, in the same order
    for key in ch_s:
        np.testing.assert_allclose(ch_w[key], ch_s[key], rtol=1e-10, atol=1e-9, err_msg=key)
    assert abs(ch_s["fl_brake_torque_Nm"]) > 1.0  # the brakes act at this state
    assert cd_w.tire_channel_names == cd_s.tire_channel_names


def test_the_motion_matches_over_many_steps(pair):
    name, (cd_s, sim_s, ctx_s, pctx_s, x0), (cd_w, sim_w, ctx_w, pctx_w, _) = pair
    sim_s.AdvanceTo(STEPS * DT)
    sim_w.AdvanceTo(STEPS * DT)
    x_s = cd_s.plant.GetPositionsAndVelocities(pctx_s)
    x_w = cd_w.plant.GetPositionsAndVelocities(pctx_w)
    assert np.linalg.norm(x_s - x0) > 1.0  # the car did move off its start
    np.testing.assert_allclose(x_w, x_s, rtol=0.0, atol=1e-9)
    ch_s, ch_w = _channels(cd_s, ctx_s), _channels(cd_w, ctx_w)
    for key in ch_s:
        np.testing.assert_allclose(ch_w[key], ch_s[key], rtol=1e-7, atol=1e-6, err_msg=key)
