"""Transient slip: first-order lags through the relaxation lengths, and low speed.

Pacejka (2012) section 7.2 / MF-Tyre's linear transient model: the contact
patch has a longitudinal and a lateral deflection u, v that follow the slip
speeds with the relaxation lengths sigma_kappa, sigma_alpha::

    du/dt = -Vsx - |Vx| u / sigma_kappa        kappa' = u / sigma_kappa
    dv/dt =  Vsy - |Vx| v / sigma_alpha        tan(alpha') = v / sigma_alpha

(ISO-W: Vsx = Vx - Omega Re, Vsy the lateral speed of the contact centre.) In
steady state kappa' and alpha' are the kinematic slips; at standstill the
equations become du/dt = -Vsx: the patch sticks and the tire is a spring of
the carcass stiffness C = K / sigma, which is what holds a parked car.

Relaxation lengths (MFeval's calculateRelax):

- MF 6.1/6.2: ``sigma = K / C`` with the carcass stiffnesses
  ``Cx = LONGITUDINAL_STIFFNESS (1 + PCFX1 dfz + PCFX2 dfz^2)(1 + PCFX3 dpi)``,
  ``Cy = LATERAL_STIFFNESS (1 + PCFY1 dfz + PCFY2 dfz^2)(1 + PCFY3 dpi)`` and K
  the slip / cornering stiffness at the current load;
- MF 5.2: ``sigma_kappa = (PTX1 + PTX2 dfz) exp(-PTX3 dfz) LSGKP R0 Fz/Fz0``,
  ``sigma_alpha = PTY1 sin(2 atan(Fz/(PTY2 Fz0'))) (1 - PKY3 |gamma|) R0 LFZO LSGAL``;
- a file with neither: sigma_kappa = 0.4 R0 and sigma_alpha = R0 at nominal
  load (typical orders, Pacejka ch. 7), i.e. constant carcass stiffnesses
  ``Cx = Kxk(Fz0) / (0.4 R0)``, ``Cy = |Kya(Fz0)| / R0``.

Why this is stable with Drake's explicit applied forces at 1 ms: each step the
deflections are advanced first, implicitly in the relaxation term and with
the slip speed of the current state, and the force is computed from the
*advanced* deflection. Wheel spin and deflection then form a symplectic-Euler
pair, stable while (omega_n h) < 2 with omega_n = sqrt(C R^2 / I_spin) (about
0.3 for a 0.2 kg m^2 wheel at 1 ms), for any speed and relaxation length.

Low speed (below VXLOW, MF-Tyre's treatment):

- the deflections are limited to what friction allows. At standstill the patch
  slides once the carcass force C u reaches mu Fz, so |u| <= mu_x Fz / Cx,
  |v| <= mu_y Fz / Cy; at and above VXLOW the limit is the file's slip range
  (|kappa'| <= max(|KPUMIN|, KPUMAX), at most 1.5; |alpha'| <= ALPMAX, at most
  80 deg). The two blend with MF-Tyre's cosine weight. Without the limit a
  wheel spinning at standstill would wind the deflection up without bound;
- a damping force on the slip speeds, faded in with the weight
  0.5 (1 + cos(pi |Vx| / VXLOW)): the stuck patch is a spring, against the
  mass the tire carries (and against the wheel's spin inertia), and would
  otherwise ring. The damping coefficient is the larger of the file's
  DAMP_VLOW times the carcass stiffness and a damping ratio ``zeta`` (default
  0.5) of the carried mass Fz/g on that spring, capped at half of what an
  explicit force allows on the wheel at this time step (spin inertia / (R0^2 h)
  longitudinally, wheel mass / h laterally). It is added to the slips fed to
  the Magic Formula, so friction still bounds the total.
"""

from __future__ import annotations

import math

from fst_drake.constants import G
from fst_drake.tires.coefficients import MFCoefficients

__all__ = ["SlipDynamics"]

_FALLBACK_SIGMA_KAPPA = 0.4  # times R0, at nominal load
_FALLBACK_SIGMA_ALPHA = 1.0  # times R0, at nominal load
_SIGMA_MIN = 1e-3  # m; keeps kappa' = u / sigma finite as the load goes to zero
_INV_G = 1.0 / G  # standard gravity, as the plant


