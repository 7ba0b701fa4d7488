"""The static settle: the car lowered onto flat ground and left to come to rest.

Results: each corner's vertical load, the ride-height change at each axle,
camber and toe as settled, coilover lengths and forces, and every link's axial
force ({corner}_{link}_N, positive in tension).
"""

from __future__ import annotations

import numpy as np

from fst_drake.plant.layout import CORNERS


def make_stop_condition(scenario, cd):
    """Stop when every velocity but the wheels' spin is under the tolerance (after ``min_time``);
    a car still moving at the end of ``duration`` did not settle: status ``diverged``."""
    tol = scenario.static.settle_speed_tol
    t_min = scenario.static.min_time
    nq = cd.car.layout.nq
    spin = set(cd.car.layout.wheel_spin_v.values())
    others = [i for i in range(nq, nq + cd.car.layout.nv) if i not in spin]

    end = scenario.duration

    def settled(t, x):
        fastest = float(np.max(np.abs(x[others])))
        if t >= t_min and fastest < tol:
            return ("ok", f"settled at t = {t:.2f} s")
        if t >= end - 1e-9:
            # Out of time and still moving: no equilibrium to report (nor to start an event from).
            return ("diverged", f"did not settle within {end:g} s: a velocity of {fastest:.3g} (m/s or rad/s) "
                                f"is left, above settle_speed_tol = {tol:g}")
        return None

    return settled


def results(run) -> dict:
    ch = run.channels
    last = {k: float(v[-1]) for k, v in ch.items() if len(v)}
    out: dict = {"settled": run.reason.startswith("settled")}
    loads = {f"{c}_Fz_N": last[f"{c}_Fz_N"] for c in CORNERS}
    out["wheel_loads_N"] = loads
    total = sum(loads.values())
    out["total_load_N"] = total
    out["front_share"] = (loads["fl_Fz_N"] + loads["fr_Fz_N"]) / total if total > 0 else None
    # Ride height: the chassis reference plane's height above the ground at each
    # axle, relative to design (0 at design; negative: the car sits lower).
    x_rear = run.vehicle.rear.hardpoints.wheel_center[0]
    out["ride_height_change_front_m"] = last["z_m"]
    out["ride_height_change_rear_m"] = last["z_m"] - np.sin(last["pitch_rad"]) * x_rear
    out["chassis_z_m"] = last["z_m"]
    out["pitch_rad"] = last["pitch_rad"]
    out["camber_rad"] = {c: last[f"{c}_camber_rad"] for c in CORNERS}
    out["toe_rad"] = {c: last[f"{c}_toe_rad"] for c in CORNERS}
    out["coilover_length_m"] = {c: last[f"{c}_coilover_length_m"] for c in CORNERS}
    out["spring_force_N"] = {c: last[f"{c}_spring_N"] for c in CORNERS}
    out["link_forces_N"] = {l.channel: last[l.channel] for l in run.cd.car.links()}
    return out
