"""Where a command writes: the default output location and the check that it can be written.

Every command that writes (``run``, ``view --html``, ``loads``, ``loadcase``,
``compare``, ``kc``, ``sweep``, ``tire plot``) checks its output location here
before it starts its work, so an unwritable ``--out`` is one line and exit
status 2 at once, not a traceback after the work. Default outputs go under
``runs/`` in the working directory, never into the package or its models.
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

from fst_drake.errors import InputError

RUNS_DIR = Path("runs")


def default_output(kind: str) -> Path:
    """``runs/<kind>-<date>-<time>`` in the working directory."""
    return RUNS_DIR / f"{kind}-{time.strftime('%Y%m%d-%H%M%S')}"


def check_writable(path: Path, option: str = "--out") -> Path:
    """Refuse ``path`` (a folder or file to create) if it cannot be written.

    The nearest folder that exists on the way to ``path`` must be a folder and
    take a new file: that is tried (a temporary file, removed at once), so a
    read-only file system or a folder without write permission is caught
    whoever runs the command. Nothing is created otherwise.
    """
    path = Path(path)
    base = path.parent if not path.exists() else path
    while not base.exists() and base != base.parent:
        base = base.parent
    base = base if str(base) else Path(".")
    if not base.is_dir():
        raise InputError(path, option, f"expected a location that can be written, got {base}, which is not a folder")
    try:
        fd, probe = tempfile.mkstemp(prefix=".fst-drake-write-check-", dir=base)
    except OSError as exc:
        raise InputError(
            path, option, f"expected a location that can be written, got {base} ({exc.strerror or exc})"
        ) from None
    os.close(fd)
    os.unlink(probe)
    return path
