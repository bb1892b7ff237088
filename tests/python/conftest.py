"""Shared fixtures for the Python tests: where the build and the configs are.

scripts/test runs these with PYTHONPATH at the build's python/ folder; run by hand, they look for the
package in $AUTOTELIC_BUILD/python (default build/python).
"""

import os
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("AUTOTELIC_BUILD", ROOT / "build"))
if str(BUILD / "python") not in sys.path:
    sys.path.insert(0, str(BUILD / "python"))


@pytest.fixture(scope="session")
def root():
    """The repository."""
    return ROOT


@pytest.fixture(scope="session")
def configs():
    """configs/ of the repository."""
    return ROOT / "configs"


@pytest.fixture(scope="session")
def cli():
    """The command line built beside the module."""
    path = BUILD / "bin" / "autotelic"
    if not path.exists():
        pytest.fail(f"{path} is missing: build the project first (scripts/build)")
    return path
