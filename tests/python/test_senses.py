"""Senses from Python (docs/how-to/senses.md): Run.banks and Run.prediction_banks, the tss_BANK columns,
ArenaEnv's and VectorArenaEnv's Dict observations when more than the camera is configured, the curiosity
module over several banks, and the refusals."""

import math

import numpy as np
import pytest

import autotelic
from autotelic import spaces as minimal

SONAR = {"senses": ["camera", "sonar"], "signal.fusion": "bearing"}


@pytest.fixture
def sonar_run(configs):
    return autotelic.Run(autotelic.load_config(configs / "sonar.toml", seed=2, trials=2))


def test_banks_of_a_camera_and_sonar_run_are_the_image_and_the_ring_in_0_1(sonar_run):
    for _ in range(5):
        sonar_run.step()
    banks = sonar_run.banks
    assert list(banks) == ["camera", "sonar"]
    assert banks["camera"].shape == (10, 40) and banks["camera"].dtype == np.float32
    np.testing.assert_array_equal(banks["camera"], sonar_run.image)
    assert banks["sonar"].shape == (1, 16) and banks["sonar"].dtype == np.float32
    assert np.all(banks["sonar"] >= 0.0) and np.all(banks["sonar"] <= 1.0)
    assert np.any(banks["sonar"] > 0.0)  # the wall is within range all around


def test_banks_are_read_only_live_views(sonar_run):
    sonar_run.step()
    banks = sonar_run.banks
    with pytest.raises(ValueError):
        banks["sonar"][0, 0] = 0.5
    with pytest.raises(ValueError):
        banks["camera"][0, 0] = 0.5
    before = banks["sonar"].copy()
    for _ in range(20):
        sonar_run.step()
    assert not np.array_equal(before, banks["sonar"])  # the same view shows the new S_t
    np.testing.assert_array_equal(banks["sonar"], sonar_run.banks["sonar"])


def test_a_camera_only_run_has_one_bank_the_image():
    run = autotelic.Run(autotelic.load_config(trials=1))
    run.step()
    assert list(run.banks) == ["camera"]
    np.testing.assert_array_equal(run.banks["camera"], run.image)
    assert list(run.prediction_banks) == ["camera"]
    np.testing.assert_array_equal(run.prediction_banks["camera"], run.prediction)


def test_prediction_banks_are_p_of_the_predicted_banks_only(configs):
    cfg = autotelic.load_config(configs / "sonar.toml", set={"senses": ["heading", "camera", "sonar"]}, trials=1)
    run = autotelic.Run(cfg)
    run.step()
    run.step()
    assert [n for n in run.banks] == ["heading", "camera", "sonar"]
    assert run.banks["heading"].shape == (1, 12)
    p = run.prediction_banks
    assert list(p) == ["camera", "sonar"]  # heading is input only
    assert p["camera"].shape == (10, 40) and p["sonar"].shape == (1, 16)
    np.testing.assert_array_equal(p["camera"], run.prediction)
    assert np.all((p["sonar"] > 0.0) & (p["sonar"] < 1.0))  # sigmoid outputs
    with pytest.raises(ValueError):
        p["sonar"][0, 0] = 0.0
    assert run.error_map.shape == (10, 40)


def test_the_hand_coded_tracker_with_sonar_has_banks_but_no_prediction_banks():
    run = autotelic.Run(autotelic.load_config(set={**SONAR, "run.controller": "handcoded"}, trials=1))
    run.step()
    assert list(run.banks) == ["camera", "sonar"]
    assert run.prediction_banks is None and run.prediction is None


def test_trials_gain_a_tss_column_per_predicted_bank(sonar_run):
    cols = sonar_run.run_trials(1)
    assert list(cols)[-2:] == ["tss_camera", "tss_sonar"]
    assert cols["tss_camera"].shape == (1,) and math.isfinite(cols["tss_sonar"][0])
    assert cols["tss_sonar"][0] > 0.0
    assert list(sonar_run.trials())[-2:] == ["tss_camera", "tss_sonar"]
    parsed = autotelic._core.parse_trials_csv(sonar_run.trials_csv(), "<trials.csv>")
    np.testing.assert_allclose(parsed["tss_sonar"], cols["tss_sonar"], rtol=1e-5)


