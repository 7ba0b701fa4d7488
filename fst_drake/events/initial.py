"""Initial states for events: the settled car, placed on the track and brought to speed.

Every dynamic event starts from the car as it sits on its tires (the static
settle), so the first second of a run is not the car dropping onto the road.
The settle is computed once per (vehicle, link setting, time step) and kept.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RotationMatrix

from fst_drake.assembly.settle import settle
from fst_drake.errors import SimulationDiverged
from fst_drake.plant.layout import CORNERS

_CACHE: dict[tuple, np.ndarray] = {}


def settled_state(vehicle, compliant: bool, time_step: float, friction_scale: float = 1.0) -> np.ndarray:
    """The plant state [q, v] of the car settled at rest on flat ground."""
    # Keyed by the car's content, so a sweep that changes a spring settles again.
    key = (repr((vehicle.chassis, vehicle.front, vehicle.rear, vehicle.steering, vehicle.materials,
                 vehicle.aero, vehicle.brakes)), compliant, time_step, friction_scale)
    if key not in _CACHE:
        try:
            _CACHE[key] = settle(vehicle, compliant, time_step, friction_scale, tol=2e-3, min_time=1.0,
                                 max_time=4.0)
        except SimulationDiverged as exc:
            raise SimulationDiverged(exc.time_s, f"the car could not be settled before the event: {exc.reason}") \
                from None
    return _CACHE[key].copy()


def place(x: np.ndarray, car, position_xy=(0.0, 0.0), yaw: float = 0.0, speed: float = 0.0) -> np.ndarray:
    """Move a settled state to ``position_xy`` (of the vehicle origin) and ``yaw``,
    and give the whole car a forward ``speed`` with the wheels rolling."""
    x = np.array(x, float)
    lay = car.layout
    nq = lay.nq
    plant = car.plant
    ctx = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(ctx, x)
    R = RotationMatrix.MakeZRotation(yaw)
    p0 = x[lay.chassis_q[4:7]].copy()
    shift = np.array([position_xy[0], position_xy[1], 0.0])
    heading = R.multiply(np.array([1.0, 0.0, 0.0]))

    def move(qs: list[int], vs: list[int]) -> None:
        q = x[qs[:4]]
        Rb = RotationMatrix(Quaternion(q / np.linalg.norm(q)))
        x[qs[:4]] = (R @ Rb).ToQuaternion().wxyz()
        p = x[qs[4:7]]
        x[qs[4:7]] = R.multiply(p - np.array([p0[0], p0[1], 0.0])) + shift
        x[vs[0:3]] = 0.0
        x[vs[3:6]] = speed * heading

    move(lay.chassis_q, lay.chassis_v)
    for c in CORNERS:
        i = lay.upright_q[c]
        ci = car.corners[c]
        vi = nq + ci.upright.floating_velocities_start_in_v()
        move(list(range(i, i + 7)), list(range(vi, vi + 6)))
    # Everything else at rest relative to the chassis, wheels rolling freely.
    for c in CORNERS:
        x[lay.rocker_v[c]] = 0.0
        r = car.corners[c].geometry.wheel_center[2]
        x[lay.wheel_spin_v[c]] = speed / r
    x[lay.rack_v] = 0.0
    x[lay.pinion_v] = 0.0
    return x


def start_settled(scenario, cd, context, position_xy=(0.0, 0.0), yaw: float = 0.0, speed: float = 0.0) -> None:
    """Set the plant in ``context`` to the settled car at ``position_xy`` (the
    vehicle origin) and ``yaw``, rolling forward at ``speed``: every dynamic
    event's start."""
    car = cd.car
    x = settled_state(car.vehicle, scenario.compliant_links, scenario.time_step, scenario.road.friction_scale)
    x = place(x, car, position_xy=position_xy, yaw=yaw, speed=speed)
    car.plant.SetPositionsAndVelocities(car.plant.GetMyContextFromRoot(context), x)
