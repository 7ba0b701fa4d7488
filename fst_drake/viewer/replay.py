"""Replay a finished run in Meshcat as an animation, from what the run saved.

The plant is rebuilt from the run's ``vehicle/`` (same builder, so the same
state layout), each animation frame's positions q are set from
``states.npz`` and Drake's ``MeshcatVisualizer`` records the bodies' poses,
while :class:`~fst_drake.viewer.car_overlay.CarOverlay` records the links,
coilovers, ARBs, tire force arrows and CG, and the trail and the event's
layout are added around them. Nothing is simulated.

Frames are whole samples of the run (no interpolation), decimated to about
``fps`` frames per second so an exported page stays small; frame k is the run's
sample ``k * stride`` and plays at ``k / fps`` seconds, which is that sample's
time for a run sampled uniformly from t = 0.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.geometry import Meshcat, MeshcatVisualizer, MeshcatVisualizerParams
from pydrake.math import RigidTransform
from pydrake.systems.framework import DiagramBuilder

from fst_drake.errors import InputError
from fst_drake.events.base import GroundLayout
from fst_drake.events.run_folder import RunFolder
from fst_drake.plant.builder import CarModel, build_car
from fst_drake.plant.layout import CORNERS
from fst_drake.viewer.car_overlay import CarOverlay
from fst_drake.viewer.colors import force_rgb
from fst_drake.viewer.layout import draw_layout
from fst_drake.viewer.trail import draw_trail

DEFAULT_FPS = 30.0
# The MeshcatVisualizer's prefix: the same as the live view's (build_car_diagram
# uses the default), so a replay after a live run replaces its objects.
VISUALIZER_PREFIX = "visualizer"
CHASSIS_PATH = f"/drake/{VISUALIZER_PREFIX}/car/chassis"
# Camera: behind and to the right of the car, looking at its CG.
CAMERA_OFFSET = np.array([-2.4, -2.8, 1.4])
# A chase camera: Meshcat's orbit controls keep looking at a fixed point in the
# page's world, and that point cannot be animated, so instead the whole scene
# (the car, the layout, the grid) is slid under the camera by the car's
# horizontal travel since the first frame. Every pose below these roots is
# still the run's world pose.
FOLLOW_ROOTS = ("/drake", "/fst", "/Grid", "/Axes")


@dc.dataclass
class FramePlan:
    """Which samples become animation frames, and at what rate they play."""

    sample_index: np.ndarray  # frame k shows sample sample_index[k]
    fps: float

    @property
    def n_frames(self) -> int:
        return len(self.sample_index)

    def record_time(self, k: int) -> float:
        """The time to record frame ``k`` at: the middle of its slot, since Meshcat floors time * fps."""
        return (k + 0.5) / self.fps


def plan_frames(times: np.ndarray, fps: float = DEFAULT_FPS) -> FramePlan:
    """Every ``stride``-th sample, with the stride that brings the frame rate nearest ``fps``."""
    times = np.asarray(times, float)
    if len(times) < 2:
        return FramePlan(np.arange(len(times)), float(fps))
    dt = float(np.median(np.diff(times)))
    stride = max(1, int(round(1.0 / (dt * fps))))
    return FramePlan(np.arange(0, len(times), stride), 1.0 / (stride * dt))


def build_replay_plant(run: RunFolder, meshcat: Meshcat):
    """The car's plant with its visuals, and a MeshcatVisualizer on ``meshcat``."""
    builder = DiagramBuilder()
    car = build_car(builder, run.vehicle, time_step=run.time_step, compliant=run.compliant, visuals=True)
    if car.layout.nq != run.nq or car.layout.nv != run.nv:
        raise InputError(
            run.path / "states.npz",
            "x",
            f"was saved for a plant with nq = {run.nq}, nv = {run.nv}; the run's vehicle/ builds "
            f"nq = {car.layout.nq}, nv = {car.layout.nv}",
        )
    params = MeshcatVisualizerParams()
    params.prefix = VISUALIZER_PREFIX
    MeshcatVisualizer.AddToBuilder(builder, car.scene_graph, meshcat, params)
    return builder.Build(), car