class SlipDynamics:
    """Relaxation lengths and the per-step update of the contact-patch deflections of one tire.

    ``spin_inertia`` (kg m^2) and ``mass`` (kg) are the wheel body's, used to
    size the low-speed damping; ``time_step`` is the update period (s).
    """

    def __init__(
        self,
        c: MFCoefficients,
        time_step: float,
        spin_inertia: float,
        mass: float,
        zeta: float = 0.5,
        pressure_Pa: float | None = None,
        Kxk_nominal: float | None = None,
        Kya_nominal: float | None = None,
    ):
        self.c = c
        self.h = float(time_step)
        p = c.INFLPRES if pressure_Pa is None else float(pressure_Pa)
        dpi = (p - c.NOMPRES) * c.inv_NOMPRES
        self._px = 1.0 + c.PCFX3 * dpi
        self._py = 1.0 + c.PCFY3 * dpi
        r0 = c.R0
        if c.is_mf52 and c.PTX1 != 0.0:
            self.kind_x = "PTX"
        elif c.LONGITUDINAL_STIFFNESS > 0.0:
            self.kind_x = "stiffness"
        else:
            self.kind_x = "fallback"
        if c.is_mf52 and c.PTY1 != 0.0:
            self.kind_y = "PTY"
        elif c.LATERAL_STIFFNESS > 0.0:
            self.kind_y = "stiffness"
        else:
            self.kind_y = "fallback"
        self._cx0 = c.LONGITUDINAL_STIFFNESS
        self._cy0 = c.LATERAL_STIFFNESS
        if self.kind_x == "fallback":
            self._cx0 = max(abs(Kxk_nominal or 0.0), 1.0) / (_FALLBACK_SIGMA_KAPPA * r0)
        if self.kind_y == "fallback":
            self._cy0 = max(abs(Kya_nominal or 0.0), 1.0) / (_FALLBACK_SIGMA_ALPHA * r0)
        # Slip limits at and above VXLOW.
        kmax = max(abs(c.kpumin), abs(c.kpumax))
        self.kappa_cap = min(kmax if math.isfinite(kmax) else 1.0, 1.5)
        amax = max(abs(c.alpmin), abs(c.alpmax))
        self.tan_alpha_cap = math.tan(min(amax if math.isfinite(amax) else 1.4, math.radians(80.0)))
        # Low-speed damping.
        self.zeta = float(zeta)
        self.spin_inertia = float(spin_inertia)
        self.mass = float(mass)
        # Half of the explicit-damping limit c h / m < 2, with the wheel's spin inertia seen at the
        # contact point longitudinally and the wheel's mass laterally (the lightest things it pushes).
        self._cmax_x = 0.5 * 2.0 * self.spin_inertia / (r0 * r0) / self.h
        self._cmax_y = 0.5 * 2.0 * self.mass / self.h

    # -- relaxation lengths ------------------------------------------------------------
    def carcass_stiffness(self, Fz: float) -> tuple[float, float]:
        """Longitudinal and lateral carcass stiffness Cx, Cy (N/m) at load ``Fz``."""
        c = self.c
        dfz = (Fz - c.Fz0p) * c.inv_Fz0p
        cx = self._cx0 * (1.0 + c.PCFX1 * dfz + c.PCFX2 * dfz * dfz) * self._px
        cy = self._cy0 * (1.0 + c.PCFY1 * dfz + c.PCFY2 * dfz * dfz) * self._py
        return max(cx, 1.0), max(cy, 1.0)

    def relaxation_lengths(
        self, Fz: float, Kxk: float, Kya: float, gamma: float = 0.0
    ) -> tuple[float, float, float, float]:
        """``(sigma_kappa, sigma_alpha, Cx, Cy)`` at load ``Fz``: lengths in m, stiffnesses in N/m.

        For MF 5.2's PTX/PTY forms the stiffness is the one they imply, K / sigma.
        """
        c = self.c
        cx, cy = self.carcass_stiffness(Fz)
        if self.kind_x == "PTX":
            dfz = (Fz - c.Fz0p) * c.inv_Fz0p
            sk = (c.PTX1 + c.PTX2 * dfz) * math.exp(-c.PTX3 * dfz) * c.LSGKP * c.R0 * Fz * c.inv_Fz0
            sk = max(sk, _SIGMA_MIN)
            cx = max(abs(Kxk) / sk, 1.0)
        else:
            sk = max(abs(Kxk) / cx, _SIGMA_MIN)
        if self.kind_y == "PTY":
            fzn = c.PTY2 * c.Fz0p
            sa = (
                c.PTY1 * math.sin(2.0 * math.atan(Fz / fzn)) * (1.0 - c.PKY3 * abs(gamma)) * c.R0 * c.LFZO * c.LSGAL
                if fzn
                else 0.0
            )
            sa = max(sa, _SIGMA_MIN)
            cy = max(abs(Kya) / sa, 1.0)
        else:
            sa = max(abs(Kya) / cy, _SIGMA_MIN)
        return sk, sa, cx, cy

    # -- one step ---------------------------------------------------------------------------
    def low_speed_weight(self, vx: float) -> float:
        """MF-Tyre's reduction factor: 0 at standstill, 1 from VXLOW up (cosine in between)."""
        a = abs(vx)
        vlow = self.c.VXLOW
        if a >= vlow:
            return 1.0
        return 0.5 * (1.0 - math.cos(math.pi * a / vlow))

    def step(
        self,
        u: float,
        v: float,
        vx: float,
        vsx: float,
        vsy: float,
        Fz: float,
        Kxk: float,
        Kya: float,
        mux: float,
        muy: float,
        gamma: float,
    ) -> tuple[float, float, float, float, float]:
        """Advance the deflections by one step and return the slips to evaluate the formula at.

        ``(u, v)`` are the deflections (m) before the step; ``vx`` the forward
        speed of the contact centre, ``vsx = vx - Omega Re`` and ``vsy`` the slip
        speeds (m/s) of the current state; ``Kxk``, ``Kya``, ``mux``, ``muy`` the
        slip stiffnesses and friction at the current load ``Fz``.

        Returns ``(u, v, kappa, alpha, w)``: the advanced deflections, the
        transient slips kappa' = u / sigma_kappa and alpha' = atan(v / sigma_alpha)
        with the low-speed damping added (what the formula is evaluated at), and
        the low-speed weight w of the offsets (1 at and above VXLOW).
        """
        sk, sa, cx, cy = self.relaxation_lengths(Fz, Kxk, Kya, gamma)
        h = self.h
        a = vx if vx >= 0.0 else -vx
        vlow = self.c.VXLOW
        u = (u - h * vsx) / (1.0 + h * a / sk)
        v = (v + h * vsy) / (1.0 + h * a / sa)
        ucap = sk * self.kappa_cap
        vcap = sa * self.tan_alpha_cap
        if a >= vlow:
            w = 1.0
            umax, vmax = ucap, vcap
        else:
            # What friction lets the patch hold at standstill, blended into the slip range.
            w = 0.5 * (1.0 - math.cos(math.pi * a / vlow))
            us = abs(mux) * Fz / cx
            vs = abs(muy) * Fz / cy
            umax = us + (ucap - us) * w if ucap > us else ucap
            vmax = vs + (vcap - vs) * w if vcap > vs else vcap
        if u > umax:
            u = umax
        elif u < -umax:
            u = -umax
        if v > vmax:
            v = vmax
        elif v < -vmax:
            v = -vmax
        kappa = u / sk
        alpha = math.atan(v / sa)
        if w < 1.0:
            # Low-speed damping on the slip speeds, fed through the formula so friction bounds it.
            fade = 1.0 - w
            dvl = self.c.DAMP_VLOW
            m = Fz * _INV_G  # the mass this tire carries at rest
            dx = fade * min(max(dvl * cx, 2.0 * self.zeta * math.sqrt(cx * m)), self._cmax_x)
            dy = fade * min(max(dvl * cy, 2.0 * self.zeta * math.sqrt(cy * m)), self._cmax_y)
            if Kxk > 1e-9:
                kappa -= dx * vsx / Kxk
            if Kya > 1e-9 or Kya < -1e-9:
                alpha += dy * vsy / abs(Kya)
        return u, v, kappa, alpha, w
