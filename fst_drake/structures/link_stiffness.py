"""Axial stiffness, stress and buckling of a suspension link; twist of the steering shaft.

A link is a tube in series with its bonded end joints and end fittings:

    1/k = L / (E A) + n_bonded / k_bond + n_ends / k_fitting

The bonded joint is an insert in the tube with the adhesive in shear: the
adhesive layer of thickness t_a and shear modulus G_a over the bonded area
pi d L_b stretches by delta = F t_a / (G_a pi d L_b), so k_bond = G_a pi d L_b / t_a
(the classical rigid-adherend shear estimate; Volkersen shear lag would make it
softer only for long bonds).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from fst_drake.structures.laminate import laminate_axial_modulus


def tube_area(outer_diameter: float, wall: float) -> float:
    di = outer_diameter - 2.0 * wall
    return math.pi / 4.0 * (outer_diameter**2 - di**2)


def tube_second_moment(outer_diameter: float, wall: float) -> float:
    di = outer_diameter - 2.0 * wall
    return math.pi / 64.0 * (outer_diameter**4 - di**4)


def tube_polar_moment(outer_diameter: float, wall: float) -> float:
    return 2.0 * tube_second_moment(outer_diameter, wall)


def bonded_joint_stiffness(
    insert_diameter: float, bond_length: float, adhesive_thickness: float, adhesive_shear_modulus: float
) -> float:
    """Axial stiffness (N/m) of an adhesive layer in shear between insert and tube."""
    return adhesive_shear_modulus * math.pi * insert_diameter * bond_length / adhesive_thickness


def euler_buckling_load(E: float, I: float, length: float, k_factor: float = 1.0) -> float:
    """Pinned-pinned (K = 1) Euler load pi^2 E I / (K L)^2."""
    return math.pi**2 * E * I / (k_factor * length) ** 2


def material_modulus(material) -> float:
    """Axial Young's modulus of a MaterialDef (isotropic or laminate)."""
    if material.laminate is not None:
        return laminate_axial_modulus(material.laminate).axial_modulus
    return float(material.youngs_modulus)


@dataclass(frozen=True)
class LinkStiffness:
    """The stiffness chain of one link of a given length."""

    length: float
    modulus: float
    area: float
    second_moment: float
    tube: float  # N/m
    bond: float  # N/m per bonded end (inf if none)
    fitting: float  # N/m per end fitting
    total: float  # N/m, all in series

    def stretch(self, force: float) -> float:
        return force / self.total

    def euler_load(self) -> float:
        return euler_buckling_load(self.modulus, self.second_moment, self.length)


def link_stiffness(link, material, length: float) -> LinkStiffness:
    """Stiffness chain of a :class:`LinkDef` of ``length`` made of ``material``."""
    E = material_modulus(material)
    A = tube_area(link.outer_diameter, link.wall)
    I = tube_second_moment(link.outer_diameter, link.wall)
    k_tube = E * A / length
    compliance = 1.0 / k_tube
    k_bond = math.inf
    if link.bond is not None and link.bonded_ends > 0:
        b = link.bond
        k_bond = bonded_joint_stiffness(
            b.insert_diameter, b.bond_length, b.adhesive_thickness, b.adhesive_shear_modulus
        )
        compliance += link.bonded_ends / k_bond
    if math.isfinite(link.end_fitting_stiffness):
        compliance += 2.0 / link.end_fitting_stiffness
    return LinkStiffness(
        length=length,
        modulus=E,
        area=A,
        second_moment=I,
        tube=k_tube,
        bond=k_bond,
        fitting=link.end_fitting_stiffness,
        total=1.0 / compliance,
    )


def shaft_torsional_stiffness(shaft) -> float:
    """G J / L of a hollow steering shaft (N m/rad)."""
    return shaft.shear_modulus * tube_polar_moment(shaft.outer_diameter, shaft.wall) / shaft.length
