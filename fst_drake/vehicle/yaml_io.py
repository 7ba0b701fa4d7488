"""Load a YAML file into a typed dataclass, with one-line errors that name the key.

Drake's ``pydrake.common.yaml.yaml_load_typed`` does the loading (it rejects
unknown keys and wrong types); before it runs, :func:`load_typed` walks the
parsed YAML against the dataclass schema so that any problem is reported as
``file: dotted.key: expected ..., got ...`` (Drake's own messages do not name
nested keys). Field metadata adds physical checks:

- ``length``: a list must have exactly this many numbers;
- ``unit``: the unit named in messages;
- ``positive`` / ``nonnegative``: the number (or every number) must be > 0 / >= 0;
- ``what``: how the value is described in messages, e.g. ``[x, y, z]``.

Use :func:`point`, :func:`positive` and friends to declare fields.

YAML is parsed with ``yaml.safe_load``: no tag can construct Python objects.
"""

from __future__ import annotations

import dataclasses as dc
import math
import re
import types
import typing
from pathlib import Path
from typing import Any, TypeVar

import yaml

from fst_drake.errors import InputError

T = TypeVar("T")


# ----------------------------------------------------------------------------
# Field declarations with physical metadata.


def point(unit: str = "metres", doc: str = "") -> Any:
    """A required [x, y, z] in vehicle coordinates."""
    return dc.field(
        default_factory=lambda: [0.0, 0.0, 0.0], metadata={"length": 3, "unit": unit, "what": "[x, y, z]", "doc": doc}
    )


def vector(n: int, unit: str, what: str, doc: str = "") -> Any:
    return dc.field(default_factory=lambda: [0.0] * n, metadata={"length": n, "unit": unit, "what": what, "doc": doc})


def positive(default: float = 1.0, unit: str = "", doc: str = "", optional: bool = False) -> Any:
    """A number > 0; ``optional`` lets the file leave it out (the default stands)."""
    return dc.field(default=default, metadata={"positive": True, "unit": unit, "doc": doc, "optional": optional})


def nonnegative(default: float = 0.0, unit: str = "", doc: str = "", optional: bool = False) -> Any:
    return dc.field(default=default, metadata={"nonnegative": True, "unit": unit, "doc": doc, "optional": optional})


def number(default: float = 0.0, unit: str = "", doc: str = "", optional: bool = False) -> Any:
    return dc.field(default=default, metadata={"unit": unit, "doc": doc, "optional": optional})


def table(unit: str, doc: str = "", positive_x: bool = False) -> Any:
    """A list of [x, y] pairs (a piecewise-linear curve)."""
    return dc.field(
        default_factory=list, metadata={"pairs": True, "unit": unit, "doc": doc, "what": "a list of [x, y] pairs"}
    )


# ----------------------------------------------------------------------------
# Schema walk.


def _describe(value: Any) -> str:
    if isinstance(value, bool):
        return f"{value!r} (a boolean)"
    if isinstance(value, (int, float)):
        return f"{value!r}"
    if isinstance(value, str):
        return f"the text {value!r}"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    if isinstance(value, dict):
        return "a mapping"
    if value is None:
        return "nothing"
    return type(value).__name__


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


