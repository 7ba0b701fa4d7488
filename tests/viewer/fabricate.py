"""A run folder made without the event runner, for the viewer's tests.

The car's plant alone (no tires, no gravity) is given a rigid-body motion -
moving forward, yawing, rolling a little, wheels spinning - and simulated, so
every body really moves as a simulated plant moves. The folder is written in
the runner's format (:mod:`fst_drake.events.run_folder`): ``states.npz``,
``timeseries.csv`` with ``time_s``, the chassis channels (by the
runner's own :func:`fst_drake.events.channels.chassis_channels`), made-up tire
forces in ISO-W axes and made-up link forces with known signs, a
``scenario.yaml`` and ``vehicle/``.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
from pydrake.multibody.math import SpatialVelocity
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from fst_drake.events import run_folder
from fst_drake.events.channels import chassis_channels
from fst_drake.events.scenario import make_scenario
from fst_drake.plant.builder import build_car
from fst_drake.plant.geometry import LINK_NAMES, link_label
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle

SAMPLE_RATE_HZ = 100.0
SPEED_MPS = 6.0
YAW_RATE = 0.4  # rad/s
ROLL_RATE = 0.03  # rad/s (about world x, so it tilts the car a little as it yaws)
# Wheels turning slowly: faster, their gyroscopic moment would tip the
# free-flying car over as it yaws (nothing holds it down in this motion).
SPIN = 5.0  # rad/s

# Made-up link loads (N): tension in the tie rods, compression in the pushrods,
# the rest a slow swing through zero, so the colour scale is exercised.
PUSHROD_N = -1500.0
TIE_ROD_N = 800.0


def link_force(corner: str, link: str, t: np.ndarray) -> np.ndarray:
    if link == "pushrod":
        return np.full_like(t, PUSHROD_N)
    if link == "steer":
        return np.full_like(t, TIE_ROD_N)
    return 400.0 * np.sin(2.0 * np.pi * 0.5 * t + CORNERS.index(corner) + LINK_NAMES.index(link))


def tire_forces(corner: str, t: np.ndarray) -> dict[str, np.ndarray]:
    return {
        "Fx": 150.0 * np.ones_like(t),
        "Fy": 400.0 * np.sin(2.0 * np.pi * 0.5 * t),
        "Fz": 700.0 + 100.0 * np.cos(2.0 * np.pi * t),
    }


def make_run_folder(out: Path, duration: float = 1.5, event: str = "skidpad") -> Path:
    """Simulate the plant and write a run folder at ``out``; returns ``out``."""
    out = Path(out)
    vehicle = load_vehicle(DEFAULT_VEHICLE_DIR)
    builder = DiagramBuilder()
    time_step = 1e-3
    car = build_car(builder, vehicle, time_step=time_step, compliant=True, visuals=False)
    plant = car.plant
    plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, 0.0])
    diagram = builder.Build()
    sim = Simulator(diagram)
    ctx = sim.get_mutable_context()
    pctx = plant.GetMyMutableContextFromRoot(ctx)

    # One rigid motion for the whole car, so every constraint starts satisfied
    # and stays so: each free body gets v = v_C + w x (p - p_C).
    w = np.array([ROLL_RATE, 0.0, YAW_RATE])
    v_c = np.array([SPEED_MPS, 0.0, 0.0])
    p_c = plant.EvalBodyPoseInWorld(pctx, car.chassis).translation()
    for body in [car.chassis] + [car.corners[c].upright for c in CORNERS]:
        p = plant.EvalBodyPoseInWorld(pctx, body).translation()
        plant.SetFreeBodySpatialVelocity(pctx, body, SpatialVelocity(w, v_c + np.cross(w, p - p_c)))
    for c in CORNERS:
        car.corners[c].wheel_joint.set_angular_rate(pctx, SPIN)

    n = int(round(duration * SAMPLE_RATE_HZ)) + 1
    times = np.arange(n) / SAMPLE_RATE_HZ
    states = np.zeros((n, plant.num_positions() + plant.num_velocities()))
    sim.Initialize()
    for k, t in enumerate(times):
        if t > 0:
            sim.AdvanceTo(t)
        states[k] = plant.GetPositionsAndVelocities(pctx)

    channels = {"time_s": times}
    channels.update(chassis_channels(states, times, car.layout, states, times))
    for c in CORNERS:
        for k, v in tire_forces(c, times).items():
            channels[f"{c}_{k}_N"] = v
        for link in LINK_NAMES:
            channels[f"{c}_{link_label(c, link)}_N"] = link_force(c, link, times)

    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    scenario = make_scenario(
        event,
        description="fabricated for the viewer tests",
        time_step=time_step,
        duration=duration,
        compliant_links=True,
    )
    scenario.output.sample_rate_hz = SAMPLE_RATE_HZ
    run_folder.write_data(out, scenario, vehicle, times, channels, states, car.layout.nq, car.layout.nv)
    run_folder.write_summary(
        out,
        {
            "status": "ok",
            "reason": "",
            "event": event,
            "results": {},
            "time_step_s": time_step,
            "compliant_links": True,
        },
    )
    return out
