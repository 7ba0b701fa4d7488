"""The steady-state Magic Formula equations, written once for two kinds of numbers.

Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. (2012), chapter 4 (equation
numbers 4.E..), in the MF 6.1 forms MF-Tyre uses as MFeval writes them
(Besselink, Schmeitz, Pacejka 2010, "An improved Magic Formula/Swift tyre model
that can handle inflation pressure changes", equations A..): the pneumatic
trail and residual torque use A54-A60, the overturning couple Besselink's
eq. 49, rolling resistance A48. Turn slip is off (all zeta = 1).

MF 5.2 files (FITTYP 6 / 21) use the same general form with the pressure terms
zero and these differences (MF-Tyre 5.2 equation manual; MFeval):

- horizontal shift ``SHy = (PHY1 + PHY2 dfz) LHY + PHY3 gamma_y`` instead of the
  camber-stiffness form ``(Kyg0 gamma - SVyg) / Kya``;
- camber enters as ``gamma_x = gamma LGAX``, ``gamma_y = gamma LGAY``,
  ``gamma_z = gamma LGAZ``;
- aligning torque under combined slip ``Mz = -t (Fy - SVyk) + Mzr + s Fx``
  (MF 6.1: ``-t Fy'`` with ``Fy'`` the combined force at zero camber);
- rolling resistance ``My = -R0 Fz LMY (QSY1 + QSY2 Fx/Fz0 + QSY3 |Vx/V0| + QSY4 (Vx/V0)^4)``.

The overturning couple needs no special case: with QSX4..QSX14 and PPMX1 zero
(they do not exist in 5.2) the 6.1 form is the 5.2 form.

:func:`make_mf` builds the function for a set of elementary operations: plain
``math`` floats for the simulation loop (four wheels, every millisecond, where
numpy's per-call overhead would dominate) and numpy arrays for curves, tables
and the command line. Both are the same source, so they cannot drift apart.
For the simulation the plain-float version is further partially evaluated for
one file's coefficients (:mod:`fst_drake.tires.specialize`); same source again.
Terms whose coefficients are all zero are skipped on flags of
:class:`~fst_drake.tires.coefficients.MFCoefficients`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

__all__ = ["MFResult", "mf_scalar", "mf_array", "make_mf", "load_properties", "EPS", "SCALAR_OPS", "ARRAY_OPS"]

EPS = 1e-6  # MFeval's epsilon against 0/0 at zero load or speed [4.E6a]
_TWO_OVER_PI = 2.0 / math.pi


class MFResult(NamedTuple):
    """Outputs of one evaluation in the file's ISO-W axes (forces N, moments N m)."""

    Fx: float
    Fy: float
    Mz: float
    Mx: float
    My: float
    mux: float  # peak friction coefficient, longitudinal (4.E13)
    muy: float  # peak friction coefficient, lateral (4.E23)
    Kxk: float  # longitudinal slip stiffness dFx0/dkappa at zero slip, N (4.E15)
    Kya: float  # cornering stiffness dFy0/dalpha at zero slip, N/rad (4.E25)
    t: float  # pneumatic trail, m (4.E73)
    Mzr: float  # residual torque, N m (4.E75)


