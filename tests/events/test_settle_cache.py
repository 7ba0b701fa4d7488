"""The settled car on disk: keyed by content, shared across processes, damaged entries rebuilt.

The session's cache is a scratch folder (tests/conftest.py sets FST_DRAKE_CACHE_DIR),
never the user's.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fst_drake.assembly import settle_cache
from fst_drake.events import initial
from fst_drake.vehicle.vehicle import load_vehicle
from tests.conftest import REPO, edit

SETTINGS = {
    "compliant": True,
    "time_step": 0.002,
    "friction_scale": 1.0,
    "duration": 4.0,
    "speed_tol": 2e-3,
    "min_time": 1.0,
}


def test_the_tests_do_not_use_the_users_cache():
    folder = settle_cache.cache_dir()
    assert folder is not None and Path(os.environ["FST_DRAKE_CACHE_DIR"]) in folder.parents
    assert Path.home() / ".cache" not in folder.parents


def test_the_cache_folder_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.delenv(settle_cache.ENV_DIR)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert settle_cache.cache_dir() == tmp_path / "fst-drake" / "settle"
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert settle_cache.cache_dir() == Path.home() / ".cache" / "fst-drake" / "settle"
    monkeypatch.setenv(settle_cache.ENV_DIR, "off")
    assert settle_cache.cache_dir() is None and settle_cache.store("k" * 64, np.ones(3)) is None


def test_the_key_is_the_cars_content_not_its_folder(car_copy):
    base = settle_cache.settle_key(load_vehicle(), SETTINGS)
    assert settle_cache.settle_key(load_vehicle(car_copy), SETTINGS) == base  # same files elsewhere
    # Each input that changes the settle changes the key.
    assert settle_cache.settle_key(load_vehicle(overrides=["vehicle.front.anti_roll_bar.rate=200"]), SETTINGS) != base
    assert settle_cache.settle_key(load_vehicle(), {**SETTINGS, "time_step": 0.001}) != base
    assert settle_cache.settle_key(load_vehicle(), {**SETTINGS, "compliant": False}) != base
    tir = load_vehicle(car_copy).tire_path("rear")
    text = tir.read_text()
    tir.write_text(text + "\n$ one more comment line\n")
    assert settle_cache.settle_key(load_vehicle(car_copy), SETTINGS) != base


def test_a_code_change_changes_the_key(monkeypatch, tmp_path):
    pkg = tmp_path / "fst_drake"
    shutil.copytree(REPO / "fst_drake", pkg, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(settle_cache, "_PACKAGE", pkg)
    monkeypatch.setattr(settle_cache, "_source_digest", None)
    same = settle_cache.source_digest()
    monkeypatch.setattr(settle_cache, "_source_digest", None)
    edit(pkg / "forces" / "suspension.py", '"""', '"""Changed. ', 1)
    changed = settle_cache.source_digest()
    monkeypatch.setattr(settle_cache, "_source_digest", None)
    (pkg / "forces" / "suspension.py").write_text((REPO / "fst_drake" / "forces" / "suspension.py").read_text())
    edit(pkg / "cli" / "run_cmd.py", '"""', '"""Changed. ', 1)  # the command line never runs in a settle
    assert settle_cache.source_digest() == same != changed


def test_damaged_or_foreign_entries_are_ignored(tmp_path):
    key = "ab" * 32
    path = settle_cache.store(key, np.arange(5.0))
    assert path is not None and path.is_file()
    np.testing.assert_array_equal(settle_cache.load(key, 5), np.arange(5.0))
    assert settle_cache.load(key, 6) is None  # another plant's size
    path.write_bytes(b"not a zip file at all")
    assert settle_cache.load(key) is None
    path.write_bytes(path.read_bytes()[:10])
    assert settle_cache.load(key) is None
    other = settle_cache.store("cd" * 32, np.arange(5.0))
    shutil.copy(other, path)  # a valid file under the wrong name
    assert settle_cache.load(key) is None
    settle_cache.store(key, np.array([1.0, np.nan]))
    assert settle_cache.load(key) is None


@pytest.mark.slow
def test_a_settle_is_computed_once_then_read_back_in_another_process():
    v = load_vehicle()
    key = settle_cache.settle_key(v, SETTINGS)
    path = settle_cache.entry_path(key)
    path.unlink(missing_ok=True)
    initial._CACHE.clear()
    x = initial.settled_state(v, True, 0.002)
    info = initial.take_settle_info()
    assert info.source == "computed" and info.path == path and path.is_file()
    # Another process: the same state, from disk, without simulating.
    code = (
        "import numpy as np; from fst_drake.events import initial; from fst_drake.vehicle.vehicle import "
        "load_vehicle; x = initial.settled_state(load_vehicle(), True, 0.002); "
        "print(initial.take_settle_info().source); np.save(__import__('sys').argv[1], x)"
    )
    out = path.parent / "other.npy"
    res = subprocess.run(
        [sys.executable, "-c", code, str(out)],
        capture_output=True,
        text=True,
        cwd=REPO,
        check=False,
        env={**os.environ, "PYTHONPATH": str(REPO)},
        timeout=300,
    )
    assert res.returncode == 0, res.stderr
    assert res.stdout.split()[-1] == "disk"
    np.testing.assert_array_equal(np.load(out), x)
    # A damaged entry: ignored, the settle computed again (the same state) and the entry rewritten.
    path.write_bytes(b"\0" * 100)
    initial._CACHE.clear()
    again = initial.settled_state(v, True, 0.002)
    assert initial.take_settle_info().source == "computed"
    np.testing.assert_array_equal(again, x)
    np.testing.assert_array_equal(settle_cache.load(key), x)
