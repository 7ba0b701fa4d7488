"""A rear-wheel torque step on a Drake rig accelerates as the reflected-inertia hand calculation says.

Rig: a body on a prismatic x joint carrying two rear wheels on revolute
joints; each wheel is tied to the body's travel by a coupler constraint
x = r theta (rolling without slip: the tires never saturate), and driven by a
joint actuator with the motor's rotor inertia and gear ratio. The
PowertrainSystem closes the loop through the car-like state adapter.
"""

from __future__ import annotations

import pytest
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import PrismaticJoint, RevoluteJoint, SpatialInertia, UnitInertia
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from fst_drake.forces.powertrain import DriveGeometry, PowertrainSystem
from fst_drake.vehicle.powertrain_def import PowertrainDef, validate
from fst_drake.vehicle.yaml_io import load_typed
from tests.forces.forces_rigs import MODELS, RigStateAdapter, car_layout

DT = 1e-3
M_BODY = 280.0
M_WHEEL = 5.0
I_WHEEL = 0.30
R = 0.23


def test_torque_step_acceleration_matches_reflected_inertia_hand_calc():
    pt = load_typed(MODELS / "powertrain.yaml", PowertrainDef)
    validate(pt, "powertrain.yaml")
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(time_step=DT, discrete_contact_approximation="sap"), builder)
    W = plant.world_frame()
    body = plant.AddRigidBody("body", SpatialInertia.SolidBoxWithMass(M_BODY, 1.0, 1.0, 0.5))
    slide = plant.AddJoint(PrismaticJoint("x", W, body.body_frame(), [1.0, 0.0, 0.0]))
    ptsys_probe = PowertrainSystem(car_layout(), pt, DriveGeometry(R, 1.55, 1.2, 5.0))
    for name in ("rl", "rr"):
        wheel = plant.AddRigidBody(
            name,
            SpatialInertia(
                M_WHEEL, [0, 0, 0], UnitInertia(0.5 * I_WHEEL / M_WHEEL, I_WHEEL / M_WHEEL, 0.5 * I_WHEEL / M_WHEEL)
            ),
        )
        spin = plant.AddJoint(RevoluteJoint(f"{name}_spin", body.body_frame(), wheel.body_frame(), [0, 1, 0]))
        act = plant.AddJointActuator(f"{name}_motor", spin)
        act.set_default_rotor_inertia(ptsys_probe.rotor_inertia)
        act.set_default_gear_ratio(ptsys_probe.gear_ratio)
        plant.AddCouplerConstraint(slide, spin, R)  # x = r theta: rolling without slip
    plant.Finalize()
    nq = plant.num_positions()
    # Rig state [x, th_rl, th_rr, vx, w_rl, w_rr].
    adapter = builder.AddSystem(
        RigStateAdapter(nq + plant.num_velocities(), 0, nq, {"rl": (1, nq + 1), "rr": (2, nq + 2)})
    )
    power = builder.AddSystem(PowertrainSystem(car_layout(), pt, DriveGeometry(R, 1.55, 1.2, 5.0), DT))
    builder.Connect(plant.get_state_output_port(), adapter.get_input_port())
    builder.Connect(adapter.get_output_port(), power.GetInputPort("plant_state"))
    for port, value in (("throttle", 1.0), ("brake_pedal_N", 0.0), ("steering_wheel_rad", 0.0)):
        src = builder.AddSystem(ConstantVectorSource([value]))
        builder.Connect(src.get_output_port(), power.GetInputPort(port))
    builder.Connect(power.GetOutputPort("wheel_torques"), plant.get_actuation_input_port())
    diagram = builder.Build()
    sim = Simulator(diagram)
    ctx = plant.GetMyContextFromRoot(sim.get_mutable_context())
    sim.AdvanceTo(0.05)
    v0 = plant.GetVelocities(ctx)[0]
    sim.AdvanceTo(0.30)
    v1 = plant.GetVelocities(ctx)[0]
    a_sim = (v1 - v0) / 0.25

    # Hand calculation: full throttle at low speed is peak motor torque.
    n, eta = pt.gearbox.ratio, pt.gearbox.efficiency
    t_wheel_total = 2 * pt.motor.peak_torque_Nm * n * eta
    inertia = 2 * (I_WHEEL + pt.motor.rotor_inertia_kgm2 * n**2)
    a_hand = t_wheel_total / R / (M_BODY + 2 * M_WHEEL + inertia / R**2)
    assert a_sim == pytest.approx(a_hand, rel=5e-4)
    # Without the reflected rotor inertia the answer would be measurably different.
    a_no_rotor = t_wheel_total / R / (M_BODY + 2 * M_WHEEL + 2 * I_WHEEL / R**2)
    assert abs(a_no_rotor - a_hand) / a_hand > 10 * 5e-4
    # Still in the constant-torque region (the hand calculation's premise).
    motor_rpm = v1 / R * n * 60 / (2 * 3.141592653589793)
    assert motor_rpm < pt.motor.base_speed_rpm
