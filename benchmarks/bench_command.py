"""The whole ``fst-drake run`` command against its simulation, for every event, and where the rest goes.

    python benchmarks/bench_command.py [--events static step_steer ...] [--repo DIR] [--cold]

Runs each event's scenario as the user does (a fresh ``python -m fst_drake.cli.main run``
process, ``--quiet``), with a scratch settle cache: by default the event's settled car is
put in it first (timed on its own: what the first run after a change of car or code pays
once), so each event sees the cache as a user's second run does; ``--cold`` empties it
before every event. ``--repo`` runs another checkout (e.g. a baseline of the same machine, same hour).

Prints, per event: the simulation's wall time (``wall_time_s``), the whole command (timed
from outside, and as the run measured it), their ratio, the issue-18 target
(1.3 x simulation + 2 s), the command process's CPU time over the simulation's (``cpu c/s``:
on a shared machine the figure the load does not inflate; the plot helper's CPU is on the
other core), and the split of the rest as ratios to the simulation. The machine's load
average is printed before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
EVENTS = ["static", "acceleration", "braking", "skidpad", "constant_radius", "step_steer"]
PARTS = ["startup", "settle", "channels_and_link_forces", "plots", "writing"]


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return (
        f"{platform.node()}: {cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}, "
        f"Python {platform.python_version()}"
    )


def load() -> str:
    try:
        return "load average {:.2f} {:.2f} {:.2f}".format(*os.getloadavg())
    except OSError:
        return "load average unknown"


def _cpu_children() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _run(cmd: list[str], env: dict, cwd: Path) -> tuple[float, float, subprocess.CompletedProcess]:
    cpu0, t0 = _cpu_children(), time.perf_counter()
    res = subprocess.run(cmd, env=env, cwd=cwd, capture_output=True, text=True, check=False)
    return time.perf_counter() - t0, _cpu_children() - cpu0, res


def settle(repo: Path, env: dict, event: str, overrides: list[str]) -> float:
    """Put the event's settled car in the cache, as its run starts it (the event's own
    vehicle adjustments, time step, links, friction); the wall time of that (a process of its own)."""
    code = (
        "import sys; from fst_drake.events.initial import settled_state; "
        "from fst_drake.events.runner import event_module; from fst_drake.events.scenario import load_scenario; "
        "from fst_drake.vehicle.vehicle import load_vehicle; "
        "sc = load_scenario(sys.argv[1], sys.argv[2:]); "
        "v = load_vehicle(None, [o for o in sys.argv[2:] if o.startswith('vehicle.')]); ev = event_module(sc.event); "
        "v = ev.adjust_vehicle(sc, v) if hasattr(ev, 'adjust_vehicle') else v; "
        "settled_state(v, sc.compliant_links, sc.time_step, sc.road.friction_scale)"
    )
    wall, _, res = _run([sys.executable, "-c", code, str(repo / "scenarios" / f"{event}.yaml"), *overrides], env, repo)
    if res.returncode:
        raise SystemExit(res.stderr)
    return wall


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--events", nargs="*", default=EVENTS)
    ap.add_argument("--repo", type=Path, default=REPO, help="checkout to run (default: this one)")
    ap.add_argument("--cold", action="store_true", help="an empty settle cache for every event")
    ap.add_argument(
        "--cache",
        type=Path,
        default=None,
        help="settle cache folder to use and keep (default: a scratch one, removed at the end)",
    )
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    args = ap.parse_args()
    repo = args.repo.resolve()
    scratch = Path(tempfile.mkdtemp(prefix="fst-drake-bench-"))
    cache = args.cache.resolve() if args.cache is not None else scratch / "cache"
    env = {**os.environ, "PYTHONPATH": str(repo), "FST_DRAKE_CACHE_DIR": str(cache), "OMP_NUM_THREADS": "1"}
    print(machine())
    print(f"checkout {repo}; {load()}")
    head = (
        f"{'event':<16} {'sim [s]':>8} {'command [s]':>12} {'cmd/sim':>8} {'target [s]':>11} {'cpu c/s':>8}  "
        + "  ".join(f"{p[:8]:>8}" for p in PARTS)
        + "   (parts: ratio to the simulation)"
    )
    print(head)
    rows = []
    for ev in args.events:
        if args.cold:
            subprocess.run(["rm", "-rf", str(cache)], check=True)
        elif ev != "static":
            print(f"  ({ev}: its settled car put in the cache first, {settle(repo, env, ev, args.overrides):.1f} s)")
        out = scratch / ev
        cmd = [
            sys.executable,
            "-m",
            "fst_drake.cli.main",
            "run",
            str(repo / "scenarios" / f"{ev}.yaml"),
            "--quiet",
            "--out",
            str(out),
        ] + [a for o in args.overrides for a in ("--set", o)]
        wall, cpu, res = _run(cmd, env, repo)
        if not (out / "summary.json").is_file():
            print(f"{ev:<16} failed: {res.stderr.strip().splitlines()[-1] if res.stderr.strip() else res.returncode}")
            continue
        s = json.loads((out / "summary.json").read_text())
        sim = s["wall_time_s"]
        split = s.get("time_split_s", {})
        target = 1.3 * sim + 2.0
        parts = "  ".join(f"{split[p] / sim:8.3f}" if p in split else f"{'-':>8}" for p in PARTS)
        # CPU: the command's own process against the simulation's (what the load does not inflate).
        cpu_ratio = s["command_cpu_s"] / s["simulation_cpu_s"] if s.get("simulation_cpu_s") else float("nan")
        print(
            f"{ev:<16} {sim:8.2f} {wall:12.2f} {wall / sim:8.2f} {target:11.2f} {cpu_ratio:8.2f}  {parts}"
            f"   {'meets' if wall <= target else 'MISSES'} the target"
            + (f"; the run's own clock {s['command_time_s']:.2f} s" if "command_time_s" in s else "")
            + (
                f"; CPU: command {s['command_cpu_s']:.2f} s, simulation {s['simulation_cpu_s']:.2f} s, all "
                f"processes {cpu:.2f} s"
                if s.get("simulation_cpu_s")
                else f"; CPU, all processes {cpu:.2f} s"
            )
        )
        sys.stdout.flush()
        rows.append((ev, sim, wall))
    print(load())
    subprocess.run(["rm", "-rf", str(scratch)], check=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
