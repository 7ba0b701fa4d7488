"""The accumulator's plot: terminal power, voltage and state of charge over a run (matplotlib, no display).

The figure is made on the Agg canvas without pyplot, with fixed margins.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fst_drake.forces.battery import Battery, energy_summary
from fst_drake.output import figure, save_figure


def battery(
    run,
    folder: Path,
    x: np.ndarray | None = None,
    x_label: str = "time [s]",
    power_limit_W: float | None = None,
    title: str = "",
) -> Path | None:
    """``battery.png``: power (the limit and the peak marked), voltage (the lowest marked) and SOC.

    Against time unless ``x`` (e.g. the distance along a track) is given. Nothing
    is drawn for a run without the battery's channels.
    """
    ch = run.channels
    if "battery_power_W" not in ch or "battery_soc" not in ch:
        return None
    xs = np.asarray(ch["time_s"] if x is None else x, float)
    p = np.asarray(ch["battery_power_W"], float) / 1000.0
    v = np.asarray(ch["battery_voltage_V"], float)
    soc = np.asarray(ch["battery_soc"], float)
    e = energy_summary(ch)
    pt = getattr(getattr(run, "vehicle", None), "powertrain", None)
    if power_limit_W is None:
        power_limit_W = pt.accumulator.power_limit_W if pt is not None else None
    fig, ax = figure(8, 7.5, nrows=3, sharex=True)
    ax[0].plot(xs, p, lw=1, label="at the terminals")
    if power_limit_W is not None:
        ax[0].axhline(
            power_limit_W / 1000.0, color="tab:red", ls="--", lw=1, label=f"limit {power_limit_W / 1000.0:.0f} kW"
        )
    i = int(np.argmax(p))
    ax[0].plot(xs[i], p[i], "o", color="tab:red")
    ax[0].annotate(f"peak {p[i]:.1f} kW", (xs[i], p[i]), textcoords="offset points", xytext=(6, -14))
    ax[0].set_ylabel("battery power [kW]")
    ax[0].legend(loc="lower right")
    ax[0].set_title(
        f"{title + ': ' if title else ''}battery, {e['energy_used_kWh']:.3f} kWh used, "
        f"{e['energy_regen_kWh']:.3f} kWh regenerated"
    )
    ax[1].plot(xs, v, lw=1, label="at the terminals")
    bd = getattr(getattr(pt, "accumulator", None), "battery", None) if pt is not None else None
    if bd is not None:  # the open-circuit voltage: the gap to it is the sag, I R
        pack = Battery(bd)
        ax[1].plot(xs, [pack.ocv(s) for s in soc], "--", lw=1, color="0.4", label="open circuit")
        ax[1].legend(loc="lower left")
    j = int(np.argmin(v))
    ax[1].plot(xs[j], v[j], "o", color="tab:red")
    ax[1].annotate(f"lowest {v[j]:.0f} V", (xs[j], v[j]), textcoords="offset points", xytext=(-80, 8))
    ax[1].set_ylabel("voltage [V]")
    ax[2].plot(xs, soc * 100.0, lw=1)
    ax[2].plot(xs[-1], soc[-1] * 100.0, "o", color="tab:red")
    ax[2].annotate(
        f"final {soc[-1] * 100.0:.2f} %", (xs[-1], soc[-1] * 100.0), textcoords="offset points", xytext=(-70, 8)
    )
    ax[2].set_ylabel("state of charge [%]")
    ax[2].set_xlabel(x_label)
    path = Path(folder) / "battery.png"
    save_figure(fig, path)
    return path
