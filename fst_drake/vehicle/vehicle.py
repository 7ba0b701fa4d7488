"""The whole car: ``vehicle.yaml`` and the files it names, loaded and checked.

``load_vehicle(folder)`` returns a :class:`Vehicle` whose parts are the typed
dataclasses of each file. Every physical check that can be made without building
the plant is made here, and each failure is one :class:`InputError` line naming
the file and the key.
"""

import dataclasses as dc
import math
from pathlib import Path
from typing import Any

import numpy as np

from fst_drake.errors import InputError
from fst_drake.vehicle import aero_def, brakes_def, lateral_limit_def, powertrain_def
from fst_drake.vehicle.chassis_def import ChassisDef, MaterialDef, SteeringDef
from fst_drake.vehicle.suspension_def import LINK_ENDS, AxleDef, Hardpoints
from fst_drake.vehicle.yaml_io import apply_overrides, load_typed, optional, read_yaml

# Built-in car, shipped inside the repository.
DEFAULT_VEHICLE_DIR = Path(__file__).resolve().parents[2] / "models" / "fst05e"

# Closer than this, two hardpoints are "the same point" (0.5 mm).
COINCIDENT_TOL_M = 5e-4


@dc.dataclass
class VehicleFiles:
    """``vehicle.yaml``: the car's name and which file holds each part."""

    name: str = ""
    description: str = ""
    chassis: str = "chassis.yaml"
    front: str = "suspension_front.yaml"
    rear: str = "suspension_rear.yaml"
    steering: str = "steering.yaml"
    materials: str = "materials.yaml"
    aero: str = optional("aero.yaml")
    powertrain: str = optional("powertrain.yaml")
    brakes: str = optional("brakes.yaml")


@dc.dataclass
class MaterialsFile:
    materials: dict[str, MaterialDef] = dc.field(default_factory=dict)


# Parts whose schema module also provides ``validate(obj, file)``.
_CHECKED_PARTS = {
    "aero": (aero_def.AeroDef, aero_def.validate),
    "powertrain": (powertrain_def.PowertrainDef, powertrain_def.validate),
    "brakes": (brakes_def.BrakesDef, brakes_def.validate),
}


@dc.dataclass
class Vehicle:
    """A loaded, validated car. ``folder`` is where its files are."""

    folder: Path
    files: VehicleFiles
    chassis: ChassisDef
    front: AxleDef
    rear: AxleDef
    steering: SteeringDef
    materials: dict[str, MaterialDef]
    aero: Any = None
    powertrain: Any = None
    brakes: Any = None
    # The lateral limit measured by the car's own events (lateral_limit_def: a file a command writes).
    lateral_limit: Any = None

    def axle(self, corner: str) -> AxleDef:
        return self.front if corner[0] == "f" else self.rear

    def file_of(self, part: str) -> str:
        return _display(self.folder / getattr(self.files, part))

    def tire_path(self, axle: str) -> Path:
        a = self.front if axle == "front" else self.rear
        return (self.folder / a.tire_file).resolve()

    def hub_motor_mass(self, corner: str) -> float:
        """Mass (kg) of the hub motor with its gear on this corner's upright (0 without one)."""
        return self.powertrain.hub_mass_on(corner) if self.powertrain is not None else 0.0

    def upright_mass(self, corner: str) -> float:
        """Mass (kg) the upright body carries: the upright itself and any hub motor."""
        return self.axle(corner).unsprung.upright_mass + self.hub_motor_mass(corner)

    def upright_inertia(self, corner: str) -> list[float]:
        """Central inertia [Ixx, Iyy, Izz] (kg m^2) of the upright with any hub motor
        (both centred on the wheel centre: the motor sits on the spin axis)."""
        inertia = list(self.axle(corner).unsprung.upright_inertia)
        if self.hub_motor_mass(corner) > 0.0:
            inertia = [a + b for a, b in zip(inertia, self.powertrain.hub_motor_inertia_kgm2)]
        return inertia

    def unsprung_mass(self, corner: str) -> float:
        """Mass (kg) moving with one wheel: upright, any hub motor and the wheel."""
        return self.upright_mass(corner) + self.axle(corner).unsprung.wheel_mass

    def mass_and_cg(self) -> tuple[float, np.ndarray]:
        """Total mass (kg) and CG (vehicle coordinates, m) of the car as the plant carries it."""
        parts = [(self.chassis.sprung.mass, self.chassis.sprung.cg), (self.chassis.driver.mass, self.chassis.driver.cg)]
        for axle, corners in ((self.front, ("fl", "fr")), (self.rear, ("rl", "rr"))):
            hp = axle.hardpoints
            for c, side in zip(corners, (1.0, -1.0)):
                wc = np.array(hp.wheel_center) * [1.0, side, 1.0]
                parts.append((self.unsprung_mass(c), wc))
                parts.append((axle.rocker.mass, np.array(hp.rocker_pivot) * [1.0, side, 1.0]))
        rack = np.array(self.front.hardpoints.steer_inboard) * [1.0, 0.0, 1.0]
        parts.append((self.steering.rack_mass, rack))
        m = sum(p[0] for p in parts)
        cg = sum(p[0] * np.asarray(p[1], float) for p in parts) / m
        return float(m), cg

    @property
    def total_mass(self) -> float:
        """The whole car with the driver, kg."""
        m = self.chassis.sprung.mass + self.chassis.driver.mass
        for a, (cl, cr) in ((self.front, ("fl", "fr")), (self.rear, ("rl", "rr"))):
            m += self.unsprung_mass(cl) + self.unsprung_mass(cr)
            m += 2 * a.rocker.mass
        m += self.steering.rack_mass
        return m

    @property
    def wheelbase_m(self) -> float:
        """Front to rear wheel centre along x, m."""
        return float(self.front.hardpoints.wheel_center[0] - self.rear.hardpoints.wheel_center[0])


