"""The aero map: its design point is the constant coefficients; between points it interpolates."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from fst_drake.errors import InputError
from fst_drake.forces.aero import AeroSystem, aero_loads
from fst_drake.vehicle.aero_def import AeroMapDef, validate_map
from fst_drake.vehicle.aero_map import bilinear, map_coefficients
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import REPO
from tests.forces.forces_rigs import car_layout, car_state

EV4WD = REPO / "models" / "ev4wd"


@pytest.fixture(scope="module")
def car():
    return load_vehicle(EV4WD)


def _axles(v):
    return float(v.front.hardpoints.wheel_center[0]), float(v.rear.hardpoints.wheel_center[0])


def test_the_map_at_design_ride_height_gives_the_constant_coefficients(car):
    aero = car.aero
    assert aero.map is not None
    constant = copy.deepcopy(aero)
    constant.map = None
    speed = 25.0
    x = car_state(vx=speed)  # the chassis at its design pose: design ride height, no pitch
    with_map = aero_loads(_chassis(x), aero, _axles(car))
    plain = aero_loads(_chassis(x), constant, _axles(car))
    q = 0.5 * aero.air_density_kgpm3 * speed**2
    # By hand: 0.5 rho v^2 C A with the file's constants.
    assert plain.downforce_N == pytest.approx(q * aero.cla_m2, rel=1e-12)
    assert with_map.downforce_N == pytest.approx(plain.downforce_N, rel=1e-9)
    assert with_map.drag_N == pytest.approx(plain.drag_N, rel=1e-9)
    assert with_map.ride_height_m == pytest.approx(aero.map.design_ride_height_m, abs=1e-12)
    # The balance: the map's front share puts the force within 1 mm of the reference point.
    assert with_map.point_x_m == pytest.approx(aero.reference_point[0], abs=1e-3)


def _chassis(x):
    from fst_drake.plant.chassis_state import ChassisIndex, read_chassis

    return read_chassis(x, ChassisIndex.from_layout(car_layout()))


def test_bilinear_reproduces_a_plane_and_holds_at_the_edges():
    xs, ys = [0.01, 0.02, 0.035, 0.05], [0.02, 0.04, 0.06]

    def plane(a, b):
        return 3.0 - 10.0 * a + 4.0 * b

    table = [[plane(a, b) for b in ys] for a in xs]
    rng = np.random.default_rng(17)
    for a, b in rng.uniform([0.01, 0.02], [0.05, 0.06], size=(20, 2)):
        assert bilinear(xs, ys, table, a, b) == pytest.approx(plane(a, b), abs=1e-12)
    # Outside the grid the map holds its edge value (no extrapolation).
    assert bilinear(xs, ys, table, 0.0, 0.03) == pytest.approx(plane(0.01, 0.03))
    assert bilinear(xs, ys, table, 0.09, 0.10) == pytest.approx(plane(0.05, 0.06))


def test_a_lower_nose_reads_the_map_at_the_lower_front_ride_height(car):
    # Pitch the chassis nose down by 5 mm over the wheelbase about the rear
    # axle: the front reference plane is then 5 mm lower, the rear unchanged.
    x_f, x_r = _axles(car)
    pitch = math.atan(0.005 / (x_f - x_r))
    x = car_state(vx=20.0, pitch=pitch, pos=(0.0, 0.0, -0.005))
    # car_state pitches about the chassis origin (at the front axle): lower the
    # origin 5 mm so that the rear, 1.575 m behind, rises back to zero.
    loads = aero_loads(_chassis(x), car.aero, (x_f, x_r))
    hf, hr = car.aero.map.design_ride_height_m
    assert loads.ride_height_m[0] == pytest.approx(hf - 0.005, abs=2e-5)
    assert loads.ride_height_m[1] == pytest.approx(hr, abs=2e-5)
    cla, cda, share = map_coefficients(car.aero.map, *loads.ride_height_m)
    q = 0.5 * car.aero.air_density_kgpm3 * 20.0**2
    assert loads.downforce_N == pytest.approx(q * cla, rel=1e-9)
    assert cla > car.aero.cla_m2  # the undertray works harder nearer the road (aero.yaml)
    assert share > 0.47  # and the balance moves forward


def test_the_system_applies_the_force_at_the_map_balance(car):
    x_f, x_r = _axles(car)
    sys = AeroSystem(car_layout(chassis_body=3), car.aero, x_f, x_r)
    ctx = sys.CreateDefaultContext()
    sys.GetInputPort("plant_state").FixValue(ctx, car_state(vx=20.0, pos=(0.0, 0.0, -0.005)))
    sys.ExecuteInitializationEvents(ctx)
    (f,) = sys.GetOutputPort("spatial_forces").Eval(ctx)
    ch = dict(zip(sys.channel_names(), sys.GetOutputPort("channels").Eval(ctx)))
    hf, hr = car.aero.map.design_ride_height_m
    cla, _, share = map_coefficients(car.aero.map, hf - 0.005, hr - 0.005)
    down = 0.5 * car.aero.air_density_kgpm3 * 400.0 * cla
    assert ch["aero_front_ride_height_m"] == pytest.approx(hf - 0.005, abs=1e-9)
    assert ch["aero_downforce_front_N"] == pytest.approx(share * down, rel=1e-9)
    assert f.p_BoBq_B[0] == pytest.approx(x_r + share * (x_f - x_r), abs=1e-12)


def test_a_map_whose_design_point_disagrees_with_the_constants_is_refused(car):
    bad = copy.deepcopy(car.aero)
    bad.cla_m2 = 3.0
    with pytest.raises(InputError, match="cla_m2: expected the map's design-point value 3.6"):
        validate_map(bad, "aero.yaml", *_axles(car))
    ragged = copy.deepcopy(car.aero)
    ragged.map = AeroMapDef(
        design_ride_height_m=[0.03, 0.04],
        front_ride_height_m=[0.02, 0.04],
        rear_ride_height_m=[0.03, 0.05],
        cla_m2=[[3.6, 3.6]],
        cda_m2=[[1.3, 1.3]] * 2,
        front_share=[[0.47, 0.47]] * 2,
    )
    with pytest.raises(InputError, match="map.cla_m2: expected 2 rows"):
        validate_map(ragged, "aero.yaml", *_axles(car))
