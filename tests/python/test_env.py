"""ArenaEnv against the rules of Gymnasium's env checker (gymnasium.utils.env_checker), written out so that
they hold without gymnasium too (test_gymnasium.py runs the checker itself), and the environment's own
contract."""

import math

import numpy as np
import pytest

import autotelic


@pytest.fixture
def env():
    e = autotelic.ArenaEnv()
    yield e
    e.close()


def test_observation_space_is_a_float32_box_of_the_camera_image_in_0_1(env):
    space = env.observation_space
    assert space.shape == (10, 40)
    assert space.dtype == np.float32
    assert np.all(space.low == 0.0) and np.all(space.high == 1.0)
    assert space.low.shape == space.high.shape == (10, 40)


def test_action_space_is_discrete_9(env):
    assert env.action_space.n == 9
    assert all(env.action_space.contains(a) for a in range(9))
    assert not env.action_space.contains(9) and not env.action_space.contains(-1)


def test_spaces_sample_into_themselves_and_seed(env):
    env.action_space.seed(4)
    a = [env.action_space.sample() for _ in range(20)]
    env.action_space.seed(4)
    assert a == [env.action_space.sample() for _ in range(20)]
    assert env.observation_space.contains(env.observation_space.sample())
    assert not env.observation_space.contains(np.full((10, 40), 2.0, np.float32))
    assert not env.observation_space.contains(np.zeros((40, 10), np.float32))


def test_metadata_names_the_render_modes_and_fps(env):
    assert set(env.metadata["render_modes"]) == {"rgb_array", "ansi"}
    assert env.metadata["render_fps"] == 10


def test_reset_takes_seed_and_options_and_returns_obs_and_dict(env):
    obs, info = env.reset(seed=1, options={})
    assert isinstance(info, dict)
    assert obs.dtype == np.float32
    assert env.observation_space.contains(obs)


def test_reset_with_the_same_seed_gives_the_same_obs_and_generator_state(env):
    obs1, _ = env.reset(seed=123)
    state1 = env.np_random.bit_generator.state
    unseeded1, _ = env.reset()
    obs2, _ = env.reset(seed=123)
    state2 = env.np_random.bit_generator.state
    unseeded2, _ = env.reset()
    np.testing.assert_array_equal(obs1, obs2)
    assert state1 == state2
    np.testing.assert_array_equal(unseeded1, unseeded2)


def test_another_seed_gives_another_heading(env):
    env.reset(seed=123)
    h1 = env._core.scene()["heading"]
    env.reset(seed=124)
    assert env._core.scene()["heading"] != h1


def test_step_returns_a_5_tuple_of_the_right_types(env):
    env.reset(seed=5)
    out = env.step(env.action_space.sample())
    assert isinstance(out, tuple) and len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert obs.dtype == env.observation_space.dtype and env.observation_space.contains(obs)
    assert isinstance(reward, float) and math.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict)


def test_seeded_reset_and_the_same_actions_give_the_same_results(env):
    def rollout():
        obs, _ = env.reset(seed=9)
        out = [obs]
        for k in range(300):
            o, r, te, tr, info = env.step((k * 7) % 9)
            out += [o, r, te, tr, info["bearing"]]
        return out

    a, b = rollout(), rollout()
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)


def test_step_before_reset_raises(env):
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)


def test_a_bad_action_raises_value_error(env):
    env.reset(seed=1)
    with pytest.raises(ValueError, match="action"):
        env.step(9)


def test_an_episode_is_a_trial_truncated_at_its_end_never_terminated(env):
    env.reset(seed=2)
    legs, steps = [], 0
    while True:
        _, _, terminated, truncated, info = env.step(4)
        steps += 1
        assert not terminated
        legs.append(info["leg"])
        if truncated:
            break
        assert steps < 5000
    assert legs[0] == "leftward" and legs[-1] == "rightward"
    assert info["step"] == steps


def test_score_reward_is_the_papers_score_of_the_step(env):
    env.reset(seed=3)
    for k in range(200):
        _, reward, _, _, info = env.step(k % 9)
        expect = 1 - min(1.0, abs(info["bearing"]) / 60.0) if info["visible"] else 0.0
        assert reward == pytest.approx(expect, abs=1e-12)


