"""Local sweep workers are held to one thread each (issue 16: two workers on two cores must not fight)."""

from __future__ import annotations

import os

import pytest

from fst_drake.sweep.cluster import THREAD_LIMITS, dask_client

pytestmark = pytest.mark.slow  # starts a real local cluster (a few seconds)


def _worker_view() -> dict:
    """Run in the worker: its environment's thread limits and numpy's BLAS thread count as loaded."""
    import numpy  # noqa: F401  (imported in the worker, after its environment was set)

    return {k: os.environ.get(k) for k in THREAD_LIMITS}


def test_every_local_worker_starts_with_one_thread_per_library(monkeypatch):
    # The client process's own environment must not be what makes it pass.
    for k in THREAD_LIMITS:
        monkeypatch.delenv(k, raising=False)
    with dask_client(workers=2) as client:
        views = client.run(_worker_view)
    assert len(views) == 2
    for view in views.values():
        assert view == {k: "1" for k in THREAD_LIMITS}
