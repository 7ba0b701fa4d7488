"""Coilovers (spring, damper curve, bump stop, top-out), anti-roll bars and heave springs.

They act on the rocker angles as generalized forces through the plant's
applied-generalized-force port. Drake evaluates that port explicitly (at the
previous state), so the damper's low-speed slope is instead built into each
rocker joint as implicit joint damping (see the plant builder) and only the
difference between the damper curve and that slope is applied here.

Sign conventions: coilover force positive in compression (pushing its ends
apart); coilover velocity positive when extending; ARB torque positive when the
left side is in bump relative to the right; heave travel positive in
compression (both corners in bump).
"""

from __future__ import annotations

import bisect

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from fst_drake.plant.layout import CORNERS


class PiecewiseLinear:
    """y(x) through the given points, linearly extrapolated past the last one."""

    def __init__(self, points: list[list[float]]):
        self.x = [float(p[0]) for p in points]
        self.y = [float(p[1]) for p in points]

    def __call__(self, x: float) -> float:
        xs, ys = self.x, self.y
        i = bisect.bisect_right(xs, x) - 1
        i = min(max(i, 0), len(xs) - 2)
        t = (x - xs[i]) / (xs[i + 1] - xs[i])
        return ys[i] + t * (ys[i + 1] - ys[i])


class CoiloverModel:
    """The force of one coilover from its length and rate of change."""

    def __init__(self, coilover, design_length: float):
        self.k = coilover.spring.rate
        self.free = coilover.spring.free_length
        self.bump = PiecewiseLinear(coilover.damper.bump)
        self.rebound = PiecewiseLinear(coilover.damper.rebound)
        self.gap = coilover.bump_stop.gap
        self.k_stop = coilover.bump_stop.stiffness
        self.n_stop = coilover.bump_stop.exponent
        self.droop = coilover.droop_travel
        self.design_length = design_length

    def spring(self, length: float) -> float:
        # A coil spring on a damper body cannot pull: it unseats at full droop.
        return max(0.0, self.k * (self.free - length))

    def damper(self, velocity: float) -> float:
        s = -velocity  # compression speed
        return self.bump(s) if s >= 0.0 else -self.rebound(-s)

    def stops(self, length: float) -> float:
        x = self.design_length - length  # compression from design
        if x > self.gap:
            return self.k_stop * (x - self.gap) ** self.n_stop
        e = -x - self.droop
        if e > 0.0:
            return -self.k_stop * e**self.n_stop
        return 0.0


