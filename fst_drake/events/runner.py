"""Run a scenario headless and write its run folder.

The runner asks the scenario's event (:mod:`fst_drake.events.base`, found by
:mod:`fst_drake.events.registry`) for everything event-specific: the car as the
event runs it, the driver, the initial state, the stop condition, the results
and the plots. It owns the simulation loop (one Drake ``Simulator``), the
checks for a car that has come apart, and the channels; the run folder itself
is :mod:`fst_drake.events.run_folder`'s. A run that diverges, goes off track
or is interrupted keeps what it computed up to there, with that status in
``summary.json``.
"""

from __future__ import annotations

import math
import shutil
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from pydrake.systems.analysis import Simulator

from fst_drake.assembly.car_diagram import CarDiagram, build_car_diagram
from fst_drake.errors import InputError, SimulationDiverged
from fst_drake.events import road_setup, run_folder
from fst_drake.events.channels import chassis_channels, chassis_rotation, link_channels, wheel_channels
from fst_drake.events.initial import take_settle_info
from fst_drake.events.registry import get_event
from fst_drake.events.scenario import Scenario, load_scenario, time_step_warnings
from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, Vehicle, load_vehicle

# How often the run loop looks at the car (progress, stop conditions, divergence).
CHECK_PERIOD_S = 0.02
# The parts of a command's time, in summary.json's time_split_s.
TIME_SPLIT = ("startup", "settle", "simulation", "channels_and_link_forces", "plots", "writing")


@dataclass
class RunData:
    """Everything a run produced, in memory."""

    scenario: Scenario
    vehicle: Vehicle
    cd: CarDiagram | None  # None for an event computed without the car (Event.multibody False)
    status: str = "ok"
    reason: str = ""
    end_time: float = 0.0
    wall_time: float = 0.0
    full_times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    full_states: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    channels: dict[str, np.ndarray] = field(default_factory=dict)
    results: dict[str, Any] = field(default_factory=dict)
    final_state: np.ndarray = field(default_factory=lambda: np.zeros(0))
    # Every plant step: the tire channels (with their names) and the rear wheel
    # torques (chassis-mounted motors only), for the load analysis.
    full_tire_rows: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    tire_channel_names: list[str] = field(default_factory=list)
    full_drive_torques: Any = None
    warnings: list[str] = field(default_factory=list)
    # Where the time went (s), filled by simulate() and run_scenario(): the keys of
    # summary.json's time_split_s (TIME_SPLIT), plus "setup" (simulate's part of the
    # start-up). ``settle``: where the settled start came from (events.initial.SettleInfo).
    timings: dict[str, float] = field(default_factory=dict)
    settle: Any = None
    command_time: float | None = None
    stream: Any = None  # the ChannelStream of a streamed run (fst_drake.events.stream)
    # s of wall time from simulate()'s call to the first simulated step: the diagram's build, the
    # settle (or its cache) and the initial state (benchmarks/run_all.py's "build + initialize").
    setup_time: float = 0.0
    # The perf_counter() reading at the first simulated step (summary.json's time_to_first_step_s).
    first_step_at: float | None = None
    # The event's per-step series (Event.full_rate_channels): time_s and its names, every plant step.
    full_rate: dict[str, np.ndarray] = field(default_factory=dict)

    def sample_states(self) -> np.ndarray:
        """The plant state at each sample instant (``times``), (n, nq + nv)."""
        if not len(self.full_states):
            return np.zeros((0, 0))
        if self.full_times is self.times:  # streamed: the states are the samples' already
            return self.full_states
        idx = np.clip(np.searchsorted(self.full_times, self.times - 1e-9), 0, len(self.full_times) - 1)
        return self.full_states[idx]


class _Progress:
    """A one-line progress bar on a terminal; silent otherwise."""

    def __init__(self, duration: float, enabled: bool):
        self.duration = duration
        self.enabled = enabled and sys.stderr.isatty()
        self.last = 0.0

    def update(self, t: float, speed: float) -> None:
        if not self.enabled or time.monotonic() - self.last < 0.2:
            return
        self.last = time.monotonic()
        frac = min(1.0, t / self.duration) if self.duration > 0 else 1.0
        bar = "#" * int(30 * frac)
        sys.stderr.write(f"\r[{bar:<30}] t = {t:6.2f} s  v = {speed * 3.6:6.1f} km/h")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")


