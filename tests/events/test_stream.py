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
    # A short stretch of the autocross's standing start is a cheap run.
    return _event("autocross", duration)


def _event(event: str, duration: float, *overrides: str):
    sc = load_scenario(SCENARIOS / f"{event}.yaml", [f"duration={duration}", *overrides])
    return sc, load_vehicle(DEFAULT_VEHICLE_DIR)


def test_every_event_streams_but_those_that_say_why_not():
    # Streaming is the default (Event.streams): a run's memory is bounded whatever its length.
    # The ride's results need every plant step, and get it as a series of a number a step.
    from fst_drake.events.registry import event_names, get_event

    assert all(get_event(n).streams for n in event_names())
    car = load_vehicle(DEFAULT_VEHICLE_DIR)
    assert get_event("skidpad").full_rate_channels(None, car, None) is None
    assert callable(get_event("ride").full_rate_channels(None, car, None))


def test_the_yaw_unwrapped_in_pieces_is_np_unwrap_of_the_whole_bit_for_bit():
    from fst_drake.events.channels import YawUnwrap

    rng = np.random.default_rng(3)
    # 40 s of a car circling at ~1.6 rad/s at 200 Hz: hundreds of wraps, and steps that are not.
    yaw = np.cumsum(rng.normal(0.008, 0.02, 8000))
    yaw[4000] += 3.5  # a step of more than pi: corrected like any wrap
    raw = np.arctan2(np.sin(yaw), np.cos(yaw))
    whole = np.unwrap(raw)
    assert whole[-1] - whole[0] > 50.0  # it did wrap, many times
    for _ in range(3):
        cuts = np.sort(rng.choice(np.arange(1, len(raw)), 25, replace=False))
        u = YawUnwrap()
        pieces = np.concatenate([u(p) for p in np.split(raw, cuts)])
        assert np.array_equal(pieces, whole)
    assert np.array_equal(YawUnwrap()(raw), whole)


@pytest.mark.slow
@pytest.mark.parametrize("event, duration", [("autocross", 1.2), ("step_steer", 1.2), ("ride", 0.9), ("skidpad", 0.9)])
def test_streamed_channels_and_states_equal_the_whole_runs(tmp_path, event, duration):
    from fst_drake.events.runner import simulate

    sc, car = _event(event, duration)
    whole = simulate(sc, car)
    # Chunks of 0.3 s: flushes in the run and the last one at the end, each carrying rows across.
    part = simulate(sc, car, stream_folder=tmp_path, stream_chunk_s=0.3)
    assert part.stream is not None and whole.stream is None
    assert list(part.channels) == list(whole.channels)
    for name, v in whole.channels.items():
        assert np.array_equal(v, part.channels[name], equal_nan=True), name
    assert np.array_equal(whole.sample_states(), part.sample_states())
    # The event's per-step series (the ride's) is every plant step, streamed or not.
    assert list(part.full_rate) == list(whole.full_rate)
    for name, v in whole.full_rate.items():
        assert len(v) == len(whole.full_times) and np.array_equal(v, part.full_rate[name]), name
    if event == "ride":
        assert "sprung_vz_mps" in part.full_rate and len(part.full_rate["time_s"]) > 2 * len(part.times)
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


@pytest.mark.slow
def test_a_non_lap_events_loggers_hold_a_chunk_whatever_the_simulated_time(tmp_path):
    # The constant-radius test (not a lap event): the rows its state logger held at most, streamed,
    # for one and for three times the simulated time; collected whole, every step.
    from fst_drake.events.runner import simulate

    held = {}
    for d in (0.4, 1.2):
        sc, car = _event("constant_radius", d)
        run = simulate(sc, car, stream_folder=tmp_path / f"d{d}", stream_chunk_s=0.1, collect=False)
        held[d] = run.stream.max_logged
    per_chunk = 0.1 / sc.time_step
    assert max(held.values()) <= per_chunk + 15, held  # a chunk and the loop's 20 ms checks
    whole = simulate(sc, car, collect=True)
    assert len(whole.full_times) >= 1.2 / sc.time_step - 1
