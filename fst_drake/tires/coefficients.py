"""The Magic Formula coefficients of one .tir file, with the standard's defaults filled in.

A coefficient the file does not give takes the value the standard gives it:
zero for a model coefficient, one for a scaling factor ``L*`` (except ``LMUV``,
the friction decay with slip speed, which is zero). A few entries are not
coefficients of a fit but constants of the equations and have their own
defaults, each with its reason:

- ``PKY4 = 2``: MF 5.2 writes the cornering stiffness as
  ``PKY1 Fz0 sin(2 atan(Fz / (PKY2 Fz0)))``; MF 6.1 made the 2 a coefficient.
- ``Q_RE0 = 1``: ratio of the free radius to ``UNLOADED_RADIUS``.
- ``VXLOW = 1 m/s``: the low-speed threshold of MFeval's example files.
- ``NOMPRES`` absent (MF 5.2): pressure terms are off (``dpi = 0``).
- ``LONGVL`` absent: only allowed if no term divides by it.

Load-independent products (``Fz0' = LFZO FNOMIN``, ``Cx = PCX1 LCX``, ...) are
precomputed here because the simulation evaluates the formula every step.
"""

from __future__ import annotations

import math

from fst_drake.errors import InputError
from fst_drake.tires.tir_file import TirFile

__all__ = ["MFCoefficients", "SCALING_FACTORS", "MF_COEFFICIENTS"]

SCALING_FACTORS = [
    "LFZO",
    "LCX",
    "LMUX",
    "LEX",
    "LKX",
    "LHX",
    "LVX",
    "LCY",
    "LMUY",
    "LEY",
    "LKY",
    "LHY",
    "LVY",
    "LTR",
    "LRES",
    "LXAL",
    "LYKA",
    "LVYKA",
    "LS",
    "LKYC",
    "LKZC",
    "LVMX",
    "LMX",
    "LMY",
    "LMP",
    "LGAX",
    "LGAY",
    "LGAZ",
    "LSGKP",
    "LSGAL",
    "LGYR",
]

# Every model coefficient the formula reads (default zero unless listed in _SPECIAL_DEFAULTS).
MF_COEFFICIENTS = (
    # longitudinal
    "PCX1 PDX1 PDX2 PDX3 PEX1 PEX2 PEX3 PEX4 PKX1 PKX2 PKX3 PHX1 PHX2 PVX1 PVX2 PPX1 PPX2 PPX3 PPX4 "
    "RBX1 RBX2 RBX3 RCX1 REX1 REX2 RHX1 PTX1 PTX2 PTX3 "
    # overturning
    "QSX1 QSX2 QSX3 QSX4 QSX5 QSX6 QSX7 QSX8 QSX9 QSX10 QSX11 QSX12 QSX13 QSX14 PPMX1 "
    # lateral
    "PCY1 PDY1 PDY2 PDY3 PEY1 PEY2 PEY3 PEY4 PEY5 PKY1 PKY2 PKY3 PKY4 PKY5 PKY6 PKY7 PHY1 PHY2 PHY3 "
    "PVY1 PVY2 PVY3 PVY4 PPY1 PPY2 PPY3 PPY4 PPY5 RBY1 RBY2 RBY3 RBY4 RCY1 REY1 REY2 RHY1 RHY2 "
    "RVY1 RVY2 RVY3 RVY4 RVY5 RVY6 PTY1 PTY2 "
    # rolling resistance
    "QSY1 QSY2 QSY3 QSY4 QSY5 QSY6 QSY7 QSY8 "
    # aligning
    "QBZ1 QBZ2 QBZ3 QBZ4 QBZ5 QBZ9 QBZ10 QCZ1 QDZ1 QDZ2 QDZ3 QDZ4 QDZ6 QDZ7 QDZ8 QDZ9 QDZ10 QDZ11 "
    "QEZ1 QEZ2 QEZ3 QEZ4 QEZ5 QHZ1 QHZ2 QHZ3 QHZ4 PPZ1 PPZ2 SSZ1 SSZ2 SSZ3 SSZ4 "
    # vertical, rolling radius, structure
    "VERTICAL_STIFFNESS VERTICAL_DAMPING BREFF DREFF FREFF Q_RE0 Q_V1 Q_V2 Q_FZ1 Q_FZ2 Q_FCX Q_FCY PFZ1 "
    "BOTTOM_OFFST BOTTOM_STIFF LONGITUDINAL_STIFFNESS LATERAL_STIFFNESS DAMP_VLOW "
    "PCFX1 PCFX2 PCFX3 PCFY1 PCFY2 PCFY3 "
    # dimensions
    "WIDTH ASPECT_RATIO RIM_RADIUS RIM_WIDTH"
).split()

_SPECIAL_DEFAULTS = {"Q_RE0": 1.0, "PKY4": 2.0, "LMUV": 0.0}

