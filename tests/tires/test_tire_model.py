"""The TireModel around the equations: mounting side, friction scale, fast paths, low speed; the FST tire."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.tires.coefficients import MFCoefficients
from fst_drake.tires.magic_formula import TireModel
from fst_drake.tires.mf_equations import SCALAR_OPS, load_properties, mf_scalar
from fst_drake.tires.specialize import specialize
from fst_drake.tires.tir_file import read_tir
from fst_drake.tires.transient import SlipDynamics
from fst_drake.tires.vertical import VerticalModel

from .conftest import FST_TIRE

ALL_FILES = ["mf61_path", "mf52_path", "fsae_path", None]  # None: the FST 05e tire


def tire_path(request, name):
    return FST_TIRE if name is None else request.getfixturevalue(name)


def random_points(model: TireModel, n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    fz0 = model.nominal_load_N
    return (
        rng.uniform(0.05, 2.0, n) * fz0,
        rng.uniform(-0.8, 0.8, n),
        rng.uniform(-0.4, 0.4, n),
        rng.uniform(-0.08, 0.08, n),
        rng.uniform(1.5, 30.0, n),
        (model.pressure_Pa or 1.0) * rng.uniform(0.85, 1.15, n),
    )


@pytest.mark.parametrize("name", ALL_FILES)
def test_mirroring_rule(request, name):
    """A tire on the side opposite to its file: evaluate at (kappa, -alpha, -gamma), negate Fy, Mz, Mx."""
    path = tire_path(request, name)
    own = TireModel(path)
    other = own.variant(mount_side="right" if own.mount_side == "left" else "left")
    assert other.mirrored and not own.mirrored
    Fz, k, a, g, V, P = random_points(own, 50)
    m = other.evaluate(Fz, k, a, g, V, P)
    f = own.evaluate(Fz, k, -a, -g, V, P)
    np.testing.assert_allclose(m.Fx, f.Fx, rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(m.Fy, -f.Fy, rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(m.Mz, -f.Mz, rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(m.Mx, -f.Mx, rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(m.My, f.My, rtol=1e-13, atol=1e-9)


def test_mirroring_moves_the_offsets(mf61_path):
    """MF61 is fitted on the right with conicity/ply steer: mounted left, the zero-slip side force flips."""
    right = TireModel(mf61_path)  # its own side
    left = TireModel(mf61_path, "left")
    fy_r = float(right.evaluate(6000.0, 0.0, 0.0, 0.0).Fy)
    fy_l = float(left.evaluate(6000.0, 0.0, 0.0, 0.0).Fy)
    assert fy_r != 0.0 and fy_l == pytest.approx(-fy_r, rel=1e-12)


@pytest.mark.parametrize("name", ALL_FILES)
@pytest.mark.parametrize("tan_alpha", [False, True])
def test_scalar_specialised_and_array_paths_agree(request, name, tan_alpha):
    path = tire_path(request, name)
    for side in ("left", "right"):
        model = TireModel(path, side, tan_alpha=tan_alpha)
        Fz, k, a, g, V, P = random_points(model, 60, seed=3)
        arr = model.evaluate(Fz, k, a, g, V, P)
        for i in range(len(Fz)):
            # Above VXLOW the steady-state path applies no low-speed reduction: w = 1, Omega Re = Vx (1 + kappa).
            s = model.forces(Fz[i], k[i], a[i], g[i], V[i], P[i], 1.0, V[i] * (1.0 + k[i]))
            np.testing.assert_allclose(s, [x[i] for x in arr], rtol=1e-12, atol=1e-9)
    # The specialised formula is the general one with the file's zeros folded away: same numbers.
    c = TireModel(path, tan_alpha=tan_alpha).c
    fast = specialize(mf_scalar, c, SCALAR_OPS)
    rng = np.random.default_rng(7)
    for _ in range(200):
        Fz = rng.uniform(1.0, 2.0 * c.FNOMIN)
        args = (
            Fz,
            rng.uniform(-1, 1),
            rng.uniform(-0.5, 0.5),
            rng.uniform(-0.1, 0.1),
            rng.uniform(-3, 30),
            (c.INFLPRES or 1.0) * rng.uniform(0.8, 1.2),
            rng.uniform(0, 1),
            rng.uniform(-3, 30),
            Fz,
            Fz,
            rng.choice([-1.0, 1.0]),
        )
        assert fast(c, *args) == pytest.approx(mf_scalar(c, *args), rel=1e-13, abs=1e-12)


@pytest.mark.parametrize("name", ALL_FILES)
def test_load_properties_agree_with_the_formula(request, name):
    model = TireModel(tire_path(request, name))
    c = model.c
    for Fz, g in ((0.3 * c.FNOMIN, 0.02), (c.FNOMIN, -0.05), (1.8 * c.FNOMIN, 0.0)):
        out = model.forces(Fz, 0.0, 0.0, g, 10.0, model.pressure_Pa, 1.0, 10.0)
        kxk, kya, mux, muy = load_properties(c, Fz, g, model.pressure_Pa)
        assert (kxk, kya, mux, abs(muy)) == pytest.approx((out[7], out[8], out[5], out[6]), rel=1e-13)


def test_friction_scale_scales_the_peaks_not_the_stiffness(fsae_path):
    dry = TireModel(fsae_path)
    wet = dry.variant(friction_scale=0.6)
    for Fz in (500.0, 1000.0):
        assert wet.peak_friction(Fz).mu_x == pytest.approx(0.6 * dry.peak_friction(Fz).mu_x, rel=1e-6)
        assert wet.peak_friction(Fz).mu_y == pytest.approx(0.6 * dry.peak_friction(Fz).mu_y, rel=1e-6)
        assert float(wet.cornering_stiffness(Fz)) == pytest.approx(float(dry.cornering_stiffness(Fz)))
        assert float(wet.slip_stiffness(Fz)) == pytest.approx(float(dry.slip_stiffness(Fz)))


def test_low_speed_steady_state_fades_to_zero(fsae_path):
    model = TireModel(fsae_path)
    speeds = np.array([0.0, 0.01, 0.2, 0.5, 0.99, 1.0, 2.0])
    out = model.evaluate(1000.0, 0.1, 0.05, 0.0, speeds)
    assert out.Fx[0] == 0.0 and out.Fy[0] == 0.0 and out.My[0] == 0.0
    assert np.all(np.abs(np.diff(out.Fx[:6])) >= 0.0)
    assert np.all(np.isfinite(out.Mz))
    # Continuous at VXLOW.
    assert float(model.evaluate(1000.0, 0.1, 0.05, 0.0, 1.0 - 1e-9).Fx) == pytest.approx(
        float(model.evaluate(1000.0, 0.1, 0.05, 0.0, 1.0 + 1e-9).Fx), rel=1e-6
    )


# -- the FST 05e tire file -----------------------------------------------------------------------
def test_fst_tire_is_a_representative_fs_slick():
    model = TireModel(FST_TIRE)
    fz0 = model.nominal_load_N
    assert 700.0 <= fz0 <= 800.0
    peaks = [model.peak_friction(f * fz0) for f in (0.5, 1.0, 1.5, 2.0)]
    nominal = peaks[1]
    # Peak friction 1.5-1.7 at the nominal load, falling with load.
    assert 1.5 <= nominal.mu_x <= 1.7 and 1.5 <= nominal.mu_y <= 1.7
    assert all(a.mu_x > b.mu_x and a.mu_y > b.mu_y for a, b in zip(peaks, peaks[1:]))
    # Peak side force near 8-10 deg of slip angle.
    assert 8.0 <= abs(math.degrees(nominal.alpha_at_peak_rad)) <= 10.0
    # Camber thrust toward the lean: gamma > 0 (top to the right) pushes right (negative Fy) ...
    assert float(model.evaluate(fz0, 0.0, 0.0, math.radians(2.0)).Fy) < 0.0
    # ... with only a small shift of the peak: under 3 % at 2 deg.
    cambered = model.peak_friction(fz0, gamma=math.radians(2.0)).mu_y
    assert abs(cambered - nominal.mu_y) / nominal.mu_y < 0.03
    # Dimensions of the class.
    c = model.c
    assert pytest.approx(0.26, abs=0.005) == c.R0 and pytest.approx(0.18, abs=0.01) == c.WIDTH
    assert 0.7e5 <= c.INFLPRES <= 0.9e5 and 0.8e5 <= c.VERTICAL_STIFFNESS <= 1.3e5


def test_fst_tire_file_explains_every_group():
    """Every coefficient group in the file carries a comment with its reasoning (project rule)."""
    text = FST_TIRE.read_text()
    assert "REPRESENTATIVE" in text and "NOT a measured tire" in text and "TTC" in text
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.strip() == "[MODEL]")  # header and units are format
    # Every numeric key is preceded, within its group, by a '$' comment (or carries one on its line).
    last_comment = -100
    for i, line in enumerate(lines[start:], start=start):
        s = line.strip()
        if s.startswith("$"):
            last_comment = i
        elif s.startswith("["):
            continue
        elif "=" in s and "$" not in s:
            assert i - last_comment < 40, f"line {i + 1} ({s}) has no reasoning nearby"


def test_vertical_model_by_hand(fsae_path, mf61_path):
    tir = read_tir(fsae_path)
    c = MFCoefficients(tir)
    vm = VerticalModel(c, tir)
    # Q_FZ2 = 0 and nominal pressure: a linear spring of VERTICAL_STIFFNESS.
    assert vm.static_load(0.004) == pytest.approx(200000.0 * 0.004, rel=1e-12)
    assert vm.deflection(1000.0) == pytest.approx(0.005, rel=1e-9)
    # Effective rolling radius by hand: R0 - Fz0/Cz (DREFF atan(BREFF Fz/Fz0) + FREFF Fz/Fz0).
    assert vm.effective_radius(700.0) == pytest.approx(0.26 - 1000.0 / 2e5 * (0.24 * math.atan(8 * 0.7) + 0.01 * 0.7))
    # Bottoming below RIM_RADIUS + BOTTOM_OFFST adds BOTTOM_STIFF.
    rl = 0.127 + 0.01 - 0.001
    fz, rho, _ = vm.load(rl, 0.0, 0.0, 0.0, 0.0)
    assert fz == pytest.approx(200000.0 * (0.26 - rl) + 2e6 * 0.001, rel=1e-12)
    # Off the ground: nothing.
    assert vm.load(0.27, 0.0, 0.0, 0.0, 0.0)[0] == 0.0
    # MF61: quadratic term and the Fx/Fy softening (Q_FCX, Q_FCY) by hand.
    tir = read_tir(mf61_path)
    c = MFCoefficients(tir)
    vm = VerticalModel(c, tir)
    rho, fx, fy = 0.02, 3000.0, -2000.0
    r0, fz0 = c.R0, c.FNOMIN
    q1 = math.sqrt((c.VERTICAL_STIFFNESS * r0 / fz0) ** 2 - 4 * c.Q_FZ2)
    hand = (
        (1 - (c.Q_FCX * fx / fz0) ** 2 - (c.Q_FCY * fy / fz0) ** 2) * (q1 * rho / r0 + c.Q_FZ2 * (rho / r0) ** 2) * fz0
    )
    assert vm.static_load(rho, 0.0, fx, fy) == pytest.approx(hand, rel=1e-12)


def test_transient_slip_settles_to_the_kinematic_slip(fsae_path):
    c = MFCoefficients(read_tir(fsae_path))
    slip = SlipDynamics(c, 1e-3, spin_inertia=0.3, mass=10.0)
    Fz = 1000.0
    kxk, kya, mux, muy = load_properties(c, Fz, 0.0, c.INFLPRES)
    vx, kappa, alpha = 10.0, 0.05, 0.04
    vsx, vsy = -kappa * vx, math.tan(alpha) * vx
    u = v = 0.0
    for _ in range(2000):
        u, v, k_t, a_t, w = slip.step(u, v, vx, vsx, vsy, Fz, kxk, kya, mux, muy, 0.0)
    assert k_t == pytest.approx(kappa, rel=1e-9) and a_t == pytest.approx(alpha, rel=1e-9) and w == 1.0
    sk, sa, cx, cy = slip.relaxation_lengths(Fz, kxk, kya)
    # MF 6.1: sigma = K / C with the carcass stiffness (PCFX*, PCFY* terms at dfz = 0, dpi = 0).
    assert sk == pytest.approx(kxk / 400000.0) and sa == pytest.approx(abs(kya) / 100000.0)
    # At standstill the patch holds a spring deflection but never more than friction allows.
    u, v = 0.0, 0.0
    for _ in range(5000):
        u, v, k_t, a_t, w = slip.step(u, v, 0.0, -0.2, 0.1, Fz, kxk, kya, mux, muy, 0.0)
    assert w == 0.0
    assert u == pytest.approx(mux * Fz / cx) and v == pytest.approx(muy * Fz / cy)


def test_load_deflection_table_replaces_the_polynomial(tmp_path, fsae_path):
    text = fsae_path.read_text() + "\n[DEFLECTION_LOAD_CURVE]\n{pen fz}\n0.000 0\n0.005 800\n0.010 1800\n"
    path = tmp_path / "table.tir"
    path.write_text(text)
    tir = read_tir(path)
    vm = VerticalModel(MFCoefficients(tir), tir)
    assert vm.static_load(0.0025) == pytest.approx(400.0)
    assert vm.static_load(0.0075) == pytest.approx(1300.0)
    assert vm.static_load(0.012) == pytest.approx(2200.0)  # beyond the table: its last slope


def test_mf52_relaxation_lengths_by_hand(mf52_path):
    c = MFCoefficients(read_tir(mf52_path))
    slip = SlipDynamics(c, 1e-3, spin_inertia=1.0, mass=20.0)
    Fz = 0.8 * c.FNOMIN
    kxk, kya, _, _ = load_properties(c, Fz, 0.0, 0.0)
    sk, sa, cx, cy = slip.relaxation_lengths(Fz, kxk, kya, 0.0)
    dfz = (Fz - c.FNOMIN) / c.FNOMIN
    assert sk == pytest.approx((c.PTX1 + c.PTX2 * dfz) * math.exp(-c.PTX3 * dfz) * c.R0 * Fz / c.FNOMIN)
    assert sa == pytest.approx(c.PTY1 * math.sin(2 * math.atan(Fz / (c.PTY2 * c.FNOMIN))) * c.R0)
    assert cx == pytest.approx(kxk / sk) and cy == pytest.approx(abs(kya) / sa)
