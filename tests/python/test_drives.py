"""The mobile robot from Python (docs/how-to/drives.md): Run.step()'s drives and position, ArenaEnv and
VectorArenaEnv with a (turn, drive) action, their infos, and the drives signal as an env reward."""

import math

import numpy as np
import pytest

import autotelic

DRIVE_KEYS = {"energy", "pain", "restless", "wellbeing", "bumped", "meals", "moved_m", "x_m", "y_m"}
TOL = 1e-12


@pytest.fixture(scope="module")
def homeostasis(configs):
    return autotelic.load_config(configs / "homeostasis.toml", trials=2)


@pytest.fixture(scope="module")
def internal(configs):
    return autotelic.load_config(configs / "paper-internal.toml", trials=2)


def test_run_step_has_the_drives_for_a_mobile_robot(homeostasis):
    run = autotelic.Run(homeostasis)
    d = run.step()
    assert DRIVE_KEYS | {"drive_level"} <= set(d)
    assert {"trial", "step", "leg", "r", "tau", "motor_level", "bearing", "visible", "interest"} <= set(d)
    assert 0 <= d["drive_level"] <= 8
    assert 0.0 <= d["energy"] <= 1.0 and 0.0 <= d["pain"] <= 1.0 and 0.0 <= d["restless"] <= 1.0
    assert isinstance(d["bumped"], bool) and isinstance(d["meals"], int)
    assert (d["x_m"], d["y_m"]) == run.position


def test_run_step_has_no_drives_for_the_paper(internal):
    run = autotelic.Run(internal)
    d = run.step()
    assert not (DRIVE_KEYS | {"drive_level"}) & set(d)
    assert run.position == (0.0, 0.0)


def test_a_mobile_run_moves(homeostasis):
    run = autotelic.Run(homeostasis)
    start = run.position
    moved = 0.0
    for _ in range(200):
        moved += run.step()["moved_m"]
    assert moved > 0.0
    assert run.position != start


@pytest.fixture
def env(homeostasis):
    e = autotelic.ArenaEnv(homeostasis)
    yield e
    e.close()


def test_a_mobile_env_has_two_levels_as_its_action(env):
    space = env.action_space
    assert list(space.nvec) == [9, 9] and space.shape == (2,)
    assert space.contains(np.array([4, 8])) and not space.contains(np.array([4, 9]))
    space.seed(3)
    a = [space.sample().tolist() for _ in range(10)]
    space.seed(3)
    assert a == [space.sample().tolist() for _ in range(10)]


def test_the_paper_env_keeps_discrete_9(internal):
    e = autotelic.ArenaEnv(internal)
    assert e.action_space.n == 9
    e.reset(seed=1)
    _, _, _, _, info = e.step(4)
    assert not DRIVE_KEYS & set(info)


def test_drive_level_8_goes_forward_and_4_stays(env, homeostasis):
    env.reset(seed=4)
    scene = env._core.scene()
    x0, y0 = scene["robot_pos"]
    heading = scene["heading"]
    _, _, _, _, info = env.step([4, 8])
    assert not info["bumped"]
    step_m = homeostasis["robot.max_speed_mps"] * homeostasis["world.dt_s"]
    assert info["x_m"] - x0 == pytest.approx(step_m * math.cos(heading), abs=TOL)
    assert info["y_m"] - y0 == pytest.approx(step_m * math.sin(heading), abs=TOL)
    assert info["moved_m"] == pytest.approx(step_m, abs=TOL)
    assert env._core.scene()["robot_pos"] == (info["x_m"], info["y_m"])
    _, _, _, _, still = env.step(np.array([4, 4]))
    assert (still["x_m"], still["y_m"]) == (info["x_m"], info["y_m"])
    assert still["moved_m"] == 0.0


def test_the_info_holds_the_drives(env):
    _, info = env.reset(seed=2)
    assert DRIVE_KEYS <= set(info)
    for k in range(20):
        _, _, _, _, info = env.step([k % 9, 8])
        assert DRIVE_KEYS <= set(info)
        assert info["wellbeing"] == pytest.approx(info["energy"] - info["pain"] - info["restless"], abs=1e-9)


