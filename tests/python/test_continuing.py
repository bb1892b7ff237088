"""Envs whose world goes on (``continuing=True``): the episodes are the trials of one world, a C++ run's."""

import numpy as np
import pytest

import autotelic

TRIALS = 3
STEPS = 360  # configs/homeostasis.toml's run.trial_steps


@pytest.fixture(scope="module")
def foraging(configs):
    """The forager's run of the homeostasis world, step by step: its actions and where they led."""
    config = autotelic.load_config(configs / "homeostasis.toml", seed=5, trials=TRIALS,
                                   set={"run.controller": "forager"})
    run = autotelic.Run(config)
    return config, [run.step() for _ in range(TRIALS * STEPS)]


def test_a_continuing_env_is_the_run_of_its_world(foraging):
    config, steps = foraging
    env = autotelic.ArenaEnv(config, continuing=True, reward="drives")
    env.reset(seed=5)
    ended = []
    for d in steps:
        _, _, terminated, truncated, info = env.step([d["motor_level"], d["drive_level"]])
        assert not terminated
        assert (info["energy"], info["x_m"], info["y_m"], info["meals"]) == (d["energy"], d["x_m"], d["y_m"],
                                                                              d["meals"])
        if truncated:
            ended.append((info["trial"], d["trial"], info["measures"]["meals"]))
            _, info = env.reset()
            assert info["energy"] == d["energy"] and (info["x_m"], info["y_m"]) == (d["x_m"], d["y_m"])
    assert [(t, t) for t in range(1, TRIALS + 1)] == [(a, b) for a, b, _ in ended]
    assert sum(m for _, _, m in ended) == sum(d["meals"] for d in steps) > 0  # it ate: food came back


def test_an_env_that_does_not_go_on_starts_each_episode_anew(foraging):
    config, steps = foraging
    env = autotelic.ArenaEnv(config, reward="drives")
    env.reset(seed=5)
    for d in steps[:STEPS]:
        env.step([d["motor_level"], d["drive_level"]])
    _, info = env.reset()
    assert info["energy"] == 1.0 and (info["x_m"], info["y_m"]) == (0.0, 0.0) and info["trial"] == 1


def test_a_seeded_reset_starts_a_new_world(foraging):
    config, steps = foraging
    fresh = autotelic.ArenaEnv(config, continuing=True, reward="drives")
    first, _ = fresh.reset(seed=7)
    env = autotelic.ArenaEnv(config, continuing=True, reward="drives")
    env.reset(seed=5)
    for d in steps[:STEPS]:
        env.step([d["motor_level"], d["drive_level"]])
    obs, info = env.reset(seed=7)
    assert np.array_equal(obs, first)
    assert info["energy"] == 1.0 and info["trial"] == 1


def test_the_vector_env_goes_on_as_its_envs_do(foraging):
    config, steps = foraging
    vector = autotelic.VectorArenaEnv(2, config, continuing=True, reward="drives", threads=1)
    vector.reset(seed=[5, 6])
    singles = [autotelic.ArenaEnv(config, continuing=True, reward="drives") for _ in range(2)]
    for env, seed in zip(singles, (5, 6)):
        env.reset(seed=seed)
    pending = [False, False]  # the vector env resets an ended env at its next step, its action ignored
    for d in steps[:2 * STEPS + 10]:
        action = [d["motor_level"], d["drive_level"]]
        obs, _, _, truncated, infos = vector.step(np.array([action, action]))
        for i, env in enumerate(singles):
            if pending[i]:
                own, info = env.reset()
            else:
                own, _, _, _, info = env.step(action)
            assert np.array_equal(obs[i], own)
            assert infos["energy"][i] == info["energy"]
            pending[i] = bool(truncated[i])
    assert infos["energy"][0] < 1.0 and infos["step"][0] == 8  # into the third trial of a world that went on


@pytest.mark.parametrize("value", ["yes", 1, None])
def test_continuing_must_be_true_or_false(value):
    with pytest.raises(ValueError, match="continuing"):
        autotelic.ArenaEnv(continuing=value)
    with pytest.raises(ValueError, match="continuing"):
        autotelic.VectorArenaEnv(1, continuing=value)
