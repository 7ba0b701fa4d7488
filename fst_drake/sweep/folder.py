"""The sweep folder: its lock, its ``sweep.json``, where each point's run folder goes.

``sweep.json`` holds the definition (see ``spec``) and the list of points it
expands to. On a restart the stored points are used as they are, so ``p0007``
always names the same point even if numpy's random generator changed between
the two starts; a different definition is refused with one line.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from fst_drake.errors import InputError
from fst_drake.sweep.design import point_name
from fst_drake.sweep.spec import SweepDefinition

FORMAT = "fst-drake-sweep/1"
# What a sweep folder holds; any other entry means the folder is something else.
_OWN_ENTRIES = {"sweep.json", "sweep.csv", "points", "plots", ".sweep.lock"}


def write_text_atomic(path: Path, text: str) -> None:
    """Write a file so a reader (or a crash) only ever sees the old or the new whole file."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


class SweepFolder:
    """``DIR`` of one sweep: ``sweep.json``, ``sweep.csv``, ``points/``, ``plots/``."""

    def __init__(self, root: Path):
        # Absolute: the paths are handed to workers, whose working directory differs.
        self.root = Path(root).resolve()
        self.json_path = self.root / "sweep.json"
        self.csv_path = self.root / "sweep.csv"
        self.points_dir = self.root / "points"
        self.plots_dir = self.root / "plots"

    def point_dir(self, point: str) -> Path:
        return self.points_dir / point

    def stored_points(self, definition: SweepDefinition) -> list[dict[str, Any]] | None:
        """The points of the sweep already in this folder, or None for a new sweep.

        Raises InputError if the folder holds a different sweep, or something
        that is not a sweep at all (so a typo in --out cannot fill a run folder
        or a home directory with points).
        """
        if self.json_path.is_file():
            try:
                stored = json.loads(self.json_path.read_text())
                other = SweepDefinition.from_json(stored["definition"])
                points = stored["points"]
            except (ValueError, KeyError, TypeError) as exc:
                raise InputError(self.json_path, None, f"is not a readable sweep definition ({exc})") from None
            diff = definition.differences(other)
            if diff:
                raise InputError(
                    self.json_path,
                    None,
                    f"holds a different sweep ({'; '.join(diff)}); use another --out, or repeat "
                    "that sweep's command to continue it",
                )
            return points
        if self.root.exists():
            if not self.root.is_dir():
                raise InputError(self.root, None, "exists and is not a folder; choose another --out")
            foreign = sorted(p.name for p in self.root.iterdir() if p.name not in _OWN_ENTRIES)
            if foreign or self.points_dir.exists():
                raise InputError(
                    self.root, None, "exists and is not a sweep folder (no sweep.json); choose another --out"
                )
        return None

    def create(self, definition: SweepDefinition, params: list[dict[str, float]]) -> list[dict[str, Any]]:
        """Write ``sweep.json`` for a new sweep; returns its points (name + params)."""
        import fst_drake

        points = [{"point": point_name(i, len(params)), "params": p} for i, p in enumerate(params)]
        self.points_dir.mkdir(parents=True, exist_ok=True)
        doc = {
            "format": FORMAT,
            "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
            "fst_drake_version": fst_drake.__version__,
            "definition": definition.to_json(),
            "points": points,
        }
        write_text_atomic(self.json_path, json.dumps(doc, indent=2) + "\n")
        return points

    @contextmanager
    def locked(self) -> Iterator[None]:
        """Hold the folder for this process: two sweeps writing one sweep.csv would lose rows.

        ``flock`` is released by the kernel when the process dies, so a
        killed sweep never leaves a stale lock behind.
        """
        self.root.mkdir(parents=True, exist_ok=True)
        try:
            import fcntl
        except ImportError:  # not POSIX: no lock, as before this existed
            yield
            return
        with open(self.root / ".sweep.lock", "a+") as f:
            try:
                fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                raise InputError(self.root, None, "another sweep is running into this folder") from None
            try:
                yield
            finally:
                fcntl.flock(f.fileno(), fcntl.LOCK_UN)
