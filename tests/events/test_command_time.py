"""Where a run command's time goes: summary.json's split, the printed figures, the plot helper."""

from __future__ import annotations

import json
import os
from types import SimpleNamespace

import numpy as np
import pytest

from fst_drake.cli.main import main
from fst_drake.events.plot_worker import PlotWorker
from fst_drake.events.runner import TIME_SPLIT
from fst_drake.events.scenario import load_scenario
from fst_drake.plant.layout import CORNERS
from tests.conftest import SCENARIOS


def test_a_run_keeps_its_command_time_and_the_split(tmp_path, capsys):
    status = main(
        # A short stand-in for a run: the settle's tolerance loosened so 0.4 s counts as settled.
        [
            "run",
            str(SCENARIOS / "static.yaml"),
            "--out",
            str(tmp_path / "s"),
            "--quiet",
            "--set",
            "duration=0.4",
            "--set",
            "static.min_time=0.3",
            "--set",
            "static.settle_speed_tol=1000",
        ]
    )
    out = capsys.readouterr().out
    assert status == 0
    s = json.loads((tmp_path / "s" / "summary.json").read_text())
    split = s["time_split_s"]
    assert list(split) == list(TIME_SPLIT)
    assert all(v >= 0.0 for v in split.values())
    assert split["simulation"] == s["wall_time_s"] > 0.0
    assert split["settle"] == 0.0 and s["settle_source"] is None  # the static event is the settle
    # The parts are the whole: every step of the command is in one of them.
    assert sum(split.values()) <= s["command_time_s"] + 1e-6
    assert sum(split.values()) == pytest.approx(s["command_time_s"], rel=0.02, abs=0.05)
    assert f"whole command {s['command_time_s']:.1f} s, simulation {s['wall_time_s']:.1f} s" in out
    # The wait for the first simulated step is the start-up and the settle (the stream's files opened
    # between them: milliseconds), and part of the command.
    assert 0.0 < s["time_to_first_step_s"] < s["command_time_s"]
    assert s["time_to_first_step_s"] == pytest.approx(split["startup"] + split["settle"], abs=0.05)


def _channels(n: int = 200) -> dict[str, np.ndarray]:
    t = np.linspace(0.0, 2.0, n)
    ch = {
        "time_s": t,
        "speed_mps": 16.0 + 0 * t,
        "ax_mps2": 0 * t,
        "ay_mps2": 4.0 * (t > 1.0),
        "yaw_rate_radps": 0.3 * (t > 1.0),
        "steering_wheel_rad": 0.17 * (t > 1.0),
        "x_m": 16.0 * t,
        "y_m": 0 * t,
    }
    ch.update({f"{c}_Fz_N": 700.0 + 0 * t for c in CORNERS})
    return ch


def test_the_plot_helper_draws_the_events_plots(tmp_path):
    worker = PlotWorker.start()
    if worker is None:
        pytest.skip("no os.fork here: the plots are drawn in the command's process")
    run = SimpleNamespace(channels=_channels(), scenario=load_scenario(SCENARIOS / "step_steer.yaml"), vehicle=None)
    worker.submit("step_steer", run, tmp_path)
    worker.wait()
    assert worker.pid is None  # reaped
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["gg_diagram.png", "speed_acceleration.png", "tire_loads.png", "yaw_rate.png"]
    assert all((tmp_path / n).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for n in names)


def test_a_failure_in_the_plot_helper_is_the_commands(tmp_path):
    worker = PlotWorker.start()
    if worker is None:
        pytest.skip("no os.fork here")
    ch = _channels()
    del ch["yaw_rate_radps"]
    sc = load_scenario(SCENARIOS / "step_steer.yaml")
    worker.submit("step_steer", SimpleNamespace(channels=ch, scenario=sc, vehicle=None), tmp_path)
    with pytest.raises(RuntimeError, match="KeyError: 'yaw_rate_radps'"):
        worker.wait()
    # A helper that gets no job exits on its own.
    idle = PlotWorker.start()
    pid = idle.pid
    idle.cancel()
    with pytest.raises(ChildProcessError):
        os.waitpid(pid, os.WNOHANG)
