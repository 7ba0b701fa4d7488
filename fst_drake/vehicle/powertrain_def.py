"""The electric powertrain's description (``powertrain.yaml``) and its checks.

One motor with its own single-ratio gearbox per driven wheel (the rear pair by
default, or all four). Each motor is ``inboard`` (on the chassis, driving the
wheel through a driveshaft: the reaction goes into the chassis) or ``hub``
(on the upright with its planetary gear: its mass and inertia are unsprung
and its reaction goes into the upright). The file gives the motor's
torque-speed envelope, the gearbox, the accumulator's power limit, the
throttle pedal map, the left/right torque split (equal or yaw-rate torque
vectoring), the front/rear split of a four-wheel-drive car, and the optional
traction control and regenerative braking (on every driven wheel). Units are SI except
motor speeds, which are in rpm as on every motor data sheet.

:func:`validate` rejects physically meaningless values with an
:class:`~fst_drake.errors.InputError` naming the file and key.
"""

# No ``from __future__ import annotations`` in this module: Drake's
# yaml_load_typed reads the dataclass field types and needs real types, not
# the strings that import would turn them into.

import math
from dataclasses import dataclass, field

from fst_drake.errors import InputError
from fst_drake.vehicle import battery_def, motor_map_def
from fst_drake.vehicle.battery_def import BatteryDef
from fst_drake.vehicle.motor_map_def import EfficiencyMapDef
from fst_drake.vehicle.yaml_io import nonnegative, number, optional, positive, table

RPM_TO_RADPS = 2.0 * math.pi / 60.0
TORQUE_SPLITS = ("equal", "torque_vectoring")
AXLE_SPLITS = ("load", "equal")
# The corner order used everywhere (fst_drake.plant.layout.CORNERS; the
# description layer sits below the plant and cannot import it).
CORNER_ORDER = ("fl", "fr", "rl", "rr")
# Accepted names of the two mounts; "chassis" and "upright" are the older
# spellings of "inboard" and "hub" and mean the same.
MOUNTS = {"inboard": "inboard", "chassis": "inboard", "hub": "hub", "upright": "hub"}


@dataclass
class MotorDef:
    """One traction motor with its inverter (both motors are alike)."""

    peak_torque_Nm: float = positive(115.0, "N m", "peak shaft torque below base speed")
    base_speed_rpm: float = positive(5000.0, "rpm", "corner speed: peak torque meets peak power")
    peak_power_W: float = positive(60200.0, "W", "peak mechanical shaft power above base speed")
    max_speed_rpm: float = positive(6500.0, "rpm", "torque is zero at and above this speed")
    speed_limit_fade_rpm: float = positive(200.0, "rpm", "torque fades linearly to zero over this band below max speed")
    rotor_inertia_kgm2: float = positive(0.005, "kg m^2", "rotor spin inertia about its own axis")
    efficiency: float = positive(0.92, "", "motor x inverter efficiency, electrical -> mechanical")
    # Efficiency against torque and speed; when given it replaces ``efficiency``.
    efficiency_map: EfficiencyMapDef | None = optional(None)


@dataclass
class GearboxDef:
    """The single-ratio reduction between a motor and its wheel."""

    ratio: float = positive(3.9, "", "motor speed / wheel speed")
    efficiency: float = positive(0.95, "", "mechanical efficiency motor shaft -> wheel")


@dataclass
class AccumulatorDef:
    """The limits the accumulator (and the rules) put on both motors together, and its cells.

    Both power limits are at the accumulator's terminals (where the FS energy
    meter measures), which is the inverters' DC input: no loss is modelled in
    the cables between them. Without ``battery`` the accumulator is an ideal
    source (no voltage, no state of charge).
    """

    power_limit_W: float = positive(80000.0, "W", "electrical power drawn by both inverters")
    regen_power_limit_W: float = nonnegative(20000.0, "W", "electrical power fed back by both inverters")
    battery: BatteryDef | None = optional(None)


@dataclass
class TorqueVectoringDef:
    """Yaw-rate torque vectoring: a PI on the error to a bicycle-model yaw rate."""

    target_understeer_gradient_rad_per_mps2: float = number(0.0009, "rad/(m/s^2)")
    max_lateral_accel_mps2: float = positive(15.0, "m/s^2", "caps the reference yaw rate at a_max / v")
    kp_yaw_moment_Nm_per_radps: float = nonnegative(3000.0, "N m/(rad/s)")
    ki_yaw_moment_Nm_per_rad: float = nonnegative(15000.0, "N m/rad")
    max_yaw_moment_Nm: float = nonnegative(800.0, "N m")
    min_speed_mps: float = positive(3.0, "m/s", "torque vectoring is off (and reset) below this speed")


