"""autotelic.RunRecorder: an agent's run on VectorArenaEnv as a run folder that `autotelic report` renders and
`autotelic sweep aggregate` counts, with a C++ run's trials.csv columns for its world; rows that are the
episodes' info["measures"]; kills, appends and refusals; and the env's info without a leg body."""

import csv
import math
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

autotelic = pytest.importorskip("autotelic")

TRIAL_STEPS = 40  # a world without a leg body: a short trial


def _config(configs, name, **kwargs):
    if name == "paper":
        return autotelic.load_config(**kwargs)
    extra = {"run.trial_steps": TRIAL_STEPS} if name == "homeostasis.toml" else {}
    return autotelic.load_config(configs / name, set={**extra, **kwargs.pop("set", {})}, **kwargs)


def _record(config, run_dir, *, episodes, num_envs=2, seed=7, reward=None, columns=("loss",), actions_seed=0,
            close=True, **kwargs):
    """Random actions on a VectorArenaEnv under a RunRecorder until ``episodes`` rows; the infos of each step."""
    env = autotelic.VectorArenaEnv(num_envs, config, reward=reward, threads=1)
    rec = autotelic.RunRecorder(env, run_dir, seed=seed, agent="test-agent", agent_columns=list(columns), **kwargs)
    rng = np.random.default_rng(actions_seed)
    rec.reset(seed=seed)
    steps = []
    if "loss" in columns:
        rec.log(loss=0.25)
    while rec.rows < episodes:
        shape = (num_envs, 2) if env.single_action_space.shape == (2,) else (num_envs,)
        out = rec.step(rng.integers(0, 9, shape))
        steps.append((rec.global_step, out[4]))
    if close:
        rec.close()
    return rec, steps


def _header(path):
    return pathlib.Path(path).read_text().splitlines()[0].split(",")


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _field(value, integer):
    """A value as trials.csv writes it: an integer, or 6 decimals ("" for NaN)."""
    if integer:
        return str(int(value))
    return "" if math.isnan(value) else f"{value:.6f}"


