"""The examples of examples/ run, and do what they say."""

import pathlib
import runpy
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"


def load(name):
    return runpy.run_path(str(EXAMPLES / f"{name}.py"), run_name="example")


def test_random_agent_runs_episodes_and_scores_like_chance(capsys):
    mean = load("random_agent")["main"](["--seed", "1", "--episodes", "1"])
    assert 0.0 <= mean < 0.5
    assert "episode 1" in capsys.readouterr().out


def test_python_signal_recreates_experiment_1(capsys):
    scores = load("python_signal")["main"](["--seed", "1", "--trials", "10"])
    assert len(scores) == 10
    assert scores[-3:].mean() > 0.8  # experiment 1: a high score within 10 trials


def test_plot_figure3_writes_a_png(tmp_path):
    out = load("plot_figure3")["main"](["--trials", "12", "--out", str(tmp_path / "f3.png")])
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 5000
