"""VectorArenaEnv against Gymnasium 1.0's VectorEnv rules (written out so that they hold without gymnasium
too; test_gymnasium.py steps it through Gymnasium's own vector wrappers), any signal as a reward for either
env, and the curiosity module's life."""

import math
import threading
import time

import numpy as np
import pytest

import autotelic

N = 3


@pytest.fixture
def venv():
    v = autotelic.VectorArenaEnv(N)
    yield v
    v.close()


def test_spaces_are_arena_envs_and_batched(venv):
    assert venv.num_envs == N
    assert venv.single_observation_space.shape == (10, 40)
    assert venv.single_observation_space.dtype == np.float32
    assert venv.single_action_space.n == 9
    assert venv.observation_space.shape == (N, 10, 40)
    assert list(venv.action_space.nvec) == [9] * N
    assert venv.action_space.contains(venv.action_space.sample())
    assert str(venv.metadata["autoreset_mode"]).lower().endswith("next_step")


def test_reset_and_step_give_arrays_of_the_right_shapes_and_dtypes(venv):
    obs, infos = venv.reset(seed=1)
    assert obs.shape == (N, 10, 40) and obs.dtype == np.float32
    obs, rewards, terms, truncs, infos = venv.step(np.array([0, 4, 8]))
    assert obs.shape == (N, 10, 40) and obs.dtype == np.float32
    assert rewards.shape == (N,) and rewards.dtype == np.float64
    assert terms.shape == truncs.shape == (N,) and terms.dtype == truncs.dtype == np.bool_
    for key in ("bearing", "visible", "leg", "step", "interest", "tss", "bodies"):
        assert key in infos and infos["_" + key].shape == (N,) and infos["_" + key].all()
    for key in ("bearing", "visible", "leg", "step", "interest", "tss"):
        assert infos[key].shape == (N,)
    assert set(infos["bodies"]) == {"decoy", "_decoy"}
    assert infos["bodies"]["decoy"]["bearing"].shape == (N,)


def test_the_same_seed_gives_the_same_batch():
    a, b = autotelic.VectorArenaEnv(N, threads=1), autotelic.VectorArenaEnv(N, threads=2)
    oa, _ = a.reset(seed=5)
    ob, _ = b.reset(seed=5)
    np.testing.assert_array_equal(oa, ob)
    rng = np.random.default_rng(0)
    for _ in range(50):
        act = rng.integers(0, 9, N)
        ra, rb = a.step(act), b.step(act)
        np.testing.assert_array_equal(ra[0], rb[0])
        np.testing.assert_array_equal(ra[1], rb[1])


def _same_info(single, infos, i):
    """ArenaEnv's info against env i of a vector env's infos."""
    for key in ("bearing", "visible", "leg", "step", "interest", "tss"):
        assert single[key] == infos[key][i], key
    for name, body in single["bodies"].items():
        for key in ("bearing", "visible", "present"):
            assert body[key] == infos["bodies"][name][key][i], (name, key)
    if "measures" in single:
        assert infos["_measures"][i]
        for key, value in single["measures"].items():  # NaN where trials.csv has an empty field
            other = infos["measures"][key][i]
            assert value == other or (math.isnan(value) and math.isnan(other)), key
    else:
        assert "measures" not in infos or not infos["_measures"][i]


@pytest.mark.parametrize("reward", ["score", "prediction-error"])
def test_env_i_is_arena_env_seeded_s_plus_i_over_1000_random_actions_and_autoresets(reward):
    seed, steps = 40, 1000
    venv = autotelic.VectorArenaEnv(N, reward=reward, threads=2)
    singles = [autotelic.ArenaEnv(reward=reward) for _ in range(N)]
    obs, infos = venv.reset(seed=seed)
    for i, env in enumerate(singles):
        o, info = env.reset(seed=seed + i)
        np.testing.assert_array_equal(o, obs[i])
        _same_info(info, infos, i)
    rng = np.random.default_rng(1)
    ended = [False] * N
    resets = 0
    for _ in range(steps):
        act = rng.integers(0, 9, N)
        obs, rewards, terms, truncs, infos = venv.step(act)
        for i, env in enumerate(singles):
            if ended[i]:  # next-step autoreset: ArenaEnv's own unseeded reset
                o, info = env.reset()
                r, term, trunc = 0.0, False, False
                resets += 1
            else:
                o, r, term, trunc, info = env.step(int(act[i]))
            np.testing.assert_array_equal(o, obs[i])
            assert (r, term, trunc) == (rewards[i], terms[i], truncs[i])
            _same_info(info, infos, i)
            ended[i] = term or trunc
    assert resets >= N  # every env went through an autoreset (a trial is a few hundred steps)


def test_an_ended_env_is_reset_by_the_next_step_with_reward_0_and_no_flags(venv):
    venv.reset(seed=2)
    truncs = np.zeros(N, bool)
    while not truncs.any():
        _, _, _, truncs, infos = venv.step(np.full(N, 4))
    i = int(np.flatnonzero(truncs)[0])
    assert infos["_measures"][i] and infos["measures"]["l"][i] > 0
    obs, rewards, terms, truncs2, infos = venv.step(np.full(N, 4))
    assert rewards[i] == 0.0 and not terms[i] and not truncs2[i]
    assert infos["step"][i] == 0 and ("measures" not in infos or not infos["_measures"][i])


