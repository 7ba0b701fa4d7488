"""Torque vectoring on a linear single-track model: the yaw rate reaches the bicycle-model target.

The car (numpy, no plant) understeers more than the controller's target
gradient; with torque vectoring the PI adds yaw moment until the steady yaw
rate matches the reference, without it the car settles on its own (lower)
yaw rate. Yaw moment from the controller's wheel torques:
Mz = (T_rr - T_rl) / r * track / 2.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
import pytest

from fst_drake.forces.powertrain import DriveGeometry, PowertrainSystem, reference_yaw_rate
from fst_drake.vehicle.powertrain_def import PowertrainDef
from fst_drake.vehicle.yaml_io import load_typed
from tests.forces.forces_rigs import MODELS, car_layout, car_state

M, IZ, A, B = 295.0, 110.0, 0.67, 0.905  # mass, yaw inertia (AMZ fssim), CG to axles
CF, CR = 30000.0, 35000.0  # axle cornering stiffness, N/rad: understeer gradient ~2.1e-3 rad/(m/s^2)
R, TRACK, STEER_RATIO, VX = 0.255, 1.2, 5.6, 15.0


def run(split: str, t_end: float = 3.0, road_steer: float = 0.02):
    pt = load_typed(MODELS / "powertrain.yaml", PowertrainDef)
    pt = dc.replace(pt, torque_split=split)
    geo = DriveGeometry(R, A + B, TRACK, STEER_RATIO)
    sys = PowertrainSystem(car_layout(), pt, geo, control_period_s=1e-3)
    vy, r = 0.0, 0.0
    tv, tc = 0.0, (0.0, 0.0)
    mz = 0.0
    rs = []
    w = VX / R
    for _ in range(int(t_end / 1e-3)):
        out, tv, tc = sys.compute(
            car_state(vx=VX, spin={"rl": w, "rr": w}, yaw_rate=r), 0.5, 0.0, road_steer * STEER_RATIO, tv, tc, 1e-3
        )
        fyf = -CF * ((vy + A * r) / VX - road_steer)
        fyr = -CR * (vy - B * r) / VX
        vy += 1e-3 * ((fyf + fyr) / M - VX * r)
        r += 1e-3 * (A * fyf - B * fyr + mz) / IZ
        mz = (out[1] - out[0]) / R * TRACK / 2.0  # applied next step (controller delay)
        rs.append(r)
    return np.array(rs), pt


def test_torque_vectoring_brings_the_yaw_rate_to_the_target():
    r_tv, pt = run("torque_vectoring")
    r_eq, _ = run("equal")
    tv = pt.torque_vectoring
    r_ref = reference_yaw_rate(VX, 0.02, A + B, tv.target_understeer_gradient_rad_per_mps2, tv.max_lateral_accel_mps2)
    k_car = M / (A + B) * (B / CF - A / CR)
    r_passive = VX * 0.02 / (A + B + k_car * VX**2)
    assert r_eq[-1] == pytest.approx(r_passive, rel=1e-3)  # equal split: the car's own response
    assert r_ref > 1.05 * r_passive  # the target really asks for more yaw
    assert r_tv[-1] == pytest.approx(r_ref, rel=0.01)  # the PI closes the gap
    assert np.max(r_tv) < 1.15 * r_ref  # without a large overshoot
