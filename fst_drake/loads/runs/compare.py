"""``fst-drake compare``: two runs side by side (the rigid against the compliant car, say).

B's channels are interpolated onto A's samples, either by time or by distance
travelled (the integral of the speed: two cars on the same path at slightly
different speeds are compared at the same place). Outputs:

- ``results.csv``: the event results of both runs (summary.json) and B - A;
- ``comparison.csv``: per sample of A, each compared channel of A, B and B - A;
- ``comparison_summary.csv``: per window and channel, the means, the mean and
  RMS of B - A and its largest magnitude. The windows (in A's time) are the
  whole overlap, a ``window`` given on the command line, and for a skid pad
  the two timed laps (from the runs' line crossings), where the car is steady;
- ``plots/compare_*.png``.

Besides the recorded channels, each run gets the camber and toe its link
compliance accounts for (:mod:`fst_drake.loads.runs.compliance_series`), so the
compliance's own share can be told from the driver's steering and the
kinematics.
"""

from __future__ import annotations

import dataclasses as dc
import math
from pathlib import Path

import numpy as np

from fst_drake.output import write_csv
from fst_drake.loads.runs.compliance_series import compliance_angles
from fst_drake.loads.runs.envelopes import LINK_COLUMNS
from fst_drake.loads.reports.plots import compare_plot
from fst_drake.events.run_folder import RunFolder
from fst_drake.plant.geometry import link_columns
from fst_drake.plant.layout import CORNERS

CHASSIS = ["speed_mps", "ax_mps2", "ay_mps2", "yaw_rate_radps", "roll_rad", "pitch_rad", "steering_wheel_rad",
           "rack_m", "pinion_rad"]
WHEEL = [f"{c}_{q}" for q in ("camber_rad", "toe_rad") for c in CORNERS]
COMPLIANCE = [f"{c}_compliance_{q}_rad" for q in ("camber", "toe") for c in CORNERS]
TIRE = [f"{c}_{q}" for q in ("Fx_N", "Fy_N", "Fz_N", "Mz_Nm", "slip_angle_rad") for c in CORNERS]


def distance(run: RunFolder) -> np.ndarray:
    """Distance travelled at each sample (trapezoidal integral of the speed), m."""
    t, v = run.time, run.channels["speed_mps"]
    d = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    # Strictly increasing for interpolation (a parked car travels nothing).
    return d + 1e-9 * np.arange(len(d))


@dc.dataclass
class Comparison:
    a: RunFolder
    b: RunFolder
    base_name: str  # time_s or distance_m
    base: np.ndarray  # A's base values in the overlap
    mask: np.ndarray  # A's samples in the overlap
    channels: list[str]
    A: dict[str, np.ndarray]
    B: dict[str, np.ndarray]

    def diff(self, ch: str) -> np.ndarray:
        return self.B[ch] - self.A[ch]


def compare_runs(a: RunFolder, b: RunFolder, by: str = "time", compliance: bool = True) -> Comparison:
    if by not in ("time", "distance"):
        raise ValueError(f"by must be 'time' or 'distance', got {by!r}")
    xa = a.time if by == "time" else distance(a)
    xb = b.time if by == "time" else distance(b)
    mask = (xa >= xb[0]) & (xa <= xb[-1])
    wanted = CHASSIS + WHEEL + TIRE + LINK_COLUMNS
    channels = [c for c in wanted if a.has(c) and b.has(c)]
    ca, cb = dict(a.channels), dict(b.channels)
    if compliance:
        ca.update(compliance_angles(a))
        cb.update(compliance_angles(b))
        channels += COMPLIANCE
    A = {c: ca[c][mask] for c in channels}
    B = {c: np.interp(xa[mask], xb, cb[c]) for c in channels}
    A["time_s"] = a.time[mask]
    return Comparison(a=a, b=b, base_name="time_s" if by == "time" else "distance_m", base=xa[mask], mask=mask,
                      channels=channels, A=A, B=B)


