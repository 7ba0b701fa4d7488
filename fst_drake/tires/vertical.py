"""The tire's vertical model: load from deflection, loaded and effective rolling radius.

MF 6.1 (Pacejka 2012, appendix 3, eq. A3.3; Besselink et al. 2010, eqs. 1, 4, 5, 7;
in MFeval's form):

- free radius, grown by centrifugal force:
  ``R_omega = R0 (Q_RE0 + Q_V1 (Omega R0 / V0)^2)``;
- vertical force from the deflection rho = R_omega - (loaded radius):
  ``Fz = (1 + Q_V2 |Omega| R0/V0 - (Q_FCX Fx/Fz0)^2 - (Q_FCY Fy/Fz0)^2) (1 + PFZ1 dpi)
  (Q_FZ1 rho/R0 + Q_FZ2 (rho/R0)^2) Fz0`` with
  ``Q_FZ1 = sqrt((Cz R0/Fz0)^2 - 4 Q_FZ2)`` so that the stiffness is Cz =
  VERTICAL_STIFFNESS; plus VERTICAL_DAMPING times the deflection rate;
- a ``[DEFLECTION_LOAD_CURVE]`` table (``{pen fz}``), when the file has one,
  replaces the polynomial (the correction factors still apply);
- bottoming: below ``RIM_RADIUS + BOTTOM_OFFST`` of loaded radius the rim adds
  ``BOTTOM_STIFF`` times the extra deflection;
- effective rolling radius
  ``Re = R_omega - (Fz0/Cz)(DREFF atan(BREFF Fz/Fz0) + FREFF Fz/Fz0)``, Cz
  pressure-corrected.

An MF 5.2 file (no Q_FZ2, no pressure) gives the linear spring Fz = Cz rho.
MF 6.2's camber and lateral-force deflection terms (Q_CAM*, Q_FYS*, Q_FCY2) are
not modelled. The tire never pulls: Fz >= 0.
"""

from __future__ import annotations

import bisect
import math

from fst_drake.errors import InputError
from fst_drake.tires.coefficients import MFCoefficients
from fst_drake.tires.tir_file import TirFile

__all__ = ["VerticalModel"]