def test_the_action_of_an_autoresetting_env_is_ignored():
    results = []
    for action in (0, 8):
        venv = autotelic.VectorArenaEnv(1)
        venv.reset(seed=3)
        truncated = False
        while not truncated:
            truncated = venv.step(np.array([4]))[3][0]
        results.append(venv.step(np.array([action])))  # the reset
    np.testing.assert_array_equal(results[0][0], results[1][0])


def test_step_before_reset_raises(venv):
    with pytest.raises(RuntimeError, match="reset"):
        venv.step(np.zeros(N, int))


@pytest.mark.parametrize("actions, match", [
    (np.zeros(N + 1, int), r"shape \(3,\)"), (np.zeros((N, 1), int), "shape"), (np.full(N, 1.5), "integer"),
    (np.array([0, 9, 0]), "0..8"), (np.array([-1, 0, 0]), "0..8"), ([True, False, True], "integer")])
def test_a_bad_action_raises_value_error(venv, actions, match):
    venv.reset(seed=1)
    with pytest.raises(ValueError, match=match):
        venv.step(actions)


def test_a_list_of_ints_is_an_action(venv):
    venv.reset(seed=1)
    assert venv.step([0, 4, 8])[0].shape == (N, 10, 40)


@pytest.mark.parametrize("kwargs, error", [
    ({"num_envs": 0}, ValueError), ({"num_envs": 2.0}, TypeError), ({"num_envs": 2, "threads": -1}, ValueError),
    ({"num_envs": 2, "reward": "curiosity"}, ValueError), ({"num_envs": 2, "reward": 3}, TypeError),
    ({"num_envs": 2, "reward": {"score": "1"}}, TypeError), ({"num_envs": 2, "render_mode": "human"}, ValueError)])
def test_bad_arguments_raise(kwargs, error):
    with pytest.raises(error):
        autotelic.VectorArenaEnv(**kwargs)


def test_a_seed_list_seeds_each_env_and_a_wrong_length_raises(venv):
    obs, _ = venv.reset(seed=[7, 8, 9])
    single, _ = autotelic.ArenaEnv().reset(seed=8)
    np.testing.assert_array_equal(obs[1], single)
    with pytest.raises(ValueError, match="3 seeds"):
        venv.reset(seed=[1, 2])
    with pytest.raises(TypeError):
        venv.reset(seed="1")


def test_close_twice_is_fine_and_a_closed_env_refuses_to_step(venv):
    venv.reset(seed=1)
    venv.close()
    venv.close()
    with pytest.raises(RuntimeError, match="closed"):
        venv.step(np.zeros(N, int))


def test_threads_default_to_the_cores_never_more_than_the_envs():
    import os

    assert autotelic.VectorArenaEnv(8).threads == min(os.cpu_count(), 8)
    assert autotelic.VectorArenaEnv(1).threads == 1
    assert autotelic.VectorArenaEnv(1, threads=4).threads == 1
    assert autotelic.VectorArenaEnv(8, threads=2).threads == 2


def test_render_rgb_array_draws_env_0():
    venv = autotelic.VectorArenaEnv(2, render_mode="rgb_array")
    venv.reset(seed=1)
    frame = venv.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3


SIGNALS = [s["name"] for s in autotelic.signals() if s["route"] != "mix"]  # a reward mixes its own parts


def test_a_mix_is_not_a_reward_part():
    with pytest.raises(ValueError, match='"mix" is not a reward part'):
        autotelic.VectorArenaEnv(2, reward="mix")


@pytest.mark.parametrize("reward", ["score", "none"] + SIGNALS)
def test_every_reward_name_gives_finite_rewards(reward):
    venv = autotelic.VectorArenaEnv(2, reward=reward)
    venv.reset(seed=1)
    rng = np.random.default_rng(2)
    rewards = np.array([venv.step(rng.integers(0, 9, 2))[1] for _ in range(120)])
    assert np.isfinite(rewards).all()
    if reward == "none":
        assert (rewards == 0).all()


def test_a_dict_reward_sums_its_weighted_parts():
    parts = {"score": 1.0, "prediction-error": 0.5, "rnd": -2.0}
    summed = autotelic.ArenaEnv(reward=parts)
    alone = {name: autotelic.ArenaEnv(reward=name) for name in parts}
    summed.reset(seed=4)
    for env in alone.values():
        env.reset(seed=4)
    for k in range(150):
        r = summed.step(k % 9)[1]
        expected = sum(w * alone[name].step(k % 9)[1] for name, w in parts.items())
        assert r == pytest.approx(expected, rel=1e-12, abs=1e-12)


