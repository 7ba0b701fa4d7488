"""The aerodynamic description (``aero.yaml``) and its checks.

Drag and downforce are ``0.5 rho CxA V^2`` with the coefficient-area products
``cda_m2`` (drag) and ``cla_m2`` (downforce, positive pushes the car down),
acting at ``reference_point`` in vehicle coordinates (x forward, y left, z up,
origin at ground level at the front axle), so the front/rear split of the
downforce follows from that point's x position. Optional linear
sensitivities change both products with ride height and pitch:

    CxA = CxA_0 + dCxA/dh * (h - h_0) + dCxA/dpitch * pitch

with ``h - h_0`` the height change of the reference point above the road and
``pitch`` in rad, positive nose down (ISO 8855). All sensitivities are zero by
default.

Or an aero map (``map``), as a wind tunnel or CFD campaign gives one: CL A,
CD A and the aero balance (the front axle's share of the downforce) on a grid
of front and rear ride heights, interpolated bilinearly and held at the grid's
edges. A front and a rear ride height fix the pitch as well,
``pitch = (h_rear - h_front) / wheelbase`` (nose down positive), so the map is
one against ride height and pitch. The downforce acts at the x that gives the
balance between the axles, at the reference point's height. At the design ride
heights the map must give ``cda_m2``, ``cla_m2`` and the reference point's
balance: the constant coefficients are the map's design point, and a car
without a map is the special case of a map that is the same everywhere.
"""

# No ``from __future__ import annotations`` in this module: Drake's
# yaml_load_typed reads the dataclass field types and needs real types, not
# the strings that import would turn them into.

from dataclasses import dataclass, field

from fst_drake.errors import InputError
from fst_drake.vehicle.aero_map import map_coefficients
from fst_drake.vehicle.yaml_io import number, optional, point, positive


@dataclass
class AeroMapDef:
    """CL A, CD A and balance against the ride heights at the front and rear axles.

    Ride height here is the height above the road of the car's reference plane
    (its floor) at each axle; ``design_ride_height_m`` is its [front, rear]
    value at design ride height. Tables are ``[i_front][j_rear]``.
    """

    design_ride_height_m: list[float] = field(
        default_factory=lambda: [0.0, 0.0], metadata={"length": 2, "unit": "m", "what": "[front, rear]"}
    )
    front_ride_height_m: list[float] = field(default_factory=list, metadata={"unit": "m"})
    rear_ride_height_m: list[float] = field(default_factory=list, metadata={"unit": "m"})
    cla_m2: list[list[float]] = field(default_factory=list, metadata={"unit": "m^2"})
    cda_m2: list[list[float]] = field(default_factory=list, metadata={"unit": "m^2"})
    front_share: list[list[float]] = field(default_factory=list, metadata={"unit": "", "doc": "aero balance"})


@dataclass
class AeroDef:
    """The whole aero file."""

    air_density_kgpm3: float = positive(1.225, "kg/m^3")
    cda_m2: float = positive(0.9, "m^2", "drag coefficient x frontal area")
    cla_m2: float = number(2.1, "m^2", "lift coefficient x area, positive = downforce")
    reference_point: list[float] = point("metres", "where drag and downforce act, vehicle coordinates")
    dcda_dride_height_m2_per_m: float = optional(0.0, unit="m^2/m")
    dcda_dpitch_m2_per_rad: float = optional(0.0, unit="m^2/rad")
    dcla_dride_height_m2_per_m: float = optional(0.0, unit="m^2/m")
    dcla_dpitch_m2_per_rad: float = optional(0.0, unit="m^2/rad")
    # Velocity of the air in the world frame (still air = zeros): a tail wind
    # along the run direction is positive x.
    wind_velocity_W_mps: list[float] = field(
        default_factory=lambda: [0.0, 0.0, 0.0],
        metadata={"optional": True, "length": 3, "unit": "m/s", "what": "[x, y, z]"},
    )
    map: AeroMapDef | None = optional(None)


def design_front_share(d: AeroDef, front_axle_x_m: float, rear_axle_x_m: float) -> float:
    """The front axle's share of the downforce at the reference point (lever rule)."""
    return (d.reference_point[0] - rear_axle_x_m) / (front_axle_x_m - rear_axle_x_m)


