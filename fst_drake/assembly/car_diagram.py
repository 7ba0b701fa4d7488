"""The whole car as one Drake diagram: plant, force systems, driver inputs, loggers.

Wiring, by default (every port by name):

    driver ──discrete_state──► [θ, throttle, brake_pedal_N] (C++ demultiplexer) ──► controls
    controls ──► [θ, 0] ──► plant steering desired state (column PD)
    plant state, controls ──────────────────────────────────────┐
    aero ──state (force in W, held at its own rate)──────────────┴─► whole-car forces
    whole-car forces (tires, coilovers, ARBs, heave springs, brakes, motors, driveshaft reaction,
                      aero, the battery's state of charge and power limits)
           ──generalized_force──► plant applied generalized force
           ──wheel_torques──────► plant actuation (driven wheels)

The per-step forces are one system (:mod:`fst_drake.forces.whole_car`) whose
torques and powertrain channels Drake serves from its state in C++; the
selections are C++ copies, so a plant step calls into Python twice (the
force output and the force system's update); the
driver and aero at their own rates. A driver without a ``discrete_state``
output has its three output ports multiplexed instead.

``separate_force_systems=True`` builds the force systems one by one (the same
physics, one system each), as below; the whole-car system is checked against
it (``tests/forces/test_whole_car.py``):

    driver ──steering_wheel_rad──► [θ, 0] ──► plant steering desired state (column PD)
           ──throttle, brake_pedal_N──► powertrain ──wheel_torques──► plant actuation (rear motors)
                                        brakes ─────generalized_force─┐
    suspension (coilovers, ARBs) ──generalized_force─────────────────┤
    driveshaft reaction (inboard motors) ──generalized_force─────────┴─► Adder ─► plant generalized force
    tires ──spatial_forces──┐
    aero  ──spatial_forces──┴─► multiplexer ─► plant applied spatial force

The plant's full state is logged at every step (cheap, in C++), which is what the
link-force reconstruction needs (q_n with v_{n+1}); every system's ``channels``
output is logged at the scenario's sample rate.
"""

from __future__ import annotations

import dataclasses as dc
from typing import Any

import numpy as np
from pydrake.multibody.plant import ExternallyAppliedSpatialForceMultiplexer
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from pydrake.systems.primitives import (
    Adder,
    ConstantVectorSource,
    Demultiplexer,
    LogVectorOutput,
    MatrixGain,
    Multiplexer,
)

from fst_drake.forces.aero import make_aero_system
from fst_drake.forces.battery_system import make_battery_system
from fst_drake.forces.brakes import make_brake_system
from fst_drake.forces.powertrain import make_powertrain_system
from fst_drake.forces.suspension import SuspensionForces
from fst_drake.plant.builder import CarModel, build_car
from fst_drake.plant.layout import CORNERS


@dc.dataclass
class ChannelSource:
    """A system output to log, and the column names of its entries."""

    system: Any
    port: Any
    names: list[str]


@dc.dataclass
class CarDiagram:
    diagram: Any
    car: CarModel
    systems: dict[str, Any]
    channel_sources: list[ChannelSource]
    state_logger: Any
    channel_loggers: list[Any]
    tire_logger: Any = None
    drive_logger: Any = None  # driven wheel torques every step, when the motors are inboard
    tire_channel_names: list[str] = dc.field(default_factory=list)  # the tire channels' names, in order

    @property
    def plant(self):
        return self.car.plant


def load_tire_models(vehicle, friction_scale: float = 1.0) -> dict:
    """Each corner's tire: its axle's .tir file mounted on that corner's side."""
    from fst_drake.tires.magic_formula import TireModel

    tires = {}
    for c in CORNERS:
        axle = "front" if c[0] == "f" else "rear"
        side = "left" if c[1] == "l" else "right"
        tires[c] = TireModel.from_file(vehicle.tire_path(axle), side, friction_scale=friction_scale)
    return tires


def _tire_system(car: CarModel, friction_scale: float, road=None):
    """The Magic Formula tire system for the four wheels (fst_drake.tires), on ``road`` (default flat)."""
    from fst_drake.tires.road import FlatRoad
    from fst_drake.tires.tire_system import TireSystem

    tires = load_tire_models(car.vehicle, friction_scale)
    wheels = {c: car.corners[c].wheel for c in CORNERS}
    return TireSystem(car.plant, wheels, tires, road if road is not None else FlatRoad(), time_step=car.time_step)


def _tire_set(car: CarModel, friction_scale: float, road=None):
    """The Magic Formula tires of the four wheels (fst_drake.tires) on ``road`` (default flat), no Drake system."""
    from fst_drake.tires.road import FlatRoad
    from fst_drake.tires.tire_system import TireSet

    tires = load_tire_models(car.vehicle, friction_scale)
    wheels = {c: car.corners[c].wheel for c in CORNERS}
    return TireSet(wheels, tires, road if road is not None else FlatRoad(), time_step=car.time_step)


