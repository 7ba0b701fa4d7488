"""Wall time and real-time factor of each standard event on the built-in car.

    python benchmarks/run_all.py [--events acceleration skidpad ...] [--set KEY=VALUE ...]

Every registered event (fst_drake.events.registry) with a scenario file of its
name in scenarios/ is run unless --events names some.

Runs each scenario headless on one core (Drake's simulator is single-threaded)
and prints simulated time, wall time and the real-time factor (simulated
seconds per wall second). The settle that starts each dynamic event is done
once per process and not counted in the event's wall time.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

REPO = Path(__file__).resolve().parents[1]


def default_events() -> list[str]:
    """The registered events that have a scenario file of their name."""
    from fst_drake.events.registry import event_names

    return [n for n in event_names() if (REPO / "scenarios" / f"{n}.yaml").is_file()]


def main() -> int:
    from fst_drake.events.initial import settled_state
    from fst_drake.events.runner import simulate
    from fst_drake.events.scenario import load_scenario
    from fst_drake.vehicle.vehicle import load_vehicle

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--events", nargs="*", default=None)
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    args = ap.parse_args()
    vehicle = load_vehicle()
    print(f"{'event':<16} {'status':<10} {'sim [s]':>8} {'wall [s]':>9} {'RTF':>6}")
    for name in args.events or default_events():
        sc = load_scenario(REPO / "scenarios" / f"{name}.yaml", args.overrides)
        if name != "static":
            settled_state(vehicle, sc.compliant_links, sc.time_step, sc.road.friction_scale)
        t0 = time.perf_counter()
        run = simulate(sc, vehicle, collect=False)
        wall = time.perf_counter() - t0
        print(f"{name:<16} {run.status:<10} {run.end_time:8.2f} {run.wall_time:9.2f} "
              f"{run.end_time / run.wall_time:6.2f}   (with setup {wall:.1f} s)")
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
