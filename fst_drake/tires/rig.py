"""A one-wheel test rig for the tire system, in a discrete SAP plant.

The rig is a *sled* on a prismatic joint in the road plane (its direction sets
the slip angle), a *carrier* on a vertical prismatic joint on the sled (its
weight and the wheel's load the tire), and the *wheel* on a revolute joint on
the carrier (tilted about the heading to set the inclination). The wheel body
frame follows the car's convention: y along the spin axis, to the left.

Used by the tests (steady state at a held slip, braking to standstill, load at
rest) and by the benchmark. A large sled mass holds the speed, a large spin
inertia holds the slip ratio.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import (
    FixedOffsetFrame,
    PrismaticJoint,
    RevoluteJoint,
    RotationalInertia,
    SpatialInertia,
    UnitInertia,
)
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput

from fst_drake.tires.magic_formula import TireModel
from fst_drake.tires.road import FlatRoad, Road
from fst_drake.tires.tire_system import TireSystem
from fst_drake.tires.vertical import VerticalModel

__all__ = ["SingleWheelRig", "build_single_wheel_rig", "static_height"]


@dataclass
class SingleWheelRig:
    """The built rig: diagram, plant, tire system, and the joints to set initial conditions."""

    diagram: Diagram
    plant: object
    tires: TireSystem
    sled: PrismaticJoint
    lift: PrismaticJoint
    spin: RevoluteJoint
    logger: object
    time_step: float

    def simulate(
        self,
        duration: float,
        speed: float = 0.0,
        spin_rate: float = 0.0,
        height: float | None = None,
        realtime_info: bool = False,
    ) -> tuple[np.ndarray, np.ndarray, Simulator]:
        """Run from the given initial sled speed, wheel spin rate and wheel-centre height.

        Returns ``(times, channels, simulator)`` with the tire channels logged every step.
        """
        context = self.diagram.CreateDefaultContext()
        plant_context = self.plant.GetMyMutableContextFromRoot(context)
        self.sled.set_translation_rate(plant_context, speed)
        self.spin.set_angular_rate(plant_context, spin_rate)
        if height is not None:
            self.lift.set_translation(plant_context, height)
        simulator = Simulator(self.diagram, context)
        simulator.Initialize()
        simulator.AdvanceTo(duration)
        log = self.logger.FindLog(context)
        return log.sample_times(), log.data().T, simulator


def build_single_wheel_rig(
    tire: TireModel,
    *,
    corner: str = "fl",
    carrier_mass: float = 60.0,
    wheel_mass: float = 10.0,
    spin_inertia: float = 0.3,
    sled_mass: float = 1.0,
    slip_angle_rad: float = 0.0,
    inclination_rad: float = 0.0,
    brake_damping: float = 0.0,
    drive_torque: float = 0.0,
    lift_damping: float = 2000.0,
    time_step: float = 1e-3,
    road: Road | None = None,
    friction_scale: float = 1.0,
    low_speed_damping_ratio: float = 0.5,
    sampled_outputs: bool = True,
) -> SingleWheelRig:
    """Build the rig around one tire; see the module docstring for the layout.

    The tire load at rest is ``(carrier_mass + wheel_mass) g``; the sled moves
    along ``(cos a, sin a, 0)`` with ``a = slip_angle_rad`` while the wheel
    heads along x, so the steady slip angle is ``a``. ``brake_damping`` (N m s/rad)
    is a viscous brake on the wheel joint, ``drive_torque`` (N m) a constant
    torque on it; ``lift_damping`` (N s/m) damps the carrier's bounce;
    ``sampled_outputs`` is the plant's ``use_sampled_output_ports`` (Drake's
    default True; the tire system works either way).
    """
    builder = DiagramBuilder()
    config = MultibodyPlantConfig(
        time_step=time_step, discrete_contact_approximation="sap", use_sampled_output_ports=sampled_outputs
    )
    plant, _ = AddMultibodyPlant(config, builder)
    sled = plant.AddRigidBody("sled", SpatialInertia(sled_mass, np.zeros(3), UnitInertia(1.0, 1.0, 1.0)))
    carrier = plant.AddRigidBody("carrier", SpatialInertia(carrier_mass, np.zeros(3), UnitInertia(0.1, 0.1, 0.1)))
    # Spin inertia about body y; the other two only need to make a valid inertia.
    i_other = max(spin_inertia, 1e-3)
    wheel = plant.AddRigidBody(
        "wheel",
        SpatialInertia.MakeFromCentralInertia(
            wheel_mass, np.zeros(3), RotationalInertia(i_other, spin_inertia, i_other)
        ),
    )
    direction = np.array([math.cos(slip_angle_rad), math.sin(slip_angle_rad), 0.0])
    sled_joint = plant.AddJoint(PrismaticJoint("sled_x", plant.world_frame(), sled.body_frame(), direction))
    lift_joint = plant.AddJoint(
        PrismaticJoint("lift_z", sled.body_frame(), carrier.body_frame(), [0.0, 0.0, 1.0], damping=lift_damping)
    )
    # Tilt the spin axis about the heading: rotation about x by gamma gives a . n = sin(gamma).
    frame_on_carrier = plant.AddFrame(
        FixedOffsetFrame(
            "wheel_mount", carrier.body_frame(), RigidTransform(RotationMatrix.MakeXRotation(inclination_rad))
        )
    )
    frame_on_wheel = wheel.body_frame()
    spin_joint = plant.AddJoint(
        RevoluteJoint("spin", frame_on_carrier, frame_on_wheel, [0.0, 1.0, 0.0], damping=brake_damping)
    )
    plant.AddJointActuator("drive", spin_joint)
    plant.Finalize()
    tires = builder.AddSystem(
        TireSystem(
            plant,
            {corner: wheel},
            {corner: tire},
            road or FlatRoad(),
            friction_scale=friction_scale,
            time_step=time_step,
            low_speed_damping_ratio=low_speed_damping_ratio,
        )
    )
    builder.Connect(plant.get_body_poses_output_port(), tires.GetInputPort("body_poses"))
    builder.Connect(plant.get_body_spatial_velocities_output_port(), tires.GetInputPort("body_spatial_velocities"))
    builder.Connect(tires.GetOutputPort("spatial_forces"), plant.get_applied_spatial_force_input_port())
    torque = builder.AddSystem(ConstantVectorSource([drive_torque]))
    builder.Connect(torque.get_output_port(), plant.get_actuation_input_port())
    logger = LogVectorOutput(tires.GetOutputPort("channels"), builder, publish_period=time_step)
    diagram = builder.Build()
    return SingleWheelRig(diagram, plant, tires, sled_joint, lift_joint, spin_joint, logger, time_step)


def static_height(tire: TireModel, load_N: float) -> float:
    """Wheel-centre height at which the tire carries ``load_N`` at rest on flat ground."""
    return VerticalModel(tire.c, tire.tir, tire.pressure_Pa).loaded_radius(load_N)
