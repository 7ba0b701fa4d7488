"""The Dask task: run one sweep point in the worker process and return its row.

``run_point`` is a plain module-level function so Dask pickles it by reference:
any worker with fst-drake installed (a remote one too, given the same paths on a
shared file system) can run it. It is idempotent: a point whose run folder is
already whole is not run again (a worker can finish a point and die before its
result reaches the client; the scheduler then runs the task again).

Outcomes:

- the run ends (ok, off_track, diverged, ...): the row carries its status and results;
- bad input for this point (``InputError``: e.g. a varied value out of its
  physical range): a ``failed`` row with the one-line message;
- the settle before a dynamic event diverges (``SimulationDiverged`` out of
  the runner): a ``diverged`` row without a run folder (a restart runs it again);
- any other exception propagates, so Dask's ``retries`` try the point again and,
  if it keeps failing, the client records it as failed with the exception;
- the worker process dies: the scheduler runs the task again elsewhere
  (``distributed.scheduler.allowed-failures`` times), then the client records
  ``KilledWorker`` as the reason.

Test-only fault injection (never set in production): the environment variable
``FST_DRAKE_TEST_KILL_POINT`` makes the worker running one point die with
``os._exit(1)`` in the middle of that point's simulation, once its
``NAME.partial`` folder exists, as a crash would. ``=3`` or ``=p0003`` kills
the worker of point 3 once (a marker file ``points/p0003.test-killed`` records
the kill, so the rerun survives); ``=3:always`` kills it on every attempt.
"""

from __future__ import annotations

import os
import shutil
import socket
import threading
import time
from pathlib import Path
from typing import Any

# Event plots are drawn in the worker; workers have no display.
os.environ.setdefault("MPLBACKEND", "Agg")

from fst_drake.errors import InputError, SimulationDiverged  # noqa: E402
from fst_drake.events.run_folder import INTERRUPTED_SUFFIX, RunFolder  # noqa: E402
from fst_drake.sweep.rows import failed_row, read_finished_summary, row_from_summary  # noqa: E402

TEST_KILL_ENV = "FST_DRAKE_TEST_KILL_POINT"


def worker_name() -> str:
    """``host:pid`` of this process: which worker ran a point (a restarted worker has a new pid)."""
    return f"{socket.gethostname()}:{os.getpid()}"


def run_point(
    scenario: str, vehicle: str | None, folder: str, overrides: list[str], point: str, params: dict[str, float]
) -> dict[str, Any]:
    """Run one point into ``folder`` (its run folder) and return its ``sweep.csv`` row.

    ``overrides`` are the sweep's fixed ``--set`` items followed by this
    point's varied ones (later items win in ``apply_overrides``).
    """
    out = Path(folder)
    summary = read_finished_summary(out)
    if summary is not None:  # already run by an attempt whose result was lost
        return row_from_summary(point, params, summary, None, worker_name())
    for stale in (out, out.with_name(out.name + INTERRUPTED_SUFFIX)):
        if stale.exists():
            # Interrupted, or unreadable: the sweep owns points/, and the runner
            # never overwrites a folder, so clear it and run the point again.
            shutil.rmtree(stale)
    _test_kill_hook(point, out)

    from fst_drake.events.runner import run_scenario

    t0 = time.perf_counter()
    try:
        folder, _ = run_scenario(Path(scenario), Path(vehicle) if vehicle else None, out, overrides, progress=False)
    except InputError as exc:
        return failed_row(point, params, exc.line(), time.perf_counter() - t0, worker_name())
    except SimulationDiverged as exc:
        # The settle that starts a dynamic event diverged: a result of this
        # point's car (rerunning it gives the same), not a task to retry. The
        # runner got no further than an empty NAME.partial; remove it.
        shutil.rmtree(out.with_name(out.name + ".partial"), ignore_errors=True)
        return failed_row(
            point, params, f"before the event: {exc}", time.perf_counter() - t0, worker_name(), status="diverged"
        )
    wall = time.perf_counter() - t0
    try:
        summary = RunFolder(folder).summary
    except InputError as exc:  # the runner always writes it; say so if it did not
        return failed_row(point, params, f"the run folder cannot be read ({exc.line()})", wall, worker_name())
    # Any status, "interrupted" included (a signal reached the worker): the row
    # says so, and a restart runs that point again (rows.read_finished_summary).
    return row_from_summary(point, params, summary, wall, worker_name())


def probe(paths: list[str]) -> dict[str, Any]:
    """What a worker of an existing cluster sees: its fst-drake version and which of ``paths``
    (the scenario, the vehicle folder, the sweep's points folder) it cannot find."""
    import fst_drake

    return {
        "version": fst_drake.__version__,
        "missing": [p for p in paths if not Path(p).exists()],
        "worker": worker_name(),
    }


# ----------------------------------------------------------------------------
# Test-only: kill this worker process in the middle of one point.


def _test_kill_hook(point: str, out: Path) -> None:
    spec = os.environ.get(TEST_KILL_ENV, "").strip()
    if not spec:
        return
    target, _, mode = spec.partition(":")
    index = int(point.lstrip("p"))
    if target not in (point, str(index)) and not (target.isdigit() and int(target) == index):
        return
    marker = out.with_name(f"{point}.test-killed")
    if mode != "always":
        try:  # O_EXCL: exactly one attempt wins the right to die
            os.close(os.open(marker, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
        except FileExistsError:
            return
    partial = out.with_name(out.name + ".partial")

    def die_mid_run() -> None:
        # Wait until the runner has started writing this point (its .partial
        # folder exists), then die without any cleanup, as a segfault would.
        t_end = time.monotonic() + 120.0
        while not partial.exists() and time.monotonic() < t_end:
            time.sleep(0.005)
        time.sleep(0.05)
        os._exit(1)

    threading.Thread(target=die_mid_run, daemon=True, name="fst-drake-test-kill").start()
