"""The static settle: the car lowered onto flat ground and left to come to rest.

Results: each corner's vertical load, the ride-height change at each axle,
camber and toe as settled, coilover lengths and forces, and every link's axial
force ({corner}_{link}_N, positive in tension).
"""


import dataclasses as dc

import numpy as np

from fst_drake.assembly.settle import is_settled, non_spin_velocities
from fst_drake.events.base import Event
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.yaml_io import positive


@dc.dataclass
class StaticDef:
    # Settle until every velocity is below this, or until duration.
    settle_speed_tol: float = positive(1e-3, unit="m/s or rad/s", optional=True)
    min_time: float = positive(1.0, unit="s", optional=True)


def make_stop_condition(scenario, cd):
    tol = scenario.static.settle_speed_tol
    t_min = scenario.static.min_time
    others = non_spin_velocities(cd.car.layout)

    def settled(t, x, context):
        if t >= t_min and is_settled(x, others, tol):
            return ("ok", f"settled at t = {t:.2f} s")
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


def plots(run, folder) -> None:
    """The settle over time: tire loads (the standard plots need a moving car)."""
    from fst_drake.events import plots as event_plots

    event_plots.tire_loads(run, folder)


class Static(Event):
    """The static settle (this module's functions, bound to the event contract)."""

    name = "static"
    title = "static settle"
    settings = StaticDef
    make_stop_condition = staticmethod(make_stop_condition)
    results = staticmethod(results)
    plots = staticmethod(plots)


EVENT = Static()