def _display(path: Path) -> str:
    """Paths in messages: relative to the working directory when possible."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def load_vehicle(folder: "Path | str | None" = None, overrides: "list[str] | None" = None) -> "Vehicle":
    """Load and check a vehicle folder.

    ``overrides`` are ``--set`` items for the vehicle, ``vehicle.PART.KEY=VALUE``
    with PART one of the files named in vehicle.yaml (``front``, ``rear``,
    ``chassis``, ``steering``, ``materials``, ``aero``, ``powertrain``,
    ``brakes``), e.g. ``vehicle.front.anti_roll_bar.rate=400`` or
    ``vehicle.rear.hardpoints.lower_outboard[2]=0.15``.
    """
    folder = Path(folder) if folder is not None else DEFAULT_VEHICLE_DIR
    by_part: dict[str, list[str]] = {}
    for item in overrides or []:
        key = item.split("=", 1)[0]
        parts = key.split(".")
        if len(parts) < 3 or parts[0] != "vehicle":
            raise InputError("--set", key, "expected vehicle.PART.KEY=VALUE for a vehicle setting")
        part = parts[1]
        if part not in {f.name for f in dc.fields(VehicleFiles)} - {"name", "description"}:
            raise InputError(
                "--set",
                key,
                f"unknown vehicle part {part!r} (front, rear, chassis, steering, materials, aero, powertrain, brakes)",
            )
        by_part.setdefault(part, []).append(item.split(".", 2)[2])
    top = folder / "vehicle.yaml"
    if not folder.is_dir():
        raise InputError(_display(folder), None, "expected a vehicle folder containing vehicle.yaml")
    files = load_typed(top, VehicleFiles, display=_display(top))

    def part(name: str, cls: type):
        rel = getattr(files, name)
        path = folder / rel
        if not path.is_file():
            raise InputError(_display(top), name, f"names {rel!r}, which does not exist")
        data = apply_overrides(read_yaml(path), by_part.get(name, []), _display(path))
        return load_typed(path, cls, data=data, display=_display(path))

    chassis = part("chassis", ChassisDef)
    front = part("front", AxleDef)
    rear = part("rear", AxleDef)
    steering = part("steering", SteeringDef)
    materials = part("materials", MaterialsFile).materials
    vehicle = Vehicle(
        folder=folder.resolve(),
        files=files,
        chassis=chassis,
        front=front,
        rear=rear,
        steering=steering,
        materials=materials,
    )
    for name, (cls, validate) in _CHECKED_PARTS.items():
        obj = part(name, cls)
        validate(obj, vehicle.file_of(name))
        setattr(vehicle, name, obj)
    validate_vehicle(vehicle)
    if vehicle.aero is not None:
        aero_def.validate_map(
            vehicle.aero,
            vehicle.file_of("aero"),
            float(front.hardpoints.wheel_center[0]),
            float(rear.hardpoints.wheel_center[0]),
        )
    vehicle.lateral_limit = lateral_limit_def.read(folder)
    return vehicle


# ----------------------------------------------------------------------------
# Physical checks.


def validate_vehicle(v: Vehicle) -> None:
    _check_axle_names(v)
    for part in ("front", "rear"):
        axle = getattr(v, part)
        file = v.file_of(part)
        _check_hardpoints(axle.hardpoints, file)
        _check_links(axle, v.materials, file, v.file_of("materials"))
        _check_coilover(axle, file)
        _check_arb(axle, file)
        _check_rod(axle, file)
        tire = v.folder / axle.tire_file
        if not axle.tire_file or not tire.is_file():
            raise InputError(
                file, "tire_file", f"expected a .tir file next to the vehicle files, got {axle.tire_file!r}"
            )
        _check_six_links_locate_upright(axle, file)
    for name, mat in v.materials.items():
        if mat.laminate is None and mat.youngs_modulus is None:
            raise InputError(
                v.file_of("materials"),
                f"materials.{name}",
                "expected youngs_modulus (isotropic) or laminate (carbon fibre)",
            )
        if mat.laminate is not None:
            lam = mat.laminate
            if not lam.ply_angles_deg:
                raise InputError(
                    v.file_of("materials"),
                    f"materials.{name}.laminate.ply_angles_deg",
                    "expected at least one ply angle in degrees",
                )
            if not 0.0 < lam.resin_mass_fraction < 1.0:
                raise InputError(
                    v.file_of("materials"),
                    f"materials.{name}.laminate.resin_mass_fraction",
                    f"expected a fraction between 0 and 1, got {lam.resin_mass_fraction}",
                )
    s = v.steering
    if s.shaft.wall * 2 >= s.shaft.outer_diameter:
        raise InputError(v.file_of("steering"), "shaft.wall", "expected less than half the outer diameter")
    for key, m in (("sprung", v.chassis.sprung), ("driver", v.chassis.driver)):
        if any(not i > 0 for i in m.inertia):
            raise InputError(
                v.file_of("chassis"), f"{key}.inertia", f"expected three positive moments of inertia, got {m.inertia}"
            )
        if m.cg[2] <= 0:
            raise InputError(
                v.file_of("chassis"), f"{key}.cg", f"expected a CG above the ground (z > 0), got z = {m.cg[2]}"
            )


def _check_axle_names(v: Vehicle) -> None:
    for part, expected in (("front", "front"), ("rear", "rear")):
        axle = getattr(v, part)
        if axle.axle != expected:
            raise InputError(v.file_of(part), "axle", f"expected {expected!r}, got {axle.axle!r}")


def _check_hardpoints(hp: Hardpoints, file: str) -> None:
    pts = {f.name: np.asarray(getattr(hp, f.name), float) for f in dc.fields(hp) if f.name != "rocker_axis"}
    for name, p in pts.items():
        if name != "wheel_center" and p[1] <= 0:
            # Left-corner points must be on the left (y > 0) so the mirror is distinct.
            if name not in ("arb_bar_pivot",):
                raise InputError(
                    file, f"hardpoints.{name}", f"expected a left-corner point (y > 0 in metres), got y = {p[1]}"
                )
    if pts["wheel_center"][1] <= 0:
        raise InputError(file, "hardpoints.wheel_center", f"expected y > 0 (left corner), got {pts['wheel_center'][1]}")
    if pts["wheel_center"][2] <= 0:
        raise InputError(
            file,
            "hardpoints.wheel_center",
            f"expected the wheel centre above the ground (z > 0), got z = {pts['wheel_center'][2]}",
        )
    axis = np.asarray(hp.rocker_axis, float)
    if np.linalg.norm(axis) < 1e-9:
        raise InputError(file, "hardpoints.rocker_axis", "expected a non-zero direction")
    # Pairs that are the two ends of one link must not coincide (a zero-length link).
    link_ends = dict(
        LINK_ENDS,
        coilover=("coilover_rocker", "coilover_chassis"),
        arb_droplink=("arb_droplink_rocker", "arb_droplink_bar"),
    )
    for link, (a, b) in link_ends.items():
        if np.linalg.norm(pts[a] - pts[b]) < COINCIDENT_TOL_M:
            raise InputError(file, f"hardpoints.{b}", f"the {link} link has zero length: {b} coincides with {a}")
    # Points that must be distinct for the geometry to mean anything.
    distinct = [
        "lower_front_inboard",
        "lower_rear_inboard",
        "upper_front_inboard",
        "upper_rear_inboard",
        "lower_outboard",
        "upper_outboard",
        "steer_outboard",
        "pushrod_outboard",
        "rocker_pivot",
        "pushrod_inboard",
        "coilover_rocker",
    ]
    for i, a in enumerate(distinct):
        for b in distinct[i + 1 :]:
            if np.linalg.norm(pts[a] - pts[b]) < COINCIDENT_TOL_M:
                raise InputError(file, f"hardpoints.{b}", f"coincides with hardpoints.{a} (closer than 0.5 mm)")


def _check_links(axle: AxleDef, materials: dict, file: str, materials_file: str) -> None:
    for f in dc.fields(axle.links):
        link = getattr(axle.links, f.name)
        key = f"links.{f.name}"
        if link.material not in materials:
            known = ", ".join(sorted(materials)) or "none"
            raise InputError(
                file, f"{key}.material", f"expected a material from {materials_file} ({known}), got {link.material!r}"
            )
        if 2 * link.wall >= link.outer_diameter:
            raise InputError(
                file,
                f"{key}.wall",
                f"expected less than half the outer diameter ({link.outer_diameter} m), got {link.wall}",
            )
        mat = materials[link.material]
        if mat.laminate is not None and mat.laminate.ply_angles_deg:
            from fst_drake.structures.laminate import ply_properties

            t = ply_properties(mat.laminate).thickness_m * len(mat.laminate.ply_angles_deg)
            if abs(t - link.wall) > 0.15 * link.wall:
                raise InputError(
                    file,
                    f"{key}.wall",
                    f"expected the {link.material} laminate's cured thickness "
                    f"({t * 1000:.2f} mm from its plies) within 15 %, got {link.wall * 1000:.2f} mm",
                )
        if link.bond is not None and link.bond.insert_diameter > link.outer_diameter:
            raise InputError(file, f"{key}.bond.insert_diameter", "expected no more than the tube's outer diameter")
        if not link.end_fitting_stiffness > 0:
            raise InputError(
                file,
                f"{key}.end_fitting_stiffness",
                f"expected a positive stiffness in N/m, got {link.end_fitting_stiffness}",
            )


def _check_coilover(axle: AxleDef, file: str) -> None:
    c = axle.coilover
    hp = axle.hardpoints
    design_length = float(np.linalg.norm(np.subtract(hp.coilover_rocker, hp.coilover_chassis)))
    if c.spring.free_length < design_length:
        raise InputError(
            file,
            "coilover.spring.free_length",
            f"expected at least the installed length {design_length:.4f} m (a spring cannot pull), got {c.spring.free_length}",
        )
    for key, curve in (("bump", c.damper.bump), ("rebound", c.damper.rebound)):
        if len(curve) < 2 or curve[0] != [0.0, 0.0]:
            raise InputError(
                file, f"coilover.damper.{key}", "expected at least two [speed m/s, force N] points starting at [0, 0]"
            )
        if any(p[1] < 0 for p in curve) or any(b[1] < a[1] for a, b in zip(curve, curve[1:])):
            raise InputError(file, f"coilover.damper.{key}", "expected forces >= 0 that do not fall with speed")


def _check_rod(axle: AxleDef, file: str) -> None:
    """A pushrod runs up from the upright to its rocker, a pullrod down."""
    from fst_drake.vehicle.suspension_def import ROD_KINDS

    if axle.rod not in ROD_KINDS:
        raise InputError(file, "rod", f"expected one of {', '.join(ROD_KINDS)}, got {axle.rod!r}")
    hp = axle.hardpoints
    rise = hp.pushrod_inboard[2] - hp.pushrod_outboard[2]
    if axle.rod == "pushrod" and rise <= 0.0:
        raise InputError(
            file,
            "hardpoints.pushrod_inboard",
            f"expected a pushrod's rocker end above its upright end (rod: pushrod), got {rise:+.3f} m; "
            "set rod: pullrod for a rod that runs down to the rocker",
        )
    if axle.rod == "pullrod" and rise >= 0.0:
        raise InputError(
            file,
            "hardpoints.pushrod_inboard",
            f"expected a pullrod's rocker end below its upright end (rod: pullrod), got {rise:+.3f} m",
        )


def _check_arb(axle: AxleDef, file: str) -> None:
    arb = axle.anti_roll_bar
    if arb.rate is None and arb.geometry is None:
        raise InputError(file, "anti_roll_bar", "expected rate (N m/rad) or geometry")
    if arb.rate is not None and arb.rate <= 0:
        raise InputError(file, "anti_roll_bar.rate", f"expected a positive rate in N m/rad, got {arb.rate}")
    if arb.geometry is not None and arb.geometry.inner_diameter >= arb.geometry.outer_diameter:
        raise InputError(file, "anti_roll_bar.geometry.inner_diameter", "expected less than the outer diameter")


# The weakest direction in which the six links hold the upright, relative to the strongest
# (singular values of their Pluecker line matrix, moments about the wheel centre over its
# height): about 0.10 on the built-in car's axles. Under a tenth of that the upright is
# nearly free to move (two ball joints 10 mm apart give 0.007): refused, not simulated.
MIN_LINK_LOCATION_RATIO = 0.01


def _check_six_links_locate_upright(axle: AxleDef, file: str) -> None:
    """The six link lines must be independent (Pluecker rank 6), and clearly so, to locate the upright."""
    hp = axle.hardpoints
    wc = np.asarray(hp.wheel_center, float)
    scale = max(float(wc[2]), 1e-3)
    rows = []
    for a, b in LINK_ENDS.values():
        pa, pb = np.asarray(getattr(hp, a)), np.asarray(getattr(hp, b))
        u = (pb - pa) / np.linalg.norm(pb - pa)
        rows.append(np.concatenate([u, np.cross(pb - wc, u) / scale]))
    s = np.linalg.svd(np.array(rows), compute_uv=False)
    ratio = s[-1] / s[0]
    if ratio < MIN_LINK_LOCATION_RATIO:
        # Name the nearest two of the upright's points: the usual cause.
        outboard = sorted({b for _, b in LINK_ENDS.values()})
        pairs = [
            (np.linalg.norm(np.subtract(getattr(hp, p), getattr(hp, q))), p, q)
            for i, p in enumerate(outboard)
            for q in outboard[i + 1 :]
        ]
        d, p, q = min(pairs)
        near = d < 0.02
        raise InputError(
            file,
            f"hardpoints.{q}" if near else "hardpoints",
            f"expected six links that hold the upright in every direction, got lines that leave it "
            f"nearly free (weakest/strongest {ratio:.3g} < {MIN_LINK_LOCATION_RATIO}"
            + (f"; {q} is {1000 * d:.1f} mm from {p}" if near else "")
            + "): the corner cannot be assembled",
        )


def arb_rate(axle: AxleDef) -> float:
    """Torsional rate of the axle's bar (N m/rad): given, or G J / L from its geometry."""
    arb = axle.anti_roll_bar
    if arb.rate is not None:
        return float(arb.rate)
    g = arb.geometry
    J = math.pi / 32.0 * (g.outer_diameter**4 - g.inner_diameter**4)
    return g.shear_modulus * J / g.length


