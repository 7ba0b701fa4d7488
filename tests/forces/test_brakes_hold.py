"""Stick-slip brakes on Drake rigs at dt = 1 ms: stop without chatter, hold on a 10 % slope."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import PrismaticJoint, RevoluteJoint, SpatialInertia, UnitInertia
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import Adder, ConstantVectorSource, VectorLogSink

from fst_drake.forces.brakes import BrakeSystem, torque_capacities
from fst_drake.plant.layout import CORNERS, CarLayout
from fst_drake.vehicle.brakes_def import BrakesDef
from fst_drake.vehicle.yaml_io import load_typed
from tests.forces.forces_rigs import MODELS

DT = 1e-3
G = 9.81


def wheel_inertia(i_spin: float, mass: float = 5.0) -> SpatialInertia:
    return SpatialInertia(mass, [0, 0, 0], UnitInertia(0.5 * i_spin / mass, i_spin / mass, 0.5 * i_spin / mass))


def run(builder, plant, brakes_sys, layout, pedal_N, t_end, extra_tau=None):
    """Wire brakes into the rig, log the plant state, simulate; returns (t, x) logs."""
    builder.Connect(plant.get_state_output_port(), brakes_sys.GetInputPort("plant_state"))
    pedal = builder.AddSystem(ConstantVectorSource([pedal_N]))
    builder.Connect(pedal.get_output_port(), brakes_sys.GetInputPort("brake_pedal_N"))
    if extra_tau is None:
        builder.Connect(brakes_sys.GetOutputPort("generalized_force"), plant.get_applied_generalized_force_input_port())
    else:
        add = builder.AddSystem(Adder(2, layout.nv))
        ext = builder.AddSystem(ConstantVectorSource(extra_tau))
        builder.Connect(brakes_sys.GetOutputPort("generalized_force"), add.get_input_port(0))
        builder.Connect(ext.get_output_port(), add.get_input_port(1))
        builder.Connect(add.get_output_port(), plant.get_applied_generalized_force_input_port())
    log = builder.AddSystem(VectorLogSink(layout.nq + layout.nv, DT))
    builder.Connect(plant.get_state_output_port(), log.get_input_port())
    diagram = builder.Build()
    return diagram, log


@pytest.fixture(scope="module")
def brakes() -> BrakesDef:
    return load_typed(MODELS / "brakes.yaml", BrakesDef)


def test_spinning_wheels_stop_and_stay_stopped_without_chatter(brakes):
    """Four free wheels (no ground): braked from 50 rad/s, then one also loaded by a steady torque."""
    inertias = {"fl": 0.25, "fr": 0.25, "rl": 0.376, "rr": 0.376}
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(time_step=DT, discrete_contact_approximation="sap"), builder)
    joints = {}
    for c in CORNERS:
        w = plant.AddRigidBody(c, wheel_inertia(inertias[c]))
        joints[c] = plant.AddJoint(RevoluteJoint(c, plant.world_frame(), w.body_frame(), [0, 1, 0]))
    plant.Finalize()
    nq = plant.num_positions()
    lay = CarLayout(
        nq=nq,
        nv=plant.num_velocities(),
        wheel_spin_q={c: joints[c].position_start() for c in CORNERS},
        wheel_spin_v={c: nq + joints[c].velocity_start() for c in CORNERS},
        wheel_spin_vdof={c: joints[c].velocity_start() for c in CORNERS},
    )
    bsys = builder.AddSystem(BrakeSystem(lay, brakes, inertias, DT))
    steady = np.zeros(lay.nv)
    steady[lay.wheel_spin_vdof["rr"]] = 40.0  # a driving torque well below the rear capacity
    diagram, log = run(builder, plant, bsys, lay, 300.0, 1.5, extra_tau=steady)
    sim = Simulator(diagram)
    pctx = plant.GetMyContextFromRoot(sim.get_mutable_context())
    plant.SetVelocities(pctx, np.full(4, 50.0))
    sim.AdvanceTo(1.5)
    data = log.FindLog(sim.get_context())
    t, x = data.sample_times(), data.data()
    for _i, c in enumerate(CORNERS):
        w = x[lay.wheel_spin_v[c]]
        theta = x[lay.wheel_spin_q[c]]
        i_stop = int(np.argmax(w <= 0.0))
        assert 0 < i_stop < len(t) - 200, c
        settled = slice(i_stop + 50, None)  # 50 steps after the stop
        assert np.max(np.abs(w[settled])) < 1e-6, c  # no chatter
        assert np.ptp(theta[settled]) < 1e-6, c  # no creep
    # The steadily loaded wheel holds with an elastic deflection of T / k only.
    k_rr = bsys.stiffness[3]
    assert 40.0 / k_rr < 1e-3  # "tiny": under a milliradian


def slope_rig(brakes: BrakesDef, grade: float, v0: float, pedal_N: float, t_end: float):
    """A 280 kg body on a prismatic x joint on a grade, four 0.23 m wheels rolling without slip."""
    m_body, r, i_w = 260.0, 0.23, 0.3
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(time_step=DT, discrete_contact_approximation="sap"), builder)
    body = plant.AddRigidBody("body", SpatialInertia.SolidBoxWithMass(m_body, 1.5, 1.2, 0.5))
    slide = plant.AddJoint(PrismaticJoint("x", plant.world_frame(), body.body_frame(), [1, 0, 0]))
    joints = {}
    for c in CORNERS:
        w = plant.AddRigidBody(c, wheel_inertia(i_w))
        joints[c] = plant.AddJoint(RevoluteJoint(c, body.body_frame(), w.body_frame(), [0, 1, 0]))
        plant.AddCouplerConstraint(slide, joints[c], r)
    theta = math.atan(grade)  # uphill is +x
    plant.mutable_gravity_field().set_gravity_vector([-G * math.sin(theta), 0.0, -G * math.cos(theta)])
    plant.Finalize()
    nq = plant.num_positions()
    lay = CarLayout(
        nq=nq,
        nv=plant.num_velocities(),
        wheel_spin_q={c: joints[c].position_start() for c in CORNERS},
        wheel_spin_v={c: nq + joints[c].velocity_start() for c in CORNERS},
        wheel_spin_vdof={c: joints[c].velocity_start() for c in CORNERS},
    )
    bsys = builder.AddSystem(BrakeSystem(lay, brakes, i_w, DT))
    diagram, log = run(builder, plant, bsys, lay, pedal_N, t_end)
    sim = Simulator(diagram)
    pctx = plant.GetMyContextFromRoot(sim.get_mutable_context())
    plant.SetVelocities(pctx, np.concatenate(([v0], np.full(4, v0 / r))))
    sim.AdvanceTo(t_end)
    data = log.FindLog(sim.get_context())
    m_total = m_body + 4 * 5.0
    return data.sample_times(), data.data(), slide, bsys, m_total, r, theta


def test_car_held_on_ten_percent_slope_without_creep_or_chatter(brakes):
    pedal = 300.0
    t, x, slide, bsys, m, r, theta = slope_rig(brakes, 0.10, v0=3.0, pedal_N=pedal, t_end=3.0)
    nq = 5
    pos, vel = x[0], x[nq]
    i_stop = int(np.argmax(vel <= 0.0))
    assert 0 < i_stop < len(t) // 3
    # After the stop the car rocks back on the brakes' elastic deflection, and
    # that motion dies away (no sustained chatter): the peak speed in each
    # 50 ms window falls, and after 0.5 s it is nil.
    peaks = [np.max(np.abs(vel[i_stop + k : i_stop + k + 50])) for k in range(0, 500, 50)]
    assert all(b < a for a, b in zip(peaks, peaks[1:]))
    settled = slice(i_stop + 500, None)
    assert np.max(np.abs(vel[settled])) < 1e-6
    assert np.max(np.abs(x[nq + 1 : nq + 5, settled])) < 1e-5
    # No creep: over the last 2 s it does not move.
    assert np.ptp(pos[settled]) < 1e-7
    # The spring-back from the stop is elastic: the pads' springs, loaded to
    # capacity one way while sliding, unload and at most reload the other
    # way, so the car moves back by less than twice the deflection at
    # capacity, about half a millimetre per side here.
    t_f, t_r = torque_capacities(pedal, brakes)
    elastic = max(t_f, t_r) / float(np.min(bsys.stiffness)) * r
    assert elastic < 1e-3
    assert abs(pos[i_stop] - pos[-1]) <= 2 * elastic
    # Holding the slope itself needs only a fraction of the capacity.
    hold_torque = m * G * math.sin(theta) * r
    assert hold_torque < 2 * (t_f + t_r)


def test_released_brakes_let_the_car_roll_down(brakes):
    t, x, *_ = slope_rig(brakes, 0.10, v0=0.0, pedal_N=0.0, t_end=0.5)
    a = (x[5][-1] - x[5][100]) / (t[-1] - t[100])
    assert a < -0.5  # rolls downhill (the hold above is the brakes, not numerics)
