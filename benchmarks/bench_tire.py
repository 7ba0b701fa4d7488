"""Per-call cost of the tire model and of the TireSystem in the simulation loop.

Prints, in microseconds:

1. one four-wheel Magic Formula evaluation: the plain-float path the
   simulation uses (4 calls of ``TireModel.forces``) against numpy on arrays
   of length 4 (``TireModel.evaluate``), and the numpy cost per point for a
   large batch (what the command line uses);
2. one TireSystem step, everything the system computes per step for four
   wheels (forces, channels, next deflections), with the poses and velocities
   of a 26-body plant fixed on the input ports: with a plant that has sampled
   output ports (Drake's default) that is the discrete update event, with live
   ones the output calculation (a cache entry read by the output ports and the
   update);
3. the cost per simulated 1 ms step of a four-wheel car-like plant (floating
   chassis, four wheels on revolute joints, 20 more bodies), with and without
   the TireSystem; the difference is what the tires add to a step.

Run: ``python benchmarks/bench_tire.py``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import RevoluteJoint, SpatialInertia, UnitInertia, WeldJoint
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from fst_drake.tires.magic_formula import TireModel
from fst_drake.tires.tire_system import TireSystem

REPO = Path(__file__).resolve().parents[1]
TIRE_FILE = REPO / "models" / "fst05e" / "tires" / "fst05e_10in.tir"
CORNERS = ("fl", "fr", "rl", "rr")


def best_of(fn, number: int, repeat: int = 5) -> float:
    """Best mean time per call over ``repeat`` runs of ``number`` calls, in s."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def bench_formula(tire: TireModel) -> None:
    fz = [700.0, 720.0, 650.0, 800.0]
    kappa = [0.02, -0.03, 0.05, 0.01]
    alpha = [0.03, 0.04, -0.02, 0.05]
    gamma = [0.02, -0.02, 0.01, -0.01]
    p = tire.pressure_Pa

    def scalar4():
        for i in range(4):
            tire.forces(fz[i], kappa[i], alpha[i], gamma[i], 20.0, p, 1.0, 20.4)

    fz_a, k_a, a_a, g_a = (np.array(x) for x in (fz, kappa, alpha, gamma))

    def numpy4():
        tire.evaluate(fz_a, k_a, a_a, g_a, 20.0)

    n = 100_000
    big = [np.full(n, v) for v in (700.0, 0.03, 0.04, 0.01)]
    t_scalar = best_of(scalar4, 2000)
    t_numpy = best_of(numpy4, 500)
    t_big = best_of(lambda: tire.evaluate(*big, 20.0), 1, 3) / n
    print(f"four-wheel Magic Formula, plain floats : {t_scalar * 1e6:7.1f} us  ({t_scalar / 4 * 1e6:.1f} us per wheel)")
    print(f"four-wheel Magic Formula, numpy n=4    : {t_numpy * 1e6:7.1f} us")
    print(f"numpy per point, batch of {n}      : {t_big * 1e6:7.3f} us")


def build_car(tire: TireModel | None, sampled: bool = True, time_step: float = 1e-3, extra_bodies: int = 20):
    """A chassis on a floating joint with four wheels on revolute joints, and extra welded bodies."""
    builder = DiagramBuilder()
    config = MultibodyPlantConfig(
        time_step=time_step, discrete_contact_approximation="sap", use_sampled_output_ports=sampled
    )
    plant, _ = AddMultibodyPlant(config, builder)
    chassis = plant.AddRigidBody("chassis", SpatialInertia(250.0, np.zeros(3), UnitInertia(0.4, 1.0, 1.2)))
    for i in range(extra_bodies):
        body = plant.AddRigidBody(f"part{i}", SpatialInertia(0.5, np.zeros(3), UnitInertia(0.01, 0.01, 0.01)))
        plant.AddJoint(
            WeldJoint(f"weld{i}", chassis.body_frame(), body.body_frame(), RigidTransform([0.05 * i, 0.0, 0.1]))
        )
    wheels = {}
    for corner, (x, y) in zip(CORNERS, ((0.0, 0.62), (0.0, -0.62), (-1.55, 0.60), (-1.55, -0.60))):
        wheel = plant.AddRigidBody(
            f"wheel_{corner}", SpatialInertia(5.0, np.zeros(3), UnitInertia(0.024, 0.042, 0.024))
        )
        frame = plant.AddFrame(_offset(f"hub_{corner}", chassis, RigidTransform([x, y, 0.0])))
        plant.AddJoint(RevoluteJoint(f"spin_{corner}", frame, wheel.body_frame(), [0.0, 1.0, 0.0]))
        wheels[corner] = wheel
    plant.Finalize()
    tires = None
    if tire is not None:
        tires = builder.AddSystem(TireSystem(plant, wheels, {c: tire for c in CORNERS}, time_step=time_step))
        builder.Connect(plant.get_body_poses_output_port(), tires.GetInputPort("body_poses"))
        builder.Connect(plant.get_body_spatial_velocities_output_port(), tires.GetInputPort("body_spatial_velocities"))
        builder.Connect(tires.GetOutputPort("spatial_forces"), plant.get_applied_spatial_force_input_port())
    diagram = builder.Build()
    return diagram, plant, chassis, wheels, tires


