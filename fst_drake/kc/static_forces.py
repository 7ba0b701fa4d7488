"""Pad loads of the rigid mechanism at rest, by virtual work with the plant's own forces.

At a pose the solver found, a corner can move only along its one free motion
``dv`` (per metre of pad rise). With the chassis and the rack held, the link
and coupler forces do no work along it, so the pad's vertical force balances
the work of the applied forces alone:

    F_pad * 1 m + tau . dv = 0,   tau = coilovers + anti-roll bars + gravity

``tau`` comes from the same :class:`~fst_drake.forces.suspension.SuspensionForces`
a simulation uses (springs, bump stops, top-out; the dampers give nothing at
rest) and from the plant's gravity. The pad load therefore includes the weight
of the upright, wheel and rocker, as a K&C machine's load cell does.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.forces.suspension import SuspensionForces
from fst_drake.plant.mechanism import CornerMotion


class StaticForces:
    """Generalized forces of the springs (optionally without the anti-roll bars) and gravity."""

    def __init__(self, car, anti_roll_bars: bool = True):
        model = car if anti_roll_bars else dc.replace(car, arb_rates={k: 0.0 for k in car.arb_rates})
        self.plant = car.plant
        self.system = SuspensionForces(model)
        self.context = self.system.CreateDefaultContext()
        self._state = self.system.GetInputPort("plant_state")
        self._force = self.system.GetOutputPort("generalized_force")

    def generalized(self, plant_context) -> np.ndarray:
        """tau (size nv) at the context's positions, at rest."""
        q = self.plant.GetPositions(plant_context)
        x = np.concatenate([q, np.zeros(self.plant.num_velocities())])
        self._state.FixValue(self.context, x)
        tau = np.asarray(self._force.Eval(self.context)).copy()
        return tau + self.plant.CalcGravityGeneralizedForces(plant_context)


def pad_force(tau: np.ndarray, motion: CornerMotion) -> float:
    """Vertical pad force (N, pushing the wheel up) that holds the corner at rest."""
    return float(-tau @ motion.dv)
