"""Aero forces: hand values, directions, split, sensitivities, and a Drake coast-down."""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np
import pytest
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import PrismaticJoint, SpatialInertia
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, VectorLogSink

from fst_drake.forces.aero import AeroSystem, aero_loads
from fst_drake.plant.chassis_state import ChassisIndex, read_chassis
from fst_drake.vehicle.aero_def import AeroDef, validate
from fst_drake.vehicle.yaml_io import load_typed
from tests.forces.forces_rigs import MODELS, RigStateAdapter, car_layout, car_state

X_FRONT, X_REAR = 0.0, -1.55


@pytest.fixture(scope="module")
def aero() -> AeroDef:
    d = load_typed(MODELS / "aero.yaml", AeroDef)
    validate(d, "aero.yaml")
    return d


def eval_system(aero: AeroDef, x: np.ndarray, body: int = 3):
    sys = AeroSystem(car_layout(chassis_body=body), aero, X_FRONT, X_REAR)
    ctx = sys.CreateDefaultContext()
    sys.GetInputPort("plant_state").FixValue(ctx, x)
    sys.ExecuteInitializationEvents(ctx)  # the loads are sampled into discrete state
    forces = sys.GetOutputPort("spatial_forces").Eval(ctx)
    ch = dict(zip(sys.channel_names(), sys.GetOutputPort("channels").Eval(ctx)))
    return forces, ch


def test_drag_downforce_and_axle_split_match_hand_values(aero):
    v = 20.0
    forces, ch = eval_system(aero, car_state(vx=v))
    q = 0.5 * aero.air_density_kgpm3 * v * v
    drag, down = q * aero.cda_m2, q * aero.cla_m2
    assert ch["aero_drag_N"] == pytest.approx(drag)
    x_p = aero.reference_point[0]
    front = down * (x_p - X_REAR) / (X_FRONT - X_REAR)
    assert ch["aero_downforce_front_N"] == pytest.approx(front)
    assert ch["aero_downforce_rear_N"] == pytest.approx(down - front)
    (f,) = forces
    assert int(f.body_index) == 3
    assert f.p_BoBq_B == pytest.approx(aero.reference_point)
    assert f.F_Bq_W.translational() == pytest.approx([-drag, 0.0, -down])
    assert f.F_Bq_W.rotational() == pytest.approx([0.0, 0.0, 0.0])


def test_forces_follow_the_chassis_heading_and_wind(aero):
    v = 15.0
    forces, ch = eval_system(aero, car_state(vx=v, yaw=0.5 * math.pi))  # driving along +y
    q = 0.5 * aero.air_density_kgpm3 * v * v
    assert forces[0].F_Bq_W.translational() == pytest.approx([0.0, -q * aero.cda_m2, -q * aero.cla_m2], abs=1e-9)
    # A 5 m/s tail wind (air moving with the car) lowers the airspeed to 10 m/s.
    windy = dc.replace(aero, wind_velocity_W_mps=[0.0, 5.0, 0.0])
    _, ch = eval_system(windy, car_state(vx=v, yaw=0.5 * math.pi))
    assert ch["aero_airspeed_mps"] == pytest.approx(10.0)
    assert ch["aero_drag_N"] == pytest.approx(0.5 * aero.air_density_kgpm3 * 100.0 * aero.cda_m2)
    # Reversing: drag flips, downforce does not.
    forces, _ = eval_system(aero, car_state(vx=-v))
    assert forces[0].F_Bq_W.translational()[0] == pytest.approx(q * aero.cda_m2)
    assert forces[0].F_Bq_W.translational()[2] == pytest.approx(-q * aero.cla_m2)


