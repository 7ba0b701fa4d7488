"""What the dynamic events share: the driver they build, the car's steering ratio, a straight lane."""

from __future__ import annotations

import copy

import numpy as np

from fst_drake.driver.config import DriverDef, InputChannelDef, PathFollowDef, SpeedControlDef, SpeedTargetDef
from fst_drake.driver.system import DriverSystem
from fst_drake.events.base import CONE_BLUE, CONE_YELLOW, Band, Cone, GroundLayout
from fst_drake.plant.geometry import steering_ratio_estimate, wheelbase  # noqa: F401 (re-exported)


def driver_def(scenario, **channels) -> DriverDef:
    """The scenario's driver settings with the event's channels filled in.

    A channel the scenario sets explicitly (not 'constant 0', the default) is
    kept, so a file can script, say, the throttle on a path-following event.
    """
    base = copy.deepcopy(scenario.driver) if scenario.driver is not None else DriverDef()
    default = InputChannelDef()
    for name, ch in channels.items():
        current = getattr(base, name)
        if current.mode == default.mode and current.value == default.value and not current.table:
            setattr(base, name, ch)
    return base


def closed_loop(base: DriverDef, target: SpeedTargetDef | None = None, path: bool = False) -> DriverDef:
    if target is not None:
        if base.speed_control is None:
            base.speed_control = SpeedControlDef()
        base.speed_control.target = target
    if path and base.path_follow is None:
        base.path_follow = PathFollowDef()
    return base


def make_driver_system(vehicle, layout, d: DriverDef, path=None, cls=DriverSystem, **kwargs):
    return cls(
        layout,
        d,
        wheelbase(vehicle),
        steering_ratio_estimate(vehicle),
        rear_axle_x_m=float(vehicle.rear.hardpoints.wheel_center[0]),
        path=path,
        **kwargs,
    )


def channel(mode: str, value: float = 0.0, table=None) -> InputChannelDef:
    return InputChannelDef(mode=mode, value=value, table=[list(map(float, r)) for r in (table or [])])


def ch_at(run, name: str) -> np.ndarray:
    return np.asarray(run.channels[name], float)


# Cone spacing along a straight lane's edges, m (a typical FS layout).
LANE_CONE_SPACING_M = 5.0


def straight_lane(lay: GroundLayout, x0: float, x1: float, width: float, spacing: float = LANE_CONE_SPACING_M) -> None:
    """A straight lane along x from ``x0`` to ``x1``, centred on y = 0: its painted edges and
    cones just outside them (blue on the left, yellow on the right, as the FS rules colour them)."""
    w2 = width / 2.0
    for y, edge in ((w2, "left"), (-w2, "right")):
        lay.bands.append(Band(f"lane_{edge}", np.array([[x0, y], [x1, y]])))
        n = int(np.floor((x1 - x0) / spacing)) + 1
        colour = CONE_BLUE if y > 0 else CONE_YELLOW
        lay.cones += [
            Cone(f"lane_{edge}_{i:03d}", x0 + i * spacing, y + np.copysign(0.25, y), colour) for i in range(n)
        ]
