"""What the link loads do to the links and to the wheel.

Per link (a tube with bonded inserts and end fittings, see
:mod:`fst_drake.structures.link_stiffness`): its stretch ``F / k`` with the whole
series chain, the tube's axial stress and strain, the adhesive's mean shear
stress, the Euler load (pinned-pinned over the hardpoint-to-hardpoint length,
which is conservative: the fittings are stiffer than the tube) and the safety
factors against buckling and against the material's strength.

Per corner: the upright's small motion from the six stretches (``J dX = dL``,
:mod:`fst_drake.mechanics.upright_statics`) with the inboard ends held, and the
camber and toe change it makes, read with the same
:func:`~fst_drake.plant.geometry.wheel_angles` the run channels use, so the
signs are those of the run: negative camber = top of the wheel inboard,
positive toe = toe-in, on both sides.

Steering: the tie rods' pull on the rack gives a pinion torque through the
c-factor, ``tau = F_rack c / (2 pi)``, which twists the steering shaft (and the
rest of the column) with the steering wheel held; the rack moves by
``F_rack / k_rack`` with ``k_rack = k_column (2 pi / c)^2``. That rack motion moves
both tie rods' inboard ends and steers the front wheels (``rack_m`` below).
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np
from pydrake.math import RotationMatrix

from fst_drake.mechanics.upright_statics import LinkLines, point_motion, upright_twist
from fst_drake.plant.geometry import LINK_NAMES, CornerGeometry, wheel_angles
from fst_drake.structures.link_stiffness import LinkStiffness, link_stiffness, shaft_torsional_stiffness


@dc.dataclass(frozen=True)
class LinkDeformation:
    """One link under one axial force (positive tension)."""

    force_N: float
    stretch_m: float  # of the whole chain: tube + bonds + fittings
    tube_stretch_m: float
    stress_Pa: float  # axial, in the tube wall
    strain: float  # axial, in the tube wall
    bond_shear_Pa: float  # mean shear stress in one bonded joint (0 if none)
    euler_load_N: float
    buckling_safety_factor: float  # Euler load / compression; inf in tension
    strength_Pa: float  # yield (metals) or axial strength (laminates); nan if not given
    strength_safety_factor: float  # strength / |stress|; nan if no strength


def material_strength(material) -> float:
    """The strength to compare the axial stress with: yield or the laminate's axial strength."""
    if material.laminate is not None:
        return float(material.axial_strength) if material.axial_strength is not None else math.nan
    return float(material.yield_strength) if material.yield_strength is not None else math.nan


def link_deformation(force_N: float, ks: LinkStiffness, ldef, material) -> LinkDeformation:
    """Stretch, stress, strain and safety factors of a link (``ldef``: its LinkDef)."""
    F = float(force_N)
    stress = F / ks.area
    bond_shear = 0.0
    if ldef.bond is not None and ldef.bonded_ends > 0:
        b = ldef.bond
        bond_shear = F / (math.pi * b.insert_diameter * b.bond_length)
    euler = ks.euler_load()
    strength = material_strength(material)
    return LinkDeformation(
        force_N=F,
        stretch_m=F / ks.total,
        tube_stretch_m=F / ks.tube,
        stress_Pa=stress,
        strain=stress / ks.modulus,
        bond_shear_Pa=bond_shear,
        euler_load_N=euler,
        buckling_safety_factor=euler / -F if F < 0.0 else math.inf,
        strength_Pa=strength,
        strength_safety_factor=strength / abs(stress) if abs(stress) > 0.0 and math.isfinite(strength) else math.nan,
    )


def corner_stiffnesses(vehicle, g: CornerGeometry) -> dict[str, LinkStiffness]:
    """The six links' stiffness chains of a corner at its design lengths (as the plant builds them)."""
    axle = vehicle.axle(g.corner)
    out = {}
    for name in LINK_NAMES:
        ldef = getattr(axle.links, name)
        out[name] = link_stiffness(ldef, vehicle.materials[ldef.material], g.link_length(name))
    return out


