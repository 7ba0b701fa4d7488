"""Agreement with the MFeval reference table for FSAE_Defaults.tir (use modes 111 and 121).

Tolerances are the reference README's: Fx and Fy 1e-6 relative; Mz 0.02 N m at
zero camber, 0.5 N m with camber or combined slip; the rest (Mx, My, and the
extra columns) like Fx and Fy.
"""

from __future__ import annotations

import csv

import numpy as np
import pytest

from fst_drake.tires.magic_formula import TireModel


def load(reference_csv, mode: str) -> dict[str, np.ndarray]:
    with open(reference_csv, newline="") as handle:
        rows = [r for r in csv.DictReader(handle) if r["use_mode"] == mode]
    assert rows, f"no rows for use mode {mode}"
    out = {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k not in ("case", "use_mode")}
    out["case"] = np.array([r["case"] for r in rows])
    return out


def close(actual, expected, rel: float, abs_floor: float) -> np.ndarray:
    return np.abs(actual - expected) <= np.maximum(rel * np.abs(expected), abs_floor)


@pytest.mark.parametrize("mode", ["111", "121"])
def test_forces_and_moments_match_mfeval(fsae_path, reference_csv, mode):
    ref = load(reference_csv, mode)
    model = TireModel(fsae_path, tan_alpha=(mode == "121"))
    out = model.evaluate(ref["Fz_N"], ref["kappa"], ref["alpha_rad"], ref["gamma_rad"], ref["Vx_mps"], ref["P_Pa"])
    # Fx, Fy: 1e-6 relative (an absolute floor of 1e-6 N where the reference is zero).
    for name, col in (("Fx", "Fx_N"), ("Fy", "Fy_N"), ("Mx", "Mx_Nm"), ("My", "My_Nm")):
        ok = close(getattr(out, name), ref[col], 1e-6, 1e-6)
        assert ok.all(), f"{name} differs in rows {np.flatnonzero(~ok)}"
    # Mz: 0.02 N m at zero camber in pure slip, 0.5 N m with camber or combined slip.
    plain = (ref["gamma_rad"] == 0.0) & (ref["case"] != "combined")
    tol = np.where(plain, 0.02, 0.5)
    err = np.abs(out.Mz - ref["Mz_Nm"])
    assert (err <= tol).all(), f"Mz differs by up to {err.max():.3g} N m"


@pytest.mark.parametrize("mode", ["111", "121"])
def test_characteristic_columns_match_mfeval(fsae_path, reference_csv, mode):
    ref = load(reference_csv, mode)
    model = TireModel(fsae_path, tan_alpha=(mode == "121"))
    out = model.evaluate(ref["Fz_N"], ref["kappa"], ref["alpha_rad"], ref["gamma_rad"], ref["Vx_mps"], ref["P_Pa"])
    for name, col in (
        ("mux", "mux"),
        ("muy", "muy"),
        ("Kxk", "Kxk_N"),
        ("Kya", "Kya_N_per_rad"),
        ("t", "t_m"),
        ("Mzr", "Mzr_Nm"),
    ):
        ok = close(getattr(out, name), ref[col], 1e-6, 1e-9)
        assert ok.all(), f"{name} differs in rows {np.flatnonzero(~ok)}"


def test_the_two_use_modes_differ_where_they_should(fsae_path, reference_csv):
    """alpha* = tan(alpha) changes Fy at large slip angles; the reference shows it, so must we."""
    direct = TireModel(fsae_path)
    tangent = TireModel(fsae_path, tan_alpha=True)
    a = np.radians(10.0)
    assert direct.evaluate(1000.0, 0.0, a, 0.0).Fy != pytest.approx(tangent.evaluate(1000.0, 0.0, a, 0.0).Fy, rel=1e-6)
    # At zero slip angle and zero camber they agree.
    assert direct.evaluate(1000.0, 0.1, 0.0, 0.0).Fx == pytest.approx(tangent.evaluate(1000.0, 0.1, 0.0, 0.0).Fx)
