"""The baseline every speed figure is a ratio to: the car's own plant with constant forces.

    python benchmarks/bare_plant.py [--time-step 0.002] [--duration 5] [--speed 12]

The plant is the one the project's builder makes (``fst_drake/plant/builder.py``:
the same bodies, joints, compliant link constraints, rocker damping, rack and
column), and every Python force system is replaced by a constant input built in
C++ (``ConstantVectorSource`` / ``ConstantValueSource``): the tire and aero
forces, the suspension, brake and drive generalized forces and the motor torques,
all frozen at the values the full car computes for the settled car rolling
straight at ``--speed``. The tire forces are moved to the wheel centres (a force
fixed in a spinning wheel's frame would go round with it), so the car coasts
straight on its frozen loads. Frozen forces hold no equilibrium against a
disturbance (no spring rate, no tire stiffness), so the car drifts slowly off its
settled pose; the run is made of windows of ``WINDOW_S`` from the settled state
again, short enough that the rockers move under 0.02 rad in one. What is left is Drake's own cost of one step of
this plant: the SAP solve, the plant's kinematics and the simulator loop.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "DRAKE_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

REPO = Path(__file__).resolve().parents[1]
# Each timed window restarts from the settled state (see the module's docstring).
WINDOW_S = 0.5


@dataclass
class BareResult:
    """One timed run of the bare plant."""

    time_step: float
    sim_time: float
    wall_time: float
    cpu_time: float  # this process's CPU time: what the comparison uses on a shared machine
    steps: int
    state_logged: bool

    @property
    def rtf(self) -> float:
        """Real-time factor on the wall clock."""
        return self.sim_time / self.wall_time

    @property
    def cpu_rtf(self) -> float:
        """Simulated seconds per CPU second of this process."""
        return self.sim_time / self.cpu_time

    @property
    def step_cost_s(self) -> float:
        """CPU seconds per plant step."""
        return self.cpu_time / self.steps


def frozen_inputs(vehicle, time_step: float, compliant: bool, speed_mps: float):
    """The full car's plant inputs at the settled state rolling at ``speed_mps``, and that state."""
    import numpy as np
    from pydrake.multibody.math import SpatialForce
    from pydrake.systems.analysis import Simulator

    from fst_drake.assembly.car_diagram import build_car_diagram
    from fst_drake.events.initial import place, settled_state

    cd = build_car_diagram(vehicle, time_step=time_step, compliant=compliant)
    x = place(settled_state(vehicle, compliant, time_step), cd.car, speed=speed_mps)
    sim = Simulator(cd.diagram)
    ctx = sim.get_mutable_context()
    plant = cd.plant
    pctx = plant.GetMyContextFromRoot(ctx)
    plant.SetPositionsAndVelocities(pctx, x)
    sim.Initialize()
    gen = plant.get_applied_generalized_force_input_port().Eval(pctx).copy()
    act = plant.get_actuation_input_port(cd.car.car_instance).Eval(pctx).copy()
    desired = plant.get_desired_state_input_port(cd.car.steering_instance).Eval(pctx).copy()
    spatial = []
    port = plant.get_applied_spatial_force_input_port()
    for f in port.Eval(pctx) if port.HasValue(pctx) else []:  # the force system may send all as generalized
        body = plant.get_body(f.body_index)
        X_WB = plant.EvalBodyPoseInWorld(pctx, body)
        r_W = X_WB.rotation().multiply(np.asarray(f.p_BoBq_B))
        F = f.F_Bq_W
        g = type(f)()
        g.body_index = f.body_index
        g.p_BoBq_B = np.zeros(3)
        g.F_Bq_W = SpatialForce(F.rotational() + np.cross(r_W, F.translational()), F.translational())
        spatial.append(g)
    return x, gen, act, desired, spatial


def run_bare(
    vehicle=None,
    time_step: float = 0.002,
    duration: float = 5.0,
    speed_mps: float = 12.0,
    compliant: bool = True,
    log_state: bool = False,
) -> BareResult:
    """Simulate the bare plant for ``duration`` s and time it (inputs frozen first, not timed)."""
    from pydrake.common.value import AbstractValue
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import ConstantValueSource, ConstantVectorSource, LogVectorOutput

    from fst_drake.plant.builder import build_car
    from fst_drake.vehicle.vehicle import load_vehicle

    vehicle = vehicle if vehicle is not None else load_vehicle()
    x, gen, act, desired, spatial = frozen_inputs(vehicle, time_step, compliant, speed_mps)
    builder = DiagramBuilder()
    car = build_car(builder, vehicle, time_step=time_step, compliant=compliant, visuals=False)
    plant = car.plant
    for value, port in (
        (gen, plant.get_applied_generalized_force_input_port()),
        (act, plant.get_actuation_input_port(car.car_instance)),
        (desired, plant.get_desired_state_input_port(car.steering_instance)),
    ):
        builder.Connect(builder.AddSystem(ConstantVectorSource(value)).get_output_port(), port)
    if spatial:
        forces = builder.AddSystem(ConstantValueSource(AbstractValue.Make(spatial)))
        builder.Connect(forces.get_output_port(), plant.get_applied_spatial_force_input_port())
    if log_state:
        LogVectorOutput(plant.get_state_output_port(), builder, publish_period=time_step)
    diagram = builder.Build()
    sim = Simulator(diagram)
    ctx = sim.get_mutable_context()
    plant.SetPositionsAndVelocities(plant.GetMyContextFromRoot(ctx), x)
    pctx = plant.GetMyContextFromRoot(ctx)
    windows = max(1, int(round(duration / WINDOW_S)))
    wall = cpu = 0.0
    for i in range(windows + 1):  # the first window warms up (first-step allocations), untimed
        ctx.SetTime(0.0)
        plant.SetPositionsAndVelocities(pctx, x)
        sim.Initialize()
        t0, c0 = time.perf_counter(), time.process_time()
        sim.AdvanceTo(WINDOW_S)
        if i > 0:
            wall += time.perf_counter() - t0
            cpu += time.process_time() - c0
    sim_time = windows * WINDOW_S
    return BareResult(time_step, sim_time, wall, cpu, int(round(sim_time / time_step)), log_state)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--time-step", type=float, default=0.002)
    ap.add_argument("--duration", type=float, default=5.0)
    ap.add_argument("--speed", type=float, default=12.0, help="forward speed of the frozen state, m/s")
    ap.add_argument("--rigid", action="store_true", help="rigid links instead of compliant ones")
    args = ap.parse_args()
    r = run_bare(time_step=args.time_step, duration=args.duration, speed_mps=args.speed, compliant=not args.rigid)
    print(
        f"bare plant, dt {r.time_step * 1e3:g} ms: {r.sim_time:.1f} s simulated in {r.wall_time:.2f} s "
        f"({r.cpu_time:.2f} s CPU): RTF {r.rtf:.2f} wall, {r.cpu_rtf:.2f} CPU; {r.step_cost_s * 1e3:.3f} ms CPU per step"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
