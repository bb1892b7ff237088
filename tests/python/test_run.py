"""autotelic.Run: the open step from Python, its live views, checkpoints, the GIL, and the same numbers as
the command line."""

import subprocess
import threading
import time

import numpy as np
import pytest

import autotelic

PAPER_COLUMNS = ["trial", "steps", "score", "bearing_score", "visible", "tss", "reward_pos", "reward_neg",
                 "reward_zero", "tau_mean"]
COLUMNS = PAPER_COLUMNS + ["in_view_decoy", "centred_decoy", "attention_decoy", "interest_mean"]  # one body


@pytest.fixture(scope="module")
def internal(configs):
    return autotelic.load_config(configs / "paper-internal.toml", trials=20)


def test_step_returns_what_the_step_did(internal):
    run = autotelic.Run(internal)
    first = run.step()
    assert set(first) == {"trial", "step", "leg", "r", "tau", "motor_level", "bearing", "visible", "interest",
                          "centroid", "value", "td_error"}
    assert first["value"] is None and first["td_error"] is None  # crbp has no critic
    assert (first["trial"], first["step"], first["leg"]) == (1, 1, "leftward")
    assert 0 <= first["motor_level"] <= 8
    second = run.step()
    assert second["step"] == 2
    assert second["r"] in (-1, 0, 1)
    assert 0.0 <= second["tau"] <= 100.0
    assert -180.0 <= second["bearing"] <= 180.0


def test_step_interest_is_the_signals_and_centroid_the_maps(internal):
    run = autotelic.Run(internal)  # error-centroid: its interest is the count of cells above the threshold
    first = run.step()
    assert first["interest"] is None and first["centroid"] is None  # a leg's first step compares nothing
    threshold = np.float32(run.config["signal.error_threshold"])
    with_centroid = 0
    for _ in range(300):
        s = run.step()
        if s["interest"] is None:  # a leg's first step
            assert s["centroid"] is None and s["r"] == 0
            continue
        assert s["interest"] == int((run.error_map > threshold).sum())  # this step's E_t
        assert (s["centroid"] is None) == (s["interest"] == 0)
        if s["centroid"] is not None:
            with_centroid += 1
            col, row = s["centroid"]
            assert 0.0 <= col <= 39.0 and 0.0 <= row <= 9.0
    assert with_centroid >= 10


def test_steps_reach_the_end_of_a_trial_and_its_row(internal):
    run = autotelic.Run(internal)
    legs = set()
    while run.trials_done == 0:
        legs.add(run.step()["leg"])
    assert legs == {"leftward", "rightward"}
    assert run.trials()["steps"][0] == run.steps_done


def test_run_trials_returns_the_trials_csv_columns(internal):
    run = autotelic.Run(internal)
    cols = run.run_trials(3)
    assert list(cols) == COLUMNS
    assert list(cols["trial"]) == [1, 2, 3]
    more = run.run_trials(2)
    assert list(more["trial"]) == [4, 5]
    assert list(run.trials()["trial"]) == [1, 2, 3, 4, 5]


def test_a_python_run_of_seed_3_gives_the_trials_csv_of_the_command_line(configs, cli, tmp_path):
    out = tmp_path / "cli"
    subprocess.run([cli, "run", configs / "paper-internal.toml", "--seed", "3", "--trials", "20", "--out", out],
                   check=True, capture_output=True)
    run = autotelic.Run(autotelic.load_config(configs / "paper-internal.toml", seed=3, trials=20))
    cols = run.run_trials(20)
    assert run.trials_csv() == (out / "trials.csv").read_text()
    folder = autotelic.read_run(out)
    assert list(folder) == list(cols) == COLUMNS
    for name in COLUMNS:
        np.testing.assert_array_equal(np.round(cols[name], 6), folder[name], err_msg=name)


def test_image_is_a_read_only_view_of_the_live_buffer():
    run = autotelic.Run(autotelic.load_config(set={"run.controller": "handcoded"}))
    image = run.image
    assert image.shape == (10, 40) and image.dtype == np.float32
    assert not image.flags.writeable
    with pytest.raises(ValueError):
        image[0, 0] = 1.0
    seen = set()
    for _ in range(100):
        run.step()
        seen.add(image.tobytes())
    assert np.shares_memory(image, run.image)
    assert len(seen) > 10  # the same memory, changed by the steps


def test_prediction_and_error_map_are_live_views_of_the_learners_buffers(internal):
    run = autotelic.Run(internal)
    pred, err = run.prediction, run.error_map
    assert not pred.flags.writeable and not err.flags.writeable
    seen = set()
    for _ in range(20):
        run.step()
        p_prev = pred.copy()
        run.step()
        np.testing.assert_allclose(err, run.image - p_prev, atol=1e-6)  # E_t = S_t - P_(t-1)
        seen.add(pred.tobytes())
    assert len(seen) > 1  # each P_t replaced the last in the same memory
    assert np.shares_memory(pred, run.prediction) and np.shares_memory(err, run.error_map)


