"""A suspension rig for tests: the chassis held at design, forces at the wheel centres."""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce_
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantValueSource, ConstantVectorSource

from fst_drake.forces.suspension import SuspensionForces
from fst_drake.plant.builder import build_car


class SuspensionRig:
    """build_car with a fixed chassis; vertical wheel-centre forces; a steering angle."""

    def __init__(
        self, vehicle, wheel_forces: dict[str, float], steering_wheel_rad: float = 0.0, compliant: bool = True
    ):
        b = DiagramBuilder()
        self.car = build_car(b, vehicle, compliant=compliant, visuals=False, fixed_chassis=True)
        plant = self.car.plant
        susp = b.AddSystem(SuspensionForces(self.car))
        b.Connect(plant.get_state_output_port(), susp.GetInputPort("plant_state"))
        b.Connect(susp.GetOutputPort("generalized_force"), plant.get_applied_generalized_force_input_port())
        forces = []
        for c, fz in wheel_forces.items():
            f = ExternallyAppliedSpatialForce_[float]()
            f.body_index = self.car.corners[c].wheel.index()
            f.p_BoBq_B = np.zeros(3)
            f.F_Bq_W = SpatialForce(np.zeros(3), np.array([0.0, 0.0, fz]))
            forces.append(f)
        src = b.AddSystem(ConstantValueSource(AbstractValue.Make(forces)))
        b.Connect(src.get_output_port(), plant.get_applied_spatial_force_input_port())
        sw = b.AddSystem(ConstantVectorSource(np.array([steering_wheel_rad, 0.0])))
        b.Connect(sw.get_output_port(), plant.get_desired_state_input_port(self.car.steering_instance))
        act = b.AddSystem(ConstantVectorSource(np.zeros(plant.num_actuated_dofs(self.car.car_instance))))
        b.Connect(act.get_output_port(), plant.get_actuation_input_port(self.car.car_instance))
        self.diagram = b.Build()
        self.susp = susp

    def settle(self, duration: float = 2.0) -> np.ndarray:
        sim = Simulator(self.diagram)
        sim.Initialize()
        sim.AdvanceTo(duration)
        self.context = sim.get_context()
        self.plant_context = self.car.plant.GetMyContextFromRoot(self.context)
        return self.car.plant.GetPositionsAndVelocities(self.plant_context)

    def wheel_center(self, corner: str) -> np.ndarray:
        return self.car.plant.EvalBodyPoseInWorld(self.plant_context, self.car.corners[corner].wheel).translation()