@pytest.mark.parametrize("world", ["paper", "homeostasis.toml", "sonar.toml"])
def test_a_recorded_folder_has_the_columns_of_a_cpp_run_of_its_world_and_the_report_renders_both(
        world, configs, cli, tmp_path):
    cfg = _config(configs, world, trials=2, set={"run.controller": "handcoded"} if world == "paper" else {})
    cpp = tmp_path / "cpp"
    autotelic.run(cfg, cpp)
    rec, _ = _record(cfg, tmp_path / "agent", episodes=3, reward="prediction-error")
    world_columns = _header(cpp / "trials.csv")
    assert _header(tmp_path / "agent" / "trials.csv") == world_columns + ["env", "global_step", "loss"]
    assert rec.world_columns == world_columns[1:]
    out = subprocess.run([str(cli), "report", str(cpp), str(tmp_path / "agent"), "--out", str(tmp_path / "r.html")],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    html = (tmp_path / "r.html").read_text()
    assert html.count('<section class="experiment"') == 2
    assert "agent test-agent (written elsewhere; 2 envs per run), reward prediction-error" in html
    assert "an agent run keeps none" in html


def test_each_row_is_the_episodes_measures_in_the_order_the_episodes_end(configs, tmp_path):
    cfg = _config(configs, "homeostasis.toml")
    rec, steps = _record(cfg, tmp_path / "run", episodes=6, num_envs=3, reward={"drives": 1, "prediction-error": 0.1},
                         columns=("loss", "ret"), close=False)
    rec.log(ret=lambda i, m: m["r"] * 2)
    rng = np.random.default_rng(5)
    while rec.rows < 9:
        steps.append((None, rec.step(rng.integers(0, 9, (3, 2)))[4]))
        steps[-1] = (rec.global_step, steps[-1][1])
    rec.close()
    integer = {c: c in ("steps", "reward_pos", "reward_neg", "reward_zero", "bumps", "meals")
               for c in rec.world_columns}
    expected = []
    for global_step, infos in steps:
        if "measures" not in infos:
            continue
        m = infos["measures"]
        for i in np.flatnonzero(infos["_measures"]):
            row = {c: _field(m[c][i], integer[c]) for c in rec.world_columns}
            row.update(env=str(i), global_step=str(global_step))
            expected.append(row)
    written = _rows(tmp_path / "run" / "trials.csv")
    assert len(written) == len(expected) == 9
    for k, (row, want) in enumerate(zip(written, expected)):
        assert row["trial"] == str(k + 1)
        assert {c: row[c] for c in want} == want, k
    assert {r["loss"] for r in written} == {"0.250000"}
    assert [r["ret"] for r in written[:6]] == [""] * 6 and all(r["ret"] for r in written[6:])
    # the drives' measures of the episode, as a C++ run of the world has them
    assert {"energy_mean", "meals", "starving", "distance_m"} <= set(rec.world_columns)
    assert all(float(r["energy_mean"]) > 0 for r in written)


def test_the_same_seed_gives_the_same_bytes(configs, tmp_path):
    cfg = _config(configs, "homeostasis.toml")
    for name in ("a", "b"):
        _record(cfg, tmp_path / name, episodes=4, reward="prediction-error")
    for f in ("trials.csv", "summary.json", "config.toml", "agent.json", "VERSION"):
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes(), f


_KILLED = textwrap.dedent("""
    import sys, numpy as np, autotelic
    cfg = autotelic.load_config(sys.argv[1], set={"run.trial_steps": %d})
    env = autotelic.VectorArenaEnv(2, cfg, reward="prediction-error", threads=1)
    rec = autotelic.RunRecorder(env, sys.argv[2], seed=7, agent="test-agent", agent_columns=["loss"])
    rec.log(loss=0.25)
    rng = np.random.default_rng(0)
    rec.reset(seed=7)
    said = False
    while True:  # until killed
        rec.step(rng.integers(0, 9, (2, 2)))
        if rec.rows >= 4 and not said:
            print("rows", flush=True)
            said = True
""" % TRIAL_STEPS)


def test_a_killed_folder_holds_whole_rows_and_appended_to_it_stays_valid(configs, cli, tmp_path):
    run = tmp_path / "run"
    script = tmp_path / "killed.py"
    script.write_text(_KILLED)
    p = subprocess.Popen([sys.executable, str(script), str(configs / "homeostasis.toml"), str(run)],
                         stdout=subprocess.PIPE, text=True, env=os.environ)
    assert p.stdout.readline() == "rows\n"
    time.sleep(0.2)
    p.send_signal(signal.SIGKILL)
    p.wait()
    text = (run / "trials.csv").read_text()
    assert text.endswith("\n") and not (run / "summary.json").exists()
    rows = autotelic._core.parse_trials_csv(text, "trials.csv")  # readable: every line whole
    killed = len(rows["trial"])
    assert killed >= 4 and list(rows["trial"]) == list(range(1, killed + 1))
    with open(run / "trials.csv", "a") as f:  # and a row cut in the middle of its write is dropped
        f.write("999,40,0.0")

    cfg = _config(configs, "homeostasis.toml")
    rec, _ = _record(cfg, run, episodes=killed + 3, reward="prediction-error")
    assert rec.rows >= killed + 3
    written = _rows(run / "trials.csv")
    assert [int(r["trial"]) for r in written] == list(range(1, len(written) + 1))
    steps = [int(r["global_step"]) for r in written]
    assert steps == sorted(steps)
    trials = autotelic.read_run(run)  # a finished run folder
    assert len(trials["trial"]) == len(written)
    out = subprocess.run([str(cli), "report", str(run), "--out", str(tmp_path / "r.html")], capture_output=True,
                         text=True)
    assert out.returncode == 0, out.stderr


def test_a_finished_folder_is_refused_by_name(configs, tmp_path):
    cfg = _config(configs, "homeostasis.toml")
    _record(cfg, tmp_path / "run", episodes=2)
    before = (tmp_path / "run" / "trials.csv").read_bytes()
    with pytest.raises(ValueError, match=f"{tmp_path / 'run'}: a finished run folder"):
        _record(cfg, tmp_path / "run", episodes=2)
    assert (tmp_path / "run" / "trials.csv").read_bytes() == before


def test_another_config_agent_or_columns_is_refused(configs, tmp_path):
    cfg = _config(configs, "homeostasis.toml")
    run = tmp_path / "run"
    env = autotelic.VectorArenaEnv(2, cfg, threads=1)
    autotelic.RunRecorder(env, run, seed=7, agent="test-agent", agent_columns=["loss"])  # never closed
    with pytest.raises(ValueError, match="another config"):
        autotelic.RunRecorder(autotelic.VectorArenaEnv(2, cfg.replace({"world.wall_radius_m": 2.5}), threads=1),
                              run, seed=7, agent="test-agent", agent_columns=["loss"])
    with pytest.raises(ValueError, match="another agent"):
        autotelic.RunRecorder(env, run, seed=7, agent="test-agent", agent_columns=["loss", "lr"])
    with pytest.raises(ValueError, match="another agent"):
        autotelic.RunRecorder(env, run, seed=7, agent="test-agent", agent_columns=["loss"],
                              agent_settings={"lr": 0.1})
    with pytest.raises(ValueError, match="another config"):
        autotelic.RunRecorder(env, run, seed=8, agent="test-agent", agent_columns=["loss"])


@pytest.mark.parametrize("columns, match", [
    (["score"], 'agent column "score": a column of the world'),
    (["env"], 'agent column "env"'),
    (["attention_loss"], 'agent column "attention_loss": the prefix attention_'),
    (["a b"], 'agent column "a b"'),
    (["x", "x"], 'agent column "x": named twice'),
    ([""], 'agent column ""'),
    ("loss", "agent_columns: expected a list of names"),
    ([1], "agent_columns: expected names"),
])
def test_bad_columns_raise_value_error_naming_them_and_write_nothing(columns, match, tmp_path):
    env = autotelic.VectorArenaEnv(2, threads=1)
    with pytest.raises(ValueError, match=match):
        autotelic.RunRecorder(env, tmp_path / "run", agent_columns=columns)
    assert list(tmp_path.iterdir()) == []


def test_a_bad_run_dir_raises_value_error_naming_it_and_writes_nothing(tmp_path):
    env = autotelic.VectorArenaEnv(2, threads=1)
    (tmp_path / "file").write_text("x")
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "notes.txt").write_text("mine")
    for run_dir, match in [("", "run_dir"), (None, "run_dir"), (tmp_path / "file" / "run", "cannot create"),
                           (tmp_path / "file", "not a folder"), (tmp_path / "full", "not an unfinished agent run")]:
        with pytest.raises(ValueError, match=match):
            autotelic.RunRecorder(env, run_dir)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file", "full"]
    assert [p.name for p in (tmp_path / "full").iterdir()] == ["notes.txt"]
    with pytest.raises(TypeError, match="VectorArenaEnv"):
        autotelic.RunRecorder(autotelic.ArenaEnv(), tmp_path / "run")