def build_car_diagram(
    vehicle,
    time_step: float = 1e-3,
    compliant: bool = True,
    friction_scale: float = 1.0,
    driver=None,
    sample_period: float = 0.01,
    meshcat=None,
    extra: Any = None,
    full_rate_loads: bool = False,
    road: Any = None,
    separate_force_systems: bool = False,
) -> CarDiagram:
    """Build the car's diagram.

    ``driver`` is a system with output ports ``steering_wheel_rad``, ``throttle``
    and ``brake_pedal_N`` (and optionally an input ``plant_state``), or a
    function of the built car returning one; None holds the wheel straight with
    no pedals. ``extra(builder, car)`` may add systems
    (e.g. a test rig's forces) and return a list of ChannelSource. ``road`` is
    the :class:`~fst_drake.tires.road.Road` under the tires (default flat);
    it is kept as ``systems["road"]``. ``separate_force_systems`` builds one
    Drake system per force model instead of the whole-car force system (the
    same results; slower).
    """
    builder = DiagramBuilder()
    car = build_car(builder, vehicle, time_step=time_step, compliant=compliant, visuals=meshcat is not None)
    plant = car.plant
    state = plant.get_state_output_port()
    systems: dict[str, Any] = {"plant": plant}
    channels: list[ChannelSource] = []

    # --- driver inputs --------------------------------------------------------
    if callable(driver) and not isinstance(driver, LeafSystem):
        driver = driver(car)  # a factory that needs the built car (its layout)
    if driver is None:
        driver = builder.AddSystem(_HeldControls())
    else:
        builder.AddSystem(driver)
        if _has_input(driver, "plant_state"):
            builder.Connect(state, driver.GetInputPort("plant_state"))
    systems["driver"] = driver
    if separate_force_systems:
        spatial, tires_channels, drive_torques = _separate_force_systems(
            builder, car, driver, channels, systems, friction_scale, road
        )
        tire_channel_names = systems["tires"].channel_names()
    else:
        spatial, tires_channels, drive_torques = _whole_car_forces(
            builder, car, driver, channels, systems, friction_scale, road
        )
        tire_channel_names = systems["car_forces"].channel_names("tire")
    systems["road"] = road
    if extra is not None:
        for src in extra(builder, car, spatial) or []:
            channels.append(src)
    if len(spatial) == 1:
        builder.Connect(spatial[0], plant.get_applied_spatial_force_input_port())
    elif spatial:
        mux = builder.AddSystem(ExternallyAppliedSpatialForceMultiplexer(len(spatial)))
        for i, port in enumerate(spatial):
            builder.Connect(port, mux.get_input_port(i))
        builder.Connect(mux.get_output_port(), plant.get_applied_spatial_force_input_port())

    if _has_output(driver, "channels"):
        channels.append(ChannelSource(driver, driver.GetOutputPort("channels"), driver.channel_names()))

    # --- logging ---------------------------------------------------------------------
    state_logger = LogVectorOutput(state, builder, publish_period=time_step)
    state_logger.set_name("state_log")
    loggers = []
    for src in channels:
        lg = LogVectorOutput(src.port, builder, publish_period=sample_period)
        loggers.append(lg)
    # The tire channels at every step too: the rigid car's link loads come from
    # the uprights' equations of motion, which need the tire wrench of each step;
    # likewise the drive torques, whose reaction the driveshafts put into the chassis.
    tire_logger = drive_logger = None
    if full_rate_loads or not compliant:
        tire_logger = LogVectorOutput(tires_channels, builder, publish_period=time_step)
        if drive_torques is not None:
            drive_logger = LogVectorOutput(drive_torques, builder, publish_period=time_step)
    if meshcat is not None:
        from pydrake.geometry import MeshcatVisualizer

        MeshcatVisualizer.AddToBuilder(builder, car.scene_graph, meshcat)
    diagram = builder.Build()
    return CarDiagram(
        diagram=diagram,
        car=car,
        systems=systems,
        channel_sources=channels,
        state_logger=state_logger,
        channel_loggers=loggers,
        tire_logger=tire_logger,
        drive_logger=drive_logger,
        tire_channel_names=list(tire_channel_names),
    )