def make_mf(
    atan: Callable,
    sin: Callable,
    cos: Callable,
    tan: Callable,
    sqrt: Callable,
    exp: Callable,
    fabs: Callable,
    min1: Callable,
    sgn: Callable,
    sign0: Callable,
    neg_if_negative: Callable,
    power: Callable,
    sin_pi2_clip: Callable,
) -> Callable:
    """Build the combined-slip Magic Formula for one set of elementary operations.

    ``min1(x)`` is ``min(x, 1)``; ``sgn`` is the sign with ``sgn(0) = 1`` (MFeval's
    guard against dividing by zero), ``sign0`` the sign with ``sign0(0) = 0``;
    ``neg_if_negative(x, v)`` is ``-x`` where ``v < 0`` (backward running);
    ``sin_pi2_clip(r)`` is ``sin(pi/2 clip(r, -1, 1))``; ``power(x, e)`` is ``x**e``
    for ``x > 0`` and 0 otherwise.
    """

    def mf(c, Fz, kappa, alpha, gamma, Vx, p, w, omega_re, Fz_low, Fz_u, vdir):
        """Combined-slip forces and moments of one tire (or an array of tires).

        ``c`` is an :class:`MFCoefficients`; ``Fz`` N (>= 0, already limited to
        FZMAX); ``kappa`` -; ``alpha``, ``gamma`` rad (ISO-W; already limited to
        the file's ranges); ``Vx`` m/s, forward speed of the contact centre;
        ``p`` Pa; ``w`` the low-speed reduction factor (1 above VXLOW); ``omega_re``
        the wheel's rolling speed Omega*Re (for My at low speed); ``Fz_low`` the
        load the moments use (FZMIN as a lower limit); ``Fz_u`` the load before
        the FZMAX limit (rolling resistance uses it).
        """
        Fz0p = c.Fz0p
        dfz = (Fz - Fz0p) * c.inv_Fz0p  # (4.E2a)
        dpi = (p - c.NOMPRES) * c.inv_NOMPRES  # (4.E2b); zero for MF 5.2
        absVx = fabs(Vx)

        # Star variables: TNO uses alpha and gamma directly (use mode 111); the book's
        # definition alpha* = tan(alpha) sgn(Vx), gamma* = sin(gamma) is use mode 121.
        if c.use_tan_alpha:
            a_s = tan(alpha) * sgn(vdir)  # (4.E3)
            g_s = sin(gamma)  # (4.E4)
        else:
            a_s = alpha
            g_s = gamma
        gx = gamma * c.gx  # camber in the Fx terms that use gamma itself
        gy = g_s * c.gy
        gz = g_s * c.gz
        gzr = gamma * c.gz  # raw gamma in the Mz forms A58/A60/A56

        # Slip velocities and the friction decay with slip speed (4.E5, 4.E7; LMUV usually 0).
        Vsy = tan(alpha) * absVx
        if c.has_lmuv:
            Vsx = -kappa * absVx
            Vs = sqrt(Vsx * Vsx + Vsy * Vsy)
            decay = 1.0 + c.LMUV * Vs * c.inv_V0
            LMUX_s = c.LMUX / decay
            LMUY_s = c.LMUY / decay
        else:
            LMUX_s = c.LMUX
            LMUY_s = c.LMUY
        # Amu = 1 (MFeval, matches TNO), so LMU*' = LMU* (4.E8).
        LMUX_p = LMUX_s
        LMUY_p = LMUY_s
        Vc = sqrt(Vx * Vx + Vsy * Vsy)
        cos_ap = Vx / (Vc + EPS)  # cos(alpha') with alpha' = acos(Vx / Vc') (4.E6)

        # ---- pure longitudinal slip (4.E9-4.E18) ----
        mux = (c.PDX1 + c.PDX2 * dfz) * (1.0 + c.PPX3 * dpi + c.PPX4 * dpi * dpi) * (1.0 - c.PDX3 * gx * gx) * LMUX_s
        Dx = mux * Fz
        Kxk = Fz * (c.PKX1 + c.PKX2 * dfz) * exp(c.PKX3 * dfz) * (1.0 + c.PPX1 * dpi + c.PPX2 * dpi * dpi) * c.LKX
        Bx = Kxk / (c.Cx * Dx + EPS * sgn(Dx))
        SHx = (c.PHX1 + c.PHX2 * dfz) * c.LHX * w
        SVx = Fz * (c.PVX1 + c.PVX2 * dfz) * c.LVX * LMUX_p * w
        kx = kappa + SHx
        Ex = min1((c.PEX1 + c.PEX2 * dfz + c.PEX3 * dfz * dfz) * (1.0 - c.PEX4 * sgn(kx)) * c.LEX)
        bk = Bx * kx
        Fx0 = Dx * sin(c.Cx * atan(bk - Ex * (bk - atan(bk)))) + SVx
        Fx0 = neg_if_negative(Fx0, vdir)

        # ---- pure lateral slip (4.E19-4.E30) ----
        Cy = c.Cy
        pky_p = 1.0 + c.PPY1 * dpi
        pky2_p = 1.0 + c.PPY2 * dpi
        fz_n = Fz * c.inv_Fz0p
        Kya = (
            c.PKY1
            * Fz0p
            * pky_p
            * (1.0 - c.PKY3 * fabs(gy))
            * sin(c.PKY4 * atan(fz_n / ((c.PKY2 + c.PKY5 * gy * gy) * pky2_p)))
            * c.LKY
        )
        Kya_p = Kya + EPS * sgn(Kya)  # (4.E39)
        SVyg = Fz * (c.PVY3 + c.PVY4 * dfz) * gy * c.LKYC * LMUY_p  # (4.E28)
        SHy_0 = (c.PHY1 + c.PHY2 * dfz) * c.LHY
        if c.is_mf52:
            SHy = (SHy_0 + c.PHY3 * gy * c.LKYC) * w
        else:
            Kyg0 = Fz * (c.PKY6 + c.PKY7 * dfz) * (1.0 + c.PPY5 * dpi) * c.LKYC  # (4.E30)
            SHy = (SHy_0 + (Kyg0 * gy - SVyg) / Kya_p) * w  # (4.E27)
        SVy_0 = Fz * (c.PVY1 + c.PVY2 * dfz) * c.LVY * LMUY_p
        SVy = (SVy_0 + SVyg) * w  # (4.E29)
        muy_0 = (c.PDY1 + c.PDY2 * dfz) * (1.0 + c.PPY3 * dpi + c.PPY4 * dpi * dpi) * LMUY_s
        muy = muy_0 * (1.0 - c.PDY3 * gy * gy)  # (4.E23)
        Dy = muy * Fz
        ay = a_s + SHy
        Ey = min1((c.PEY1 + c.PEY2 * dfz) * (1.0 + c.PEY5 * gy * gy - (c.PEY3 + c.PEY4 * gy) * sgn(ay)) * c.LEY)
        By = Kya / (Cy * Dy + EPS * sgn(Dy))
        ba = By * ay
        Fy0 = Dy * sin(Cy * atan(ba - Ey * (ba - atan(ba)))) + SVy
        if c.use_tan_alpha:
            Fy0 = neg_if_negative(Fy0, vdir)

        # ---- combined slip, Fx (4.E50-4.E57) ----
        # Terms whose coefficients are all zero in this file are skipped (flags from MFCoefficients):
        # the simulation evaluates this four times a millisecond.
        if c.x_combined:
            Exa = min1(c.REX1 + c.REX2 * dfz)
            Bxa = (c.RBX1 + c.RBX3 * g_s * g_s) * cos(atan(c.RBX2 * kappa)) * c.LXAL
            if c.RHX1 != 0.0:
                b0 = Bxa * c.RHX1
                Gxa0 = cos(c.RCX1 * atan(b0 - Exa * (b0 - atan(b0))))
            else:
                Gxa0 = 1.0
            b1 = Bxa * (a_s + c.RHX1)
            Fx = cos(c.RCX1 * atan(b1 - Exa * (b1 - atan(b1)))) / Gxa0 * Fx0  # (4.E50, 4.E51)
        else:
            Fx = Fx0

        # ---- combined slip, Fy (4.E58-4.E67) ----
        if c.has_svyk:
            DVyk = muy * Fz * (c.RVY1 + c.RVY2 * dfz + c.RVY3 * gy) * cos(atan(c.RVY4 * a_s))
            SVyk = DVyk * sin(c.RVY5 * atan(c.RVY6 * kappa)) * c.LVYKA * w
        else:
            SVyk = 0.0
        if c.y_combined:
            SHyk = c.RHY1 + c.RHY2 * dfz
            Eyk = min1(c.REY1 + c.REY2 * dfz)
            Byk = (c.RBY1 + c.RBY4 * g_s * g_s) * cos(atan(c.RBY2 * (a_s - c.RBY3))) * c.LYKA
            if c.has_shyk:
                b0 = Byk * SHyk
                Gyk0 = cos(c.RCY1 * atan(b0 - Eyk * (b0 - atan(b0))))
            else:
                Gyk0 = 1.0
            b1 = Byk * (kappa + SHyk)
            Gyk = cos(c.RCY1 * atan(b1 - Eyk * (b1 - atan(b1)))) / Gyk0  # (4.E59)
        else:
            Gyk = 1.0
        Fy = Gyk * Fy0 + SVyk  # (4.E58)

        # ---- aligning torque (4.E31-4.E47, A54-A60) ----
        SHt = c.QHZ1 + c.QHZ2 * dfz + (c.QHZ3 + c.QHZ4 * dfz) * gz  # (4.E35)
        ar = a_s + SHy + SVy / Kya_p  # (4.E37, 4.E38)
        at = a_s + SHt  # (4.E34)
        Dt = (
            (c.QDZ1 + c.QDZ2 * dfz)
            * (1.0 - c.PPZ1 * dpi)
            * (1.0 + c.QDZ3 * gzr + c.QDZ4 * gzr * gzr)
            * Fz_low
            * c.R0_over_Fz0p
            * c.LTR
        )  # (A60)
        Bt = (
            (c.QBZ1 + c.QBZ2 * dfz + c.QBZ3 * dfz * dfz) * (1.0 + c.QBZ4 * gzr + c.QBZ5 * fabs(gzr)) * c.LKY / LMUY_s
        )  # (A58)
        Ct = c.QCZ1
        Et = min1(
            (c.QEZ1 + c.QEZ2 * dfz + c.QEZ3 * dfz * dfz)
            * (1.0 + (c.QEZ4 + c.QEZ5 * gz) * _TWO_OVER_PI * atan(Bt * Ct * at))
        )
        kk = Kxk / Kya_p * kappa
        at_eq = atan(sqrt(tan(at) ** 2 + kk * kk)) * sign0(at)  # (A55)
        if c.has_mzr:
            Dr = (
                Fz_low
                * c.R0
                * (
                    (c.QDZ6 + c.QDZ7 * dfz) * c.LRES
                    + ((c.QDZ8 + c.QDZ9 * dfz) * (1.0 + c.PPZ2 * dpi) + (c.QDZ10 + c.QDZ11 * dfz) * fabs(gz))
                    * gz
                    * c.LKZC
                )
                * LMUY_s
                * sign0(Vx)
                * cos(a_s)
            )  # (4.E47)
            Br = c.QBZ9 * c.LKY / LMUY_s + c.QBZ10 * By * Cy  # (4.E45)
            ar_eq = atan(sqrt(tan(ar) ** 2 + kk * kk)) * sign0(ar)  # (A54)
            Mzr = Dr * cos(atan(Br * ar_eq)) * w  # (4.E75), Cr = 1 without turn slip
        else:
            Mzr = 0.0 * Fz
        if c.has_s:
            s = c.R0 * (c.SSZ1 + c.SSZ2 * (Fy * c.inv_Fz0) + (c.SSZ3 + c.SSZ4 * dfz) * gzr) * c.LS  # (A56)
        else:
            s = 0.0
        bt = Bt * at_eq
        t = Dt * cos(Ct * atan(bt - Et * (bt - atan(bt)))) * cos_ap * c.LFZO * w  # (4.E73); LFZO as TNO does
        if c.is_mf52:
            Mz = -t * (Fy - SVyk) + Mzr + s * Fx
        else:
            # Fy' = Gyk * Fy0 at zero camber (4.E74): the pure lateral force again with gamma = 0.
            ay0 = a_s + SHy_0 * w
            Kya0 = c.PKY1 * Fz0p * pky_p * sin(c.PKY4 * atan(fz_n / (c.PKY2 * pky2_p))) * c.LKY
            Dy0 = muy_0 * Fz
            Ey0 = min1((c.PEY1 + c.PEY2 * dfz) * (1.0 - c.PEY3 * sgn(ay0)) * c.LEY)
            ba0 = Kya0 / (Cy * Dy0 + EPS * sgn(Dy0)) * ay0
            Fy0_g0 = Dy0 * sin(Cy * atan(ba0 - Ey0 * (ba0 - atan(ba0)))) + SVy_0 * w
            if c.use_tan_alpha:
                Fy0_g0 = neg_if_negative(Fy0_g0, vdir)
            Mz = -t * (Gyk * Fy0_g0) + Mzr + s * Fx  # (4.E71, 4.E72)

        # ---- overturning couple (Besselink draft eq. 49, as MFeval) ----
        # Below FZMIN MFeval (matching TNO) fades Mx with Fz (Fz/FZMIN)^2 and My with Fz (Fz/FZMIN).
        if c.fzmin > 0.0:
            rx = min1(Fz * c.inv_fzmin)
            Fz_x = Fz * rx * rx
            Fz_u = Fz_u * min1(Fz_u * c.inv_fzmin)
        else:
            Fz_x = Fz
        fy_n = Fy * c.inv_Fz0
        fz_x = Fz_x * c.inv_Fz0
        mx = c.QSX1 * c.LVMX - c.QSX2 * gamma * (1.0 + c.PPMX1 * dpi) - c.QSX12 * gamma * fabs(gamma) + c.QSX3 * fy_n
        if c.QSX4 != 0.0:
            mx = mx + c.QSX4 * cos(c.QSX5 * atan((c.QSX6 * fz_x) ** 2)) * sin(
                c.QSX7 * gamma + c.QSX8 * atan(c.QSX9 * fy_n)
            )
        if c.QSX10 != 0.0:
            mx = mx + c.QSX10 * atan(c.QSX11 * fz_x) * gamma
        Mx = c.R0 * Fz_x * c.LMX * mx + c.R0 * Fy * c.LMX * (c.QSX13 + c.QSX14 * fabs(gamma))

        # ---- rolling resistance (A48; MF 5.2 manual form) ----
        vr = Vx * c.inv_V0
        vr2 = vr * vr
        fz_y = Fz_u * c.inv_Fz0
        if c.is_mf52:
            My = -c.R0 * Fz_u * c.LMY * (c.QSY1 + c.QSY2 * Fx * c.inv_Fz0 + c.QSY3 * fabs(vr) + c.QSY4 * vr2 * vr2)
        else:
            My = (
                -c.R0
                * c.FNOMIN
                * c.LMY
                * (
                    c.QSY1
                    + c.QSY2 * Fx * c.inv_Fz0
                    + c.QSY3 * fabs(vr)
                    + c.QSY4 * vr2 * vr2
                    + (c.QSY5 + c.QSY6 * fz_y) * gamma * gamma
                )
                * power(fz_y, c.QSY7)
                * power(1.0 + dpi, c.QSY8)
            )
        My = neg_if_negative(My, vdir)
        # Below VXLOW of rolling speed the torque fades with the wheel's rotation and
        # reverses with it (MFeval's interpolation, written in Omega*Re).
        My = My * sin_pi2_clip(omega_re / c.VXLOW)

        return Fx, Fy, Mz, Mx, My, mux, muy, Kxk, Kya, t, Mzr

    return mf