def test_log_takes_a_number_one_per_env_or_a_callable_and_refuses_other_names(tmp_path):
    env = autotelic.VectorArenaEnv(2, threads=1)
    rec = autotelic.RunRecorder(env, tmp_path / "run", agent_columns=["a", "b", "c"])
    rec.log(a=1.5, b=[10, 20], c=lambda i, m: m["l"] + i)
    with pytest.raises(ValueError, match="'d' is not an agent column"):
        rec.log(d=1)
    with pytest.raises(ValueError, match="2 numbers"):
        rec.log(b=[1, 2, 3])
    rec.reset(seed=1)
    while rec.rows < 2:
        rec.step(np.full(2, 4))
    rec.close()
    rows = _rows(tmp_path / "run" / "trials.csv")
    assert {(r["env"], r["a"], r["b"], r["c"]) for r in rows} == {
        ("0", "1.500000", "10.000000", f"{int(rows[0]['steps']):.6f}"),
        ("1", "1.500000", "20.000000", f"{int(rows[1]['steps']) + 1:.6f}")}


def test_closing_before_an_episode_ends_leaves_the_folder_unfinished_to_append_to(tmp_path):
    env = autotelic.VectorArenaEnv(2, threads=1)
    with autotelic.RunRecorder(env, tmp_path / "run", agent="test-agent") as rec:
        rec.reset(seed=1)
        rec.step(np.full(2, 4))
    assert not (tmp_path / "run" / "summary.json").exists()
    rec, _ = _record(env.config, tmp_path / "run", episodes=2, seed=None, columns=())
    assert (tmp_path / "run" / "summary.json").exists()


