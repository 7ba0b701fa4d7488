"""Small Drake rigs and a car-like state vector for testing the force systems.

The force systems read the full car state through a CarLayout (floating
chassis + four wheel spin joints). A rig (a body on a prismatic x joint,
wheels on revolute joints) has a different state, so ``RigStateAdapter``
re-packs the rig state into the car-like vector of :func:`car_layout`.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from fst_drake.forces.powertrain import DriveGeometry
from fst_drake.plant.layout import CORNERS, CarLayout
from fst_drake.vehicle.powertrain_def import PowertrainDef, validate
from fst_drake.vehicle.yaml_io import load_typed

MODELS = Path(__file__).resolve().parents[2] / "models" / "fst05e"


def car_layout(chassis_body: int = -1) -> CarLayout:
    """Layout of the car-like vector: q = [quat(4), p(3), spin(4)], v = [w(3), v(3), spin(4)]."""
    nq, nv = 11, 10
    return CarLayout(
        nq=nq,
        nv=nv,
        chassis_q=list(range(7)),
        chassis_v=list(range(nq, nq + 6)),
        wheel_spin_q={c: 7 + i for i, c in enumerate(CORNERS)},
        wheel_spin_v={c: nq + 6 + i for i, c in enumerate(CORNERS)},
        wheel_spin_vdof={c: 6 + i for i, c in enumerate(CORNERS)},
        chassis_body=chassis_body,
    )


def car_state(
    vx: float = 0.0,
    spin: dict[str, float] | None = None,
    yaw_rate: float = 0.0,
    yaw: float = 0.0,
    pos=(0.0, 0.0, 0.0),
    pitch: float = 0.0,
) -> np.ndarray:
    """A car-like state vector: chassis yawed by ``yaw`` then pitched (nose down +), moving at vx along x_C."""
    lay = car_layout()
    x = np.zeros(lay.nq + lay.nv)
    # q = q_yaw * q_pitch (rotation about z, then about the body y axis).
    cy, sy = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    x[0:4] = [cy * cp, -sy * sp, cy * sp, sy * cp]
    x[4:7] = pos
    ex = np.array([math.cos(yaw) * math.cos(pitch), math.sin(yaw) * math.cos(pitch), -math.sin(pitch)])
    x[lay.chassis_v[3] : lay.chassis_v[3] + 3] = vx * ex
    x[lay.chassis_v[2]] = yaw_rate
    for c, w in (spin or {}).items():
        x[lay.wheel_spin_v[c]] = w
    return x


class RigStateAdapter(LeafSystem):
    """Maps a rig's state [q, v] to the car-like vector of :func:`car_layout`.

    ``x_q``/``x_v``: rig indices of the prismatic x position and velocity;
    ``wheels``: corner -> (rig q index, rig v index).
    """

    def __init__(self, rig_size: int, x_q: int, x_v: int, wheels: dict[str, tuple[int, int]]):
        super().__init__()
        self._lay = car_layout()
        self._x_q, self._x_v, self._wheels = x_q, x_v, wheels
        self.DeclareVectorInputPort("rig_state", rig_size)
        self.DeclareVectorOutputPort("car_state", self._lay.nq + self._lay.nv, self._calc)

    def _calc(self, context: Context, output: BasicVector) -> None:
        r = self.get_input_port(0).Eval(context)
        lay = self._lay
        x = np.zeros(lay.nq + lay.nv)
        x[0] = 1.0
        x[4] = r[self._x_q]
        x[lay.chassis_v[3]] = r[self._x_v]
        for c, (iq, iv) in self._wheels.items():
            x[lay.wheel_spin_q[c]] = r[iq]
            x[lay.wheel_spin_v[c]] = r[iv]
        output.SetFromVector(x)


# The powertrain tests' car: a representative rear axle, rpm to rad/s, and the built-in car's
# powertrain file (validated as the vehicle loader does).
RPM = 2.0 * math.pi / 60.0
GEO = DriveGeometry(wheel_radius_m=0.23, wheelbase_m=1.55, rear_track_m=1.2, steering_ratio=5.0)


def powertrain_def() -> PowertrainDef:
    d = load_typed(MODELS / "powertrain.yaml", PowertrainDef)
    validate(d, "powertrain.yaml")
    return d
