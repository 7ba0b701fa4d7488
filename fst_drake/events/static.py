"""The static settle: the car lowered onto flat ground and left to come to rest.

Results: each corner's vertical load, the ride-height change at each axle,
camber and toe as settled, coilover lengths and forces, and every link's axial
force ({corner}_{link}_N, positive in tension).
"""

import dataclasses as dc

import numpy as np

from fst_drake.assembly.settle import non_spin_velocities
from fst_drake.events.base import Event
from fst_drake.plant.layout import CORNERS
from fst_drake.vehicle.yaml_io import positive


@dc.dataclass
class StaticDef:
    # Settle until every velocity is below this, or until duration.
    settle_speed_tol: float = positive(1e-3, unit="m/s or rad/s", optional=True)
    min_time: float = positive(1.0, unit="s", optional=True)


def make_stop_condition(scenario, cd):
    """Stop when every velocity but the wheels' spin is under the tolerance (after ``min_time``);
    a car still moving at the end of ``duration`` did not settle: status ``diverged``."""
    tol = scenario.static.settle_speed_tol
    t_min = scenario.static.min_time
    others = non_spin_velocities(cd.car.layout)

    end = scenario.duration

    def settled(t, x, context):
        fastest = float(np.max(np.abs(x[others])))
        if t >= t_min and fastest < tol:
            return ("ok", f"settled at t = {t:.2f} s")
        if t >= end - 1e-9:
            # Out of time and still moving: no equilibrium to report (nor to start an event from).
            return (
                "diverged",
                f"did not settle within {end:g} s: a velocity of {fastest:.3g} (m/s or rad/s) "
                f"is left, above settle_speed_tol = {tol:g}",
            )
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
    """The settle (chassis height and the four wheel loads against time, the settle time marked)
    and the settled wheel loads, the front share on them."""
    from fst_drake.output import figure, save_figure

    res = run.results if getattr(run, "results", None) else results(run)
    ch = run.channels
    t = np.asarray(ch["time_s"])
    fig, (ax0, ax1) = figure(8, 6, nrows=2, sharex=True)
    ax0.plot(t, 1000.0 * np.asarray(ch["z_m"]), label="chassis origin height change")
    ax0.set_ylabel("height change [mm]")
    for c in CORNERS:
        ax1.plot(t, ch[f"{c}_Fz_N"], label=c)
    ax1.set_ylabel("vertical tire load [N]")
    ax1.set_xlabel("time [s]")
    state = "settled" if res.get("settled") else "NOT settled"
    ax0.set_title(
        f"static settle: {state} at t = {t[-1]:.2f} s, front share {100 * (res.get('front_share') or 0):.1f} %"
    )
    for a in (ax0, ax1):
        a.axvline(t[-1], color="k", lw=0.8, ls=":", label="end (settle reached)" if res.get("settled") else "end")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8, ncol=3)
    save_figure(fig, folder / "settle.png")

    loads = res["wheel_loads_N"]
    fig, ax = figure(6, 4)
    names = list(CORNERS)
    values = [loads[f"{c}_Fz_N"] for c in names]
    bars = ax.bar(names, values, color=["C0", "C0", "C1", "C1"])
    for b, v in zip(bars, values):
        ax.annotate(f"{v:.0f} N", (b.get_x() + b.get_width() / 2, v), ha="center", va="bottom", fontsize=9)
    ax.set_title(
        f"settled wheel loads: total {res['total_load_N']:.0f} N, "
        f"front share {100 * (res.get('front_share') or 0):.1f} %"
    )
    ax.set_xlabel("corner")
    ax.set_ylabel("vertical tire load [N]")
    ax.grid(True, axis="y", alpha=0.3)
    save_figure(fig, folder / "wheel_loads.png")


class Static(Event):
    """The static settle (this module's functions, bound to the event contract)."""

    name = "static"
    title = "static settle"
    settings = StaticDef
    make_stop_condition = staticmethod(make_stop_condition)
    results = staticmethod(results)
    plots = staticmethod(plots)


EVENT = Static()
