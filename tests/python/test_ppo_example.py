"""examples/ppo_arena.py: PPO on VectorArenaEnv trains for a few thousand steps and writes sound episode rows."""

import csv
import json
import math
import pathlib
import runpy
import subprocess

import numpy as np
import pytest

pytest.importorskip("torch")
autotelic = pytest.importorskip("autotelic")

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "ppo_arena.py"
FIXED = ["global_step", "wall_s", "env", "episode_return", "length", "score", "visible"]
NUM_ENVS, TOTAL_STEPS = 4, 4096  # 1024 steps per env: two or more trials each


@pytest.fixture(scope="module")
def ppo():
    return runpy.run_path(str(EXAMPLE), run_name="example")


def test_training_writes_one_sound_row_per_episode(ppo, tmp_path, capsys):
    out, png = tmp_path / "ppo.csv", tmp_path / "ppo.png"
    rows = ppo["main"](["--seed", "1", "--num-envs", str(NUM_ENVS), "--total-steps", str(TOTAL_STEPS),
                        "--out", str(out), "--plot", str(png)])
    bodies = autotelic.VectorArenaEnv(1).body_names
    with open(out, newline="") as f:
        reader = csv.DictReader(f)
        header, written = reader.fieldnames, list(reader)
    assert header == FIXED + [f"attention_{b}" for b in bodies]
    assert len(written) == len(rows) >= NUM_ENVS
    for row in written:
        values = {k: float(v) for k, v in row.items()}
        assert all(math.isfinite(v) for v in values.values()), row
        assert 0 < values["global_step"] <= TOTAL_STEPS and values["wall_s"] >= 0
        assert int(values["env"]) in range(NUM_ENVS)
        assert 0 < values["length"] <= TOTAL_STEPS // NUM_ENVS
        assert 0 <= values["episode_return"] <= values["length"]  # "score": 0..1 per step
        for key in ["score", "visible"] + [f"attention_{b}" for b in bodies]:
            assert 0 <= values[key] <= 1, (key, row)
    steps = [float(r["global_step"]) for r in written]
    assert steps == sorted(steps)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    printed = capsys.readouterr().out
    assert "update 1/" in printed and "first reached 0.8" in printed
    assert "time: env step " in printed and "GAE and update " in printed


def test_same_seed_gives_same_episodes(ppo):
    flags = ["--seed", "3", "--num-envs", "2", "--num-steps", "64", "--total-steps", "1536", "--quiet"]
    first, second = ppo["main"](flags), ppo["main"](flags)
    assert len(first) >= 2
    strip = lambda rows: [{k: v for k, v in r.items() if k != "wall_s"} for r in rows]  # noqa: E731
    assert strip(first) == strip(second)


def test_reward_takes_a_name_or_a_weighted_mix(ppo):
    assert ppo["parse_args"]([]).reward == "score"
    assert ppo["parse_args"](["--reward", "rnd"]).reward == "rnd"
    mix = ppo["parse_args"](["--reward", "prediction-error=1,score=0.5"]).reward
    assert mix == {"prediction-error": 1.0, "score": 0.5}


@pytest.mark.parametrize("bad", ["rnd=", "=1", "rnd=x", "rnd=1,score"])
def test_a_malformed_mix_is_refused(ppo, bad, capsys):
    with pytest.raises(SystemExit) as exit:
        ppo["parse_args"](["--reward", bad])
    assert exit.value.code == 2
    assert "--reward" in capsys.readouterr().err


DRIVES = ["energy_mean", "energy_min", "starving", "bumps", "meals", "distance_m", "restless_mean"]
HOMEOSTASIS = str(EXAMPLE.parents[1] / "configs" / "homeostasis.toml")
SONAR = str(EXAMPLE.parents[1] / "configs" / "sonar.toml")