@dc.dataclass(frozen=True)
class CornerDeflection:
    """The upright's small motion from link stretches, and what it does to the wheel."""

    twist: np.ndarray  # [v_o (m); w (rad)] about the wheel centre, chassis axes
    camber_change_rad: float
    toe_change_rad: float
    wheel_centre_m: np.ndarray  # displacement of the wheel centre (= v_o)


def rotation_of(w: np.ndarray) -> np.ndarray:
    """The rotation matrix of the rotation vector ``w`` (exact, Rodrigues)."""
    w = np.asarray(w, float)
    angle = float(np.linalg.norm(w))
    if angle < 1e-15:
        return np.eye(3)
    from pydrake.common.eigen_geometry import AngleAxis

    return RotationMatrix(AngleAxis(angle, w / angle)).matrix()


def corner_deflection(
    g: CornerGeometry,
    lines: LinkLines,
    stretches: np.ndarray,
    inboard_motion: np.ndarray | None = None,
    R_wheel: np.ndarray | None = None,
    hold_patch: tuple[np.ndarray, np.ndarray] | None = None,
) -> CornerDeflection:
    """Camber and toe change from the six link ``stretches`` (m, in ``lines`` order).

    ``inboard_motion`` (6, 3), optional: displacements of the inboard ends (the
    rack's travel under the tie rods, for instance). A link's outboard end must
    then move by ``stretch + u . d_inboard`` along its line. ``R_wheel``: the
    wheel frame's axes in chassis axes where the lines are (default: design).

    The rocker is held (the compliance alone). ``hold_patch = (patch point,
    ride twist per metre of patch rise)`` instead lets the suspension travel so
    the contact patch keeps its height, as on a K&C rig whose pads are
    re-levelled (:func:`fst_drake.mechanics.roll_stiffness.ride_motion`).
    """
    dL = np.asarray(stretches, float).copy()
    if inboard_motion is not None:
        dL += np.einsum("ij,ij->i", lines.directions, np.asarray(inboard_motion, float))
    twist = upright_twist(lines, dL)
    if hold_patch is not None:
        patch, ride = hold_patch
        twist = twist - point_motion(twist, lines.reference, patch)[2] * np.asarray(ride, float)
    R0 = g.R_wheel if R_wheel is None else np.asarray(R_wheel, float)
    R1 = rotation_of(twist[3:]) @ R0
    c0, t0 = wheel_angles(R0, g.left)
    c1, t1 = wheel_angles(R1, g.left)
    return CornerDeflection(
        twist=twist,
        camber_change_rad=c1 - c0,
        toe_change_rad=t1 - t0,
        wheel_centre_m=point_motion(twist, lines.reference, lines.reference),
    )


@dc.dataclass(frozen=True)
class SteeringTwist:
    """The steering column under the tie rods' pull, steering wheel held."""

    rack_force_N: float  # net force of the tie rods on the rack, along +y (left)
    pinion_torque_Nm: float  # magnitude-true, sign of the rack force
    shaft_twist_rad: float  # the steel shaft alone
    column_twist_rad: float  # shaft + U-joints and splines in series
    rack_m: float  # rack travel, along +y


def steering_twist(
    vehicle, tie_rod_forces: dict[str, float], tie_rod_directions: dict[str, np.ndarray]
) -> SteeringTwist:
    """Shaft twist and rack travel from the front tie rods' tensions and directions (in -> out)."""
    st = vehicle.steering
    # A tie rod in tension pulls its inboard end (on the rack) outboard: +T u.
    f_rack = sum(float(tie_rod_forces[c]) * float(tie_rod_directions[c][1]) for c in tie_rod_forces)
    lever = st.c_factor / (2.0 * math.pi)  # rack metres per pinion radian
    torque = f_rack * lever
    k_shaft = shaft_torsional_stiffness(st.shaft)
    k_column = 1.0 / (1.0 / k_shaft + 1.0 / st.column_other_stiffness)
    return SteeringTwist(
        rack_force_N=f_rack,
        pinion_torque_Nm=torque,
        shaft_twist_rad=torque / k_shaft,
        column_twist_rad=torque / k_column,
        rack_m=f_rack * lever * lever / k_column,
    )
