"""The tire wrench on each wheel in world axes, rebuilt from a run's channels.

The tire channels are in the tire's ISO-W axes at the contact point; the
conversion back to world axes is the tire package's own
(:func:`fst_drake.tires.axes.contact_frame`, ``to_world``), applied at the
wheel pose of the same state.
"""

from __future__ import annotations

import numpy as np

from fst_drake.plant.layout import CORNERS
from fst_drake.tires.axes import contact_frame
from fst_drake.tires.road import FlatRoad


def tire_wrenches(car, x: np.ndarray, channels: dict[str, float], road=None, context=None) -> dict[str, tuple]:
    """``{corner: (p_W, F_W, M_W)}``: contact point, force, moment about it, for the
    tire forces in ``channels`` (one row: ``{c}_Fx_N`` ... ``{c}_My_Nm``) at state ``x``.
    ``context``: a plant context to reuse (making one costs more than the rest)."""
    road = road or FlatRoad()
    plant = car.plant
    ctx = plant.CreateDefaultContext() if context is None else context
    plant.SetPositionsAndVelocities(ctx, x)
    out = {}
    for c in CORNERS:
        body = car.corners[c].wheel
        X = plant.EvalBodyPoseInWorld(ctx, body).GetAsMatrix34()
        V = plant.EvalBodySpatialVelocityInWorld(ctx, body).get_coeffs()
        cf = contact_frame([list(r) for r in X], list(V), road)
        if cf is None:
            out[c] = (np.zeros(3), np.zeros(3), np.zeros(3))
            continue
        F = cf.to_world(channels[f"{c}_Fx_N"], channels[f"{c}_Fy_N"], channels[f"{c}_Fz_N"])
        M = cf.to_world(channels[f"{c}_Mx_Nm"], channels[f"{c}_My_Nm"], channels[f"{c}_Mz_Nm"])
        out[c] = (np.array(cf.point), np.array(F), np.array(M))
    return out


def tire_wrenches_many(car, states: np.ndarray, rows: np.ndarray, names: list[str], road=None) -> dict[str, tuple]:
    """:func:`tire_wrenches` at every row of ``states`` with the tire channel ``rows`` (columns
    ``names``): ``{corner: (p_W, F_W, M_W)}``, each (n, 3)."""
    ctx = car.plant.CreateDefaultContext()
    n = len(states)
    out = {c: (np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3))) for c in CORNERS}
    for i in range(n):
        for c, wc in tire_wrenches(car, states[i], dict(zip(names, rows[i])), road, context=ctx).items():
            for arr, v in zip(out[c], wc):
                arr[i] = v
    return out