def _offset(name, body, X):
    from pydrake.multibody.tree import FixedOffsetFrame

    return FixedOffsetFrame(name, body.body_frame(), X)


def initial_context(diagram, plant, chassis, wheels, speed: float = 15.0):
    context = diagram.CreateDefaultContext()
    pc = plant.GetMyMutableContextFromRoot(context)
    plant.SetFreeBodyPose(pc, chassis, RigidTransform(RollPitchYaw(0.0, 0.0, 0.02), [0.0, 0.0, 0.2535]))
    from pydrake.multibody.math import SpatialVelocity

    plant.SetFreeBodySpatialVelocity(pc, chassis, SpatialVelocity([0.0, 0.0, 0.1], [speed, 0.3, 0.0]))
    for corner in CORNERS:
        plant.GetJointByName(f"spin_{corner}").set_angular_rate(pc, speed / 0.255 * 1.02)
    return context


def bench_system(tire: TireModel) -> None:
    for sampled in (True, False):
        diagram, plant, chassis, wheels, tires = build_car(tire, sampled)
        context = initial_context(diagram, plant, chassis, wheels)
        pc = plant.GetMyContextFromRoot(context)
        tc = tires.CreateDefaultContext()
        tires.GetInputPort("body_poses").FixValue(tc, plant.get_body_poses_output_port().Eval(pc))
        tires.GetInputPort("body_spatial_velocities").FixValue(
            tc, plant.get_body_spatial_velocities_output_port().Eval(pc)
        )
        state = tc.get_discrete_state_vector().CopyToVector()
        forces_port = tires.GetOutputPort("spatial_forces")
        flip = [0]

        def invalidate():
            # A new deflection state, so that the next evaluation really computes.
            flip[0] ^= 1
            state[0] = 1e-7 * flip[0]
            tc.SetDiscreteState(state)

        if sampled:

            def step():
                # What the simulator does per step: the update computes, the plant reads the forces.
                invalidate()
                tires.EvalUniquePeriodicDiscreteUpdate(tc)
        else:

            def step():
                invalidate()
                forces_port.Eval(tc)

        t_set = best_of(invalidate, 5000)
        t_step = best_of(step, 3000)
        mode = "sampled plant outputs: update event" if sampled else "live plant outputs: output calc  "
        print(f"TireSystem step, {mode} (4 wheels, {plant.num_bodies()} bodies): {(t_step - t_set) * 1e6:6.1f} us")


def bench_simulation(tire: TireModel, duration: float = 1.0) -> None:
    for sampled in (True, False):
        results = {}
        for label, model in (("without tires", None), ("with tires", tire)):
            diagram, plant, chassis, wheels, _ = build_car(model, sampled)
            best = float("inf")
            for _ in range(3):  # best of three: the machine may be shared
                context = initial_context(diagram, plant, chassis, wheels)
                simulator = Simulator(diagram, context)
                simulator.Initialize()
                t0 = time.perf_counter()
                simulator.AdvanceTo(duration)
                best = min(best, (time.perf_counter() - t0) / (duration / 1e-3))
            results[label] = best
        extra = results["with tires"] - results["without tires"]
        mode = "sampled" if sampled else "live   "
        print(
            f"simulated 1 ms step ({mode} plant outputs): plant only {results['without tires'] * 1e6:6.1f} us, "
            f"plant + tires {results['with tires'] * 1e6:6.1f} us: the tires add {extra * 1e6:.1f} us"
        )


def main() -> int:
    tire = TireModel(TIRE_FILE)
    print(f"tire: {TIRE_FILE.relative_to(REPO)} ({tire.version}); python {sys.version.split()[0]}")
    bench_formula(tire)
    bench_system(tire)
    bench_simulation(tire)
    return 0


if __name__ == "__main__":
    sys.exit(main())
