"""The links, coilovers, ARBs, tire forces and CG trail drawn live, while the car is simulated.

Drake's ``MeshcatVisualizer`` in the car's diagram moves the plant's bodies
as the simulation steps; this system does the same for what is not a body
(:class:`~fst_drake.viewer.car_overlay.CarOverlay`), reading the plant's state
and the tires' applied forces at a fixed publish period, and it grows the CG's
trail. Links stay grey live: their axial forces are rebuilt only after the run
(:mod:`fst_drake.plant.link_forces`), so colour belongs to the replay.

It is added through ``build_car_diagram(..., extra=live_overlay_extra(meshcat))``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import Meshcat
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.systems.framework import EventStatus, LeafSystem

from fst_drake.plant.builder import CarModel
from fst_drake.viewer.car_overlay import CarOverlay
from fst_drake.viewer.trail import ROOT as TRAIL_ROOT
from fst_drake.viewer.trail import draw_piece

PUBLISH_PERIOD_S = 1.0 / 32.0
TRAIL_PIECE_S = 0.25


class LiveOverlay(LeafSystem):
    """Publishes the car's non-body parts to Meshcat every ``period`` seconds of simulated time.

    Inputs: ``plant_state`` (the plant's [q, v]) and, optionally,
    ``tire_forces`` (the tire system's list of ExternallyAppliedSpatialForce).
    """

    def __init__(self, car: CarModel, meshcat: Meshcat, period: float = PUBLISH_PERIOD_S):
        super().__init__()
        self.set_name("live_overlay")
        self._car = car
        self._meshcat = meshcat
        self._overlay = CarOverlay(car, meshcat)
        self._overlay.add_objects(tire_forces=True)
        meshcat.Delete(TRAIL_ROOT)
        # The overlay poses a private plant context; the diagram's is read-only here.
        self._plant_context = car.plant.CreateDefaultContext()
        self._wheel_corner = {int(ci.wheel.index()): c for c, ci in car.corners.items()}
        self._trail: list[np.ndarray] = []
        self._trail_pieces = 0
        self._samples_per_piece = max(int(round(TRAIL_PIECE_S / period)), 1)
        nx = car.layout.nq + car.layout.nv
        self._state = self.DeclareVectorInputPort("plant_state", nx)
        self._forces = self.DeclareAbstractInputPort(
            "tire_forces", AbstractValue.Make([ExternallyAppliedSpatialForce()])
        )
        self.DeclarePeriodicPublishEvent(period, 0.0, self._publish)

    def _publish(self, context) -> EventStatus:
        x = self._state.Eval(context)
        plant, ctx = self._car.plant, self._plant_context
        plant.SetPositions(ctx, x[: self._car.layout.nq])
        self._overlay.send(ctx)
        if self._forces.HasValue(context):
            self._overlay.send_arrows(self._arrows(ctx, self._forces.Eval(context)))
        self._grow_trail(plant.CalcCenterOfMassPositionInWorld(ctx))
        return EventStatus.Succeeded()

    def _arrows(self, ctx, forces: list) -> dict:
        arrows = {}
        for f in forces:
            corner = self._wheel_corner.get(int(f.body_index))
            if corner is None:
                continue  # aero and any other force on a body that is not a wheel
            X_WB = self._car.plant.EvalBodyPoseInWorld(ctx, self._car.corners[corner].wheel)
            point = X_WB.multiply(f.p_BoBq_B)
            # Lateral axis in the road plane: the spin axis with its vertical part removed.
            y = X_WB.rotation().matrix()[:, 1].copy()
            y[2] = 0.0
            y /= max(float(np.linalg.norm(y)), 1e-9)
            arrows[corner] = self._overlay.arrow(
                self._overlay.outboard(corner, point, y), np.asarray(f.F_Bq_W.translational())
            )
        return arrows

    def _grow_trail(self, cg: np.ndarray) -> None:
        # Python-side memory in a publish handler, like the visualizer's own
        # bookkeeping: it only decides what to draw, never the simulation.
        self._trail.append(np.array(cg))
        m = self._samples_per_piece
        if len(self._trail) > m:
            seg = np.array(self._trail[: m + 1])
            if np.linalg.norm(seg[-1, :2] - seg[0, :2]) > 1e-3:
                draw_piece(self._meshcat, self._trail_pieces, seg)
                self._trail_pieces += 1
            self._trail = self._trail[m:]


def live_overlay_extra(meshcat: Meshcat) -> Callable:
    """An ``extra`` for :func:`fst_drake.assembly.car_diagram.build_car_diagram` that adds a LiveOverlay."""

    def extra(builder, car: CarModel, spatial: list) -> list:
        overlay = builder.AddSystem(LiveOverlay(car, meshcat))
        builder.Connect(car.plant.get_state_output_port(), overlay.GetInputPort("plant_state"))
        tire_ports = [port for port in spatial if port.get_system().get_name() == "tires"]  # separate systems
        if builder.HasSubsystemNamed("car_forces"):  # the whole car's force system draws its tire forces
            tire_ports.append(builder.GetSubsystemByName("car_forces").GetOutputPort("tire_spatial_forces"))
        if tire_ports:
            builder.Connect(tire_ports[0], overlay.GetInputPort("tire_forces"))
        return []  # no channels to log

    return extra
