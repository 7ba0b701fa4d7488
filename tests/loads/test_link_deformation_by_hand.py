"""Link deformation against hand calculations: CLT modulus of the car's layup, Euler load,
bonded-joint shear, stress/strain/safety factors, and the steering shaft's twist."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.loads.mechanics.deformation import corner_stiffnesses, link_deformation, steering_twist
from fst_drake.plant.geometry import all_corners
from fst_drake.structures.laminate import laminate_axial_modulus, ply_properties
from fst_drake.vehicle.vehicle import load_vehicle


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


def test_car_layup_modulus_by_hand(vehicle):
    """[0/45/-45/0/-45/45/0]: the +-45 plies pair off (A16 = A26 = 0), so with c^2 = s^2 = 1/2
    Qbar11(45) = (Q11 + 2 Q12 + 4 Q66 + Q22) / 4, Qbar12(45) = (Q11 + Q22 - 4 Q66) / 4 + Q12 / 2 and
    E_x = (A11 A22 - A12^2) / (A22 h)."""
    lam = vehicle.materials["cfrp_tube"].laminate
    assert list(lam.ply_angles_deg) == [0, 45, -45, 0, -45, 45, 0]
    p = ply_properties(lam)
    nu21 = p.nu12 * p.E2 / p.E1
    d = 1.0 - p.nu12 * nu21
    Q11, Q22, Q12, Q66 = p.E1 / d, p.E2 / d, p.nu12 * p.E2 / d, p.G12
    q11_45 = (Q11 + 2 * Q12 + 4 * Q66 + Q22) / 4
    q12_45 = (Q11 + Q22 - 4 * Q66) / 4 + Q12 / 2
    t = p.thickness_m
    A11 = 3 * t * Q11 + 4 * t * q11_45
    A22 = 3 * t * Q22 + 4 * t * q11_45
    A12 = 3 * t * Q12 + 4 * t * q12_45
    E_hand = (A11 * A22 - A12**2) / (A22 * 7 * t)
    res = laminate_axial_modulus(lam)
    assert res.axial_modulus == pytest.approx(E_hand, rel=1e-9)
    assert res.thickness == pytest.approx(7 * t, rel=1e-12)
    # A stiff, mostly axial tube: between the quasi-isotropic value and E1.
    assert 0.45 * p.E1 < res.axial_modulus < 0.75 * p.E1


def test_stress_strain_safety_factors_of_a_wishbone_leg_by_hand(vehicle):
    g = all_corners(vehicle)["fl"]
    ks = corner_stiffnesses(vehicle, g)["lower_rear"]
    ldef = vehicle.front.links.lower_rear
    mat = vehicle.materials[ldef.material]
    F = -2500.0  # N, compression
    D, w = ldef.outer_diameter, ldef.wall
    A = math.pi / 4 * (D**2 - (D - 2 * w) ** 2)
    I = math.pi / 64 * (D**4 - (D - 2 * w) ** 4)
    E = laminate_axial_modulus(mat.laminate).axial_modulus
    L = g.link_length("lower_rear")
    d = link_deformation(F, ks, ldef, mat)
    assert d.stress_Pa == pytest.approx(F / A, rel=1e-12)
    assert d.strain == pytest.approx(F / A / E, rel=1e-12)
    assert d.tube_stretch_m == pytest.approx(F * L / (E * A), rel=1e-12)
    # Tube, two bonds, two fittings in series: the whole chain stretches more than the tube.
    b = ldef.bond
    k_bond = b.adhesive_shear_modulus * math.pi * b.insert_diameter * b.bond_length / b.adhesive_thickness
    compliance = L / (E * A) + 2 / k_bond + 2 / ldef.end_fitting_stiffness
    assert d.stretch_m == pytest.approx(F * compliance, rel=1e-12)
    assert d.bond_shear_Pa == pytest.approx(F / (math.pi * b.insert_diameter * b.bond_length), rel=1e-12)
    euler = math.pi**2 * E * I / L**2
    assert d.euler_load_N == pytest.approx(euler, rel=1e-12)
    assert d.buckling_safety_factor == pytest.approx(euler / 2500.0, rel=1e-12)
    assert d.strength_safety_factor == pytest.approx(mat.axial_strength / (2500.0 / A), rel=1e-12)
    # In tension there is no buckling.
    assert link_deformation(1000.0, ks, ldef, mat).buckling_safety_factor == math.inf


def test_steering_shaft_twist_by_hand(vehicle):
    """Rack force from the tie rods -> pinion torque F c / 2 pi -> twist T L / (G J)."""
    u_left = np.array([0.0, 1.0, 0.0])  # tie rod directions inboard -> outboard
    u_right = np.array([0.0, -1.0, 0.0])
    # Left tie rod in tension, right in compression: both push the rack to +y.
    st = steering_twist(vehicle, {"fl": 400.0, "fr": -300.0}, {"fl": u_left, "fr": u_right})
    assert st.rack_force_N == pytest.approx(700.0)
    s = vehicle.steering
    torque = 700.0 * s.c_factor / (2 * math.pi)
    assert st.pinion_torque_Nm == pytest.approx(torque, rel=1e-12)
    J = math.pi / 32 * (s.shaft.outer_diameter**4 - (s.shaft.outer_diameter - 2 * s.shaft.wall) ** 4)
    assert st.shaft_twist_rad == pytest.approx(torque * s.shaft.length / (s.shaft.shear_modulus * J), rel=1e-12)
    k_col = 1 / (s.shaft.length / (s.shaft.shear_modulus * J) + 1 / s.column_other_stiffness)
    assert st.column_twist_rad == pytest.approx(torque / k_col, rel=1e-12)
    # The rack moves with the twist: c / 2 pi metres per radian.
    assert st.rack_m == pytest.approx(st.column_twist_rad * s.c_factor / (2 * math.pi), rel=1e-12)
