"""The Magic Formula tire model of one .tir file: steady-state forces and moments.

:class:`TireModel` evaluates Fx, Fy, Mz, Mx, My under pure and combined slip,
with load, inclination and inflation pressure (MF 6.1/6.2), every scaling
factor, turn slip off. The equations are in :mod:`fst_drake.tires.mf_equations`;
this module adds what surrounds them in MFeval's use mode 111 / 121:

- the input limits of the file (FZMAX, FZMIN for the moments, KPUMIN/KPUMAX,
  ALPMIN/ALPMAX, CAMMIN/CAMMAX, PRESMIN/PRESMAX) when they are given;
- the low-speed treatment below VXLOW for steady-state points (slip reduced in
  proportion to the speed, offsets faded with a cosine);
- the side of the car the tire is mounted on.

Everything is in the file's own axes, ISO-W (TYDEX W): x forward along the
wheel's heading in the road plane, z up along the road normal, y to the left;
angles in rad, slip angle positive when the contact centre moves to the left
of the heading (giving a negative Fy), inclination positive when the top of
the wheel leans to the right (the -y side). Conversion to and from the
vehicle's axes happens in one place only, :mod:`fst_drake.tires.axes`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fst_drake.errors import InputError
from fst_drake.tires.coefficients import MFCoefficients
from fst_drake.tires.mf_equations import SCALAR_OPS, MFResult, mf_array, mf_scalar
from fst_drake.tires.specialize import specialize
from fst_drake.tires.tir_file import TirFile, read_tir

__all__ = ["TireModel", "PeakFriction", "SIDES"]

SIDES = ("left", "right")


@dataclass(frozen=True)
class PeakFriction:
    """Peak force over load of the pure-slip curves at one load, and where the peak is."""

    Fz_N: float
    mu_x: float  # max |Fx| / Fz over kappa (braking or driving, whichever is larger)
    kappa_at_peak: float
    mu_y: float  # max |Fy| / Fz over the slip angle
    alpha_at_peak_rad: float


class TireModel:
    """One tire: a .tir file's Magic Formula, mounted on one side of the car.

    Mounting (TYRESIDE). A fit describes the tire on the side it was measured
    on (``[MODEL] TYRESIDE``, left if absent). The same tire on the other side
    of the car is its mirror image in the wheel's x-z plane, so for a tire used
    on the side opposite to its file the model evaluates the file at
    ``(kappa, -alpha, -gamma)`` and returns ``(Fx, -Fy, -Mz, -Mx, My)``; the
    lateral offsets (conicity, ply steer: PHY*, PVY*, QSX1, ...) change sign with
    it. Fx, My and the stiffnesses are unchanged.

    Parameters: ``tir`` a :class:`TirFile` or a path; ``mount_side`` ``"left"``
    or ``"right"`` (``None``: the file's own side, i.e. no mirroring);
    ``tan_alpha`` use alpha* = tan(alpha), gamma* = sin(gamma) (use mode 121)
    instead of alpha and gamma directly (111); ``friction_scale`` scales LMUX
    and LMUY (road friction relative to the fitted surface); ``pressure_Pa``
    the inflation pressure (default: the file's INFLPRES).
    """

    def __init__(
        self,
        tir: TirFile | str | Path,
        mount_side: str | None = None,
        *,
        tan_alpha: bool = False,
        friction_scale: float = 1.0,
        pressure_Pa: float | None = None,
    ):
        self.tir = tir if isinstance(tir, TirFile) else read_tir(tir)
        self.c = MFCoefficients(self.tir, friction_scale=friction_scale, tan_alpha=tan_alpha)
        side = (mount_side or self.c.tyreside).lower()
        if side not in SIDES:
            raise InputError(self.tir.path, "mount_side", f"expected 'left' or 'right', got {mount_side!r}")
        self.mount_side = side
        self.mirrored = side != self.c.tyreside
        self.tan_alpha = bool(tan_alpha)
        self.friction_scale = float(friction_scale)
        self.pressure_Pa = float(pressure_Pa) if pressure_Pa is not None else self.c.INFLPRES
        # Mirroring as two constant signs, so the simulation loop needs no branch.
        self._m = -1.0 if self.mirrored else 1.0
        self._mf_fast = None  # the formula specialised for this file, built on first use

    # -- construction of variants -----------------------------------------------------
    @classmethod
    def from_file(cls, path: str | Path, mount_side: str | None = None, **kwargs) -> TireModel:
        """Read ``path`` and build the model (see the class for the keyword arguments)."""
        return cls(read_tir(path), mount_side, **kwargs)

    def variant(
        self,
        *,
        mount_side: str | None = None,
        tan_alpha: bool | None = None,
        friction_scale: float | None = None,
        pressure_Pa: float | None = None,
    ) -> TireModel:
        """The same file with some settings changed (the file is not re-read)."""
        return TireModel(
            self.tir,
            mount_side or self.mount_side,
            tan_alpha=self.tan_alpha if tan_alpha is None else tan_alpha,
            friction_scale=self.friction_scale if friction_scale is None else friction_scale,
            pressure_Pa=self.pressure_Pa if pressure_Pa is None else pressure_Pa,
        )

    # -- properties ---------------------------------------------------------------------
    @property
    def path(self) -> str:
        """The .tir file this model was read from."""
        return self.tir.path

    @property
    def version(self) -> str:
        """Format version in words (``"MF 6.1"``, ``"MF 5.2 (PAC2002)"``)."""
        return self.tir.version

    @property
    def nominal_load_N(self) -> float:
        """FNOMIN, the load the coefficients are normalised to."""
        return self.c.FNOMIN

    @property
    def unloaded_radius_m(self) -> float:
        """UNLOADED_RADIUS."""
        return self.c.R0

    # -- steady state, vectorised ---------------------------------------------------------
    def evaluate(self, Fz, kappa, alpha, gamma, Vx=None, P=None) -> MFResult:
        """Steady-state combined-slip forces and moments for arrays of operating points.

        ``Fz`` N (> 0 compresses the tire), ``kappa`` -, ``alpha`` and ``gamma``
        rad, ``Vx`` m/s (default LONGVL), ``P`` Pa (default the inflation
        pressure). Inputs broadcast against each other. Returns an
        :class:`MFResult` of arrays in the mounted side's ISO-W axes. Points
        below VXLOW get the standard's low-speed treatment; inputs outside the
        file's ranges are held at the range limits (as MF-Tyre does).
        """
        c = self.c
        Vx = c.LONGVL if Vx is None else Vx
        P = self.pressure_Pa if P is None else P
        Fz, kappa, alpha, gamma, Vx, P = (
            np.asarray(a, dtype=float) for a in np.broadcast_arrays(Fz, kappa, alpha, gamma, Vx, P)
        )
        m = self._m
        alpha = alpha * m
        gamma = gamma * m
        Fz = np.maximum(Fz, 0.0)
        Fz_u = Fz
        omega_re = np.abs(Vx) * (1.0 + kappa)  # rolling speed Omega*Re implied by the slip ratio (MFeval's My)
        absV = np.abs(Vx)
        low = absV <= c.VXLOW
        # Below VXLOW: offsets fade with a cosine, slip is reduced in proportion to the speed.
        w = np.where(low, 0.5 * (1.0 - np.cos(np.pi * Vx / c.VXLOW)), 1.0)
        kappa = np.where(low, kappa * absV / c.VXLOW, kappa)
        speed_sum = absV + np.abs(np.tan(alpha) * Vx)
        alpha = np.where(speed_sum < c.VXLOW, alpha * speed_sum / c.VXLOW, alpha)
        alpha = np.clip(alpha, c.alpmin, c.alpmax)
        gamma = np.clip(gamma, c.cammin, c.cammax)
        kappa = np.clip(kappa, c.kpumin, c.kpumax)
        Fz = np.minimum(Fz, c.fzmax)
        P = np.clip(P, c.presmin, c.presmax)
        Fz_low = np.where(Fz > 0.0, np.maximum(Fz, c.fzmin), 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            out = mf_array(c, Fz, kappa, alpha, gamma, Vx, P, w, omega_re, Fz_low, Fz_u, Vx)
        out = [np.asarray(o, dtype=float) * np.ones_like(Fz) for o in out]
        return MFResult(
            out[0],
            m * out[1],
            m * out[2],
            m * out[3],
            out[4],
            out[5],
            np.abs(out[6]),
            out[7],
            out[8],
            out[9],
            m * out[10],
        )

    # -- one point, plain floats (the simulation loop) ----------------------------------------
    def forces(
        self, Fz: float, kappa: float, alpha: float, gamma: float, Vx: float, p: float, w: float, omega_re: float
    ) -> tuple:
        """Combined-slip outputs at one operating point, as a tuple of floats.

        For the simulation (the formula partially evaluated for this file's
        coefficients, :mod:`fst_drake.tires.specialize`, which gives the same
        numbers): ``kappa`` and ``alpha`` are the (transient) slips,
        ``w`` the low-speed fade of the offsets (1 above VXLOW) and ``omega_re``
        the wheel's rolling speed Omega*Re (signed: rolling resistance opposes
        the rotation); no further low-speed slip reduction is applied, and no
        backward-running sign flip (the transient slips carry the direction of
        the slip velocity themselves). Returns ``(Fx, Fy, Mz, Mx, My, mux, muy, Kxk, Kya, t, Mzr)``
        in the mounted side's ISO-W axes.
        """
        c = self.c
        m = self._m
        # The file's ranges, as comparisons (cheaper than min/max calls in this loop).
        if Fz < 0.0:
            Fz = 0.0
        Fz_u = Fz
        if Fz > c.fzmax:
            Fz = c.fzmax
        alpha *= m
        gamma *= m
        if alpha < c.alpmin:
            alpha = c.alpmin
        elif alpha > c.alpmax:
            alpha = c.alpmax
        if gamma < c.cammin:
            gamma = c.cammin
        elif gamma > c.cammax:
            gamma = c.cammax
        if kappa < c.kpumin:
            kappa = c.kpumin
        elif kappa > c.kpumax:
            kappa = c.kpumax
        if p < c.presmin:
            p = c.presmin
        elif p > c.presmax:
            p = c.presmax
        Fz_low = (Fz if Fz > c.fzmin else c.fzmin) if Fz > 0.0 else 0.0
        fast = self._mf_fast
        if fast is None:
            fast = self._mf_fast = specialize(mf_scalar, c, SCALAR_OPS)
        Fx, Fy, Mz, Mx, My, mux, muy, Kxk, Kya, t, Mzr = fast(
            c, Fz, kappa, alpha, gamma, Vx, p, w, omega_re, Fz_low, Fz_u, 1.0
        )
        return Fx, m * Fy, m * Mz, m * Mx, My, mux, abs(muy), Kxk, Kya, t, m * Mzr

    # -- characteristic numbers -------------------------------------------------------------------
    def slip_stiffness(self, Fz, P=None) -> np.ndarray:
        """Longitudinal slip stiffness Kxk = dFx0/dkappa at zero slip, N (4.E15)."""
        return self.evaluate(Fz, 0.0, 0.0, 0.0, P=P).Kxk

    def cornering_stiffness(self, Fz, gamma=0.0, P=None) -> np.ndarray:
        """Cornering stiffness Kya = dFy0/dalpha at zero slip, N/rad (4.E25); negative for ISO-W."""
        return self.evaluate(Fz, 0.0, 0.0, gamma, P=P).Kya

    def camber_stiffness(self, Fz, P=None, d_gamma: float = 1e-4) -> np.ndarray:
        """dFy/dgamma at zero slip, N/rad, by a central difference of the full model."""
        plus = self.evaluate(Fz, 0.0, 0.0, d_gamma, P=P).Fy
        minus = self.evaluate(Fz, 0.0, 0.0, -d_gamma, P=P).Fy
        return (plus - minus) / (2.0 * d_gamma)

    def peak_friction(self, Fz: float | None = None, P: float | None = None, gamma: float = 0.0) -> PeakFriction:
        """Peak |Fx|/Fz and |Fy|/Fz of the pure-slip curves at load ``Fz`` (default FNOMIN).

        Found on a fine grid of the slip and refined by a parabola through the
        best three points; over kappa in the file's range (at most -1..1) and the
        slip angle within the file's range (at most +-30 deg).
        """
        c = self.c
        Fz = c.FNOMIN if Fz is None else float(Fz)
        k_lo = max(c.kpumin, -1.0)
        k_hi = min(c.kpumax, 1.0)
        a_lim = min(c.alpmax, -c.alpmin, math.radians(30.0))
        kappas = np.linspace(k_lo, k_hi, 4001)
        alphas = np.linspace(-a_lim, a_lim, 4001)
        fx = np.abs(self.evaluate(Fz, kappas, 0.0, gamma, P=P).Fx)
        fy = np.abs(self.evaluate(Fz, 0.0, alphas, gamma, P=P).Fy)

        def refine(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
            i = int(np.argmax(y))
            if 0 < i < len(y) - 1:
                y0, y1, y2 = y[i - 1], y[i], y[i + 1]
                den = y0 - 2.0 * y1 + y2
                if den < 0.0:
                    d = 0.5 * (y0 - y2) / den
                    h = x[1] - x[0]
                    return float(y1 - 0.25 * (y0 - y2) * d), float(x[i] + d * h)
            return float(y[i]), float(x[i])

        fxm, km = refine(kappas, fx)
        fym, am = refine(alphas, fy)
        return PeakFriction(Fz, fxm / Fz, km, fym / Fz, am)

    def __repr__(self) -> str:
        return (
            f"TireModel({Path(self.path).name!r}, {self.version}, mounted {self.mount_side}"
            f"{' (mirrored)' if self.mirrored else ''}, friction_scale={self.friction_scale:g})"
        )