def write_resolved_vehicle(vehicle: Vehicle, folder: Path) -> None:
    """Write the car as it was used (after any --set overrides) to ``folder``.

    One YAML file per part, named as in vehicle.yaml, dumped from the loaded
    dataclasses, and every other file of the vehicle folder (the .tir files)
    copied: ``load_vehicle(folder)`` gives the same car back.
    """
    import shutil

    from pydrake.common.yaml import yaml_dump_typed

    folder = Path(folder)
    shutil.copytree(vehicle.folder, folder, ignore=shutil.ignore_patterns("*.yaml", "*.yml"))
    (folder / "vehicle.yaml").write_text(
        "# The car as this run used it (after any --set overrides).\n" + yaml_dump_typed(vehicle.files)
    )
    parts = {
        "chassis": vehicle.chassis,
        "front": vehicle.front,
        "rear": vehicle.rear,
        "steering": vehicle.steering,
        "materials": MaterialsFile(materials=vehicle.materials),
        "aero": vehicle.aero,
        "powertrain": vehicle.powertrain,
        "brakes": vehicle.brakes,
    }
    for name, obj in parts.items():
        if obj is not None:
            (folder / getattr(vehicle.files, name)).write_text(yaml_dump_typed(obj))
    measured = vehicle.folder / lateral_limit_def.FILE_NAME
    if measured.is_file():  # as measured: its hash says whether it is of this car (after any --set)
        shutil.copyfile(measured, folder / lateral_limit_def.FILE_NAME)