# -- the two sets of operations (plain floats; numpy arrays) ------------------------------
def _min1(x: float) -> float:
    return x if x < 1.0 else 1.0


def _sgn(x: float) -> float:
    return -1.0 if x < 0.0 else 1.0


def _sign0(x: float) -> float:
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


def _neg_if_negative(x: float, v: float) -> float:
    return -x if v < 0.0 else x


def _sin_pi2_clip_scalar(r: float) -> float:
    if r >= 1.0:
        return 1.0
    if r <= -1.0:
        return -1.0
    return math.sin(0.5 * math.pi * r)


def _power(x: float, e: float) -> float:
    return x**e if x > 0.0 else 0.0


def _sin_pi2_clip_array(r):
    return np.sin(0.5 * np.pi * np.clip(r, -1.0, 1.0))


SCALAR_OPS = dict(
    atan=math.atan,
    sin=math.sin,
    cos=math.cos,
    tan=math.tan,
    sqrt=math.sqrt,
    exp=math.exp,
    fabs=abs,
    min1=_min1,
    sgn=_sgn,
    sign0=_sign0,
    neg_if_negative=_neg_if_negative,
    power=_power,
    sin_pi2_clip=_sin_pi2_clip_scalar,
)
ARRAY_OPS = dict(
    atan=np.arctan,
    sin=np.sin,
    cos=np.cos,
    tan=np.tan,
    sqrt=np.sqrt,
    exp=np.exp,
    fabs=np.abs,
    min1=lambda x: np.minimum(x, 1.0),
    sgn=lambda x: np.where(x < 0.0, -1.0, 1.0),
    sign0=np.sign,
    neg_if_negative=lambda x, v: np.where(v < 0.0, -x, x),
    power=lambda x, e: np.where(x > 0.0, np.abs(x) ** e, 0.0),
    sin_pi2_clip=_sin_pi2_clip_array,
)