class _Walker:
    def __init__(self, file: str):
        self.file = file

    def fail(self, key: str, message: str) -> None:
        raise InputError(self.file, key or None, message)

    def check(self, tp: Any, value: Any, key: str, meta: dict) -> None:
        unit = meta.get("unit", "")
        unit_txt = f" in {unit}" if unit else ""
        origin = typing.get_origin(tp)
        args = typing.get_args(tp)

        if origin is typing.Union or origin is types.UnionType:  # Optional[X]
            if value is None and type(None) in args:
                return
            inner = [a for a in args if a is not type(None)]
            self.check(inner[0], value, key, meta)
            return
        if dc.is_dataclass(tp):
            if not isinstance(value, dict):
                self.fail(key, f"expected a mapping of {tp.__name__} fields, got {_describe(value)}")
            self.walk(tp, value, key)
            return
        if tp is float:
            if not _is_number(value):
                self.fail(key, f"expected a number{unit_txt}, got {_describe(value)}")
            self.check_number(float(value), key, meta)
            return
        if tp is int:
            if not (isinstance(value, int) and not isinstance(value, bool)):
                self.fail(key, f"expected a whole number, got {_describe(value)}")
            self.check_number(float(value), key, meta)
            return
        if tp is bool:
            if not isinstance(value, bool):
                self.fail(key, f"expected true or false, got {_describe(value)}")
            return
        if tp is str:
            if not isinstance(value, str):
                self.fail(key, f"expected a text value, got {_describe(value)}")
            return
        if origin is list:
            (item_tp,) = args
            what = meta.get("what")
            if not isinstance(value, list):
                expected = what or "a list"
                self.fail(key, f"expected {expected}{unit_txt}, got {_describe(value)}")
            n = meta.get("length")
            if n is not None and len(value) != n:
                noun = "number" if len(value) == 1 else "numbers"
                self.fail(key, f"expected {what or f'{n} numbers'}{unit_txt}, got {len(value)} {noun}")
            if meta.get("pairs"):
                for i, pair in enumerate(value):
                    if not isinstance(pair, list) or len(pair) != 2 or not all(_is_number(p) for p in pair):
                        self.fail(f"{key}[{i}]", f"expected [x, y] ({unit}), got {_describe(pair)}")
                    if not all(math.isfinite(p) for p in pair):
                        self.fail(f"{key}[{i}]", "expected finite numbers")
                xs = [p[0] for p in value]
                if any(b <= a for a, b in zip(xs, xs[1:])):
                    self.fail(key, "expected x values in increasing order")
                return
            item_meta = {k: v for k, v in meta.items() if k in ("unit", "positive", "nonnegative")}
            for i, item in enumerate(value):
                self.check(item_tp, item, f"{key}[{i}]", item_meta)
            return
        if origin is dict:
            k_tp, v_tp = args
            if not isinstance(value, dict):
                self.fail(key, f"expected a mapping, got {_describe(value)}")
            for k, v in value.items():
                if not isinstance(k, str):
                    self.fail(key, f"expected text keys, got {_describe(k)}")
                self.check(v_tp, v, f"{key}.{k}" if key else k, meta)
            return
        raise TypeError(f"schema type {tp!r} at {key} is not supported")  # programming error

    def check_number(self, x: float, key: str, meta: dict) -> None:
        unit = meta.get("unit", "")
        unit_txt = f" {unit}" if unit else ""
        if not math.isfinite(x) and not (meta.get("allow_inf") and x == math.inf):
            self.fail(key, f"expected a finite number, got {x!r}")
        if meta.get("positive") and not x > 0:
            self.fail(key, f"expected a positive number{(' in' + unit_txt) if unit else ''}, got {x!r}")
        if meta.get("nonnegative") and x < 0:
            self.fail(key, f"expected zero or more{(' in' + unit_txt) if unit else ''}, got {x!r}")

    def walk(self, cls: type, data: dict, prefix: str) -> None:
        hints = typing.get_type_hints(cls)
        fields = {f.name: f for f in dc.fields(cls)}
        for k in data:
            if k not in fields:
                key = f"{prefix}.{k}" if prefix else str(k)
                known = ", ".join(fields)
                self.fail(key, f"unknown key (expected one of: {known})")
        for name, f in fields.items():
            key = f"{prefix}.{name}" if prefix else name
            if name not in data:
                if not f.metadata.get("optional"):
                    self.fail(key, "missing key")
                continue
            self.check(hints[name], data[name], key, dict(f.metadata))


class _SafeLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """PyYAML's safe loader (libyaml's parser when PyYAML has it: several times
    faster at start-up), reading ``5.0e7`` and ``1e5`` as numbers (YAML 1.2)
    rather than as text, as engineers write them."""


