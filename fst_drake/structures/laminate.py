"""Axial modulus of a carbon-fibre tube from its plies: micromechanics + classical laminate theory.

1. Fibre volume fraction from the prepreg's resin mass fraction and the two
   densities: V_f = (w_f/rho_f) / (w_f/rho_f + w_m/rho_m), w_m = 1 - w_f.
2. Cured ply thickness from the fibre areal weight: t = FAW / (rho_f V_f).
3. Ply stiffness by the rule of mixtures (E1, nu12) and the inverse rule of
   mixtures (E2, G12) -- the simplest standard estimates (Jones, *Mechanics of
   Composite Materials*, 2nd ed., ch. 3).
4. The laminate's in-plane stiffness A = sum(Qbar_k t_k) (CLT), and the effective
   axial modulus of the tube wall E_x = 1 / (h a11) with a = A^-1. A thin tube
   loaded axially is a flat laminate loaded along x (its axis) to first order.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PlyProperties:
    fibre_volume_fraction: float
    thickness_m: float
    E1: float
    E2: float
    G12: float
    nu12: float


def fibre_volume_fraction(resin_mass_fraction: float, fibre_density: float, matrix_density: float) -> float:
    wf = 1.0 - resin_mass_fraction
    wm = resin_mass_fraction
    return (wf / fibre_density) / (wf / fibre_density + wm / matrix_density)


def ply_properties(lam) -> PlyProperties:
    """Ply stiffness of a :class:`~fst_drake.vehicle.chassis_def.LaminateDef`."""
    vf = fibre_volume_fraction(lam.resin_mass_fraction, lam.fibre_density, lam.matrix_density)
    vm = 1.0 - vf
    t = lam.fibre_areal_weight / (lam.fibre_density * vf)
    Em = lam.matrix_modulus
    Gm = Em / (2.0 * (1.0 + lam.matrix_poisson))
    E1 = vf * lam.fibre_modulus_axial + vm * Em
    E2 = 1.0 / (vf / lam.fibre_modulus_transverse + vm / Em)
    G12 = 1.0 / (vf / lam.fibre_shear_modulus + vm / Gm)
    nu12 = vf * lam.fibre_poisson + vm * lam.matrix_poisson
    return PlyProperties(vf, t, E1, E2, G12, nu12)


def reduced_stiffness(p: PlyProperties) -> np.ndarray:
    """The ply's plane-stress stiffness Q in its own axes (1 along the fibre)."""
    nu21 = p.nu12 * p.E2 / p.E1
    d = 1.0 - p.nu12 * nu21
    return np.array(
        [
            [p.E1 / d, p.nu12 * p.E2 / d, 0.0],
            [p.nu12 * p.E2 / d, p.E2 / d, 0.0],
            [0.0, 0.0, p.G12],
        ]
    )


def rotated_stiffness(Q: np.ndarray, angle_deg: float) -> np.ndarray:
    """Qbar of a ply at ``angle_deg`` from the laminate's x axis (Jones eq. 2.85)."""
    th = math.radians(angle_deg)
    c, s = math.cos(th), math.sin(th)
    Q11, Q12, Q22, Q66 = Q[0, 0], Q[0, 1], Q[1, 1], Q[2, 2]
    c2, s2 = c * c, s * s
    Qb11 = Q11 * c2 * c2 + 2 * (Q12 + 2 * Q66) * s2 * c2 + Q22 * s2 * s2
    Qb12 = (Q11 + Q22 - 4 * Q66) * s2 * c2 + Q12 * (s2 * s2 + c2 * c2)
    Qb22 = Q11 * s2 * s2 + 2 * (Q12 + 2 * Q66) * s2 * c2 + Q22 * c2 * c2
    Qb16 = (Q11 - Q12 - 2 * Q66) * s * c2 * c + (Q12 - Q22 + 2 * Q66) * s2 * s * c
    Qb26 = (Q11 - Q12 - 2 * Q66) * s2 * s * c + (Q12 - Q22 + 2 * Q66) * s * c2 * c
    Qb66 = (Q11 + Q22 - 2 * Q12 - 2 * Q66) * s2 * c2 + Q66 * (s2 * s2 + c2 * c2)
    return np.array([[Qb11, Qb12, Qb16], [Qb12, Qb22, Qb26], [Qb16, Qb26, Qb66]])


@dataclass(frozen=True)
class LaminateResult:
    axial_modulus: float  # E_x of the laminate, Pa
    thickness: float  # cured laminate thickness, m
    ply: PlyProperties
    A: np.ndarray


def laminate_axial_modulus(lam) -> LaminateResult:
    ply = ply_properties(lam)
    if not lam.ply_angles_deg:
        raise ValueError("laminate has no plies")
    Q = reduced_stiffness(ply)
    A = sum(rotated_stiffness(Q, a) * ply.thickness_m for a in lam.ply_angles_deg)
    h = ply.thickness_m * len(lam.ply_angles_deg)
    a = np.linalg.inv(A)
    return LaminateResult(axial_modulus=1.0 / (h * a[0, 0]), thickness=h, ply=ply, A=A)
