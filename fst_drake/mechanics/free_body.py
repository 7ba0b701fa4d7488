"""Free-body closure of the uprights over a simulated event: are the link forces the applied ones?

A run records each link's force by the compliant-constraint law
(:meth:`~fst_drake.plant.link_forces.LinkForces.from_constraints`). Each upright
with its wheel is a free body under exactly three kinds of load: its six links,
its tire, and gravity, against its own inertia (the brake and motor torques act
between wheel and upright, inside the free body). Solving the upright's
discrete equations of motion for the six tensions
(:meth:`~fst_drake.plant.link_forces.LinkForces.from_upright_balance`) with the
tire wrench that acted during the step gives the same forces independently;
the difference is the free body's residual, in newtons. With chassis-mounted
motors the driveshafts' reaction moment on the upright is a fourth load
(``drive_torques``).

This needs the full-rate (every plant step) states and tire channels, which a
run has in memory (``RunData.full_states`` and the diagram's ``tire_logger``).
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from fst_drake.forces.drive_reaction import reaction_moments_many
from fst_drake.plant.link_forces import LinkForces
from fst_drake.plant.tire_wrench import tire_wrenches, tire_wrenches_many


@dc.dataclass(frozen=True)
class ClosureResult:
    steps: np.ndarray  # full-rate indices k (the step k-1 -> k)
    times: np.ndarray
    names: list[str]  # link channels
    from_constraints: np.ndarray  # (n, 24) N
    from_balance: np.ndarray  # (n, 24) N

    @property
    def residual(self) -> np.ndarray:
        return self.from_constraints - self.from_balance

    @property
    def max_residual_N(self) -> float:
        return float(np.max(np.abs(self.residual)))

    @property
    def max_force_N(self) -> float:
        return float(np.max(np.abs(self.from_constraints)))


def upright_closure(
    car,
    full_times: np.ndarray,
    full_states: np.ndarray,
    tire_rows: np.ndarray,
    tire_names: list[str],
    steps,
    drive_torques=None,
    road=None,
) -> ClosureResult:
    """Both link-force reconstructions at full-rate steps ``steps`` (each >= 1).

    ``tire_rows[k]`` are the tire channels logged with ``full_states[k]``: the
    tire wrench applied during the step from ``k`` to ``k + 1``; ``road`` is the
    surface the run drove on (default flat), whose normal the tire axes follow.
    """
    lf = LinkForces(car)
    nq = car.layout.nq
    steps = np.asarray([int(k) for k in steps if 1 <= int(k) < len(full_states)], dtype=int)
    a = lf.from_constraints_many(full_states[steps - 1, :nq], full_states[steps, nq:])
    w = tire_wrenches_many(car, full_states[steps - 1], np.asarray(tire_rows)[steps - 1], tire_names, road)
    m = (
        None
        if drive_torques is None
        else reaction_moments_many(car, full_states[steps - 1], np.asarray(drive_torques)[steps - 1])
    )
    b = lf.from_upright_balance_many(full_states[steps - 1], full_states[steps], w, m)
    return ClosureResult(
        steps=steps, times=np.asarray(full_times)[steps], names=list(lf.names), from_constraints=a, from_balance=b
    )


def force_residuals(
    car, full_states: np.ndarray, tire_rows: np.ndarray, tire_names: list[str], steps, tensions: np.ndarray, road=None
) -> np.ndarray:
    """Newton's second law for each upright + wheel, by hand: (n, 4, 3) residuals in N.

    The upright's and the wheel's mass centres both sit at the upright's origin
    (the wheel turns about its own centre, on the hub at that origin), so the
    free body's momentum is ``m v`` with ``v`` the upright's floating-joint
    velocity. SAP's step gives ``m (v_{k} - v_{k-1}) / dt = sum(-T_i u_i) + F_tire + m g``
    with the link directions at ``q_{k-1}``: the residual is the left side minus
    the right, for the ``tensions`` given (one row per step).
    """
    from fst_drake.plant.layout import CORNERS

    lf = LinkForces(car)
    plant = car.plant
    nq = car.layout.nq
    dt = car.time_step
    g = np.asarray(plant.gravity_field().gravity_vector(), float)
    steps = [int(k) for k in steps]
    out = np.empty((len(steps), 4, 3))
    for i, k in enumerate(steps):
        dirs = lf.directions(full_states[k - 1, :nq])
        w = tire_wrenches(car, full_states[k - 1], dict(zip(tire_names, tire_rows[k - 1])), road)
        for j, c in enumerate(CORNERS):
            ci = car.corners[c]
            u = ci.upright
            m = u.default_mass() + ci.wheel.default_mass()
            vi = nq + u.floating_velocities_start_in_v() + 3
            dv = full_states[k, vi : vi + 3] - full_states[k - 1, vi : vi + 3]
            links = np.zeros(3)
            for link in ci.links.values():
                li = lf.links.index(link)
                links -= tensions[i, li] * dirs[li]
            out[i, j] = m * dv / dt - (links + w[c][1] + m * g)
    return out
