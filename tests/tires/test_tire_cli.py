"""``fst-drake tire eval | plot | info`` and their one-line errors (exit status 2, no traceback)."""

from __future__ import annotations

import csv
import subprocess
import sys

import numpy as np
import pytest

from fst_drake.cli.main import main
from fst_drake.tires.magic_formula import TireModel

from .conftest import FST_TIRE, REPO

POINTS = """Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps
750,0.0,0.05,0.0,15
750,0.1,0.0,0.02,15
1200,-0.05,-0.08,-0.01,20
"""


def read_csv(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def test_eval_writes_the_forces_in_the_file_axes(tmp_path, capsys):
    points = tmp_path / "points.csv"
    points.write_text(POINTS)
    out = tmp_path / "out.csv"
    assert main(["tire", "eval", str(FST_TIRE), "--input", str(points), "--output", str(out)]) == 0
    rows = read_csv(out)
    assert list(rows[0]) == [
        "Fz_N",
        "kappa",
        "alpha_rad",
        "gamma_rad",
        "Vx_mps",
        "P_Pa",
        "Fx_N",
        "Fy_N",
        "Mz_Nm",
        "Mx_Nm",
        "My_Nm",
    ]
    model = TireModel(FST_TIRE)
    for row in rows:
        ref = model.evaluate(
            float(row["Fz_N"]),
            float(row["kappa"]),
            float(row["alpha_rad"]),
            float(row["gamma_rad"]),
            float(row["Vx_mps"]),
        )
        assert float(row["P_Pa"]) == model.pressure_Pa  # INFLPRES when the column is absent
        for name, col in (("Fx", "Fx_N"), ("Fy", "Fy_N"), ("Mz", "Mz_Nm"), ("Mx", "Mx_Nm"), ("My", "My_Nm")):
            assert float(row[col]) == pytest.approx(float(getattr(ref, name)), rel=1e-10, abs=1e-9)
    assert "wrote 3 points" in capsys.readouterr().out


def test_eval_reproduces_the_mfeval_reference_in_both_modes(tmp_path, fsae_path, reference_csv):
    ref = read_csv(reference_csv)
    for mode, flag in (("111", []), ("121", ["--tan-alpha"])):
        rows = [r for r in ref if r["use_mode"] == mode]
        points = tmp_path / f"points{mode}.csv"
        with open(points, "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(["Fz_N", "kappa", "alpha_rad", "gamma_rad", "Vx_mps", "P_Pa"])
            for r in rows:
                writer.writerow([r["Fz_N"], r["kappa"], r["alpha_rad"], r["gamma_rad"], r["Vx_mps"], r["P_Pa"]])
        out = tmp_path / f"out{mode}.csv"
        assert main(["tire", "eval", str(fsae_path), "--input", str(points), "--output", str(out)] + flag) == 0
        got = read_csv(out)
        fx = np.array([float(g["Fx_N"]) for g in got])
        fy = np.array([float(g["Fy_N"]) for g in got])
        np.testing.assert_allclose(fx, [float(r["Fx_N"]) for r in rows], rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(fy, [float(r["Fy_N"]) for r in rows], rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize(
    "text,where,fragment",
    [
        ("Fz_N,kappa,alpha_rad,gamma_rad\n1,2,3,4\n", "line 1", "missing column Vx_mps"),
        (
            "Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps\n750,0.1,abc,0,15\n",
            "row 1 (line 2), column alpha_rad",
            "expected a number, got 'abc'",
        ),
        (
            "Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps\n750,0.1,0,0,15\n750,0.1,0\n",
            "row 2 (line 3)",
            "expected 5 values, got 3",
        ),
        (
            "Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps\n-5,0.1,0,0,15\n",
            "row 1 (line 2), column Fz_N",
            "expected a load >= 0",
        ),
        ("Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps\n750,nan,0,0,15\n", "row 1 (line 2), column kappa", "finite"),
        ("", "line 1", "empty file"),
    ],
)
def test_eval_bad_csv_is_one_line_and_exit_2(tmp_path, capsys, text, where, fragment):
    points = tmp_path / "bad.csv"
    points.write_text(text)
    status = main(["tire", "eval", str(FST_TIRE), "--input", str(points), "--output", str(tmp_path / "o.csv")])
    assert status == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err
    assert err.startswith(f"fst-drake: {points}: {where}: ")
    assert fragment in err


def test_malformed_tir_is_one_line_and_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.tir"
    bad.write_text("[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN = 7 50\n")
    assert main(["tire", "info", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"fst-drake: {bad}: line 4: FNOMIN: expected a number or a quoted string, got '7 50'"


def test_cli_error_has_no_traceback_in_a_real_process(tmp_path):
    bad = tmp_path / "bad.tir"
    bad.write_text("[MODEL]\r\nFITTYP = 61\r\nnonsense here\r\n")
    proc = subprocess.run(
        [sys.executable, "-m", "fst_drake.cli.main", "tire", "info", str(bad)],
        capture_output=True,
        text=True,
        cwd=REPO,
        timeout=120,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert (
        proc.stderr.strip()
        == f"fst-drake: {bad}: line 3: expected KEY = value, [SECTION] or a comment, got 'nonsense here'"
    )


def test_info_reports_format_dimensions_load_and_peaks(capsys):
    assert main(["tire", "info", str(FST_TIRE)]) == 0
    text = capsys.readouterr().out
    assert "MF 6.1" in text and "unloaded radius 0.2600 m" in text and "FNOMIN = 750 N" in text
    assert "mu_x = 1.650" in text and "mu_y = 1.600" in text


def test_info_of_the_reference_files(capsys, mf52_path, mf61_path):
    assert main(["tire", "info", str(mf52_path)]) == 0
    assert "MF 5.2" in capsys.readouterr().out
    assert main(["tire", "info", str(mf61_path)]) == 0
    assert "fitted for the right side" in capsys.readouterr().out


def test_plot_writes_the_pngs(tmp_path, capsys):
    out = tmp_path / "plots"
    assert main(["tire", "plot", str(FST_TIRE), "--out", str(out)]) == 0
    names = sorted(p.name for p in out.glob("*.png"))
    assert names == sorted(
        f"fst05e_10in_{s}.png" for s in ("fy_alpha", "fx_kappa", "mz_alpha", "fy_fx_combined", "cornering_stiffness")
    )
    assert all((out / n).stat().st_size > 10_000 for n in names)
    assert capsys.readouterr().out.count(".png") == 5


def _without_section(text: str, section: str) -> str:
    """The .tir text with ``[section]`` and its lines removed."""
    out, skip = [], False
    for line in text.splitlines(keepends=True):
        if line.strip().startswith("["):
            skip = line.strip().upper() == f"[{section}]"
        if not skip:
            out.append(line)
    return "".join(out)


@pytest.mark.parametrize("action", ["info", "eval"])
def test_a_file_without_lateral_coefficients_is_one_line_exit_2(tmp_path, capsys, action):
    """Issue 13 item 6: not mu_y = 0 and exit 0, but the file and the section named."""
    bad = tmp_path / "no_lateral.tir"
    bad.write_text(_without_section(FST_TIRE.read_text(), "LATERAL_COEFFICIENTS"))
    points = tmp_path / "points.csv"
    points.write_text(POINTS)
    argv = ["tire", action, str(bad)] + (
        ["--input", str(points), "--output", str(tmp_path / "o.csv")] if action == "eval" else []
    )
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert str(bad) in err and "[LATERAL_COEFFICIENTS]" in err
    assert not (tmp_path / "o.csv").exists()