@pytest.mark.parametrize("action, what", [
    ([4], "shape"), ([4, 4, 4], "shape"), (4, "shape"), ([[4, 4]], "shape"),
    ([4, 9], "drive level"), ([-1, 4], "turn level"), ([4.0, 8.0], "dtype"), ("48", "str"),
    ([True, False], "dtype"), (None, "shape"), ([[4], [4, 4]], "levels"),
])
def test_a_bad_mobile_action_raises_value_error_naming_it(env, action, what):
    env.reset(seed=1)
    with pytest.raises(ValueError, match=what):
        env.step(action)


def test_render_draws_the_robot_where_it_is(homeostasis):
    e = autotelic.ArenaEnv(homeostasis, render_mode="rgb_array")
    e.reset(seed=4)
    first = e.render()
    for _ in range(30):
        e.step([4, 8])
    assert e.render().shape == first.shape
    assert not np.array_equal(e.render()[:, :200], first[:, :200])


def test_eaten_food_is_not_in_the_scene(env):
    _, info = env.reset(seed=4)
    bodies = len(env._core.scene()["bodies"])
    meals = 0
    for _ in range(360):  # steer toward food1 (bearing in degrees, counter-clockwise) until it is eaten
        bearing = info["bodies"]["food1"]["bearing"]
        turn = 2 if bearing > 3 else 6 if bearing < -3 else 4
        _, _, _, truncated, info = env.step([turn, 8])
        meals = info["meals"]
        if meals or truncated:
            break
    assert meals > 0
    assert not all(b["present"] for b in info["bodies"].values())
    assert len(env._core.scene()["bodies"]) == bodies - 1


def test_the_vector_env_with_two_levels_is_n_single_envs(homeostasis):
    n = 3
    vec = autotelic.VectorArenaEnv(n, homeostasis, reward="drives", threads=2)
    assert list(vec.single_action_space.nvec) == [9, 9]
    assert vec.action_space.shape == (n, 2)
    singles = [autotelic.ArenaEnv(homeostasis, reward="drives") for _ in range(n)]
    vec.reset(seed=10)
    for i, e in enumerate(singles):
        e.reset(seed=10 + i)
    rng = np.random.default_rng(0)
    for _ in range(100):
        actions = rng.integers(0, 9, (n, 2))
        actions[:, 1] = np.where(rng.random(n) < 0.5, 8, actions[:, 1])
        _, rewards, _, _, infos = vec.step(actions)
        for i, e in enumerate(singles):
            _, r, _, _, info = e.step(actions[i])
            assert rewards[i] == r
            for key in DRIVE_KEYS:
                assert infos[key][i] == info[key], key
                assert infos["_" + key][i]
    vec.close()


def test_the_vector_env_refuses_bad_mobile_actions(homeostasis):
    vec = autotelic.VectorArenaEnv(2, homeostasis, threads=1)
    vec.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(2, 2\)"):
        vec.step(np.array([4, 4]))
    with pytest.raises(ValueError, match="drive levels"):
        vec.step(np.array([[4, 4], [4, 9]]))
    with pytest.raises(ValueError, match="dtype"):
        vec.step(np.array([[4.0, 4.0], [4.0, 4.0]]))
    vec.close()


def test_a_drives_reward_in_the_env_follows_the_wellbeing(env, homeostasis):
    e = autotelic.ArenaEnv(homeostasis, reward="drives")
    _, info = e.reset(seed=3)
    w_prev = info["wellbeing"]
    rewards = []
    for k in range(200):
        _, r, _, _, info = e.step([k % 9, 8 if k % 4 else 4])
        if k > 0:
            assert r == pytest.approx(info["wellbeing"] - w_prev, abs=TOL)
        rewards.append(r)
        w_prev = info["wellbeing"]
    assert any(r != 0.0 for r in rewards)
