"""Driver, powertrain, brakes and aero wired together on a rolling rig, as the lead will wire the car.

Rig: a body on a prismatic x joint and four wheels tied to it by coupler
constraints (rolling without slip), rear wheels driven through actuators
with the motors' reflected inertia. The driver's speed controller
accelerates to 25 m/s (power-limited from ~19 m/s), holds it, then brakes to a stop (closed-loop throttle
and brake); with regen on, the motors help braking above 5 km/h.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
import pytest
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import PrismaticJoint, RevoluteJoint, SpatialInertia, UnitInertia
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import MatrixGain, VectorLogSink

from fst_drake.driver.config import DriverDef, InputChannelDef, SpeedControlDef, SpeedTargetDef
from fst_drake.driver.system import DriverSystem
from fst_drake.forces.aero import AeroSystem
from fst_drake.forces.brakes import BrakeSystem
from fst_drake.forces.powertrain import DriveGeometry, PowertrainSystem
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.aero_def import AeroDef
from fst_drake.vehicle.brakes_def import BrakesDef
from fst_drake.vehicle.powertrain_def import PowertrainDef
from fst_drake.vehicle.yaml_io import load_typed
from tests.forces.forces_rigs import MODELS, RigStateAdapter, car_layout

DT, R, I_W, M_BODY, M_WHEEL = 1e-3, 0.23, 0.3, 260.0, 5.0


def build(regen: bool):
    pt = load_typed(MODELS / "powertrain.yaml", PowertrainDef)
    pt = dc.replace(pt, regen=dc.replace(pt.regen, enabled=regen))
    br = load_typed(MODELS / "brakes.yaml", BrakesDef)
    ae = load_typed(MODELS / "aero.yaml", AeroDef)
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(time_step=DT, discrete_contact_approximation="sap"), builder)
    body = plant.AddRigidBody("body", SpatialInertia.SolidBoxWithMass(M_BODY, 2.8, 1.4, 1.0))
    slide = plant.AddJoint(PrismaticJoint("x", plant.world_frame(), body.body_frame(), [1, 0, 0]))
    joints = {}
    for c in CORNERS:
        w = plant.AddRigidBody(
            c, SpatialInertia(M_WHEEL, [0, 0, 0], UnitInertia(0.5 * I_W / M_WHEEL, I_W / M_WHEEL, 0.5 * I_W / M_WHEEL))
        )
        joints[c] = plant.AddJoint(RevoluteJoint(c, body.body_frame(), w.body_frame(), [0, 1, 0]))
        plant.AddCouplerConstraint(slide, joints[c], R)
    power = PowertrainSystem(car_layout(int(body.index())), pt, DriveGeometry(R, 1.55, 1.2, 5.0), DT)
    for c in ("rl", "rr"):
        act = plant.AddJointActuator(f"{c}_motor", joints[c])
        act.set_default_rotor_inertia(power.rotor_inertia)
        act.set_default_gear_ratio(power.gear_ratio)
    plant.Finalize()
    nq, nv = plant.num_positions(), plant.num_velocities()
    wheels = {c: (joints[c].position_start(), nq + joints[c].velocity_start()) for c in CORNERS}
    adapter = builder.AddSystem(RigStateAdapter(nq + nv, 0, nq, wheels))
    builder.Connect(plant.get_state_output_port(), adapter.get_input_port())
    car_x = adapter.get_output_port()

    driver_def = DriverDef(
        throttle=InputChannelDef(mode="closed_loop"),
        brake=InputChannelDef(mode="closed_loop"),
        speed_control=SpeedControlDef(
            target=SpeedTargetDef(mode="time", table=[[0.0, 25.0], [4.0, 25.0], [4.01, 0.0]])
        ),
    )
    driver = builder.AddSystem(DriverSystem(car_layout(), driver_def, 1.55, 5.0))
    builder.AddSystem(power)
    eff = {c: I_W + (power.rotor_inertia * power.gear_ratio**2 if c in ("rl", "rr") else 0.0) for c in CORNERS}
    brakes = builder.AddSystem(BrakeSystem(car_layout(), br, eff, DT))
    aero = builder.AddSystem(AeroSystem(car_layout(int(body.index())), ae, 0.0, -1.55))
    for s in (driver, power, brakes, aero):
        builder.Connect(car_x, s.GetInputPort("plant_state"))
    builder.Connect(driver.GetOutputPort("throttle"), power.GetInputPort("throttle"))
    builder.Connect(driver.GetOutputPort("brake_pedal_N"), power.GetInputPort("brake_pedal_N"))
    builder.Connect(driver.GetOutputPort("steering_wheel_rad"), power.GetInputPort("steering_wheel_rad"))
    builder.Connect(driver.GetOutputPort("brake_pedal_N"), brakes.GetInputPort("brake_pedal_N"))
    builder.Connect(power.GetOutputPort("wheel_torques"), plant.get_actuation_input_port())
    # The brakes' generalized forces are for the car-like vector: re-index to the rig's DOFs.
    sel = np.zeros((nv, 10))
    for i, c in enumerate(CORNERS):
        sel[joints[c].velocity_start(), 6 + i] = 1.0
    remap = builder.AddSystem(MatrixGain(sel))
    builder.Connect(brakes.GetOutputPort("generalized_force"), remap.get_input_port())
    builder.Connect(remap.get_output_port(), plant.get_applied_generalized_force_input_port())
    builder.Connect(aero.GetOutputPort("spatial_forces"), plant.get_applied_spatial_force_input_port())
    logs = {}
    for name, s in (("driver", driver), ("power", power), ("brakes", brakes), ("aero", aero)):
        logs[name] = builder.AddSystem(VectorLogSink(len(s.channel_names()), 0.01))
        builder.Connect(s.GetOutputPort("channels"), logs[name].get_input_port())
    diagram = builder.Build()
    names = {
        "driver": driver.channel_names(),
        "power": power.channel_names(),
        "brakes": brakes.channel_names(),
        "aero": aero.channel_names(),
    }
    return diagram, plant, logs, names, pt


@pytest.mark.parametrize("regen", [False, True])
@pytest.mark.slow
def test_accelerate_hold_brake_and_stop(regen):
    diagram, plant, logs, names, pt = build(regen)
    sim = Simulator(diagram)
    sim.AdvanceTo(8.0)
    ctx = sim.get_context()
    ch = {}
    for k, log in logs.items():
        data = log.FindLog(ctx)
        t = data.sample_times()
        ch.update(dict(zip(names[k], data.data())))
    v = ch["driver_speed_mps"]
    assert np.max(np.abs(v[(t > 3.0) & (t < 4.0)] - 25.0)) < 0.1  # reached and held the target
    assert np.all(ch["battery_power_W"] <= pt.accumulator.power_limit_W + 1e-6)
    assert np.max(ch["battery_power_W"]) == pytest.approx(pt.accumulator.power_limit_W, rel=1e-6)
    assert not np.any((ch["throttle_frac"] > 0) & (ch["brake_pedal_N"] > 0))
    assert np.max(ch["aero_drag_N"]) == pytest.approx(0.5 * 1.225 * 0.9 * 25.0**2, rel=0.02)
    # Stopped and held still at the end, brakes holding without chatter.
    stopped = t > 7.0
    assert np.max(np.abs(v[stopped])) < 1e-4
    x_final = plant.GetPositions(plant.GetMyContextFromRoot(ctx))[0]
    assert x_final > 60.0
    if regen:
        braking = (t > 4.0) & (v > 3.0)
        assert np.min(ch["battery_power_W"][braking]) < -1000.0  # energy went back
        assert np.all(ch["battery_power_W"] >= -pt.accumulator.regen_power_limit_W - 1e-6)
    else:
        assert np.min(ch["battery_power_W"]) >= 0.0
