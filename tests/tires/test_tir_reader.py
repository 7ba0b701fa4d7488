"""Reading .tir files: every quirk of the TNO/ADAMS format, and malformed files."""

from __future__ import annotations

import pytest

from fst_drake.errors import InputError
from fst_drake.tires.coefficients import MFCoefficients
from fst_drake.tires.tir_file import parse_tir, read_tir

from .conftest import FST_TIRE

MINIMAL = """[MDI_HEADER]
FILE_TYPE = 'tir'
[UNITS]
LENGTH = 'meter'
FORCE = 'newton'
ANGLE = 'radians'
MASS = 'kg'
TIME = 'second'
[MODEL]
FITTYP = 61
[DIMENSION]
UNLOADED_RADIUS = 0.26
[VERTICAL]
FNOMIN = 750
[INERTIA]
MASS = 9.3
[LATERAL_COEFFICIENTS]
PCY1 = 1.3
PDY1 = 1.4
PKY1 = -40
[LONGITUDINAL_COEFFICIENTS]
PCX1 = 1.6
PDX1 = 1.5
PKX1 = 30
[ALIGNING_COEFFICIENTS]
QBZ1 = 9
"""


def write(tmp_path, text: str, name: str = "t.tir", newline: str = "\n"):
    path = tmp_path / name
    path.write_bytes(text.replace("\n", newline).encode("utf-8"))
    return path


def test_keys_are_per_section_mass_unit_and_number(tmp_path):
    tir = read_tir(write(tmp_path, MINIMAL))
    assert tir.value("UNITS", "MASS") == "kg"
    assert tir.number("INERTIA", "MASS") == pytest.approx(9.3)
    # The model coefficients never see the unit names.
    assert "LENGTH" not in tir.coefficients()


def test_comments_trailing_dollar_and_bang_lines(tmp_path):
    text = MINIMAL.replace(
        "PCY1 = 1.3",
        "$ a comment line\n! another one\nPCY1 = 1.3   $ shape factor, with = and ' inside\n"
        "PEY1 = 2.5 ! trailing bang comment",
    )
    tir = read_tir(write(tmp_path, text))
    assert tir.number("LATERAL_COEFFICIENTS", "PCY1") == 1.3
    assert tir.number("LATERAL_COEFFICIENTS", "PEY1") == 2.5


def test_dollar_inside_quotes_is_not_a_comment(tmp_path):
    tir = read_tir(write(tmp_path, MINIMAL.replace("FILE_TYPE = 'tir'", "FILE_TYPE = 'tir $ not a comment'")))
    assert tir.value("MDI_HEADER", "FILE_TYPE") == "tir $ not a comment"


@pytest.mark.parametrize(
    "text,value",
    [
        ("1.0231e+001", 10.231),
        ("8.731E-5", 8.731e-5),
        ("-1.5", -1.5),
        (".5", 0.5),
        ("+2", 2.0),
        ("1.0D+00", 1.0),
        ("3", 3.0),
        ("-0.0011733", -0.0011733),
    ],
)
def test_number_formats(tmp_path, text, value):
    tir = read_tir(write(tmp_path, MINIMAL.replace("PCY1 = 1.3", f"PCY1 = {text}")))
    assert tir.number("LATERAL_COEFFICIENTS", "PCY1") == pytest.approx(value, rel=1e-15)


@pytest.mark.parametrize("line", ["PCY1=1.3", "PCY1     =     1.3", "PCY1\t=\t1.3", "  PCY1 =1.3  ", "pcy1 = 1.3"])
def test_spacing_and_case_around_equals(tmp_path, line):
    tir = read_tir(write(tmp_path, MINIMAL.replace("PCY1 = 1.3", line)))
    assert tir.number("LATERAL_COEFFICIENTS", "PCY1") == 1.3


def test_crlf_line_endings(tmp_path):
    tir = read_tir(write(tmp_path, MINIMAL, newline="\r\n"))
    assert tir.number("LATERAL_COEFFICIENTS", "PCY1") == 1.3
    assert tir.value("UNITS", "MASS") == "kg"
    assert tir.fittyp == 61


def test_empty_values_count_as_absent_and_take_defaults(tmp_path):
    text = MINIMAL.replace("PCY1 = 1.3", "PCY1 = 1.3\nPDY2 =\nPEY1 = $ nothing here\nLMUY =")
    tir = read_tir(write(tmp_path, text))
    assert not tir.has("LATERAL_COEFFICIENTS", "PDY2")
    c = MFCoefficients(tir)
    assert c.PDY2 == 0.0 and c.PEY1 == 0.0  # model coefficients default to zero
    assert c.LMUY == 1.0  # scaling factors default to one
    assert c.LMUV == 0.0  # except the slip-speed friction decay


def test_missing_coefficients_take_the_standard_defaults(tmp_path):
    c = MFCoefficients(read_tir(write(tmp_path, MINIMAL)))
    assert c.PKX2 == 0.0 and c.QSX1 == 0.0 and c.RBY1 == 0.0
    assert all(getattr(c, name) == 1.0 for name in ("LFZO", "LCX", "LMUX", "LKY", "LTR", "LMX", "LMY", "LKYC"))
    assert c.Q_RE0 == 1.0 and c.PKY4 == 2.0
    assert c.VXLOW == 1.0


