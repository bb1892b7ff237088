"""The field's curiosity signals (icm, disagreement, re3, e3b, ride, episodic, count) as env rewards: each is
on the scalar route, its reward is finite and is the step's interest, a seeded reset gives the same episode
twice, and each refuses senses other than the camera by name."""

import numpy as np
import pytest

import autotelic

FIELD = ["icm", "disagreement", "re3", "e3b", "ride", "episodic", "count"]


def test_each_is_a_registered_scalar_signal():
    routes = {s["name"]: s["route"] for s in autotelic.signals()}
    for name in FIELD:
        assert routes[name] == "scalar", name


def _episode(env, seed, steps=60):
    env.reset(seed=seed)
    return [env.step(k % 9) for k in range(steps)]


@pytest.mark.parametrize("name", FIELD)
def test_its_reward_is_its_interest_and_a_seed_repeats_it(name):
    env = autotelic.ArenaEnv(reward=name)
    first = _episode(env, 3)
    rewards = np.array([r for _, r, *_ in first])
    assert np.all(np.isfinite(rewards))
    assert np.all(rewards >= 0.0)  # every one of the seven is a non-negative novelty
    for _, reward, _, _, info in first[1:]:
        assert reward == info["interest"]
    assert np.any(rewards > 0.0)
    again = _episode(env, 3)
    assert [r for _, r, *_ in again] == list(rewards)


@pytest.mark.parametrize("name", FIELD)
def test_it_refuses_senses_beside_the_camera(name):
    cfg = autotelic.load_config(set={"senses": ["camera", "sonar"]})
    with pytest.raises(ValueError, match=r"reward: \"" + name + r"\".*senses"):
        autotelic.ArenaEnv(cfg, reward=name)


def test_the_vector_env_takes_them_in_a_dict():
    venv = autotelic.VectorArenaEnv(2, reward={"icm": 1.0, "count": 0.5, "episodic": 0.1}, threads=1)
    venv.reset(seed=1)
    for k in range(30):
        _, reward, *_ = venv.step(np.array([k % 9, (k + 4) % 9]))
        assert np.all(np.isfinite(reward))
