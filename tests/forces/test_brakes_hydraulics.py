"""Brake torque capacity against a hand calculation from the YAML numbers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from fst_drake.forces.brakes import BrakeSystem, line_pressures, torque_capacities
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.brakes_def import BrakesDef, validate
from fst_drake.vehicle.yaml_io import load_typed, read_yaml
from tests.forces.forces_rigs import MODELS, car_layout, car_state


def hand_torques(pedal_N: float, raw: dict) -> tuple[float, float, float, float]:
    """Pedal -> balance bar -> master cylinders -> opposed pistons -> two pad faces, from the raw YAML."""
    bar = pedal_N * raw["pedal_ratio"]
    out = []
    for axle, share in (("front", raw["balance_front"]), ("rear", 1.0 - raw["balance_front"])):
        a = raw[axle]
        p = share * bar / (math.pi / 4 * a["master_cylinder_bore_m"] ** 2)
        clamp_per_pad = p * (math.pi / 4 * a["piston_diameter_m"] ** 2) * a["pistons_per_side"]
        out += [p, 2 * a["pad_friction"] * clamp_per_pad * a["effective_radius_m"]]
    return tuple(out)


@pytest.fixture(scope="module")
def brakes() -> BrakesDef:
    d = load_typed(MODELS / "brakes.yaml", BrakesDef)
    validate(d, "brakes.yaml")
    return d


@pytest.mark.parametrize("pedal", [0.0, 100.0, 400.0, 1000.0])
def test_capacity_equals_hand_calculation(brakes, pedal):
    raw = read_yaml(MODELS / "brakes.yaml")
    p_f, t_f, p_r, t_r = hand_torques(pedal, raw)
    assert line_pressures(pedal, brakes) == pytest.approx((p_f, p_r), rel=1e-12)
    assert torque_capacities(pedal, brakes) == pytest.approx((t_f, t_r), rel=1e-12)


def test_system_channels_match_hand_calculation_and_wheels_spinning_get_full_capacity(brakes):
    raw = read_yaml(MODELS / "brakes.yaml")
    lay = car_layout()
    sys = BrakeSystem(lay, brakes, 0.3, 1e-3)
    ctx = sys.CreateDefaultContext()
    x = car_state(vx=10.0, spin={c: 40.0 for c in CORNERS})  # rolling forward
    sys.GetInputPort("plant_state").FixValue(ctx, x)
    sys.GetInputPort("brake_pedal_N").FixValue(ctx, [500.0])
    Simulator(sys, ctx).Initialize()
    ch = dict(zip(sys.channel_names(), sys.GetOutputPort("channels").Eval(ctx)))
    p_f, t_f, p_r, t_r = hand_torques(500.0, raw)
    for c, p, t in (("fl", p_f, t_f), ("fr", p_f, t_f), ("rl", p_r, t_r), ("rr", p_r, t_r)):
        assert ch[f"{c}_brake_pressure_Pa"] == pytest.approx(p)
        assert ch[f"{c}_brake_capacity_Nm"] == pytest.approx(t)
        assert ch[f"{c}_brake_torque_Nm"] == pytest.approx(-t)  # sliding: full capacity against the spin
    assert sys.GetOutputPort("wheel_torques").Eval(ctx) == pytest.approx([-t_f, -t_f, -t_r, -t_r])
    tau = sys.GetOutputPort("generalized_force").Eval(ctx)
    assert tau.shape == (lay.nv,)
    expected = np.zeros(lay.nv)
    for c, t in (("fl", t_f), ("fr", t_f), ("rl", t_r), ("rr", t_r)):
        expected[lay.wheel_spin_vdof[c]] = -t
    assert tau == pytest.approx(expected)


def test_stick_parameters_respect_explicit_stability_limits(brakes):
    dt = 1e-3
    inertia = {"fl": 0.25, "fr": 0.25, "rl": 0.35, "rr": 0.35}
    sys = BrakeSystem(car_layout(), brakes, inertia, dt)
    for i, c in enumerate(CORNERS):
        a = sys.stiffness[i] * dt**2 / inertia[c]
        b = sys.damping[i] * dt / inertia[c]
        # Symplectic-Euler spring-damper stability: b < 2 and a + 2 b < 4.
        assert b < 2.0 and a + 2.0 * b < 4.0
        # Margin: still stable for a wheel of half the inertia.
        assert 2 * a + 4 * b < 4.0 and 2 * b < 2.0