mf_scalar = make_mf(**SCALAR_OPS)
mf_array = make_mf(**ARRAY_OPS)


# Bare names for load_properties (make_mf passes them to the formula itself).
sin = math.sin
atan = math.atan
exp = math.exp
fabs = abs


def load_properties(c, Fz: float, gamma: float, p: float) -> tuple[float, float, float, float]:
    """``(Kxk, Kya, mux, muy)`` at one load, without the rest of the formula (plain floats).

    The same expressions as in :func:`make_mf` (4.E13, 4.E15, 4.E23, 4.E25,
    without the LMUV slip-speed decay); the simulation needs them before the
    slips are known, to size the relaxation lengths. Written with the bare
    names of :data:`SCALAR_OPS` so that it can be specialised like the formula.
    Tests check that it agrees with the full formula.
    """
    dfz = (Fz - c.Fz0p) * c.inv_Fz0p
    dpi = (p - c.NOMPRES) * c.inv_NOMPRES
    if c.use_tan_alpha:
        g_s = sin(gamma)
    else:
        g_s = gamma
    gx = gamma * c.gx
    gy = g_s * c.gy
    mux = (c.PDX1 + c.PDX2 * dfz) * (1.0 + c.PPX3 * dpi + c.PPX4 * dpi * dpi) * (1.0 - c.PDX3 * gx * gx) * c.LMUX
    Kxk = Fz * (c.PKX1 + c.PKX2 * dfz) * exp(c.PKX3 * dfz) * (1.0 + c.PPX1 * dpi + c.PPX2 * dpi * dpi) * c.LKX
    Kya = (
        c.PKY1
        * c.Fz0p
        * (1.0 + c.PPY1 * dpi)
        * (1.0 - c.PKY3 * fabs(gy))
        * sin(c.PKY4 * atan(Fz * c.inv_Fz0p / ((c.PKY2 + c.PKY5 * gy * gy) * (1.0 + c.PPY2 * dpi))))
        * c.LKY
    )
    muy = (c.PDY1 + c.PDY2 * dfz) * (1.0 + c.PPY3 * dpi + c.PPY4 * dpi * dpi) * (1.0 - c.PDY3 * gy * gy) * c.LMUY
    return Kxk, Kya, mux, muy
