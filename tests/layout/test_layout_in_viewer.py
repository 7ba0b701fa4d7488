"""The layout's choices drawn: hub motors on the uprights, the heave spring between the rockers."""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.geometry import Meshcat, MeshcatParams, Role
from pydrake.systems.framework import DiagramBuilder

from fst_drake.plant.builder import build_car
from fst_drake.vehicle.vehicle import load_vehicle
from fst_drake.viewer.car_overlay import CarOverlay
from tests.conftest import CAR, REPO


def _visual_names(car) -> set[str]:
    inspector = car.scene_graph.model_inspector()
    return {inspector.GetName(g) for g in inspector.GetAllGeometryIds(Role.kIllustration)}


@pytest.fixture(scope="module")
def ev4wd():
    return build_car(DiagramBuilder(), load_vehicle(REPO / "models" / "ev4wd"), visuals=True)


def test_hub_motors_are_drawn_on_the_uprights_of_the_hub_car_only(ev4wd):
    names = _visual_names(ev4wd)
    for c in ("fl", "fr", "rl", "rr"):
        assert any(n.endswith(f"{c}_hub_motor") for n in names)
    fst05e = build_car(DiagramBuilder(), load_vehicle(CAR), visuals=True)
    assert not any("hub_motor" in n for n in _visual_names(fst05e))


def test_the_heave_spring_is_drawn_between_the_front_rockers(ev4wd):
    meshcat = Meshcat(MeshcatParams(host="localhost"))
    overlay = CarOverlay(ev4wd, meshcat)
    assert overlay.heave_axles() == {"front": ("fl", "fr")}
    overlay.add_objects(tire_forces=False)
    ctx = ev4wd.plant.CreateDefaultContext()
    X = overlay.placements(ctx)
    path = f"{overlay.prefix}/heave/front/spring"
    assert path in X and f"{overlay.prefix}/heave/rear/spring" not in X
    # At design the chassis is at the origin: the spring sits midway between
    # the two rockers' coilover eyes, along the line joining them (the y axis).
    eye = np.asarray(load_vehicle(REPO / "models" / "ev4wd").front.hardpoints.coilover_rocker)
    np.testing.assert_allclose(X[path].translation(), [eye[0], 0.0, eye[2]], atol=1e-12)
    np.testing.assert_allclose(np.abs(X[path].rotation().matrix()[:, 2]), [0.0, 1.0, 0.0], atol=1e-12)