def test_ride_height_and_pitch_sensitivity(aero):
    sens = dc.replace(
        aero,
        dcla_dride_height_m2_per_m=-5.0,
        dcla_dpitch_m2_per_rad=8.0,
        dcda_dride_height_m2_per_m=1.0,
        dcda_dpitch_m2_per_rad=0.5,
    )
    v, dz, pitch = 20.0, 0.01, 0.01
    q = 0.5 * aero.air_density_kgpm3 * v * v
    # Raised 10 mm, level: only the ride-height terms act.
    _, ch = eval_system(sens, car_state(vx=v, pos=(0.0, 0.0, dz)))
    down = ch["aero_downforce_front_N"] + ch["aero_downforce_rear_N"]
    assert down == pytest.approx(q * (aero.cla_m2 - 5.0 * dz))
    assert ch["aero_drag_N"] == pytest.approx(q * (aero.cda_m2 + 1.0 * dz))
    # Pitched nose down about the front-axle origin: the point (behind it) rises by -x sin(pitch).
    x = car_state(vx=v, pitch=pitch)
    ch_state = read_chassis(x, ChassisIndex.from_layout(car_layout()))
    xp, _, zp = aero.reference_point
    dh = ch_state.point_in_world(tuple(aero.reference_point))[2] - zp
    assert dh == pytest.approx(-xp * math.sin(pitch) + zp * (math.cos(pitch) - 1.0))
    loads = aero_loads(ch_state, sens)
    assert loads.airspeed_mps == pytest.approx(v)  # car_state moves along the pitched x_C
    assert loads.downforce_N == pytest.approx(q * (aero.cla_m2 - 5.0 * dh + 8.0 * pitch))
    assert loads.drag_N == pytest.approx(q * (aero.cda_m2 + 1.0 * dh + 0.5 * pitch))
    # Downforce along -z_C and drag along -x_C, rotated into W.
    f_W = np.array(loads.force_W)
    expected = -loads.drag_N * np.array(ch_state.ex) - loads.downforce_N * np.array(ch_state.ez)
    assert f_W == pytest.approx(expected)
    # Zero sensitivities (the default file) ignore ride height.
    _, ch0 = eval_system(aero, car_state(vx=v, pos=(0.0, 0.0, 0.05)))
    assert ch0["aero_drag_N"] == pytest.approx(q * aero.cda_m2)


def test_coast_down_follows_the_analytic_deceleration(aero):
    """Point mass on a prismatic x joint, AeroSystem drag + constant rolling resistance Crr m g.

    m dv/dt = -(0.5 rho CdA v^2 + Crr m g) = -m (a v^2 + b) has
    v(t) = sqrt(b/a) tan(atan(v0 sqrt(a/b)) - sqrt(a b) t).
    """
    dt, m, crr, g, v0, t_end = 1e-3, 280.0, 0.015, 9.81, 25.0, 20.0
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(time_step=dt, discrete_contact_approximation="sap"), builder)
    plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, 0.0])  # the joint carries the weight anyway
    body = plant.AddRigidBody("car", SpatialInertia.SolidBoxWithMass(m, 2.8, 1.4, 1.0))
    plant.AddJoint(PrismaticJoint("x", plant.world_frame(), body.body_frame(), [1.0, 0.0, 0.0]))
    plant.Finalize()
    adapter = builder.AddSystem(RigStateAdapter(2, 0, 1, {}))
    aero_sys = builder.AddSystem(AeroSystem(car_layout(chassis_body=int(body.index())), aero, X_FRONT, X_REAR))
    builder.Connect(plant.get_state_output_port(), adapter.get_input_port())
    builder.Connect(adapter.get_output_port(), aero_sys.GetInputPort("plant_state"))
    builder.Connect(aero_sys.GetOutputPort("spatial_forces"), plant.get_applied_spatial_force_input_port())
    rr = builder.AddSystem(ConstantVectorSource([-crr * m * g]))
    builder.Connect(rr.get_output_port(), plant.get_applied_generalized_force_input_port())
    log = builder.AddSystem(VectorLogSink(2, 0.1))
    builder.Connect(plant.get_state_output_port(), log.get_input_port())
    sim = Simulator(builder.Build())
    plant.SetVelocities(plant.GetMyContextFromRoot(sim.get_mutable_context()), [v0])
    sim.AdvanceTo(t_end)
    data = log.FindLog(sim.get_context())
    t, v = data.sample_times(), data.data()[1]

    a = 0.5 * aero.air_density_kgpm3 * aero.cda_m2 / m
    b = crr * g
    v_exact = math.sqrt(b / a) * np.tan(math.atan(v0 * math.sqrt(a / b)) - math.sqrt(a * b) * t)
    assert v[-1] < 0.8 * v0  # it really slowed down
    # Explicit forces at 1 ms: a first-order error of order dt x |dv/dt| (about
    # 1.4 mm/s after 20 s here), inside a 0.01 %-of-v0 band.
    assert np.max(np.abs(v - v_exact)) < 1e-4 * v0
    # Drag dominates early on: the initial deceleration is (a v0^2 + b).
    assert (v[0] - v[1]) / (t[1] - t[0]) == pytest.approx(a * v0**2 + b, rel=2e-2)
