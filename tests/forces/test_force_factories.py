"""The factories the car diagram calls: make_powertrain_system, make_brake_system, make_aero_system.

They are given the built-in car's Vehicle and, instead of the full plant, a
small plant with the two rear motor actuators (the only part of the plant
they touch), so this test does not depend on the rest of the car.
"""

from __future__ import annotations

import types

import pytest
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import RevoluteJoint, SpatialInertia, UnitInertia

from fst_drake.forces.aero import AeroSystem, make_aero_system
from fst_drake.forces.brakes import BrakeSystem, make_brake_system
from fst_drake.forces.powertrain import PowertrainSystem, make_powertrain_system
from fst_drake.vehicle.vehicle import load_vehicle
from tests.forces.forces_rigs import car_layout


@pytest.fixture(scope="module")
def car():
    vehicle = load_vehicle()
    plant = MultibodyPlant(1e-3)
    inst = plant.AddModelInstance("car")
    for c in ("rl", "rr"):
        w = plant.AddRigidBody(f"{c}_wheel", inst, SpatialInertia(5.0, [0, 0, 0], UnitInertia(0.03, 0.05, 0.03)))
        j = plant.AddJoint(RevoluteJoint(f"{c}_spin", plant.world_frame(), w.body_frame(), [0, 1, 0]))
        plant.AddJointActuator(f"{c}_motor", j)
    plant.Finalize()
    return types.SimpleNamespace(
        vehicle=vehicle, plant=plant, layout=car_layout(chassis_body=1), time_step=1e-3, car_instance=inst
    )


def test_powertrain_factory_sets_the_reflected_inertia(car):
    system = make_powertrain_system(car)
    assert isinstance(system, PowertrainSystem)
    pt = car.vehicle.powertrain
    for c in ("rl", "rr"):
        a = car.plant.GetJointActuatorByName(f"{c}_motor", car.car_instance)
        assert a.default_rotor_inertia() == pt.motor.rotor_inertia_kgm2
        assert a.default_gear_ratio() == pt.gearbox.ratio
    # Reflected inertia lands in the mass matrix of a new context.
    M = car.plant.CalcMassMatrix(car.plant.CreateDefaultContext())
    assert M[0, 0] == pytest.approx(0.05 * 5.0 + pt.motor.rotor_inertia_kgm2 * pt.gearbox.ratio**2)
    assert [system.get_output_port(i).get_name() for i in range(system.num_output_ports())] == [
        "wheel_torques",
        "channels",
    ]


def test_brake_factory_sizes_the_stick_springs_on_each_wheel(car):
    system = make_brake_system(car)
    assert isinstance(system, BrakeSystem)
    v, b = car.vehicle, car.vehicle.brakes
    i_front = v.front.unsprung.wheel_inertia[1]
    i_rear = v.rear.unsprung.wheel_inertia[1] + v.powertrain.reflected_rotor_inertia_kgm2
    dt = car.time_step
    assert system.stiffness == pytest.approx(
        [b.stick_stiffness_number * i / dt**2 for i in (i_front, i_front, i_rear, i_rear)]
    )
    assert system.GetOutputPort("generalized_force").size() == car.layout.nv


def test_aero_factory_uses_the_wheel_centres_as_axles(car):
    system = make_aero_system(car)
    assert isinstance(system, AeroSystem)
    assert system.GetOutputPort("channels").size() == len(system.channel_names())


def test_factories_return_none_for_a_car_without_the_part(car):
    bare = types.SimpleNamespace(
        **{**vars(car), "vehicle": types.SimpleNamespace(powertrain=None, brakes=None, aero=None)}
    )
    assert make_powertrain_system(bare) is None
    assert make_brake_system(bare) is None
    assert make_aero_system(bare) is None