class VerticalModel:
    """Vertical force and radii of one tire (plain floats: it runs every step)."""

    def __init__(self, c: MFCoefficients, tir: TirFile, pressure_Pa: float | None = None):
        self.c = c
        if not c.VERTICAL_STIFFNESS > 0.0:
            raise InputError(
                tir.path,
                tir._where("VERTICAL", "VERTICAL_STIFFNESS"),
                "VERTICAL_STIFFNESS missing or not positive: the simulation needs the vertical model",
            )
        p = c.INFLPRES if pressure_Pa is None else float(pressure_Pa)
        dpi = (p - c.NOMPRES) * c.inv_NOMPRES
        self.pressure_factor = 1.0 + c.PFZ1 * dpi
        self.Cz = c.VERTICAL_STIFFNESS * self.pressure_factor  # (Besselink eq. 5)
        self.damping = c.VERTICAL_DAMPING
        self.R0 = c.R0
        self._fz0 = c.FNOMIN
        self._q1 = c.Q_FZ1_eff / c.R0 * c.FNOMIN  # N/m
        self._q2 = c.Q_FZ2 / (c.R0 * c.R0) * c.FNOMIN  # N/m^2
        self._speed = c.Q_V2 * c.R0 * c.inv_V0
        self._fcx = c.Q_FCX * c.inv_Fz0
        self._fcy = c.Q_FCY * c.inv_Fz0
        self._v1 = c.Q_V1 * (c.R0 * c.inv_V0) ** 2
        # Rim contact.
        self.bottom_radius = c.RIM_RADIUS + c.BOTTOM_OFFST if (c.RIM_RADIUS > 0.0 and c.BOTTOM_STIFF > 0.0) else 0.0
        self.bottom_stiffness = c.BOTTOM_STIFF
        # Effective rolling radius constants.
        self._re_scale = c.FNOMIN / self.Cz
        # Load-deflection table, if any.
        self._pen: list[float] | None = None
        self._fz: list[float] | None = None
        table = tir.tables.get("DEFLECTION_LOAD_CURVE")
        if table is not None and table.rows:
            if len(table.rows[0]) < 2:
                raise InputError(tir.path, "[DEFLECTION_LOAD_CURVE]", "expected two columns {pen fz}")
            pairs = sorted((r[0], r[1]) for r in table.rows)
            if pairs[0][0] > 0.0:
                pairs.insert(0, (0.0, 0.0))
            self._pen = [a for a, _ in pairs]
            self._fz = [b for _, b in pairs]

    def free_radius(self, omega: float) -> float:
        """Radius of the free, spinning tire, m."""
        return self.R0 * (self.c.Q_RE0 + self._v1 * omega * omega)

    def static_load(self, rho: float, omega: float = 0.0, Fx: float = 0.0, Fy: float = 0.0) -> float:
        """Vertical force at deflection ``rho`` (m), without damping or bottoming, N."""
        if rho <= 0.0:
            return 0.0
        if self._pen is None:
            base = self._q1 * rho + self._q2 * rho * rho
        else:
            base = self._interp(rho)
        fx = self._fcx * Fx
        fy = self._fcy * Fy
        return (1.0 + self._speed * abs(omega) - fx * fx - fy * fy) * self.pressure_factor * base

    def load(
        self, loaded_radius: float, rho_dot: float, omega: float, Fx: float, Fy: float
    ) -> tuple[float, float, float]:
        """``(Fz, rho, Re)`` at a loaded radius: vertical force (N, >= 0), deflection and effective rolling radius (m).

        ``rho_dot`` is the rate of deflection (m/s, positive compressing),
        ``omega`` the spin rate, ``Fx``/``Fy`` the current horizontal forces
        (they soften the tire through Q_FCX / Q_FCY). ``Re`` is only computed
        for a loaded tire (zero otherwise).
        """
        free = self.R0 * (self.c.Q_RE0 + self._v1 * omega * omega)
        rho = free - loaded_radius
        if rho <= 0.0:
            return 0.0, rho, 0.0
        fz = self.static_load(rho, omega, Fx, Fy) + self.damping * rho_dot
        if loaded_radius < self.bottom_radius:
            fz += self.bottom_stiffness * (self.bottom_radius - loaded_radius)
        if fz <= 0.0:
            return 0.0, rho, 0.0
        c = self.c
        f = fz * c.inv_Fz0
        return fz, rho, free - self._re_scale * (c.DREFF * math.atan(c.BREFF * f) + c.FREFF * f)

    def effective_radius(self, Fz: float, omega: float = 0.0) -> float:
        """Effective rolling radius Re (m): forward speed over spin rate in free rolling."""
        c = self.c
        f = Fz * c.inv_Fz0
        return self.free_radius(omega) - self._re_scale * (c.DREFF * math.atan(c.BREFF * f) + c.FREFF * f)

    def deflection(self, Fz: float, omega: float = 0.0) -> float:
        """Static deflection (m) carrying ``Fz`` at zero Fx, Fy (inverse of :meth:`static_load`)."""
        if Fz <= 0.0:
            return 0.0
        lo, hi = 0.0, max(Fz / self.Cz * 4.0, 1e-4)
        while self.static_load(hi, omega) < Fz:
            hi *= 2.0
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            if self.static_load(mid, omega) < Fz:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    def loaded_radius(self, Fz: float, omega: float = 0.0) -> float:
        """Loaded radius (m) at rest under ``Fz``, no bottoming."""
        return self.free_radius(omega) - self.deflection(Fz, omega)

    def _interp(self, rho: float) -> float:
        pen, fz = self._pen, self._fz
        i = bisect.bisect_right(pen, rho)
        if i >= len(pen):
            i = len(pen) - 1  # extrapolate with the last slope
        i = max(i, 1)
        x0, x1, y0, y1 = pen[i - 1], pen[i], fz[i - 1], fz[i]
        return y0 + (y1 - y0) * (rho - x0) / (x1 - x0)