def test_weights_are_live_read_only_views_that_learning_changes(internal):
    run = autotelic.Run(internal)
    w = run.weights
    assert set(w) == {"w_min_h", "w_s_h", "w_c_h", "b_h", "w_h_mout", "b_mout", "w_h_p", "b_p"}
    assert w["w_s_h"].shape == (400, 30) and w["w_h_p"].shape == (30, 400)
    assert not w["w_h_p"].flags.writeable
    before = w["w_h_p"].copy()
    run.run_trials(1)
    assert not np.array_equal(before, w["w_h_p"])


def test_a_view_keeps_its_run_alive(internal):
    image = autotelic.Run(internal).image
    assert float(image.sum()) >= 0.0  # the run is gone from Python, its buffer still held by the view


def test_the_hand_coded_tracker_has_no_prediction_or_weights():
    run = autotelic.Run(autotelic.load_config(set={"run.controller": "handcoded"}))
    run.step()
    assert run.prediction is None and run.error_map is None and run.weights is None


def test_save_and_load_resume_to_the_same_bytes(internal, tmp_path):
    straight = autotelic.Run(internal)
    straight.run_trials(5)
    stopped = autotelic.Run(internal)
    stopped.run_trials(2)
    stopped.save(tmp_path / "ckpt")
    resumed = autotelic.Run.load(tmp_path / "ckpt")
    assert resumed.trials_done == 2
    resumed.run_trials(3)
    assert resumed.checkpoint_bytes() == straight.checkpoint_bytes()
    assert resumed.trials_csv() == straight.trials_csv()


def test_save_in_the_middle_of_a_trial_refuses_saying_why(internal, tmp_path):
    run = autotelic.Run(internal)
    run.step()
    with pytest.raises(ValueError, match="trial boundary"):
        run.save(tmp_path / "ckpt")
    assert not (tmp_path / "ckpt").exists()


