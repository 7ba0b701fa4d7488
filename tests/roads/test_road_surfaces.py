"""Road surfaces: ISO 8608 profiles against the standard's PSD, the enveloping filter against the
geometry of a rolling circle, the grid road's contact against planes, OpenCRG files, bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.events.scenario import ObstacleDef, RoadDef, SurfaceDef
from fst_drake.tires.enveloping import effective_profile
from fst_drake.tires.iso8608 import isotropic_coherence
from fst_drake.tires.road import FlatRoad, FrictionZone, GridRoad
from fst_drake.tires.road_build import LEAD_IN_M, build_road, write_road_profile

TRACK_M = 1.24


def welch(a: np.ndarray, b: np.ndarray, dx: float, seg: int) -> tuple[np.ndarray, np.ndarray]:
    """One-sided cross-spectral density of a and b by Welch's method (Hann window, half overlap)."""
    w = np.hanning(seg)
    scale = 1.0 / (np.sum(w * w) / dx)  # per cycle/m
    acc = 0.0
    n = 0
    for i in range(0, len(a) - seg + 1, seg // 2):
        fa = np.fft.rfft((a[i : i + seg] - a[i : i + seg].mean()) * w)
        fb = np.fft.rfft((b[i : i + seg] - b[i : i + seg].mean()) * w)
        acc = acc + np.conj(fa) * fb
        n += 1
    g = 2.0 * scale * acc / n
    return np.fft.rfftfreq(seg, dx), g


def profile_from_csv(road_class: str, seed: int, tmp_path, left_right: str = "correlated", length: float = 1000.0):
    road = build_road(
        RoadDef(
            surface=SurfaceDef(type="iso8608", road_class=road_class, seed=seed, length_m=length, left_right=left_right)
        ),
        TRACK_M,
    )
    path = write_road_profile(tmp_path, road, TRACK_M)
    with path.open() as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    cols = dict(zip(names, data.T))
    keep = cols["x_m"] >= LEAD_IN_M
    return cols["x_m"][keep], cols["z_left_m"][keep], cols["z_right_m"][keep]


@pytest.mark.parametrize("road_class, level", [("A", 16e-6), ("C", 256e-6), ("E", 4096e-6)])
def test_iso8608_psd_slope_and_class_level(road_class, level, tmp_path):
    x, zl, zr = profile_from_csv(road_class, 3, tmp_path)
    dx = float(np.median(np.diff(x)))
    n, g = welch(zl, zl, dx, seg=int(round(100.0 / dx)))  # 100 m segments: 0.01 cycle/m resolution
    band = (n >= 0.03) & (n <= 3.0)  # inside the generated 0.01-10 cycle/m, clear of its edges
    slope, intercept = np.polyfit(np.log10(n[band]), np.log10(g.real[band]), 1)
    assert abs(slope - (-2.0)) <= 0.2, slope
    g_n0 = 10 ** (intercept + slope * math.log10(0.1))
    assert abs(g_n0 / level - 1.0) <= 0.30, (g_n0, level)


def test_class_step_doubles_rms_height(tmp_path):
    # The same seed (the same phases): the ratio is the class table's, sqrt(4) per class step. The
    # PSD-level test above checks each class's level on its own.
    rms = {c: float(np.std(profile_from_csv(c, 11, tmp_path, length=500.0)[1])) for c in "BCD"}
    assert rms["C"] / rms["B"] == pytest.approx(2.0, rel=0.02)
    assert rms["D"] / rms["C"] == pytest.approx(2.0, rel=0.02)


def test_tracks_coherence_identical_independent(tmp_path):
    x, zl, zr = profile_from_csv("C", 5, tmp_path, "correlated", length=2000.0)
    dx = float(np.median(np.diff(x)))
    seg = int(round(50.0 / dx))
    n, gll = welch(zl, zl, dx, seg)
    _, grr = welch(zr, zr, dx, seg)
    _, glr = welch(zl, zr, dx, seg)
    # The normalised co-spectrum follows the isotropic road's 2 pi n B K1(2 pi n B): near 1 for long
    # waves, near 0 for waves much shorter than the track.
    for n_test in (0.05, 0.2, 0.5, 2.0):
        sel = (n > n_test * 0.8) & (n < n_test * 1.25)
        measured = float(np.mean(glr.real[sel]) / np.sqrt(np.mean(gll.real[sel]) * np.mean(grr.real[sel])))
        assert measured == pytest.approx(float(isotropic_coherence(np.array([n_test]), TRACK_M)[0]), abs=0.12)
    _, zl_i, zr_i = profile_from_csv("C", 5, tmp_path, "independent")
    # Slopes, not heights: the heights' few 100 m waves make their sample correlation noisy.
    assert abs(np.corrcoef(np.diff(zl_i), np.diff(zr_i))[0, 1]) < 0.05
    _, zl_s, zr_s = profile_from_csv("C", 5, tmp_path, "identical")
    assert np.array_equal(zl_s, zr_s)


def test_seeded_and_reproducible(tmp_path):
    a = profile_from_csv("B", 7, tmp_path, length=200.0)[1]
    b = profile_from_csv("B", 7, tmp_path, length=200.0)[1]
    c = profile_from_csv("B", 8, tmp_path, length=200.0)[1]
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


def test_dodds_robson_coherence_limits():
    # 2 pi n B K1(2 pi n B): K1(x) ~ 1/x for small x; K1(1) = 0.601907 (tables).
    assert isotropic_coherence(np.array([1e-6]), 1.0)[0] == pytest.approx(1.0, abs=1e-4)
    assert isotropic_coherence(np.array([1.0 / (2 * math.pi)]), 1.0)[0] == pytest.approx(0.601907, rel=1e-4)


# -- enveloping -----------------------------------------------------------------------------------------


def test_enveloping_step_rises_like_a_rolling_circle():
    R, a, h = 0.26, 0.0, 0.05
    x = np.arange(-1.0, 1.0, 0.005)
    z = np.where(x >= 0.0, h, 0.0)
    eff = effective_profile(z, 0.005, R, a)
    # A rigid circle touches the edge from x = -sqrt(R^2 - (R - h)^2): its lowest point rises as
    # h - (R - sqrt(R^2 - s^2)) for s = -x before the edge.
    s = -x[(x < 0) & (x > -0.15)]
    expected = np.maximum(0.0, h - (R - np.sqrt(R * R - s * s)))
    assert np.allclose(eff[(x < 0) & (x > -0.15)], expected, atol=1e-9)
    start = math.sqrt(R * R - (R - h) ** 2)
    assert np.all(eff[x < -start - 0.006] == 0.0)
    assert np.allclose(eff[x >= 0], h)


def test_enveloping_leaves_long_waves_and_averages_over_the_patch():
    dx = 0.01
    x = np.arange(0.0, 50.0, dx)
    z = 0.02 * np.sin(2 * np.pi * x / 10.0)  # 10 m waves, far longer than the tire
    eff = effective_profile(z, dx, 0.26, 0.07)
    assert np.max(np.abs(eff - z)[500:-500]) < 0.02 * 0.02
    # A 2 cm pothole 5 cm long: the patch (14 cm) and the circle bridge it, the tire hardly dips.
    z = np.where((x > 20) & (x < 20.05), -0.02, 0.0)
    eff = effective_profile(z, dx, 0.26, 0.07)
    assert -0.002 < eff.min() <= 0.0


# -- the grid road's queries --------------------------------------------------------------------------


def test_grid_road_plane_height_normal_contact():
    gx, gy = 0.05, -0.02  # a tilted plane z = gx x + gy y + 0.1, sampled on the grid: exact under bilinear
    xs = np.arange(0.0, 10.0 + 1e-9, 0.1)
    ys = [-1.0, 0.0, 1.0]
    cols = [gx * xs + gy * y + 0.1 for y in ys]
    road = GridRoad(0.0, 0.1, ys, cols)
    assert road.height(3.33, 0.4) == pytest.approx(gx * 3.33 + gy * 0.4 + 0.1, abs=1e-12)
    n = np.array(road.normal(3.33, 0.4))
    assert np.allclose(n, np.array([-gx, -gy, 1.0]) / math.sqrt(1 + gx * gx + gy * gy))
    d = np.array([0.3, 0.1, -1.0])
    d /= np.linalg.norm(d)
    p = np.array([5.0, 0.2, 0.6])
    (c, nc) = road.contact(tuple(p), tuple(d))
    # The ray meets the plane where p_z + t d_z = gx (p_x + t d_x) + gy (p_y + t d_y) + 0.1.
    t = (gx * p[0] + gy * p[1] + 0.1 - p[2]) / (d[2] - gx * d[0] - gy * d[1])
    assert np.allclose(c, p + t * d, atol=1e-9)
    # Off the grid the edges hold.
    assert road.height(-5.0, 3.0) == pytest.approx(gy * 1.0 + 0.1)


def test_two_track_obstacle_on_one_side_only():
    road = build_road(
        RoadDef(obstacles=[ObstacleDef(type="bump", x_m=20.0, height_m=0.04, length_m=1.0, side="left")]), TRACK_M
    )
    # Crest at 20.5 m: a 1 m bump is far longer than the patch, so the enveloped crest stays near 4 cm.
    assert road.height(20.5, 0.6) == pytest.approx(0.04, rel=0.03)
    assert road.height(20.5, 0.58) == road.height(20.5, 0.62)  # any track width sees the same profile
    assert road.height(20.5, -0.6) == 0.0
    assert road.height(10.0, 0.6) == 0.0


def test_flat_road_stays_flat_and_friction_zones():
    road = build_road(RoadDef(), TRACK_M)
    assert isinstance(road, FlatRoad) and road.flat_height == 0.0 and not road.has_friction_zones
    road = FlatRoad(zones=[FrictionZone(20, 40, "left", 0.5)])
    assert road.has_friction_zones
    assert road.friction_scale(30, 0.6) == 0.5
    assert road.friction_scale(30, -0.6) == 1.0
    assert road.friction_scale(45, 0.6) == 1.0


# -- OpenCRG ------------------------------------------------------------------------------------------

# A small LRFI (text) file written by hand after the OpenCRG format description (ASAM OpenCRG 1.2:
# $ROAD_CRG reference line and long-section keys, $KD_DEFINITION with the u column implicit and
# one D column per long section, right to left, then the data rows in fixed 10-character fields).
LRFI = """$CT
hand-made test road: 3 long sections, u 0..2 m every 0.5 m
$
$ROAD_CRG
reference_line_start_u   = 0.0
reference_line_end_u     = 2.0
reference_line_increment = 0.5
long_section_v_right     = -1.0
long_section_v_left      = 1.0
long_section_v_increment = 1.0
$
$KD_DEFINITION
#:LRFI
U:reference line u,m,0.0,0.5
D:long section 1,m
D:long section 2,m
D:long section 3,m
$
$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$
{rows}
"""


def crg_heights() -> np.ndarray:
    u = np.arange(5) * 0.5
    v = np.array([-1.0, 0.0, 1.0])
    return 0.01 * u[:, None] + 0.002 * v[None, :] + 0.001 * (u[:, None] ** 2)


def write_crg(path):
    z = crg_heights()
    rows = "\n".join("".join(f"{val:10.6f}" for val in row) for row in z)  # LRFI: fixed 10-character fields
    path.write_text(LRFI.format(rows=rows))


def test_crg_file_heights(tmp_path):
    path = tmp_path / "road.crg"
    write_crg(path)
    road = build_road(
        RoadDef(surface=SurfaceDef(type="crg", file=str(path))), TRACK_M, tire_radius_m=0.005, half_contact_m=0.0
    )
    z = crg_heights()
    for i, u in enumerate(np.arange(5) * 0.5):
        for j, v in enumerate((-1.0, 0.0, 1.0)):
            assert road.height(u, v) == pytest.approx(z[i, j], abs=2e-4)  # the rigid-ring lift of a 5 mm circle
    # Between grid points: OpenCRG interpolates linearly (bilinear over the cell).
    expect = 0.25 * (z[1, 1] + z[2, 1] + z[1, 2] + z[2, 2])
    assert road.height(0.75, 0.5) == pytest.approx(expect, abs=1e-3)


# -- bad input: one line, exit 2 ----------------------------------------------------------------------


@pytest.mark.parametrize(
    "road_yaml, expected",
    [
        ("road: {surface: {type: iso8608, class: J}}", "road.surface.class: expected an ISO 8608 class A-H, got 'J'"),
        ("road: {surface: {type: mud}}", "road.surface.type: expected flat, iso8608 or crg"),
        ("road: {surface: {type: crg, file: nowhere.crg}}", "road.surface.file: expected a .crg file"),
        ("road: {surface: {type: crg, file: bad.crg}}", "expected a valid OpenCRG file"),
        (
            "road: {surface: {type: iso8608, length_m: 100}, obstacles: [{type: kerb, x_m: 150, height_m: 0.05}]}",
            "road.obstacles[0].x_m: expected the obstacle on the road",
        ),
        ("road: {obstacles: [{type: wall, x_m: 10, height_m: 0.05}]}", "road.obstacles[0].type: expected one of"),
        ("road: {obstacles: [{type: bump, x_m: 10, height_m: 0.05, side: middle}]}", "road.obstacles[0].side"),
    ],
)
def test_bad_road_input(road_yaml, expected, tmp_path, capsys):
    from fst_drake.cli.main import main

    (tmp_path / "bad.crg").write_text("$ROAD_CRG\nreference_line_increment = banana\n")
    sc = tmp_path / "ride.yaml"
    sc.write_text(f"event: ride\ntime_step: 0.002\nduration: 1.0\n{road_yaml}\n")
    out = tmp_path / "run"
    status = main(["run", str(sc), "--out", str(out), "--quiet"])
    err = capsys.readouterr().err
    lines = [l for l in err.splitlines() if l.strip()]
    assert status == 2
    assert len(lines) == 1, err
    assert expected in lines[0], lines[0]
    assert not out.exists() and not any(tmp_path.glob("run*"))


def test_tires_feel_a_friction_zone():
    """A one-wheel rig sliding at 0.15 rad on a patch of half friction: the steady lateral force is the
    tire model's own at friction_scale 0.5 (LMUX, LMUY halved), not the dry one."""
    from fst_drake.tires.magic_formula import TireModel
    from fst_drake.tires.rig import build_single_wheel_rig, static_height
    from fst_drake.tires.vertical import VerticalModel
    from tests.tires.conftest import FST_TIRE

    tire = TireModel(FST_TIRE)
    carrier, wheel, alpha, speed = 60.0, 10.0, 0.15, 10.0
    road = FlatRoad(zones=[FrictionZone(-1e3, 1e3, "both", 0.5)])
    rig = build_single_wheel_rig(
        tire, carrier_mass=carrier, wheel_mass=wheel, spin_inertia=1e4, sled_mass=1e6, slip_angle_rad=alpha, road=road
    )
    weight = (carrier + wheel) * 9.81
    re = VerticalModel(tire.c, tire.tir).effective_radius(weight)
    t, data, _ = rig.simulate(
        0.5, speed=speed, spin_rate=speed * math.cos(alpha) / re, height=static_height(tire, weight)
    )
    names = rig.tires.channel_names()
    fy = data[-1, names.index("fl_Fy_N")]
    fz = data[-1, names.index("fl_Fz_N")]
    wet = float(TireModel(FST_TIRE, friction_scale=0.5).evaluate(fz, 0.0, alpha, 0.0, speed * math.cos(alpha)).Fy)
    dry = float(TireModel(FST_TIRE).evaluate(fz, 0.0, alpha, 0.0, speed * math.cos(alpha)).Fy)
    assert abs(wet) < 0.8 * abs(dry)  # the slip is past the wet peak: the zone matters
    assert fy == pytest.approx(wet, rel=0.02)