def simulate(
    scenario: Scenario,
    vehicle: Vehicle,
    progress: bool = False,
    meshcat=None,
    extra: Callable | None = None,
    collect: bool = True,
    stream_folder: Path | None = None,
    stream_chunk_s: float | None = None,
) -> RunData:
    """Build the car for the scenario's event, simulate it, collect the channels.

    ``meshcat`` and ``extra`` (more systems for the diagram, e.g. the live
    viewer's overlays: ``extra(builder, car, spatial) -> [ChannelSource]``)
    come from the caller; ``collect=False`` skips building the channels.
    ``stream_folder``: for an event that ``streams`` (every event by default; not a run that keeps the
    full-rate loads), the channels are built in chunks of ``stream_chunk_s`` simulated seconds while
    the car runs and appended to files there (:mod:`fst_drake.events.stream`), so the loggers never
    hold more than a chunk; ``run.full_states`` then holds the states at the samples only, and
    ``run.stream`` the stream. Without it the loggers keep the whole run (what tests of every
    plant step need).
    """
    t_enter = time.perf_counter()
    ev = get_event(scenario.event)
    if not ev.multibody:
        return _compute(ev, scenario, vehicle, t_enter)
    vehicle = ev.adjust_vehicle(scenario, vehicle)
    sample_period = 1.0 / scenario.output.sample_rate_hz
    cd = build_car_diagram(
        vehicle,
        time_step=scenario.time_step,
        compliant=scenario.compliant_links,
        friction_scale=scenario.road.friction_scale,
        driver=lambda car: ev.make_driver(scenario, vehicle, car),
        sample_period=sample_period,
        meshcat=meshcat,
        extra=extra,
        full_rate_loads=scenario.output.full_rate_loads,
        road=road_setup.scenario_road(ev, scenario, vehicle),
    )  # issue 15: the road
    run = RunData(scenario=scenario, vehicle=vehicle, cd=cd, warnings=time_step_warnings(scenario))
    simulator = Simulator(cd.diagram)
    context = simulator.get_mutable_context()
    settle_failed = None
    take_settle_info()
    try:
        ev.initialize(scenario, cd, context)
    except SimulationDiverged as exc:
        settle_failed = exc
    run.settle = take_settle_info()
    simulator.Initialize()
    plant = cd.plant
    plant_ctx = plant.GetMyContextFromRoot(context)
    lay = cd.car.layout
    bar = _Progress(scenario.duration, progress)
    stop = ev.make_stop_condition(scenario, cd)
    streamer = None
    if stream_folder is not None and ev.streams and not scenario.output.full_rate_loads:
        from fst_drake.events.stream import CHUNK_S, ChannelStream

        streamer = ChannelStream(
            cd, stream_folder, stream_chunk_s or CHUNK_S, full_rate=ev.full_rate_channels(scenario, vehicle, lay)
        )
    run.stream = streamer
    wall0 = time.perf_counter()
    run.setup_time = wall0 - t_enter
    run.first_step_at = wall0
    cpu0 = time.process_time()
    t = 0.0
    try:
        if settle_failed is not None:
            raise settle_failed
        while t < scenario.duration - 1e-12:
            t_next = min(scenario.duration, t + CHECK_PERIOD_S)
            try:
                simulator.AdvanceTo(t_next)
            except RuntimeError as exc:  # SAP failing to converge, NaNs in a solver
                raise SimulationDiverged(t_next, f"the solver failed: {str(exc).splitlines()[0]}") from None
            t = context.get_time()
            x = plant.GetPositionsAndVelocities(plant_ctx)
            _check_sane(t, x, cd)
            bar.update(t, float(np.linalg.norm(x[lay.chassis_v[3:5]])))
            if streamer is not None:
                streamer.maybe_flush(context, t)
            if stop is not None:
                verdict = stop(t, x, context)
                if verdict:
                    status, reason = verdict if isinstance(verdict, tuple) else ("ok", str(verdict))
                    run.status, run.reason = status, reason
                    break
    except SimulationDiverged as exc:
        run.status, run.reason = "diverged", exc.reason if settle_failed is exc else str(exc)
    except KeyboardInterrupt:
        run.status, run.reason = "interrupted", f"stopped by the user at t = {t:.3f} s"
    finally:
        bar.close()
    run.wall_time = time.perf_counter() - wall0
    run.timings["simulation_cpu"] = time.process_time() - cpu0
    settle_s = run.settle.seconds if run.settle is not None else 0.0
    run.timings.update(setup=wall0 - t_enter - settle_s, settle=settle_s, simulation=run.wall_time)
    run.end_time = context.get_time()
    run.final_state = plant.GetPositionsAndVelocities(plant_ctx).copy()
    if streamer is not None:
        t_collect = time.perf_counter()
        streamer.flush(context, final=True)
        if collect:
            run.times, run.channels, run.full_states = streamer.load()
            run.full_times = run.times
            run.tire_channel_names = list(cd.tire_channel_names)
            run.full_rate = streamer.full_rate()
        run.timings["channels_and_link_forces"] = time.perf_counter() - t_collect
    elif collect:
        t_collect = time.perf_counter()
        _collect(run, context)
        run.timings["channels_and_link_forces"] = time.perf_counter() - t_collect
    return run


