"""Schema of the sprung mass, the driver, the steering and the materials library."""

import dataclasses as dc

from fst_drake.vehicle.yaml_io import nonnegative, optional, point, positive, vector


@dc.dataclass
class MassDef:
    """A rigid mass: its CG in vehicle coordinates and its inertia about the CG
    in vehicle axes ([Ixx, Iyy, Izz], products of inertia neglected)."""

    mass: float = positive(unit="kg")
    cg: list[float] = point()
    inertia: list[float] = vector(3, "kg m^2", "[Ixx, Iyy, Izz]")


@dc.dataclass
class ChassisDef:
    sprung: MassDef = dc.field(default_factory=MassDef)
    driver: MassDef = dc.field(default_factory=MassDef)


@dc.dataclass
class SteeringShaftDef:
    length: float = positive(unit="m")
    outer_diameter: float = positive(unit="m")
    wall: float = positive(unit="m")
    shear_modulus: float = positive(unit="Pa")


@dc.dataclass
class SteeringDef:
    """Rack and pinion: the c-factor is rack travel per pinion revolution."""

    c_factor: float = positive(unit="m/rev")
    rack_mass: float = positive(unit="kg")
    pinion_inertia: float = positive(unit="kg m^2", doc="pinion, column and steering wheel about the column")
    steering_wheel_range: float = positive(unit="rad", doc="lock to centre")
    rack_travel_limit: float = positive(unit="m", doc="centre to end stop")
    shaft: SteeringShaftDef = dc.field(default_factory=SteeringShaftDef)
    # Column stiffness other than the shaft's twist (U-joints, splines, mounts),
    # in series with the shaft. Infinite if omitted.
    column_other_stiffness: float = optional(float("inf"), unit="N m/rad", allow_inf=True)
    column_damping: float = nonnegative(unit="N m s/rad")


@dc.dataclass
class LaminateDef:
    """A carbon-fibre laminate from plies of one prepreg."""

    fibre_areal_weight: float = positive(unit="kg/m^2")
    resin_mass_fraction: float = positive(unit="")
    fibre_density: float = positive(unit="kg/m^3")
    matrix_density: float = positive(unit="kg/m^3")
    fibre_modulus_axial: float = positive(unit="Pa")
    fibre_modulus_transverse: float = positive(unit="Pa")
    fibre_shear_modulus: float = positive(unit="Pa")
    fibre_poisson: float = positive(unit="")
    matrix_modulus: float = positive(unit="Pa")
    matrix_poisson: float = positive(unit="")
    ply_angles_deg: list[float] = dc.field(default_factory=list, metadata={"unit": "deg"})


@dc.dataclass
class MaterialDef:
    """Isotropic (give ``youngs_modulus``) or a laminate (give ``laminate``)."""

    youngs_modulus: float | None = optional(None, unit="Pa")
    yield_strength: float | None = optional(None, unit="Pa")
    laminate: LaminateDef | None = optional(None)
    # Strength along the link axis for the laminate (first-ply failure, an estimate).
    axial_strength: float | None = optional(None, unit="Pa")
