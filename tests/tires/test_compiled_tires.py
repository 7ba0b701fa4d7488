"""The numba-compiled tires give the Python tire path's numbers: forces, channels, deflections.

Independent reference: the whole-car force system's Python tire path
(:meth:`TireSet.evaluate`, the formula specialised and run by CPython, and the
wrench mapping in :mod:`fst_drake.forces.whole_car`), itself held equal to the
separate TireSystem on the plant's body poses by tests/forces/test_whole_car.py.
Both run on the same plant states: the settled car at speed with random
velocity disturbances and deflections (every slip, rolling and braking), down
to a crawl below VXLOW (the low-speed blend and damping), one wheel lifted
off the road, for both built-in cars (two different tire files).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from pydrake.systems.framework import BasicVector

pytest.importorskip("numba")

from fst_drake.assembly.car_diagram import build_car_diagram  # noqa: E402
from fst_drake.events.initial import place, settled_state  # noqa: E402
from fst_drake.plant.layout import CORNERS  # noqa: E402
from fst_drake.vehicle.vehicle import load_vehicle  # noqa: E402

DT = 0.002
REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module", params=["fst05e", "ev4wd"])
def car_forces(request):
    vehicle = load_vehicle(REPO / "models" / request.param)
    cd = build_car_diagram(vehicle, time_step=DT)
    forces = cd.systems["car_forces"].core  # the whole-car system's computation
    assert forces._compiled is not None  # the compiled path applies on the flat road
    ctx = cd.diagram.CreateDefaultContext()
    return cd, forces, ctx, settled_state(vehicle, True, DT)


def _parts(forces, step):
    """The step vector's parts by name."""
    out, a = {}, 0
    for name, size in forces.parts():
        out[name] = step[a : a + size]
        a += size
    return out


def _both(forces, fctx):
    """The step (compiled, then the Python path) at the context's state and held memory."""
    compiled = forces._compiled
    a, b = BasicVector(forces._n_step), BasicVector(forces._n_step)
    forces._calc_step(fctx, a)
    forces._compiled = None
    try:
        forces._calc_step(fctx, b)
    finally:
        forces._compiled = compiled
    return _parts(forces, a.get_value().copy()), _parts(forces, b.get_value().copy())


@pytest.mark.parametrize("speed", [15.0, 3.0, 0.4, 0.0])
def test_compiled_tires_equal_the_python_path(car_forces, speed):
    cd, forces, ctx, settled = car_forces
    lay = cd.car.layout
    rng = np.random.default_rng(int(speed * 10) + 7)
    fctx = forces.GetMyContextFromRoot(ctx)
    pctx = cd.plant.GetMyContextFromRoot(ctx)
    for trial in range(5):
        x = place(settled, cd.car, speed=speed)
        x[lay.nq :] += rng.normal(0.0, 0.5 if speed > 1.0 else 0.05, lay.nv)
        if trial == 4:  # the front-left wheel lifted clear of the road
            x[lay.upright_q["fl"] + 6] += 0.05
        cd.plant.SetPositionsAndVelocities(pctx, x)
        hold = cd.systems["car_forces"].GetSubsystemByName("car_forces_memory")
        hctx = hold.GetMyContextFromRoot(ctx)
        memory = np.concatenate(([1.0], forces._default))  # the hold's flag set: this memory is used
        defl = np.zeros(20)
        defl[:16] = rng.normal(0.0, 2e-3, 16)
        defl[2:16:4] = rng.normal(0.0, 500.0, 4)  # the last Fx, Fy (they soften the tire through Q_FCX/Q_FCY)
        defl[3:16:4] = rng.normal(0.0, 500.0, 4)
        memory[1:21] = defl  # the tire deflections and brake anchors lead the force system's memory
        hctx.SetDiscreteState(memory)
        got, want = _both(forces, fctx)
        tire_ch = dict(zip(forces._tires.channel_names(), want["tire_channels"]))
        if trial == 4:
            assert tire_ch["fl_Fz_N"] == 0.0 and tire_ch["fr_Fz_N"] > 100.0
        else:
            assert all(tire_ch[f"{c}_Fz_N"] > 100.0 for c in CORNERS)
        for i, what in (
            ("generalized_force", "generalized force"),
            ("tire_channels", "tire channels"),
            ("next_memory", "next deflections"),
        ):
            scale = max(1.0, float(np.max(np.abs(np.nan_to_num(np.asarray(want[i], dtype=float))))))
            np.testing.assert_allclose(
                np.asarray(got[i], dtype=float),
                np.asarray(want[i], dtype=float),
                rtol=0.0,
                atol=1e-12 * scale,
                err_msg=what,
            )
