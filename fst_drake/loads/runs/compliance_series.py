"""The camber and toe the link compliance accounts for, over a run.

A run's camber and toe channels mix everything: steering, ride and roll
kinematics, and (on the compliant car) the links' stretch. The stretch part
alone follows from the recorded link forces: ``stretch = F / k`` for each link
(its tube, bonds and fittings in series), then the upright's small motion from
``J dX = dL`` with the link lines where the plant had them at that sample
(:mod:`fst_drake.loads.mechanics.deformation`). On a compliant run this is what the
compliance did; on a rigid run, what it would have done under those loads.
The steering column's twist is left out: it is in both plants.
"""

from __future__ import annotations

import numpy as np

from fst_drake.loads.mechanics.deformation import corner_deflection, corner_stiffnesses
from fst_drake.loads.mechanics.pose import PoseReader
from fst_drake.events.run_folder import RunFolder
from fst_drake.plant.geometry import link_columns
from fst_drake.plant.geometry import LINK_NAMES, all_corners
from fst_drake.plant.layout import CORNERS


def compliance_angles(run: RunFolder, every: int = 5) -> dict[str, np.ndarray]:
    """``{c}_compliance_camber_rad`` and ``{c}_compliance_toe_rad`` at every sample (computed on
    every ``every``-th sample and interpolated between)."""
    reader = PoseReader(run.car)
    geo = all_corners(run.vehicle)
    k = {c: np.array([corner_stiffnesses(run.vehicle, geo[c])[n].total for n in LINK_NAMES]) for c in CORNERS}
    n = len(run.time)
    idx = np.unique(np.concatenate([np.arange(0, n, max(1, every)), [n - 1]])) if n else np.zeros(0, int)
    out = {f"{c}_compliance_{q}_rad": np.empty(len(idx)) for c in CORNERS for q in ("camber", "toe")}
    for i, s in enumerate(idx):
        row = run.row(int(s))
        poses = reader.corners(run.states[int(s)], row)
        for c in CORNERS:
            F = np.array([row[ch] for ch in link_columns(c)])
            d = corner_deflection(geo[c], poses[c].lines, F / k[c], R_wheel=poses[c].R_wheel)
            out[f"{c}_compliance_camber_rad"][i] = d.camber_change_rad
            out[f"{c}_compliance_toe_rad"][i] = d.toe_change_rad
    t = run.time
    return {name: np.interp(t, t[idx], v) for name, v in out.items()}
