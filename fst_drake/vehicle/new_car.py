"""A new car folder from a built-in one, every file copied as text so its comments stay."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

from fst_drake.errors import InputError
from fst_drake.output import begin_folder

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
    partial = begin_folder(folder, "car folder", option="DIR")
    shutil.copytree(BUILT_IN[source], partial, dirs_exist_ok=True)
    top = partial / "vehicle.yaml"
    text = top.read_text(encoding="utf-8")
    # Only the name line changes; the comments above it still say what the car was copied from.
    text = re.sub(r"(?m)^name:.*$", f'name: "{folder.name} (from {source})"', text, count=1)
    top.write_text(text, encoding="utf-8")
    partial.rename(folder)
    return folder
