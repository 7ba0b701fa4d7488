"""Compliance steer on the simulated rig: linear in the load, smaller with stiffer links, ~0 when rigid."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import yaml

from fst_drake.kc.compliance_tests import ComplianceProgramme
from fst_drake.kc.kinematic_tests import KinematicProgramme
from fst_drake.kc.rows import columns_of
from fst_drake.kc.run import run_rig
from fst_drake.vehicle.vehicle import load_vehicle
from tests.kc.cars import set_values

LINKS = ("upper_front", "upper_rear", "lower_front", "lower_rear", "steer", "pushrod")
# A small kinematic programme (the design point is all the compliance tests need from it).
KIN = KinematicProgramme(bump_m=(-0.005, 0.0, 0.005), roll_deg=(-0.5, 0.0, 0.5), steer_points=2)
LATERAL = ComplianceProgramme(lateral_N=(750.0, 1500.0, -750.0, -1500.0), tests=("lateral",))


def _lateral(folder, compliant_links: bool = True):
    res = run_rig(load_vehicle(folder), KIN, LATERAL, compliant_links=compliant_links)
    return res.summary, columns_of(res.rows, "lateral")


def _stiff_column(folder) -> None:
    """Make the steering column (shaft and joints) practically rigid."""
    set_values(folder, "steering.yaml", {"column_other_stiffness": 1.0e12, "shaft.shear_modulus": 8.0e16})


def _stiffer_links(folder, factor: float) -> None:
    """Stiffer end fittings and thicker tubes on every link of both axles.

    The carbon tube's wall is its laminate's thickness, so the thicker wall
    comes with more plies: six more axial plies, 13 instead of 7 (x 1.86, the
    wall x 1.8)."""
    mats = yaml.safe_load((folder / "materials.yaml").read_text())
    mats["materials"]["cfrp_tube"]["laminate"]["ply_angles_deg"] = [0, 45, -45, 0, -45, 45, 0, 0, 0, 0, 0, 0, 0]
    (folder / "materials.yaml").write_text(yaml.safe_dump(mats))
    for axle in ("front", "rear"):
        file = f"suspension_{axle}.yaml"
        doc = yaml.safe_load((folder / file).read_text())
        values = {}
        for link in LINKS:
            ldef = doc["links"][link]
            values[f"links.{link}.end_fitting_stiffness"] = float(ldef["end_fitting_stiffness"]) * factor
            values[f"links.{link}.wall"] = float(ldef["wall"]) * 1.8
        set_values(folder, file, values)


@pytest.mark.slow
def test_compliance_steer_is_linear_in_the_lateral_force(car_dir):
    s, lat = _lateral(car_dir)
    f = lat["fy_input_N"]
    assert list(f) == [-1500.0, -750.0, 0.0, 750.0, 1500.0]
    for c in ("fl", "fr", "rl", "rr"):
        steer = lat[f"{c}_steer_change_deg"]
        camber = lat[f"{c}_camber_change_deg"]
        assert abs(steer[-1]) > 0.05  # the car is compliant: the test could fail
        # Twice the force, twice the steer; and the opposite force, the opposite steer.
        assert steer[4] == pytest.approx(2.0 * steer[3], rel=0.02)
        assert steer[0] == pytest.approx(2.0 * steer[1], rel=0.02)
        assert steer[0] == pytest.approx(-steer[4], rel=0.03)
        fit = np.polyfit(f, steer, 1)
        assert np.max(np.abs(np.polyval(fit, f) - steer)) < 0.01 * np.ptp(steer)
        assert camber[4] == pytest.approx(2.0 * camber[3], rel=0.02)
    # Mirror symmetry: the axle figures are the left and right wheels alike.
    assert lat["fl_steer_change_deg"][4] == pytest.approx(lat["fr_steer_change_deg"][4], rel=0.03)
    assert s["lateral_stiffness_front_N_per_mm"] > 0 and s["lateral_stiffness_rear_N_per_mm"] > 0


@pytest.mark.slow
def test_stiffer_links_steer_less_and_rigid_links_not_at_all(car_dir, tmp_path):
    _stiff_column(car_dir)  # so that the links are the only compliance left
    base, _ = _lateral(car_dir)
    stiff_dir = tmp_path / "stiffer"
    shutil.copytree(car_dir, stiff_dir)
    _stiffer_links(stiff_dir, 10.0)
    stiff, _ = _lateral(stiff_dir)
    rigid, _ = _lateral(car_dir, compliant_links=False)
    for axle in ("front", "rear"):
        k = f"compliance_steer_{axle}_deg_per_kN"
        assert abs(base[k]) > 0.03
        assert abs(stiff[k]) < 0.5 * abs(base[k])
        assert abs(rigid[k]) < 0.02 * abs(base[k])
        kc = f"compliance_camber_{axle}_deg_per_kN"
        assert abs(stiff[kc]) < 0.5 * abs(base[kc]) and abs(rigid[kc]) < 0.02 * abs(base[kc])
        ks = f"lateral_stiffness_{axle}_N_per_mm"
        assert stiff[ks] > 2.0 * base[ks] and rigid[ks] > 20.0 * base[ks]
