"""Each standard event's speed as a ratio to the bare plant, measured in the same run.

    python benchmarks/run_all.py [--events acceleration skidpad ...] [--set KEY=VALUE ...]
                                 [--bare-duration 5]

For every time step the events use, the bare plant (``benchmarks/bare_plant.py``:
the same plant from the project's builder, every Python force system replaced by
constant inputs in C++) is run first, in this process, and again after each event (the ratio uses both); then each event runs
headless on one core and the table gives, per event: the real-time factor
(simulated seconds per wall second) and its ratio to the bare plant's, the same
on this process's CPU time (the robust figure on a machine shared with other
work: time spent waiting for a core is not counted), the CPU cost of one step
split into the plant (the bare plant's step), each Python system
(timed around its callbacks during the run, ``benchmarks/system_timing.py``),
the state logger (the bare plant with and without it) and the rest (Drake's
event dispatch, the C++ channel loggers, the run loop's checks), and the peak
resident memory of the event (Linux: VmHWM, reset before each event).

The settle that starts each dynamic event is done once per process, before the
event's timing; the start-up times (imports, settle, build and initialization)
are printed separately. Absolute speeds on a shared 2-core machine vary with its
load (the load average is printed); the ratios are what to compare.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path

T_START = time.perf_counter()
# One thread per process, before numpy or Drake are imported.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "DRAKE_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
# Long events run shortened unless --set says otherwise: a 22 km endurance is hours.
SHORTENED = {"endurance": ["endurance.laps=1"]}


def default_events() -> list[str]:
    """Every registered multibody event (fst_drake.events.registry) with a scenario file of its name (not
    the QSS lap, which simulates no car: benchmarks/bench_lapsim.py and bench_sweep.py --lapsim time it)."""
    from fst_drake.events.registry import event_names, get_event

    return [n for n in event_names() if (REPO / "scenarios" / f"{n}.yaml").is_file() and get_event(n).multibody]


def machine() -> str:
    """Platform, CPU model and core count (the figures are only comparable on one machine)."""
    cpu = platform.processor() or "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (
        f"{platform.system()} {platform.release()} {platform.machine()}, {cpu}, {os.cpu_count()} cores, "
        f"Python {platform.python_version()}"
    )


def reset_peak_memory() -> bool:
    """Reset the process's peak resident set (Linux >= 4.0); False where that is not possible."""
    try:
        Path("/proc/self/clear_refs").write_text("5")
        return True
    except OSError:
        return False


