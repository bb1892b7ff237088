"""ArenaEnv and VectorArenaEnv against the real Gymnasium: its env checker on every world and reward kind, its
vector wrappers, and its autoreset enum. The `gym` fixture (conftest.py) skips these only where there is no
Gymnasium at all; scripts/test_python hands them a Gymnasium source tree where pip installed none."""

import warnings

import numpy as np
import pytest

import autotelic

# (id, config, env kwargs): the paper's world, sonar, the mobile robot, and each reward kind.
CHECKED = [
    ("paper-score", "paper-internal.toml", {"reward": "score"}),
    ("paper-map-route", "paper-internal.toml", {"reward": "error-centroid"}),
    ("paper-scalar-route", "paper-internal.toml", {"reward": "prediction-error"}),
    ("paper-dict", "paper-internal.toml", {"reward": {"score": 1.0, "rnd": 0.1, "visual-centroid": 0.5}}),
    ("paper-interest-std", "paper-internal.toml", {"reward": "prediction-error", "reward_scale": "interest-std"}),
    ("paper-return-std", "paper-internal.toml", {"reward": "score", "reward_scale": "return-std"}),
    ("sonar", "sonar.toml", {"reward": "prediction-error"}),
    ("mobile-drives", "homeostasis.toml", {"reward": "drives"}),
    ("mobile-dict", "homeostasis.toml", {"reward": {"drives": 1.0, "error-centroid": 1.0}}),
]


def _make_checked(gym, configs, name, config, kwargs, render_mode="rgb_array"):
    """An ArenaEnv made through gymnasium.make, so that it has a spec (check_env then also compares the
    observations of seeded resets and makes it in every render mode), unwrapped for check_env."""
    env_id = f"autotelic-test/{name}-v0"
    if env_id not in gym.registry:
        gym.register(env_id, entry_point=autotelic.ArenaEnv,
                     kwargs={"config": autotelic.load_config(str(configs / config)), **kwargs},
                     disable_env_checker=True, order_enforce=False)
    return gym.make(env_id, render_mode=render_mode).unwrapped


@pytest.mark.parametrize("name,config,kwargs", CHECKED, ids=[c[0] for c in CHECKED])
def test_check_env_passes_without_a_warning(gym, configs, name, config, kwargs):
    from gymnasium.utils.env_checker import check_env  # noqa: PLC0415

    env = _make_checked(gym, configs, name, config, kwargs)
    assert isinstance(env, gym.Env) and env.spec is not None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env)
    assert [str(w.message) for w in caught] == []


def test_the_envs_are_gymnasiums_classes_with_gymnasiums_spaces(gym, configs):
    env = autotelic.ArenaEnv()
    assert isinstance(env, gym.Env)
    assert isinstance(env.observation_space, gym.spaces.Box) and isinstance(env.action_space, gym.spaces.Discrete)
    sonar = autotelic.ArenaEnv(autotelic.load_config(str(configs / "sonar.toml")), reward="prediction-error")
    assert isinstance(sonar.observation_space, gym.spaces.Dict)
    assert list(sonar.observation_space.keys()) == ["camera", "sonar"]
    mobile = autotelic.ArenaEnv(autotelic.load_config(str(configs / "homeostasis.toml")), reward="drives")
    assert isinstance(mobile.action_space, gym.spaces.MultiDiscrete)
    venv = autotelic.VectorArenaEnv(2, threads=1)
    assert isinstance(venv, gym.vector.VectorEnv)
    assert isinstance(venv.single_action_space, gym.spaces.Discrete)
    assert venv.action_space == gym.vector.utils.batch_space(venv.single_action_space, 2)
    assert venv.observation_space == gym.vector.utils.batch_space(venv.single_observation_space, 2)


def test_autoreset_mode_is_gymnasiums_enum_where_it_has_one(gym):
    mode = autotelic.VectorArenaEnv.metadata["autoreset_mode"]
    if hasattr(gym.vector, "AutoresetMode"):  # 1.1 and later
        assert mode is gym.vector.AutoresetMode.NEXT_STEP
    else:  # 1.0 names the mode in a string
        assert mode == "next_step"


