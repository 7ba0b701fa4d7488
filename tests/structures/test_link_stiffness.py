"""Link stiffness, laminate modulus, bonded joints and buckling against hand formulas."""

from __future__ import annotations

import math

import pytest

from fst_drake.structures.laminate import fibre_volume_fraction, laminate_axial_modulus, ply_properties
from fst_drake.structures.link_stiffness import (
    bonded_joint_stiffness,
    euler_buckling_load,
    link_stiffness,
    tube_area,
    tube_second_moment,
)
from fst_drake.vehicle.chassis_def import LaminateDef, MaterialDef
from fst_drake.vehicle.suspension_def import BondedJoint, LinkDef


def _lam(angles):
    return LaminateDef(
        fibre_areal_weight=0.150,
        resin_mass_fraction=0.35,
        fibre_density=1800.0,
        matrix_density=1200.0,
        fibre_modulus_axial=230e9,
        fibre_modulus_transverse=15e9,
        fibre_shear_modulus=24e9,
        fibre_poisson=0.2,
        matrix_modulus=3.5e9,
        matrix_poisson=0.35,
        ply_angles_deg=list(angles),
    )


def test_fibre_volume_fraction_by_hand():
    # 65 % fibre by mass: volumes 0.65/1800 and 0.35/1200.
    vf = fibre_volume_fraction(0.35, 1800.0, 1200.0)
    assert vf == pytest.approx((0.65 / 1800) / (0.65 / 1800 + 0.35 / 1200), rel=1e-12)
    assert 0.55 < vf < 0.56


def test_unidirectional_laminate_is_the_rule_of_mixtures():
    lam = _lam([0, 0, 0, 0])
    ply = ply_properties(lam)
    vf = ply.fibre_volume_fraction
    E1 = vf * 230e9 + (1 - vf) * 3.5e9
    # [0]n: E_x = E1 exactly (no Poisson coupling along x under uniaxial stress).
    assert laminate_axial_modulus(lam).axial_modulus == pytest.approx(E1, rel=1e-9)
    # Cured ply thickness from the areal weight.
    assert ply.thickness_m == pytest.approx(0.150 / (1800.0 * vf), rel=1e-12)


def test_quasi_isotropic_laminate_matches_the_invariant_formula():
    """[0/45/-45/90]s is in-plane isotropic: E = (U1^2 - U4^2) / U1 (Tsai-Pagano invariants)."""
    lam = _lam([0, 45, -45, 90, 90, -45, 45, 0])
    p = ply_properties(lam)
    nu21 = p.nu12 * p.E2 / p.E1
    d = 1 - p.nu12 * nu21
    Q11, Q22, Q12, Q66 = p.E1 / d, p.E2 / d, p.nu12 * p.E2 / d, p.G12
    U1 = (3 * Q11 + 3 * Q22 + 2 * Q12 + 4 * Q66) / 8
    U4 = (Q11 + Q22 + 6 * Q12 - 4 * Q66) / 8
    E_iso = (U1**2 - U4**2) / U1
    assert laminate_axial_modulus(lam).axial_modulus == pytest.approx(E_iso, rel=1e-9)


def test_bonded_joint_shear_stretch_by_hand():
    G, d, L, t = 0.9e9, 0.0139, 0.025, 0.00015
    k = bonded_joint_stiffness(d, L, t, G)
    F = 2000.0
    # Shear stress F / (pi d L), strain tau / G, slip = strain * t.
    slip = F / (math.pi * d * L) / G * t
    assert F / k == pytest.approx(slip, rel=1e-12)


def test_euler_load_of_a_tube_by_the_formula():
    E, D, w, L = 205e9, 0.016, 0.001, 0.4
    I = math.pi / 64 * (D**4 - (D - 2 * w) ** 4)
    assert tube_second_moment(D, w) == pytest.approx(I, rel=1e-12)
    assert euler_buckling_load(E, I, L) == pytest.approx(math.pi**2 * E * I / L**2, rel=1e-12)


def test_link_is_tube_bonds_and_fittings_in_series():
    mat = MaterialDef(youngs_modulus=205e9)
    bond = BondedJoint(insert_diameter=0.012, bond_length=0.02, adhesive_thickness=0.0002, adhesive_shear_modulus=1e9)
    link = LinkDef(
        material="steel", outer_diameter=0.016, wall=0.001, end_fitting_stiffness=5e7, bonded_ends=2, bond=bond
    )
    ks = link_stiffness(link, mat, 0.35)
    k_tube = 205e9 * tube_area(0.016, 0.001) / 0.35
    k_bond = 1e9 * math.pi * 0.012 * 0.02 / 0.0002
    expected = 1 / (1 / k_tube + 2 / k_bond + 2 / 5e7)
    assert ks.total == pytest.approx(expected, rel=1e-12)
    assert ks.stretch(1000.0) == pytest.approx(1000.0 / expected, rel=1e-12)
