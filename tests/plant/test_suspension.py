"""The built suspension against hand reasoning: mirror symmetry, steering, anti-roll bars."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from fst_drake.plant.builder import build_car
from fst_drake.plant.geometry import LINK_NAMES, mirror
from fst_drake.vehicle.vehicle import load_vehicle
from tests.plant.rig import SuspensionRig


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


def test_right_corners_mirror_the_left(vehicle):
    b = DiagramBuilder()
    car = build_car(b, vehicle, visuals=False)
    plant = car.plant
    ctx = plant.CreateDefaultContext()
    for left, right in (("fl", "fr"), ("rl", "rr")):
        L, R = car.corners[left], car.corners[right]
        for body in ("upright", "wheel", "rocker"):
            pL = plant.EvalBodyPoseInWorld(ctx, getattr(L, body)).translation()
            pR = plant.EvalBodyPoseInWorld(ctx, getattr(R, body)).translation()
            np.testing.assert_allclose(pR, mirror(pL), atol=1e-12)
        for name in LINK_NAMES:
            lL, lR = L.links[name], R.links[name]
            a = plant.EvalBodyPoseInWorld(ctx, lL.body_in).multiply(lL.p_in)
            b_ = plant.EvalBodyPoseInWorld(ctx, lR.body_in).multiply(lR.p_in)
            np.testing.assert_allclose(b_, mirror(a), atol=1e-12)
            assert lR.length == pytest.approx(lL.length, rel=1e-12)
            assert lR.k == pytest.approx(lL.k, rel=1e-12)
        # Spin axes: the right one is the mirror of the left one's outward axis, flipped to point left.
        aL = L.geometry.R_wheel[:, 1]
        aR = R.geometry.R_wheel[:, 1]
        np.testing.assert_allclose(aR, -mirror(aL), atol=1e-12)


def _corner_loads(vehicle):
    """Vertical pad forces that carry the static weight at each corner (wheel pads)."""
    g = 9.81
    m = vehicle.total_mass
    x_cg = (
        vehicle.chassis.sprung.mass * vehicle.chassis.sprung.cg[0]
        + vehicle.chassis.driver.mass * vehicle.chassis.driver.cg[0]
        + 2
        * (vehicle.rear.unsprung.upright_mass + vehicle.rear.unsprung.wheel_mass + vehicle.rear.rocker.mass)
        * vehicle.rear.hardpoints.wheel_center[0]
    ) / m
    L = -vehicle.rear.hardpoints.wheel_center[0]
    front = m * g * (1 + x_cg / L) / 2
    rear = m * g * (-x_cg / L) / 2
    return {"fl": front, "fr": front, "rl": rear, "rr": rear}


def test_steering_wheel_moves_the_rack_by_the_c_factor(vehicle):
    angle = 0.8  # rad at the steering wheel
    rig = SuspensionRig(vehicle, _corner_loads(vehicle), steering_wheel_rad=angle)
    x = rig.settle(1.5)
    rack = x[rig.car.layout.rack_q]
    expected = vehicle.steering.c_factor * angle / (2 * math.pi)
    assert abs(rack) == pytest.approx(expected, rel=0.01)
    # Turning the wheel to the left (positive, ISO 8855) steers the front wheels left.
    _plant, ctx = rig.car.plant, rig.plant_context
    for c in ("fl", "fr"):
        R = rig.car.corners[c].wheel_joint.frame_on_parent().CalcPoseInWorld(ctx).rotation().matrix()
        assert math.atan2(R[1, 0], R[0, 0]) > 0.05


def _roll_stiffness(vehicle, axle: str, dF: float = 150.0):
    """Wheel-pair roll stiffness of one axle (N m/rad): a couple dF on the wheel pads."""
    base = _corner_loads(vehicle)
    pads = dict(base)
    l, r = ("fl", "fr") if axle == "front" else ("rl", "rr")
    rig0 = SuspensionRig(vehicle, base)
    rig0.settle(2.0)
    z0 = {c: rig0.wheel_center(c)[2] for c in (l, r)}
    th0 = {c: rig0.settle(0.0)[rig0.car.layout.rocker_q[c]] for c in (l, r)}
    pads[l] += dF
    pads[r] -= dF
    rig = SuspensionRig(vehicle, pads)
    x = rig.settle(2.0)
    z = {c: rig.wheel_center(c)[2] for c in (l, r)}
    track = 2 * abs(rig.wheel_center(l)[1])
    dz = (z[l] - z0[l]) - (z[r] - z0[r])
    # Rocker turn per metre of wheel travel, measured on the rig.
    dth_dz = {c: (x[rig.car.layout.rocker_q[c]] - th0[c]) / (z[c] - z0[c]) for c in (l, r)}
    return dF * track**2 / dz, dth_dz, track


@pytest.mark.parametrize("axle", ["front", "rear"])
@pytest.mark.slow
def test_anti_roll_bar_adds_its_rate_times_motion_ratio_squared(vehicle, axle):
    no_bar = copy.deepcopy(vehicle)
    getattr(no_bar, axle).anti_roll_bar.enabled = False
    k0, dth_dz, track = _roll_stiffness(no_bar, axle)
    k1, _, _ = _roll_stiffness(vehicle, axle)
    # The bar's arm turns by |D - pivot| / |A - bar pivot| of the rocker's turn
    # (the drop link is square to both arms in this car: checked below).
    hp = getattr(vehicle, axle).hardpoints
    D, P, A, B = (
        np.array(getattr(hp, n)) for n in ("arb_droplink_rocker", "rocker_pivot", "arb_droplink_bar", "arb_bar_pivot")
    )
    link = A - D
    assert abs(np.dot(link, D - P)) < 1e-9 and abs(np.dot(link, A - B)) < 1e-9
    arm_ratio = np.linalg.norm(D - P) / np.linalg.norm(A - B)
    # Bar twist = arm_ratio * dtheta/dz * (z_L - z_R); energy 1/2 k (twist)^2
    # with z_L - z_R = track * roll: K_bar = k (arm_ratio * dtheta/dz * track)^2.
    i = (
        arm_ratio
        * 0.5
        * (abs(dth_dz["fl" if axle == "front" else "rl"]) + abs(dth_dz["fr" if axle == "front" else "rr"]))
    )
    from fst_drake.vehicle.vehicle import arb_rate

    predicted = arb_rate(getattr(vehicle, axle)) * (i * track) ** 2
    assert k1 - k0 == pytest.approx(predicted, rel=0.10)
    assert predicted > 0.1 * k0  # the bar matters: the test could fail
