"""autotelic.run and autotelic.read_run: the command line's run folders from Python."""

import subprocess

import numpy as np
import pytest

import autotelic


@pytest.fixture(scope="module")
def tiny(root):
    return autotelic.load_config(root / "tests" / "data" / "tiny_learner.toml")


def test_run_writes_the_folder_the_command_line_writes(root, cli, tiny, tmp_path):
    autotelic.run(tiny, tmp_path / "py")
    subprocess.run([cli, "run", root / "tests" / "data" / "tiny_learner.toml", "--out", tmp_path / "cli"],
                   check=True, capture_output=True)
    for name in ("trials.csv", "summary.json", "network.bin", "config.toml"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_run_of_seeds_writes_a_folder_per_seed(tiny, tmp_path):
    autotelic.run(tiny, tmp_path / "set", seeds="1-2", jobs=2)
    one = autotelic.read_run(tmp_path / "set" / "seed-1")
    two = autotelic.read_run(tmp_path / "set" / "seed-2")
    assert len(one["trial"]) == len(two["trial"]) == tiny["run.trials"]
    assert not np.array_equal(one["score"], two["score"])


def test_read_run_gives_the_trials_as_numpy_arrays(tiny, tmp_path):
    autotelic.run(tiny, tmp_path / "r")
    trials = autotelic.read_run(tmp_path / "r")
    assert trials["trial"].tolist() == list(range(1, tiny["run.trials"] + 1))
    assert trials["score"].dtype == np.float64


def test_to_pandas_needs_pandas_or_says_so(tiny, tmp_path):
    autotelic.run(tiny, tmp_path / "r")
    trials = autotelic.read_run(tmp_path / "r")
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError):
            trials.to_pandas()
    else:
        assert list(trials.to_pandas().columns) == list(trials)


def test_run_into_a_folder_that_holds_files_raises_value_error(tiny, tmp_path):
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "x").write_text("x")
    with pytest.raises(ValueError, match="full"):
        autotelic.run(tiny, tmp_path / "full")


def test_bad_seeds_raise_value_error(tiny, tmp_path):
    with pytest.raises(ValueError, match="seeds"):
        autotelic.run(tiny, tmp_path / "s", seeds="x-y")
    with pytest.raises(ValueError, match="jobs"):
        autotelic.run(tiny, tmp_path / "s", jobs=0)


def test_read_run_of_a_folder_that_is_not_a_run_raises_value_error(tmp_path):
    with pytest.raises(ValueError):
        autotelic.read_run(tmp_path)