# What every Magic Formula fit (5.2, 6.1, 6.2) must give: the sections of the
# forces and the aligning moment, and in the force sections the shape, peak and
# stiffness factors, without which the formula has no force (D = 0: a tire with
# no grip) or divides by zero (B = K / (C D)). A default of zero for them would
# be a silent nonsense tire, so the file is refused instead.
REQUIRED = {
    "LONGITUDINAL_COEFFICIENTS": ("PCX1", "PDX1", "PKX1"),
    "LATERAL_COEFFICIENTS": ("PCY1", "PDY1", "PKY1"),
    "ALIGNING_COEFFICIENTS": (),
}

# Input ranges: absent means "no limit".
_RANGES = ("FZMIN", "FZMAX", "KPUMIN", "KPUMAX", "ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX", "PRESMIN", "PRESMAX")


class MFCoefficients:
    """All coefficients of one fit as float attributes, plus precomputed constants.

    Built from a :class:`TirFile`; ``friction_scale`` multiplies ``LMUX`` and
    ``LMUY`` (the road's friction relative to the surface the tire was fitted
    on: 1 dry, about 0.6-0.7 on a wetted skid pad). ``tan_alpha`` selects the
    book's alpha* = tan(alpha), gamma* = sin(gamma) (use mode 121) instead of
    alpha and gamma directly (use mode 111, what TNO does).
    """

    def __init__(self, tir: TirFile, friction_scale: float = 1.0, tan_alpha: bool = False):
        if not (friction_scale > 0.0 and math.isfinite(friction_scale)):
            raise InputError(tir.path, "friction_scale", f"expected a positive number, got {friction_scale!r}")
        coeffs = tir.coefficients()
        _check_required(tir)
        self.source = tir.path
        self.FITTYP = tir.fittyp
        self.is_mf52 = self.FITTYP in (6, 21)
        self.tyreside = tir.tyreside
        self.friction_scale = float(friction_scale)
        self.use_tan_alpha = bool(tan_alpha)

        for name in MF_COEFFICIENTS:
            setattr(self, name, float(coeffs.get(name, _SPECIAL_DEFAULTS.get(name, 0.0))))
        for name in SCALING_FACTORS:
            setattr(self, name, float(coeffs.get(name, 1.0)))
        self.LMUV = float(coeffs.get("LMUV", 0.0))
        for name in _RANGES:
            setattr(self, name, coeffs.get(name))

        def required(key: str, section: str) -> float:
            value = coeffs.get(key)
            if value is None or not value > 0.0:
                raise InputError(
                    tir.path,
                    tir._where(section, key),
                    f"{key}: expected a positive number, got {value!r}"
                    if value is not None
                    else f"{key} missing from [{section}]",
                )
            return float(value)

        self.FNOMIN = required("FNOMIN", "VERTICAL")
        self.UNLOADED_RADIUS = required("UNLOADED_RADIUS", "DIMENSION")
        self.VXLOW = float(coeffs.get("VXLOW", 1.0))
        if not self.VXLOW > 0.0:
            raise InputError(
                tir.path, tir._where("MODEL", "VXLOW"), f"VXLOW: expected a positive speed, got {self.VXLOW}"
            )
        longvl = coeffs.get("LONGVL")
        if longvl is None:
            if any(getattr(self, k) != 0.0 for k in ("QSY3", "QSY4", "Q_V1", "Q_V2")):
                raise InputError(
                    tir.path, "[MODEL] LONGVL", "LONGVL missing, but the speed terms (QSY3, QSY4, Q_V1, Q_V2) need it"
                )
            longvl = 1.0
        if not longvl > 0.0:
            raise InputError(
                tir.path, tir._where("MODEL", "LONGVL"), f"LONGVL: expected a positive speed, got {longvl}"
            )
        self.LONGVL = float(longvl)

        # Pressure: MF 6.x only. Without NOMPRES the pressure terms are off.
        nompres = coeffs.get("NOMPRES", 0.0)
        if self.is_mf52 or not nompres:
            self.NOMPRES = 0.0
            self.has_pressure = False
        else:
            self.NOMPRES = float(nompres)
            self.has_pressure = True
        self.INFLPRES = float(coeffs.get("INFLPRES", self.NOMPRES))

        # Road friction acts where the file's friction scaling does.
        self.LMUX *= self.friction_scale
        self.LMUY *= self.friction_scale

        self._precompute()

    def _precompute(self) -> None:
        """Load-independent products the formula would otherwise recompute every call."""
        self.Fz0p = self.LFZO * self.FNOMIN  # (4.E1)
        self.inv_Fz0p = 1.0 / self.Fz0p
        self.inv_Fz0 = 1.0 / self.FNOMIN
        self.inv_NOMPRES = 1.0 / self.NOMPRES if self.has_pressure else 0.0
        self.inv_V0 = 1.0 / self.LONGVL
        self.Cx = self.PCX1 * self.LCX  # (4.E11)
        self.Cy = self.PCY1 * self.LCY  # (4.E21)
        # In MF 5.2 camber enters through gamma times LGAX/LGAY/LGAZ; MF 6.1 has no such factors (they default to one).
        self.gx = self.LGAX
        self.gy = self.LGAY
        self.gz = self.LGAZ
        self.R0 = self.UNLOADED_RADIUS
        self.R0_over_Fz0p = self.R0 / self.Fz0p
        # MFeval's low-load limits (use mode 1xx): FZMIN only matters if positive.
        self.fzmin = float(self.FZMIN) if self.FZMIN and self.FZMIN > 0.0 else 0.0
        self.inv_fzmin = 1.0 / self.fzmin if self.fzmin > 0.0 else 0.0
        self.fzmax = float(self.FZMAX) if self.FZMAX else math.inf
        self.kpumin = float(self.KPUMIN) if self.KPUMIN is not None else -math.inf
        self.kpumax = float(self.KPUMAX) if self.KPUMAX is not None else math.inf
        self.alpmin = float(self.ALPMIN) if self.ALPMIN is not None else -math.inf
        self.alpmax = float(self.ALPMAX) if self.ALPMAX is not None else math.inf
        self.cammin = float(self.CAMMIN) if self.CAMMIN is not None else -math.inf
        self.cammax = float(self.CAMMAX) if self.CAMMAX is not None else math.inf
        self.presmin = float(self.PRESMIN) if self.PRESMIN else 0.0
        self.presmax = float(self.PRESMAX) if self.PRESMAX else math.inf
        self.has_lmuv = self.LMUV != 0.0
        # Groups of terms that vanish when their coefficients are zero (the formula skips them).
        self.x_combined = self.RCX1 != 0.0 and self.LXAL != 0.0 and (self.RBX1 != 0.0 or self.RBX3 != 0.0)
        self.y_combined = self.RCY1 != 0.0 and self.LYKA != 0.0 and (self.RBY1 != 0.0 or self.RBY4 != 0.0)
        self.has_shyk = self.RHY1 != 0.0 or self.RHY2 != 0.0
        self.has_svyk = (
            self.LVYKA != 0.0
            and self.RVY5 != 0.0
            and self.RVY6 != 0.0
            and (self.RVY1 != 0.0 or self.RVY2 != 0.0 or self.RVY3 != 0.0)
        )
        self.has_mzr = any(getattr(self, k) != 0.0 for k in ("QDZ6", "QDZ7", "QDZ8", "QDZ9", "QDZ10", "QDZ11"))
        self.has_s = any(getattr(self, k) != 0.0 for k in ("SSZ1", "SSZ2", "SSZ3", "SSZ4")) and self.LS != 0.0
        # Vertical model: Q_FZ1 follows from the stiffness at nominal load (MFeval; Besselink et al. 2010, eq. 4).
        if self.VERTICAL_STIFFNESS > 0.0:
            disc = (self.VERTICAL_STIFFNESS * self.R0 / self.FNOMIN) ** 2 - 4.0 * self.Q_FZ2
            if disc < 0.0:
                raise InputError(
                    self.source,
                    "[VERTICAL] Q_FZ2",
                    f"Q_FZ2 = {self.Q_FZ2:g} is too large for VERTICAL_STIFFNESS (no real Q_FZ1)",
                )
            self.Q_FZ1_eff = math.sqrt(disc)
        else:
            self.Q_FZ1_eff = 0.0

    def range_text(self) -> dict[str, tuple[float, float]]:
        """The file's validity ranges that are given, name -> (min, max)."""
        out = {}
        for label, lo, hi in (
            ("Fz_N", self.FZMIN, self.FZMAX),
            ("kappa", self.KPUMIN, self.KPUMAX),
            ("alpha_rad", self.ALPMIN, self.ALPMAX),
            ("gamma_rad", self.CAMMIN, self.CAMMAX),
            ("P_Pa", self.PRESMIN, self.PRESMAX),
        ):
            if lo is not None or hi is not None:
                out[label] = (lo if lo is not None else -math.inf, hi if hi is not None else math.inf)
        return out


def _check_required(tir: TirFile) -> None:
    """Refuse a file without a section or a core coefficient the formula needs (:data:`REQUIRED`)."""
    fit = f"FITTYP {tir.fittyp}"
    for section, keys in REQUIRED.items():
        if section not in tir.sections:
            raise InputError(tir.path, f"[{section}]", f"expected the section ({fit} needs it), got none")
        for key in keys:
            value = tir.number(section, key)
            if value is None:
                raise InputError(
                    tir.path, f"[{section}] {key}", f"expected a non-zero coefficient ({fit} needs it), got none"
                )
            if value == 0.0 or not math.isfinite(value):
                raise InputError(
                    tir.path, tir._where(section, key), f"{key}: expected a non-zero coefficient, got {value}"
                )
