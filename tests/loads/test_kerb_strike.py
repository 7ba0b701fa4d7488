"""Obstacles in any event: a kerb struck in the skid pad (scenarios/skidpad_kerb.yaml) and in a
constant-radius run, seen in the tire loads and link loads where and when the wheels cross it, and
picked up by ``fst-drake loads`` as the governing case of the vertical links."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from tests.conftest import SCENARIOS

pytestmark = pytest.mark.slow

KERB_X_M, KERB_LENGTH_M, KERB_HEIGHT_M = 4.0, 0.3, 0.03  # as scenarios/skidpad_kerb.yaml has it
KERB_SECONDS = 2.0  # the entry, the turn-in and every wheel over the kerb (1.4-1.7 s) and off it again
CORNERS = ("fl", "fr", "rl", "rr")


def _skidpad(tmp_path_factory, scenario: str):
    from fst_drake.events import runner

    out = tmp_path_factory.mktemp("kerb") / scenario
    folder, run = runner.run_scenario(
        SCENARIOS / f"{scenario}.yaml", out=out, overrides=[f"duration={KERB_SECONDS}"], progress=False
    )
    assert run.status == "ok", run.reason
    return folder, run


@pytest.fixture(scope="module")
def kerb_run(tmp_path_factory):
    return _skidpad(tmp_path_factory, "skidpad_kerb")


@pytest.fixture(scope="module")
def plain_run(tmp_path_factory):
    """The same skid pad, as long, without the kerb (this file's own: with whole files per worker the
    load tests' longer skid pad may be on another worker)."""
    return _skidpad(tmp_path_factory, "skidpad")


def _channels(folder) -> dict[str, np.ndarray]:
    from fst_drake.events.run_folder import RunFolder

    run = RunFolder(folder)
    return {k: np.asarray(v, float) for k, v in run.channels.items()} | {"time_s": np.asarray(run.time, float)}


def _tire_rate(vehicle) -> float:
    """The front tire's vertical stiffness (its .tir file's VERTICAL_STIFFNESS), N/m."""
    from fst_drake.tires.magic_formula import TireModel

    return float(TireModel.from_file(vehicle.tire_path("front"), "left").c.VERTICAL_STIFFNESS)


def _over_the_kerb(ch: dict, vehicle, x0: float, length: float, reach: float) -> dict[str, tuple[float, float]]:
    """Per corner, the first stretch of time its wheel centre is within ``reach`` of the kerb along x:
    the wheel centre from the chassis pose (x, y, yaw; roll and pitch are small) and its design offset,
    the path the car actually drove, independent of the road the tires felt."""
    out = {}
    yaw = ch["yaw_rad"]
    for c in CORNERS:
        hp = (vehicle.front if c[0] == "f" else vehicle.rear).hardpoints.wheel_center
        xw0, yw0 = float(hp[0]), abs(float(hp[1])) * (1.0 if c[1] == "l" else -1.0)
        xw = ch["x_m"] + np.cos(yaw) * xw0 - np.sin(yaw) * yw0
        inside = np.flatnonzero((xw >= x0 - reach) & (xw <= x0 + length + reach))
        assert len(inside), f"the {c} wheel never reaches the kerb"
        first = inside[: np.argmax(np.diff(np.append(inside, inside[-1] + 2)) > 1) + 1]  # first contiguous stretch
        out[c] = (float(ch["time_s"][first[0]]), float(ch["time_s"][first[-1]]))
    return out


def test_the_kerb_strike_shows_in_the_tire_and_link_loads_where_the_wheels_cross_it(kerb_run, plain_run):
    """The skid pad with the kerb against the same skid pad without it:
    identical until the first wheel reaches the kerb; then each tire's load and its pushrod's force
    depart from the plain run's most while that wheel is over the kerb (its centre within a tire
    radius of the kerb's edges, from the car's own path), front wheels before rear ones, and the
    load rises by more than a quarter of what the tire's spring alone would give for the kerb's
    height (a strike, not a ripple); the pushrod takes a good part of it in compression (the rest
    lifts the unsprung mass)."""
    from fst_drake.tires.magic_formula import TireModel

    folder, run = kerb_run
    kerb = _channels(folder)
    plain = _channels(plain_run[0])
    radius = float(TireModel.from_file(run.vehicle.tire_path("front"), "left").c.R0)
    k_tire = _tire_rate(run.vehicle)
    windows = _over_the_kerb(kerb, run.vehicle, KERB_X_M, KERB_LENGTH_M, radius)
    # Common instants of the two runs (the kerb run samples at 500 Hz, the plain one at 100 Hz).
    t = kerb["time_s"]
    k_idx = np.flatnonzero(np.abs(t * 100.0 - np.round(t * 100.0)) < 1e-6)
    p_idx = np.searchsorted(plain["time_s"], t[k_idx] - 1e-9)
    keep = p_idx < len(plain["time_s"])
    k_idx, p_idx = k_idx[keep], p_idx[keep]
    tc = t[k_idx]
    first = min(w[0] for w in windows.values())
    print("over the kerb (s):", {c: tuple(round(x, 3) for x in w) for c, w in windows.items()})
    for c in CORNERS:
        for ch in (f"{c}_Fz_N", f"{c}_pushrod_N"):
            d = kerb[ch][k_idx] - plain[ch][p_idx]
            assert np.abs(d[tc < first]).max() < 1.0, (ch, np.abs(d[tc < first]).max())
        # The strike at the full rate of the kerb run: largest departure from the plain run's load.
        d_fz = kerb[f"{c}_Fz_N"][k_idx] - plain[f"{c}_Fz_N"][p_idx]
        d_push = kerb[f"{c}_pushrod_N"][k_idx] - plain[f"{c}_pushrod_N"][p_idx]
        t_fz, t_push = tc[np.argmax(np.abs(d_fz))], tc[np.argmax(np.abs(d_push))]
        lo, hi = windows[c]
        print(
            f"{c}: dFz {d_fz.max():.0f} N at {t_fz:.3f} s, pushrod {d_push[np.argmax(np.abs(d_push))]:.0f} N at {t_push:.3f} s"
        )
        assert lo <= t_fz <= hi and lo <= t_push <= hi + 0.02
        assert d_fz.max() > 0.25 * k_tire * KERB_HEIGHT_M
        assert d_push.min() < -0.3 * d_fz.max()
    wheelbase = abs(
        float(run.vehicle.rear.hardpoints.wheel_center[0]) - float(run.vehicle.front.hardpoints.wheel_center[0])
    )
    speed = float(np.interp(windows["fl"][0], t, kerb["speed_mps"]))
    lag = windows["rl"][0] - windows["fl"][0]
    assert 0.0 < lag == pytest.approx(wheelbase / speed, rel=0.3)


def test_fst_drake_loads_takes_the_kerb_strike_as_a_load_case(kerb_run, plain_run, tmp_path):
    """``fst-drake loads`` over the plain skid pad and the kerb run: the pushrods' compression (the
    vertical links) now peaks in the kerb run, at the strike, above the plain run's peak, and a governing
    case is that instant."""
    from fst_drake.cli.main import main
    from fst_drake.events.run_folder import RunFolder
    from fst_drake.loads.runs.envelopes import link_extremes

    folder, run = kerb_run
    plain = RunFolder(plain_run[0])
    before = link_extremes([plain])
    out = tmp_path / "loads"
    assert main(["loads", str(plain_run[0]), str(folder), "--out", str(out), "--no-plots"]) == 0
    windows = _over_the_kerb(_channels(folder), run.vehicle, KERB_X_M, KERB_LENGTH_M, 0.3)
    rows = {r["link"]: r for r in csv.DictReader((out / "load_cases.csv").open())}
    raised = []
    for c in CORNERS:
        r = rows[f"{c}_pushrod_N"]
        was = before[f"{c}_pushrod_N"]["compression"].force_N
        print(
            f"{c} pushrod compression: plain {was:.0f} N, with the kerb {float(r['compression_N']):.0f} N "
            f"({r['compression_run']} at {float(r['compression_time_s']):.3f} s)"
        )
        if r["compression_run"] == folder.name:
            assert float(r["compression_N"]) < was
            lo, hi = windows[c]
            assert lo <= float(r["compression_time_s"]) <= hi + 0.02
            raised.append(c)
    assert {"fl", "rl"} <= set(raised)  # the outer (left) wheels, loaded by the turn, at least
    cases = list(csv.DictReader((out / "governing_cases.csv").open()))
    strike = [g for g in cases if g["run"] == folder.name]
    assert strike and any(
        any(lo <= float(g["time_s"]) <= hi + 0.02 for lo, hi in windows.values()) and "pushrod:C" in g["covers"]
        for g in strike
    )


def test_a_kerb_in_a_constant_radius_run(tmp_path):
    """The same kerb, at x = 5 m, in the constant-radius event (30 m left-hand circle at 6 m/s): each
    wheel's load peaks while it is over the kerb, well above its load before, and the run folder keeps the
    road (road_profile.csv with the kerb's height where it lies)."""
    from fst_drake.events import runner

    kerb = "road.obstacles=[{type: kerb, x_m: 5.0, height_m: 0.03, length_m: 0.3, side: both}]"
    folder, run = runner.run_scenario(
        SCENARIOS / "constant_radius.yaml",
        out=tmp_path / "cr_kerb",
        overrides=[kerb, "duration=1.6", "output.sample_rate_hz=500"],
        progress=False,
    )
    assert run.status == "ok", run.reason
    ch = _channels(folder)
    windows = _over_the_kerb(ch, run.vehicle, 5.0, 0.3, 0.3)
    t = ch["time_s"]
    k_tire = _tire_rate(run.vehicle)
    for c in CORNERS:
        lo, hi = windows[c]
        fz = ch[f"{c}_Fz_N"]
        before = np.median(fz[(t > 0.3) & (t < lo - 0.05)])
        k = int(np.argmax(np.where(t > 0.3, fz, -np.inf)))
        print(f"{c}: over the kerb {lo:.3f}-{hi:.3f} s; Fz {before:.0f} N before, peak {fz[k]:.0f} N at {t[k]:.3f} s")
        assert lo <= t[k] <= hi and fz[k] > before + 0.25 * k_tire * 0.03
    profile = np.genfromtxt(folder / "road_profile.csv", delimiter=",", names=True)
    on = (profile["x_m"] >= 5.0) & (profile["x_m"] < 5.3)
    assert np.allclose(profile["z_left_m"][on], 0.03) and np.allclose(profile["z_left_m"][~on], 0.0)