def _compute(ev, scenario: Scenario, vehicle: Vehicle, t_enter: float) -> RunData:
    """The run of an event computed without the multibody car (``Event.multibody`` False): its channels."""
    run = RunData(scenario=scenario, vehicle=vehicle, cd=None, warnings=[])
    t0 = time.perf_counter()
    c0 = time.process_time()
    run.setup_time, run.first_step_at = t0 - t_enter, t0
    run.channels = ev.compute(scenario, vehicle)
    run.times = np.asarray(run.channels["time_s"], float)
    run.end_time = float(run.times[-1]) if len(run.times) else 0.0
    run.wall_time = time.perf_counter() - t0
    run.timings.update(setup=run.setup_time, settle=0.0, simulation=run.wall_time)
    run.timings["simulation_cpu"] = time.process_time() - c0
    return run


def _check_sane(t: float, x: np.ndarray, cd: CarDiagram) -> None:
    lay = cd.car.layout
    if not np.all(np.isfinite(x)):
        raise SimulationDiverged(t, "the state is no longer finite")
    q = x[lay.chassis_q[:4]]
    # The chassis z axis in world: q -> R[2, 2] = 1 - 2 (qx^2 + qy^2).
    up = 1.0 - 2.0 * (q[1] ** 2 + q[2] ** 2) / float(np.dot(q, q))
    if up < math.cos(math.radians(60.0)):
        raise SimulationDiverged(t, "the car rolled over (chassis tilted more than 60 deg)")
    z = x[lay.chassis_q[6]]
    if z < -0.2 or z > 2.0:
        raise SimulationDiverged(t, f"the chassis left the ground plane band (z = {z:.2f} m)")
    # A corner blown apart: an upright far from where its links hold it.
    R = chassis_rotation(x, lay).matrix()
    p_C = x[lay.chassis_q[4:7]]
    for c, ci in cd.car.corners.items():
        i = lay.upright_q[c]
        expected = p_C + R @ ci.geometry.wheel_center
        if np.linalg.norm(x[i + 4 : i + 7] - expected) > 0.15:
            raise SimulationDiverged(t, f"the {c} corner came apart (upright 0.15 m from its place)")


