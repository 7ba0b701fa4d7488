"""``run_sweep``: run a design study on Dask, resumable, with every point accounted for.

The order of work:

1. check the definition against the folder (a different sweep is refused) and
   load the scenario and vehicle with a few of the points' overrides, so a
   misspelt key is one line before any cluster starts;
2. find the points already done: a whole run folder (no ``.partial``) whose
   run was not interrupted; its row is kept from ``sweep.csv`` or rebuilt from
   its ``summary.json``. Everything else is to do;
3. submit one task per point (``worker.run_point``) and write each row to
   ``sweep.csv`` the moment its point ends; a task that errs or whose worker
   died beyond the scheduler's allowed failures becomes a ``failed`` row with
   the reason, never a missing one;
4. draw the plots from the whole table.
"""

from __future__ import annotations

import uuid
from collections.abc import Callable
from contextlib import nullcontext
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fst_drake.sweep import design
from fst_drake.sweep.cluster import dask_client, default_workers
from fst_drake.sweep.folder import SweepFolder
from fst_drake.sweep.progress import SweepProgress
from fst_drake.sweep.rows import FAILED, INTERRUPTED, failed_row, one_line, read_finished_summary, row_from_summary
from fst_drake.sweep.spec import SweepDefinition
from fst_drake.sweep.table import SweepTable
from fst_drake.sweep.worker import probe, run_point

# Extra attempts for a point whose task raised (not for a dead worker: the
# scheduler reruns those itself, distributed.scheduler.allowed-failures times).
DEFAULT_RETRIES = 2


@dataclass
class SweepOutcome:
    """What a sweep did: the counts a caller reports and the files it wrote."""

    folder: Path
    total: int
    skipped: int  # already done before this start
    ran: int  # finished in this start
    statuses: dict[str, int] = field(default_factory=dict)
    failed: list[tuple[str, str]] = field(default_factory=list)  # (point, reason)
    plots: list[Path] = field(default_factory=list)


def validate(definition: SweepDefinition, points: list[dict[str, Any]]) -> None:
    """Load the scenario and vehicle with the first point's overrides and with every
    key at its start and at its stop: unknown keys, wrong types and out-of-range
    ends fail here as one InputError line. (Only a few loads: each costs ~0.1 s.)"""
    from fst_drake.events.scenario import load_scenario
    from fst_drake.vehicle.vehicle import load_vehicle

    cases = [points[0]["params"]] if points else []
    cases.append({s.key: s.start for s in definition.vary})
    cases.append({s.key: s.stop for s in definition.vary})
    seen = set()
    for params in cases:
        items = definition.overrides + design.point_overrides(params)
        if tuple(items) in seen:
            continue
        seen.add(tuple(items))
        load_scenario(Path(definition.scenario), items)
        load_vehicle(Path(definition.vehicle), [o for o in items if o.startswith("vehicle.")])


def describe_failure(fut) -> str:
    """Why a task ended without a row: the exception, or the future's state."""
    if fut.status == "error":
        exc = fut.exception()
        name = type(exc).__name__
        if name == "KilledWorker":  # Dask's message is a paragraph; the facts fit in a cell
            tries = getattr(exc, "allowed_failures", None)
            last = getattr(getattr(exc, "last_worker", None), "address", None)
            return (
                "the worker process died running this point"
                + (f", on all {tries + 1} attempts" if tries is not None else "")
                + (f" (last on {last})" if last else "")
            )
        return f"{name}: {one_line(exc)}"
    return f"the task was {fut.status} (the scheduler lost it or was restarted)"


def run_sweep(
    definition: SweepDefinition,
    out: Path,
    workers: int | None = None,
    scheduler: str | None = None,
    client=None,
    retries: int = DEFAULT_RETRIES,
    plots: bool = True,
    progress: bool = True,
    dashboard: bool = False,
    log: Callable[[str], None] | None = None,
) -> SweepOutcome:
    """Run (or continue) the sweep into ``out``; see the module docstring.

    ``client``: an existing ``distributed.Client`` to use (tests, notebooks);
    otherwise one is made from ``scheduler`` or a local cluster of ``workers``.
    """
    log = log or (lambda msg: None)
    folder = SweepFolder(out)
    fresh = design.points(definition)
    stored = folder.stored_points(definition)
    validate(definition, stored or [{"params": p} for p in fresh])
    with folder.locked():
        stored = folder.stored_points(definition)  # again, now that the folder is ours
        points = stored if stored is not None else folder.create(definition, fresh)
        table = SweepTable(folder.csv_path, definition.keys)
        todo = _collect_done(folder, table, points)
        table.write()
        skipped = len(points) - len(todo)
        if skipped:
            log(f"{skipped} of {len(points)} points already done in {folder.root}; running the other {len(todo)}")
        if todo:
            _run_points(
                definition,
                folder,
                table,
                todo,
                len(points),
                workers,
                scheduler,
                client,
                retries,
                progress,
                dashboard,
                log,
            )
        rows = [table.rows[p["point"]] for p in points if p["point"] in table.rows]
        outcome = SweepOutcome(folder=folder.root, total=len(points), skipped=skipped, ran=len(todo))
        for r in rows:
            outcome.statuses[r["status"]] = outcome.statuses.get(r["status"], 0) + 1
            if r["status"] in (FAILED, INTERRUPTED):
                outcome.failed.append((r["point"], str(r.get("reason", ""))))
        if plots:
            outcome.plots = _plots(rows, definition, folder)
        return outcome


