"""Channels streamed to the run folder while the car is simulated, in chunks: memory bounded whatever the distance.

Without it the runner keeps every plant step's state in the state logger (an
endurance's 22 km at 2 ms is ~700 000 steps of ~90 numbers, about half a
gigabyte) and builds the channels at the end. With it (every event, ``Event.streams``
by default; a run started by ``run_scenario``), every ``chunk_s`` of simulated time
:class:`ChannelStream` takes what the loggers hold, clears them, builds the
channels of the samples it can (:func:`fst_drake.events.runner.compute_channels`,
the same function, so the numbers are the same) and appends them, and the
states at those samples, as raw float64 rows to two files in the ``.partial``
folder. Each sample's channels need the full-rate rows around it (the
accelerations' central difference, the link forces' previous step): the last
rows and the samples not yet built are carried to the next chunk. The yaw is
unwrapped across chunks (:class:`fst_drake.events.channels.YawUnwrap`, bit for bit
``np.unwrap`` of the whole). An event's per-step series
(:meth:`fst_drake.events.base.Event.full_rate_channels`, e.g. the ride's sprung-mass
vertical velocity) is taken from each chunk's new rows and kept: a few numbers a step
rather than the whole state.

At the end :meth:`ChannelStream.load` reads the two files back (the sample-rate
data only) for the results and the plots, and the run folder is written as
always (``timeseries.csv``, ``states.npz``, whatever the run's status), and
the stream files are removed. A process killed before that leaves them in the
``.partial`` folder with every chunk it had finished.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

CHANNELS_FILE = "stream_channels.f64"
STATES_FILE = "stream_states.f64"
INDEX_FILE = "stream.json"
# Simulated time between two flushes, s (2 s at a 2 ms step: 1000 state rows in memory).
CHUNK_S = 2.0


class ChannelStream:
    """Collects a run's channels in chunks into ``folder`` (see the module docstring)."""

    def __init__(self, cd, folder: Path, chunk_s: float = CHUNK_S, full_rate=None):
        from fst_drake.events.channels import YawUnwrap

        self.cd = cd
        self._unwrap = YawUnwrap()
        # full_rate: states (n, nx) -> {name: (n,)} at every plant step (Event.full_rate_channels), or None.
        self._full_rate = full_rate
        self._full_rate_parts: list[dict[str, np.ndarray]] = []
        self.folder = Path(folder)
        self.chunk_s = float(chunk_s)
        self.names: list[str] | None = None
        self.nx = 0
        self.rows = 0
        self.max_logged = 0  # the most full-rate rows the state logger held at a flush
        self._last_flush = 0.0
        self._carry_t = np.zeros(0)
        self._carry_x: np.ndarray | None = None
        self._carry_tire: np.ndarray | None = None
        self._carry_drive: np.ndarray | None = None
        self._pend_t = np.zeros(0)
        self._pend_src: list[np.ndarray] | None = None
        self.folder.mkdir(parents=True, exist_ok=True)
        for f in (CHANNELS_FILE, STATES_FILE):
            (self.folder / f).write_bytes(b"")

    def maybe_flush(self, context, t: float) -> None:
        if t - self._last_flush >= self.chunk_s - 1e-9:
            self.flush(context, final=False)
            self._last_flush = t

    def flush(self, context, final: bool) -> None:
        """Take the loggers' rows, clear them, and append the channels of every sample that can be built."""
        cd = self.cd
        log = cd.state_logger.FindLog(context)
        self.max_logged = max(self.max_logged, log.num_samples())
        ft = np.concatenate([self._carry_t, np.array(log.sample_times())])
        new_x = np.array(log.data()).T
        fx = new_x if self._carry_x is None else np.vstack([self._carry_x, new_x])
        if self._full_rate is not None and len(new_x):
            part = {"time_s": np.array(log.sample_times())}
            part.update(self._full_rate(new_x))
            self._full_rate_parts.append(part)
        log.Clear()
        tire = drive = None
        if cd.tire_logger is not None:
            lg = cd.tire_logger.FindLog(context)
            d = np.array(lg.data()).T
            tire = d if self._carry_tire is None else np.vstack([self._carry_tire, d])
            lg.Clear()
        if cd.drive_logger is not None:
            lg = cd.drive_logger.FindLog(context)
            d = np.array(lg.data()).T
            drive = d if self._carry_drive is None else np.vstack([self._carry_drive, d])
            lg.Clear()
        logs = [lg.FindLog(context) for lg in cd.channel_loggers]
        st = np.array(logs[0].sample_times()) if logs else np.zeros(0)
        src = [np.array(lg.data()).T for lg in logs]
        for lg in logs:
            lg.Clear()
        times = np.concatenate([self._pend_t, st])
        if self._pend_src is not None:
            src = [np.vstack([a, b]) if len(a) else b for a, b in zip(self._pend_src, src)]
        if not len(ft):
            return
        idx = np.searchsorted(ft, times - 1e-9)
        # A sample is built when its row and the row after it are here (the central difference); at
        # the end, every sample (the last rows' one-sided differences, as for a whole run).
        n = len(times) if final else int(np.searchsorted(idx, len(ft) - 1, side="left"))
        if n:
            from fst_drake.events.runner import compute_channels

            ch = compute_channels(cd, times[:n], ft, fx, [s[:n] for s in src], tire, drive, unwrap=self._unwrap)
            self._write(ch, fx[np.clip(idx[:n], 0, len(ft) - 1)])
        # Carry: the rows from the one before the first sample not built (its difference's left
        # neighbour, and the link forces' previous step), and those samples.
        # (At least three rows: a difference needs them.)
        keep_from = int(idx[n]) - 1 if n < len(times) else len(ft)
        keep_from = max(min(keep_from, len(ft) - 3), 0)
        self._carry_t = ft[keep_from:]
        self._carry_x = fx[keep_from:]
        self._carry_tire = tire[keep_from:] if tire is not None else None
        self._carry_drive = drive[keep_from:] if drive is not None else None
        self._pend_t = times[n:]
        self._pend_src = [s[n:] for s in src]

    def _write(self, ch: dict[str, np.ndarray], states: np.ndarray) -> None:
        if self.names is None:
            self.names = list(ch)
            self.nx = states.shape[1]
            lay = self.cd.car.layout
            (self.folder / INDEX_FILE).write_text(
                json.dumps({"columns": self.names, "nx": self.nx, "nq": lay.nq, "nv": lay.nv})
            )
        n = len(ch["time_s"])
        data = np.column_stack([np.asarray(ch[k], float)[:n] for k in self.names])
        with (self.folder / CHANNELS_FILE).open("ab") as f:
            data.astype("<f8").tofile(f)
        with (self.folder / STATES_FILE).open("ab") as f:
            np.asarray(states, "<f8").tofile(f)
        self.rows += n

    def load(self) -> tuple[np.ndarray, dict[str, np.ndarray], np.ndarray]:
        """(sample times, channels, states at the samples) as streamed."""
        if self.names is None:
            return np.zeros(0), {"time_s": np.zeros(0)}, np.zeros((0, 0))
        data = np.fromfile(self.folder / CHANNELS_FILE, "<f8").reshape(-1, len(self.names))
        states = np.fromfile(self.folder / STATES_FILE, "<f8").reshape(-1, self.nx)
        ch = {k: data[:, j] for j, k in enumerate(self.names)}  # views: the table is held once
        return ch["time_s"], ch, states

    def full_rate(self) -> dict[str, np.ndarray]:
        """The event's per-step series over the whole run (``time_s`` and its names), or {}."""
        if not self._full_rate_parts:
            return {}
        return {k: np.concatenate([p[k] for p in self._full_rate_parts]) for k in self._full_rate_parts[0]}

    def remove_files(self) -> None:
        for f in (CHANNELS_FILE, STATES_FILE, INDEX_FILE):
            (self.folder / f).unlink(missing_ok=True)