def _collect(run: RunData, context) -> None:
    cd = run.cd
    log = cd.state_logger.FindLog(context)
    run.full_times = np.array(log.sample_times())
    run.full_states = np.array(log.data()).T
    channel_logs = [lg.FindLog(context) for lg in cd.channel_loggers]
    if channel_logs and channel_logs[0].num_samples() > 0:
        times = np.array(channel_logs[0].sample_times())
    else:
        times = run.full_times[:1]
    run.times = times
    run.tire_channel_names = list(cd.tire_channel_names)
    if cd.tire_logger is not None:
        run.full_tire_rows = np.array(cd.tire_logger.FindLog(context).data()).T
    if cd.drive_logger is not None:
        run.full_drive_torques = np.array(cd.drive_logger.FindLog(context).data()).T
    sources = [np.array(lg.data()).T for lg in channel_logs]
    run.channels = compute_channels(
        cd,
        times,
        run.full_times,
        run.full_states,
        sources,
        run.full_tire_rows if cd.tire_logger is not None else None,
        run.full_drive_torques,
    )
    per_step = get_event(run.scenario.event).full_rate_channels(run.scenario, run.vehicle, cd.car.layout)
    if per_step is not None and len(run.full_states):
        run.full_rate = {"time_s": run.full_times, **per_step(run.full_states)}


def compute_channels(
    cd: CarDiagram, times, full_times, full_states, sources, tire_rows, drive_torques, unwrap=None
) -> dict:
    """The channels at the sample instants ``times`` from the full-rate state (and tire and drive-torque
    rows, when logged) and the channel sources' logged rows (one array per source, a row per sample).
    Row by row: a sample's channels need only its own full-rate rows and their neighbours, so a run can
    be collected in pieces (:mod:`fst_drake.events.stream`) to the same numbers (``unwrap``: the yaw's
    unwrapping carried across the pieces, :class:`~fst_drake.events.channels.YawUnwrap`)."""
    n = len(times)
    idx = np.clip(np.searchsorted(full_times, times - 1e-9), 0, max(len(full_times) - 1, 0))
    states = full_states[idx] if len(full_states) else np.zeros((0, 0))
    ch: dict[str, np.ndarray] = {"time_s": times}
    if len(states):
        ch.update(chassis_channels(states, times, cd.car.layout, full_states, full_times, unwrap))
    for src, data in zip(cd.channel_sources, sources):
        data = data[:n]
        for j, name in enumerate(src.names):
            ch[name] = data[:, j] if len(data) else np.zeros(0)
    if len(states):
        ch.update(wheel_channels(cd.car, states))
        rows = (tire_rows, list(cd.tire_channel_names)) if tire_rows is not None else None
        ch.update(
            link_channels(
                cd.car,
                full_states,
                np.maximum(idx, 1),
                rows,
                drive_torques,
                road=cd.systems.get("road"),
            )
        )
    return ch


# ----------------------------------------------------------------------------
# A scenario file to a run folder.


def run_scenario(
    scenario_path: Path,
    vehicle_dir: Path | None = None,
    out: Path | None = None,
    overrides: list[str] | None = None,
    progress: bool = True,
    meshcat=None,
    extra: Callable | None = None,
    started_at: float | None = None,
    plot_helper: bool = False,
) -> tuple[Path, RunData]:
    """Load, simulate, and write the run folder. Returns (folder, run).

    ``started_at``: the ``time.perf_counter()`` at which the command started, for
    its time split (default: now). ``plot_helper``: draw the plots in a forked
    helper process (:mod:`fst_drake.events.plot_worker`; the command line's
    choice, not for a process with threads running, such as a live view's).
    """
    started_at = time.perf_counter() if started_at is None else started_at
    scenario_path = Path(scenario_path)
    if not scenario_path.is_file():
        raise InputError(scenario_path, None, "scenario file not found")
    overrides = list(overrides or [])
    scenario = load_scenario(scenario_path, overrides)
    vehicle = load_vehicle(vehicle_dir or DEFAULT_VEHICLE_DIR, [o for o in overrides if o.startswith("vehicle.")])
    out = Path(out) if out is not None else run_folder.default_folder(scenario_path)
    partial = run_folder.begin(out)
    worker = None
    if plot_helper and meshcat is None and scenario.output.plots:
        from fst_drake.events.plot_worker import PlotWorker

        worker = PlotWorker.start()  # imports matplotlib while the car is built and simulated
    try:
        return _simulate_and_write(
            scenario_path, scenario, vehicle, out, partial, overrides, progress, meshcat, extra, started_at, worker
        )
    except InputError:
        shutil.rmtree(partial, ignore_errors=True)  # refused before anything was simulated: leave nothing behind
        raise
    finally:
        if worker is not None and worker.pid is not None:
            worker.cancel()


