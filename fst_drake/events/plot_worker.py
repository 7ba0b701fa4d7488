"""The run's plots drawn in a helper process, so matplotlib's start-up is not the user's wait.

Importing matplotlib costs about a second of CPU, drawing each figure a few
tenths more; the simulation uses one core. ``fst-drake run`` therefore forks a
helper at its start (before the plant exists, with no threads running): the
helper imports matplotlib while the car is built and simulated, then draws the
event's plots from the run's channels while the command writes the rest of the
run folder, and exits.

The helper reads one job from a pipe and reports on another; a parent that goes
away closes the pipe and the helper exits. Where ``os.fork`` does not exist, or
when it fails, the plots are drawn in the command's own process as before.
"""

from __future__ import annotations

import os
import pickle
import signal
import tempfile
import traceback
from pathlib import Path
from types import SimpleNamespace

# What an event's plots read of its run (the whole RunData holds the diagram, which does not pickle).
_WHAT_PLOTS_READ = ("channels", "results", "status", "reason", "times", "end_time", "scenario", "vehicle")


class PlotWorker:
    """A forked process that draws one run's plots (:meth:`submit`, then :meth:`wait`)."""

    def __init__(self) -> None:
        self.pid: int | None = None
        self._job_w: int | None = None
        self._done_r: int | None = None
        self._job_file: Path | None = None

    @classmethod
    def start(cls) -> PlotWorker | None:
        """Fork the helper; None where that is not possible."""
        if not hasattr(os, "fork"):
            return None
        worker = cls()
        job_r, job_w = os.pipe()
        done_r, done_w = os.pipe()
        try:
            pid = os.fork()
        except OSError:
            for fd in (job_r, job_w, done_r, done_w):
                os.close(fd)
            return None
        if pid == 0:  # the helper: never returns
            os.close(job_w)
            os.close(done_r)
            _serve(job_r, done_w)
        os.close(job_r)
        os.close(done_w)
        worker.pid, worker._job_w, worker._done_r = pid, job_w, done_r
        return worker

    def submit(self, event: str, run, folder: Path) -> None:
        """Hand the helper the event's plots of ``run`` (what the plots read of it: its channels,
        results, status, scenario and vehicle).

        The job goes through a temporary file and only its name through the pipe,
        so the command never waits here for a helper still importing matplotlib.
        """
        fd, path = tempfile.mkstemp(prefix="fst-drake-plots-", suffix=".pickle")
        self._job_file = Path(path)
        with os.fdopen(fd, "wb") as f:
            seen = SimpleNamespace(**{k: getattr(run, k, None) for k in _WHAT_PLOTS_READ})
            pickle.dump((event, seen, Path(folder)), f, protocol=pickle.HIGHEST_PROTOCOL)
        fd, self._job_w = self._job_w, None  # the file object owns the descriptor from here
        with os.fdopen(fd, "wb") as f:
            f.write(path.encode())

    def wait(self) -> None:
        """Wait for the plots; a failure in the helper is raised here, with its traceback."""
        fd, self._done_r = self._done_r, None
        with os.fdopen(fd, "rb") as f:
            report = f.read()
        self._reap()
        if report != b"ok":
            raise RuntimeError("the plots failed in the plot helper:\n" + report.decode(errors="replace"))

    def cancel(self) -> None:
        """No plots after all (the run stopped before them): the helper exits."""
        for fd in (self._job_w, self._done_r):
            if fd is not None:
                os.close(fd)
        self._job_w = self._done_r = None
        self._reap()

    def _reap(self) -> None:
        if self.pid is not None:
            os.waitpid(self.pid, 0)
            self.pid = None
        if self._job_file is not None:  # the helper removes it; not if it died before reading it
            self._job_file.unlink(missing_ok=True)
            self._job_file = None


def _serve(job_r: int, done_w: int) -> None:
    """The helper's whole life: import matplotlib, read the job, draw, report, exit."""
    code = 0
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the command's to handle
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.backends.backend_agg  # the import the command would wait for otherwise
        import matplotlib.figure

        with os.fdopen(job_r, "rb") as f:
            job = f.read().decode()
        if job:  # empty: cancelled
            try:
                with open(job, "rb") as f:
                    event, run, folder = pickle.load(f)  # our own file, written by the command
            finally:
                os.unlink(job)
            from fst_drake.events.registry import get_event

            get_event(event).plots(run, folder)
        report = b"ok"
    except BaseException:  # noqa: BLE001 (whatever it was, the command reports it)
        report = traceback.format_exc().encode()
        code = 1
    try:
        while report:
            report = report[os.write(done_w, report) :]
        os.close(done_w)
    finally:
        os._exit(code)
