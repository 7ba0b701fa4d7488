"""A new car folder from a built-in one, every file copied as text so its comments stay."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

from fst_drake.errors import InputError

MODELS = Path(__file__).resolve().parents[2] / "models"
BUILT_IN = {"fst05e": MODELS / "fst05e", "ev4wd": MODELS / "ev4wd"}


def new_car(folder: Path | str, source: str = "fst05e") -> Path:
    """Copy the built-in car ``source`` to ``folder`` (which must not exist) and name it after the folder.

    Written as ``folder.partial`` and renamed when complete, so an interrupted
    copy never looks like a car.
    """
    if source not in BUILT_IN:
        raise InputError("--from", None, f"expected one of {', '.join(sorted(BUILT_IN))}, got {source!r}")
    folder = Path(folder)
    if folder.exists():
        raise InputError(str(folder), None, "already exists: choose a new folder (nothing is overwritten)")
    partial = folder.with_name(folder.name + ".partial")
    if partial.exists():
        shutil.rmtree(partial)
    shutil.copytree(BUILT_IN[source], partial)
    top = partial / "vehicle.yaml"
    text = top.read_text(encoding="utf-8")
    # Only the name line changes; the comments above it still say what the car was copied from.
    text = re.sub(r"(?m)^name:.*$", f'name: "{folder.name} (from {source})"', text, count=1)
    top.write_text(text, encoding="utf-8")
    partial.rename(folder)
    return folder