@dataclass
class TractionControlDef:
    """Launch and traction control: each driven wheel held near a slip-ratio target."""

    enabled: bool = False
    target_slip_ratio: float = positive(0.12, "")
    slip_speed_floor_mps: float = positive(3.0, "m/s", "slip is referred to at least this speed (launch)")
    kp_Nm_per_radps: float = nonnegative(30.0, "N m/(rad/s)", "wheel torque cut per wheel overspeed")
    ki_Nm_per_rad: float = nonnegative(600.0, "N m/rad")


@dataclass
class RegenDef:
    """Regenerative braking blended onto the brake pedal (on top of the hydraulics)."""

    enabled: bool = False
    max_motor_torque_Nm: float = nonnegative(60.0, "N m", "generator torque per motor at full request")
    pedal_force_for_max_N: float = positive(400.0, "N", "brake pedal force for the full regen request")
    min_speed_mps: float = positive(1.39, "m/s", "no regeneration below this speed; full above twice it")


@dataclass
class PowertrainDef:
    """The whole powertrain file."""

    motor: MotorDef = field(default_factory=MotorDef)
    gearbox: GearboxDef = field(default_factory=GearboxDef)
    accumulator: AccumulatorDef = field(default_factory=AccumulatorDef)
    # [pedal travel 0..1, fraction of the torque available at the current speed 0..1]
    throttle_map: list[list[float]] = table("1", "pedal -> fraction of available torque")
    torque_split: str = "equal"
    # "inboard" (or "chassis"): motors on the chassis driving the wheels through
    # driveshafts (the reaction goes into the chassis); "hub" (or "upright"):
    # motors in the wheels with their planetary gears (into the upright).
    motor_mount: str = optional("chassis")
    # Which wheels have a motor: left/right pairs, the rear pair by default.
    driven_wheels: list[str] = optional(lambda: ["rl", "rr"])
    # Front/rear split of a four-wheel-drive car: "load" (torque in proportion
    # to the axle loads the controller estimates from its static weight split
    # and the longitudinal weight transfer) or "equal" (every motor alike).
    axle_split: str = optional("load")
    # A hub motor with its planetary gear, per wheel: stator, housing and gear
    # mass and inertia carried by the upright (the rotor's spin inertia is
    # motor.rotor_inertia_kgm2, reflected through the ratio). Ignored inboard.
    hub_motor_mass_kg: float = optional(0.0, unit="kg", nonnegative=True)
    hub_motor_inertia_kgm2: list[float] = optional(
        lambda: [0.0, 0.0, 0.0], length=3, unit="kg m^2", what="[Ixx, Iyy, Izz]", nonnegative=True
    )
    torque_vectoring: TorqueVectoringDef = optional(TorqueVectoringDef)
    traction_control: TractionControlDef = optional(TractionControlDef)
    regen: RegenDef = optional(RegenDef)

    @property
    def mount(self) -> str:
        """``inboard`` or ``hub`` (whichever spelling the file used)."""
        return MOUNTS[self.motor_mount]

    @property
    def driven_corners(self) -> tuple[str, ...]:
        """The driven corners in the plant's corner order (fl, fr, rl, rr)."""
        return tuple(c for c in CORNER_ORDER if c in self.driven_wheels)

    def hub_mass_on(self, corner: str) -> float:
        """Mass (kg) a hub motor adds to this corner's upright (0 inboard or undriven)."""
        return self.hub_motor_mass_kg if self.mount == "hub" and corner in self.driven_wheels else 0.0

    @property
    def reflected_rotor_inertia_kgm2(self) -> float:
        """Rotor inertia seen at the wheel: I_rotor * ratio^2."""
        return self.motor.rotor_inertia_kgm2 * self.gearbox.ratio**2


