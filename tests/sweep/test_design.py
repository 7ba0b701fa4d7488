"""Sweep definitions and designs: --vary parsing, the grid, the Latin hypercube."""

from __future__ import annotations

import numpy as np
import pytest

from fst_drake.errors import InputError
from fst_drake.sweep.design import grid, latin_hypercube, point_name, point_overrides, sampled
from fst_drake.sweep.spec import SweepDefinition, VarySpec, parse_vary
from tests.conftest import SCENARIOS


def _strata(values: np.ndarray, lo: float, hi: float, n: int) -> list[int]:
    return sorted(int(s) for s in np.floor((values - lo) / (hi - lo) * n))


@pytest.mark.parametrize("n, d, seed", [(1, 1, 0), (7, 3, 1), (50, 2, 42)])
def test_latin_hypercube_has_one_sample_per_stratum_in_every_dimension(n, d, seed):
    u = latin_hypercube(n, d, seed)
    assert u.shape == (n, d)
    assert np.all((u >= 0) & (u < 1))
    for j in range(d):
        assert _strata(u[:, j], 0.0, 1.0, n) == list(range(n))


def test_sampled_points_cover_each_range_one_per_stratum_also_for_a_descending_range():
    specs = [VarySpec("road.friction_scale", 0.6, 1.0), VarySpec("vehicle.brakes.balance_front", 0.7, 0.5)]
    pts = sampled(specs, 10, seed=3)
    assert len(pts) == 10
    for s in specs:
        x = np.array([p[s.key] for p in pts])
        assert _strata(x, s.start, s.stop, 10) == list(range(10))
    assert sampled(specs, 10, seed=3) == pts  # seeded: the same points every time
    assert sampled(specs, 10, seed=4) != pts


def test_grid_is_full_factorial_last_key_fastest_with_clean_values():
    pts = grid([VarySpec("a", 0.5, 0.7, 3), VarySpec("b", 200.0, 400.0, 2)])
    assert [(p["a"], p["b"]) for p in pts] == [(0.5, 200), (0.5, 400), (0.6, 200), (0.6, 400), (0.7, 200), (0.7, 400)]
    # 0.6 from linspace is 0.6000000000000001; the run and the table get 0.6.
    assert point_overrides(pts[2]) == ["a=0.6", "b=200"]


def test_point_names_sort_in_run_order():
    assert point_name(7, 12) == "p0007"
    assert point_name(7, 123456) == "p000007"


@pytest.mark.parametrize(
    "item, sampled_, message",
    [
        ("road.friction_scale", False, "expected KEY=START:STOP:N"),
        ("road.friction_scale=0.6:1.0", False, "expected KEY=START:STOP:N"),
        ("road.friction_scale=0.6:1.0:1", False, "N >= 2"),
        ("road.friction_scale=0.6:1.0:two", False, "whole number"),
        ("road.friction_scale=wet:1.0:3", False, "expected numbers"),
        ("road.friction_scale=1.0:1.0:3", False, "differ"),
        ("road.friction_scale=0.6:1.0:3", True, "the sample count is --sample"),
    ],
)
def test_bad_vary_specs_are_one_line_input_errors(item, sampled_, message):
    with pytest.raises(InputError, match=message) as exc:
        parse_vary(item, sampled=sampled_)
    assert "\n" not in exc.value.line()


def test_definitions_differ_by_what_decides_the_points():
    a = SweepDefinition.build(
        SCENARIOS / "static.yaml", None, ["road.friction_scale=0.6:1.0:3"], None, 0, ["duration=0.3"]
    )
    b = SweepDefinition.build(
        SCENARIOS / "static.yaml", None, ["road.friction_scale=0.6:1.0:4"], None, 0, ["duration=0.3"]
    )
    assert a.differences(SweepDefinition.from_json(a.to_json())) == []
    assert any("--vary" in d for d in a.differences(b))
    with pytest.raises(InputError, match="also varied"):
        SweepDefinition.build(SCENARIOS / "static.yaml", None, ["duration=1:2:2"], None, 0, ["duration=0.3"])
    with pytest.raises(InputError, match="varied twice"):
        SweepDefinition.build(SCENARIOS / "static.yaml", None, ["duration=1:2:2", "duration=1:3:2"], None, 0, [])