def test_visual_centroid_reward_is_minus_one_zero_or_one():
    env = autotelic.ArenaEnv(reward="visual-centroid")
    env.reset(seed=3)
    rewards = {env.step(k % 9)[1] for k in range(300)}
    assert rewards <= {-1.0, 0.0, 1.0} and len(rewards) > 1


def test_no_reward_is_always_zero():
    env = autotelic.ArenaEnv(reward="none")
    env.reset(seed=3)
    assert {env.step(k % 9)[1] for k in range(50)} == {0.0}


def test_a_bad_reward_or_render_mode_raises_value_error():
    with pytest.raises(ValueError, match="reward"):
        autotelic.ArenaEnv(reward="money")
    with pytest.raises(ValueError, match="render_mode"):
        autotelic.ArenaEnv(render_mode="human")


def test_info_holds_bearing_visible_leg_and_every_body(env):
    _, info = env.reset(seed=1)
    assert {"bearing", "visible", "leg", "bodies"} <= set(info)
    assert set(info["bodies"]) == {"decoy"}
    two = autotelic.ArenaEnv(autotelic.load_config(set={"stationary_decoy.enabled": True}))
    _, info = two.reset(seed=1)
    assert len(info["bodies"]) == 2


def test_render_rgb_array_is_uint8_h_w_3():
    env = autotelic.ArenaEnv(render_mode="rgb_array")
    env.reset(seed=1)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.max() > frame.min()


def test_render_ansi_is_text_with_the_camera_image():
    env = autotelic.ArenaEnv(render_mode="ansi")
    env.reset(seed=1)
    text = env.render()
    assert isinstance(text, str)
    assert len(text.splitlines()) == 1 + 2 + 10


def test_render_without_a_mode_returns_none(env):
    env.reset(seed=1)
    assert env.render() is None


def test_close_twice_is_fine(env):
    env.close()
    env.close()


def test_the_observation_is_a_copy_the_next_step_leaves_alone(env):
    obs, _ = env.reset(seed=1)
    kept = obs.copy()
    for _ in range(30):
        env.step(0)
    np.testing.assert_array_equal(obs, kept)


def test_with_camera_noise_the_same_seed_and_actions_give_the_same_observations():
    cfg = autotelic.load_config(set={"camera.noise_sigma": 0.1})

    def rollout():
        env = autotelic.ArenaEnv(cfg)
        obs = [env.reset(seed=4)[0]]
        obs += [env.step(k % 9)[0] for k in range(100)]
        return obs

    a, b = rollout(), rollout()
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    clean = autotelic.ArenaEnv().reset(seed=4)[0]
    assert not np.array_equal(a[0], clean)  # the noise is there


def test_the_default_reward_is_the_score_where_a_body_carries_the_legs(env):
    assert env.reward_kind == "score"
    assert autotelic.VectorArenaEnv(1, threads=1).reward_kind == "score"


def test_without_a_leg_body_the_default_reward_is_the_configs_signal(configs):
    cfg = autotelic.load_config(str(configs / "homeostasis.toml"))
    env = autotelic.ArenaEnv(cfg)
    assert env.reward_kind == cfg["learning.signal"] == "drives"
    env.reset(seed=1)
    rewards = [env.step([k % 9, 8])[1] for k in range(100)]
    assert any(r != 0.0 for r in rewards)
    mix = cfg.replace(set={"learning.signal": "mix"})
    assert autotelic.ArenaEnv(mix).reward_kind == {"drives": 1.0, "error-centroid": 1.0}
    assert autotelic.VectorArenaEnv(2, mix, threads=1).reward_kind == {"drives": 1.0, "error-centroid": 1.0}
    paper = autotelic.ArenaEnv()
    paper.reset(options={"config": cfg})  # a new config: the default follows it
    assert paper.reward_kind == "drives"


@pytest.mark.parametrize("reward", ["score", "external-score", {"drives": 1.0, "score": 0.5}])
def test_a_reward_the_world_cannot_give_raises_value_error_naming_it(configs, reward):
    cfg = autotelic.load_config(str(configs / "homeostasis.toml"))
    name = "score" if isinstance(reward, dict) else reward
    for make in (lambda: autotelic.ArenaEnv(cfg, reward=reward), lambda: autotelic.VectorArenaEnv(1, cfg, reward=reward)):
        with pytest.raises(ValueError, match=f'reward: "{name}" reads the score .* learning.signal "drives"'):
            make()