def _collect_done(folder: SweepFolder, table: SweepTable, points: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Fill ``table`` with the rows of points already done; return the points to run.

    A to-do point keeps its old row only if that row records a failed or
    interrupted attempt (it stays on record until the new attempt replaces
    it); a row whose run folder has gone (deleted to run the point again) is
    dropped.
    """
    old = table.read()
    todo = []
    for p in points:
        name = p["point"]
        summary = read_finished_summary(folder.point_dir(name))
        row = old.get(name)
        if summary is not None:
            if row is None or row.get("status") != summary.get("status"):
                row = row_from_summary(name, p["params"], summary, None, "")
            table.rows[name] = row
        else:
            todo.append(p)
            if row is not None and row.get("status") in (FAILED, INTERRUPTED):
                table.rows[name] = row
    return todo


def _run_points(
    definition: SweepDefinition,
    folder: SweepFolder,
    table: SweepTable,
    todo: list[dict[str, Any]],
    total: int,
    workers: int | None,
    scheduler: str | None,
    client,
    retries: int,
    progress: bool,
    dashboard: bool,
    log: Callable[[str], None],
) -> None:
    from distributed import as_completed

    if client is None and scheduler is None and workers is None:
        workers = min(default_workers(), len(todo))  # no idle processes for a short resume
    ctx = nullcontext(client) if client is not None else dask_client(workers, scheduler, dashboard, log)
    bar = None
    with ctx as c:
        if scheduler is not None:
            _check_workers(c, definition, folder)
        tag = uuid.uuid4().hex[:8]  # keys unique on a scheduler shared with other sweeps
        futures = {}
        try:
            for p in todo:
                name = p["point"]
                args = (
                    definition.scenario,
                    definition.vehicle,
                    str(folder.point_dir(name)),
                    definition.overrides + design.point_overrides(p["params"]),
                    name,
                    p["params"],
                )
                fut = c.submit(run_point, *args, key=f"fst-sweep-{tag}-{name}", retries=retries, pure=False)
                futures[fut] = p
            # Every point not to do is done (it has a finished run folder); an old
            # failed row of a to-do point counts as remaining until it is rerun.
            bar = SweepProgress(total, done=total - len(todo), enabled=progress)
            for fut in as_completed(list(futures)):
                p = futures.pop(fut)
                if fut.status == "finished":
                    row = fut.result()
                else:
                    row = failed_row(p["point"], p["params"], describe_failure(fut))
                table.put(row)
                bar.update(row["status"])
                fut.release()
        except KeyboardInterrupt:
            if bar is not None:
                bar.close()
                bar = None
            n = sum(1 for r in table.rows.values() if r["status"] not in (FAILED, INTERRUPTED))
            log(f"stopped with {n} of {total} points done; run the same command again to continue")
            raise
        finally:
            if futures:  # on an existing cluster, stop our points rather than leave them running
                c.cancel(list(futures))
            if bar is not None:
                bar.close()


def _check_workers(client, definition: SweepDefinition, folder: SweepFolder) -> None:
    """Workers of an existing cluster must have fst-drake and see the scenario, the vehicle and
    the sweep folder at the same paths (a shared file system): checked once, before any point."""
    from fst_drake.errors import InputError

    paths = [definition.scenario, definition.vehicle, str(folder.points_dir)]
    try:
        seen = client.run(probe, paths)
    except Exception as exc:  # e.g. an import error on a worker without the package
        raise InputError("--scheduler", None, f"a worker cannot run fst-drake ({one_line(exc)})") from None
    for addr, info in seen.items():
        if info.get("missing"):
            raise InputError(
                "--scheduler",
                None,
                f"worker {addr} cannot see {info['missing'][0]} (the workers "
                "need the same paths as this machine: a shared file system)",
            )


def _plots(rows: list[dict[str, Any]], definition: SweepDefinition, folder: SweepFolder) -> list[Path]:
    from fst_drake.sweep.plots import plot_sweep

    return plot_sweep(rows, definition.keys, folder.plots_dir, is_grid=definition.sample is None)
