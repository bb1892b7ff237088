"""examples/ppo_arena.py: PPO on VectorArenaEnv trains for a few thousand steps and writes sound episode rows."""

import csv
import math
import pathlib
import runpy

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