def test_sweep_aggregate_counts_recorded_folders_beside_nothing_else(configs, cli, tmp_path):
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f'base = "{configs / "homeostasis.toml"}"\nseeds = "1-2"\ntrials = 2\n'
                     f'[grid]\n"run.trial_steps" = [{TRIAL_STEPS}, {TRIAL_STEPS + 10}]\n')
    plan = tmp_path / "plan"
    out = subprocess.run([str(cli), "sweep", "plan", str(sweep), "--out", str(plan)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    tasks = [line.split("\t") for line in (plan / "tasks.tsv").read_text().splitlines()[1:]]
    for task, point, seed, overrides in tasks:
        cfg = autotelic.load_config(plan / "base.toml", seed=int(seed),
                                    set=[o for o in overrides.split(" ") if o])
        _record(cfg, plan / "points" / point / f"seed-{seed}", episodes=2, seed=int(seed))
    out = subprocess.run([str(cli), "sweep", "aggregate", str(plan)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr + out.stdout
    results = _rows(plan / "results.csv")
    assert len(results) == len(tasks) == 4
    assert all(r["mean_score"] == "" for r in results)  # no leg body: no score
    html = (plan / "report.html").read_text()
    assert html.count('<section class="experiment"') == 2 and "agent test-agent" in html


def test_without_a_leg_body_the_info_has_no_bearing_or_visible(configs):
    cfg = _config(configs, "homeostasis.toml")
    env = autotelic.ArenaEnv(cfg)
    _, info = env.reset(seed=1)
    assert "bearing" not in info and "visible" not in info
    assert -180 <= info["bodies"]["decoy"]["bearing"] <= 180  # the decoy's own bearing stays
    vec = autotelic.VectorArenaEnv(2, cfg, threads=1)
    _, infos = vec.reset(seed=1)
    assert not {"bearing", "_bearing", "visible", "_visible"} & set(infos)
    with_leg = autotelic.ArenaEnv()
    _, info = with_leg.reset(seed=1)
    assert {"bearing", "visible"} <= set(info)


def test_the_ansi_render_of_a_world_without_a_leg_body_names_no_decoy_bearing(configs):
    env = autotelic.ArenaEnv(_config(configs, "homeostasis.toml"), render_mode="ansi")
    env.reset(seed=1)
    assert "decoy bearing" not in env.render()


def test_a_recorder_dropped_without_close_leaves_its_folder_unfinished(tmp_path):
    import gc  # noqa: PLC0415

    rec, _ = _record(None, tmp_path / "run", episodes=2, close=False)
    del rec
    gc.collect()
    assert not (tmp_path / "run" / "summary.json").exists()
    rec, _ = _record(None, tmp_path / "run", episodes=4)
    assert len(_rows(tmp_path / "run" / "trials.csv")) == 4 and (tmp_path / "run" / "summary.json").exists()


def test_with_gymnasium_a_recorder_is_a_vector_wrapper_over_other_wrappers(gym, tmp_path):
    env = gym.wrappers.vector.RecordEpisodeStatistics(autotelic.VectorArenaEnv(2, threads=1))
    rec = autotelic.RunRecorder(env, tmp_path / "run", agent="test-agent", agent_columns=["ret"])
    assert isinstance(rec, gym.vector.VectorWrapper) and rec.unwrapped is env.unwrapped
    assert rec.metadata["autoreset_mode"] == env.unwrapped.metadata["autoreset_mode"]
    assert rec.single_action_space == env.single_action_space and rec.body_names == ["decoy"]
    rec.log(ret=lambda i, m: m["r"])
    rec.reset(seed=2)
    while rec.rows < 2:
        _, _, _, _, infos = rec.step(np.full(2, 4))
    assert "episode" in infos  # the inner wrapper's, passed on
    rec.close()
    rows = _rows(tmp_path / "run" / "trials.csv")
    assert [float(r["ret"]) for r in rows] == pytest.approx(list(infos["episode"]["r"]), abs=1e-6)