def test_camera_only_trials_have_no_tss_bank_columns():
    cols = autotelic.Run(autotelic.load_config(trials=1)).run_trials(1)
    assert not [c for c in cols if c.startswith("tss_")]


def test_a_python_signal_refuses_more_than_the_camera():
    with pytest.raises(ValueError, match=r"signal: .*senses"):
        autotelic.Run(autotelic.load_config(set=SONAR), signal=lambda s, p, e: (0, 0.0))


def test_an_unknown_sense_raises_value_error_naming_senses():
    with pytest.raises(ValueError, match=r"senses.*unknown sense \"nose\""):
        autotelic.load_config(set={"senses": ["camera", "nose"]})
    with pytest.raises(ValueError, match=r"senses"):
        autotelic.ArenaEnv(autotelic.load_config(set={"senses": "camera,nose"}))


def test_a_camera_only_env_is_still_a_box():
    env = autotelic.ArenaEnv()
    assert env.observation_space.shape == (10, 40)
    obs, _ = env.reset(seed=1)
    assert isinstance(obs, np.ndarray) and obs.shape == (10, 40)


@pytest.fixture
def sonar_env():
    return autotelic.ArenaEnv(autotelic.load_config(set=SONAR), reward="prediction-error")


def test_a_camera_and_sonar_env_has_a_dict_space_of_one_box_per_sense(sonar_env):
    space = sonar_env.observation_space
    assert space.shape is None
    assert list(space.spaces) == ["camera", "sonar"]
    assert space["camera"].shape == (10, 40) and space["sonar"].shape == (1, 16)
    for box in space.spaces.values():
        assert box.dtype == np.float32 and np.all(box.low == 0.0) and np.all(box.high == 1.0)
    assert space.contains(space.sample())


def test_its_observations_are_dicts_in_the_space(sonar_env):
    obs, _ = sonar_env.reset(seed=3)
    assert set(obs) == {"camera", "sonar"} and sonar_env.observation_space.contains(obs)
    for _ in range(30):
        obs, reward, terminated, truncated, info = sonar_env.step(4)
        assert sonar_env.observation_space.contains(obs)
        assert math.isfinite(reward)
    assert info["tss"] > 0.0
    p = sonar_env.prediction
    assert p["camera"].shape == (10, 40) and p["sonar"].shape == (1, 16)
    assert not sonar_env.observation_space.contains({"camera": obs["camera"]})
    assert sonar_env.render() is None


def test_the_dict_env_is_reproducible_from_a_seed():
    def rollout():
        env = autotelic.ArenaEnv(autotelic.load_config(set=SONAR), reward="prediction-error")
        out = [env.reset(seed=11)[0]]
        rewards = []
        for k in range(40):
            obs, r, *_ = env.step(k % 9)
            out.append(obs)
            rewards.append(r)
        return out, rewards

    (a, ra), (b, rb) = rollout(), rollout()
    assert ra == rb
    for x, y in zip(a, b):
        for name in ("camera", "sonar"):
            np.testing.assert_array_equal(x[name], y[name])


def test_the_error_sense_shows_the_modules_last_error_in_minus_1_1():
    cfg = autotelic.load_config(set={"senses": ["camera", "sonar", "error", "heading"], "signal.fusion": "bearing"})
    env = autotelic.ArenaEnv(cfg, reward="prediction-error")
    space = env.observation_space
    assert list(space.spaces) == ["camera", "sonar", "error", "heading"]
    assert space["error"].shape == (1, 416) and float(space["error"].low.min()) == -1.0
    obs, _ = env.reset(seed=2)
    assert np.all(obs["error"] == 0.0)
    seen = []
    for _ in range(4):
        obs, *_ = env.step(8)
        seen.append(obs["error"].copy())
        assert space.contains(obs)
    assert np.any(seen[-1] != 0.0)  # E_(t-1) of the module once it compared


