"""What an engineer checks first on a new car: ``fst-drake check --vehicle DIR``.

The car is loaded (every file's schema and physical checks), then measured on
a short programme of the K&C rig's kinematic tests (rigid links, chassis
held): masses and CG, axle loads, wheel and ride rates, ride frequencies, roll
stiffness and its distribution, roll centres, steering ratio; and from the
link descriptions each link's axial stiffness and Euler buckling load. Values
outside what Formula Student cars use are flagged with the range and where it
comes from (a rule or common practice), so a typo in a spreadsheet export
shows before a simulation runs.
"""

from __future__ import annotations

import dataclasses as dc
import math

from fst_drake.constants import G
from fst_drake.kc.kinematic_tests import KinematicProgramme, run_kinematics
from fst_drake.kc.run import rigid_car
from fst_drake.kc.summary import kinematic_summary
from fst_drake.plant.geometry import corner_geometry
from fst_drake.structures.link_stiffness import link_stiffness
from fst_drake.tires.tir_file import read_tir
from fst_drake.vehicle.suspension_def import LINK_NAMES
from fst_drake.vehicle.vehicle import Vehicle

# A short programme: the figures need only the slopes at design.
CHECK_PROGRAMME = KinematicProgramme(
    bump_m=(-0.005, -0.0025, 0.0, 0.0025, 0.005),
    roll_deg=(-1.0, -0.5, 0.0, 0.5, 1.0),
    steer_points=4,
    steer_centre_step_deg=0.5,
)

# (low, high, why) for the figures an FS car keeps inside; outside is a warning.
RANGES = {
    "total_mass_with_driver_kg": (200.0, 360.0, "FS cars are about 240-330 kg with the driver"),
    "cg_height_m": (0.20, 0.35, "FS cars' CG is about 0.24-0.30 m high"),
    "front_weight_share": (0.40, 0.56, "FS cars carry about 42-52 % on the front axle"),
    "wheelbase_m": (1.525, 1.80, "FS rules: a wheelbase of at least 1525 mm"),
    "ride_frequency_front_Hz": (2.0, 6.0, "FS cars ride at about 2.5-5 Hz"),
    "ride_frequency_rear_Hz": (2.0, 6.0, "FS cars ride at about 2.5-5 Hz"),
    "roll_stiffness_front_share": (0.35, 0.70, "a front share of about 45-60 % is usual"),
    "roll_centre_height_front_m": (-0.03, 0.12, "FS roll centres are about 0-100 mm up"),
    "roll_centre_height_rear_m": (-0.03, 0.15, "FS roll centres are about 0-120 mm up"),
    "steering_ratio": (3.0, 9.0, "FS steering ratios are about 4-7:1"),
    "motion_ratio_front": (0.4, 1.5, "installation ratios of about 0.5-1.2 are usual"),
    "motion_ratio_rear": (0.4, 1.5, "installation ratios of about 0.5-1.2 are usual"),
}
# A link that can be pushed and whose Euler load is below this is flagged:
# FS design load cases (a 3 g bump, 1.5 g braking or cornering) put about
# 1-4 kN of compression on a wishbone leg, tie rod or pushrod (engineering
# estimate; fst-drake loadcase gives the car's own figures).
MIN_BUCKLING_N = 3000.0


@dc.dataclass
class CheckReport:
    """The figures (name -> value, units in the name), the link table and the warnings."""

    vehicle: Vehicle
    figures: dict
    links: list[dict]
    warnings: list[str]

    def lines(self) -> list[str]:
        """The report as text lines."""
        v, f = self.vehicle, self.figures
        pt = v.powertrain
        out = [f"check of {v.files.name or v.folder.name} ({v.folder})", "", "layout"]
        if pt is not None:
            out.append(
                f"  driven wheels: {', '.join(pt.driven_corners)}, {pt.mount} motors"
                + (f" ({pt.hub_motor_mass_kg:g} kg each on the upright)" if pt.mount == "hub" else "")
            )
        for axle in ("front", "rear"):
            a = getattr(v, axle)
            hs = (
                f", heave spring {a.heave_spring.rate / 1000:g} N/mm (preload {a.heave_spring.preload:g} N)"
                if a.has_heave_spring
                else ""
            )
            out.append(f"  {axle}: {a.rod}, anti-roll bar {'on' if a.anti_roll_bar.enabled else 'off'}{hs}")
        if v.aero is not None:
            out.append(
                f"  aero: CL A {v.aero.cla_m2:g} m^2, CD A {v.aero.cda_m2:g} m^2"
                + (", ride-height map" if v.aero.map is not None else ", constant coefficients")
            )
        out += ["", "figures"]
        for name, value in f.items():
            flag = "  <-- see warnings" if name in RANGES and not RANGES[name][0] <= value <= RANGES[name][1] else ""
            out.append(f"  {name}: {value:.4g}{flag}")
        out += ["", "links (axial stiffness, Euler buckling load)"]
        for row in self.links:
            out.append(
                f"  {row['axle']} {row['link']}: {row['length_m'] * 1000:.0f} mm, {row['material']}, "
                f"{row['stiffness_N_per_m'] / 1e6:.1f} kN/mm, buckles at {row['buckling_N'] / 1000:.1f} kN"
            )
        out += ["", f"warnings: {len(self.warnings) or 'none'}"] + [f"  {w}" for w in self.warnings]
        return out