def result_rows(a: RunFolder, b: RunFolder) -> list[dict]:
    """Scalar event results (and status, timing) of both runs."""
    def flat(summary: dict) -> dict:
        out = {"status": summary.get("status"), "compliant_links": summary.get("compliant_links"),
               "sim_time_s": summary.get("sim_time_s"), "real_time_factor": summary.get("real_time_factor")}
        for k, v in (summary.get("results") or {}).items():
            if isinstance(v, dict):
                for kk, vv in v.items():
                    if not isinstance(vv, (dict, list)):
                        out[f"{k}.{kk}"] = vv
            elif not isinstance(v, list):
                out[k] = v
        return out

    fa, fb = flat(a.summary), flat(b.summary)
    rows = []
    for k in list(fa) + [k for k in fb if k not in fa]:
        va, vb = fa.get(k), fb.get(k)
        d = vb - va if isinstance(va, (int, float)) and isinstance(vb, (int, float)) and not isinstance(va, bool) \
            and not isinstance(vb, bool) else ""
        rows.append({"result": k, "A": "" if va is None else va, "B": "" if vb is None else vb, "B_minus_A": d})
    return rows


def windows(cmp: Comparison, window: tuple[float, float] | None = None) -> dict[str, tuple[float, float]]:
    """Named windows of A's time: the overlap, the given one, a skid pad's two timed laps."""
    t = cmp.A["time_s"]
    out = {"all": (float(t[0]), float(t[-1]))} if len(t) else {}
    if window is not None:
        out["window"] = (float(window[0]), float(window[1]))
    crossings = (cmp.a.summary.get("results") or {}).get("line_crossings_s") or []
    if cmp.a.summary.get("event") == "skidpad" and len(crossings) >= 5:
        out["timed_right"] = (float(crossings[1]), float(crossings[2]))
        out["timed_left"] = (float(crossings[3]), float(crossings[4]))
    return out


def summary_rows(cmp: Comparison, window: tuple[float, float] | None = None) -> list[dict]:
    t = cmp.A["time_s"]
    rows = []
    for wname, (t0, t1) in windows(cmp, window).items():
        sel = (t >= t0) & (t <= t1)
        for ch in cmp.channels:
            a, b = cmp.A[ch][sel], cmp.B[ch][sel]
            if len(a) == 0:
                continue
            d = b - a
            i = int(np.nanargmax(np.abs(d))) if np.any(np.isfinite(d)) else 0
            mean_abs_a = float(np.nanmean(np.abs(a)))
            rows.append({"window": wname, "t0_s": t0, "t1_s": t1, "channel": ch, "mean_A": float(np.nanmean(a)),
                         "mean_B": float(np.nanmean(b)), "mean_diff": float(np.nanmean(d)),
                         "rms_diff": float(np.sqrt(np.nanmean(d * d))), "max_abs_diff": float(abs(d[i])),
                         "at_time_s": float(t[sel][i]),
                         "mean_diff_rel": float(np.nanmean(d)) / mean_abs_a if mean_abs_a > 0 else math.nan})
    return rows


def write_comparison(cmp: Comparison, out: Path, window: tuple[float, float] | None = None,
                     plots: bool = True) -> list[dict]:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "results.csv", result_rows(cmp.a, cmp.b), ["result", "A", "B", "B_minus_A"])
    rows = []
    for i in range(len(cmp.base)):
        r = {cmp.base_name: cmp.base[i]}
        if cmp.base_name != "time_s":
            r["time_s"] = cmp.A["time_s"][i]
        for ch in cmp.channels:
            r[f"A_{ch}"] = cmp.A[ch][i]
            r[f"B_{ch}"] = cmp.B[ch][i]
            r[f"diff_{ch}"] = cmp.B[ch][i] - cmp.A[ch][i]
        rows.append(r)
    write_csv(out / "comparison.csv", rows)
    summary = summary_rows(cmp, window)
    write_csv(out / "comparison_summary.csv", summary)
    if plots:
        pdir = out / "plots"
        pdir.mkdir(exist_ok=True)
        labels = (f"A {cmp.a.name}", f"B {cmp.b.name}")
        x, xl = cmp.base, cmp.base_name

        def panels(names):
            return [(n, cmp.A[n], cmp.B[n]) for n in names if n in cmp.A]

        compare_plot(pdir / "compare_camber_toe.png", x, xl, panels(WHEEL), labels, scale=180 / math.pi, unit="deg")
        compare_plot(pdir / "compare_compliance_camber_toe.png", x, xl, panels(COMPLIANCE), labels,
                     scale=180 / math.pi, unit="deg")
        compare_plot(pdir / "compare_tire_forces.png", x, xl,
                     panels([f"{c}_{q}" for q in ("Fx_N", "Fy_N", "Fz_N") for c in CORNERS]), labels, unit="N")
        compare_plot(pdir / "compare_chassis.png", x, xl, panels(CHASSIS), labels)
        for c in CORNERS:
            compare_plot(pdir / f"compare_links_{c}.png", x, xl, panels(link_columns(c)), labels, ncols=3, unit="N")
    return summary