def _episode_ends(venv, seed=3, steps=800):
    """Steps `venv` (any wrapper of a VectorArenaEnv) with random actions until every env ended an episode;
    every step's (rewards, infos)."""
    venv.action_space.seed(seed)
    venv.reset(seed=seed)
    out, ended = [], np.zeros(venv.num_envs, bool)
    for _ in range(steps):
        _, rewards, terminations, truncations, infos = venv.step(venv.action_space.sample())
        assert not terminations.any()
        out.append((rewards, infos))
        ended |= truncations
        if ended.all():
            break
    assert ended.all()
    return out


def test_record_episode_statistics_counts_the_envs_episodes(gym):
    from gymnasium.wrappers.vector import RecordEpisodeStatistics  # noqa: PLC0415

    venv = RecordEpisodeStatistics(autotelic.VectorArenaEnv(3, reward="score", threads=1))
    seen = 0
    for _, infos in _episode_ends(venv):
        if "episode" not in infos:
            continue
        done = infos["_episode"]
        np.testing.assert_array_equal(done, infos["_measures"])
        np.testing.assert_allclose(infos["episode"]["r"][done], infos["measures"]["r"][done], rtol=1e-12)
        np.testing.assert_array_equal(infos["episode"]["l"][done], infos["measures"]["l"][done])
        seen += int(done.sum())
    assert seen >= 3 and len(venv.return_queue) == seen


def test_normalize_reward_and_observation_wrap_the_vector_env(gym):
    from gymnasium.wrappers.vector import NormalizeObservation, NormalizeReward  # noqa: PLC0415

    venv = NormalizeObservation(NormalizeReward(autotelic.VectorArenaEnv(2, reward="prediction-error",
                                                                        threads=1)))
    venv.reset(seed=1)
    venv.action_space.seed(1)
    for _ in range(50):
        obs, rewards, _, _, _ = venv.step(venv.action_space.sample())
        assert obs.shape == (2, 10, 40) and np.isfinite(obs).all() and np.isfinite(rewards).all()
    assert venv.obs_rms.count > 50 and venv.env.return_rms.count > 50
    assert venv.obs_rms.mean.shape == (10, 40)


def test_flatten_observation_makes_the_sonar_dict_one_vector(gym, configs):
    from gymnasium.wrappers.vector import FlattenObservation  # noqa: PLC0415

    cfg = autotelic.load_config(str(configs / "sonar.toml"))
    plain = autotelic.VectorArenaEnv(2, cfg, reward="prediction-error", threads=1)
    flat = FlattenObservation(autotelic.VectorArenaEnv(2, cfg, reward="prediction-error", threads=1))
    assert flat.single_observation_space.shape == (10 * 40 + 16,)
    obs, _ = plain.reset(seed=4)
    flat_obs, _ = flat.reset(seed=4)
    expect = np.concatenate([obs["camera"].reshape(2, -1), obs["sonar"].reshape(2, -1)], axis=1)
    np.testing.assert_array_equal(flat_obs, expect)
    for k in range(30):
        obs = plain.step(np.array([k % 9, (k * 5) % 9]))[0]
        flat_obs = flat.step(np.array([k % 9, (k * 5) % 9]))[0]
        assert flat.observation_space.contains(flat_obs)
        np.testing.assert_array_equal(
            flat_obs, np.concatenate([obs["camera"].reshape(2, -1), obs["sonar"].reshape(2, -1)], axis=1))


def test_the_mobile_robots_vector_env_steps_through_record_episode_statistics(gym, configs):
    from gymnasium.wrappers.vector import RecordEpisodeStatistics  # noqa: PLC0415

    cfg = autotelic.load_config(str(configs / "homeostasis.toml"), set={"run.trial_steps": 40})
    venv = RecordEpisodeStatistics(autotelic.VectorArenaEnv(2, cfg, reward="drives", threads=1))
    assert venv.single_action_space == gym.spaces.MultiDiscrete([9, 9])
    episodes = [infos for _, infos in _episode_ends(venv, steps=100) if "episode" in infos]
    assert episodes and all((e["episode"]["l"][e["_episode"]] == 40).all() for e in episodes)


def test_the_registered_id_makes_an_arena_env_that_passes_check_env(gym, configs):
    from gymnasium.utils.env_checker import check_env  # noqa: PLC0415

    env = gym.make("autotelic/Arena-v0", config=str(configs / "homeostasis.toml"), reward="drives")
    assert isinstance(env.unwrapped, autotelic.ArenaEnv)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped, skip_render_check=True)
    assert [str(w.message) for w in caught] == []