def _separate_force_systems(builder, car, driver, channels, systems, friction_scale, road):
    """One Drake system per force model. Returns the spatial-force ports for the plant, the tire
    channels' port and the drive torques' port when the motors are inboard (else None)."""
    plant = car.plant
    state = plant.get_state_output_port()
    to_desired = builder.AddSystem(MatrixGain(np.array([[1.0], [0.0]])))
    to_desired.set_name("steering_desired_state")
    builder.Connect(driver.GetOutputPort("steering_wheel_rad"), to_desired.get_input_port())
    builder.Connect(to_desired.get_output_port(), plant.get_desired_state_input_port(car.steering_instance))

    # --- generalized forces: suspension + brakes ---------------------------------
    susp = builder.AddSystem(SuspensionForces(car))
    susp.set_name("suspension")
    builder.Connect(state, susp.GetInputPort("plant_state"))
    systems["suspension"] = susp
    channels.append(ChannelSource(susp, susp.GetOutputPort("channels"), susp.channel_names()))
    gen_sources = [susp.GetOutputPort("generalized_force")]

    brakes = make_brake_system(car)
    if brakes is not None:
        builder.AddSystem(brakes)
        builder.Connect(state, brakes.GetInputPort("plant_state"))
        builder.Connect(driver.GetOutputPort("brake_pedal_N"), brakes.GetInputPort("brake_pedal_N"))
        gen_sources.append(brakes.GetOutputPort("generalized_force"))
        channels.append(ChannelSource(brakes, brakes.GetOutputPort("channels"), brakes.channel_names()))
        systems["brakes"] = brakes

    # --- actuation: the driven wheels' motors ----------------------------------------------------
    drive_reaction = None
    powertrain = make_powertrain_system(car)
    if powertrain is not None:
        builder.AddSystem(powertrain)
        builder.Connect(state, powertrain.GetInputPort("plant_state"))
        for name in ("throttle", "brake_pedal_N", "steering_wheel_rad"):
            if _has_input(powertrain, name):
                builder.Connect(driver.GetOutputPort(name), powertrain.GetInputPort(name))
        builder.Connect(powertrain.GetOutputPort("wheel_torques"), plant.get_actuation_input_port(car.car_instance))
        if car.vehicle.powertrain.mount == "inboard":  # hub motors react on the upright by themselves
            from fst_drake.forces.drive_reaction import DriveshaftReaction

            reaction = builder.AddSystem(DriveshaftReaction(car))
            reaction.set_name("driveshaft_reaction")
            builder.Connect(state, reaction.GetInputPort("plant_state"))
            builder.Connect(powertrain.GetOutputPort("wheel_torques"), reaction.GetInputPort("wheel_torques"))
            drive_reaction = reaction.GetOutputPort("generalized_force")
        channels.append(ChannelSource(powertrain, powertrain.GetOutputPort("channels"), powertrain.channel_names()))
        systems["powertrain"] = powertrain
        battery = make_battery_system(powertrain, car)
        if battery is not None:  # state of charge; its power limits act on the torques
            builder.AddSystem(battery)
            builder.Connect(powertrain.GetOutputPort("channels"), battery.GetInputPort("powertrain_channels"))
            builder.Connect(battery.GetOutputPort("limits_W"), powertrain.GetInputPort("battery_limits_W"))
            channels.append(ChannelSource(battery, battery.GetOutputPort("channels"), battery.channel_names()))
            systems["battery"] = battery
    else:
        zero = builder.AddSystem(ConstantVectorSource(np.zeros(plant.num_actuated_dofs(car.car_instance))))
        builder.Connect(zero.get_output_port(), plant.get_actuation_input_port(car.car_instance))

    if drive_reaction is not None:
        gen_sources.append(drive_reaction)
    if len(gen_sources) == 1:
        builder.Connect(gen_sources[0], plant.get_applied_generalized_force_input_port())
    else:
        adder = builder.AddSystem(Adder(len(gen_sources), plant.num_velocities()))
        adder.set_name("generalized_force_sum")
        for i, port in enumerate(gen_sources):
            builder.Connect(port, adder.get_input_port(i))
        builder.Connect(adder.get_output_port(), plant.get_applied_generalized_force_input_port())

    # --- spatial forces: tires + aero ---------------------------------------------
    spatial = []
    tires = _tire_system(car, friction_scale, road)
    builder.AddSystem(tires)
    tires.set_name("tires")
    builder.Connect(plant.get_body_poses_output_port(), tires.GetInputPort("body_poses"))
    builder.Connect(plant.get_body_spatial_velocities_output_port(), tires.GetInputPort("body_spatial_velocities"))
    spatial.append(tires.GetOutputPort("spatial_forces"))
    channels.append(ChannelSource(tires, tires.GetOutputPort("channels"), tires.channel_names()))
    systems["tires"] = tires
    aero = make_aero_system(car)
    if aero is not None:
        builder.AddSystem(aero)
        builder.Connect(state, aero.GetInputPort("plant_state"))
        spatial.append(aero.GetOutputPort("spatial_forces"))
        channels.append(ChannelSource(aero, aero.GetOutputPort("channels"), aero.channel_names()))
        systems["aero"] = aero
    drive_torques = powertrain.GetOutputPort("wheel_torques") if drive_reaction is not None else None
    return spatial, tires.GetOutputPort("channels"), drive_torques


