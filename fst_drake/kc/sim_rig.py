"""The simulated K&C rig: the car's SAP plant with the chassis held, settled to rest under pad loads.

This is the same diagram a simulation runs (``build_car`` with
``fixed_chassis=True``, the coilovers and anti-roll bars of
:class:`~fst_drake.forces.suspension.SuspensionForces`, the steering column's
PD actuator holding the steering wheel) with :class:`~fst_drake.kc.pads.WheelPads`
in place of the tires. A static rig point is found by simulating to rest at
the plant's own step: the links (compliant or rigid), the coupler, the column
and the dampers are all as in a run, so the deflections are the model's.
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from fst_drake.forces.suspension import SuspensionForces
from fst_drake.kc.pads import WheelPads, pad_gains
from fst_drake.plant.builder import build_car
from fst_drake.plant.layout import CORNERS
from fst_drake.plant.wheel_measures import WheelPose, read_wheel

# Chunk of simulated time between checks for rest, and the rest tolerance on
# every generalized velocity (m/s or rad/s). The slowest mode left is the
# steering column's (about 50 Hz): 1e-5 rad/s of it is a 3e-8 rad swing, and
# the wheel angles settle to 1e-5 deg (checked against settling ten times
# longer).
_CHUNK_S = 0.02
_REST_V = 1e-5


class NotSettled(RuntimeError):
    """The rig did not come to rest in the time allowed."""


class SimulatedRig:
    """Build once, then :meth:`settle` under any pad commands."""

    def __init__(self, vehicle, compliant: bool = True, time_step: float = 1e-3):
        b = DiagramBuilder()
        self.car = build_car(b, vehicle, time_step=time_step, compliant=compliant, visuals=False, fixed_chassis=True)
        plant = self.car.plant
        susp = b.AddSystem(SuspensionForces(self.car))
        b.Connect(plant.get_state_output_port(), susp.GetInputPort("plant_state"))
        b.Connect(susp.GetOutputPort("generalized_force"), plant.get_applied_generalized_force_input_port())
        axles = (vehicle.front, vehicle.rear)
        mass = min(a.unsprung.mass for a in axles)
        inertia = min(min(a.unsprung.upright_inertia) for a in axles)
        self.pads = b.AddSystem(WheelPads(self.car, pad_gains(mass, inertia, time_step)))
        b.Connect(plant.get_body_poses_output_port(), self.pads.GetInputPort("body_poses"))
        b.Connect(plant.get_body_spatial_velocities_output_port(), self.pads.GetInputPort("body_spatial_velocities"))
        b.Connect(self.pads.GetOutputPort("spatial_forces"), plant.get_applied_spatial_force_input_port())
        # The steering robot holds the steering wheel: the column's PD actuator
        # pulls the pinion toward this angle through the column's stiffness.
        self._steer = b.AddSystem(ConstantVectorSource(np.zeros(2)))
        b.Connect(self._steer.get_output_port(), plant.get_desired_state_input_port(self.car.steering_instance))
        n_act = plant.num_actuated_dofs(self.car.car_instance)
        act = b.AddSystem(ConstantVectorSource(np.zeros(n_act)))
        b.Connect(act.get_output_port(), plant.get_actuation_input_port(self.car.car_instance))
        self.diagram = b.Build()
        self.simulator = Simulator(self.diagram)
        self.context = self.simulator.get_mutable_context()
        self.plant_context = plant.GetMyMutableContextFromRoot(self.context)
        self.pads_context = self.pads.GetMyMutableContextFromRoot(self.context)
        self._command = np.zeros(len(CORNERS) * 5)
        self.pads.GetInputPort("command").FixValue(self.pads_context, self._command)
        self.simulator.Initialize()
        self.sim_time = 0.0

    def command(self, commands: dict[str, dict[str, float]]) -> None:
        """Set the pads' commands (see :data:`fst_drake.kc.pads.COMMAND_FIELDS`)."""
        self._command = WheelPads.command_vector(commands)
        self.pads.GetInputPort("command").FixValue(self.pads_context, self._command)

    def settle(self, max_time: float = 3.0, min_time: float = 0.04) -> float:
        """Simulate until every velocity is below the rest tolerance; returns the time it took."""
        plant = self.car.plant
        t0 = self.context.get_time()
        t = t0
        while True:
            t += _CHUNK_S
            self.simulator.AdvanceTo(t)
            v = plant.GetVelocities(self.plant_context)
            if t - t0 >= min_time and np.max(np.abs(v)) < _REST_V:
                break
            if t - t0 > max_time:
                raise NotSettled(
                    f"the rig was still moving after {max_time:.1f} s (largest velocity {np.max(np.abs(v)):.2e})"
                )
        self.sim_time += t - t0
        return t - t0

    def wheel(self, corner: str) -> WheelPose:
        return read_wheel(self.car, self.plant_context, corner)

    def pad_loads(self) -> dict[str, dict]:
        """The pads' loads at the current state (see :meth:`WheelPads.corner_loads`)."""
        poses = self.car.plant.get_body_poses_output_port().Eval(self.plant_context)
        vels = self.car.plant.get_body_spatial_velocities_output_port().Eval(self.plant_context)
        return self.pads.corner_loads(poses, vels, self._command)

    def upright_pose(self, corner: str):
        return self.car.plant.EvalBodyPoseInWorld(self.plant_context, self.car.corners[corner].upright)
