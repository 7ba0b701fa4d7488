"""The compiled tires' generated module kept on disk (fst_drake.tires.compiled._cached_module_source): the
module of the formula partially evaluated for a tire file is generated once, then read back."""

from __future__ import annotations

import copy

import pytest

pytest.importorskip("numba")

from fst_drake.tires import compiled  # noqa: E402
from fst_drake.tires.magic_formula import TireModel  # noqa: E402
from fst_drake.vehicle.vehicle import load_vehicle  # noqa: E402


def test_the_generated_module_is_read_back_from_the_cache_and_follows_the_coefficients(tmp_path, monkeypatch):
    monkeypatch.setenv("FST_DRAKE_NUMBA_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(compiled, "_SOURCES", {})
    c = TireModel(load_vehicle().tire_path("front")).c
    made = compiled._module_source(c)
    assert made is not None
    assert compiled._cached_module_source(c) == made
    assert len(list(tmp_path.glob("source_*.py"))) == 1
    # Another process (a fresh memo) reads it from disk: nothing is generated.
    monkeypatch.setattr(compiled, "_SOURCES", {})

    def no_generating(_):
        raise AssertionError("generated again")

    monkeypatch.setattr(compiled, "_module_source", no_generating)
    assert compiled._cached_module_source(c) == made
    # Other coefficients are another module, generated (not the cached one).
    monkeypatch.undo()
    monkeypatch.setenv("FST_DRAKE_NUMBA_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(compiled, "_SOURCES", {})
    other = copy.copy(c)
    other.PDY1 = c.PDY1 * 1.1
    src = compiled._cached_module_source(other)
    assert src == compiled._module_source(other) != made
    assert len(list(tmp_path.glob("source_*.py"))) == 2
