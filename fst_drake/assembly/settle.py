"""The static settle: the car lowered onto the road at design ride height and left to come to rest.

Every dynamic event starts from the settled car (so the first second of a run
is not the car dropping onto its tires), and the static event reports it. The
car counts as settled when every generalized velocity but the wheels' spin is
below a tolerance, after a minimum time.
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.analysis import Simulator

from fst_drake.assembly.car_diagram import build_car_diagram
from fst_drake.errors import SimulationDiverged

# How often the settle looks at the car, s of simulated time.
CHECK_PERIOD_S = 0.02


def non_spin_velocities(layout) -> np.ndarray:
    """Indices into [q, v] of every velocity but the wheels' spin (which need not stop)."""
    spin = set(layout.wheel_spin_v.values())
    return np.array([i for i in range(layout.nq, layout.nq + layout.nv) if i not in spin])


def is_settled(x: np.ndarray, others: np.ndarray, tol: float) -> bool:
    return bool(np.max(np.abs(x[others])) < tol)


def settle(
    vehicle,
    compliant: bool,
    time_step: float,
    friction_scale: float = 1.0,
    tol: float = 2e-3,
    min_time: float = 1.0,
    max_time: float = 4.0,
) -> np.ndarray:
    """The plant state [q, v] of ``vehicle`` settled at rest on flat ground.

    Raises :class:`SimulationDiverged` when the car is not at rest by
    ``max_time`` or the simulation fails.
    """
    cd = build_car_diagram(
        vehicle, time_step=time_step, compliant=compliant, friction_scale=friction_scale, sample_period=max_time
    )
    simulator = Simulator(cd.diagram)
    context = simulator.get_mutable_context()
    simulator.Initialize()
    plant_ctx = cd.plant.GetMyContextFromRoot(context)
    others = non_spin_velocities(cd.car.layout)
    t = 0.0
    while t < max_time - 1e-12:
        t = min(max_time, t + CHECK_PERIOD_S)
        try:
            simulator.AdvanceTo(t)
        except RuntimeError as exc:
            raise SimulationDiverged(
                t, f"the car could not be settled: the solver failed ({str(exc).splitlines()[0]})"
            ) from None
        x = cd.plant.GetPositionsAndVelocities(plant_ctx)
        if not np.all(np.isfinite(x)):
            raise SimulationDiverged(t, "the car could not be settled: the state is no longer finite")
        if t >= min_time and is_settled(x, others, tol):
            return x.copy()
    v = float(np.max(np.abs(x[others])))
    raise SimulationDiverged(
        t, f"the car did not settle in {max_time:g} s (largest velocity {v:.3g} against the {tol:g} tolerance)"
    )
