"""The TireSystem on a one-wheel rig in a discrete SAP plant (1 ms): steady state, standstill, load at rest.

Both ways a discrete MultibodyPlant can work (sampled output ports, Drake's
default, and live ones) are exercised: the tire system follows either.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import SpatialInertia
from pydrake.systems.framework import DiagramBuilder

from fst_drake.tires.magic_formula import TireModel
from fst_drake.tires.rig import build_single_wheel_rig, static_height
from fst_drake.tires.tire_system import CHANNELS, TireSystem
from fst_drake.tires.vertical import VerticalModel

from .conftest import FST_TIRE

G = 9.81


@pytest.fixture(scope="module")
def fst_tire() -> TireModel:
    return TireModel(FST_TIRE)


def channel(rig, data, corner, name):
    return data[:, rig.tires.channel_names().index(f"{corner}_{name}")]


def build(tire, sampled=True, **kw):
    return build_single_wheel_rig(tire, sampled_outputs=sampled, **kw)


@pytest.mark.parametrize("sampled", [True, False])
@pytest.mark.parametrize(
    "corner,kappa,alpha,gamma",
    [
        ("fl", 0.06, 0.0, 0.0),
        ("fl", 0.0, 0.06, 0.0),
        ("fl", -0.04, 0.05, 0.03),
        ("fr", 0.03, -0.07, -0.02),  # right side: the left-fitted file is mirrored
    ],
)
def test_held_slip_settles_to_the_steady_state_force(fst_tire, sampled, corner, kappa, alpha, gamma):
    carrier, wheel = 60.0, 10.0
    weight = (carrier + wheel) * G
    rig = build(
        fst_tire,
        sampled,
        corner=corner,
        carrier_mass=carrier,
        wheel_mass=wheel,
        spin_inertia=1e4,
        sled_mass=1e6,
        slip_angle_rad=alpha,
        inclination_rad=gamma,
    )
    speed = 12.0
    vertical = VerticalModel(fst_tire.c, fst_tire.tir)
    re = vertical.effective_radius(weight)
    vx = speed * math.cos(alpha)
    t, data, sim = rig.simulate(
        0.6, speed=speed, spin_rate=vx * (1.0 + kappa) / re, height=static_height(fst_tire, weight) / math.cos(gamma)
    )
    # Kinematics of the final state, worked out from the rig's joints (not from the tire system).
    pc = rig.plant.GetMyContextFromRoot(sim.get_context())
    v_sled = rig.sled.get_translation_rate(pc)
    omega = rig.spin.get_angular_rate(pc)
    fz = channel(rig, data, corner, "Fz_N")[-1]
    vx = v_sled * math.cos(alpha)
    kappa_kin = (omega * vertical.effective_radius(fz, omega) - vx) / vx
    assert fz == pytest.approx(weight, rel=2e-3)
    expected = TireModel(FST_TIRE, "left" if corner == "fl" else "right").evaluate(fz, kappa_kin, alpha, gamma, vx)
    for name, ref in (
        ("Fx_N", expected.Fx),
        ("Fy_N", expected.Fy),
        ("Mz_Nm", expected.Mz),
        ("Mx_Nm", expected.Mx),
        ("My_Nm", expected.My),
    ):
        got = channel(rig, data, corner, name)[-1]
        assert got == pytest.approx(float(ref), rel=2e-3, abs=0.05), name
    assert channel(rig, data, corner, "slip_ratio")[-1] == pytest.approx(kappa_kin, rel=1e-3, abs=1e-5)
    assert channel(rig, data, corner, "slip_angle_rad")[-1] == pytest.approx(alpha, abs=1e-5)
    assert channel(rig, data, corner, "inclination_rad")[-1] == pytest.approx(gamma, abs=1e-9)
    assert channel(rig, data, corner, "contact_speed_mps")[-1] == pytest.approx(vx, rel=1e-6)
    # The force reached its steady value within a few relaxation lengths, and stayed there.
    fx = channel(rig, data, corner, "Fx_N")
    late = t > 0.3
    assert np.ptp(fx[late]) < 0.01 * max(abs(float(expected.Fx)), 50.0)


@pytest.mark.parametrize("sampled", [True, False])
def test_braked_to_standstill_stays_still(fst_tire, sampled):
    """A light wheel (5 kg, 0.21 kg m^2) braked from 5 m/s: stops and stays stopped, no chatter."""
    rig = build(
        fst_tire, sampled, carrier_mass=60.0, wheel_mass=5.0, spin_inertia=0.21, sled_mass=70.0, brake_damping=300.0
    )
    weight = 65.0 * G
    t, data, sim = rig.simulate(2.5, speed=5.0, spin_rate=5.0 / 0.258, height=static_height(fst_tire, weight))
    fx = channel(rig, data, "fl", "Fx_N")
    v = channel(rig, data, "fl", "contact_speed_mps")
    kappa = channel(rig, data, "fl", "slip_ratio")
    # It did brake hard on the way (near the friction limit).
    assert fx.min() < -0.9 * fst_tire.peak_friction(weight).mu_x * weight * 0.8
    rest = t > 1.5
    assert np.abs(v[rest]).max() < 2e-3
    pc = rig.plant.GetMyContextFromRoot(sim.get_context())
    assert abs(rig.sled.get_translation_rate(pc)) < 1e-3 and abs(rig.spin.get_angular_rate(pc)) < 1e-2
    # No chatter: the force at rest is small and does not jump from step to step.
    assert np.abs(fx[rest]).max() < 1.0
    assert np.abs(np.diff(fx[rest])).max() < 0.1
    assert np.all(np.isfinite(kappa))


@pytest.mark.parametrize("sampled", [True, False])
def test_locked_wheel_slides_to_rest_then_holds(fst_tire, sampled):
    """A wheel held by a very strong brake: slides at the locked-wheel force, stops, rocks back a little, holds."""
    rig = build(
        fst_tire, sampled, carrier_mass=60.0, wheel_mass=5.0, spin_inertia=0.21, sled_mass=70.0, brake_damping=1e5
    )
    weight = 65.0 * G
    t, data, sim = rig.simulate(2.0, speed=3.0, spin_rate=0.0, height=static_height(fst_tire, weight))
    fx = channel(rig, data, "fl", "Fx_N")
    v = channel(rig, data, "fl", "contact_speed_mps")
    locked = float(fst_tire.evaluate(weight, -1.0, 0.0, 0.0).Fx)
    sliding = (t > 0.05) & (v > 1.5)
    assert np.median(fx[sliding]) == pytest.approx(locked, rel=0.03)
    rest = t > 1.5
    assert np.abs(v[rest]).max() < 1e-3
    assert np.ptp(fx[rest]) < 2.0
    assert np.abs(np.diff(fx[t > 0.7])).max() < 20.0  # the rock back after the stop is smooth


def test_sideways_slide_to_rest(fst_tire):
    """Pushed sideways at 2 m/s with no forward speed: the full sliding force, then rest without ringing."""
    rig = build(
        fst_tire,
        True,
        carrier_mass=60.0,
        wheel_mass=5.0,
        spin_inertia=0.21,
        sled_mass=70.0,
        slip_angle_rad=math.pi / 2,
        brake_damping=50.0,
    )
    weight = 65.0 * G
    t, data, sim = rig.simulate(2.0, speed=2.0, height=static_height(fst_tire, weight))
    fy = channel(rig, data, "fl", "Fy_N")
    assert fy[t < 0.15].min() < -0.75 * fst_tire.peak_friction(weight).mu_y * weight  # sliding, near the limit
    rest = t > 1.5
    assert np.abs(fy[rest]).max() < 0.5 and np.abs(np.diff(fy[rest])).max() < 0.05
    pc = rig.plant.GetMyContextFromRoot(sim.get_context())
    assert abs(rig.sled.get_translation_rate(pc)) < 1e-4


@pytest.mark.parametrize("sampled", [True, False])
def test_standing_start_is_smooth(fst_tire, sampled):
    rig = build(
        fst_tire, sampled, carrier_mass=60.0, wheel_mass=5.0, spin_inertia=0.21, sled_mass=70.0, drive_torque=120.0
    )
    weight = 65.0 * G
    t, data, _ = rig.simulate(1.5, speed=0.0, spin_rate=0.0, height=static_height(fst_tire, weight))
    fx = channel(rig, data, "fl", "Fx_N")
    kappa = channel(rig, data, "fl", "slip_ratio")
    v = channel(rig, data, "fl", "contact_speed_mps")
    assert v[-1] > 5.0  # it got going: about 120 / 0.2577 / 130 kg * 1.5 s
    after = t > 0.05
    # Traction builds to torque / radius without oscillating, through standstill and VXLOW.
    assert fx[after].min() > 0.8 * 120.0 / 0.26
    steps = np.diff(fx[after])
    assert np.abs(steps).max() < 5.0
    assert np.all(kappa[after] > 0.0) and kappa[after].max() < 0.1


@pytest.mark.parametrize("sampled", [True, False])
def test_load_at_rest_equals_the_weight(fst_tire, sampled):
    rig = build(fst_tire, sampled, carrier_mass=60.0, wheel_mass=5.0, spin_inertia=0.21, sled_mass=70.0)
    weight = 65.0 * G
    h = static_height(fst_tire, weight)
    t, data, _ = rig.simulate(1.0, height=h + 0.002)  # dropped from 2 mm above the static height
    fz = channel(rig, data, "fl", "Fz_N")
    assert fz[-1] == pytest.approx(weight, rel=1e-3)
    assert channel(rig, data, "fl", "loaded_radius_m")[-1] == pytest.approx(h, abs=1e-5)
    assert np.abs(channel(rig, data, "fl", "Fx_N")[-200:]).max() < 1e-3
    assert np.abs(channel(rig, data, "fl", "Fy_N")[-200:]).max() < 1e-3


def test_wheel_off_the_ground_gets_no_force(fst_tire):
    rig = build(fst_tire, True, carrier_mass=60.0, wheel_mass=5.0, spin_inertia=0.21, sled_mass=70.0)
    t, data, sim = rig.simulate(0.05, speed=10.0, spin_rate=40.0, height=0.26 + 0.05)
    assert np.all(channel(rig, data, "fl", "Fz_N") == 0.0)
    assert np.all(channel(rig, data, "fl", "Fx_N") == 0.0)
    forces = rig.tires.GetOutputPort("spatial_forces").Eval(rig.tires.GetMyContextFromRoot(sim.get_context()))
    assert forces == []
    # And it lands: after falling 5 cm the tire carries the rig again.
    t, data, _ = rig.simulate(0.6, speed=10.0, spin_rate=10.0 / 0.258, height=0.26 + 0.05)
    assert channel(rig, data, "fl", "Fz_N")[-1] > 0.0


def test_channel_names_and_construction_checks(fst_tire):
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(time_step=1e-3, discrete_contact_approximation="sap"), builder)
    bodies = {
        c: plant.AddRigidBody(f"wheel_{c}", SpatialInertia.SolidCylinderWithMass(5.0, 0.26, 0.18, [0, 1, 0]))
        for c in ("fl", "fr", "rl", "rr")
    }
    plant.Finalize()
    tires = TireSystem(plant, bodies, {c: fst_tire for c in bodies}, time_step=1e-3)
    names = tires.channel_names()
    assert len(names) == 4 * len(CHANNELS)
    assert names[:3] == ["fl_Fx_N", "fl_Fy_N", "fl_Fz_N"]
    assert "rr_effective_radius_m" in names and "fr_slip_angle_rad" in names
    assert tires.tire("fr").mirrored and not tires.tire("fl").mirrored  # the file is fitted left
    assert tires.tire("rl").mount_side == "left" and tires.tire("rr").mount_side == "right"
    assert tires.GetInputPort("body_poses") and tires.GetInputPort("body_spatial_velocities")
    with pytest.raises(ValueError, match="time step"):
        TireSystem(plant, bodies, {c: fst_tire for c in bodies}, time_step=2e-3)
    with pytest.raises(ValueError, match="different corners"):
        TireSystem(plant, bodies, {"fl": fst_tire}, time_step=1e-3)
    # A wet road scales the friction of every corner.
    wet = TireSystem(plant, bodies, {c: fst_tire for c in bodies}, friction_scale=0.6, time_step=1e-3)
    assert wet.tire("fl").peak_friction().mu_y == pytest.approx(0.6 * fst_tire.peak_friction().mu_y, rel=1e-6)


@pytest.mark.parametrize("sampled", [True, False])
def test_forces_at_a_state_set_by_hand(fst_tire, sampled):
    """Outside a simulation: set the state, refresh, read the forces (both plant modes agree)."""
    rig = build(fst_tire, sampled, carrier_mass=60.0, wheel_mass=5.0, spin_inertia=0.21, sled_mass=70.0)
    context = rig.diagram.CreateDefaultContext()
    pc = rig.plant.GetMyMutableContextFromRoot(context)
    weight = 65.0 * G
    rig.lift.set_translation(pc, static_height(fst_tire, weight))
    tc = rig.tires.GetMyMutableContextFromRoot(context)
    rig.tires.refresh(tc)
    ch = rig.tires.GetOutputPort("channels").Eval(tc)
    assert ch[rig.tires.channel_names().index("fl_Fz_N")] == pytest.approx(weight, rel=1e-6)
    forces = rig.tires.GetOutputPort("spatial_forces").Eval(tc)
    assert len(forces) == 1
    f = forces[0].F_Bq_W.translational()
    assert f[2] == pytest.approx(weight, rel=1e-6) and abs(f[0]) < 1e-9
    # The contact point, in the wheel frame, is straight below the centre at the loaded radius.
    assert forces[0].p_BoBq_B == pytest.approx([0.0, 0.0, -static_height(fst_tire, weight)], abs=1e-12)
