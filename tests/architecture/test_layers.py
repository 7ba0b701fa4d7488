"""The package's layers only look down: no module imports from a higher floor.

Floors (docs/architecture.md): the vehicle description, then the plant and the
force systems, then the diagram assembly, then the events and their runner,
then the analyses (loads, K&C, sweeps) and the viewer, then the command line.
Analyses are side by side: none imports another. Every ``import`` statement is
read from the source (also those inside functions), so a lazy import that
reaches up fails as well.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "fst_drake"

# Top-level modules and sub-packages of fst_drake, by floor.
FLOORS: dict[str, int] = {
    "__init__": 0,
    "errors": 0,
    "constants": 0,
    "output": 0,
    "vehicle": 0,
    "structures": 0,
    "tracks": 0,
    "plant": 1,
    "tires": 1,
    "forces": 1,
    "driver": 1,
    "mechanics": 1,
    "lapsim": 1,
    "assembly": 2,
    "events": 3,
    "loads": 4,
    "kc": 4,
    "sweep": 4,
    "viewer": 4,
    "rigs": 4,
    "cli": 5,
}
SIDE_BY_SIDE = 4  # the analyses' floor: its packages do not import each other


def _part(module: str) -> str:
    """The floor-bearing part of a dotted ``fst_drake.x.y`` name."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def _imports(path: Path, source: str | None = None) -> list[tuple[int, str]]:
    """(line, dotted module) of every fst_drake import in ``path`` (or in ``source``, as if at ``path``)."""
    tree = ast.parse(path.read_text() if source is None else source, filename=str(path))
    here = list(path.relative_to(PACKAGE.parent).parts[:-1])  # the module's package
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names if a.name.startswith("fst_drake")]
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: resolve against this module's package
                base = here[: len(here) - node.level + 1]
                name = ".".join(base + ([node.module] if node.module else []))
            else:
                name = node.module or ""
            if name.startswith("fst_drake"):
                if name == "fst_drake":  # from fst_drake import x: x is the part
                    out += [(node.lineno, f"fst_drake.{a.name}") for a in node.names]
                else:
                    out.append((node.lineno, name))
    return out


def _modules() -> list[Path]:
    return sorted(p for p in PACKAGE.rglob("*.py") if "__pycache__" not in p.parts)


def test_every_part_of_the_package_has_a_floor():
    parts = {p.stem if p.parent == PACKAGE else p.relative_to(PACKAGE).parts[0] for p in _modules()}
    missing = sorted(parts - set(FLOORS))
    assert not missing, f"give these a floor in FLOORS (and docs/architecture.md): {missing}"


@pytest.mark.parametrize("path", _modules(), ids=lambda p: str(p.relative_to(PACKAGE.parent)))
def test_imports_only_look_down(path):
    rel = path.relative_to(PACKAGE)
    me = rel.stem if len(rel.parts) == 1 else rel.parts[0]
    floor = FLOORS[me]
    bad = []
    for line, name in _imports(path):
        other = _part(name)
        if other not in FLOORS:
            continue  # a name inside fst_drake/__init__ (e.g. __version__)
        if FLOORS[other] > floor:
            bad.append(f"line {line}: {name} (floor {FLOORS[other]}) from floor {floor}")
        elif FLOORS[other] == floor == SIDE_BY_SIDE and other != me:
            bad.append(f"line {line}: {name}: analyses do not import each other")
    assert not bad, f"{rel} imports upward: " + "; ".join(bad)


def test_the_walker_sees_upward_imports():
    """The check itself can fail: lazy, relative and from-package imports are all found."""
    src = (
        "def f():\n    from fst_drake.cli.main import main\n    return main\n"
        "from ..loads import envelopes\nfrom fst_drake import viewer\n"
    )
    found = [n for _, n in _imports(PACKAGE / "plant" / "probe.py", src)]
    assert sorted(found) == ["fst_drake.cli.main", "fst_drake.loads", "fst_drake.viewer"]
    assert all(FLOORS[_part(n)] > FLOORS["plant"] for n in found)