def validate(d: PowertrainDef, file: str) -> None:
    """Raise InputError for values that make no physical sense together."""
    m, g = d.motor, d.gearbox

    def fraction(key: str, value: float) -> None:
        if not 0.0 < value <= 1.0:
            raise InputError(file, key, f"expected an efficiency in (0, 1], got {value!r}")

    if d.motor_mount not in MOUNTS:
        raise InputError(
            file,
            "motor_mount",
            f"expected 'inboard' (or 'chassis': driveshafts) or 'hub' "
            f"(or 'upright': hub motors), got {d.motor_mount!r}",
        )
    bad = [c for c in d.driven_wheels if c not in CORNER_ORDER]
    if bad or not d.driven_wheels or len(set(d.driven_wheels)) != len(d.driven_wheels):
        raise InputError(
            file, "driven_wheels", f"expected distinct corners from fl, fr, rl, rr, got {list(d.driven_wheels)!r}"
        )
    for axle, pair in (("front", ("fl", "fr")), ("rear", ("rl", "rr"))):
        if (pair[0] in d.driven_wheels) != (pair[1] in d.driven_wheels):
            # One description per axle (the right corner mirrors the left).
            raise InputError(
                file,
                "driven_wheels",
                f"expected both {axle} wheels or neither (left/right pairs), got {list(d.driven_wheels)!r}",
            )
    if d.axle_split not in AXLE_SPLITS:
        raise InputError(file, "axle_split", f"expected one of {', '.join(AXLE_SPLITS)}, got {d.axle_split!r}")
    if d.mount == "hub" and d.hub_motor_mass_kg > 40.0:
        raise InputError(
            file,
            "hub_motor_mass_kg",
            f"expected kg per wheel (an FS hub motor with its gear is ~3-6 kg), got {d.hub_motor_mass_kg!r}",
        )
    fraction("motor.efficiency", m.efficiency)
    if m.efficiency_map is not None:
        motor_map_def.validate(m.efficiency_map, file)
    if d.accumulator.battery is not None:
        battery_def.validate(d.accumulator.battery, file)
    fraction("gearbox.efficiency", g.efficiency)
    if m.base_speed_rpm >= m.max_speed_rpm:
        raise InputError(
            file,
            "motor.base_speed_rpm",
            f"expected below motor.max_speed_rpm ({m.max_speed_rpm!r}), got {m.base_speed_rpm!r}",
        )
    corner_power = m.peak_torque_Nm * m.base_speed_rpm * RPM_TO_RADPS
    # Peak torque, base speed and peak power describe one corner of the
    # envelope; if they disagree the envelope would jump at base speed.
    if abs(corner_power - m.peak_power_W) > 0.02 * m.peak_power_W:
        raise InputError(
            file,
            "motor.peak_power_W",
            f"expected peak_torque_Nm x base speed = {corner_power:.0f} W (within 2 %), got {m.peak_power_W!r}",
        )
    if m.speed_limit_fade_rpm >= m.max_speed_rpm - m.base_speed_rpm:
        raise InputError(
            file,
            "motor.speed_limit_fade_rpm",
            f"expected less than max_speed_rpm - base_speed_rpm "
            f"({m.max_speed_rpm - m.base_speed_rpm:g}), got {m.speed_limit_fade_rpm!r}",
        )
    if m.rotor_inertia_kgm2 > 1.0:
        raise InputError(
            file,
            "motor.rotor_inertia_kgm2",
            f"expected kg m^2 (a traction motor rotor is ~1e-3..5e-2), got {m.rotor_inertia_kgm2!r}",
        )
    if g.ratio > 30.0:
        raise InputError(file, "gearbox.ratio", f"expected a single-stage FS reduction (< 30), got {g.ratio!r}")

    tm = d.throttle_map
    if len(tm) < 2:
        raise InputError(file, "throttle_map", f"expected at least 2 [pedal, fraction] pairs, got {len(tm)}")
    if tm[0][0] != 0.0 or tm[-1][0] != 1.0:
        raise InputError(file, "throttle_map", "expected pedal values from 0 to 1 (first 0, last 1)")
    for i, (_, y) in enumerate(tm):
        if not 0.0 <= y <= 1.0:
            raise InputError(file, f"throttle_map[{i}]", f"expected a torque fraction in [0, 1], got {y!r}")
    if any(b[1] < a[1] for a, b in zip(tm, tm[1:])):
        raise InputError(file, "throttle_map", "expected torque fractions that never fall with pedal travel")

    if d.torque_split not in TORQUE_SPLITS:
        raise InputError(file, "torque_split", f"expected one of {', '.join(TORQUE_SPLITS)}, got {d.torque_split!r}")
    tc = d.traction_control
    if not tc.target_slip_ratio < 1.0:
        raise InputError(
            file,
            "traction_control.target_slip_ratio",
            f"expected a slip ratio below 1 (peak grip is near 0.1), got {tc.target_slip_ratio!r}",
        )
    if d.regen.enabled and d.regen.max_motor_torque_Nm > m.peak_torque_Nm:
        raise InputError(
            file,
            "regen.max_motor_torque_Nm",
            f"expected at most motor.peak_torque_Nm ({m.peak_torque_Nm!r}), got {d.regen.max_motor_torque_Nm!r}",
        )
