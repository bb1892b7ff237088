"""signal=: a Python callable in place of the config's signal (steps 2 and 3)."""

import numpy as np
import pytest

import autotelic


@pytest.fixture(scope="module")
def config(configs):
    return autotelic.load_config(configs / "paper-internal.toml", trials=3)


def test_the_signal_is_called_every_step_with_a_prediction_with_the_right_arrays(config):
    calls = []

    def signal(image, prediction, error_map):
        calls.append((image.copy(), prediction.copy(), error_map.copy(), image.flags.writeable))
        return 1, 0.0

    run = autotelic.Run(config, signal=signal)
    run.step()
    assert calls == []  # a leg's first step only acts: there is no P_(t-1)
    for k in range(5):
        p_prev = run.prediction.copy()
        run.step()
        image, prediction, error_map, writeable = calls[-1]
        np.testing.assert_array_equal(prediction, p_prev)
        assert image.shape == prediction.shape == error_map.shape == (10, 40)
        assert image.dtype == np.float32 and not writeable
        np.testing.assert_array_equal(image, run.image)
        np.testing.assert_allclose(error_map, image - prediction, atol=1e-7)
    assert len(calls) == 5


def test_what_the_signal_returns_is_the_steps_r_and_tau(config):
    run = autotelic.Run(config, signal=lambda s, p, e: (-1, 25.0))
    run.step()
    out = run.step()
    assert (out["r"], out["tau"]) == (-1, 25.0)


def test_reset_is_called_at_every_leg_start(config):
    class Counting:
        resets = 0

        def reset(self):
            Counting.resets += 1

        def __call__(self, s, p, e):
            return 0, 0.0

    run = autotelic.Run(config, signal=Counting())
    run.run_trials(2)
    assert Counting.resets == 4


def test_a_python_exception_in_the_signal_propagates_as_that_exception(config):
    class Boom(Exception):
        pass

    def signal(s, p, e):
        raise Boom("inside the signal")

    run = autotelic.Run(config, signal=signal)
    run.step()
    with pytest.raises(Boom, match="inside the signal"):
        run.step()
    with pytest.raises(RuntimeError, match="new Run"):
        run.step()


def test_an_exception_with_the_gil_released_propagates_too(config):
    def signal(s, p, e):
        raise KeyError("k")

    with pytest.raises(KeyError):
        autotelic.Run(config, signal=signal).run_trials(1)


@pytest.mark.parametrize("bad, match", [((2, 0.0), "r must be"), ((1, 101.0), "tau must be"),
                                        ((1, float("nan")), "tau must be"), (None, "pair"), ((1,), "pair"),
                                        ((1, 0.0, float("inf")), "interest must be"), ((1, 0.0, 1.0, 2.0), "pair")])
def test_a_bad_return_raises_value_error(config, bad, match):
    run = autotelic.Run(config, signal=lambda s, p, e: bad)
    run.step()
    with pytest.raises(ValueError, match=match):
        run.step()


def test_an_interest_returned_goes_to_interest_mean(config):
    run = autotelic.Run(config, signal=lambda s, p, e: (0, 0.0, 2.5))
    run.run_trials(2)
    assert list(run.trials()["interest_mean"]) == [2.5, 2.5]


def test_without_an_interest_interest_mean_is_zero(config):
    run = autotelic.Run(config, signal=lambda s, p, e: (0, 0.0))
    run.run_trials(1)
    assert list(run.trials()["interest_mean"]) == [0.0]


def test_a_run_with_a_python_signal_refuses_to_save(config, tmp_path):
    run = autotelic.Run(config, signal=lambda s, p, e: (0, 0.0))
    run.run_trials(1)
    with pytest.raises(ValueError, match="Python signal"):
        run.save(tmp_path / "ckpt")


def test_a_signal_needs_the_learner():
    with pytest.raises(ValueError, match="run.controller"):
        autotelic.Run(autotelic.load_config(set={"run.controller": "handcoded"}), signal=lambda s, p, e: (0, 0.0))


def test_a_signal_that_is_not_callable_raises_type_error(config):
    with pytest.raises(TypeError):
        autotelic.Run(config, signal=3)


def test_a_python_copy_of_the_visual_centroid_signal_gives_the_same_run(configs):
    """The example's recreation of experiment 1 in Python steps exactly like the C++ visual-centroid."""
    import importlib.util
    import pathlib

    path = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python_signal.py"
    spec = importlib.util.spec_from_file_location("python_signal", path)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    cfg = autotelic.load_config(configs / "paper-external.toml", seed=2, trials=3)
    ours = autotelic.Run(cfg, signal=example.VisualCentroid())
    theirs = autotelic.Run(cfg)
    assert ours.run_trials(3)["score"].tolist() == theirs.run_trials(3)["score"].tolist()


def test_a_signal_stepping_its_own_run_is_refused(config):
    holder = {}

    def signal(s, p, e):
        holder["run"].step()
        return 0, 0.0

    run = autotelic.Run(config, signal=signal)
    holder["run"] = run
    run.step()
    with pytest.raises(RuntimeError, match="already stepping"):
        run.step()
