"""Shared test fixtures: paths, a scratch copy of the built-in car."""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
# The project's reference data beside the checkout (read-only; CI has it too). The
# package never needs it; tests that do skip without it, saying so.
# FST_DRAKE_SHARED points elsewhere (a missing folder: see what skips without it).
SHARED = Path(os.environ.get("FST_DRAKE_SHARED", REPO.parent / "shared"))
CAR = REPO / "models" / "fst05e"
SCENARIOS = REPO / "scenarios"

# The tests never read or write the user's settle cache (fst_drake.assembly.settle_cache):
# a scratch one for the session, inherited by any process a test starts.
_CACHE = tempfile.mkdtemp(prefix="fst-drake-test-cache-")
os.environ["FST_DRAKE_CACHE_DIR"] = _CACHE
atexit.register(shutil.rmtree, _CACHE, ignore_errors=True)
# The numba-compiled tires (fst_drake.tires.compiled) are content-addressed, so they may be kept
# from one test session to the next: beside pytest's own cache, not in the user's.
os.environ.setdefault("FST_DRAKE_NUMBA_CACHE_DIR", str(REPO / ".pytest_cache" / "fst-drake-numba"))


def shared_file(*parts: str) -> Path:
    """A file of the reference data in ../shared, or skip the test saying it needs it."""
    path = SHARED.joinpath(*parts)
    if not path.exists():
        pytest.skip(f"needs the reference data in ../shared beside the checkout: {path} not found")
    return path


@pytest.fixture
def shared_dir() -> Path:
    return shared_file()


@pytest.fixture
def car_copy(tmp_path) -> Path:
    """A scratch copy of models/fst05e that a test may edit."""
    dst = tmp_path / "car"
    shutil.copytree(CAR, dst)
    return dst


def edit(path: Path, old: str, new: str, count: int = 1) -> None:
    """Replace text in a file, failing loudly if the text is not there."""
    text = path.read_text()
    assert old in text, f"{old!r} not in {path}"
    path.write_text(text.replace(old, new, count))
