"""The hydraulic brake system's description (``brakes.yaml``) and its checks.

The chain is the one a team sets up: pedal force x pedal ratio into a balance
bar, which gives ``balance_front`` of the force to the front master cylinder
and the rest to the rear one; each master cylinder's bore turns force into
line pressure; each caliper's pistons turn pressure into pad clamp force; pad
friction and the effective radius turn clamp force into torque.

Piston convention: ``pistons_per_side`` is the number of pistons pushing ONE
pad. An opposed (fixed) caliper with 4 pistons has 2 per side; a floating
caliper with 1 piston has 1 (the reaction pulls the other pad on). Either way
the clamp force on each pad is ``p * A_piston * pistons_per_side`` and the
torque from the two pad faces is ``2 * mu * clamp * r_eff``.

The stick-slip friction model's spring and damper are given as the
dimensionless explicit-integration numbers ``k dt^2 / I`` and ``c dt / I``
(see ``fst_drake.forces.brakes``), so that they stay stable whatever the wheel
inertia and time step.
"""

# No ``from __future__ import annotations`` in this module: Drake's
# yaml_load_typed reads the dataclass field types and needs real types, not
# the strings that import would turn them into.

from dataclasses import dataclass, field

from fst_drake.errors import InputError
from fst_drake.vehicle.yaml_io import positive


@dataclass
class AxleBrakeDef:
    """Master cylinder and calipers of one axle (both corners alike)."""

    master_cylinder_bore_m: float = positive(0.019, "m", "master cylinder bore diameter")
    piston_diameter_m: float = positive(0.024, "m", "caliper piston diameter")
    pistons_per_side: int = positive(2, "", "pistons pushing each pad")
    pad_friction: float = positive(0.45, "", "pad-disc friction coefficient")
    effective_radius_m: float = positive(0.094, "m", "disc radius of the pad's centre of pressure")


@dataclass
class BrakesDef:
    """The whole brakes file."""

    pedal_ratio: float = positive(3.03, "", "pedal output force / pedal force")
    balance_front: float = positive(0.6, "", "share of the pedal output force on the front master cylinder")
    front: AxleBrakeDef = field(default_factory=AxleBrakeDef)
    rear: AxleBrakeDef = field(default_factory=AxleBrakeDef)
    stick_stiffness_number: float = positive(0.25, "", "k dt^2 / I of the stick-slip spring")
    stick_damping_number: float = positive(0.8, "", "c dt / I of the stick-slip damper")


# Plausible ranges catch unit mistakes (a bore of 19 meaning millimetres).
_RANGES = {
    "master_cylinder_bore_m": (0.008, 0.05, "a master-cylinder bore in metres (FS: 0.013-0.025)"),
    "piston_diameter_m": (0.01, 0.08, "a caliper piston diameter in metres (FS: 0.020-0.040)"),
    "effective_radius_m": (0.03, 0.25, "a pad effective radius in metres (FS: 0.07-0.11)"),
}


def validate(d: BrakesDef, file: str) -> None:
    """Raise InputError for values that make no physical sense."""
    if not 0.0 < d.balance_front < 1.0:
        raise InputError(
            file, "balance_front", f"expected a front share strictly between 0 and 1, got {d.balance_front!r}"
        )
    if d.pedal_ratio > 15.0:
        raise InputError(file, "pedal_ratio", f"expected a pedal ratio below 15 (FS: 3-6), got {d.pedal_ratio!r}")
    for axle in ("front", "rear"):
        a: AxleBrakeDef = getattr(d, axle)
        for key, (lo, hi, what) in _RANGES.items():
            value = getattr(a, key)
            if not lo <= value <= hi:
                raise InputError(file, f"{axle}.{key}", f"expected {what}, got {value!r}")
        if not 0.0 < a.pad_friction <= 1.0:
            raise InputError(
                file, f"{axle}.pad_friction", f"expected a friction coefficient in (0, 1], got {a.pad_friction!r}"
            )
        if a.pistons_per_side > 6:
            raise InputError(
                file, f"{axle}.pistons_per_side", f"expected 1 to 6 pistons per pad, got {a.pistons_per_side!r}"
            )
    # Explicit (symplectic Euler) spring-damper: stable for b < 2 and a + 2 b < 4
    # with a = k dt^2 / I, b = c dt / I. Demand half of that so a wheel up to
    # half as heavy as assumed, or extra stiffness from the tire, stays stable.
    a_num, b_num = d.stick_stiffness_number, d.stick_damping_number
    if b_num >= 1.0:
        raise InputError(
            file,
            "stick_damping_number",
            f"expected below 1 (explicit stability, c dt / I < 2, with a factor-2 margin), got {b_num!r}",
        )
    if a_num + 2.0 * b_num > 2.0:
        raise InputError(
            file,
            "stick_damping_number",
            f"expected stick_stiffness_number + 2 x stick_damping_number <= 2 (explicit "
            f"stability with a factor-2 margin), got {a_num!r} + 2 x {b_num!r}",
        )
