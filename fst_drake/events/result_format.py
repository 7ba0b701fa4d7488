"""Event results as an engineer reads them: a few significant digits, words for none and booleans.

Used wherever results are printed (``fst-drake run``, ``fst-drake compare``);
the files (``summary.json``, CSV tables) keep full precision.
"""

from __future__ import annotations

import math
from typing import Any


def format_value(value: Any) -> str:
    """One result value as text: 4 significant digits (whole numbers from 1000 up), ``none`` for a
    missing one, ``yes``/``no`` for a flag, a small mapping as ``key value, ...``."""
    if value is None:
        return "none"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            return str(value)
        if value == 0.0:
            return "0"
        if abs(value) >= 1000.0:
            return f"{value:.0f}"
        return f"{value:.4g}"
    if isinstance(value, dict):
        return ", ".join(f"{k} {format_value(v)}" for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(format_value(v) for v in value) + "]"
    return str(value)


def result_lines(results: dict, indent: str = "  ", max_items: int = 8) -> list[str]:
    """``key: value`` lines of the results; lists and mappings longer than ``max_items`` are left to
    ``summary.json``."""
    out = []
    for k, v in results.items():
        if isinstance(v, (list, tuple, dict)) and len(v) > max_items:
            continue
        if isinstance(v, dict) and any(isinstance(x, (dict, list)) for x in v.values()):
            continue
        if isinstance(v, (list, tuple)) and any(isinstance(x, (dict, list, tuple)) for x in v):
            continue
        out.append(f"{indent}{k}: {format_value(v)}")
    return out