def check_vehicle(vehicle: Vehicle) -> CheckReport:
    """Measure ``vehicle`` and flag what is outside the usual FS ranges."""
    rows, extras = run_kinematics(rigid_car(vehicle), CHECK_PROGRAMME)
    kin, _ = kinematic_summary(rows, extras, vehicle)
    mass, cg = vehicle.mass_and_cg()
    wheelbase = float(extras["wheelbase"])
    front_share = float((cg[0] - vehicle.rear.hardpoints.wheel_center[0]) / wheelbase)
    f: dict = {
        "total_mass_with_driver_kg": mass,
        "total_mass_without_driver_kg": mass - vehicle.chassis.driver.mass,
        "cg_x_m": float(cg[0]),
        "cg_y_m": 0.0 if abs(cg[1]) < 1e-12 else float(cg[1]),
        "cg_height_m": float(cg[2]),
        "front_weight_share": front_share,
        "wheelbase_m": wheelbase,
        "track_front_m": float(extras["design_track"]["front"]),
        "track_rear_m": float(extras["design_track"]["rear"]),
        "axle_load_front_N": mass * G * front_share,
        "axle_load_rear_N": mass * G * (1.0 - front_share),
    }
    for axle, corner in (("front", "fl"), ("rear", "rl")):
        a = getattr(vehicle, axle)
        unsprung = vehicle.unsprung_mass(corner)
        wheel_rate = kin[f"wheel_rate_{axle}_N_per_mm"] * 1000.0
        k_tire = read_tir(vehicle.tire_path(axle)).number("VERTICAL", "VERTICAL_STIFFNESS", 0.0) or math.inf
        ride = 1.0 / (1.0 / wheel_rate + 1.0 / k_tire)
        corner_load = mass * G * (front_share if axle == "front" else 1.0 - front_share) / 2.0
        sprung_corner = corner_load / G - unsprung
        f[f"unsprung_mass_{axle}_kg"] = unsprung
        f[f"hub_motor_mass_{axle}_kg"] = vehicle.hub_motor_mass(corner)
        f[f"motion_ratio_{axle}"] = kin[f"motion_ratio_{axle}"]
        f[f"wheel_rate_{axle}_N_per_mm"] = wheel_rate / 1000.0
        if a.has_heave_spring:
            f[f"heave_spring_wheel_rate_{axle}_N_per_mm"] = kin[f"heave_spring_wheel_rate_{axle}_N_per_mm"]
        f[f"tire_rate_{axle}_N_per_mm"] = k_tire / 1000.0
        f[f"ride_rate_{axle}_N_per_mm"] = ride / 1000.0
        f[f"ride_frequency_{axle}_Hz"] = math.sqrt(ride / sprung_corner) / (2.0 * math.pi)
        f[f"roll_stiffness_{axle}_Nm_per_deg"] = kin[f"roll_stiffness_{axle}_Nm_per_deg"]
        f[f"roll_centre_height_{axle}_m"] = kin[f"roll_centre_height_{axle}_m"]
    k_f, k_r = f["roll_stiffness_front_Nm_per_deg"], f["roll_stiffness_rear_Nm_per_deg"]
    f["roll_stiffness_front_share"] = k_f / (k_f + k_r)
    f["steering_ratio"] = kin["steering_ratio"]

    links = []
    for axle in ("front", "rear"):
        a = getattr(vehicle, axle)
        g = corner_geometry(a, "fl" if axle == "front" else "rl")
        for name in LINK_NAMES:
            ldef = getattr(a.links, name)
            ks = link_stiffness(ldef, vehicle.materials[ldef.material], g.link_length(name))
            label = ("tie_rod" if axle == "front" else "toe_rod") if name == "steer" else name
            if name == "pushrod" and a.rod == "pullrod":
                label = "pullrod"
            links.append(
                {
                    "axle": axle,
                    "link": label,
                    "material": ldef.material,
                    "length_m": ks.length,
                    "stiffness_N_per_m": ks.total,
                    "buckling_N": ks.euler_load(),
                }
            )

    warnings = []
    for name, (lo, hi, why) in RANGES.items():
        if name in f and not lo <= f[name] <= hi:
            warnings.append(f"{name} = {f[name]:.4g} is outside {lo:g}-{hi:g} ({why})")
    t_f, t_r = f["track_front_m"], f["track_rear_m"]
    if min(t_f, t_r) < 0.75 * max(t_f, t_r):
        warnings.append(
            f"the smaller track ({min(t_f, t_r):.3f} m) is under 75 % of the larger (FS rules: at least 75 %)"
        )
    for row in links:
        # A pullrod works in tension in service; every other link can be pushed.
        if row["link"] != "pullrod" and row["buckling_N"] < MIN_BUCKLING_N:
            warnings.append(
                f"{row['axle']} {row['link']} buckles at {row['buckling_N'] / 1000:.1f} kN, under "
                f"{MIN_BUCKLING_N / 1000:g} kN (FS design load cases push a link with about 1-4 kN; "
                "fst-drake loadcase gives this car's)"
            )
    return CheckReport(vehicle=vehicle, figures=f, links=links, warnings=warnings)
