"""The path follower on the full car: a 30 m circle at a moderate, steady speed."""

from __future__ import annotations

import numpy as np
import pytest

from fst_drake.events.runner import simulate
from fst_drake.events.scenario import load_scenario
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import SCENARIOS


@pytest.mark.slow
def test_path_follower_holds_a_circle_within_centimetres():
    sc = load_scenario(
        SCENARIOS / "constant_radius.yaml",
        ["duration=14", "constant_radius.speed_start_mps=9", "constant_radius.speed_end_mps=9"],
    )
    run = simulate(sc, load_vehicle())
    assert run.status == "ok"
    ch = run.channels
    t = ch["time_s"]
    steady = t > 8.0
    # 9 m/s on 30 m: 0.28 g, well inside the tires' range.
    assert abs(np.mean(ch["speed_mps"][steady]) - 9.0) < 0.1
    # Distance of the CG from the circle's centre line (centre at (0, 30)).
    r = np.hypot(ch["x_m"][steady], ch["y_m"][steady] - 30.0)
    assert np.max(np.abs(r - 30.0)) < 0.05
    assert np.max(np.abs(ch["driver_cross_track_error_m"][steady])) < 0.05
