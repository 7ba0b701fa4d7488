"""A Dask client: a local cluster on this machine, or an existing cluster by its scheduler address.

The local cluster is one single-threaded worker *process* per core: Drake's
simulator is single-threaded and holds the GIL for long stretches, so
processes, not threads, are what run points side by side. Everything it opens
listens on 127.0.0.1 only; the scheduler's HTTP endpoint (and the dashboard,
when asked for and bokeh is installed) takes a free port on 127.0.0.1 rather
than all interfaces' 8787.

Threads: each worker is one process on one core, so every library that would
start a thread pool of its own (OpenMP, OpenBLAS, MKL, Drake's parallel
algorithms, numba) is held to one thread in the workers, set in their
environment before they import anything (``THREAD_LIMITS``); two workers on two
cores then do not fight over them.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Iterator
from contextlib import contextmanager

from fst_drake.errors import InputError

LOCALHOST = "127.0.0.1"
# How long to wait for an existing cluster to have a worker before giving up.
WORKER_WAIT_S = 60.0
# Set in each local worker's environment before it starts (Dask's nanny sets the
# first three by default too; the rest it does not know about).
THREAD_LIMITS = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "DRAKE_NUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
}


def default_workers() -> int:
    """One worker per core this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return max(1, os.cpu_count() or 1)


@contextmanager
def dask_client(
    workers: int | None = None, scheduler: str | None = None, dashboard: bool = False, log=None
) -> Iterator[distributed.Client]:  # noqa: F821
    """A connected ``distributed.Client``; the local cluster is shut down on exit.

    ``scheduler``: address of a running scheduler (``tcp://host:8786``); its
    workers must have fst-drake installed and see the sweep folder at the
    same path. Otherwise a ``LocalCluster`` of ``workers`` processes.
    """
    from distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise InputError("--scheduler", scheduler, f"cannot connect ({exc})") from None
        with client:
            if not client.scheduler_info().get("workers"):
                if log:
                    log(f"waiting up to {WORKER_WAIT_S:.0f} s for a worker to join {scheduler}")
                try:
                    client.wait_for_workers(1, timeout=WORKER_WAIT_S)
                except TimeoutError:
                    raise InputError(
                        "--scheduler", scheduler, f"has no workers (none joined in {WORKER_WAIT_S:.0f} s)"
                    ) from None
            yield client
        return

    n = workers if workers is not None else default_workers()
    if n < 1:
        raise InputError("--workers", str(n), "expected at least one worker")
    http = f"{LOCALHOST}:0"
    cluster = LocalCluster(
        n_workers=n,
        threads_per_worker=1,
        processes=True,
        host=LOCALHOST,
        # The dashboard proper needs bokeh (not a dependency); without it this
        # still pins the scheduler's HTTP routes to localhost on a free port.
        dashboard_address=http if dashboard else None,
        scheduler_kwargs={"dashboard_address": http},
        worker_dashboard_address=None,
        # Worker restarts after a crash are expected in a sweep; the table
        # records what happened to each point, so keep the log quiet.
        silence_logs=logging.ERROR,
        env=dict(THREAD_LIMITS),  # the nanny's environment for the worker process it spawns
    )
    with cluster, Client(cluster) as client:
        if dashboard and log:
            try:
                import bokeh  # noqa: F401  (the dashboard's pages are drawn by bokeh)

                log(f"dashboard: {client.dashboard_link}")
            except ImportError:
                log("dashboard: not available (it needs the bokeh package, not installed)")
        yield client
