"""A kinematic bicycle as a Drake system emitting a car-like plant state, for driver tests."""

from __future__ import annotations

import math

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

WHEELBASE = 1.55
STEERING_RATIO = 5.0


def car_state(x_front: float, y_front: float, yaw: float, v: float, yaw_rate: float = 0.0) -> np.ndarray:
    """Car-like state with the chassis origin (front axle) at (x, y), level, moving at v along x_C."""
    x = np.zeros(21)
    x[0], x[3] = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    x[4], x[5] = x_front, y_front
    x[13] = yaw_rate
    x[14], x[15] = v * math.cos(yaw), v * math.sin(yaw)
    return x


class KinematicBicycle(LeafSystem):
    """Rear-axle kinematic bicycle, stepped exactly along arcs every ``dt``.

    State [x_rear, y_rear, yaw, v]. Inputs: ``steering_wheel_rad``, ``throttle``,
    ``brake_pedal_N``. Curvature = tan(delta) / (L + K v^2): K > 0 makes it an
    understeering "car" the driver does not know about. Longitudinal:
    dv/dt = a_drive * throttle - a_brake * brake / 1000 - c_drag v^2.
    """

    def __init__(
        self,
        x0: tuple[float, float, float, float],
        dt: float = 1e-3,
        understeer: float = 0.0,
        a_drive: float = 8.0,
        a_brake_per_kN: float = 15.0,
        drag: float = 0.002,
    ):
        super().__init__()
        self._dt, self._k = dt, understeer
        self._a_drive, self._a_brake, self._drag = a_drive, a_brake_per_kN, drag
        self.DeclareDiscreteState(np.array(x0, dtype=float))
        self._sw = self.DeclareVectorInputPort("steering_wheel_rad", 1)
        self._thr = self.DeclareVectorInputPort("throttle", 1)
        self._brk = self.DeclareVectorInputPort("brake_pedal_N", 1)
        self.DeclareVectorOutputPort("car_state", 21, self._output)
        self.DeclarePeriodicDiscreteUpdateEvent(dt, 0.0, self._update)

    def _curvature(self, context: Context, v: float) -> float:
        delta = float(self._sw.Eval(context)[0]) / STEERING_RATIO
        return math.tan(delta) / (WHEELBASE + self._k * v * v)

    def _update(self, context: Context, out: DiscreteValues) -> None:
        x, y, psi, v = context.get_discrete_state_vector().value()
        kappa = self._curvature(context, v)
        acc = (
            self._a_drive * float(self._thr.Eval(context)[0])
            - self._a_brake * float(self._brk.Eval(context)[0]) / 1000.0
            - self._drag * v * v
        )
        ds = v * self._dt
        dpsi = kappa * ds
        if abs(dpsi) > 1e-12:
            x += (math.sin(psi + dpsi) - math.sin(psi)) / kappa
            y -= (math.cos(psi + dpsi) - math.cos(psi)) / kappa
        else:
            x += ds * math.cos(psi)
            y += ds * math.sin(psi)
        out.get_mutable_vector().SetFromVector([x, y, psi + dpsi, max(0.0, v + acc * self._dt)])

    def _output(self, context: Context, output: BasicVector) -> None:
        x, y, psi, v = context.get_discrete_state_vector().value()
        output.SetFromVector(
            car_state(
                x + WHEELBASE * math.cos(psi), y + WHEELBASE * math.sin(psi), psi, v, v * self._curvature(context, v)
            )
        )
