"""Shared paths for the tire tests.

The reference material lives next to the repository in ``../shared`` (read-only);
tests that need it skip when it is absent, the package itself never needs it.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.conftest import REPO, SHARED, shared_file  # noqa: F401 (SHARED, shared_file used by the tests)

FST_TIRE = REPO / "models" / "fst05e" / "tires" / "fst05e_10in.tir"


@pytest.fixture
def mf61_path() -> Path:
    return shared_file("tir", "MagicFormula61_Parameters.tir")


@pytest.fixture
def mf52_path() -> Path:
    return shared_file("tir", "MagicFormula52_Parameters.tir")


@pytest.fixture
def fsae_path() -> Path:
    return shared_file("tir", "FSAE_Defaults.tir")


@pytest.fixture
def reference_csv() -> Path:
    return shared_file("reference", "mf61_FSAE_Defaults_expected.csv")