def test_table_sections_are_kept_as_tables(tmp_path):
    text = (
        MINIMAL + "[SHAPE]\n{radial width}\n 1.0    0.0\n 1.0    0.4\n 0.9    1.0\n"
        "[DEFLECTION_LOAD_CURVE]\n{pen       fz}\n0.000 0.0\n0.001 212\n0.002 428\n"
    )
    tir = read_tir(write(tmp_path, text))
    assert "SHAPE" not in tir.sections and "DEFLECTION_LOAD_CURVE" not in tir.sections
    assert tir.tables["SHAPE"].columns == ["radial", "width"]
    assert tir.tables["SHAPE"].rows[2] == [0.9, 1.0]
    assert tir.tables["DEFLECTION_LOAD_CURVE"].column(1) == [0.0, 212.0, 428.0]


def test_real_files_read(mf61_path, mf52_path, fsae_path):
    assert read_tir(mf61_path).tyreside == "right"
    assert read_tir(fsae_path).tyreside == "left"  # written 'Left'
    mf52 = read_tir(mf52_path)
    assert mf52.is_mf52 and mf52.version.startswith("MF 5.2")
    assert mf52.tables["SHAPE"].rows[0] == [1.0, 0.0]
    assert mf52.number("LONGITUDINAL_COEFFICIENTS", "PHX1") == pytest.approx(8.731e-5)
    assert read_tir(FST_TIRE).fittyp == 61


# -- malformed files: one line, with the line number -------------------------------------------
@pytest.mark.parametrize(
    "bad,line,fragment",
    [
        ("PCY1 = 1.2.3", 18, "expected a number or a quoted string"),
        ("PCY1 = 'unterminated", 18, "unterminated"),
        ("just some words", 18, "expected KEY = value"),
        ("[BROKEN", 18, "malformed section header"),
        ("PCY1 = 1.3\nPCY1 = 1.4", 19, "given twice"),
        ("PCY1 = 1.3 0.5", 18, "expected a number"),
    ],
)
def test_malformed_lines_name_file_and_line(tmp_path, bad, line, fragment):
    path = write(tmp_path, MINIMAL.replace("PCY1 = 1.3", bad))
    with pytest.raises(InputError) as err:
        read_tir(path)
    message = err.value.line()
    assert "\n" not in message
    assert message.startswith(f"{path}: line {line}: ")
    assert fragment in message


def test_key_before_any_section(tmp_path):
    with pytest.raises(InputError, match=r"line 1: .*before the first \[SECTION\]"):
        read_tir(write(tmp_path, "FITTYP = 61\n" + MINIMAL))


def test_unsupported_fittyp_and_missing_required(tmp_path):
    with pytest.raises(InputError, match=r"line 10: FITTYP: expected 6 or 21"):
        MFCoefficients(read_tir(write(tmp_path, MINIMAL.replace("FITTYP = 61", "FITTYP = 5"))))
    with pytest.raises(InputError, match="FNOMIN missing"):
        MFCoefficients(read_tir(write(tmp_path, MINIMAL.replace("FNOMIN = 750", ""))))


def test_non_si_units_are_refused(tmp_path):
    with pytest.raises(InputError, match=r"line 4: LENGTH = 'mm': only SI units"):
        read_tir(write(tmp_path, MINIMAL.replace("LENGTH = 'meter'", "LENGTH = 'mm'")))


def test_unreadable_file(tmp_path):
    with pytest.raises(InputError, match="cannot read the file"):
        read_tir(tmp_path / "missing.tir")


def test_parse_from_text_names_the_source():
    with pytest.raises(InputError, match=r"^inline: line 2: "):
        parse_tir("[MODEL]\nFITTYP = x y\n", "inline")


@pytest.mark.parametrize(
    "cut, named",
    [
        ("[LATERAL_COEFFICIENTS]\nPCY1 = 1.3\nPDY1 = 1.4\nPKY1 = -40\n", "[LATERAL_COEFFICIENTS]"),
        ("[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.6\nPDX1 = 1.5\nPKX1 = 30\n", "[LONGITUDINAL_COEFFICIENTS]"),
        ("[ALIGNING_COEFFICIENTS]\nQBZ1 = 9\n", "[ALIGNING_COEFFICIENTS]"),
        ("PDY1 = 1.4\n", "[LATERAL_COEFFICIENTS] PDY1"),
        ("PKX1 = 30\n", "[LONGITUDINAL_COEFFICIENTS] PKX1"),
    ],
)
def test_a_file_without_a_section_or_core_coefficient_is_refused_naming_it(tmp_path, cut, named):
    """Issue 13 item 6: no silent mu_y = 0 tire, no ZeroDivisionError later."""
    path = write(tmp_path, MINIMAL.replace(cut, ""))
    with pytest.raises(InputError) as e:
        MFCoefficients(read_tir(path))
    assert str(path) in e.value.line() and named in e.value.line()


def test_a_zero_peak_factor_is_refused(tmp_path):
    with pytest.raises(InputError, match="PDY1: expected a non-zero coefficient, got 0"):
        MFCoefficients(read_tir(write(tmp_path, MINIMAL.replace("PDY1 = 1.4", "PDY1 = 0"))))