def test_load_of_a_damaged_checkpoint_raises_value_error(internal, tmp_path):
    run = autotelic.Run(internal)
    run.run_trials(1)
    run.save(tmp_path / "ckpt")
    ckpt = tmp_path / "ckpt" / "checkpoint.bin"
    data = bytearray(ckpt.read_bytes())
    data[len(data) // 2] ^= 0xFF
    ckpt.write_bytes(bytes(data))
    with pytest.raises(ValueError, match="checkpoint"):
        autotelic.Run.load(tmp_path / "ckpt")


def test_load_of_a_save_whose_config_changed_a_key_names_the_key_and_both_values(internal, tmp_path):
    run = autotelic.Run(internal)
    run.run_trials(1)
    run.save(tmp_path / "ckpt")
    toml = tmp_path / "ckpt" / "config.toml"
    text = toml.read_text()
    line = next(l for l in text.splitlines() if l.startswith("checkpoint_every = "))
    was = int(line.split()[2])
    toml.write_text(text.replace(line, f"checkpoint_every = {was + 1}"))
    message = f"run.checkpoint_every: {was} in the checkpoint, {was + 1} in config.toml"
    with pytest.raises(ValueError, match=message):
        autotelic.Run.load(tmp_path / "ckpt")


def test_load_of_a_save_whose_config_lacks_a_key_at_its_default_goes_on(internal, tmp_path):
    run = autotelic.Run(internal)
    run.run_trials(1)
    run.save(tmp_path / "ckpt")
    toml = tmp_path / "ckpt" / "config.toml"
    lines = toml.read_text().splitlines(keepends=True)
    kept = [l for l in lines if not l.startswith("w_restless = 1.0 ")]
    assert len(kept) == len(lines) - 1
    toml.write_text("".join(kept))
    assert autotelic.Run.load(tmp_path / "ckpt").trials_done == 1


def test_load_of_a_missing_folder_raises_value_error(tmp_path):
    with pytest.raises(ValueError, match="config.toml"):
        autotelic.Run.load(tmp_path / "nothing")


@pytest.mark.parametrize("signal", [None, lambda s, p, e: (1, 0.0)], ids=["cxx-signal", "python-signal"])
def test_another_thread_makes_progress_while_run_trials_runs(internal, signal):
    run = autotelic.Run(internal, signal=signal)
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    worker = threading.Thread(target=run.run_trials, args=(300,))
    counter = threading.Thread(target=count)
    counter.start()
    time.sleep(0.01)
    ticks.clear()
    start = time.perf_counter()
    worker.start()
    worker.join()
    end = time.perf_counter()
    stop.set()
    counter.join()
    during = [t for t in ticks if start < t < end]
    assert end - start > 0.05, "the run was too short to tell"
    # With the GIL held for the whole call the counter could not tick at all while it ran.
    assert len(during) >= 10


def test_bad_run_trials_count_raises_value_error(internal):
    with pytest.raises(ValueError, match="run_trials"):
        autotelic.Run(internal).run_trials(-1)


def test_run_refuses_something_that_is_not_a_config():
    with pytest.raises(TypeError):
        autotelic.Run(42)


def test_the_actor_critic_reports_its_value_and_td_error(internal):
    run = autotelic.Run(internal.replace(set={"learning.learner": "actor-critic"}))
    first, second = run.step(), run.step()
    assert isinstance(first["value"], float) and first["td_error"] is None  # a leg's first step
    assert isinstance(second["td_error"], float)
    w = run.weights
    assert w["w_h_v"].shape == (30, 1) and w["b_v"].shape == (1,)
    cols = run.run_trials(2)
    assert list(cols)[-2:] == ["value_mean", "td_error_mean"]
    assert "w_h_v" not in autotelic.Run(internal).weights  # crbp: the paper's tensors only


def test_the_actor_critic_gives_the_command_lines_numbers(internal, tmp_path, cli):
    cfg = internal.replace(set={"learning.learner": "actor-critic", "learning.signal": "external-score"}, trials=3)
    run = autotelic.Run(cfg)
    run.run_trials(3)
    out = tmp_path / "ac"
    (tmp_path / "ac.toml").write_text(cfg.to_toml())
    subprocess.run([cli, "run", str(tmp_path / "ac.toml"), "--out", str(out)], check=True,
                   capture_output=True)
    assert run.trials_csv() == (out / "trials.csv").read_text()


DRIVE_COLUMNS = ["energy_mean", "energy_min", "starving", "bumps", "meals", "distance_m", "restless_mean"]


def test_parsed_trials_gain_the_drives_and_mix_part_columns_when_the_file_has_them():
    parts = ["interest_curiosity", "interest_drives"]
    header = ",".join(PAPER_COLUMNS + ["interest_mean"] + DRIVE_COLUMNS + parts)
    row = "1,360,0.5,0.75,0.25,1.5,10,20,330,50,0.125,0.625,0.0625,0.25,7,3,1.875,0.375,0.5,-0.25"
    cols = autotelic._core.parse_trials_csv(header + "\n" + row + "\n", "<trials.csv>")
    assert list(cols) == header.split(",")
    assert cols["bumps"].dtype == np.int64 and cols["bumps"][0] == 7 and cols["meals"][0] == 3
    assert cols["energy_min"].dtype == np.float64 and cols["energy_min"][0] == 0.0625
    assert cols["interest_drives"][0] == -0.25


PPO_COLUMNS = ["ppo_value_mean", "ppo_approx_kl", "ppo_clip_fraction", "ppo_entropy"]


def test_parsed_trials_gain_the_ppo_columns_last_nan_where_no_update_ended():
    header = ",".join(PAPER_COLUMNS + ["interest_mean"] + DRIVE_COLUMNS + PPO_COLUMNS)
    drives = "0.625,0.0625,0.25,7,3,1.875,0.375"
    rows = ["1,360,0.5,0.75,0.25,1.5,10,20,330,50,0.125," + drives + ",-0.5,0.015625,0.25,5.5",
            "2,360,0.5,0.75,0.25,1.5,10,20,330,50,0.125," + drives + ",-0.25,,,"]
    cols = autotelic._core.parse_trials_csv(header + "\n" + "\n".join(rows) + "\n", "<trials.csv>")
    assert list(cols)[-4:] == PPO_COLUMNS
    assert cols["ppo_value_mean"].tolist() == [-0.5, -0.25]
    assert cols["ppo_approx_kl"][0] == 0.015625 and cols["ppo_entropy"][0] == 5.5
    assert all(np.isnan(cols[c][1]) for c in PPO_COLUMNS[1:])


def test_a_ppo_run_ends_with_the_ppo_columns_as_its_file_does(internal):
    run = autotelic.Run(internal.replace(set={"learning.learner": "ppo"}))
    cols = run.run_trials(4)
    assert list(cols)[-4:] == PPO_COLUMNS
    assert list(cols) == run.trials_csv().splitlines()[0].split(",")  # no value_mean: its V is ppo_value_mean
    updated = ~np.isnan(cols["ppo_approx_kl"])
    assert updated.any() and not updated.all()  # a rollout of 512 steps ends in some 360-step trials only
    assert (np.isnan(cols["ppo_entropy"]) == ~updated).all()


def test_a_paper_run_has_no_drives_or_mix_part_columns(internal):
    cols = autotelic.Run(internal).run_trials(1)
    assert list(cols) == COLUMNS
