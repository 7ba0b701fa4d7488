"""Initial states for events: the settled car, placed on the track and brought to speed.

Every dynamic event starts from the car as it sits on its tires (the static
settle), so the first second of a run is not the car dropping onto the road.
The settle is computed once per (vehicle, link setting, time step) and kept, in
memory and on disk (:mod:`fst_drake.assembly.settle_cache`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RotationMatrix

from fst_drake.assembly.settle import settle
from fst_drake.errors import SimulationDiverged
from fst_drake.plant.layout import CORNERS

# The settle: at most SETTLE_DURATION_S, done when every velocity is under
# SETTLE_SPEED_TOL (m/s or rad/s) after SETTLE_MIN_TIME_S.
SETTLE_DURATION_S = 4.0
SETTLE_SPEED_TOL = 2e-3
SETTLE_MIN_TIME_S = 1.0

_CACHE: dict[str, np.ndarray] = {}


@dataclass
class SettleInfo:
    """Where the last settled state came from: ``memory`` (this process), ``disk``
    (the settle cache), or ``computed`` (simulated now); its cost in seconds."""

    source: str
    seconds: float
    path: Path | None = None


_last_settle: SettleInfo | None = None


def take_settle_info() -> SettleInfo | None:
    """The last settle's :class:`SettleInfo` since the previous call (then forgotten)."""
    global _last_settle
    info, _last_settle = _last_settle, None
    return info


def settled_state(
    vehicle, compliant: bool, time_step: float, friction_scale: float = 1.0, state_size: int | None = None
) -> np.ndarray:
    """The plant state [q, v] of the car settled at rest on flat ground.

    Kept in memory and on disk (:mod:`fst_drake.assembly.settle_cache`), keyed by the
    car's content, the settings and the code: a sweep that changes a spring settles again.
    ``state_size`` (nq + nv, when the caller has the plant) is checked on a stored state.
    """
    global _last_settle
    from fst_drake.assembly import settle_cache

    t0 = time.perf_counter()
    settings = {
        "compliant": bool(compliant),
        "time_step": float(time_step),
        "friction_scale": float(friction_scale),
        "duration": SETTLE_DURATION_S,
        "speed_tol": SETTLE_SPEED_TOL,
        "min_time": SETTLE_MIN_TIME_S,
    }
    key = settle_cache.settle_key(vehicle, settings)
    if key in _CACHE:
        _last_settle = SettleInfo("memory", time.perf_counter() - t0)
        return _CACHE[key].copy()
    x = settle_cache.load(key, state_size)
    if x is not None:
        _CACHE[key] = x
        _last_settle = SettleInfo("disk", time.perf_counter() - t0, settle_cache.entry_path(key))
        return x.copy()
    try:
        _CACHE[key] = settle(
            vehicle,
            compliant,
            time_step,
            friction_scale,
            tol=SETTLE_SPEED_TOL,
            min_time=SETTLE_MIN_TIME_S,
            max_time=SETTLE_DURATION_S,
        )
    except SimulationDiverged as exc:
        raise SimulationDiverged(exc.time_s, f"the car could not be settled before the event: {exc.reason}") from None
    path = settle_cache.store(key, _CACHE[key])
    _last_settle = SettleInfo("computed", time.perf_counter() - t0, path)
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
    x = settled_state(
        car.vehicle,
        scenario.compliant_links,
        scenario.time_step,
        scenario.road.friction_scale,
        state_size=car.layout.nq + car.layout.nv,
    )
    x = place(x, car, position_xy=position_xy, yaw=yaw, speed=speed)
    car.plant.SetPositionsAndVelocities(car.plant.GetMyContextFromRoot(context), x)
