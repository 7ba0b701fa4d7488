"""Schema of one axle's suspension: hardpoints, links, coilovers, rockers, anti-roll bar.

Hardpoints are given for the LEFT corner in vehicle coordinates (ISO 8855, metres,
origin on the ground below the front axle centre line at design ride height); the
right corner is the mirror image in the x-z plane (y -> -y). This is the Chrono
double-wishbone convention.

The corner is modelled as six two-force links between the chassis (or rocker, or
rack) and the upright: four wishbone legs, the tie rod (front) or toe rod (rear),
and the rocker's rod, which acts on the upright: a pushrod (from low on the
upright up to a rocker high on the chassis, in compression) or a pullrod (from
high on the upright down to a low rocker, in tension), ``rod`` says which; the
link is called ``pushrod`` in the files and channels either way. A rod that
ends on a wishbone near its ball joint is idealised as ending on the upright.
An optional heave (third) spring and damper acts on the two rockers' common
motion. That is the idealisation the
quasi-static design-load method uses, so the dynamic and quasi-static link loads
are directly comparable.
"""

import dataclasses as dc

from fst_drake.vehicle.yaml_io import nonnegative, number, optional, point, positive, table, vector

# The six links of a corner, in the order used everywhere (arrays, CSV
# columns), and the (inboard, outboard) hardpoints of each.
LINK_NAMES = ("upper_front", "upper_rear", "lower_front", "lower_rear", "steer", "pushrod")
LINK_ENDS = {
    "upper_front": ("upper_front_inboard", "upper_outboard"),
    "upper_rear": ("upper_rear_inboard", "upper_outboard"),
    "lower_front": ("lower_front_inboard", "lower_outboard"),
    "lower_rear": ("lower_rear_inboard", "lower_outboard"),
    "steer": ("steer_inboard", "steer_outboard"),
    "pushrod": ("pushrod_inboard", "pushrod_outboard"),
}


@dc.dataclass
class Hardpoints:
    """Left-corner hardpoints [x, y, z] in metres, vehicle coordinates."""

    lower_front_inboard: list[float] = point()
    lower_rear_inboard: list[float] = point()
    lower_outboard: list[float] = point()
    upper_front_inboard: list[float] = point()
    upper_rear_inboard: list[float] = point()
    upper_outboard: list[float] = point()
    steer_inboard: list[float] = point(doc="tie rod (front, on the rack) or toe rod (rear, on the chassis)")
    steer_outboard: list[float] = point(doc="tie rod / toe rod end on the upright")
    pushrod_outboard: list[float] = point(doc="pushrod end on the upright")
    pushrod_inboard: list[float] = point(doc="pushrod end on the rocker")
    rocker_pivot: list[float] = point()
    rocker_axis: list[float] = dc.field(
        default_factory=lambda: [1.0, 0.0, 0.0], metadata={"length": 3, "unit": "", "what": "a direction [x, y, z]"}
    )
    coilover_rocker: list[float] = point(doc="coilover end on the rocker")
    coilover_chassis: list[float] = point(doc="coilover end on the chassis")
    arb_droplink_rocker: list[float] = point(doc="ARB drop link end on the rocker")
    arb_droplink_bar: list[float] = point(doc="ARB drop link end on the bar's arm")
    arb_bar_pivot: list[float] = point(doc="a point on the ARB's axis of twist, in the arm's plane")
    wheel_center: list[float] = point()


@dc.dataclass
class BondedJoint:
    """An adhesively bonded end insert (metal insert in a carbon or alloy tube)."""

    insert_diameter: float = positive(unit="m")
    bond_length: float = positive(unit="m")
    adhesive_thickness: float = positive(unit="m")
    adhesive_shear_modulus: float = positive(unit="Pa")


@dc.dataclass
class LinkDef:
    """One two-force link: a tube of a named material with bonded ends."""

    material: str = ""
    outer_diameter: float = positive(unit="m")
    wall: float = positive(unit="m")
    # Stiffness of each end fitting (rod end, spherical bearing, insert thread),
    # in series with the tube and the bond. An estimate; infinite if omitted.
    end_fitting_stiffness: float = optional(float("inf"), unit="N/m", allow_inf=True)
    bonded_ends: int = optional(2)
    bond: BondedJoint | None = optional(None)


@dc.dataclass
class CornerLinks:
    upper_front: LinkDef = dc.field(default_factory=LinkDef)
    upper_rear: LinkDef = dc.field(default_factory=LinkDef)
    lower_front: LinkDef = dc.field(default_factory=LinkDef)
    lower_rear: LinkDef = dc.field(default_factory=LinkDef)
    steer: LinkDef = dc.field(default_factory=LinkDef)
    pushrod: LinkDef = dc.field(default_factory=LinkDef)


