"""Where a wheel touches the road at design, and the tire's axes there.

The quasi-static method puts the tire forces at the contact patch of the wheel
at design ride height on flat ground (vehicle coordinates: the road is z = 0).
The point and axes come from the tire package's own
:func:`~fst_drake.tires.axes.contact_frame` so they are the ones the simulation
uses: with camber the patch sits a little outboard of the wheel centre.
"""

from __future__ import annotations

import numpy as np

from fst_drake.plant.geometry import CornerGeometry
from fst_drake.tires.axes import ContactFrame, contact_frame
from fst_drake.tires.road import FlatRoad


def design_contact_frame(vehicle, g: CornerGeometry) -> ContactFrame:
    """ISO-W axes at the corner's contact point at design (vehicle coordinates)."""
    X = np.hstack([g.R_wheel, np.asarray(g.wheel_center, float).reshape(3, 1)])
    cf = contact_frame([list(r) for r in X], [0.0] * 6, FlatRoad())
    if cf is None:  # a wheel centre below the road: a broken vehicle file
        raise ValueError(f"the {g.corner} wheel does not reach the road at design")
    return cf


def design_contact_point(vehicle, g: CornerGeometry) -> np.ndarray:
    return np.array(design_contact_frame(vehicle, g).point, float)