_FLOAT_12 = re.compile(r"""^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?(?:[eE][-+]?[0-9]+)$""")
_SafeLoader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12, list("-+0123456789"))


def parse_yaml(text: str) -> Any:
    """Parse YAML text safely (no tag can construct Python objects)."""
    return yaml.load(text, Loader=_SafeLoader)


def read_yaml(path: Path) -> Any:
    """Parse a YAML file safely; a syntax error becomes an InputError."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(path, None, "file not found") from None
    except OSError as exc:
        raise InputError(path, None, f"cannot be read ({exc.strerror})") from None
    try:
        return parse_yaml(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else None
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise InputError(path, where, f"not valid YAML ({problem})") from None


def load_typed(path: Path, cls: type[T], data: Any = None, display: str | None = None) -> T:
    """Load ``path`` (or already-parsed ``data``) into dataclass ``cls``.

    Every field must be present in the file unless its metadata says
    ``optional``; ``display`` is the file name used in messages.
    """
    from pydrake.common.yaml import yaml_load_typed

    path = Path(path)
    file = display or str(path)
    if data is None:
        data = read_yaml(path)
    if not isinstance(data, dict):
        raise InputError(file, None, f"expected a mapping of {cls.__name__} fields, got {_describe(data)}")
    _Walker(file).walk(cls, data, "")
    # Drake's loader is the one that builds the object. Optional fields left
    # out of the file keep their defaults.
    return yaml_load_typed(schema=cls, data=yaml.safe_dump(data), allow_schema_with_no_yaml=True)


def optional(default: Any = None, **meta: Any) -> Any:
    """A field that may be left out of the file."""
    if callable(default) and not isinstance(default, (int, float, str, bool)):
        return dc.field(default_factory=default, metadata={"optional": True, **meta})
    return dc.field(default=default, metadata={"optional": True, **meta})


# ----------------------------------------------------------------------------
# --set KEY=VALUE overrides.

_INDEX = re.compile(r"^(.*)\[(\d+)\]$")


def _coerce(text: str) -> Any:
    """A --set value as YAML reads it (numbers, booleans, lists); text otherwise."""
    try:
        return parse_yaml(text)
    except yaml.YAMLError:
        return text


def _key_parts(key: str) -> list:
    """``a.b[2].c`` or ``a.b.2.c`` -> ["a", "b", 2, "c"]."""
    parts: list = []
    for p in key.split("."):
        m = _INDEX.match(p)
        if m:
            parts += [m.group(1), int(m.group(2))]
        elif p.isdigit():
            parts.append(int(p))
        else:
            parts.append(p)
    return parts


def apply_overrides(data: Any, overrides: list, file: str) -> Any:
    """Apply ``KEY=VALUE`` overrides (dotted keys, list items by index) to parsed YAML."""
    import copy

    data = copy.deepcopy(data)
    for item in overrides or []:
        if "=" not in item:
            raise InputError("--set", item, "expected KEY=VALUE")
        key, value = item.split("=", 1)
        parts = _key_parts(key.strip())
        node = data
        for i, p in enumerate(parts[:-1]):
            nxt = parts[i + 1]
            if isinstance(p, int):
                if not isinstance(node, list) or p >= len(node):
                    raise InputError("--set", key, f"has no item {p} in {file}")
                node = node[p]
                continue
            if not isinstance(node, dict):
                raise InputError("--set", key, f"{p} is not a mapping in {file}")
            if p not in node:
                node[p] = [] if isinstance(nxt, int) else {}
            node = node[p]
        last = parts[-1]
        if isinstance(last, int):
            if not isinstance(node, list) or last >= len(node):
                raise InputError("--set", key, f"has no item {last} in {file}")
            node[last] = _coerce(value)
        elif isinstance(node, dict):
            node[last] = _coerce(value)
        else:
            raise InputError("--set", key, f"does not name a key in {file}")
    return data
