"""The sweep's progress bar: points done, failed and remaining, on stderr, only on a terminal.

A point can take a minute, so a background thread redraws the line every
second (elapsed time keeps moving while the workers are busy); updates and
redraws share a lock so the line is never written by both at once.
"""

from __future__ import annotations

import sys
import threading
import time
from typing import TextIO

from fst_drake.sweep.rows import FAILED, INTERRUPTED

WIDTH = 30


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    h, rem = divmod(s, 3600)
    m, s = divmod(rem, 60)
    return f"{h}h{m:02d}m" if h else (f"{m}m{s:02d}s" if m else f"{s}s")


class SweepProgress:
    """``[#####-----] 7/12 done, 1 failed, 4 left  1m20s, ~1m05s to go``."""

    def __init__(self, total: int, done: int = 0, failed: int = 0, enabled: bool = True, stream: TextIO | None = None):
        self.stream = stream or sys.stderr
        self.enabled = enabled and hasattr(self.stream, "isatty") and self.stream.isatty()
        self.total, self.done, self.failed = total, done, failed
        self.finished_here = 0  # points finished in this session: the rate for the estimate
        self.t0 = time.monotonic()
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        if self.enabled:
            self._draw()
            self._thread = threading.Thread(target=self._tick, daemon=True, name="sweep-progress")
            self._thread.start()

    @property
    def remaining(self) -> int:
        return self.total - self.done - self.failed

    def update(self, status: str) -> None:
        """Count one finished point by its row's status."""
        with self._lock:
            if status in (FAILED, INTERRUPTED):
                self.failed += 1
            else:
                self.done += 1
            self.finished_here += 1
        if self.enabled:
            self._draw()

    def _tick(self) -> None:
        while not self._stop.wait(1.0):
            self._draw()

    def _draw(self) -> None:
        with self._lock:
            elapsed = time.monotonic() - self.t0
            frac = (self.done + self.failed) / self.total if self.total else 1.0
            bar = "#" * int(WIDTH * frac)
            eta = ""
            if self.finished_here and self.remaining:
                eta = f", ~{_clock(elapsed / self.finished_here * self.remaining)} to go"
            line = (
                f"\r[{bar:<{WIDTH}}] {self.done}/{self.total} done, {self.failed} failed, "
                f"{self.remaining} left  {_clock(elapsed)}{eta}"
            )
            self.stream.write(f"{line:<100}")
            self.stream.flush()

    def close(self) -> None:
        if self._thread is not None:
            self._stop.set()
            self._thread.join()
        if self.enabled:
            self._draw()
            self.stream.write("\n")
            self.stream.flush()
