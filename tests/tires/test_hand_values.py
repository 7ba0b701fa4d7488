"""Properties of the Magic Formula worked out by hand from the coefficients of the two example fits.

For ``MagicFormula61_Parameters.tir`` (MF 6.1) and ``MagicFormula52_Parameters.tir``
(MF 5.2) the test reads the coefficients straight from the file (not through
the model) and writes the textbook expressions (Pacejka 2012, 4.E9-4.E30):
slip and cornering stiffness at the origin of the curves, the offsets at zero
slip (SHx, SVx, SHy, SVy), the peak values D = mu Fz, the camber thrust and
the load sensitivity. The model must reproduce them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fst_drake.tires.magic_formula import TireModel
from fst_drake.tires.tir_file import read_tir


class Hand:
    """Textbook expressions, from the file's numbers (scaling factors are all one in both files)."""

    def __init__(self, path):
        self.k = read_tir(path).coefficients()
        self.mf52 = self.k["FITTYP"] in (6.0, 21.0)
        self.Fz0 = self.k["FNOMIN"]
        self.p0 = self.k.get("NOMPRES", 0.0)

    def g(self, name: str) -> float:
        return self.k.get(name, 0.0)

    def dfz(self, Fz: float) -> float:
        return (Fz - self.Fz0) / self.Fz0

    def dpi(self, p: float | None) -> float:
        return 0.0 if (self.mf52 or p is None) else (p - self.p0) / self.p0

    # longitudinal
    def Kxk(self, Fz, p=None):
        d, q = self.dfz(Fz), self.dpi(p)
        return (
            Fz
            * (self.g("PKX1") + self.g("PKX2") * d)
            * math.exp(self.g("PKX3") * d)
            * (1 + self.g("PPX1") * q + self.g("PPX2") * q * q)
        )

    def SHx(self, Fz):
        return self.g("PHX1") + self.g("PHX2") * self.dfz(Fz)

    def SVx(self, Fz):
        return Fz * (self.g("PVX1") + self.g("PVX2") * self.dfz(Fz))

    def Dx(self, Fz, p=None):
        d, q = self.dfz(Fz), self.dpi(p)
        return (self.g("PDX1") + self.g("PDX2") * d) * (1 + self.g("PPX3") * q + self.g("PPX4") * q * q) * Fz

    # lateral
    def Kya(self, Fz, gamma=0.0, p=None):
        q = self.dpi(p)
        pky4 = 2.0 if self.mf52 else self.g("PKY4")  # MF 5.2 has the constant 2 here
        return (
            self.g("PKY1")
            * self.Fz0
            * (1 + self.g("PPY1") * q)
            * (1 - self.g("PKY3") * abs(gamma))
            * math.sin(
                pky4
                * math.atan(Fz / (self.Fz0 * (self.g("PKY2") + self.g("PKY5") * gamma**2) * (1 + self.g("PPY2") * q)))
            )
        )

    def Kyg0(self, Fz, p=None):
        d = self.dfz(Fz)
        if self.mf52:
            return self.g("PHY3") * self.Kya(Fz) + Fz * (self.g("PVY3") + self.g("PVY4") * d)
        return Fz * (self.g("PKY6") + self.g("PKY7") * d) * (1 + self.g("PPY5") * self.dpi(p))

    def SVy(self, Fz, gamma=0.0):
        d = self.dfz(Fz)
        return Fz * (self.g("PVY1") + self.g("PVY2") * d + (self.g("PVY3") + self.g("PVY4") * d) * gamma)

    def SHy(self, Fz, gamma=0.0):
        d = self.dfz(Fz)
        base = self.g("PHY1") + self.g("PHY2") * d
        if self.mf52:
            return base + self.g("PHY3") * gamma
        svyg = Fz * (self.g("PVY3") + self.g("PVY4") * d) * gamma
        return base + (self.Kyg0(Fz) * gamma - svyg) / self.Kya(Fz, gamma)

    def Dy(self, Fz, gamma=0.0, p=None):
        d, q = self.dfz(Fz), self.dpi(p)
        return (
            (self.g("PDY1") + self.g("PDY2") * d)
            * (1 + self.g("PPY3") * q + self.g("PPY4") * q * q)
            * (1 - self.g("PDY3") * gamma**2)
            * Fz
        )


FILES = ["mf61_path", "mf52_path"]
LOADS = (0.4, 1.0, 1.7)  # times FNOMIN


@pytest.fixture(params=FILES)
def case(request):
    path = request.getfixturevalue(request.param)
    # Evaluate in the file's own axes (no mirroring), the way the coefficients were fitted.
    return TireModel(path), Hand(path)