def read_csv(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def test_one_head_per_motor_group_summed(ppo):
    torch = pytest.importorskip("torch")
    torch.manual_seed(0)
    agent = ppo["Agent"](7, [9, 9], 16)
    x = torch.rand(5, 7)
    action, logprob, entropy, value = agent.get_action_and_value(x)
    assert action.shape == (5, 2) and logprob.shape == entropy.shape == (5,) and value.shape == (5, 1)
    assert int(action.min()) >= 0 and int(action.max()) <= 8
    logits = agent.actor(x)
    assert logits.shape == (5, 18)
    turn, drive = torch.log_softmax(logits[:, :9], 1), torch.log_softmax(logits[:, 9:], 1)
    expected = turn.gather(1, action[:, :1]).flatten() + drive.gather(1, action[:, 1:]).flatten()
    assert torch.allclose(logprob, expected, atol=1e-6)
    # Near-uniform heads at init (the actor's last layer has gain 0.01): entropy about 2 ln 9.
    assert torch.allclose(entropy, torch.full((5,), 2 * math.log(9)), atol=1e-3)
    _, again, _, _ = agent.get_action_and_value(x, action)
    assert torch.equal(again, logprob)


def test_the_rollouts_act_draws_what_get_action_and_value_draws(ppo):
    torch = pytest.importorskip("torch")
    torch.manual_seed(0)
    agent = ppo["Agent"](7, [9, 9], 16)
    x = torch.rand(5, 7)
    torch.manual_seed(1)
    action, logprob, _, value = agent.get_action_and_value(x)
    torch.manual_seed(1)
    with torch.inference_mode():
        again, again_logprob, again_value = agent.act(x)
    assert torch.equal(action, again) and torch.equal(logprob, again_logprob) and torch.equal(value, again_value)


def test_a_dict_observation_is_flattened_in_the_order_of_its_banks(ppo):
    np = pytest.importorskip("numpy")
    obs = {"camera": np.zeros((2, 10, 40), np.float32), "sonar": np.ones((2, 1, 16), np.float32)}
    x = ppo["flatten"](obs, ["camera", "sonar"], 2)
    assert tuple(x.shape) == (2, 416)
    assert float(x[:, :400].sum()) == 0 and float(x[:, 400:].sum()) == 32


def test_a_mobile_robot_with_drives_trains_with_the_cpp_learners_settings(ppo, tmp_path, capsys):
    # One stream of experience, rollouts of 512, no annealing, Min in the input: the C++ learner's settings.
    out = tmp_path / "drives.csv"
    rows = ppo["main"](["--config", HOMEOSTASIS, "--reward", "drives", "--seed", "2", "--num-envs", "1",
                        "--num-steps", "512", "--total-steps", "1024", "--no-anneal-lr", "--prev-action",
                        "--update-epochs", "2", "--out", str(out)])
    header, written = read_csv(out)
    bodies = autotelic.VectorArenaEnv(1, HOMEOSTASIS).body_names
    assert header == FIXED + [f"attention_{b}" for b in bodies] + DRIVES
    assert len(written) == len(rows) == 2  # two trials of 360 steps in 1024
    decay = autotelic.load_config(HOMEOSTASIS)["drives.energy_decay"]
    for row in written:
        v = {k: float(x) for k, x in row.items()}
        assert all(math.isfinite(x) for x in v.values()), row
        assert v["length"] == 360 and v["meals"] >= 0 and v["bumps"] >= 0 and v["distance_m"] >= 0
        assert 0 <= v["starving"] <= 1 and 0 <= v["energy_min"] <= v["energy_mean"] <= 1
        if v["meals"] == 0:  # energy falls from drives.energy_start = 1 by the decay on each step, and
            # trials.csv's measures see it as each step began (the C++ run's DriveMeasures)
            assert v["energy_min"] == pytest.approx(1 - decay * (v["length"] - 1))
            assert v["energy_mean"] == pytest.approx(1 - decay * (v["length"] - 1) / 2)
    assert "meals " in capsys.readouterr().out


def test_a_dict_observation_env_trains_and_writes_its_csv(ppo, tmp_path):
    out = tmp_path / "sonar.csv"
    rows = ppo["main"](["--config", SONAR, "--set", 'senses=["camera", "sonar", "heading"]',
                        "--reward", "score", "--seed", "1", "--num-envs", "2", "--num-steps", "64",
                        "--total-steps", "768", "--prev-action", "--quiet", "--out", str(out)])
    header, written = read_csv(out)
    assert header == FIXED + [f"attention_{b}" for b in autotelic.VectorArenaEnv(1).body_names]
    assert len(written) == len(rows) == 2
    assert all(float(r["length"]) == 360 and 0 <= float(r["score"]) <= 1 for r in written)


def test_prev_action_adds_one_input_per_motor_group(ppo, monkeypatch):
    sizes = []
    agent = ppo["Agent"]

    def recording(inputs, nvec, hidden, *linear):
        sizes.append((inputs, list(nvec)))
        return agent(inputs, nvec, hidden, *linear)

    monkeypatch.setitem(ppo["main"].__globals__, "Agent", recording)
    common = ["--num-envs", "1", "--num-steps", "16", "--total-steps", "16", "--quiet"]
    ppo["main"](common + ["--config", HOMEOSTASIS, "--reward", "drives"])
    ppo["main"](common + ["--config", HOMEOSTASIS, "--reward", "drives", "--prev-action"])
    ppo["main"](common + ["--config", SONAR, "--prev-action"])
    ppo["main"](common + ["--prev-action"])
    assert sizes == [(400, [9, 9]), (402, [9, 9]), (417, [9]), (401, [9])]


def test_action_repeat_holds_each_drawn_action_and_an_episode_end_draws_anew(ppo, monkeypatch):
    steps = []
    venv = autotelic.VectorArenaEnv

    class Recording(venv):
        def step(self, actions):
            steps.append(np.array(actions, copy=True))
            return super().step(actions)

    monkeypatch.setattr(autotelic, "VectorArenaEnv", Recording)
    rows = ppo["main"](["--config", HOMEOSTASIS, "--reward", "drives", "--num-envs", "1", "--num-steps", "32",
                        "--total-steps", "1000", "--action-repeat", "3", "--prev-action", "--quiet"])
    # 1000 // (32 draws x 3 steps) = 10 updates of 32 draws; each episode of 360 steps is 120 draws, and the
    # autoreset step after it (its action ignored) is a draw of its own.
    assert len(rows) == 2
    draws = [*range(0, 360, 3), 360, *range(361, 721, 3), 721, *range(722, len(steps), 3)]
    for d, nxt in zip(draws, draws[1:] + [len(steps)]):
        for k in range(d + 1, nxt):
            assert (steps[k] == steps[d]).all(), k
    changed = sum(not (steps[d] == steps[n]).all() for d, n in zip(draws, draws[1:]))
    assert changed > len(draws) // 2  # the draws are not one action held throughout
    assert len(draws) == 10 * 32


def test_run_dir_writes_a_run_folder_the_report_reads_with_the_same_bytes_for_the_same_seed(ppo, tmp_path, cli):
    # The sweep's calling convention: a whole resolved config, the agent's seed, the folder, then flags.
    point = tmp_path / "point.toml"
    point.write_text(autotelic.load_config(HOMEOSTASIS, seed=4).to_toml())
    flags = ["--reward", "drives=1,prediction-error=0.1", "--num-envs", "2", "--num-steps", "64",
             "--total-steps", "1536", "--learning-rate", "0.001", "--quiet"]
    for name in ("a", "b"):
        ppo["main"](["--config", str(point), "--seed", "4", "--run-dir", str(tmp_path / name)] + flags)
    for f in ("trials.csv", "summary.json", "config.toml", "agent.json"):
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes(), f
    header, written = read_csv(tmp_path / "a" / "trials.csv")
    world = autotelic._core.agent_world_columns(autotelic.load_config(point)._core)
    assert header == world + ["env", "global_step"] + ppo["AGENT_COLUMNS"]
    assert len(written) == 4 and all(math.isfinite(float(r["episode_return"])) for r in written)
    agent = json.loads((tmp_path / "a" / "agent.json").read_text())
    assert agent["reward"] == "drives=1,prediction-error=0.1" and agent["num_envs"] == 2
    assert agent["settings"]["learning_rate"] == "0.001" and "run_dir" not in agent["settings"]
    assert json.loads((tmp_path / "a" / "summary.json").read_text())["seed"] == 4
    assert len(autotelic.read_run(tmp_path / "a")["trial"]) == 4
    out = subprocess.run([str(cli), "report", str(tmp_path / "a"), "--out", str(tmp_path / "r.html")],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


def test_help_shows_every_default(ppo, capsys):
    with pytest.raises(SystemExit):
        ppo["parse_args"](["--help"])
    text = capsys.readouterr().out
    options = [line.split()[0].rstrip(",") for line in text.splitlines() if line.startswith("  --")]
    assert "--run-dir" in options and len(options) > 20
    blocks = text.split("\n  --")[1:]
    for block in blocks:
        name = block.split()[0].rstrip(",")
        assert "default:" in block or name == "help", name
