"""Reading tire property (.tir) files as the TNO / ADAMS format writes them.

A .tir file is a list of ``[SECTION]`` blocks. Inside a block a line is one of

- ``KEY = value`` with the value a number (``1.0231e+001``, ``8.731E-5``,
  Fortran ``1.0D+00``), a single-quoted string (``'Left'``), or nothing at all
  (an empty value: the key counts as absent);
- a comment: a line starting with ``$`` or ``!``; a ``$`` or ``!`` after a value
  (outside quotes) starts a trailing comment;
- in a table section (``[SHAPE]``, ``[DEFLECTION_LOAD_CURVE]``, ...) a ``{col
  col}`` header followed by rows of numbers.

Keys are kept per section because the same name means different things in
different sections: ``MASS`` is a unit name under ``[UNITS]`` and a number under
``[INERTIA]``. Key and section names are case-insensitive (stored upper case).
Line endings may be CRLF; spacing around ``=`` varies.

A malformed file raises :class:`fst_drake.errors.InputError` naming the file,
``line N`` and the problem, which the command line prints as one line.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from fst_drake.errors import InputError

__all__ = ["TirFile", "TirTable", "read_tir", "parse_tir", "MF_VERSIONS", "SECTIONS_NOT_COEFFICIENTS"]

# FITTYP -> human-readable format version. 6 and 21 are MF 5.2 / PAC2002 fits.
MF_VERSIONS: dict[int, str] = {6: "MF 5.2 (PAC2002)", 21: "MF 5.2 (PAC2002)", 61: "MF 6.1", 62: "MF 6.2"}

# Sections whose keys are not model coefficients (names, units, bookkeeping).
SECTIONS_NOT_COEFFICIENTS = ("MDI_HEADER", "UNITS")

# The only unit system the model accepts: everything in the simulator is SI.
_SI_UNITS = {
    "LENGTH": ("meter", "metre", "m"),
    "FORCE": ("newton", "n"),
    "ANGLE": ("radian", "radians", "rad"),
    "MASS": ("kg", "kilogram", "kilograms"),
    "TIME": ("second", "seconds", "sec", "s"),
}

_SECTION_RE = re.compile(r"^\[\s*([A-Za-z0-9_ \-]+?)\s*\]$")
_KEY_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_NUMBER_RE = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+)?$")


@dataclass
class TirTable:
    """A table section (``[SHAPE]``, load-deflection curves): named columns of numbers."""

    name: str
    columns: list[str]
    rows: list[list[float]] = field(default_factory=list)

    def column(self, index: int) -> list[float]:
        """The values of one column, in file order."""
        return [row[index] for row in self.rows]


@dataclass
class TirFile:
    """The contents of one .tir file, key = value per section plus the table sections."""

    path: str
    sections: dict[str, dict[str, float | str]] = field(default_factory=dict)
    tables: dict[str, TirTable] = field(default_factory=dict)
    # Line number of each key, per section, for error messages that point at the file.
    key_lines: dict[tuple[str, str], int] = field(default_factory=dict)

    # -- generic access -------------------------------------------------------------
    def has(self, section: str, key: str) -> bool:
        """True if ``[section] key`` is given (with a non-empty value)."""
        return key.upper() in self.sections.get(section.upper(), {})

    def value(self, section: str, key: str, default: float | str | None = None) -> float | str | None:
        """The raw value of ``[section] key``, or ``default`` if absent."""
        return self.sections.get(section.upper(), {}).get(key.upper(), default)

    def number(self, section: str, key: str, default: float | None = None) -> float | None:
        """``[section] key`` as a number; a quoted number (``'61'``) is accepted too."""
        raw = self.value(section, key)
        if raw is None:
            return default
        if isinstance(raw, float):
            return raw
        try:
            return _to_float(raw)
        except ValueError:
            line = self.key_lines.get((section.upper(), key.upper()))
            raise InputError(
                self.path,
                f"line {line}" if line else f"[{section.upper()}] {key.upper()}",
                f"{key.upper()}: expected a number, got '{raw}'",
            ) from None

    def text(self, section: str, key: str, default: str | None = None) -> str | None:
        """``[section] key`` as a string (numbers are returned as written by ``repr``)."""
        raw = self.value(section, key)
        if raw is None:
            return default
        return raw if isinstance(raw, str) else repr(raw)

    def coefficients(self) -> dict[str, float]:
        """Every numeric key of the model sections, merged into one name -> value map.

        Magic Formula coefficient names are unique across the model sections, so
        the merge is safe; ``[MDI_HEADER]`` and ``[UNITS]`` (names, not numbers)
        are left out. If a name appears in two model sections the first one wins.
        """
        merged: dict[str, float] = {}
        for name, keys in self.sections.items():
            if name in SECTIONS_NOT_COEFFICIENTS:
                continue
            for key, val in keys.items():
                if isinstance(val, float) and key not in merged:
                    merged[key] = val
        return merged

    # -- what the model needs first ---------------------------------------------------
    @property
    def fittyp(self) -> int:
        """The Magic Formula version number, ``[MODEL] FITTYP`` (6, 21, 61 or 62)."""
        value = self.number("MODEL", "FITTYP")
        if value is None:
            raise InputError(self.path, "[MODEL] FITTYP", "missing: the Magic Formula version (6, 21, 61 or 62)")
        if value != int(value) or int(value) not in MF_VERSIONS:
            raise InputError(
                self.path,
                self._where("MODEL", "FITTYP"),
                f"FITTYP: expected 6 or 21 (MF 5.2), 61 (MF 6.1) or 62 (MF 6.2), got {value:g}",
            )
        return int(value)

    @property
    def version(self) -> str:
        """The format version in words, e.g. ``"MF 6.1"``."""
        return MF_VERSIONS[self.fittyp]

    @property
    def is_mf52(self) -> bool:
        """True for an MF 5.2 / PAC2002 fit (FITTYP 6 or 21)."""
        return self.fittyp in (6, 21)

    @property
    def tyreside(self) -> str:
        """The side the file was fitted for, ``"left"`` or ``"right"`` (``"left"`` if absent).

        ``'SYMMETRIC'`` files are treated as left: mirroring a symmetric fit
        changes nothing.
        """
        side = (self.text("MODEL", "TYRESIDE") or "LEFT").strip().upper()
        if side in ("LEFT", "L", "SYMMETRIC", "SYMMETRICAL"):
            return "left"
        if side in ("RIGHT", "R"):
            return "right"
        raise InputError(
            self.path, self._where("MODEL", "TYRESIDE"), f"TYRESIDE: expected 'LEFT' or 'RIGHT', got '{side}'"
        )

    def check_si_units(self) -> None:
        """Raise :class:`InputError` unless ``[UNITS]`` is SI (or absent).

        The coefficients of a non-SI file would each need their own conversion;
        the simulator refuses them instead of guessing.
        """
        units = self.sections.get("UNITS", {})
        for key, allowed in _SI_UNITS.items():
            unit = units.get(key)
            if unit is None:
                continue
            name = str(unit).strip().lower()
            if name not in allowed:
                raise InputError(
                    self.path,
                    self._where("UNITS", key),
                    f"{key} = '{unit}': only SI units ({allowed[0]}) are supported; convert the file",
                )

    def _where(self, section: str, key: str) -> str:
        line = self.key_lines.get((section.upper(), key.upper()))
        return f"line {line}" if line else f"[{section.upper()}] {key.upper()}"


def _to_float(text: str) -> float:
    text = text.strip()
    if not _NUMBER_RE.match(text):
        raise ValueError(text)
    return float(text.replace("D", "E").replace("d", "e"))


def _strip_comment(text: str) -> tuple[str, bool]:
    """Cut a trailing ``$`` / ``!`` comment that is outside quotes.

    Returns the text before the comment and whether the quotes were balanced.
    """
    quote: str | None = None
    for i, ch in enumerate(text):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch in "$!":
            return text[:i], True
    return text, quote is None


def _parse_value(raw: str, source: str, lineno: int, key: str) -> float | str | None:
    raw = raw.strip()
    if raw == "":
        return None
    if raw[0] in "'\"":
        q = raw[0]
        end = raw.find(q, 1)
        if end < 0:
            raise InputError(source, f"line {lineno}", f"{key}: unterminated quoted string {raw}")
        if raw[end + 1 :].strip():
            raise InputError(source, f"line {lineno}", f"{key}: unexpected text after the quoted string: {raw}")
        return raw[1:end]
    try:
        return _to_float(raw)
    except ValueError:
        raise InputError(
            source, f"line {lineno}", f"{key}: expected a number or a quoted string, got '{raw}'"
        ) from None


def parse_tir(text: str, source: str = "<string>") -> TirFile:
    """Parse the text of a .tir file; ``source`` names it in error messages."""
    tir = TirFile(path=source)
    section: str | None = None
    table: TirTable | None = None
    for lineno, line in enumerate(text.splitlines(), start=1):
        stripped = line.strip().lstrip("\ufeff")
        if not stripped or stripped[0] in "$!":
            continue
        if stripped.startswith("["):
            match = _SECTION_RE.match(stripped.split("$")[0].strip())
            if not match:
                raise InputError(source, f"line {lineno}", f"malformed section header {stripped!r}, expected [NAME]")
            section = match.group(1).strip().upper().replace(" ", "_")
            if section in tir.sections or section in tir.tables:
                raise InputError(source, f"line {lineno}", f"section [{section}] appears twice")
            tir.sections[section] = {}
            table = None
            continue
        if section is None:
            raise InputError(source, f"line {lineno}", f"{stripped!r} before the first [SECTION]")
        body, balanced = _strip_comment(stripped)
        if not balanced:
            raise InputError(source, f"line {lineno}", f"unterminated quoted string in {stripped!r}")
        body = body.strip()
        if not body:
            continue
        if body.startswith("{"):
            # Header of a table section: {col col ...}.
            if not body.endswith("}"):
                raise InputError(
                    source, f"line {lineno}", f"malformed table header {body!r}, expected {{name name ...}}"
                )
            columns = body[1:-1].split()
            table = TirTable(name=section, columns=columns)
            tir.tables[section] = table
            continue
        if "=" in body:
            key, _, raw = body.partition("=")
            key = key.strip().upper()
            if not _KEY_RE.match(key):
                raise InputError(source, f"line {lineno}", f"malformed key {key!r} in {stripped!r}")
            value = _parse_value(raw, source, lineno, key)
            keys = tir.sections[section]
            if key in keys or (section, key) in tir.key_lines:
                first = tir.key_lines[(section, key)]
                raise InputError(source, f"line {lineno}", f"{key} given twice in [{section}] (first on line {first})")
            tir.key_lines[(section, key)] = lineno
            if value is not None:
                keys[key] = value
            continue
        # A row of a table section; anything else is malformed.
        parts = body.replace(",", " ").split()
        try:
            row = [_to_float(p) for p in parts]
        except ValueError:
            raise InputError(
                source, f"line {lineno}", f"expected KEY = value, [SECTION] or a comment, got {stripped!r}"
            ) from None
        if table is None:
            table = TirTable(name=section, columns=[f"c{i}" for i in range(len(row))])
            tir.tables[section] = table
        if table.rows and len(row) != len(table.rows[0]) or (table.columns and len(row) != len(table.columns)):
            raise InputError(
                source,
                f"line {lineno}",
                f"table [{section}] row has {len(row)} values, expected {len(table.columns) or len(table.rows[0])}",
            )
        table.rows.append(row)
    # Table sections are kept as tables only.
    for name in list(tir.tables):
        if not tir.sections.get(name):
            tir.sections.pop(name, None)
    return tir


def read_tir(path: str | Path) -> TirFile:
    """Read and parse a .tir file; raises :class:`InputError` if it cannot be read or is malformed."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise InputError(str(path), None, f"cannot read the file: {exc.strerror or exc}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")  # old files carry degree signs and the like in comments
    tir = parse_tir(text, str(path))
    tir.check_si_units()
    return tir
