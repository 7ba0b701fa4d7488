"""Cost of the lap-time simulator's stages on a 1 km lap: the racing line, the envelope, the QSS passes.

The lap is the shipped endurance loop driven twice round (878 m of centre line,
as one open line) and its single loop; each stage's wall time is printed, and
the QSS passes also as a ratio to the racing line's time measured in this run
(the ratio travels between machines, the seconds do not). One core, the
machine named by ``platform``.

Run: ``python benchmarks/bench_lapsim.py``.
"""

from __future__ import annotations

import platform
import time
from pathlib import Path

import numpy as np

from fst_drake.lapsim.envelope import lap_envelope
from fst_drake.lapsim.qss import solve
from fst_drake.tracks.racing_line import minimum_curvature
from fst_drake.tracks.readers import read_track
from fst_drake.tracks.track import Track
from fst_drake.vehicle.vehicle import DEFAULT_VEHICLE_DIR, load_vehicle

REPO = Path(__file__).resolve().parents[1]


def _best(f, n=3):
    out, best = None, float("inf")
    for _ in range(n):
        t0 = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t0)
    return out, best


def main() -> None:
    import pydrake.solvers  # noqa: F401 (import cost out of the timings)

    loop = read_track(REPO / "models" / "tracks" / "endurance.yaml")
    twice = Track(
        "endurance x2",
        np.vstack([loop.centre, loop.centre + 1e-9]),
        np.tile(loop.width_left, 2),
        np.tile(loop.width_right, 2),
        closed=False,
    )
    vehicle = load_vehicle(DEFAULT_VEHICLE_DIR)
    env, t_env = _best(lambda: lap_envelope(vehicle), 1)
    print(f"machine: {platform.machine()} {platform.processor() or ''} python {platform.python_version()}")
    print(f"envelope from the car: {t_env * 1e3:.0f} ms (once per car)")
    for name, tr, closed in (("loop", loop, True), ("1 km line", twice, False)):
        line, t_line = _best(lambda: minimum_curvature(tr, 1.0))
        prof, t_qss = _best(lambda: solve(line.s, line.curvature, env, closed, lap_length=line.length), 5)
        print(
            f"{name}: {line.length:.0f} m, racing line {t_line * 1e3:.0f} ms, QSS passes {t_qss * 1e3:.1f} ms "
            f"({t_qss / t_line:.3f} of the racing line), lap {prof.lap_time:.2f} s"
        )


if __name__ == "__main__":
    main()