def validate_map(d: AeroDef, file: str, front_axle_x_m: float, rear_axle_x_m: float) -> None:
    """The map's shape, and that its design point is the constant coefficients."""
    m = d.map
    if m is None:
        return
    for key in (
        "dcda_dride_height_m2_per_m",
        "dcda_dpitch_m2_per_rad",
        "dcla_dride_height_m2_per_m",
        "dcla_dpitch_m2_per_rad",
    ):
        if getattr(d, key) != 0.0:
            raise InputError(
                file,
                key,
                f"expected 0 with a map (the map holds the ride-height and pitch effects), got {getattr(d, key)!r}",
            )
    for key in ("front_ride_height_m", "rear_ride_height_m"):
        axis = getattr(m, key)
        if len(axis) < 2 or any(b <= a for a, b in zip(axis, axis[1:])):
            raise InputError(file, f"map.{key}", "expected at least two ride heights in metres, in increasing order")
    nf, nr = len(m.front_ride_height_m), len(m.rear_ride_height_m)
    for key in ("cla_m2", "cda_m2", "front_share"):
        table = getattr(m, key)
        if len(table) != nf or any(len(row) != nr for row in table):
            raise InputError(
                file,
                f"map.{key}",
                f"expected {nf} rows (front ride heights) of {nr} numbers "
                f"(rear ride heights), got {[len(r) for r in table]}",
            )
    for i, row in enumerate(m.front_share):
        if any(not 0.0 <= v <= 1.0 for v in row):
            raise InputError(file, f"map.front_share[{i}]", f"expected fractions between 0 and 1, got {row}")
    for i, row in enumerate(m.cda_m2):
        if any(not 0.0 < v < 5.0 for v in row):
            raise InputError(file, f"map.cda_m2[{i}]", f"expected CD x A of an FS car in m^2 (0-5), got {row}")
    hf, hr = m.design_ride_height_m
    if not (
        m.front_ride_height_m[0] <= hf <= m.front_ride_height_m[-1]
        and m.rear_ride_height_m[0] <= hr <= m.rear_ride_height_m[-1]
    ):
        raise InputError(
            file, "map.design_ride_height_m", f"expected inside the map's ride-height ranges, got {[hf, hr]}"
        )
    cla, cda, share = map_coefficients(m, hf, hr)
    want = design_front_share(d, front_axle_x_m, rear_axle_x_m)
    for key, got, ref, tol in (
        ("cla_m2", cla, d.cla_m2, 0.01 * abs(d.cla_m2) + 1e-6),
        ("cda_m2", cda, d.cda_m2, 0.01 * d.cda_m2),
        ("reference_point", share, want, 0.01),
    ):
        if abs(got - ref) > tol:
            raise InputError(
                file,
                key,
                f"expected the map's design-point value {got:.4g} (within 1 %), "
                f"got {ref:.4g}" + (" (as the front share of downforce)" if key == "reference_point" else ""),
            )


def validate(d: AeroDef, file: str) -> None:
    """Raise InputError for values that make no physical sense."""
    if not 0.5 <= d.air_density_kgpm3 <= 1.5:
        raise InputError(
            file,
            "air_density_kgpm3",
            f"expected an air density in kg/m^3 (0.5-1.5; sea level 1.225), got {d.air_density_kgpm3!r}",
        )
    if d.cda_m2 > 5.0:
        raise InputError(file, "cda_m2", f"expected CD x A of an FS car in m^2 (< 5), got {d.cda_m2!r}")
    if abs(d.cla_m2) > 10.0:
        raise InputError(file, "cla_m2", f"expected CL x A of an FS car in m^2 (|CL A| < 10), got {d.cla_m2!r}")
    x, y, z = d.reference_point
    if not (-5.0 < x < 3.0 and abs(y) < 1.5 and 0.0 <= z < 2.0):
        raise InputError(
            file,
            "reference_point",
            f"expected a point on the car in vehicle coordinates (metres, z above the road), got {list(d.reference_point)!r}",
        )
    if any(abs(w) > 30.0 for w in d.wind_velocity_W_mps):
        raise InputError(
            file, "wind_velocity_W_mps", f"expected a wind speed in m/s (< 30), got {list(d.wind_velocity_W_mps)!r}"
        )
