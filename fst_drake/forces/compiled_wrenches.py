"""The aero force and the inboard motors' driveshaft reaction onto the generalized forces, compiled.

Two small per-step sums of the whole-car force system
(:class:`~fst_drake.forces.whole_car.WholeCarForces`): the aero force at its
point on the chassis onto the chassis's six floating DOFs, and each driven
wheel's torque about its spin axis onto its upright and off the chassis
(:func:`fst_drake.forces.drive_reaction.add_reaction`). In Python each cost
about ten microseconds a step, mostly in making Python floats of the state; as
numba kernels on the state array they cost about one. The same operations in
the same order as the Python versions, so the same numbers
(``tests/forces/test_compiled_wrenches.py``). None without numba
(``FST_DRAKE_NUMBA=0``): the caller keeps the Python versions.
"""

from __future__ import annotations

from fst_drake.tires.compiled import numba_available

__all__ = ["compiled_aero", "compiled_reaction"]


def _aero(x, aero, tau, q, w0, py, pz):
    """As ``WholeCarForces._add_aero``: the force ``aero[0:3]`` (W) at (aero[6], py, pz) on the chassis."""
    qw, qx, qy, qz = x[q], x[q + 1], x[q + 2], x[q + 3]
    ux, uy, uz = aero[6], py, pz
    # whole_car._rotate: R(q) u, q normalised
    s = 2.0 / (qw * qw + qx * qx + qy * qy + qz * qz)
    xx, yy, zz = qx * qx * s, qy * qy * s, qz * qz * s
    xy, xz, yz = qx * qy * s, qx * qz * s, qy * qz * s
    wx, wy, wz = qw * qx * s, qw * qy * s, qw * qz * s
    rx = (1.0 - yy - zz) * ux + (xy - wz) * uy + (xz + wy) * uz
    ry = (xy + wz) * ux + (1.0 - xx - zz) * uy + (yz - wx) * uz
    rz = (xz - wy) * ux + (yz + wx) * uy + (1.0 - xx - yy) * uz
    fx, fy, fz = aero[0], aero[1], aero[2]
    tau[w0] += ry * fz - rz * fy
    tau[w0 + 1] += rz * fx - rx * fz
    tau[w0 + 2] += rx * fy - ry * fx
    tau[w0 + 3] += fx
    tau[w0 + 4] += fy
    tau[w0 + 5] += fz


def _reaction(x, torques, tau, Q0, AX, W0, c0):  # noqa: N803 (the arrays' short names)
    """As :func:`fst_drake.forces.drive_reaction.add_reaction`: per driven wheel ``j`` the torque
    ``torques[j]`` about its spin axis ``AX[j]`` (upright frame) on the upright (angular DOFs from
    ``W0[j]``, quaternion at ``Q0[j]`` in x), minus it on the chassis (from ``c0``)."""
    for j in range(Q0.shape[0]):
        q0 = Q0[j]
        w, qx, qy, qz = x[q0], x[q0 + 1], x[q0 + 2], x[q0 + 3]
        vx, vy, vz = AX[j, 0], AX[j, 1], AX[j, 2]
        # drive_reaction._rotate: t = 2 q_vec x v; v' = v + w t + q_vec x t
        tx, ty, tz = 2 * (qy * vz - qz * vy), 2 * (qz * vx - qx * vz), 2 * (qx * vy - qy * vx)
        mx = vx + w * tx + (qy * tz - qz * ty)
        my = vy + w * ty + (qz * tx - qx * tz)
        mz = vz + w * tz + (qx * ty - qy * tx)
        T = torques[j]  # noqa: N806
        w0 = W0[j]
        tau[w0] += T * mx
        tau[w0 + 1] += T * my
        tau[w0 + 2] += T * mz
        tau[c0] -= T * mx
        tau[c0 + 1] -= T * my
        tau[c0 + 2] -= T * mz


_KERNELS: dict = {}


def _kernel(name: str):
    if name not in _KERNELS:
        from numba import njit

        _KERNELS[name] = njit(cache=True)({"aero": _aero, "reaction": _reaction}[name])
    return _KERNELS[name]


def compiled_aero():
    """The compiled aero sum ``(x, aero_state, tau, q, w0, py, pz)``, or None without numba."""
    return _kernel("aero") if numba_available() else None


def compiled_reaction():
    """The compiled reaction sum ``(x, torques, tau, Q0, AX, W0, c0)``, or None without numba."""
    return _kernel("reaction") if numba_available() else None