@dc.dataclass
class SpringDef:
    rate: float = positive(unit="N/m")
    free_length: float = positive(unit="m")
    # Preload (N) at the design (installed) length is implied by free_length.


@dc.dataclass
class DamperDef:
    """Force against shaft speed, piecewise linear; speed > 0 is bump (compression).

    ``bump`` and ``rebound`` are lists of [speed m/s, force N] with speed >= 0,
    starting at [0, 0]; force is the magnitude resisting the motion.
    """

    bump: list[list[float]] = table("m/s, N")
    rebound: list[list[float]] = table("m/s, N")


@dc.dataclass
class BumpStopDef:
    """Progressive elastomer stop acting on the coilover: F = k * x^exponent past the gap."""

    gap: float = nonnegative(unit="m", doc="coilover compression from design before contact")
    stiffness: float = positive(unit="N/m^exponent")
    exponent: float = positive(unit="")


@dc.dataclass
class CoiloverDef:
    spring: SpringDef = dc.field(default_factory=SpringDef)
    damper: DamperDef = dc.field(default_factory=DamperDef)
    bump_stop: BumpStopDef = dc.field(default_factory=BumpStopDef)
    # Extension from the design length at which the damper tops out (a stiff
    # rebound stop, the same law as the bump stop).
    droop_travel: float = positive(unit="m")


@dc.dataclass
class RockerDef:
    mass: float = positive(unit="kg")
    inertia_about_axis: float = positive(unit="kg m^2")


@dc.dataclass
class TorsionBarGeometry:
    outer_diameter: float = positive(unit="m")
    inner_diameter: float = nonnegative(unit="m")
    length: float = positive(unit="m")
    shear_modulus: float = positive(unit="Pa")


@dc.dataclass
class AntiRollBarDef:
    """The bar's torsional rate, given directly or from its geometry (G J / L)."""

    enabled: bool = True
    rate: float | None = optional(None, unit="N m/rad")
    geometry: TorsionBarGeometry | None = optional(None)


@dc.dataclass
class UnsprungDef:
    """Masses that move with the wheel. Wishbone and link masses are lumped half
    on the upright, half on the chassis (the links are massless two-force members)."""

    upright_mass: float = positive(unit="kg")
    upright_inertia: list[float] = vector(3, "kg m^2", "[Ixx, Iyy, Izz]")
    wheel_mass: float = positive(unit="kg")
    wheel_inertia: list[float] = vector(3, "kg m^2", "[Ixx, Iyy (spin), Izz]")

    @property
    def mass(self) -> float:
        """Everything that moves with the wheel: the upright and the wheel, kg."""
        return self.upright_mass + self.wheel_mass


ROD_KINDS = ("pushrod", "pullrod")


@dc.dataclass
class HeaveSpringDef:
    """A heave (third) spring and damper between the axle's two rockers.

    It sees only their common motion: its travel is ``motion_ratio`` times the
    mean of the two coilovers' compressions from design, so it stiffens the
    axle in heave (and pitch) and does nothing in pure roll, where the two
    compressions cancel. Force at design is ``preload`` (compression); the
    spring unseats (no pull) below zero force; the damper is linear.
    """

    enabled: bool = optional(True)
    rate: float = positive(unit="N/m", doc="at the heave spring's own travel")
    motion_ratio: float = positive(1.0, "", "heave-spring travel per metre of mean coilover compression", optional=True)
    preload: float = nonnegative(0.0, "N", "compression force at design ride height", optional=True)
    damping: float = nonnegative(0.0, "N s/m", "linear heave damper at the spring's travel", optional=True)


@dc.dataclass
class AxleDef:
    """One axle: left-corner geometry and parts, the right mirrored."""

    axle: str = ""  # "front" or "rear"
    hardpoints: Hardpoints = dc.field(default_factory=Hardpoints)
    static_camber_deg: float = number(unit="deg", doc="negative: top of the wheel inboard")
    static_toe_deg: float = number(unit="deg", doc="positive: toe-in (front of the wheel inboard)")
    links: CornerLinks = dc.field(default_factory=CornerLinks)
    coilover: CoiloverDef = dc.field(default_factory=CoiloverDef)
    rocker: RockerDef = dc.field(default_factory=RockerDef)
    anti_roll_bar: AntiRollBarDef = dc.field(default_factory=AntiRollBarDef)
    unsprung: UnsprungDef = dc.field(default_factory=UnsprungDef)
    tire_file: str = ""
    # "pushrod" (today's default) or "pullrod": which way the rocker's rod runs.
    rod: str = optional("pushrod")
    heave_spring: HeaveSpringDef | None = optional(None)

    @property
    def has_heave_spring(self) -> bool:
        return self.heave_spring is not None and self.heave_spring.enabled
