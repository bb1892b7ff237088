"""The seeded-reset rule, for every reward kind: `reset(seed=s)` makes the curiosity module new from seed s
(its weights, its signals' state and the reward's scaling), so two resets with one seed give equal episodes
however much the env learnt between them; `reset()` without a seed, and a vector env's autoreset, keep it
learning. For ArenaEnv and VectorArenaEnv."""

import numpy as np
import pytest

import autotelic

STEPS = 120

# (id, config file, env kwargs): the score, a map-route and a scalar-route signal, a dict, the drives, and
# both scalings.
KINDS = [
    ("score", "paper-internal.toml", {"reward": "score"}),
    ("map-route", "paper-internal.toml", {"reward": "error-centroid"}),
    ("scalar-route", "paper-internal.toml", {"reward": "prediction-error"}),
    ("dict", "paper-internal.toml", {"reward": {"score": 1.0, "rnd": -0.5, "visual-centroid": 0.25}}),
    ("drives", "homeostasis.toml", {"reward": "drives"}),
    ("interest-std", "paper-internal.toml", {"reward": "prediction-error", "reward_scale": "interest-std"}),
    ("return-std", "paper-internal.toml", {"reward": "score", "reward_scale": "return-std"}),
]
IDS = [k[0] for k in KINDS]
# The kinds whose reward has a state that learns (the plain score has none).
LEARNING = [k for k in KINDS if k[0] != "score"]


def _equal(a, b) -> bool:
    """Exact equality of nested episodes: dicts, lists, tuples, arrays and scalars."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_equal(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and a.dtype == b.dtype and bool(np.array_equal(a, b))
    return a == b


def _action(env, k):
    return np.array([k % 9, (k * 5 + 3) % 9]) if env._core.mobile else k % 9


def _episode(env, seed=None, steps=STEPS):
    """reset(seed=seed) and `steps` fixed actions: [obs, info, (obs, reward, terminated, truncated, info)...]."""
    obs, info = env.reset(seed=seed)
    out = [obs, info]
    for k in range(steps):
        out.append(env.step(_action(env, k)))
    return out


def _rewards_and_tss(episode):
    return [(step[1], step[4]["tss"], step[4]["interest"]) for step in episode[2:]]


def _env(configs, config, kwargs):
    return autotelic.ArenaEnv(autotelic.load_config(str(configs / config)), **kwargs)


@pytest.mark.parametrize("name,config,kwargs", KINDS, ids=IDS)
def test_two_resets_with_one_seed_give_equal_episodes(configs, name, config, kwargs):
    env = _env(configs, config, kwargs)
    first = _episode(env, seed=7)
    _episode(env)  # an unseeded episode: the module learns on
    assert _equal(_episode(env, seed=7), first)
    assert _equal(_episode(_env(configs, config, kwargs), seed=7), first)  # a fresh env's


@pytest.mark.parametrize("name,config,kwargs", LEARNING, ids=[k[0] for k in LEARNING])
def test_an_unseeded_reset_after_training_does_not_restart_the_module(configs, name, config, kwargs):
    trained, untrained = _env(configs, config, kwargs), _env(configs, config, kwargs)
    _episode(trained, seed=7)
    untrained.reset(seed=7)
    # Both draw the same world seed from generators seeded 7; only what the module learnt differs.
    after = _episode(trained)
    fresh = _episode(untrained)
    np.testing.assert_array_equal(after[0]["camera"] if isinstance(after[0], dict) else after[0],
                                  fresh[0]["camera"] if isinstance(fresh[0], dict) else fresh[0])
    assert _rewards_and_tss(after) != _rewards_and_tss(fresh)


def test_the_plain_score_has_nothing_to_restart(configs):
    trained, untrained = _env(configs, "paper-internal.toml", {}), _env(configs, "paper-internal.toml", {})
    _episode(trained, seed=7)
    untrained.reset(seed=7)
    assert _equal(_episode(trained), _episode(untrained))


def _vector_episode(venv, seed=None, steps=STEPS):
    obs, infos = venv.reset(seed=seed)
    out = [obs, infos]
    for k in range(steps):
        if venv._core.mobile:
            actions = np.array([[k % 9, (k * 5 + 3) % 9]] * venv.num_envs)
        else:
            actions = np.full(venv.num_envs, k % 9)
        out.append(venv.step(actions))
    return out


def _venv(configs, config, kwargs, n=2):
    return autotelic.VectorArenaEnv(n, autotelic.load_config(str(configs / config)), threads=2, **kwargs)


@pytest.mark.parametrize("name,config,kwargs", KINDS, ids=IDS)
def test_two_vector_resets_with_one_seed_give_equal_episodes(configs, name, config, kwargs):
    venv = _venv(configs, config, kwargs)
    first = _vector_episode(venv, seed=7)
    _vector_episode(venv)
    assert _equal(_vector_episode(venv, seed=7), first)
    assert _equal(_vector_episode(venv, seed=[7, 8]), first)  # a list of the same seeds alike


@pytest.mark.parametrize("name,config,kwargs", LEARNING, ids=[k[0] for k in LEARNING])
def test_a_vector_env_left_unseeded_in_a_seed_list_keeps_learning(configs, name, config, kwargs):
    trained, untrained = _venv(configs, config, kwargs), _venv(configs, config, kwargs)
    _vector_episode(trained, seed=[7, 7])
    untrained.reset(seed=[7, 7])
    # Env 0 restarts from seed 7; env 1 draws the same world seed in both, and only its module differs.
    after = _vector_episode(trained, seed=[7, None])
    fresh = _vector_episode(untrained, seed=[7, None])
    np.testing.assert_array_equal(after[0], fresh[0])
    rewards = np.array([step[1] for step in after[2:]]), np.array([step[1] for step in fresh[2:]])
    tss = np.array([step[4]["tss"] for step in after[2:]]), np.array([step[4]["tss"] for step in fresh[2:]])
    np.testing.assert_array_equal(rewards[0][:, 0], rewards[1][:, 0])
    np.testing.assert_array_equal(tss[0][:, 0], tss[1][:, 0])
    assert (rewards[0][:, 1] != rewards[1][:, 1]).any() or (tss[0][:, 1] != tss[1][:, 1]).any()


def test_an_autoreset_keeps_the_module_learning():
    """After a seeded reset, env 0 of a vector env runs its episode to the end and is autoreset; its next
    episode is what an ArenaEnv gives after an unseeded reset (the module kept), not a fresh module's."""
    venv = autotelic.VectorArenaEnv(1, reward="prediction-error", threads=1)
    single = autotelic.ArenaEnv(reward="prediction-error")
    venv.reset(seed=5)
    single.reset(seed=5)
    k = 0
    while True:
        truncated = venv.step(np.array([k % 9]))[3][0]
        single.step(k % 9)
        k += 1
        if truncated:
            break
    obs = venv.step(np.array([0]))[0]  # the autoreset
    single_obs, _ = single.reset()
    np.testing.assert_array_equal(obs[0], single_obs)
    kept = [(venv.step(np.array([j % 9]))[1][0], single.step(j % 9)[1]) for j in range(STEPS)]
    assert all(a == b for a, b in kept)
    fresh = autotelic.ArenaEnv(reward="prediction-error")
    fresh.reset(seed=5)
    fresh.reset()  # the same world seed, a module that learnt nothing
    assert [fresh.step(j % 9)[1] for j in range(STEPS)] != [b for _, b in kept]
