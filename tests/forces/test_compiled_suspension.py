"""The numba-compiled suspension gives the Python model's numbers: rocker torques and channels.

Independent reference: :class:`SuspensionModel` (the coilovers, bars and heave
springs in Python, itself held to the plant's statics by tests/plant), on the
same random states: rocker angles of 0.15 rad spread (into the bump stops and
past the droop travel) and rates of 3 rad/s (both branches of every damper
curve), for both built-in cars (the ev4wd has a heave spring).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

pytest.importorskip("numba")

from fst_drake.forces.compiled_suspension import compile_suspension  # noqa: E402
from fst_drake.forces.suspension import SuspensionModel  # noqa: E402
from fst_drake.plant.builder import build_car  # noqa: E402
from fst_drake.plant.layout import CORNERS  # noqa: E402
from fst_drake.vehicle.vehicle import load_vehicle  # noqa: E402

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("car_name", ["fst05e", "ev4wd"])
def test_compiled_suspension_equals_the_python_model(car_name):
    car = build_car(DiagramBuilder(), load_vehicle(REPO / "models" / car_name), time_step=0.002)
    model = SuspensionModel(car)
    compiled = compile_suspension(model)
    assert compiled is not None
    lay = car.layout
    rng = np.random.default_rng(3)
    names = model.channel_names()
    stops = 0
    for _ in range(500):
        x = np.zeros(lay.nq + lay.nv)
        for c in CORNERS:
            x[lay.rocker_q[c]] = rng.normal(0.0, 0.15)
            x[lay.rocker_v[c]] = rng.normal(0.0, 3.0)
        want_tau, got_tau = np.zeros(lay.nv), np.zeros(lay.nv)
        want = model.evaluate(x.tolist(), want_tau)
        compiled.evaluate(x, got_tau)
        np.testing.assert_array_equal(got_tau, want_tau)
        np.testing.assert_array_equal(compiled.channels, np.array(want))
        stops += sum(1 for n, v in zip(names, want) if n.endswith("bumpstop_N") and v != 0.0)
    assert stops > 100  # the stops were reached, both ways
    assert any(n.endswith("heave_spring_N") for n in names) == (car_name == "ev4wd")
