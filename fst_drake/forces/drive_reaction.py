"""Where the motors' reaction torque goes: into the chassis, through the driveshafts.

The motor actuators act on the driven wheels' spin joints, whose parent is
the upright, so on their own they push the reaction torque into the upright:
right for a hub motor, which needs nothing more. Inboard motors (the FST
05e's) sit in the chassis and drive the wheels through driveshafts, so the
upright carries no drive torque: this system adds the torque about the spin
axis back onto the upright and takes it off the chassis. Net: wheel +T,
upright 0, chassis -T about the wheel's spin axis (the driveshaft's angle to
the spin axis is neglected).
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import LeafSystem


def _rotate(q: np.ndarray, v: np.ndarray) -> tuple[float, float, float]:
    """v rotated by the unit quaternion q = [w, x, y, z] (plain floats: this runs every step)."""
    w, x, y, z = q
    vx, vy, vz = v
    # t = 2 q_vec x v; v' = v + w t + q_vec x t
    tx, ty, tz = 2 * (y * vz - z * vy), 2 * (z * vx - x * vz), 2 * (x * vy - y * vx)
    return (vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx))


def add_reaction(tau, x, rows, wheel_torques, chassis_w0: int) -> None:
    """Add to the generalized forces ``tau`` each driven wheel's torque ``T`` about its spin axis:
    ``+T`` times the axis (world) on its upright, ``-T`` on the chassis. ``rows``: per driven wheel
    ``(q0, axis_U, w0)``, the upright's quaternion start in the state ``x``, the spin axis in the
    upright's frame and the upright's angular-velocity start in ``tau``; ``chassis_w0`` the chassis's.
    (Free bodies: their generalized velocities start with the angular velocity in world axes.)"""
    c0 = chassis_w0
    for (q0, axis_U, w0), T in zip(rows, wheel_torques):
        mx, my, mz = _rotate(x[q0 : q0 + 4], axis_U)
        T = float(T)
        tau[w0] += T * mx
        tau[w0 + 1] += T * my
        tau[w0 + 2] += T * mz
        tau[c0] -= T * mx
        tau[c0 + 1] -= T * my
        tau[c0 + 2] -= T * mz


def reaction_moments(car, x: np.ndarray, wheel_torques) -> dict:
    """``{corner: M_W}``: the moment this system puts on each driven upright (world axes)
    at state ``x`` for the wheel torques (``car.driven_corners`` order); the chassis
    takes minus their sum. For the load analysis, which must see the same moments."""
    lay = car.layout
    out = {}
    for c, T in zip(car.driven_corners, wheel_torques):
        q0 = lay.upright_q[c]
        axis_U = car.corners[c].geometry.R_wheel[:, 1]
        out[c] = float(T) * np.array(_rotate(x[q0 : q0 + 4], axis_U))
    return out


def reaction_moments_many(car, states: np.ndarray, wheel_torques: np.ndarray) -> dict:
    """:func:`reaction_moments` at every row of ``states`` (n, nx) with ``wheel_torques``
    (n, driven wheels, ``car.driven_corners`` order): ``{corner: (n, 3)}``."""
    lay = car.layout
    out = {}
    for j, c in enumerate(car.driven_corners):
        q0 = lay.upright_q[c]
        q = states[:, q0 : q0 + 4]
        w, u = q[:, :1], q[:, 1:]
        v = np.broadcast_to(car.corners[c].geometry.R_wheel[:, 1], u.shape)
        t = 2.0 * np.cross(u, v)  # v rotated by q: v + w t + u x t (as _rotate)
        out[c] = np.asarray(wheel_torques[:, j], float)[:, None] * (v + w * t + np.cross(u, t))
    return out


class DriveshaftReaction(LeafSystem):
    """Moves the inboard motors' reaction torque from the uprights to the chassis.

    Inputs: ``plant_state`` (full state), ``wheel_torques`` (torque at each
    driven wheel, N m, in ``car.driven_corners`` order, as sent to the motor
    actuators). Output:
    ``generalized_force`` (size nv) for the plant's applied generalized force
    (through the Adder with the suspension and the brakes).

    The uprights and the chassis are free bodies whose generalized velocities
    start with their angular velocity in world axes, so a pure moment M on one
    of them is simply M in those three entries: no Jacobian, no spatial-force
    objects, which keeps this cheap enough to run every step.
    """

    def __init__(self, car):
        super().__init__()
        self._car = car
        lay = car.layout
        self._nv = lay.nv
        self._rows = []
        for c in car.driven_corners:
            ci = car.corners[c]
            q0 = lay.upright_q[c]
            w0 = ci.upright.floating_velocities_start_in_v()
            self._rows.append((q0, ci.geometry.R_wheel[:, 1].copy(), w0))
        self._chassis_w0 = car.chassis.floating_velocities_start_in_v()
        self._state = self.DeclareVectorInputPort("plant_state", lay.nq + lay.nv)
        self._torques = self.DeclareVectorInputPort("wheel_torques", len(car.driven_corners))
        self.DeclareVectorOutputPort("generalized_force", self._nv, self._calc)

    def _calc(self, context, output) -> None:
        x = self._state.Eval(context)
        torques = self._torques.Eval(context)
        tau = np.zeros(self._nv)
        add_reaction(tau, x, self._rows, torques, self._chassis_w0)
        output.SetFromVector(tau)