def test_prediction_errors_reward_is_the_squared_error_of_the_modules_prediction():
    env = autotelic.ArenaEnv(reward="prediction-error")
    env.reset(seed=6)
    compared = 0
    for k in range(100):
        obs, r, _, _, info = env.step(k % 9)
        if info["tss"] == 0.0:  # a leg's first transition compares nothing
            continue
        compared += 1
        p = env.prediction
        expected = float(((obs.astype(np.float64) - p) ** 2).sum())
        assert r == pytest.approx(expected, rel=1e-9)
        assert info["tss"] == pytest.approx(expected, rel=1e-9)
    assert compared > 90


def _drawn_seed(seed, k=1):
    """The run seed the k-th unseeded reset after reset(seed=seed) draws (from the env's generator)."""
    generator = np.random.default_rng(seed)
    return [int(generator.integers(0, 2**63)) for _ in range(k)][-1]


def test_the_module_persists_across_an_unseeded_reset_and_reset_curiosity_clears_it():
    def rewards(env, n=30):
        return [env.step(k % 9)[1] for k in range(n)]

    used, fresh = autotelic.ArenaEnv(reward="prediction-error"), autotelic.ArenaEnv(reward="prediction-error")
    used.reset(seed=8)
    fresh.reset(seed=8)
    assert rewards(used) == rewards(fresh)
    used.reset()  # the module learnt from the first episode's 30 steps, and keeps it
    fresh.reset(seed=8)
    fresh.reset()  # the same world seed, a module that learnt nothing
    assert rewards(used) != rewards(fresh)
    used.reset()
    used.reset_curiosity()  # made again from the last reset's seed
    again = autotelic.ArenaEnv(reward="prediction-error")
    again.reset(seed=_drawn_seed(8, 2))
    assert rewards(used) == rewards(again)


def test_vector_reset_curiosity_clears_one_env_or_all():
    venv = autotelic.VectorArenaEnv(2, reward="prediction-error")

    def rewards():
        return np.array([venv.step(np.array([k % 9, k % 9]))[1] for k in range(20)])

    venv.reset(seed=[8, 8])
    first = rewards()
    np.testing.assert_array_equal(first[:, 0], first[:, 1])
    venv.reset()  # both envs draw the same world seed; both modules keep what they learnt
    venv.reset_curiosity(0)
    second = rewards()
    assert (second[:, 0] != second[:, 1]).any()
    single = autotelic.ArenaEnv(reward="prediction-error")
    single.reset(seed=_drawn_seed(8))
    np.testing.assert_array_equal(second[:, 0], [single.step(k % 9)[1] for k in range(20)])
    venv.reset()
    venv.reset_curiosity()
    third = rewards()
    np.testing.assert_array_equal(third[:, 0], third[:, 1])
    assert venv.prediction(0).shape == (10, 40)


def test_info_has_interest_and_tss_and_measures_at_the_end():
    env = autotelic.ArenaEnv(reward="error-centroid")
    env.reset(seed=1)
    total, truncated, k = 0.0, False, 0
    while not truncated:
        _, r, _, truncated, info = env.step(k % 9)
        total += r
        k += 1
        assert info["interest"] >= 0 and info["tss"] >= 0
    m = info["measures"]
    assert m["l"] == k and m["r"] == pytest.approx(total)
    # r and l, then the episode's trials.csv row as a C++ run of the world has it (its trial aside)
    assert list(m) == ["r", "l"] + [c for c in autotelic._core.agent_world_columns(env.config._core) if c != "trial"]
    assert {"score", "visible", "attention_decoy", "interest_mean", "tss"} <= set(m)
    assert m["steps"] == k and m["tss"] > 0 and m["interest_mean"] >= 0
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)


@pytest.mark.parametrize("action, error", [(1.5, TypeError), (True, TypeError), ("1", TypeError), (9, ValueError),
                                           (-1, ValueError)])
def test_arena_env_refuses_a_non_integer_or_out_of_range_action(action, error):
    env = autotelic.ArenaEnv()
    env.reset(seed=1)
    with pytest.raises(error):
        env.step(action)
    env.step(np.int64(3))  # numpy integers are actions


def test_another_python_thread_progresses_during_step():
    """The GIL is released while the batch steps: a ticking thread, which sleeps between ticks, ticks inside
    step calls. With the switch interval at 10 s no forced switch happens, so were the GIL held through a step
    no tick could fall between the step's start and its end."""
    import sys

    n = 256
    venv = autotelic.VectorArenaEnv(n, reward={"prediction-error": 1.0, "rnd": 1.0}, threads=1)
    venv.reset(seed=1)
    ticks, stop = [], threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.0002)

    old = sys.getswitchinterval()
    sys.setswitchinterval(10.0)
    thread = threading.Thread(target=ticker)
    thread.start()
    try:
        time.sleep(0.01)
        inside = 0
        for _ in range(20):
            t0 = time.perf_counter()
            venv.step(np.zeros(n, int))
            t1 = time.perf_counter()
            inside += any(t0 < t < t1 for t in ticks[-100:])
    finally:
        stop.set()
        thread.join()
        sys.setswitchinterval(old)
    assert inside >= 5, f"a tick fell inside {inside} of 20 steps"
