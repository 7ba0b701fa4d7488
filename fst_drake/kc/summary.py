"""The K&C summary figures, computed from the rig's rows (the numbers in ``kc.csv``).

Every figure is an axle value: the mean of the left and right wheels, each in
its own mirror-symmetric sign convention (see :mod:`fst_drake.plant.wheel_measures`),
so a symmetric car gives the same number on both sides. Gradients at design
are either the exact instantaneous rates the kinematic solve gives (camber
gain, bump steer, motion ratio, roll centre, anti-geometry) or least-squares
slopes of a measured curve over a small window about design (track change,
wheel rate, roll stiffness), or over the whole load range (compliance).

Anti-dive, anti-lift and anti-squat follow from the side-view motion of the
point where each force acts, by virtual work (the same as the side-view
instant-centre construction): the share of the load transfer the links carry
is ``-F_x (dx/dz) / dW`` with ``dW = m a h / L``:

- front braking, outboard brakes (force at the patch, the upright reacting the
  torque): anti-dive = b (dx_patch/dz) L / h;
- rear braking, outboard brakes: anti-lift = -(1 - b) (dx_patch/dz) L / h;
- rear traction, inboard motors with driveshafts (force at the wheel centre,
  the chassis reacting the torque): anti-squat = -(dx_centre/dz) L / h,
  all the drive at the rear (the front is not driven);

with b the front share of the braking force, h the whole car's CG height and
L the wheelbase.
"""

from __future__ import annotations

import math

import numpy as np

from fst_drake.kc.rows import AXLES, columns_of

# Windows about design for the slopes of measured curves. Both lie inside the
# linear range of a typical FS coilover (bump stops and spring unseating are
# usually beyond 10 mm of wheel travel).
BUMP_WINDOW_M = 0.005
ROLL_WINDOW_DEG = 1.0

# Front share of the braking force when the car has no brakes description.
DEFAULT_BRAKE_FRONT_SHARE = 0.6

# What the signs mean, written into kc.json beside the figures.
CONVENTIONS = {
    "axes": "ISO 8855 vehicle axes (x forward, y left, z up), chassis held at its design pose; figures are "
    "axle means of the left and right wheels, each in the mirror-symmetric sense below",
    "travel": "wheel (contact point) travel relative to the chassis, positive in bump",
    "camber": "negative with the top of the wheel inboard; camber gain = camber change per mm of bump",
    "toe": "positive toe-in; bump steer = toe change per mm of bump",
    "steer": "the wheel's heading angle, positive to the left (ISO yaw)",
    "motion_ratio": "coilover compression per unit of wheel travel (spring / wheel)",
    "wheel_rate": "slope of the pad's vertical force against parallel travel, springs only (no tire), "
    "over +-5 mm of design",
    "roll": "opposite travel, roll angle positive with the left wheels up relative to the chassis; roll "
    "stiffness = slope of the pad forces' moment about x over +-1 deg, no tires",
    "roll_centre": "height above the ground (the design contact points) at design; lateral shift positive "
    "to the left per degree of roll",
    "kingpin": "axis through the upper and lower ball joints; caster positive with its top rearward, KPI "
    "positive with its top inboard, scrub radius positive when it meets the ground inboard of "
    "the contact point, mechanical trail positive when ahead of it",
    "anti_geometry": "percent of the longitudinal load transfer the links carry; negative = pro-dive, "
    "pro-lift, pro-squat",
    "ackermann_pct": "(inner - outer) / (ideal inner - outer) x 100 at half lock, steer angles from "
    "straight ahead; 100 = true Ackermann, 0 = parallel, negative = anti-Ackermann",
    "steering_ratio": "steering-wheel angle per mean front steer angle, on centre, rigid column",
    "compliance_steer": "steer (positive left) per kN of lateral force at every contact patch (positive "
    "left), steering wheel held; the same as toe-in per kN of force toward the centre "
    "line. Negative at the front and positive at the rear is compliance understeer",
    "compliance_camber": "camber change per kN of lateral force toward the car's centre line (the outer "
    "wheel in a corner); positive = the top of the wheel moves outward",
    "braking_compliance": "toe-in and camber change per kN of braking force at the contact patch",
    "traction_compliance": "toe-in and camber change per kN of tractive force at the rear wheel centres",
    "aligning_compliance_steer": "steer (positive left) per N m of torque about the vertical at the contact "
    "patch (positive counter-clockwise seen from above)",
    "stiffness_at_patch": "load per displacement of the upright's point at the contact patch, in the load's "
    "direction, steering wheel held",
}