@dc.dataclass
class Replay:
    """A replay recorded into a Meshcat, and what it was made from."""

    run: RunFolder
    car: CarModel
    diagram: object
    overlay: CarOverlay
    layout: GroundLayout
    plan: FramePlan
    cg: np.ndarray  # (n_frames, 3) whole-car CG at each frame
    link_force_scale: float  # N: full colour on the link scale
    tire_forces: bool  # whether the run had tire force channels to draw


def _tire_forces(run: RunFolder, i: int) -> dict[str, tuple[float, float, float]] | None:
    ch = run.channels
    names = [f"{c}_{k}_N" for c in CORNERS for k in ("Fx", "Fy", "Fz")]
    if not all(n in ch for n in names):
        return None
    return {c: (float(ch[f"{c}_Fx_N"][i]), float(ch[f"{c}_Fy_N"][i]), float(ch[f"{c}_Fz_N"][i])) for c in CORNERS}


def record_replay(meshcat: Meshcat, run: RunFolder, fps: float = DEFAULT_FPS, follow: bool = True) -> Replay:
    """Record the run as a Meshcat animation (play, pause, scrub, speed in its panel) and publish it.

    ``follow`` keeps the car in view (see FOLLOW_ROOTS; orbiting stays free);
    without it the camera stays where the car started.
    """
    diagram, car = build_replay_plant(run, meshcat)
    context = diagram.CreateDefaultContext()
    plant = car.plant
    pctx = plant.GetMyContextFromRoot(context)
    plan = plan_frames(run.time, fps)

    # Static scene first: the layout and the car at its first frame, so the page
    # shows the right thing even before (or without) the animation.
    plant.SetPositions(pctx, run.positions(0))
    layout = run.layout()
    draw_layout(meshcat, layout)
    overlay = CarOverlay(car, meshcat)
    tire0 = _tire_forces(run, 0)
    link_channels = [c for c in overlay.link_channels() if c in run.channels]
    scale = max((float(np.nanmax(np.abs(run.channels[c]))) for c in link_channels), default=0.0)
    link_row = (lambda i: {c: float(run.channels[c][i]) for c in link_channels}) if link_channels else (lambda i: None)
    overlay.add_objects(
        tire_forces=tire0 is not None, link_rgb={c: force_rgb(f, scale) for c, f in (link_row(0) or {}).items()}
    )

    diagram.ForcedPublish(context)
    overlay.send(pctx, None, link_row(0), scale, tire0)
    cg0 = plant.CalcCenterOfMassPositionInWorld(pctx)
    meshcat.SetCameraPose(cg0 + CAMERA_OFFSET, cg0)

    meshcat.DeleteRecording()
    meshcat.StartRecording(frames_per_second=plan.fps, set_visualizations_while_recording=False)
    cg = np.zeros((plan.n_frames, 3))
    for k, i in enumerate(plan.sample_index):
        t = plan.record_time(k)
        context.SetTime(t)
        plant.SetPositions(pctx, run.positions(i))
        diagram.ForcedPublish(context)  # the visualizer records the bodies at context time
        overlay.send(pctx, t, link_row(i), scale, _tire_forces(run, i))
        cg[k] = plant.CalcCenterOfMassPositionInWorld(pctx)
        if follow:
            shift = RigidTransform([cg0[0] - cg[k, 0], cg0[1] - cg[k, 1], 0.0])
            for root in FOLLOW_ROOTS:
                meshcat.SetTransform(root, shift, t)
    draw_trail(meshcat, cg, plan.fps)
    meshcat.StopRecording()
    meshcat.PublishRecording()
    return Replay(
        run=run,
        car=car,
        diagram=diagram,
        overlay=overlay,
        layout=layout,
        plan=plan,
        cg=cg,
        link_force_scale=scale,
        tire_forces=tire0 is not None,
    )