class SuspensionModel:
    """The coilovers, anti-roll bars and heave springs of a car as rocker torques (no Drake).

    :meth:`evaluate` reads the rocker angles and rates out of the plant state
    (a list or array) and adds the rocker torques into a generalized-force
    vector; :class:`SuspensionForces` and the whole-car force system
    (:mod:`fst_drake.forces.whole_car`) both use it.
    """

    def __init__(self, car):
        lay = car.layout
        self._nv = lay.nv
        self._corners = []
        for c in CORNERS:
            ci = car.corners[c]
            axle = car.vehicle.axle(c)
            self._corners.append(
                (
                    lay.rocker_q[c],
                    lay.rocker_v[c],
                    lay.rocker_vdof[c],
                    ci.rocker_kin,
                    CoiloverModel(axle.coilover, ci.rocker_kin.design_length),
                    ci.rocker_damping,
                )
            )
        self._arb = [(car.arb_rates["front"], 0, 1), (car.arb_rates["rear"], 2, 3)]
        # Heave springs: (spring, left index, right index) for each axle that has one.
        self._heave = []
        for axle_name, il, ir in (("front", 0, 1), ("rear", 2, 3)):
            axle = getattr(car.vehicle, axle_name)
            if axle.has_heave_spring:
                self._heave.append((axle_name, axle.heave_spring, il, ir))
        self._names = []
        for c in CORNERS:
            self._names += [
                f"{c}_coilover_length_m",
                f"{c}_coilover_velocity_mps",
                f"{c}_spring_N",
                f"{c}_damper_N",
                f"{c}_bumpstop_N",
                f"{c}_rocker_rad",
            ]
        self._names += ["front_arb_torque_Nm", "rear_arb_torque_Nm"]
        for axle_name, *_ in self._heave:
            self._names += [f"{axle_name}_heave_travel_m", f"{axle_name}_heave_spring_N", f"{axle_name}_heave_damper_N"]

    def channel_names(self) -> list[str]:
        return list(self._names)

    def evaluate(self, x, tau) -> list[float]:
        """Add the rocker torques at state ``x`` into ``tau`` (size nv); return the channels."""
        ch = []
        thetas = []
        moves = []  # (compression from design, its rate, d length / d theta) per corner
        for qi, vi, vdof, rk, co, c_joint in self._corners:
            theta, omega = x[qi], x[vi]
            length, dl = rk.coilover_length(theta)
            vel = dl * omega
            fs = co.spring(length)
            fd = co.damper(vel)
            fb = co.stops(length)
            # The implicit joint damping already applies -c_joint * omega.
            tau[vdof] += (fs + fd + fb) * dl + c_joint * omega
            ch += [length, vel, fs, fd, fb, theta]
            thetas.append((theta, vdof, rk.arb_ratio))
            moves.append((co.design_length - length, -vel, dl))
        for k_bar, il, ir in self._arb:
            tl, dl_, rl = thetas[il]
            tr, dr_, rr = thetas[ir]
            torque = k_bar * (rl * tl - rr * tr)
            tau[dl_] -= torque * rl
            tau[dr_] += torque * rr
            # Reported positive for left-side bump: the arm angle falls with bump.
            ch.append(-torque if rl < 0 else torque)
        for _, hs, il, ir in self._heave:
            # Travel = ratio x mean compression: x_h = r (d_l + d_r) / 2, so the
            # force F (compression) does work F dx_h and puts F r / 2 dl on each rocker
            # (as a coilover's force F puts F dl on its own).
            r = hs.motion_ratio
            x_h = r * 0.5 * (moves[il][0] + moves[ir][0])
            v_h = r * 0.5 * (moves[il][1] + moves[ir][1])
            f_spring = max(0.0, hs.preload + hs.rate * x_h)
            f_damper = hs.damping * v_h
            f = f_spring + f_damper
            tau[thetas[il][1]] += f * r * 0.5 * moves[il][2]
            tau[thetas[ir][1]] += f * r * 0.5 * moves[ir][2]
            ch += [x_h, f_spring, f_damper]
        return ch


class SuspensionForces(LeafSystem):
    """Generalized forces of the four coilovers and the two anti-roll bars.

    Input ``plant_state``: the plant's full state. Output ``generalized_force``
    (size nv) for the plant's applied-generalized-force port, and ``channels``.
    """

    def __init__(self, car):
        super().__init__()
        lay = car.layout
        self._model = SuspensionModel(car)
        self._nv = lay.nv
        self._tau = np.zeros(self._nv)
        self._state_port = self.DeclareVectorInputPort("plant_state", lay.nq + lay.nv)
        self.DeclareVectorOutputPort("generalized_force", self._nv, self._calc_force)
        self.DeclareVectorOutputPort("channels", len(self._model.channel_names()), self._calc_channels)

    def channel_names(self) -> list[str]:
        return self._model.channel_names()

    def _evaluate(self, x: np.ndarray):
        # One array reused every step (SetFromVector copies it); only the rocker
        # entries are ever written, so they are the only ones to clear.
        tau = self._tau
        tau.fill(0.0)
        ch = self._model.evaluate(x, tau)
        return tau, ch

    def _calc_force(self, context, output: BasicVector) -> None:
        tau, _ = self._evaluate(self._state_port.Eval(context))
        output.SetFromVector(tau)

    def _calc_channels(self, context, output: BasicVector) -> None:
        _, ch = self._evaluate(self._state_port.Eval(context))
        output.SetFromVector(np.asarray(ch))