def slope(x: np.ndarray, y: np.ndarray, window: float | None = None) -> float:
    """Least-squares slope of y on x, over |x| <= window if given (NaN rows ignored)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    keep = np.isfinite(x) & np.isfinite(y)
    if window is not None:
        keep &= np.abs(x) <= window + 1e-12
    if keep.sum() < 2:
        return math.nan
    return float(np.polyfit(x[keep], y[keep], 1)[0])


def _design(cols: dict, key: str, input_key: str) -> float:
    i = int(np.argmin(np.abs(cols[input_key])))
    if abs(cols[input_key][i]) > 1e-12:
        raise ValueError(f"the {input_key} sweep has no design point")
    return float(cols[key][i])


def _mean(values) -> float:
    return float(np.mean(values))


def car_cg(vehicle) -> tuple[float, np.ndarray]:
    """Total mass and CG (vehicle coordinates) of the whole car as the plant carries it."""
    return vehicle.mass_and_cg()


def brake_front_share(vehicle) -> tuple[float, str]:
    """Front share of the braking force at the ground, and where it came from."""
    if getattr(vehicle, "brakes", None) is None:
        return DEFAULT_BRAKE_FRONT_SHARE, "assumed (the car has no brakes description)"
    from fst_drake.forces.brakes import torque_capacities

    t_f, t_r = torque_capacities(1000.0, vehicle.brakes)  # any pedal force: the split is linear
    f_f = 2.0 * t_f / float(vehicle.front.hardpoints.wheel_center[2])
    f_r = 2.0 * t_r / float(vehicle.rear.hardpoints.wheel_center[2])
    return f_f / (f_f + f_r), "from brakes.yaml (balance bar, master cylinders, calipers, discs)"


def kinematic_summary(rows: list[dict], extras: dict, vehicle) -> tuple[dict, dict]:
    """Kinematic figures and the assumptions behind them."""
    b = columns_of(rows, "bump")
    r = columns_of(rows, "roll")
    s = columns_of(rows, "steer")
    out: dict = {}
    for axle, (cl, cr) in AXLES.items():
        both = (cl, cr)

        def d(q):  # noqa: E306 - value at design, per wheel
            return [_design(b, f"{c}_{q}", "bump_input_m") for c in both]

        out[f"camber_gain_{axle}_deg_per_mm"] = _mean(d("camber_rate_deg_per_m")) / 1000.0
        out[f"bump_steer_{axle}_deg_per_mm"] = _mean(d("toe_rate_deg_per_m")) / 1000.0
        out[f"track_change_{axle}_mm_per_mm"] = slope(b["bump_input_m"], b[f"{axle}_track_m"], BUMP_WINDOW_M)
        out[f"motion_ratio_{axle}"] = _mean(d("motion_ratio"))
        out[f"wheel_rate_{axle}_N_per_mm"] = (
            _mean([slope(b["bump_input_m"], b[f"{c}_pad_fz_N"], BUMP_WINDOW_M) for c in both]) / 1000.0
        )
        # Heights above the ground: the pads' surface at design (the contact points).
        ground = _mean([extras["design_pad_z"][c] for c in both])
        out[f"roll_centre_height_{axle}_m"] = _design(b, f"{axle}_roll_centre_z_m", "bump_input_m") - ground
        out[f"roll_centre_lateral_shift_{axle}_m_per_deg"] = slope(
            r["roll_input_deg"], r[f"{axle}_roll_centre_y_m"], ROLL_WINDOW_DEG
        )
        out[f"roll_stiffness_{axle}_Nm_per_deg"] = slope(
            r[f"{axle}_roll_deg"], r[f"{axle}_roll_moment_Nm"], ROLL_WINDOW_DEG
        )
        out[f"roll_stiffness_{axle}_no_arb_Nm_per_deg"] = slope(
            r[f"{axle}_roll_deg"], r[f"{axle}_roll_moment_no_arb_Nm"], ROLL_WINDOW_DEG
        )
        out[f"caster_{axle}_deg"] = _mean(d("caster_deg"))
        out[f"kpi_{axle}_deg"] = _mean(d("kpi_deg"))
        out[f"scrub_radius_{axle}_m"] = _mean(d("scrub_radius_m"))
        out[f"mechanical_trail_{axle}_m"] = _mean(d("mechanical_trail_m"))
        out[f"static_camber_{axle}_deg"] = _mean(d("camber_deg"))
        out[f"static_toe_{axle}_deg"] = _mean(d("toe_deg"))
        out[f"corner_load_{axle}_N"] = _mean(d("pad_fz_N"))
        # The layout's choices as the rig sees them: what moves with each wheel
        # (a hub motor rides on the upright) and the heave spring's share of the
        # wheel rate (its rate at the wheel in parallel bump, k r^2 MR^2 / 2).
        a = getattr(vehicle, axle)
        out[f"unsprung_mass_{axle}_kg"] = vehicle.unsprung_mass(cl)
        out[f"hub_motor_mass_{axle}_kg"] = vehicle.hub_motor_mass(cl)
        if a.has_heave_spring:
            hs = a.heave_spring
            out[f"heave_spring_wheel_rate_{axle}_N_per_mm"] = (
                hs.rate * (hs.motion_ratio * out[f"motion_ratio_{axle}"]) ** 2 / 2.0 / 1000.0
            )

    # Steering: each wheel's steer against the steering wheel, from the sweep.
    sw = s["steering_wheel_deg"]
    lock = float(np.max(np.abs(sw)))
    out["steering_ratio"] = float(extras["steering_ratio"])
    for name, frac in (("ackermann_pct", 0.5), ("ackermann_full_lock_pct", 1.0)):
        vals = [s["ackermann_pct"][int(np.argmin(np.abs(sw - sign * frac * lock)))] for sign in (1.0, -1.0)]
        out[name] = _mean(vals)
    out["ackermann_at_steering_wheel_deg"] = 0.5 * lock
    i_lock = int(np.argmax(sw))
    steer_l, steer_r = s["fl_steer_deg"][i_lock], s["fr_steer_deg"][i_lock]
    out["steering_wheel_lock_deg"] = lock
    out["steer_inner_at_lock_deg"] = float(max(steer_l, steer_r))
    out["steer_outer_at_lock_deg"] = float(min(steer_l, steer_r))
    # Overall ratio lock to lock: steering-wheel angle per mean front steer from straight ahead.
    i0 = int(np.argmin(np.abs(sw)))
    mean_lock = 0.5 * (steer_l - s["fl_steer_deg"][i0] + steer_r - s["fr_steer_deg"][i0])
    out["steering_ratio_to_lock"] = lock / mean_lock

    # Anti-geometry.
    m, cg = car_cg(vehicle)
    h = float(cg[2])
    L = float(extras["wheelbase"])
    share, share_source = brake_front_share(vehicle)
    front_patch = _mean([_design(b, f"{c}_patch_dx_per_dz", "bump_input_m") for c in AXLES["front"]])
    rear_patch = _mean([_design(b, f"{c}_patch_dx_per_dz", "bump_input_m") for c in AXLES["rear"]])
    rear_centre = _mean([_design(b, f"{c}_centre_dx_per_dz", "bump_input_m") for c in AXLES["rear"]])
    out["anti_dive_front_pct"] = 100.0 * share * front_patch * L / h
    out["anti_lift_rear_pct"] = -100.0 * (1.0 - share) * rear_patch * L / h
    out["anti_squat_rear_pct"] = -100.0 * rear_centre * L / h
    for axle, (cl, cr) in AXLES.items():
        for key, q in (
            ("front_view_ic_y", "fvic_y_m"),
            ("front_view_ic_z", "fvic_z_m"),
            ("side_view_ic_x", "svic_x_m"),
            ("side_view_ic_z", "svic_z_m"),
        ):
            vals = [_design(b, f"{c}_{q}", "bump_input_m") for c in (cl, cr)]
            if key == "front_view_ic_y":  # report the left-hand instant centre's y (outboard +)
                vals = [vals[0], -vals[1]]
            out[f"{key}_{axle}_m"] = _mean(vals)

    assumptions = {
        "cg_height_m": h,
        "cg_x_m": float(cg[0]),
        "total_mass_kg": m,
        "wheelbase_m": L,
        "brake_front_share": share,
        "brake_front_share_source": share_source,
        "drive_rear_share": _drive_rear_share(vehicle),
        "brakes": "outboard front and rear: braking force at the contact patch, the upright reacts the torque",
        "drive": _drive_text(vehicle),
        "rods": {axle: getattr(vehicle, axle).rod for axle in AXLES},
        "roll_centre_method": "geometric: the front-view force lines from each contact patch square to its "
        "motion (through the front-view instant centres), crossed",
        "loaded_radius_front_m": float(vehicle.front.hardpoints.wheel_center[2]),
        "loaded_radius_rear_m": float(vehicle.rear.hardpoints.wheel_center[2]),
    }
    return out, assumptions


def _drive_rear_share(vehicle) -> float:
    pt = vehicle.powertrain
    if pt is None or set(pt.driven_corners) == {"rl", "rr"}:
        return 1.0
    return 0.0 if set(pt.driven_corners) == {"fl", "fr"} else 0.5


def _drive_text(vehicle) -> str:
    pt = vehicle.powertrain
    wheels = "rear only" if pt is None or set(pt.driven_corners) == {"rl", "rr"} else ", ".join(pt.driven_corners)
    if pt is not None and pt.mount == "hub":
        return (
            f"{wheels}, hub motors with planetary gears on the uprights: the motor's mass is unsprung "
            "and the upright reacts its torque"
        )
    return (
        f"{wheels}, inboard chassis-mounted motors with driveshafts: tractive force at the wheel "
        "centre, the chassis reacts the torque"
    )


def compliance_summary(rows: list[dict]) -> dict:
    """Compliance figures: slopes over the whole load range of each test."""
    out: dict = {}
    lat = columns_of(rows, "lateral")
    brk = columns_of(rows, "braking")
    trc = columns_of(rows, "traction")
    aln = columns_of(rows, "aligning")
    for axle, (cl, cr) in AXLES.items():
        both = (cl, cr)
        if lat:
            f = lat["fy_input_N"] / 1000.0
            # Steer (ISO yaw) against Fy is mirror-symmetric; camber against the
            # inboard force is too (+Fy is inboard on the right wheel).
            out[f"compliance_steer_{axle}_deg_per_kN"] = _mean([slope(f, lat[f"{c}_steer_change_deg"]) for c in both])
            out[f"compliance_camber_{axle}_deg_per_kN"] = _mean(
                [-slope(f, lat[f"{cl}_camber_change_deg"]), slope(f, lat[f"{cr}_camber_change_deg"])]
            )
            out[f"lateral_stiffness_{axle}_N_per_mm"] = (
                _mean([1.0 / slope(lat["fy_input_N"], lat[f"{c}_patch_disp_y_m"]) for c in both]) / 1000.0
            )
        if brk:
            f = brk["braking_input_N"] / 1000.0
            out[f"braking_compliance_steer_{axle}_deg_per_kN"] = _mean(
                [slope(f, brk[f"{c}_toe_change_deg"]) for c in both]
            )
            out[f"braking_compliance_camber_{axle}_deg_per_kN"] = _mean(
                [slope(f, brk[f"{c}_camber_change_deg"]) for c in both]
            )
            out[f"longitudinal_stiffness_{axle}_N_per_mm"] = (
                _mean([-1.0 / slope(brk["braking_input_N"], brk[f"{c}_patch_disp_x_m"]) for c in both]) / 1000.0
            )
        if aln:
            out[f"aligning_compliance_steer_{axle}_deg_per_Nm"] = _mean(
                [slope(aln["mz_input_Nm"], aln[f"{c}_steer_change_deg"]) for c in both]
            )
    if trc:
        f = trc["traction_input_N"] / 1000.0
        out["traction_compliance_steer_rear_deg_per_kN"] = _mean(
            [slope(f, trc[f"{c}_toe_change_deg"]) for c in AXLES["rear"]]
        )
        out["traction_compliance_camber_rear_deg_per_kN"] = _mean(
            [slope(f, trc[f"{c}_camber_change_deg"]) for c in AXLES["rear"]]
        )
    return out