def derivative(f, x, h=1e-6):
    return (f(x + h) - f(x - h)) / (2 * h)


@pytest.mark.parametrize("load", LOADS)
def test_slip_stiffness_at_the_origin(case, load):
    model, hand = case
    Fz = load * hand.Fz0
    x0 = -hand.SHx(Fz)  # the origin of the shifted curve
    slope = derivative(lambda k: float(model.evaluate(Fz, k, 0.0, 0.0).Fx), x0)
    assert slope == pytest.approx(hand.Kxk(Fz), rel=1e-5)
    assert float(model.slip_stiffness(Fz)) == pytest.approx(hand.Kxk(Fz), rel=1e-12)


@pytest.mark.parametrize("load", LOADS)
def test_cornering_stiffness_at_the_origin(case, load):
    model, hand = case
    Fz = load * hand.Fz0
    x0 = -hand.SHy(Fz)
    slope = derivative(lambda a: float(model.evaluate(Fz, 0.0, a, 0.0).Fy), x0)
    assert slope == pytest.approx(hand.Kya(Fz), rel=1e-5)
    assert hand.Kya(Fz) < 0.0  # ISO-W: positive slip angle, negative side force


@pytest.mark.parametrize("load", LOADS)
def test_offsets_at_zero_slip(case, load):
    model, hand = case
    Fz = load * hand.Fz0
    # The shifted origin of the curve is at kappa = -SHx where the force is SVx.
    assert float(model.evaluate(Fz, -hand.SHx(Fz), 0.0, 0.0).Fx) == pytest.approx(hand.SVx(Fz), rel=1e-9, abs=1e-9)
    assert float(model.evaluate(Fz, 0.0, -hand.SHy(Fz), 0.0).Fy) == pytest.approx(hand.SVy(Fz), rel=1e-9, abs=1e-9)
    # With camber the lateral shifts grow by the camber terms.
    g = 0.03
    assert float(model.evaluate(Fz, 0.0, -hand.SHy(Fz, g), g).Fy) == pytest.approx(hand.SVy(Fz, g), rel=1e-9, abs=1e-9)
    # The offsets are not zero in these fits (conicity and ply steer), so the test means something.
    assert hand.SVx(Fz) != 0.0 and hand.SVy(Fz) != 0.0 and hand.SHy(Fz) != 0.0


@pytest.mark.parametrize("load", LOADS)
def test_peak_values_are_mu_times_load(case, load):
    model, hand = case
    Fz = load * hand.Fz0
    kappa = np.linspace(-0.6, 0.6, 60001)
    fx = model.evaluate(Fz, kappa, 0.0, 0.0).Fx
    # D sin(C atan(...)) reaches exactly +-D (C > 1 in both fits), on top of the vertical shift.
    assert fx.max() == pytest.approx(hand.Dx(Fz) + hand.SVx(Fz), rel=1e-6)
    assert fx.min() == pytest.approx(-hand.Dx(Fz) + hand.SVx(Fz), rel=1e-6)
    alpha = np.linspace(-0.6, 0.6, 60001)
    fy = model.evaluate(Fz, 0.0, alpha, 0.0).Fy
    assert fy.max() == pytest.approx(hand.Dy(Fz) + hand.SVy(Fz), rel=1e-6)
    assert fy.min() == pytest.approx(-hand.Dy(Fz) + hand.SVy(Fz), rel=1e-6)


def test_camber_thrust_sign_and_size(case):
    model, hand = case
    Fz = hand.Fz0
    g = 0.01
    thrust = float(model.evaluate(Fz, 0.0, 0.0, g).Fy - model.evaluate(Fz, 0.0, 0.0, 0.0).Fy)
    # The camber stiffness Kyg0 sets the sign ...
    assert math.copysign(1.0, thrust) == math.copysign(1.0, hand.Kyg0(Fz))

    # ... and near zero slip Fy = Kya(gamma) (alpha + SHy(gamma)) + SVy(gamma) to first order, which
    # also carries the camber's effect on the stiffness (PKY3) acting on the conicity shift.
    def linear(gamma):
        return hand.Kya(Fz, gamma) * hand.SHy(Fz, gamma) + hand.SVy(Fz, gamma)

    assert thrust == pytest.approx(linear(g) - linear(0.0), rel=0.01)
    assert thrust == pytest.approx(hand.Kyg0(Fz) * g, rel=0.1)
    # The opposite camber gives (nearly) the opposite thrust.
    back = float(model.evaluate(Fz, 0.0, 0.0, -g).Fy - model.evaluate(Fz, 0.0, 0.0, 0.0).Fy)
    assert back == pytest.approx(linear(-g) - linear(0.0), rel=0.01)