def _whole_car_forces(builder, car, driver, channels, systems, friction_scale, road):
    """The whole-car force system (:mod:`fst_drake.forces.whole_car`) with the aero and the battery
    beside it. Returns as :func:`_separate_force_systems`."""
    from fst_drake.forces.whole_car import CONTROLS, WholeCarForces

    plant = car.plant
    state = plant.get_state_output_port()
    if _has_output(driver, "discrete_state"):
        # Pick the controls out of the driver's state in C++ (entries 0-2: see DriverSystem); a
        # copy, not a matrix gain: the rest of the state may hold NaN (not-yet-known values).
        xd = driver.GetOutputPort("discrete_state")
        select = builder.AddSystem(Demultiplexer([len(CONTROLS), xd.size() - len(CONTROLS)]))
        select.set_name("driver_controls")
        builder.Connect(xd, select.get_input_port())
        controls = select.get_output_port(0)
    else:
        mux = builder.AddSystem(Multiplexer([1] * len(CONTROLS)))
        mux.set_name("driver_controls")
        for i, name in enumerate(CONTROLS):
            builder.Connect(driver.GetOutputPort(name), mux.get_input_port(i))
        controls = mux.get_output_port()
    to_desired = builder.AddSystem(MatrixGain(np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])))
    to_desired.set_name("steering_desired_state")
    builder.Connect(controls, to_desired.get_input_port())
    builder.Connect(to_desired.get_output_port(), plant.get_desired_state_input_port(car.steering_instance))

    powertrain = make_powertrain_system(car)  # its controller arithmetic (and the motors' inertia on the plant)
    battery = make_battery_system(powertrain, car) if powertrain is not None else None  # its arithmetic
    aero = make_aero_system(car)
    forces = builder.AddSystem(
        WholeCarForces(
            car,
            _tire_set(car, friction_scale, road),
            powertrain=powertrain,
            aero_point_C=aero.reference_point if aero is not None else None,
            battery=battery,
        )
    )
    forces.set_name("car_forces")
    systems["car_forces"] = forces
    builder.Connect(state, forces.GetInputPort("plant_state"))
    builder.Connect(controls, forces.GetInputPort("controls"))
    builder.Connect(forces.GetOutputPort("generalized_force"), plant.get_applied_generalized_force_input_port())
    channels.append(
        ChannelSource(forces, forces.GetOutputPort("suspension_channels"), forces.channel_names("suspension"))
    )
    if forces.has_brakes:
        channels.append(ChannelSource(forces, forces.GetOutputPort("brake_channels"), forces.channel_names("brake")))
    drive_torques = None
    if powertrain is not None:
        torques = forces.GetOutputPort("wheel_torques")
        builder.Connect(torques, plant.get_actuation_input_port(car.car_instance))
        if forces.has_reaction:
            drive_torques = torques
        pt_channels = forces.GetOutputPort("powertrain_channels")
        channels.append(ChannelSource(forces, pt_channels, forces.channel_names("powertrain")))
        if battery is not None:  # state of charge, in the force system; its power limits act on the torques
            channels.append(
                ChannelSource(forces, forces.GetOutputPort("battery_channels"), forces.channel_names("battery"))
            )
    else:
        zero = builder.AddSystem(ConstantVectorSource(np.zeros(plant.num_actuated_dofs(car.car_instance))))
        builder.Connect(zero.get_output_port(), plant.get_actuation_input_port(car.car_instance))
    tire_channels = forces.GetOutputPort("tire_channels")
    channels.append(ChannelSource(forces, tire_channels, forces.channel_names("tire")))
    if aero is not None:  # at its own rate, applied through the force system
        builder.AddSystem(aero)
        builder.Connect(state, aero.GetInputPort("plant_state"))
        builder.Connect(aero.GetOutputPort("state"), forces.GetInputPort("aero_state"))
        channels.append(ChannelSource(aero, aero.GetOutputPort("channels"), aero.channel_names()))
        systems["aero"] = aero
    return [], tire_channels, drive_torques


def _has_input(system, name: str) -> bool:
    return any(system.get_input_port(i).get_name() == name for i in range(system.num_input_ports()))


def _has_output(system, name: str) -> bool:
    return any(system.get_output_port(i).get_name() == name for i in range(system.num_output_ports()))


class _HeldControls(LeafSystem):
    """Steering wheel straight, no throttle, no brake: a parked car."""

    def __init__(self):
        super().__init__()
        self.set_name("held_controls")
        for name in ("steering_wheel_rad", "throttle", "brake_pedal_N"):
            self.DeclareVectorOutputPort(
                name, 1, lambda ctx, out: out.SetFromVector([0.0]), prerequisites_of_calc={self.nothing_ticket()}
            )