def event_mismatch(a: RunFolder, b: RunFolder) -> str | None:
    """A warning when the two runs are of different events (their channels line up in time or
    distance only, not in meaning), else None."""
    ea, eb = a.summary.get("event"), b.summary.get("event")
    if ea and eb and ea != eb:
        return (f"comparing different events: A is {ea}, B is {eb}; the channels are lined up by time or "
                "distance, not by what the car was doing")
    return None


def _shown(channel: str) -> tuple[str, float, str]:
    """(label, scale, format) of a channel as printed: angles in degrees, named so."""
    if channel.endswith("_rad"):
        return channel[:-len("_rad")] + "_deg", 180.0 / math.pi, "+9.3f"
    if channel.endswith("_N"):
        return channel, 1.0, "+9.1f"
    return channel, 1.0, "+9.3f"


def summary_lines(cmp: Comparison, summary: list[dict]) -> list[str]:
    """What ``compare`` prints: the two runs, their results, and per window the means of the key
    channels (each labelled with the unit it is printed in)."""
    from fst_drake.events.result_format import format_value

    lines = [f"A: {cmp.a.name} ({cmp.a.summary.get('event', '?')}, {'compliant' if cmp.a.compliant else 'rigid'} links)",
             f"B: {cmp.b.name} ({cmp.b.summary.get('event', '?')}, {'compliant' if cmp.b.compliant else 'rigid'} links)"]
    warning = event_mismatch(cmp.a, cmp.b)
    if warning:
        lines.append(f"warning: {warning}")
    lines.append(f"compared on {len(cmp.base)} samples by {cmp.base_name.split('_')[0]}")
    for r in result_rows(cmp.a, cmp.b):
        if r["result"] in ("sim_time_s", "real_time_factor"):
            continue
        if isinstance(r["A"], (int, float, bool)) or isinstance(r["B"], (int, float, bool)):
            d = "" if r["B_minus_A"] == "" else f"   B - A {format_value(r['B_minus_A'])}"
            lines.append(f"  {r['result']:<28} A {format_value(r['A'] if r['A'] != '' else None):>10}   "
                         f"B {format_value(r['B'] if r['B'] != '' else None):>10}{d}")
    names = list(dict.fromkeys(r["window"] for r in summary))
    for w in names:
        by = {r["channel"]: r for r in summary if r["window"] == w}
        r0 = next(iter(by.values()))
        lines.append(f"[{w}: t = {r0['t0_s']:.2f} .. {r0['t1_s']:.2f} s]  mean A, mean B, mean B - A (max |B - A|)")
        links = sorted((r for r in by.values() if r["channel"] in LINK_COLUMNS), key=lambda r: -abs(r["mean_diff"]))[:4]
        chosen = (["speed_mps", "ay_mps2", "steering_wheel_rad"] + WHEEL + COMPLIANCE
                  + [f"{c}_{q}" for q in ("Fy_N", "Fz_N") for c in CORNERS] + [r["channel"] for r in links])
        for ch in chosen:
            if ch in by:
                r = by[ch]
                label, k, fmt = _shown(ch)
                lines.append(f"  {label:<28} {format(r['mean_A'] * k, fmt)} {format(r['mean_B'] * k, fmt)} "
                             f"{format(r['mean_diff'] * k, fmt)} ({format(abs(r['max_abs_diff']) * k, fmt[1:])})")
    return lines
