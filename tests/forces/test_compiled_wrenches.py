"""The compiled aero and driveshaft-reaction sums give the Python versions' numbers, bit for bit.

Independent reference: ``_WholeCarCore._add_aero`` and
:func:`fst_drake.forces.drive_reaction.add_reaction` (Python floats), themselves
held to the separate Drake systems by ``tests/forces/test_whole_car.py``; here on
random, not normalised quaternions (the plant keeps them only nearly unit) and
random forces and torques. A balance too: the reaction moves torque between
bodies, so it adds nothing in total about the spin axes.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("numba")
from fst_drake.tires.compiled import numba_available  # noqa: E402

if not numba_available():
    pytest.skip("FST_DRAKE_NUMBA=0: the Python sums are the only ones", allow_module_level=True)

from fst_drake.forces.compiled_wrenches import compiled_aero, compiled_reaction  # noqa: E402
from fst_drake.forces.drive_reaction import add_reaction  # noqa: E402
from fst_drake.forces.whole_car import _WholeCarCore  # noqa: E402


def test_compiled_aero_equals_python():
    kernel = compiled_aero()
    assert kernel is not None
    rng = np.random.default_rng(5)
    q, w0, nv = 3, 2, 12
    for _ in range(300):
        x = rng.normal(size=20)
        aero = rng.normal(size=9) * 300.0
        py, pz = rng.normal(size=2)
        tau_py = list(rng.normal(size=nv))
        tau_nb = np.array(tau_py)

        class _Point:  # the two attributes _add_aero reads
            _chassis_q, _chassis_w0, _aero_point = q, w0, (0.0, float(py), float(pz))

        _WholeCarCore._add_aero(_Point, x.tolist(), aero.tolist(), tau_py)
        kernel(x, aero, tau_nb, q, w0, float(py), float(pz))
        assert tau_nb.tolist() == tau_py


def test_compiled_reaction_equals_python_and_moves_torque_only():
    kernel = compiled_reaction()
    assert kernel is not None
    rng = np.random.default_rng(6)
    nv, c0 = 30, 0
    rows = [(4, tuple(rng.normal(size=3)), 6), (12, tuple(rng.normal(size=3)), 18)]
    arrays = (
        np.array([r[0] for r in rows], dtype=np.int64),
        np.array([r[1] for r in rows]),
        np.array([r[2] for r in rows], dtype=np.int64),
        c0,
    )
    for _ in range(300):
        x = rng.normal(size=40)
        torques = rng.normal(size=2) * 500.0
        tau_py = [0.0] * nv
        tau_nb = np.zeros(nv)
        add_reaction(tau_py, x.tolist(), rows, torques.tolist(), c0)
        kernel(x, torques, tau_nb, *arrays)
        assert tau_nb.tolist() == tau_py
        # what the uprights gain the chassis loses
        ups = tau_nb[6:9] + tau_nb[18:21]
        assert np.allclose(ups, -tau_nb[0:3], rtol=0, atol=1e-9 * max(1.0, np.abs(ups).max()))