def test_load_sensitivity(case):
    model, hand = case
    loads = np.array(LOADS) * hand.Fz0
    mu_y = [model.peak_friction(Fz).mu_y for Fz in loads]
    # |Fy|max / Fz from the model against (Dy + |SVy|) / Fz by hand; both fits lose friction with load.
    for Fz, mu in zip(loads, mu_y):
        assert mu == pytest.approx((hand.Dy(Fz) + abs(hand.SVy(Fz))) / Fz, rel=1e-4)
    assert hand.g("PDY2") < 0 and mu_y[0] > mu_y[1] > mu_y[2]
    mu_x = [model.peak_friction(Fz).mu_x for Fz in loads]
    assert hand.g("PDX2") < 0 and mu_x[0] > mu_x[1] > mu_x[2]
    # Cornering stiffness per load falls with load; the stiffness itself peaks at PKY2 Fz0 (PKY4 = 2).
    k = [abs(float(model.cornering_stiffness(Fz))) / Fz for Fz in loads]
    assert k[0] > k[1] > k[2]


def test_mf61_pressure_terms(mf61_path):
    model, hand = TireModel(mf61_path), Hand(mf61_path)
    Fz = hand.Fz0
    p = 1.2 * hand.p0
    assert float(model.slip_stiffness(Fz, P=p)) == pytest.approx(hand.Kxk(Fz, p), rel=1e-12)
    assert float(model.cornering_stiffness(Fz, P=p)) == pytest.approx(hand.Kya(Fz, p=p), rel=1e-12)
    out = model.evaluate(Fz, 0.0, 0.0, 0.0, P=p)
    assert float(out.mux) * Fz == pytest.approx(hand.Dx(Fz, p), rel=1e-12)
    assert float(out.muy) * Fz == pytest.approx(hand.Dy(Fz, p=p), rel=1e-12)
    assert hand.Kya(Fz, p=p) != pytest.approx(hand.Kya(Fz), rel=1e-3)  # the pressure terms do something


def test_mf52_has_no_pressure_terms_and_its_own_moments(mf52_path):
    model, hand = TireModel(mf52_path), Hand(mf52_path)
    Fz = hand.Fz0
    # Pressure does nothing in MF 5.2.
    a = model.evaluate(Fz, 0.05, 0.05, 0.02, P=150000.0)
    b = model.evaluate(Fz, 0.05, 0.05, 0.02, P=300000.0)
    assert all(float(x) == float(y) for x, y in zip(a, b))
    # Overturning couple (5.2): Mx = R0 Fz (QSX1 - QSX2 gamma + QSX3 Fy/Fz0).
    g = 0.02
    out = model.evaluate(Fz, 0.0, 0.03, g)
    r0 = hand.g("UNLOADED_RADIUS")
    mx = r0 * Fz * (hand.g("QSX1") - hand.g("QSX2") * g + hand.g("QSX3") * float(out.Fy) / hand.Fz0)
    assert float(out.Mx) == pytest.approx(mx, rel=1e-12)
    # Rolling resistance (5.2): My = -R0 Fz (QSY1 + QSY2 Fx/Fz0 + ...) at LONGVL, free rolling.
    out = model.evaluate(Fz, 0.0, 0.0, 0.0)
    my = -r0 * Fz * (hand.g("QSY1") + hand.g("QSY2") * float(out.Fx) / hand.Fz0 + hand.g("QSY3") + hand.g("QSY4"))
    assert float(out.My) == pytest.approx(my, rel=1e-12)


def test_mf61_rolling_resistance_by_hand(mf61_path):
    model, hand = TireModel(mf61_path), Hand(mf61_path)
    Fz = 0.8 * hand.Fz0
    p = 1.1 * hand.p0
    out = model.evaluate(Fz, 0.0, 0.0, 0.0, P=p)
    my = (
        -hand.g("UNLOADED_RADIUS")
        * hand.Fz0
        * (hand.g("QSY1") + hand.g("QSY2") * float(out.Fx) / hand.Fz0 + hand.g("QSY3") + hand.g("QSY4"))
        * (Fz / hand.Fz0) ** hand.g("QSY7")
        * (p / hand.p0) ** hand.g("QSY8")
    )
    assert float(out.My) == pytest.approx(my, rel=1e-12)
