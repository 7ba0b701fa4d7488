"""The kinematic solve is the simulated plant's own mechanism: same pose, same pad loads.

The kinematic tests pose the rigid car by Newton's method and get the pad
loads by virtual work; the compliance tests simulate the SAP plant to rest.
Held at the same pad heights, the simulated rigid plant must come to rest in
the pose the solver found, carrying the loads virtual work predicts.
"""

from __future__ import annotations

import copy
import math

import pytest

from fst_drake.kc.compliance_tests import ComplianceRig
from fst_drake.kc.kinematic_tests import KinematicRig
from fst_drake.plant.mechanism import rigid_car
from fst_drake.plant.wheel_measures import camber_toe
from fst_drake.vehicle.vehicle import load_vehicle

# Left wheels up, right wheels down, by different amounts: springs and bars both work.
TRAVEL = {"fl": 0.012, "fr": -0.006, "rl": 0.010, "rr": -0.004}


def test_simulated_rigid_plant_rests_where_the_solver_poses_it(car_dir):
    vehicle = copy.deepcopy(load_vehicle(car_dir))
    # A rigid column: the solver turns the pinion exactly with the steering wheel.
    vehicle.steering.column_other_stiffness = 1e12
    vehicle.steering.shaft.shear_modulus *= 1e6
    kin = KinematicRig(rigid_car(vehicle))
    pads = {c: kin.z0[c] + dz for c, dz in TRAVEL.items()}
    row = kin.point("check", pads)

    sim = ComplianceRig(vehicle, pads, compliant=False)
    sim.hold({})
    for c in TRAVEL:
        w = sim.rig.wheel(c)
        assert w.contact[2] == pytest.approx(pads[c], abs=3e-6)
        # SAP's near-rigid links still give a little under ~1.5 kN: micrometres.
        assert w.contact[0] == pytest.approx(row[f"{c}_contact_x_m"], abs=2e-6)
        assert w.contact[1] == pytest.approx(row[f"{c}_contact_y_m"], abs=2e-6)
        camber, toe = camber_toe(w)
        assert math.degrees(camber) == pytest.approx(row[f"{c}_camber_deg"], abs=1e-3)
        assert math.degrees(toe) == pytest.approx(row[f"{c}_toe_deg"], abs=1e-3)
        fz = sim.rig.pad_loads()[c]["f_patch"][2]
        assert fz == pytest.approx(row[f"{c}_pad_fz_N"], abs=0.5)
