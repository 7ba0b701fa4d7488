"""One point's row of ``sweep.csv``: who ran it, how it ended, its parameters and results.

The same function builds a row in the worker (from the run it just wrote) and
in the client (from a finished run folder whose row was lost when a sweep was
stopped), so the two always agree.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from fst_drake.errors import InputError
from fst_drake.events.run_folder import RunFolder

# Leading columns of every row, in this order; the varied parameters follow,
# then the flattened event results.
BASE_COLUMNS = ["point", "status", "reason", "wall_time_s", "sim_time_s", "worker"]

# A run folder's status (fst_drake.events.runner: ok, off_track, diverged, ...)
# is a result of the sweep, except "interrupted": that run was cut short by
# Ctrl-C, not by the car, so the point is run again. "failed" is the sweep's
# own status for a point that produced no run folder.
INTERRUPTED = "interrupted"
FAILED = "failed"


def flatten(results: Any, prefix: str = "") -> dict[str, Any]:
    """Nested result mappings as ``a.b.c`` columns; scalars only.

    Lists (e.g. the skid pad's line-crossing times) are left out: they are not
    one number per point, and they stay in each run's ``summary.json``.
    """
    out: dict[str, Any] = {}
    if isinstance(results, dict):
        for k, v in results.items():
            out.update(flatten(v, f"{prefix}{k}."))
        return out
    if isinstance(results, (list, tuple)):
        return out
    if isinstance(results, float) and not math.isfinite(results):
        results = None
    out[prefix[:-1]] = results
    return out


def result_columns(results: dict[str, Any], reserved: set[str]) -> dict[str, Any]:
    """Flattened results, with any name that clashes with a base or parameter column prefixed."""
    flat = flatten(results)
    return {(f"results.{k}" if k in reserved else k): v for k, v in flat.items()}


def row_from_summary(
    point: str, params: dict[str, float], summary: dict[str, Any], wall_time_s: float | None, worker: str
) -> dict[str, Any]:
    """A row from a run folder's ``summary.json``.

    ``wall_time_s`` is the point's whole time in its worker (load, build,
    simulate, write); when the row is rebuilt from a folder it is not known and
    the run's own simulation wall time from the summary stands in for it.
    """
    row: dict[str, Any] = {
        "point": point,
        "status": summary.get("status", ""),
        "reason": summary.get("reason", ""),
        "wall_time_s": wall_time_s if wall_time_s is not None else summary.get("wall_time_s"),
        "sim_time_s": summary.get("sim_time_s"),
        "worker": worker,
    }
    row.update(params)
    row.update(result_columns(summary.get("results") or {}, set(BASE_COLUMNS) | set(params)))
    return row


def failed_row(
    point: str,
    params: dict[str, float],
    reason: str,
    wall_time_s: float | None = None,
    worker: str = "",
    status: str = FAILED,
) -> dict[str, Any]:
    """A row for a point that produced no run folder: bad input for this point, a crash, a dead
    worker (``failed``), or a car that diverged before its event began (``diverged``)."""
    row: dict[str, Any] = {
        "point": point,
        "status": status,
        "reason": one_line(reason),
        "wall_time_s": wall_time_s,
        "sim_time_s": None,
        "worker": worker,
    }
    row.update(params)
    return row


def one_line(text: str) -> str:
    """The first line of a message (a CSV cell that stays one line)."""
    lines = str(text).strip().splitlines()
    return lines[0] if lines else ""


def read_finished_summary(folder: Path) -> dict[str, Any] | None:
    """The ``summary.json`` of a whole, finished run folder, or None.

    A folder counts as finished when the run-folder reader takes it (it exists
    under its final name, in this format) and its run was not interrupted (an
    interrupted run is cut short by Ctrl-C, not by the car, so it is run again).
    """
    try:
        run = RunFolder(folder)
    except InputError:
        return None
    if not run.status or run.status == INTERRUPTED:
        return None
    return run.summary
