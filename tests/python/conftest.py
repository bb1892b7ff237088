"""Shared fixtures for the Python tests: where the build and the configs are, and Gymnasium.

scripts/test runs these with PYTHONPATH at the build's python/ folder; run by hand, they look for the
package in $AUTOTELIC_BUILD/python (default build/python). $AUTOTELIC_GYMNASIUM, when set, is a Gymnasium
source tree (the folder holding the package gymnasium/) put on sys.path where gymnasium does not import
otherwise; scripts/test_python sets it. The `gym` fixture is Gymnasium: its tests skip only when there is
none at all, and fail when $AUTOTELIC_GYMNASIUM is set and Gymnasium still does not import.
"""

import os
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("AUTOTELIC_BUILD", ROOT / "build"))
if str(BUILD / "python") not in sys.path:
    sys.path.insert(0, str(BUILD / "python"))

GYMNASIUM_TREE = os.environ.get("AUTOTELIC_GYMNASIUM", "")
GYMNASIUM_ERROR = None
try:
    import gymnasium  # noqa: F401 - installed (pip), or the tree below
except ImportError:
    if GYMNASIUM_TREE:
        sys.path.insert(0, GYMNASIUM_TREE)
        try:
            import gymnasium  # noqa: F401
        except ImportError as e:
            GYMNASIUM_ERROR = e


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


@pytest.fixture(scope="session")
def gym():
    """The gymnasium module; skips where there is none, fails where $AUTOTELIC_GYMNASIUM names one that does
    not import."""
    if GYMNASIUM_ERROR is not None:
        pytest.fail(f"AUTOTELIC_GYMNASIUM={GYMNASIUM_TREE}: gymnasium does not import: {GYMNASIUM_ERROR}")
    try:
        import gymnasium  # noqa: PLC0415
    except ImportError:
        pytest.skip("no Gymnasium: pip install gymnasium, or set AUTOTELIC_GYMNASIUM to its source tree")
    return gymnasium