def test_a_score_env_with_sonar_has_no_module_and_a_zero_error_sense():
    env = autotelic.ArenaEnv(autotelic.load_config(set={"senses": ["camera", "error"]}), reward="score")
    obs, _ = env.reset(seed=1)
    obs, *_ = env.step(4)
    assert obs["error"].shape == (10, 40) and np.all(obs["error"] == 0.0)
    assert env.prediction is None


def test_signals_that_read_the_camera_image_alone_refuse_other_senses():
    cfg = autotelic.load_config(set=SONAR)
    for reward in ("rnd", "learning-progress"):
        with pytest.raises(ValueError, match=r"reward: \"" + reward + r"\".*senses = \[\"camera\", \"sonar\"\]"):
            autotelic.ArenaEnv(cfg, reward=reward)


def test_the_vector_env_batches_the_dict_as_arena_envs_would():
    cfg = autotelic.load_config(set=SONAR)
    vec = autotelic.VectorArenaEnv(3, cfg, reward="prediction-error", threads=2)
    assert list(vec.single_observation_space.spaces) == ["camera", "sonar"]
    assert vec.observation_space["sonar"].shape == (3, 1, 16)
    obs, _ = vec.reset(seed=5)
    singles = [autotelic.ArenaEnv(cfg, reward="prediction-error") for _ in range(3)]
    first = [e.reset(seed=5 + i)[0] for i, e in enumerate(singles)]
    for k in range(25):
        for i in range(3):
            for name in ("camera", "sonar"):
                np.testing.assert_array_equal(obs[name][i], first[i][name] if k == 0 else last[i][name])
        assert vec.observation_space.contains(obs)
        actions = np.array([k % 9, 4, 8 - k % 9])
        obs, rewards, *_ = vec.step(actions)
        last = [e.step(int(a)) for e, a in zip(singles, actions)]
        np.testing.assert_array_equal(rewards, [s[1] for s in last])
        last = [s[0] for s in last]
    vec.close()


def test_the_minimal_dict_space_samples_checks_and_seeds():
    space = minimal.Dict({"a": minimal.Box(0.0, 1.0, (2, 3)), "b": minimal.Box(-1.0, 1.0, (1, 4))}, seed=3)
    assert space.shape is None and list(space) == ["a", "b"] and len(space) == 2
    x = space.sample()
    assert space.contains(x) and x in space
    space.seed(3)
    np.testing.assert_array_equal(space.sample()["b"], x["b"])
    assert not space.contains({"a": x["a"]})
    assert not space.contains({"a": x["a"], "b": np.full((1, 4), 2.0, np.float32)})
    assert not space.contains([x["a"], x["b"]])
    assert "Dict(" in repr(space)


def test_read_run_gives_the_tss_bank_columns_of_trials_csv(configs, tmp_path):
    cfg = autotelic.load_config(configs / "sonar.toml", trials=1, set={"record.trials": ""})
    out = autotelic.run(cfg, tmp_path / "r")
    cols = autotelic.read_run(out)
    assert list(cols)[-2:] == ["tss_camera", "tss_sonar"] and cols["tss_sonar"][0] > 0.0


def test_each_bank_carries_its_senses_bounds_and_the_observation_space_keeps_them():
    cfg = autotelic.load_config(set={"senses": ["camera", "sonar", "heading", "error"], "signal.fusion": "bearing"})
    bounds = {b["name"]: (b["low"], b["high"]) for b in cfg._core.banks}
    assert bounds == {"camera": (0.0, 1.0), "sonar": (0.0, 1.0), "heading": (0.0, 1.0), "error": (-1.0, 1.0)}
    space = autotelic.ArenaEnv(cfg).observation_space
    for name, (low, high) in bounds.items():
        assert float(space[name].low.min()) == low and float(space[name].high.max()) == high, name