def peak_memory_mb() -> float:
    """Peak resident memory of this process since the last reset, MB."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def mean_bare(a, b):
    """One BareResult of two runs of the same bare plant: their times and steps added."""
    from dataclasses import replace

    return replace(
        a,
        sim_time=a.sim_time + b.sim_time,
        wall_time=a.wall_time + b.wall_time,
        cpu_time=a.cpu_time + b.cpu_time,
        steps=a.steps + b.steps,
    )


def main() -> int:
    import pydrake.all  # noqa: F401  every binding loaded before LeafSystem is patched (pybind refuses later)
    import system_timing

    system_timing.instrument()  # before any system is built
    from bare_plant import run_bare
    from pydrake.systems.analysis import Simulator

    import fst_drake.events.runner as runner_module
    from fst_drake.events.initial import settled_state
    from fst_drake.events.runner import simulate
    from fst_drake.events.scenario import load_scenario
    from fst_drake.vehicle.vehicle import load_vehicle

    class TimedSimulator(Simulator):
        """The runner's simulator, counting the CPU time of its steps (nothing else changes)."""

        cpu = 0.0

        def AdvanceTo(self, t):
            c0 = time.process_time()
            try:
                return super().AdvanceTo(t)
            finally:
                TimedSimulator.cpu += time.process_time() - c0

    runner_module.Simulator = TimedSimulator
    t_imports = time.perf_counter() - T_START
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--events", nargs="*", default=None, help="default: every registered event")
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    ap.add_argument("--bare-duration", type=float, default=5.0, help="simulated seconds of each bare-plant run")
    args = ap.parse_args()
    print(f"machine: {machine()}")
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    vehicle = load_vehicle()
    names = args.events or default_events()
    scenarios = {
        name: load_scenario(REPO / "scenarios" / f"{name}.yaml", SHORTENED.get(name, []) + args.overrides)
        for name in names
    }

    bare: dict[tuple, tuple] = {}
    settle_s: dict[tuple, float] = {}
    for sc in scenarios.values():
        key = (sc.time_step, sc.compliant_links)
        if key in bare:
            continue
        t0 = time.perf_counter()
        settled_state(vehicle, sc.compliant_links, sc.time_step, sc.road.friction_scale)
        settle_s[key] = time.perf_counter() - t0
        plain = run_bare(vehicle, sc.time_step, args.bare_duration, compliant=sc.compliant_links)
        logged = run_bare(vehicle, sc.time_step, args.bare_duration, compliant=sc.compliant_links, log_state=True)
        bare[key] = (plain, logged)
        print(
            f"bare plant, dt {sc.time_step * 1e3:g} ms, {'compliant' if sc.compliant_links else 'rigid'} links: "
            f"RTF {plain.rtf:.2f} wall, {plain.cpu_rtf:.2f} CPU ({plain.step_cost_s * 1e3:.3f} ms CPU/step); "
            f"with the state logged every step {logged.cpu_rtf:.2f} CPU"
        )

    rows = []
    for name, sc in scenarios.items():
        key = (sc.time_step, sc.compliant_links)
        settled_state(vehicle, sc.compliant_links, sc.time_step, sc.road.friction_scale)
        reset_peak_memory()
        system_timing.reset()
        TimedSimulator.cpu = 0.0
        t0 = time.perf_counter()
        run = simulate(sc, vehicle, collect=True)
        total = time.perf_counter() - t0
        mem = peak_memory_mb()
        # The bare plant again right after the event, and the mean of the two: the machine's
        # load (another process on the core, its caches) moves both, and less so their ratio
        # when they are measured back to back.
        before, logged = bare[key]
        after = run_bare(vehicle, sc.time_step, args.bare_duration, compliant=sc.compliant_links)
        plain = mean_bare(before, after)
        print(
            f"bare plant around {name}: {before.step_cost_s * 1e3:.3f} ms CPU/step before, "
            f"{after.step_cost_s * 1e3:.3f} after"
        )
        steps = max(1, int(round(run.end_time / sc.time_step)))
        cpu = TimedSimulator.cpu
        per_step = cpu / steps
        costs = {"plant": plain.step_cost_s}
        for sys_name, t in system_timing.totals().items():
            costs[sys_name] = t / steps
        costs["state logger"] = max(0.0, logged.step_cost_s - plain.step_cost_s)
        costs["rest"] = per_step - sum(costs.values())
        rtf = run.end_time / run.wall_time
        cpu_rtf = run.end_time / cpu
        rows.append(
            (
                name,
                run,
                rtf,
                rtf / plain.rtf,
                cpu_rtf,
                cpu_rtf / plain.cpu_rtf,
                per_step,
                costs,
                mem,
                run.setup_time,
            )
        )
        print(
            f"\n{name}: {run.status}, {run.end_time:.2f} s simulated in {run.wall_time:.2f} s ({cpu:.2f} s CPU): "
            f"RTF {rtf:.2f} wall = {rtf / plain.rtf:.2f} of the bare plant, {cpu_rtf:.2f} CPU = "
            f"{cpu_rtf / plain.cpu_rtf:.2f} of the bare plant; peak memory {mem:.0f} MB; "
            f"build + initialize {run.setup_time:.2f} s, "
            f"collect {total - run.wall_time - run.setup_time:.1f} s"
        )
        print(
            f"  CPU per step {per_step * 1e3:.3f} ms: "
            + ", ".join(f"{k} {v * 1e3:.3f}" for k, v in costs.items() if abs(v) >= 5e-6)
        )
        sys.stdout.flush()

    print(
        f"\n{'event':<16} {'status':<9} {'sim [s]':>8} {'wall [s]':>9} {'RTF':>6} {'/ bare':>7} "
        f"{'CPU RTF':>8} {'/ bare':>7} {'ms/step':>8} {'plant':>6} {'python':>7} {'peak MB':>8}"
    )
    for name, run, rtf, ratio, cpu_rtf, cpu_ratio, per_step, costs, mem, _ in rows:
        py = sum(v for k, v in costs.items() if k not in ("plant", "state logger", "rest"))
        print(
            f"{name:<16} {run.status:<9} {run.end_time:8.2f} {run.wall_time:9.2f} {rtf:6.2f} {ratio:7.2f} "
            f"{cpu_rtf:8.2f} {cpu_ratio:7.2f} {per_step * 1e3:8.3f} {costs['plant'] * 1e3:6.3f} {py * 1e3:7.3f} "
            f"{mem:8.0f}"
        )
    print("(ms/step, plant, python: CPU milliseconds per plant step)")
    print(
        f"\nstart-up: imports {t_imports:.1f} s; settle (once per time step) "
        + ", ".join(f"{k[0] * 1e3:g} ms {v:.1f} s" for k, v in settle_s.items())
        + "; build + initialize (to the first step; the settle's build before it loaded the compiled kernels "
        "and the imports) per event: " + ", ".join(f"{r[0]} {r[9]:.2f} s" for r in rows)
    )
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
