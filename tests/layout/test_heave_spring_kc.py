"""The heave spring on the K&C rig: it stiffens heave by what its geometry says, and roll not at all.

Independent reasoning: the heave spring's travel is ``r (d_l + d_r) / 2`` with
``d`` each coilover's compression; in parallel bump of ``z`` at both wheels
``d = MR z`` (MR the installation ratio the rig measures), so the spring stores
``k (r MR z)^2 / 2`` and adds ``k r^2 MR^2 / 2`` to each wheel's rate; its
preload ``P`` adds ``P r / 2 dMR/dz`` more where the installation ratio changes
with travel. In roll the two compressions cancel: its rate adds nothing, and
its preload only the rising installation ratio's ``P r MR' t^2 / 4`` per radian
(one wheel's ratio grows as the other's falls), a fraction of a percent.
"""

from __future__ import annotations

import copy
import math

import pytest

from fst_drake.kc.kinematic_tests import KinematicRig
from fst_drake.kc.run import rigid_car
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import REPO

EV4WD = REPO / "models" / "ev4wd"
DZ = 0.0025  # m of parallel bump either side of design
ROLL_DEG = 0.5


def _rates(vehicle) -> dict:
    rig = KinematicRig(rigid_car(vehicle))
    up = rig.point("bump", {c: z + DZ for c, z in rig.z0.items()})
    rig.solver.reset()
    down = rig.point("bump", {c: z - DZ for c, z in rig.z0.items()})
    rolls = []
    for phi in (ROLL_DEG, -ROLL_DEG):
        rig.solver.reset()
        pads = {}
        for (l, r), axle in ((("fl", "fr"), "front"), (("rl", "rr"), "rear")):
            h = 0.5 * rig.design_track[axle] * math.tan(math.radians(phi))
            pads[l], pads[r] = rig.z0[l] + h, rig.z0[r] - h
        rolls.append(rig.point("roll", pads))
    out = {}
    for axle in ("front", "rear"):
        c = "fl" if axle == "front" else "rl"
        out[f"{axle}_wheel_rate"] = (up[f"{c}_pad_fz_N"] - down[f"{c}_pad_fz_N"]) / (2 * DZ)
        out[f"{axle}_motion_ratio"] = 0.5 * (up[f"{c}_motion_ratio"] + down[f"{c}_motion_ratio"])
        out[f"{axle}_motion_ratio_slope"] = (up[f"{c}_motion_ratio"] - down[f"{c}_motion_ratio"]) / (2 * DZ)
        out[f"{axle}_track"] = rig.design_track[axle]
        out[f"{axle}_roll_stiffness"] = (rolls[0][f"{axle}_roll_moment_Nm"] - rolls[1][f"{axle}_roll_moment_Nm"]) / (
            rolls[0][f"{axle}_roll_deg"] - rolls[1][f"{axle}_roll_deg"]
        )
    return out


@pytest.fixture(scope="module")
def both():
    with_heave = load_vehicle(EV4WD)
    assert with_heave.front.has_heave_spring and not with_heave.rear.has_heave_spring
    without = copy.copy(with_heave)
    without.front = copy.deepcopy(with_heave.front)
    without.front.heave_spring = None
    return with_heave.front.heave_spring, _rates(with_heave), _rates(without)


def test_the_heave_spring_adds_its_geometric_rate_in_parallel_bump(both):
    hs, w, wo = both
    mr, r = w["front_motion_ratio"], hs.motion_ratio
    added = hs.rate * (r * mr) ** 2 / 2.0 + hs.preload * r / 2.0 * w["front_motion_ratio_slope"]
    assert added > 5000.0  # a real change: several N/mm per wheel
    assert w["front_wheel_rate"] - wo["front_wheel_rate"] == pytest.approx(added, rel=0.03)
    # The rear has no heave spring: its rate is untouched.
    assert w["rear_wheel_rate"] == pytest.approx(wo["rear_wheel_rate"], rel=1e-9)


def test_the_heave_spring_leaves_the_roll_stiffness_alone(both):
    hs, w, wo = both
    assert w["front_roll_stiffness"] > 100.0
    t = w["front_track"]
    preload_term = hs.preload * hs.motion_ratio * w["front_motion_ratio_slope"] * t * t / 4.0 * math.pi / 180.0
    change = w["front_roll_stiffness"] - wo["front_roll_stiffness"]
    # What a heave spring of this rate would add if it acted like a pair of
    # coilovers: k r^2 MR^2 / 2 per wheel, times t^2 / 2 per radian. Nothing of it shows.
    as_coilovers = hs.rate * (hs.motion_ratio * w["front_motion_ratio"]) ** 2 / 2.0 * t * t / 2.0 * math.pi / 180.0
    assert abs(change) < 0.05 * as_coilovers
    assert change == pytest.approx(preload_term, rel=0.15)
    assert abs(change) < 0.01 * w["front_roll_stiffness"]
    assert w["rear_roll_stiffness"] == pytest.approx(wo["rear_roll_stiffness"], rel=1e-9)


@pytest.mark.slow  # the K&C rig's kinematic programme on a whole car
def test_the_rig_summary_shows_the_hub_motors_and_the_heave_spring():
    from fst_drake.kc.check import CHECK_PROGRAMME
    from fst_drake.kc.kinematic_tests import run_kinematics
    from fst_drake.kc.summary import kinematic_summary

    v = load_vehicle(EV4WD)
    rows, extras = run_kinematics(rigid_car(v), CHECK_PROGRAMME)
    s, assumptions = kinematic_summary(rows, extras, v)
    for axle in ("front", "rear"):
        # upright 2.5 + hub motor and gear 4.6 + wheel 4.5 (suspension and powertrain files)
        assert s[f"unsprung_mass_{axle}_kg"] == pytest.approx(11.6)
        assert s[f"hub_motor_mass_{axle}_kg"] == pytest.approx(4.6)
    hs = v.front.heave_spring
    assert s["heave_spring_wheel_rate_front_N_per_mm"] == pytest.approx(
        hs.rate * (hs.motion_ratio * s["motion_ratio_front"]) ** 2 / 2.0 / 1000.0
    )
    assert "heave_spring_wheel_rate_rear_N_per_mm" not in s
    assert assumptions["rods"] == {"front": "pushrod", "rear": "pullrod"}
    assert "hub motors" in assumptions["drive"]