def _simulate_and_write(
    scenario_path, scenario, vehicle, out, partial, overrides, progress, meshcat, extra, started_at, worker
) -> tuple[Path, RunData]:
    t_sim = time.perf_counter()
    run = simulate(scenario, vehicle, progress=progress, meshcat=meshcat, extra=extra, stream_folder=partial)
    run.timings["startup"] = t_sim - started_at + run.timings.pop("setup", 0.0)
    ev = get_event(scenario.event)
    t_results = time.perf_counter()
    try:
        run.results = ev.results(run)
    except Exception as exc:  # a result that cannot be computed from a cut-short run
        if run.status == "ok":
            raise
        run.results = {"error": f"results incomplete: {exc}"}
    t_plots = time.perf_counter()
    run.timings["channels_and_link_forces"] = run.timings.get("channels_and_link_forces", 0.0) + t_plots - t_results
    wait_plots = None
    # No figures when the scenario says so (output.plots), nor when the user asked to stop: no time for them.
    if run.status != "interrupted" and scenario.output.plots:
        plots = partial / "plots"
        plots.mkdir(exist_ok=True)
        if worker is not None:  # drawn while the rest is written; waited for before the summary
            worker.submit(scenario.event, run, plots)
            wait_plots = worker.wait
        else:
            ev.plots(run, plots)
    run.timings["plots"] = time.perf_counter() - t_plots
    t_write = time.perf_counter()
    if run.cd is not None:
        states, nq, nv = run.sample_states(), run.cd.car.layout.nq, run.cd.car.layout.nv
    else:  # no plant: a state of no numbers at each sample
        states, nq, nv = np.zeros((len(run.times), 0)), 0, 0
    run_folder.write_data(partial, run.scenario, run.vehicle, run.times, run.channels, states, nq, nv)
    if wait_plots is not None:
        t_wait = time.perf_counter()
        wait_plots()
        waited = time.perf_counter() - t_wait
        run.timings["plots"] += waited
        t_write += waited
    if run.stream is not None:
        run.stream.remove_files()  # timeseries.csv and states.npz hold it all now
    if run.cd is not None:
        road_setup.write_profile(partial, run)  # road_profile.csv for a non-flat road
    now = time.perf_counter()
    run.timings["writing"] = now - t_write
    run.command_time = now - started_at
    run_folder.write_summary(partial, _summary(run, scenario_path, overrides, started_at))
    return run_folder.finish(partial, out, run.status), run


def _summary(run: RunData, scenario_path: Path, overrides: list[str], started_at: float) -> dict[str, Any]:
    sc, v = run.scenario, run.vehicle
    return {
        "status": run.status,
        "reason": run.reason,
        "warnings": run.warnings,
        "event": sc.event,
        "vehicle": v.files.name,
        "results": run.results,
        "sim_time_s": run.end_time,
        "time_step_s": sc.time_step,
        "compliant_links": sc.compliant_links,
        "wall_time_s": run.wall_time,
        "real_time_factor": run.end_time / run.wall_time if run.wall_time > 0 else None,
        "command_time_s": run.command_time,
        "time_split_s": {k: run.timings.get(k, 0.0) for k in TIME_SPLIT},
        # The wait from the command's start to the first simulated step (imports, build, settle, start).
        "time_to_first_step_s": run.first_step_at - started_at if run.first_step_at is not None else None,
        # CPU seconds of the command's own process (the plot helper runs beside it), and of
        # the simulation: on a shared machine these are the figures the load does not inflate.
        "command_cpu_s": time.process_time(),
        "simulation_cpu_s": run.timings.get("simulation_cpu"),
        "settle_source": run.settle.source if run.settle is not None else None,
        "overrides": overrides,
        "versions": run_folder.package_versions(),
        "input_hashes_sha256": run_folder.input_hashes(scenario_path, v),
    }
