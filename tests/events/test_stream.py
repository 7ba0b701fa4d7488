"""Channels streamed to the run folder in chunks (fst_drake.events.stream): the same numbers as a run
collected whole, and memory that does not grow with the simulated time."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

from fst_drake.events.scenario import load_scenario
from fst_drake.events.stream import CHANNELS_FILE, INDEX_FILE, STATES_FILE
from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle
from tests.conftest import SCENARIOS


def _autocross(duration: float):
    # The autocross streams (Event.streams); a short stretch of its standing start is a cheap run.
    return load_scenario(SCENARIOS / "autocross.yaml", [f"duration={duration}"]), load_vehicle(DEFAULT_VEHICLE_DIR)


@pytest.mark.slow
def test_streamed_channels_and_states_equal_the_whole_runs(tmp_path):
    from fst_drake.events.runner import simulate

    sc, car = _autocross(1.2)
    whole = simulate(sc, car)
    # Chunks of 0.3 s: three flushes in the run and the last one at the end, each carrying rows across.
    part = simulate(sc, car, stream_folder=tmp_path, stream_chunk_s=0.3)
    assert part.stream is not None and whole.stream is None
    assert list(part.channels) == list(whole.channels)
    for name, v in whole.channels.items():
        assert np.array_equal(v, part.channels[name], equal_nan=True), name
    assert np.array_equal(whole.sample_states(), part.sample_states())
    # What is on disk is what was loaded: one row a sample in the channel and the state files.
    n, ncol = len(whole.times), len(whole.channels)
    assert (tmp_path / INDEX_FILE).is_file()
    assert (tmp_path / CHANNELS_FILE).stat().st_size == 8 * n * ncol
    assert (tmp_path / STATES_FILE).stat().st_size == 8 * n * whole.full_states.shape[1]


def _peak(sc, car, folder, monkeypatch) -> tuple[int, int]:
    """The Python side's peak memory from the simulation loop's first step on (the car built and placed
    before it is the same for any length) to the channels collected, and the most rows the state log held."""
    from fst_drake.events import runner

    check = runner._check_sane
    started = []

    def check_and_reset(t, x, cd):
        if not started:
            started.append(True)
            tracemalloc.reset_peak()
        return check(t, x, cd)

    monkeypatch.setattr(runner, "_check_sane", check_and_reset)
    tracemalloc.start()
    try:
        run = runner.simulate(sc, car, stream_folder=folder, stream_chunk_s=0.1, collect=folder is None)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    logged = run.stream.max_logged if run.stream is not None else len(run.full_times)
    return peak, logged


@pytest.mark.slow
def test_memory_does_not_grow_with_the_simulated_time(tmp_path, monkeypatch):
    from fst_drake.events import lap

    warm, car = _autocross(0.2)
    short, _ = _autocross(0.3)
    long, _ = _autocross(0.9)
    # The lap plan and the steer table are made once a process: made here, outside the measurement.
    from fst_drake.events.registry import get_event

    lap.plans(short.settings, get_event("autocross").adjust_vehicle(short, car), short.road.friction_scale, True)
    lap.steer_of(car, short.road.friction_scale)
    _peak(warm, car, tmp_path / "warm", monkeypatch)  # first calls' one-time allocations (imports, caches)
    p_short, rows_short = _peak(short, car, tmp_path / "a", monkeypatch)
    p_long, rows_long = _peak(long, car, tmp_path / "b", monkeypatch)
    # The state logger never held more than a chunk (0.1 s at the 2 ms step, plus the loop's
    # 20 ms checks), whatever the run's length ...
    per_chunk = 0.1 / short.time_step
    assert rows_short <= per_chunk + 15 and rows_long <= per_chunk + 15
    # ... and the Python side's peak is the same for three times the simulated time.
    assert p_long < 1.3 * p_short, (p_short, p_long)
    # Collected whole, the log holds every step, and its channels three times as many samples.
    w_short, whole_short = _peak(short, car, None, monkeypatch)
    w_long, whole_long = _peak(long, car, None, monkeypatch)
    assert whole_long > 2.5 * whole_short
    assert w_long > 1.7 * w_short, (w_short, w_long)
